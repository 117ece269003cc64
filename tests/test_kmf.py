"""The KMF controller, DQreg and the episode runner."""

import math

import pytest
import torch

from kmfbench import checks, controllers, dq, dqreg, episode, lbfgs, worlds
from kmfbench.controllers.base import Phase, PositionsFirst
from kmfbench.controllers.damping import action_damping, adapted_ridge
from kmfbench.controllers.kmf import KMF
from kmfbench.controllers.kmf_params import Damping, Fit
from kmfbench.errors import KmfbenchError
from kmfbench.robots import registry

from .reference import paper_target, random_displacements

F64 = torch.float64
PAPER_TARGET = paper_target()


@pytest.mark.parametrize("n", [1, 3])
def test_dqreg_recovers_known_weights(n):
    D, g = random_displacements(64, n, 4, seed=n)
    w_true = torch.randn(64, 4, generator=g, dtype=F64)
    target = dq.dqlc(D, w_true.unsqueeze(1).expand(-1, n, -1))
    for init in ("linear", "zeros"):
        w = dqreg.solve(D, target, sum_of="squares", init=init, max_iter=100, tol=1e-14)
        assert (w - w_true).abs().max() < 1e-6


def test_batched_lbfgs_converges_as_well_as_torch_lbfgs_alone():
    """Each problem of a batch reaches the loss that torch.optim.LBFGS reaches on it alone."""
    D, g = random_displacements(40, 1, 4, seed=3)
    w_true = torch.randn(40, 4, generator=g, dtype=F64)
    # not exactly reachable: a desired displacement off the span of the observations
    noise = dq.from_pose(0.02 * torch.randn(40, 1, 3, generator=g, dtype=F64), dq.identity((40, 1), F64)[..., :4])
    target = dq.apply_rel(dq.dqlc(D, w_true.unsqueeze(1)), noise)
    w_b = dqreg.solve(D, target, solver="batched", max_iter=100, tol=1e-12)
    w_t = dqreg.solve(D, target, solver="torch", max_iter=100, tol=1e-12)
    loss = dqreg.Problem(D, target).loss
    assert torch.allclose(loss(w_b), loss(w_t), atol=1e-12, rtol=1e-8)
    assert torch.allclose(w_b, w_t, atol=1e-5)
    # and a problem's answer does not depend on the rest of the batch
    w_alone = dqreg.solve(D[7:8], target[7:8], solver="batched", max_iter=100, tol=1e-12)
    assert torch.allclose(w_alone, w_b[7:8], atol=1e-12)


def test_fast_dqreg_loss_equals_the_definition():
    D, g = random_displacements(10, 3, 4, seed=5)
    w = torch.randn(10, 4, generator=g, dtype=F64)
    target, _ = random_displacements(10, 3, 1, seed=6)
    target = target[:, :, 0]
    for sum_of in ("distances", "squares"):
        assert torch.allclose(dqreg.Problem(D, target, 1e-3, sum_of).loss(w),
                              dqreg.loss(w, D, target, 1e-3, sum_of), atol=1e-14)


def test_lbfgs_on_a_quadratic_batch():
    g = torch.Generator().manual_seed(0)
    A = torch.randn(20, 5, 5, dtype=F64, generator=g)
    H = A @ A.transpose(-1, -2) + 0.1 * torch.eye(5, dtype=F64)
    b = torch.randn(20, 5, dtype=F64, generator=g)
    res = lbfgs.minimize(lambda x: 0.5 * (x.unsqueeze(-2) @ H @ x.unsqueeze(-1)).squeeze() - (b * x).sum(-1),
                         torch.zeros(20, 5, dtype=F64), max_iter=300, tol_grad=1e-10, tol_change=0)
    assert torch.allclose(res.x, torch.linalg.solve(H, b), atol=1e-7)
    assert res.converged.all()


def test_lbfgs_rowwise_evaluates_only_the_problems_still_running():
    # problem p is a quadratic in 3 variables with curvature 10**p: a different path for each
    g = torch.Generator().manual_seed(1)
    P = 6
    curv = (10.0 ** torch.arange(P, dtype=F64)).view(P, 1) * torch.tensor([1.0, 2.0, 3.0], dtype=F64)
    c = torch.randn(P, 3, dtype=F64, generator=g)
    seen = []

    def rowwise(x, rows):
        seen.append(rows.tolist())
        return 0.5 * (curv[rows] * (x - c[rows]) ** 2).sum(-1) + (x - c[rows]).pow(4).sum(-1)

    def whole(x):
        return 0.5 * (curv * (x - c) ** 2).sum(-1) + (x - c).pow(4).sum(-1)

    x0 = torch.zeros(P, 3, dtype=F64)
    h0 = torch.diag_embed(1.0 / curv)  # exact for the quadratic part: problem 5 stops first
    a = lbfgs.minimize(rowwise, x0, max_iter=40, tol_grad=1e-10, tol_change=0, h0=h0, rowwise=True)
    b = lbfgs.minimize(whole, x0, max_iter=40, tol_grad=1e-10, tol_change=0, h0=h0)
    assert torch.equal(a.x, b.x) and torch.equal(a.iterations, b.iterations)
    assert torch.allclose(a.x, c, atol=1e-8) and a.converged.all()
    # the first evaluation is of all problems; later ones leave out those that have stopped
    assert seen[0] == list(range(P))
    its = a.iterations.tolist()
    assert len(set(its)) > 1
    count = [sum(p in r for r in seen) for p in range(P)]
    for p in range(P):
        for q in range(P):
            if its[p] < its[q]:
                assert count[p] < count[q], (its, count)
    assert min(count) < len(seen)


# ------------------------------------------------------------------- episodes


def paper_episodes(n_dof, seeds, budget=150):
    robot = registry.load("kmf9")
    B = len(seeds)
    return episode.Episodes(robot=robot, points=["link_9"], q0=torch.zeros(B, 9, dtype=F64),
                            targets=PAPER_TARGET.expand(B, 1, 8).clone(), seeds=list(seeds),
                            enabled=list(range(9 - n_dof, 9)), budget=budget)


def config_episodes(robot_name, q_target, points, seeds, budget=150, **kw):
    robot = registry.load(robot_name)
    B = len(seeds)
    q_target = torch.as_tensor(q_target, dtype=F64).expand(B, -1)
    return episode.Episodes(robot=robot, points=points, q0=torch.zeros(B, robot.n_joints, dtype=F64),
                            targets=robot.fk(q_target, points), seeds=list(seeds), budget=budget, **kw)


def test_kmf_reaches_on_planar2_and_kmf9_with_two_joints():
    res = episode.run(config_episodes("planar2", [0.9, -0.7], ["link_2"], range(10)), controllers.make("kmf-paper"))
    assert res.success.all(), res.steps
    res = episode.run(paper_episodes(2, range(10)), controllers.make("kmf-paper"))
    assert res.success.all(), res.steps
    assert (res.final_dist.squeeze(-1) < 0.03).all()
    # the paper's 2-DoF experiment counts discovery (2 steps) and exploration as steps
    assert (res.phase_steps.sum(-1) == res.steps).all()
    assert (res.phase_steps[:, Phase.DISCOVERY] == 2).all()


def test_three_points_resolve_what_one_point_leaves_unresolved():
    """Reaching an arch: with the end effector alone the arm ends elsewhere along its chain."""
    q_target = [0.0, 0.0, 0.5, 0.0, 0.0, 0.5, 0.0, 0.0, 0.5]
    pts = ["link_3", "link_6", "link_9"]
    seeds = range(6)
    one = episode.run(config_episodes("kmf9", q_target, ["link_9"], seeds), controllers.make("kmf-paper"))
    three = episode.run(config_episodes("kmf9", q_target, pts, seeds), controllers.make("kmf-paper"))
    robot = registry.load("kmf9")
    want = robot.fk(torch.tensor([q_target], dtype=F64), pts)
    # the final joint values of each run, from the traces
    def final_q(res):
        return torch.stack([res.trace_q[b, int(res.steps[b])] for b in range(len(seeds))])
    mid_one = dq.dist(robot.fk(final_q(one), pts)[:, :2], want[:, :2]).amax(-1)
    mid_three = dq.dist(robot.fk(final_q(three), pts)[:, :2], want[:, :2]).amax(-1)
    # 6 of 6 reach with either here (one to spare); the chain of each of the first ends 0.11 or
    # more from its target's
    assert int(one.success.sum()) >= 5, one.success  # the end effector gets there...
    assert (mid_one[one.success] > 0.03).all(), mid_one  # ...but the chain does not
    assert int(three.success.sum()) >= 5, three.success
    assert (mid_three[three.success] < 0.03).all()  # with three points, every point does


@pytest.mark.slow  # every preset's batch invariance, quicker: tests/test_contract.py
def test_batch_equals_one_by_one_and_same_seed_same_result():
    # (the averaged kmf-paper alone and in batches: tests/test_contract.py, with every preset)
    # 30 steps: the 9 discovery moves, then 21 of exploration and control (no episode ends sooner)
    seeds = [3, 11, 40]
    q_target = [0.3, -0.2, 0.4, 0.1, -0.3, 0.2, 0.5, -0.4, 0.3]
    pts = ["link_3", "link_6", "link_9"]
    ep = config_episodes("kmf9", q_target, pts, seeds, budget=30)
    batches = {}
    for combine in ("averaged", "fused"):
        batch = episode.run(ep, controllers.make("kmf-paper", {"model": {"combine": combine}}))
        again = episode.run(ep, controllers.make("kmf-paper", {"model": {"combine": combine}}))
        assert torch.equal(batch.steps, again.steps) and torch.equal(batch.trace_q, again.trace_q)
        for i, s in enumerate(seeds if combine == "fused" else []):
            alone = episode.run(config_episodes("kmf9", q_target, pts, [s], budget=30),
                                controllers.make("kmf-paper", {"model": {"combine": combine}}))
            assert int(alone.steps[0]) == int(batch.steps[i])
            assert bool(alone.success[0]) == bool(batch.success[i])
            assert torch.allclose(alone.trace_q[0], batch.trace_q[i], atol=1e-9, equal_nan=True)
        batches[combine] = batch
    assert (batches["averaged"].steps == 30).all()
    other = episode.run(config_episodes("kmf9", q_target, pts, [s + 1000 for s in seeds], budget=30),
                        controllers.make("kmf-paper"))
    assert not torch.equal(other.trace_q, batches["averaged"].trace_q)  # another seed, other primitives


def test_a_link_change_mid_episode_triggers_reexploration_and_kmf_still_reaches():
    robot = registry.load("kmf9")
    changed = robot.modified(scale={"link_5": 1.5})
    seeds = list(range(8))
    ep = paper_episodes(5, seeds)
    ep.change = episode.Change(step=12, robot=changed)
    # from step 12 on, the plant is the changed robot: the target stays reachable
    kmf = controllers.make("kmf-paper")
    res = episode.run(ep, kmf)
    base = episode.run(paper_episodes(5, seeds), controllers.make("kmf-paper"))
    long_enough = res.steps > 12
    assert long_enough.any()
    explore_after = (res.trace_phase[:, 13:] == Phase.EXPLORE).sum(-1)
    explore_after_base = (base.trace_phase[:, 13:] == Phase.EXPLORE).sum(-1)
    assert (explore_after[long_enough] >= 1).all()
    assert explore_after[long_enough].float().mean() > explore_after_base[long_enough].float().mean()
    assert int(res.success.sum()) >= 7, res.success  # 8 of 8 here; one to spare
    changed_end = changed.fk(torch.stack([res.trace_q[b, int(res.steps[b])] for b in range(8)]), ["link_9"])
    assert (dq.dist(changed_end, PAPER_TARGET)[res.success] < 0.03).all()


class Spy(KMF):
    """Records the type and shape of everything KMF is handed."""

    seen: list = []

    def reset(self, obs, targets, ctx):
        Spy.seen.append(("reset", obs.shape, targets.shape, ctx.model))
        super().reset(obs, targets, ctx)

    def act(self, obs, active):
        Spy.seen.append(("act", obs.shape, active.shape))
        return super().act(obs, active)

    def observe(self, obs, applied, active):
        Spy.seen.append(("observe", obs.shape, applied.shape, active.shape, obs.clone(), applied.clone()))
        super().observe(obs, applied, active)


def test_kmf_is_handed_only_poses_and_its_own_increments():
    Spy.seen = []
    ep = paper_episodes(3, [0, 1], budget=20)
    res = episode.run(ep, Spy())
    assert KMF.needs_model is False
    kinds = {s[0] for s in Spy.seen}
    assert kinds == {"reset", "act", "observe"}
    robot = ep.robot
    for s in Spy.seen:
        if s[0] == "reset":
            assert s[1] == (2, 1, 8) and s[3] is None  # no model, no chain
        if s[0] == "observe":
            _, obs_shape, app_shape, _, obs, applied = s
            assert obs_shape == (2, 1, 8) and app_shape == (2, 3)
            # the observations are unit dual quaternions (poses), not joint values
            assert torch.allclose(obs[..., :4].norm(dim=-1), torch.ones(2, 1, dtype=F64))
    # what it observed equals the FK of the plant, which it never saw
    last = Spy.seen[-1]
    q_end = torch.stack([res.trace_q[b, int(res.steps[b])] for b in range(2)])
    assert torch.allclose(last[4], robot.fk(q_end, ["link_9"]), atol=1e-12)


def test_tracking_noise_is_seeded_and_has_the_requested_size():
    ep = paper_episodes(2, [5, 6], budget=5)
    ep.noise_mm, ep.noise_deg = 1.0, 0.5
    plant = worlds.build(ep)
    obs = torch.stack([(plant.observe(), setattr(plant, "t", t))[0] for t in range(1, 6)])
    pos, rot = dq.pose_error(obs, plant.poses().expand_as(obs))
    assert 0.3 < float(pos.mean()) < 3.0 and 0.1 < float(rot.mean()) < 1.5  # ~ sqrt(3) sigma
    assert torch.equal(worlds.build(ep).noise, plant.noise)


def test_joint_limits_are_never_exceeded():
    ep = config_episodes("panda", [0.0, 0.0, 0.0, -0.1, 0.0, 0.1, 0.0], ["tool"], range(4), budget=40)
    ep.q0 = ep.robot.clamp(ep.q0)
    res = episode.run(ep, controllers.make("kmf-paper", {"explore": {"delta": 0.3}, "max_action": 0.5}))
    q = res.trace_q[~res.trace_q.isnan().any(-1)]
    assert (q >= ep.robot.lower - 1e-12).all() and (q <= ep.robot.upper + 1e-12).all()
    assert math.isclose(float(q[:, 3].max()), -0.0698, abs_tol=1e-9)  # it did press against a limit


def test_a_change_at_step_zero_is_a_robot_unlike_its_model():
    robot = registry.load("kmf9")
    changed = robot.modified(scale={"link_5": 2.0})
    ep = paper_episodes(9, [0, 1], budget=3)
    ep.change = episode.Change(step=0, robot=changed)
    res = episode.run(ep, controllers.make("oracle"))
    start = changed.fk(torch.zeros(1, 9, dtype=F64), ["link_9"])
    assert torch.allclose(res.trace_dist[:, 0, 0], dq.dist(start, PAPER_TARGET).flatten().expand(2))
    assert not torch.allclose(dq.dist(robot.fk(torch.zeros(1, 9, dtype=F64), ["link_9"]), PAPER_TARGET),
                              dq.dist(start, PAPER_TARGET))


def test_the_proximal_solve_decreases_dqreg_from_the_linear_start_and_keeps_it_where_dqreg_is_linear():
    D, g = random_displacements(50, 3, 6, seed=21)
    w_true = torch.randn(50, 6, generator=g, dtype=F64)
    noise = dq.from_pose(0.01 * torch.randn(50, 3, 3, generator=g, dtype=F64), dq.identity((50, 3), F64)[..., :4])
    target = dq.apply_rel(dq.dqlc(D, w_true.unsqueeze(1).expand(-1, 3, -1)), noise)
    w_lin = dqreg.solve(D, target, ridge=0.01, sum_of="squares", max_iter=0)
    w = dqreg.solve(D, target, ridge=0.01, sum_of="squares", max_iter=20, proximal=3.0)
    plain = dqreg.Problem(D, target, 0.01 * dqreg.displacement_scale(D), "squares").loss
    assert (plain(w) <= plain(w_lin) + 1e-15).all() and (plain(w) < plain(w_lin) - 1e-12).any()
    # the proximal term holds it between the linear start and the exact optimum
    w_exact = dqreg.solve(D, target, ridge=0.01, sum_of="squares", max_iter=100, tol=1e-14)
    assert ((w - w_lin).norm(dim=-1) <= (w_exact - w_lin).norm(dim=-1) + 1e-9).all()
    # pure translations: DQLC is linear in w, DQdist^2 = |dt|^2 / 4 exactly, so w_lin is the optimum
    t = 0.05 * torch.randn(50, 2, 6, 3, generator=g, dtype=F64)
    Dt = dq.from_pose(t, dq.identity((50, 2, 6), F64)[..., :4])
    gt = dq.from_pose(0.05 * torch.randn(50, 2, 3, generator=g, dtype=F64), dq.identity((50, 2), F64)[..., :4])
    lin = dqreg.solve(Dt, gt, ridge=0.01, sum_of="squares", max_iter=0)
    for mu in (0.0, 1.0):
        assert torch.allclose(dqreg.solve(Dt, gt, ridge=0.01, sum_of="squares", max_iter=30, proximal=mu), lin,
                              atol=1e-8)


def test_the_local_models_of_kmf_solve_dqreg_with_lbfgs():
    p = controllers.make("kmf").params.fit
    assert p.lbfgs_iters > 0 and p.proximal > 0 and controllers.make("kmf-paper").params.fit.proximal == 0


def test_the_papers_printed_target_starts_0_425_from_home():
    """Section 5.1 prints the target (0.4218, 0.0240, 0.0605), ZYX (0.6202, -0.6009, 2.7578);
    kmf9's end effector at home is (0.45, 0, 0) with ZYX (0, 0, pi): DQdist 0.425, the number
    the robustness report stands the start distances of its random targets beside."""
    robot = registry.load("kmf9")
    home = robot.fk(torch.zeros(1, 9, dtype=F64), ["link_9"])[0, 0]
    assert abs(float(dq.dist(home, PAPER_TARGET)) - 0.4253) < 5e-4
    pos_mm, rot_deg = dq.pose_error(home, PAPER_TARGET)
    assert abs(float(pos_mm) - 70.9) < 0.1 and abs(float(rot_deg) - 48.9) < 0.1


def test_the_excite_move_tapers_in_proportion_to_the_distance_left():
    # the first control step (after min(9, 6) = 6 exploration steps) of kmf, near its target:
    # the excite move is excite * d / excite_taper there, d the worst point's DQdist
    q_target = [0.01, -0.02, 0.015, 0.0, 0.01, -0.01, 0.02, 0.0, -0.015]
    first_control = 7

    def moved(**params):
        ep = config_episodes("kmf9", q_target, ["link_9"], [0], budget=first_control, sigma=1e-9)
        res = episode.run(ep, controllers.make("kmf", {"explore": params}))
        assert int(res.trace_phase[0, first_control]) == Phase.CONTROL
        return res, res.trace_q[0, first_control] - res.trace_q[0, first_control - 1]

    res, plain = moved(excite=0.0, excite_taper=None)
    _, full = moved(excite_taper=None)
    _, tapered = moved()  # the preset's taper: 0.15
    d = float(res.trace_dist[0, first_control - 1].max())
    assert 0.0 < d < 0.15
    assert float((full - plain).norm()) == pytest.approx(0.02, rel=1e-9)
    assert float((tapered - plain).norm()) == pytest.approx(0.02 * d / 0.15, rel=1e-9)
    # with the worst point further than the taper, the full move
    _, wide = moved(excite_taper=d / 2)
    assert float((wide - plain).norm()) == pytest.approx(0.02, rel=1e-9)


def test_a_kernel_on_pose_neighbours_with_unfilled_slots_gives_finite_actuations():
    # min_observations 1 (the kmf preset) fits before k observations exist: the kernel
    # weighs the unfilled slots too, which must not make the fit NaN
    ep = config_episodes("kmf9", [0.3, -0.2, 0.4, 0.1, -0.3, 0.2, 0.5, -0.4, 0.3], ["link_3", "link_6", "link_9"],
                         [0, 1], budget=40)
    res = episode.run(ep, controllers.make("kmf", {"model": {"neighbours": "pose", "kernel": 0.1}}))
    assert res.phase_steps[:, Phase.CONTROL].min() > 0
    for b, last in enumerate(res.steps.tolist()):  # the traces end with each episode
        assert torch.isfinite(res.trace_q[b, : last + 1]).all()
    assert (res.final_dist.amax(-1) < res.trace_dist[:, 0].amax(-1)).all()


def test_dqreg_without_the_rotations_weight_is_the_least_squares_fit_of_the_translations():
    """rotation_weight 0: DQLC's translation is sum_i w_i t_i, so the fit is the ordinary
    least squares of the translations, whatever the rotations of the observations and targets."""
    D, g = random_displacements(30, 3, 3, seed=31, rot=0.3)
    target, _ = random_displacements(30, 3, 1, seed=32, rot=0.3)
    target = target[:, :, 0]
    zero = torch.zeros(30, 3, dtype=F64)
    T = dq.translation(D).permute(0, 1, 3, 2).reshape(30, 9, 3)  # (P, 3 points x xyz, k)
    ls = torch.linalg.lstsq(T, dq.translation(target).reshape(30, 9, 1)).solution.squeeze(-1)
    other = dq.from_pose(dq.translation(D), dq.from_rotvec(0.3 * torch.randn(30, 3, 3, 3, generator=g, dtype=F64)))
    for Dr in (D, other):
        for solver in ("batched", "torch"):
            w = dqreg.solve(Dr, target, sum_of="squares", rotation_weight=zero, max_iter=50, tol=1e-14,
                            solver=solver)
            assert torch.allclose(w, ls, atol=1e-8)
    # and weighing the rotations in moves the fit (the rotations are not fitted by those weights)
    w_full = dqreg.solve(D, target, sum_of="squares", max_iter=50, tol=1e-14)
    assert (w_full - ls).abs().max() > 1e-3
    # the fast loss equals the definition with weights
    half = torch.full((30, 3), 0.5, dtype=F64)
    assert torch.allclose(dqreg.Problem(D, target, 1e-3, "squares", rotation_weight=half).loss(w_full),
                          dqreg.loss(w_full, D, target, 1e-3, "squares", half), atol=1e-14)


def test_positions_first_ignores_the_targets_rotations_until_every_point_is_within_reach():
    robot = registry.load("kmf9")
    points = ["link_3", "link_6", "link_9"]
    q_target = torch.tensor([[0.6, -0.5, 0.7, 0.4, -0.6, 0.5, -0.7, 0.6, -0.4]], dtype=F64)
    target = robot.fk(q_target, points)
    turned = dq.from_pose(dq.translation(target), dq.from_rotvec(torch.tensor([[[0.0, 1.5, 0.0]] * 3], dtype=F64)))

    runs = {}

    def run(targets, **params):  # each distinct run once (the same run twice gives the same trace)
        key = (targets is turned, tuple(sorted(params.items())))
        if key not in runs:
            ep = episode.Episodes(robot=robot, points=points, q0=torch.zeros(1, 9, dtype=F64), targets=targets,
                                  seeds=[4], budget=30)
            res = episode.run(ep, controllers.make("kmf", {"positions": params}))
            runs[key] = res.trace_q[0, :int(res.steps[0]) + 1]  # (NaN after the episode ends)
        return runs[key]

    def same(a, b, atol=0.0):
        return a.shape == b.shape and torch.allclose(a, b, rtol=0, atol=atol)

    # never within 1 um, and no end on a stall: the same targets' positions give the same moves,
    # whatever their rotations (to the rounding of the turned targets' translations, 1e-17 m)
    endless = {"first": 1e-6, "patience": None}
    assert same(run(target, **endless), run(turned, **endless), atol=1e-12)
    assert not same(run(target, first=None), run(turned, first=None), atol=1e-3)
    # within reach from the start (10 m): the phase ends at once, as if it were not there
    assert same(run(target, first=10.0), run(target, first=None))
    assert not same(run(target, **endless), run(target, first=None), atol=1e-3)
    # with the default end on a stall the phase ends once the positions stop nearing, well before
    # the budget, and the rotations then move the arm
    stalling = run(turned, first=1e-6)
    assert stalling.shape[0] > 10 and not same(stalling, run(turned, **endless), atol=1e-3)


def test_positions_first_ends_after_patience_steps_without_a_five_percent_gain():
    target = dq.from_pose(torch.zeros(3, 1, 3, dtype=F64), dq.identity((3, 1), F64)[..., :4])

    def at(gaps):  # poses at these distances from the targets' positions (rotations kept)
        t = torch.zeros(len(gaps), 1, 3, dtype=F64)
        t[:, 0, 0] = torch.tensor(gaps, dtype=F64)
        return dq.from_pose(t, dq.identity((len(gaps), 1), F64)[..., :4])

    # episode 0 gains 10 % once, then 1 % a step: its 4th step without a 5 % gain ends the phase;
    # episode 1 gains 10 % every step, and episode 2 never 5 % (a phase that has not gained does
    # not stall): both stay in it
    gaps = [(1.0, 1.0, 1.0), (0.9, 0.9, 0.99), (0.89, 0.81, 0.98), (0.88, 0.729, 0.97),
            (0.87, 0.656, 0.96), (0.86, 0.59, 0.95), (0.85, 0.531, 0.94)]
    rows = torch.arange(3)
    for patience, far_expected in [(4, [[True] * 3] * 5 + [[False, True, True]] * 2), (None, [[True] * 3] * 7)]:
        phase = PositionsFirst(3, 1e-3, patience=patience)
        far = [phase.targets(at(g), target, rows)[1].tolist() for g in gaps]
        assert far == far_expected
    # a step the model mispredicted starts the count anew: episode 0 missed after its 4th step
    phase = PositionsFirst(3, 1e-3, patience=4)
    far = []
    for i, g in enumerate(gaps):
        far.append(phase.targets(at(g), target, rows)[1][0].item())
        if i == 3:
            phase.missed(torch.tensor([0]))
    assert far == [True] * 7
    # an episode's count moves only with its own steps (batch invariance): episode 0 alone
    alone = PositionsFirst(3, 1e-3, patience=4)
    one = torch.tensor([0])
    far = [alone.targets(at(g[:1]), target[:1], one)[1].item() for g in gaps]
    assert far == [True] * 5 + [False] * 2 and not alone.positioned[1:].any()


def test_the_adaptive_ridge_halves_after_a_good_prediction_and_doubles_after_a_miss():
    p = Fit(ridge=0.01, ridge_min=1e-4, ridge_good=0.3, ridge_bad=0.6)
    ridge = torch.tensor([0.01, 0.01, 2e-4, 0.004, 0.004, 0.004], dtype=F64)
    miss = torch.tensor([0.1, 0.9, 0.1, 0.45, 0.29, 0.61], dtype=F64)
    want = torch.tensor([0.005, 0.01, 1e-4, 0.004, 0.002, 0.008], dtype=F64)  # capped at ridge, floored at ridge_min
    assert torch.allclose(adapted_ridge(ridge, miss, p), want, rtol=1e-15, atol=0)


def test_an_adaptive_ridge_pinned_to_one_value_is_the_fixed_ridge_and_the_preset_adapts_within_its_bounds():
    ep = config_episodes("kmf9", [0.4, -0.3, 0.5, 0.2, -0.4, 0.3, 0.6, -0.5, 0.2], ["link_3", "link_6", "link_9"],
                         [0, 1, 2], budget=60)
    fixed = episode.run(ep, controllers.make("kmf", {"fit": {"ridge_min": None, "ridge": 0.003}}))
    pinned = episode.run(ep, controllers.make("kmf", {"fit": {"ridge_min": 0.003, "ridge": 0.003}}))
    assert torch.allclose(fixed.trace_q, pinned.trace_q, atol=0, rtol=0, equal_nan=True)
    adaptive = controllers.make("kmf")
    res = episode.run(ep, adaptive)
    assert res.success.all()
    r = adaptive.ridge
    assert ((r >= 1e-4 * (1 - 1e-12)) & (r <= 0.01)).all()
    assert (r < 0.01).any()  # it adapted: good predictions halved it
    assert not torch.allclose(res.trace_q, fixed.trace_q, equal_nan=True)


def _linear_displacements(lin):
    """Displacements (..., 8) whose linearised parts (half rotation vector, half translation)
    are ``lin`` (..., 6), the inverse of what DQreg linearises."""
    return dq.from_pose(2 * lin[..., 3:], dq.from_rotvec(2 * lin[..., :3]))


def test_the_action_damping_gives_the_damped_least_squares_of_the_true_jacobian_where_the_data_is_linear():
    """k = m neighbours whose displacements are a Jacobian's images of their primitives (to
    first order, exactly): the linearised DQreg with the action damping and no ridge gives the
    actuation of damped least squares with that Jacobian and damping mu_b * s / s_a, which
    has no part in the Jacobian's null space (a redundant robot's self-motion); without the
    damping the actuation does have one."""
    g = torch.Generator().manual_seed(41)
    P, m = 30, 8  # 8 actuators for a 6-dimensional displacement: a 2-dimensional self-motion
    J = torch.randn(P, 6, m, generator=g, dtype=F64)
    A = 0.01 * torch.randn(P, m, m, generator=g, dtype=F64)  # (P, k, m), k = m
    lin = A @ J.transpose(-1, -2)  # (P, k, 6)
    D = _linear_displacements(lin).unsqueeze(1)  # (P, 1, k, 8)
    y = 0.02 * torch.randn(P, 6, generator=g, dtype=F64)
    target = _linear_displacements(y).unsqueeze(1)  # (P, 1, 8)
    mu = 0.05
    w = dqreg.solve(D, target, max_iter=0, primitives=A, action_damping=mu)
    b = (w.unsqueeze(-1) * A).sum(1)  # A^T w
    lam = mu * (lin ** 2).sum(-1).mean(-1) / (A ** 2).sum(-1).mean(-1)  # (P,)
    JtJ = J.transpose(-1, -2) @ J
    b_dls = torch.linalg.solve(JtJ + lam.view(P, 1, 1) * torch.eye(m, dtype=F64),
                               J.transpose(-1, -2) @ y.unsqueeze(-1)).squeeze(-1)
    assert torch.allclose(b, b_dls, atol=1e-10)
    null = torch.linalg.svd(J).Vh[:, 6:]  # (P, 2, m) the null space's basis
    assert (null @ b.unsqueeze(-1)).norm(dim=(-2, -1)).max() < 1e-10
    # the plain fit's minimum-norm weights give an actuation with a part in the null space
    b0 = (dqreg.solve(D, target, max_iter=0).unsqueeze(-1) * A).sum(1)
    assert (null @ b0.unsqueeze(-1)).norm(dim=(-2, -1)).min() > 1e-4
    # L-BFGS on the exact DQreg with the damping: from the linear start, the batched solver
    # lowers the loss at least as far as torch.optim.LBFGS does (on every fourth problem: the
    # torch solver runs one problem at a time)
    pen = (mu * dqreg.displacement_scale(D) / (A ** 2).sum(-1).mean(-1)).sqrt().view(P, 1, 1) * A.transpose(-1, -2)
    some = slice(0, P, 4)
    D, target, A, pen, w = D[some], target[some], A[some], pen[some], w[some]
    loss = dqreg.Problem(D, target, penalty=pen).loss
    w_b = dqreg.solve(D, target, max_iter=100, tol=1e-14, primitives=A, action_damping=mu)
    w_t = dqreg.solve(D, target, max_iter=100, tol=1e-14, primitives=A, action_damping=mu, solver="torch")
    assert (loss(w_b) <= loss(w) + 1e-15).all() and (loss(w_b) < loss(w) - 1e-12).any()
    assert (loss(w_b) <= loss(w_t) * (1 + 1e-6) + 1e-12).all()


def test_each_fit_is_damped_over_the_actuators_whose_actuation_it_gives():
    """The fused fit is handed the primitives over the actuators of the point that the most
    actuators move; each averaged per-point fit those over its own point's actuators, so
    that an actuator that does not move a point is not damped in that point's fit."""
    from kmfbench.controllers import combining

    g = torch.Generator().manual_seed(5)
    R, n, k, m = 4, 3, 6, 5
    D, _ = random_displacements(R, n, k, seed=51)
    A = torch.randn(R, 1, k, m, generator=g, dtype=F64).expand(R, n, k, m)
    S = torch.tensor([[1, 1, 0, 0, 0], [1, 1, 1, 1, 0], [1, 1, 1, 1, 1]], dtype=F64).expand(R, n, m)
    want = random_displacements(R, n, 1, seed=52)[0][:, :, 0]
    seen = []

    def fit(D, g, primitives=None, **kw):
        seen.append(primitives)
        return dqreg.solve(D, g, max_iter=0, primitives=primitives, action_damping=0.1, **kw)

    combining.fused(D, A, S, want, None, fit, 1.0, 0.01)
    assert torch.equal(seen[0], A[:, 0] * S[:, 2].unsqueeze(1))
    combining.averaged(D, A, S, want, None, fit, torch.ones(R, n, dtype=F64), "per_point", 1.0, 0.01)
    assert torch.equal(seen[1], (A * S.unsqueeze(2)).reshape(R * n, k, m))
    assert (seen[1].view(R, n, k, m)[:, 0, :, 2:] == 0).all()  # point 1 is moved by actuators 0 and 1 only


def test_kmf_local_explores_min_m_6n_orthogonal_steps_where_m_exceeds_6n_and_discovers_elsewhere():
    """kmf9's end effector (m = 9 > 6): no discovery moves, 6 exploration steps of size
    delta along mutually orthogonal directions (their Gram matrix delta^2 I, as discovery's
    axis moves give), then control, k = 6 + 3. Three points (m = 9 <= 18): the 9 discovery
    moves, one joint at a time, then control, k = 9 + 3."""
    q_target = [0.3, -0.2, 0.4, 0.1, -0.3, 0.2, 0.5, -0.4, 0.3]
    ep = config_episodes("kmf9", q_target, ["link_9"], [0, 1], budget=30)
    kmf = controllers.make("kmf")
    res = episode.run(ep, kmf)
    assert kmf.k == 6 + 3
    assert (res.phase_steps[:, Phase.DISCOVERY] == 0).all()
    assert (res.trace_phase[:, 1:7] == Phase.EXPLORE).all() and (res.trace_phase[:, 7] == Phase.CONTROL).all()
    moves = res.trace_q[:, 1:7] - res.trace_q[:, :6]  # (B, 6, 9): no limit in the way
    gram = moves @ moves.transpose(1, 2)
    assert torch.allclose(gram, 0.05 ** 2 * torch.eye(6, dtype=F64).expand_as(gram), atol=1e-12)
    assert (moves[0] - moves[1]).abs().max() > 1e-3  # two seeds, two bases

    ep = config_episodes("kmf9", q_target, ["link_3", "link_6", "link_9"], [0, 1], budget=30)
    kmf = controllers.make("kmf")
    res = episode.run(ep, kmf)
    assert kmf.k == 9 + 3
    assert (res.trace_phase[:, 1:10] == Phase.DISCOVERY).all() and (res.trace_phase[:, 10] == Phase.CONTROL).all()
    moves = res.trace_q[:, 1:10] - res.trace_q[:, :9]
    assert torch.equal(moves, 0.05 * torch.eye(9, dtype=F64).expand_as(moves))


def test_without_discovery_the_fused_fit_acts_as_with_the_simulators_structure():
    """On a chain the fused fit's point is its last, which every actuator moves: S (given by
    the simulator, or every actuator taken to move every point) changes no actuation."""
    ep = config_episodes("kmf9", [0.3, -0.2, 0.4, 0.1, -0.3, 0.2, 0.5, -0.4, 0.3], ["link_3", "link_6", "link_9"],
                         [0, 1, 2], budget=60)
    none = episode.run(ep, controllers.make("kmf", {"discovery": "none"}))
    given = episode.run(ep, controllers.make("kmf", {"discovery": "given"}))
    # the simulator's S is not all ones
    assert not episode.structure(ep.robot, ep.points, list(range(9))).all()
    assert none.success.all() and torch.equal(none.steps, given.steps)
    for b, last in enumerate(none.steps.tolist()):
        assert torch.equal(none.trace_q[b, : last + 1], given.trace_q[b, : last + 1])


def test_k_over_rank_overrides_k_and_k_over_actuators():
    ep = config_episodes("kmf9", [0.1] * 9, ["link_9"], [0], budget=3)
    kmf = controllers.make("kmf-paper", {"model": {"k": 4, "k_over_rank": 2}})
    episode.run(ep, kmf)
    assert kmf.k == 6 + 2
    kmf = controllers.make("kmf-paper", {"model": {"k": 4, "k_over_actuators": 3}})
    episode.run(ep, kmf)
    assert kmf.k == 9 + 3


@pytest.mark.parametrize("bad", [-1, "ranks", 2.5, True])
def test_explore_steps_takes_a_count_or_rank_and_says_so(bad):
    with pytest.raises(KmfbenchError, match=r"steps is a number of steps .* or 'rank' \(got "):
        controllers.params_for("kmf", {"explore": {"steps": bad}})


def test_the_exploring_start_is_batch_invariant():
    """Where kmf explores instead of discovering (kmf9's end effector), each episode's
    result alone equals its result in a batch with an episode done at the start."""
    robot = registry.load("kmf9")
    g = torch.Generator().manual_seed(5)
    q_t = 1.2 * torch.rand(4, 9, generator=g, dtype=F64) - 0.6
    q_t[1] = 0.0  # at its target from the start
    ep = episode.Episodes(robot=robot, points=["link_9"], q0=torch.zeros(4, 9, dtype=F64),
                          targets=robot.fk(q_t, ["link_9"]), seeds=[3, 9, 4, 8], budget=60)
    batch = episode.run(ep, controllers.make("kmf"))
    assert batch.success[[0, 2, 3]].all() and int(batch.steps[1]) == 0
    for b in range(4):
        one = episode.run(checks.rows(ep, [b]), controllers.make("kmf"))
        last = int(batch.steps[b])
        assert int(one.steps[0]) == last
        assert torch.equal(one.trace_q[0, : last + 1], batch.trace_q[b, : last + 1])


@pytest.mark.slow  # 2 x 150 steps; kmf at the Panda's limits, quicker: tests/test_baselines.py
def test_a_stall_pressed_against_a_joint_limit_escapes_away_from_it():
    """The Panda from its home (panda_joint4 at its upper limit, -0.0698 rad, on the
    stretched side of the elbow's fold, largest shoulder-wrist distance at -0.467 rad)
    toward targets whose elbow is bent to about -1 rad, beyond the mirror of home (-0.868
    rad): following the distance downhill ends pressed against the limit, and an escape of
    0.8 rad crosses the fold. Without the escape most episodes stall there; with it (the
    preset) most reach within 6 mm and 0.34 degrees."""
    robot = registry.load("panda")
    q_targets = torch.tensor([[0.3, -0.2, 0.0, -0.95, 0.0, 0.5, 0.0],
                              [-0.3, 0.3, 0.2, -1.0, -0.2, 0.8, 0.3],
                              [0.5, 0.4, -0.3, -0.98, 0.3, 0.6, -0.4]], dtype=F64).repeat_interleave(6, 0)
    B = len(q_targets)
    home = robot.clamp(torch.zeros(robot.n_joints, dtype=F64))
    assert float(home[3]) == pytest.approx(-0.0698, abs=1e-4)
    ep = episode.Episodes(robot=robot, points=["tool"], q0=home.expand(B, -1).clone(),
                          targets=robot.fk(q_targets, ["tool"]), seeds=list(range(B)), budget=150, sigma=0.003,
                          limits=True)
    stuck = episode.run(ep, controllers.make("kmf", {"escape": {"distance": None}}))
    q_end = torch.stack([stuck.trace_q[b, int(stuck.steps[b])] for b in range(B)])
    pressed = ~stuck.success & ((robot.upper[3] - q_end[:, 3]).abs() < 2e-3)
    assert int(pressed.sum()) >= 12, pressed  # 15 of 18 on the machine the reports ran on
    freed = episode.run(ep, controllers.make("kmf"))
    assert int(freed.success.sum()) >= 15, freed.success  # 17 of 18
    # an escape moves the actuators a limit cut, and only those: here joint 4 alone, 0.8 rad
    # away from its upper limit the first time; three escapes at most
    q = freed.trace_q
    for b in range(B):
        T = int(freed.steps[b])
        moves = q[b, 1:T + 1] - q[b, :T]
        escapes = [t for t in range(T) if moves[t, 3] < -0.79 and moves[t, [0, 1, 2, 4, 5, 6]].abs().max() == 0]
        if pressed[b]:
            assert escapes and float(moves[escapes[0], 3]) == pytest.approx(-0.8)
        assert len(escapes) <= 3


def test_the_rank_scaled_action_damping_damps_a_redundant_robot_as_much_as_an_arm():
    """Displacements that a Jacobian with the same six singular values makes from 8 or from
    24 orthogonal primitives of one size: with ``damping_scale: rank`` the damped fit moves
    the points the same way for both (the same relative damping), with ``actuators`` the
    24-actuator fit is damped a third as much and moves them further."""
    g = torch.Generator().manual_seed(17)
    sv = torch.tensor([3.0, 2.0, 1.0, 0.5, 0.3, 0.2], dtype=F64)
    U = torch.linalg.qr(torch.randn(6, 6, generator=g, dtype=F64)).Q
    y = 0.02 * torch.randn(6, generator=g, dtype=F64)
    target = _linear_displacements(y).view(1, 1, 8)
    moved = {}
    for scale in ("actuators", "rank"):
        p = Damping(action=0.05, scale=scale)
        for m in (8, 24):
            V = torch.linalg.qr(torch.randn(m, 6, generator=g, dtype=F64)).Q  # (m, 6) orthonormal columns
            J = U @ torch.diag(sv) @ V.T  # (6, m)
            A = 0.01 * torch.linalg.qr(torch.randn(m, m, generator=g, dtype=F64)).Q  # (k, m), k = m
            D = _linear_displacements(A @ J.T).view(1, 1, m, 8)
            mu = action_damping(p, m, 1)
            w = dqreg.solve(D, target, max_iter=0, primitives=A.unsqueeze(0), action_damping=mu)
            moved[scale, m] = J @ (w @ A).squeeze(0)  # J b, b = A^T w
    assert torch.allclose(moved["rank", 8], moved["rank", 24], atol=1e-12)
    assert (moved["actuators", 24] - moved["actuators", 8]).norm() > 0.05 * y.norm()
    assert (moved["actuators", 24] - y).norm() < (moved["actuators", 8] - y).norm()


def test_kmf_scales_its_action_damping_by_m_over_min_m_6n():
    """kmf9's end effector (9 actuators, rank 6): the preset acts as the damping 1.5 times
    as large relative to all actuators; with three points (rank 9) as the same damping."""
    q_target = [0.3, -0.2, 0.4, 0.1, -0.3, 0.2, 0.5, -0.4, 0.3]
    for points, factor in ((["link_9"], 1.5), (["link_3", "link_6", "link_9"], 1.0)):
        ep = config_episodes("kmf9", q_target, points, [0, 1], budget=40)
        rank = episode.run(ep, controllers.make("kmf", {"damping": {"posture": 0.0, "posture_taper": None}}))
        same = episode.run(ep, controllers.make("kmf", {"damping": {
            "scale": "actuators", "action": 0.01 * factor, "posture": 0.0, "posture_taper": None}}))
        plain = episode.run(ep, controllers.make("kmf", {"damping": {"scale": "actuators", "posture": 0.0,
                                                                                    "posture_taper": None}}))
        assert torch.equal(rank.trace_q.nan_to_num(), same.trace_q.nan_to_num())
        assert torch.equal(rank.trace_q.nan_to_num(), plain.trace_q.nan_to_num()) == (factor == 1.0)


def test_the_posture_damping_gives_the_damped_least_squares_toward_the_start_where_the_data_is_linear():
    """As for the action damping: k = m neighbours whose displacements are exactly linear in
    their primitives. With the action damping mu_b and the posture damping mu_p at an offset
    dq from the start, the linearised DQreg's actuation is the closed form
    b = (J^T J + c (mu_b + mu_p) I)^-1 (J^T y - c mu_p dq), c = s / s_a, whose part in the
    Jacobian's null space undoes mu_p / (mu_b + mu_p) of the offset's; each episode's own
    mu_p applies (0: the action damping alone). L-BFGS on the exact DQreg from there
    lowers the exact loss (DQreg's plus both terms, from their definitions), with the batched
    solver and with torch.optim.LBFGS, whose loop states the terms on its own."""
    g = torch.Generator().manual_seed(43)
    P, m = 12, 8
    J = torch.randn(P, 6, m, generator=g, dtype=F64)
    A = 0.01 * torch.randn(P, m, m, generator=g, dtype=F64)
    lin = A @ J.transpose(-1, -2)
    D = _linear_displacements(lin).unsqueeze(1)
    y = 0.02 * torch.randn(P, 6, generator=g, dtype=F64)
    target = _linear_displacements(y).unsqueeze(1)
    offset = 0.02 * torch.randn(P, m, generator=g, dtype=F64)
    mu_b = 0.01
    mu_p = torch.where(torch.arange(P) % 3 == 0, 0.0, 0.05).to(F64)  # every third episode: none
    w = dqreg.solve(D, target, max_iter=0, primitives=A, action_damping=mu_b, posture=mu_p, offset=offset)
    b = (w.unsqueeze(-1) * A).sum(1)
    c = ((lin ** 2).sum(-1).mean(-1) / (A ** 2).sum(-1).mean(-1)).view(P, 1, 1)
    Jt = J.transpose(-1, -2)
    lhs = Jt @ J + c * (mu_b + mu_p.view(P, 1, 1)) * torch.eye(m, dtype=F64)
    rhs = Jt @ y.unsqueeze(-1) - c * mu_p.view(P, 1, 1) * offset.unsqueeze(-1)
    assert torch.allclose(b, torch.linalg.solve(lhs, rhs).squeeze(-1), atol=1e-10)
    null = torch.linalg.svd(J).Vh[:, 6:]  # (P, 2, m)
    share = (mu_p / (mu_b + mu_p)).view(P, 1)
    assert torch.allclose((null @ b.unsqueeze(-1)).squeeze(-1), -share * (null @ offset.unsqueeze(-1)).squeeze(-1),
                          atol=1e-10)
    plain = dqreg.solve(D, target, max_iter=0, primitives=A, action_damping=mu_b)
    assert torch.allclose(w[::3], plain[::3], atol=1e-12) and not torch.allclose(w[1::3], plain[1::3])
    # the exact objective, from the definitions: DQreg's loss plus the two terms on b = A^T w
    # (of the problems ``rows``, default all)
    def loss(w, rows=slice(None)):
        b = (w.unsqueeze(-1) * A[rows]).sum(1)
        cs = c.view(P)[rows]
        return (dqreg.loss(w, D[rows], target[rows]) + mu_b * cs * (b ** 2).sum(-1)
                + mu_p[rows] * cs * ((b + offset[rows]) ** 2).sum(-1))

    root = (c.view(P, 1) * torch.stack((torch.full((P,), mu_b, dtype=F64), mu_p), 1)).sqrt()  # (P, 2)
    pen = torch.cat((root[:, :1, None] * A.transpose(-1, -2), root[:, 1:, None] * A.transpose(-1, -2)), 1)
    goal = torch.cat((torch.zeros(P, m, dtype=F64), -root[:, 1:] * offset), 1)
    fast = dqreg.Problem(D, target, penalty=pen, penalty_target=goal).loss
    probe = w + 0.1 * torch.randn(P, m, generator=g, dtype=F64)
    assert torch.allclose(fast(probe), loss(probe), rtol=1e-10, atol=1e-15)
    kw = dict(max_iter=100, tol=1e-14, primitives=A, action_damping=mu_b, posture=mu_p, offset=offset)
    w_s = dqreg.solve(D, target, **kw)
    assert (loss(w_s) <= loss(w) + 1e-15).all() and (loss(w_s) < loss(w) - 1e-12).any()
    # torch's solver, one problem at a time, on half of them (every third without posture damping)
    half = torch.arange(0, P, 2)
    kw.update(primitives=A[half], posture=mu_p[half], offset=offset[half])
    w_t = dqreg.solve(D[half], target[half], solver="torch", **kw)
    assert (loss(w_t, half) <= loss(w)[half] + 1e-15).all() and (loss(w_t, half) < loss(w)[half] - 1e-12).any()


@pytest.mark.slow  # two robots' episodes; the posture damping's step, quicker: the test above
def test_the_posture_damping_keeps_a_snake_nearer_its_start_and_leaves_a_robot_without_self_motion_alone():
    """kmf9 with three points (m = 9 <= 18: no self-motion, (m - r) / r = 0): the preset runs
    as with no posture damping, trace for trace. snake20's end effector (m = 20, r = 6): the
    joints end nearer their start with it than without, on average over the episodes."""
    q_target = [0.3, -0.2, 0.4, 0.1, -0.3, 0.2, 0.5, -0.4, 0.3]
    ep = config_episodes("kmf9", q_target, ["link_3", "link_6", "link_9"], [0, 1], budget=40)
    with_it = episode.run(ep, controllers.make("kmf"))
    without = episode.run(ep, controllers.make("kmf", {"damping": {"posture": 0.0, "posture_taper": None}}))
    assert torch.equal(with_it.trace_q.nan_to_num(), without.trace_q.nan_to_num())
    robot = registry.load("snake20")
    q_target = torch.linspace(-0.4, 0.4, 20, dtype=F64).roll(7)
    ep = config_episodes("snake20", q_target, [robot.end_link], list(range(6)), budget=60)
    ends = []
    for posture in (0.02, 0.0):
        damping = {"posture": posture, "posture_taper": 0.15 if posture else None}
        r = episode.run(ep, controllers.make("kmf", {"damping": damping}))
        last = r.trace_q[torch.arange(6), r.steps]  # the joints after the last step
        ends.append(last.norm(dim=-1).mean())
        if posture:
            batch = r
    assert ends[0] < 0.9 * ends[1], ends
    # each episode's damping is its own: an episode alone runs as in the batch
    alone = episode.run(config_episodes("snake20", q_target, [robot.end_link], [4], budget=60),
                        controllers.make("kmf"))
    assert int(alone.steps[0]) == int(batch.steps[4])
    assert torch.allclose(alone.trace_q[0], batch.trace_q[4], atol=1e-9, equal_nan=True)


@pytest.mark.parametrize("m, k, count", [(80, 9, 5), (80, 9, 30), (200, 21, 40), (100, 9, 0), (64, 21, 21)])
def test_the_least_spanned_direction_from_the_primitives_span_is_the_eigendecompositions(m, k, count, monkeypatch):
    """From SPAN_ROUTE_FROM actuators the least spanned direction comes from the k x k Gram
    matrix: it agrees with the m x m eigendecomposition's within 1e-12, with fewer
    primitives than k, a repeated one (a zero eigenvalue inside the span) and none at all."""
    from kmfbench.controllers import memory

    g = torch.Generator().manual_seed(m + k + count)
    mem = memory.Memory(5, 60, 1, m, torch.float64)
    mem.prim[:, :count] = torch.randn(5, count, m, generator=g, dtype=torch.float64)
    if count > 3:
        mem.prim[:, count - 1] = 2 * mem.prim[:, count - 2]
    mem.count[:] = count
    u = torch.randn(5, m, generator=g, dtype=torch.float64)
    rows = torch.arange(5)
    fast = mem.least_spanned(rows, k, u)
    monkeypatch.setattr(memory, "SPAN_ROUTE_FROM", 10 ** 9)
    full = mem.least_spanned(rows, k, u)
    assert torch.allclose(fast, full, atol=1e-12, rtol=0)
    assert torch.allclose(fast.norm(dim=-1), torch.ones(5, dtype=torch.float64))

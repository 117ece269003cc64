"""The screws planner: the moves' screw displacements as the robot's product of exponentials,
against the robot's own forward kinematics (pytorch-kinematics), in any listing order, and
the planner that plans on it and hands an episode to kmf where it fails."""

import tempfile
from pathlib import Path

import numpy as np
import pytest
import torch
import yaml

from kmfbench import checks, controllers, dq, episode
from kmfbench.controllers import poe
from kmfbench.controllers.base import Phase
from kmfbench.controllers.screws import PERMUTED, chain_orders, reorderings
from kmfbench.robots import dh, registry
from kmfbench.robots.model import Robot

from .test_robots import random_table

F64 = torch.float64


def discovery_moves(robot, q0, links, amounts):
    """Each actuator turned by its amount, one after another from q0, as kmf's discovery
    does: the start poses (B, n, 8) and the moves' screw displacements (B, n, m, 8)."""
    q = q0.clone()
    start = robot.fk(q, links)
    moves = []
    for j in range(robot.n_joints):
        before = robot.fk(q, links)
        q[:, j] += amounts[:, j]
        moves.append(dq.mul(dq.conj(before), robot.fk(q, links)))
    return start, torch.stack(moves, dim=-2)


def dh_robot(tmp_path, seed):
    spec = random_table(np.random.default_rng(seed), "standard", n=6)
    path = tmp_path / "t.dh.yaml"
    path.write_text(yaml.safe_dump(spec))
    return Robot(dh.write_urdf(dh.load_table(path), tmp_path / "t.urdf")), spec


@pytest.mark.parametrize("which", ["panda", "dh-0", "dh-1", "dh-2"])
def test_the_discovery_moves_give_the_robots_forward_kinematics_and_jacobian(tmp_path, which):
    """The Panda (the maker's published DH parameters, checked against its URDF in
    tests/test_urdf_makers.py) and random DH chains with prismatic joints: the ordered
    product of the moves' screw powers is the robot's pose at any joint vector, far from
    where the moves were made, and its Jacobian the robot's geometric Jacobian."""
    if which == "panda":
        robot = registry.load("panda")
        links = ["link_3", "link_5", "tool"]
    else:
        robot, spec = dh_robot(tmp_path, int(which[-1]))
        assert any(j["type"] == "prismatic" for j in spec["joints"])  # each of the three has one or more
        links = ["link_2", "link_4", "tool"]
    g = torch.Generator().manual_seed(3)
    B, m = 16, robot.n_joints
    q0 = 0.6 * torch.rand(B, m, generator=g, dtype=F64) - 0.3
    amounts = (0.03 + 0.1 * torch.rand(B, m, generator=g, dtype=F64)) * torch.where(
        torch.rand(B, m, generator=g, dtype=F64) < 0.5, -1.0, 1.0)
    start, moves = discovery_moves(robot, q0, links, amounts)
    x = 2.0 * torch.rand(B, m, generator=g, dtype=F64) - 1.0  # up to 1 rad (or m) from the start
    model = poe.poses(start, moves, amounts, x)
    assert dq.dist(model, robot.fk(q0 + x, links)).max() < 1e-9
    here, J = poe.jacobian(start, moves, amounts, x)
    assert torch.allclose(J, robot.jacobian(q0 + x, links).flatten(1, 2), atol=1e-5)
    # the order matters: the product from the tip (the moves listed the other way) is wrong
    rev = poe.poses(start, moves.flip(-2), amounts.flip(-1), x.flip(-1))
    assert dq.dist(rev, robot.fk(q0 + x, links)).max() > 1e-2


def test_a_move_stopped_at_a_limit_and_its_retry_make_one_screw():
    """A discovery move that a limit cuts short and its retry the other way turn the same
    joint: their product is that joint's screw for the sum of the two increments."""
    robot = registry.load("kmf9")
    links = ["link_3", "link_9"]
    q0 = torch.full((1, 9), 0.1, dtype=F64)
    start = robot.fk(q0, links)
    q1 = q0.clone()
    q1[0, 4] += 0.01  # cut short
    q2 = q1.clone()
    q2[0, 4] -= 0.05  # the retry
    X = dq.mul(dq.mul(dq.conj(start), robot.fk(q1, links)), dq.mul(dq.conj(robot.fk(q1, links)), robot.fk(q2, links)))
    x = torch.tensor([[0.0, 0.0, 0.0, 0.0, 0.7, 0.0, 0.0, 0.0, 0.0]], dtype=F64)
    one = poe.poses(start, X.unsqueeze(-2), torch.tensor([[-0.04]], dtype=F64), x[:, 4:5])
    assert dq.dist(one, robot.fk(q0 + x, links)).max() < 1e-9


def test_screws_plans_on_its_screws_and_takes_the_oracles_steps_after_its_moves():
    """kmf9 with three points: the nine moves, then the straight line to the
    inverse kinematics of its model, as many control steps as the largest joint move
    needs at 0.2 rad per step (within one), and the targets reached."""
    robot = registry.load("kmf9")
    pts = ["link_3", "link_6", "link_9"]
    g = torch.Generator().manual_seed(11)
    q_t = 1.6 * torch.rand(8, 9, generator=g, dtype=F64) - 0.8
    ep = episode.Episodes(robot=robot, points=pts, q0=torch.zeros(8, 9, dtype=F64),
                          targets=robot.fk(q_t, pts), seeds=list(range(8)), budget=60)
    kmf = controllers.make("screws")
    res = episode.run(ep, kmf)
    assert res.success.all()
    assert (res.trace_phase[:, 1:10] == Phase.DISCOVERY).all()
    ctl = res.phase_steps[:, Phase.CONTROL]
    after = res.trace_q[:, 9]  # where the moves left it
    for b in range(8):
        goal = kmf.goal[b] if not torch.isnan(kmf.goal[b]).any() else None
        if goal is None:
            continue
        line = int(torch.ceil((goal - after[b]).abs().max() / 0.2 - 1e-9))
        assert line - 1 <= int(ctl[b]) <= line + 1  # one less where sigma is reached before the goal
    assert int(res.phase_steps[:, Phase.EXPLORE].sum()) == 0


def test_screws_learns_a_joint_limit_it_meets_and_plans_anew_within_it():
    """The Panda from home (panda_joint4 at its upper limit, -0.0698 rad): the retry of its
    discovery move shows that limit, the plan keeps within it, and a plan that runs into
    another limit is made anew, with that limit learned at its value."""
    robot = registry.load("panda")
    g = torch.Generator().manual_seed(2)
    B = 12
    q_t = robot.clamp(2.0 * torch.rand(B, 7, generator=g, dtype=F64) - 1.0)
    home = robot.clamp(torch.zeros(7, dtype=F64)).expand(B, -1).clone()
    ep = episode.Episodes(robot=robot, points=["tool"], q0=home, targets=robot.fk(q_t, ["tool"]),
                          seeds=list(range(B)), budget=80, sigma=0.003, limits=True)
    kmf = controllers.make("screws")
    res = episode.run(ep, kmf)
    assert int(res.success.sum()) >= B - 1
    assert res.phase_steps[:, Phase.DISCOVERY].eq(8).all()  # 7 moves and the retry of joint 4
    assert torch.allclose(kmf.hi[:, 3], torch.zeros(B, dtype=F64), atol=1e-12)  # joint 4 at its limit
    known = torch.isfinite(kmf.hi) | torch.isfinite(kmf.lo)
    upper = robot.upper.to(F64) - home
    lower = robot.lower.to(F64) - home
    assert torch.allclose(kmf.hi[torch.isfinite(kmf.hi)], upper.expand(B, -1)[torch.isfinite(kmf.hi)], atol=1e-9)
    assert torch.allclose(kmf.lo[torch.isfinite(kmf.lo)], lower.expand(B, -1)[torch.isfinite(kmf.lo)], atol=1e-9)
    assert known.sum() >= B


@pytest.mark.slow  # a plan takes about a second; screws alone and in a batch, quicker: tests/test_worlds.py
def test_a_robot_changed_during_the_moves_is_moved_anew_and_reached_and_alone_as_in_its_batch():
    """kmf9's link 5 doubles at step 4, amid the discovery moves: the model made of moves
    before and after the change mispredicts, the moves are made anew, and the changed
    robot reaches its targets. An episode alone runs as in its batch: one that makes its moves
    anew and one that does not."""
    robot = registry.load("kmf9")
    changed = robot.modified(scale={"link_5": 2.0})
    pts = ["link_3", "link_6", "link_9"]
    g = torch.Generator().manual_seed(4)
    B = 6
    q_t = 1.6 * torch.rand(B, 9, generator=g, dtype=F64) - 0.8
    ep = episode.Episodes(robot=robot, points=pts, q0=torch.zeros(B, 9, dtype=F64),
                          targets=changed.fk(q_t, pts), seeds=list(range(B)), budget=80)
    ep.change = episode.Change(step=4, robot=changed)
    kmf = controllers.make("screws")
    res = episode.run(ep, kmf)
    assert res.success.all()
    assert int((kmf.reidentified == 1).sum()) >= B // 2  # 4 of 6 (the other two reach with the model as it is)
    assert torch.equal(res.phase_steps[:, Phase.DISCOVERY], 9 * (1 + kmf.reidentified))
    # the last episode that reaches with the model as it is and the last that moves anew (2 and 5)
    alone = [int(torch.nonzero(kmf.reidentified == r)[-1]) for r in (0, 1)]
    for b in alone:
        one = episode.run(checks.rows(ep, [b]), controllers.make("screws"))
        last = int(res.steps[b])
        assert int(one.steps[0]) == last
        assert torch.equal(one.trace_q[0, : last + 1], res.trace_q[b, : last + 1])


def kmf9_moves(order):
    """kmf9's three points, its joints moved by 0.05 one after another in ``order`` (listing
    order = the order of the moves): the start, the moves' screws (1, 3, 9, 8), S."""
    robot = registry.load("kmf9")
    pts = ["link_3", "link_6", "link_9"]
    q = torch.zeros(1, 9, dtype=F64)
    start = robot.fk(q, pts)
    raw, S = dq.identity((1, 3, 9), F64), torch.zeros(1, 3, 9, dtype=torch.bool)
    for t, j in enumerate(order):
        before = robot.fk(q, pts)
        q[0, j] += 0.05
        after = robot.fk(q, pts)
        raw[:, :, t] = dq.mul(dq.conj(before), after)
        S[0, :, t] = dq.dist(before, after) > 0.05 / 4
    return robot, pts, start, raw, S


@pytest.mark.parametrize("order", [list(range(9))[::-1], [4, 0, 6, 5, 7, 2, 8, 3, 1]])
def test_the_moves_as_at_the_start_give_the_robots_fk_in_the_chains_order_and_only_in_it(order):
    """Moves of kmf9's joints listed in another order than from the base: conjugated by the
    moves made before them of joints beyond them (poe.at_start), the screws in the chain's
    true order reproduce pytorch-kinematics' FK within 1e-9 at random joint offsets up to
    1 rad; the listing order, taken as the chain's, misses by more than 1e-2."""
    robot, pts, start, raw, S = kmf9_moves(order)
    listed = torch.tensor(order)
    true_order = listed.argsort().view(1, 9)  # the actuators (by listing index) from the base
    g = torch.Generator().manual_seed(3)
    x = 2 * torch.rand(1, 5, 9, generator=g, dtype=F64) - 1  # per actuator, as listed
    q = torch.zeros(5, 9, dtype=F64)
    q[:, listed] = x[0]
    truth = robot.fk(q, pts)
    amounts = torch.full((1, 9), 0.05, dtype=F64)
    inf = torch.full((1, 9), torch.inf, dtype=F64)
    for chain, good in ((true_order, True), (torch.arange(9).view(1, 9), False)):
        model = poe.Model(start, poe.at_start(raw, chain), amounts, -inf, inf, chain)
        miss = float(dq.dist(model.fk_at(x)[0], truth).max())
        assert (miss < 1e-9) if good else (miss > 1e-2), miss
    if order == list(range(9))[::-1]:  # S and the reversed hypothesis give the true order
        assert torch.equal(chain_orders(S)[0, 1], true_order[0])


def test_the_moves_of_a_100_joint_chain_as_at_the_start_stay_unit_in_either_order_and_give_its_fk():
    """snake100's end effector, its joints moved by 0.05 from the base out: in the chain's
    order poe.at_start reproduces pytorch-kinematics' FK within 1e-9 at random offsets up to
    0.1 rad; taken from the tip (the rival hypothesis, each screw conjugated by all those
    found before it), every screw stays a unit dual quaternion within 1e-9, where the
    rounding compounded along the chain used to overflow to NaN."""
    robot = registry.load("snake100")
    pts, m = [robot.end_link], 100
    q = torch.zeros(1, m, dtype=F64)
    start = robot.fk(q, pts)
    raw = dq.identity((1, 1, m), F64)
    for j in range(m):
        before = robot.fk(q, pts)
        q[0, j] += 0.05
        raw[:, :, j] = dq.mul(dq.conj(before), robot.fk(q, pts))
    amounts = torch.full((1, m), 0.05, dtype=F64)
    inf = torch.full((1, m), torch.inf, dtype=F64)
    chain = torch.arange(m).view(1, m)
    x = 0.2 * torch.rand(1, 3, m, generator=torch.Generator().manual_seed(2), dtype=F64) - 0.1
    model = poe.Model(start, poe.at_start(raw, chain), amounts, -inf, inf, chain)
    assert float(dq.dist(model.fk_at(x)[0], robot.fk(x[0], pts)).max()) < 1e-9
    rival = poe.at_start(raw, chain.flip(-1))
    r, d = dq.split(rival)
    assert torch.isfinite(rival).all()
    assert float((r.norm(dim=-1) - 1).abs().max()) < 1e-9 and float((r * d).sum(-1).abs().max()) < 1e-9


def test_unit_puts_a_drifted_dual_quaternion_back_and_leaves_a_unit_one_bit_for_bit():
    g = torch.Generator().manual_seed(4)
    unit = dq.from_pose(torch.randn(5, 3, generator=g, dtype=F64),
                        dq.qnormalize(torch.randn(5, 4, generator=g, dtype=F64)))
    drifted = unit * (1 + 1e-6) + 1e-6 * torch.randn(5, 8, generator=g, dtype=F64)
    fixed = poe.unit(drifted, 1e-9)
    r, d = dq.split(fixed)
    assert torch.allclose(r.norm(dim=-1), torch.ones(5, dtype=F64), atol=1e-15)
    assert float((r * d).sum(-1).abs().max()) < 1e-15
    assert float(dq.dist(fixed, unit).max()) < 1e-5  # the same pose, near enough
    assert torch.equal(poe.unit(unit, 1e-9), unit)


@pytest.mark.slow  # 24 episodes; the chain's order from its moves, quicker: the test above
def test_screws_finds_a_chain_listed_from_its_tip_within_a_step_of_from_its_base():
    """kmf9, three points, 12 random targets: listed tip to base, the median steps are at
    most one above those listed base to tip, every target is reached, and no episode makes
    its moves anew (the reversed hypothesis predicts the first step and plans)."""
    robot = registry.load("kmf9")
    pts = ["link_3", "link_6", "link_9"]
    g = torch.Generator().manual_seed(5)
    q_t = 2 * torch.rand(12, 9, generator=g, dtype=F64) - 1
    medians = []
    for enabled in (list(range(9)), list(range(9))[::-1]):
        ep = episode.Episodes(robot=robot, points=pts, q0=torch.zeros(12, 9, dtype=F64), targets=robot.fk(q_t, pts),
                              seeds=list(range(12)), budget=80, enabled=enabled)
        ctrl = controllers.make("screws")
        res = episode.run(ep, ctrl)
        assert res.success.all()
        assert (ctrl.reidentified == 0).all() and not ctrl.local.any()
        medians.append(float(res.steps.double().median()))
    assert medians[1] <= medians[0] + 1, medians


def test_reorderings_change_one_run_of_equals_in_every_order_or_by_neighbour_swaps():
    """Runs of equal counts: one of 3 gives its 5 other orders, one longer than PERMUTED
    its neighbour swaps; a lone actuator gives none; each candidate is a permutation that
    differs from the order inside one run only."""
    order = torch.tensor([5, 2, 7, 0, 1, 3, 4, 6, 8, 9])
    count = torch.tensor([3, 3, 3, 2, 1, 1, 1, 1, 1, 1])  # runs: 3, 1, PERMUTED + 2
    assert PERMUTED == 4
    out = reorderings(order, count)
    assert len(out) == 5 + 5
    runs = [(0, 3), (3, 4), (4, 10)]
    for o in out:
        assert sorted(o.tolist()) == sorted(order.tolist()) and not torch.equal(o, order)
        changed = [r for r in runs if not torch.equal(o[r[0]:r[1]], order[r[0]:r[1]])]
        assert len(changed) == 1 and changed[0] != (3, 4)
    assert len(reorderings(order[:2], torch.tensor([2, 1]))) == 0


@pytest.mark.slow  # 30 steps of searches; the orders searched and the true one's fit, quicker: the tests above
def test_screws_finds_a_shuffled_chain_from_its_own_steps():
    """kmf9, three points, listed in a shuffled order (so that neither hypothesis, as listed
    or reversed, is the chain's): within 30 steps every episode plans on the chain's true
    order (the actuators by listing index from the base), found by its search, and reaches
    its target without new moves."""
    robot = registry.load("kmf9")
    pts = ["link_3", "link_6", "link_9"]
    enabled = [4, 0, 6, 5, 7, 2, 8, 3, 1]
    true_order = torch.tensor(enabled).argsort()
    g = torch.Generator().manual_seed(5)
    q_t = 2 * torch.rand(4, 9, generator=g, dtype=F64) - 1
    ep = episode.Episodes(robot=robot, points=pts, q0=torch.zeros(4, 9, dtype=F64), targets=robot.fk(q_t, pts),
                          seeds=list(range(4)), budget=30, enabled=enabled)
    ctrl = controllers.make("screws")
    res = episode.run(ep, ctrl)
    assert res.success.all(), res.steps
    held = ctrl.orders[torch.arange(4), ctrl.hyp]
    assert all(torch.equal(h, true_order) for h in held), held
    assert (ctrl.reidentified == 0).all() and not ctrl.local.any()


@pytest.mark.slow  # eleven plans; moves made anew where the model mispredicts: the robot changed above
def test_a_coupled_robot_that_is_no_chain_of_screws_is_moved_anew_and_reached():
    """kmf9 with joint_5 = joint_4 and joint_8 = joint_7 (mimic couplings: seven actuators, two
    of which turn two joints each, no screw): the model of the moves mispredicts, most episodes
    make their moves anew, and every target is reached within the budget."""
    text = registry.resolve("kmf9").read_text()
    for follower, leader in (("joint_5", "joint_4"), ("joint_8", "joint_7")):
        head = f'<joint name="{follower}" type="revolute">'
        assert head in text
        text = text.replace(head, head + f'<mimic joint="{leader}" multiplier="1.0" offset="0.0"/>')
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "kmf9mimic.urdf"
        path.write_text(text)
        robot = Robot(path)
    assert robot.n_joints == 7
    pts = ["link_3", "link_6", "link_9"]
    g = torch.Generator().manual_seed(6)
    q_t = 2 * torch.rand(10, 7, generator=g, dtype=F64) - 1
    ep = episode.Episodes(robot=robot, points=pts, q0=torch.zeros(10, 7, dtype=F64), targets=robot.fk(q_t, pts),
                          seeds=list(range(10)), budget=150)
    ctrl = controllers.make("screws")
    res = episode.run(ep, ctrl)
    assert res.success.all()
    assert int((ctrl.reidentified > 0).sum()) >= 6, ctrl.reidentified  # 7 of 10 here; one to spare

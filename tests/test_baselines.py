"""The baselines: the oracles (inverse kinematics; the true Jacobian) and Broyden (estimated Jacobian)."""

import numpy as np
import pytest
import torch

from kmfbench import controllers, dq, episode
from kmfbench.robots import registry

from .reference import paper_target

F64 = torch.float64
ROBOTS = ["kmf9", "planar2", "snake20", "panda", "ur5", "iiwa14"]


def random_configs(robot, B, seed, spread=1.0):
    g = torch.Generator().manual_seed(seed)
    lo = torch.clamp(torch.full((robot.n_joints,), -spread, dtype=F64), min=robot.lower)
    hi = torch.clamp(torch.full((robot.n_joints,), spread, dtype=F64), max=robot.upper)
    mid = robot.clamp(torch.zeros(robot.n_joints, dtype=F64))
    lo, hi = torch.minimum(lo, mid), torch.maximum(hi, mid)
    return lo + (hi - lo) * torch.rand(B, robot.n_joints, generator=g, dtype=F64)


def episodes_between(robot, q0, q_target, points, budget=60, **kw):
    B = q0.shape[0]
    return episode.Episodes(robot=robot, points=points, q0=q0, targets=robot.fk(q_target, points),
                            seeds=list(range(B)), budget=budget, **kw)


@pytest.mark.parametrize("name", ROBOTS)
def test_oracle_servo_step_reduces_the_error_from_random_starts_and_reaches(name):
    robot = registry.load(name)
    q0 = random_configs(robot, 16, seed=1)
    # a nearby target: each joint within 0.4 rad of the start
    dq_ = 0.4 * (2 * torch.rand(16, robot.n_joints, generator=torch.Generator().manual_seed(2), dtype=F64) - 1)
    q_t = robot.clamp(q0 + dq_)
    pts = [robot.end_link]
    ep = episodes_between(robot, q0, q_t, pts, budget=1)
    res = episode.run(ep, controllers.make("oracle-servo"))
    d0, d1 = res.trace_dist[:, 0, 0], res.trace_dist[:, 1, 0]
    moved = ~torch.isnan(d1)
    assert moved.any()
    assert (d1[moved] < d0[moved]).all()  # one step lowers the DQdist of every episode
    full = episode.run(episodes_between(robot, q0, q_t, pts, budget=40), controllers.make("oracle-servo"))
    assert full.success.float().mean() >= 0.9  # every one of 16 here, on each robot
    assert float(full.steps[full.success].float().median()) <= 4  # 3 at most here (snake20); one to spare


@pytest.mark.parametrize("name", ["kmf9", "panda"])
def test_broyden_initial_estimate_matches_the_true_jacobian(name):
    robot = registry.load(name)
    q0 = robot.clamp(random_configs(robot, 4, seed=3))
    pts = [robot.end_link, robot.link_names[len(robot.link_names) // 2]]
    probe = 1e-3
    ep = episodes_between(robot, q0, robot.clamp(q0 + 0.5), pts, budget=robot.n_joints)
    ctrl = controllers.make("broyden", {"probe": probe})
    episode.run(ep, ctrl)
    # column j was measured after probes 1..j-1 had moved the robot: compare column by column
    q = q0.clone()
    for j in range(robot.n_joints):
        J = robot.jacobian(q, pts).flatten(1, 2)  # (B, 6n, m)
        err = (ctrl.J[:, :, j] - J[:, :, j]).abs().max()
        scale = J[:, :, j].abs().max()
        assert err <= 2 * probe * max(1.0, float(scale)), (j, float(err))
        q[:, j] += probe


def test_broyden_reaches():
    robot = registry.load("kmf9")
    q0 = torch.zeros(8, 9, dtype=F64)
    q_t = random_configs(robot, 8, seed=4, spread=0.6)
    res = episode.run(episodes_between(robot, q0, q_t, ["link_3", "link_6", "link_9"], budget=150),
                      controllers.make("broyden"))
    assert int(res.success.sum()) >= 7, res.success  # 8 of 8 here; one to spare


def test_a_stale_model_misleads_the_oracle_and_kmf_needs_no_model():
    """After 5 steps kmf9's link 5 doubles and joint 4 gains a 0.3 rad offset; the oracle
    keeps the original model."""
    robot = registry.load("kmf9")
    changed = robot.modified(scale={"link_5": 2.0}, offset={"joint_4": 0.3})
    B = 8
    q0 = torch.zeros(B, 9, dtype=F64)
    q_t = random_configs(robot, B, seed=5, spread=0.8)
    pts = ["link_3", "link_6", "link_9"]
    # the targets are poses the changed robot can reach
    targets = changed.fk(q_t, pts)

    def run(name, params=None, stale=True):
        ep = episode.Episodes(robot=robot, points=pts, q0=q0, targets=targets, seeds=list(range(B)),
                              budget=150, change=episode.Change(step=5, robot=changed),
                              model_robot=robot if stale else changed)
        return episode.run(ep, controllers.make(name, params))

    # the counts on the machine the tests were tuned on: 8, 1, 8 and 8 of 8 (each bound with one
    # episode to spare; the one the stale model reaches gets there before the change)
    model_fb = run("oracle-servo", {"feedback": "model"})
    true_model = run("oracle-servo", {"feedback": "model"}, stale=False)
    assert int(true_model.success.sum()) >= 7, true_model.success
    assert int(model_fb.success.sum()) <= 2, model_fb.success  # it believes its model and misses
    camera_fb = run("oracle-servo")
    assert int(camera_fb.success.sum()) >= 7, camera_fb.success  # with camera feedback a wrong Jacobian only slows it
    kmf = run("kmf")
    assert int(kmf.success.sum()) >= 7, kmf.success
    assert controllers.make("kmf").needs_model is False and controllers.make("broyden").needs_model is False


@pytest.mark.parametrize("name", sorted(controllers.PRESETS))
def test_joint_limits_are_never_exceeded(name):
    robot = registry.load("panda")
    B = 6
    q0 = robot.clamp(torch.zeros(B, 7, dtype=F64))
    # targets near the limits of joints 4 and 6, so that controllers push against them
    q_t = q0.clone()
    q_t[:, 3], q_t[:, 5] = -0.1, 0.05
    q_t[:, 0] = torch.linspace(-1, 1, B, dtype=F64)
    ep = episodes_between(robot, q0, q_t, ["link_4", "tool"], budget=60)
    res = episode.run(ep, controllers.make(name, {"max_action": 0.5}))
    q = res.trace_q[~res.trace_q.isnan().any(-1)]
    assert (q >= robot.lower - 1e-12).all() and (q <= robot.upper + 1e-12).all()


def test_oracle_lower_bound_on_the_paper_target():
    """With the true Jacobian the paper's 2-DoF target takes a handful of steps."""
    robot = registry.load("kmf9")
    target = paper_target()
    ep = episode.Episodes(robot=robot, points=["link_9"], q0=torch.zeros(1, 9, dtype=F64),
                          targets=target.view(1, 1, 8), seeds=[0], enabled=[7, 8], budget=50)
    res = episode.run(ep, controllers.make("oracle"))
    assert bool(res.success[0]) and int(res.steps[0]) <= 10
    assert np.isfinite(res.final_pos_mm.numpy()).all()


@pytest.mark.parametrize("name", ROBOTS)
def test_the_planning_oracle_reaches_every_random_target_in_the_fewest_joint_steps(name):
    """Random targets for the end effector and a point midway: inverse kinematics then
    straight joint-space steps; the steps are those the solution's largest joint move needs."""
    robot = registry.load(name)
    q_t = random_configs(robot, 24, seed=7)
    q0 = robot.clamp(torch.zeros(24, robot.n_joints, dtype=F64))
    pts = [robot.link_names[len(robot.link_names) // 2], robot.end_link]
    ctrl = controllers.make("oracle")
    res = episode.run(episodes_between(robot, q0, q_t, pts, budget=60), ctrl)
    assert bool(res.success.all()), res.final_dist[~res.success]
    exact = ctrl.ik_error < 1e-6
    assert exact.float().mean() >= 0.9 and bool((ctrl.ik_error < 0.03).all())
    # the model's FK at an exact solution gives the targets
    assert bool((dq.dist(robot.fk(ctrl.goal, pts), robot.fk(q_t, pts))[exact] < 1e-5).all())
    need = torch.ceil((ctrl.goal - q0).abs().amax(-1) / 0.2 - 1e-9).clamp(min=1).long()
    assert bool((res.steps[exact] <= need[exact]).all())
    # mostly within sigma only on arrival: 20 of 23 at the fewest here (snake20)
    assert (res.steps[exact] == need[exact]).float().mean() >= 0.8


def test_positions_first_steps_the_servo_by_the_translation_rows_of_the_jacobian_alone():
    """In the positions-first phase the servo's first step is the damped least-squares step of
    the translation rows alone toward the targets' positions, computed here from the model."""
    from kmfbench.controllers.dls import dls_step

    robot = registry.load("kmf9")
    points = ["link_3", "link_6", "link_9"]
    q0 = random_configs(robot, 6, seed=5)
    q_t = random_configs(robot, 6, seed=6)
    ep = episodes_between(robot, q0, q_t, points, budget=1)
    res = episode.run(ep, controllers.make("oracle-servo", {"position_first": 1e-6}))
    step = res.trace_q[:, 1] - res.trace_q[:, 0]
    J = robot.jacobian(q0, points)[:, :, :3]  # (B, n, 3, m): the translation rows
    start, goal = robot.fk(q0, points), robot.fk(q_t, points)
    toward = dq.from_pose(dq.translation(goal), start[..., :4])  # the positions, the rotations kept
    e = dq.twist(start, dq.step_toward(start, toward, 0.15))[..., :3]
    expect = dls_step(J.flatten(1, 2), e.flatten(1), 0.2, 0.2)
    assert torch.allclose(step, expect, atol=1e-10)
    # and without the phase the rotations move it
    full = episode.run(ep, controllers.make("oracle-servo")).trace_q[:, 1] - res.trace_q[:, 0]
    assert (full - expect).abs().max() > 1e-3


def test_an_episode_that_ended_before_the_robot_changed_keeps_its_final_errors():
    """kmf9 changes (link 5 doubled, joint 4 offset by 0.3 rad) at step 6; episode 0 starts at
    its target and ends at step 0, episode 1 reaches a near target with the oracle within a few
    steps, episode 2 (a target out of reach) runs on past the change. Each one's final errors are those of the poses
    where it ended (its trace at its last step), not of the changed robot's after the batch."""
    robot = registry.load("kmf9")
    changed = robot.modified(scale={"link_5": 2.0}, offset={"joint_4": 0.3})
    pts = ["link_3", "link_6", "link_9"]
    q0 = torch.zeros(3, 9, dtype=F64)
    q_t = torch.zeros(3, 9, dtype=F64)
    q_t[1, 7], q_t[2] = 0.2, 0.6
    targets = robot.fk(q_t, pts)
    far = dq.from_pose(dq.translation(targets[2]) + torch.tensor([2.0, 0.0, 0.0], dtype=F64), targets[2, :, :4])
    targets[2] = far  # 2 m beyond reach: it runs to the budget, past the change
    ep = episode.Episodes(robot=robot, points=pts, q0=q0, targets=targets, seeds=[0, 1, 2], budget=12,
                          change=episode.Change(step=6, robot=changed))
    res = episode.run(ep, controllers.make("oracle"))
    assert int(res.steps[0]) == 0 and int(res.steps[1]) < 6 and bool(res.success[1]) and int(res.steps[2]) == 12
    for b in range(3):
        t = int(res.steps[b])
        assert torch.equal(res.final_dist[b], res.trace_dist[b, t])
        assert torch.equal(res.final_pos_mm[b], res.trace_pos_mm[b, t])
    assert float(res.final_dist[0].max()) == 0.0 and float(res.final_dist[1].max()) < ep.sigma
    # the changed robot at episode 1's final joints is farther: what the batch's end would have said
    assert float(dq.dist(changed.fk(res.trace_q[1:2, int(res.steps[1])], pts), targets[1:2]).max()) > ep.sigma

"""The worlds (kmfbench.worlds): the nuisances of real hardware against hand-computed motions,
controllers under them, the continuum robot, the physics world against the kinematic one,
batch invariance of every preset, and bad study values."""

import dataclasses
import math
import textwrap

import numpy as np
import pytest
import torch

from kmfbench import controllers, dq, episode, seeding, worlds
from kmfbench.checks import TOLERANCE, rows
from kmfbench.errors import KmfbenchError
from kmfbench.robots import registry
from kmfbench.robots.continuum import ContinuumRobot
from kmfbench.worlds.mujoco_sim import ArmSim

from .clirun import cli

F64 = torch.float64
KMF9_POINTS = ["link_3", "link_6", "link_9"]
TDCR_POINTS = ["seg_1", "seg_2", "seg_3"]
PANDA_POINTS = ["link_4", "tool"]
PANDA_HOME = [0.0, 0.0, 0.0, -1.571, 0.0, 1.571, 0.0]


@pytest.fixture(scope="module", autouse=True)
def one_thread():
    """One torch thread, as a study's shard runs (these batches are too small to share)."""
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(threads)


def kmf9_episodes(B, seeds=None, q0=None, q_targets=None, budget=150, **kw):
    robot = registry.load("kmf9")
    q0 = torch.zeros(B, 9, dtype=F64) if q0 is None else q0
    q_targets = q0 if q_targets is None else q_targets
    return episode.Episodes(robot=robot, points=KMF9_POINTS, q0=q0, targets=robot.fk(q_targets, KMF9_POINTS),
                            seeds=list(range(B)) if seeds is None else seeds, budget=budget, **kw)


def everyone(B):
    return torch.ones(B, dtype=torch.bool)


def same(a, b, atol=1e-15):
    """Equal up to rounding (a told increment is a difference of commanded positions)."""
    torch.testing.assert_close(a, b, rtol=0, atol=atol)


def factors(world, B, m, delta=0.01):
    """(B, m) each actuator's motion per unit of command, one actuator at a time (so that a
    shuffle, if any, does not mix them), from where the world stands."""
    out = torch.zeros(B, m, dtype=F64)
    for i in range(m):
        cmd = torch.zeros(B, m, dtype=F64)
        cmd[:, i] = delta
        before = world.state().clone()
        told = world.actuate(cmd, everyone(B))
        same(told, cmd)  # far from the limits: told the command as given
        moved = world.state() - before
        out[:, i] = moved.sum(-1) / delta  # one joint moved (checked by the shuffle test)
    return out


def camera_of(world):
    """(B, 8) the rigid transform C with observed = C * true, checked to be one per episode."""
    obs, true = world.observe(), world.poses()
    C = dq.mul(obs, dq.conj(true))  # (B, n, 8), the same for every point
    C = C * torch.sign(C[..., :1])  # a dual quaternion and its negative are one transform
    assert (C - C[:, :1]).abs().max() < 1e-12
    return C[:, 0]


def permutation_of(world, B, m, delta=0.01):
    """(B, m) the world's joint that the controller's actuator i moves."""
    perm = torch.full((B, m), -1, dtype=torch.long)
    for i in range(m):
        cmd = torch.zeros(B, m, dtype=F64)
        cmd[:, i] = delta
        before = world.state().clone()
        told = world.actuate(cmd, everyone(B))
        same(told, cmd)  # told in the controller's order
        moved = (world.state() - before).abs() > 1e-12
        assert (moved.sum(-1) == 1).all()  # exactly one joint moved
        perm[:, i] = moved.long().argmax(-1)
    return perm


# ------------------------------------------------------------------------------ nuisances


def test_gain_error_is_a_fixed_factor_per_episode_and_actuator_within_its_range():
    G = 0.2
    ep = kmf9_episodes(4, seeds=[3, 8, 21, 40], gain_error=G)
    world = worlds.build(ep)
    f = factors(world, 4, 9)
    assert ((f >= 1 - G) & (f <= 1 + G)).all()
    assert f.min() < 1 - G / 2 and f.max() > 1 + G / 2  # spread over the range, not near 1
    assert len({round(x, 12) for x in f.flatten().tolist()}) == 36  # across episodes and actuators
    torch.testing.assert_close(factors(world, 4, 9), f, rtol=0, atol=1e-12)  # fixed over the steps
    torch.testing.assert_close(factors(worlds.build(ep), 4, 9), f, rtol=0, atol=0)  # seeded
    # an episode's factors are its own (its seed's), in whatever batch it is
    torch.testing.assert_close(factors(worlds.build(rows(ep, [2, 0])), 2, 9), f[[2, 0]], rtol=0, atol=0)
    assert not torch.allclose(factors(worlds.build(kmf9_episodes(4, seeds=[4, 9, 22, 41], gain_error=G)), 4, 9), f)


def test_the_controller_is_told_the_clamped_command_not_the_motion():
    robot = registry.load("kmf9")
    q0 = torch.zeros(2, 9, dtype=F64)
    q0[:, 2] = float(robot.upper[2]) - 0.005  # joint 3 5 mrad below its upper limit
    world = worlds.build(kmf9_episodes(2, q0=q0, gain_error=0.3))
    cmd = torch.zeros(2, 9, dtype=F64)
    cmd[:, 2], cmd[:, 5] = 0.02, -0.03
    before = world.state().clone()
    told = world.actuate(cmd, everyone(2))
    expected = cmd.clone()
    expected[:, 2] = 0.005  # clamped at the limit
    torch.testing.assert_close(told, expected, rtol=0, atol=1e-12)
    moved = world.state() - before
    g = factors(worlds.build(kmf9_episodes(2, gain_error=0.3)), 2, 9)  # the same episodes' gains
    assert (g[:, 5] - 1).abs().min() > 1e-3
    same(moved[:, 5], g[:, 5] * cmd[:, 5], atol=1e-12)  # the motion, not the command
    same(moved[:, 2], torch.clamp(g[:, 2] * 0.005, max=0.005), atol=1e-12)  # the joint stops at its limit
    again = world.actuate(cmd, everyone(2))  # at the limit now: nothing more to tell on joint 3
    assert torch.equal(again[:, 2], torch.zeros(2, dtype=F64))
    # an inactive episode is told nothing and does not move
    before = world.state().clone()
    told = world.actuate(cmd, torch.tensor([False, True]))
    assert torch.equal(told[0], torch.zeros(9, dtype=F64)) and torch.equal(world.state()[0], before[0])


def test_backlash_loses_half_the_play_first_then_all_of_it_at_each_reversal():
    D, a = 0.01, 0.03
    world = worlds.build(kmf9_episodes(2, backlash=D))
    # by hand: the play starts centred (D / 2 either way); a move first takes up the play on
    # its side, so +a moves a - D/2, +a moves a, the reversal -a crosses all of D: -(a - D), then -a
    expected = [a - D / 2, a, -(a - D), -a]
    for sign, want in zip([1, 1, -1, -1], expected):
        cmd = torch.zeros(2, 9, dtype=F64)
        cmd[:, 4] = sign * a
        before = world.state().clone()
        told = world.actuate(cmd, everyone(2))
        same(told, cmd)  # the command, not the motion
        moved = world.state() - before
        torch.testing.assert_close(moved[:, 4], torch.full((2,), want, dtype=F64), rtol=0, atol=1e-12)
        assert torch.equal(moved[:, [0, 1, 2, 3, 5, 6, 7, 8]], torch.zeros(2, 8, dtype=F64))
    # a move smaller than the play moves nothing after a reversal
    cmd = torch.zeros(2, 9, dtype=F64)
    cmd[:, 4] = 0.8 * D
    before = world.state().clone()
    world.actuate(cmd, everyone(2))
    assert torch.equal(world.state(), before)


def test_actuation_noise_is_relative_and_seeded():
    N = 0.1
    ep = kmf9_episodes(4, actuation_noise=N)
    world = worlds.build(ep)
    ratios, B = [], 4
    for _ in range(10):
        cmd = torch.full((B, 9), 0.01, dtype=F64)
        cmd[:, 0] = 0.0  # no command: no motion (the noise is relative)
        before = world.state().clone()
        same(world.actuate(cmd, everyone(B)), cmd)
        moved = world.state() - before
        assert torch.equal(moved[:, 0], torch.zeros(B, dtype=F64))
        ratios.append(moved[:, 1:] / cmd[:, 1:])
    r = torch.stack(ratios)  # (10, B, 8)
    e = (r - 1).flatten()
    assert abs(float(e.mean())) < 3 * N / math.sqrt(len(e))  # unbiased
    assert 0.85 * N < float(e.std()) < 1.15 * N  # 320 draws: the std within 15 %
    assert (r[1:] != r[:1]).all()  # new draws every step
    world2 = worlds.build(ep)
    for t in range(10):
        cmd = torch.full((B, 9), 0.01, dtype=F64)
        cmd[:, 0] = 0.0
        before = world2.state().clone()
        world2.actuate(cmd, everyone(B))
        assert torch.equal((world2.state() - before)[:, 1:] / cmd[:, 1:], r[t])


def test_tracking_noise_is_on_the_observation_only():
    ep = kmf9_episodes(6, q0=0.3 * torch.ones(6, 9, dtype=F64), noise_mm=2.0)
    world = worlds.build(ep)
    true = registry.load("kmf9").fk(ep.q0, KMF9_POINTS)
    torch.testing.assert_close(world.poses(), true, rtol=0, atol=1e-12)
    err = []
    for _ in range(5):
        err.append(dq.translation(world.observe()) - dq.translation(world.poses()))
        world.actuate(torch.zeros(6, 9, dtype=F64), everyone(6))
    e = torch.stack(err) * 1000  # mm, (5, 6, 3 points, 3 axes)
    assert 1.7 < float(e.std()) < 2.3 and abs(float(e.mean())) < 0.4
    rot = dq.qmul(world.observe()[..., :4], dq.qconj(world.poses()[..., :4]))
    assert (rot[..., 1:].abs().max()) < 1e-12  # noise_deg 0: the rotations are exact


def test_a_random_camera_is_one_rigid_transform_per_episode_for_poses_and_targets():
    robot = registry.load("kmf9")
    q_t = 0.5 * torch.ones(3, 9, dtype=F64)
    ep = kmf9_episodes(3, seeds=[1, 2, 3], q_targets=q_t, camera="random")
    world = worlds.build(ep)
    targets = robot.fk(q_t, KMF9_POINTS)
    C = camera_of(world)
    assert (dq.translation(world.observe()) - dq.translation(world.poses())).norm(dim=-1).min() > 0.05
    assert dq.dist(C[0], C[1]) > 0.1 and dq.dist(C[1], C[2]) > 0.1  # one frame per episode
    torch.testing.assert_close(dq.mul(C[:, None], dq.conj(C[:, None]))[..., 0], torch.ones(3, 1, dtype=F64))
    for _ in range(3):
        seen = world.targets(targets)
        torch.testing.assert_close(dq.dist(seen, dq.mul(C[:, None], targets)), torch.zeros(3, 3, dtype=F64),
                                   rtol=0, atol=1e-7)
        # what the controller measures to the target is the world frame's DQdist
        torch.testing.assert_close(dq.dist(world.observe(), seen), dq.dist(world.poses(), targets),
                                   rtol=0, atol=1e-12)
        torch.testing.assert_close(camera_of(world), C, rtol=0, atol=1e-12)  # fixed over the episode
        world.actuate(0.1 * torch.ones(3, 9, dtype=F64), everyone(3))
    torch.testing.assert_close(camera_of(worlds.build(ep)), C, rtol=0, atol=0)  # seeded
    # the true poses are the kinematic world's: the camera changes what is seen only
    torch.testing.assert_close(world.poses(), robot.fk(world.state(), KMF9_POINTS), rtol=0, atol=1e-12)


def test_shuffled_actuators_are_a_seeded_permutation_per_episode():
    ep = kmf9_episodes(4, seeds=[5, 6, 7, 8], actuators="shuffled")
    perm = permutation_of(worlds.build(ep), 4, 9)
    for b in range(4):
        assert sorted(perm[b].tolist()) == list(range(9))
    assert len({tuple(p) for p in perm.tolist()}) == 4 and (perm != torch.arange(9)).any(-1).all()
    assert torch.equal(permutation_of(worlds.build(ep), 4, 9), perm)
    assert torch.equal(permutation_of(worlds.build(rows(ep, [3, 1])), 2, 9), perm[[3, 1]])
    # what the simulator would hand over as S follows the shuffle
    S = worlds.build(ep).structure()
    S0 = episode.structure(ep.robot, KMF9_POINTS, list(range(9)))
    assert torch.equal(S, S0[None].expand(4, -1, -1).gather(2, perm[:, None].expand(4, 3, 9)))


def test_calibrated_worlds_have_no_camera_and_no_shuffle_but_the_same_actuation_errors():
    ep = kmf9_episodes(3, seeds=[1, 2, 3], camera="random", actuators="shuffled", gain_error=0.2)
    cal = worlds.build(ep, calibrated=True)
    torch.testing.assert_close(cal.observe(), cal.poses(), rtol=0, atol=0)
    torch.testing.assert_close(cal.targets(ep.targets), ep.targets, rtol=0, atol=0)
    f = factors(cal, 3, 9)
    assert torch.equal(permutation_of(worlds.build(ep, calibrated=True), 3, 9), torch.arange(9).expand(3, 9))
    # the uncalibrated world: the same factors, per world joint
    raw = worlds.build(ep)
    perm = permutation_of(worlds.build(ep), 3, 9)
    g = factors(raw, 3, 9)  # per controller actuator i, i.e. per world joint perm[i]
    torch.testing.assert_close(g, f.gather(1, perm), rtol=0, atol=1e-12)


def test_every_nuisance_draws_from_the_episodes_seed_not_the_controllers():
    seeds = [3, 8, 13]
    kw = dict(camera="random", actuators="shuffled", gain_error=0.2)
    plant = kmf9_episodes(3, seeds=seeds, **kw)
    theirs = kmf9_episodes(3, seeds=[seeding.controller_seed(s) for s in seeds], **kw)
    # the controller's streams (derived from controller_seed) would give these worlds
    C, C2 = camera_of(worlds.build(plant)), camera_of(worlds.build(theirs))
    assert (dq.dist(C, C2) > 1e-3).all()
    p, p2 = permutation_of(worlds.build(plant), 3, 9), permutation_of(worlds.build(theirs), 3, 9)
    assert (p != p2).any(-1).all()
    f, f2 = factors(worlds.build(plant), 3, 9), factors(worlds.build(theirs), 3, 9)
    assert ((f - f2).abs() > 1e-6).all()
    # and a controller's generator of the same labels draws none of the plant's values
    ctx = controllers.base.Context(n_actuators=9, n_points=3, budget=10,
                                   streams=[seeding.controller_seed(s) for s in seeds])
    for b in range(3):
        drawn = 1 + 0.2 * (2 * torch.rand(9, generator=ctx.generator(b, "gain"), dtype=F64) - 1)
        assert ((drawn - f[b][p[b].argsort()]).abs() > 1e-6).all()  # f in the world's order
        assert not torch.equal(torch.randperm(9, generator=ctx.generator(b, "shuffle")), p[b])


# ----------------------------------------------------------------- kmf under each nuisance

#: each nuisance at a middle level: an uncalibrated transmission of +-20 %, 5 % relative noise,
#: 0.01 rad of play, 1 mm of tracking noise, a random camera, shuffled actuators
MIDDLE = {
    "gain_error": {"gain_error": 0.2},
    "actuation_noise": {"actuation_noise": 0.05},
    "backlash": {"backlash": 0.01},
    "tracking_noise": {"noise_mm": 1.0},
    "camera": {"camera": "random"},
    "shuffled": {"actuators": "shuffled"},
}
#: measured 8 of 8 under every one (at most 37 steps): one episode's margin
KMF_REACHED = 7


@pytest.mark.parametrize("nuisance", list(MIDDLE))
def test_kmf_reaches_under_each_nuisance(nuisance):
    g = torch.Generator().manual_seed(0)
    q_t = 2 * torch.rand(8, 9, generator=g, dtype=F64) - 1
    ep = kmf9_episodes(8, q_targets=q_t, **MIDDLE[nuisance])
    res = episode.run(ep, controllers.make("kmf"))
    assert int(res.success.sum()) >= KMF_REACHED, res.steps.tolist()


# ------------------------------------------------------------------------ continuum robot


def tdcr3_episodes(B, seed, budget=150, **kw):
    robot = registry.load("tdcr3")
    g = torch.Generator().manual_seed(seed)
    pulls = 0.7 * (2 * torch.rand(B, robot.n_joints, generator=g, dtype=F64) - 1)  # of each limit
    q_t = torch.where(pulls > 0, pulls * robot.upper, -pulls * robot.lower)
    return episode.Episodes(robot=robot, points=TDCR_POINTS, q0=torch.zeros(B, robot.n_joints, dtype=F64),
                            targets=robot.fk(q_t, TDCR_POINTS), seeds=list(range(B)), budget=budget,
                            sigma=0.01, **kw)


@pytest.mark.parametrize("name", ["oracle-servo", "kmf"])
def test_tdcr3_reaches_random_targets_with_its_three_segment_ends(name):
    ep = tdcr3_episodes(8, seed=1)
    res = episode.run(ep, controllers.make(name))
    assert bool(res.success.all()), res.steps.tolist()
    assert (res.final_dist < 0.01).all()
    # the kinematic world moved the actuators within their limits
    q = res.trace_q[~res.trace_q.isnan().any(-1)]
    assert (q <= ep.robot.upper + 1e-12).all() and (q >= ep.robot.lower - 1e-12).all()


# ------------------------------------------------------------------------ physics world


def panda_episodes(B, q_targets=None, budget=20, **settings):
    robot = registry.load("panda")
    home = robot.clamp(torch.tensor([PANDA_HOME], dtype=F64)).repeat(B, 1)
    q_t = home if q_targets is None else q_targets
    return episode.Episodes(robot=robot, points=PANDA_POINTS, q0=home, targets=robot.fk(q_t, PANDA_POINTS),
                            seeds=list(range(B)), budget=budget, world="physics", world_settings=settings)


def panda_commands(B, n, seed=5):
    g = torch.Generator().manual_seed(seed)
    return [0.3 * (2 * torch.rand(B, 7, generator=g, dtype=F64) - 1) for _ in range(n)]


def tool_position(world):
    return dq.translation(world.poses())[:, PANDA_POINTS.index("tool")]


def test_without_gravity_stiff_servos_settle_where_the_kinematic_world_is():
    ep = panda_episodes(3, gravity=0.0, kp=20000.0)
    phys = worlds.build(ep)
    kin = worlds.build(dataclasses.replace(ep, world="kinematic", world_settings={}))
    assert type(phys).__name__ == "PhysicsWorld" and type(kin).__name__ == "KinematicWorld"
    moved = 0.0
    for cmd in panda_commands(3, 3):
        start = dq.translation(phys.poses())
        told = phys.actuate(cmd, everyone(3))
        assert torch.equal(told, kin.actuate(cmd, everyone(3)))
        assert not phys.diverged().any()
        pos_p, pos_k = dq.translation(phys.poses()), dq.translation(kin.poses())
        assert (pos_p - pos_k).norm(dim=-1).max() < 1e-3
        assert (dq.dist(phys.poses(), kin.poses()) < 1e-3).all()
        moved = max(moved, float((pos_p - start).norm(dim=-1).max()))
    assert moved > 0.05  # the commands moved the arm by centimetres
    assert phys.model_kind == "nominal" and phys.units == ["rad"] * 7


def test_gravity_sags_the_tool_below_the_setpoints_fk_more_with_a_payload():
    robot = registry.load("panda")
    cmd = panda_commands(3, 1)[0]
    sag = {}
    for payload in (0.0, 3.0):
        ep = panda_episodes(3, payload=payload)
        world = worlds.build(ep)
        told = world.actuate(cmd, everyone(3))
        setpoints = robot.clamp(ep.q0 + cmd)
        torch.testing.assert_close(told, setpoints - ep.q0, rtol=0, atol=1e-12)
        nominal = robot.fk_matrices(setpoints, ["tool"])[:, 0, :3, 3]
        d = nominal - tool_position(world)
        assert (d[:, 2] > 0.9 * d.norm(dim=-1)).all()  # lower, mostly straight down
        sag[payload] = d[:, 2]
    assert (sag[0.0] > 2e-3).all() and (sag[3.0] > sag[0.0] + 3e-3).all()


def test_a_payload_picked_up_mid_episode_lowers_the_tool_after_that_step():
    cmds = [panda_commands(2, 1)[0]] + [torch.zeros(2, 7, dtype=F64)] * 3
    z = {}
    for label, settings in (("pickup", {"pickup": {"step": 2, "payload": 3.0}}), ("none", {})):
        world = worlds.build(panda_episodes(2, **settings))
        z[label] = []
        for cmd in cmds:
            world.actuate(cmd, everyone(2))
            z[label].append(tool_position(world)[:, 2])
    for t in range(2):  # up to the pickup the same
        torch.testing.assert_close(z["pickup"][t], z["none"][t], rtol=0, atol=0)
    assert (z["pickup"][2] < z["pickup"][1] - 3e-3).all()  # the command after it carries the payload
    assert ((z["none"][2] - z["none"][1]).abs() < 1e-4).all()  # without, it stays
    torch.testing.assert_close(z["pickup"][3], z["pickup"][2], rtol=0, atol=1e-4)


def damaged_panda(step, B=2, **settings):
    """Panda episodes whose link_5 (the forearm, 0.384 m from the elbow) grows by 20 % after
    ``step`` commands: the same change a kinematic-world task makes."""
    ep = panda_episodes(B, **settings)
    return dataclasses.replace(ep, change=episode.Change(step=step, robot=ep.robot.modified({"link_5": 1.2})))


def test_a_link_lengthened_mid_episode_settles_where_the_kinematic_world_puts_the_changed_arm():
    """Gravity 0, stiff servos: before and after the forearm grows the settled poses are the
    kinematic world's with the same change (within 1 mm), MuJoCo's own kinematics of its
    changed model agree, and the tool moves by the forearm's growth at the change itself."""
    ep = damaged_panda(2, B=3, gravity=0.0, kp=20000.0)
    phys = worlds.build(ep)
    kin = worlds.build(dataclasses.replace(ep, world="kinematic", world_settings={}))
    cmds = panda_commands(3, 4)
    for t, cmd in enumerate(cmds, start=1):
        before = tool_position(phys)
        q_before = phys.state().clone()
        told = phys.actuate(cmd if t != 2 else torch.zeros_like(cmd), everyone(3))
        kin.actuate(cmd if t != 2 else torch.zeros_like(cmd), everyone(3))
        assert not phys.diverged().any() and not told.isnan().any()
        assert (dq.translation(phys.poses()) - dq.translation(kin.poses())).norm(dim=-1).max() < 1e-3
        assert (dq.dist(phys.poses(), kin.poses()) < 1e-3).all()
        if t == 2:  # no command: the joints stay, the tool moves with the longer forearm
            assert (phys.state() - q_before).abs().max() < 1e-4
            assert ((tool_position(phys) - before).norm(dim=-1) > 0.05).all()
    mj = phys.sim.link_positions("tool")  # MuJoCo's kinematics of the changed model
    fk = ep.change.robot.fk_matrices(phys.state(), ["tool"])[:, 0, :3, 3].numpy()
    assert abs(mj - fk).max() < 1e-9
    intact = ArmSim(ep.robot, settings={"gravity": 0.0}).model.body("link_5").pos
    assert np.linalg.norm(intact) > 0.3
    np.testing.assert_allclose(phys.sim.model.body("link_5").pos, 1.2 * intact, rtol=0, atol=1e-12)


def test_a_link_lengthened_under_gravity_changes_the_sag_and_leaves_the_nominal_model_alone():
    """With gravity the changed arm settles again at the change (the tool drops, the joints
    move under the new load) and the references' nominal model stays the original robot."""
    cmds = [torch.zeros(2, 7, dtype=F64)] * 3
    tool, q = {}, {}
    for label, ep in (("damaged", damaged_panda(1)), ("intact", panda_episodes(2))):
        world = worlds.build(ep)
        tool[label], q[label] = [], []
        for cmd in cmds:
            world.actuate(cmd, everyone(2))
            tool[label].append(tool_position(world))
            q[label].append(world.state().clone())
        assert world.model().robot is ep.robot  # nominal: the robot as it was
    assert ((tool["damaged"][0] - tool["intact"][0]).norm(dim=-1) > 0.05).all()
    assert ((q["damaged"][0] - q["intact"][0]).abs().max() > 1e-5)  # a longer forearm sags more
    torch.testing.assert_close(q["damaged"][2], q["damaged"][1], rtol=0, atol=1e-4)  # at rest since


def test_a_damaged_arm_gives_an_episode_the_same_result_alone_and_in_a_batch():
    robot = registry.load("panda")
    home = robot.clamp(torch.tensor([PANDA_HOME], dtype=F64))
    g = torch.Generator().manual_seed(4)
    q_t = robot.clamp(home + 0.4 * (2 * torch.rand(3, 7, generator=g, dtype=F64) - 1))
    ep = panda_episodes(3, q_targets=q_t, budget=14)
    changed = ep.robot.modified({"link_5": 1.2})
    ep = dataclasses.replace(ep, change=episode.Change(step=3, robot=changed),
                             targets=changed.fk(q_t, PANDA_POINTS))
    batch = episode.run(rows(ep, [1, 2, 0]), controllers.make("kmf"))
    assert (batch.steps > 3).all()
    for i, b in enumerate([1, 2, 0]):
        alone = episode.run(rows(ep, [b]), controllers.make("kmf"))
        assert int(alone.steps[0]) == int(batch.steps[i]) and bool(alone.success[0]) == bool(batch.success[i])
        torch.testing.assert_close(alone.trace_q[0], batch.trace_q[i], rtol=0, atol=0, equal_nan=True)


def test_the_nominal_oracle_servos_on_from_its_solution_on_a_damaged_arm_on_soft_servos(monkeypatch):
    """The iiwa14's forearm (link_5_q, 0.4 m) 20 % longer from the start: the intact model's
    inverse kinematics leaves the three points outside sigma, and the joints on soft servos
    settle 1e-5 to 1e-4 rad from that solution. The oracle counts itself arrived within
    planner.ARRIVED and servos on the camera's poses to the targets; with an arrival test of
    1e-12 rad it never does, and 4 of these 6 episodes spend the budget."""
    from kmfbench.controllers import planner

    robot = registry.load("iiwa14")
    points = ["link_2", "link_5", "link_7"]
    q_t = robot.clamp(2 * torch.rand(6, 7, generator=torch.Generator().manual_seed(0), dtype=F64) - 1)
    changed = robot.modified({"link_5_q": 1.2})
    ep = episode.Episodes(robot=robot, points=points, q0=robot.clamp(torch.zeros(6, 7, dtype=F64)),
                          targets=changed.fk(q_t, points), seeds=list(range(6)), budget=30, sigma=0.01,
                          world="physics", world_settings={}, change=episode.Change(0, changed))
    res = episode.run(ep, controllers.make("oracle"))
    assert bool(res.success.all()) and int(res.steps.max()) <= 8, res.steps.tolist()
    monkeypatch.setattr(planner, "ARRIVED", 1e-12)
    exact = episode.run(ep, controllers.make("oracle"))
    assert int((~exact.success).sum()) == 4 and (exact.steps[~exact.success] == 30).all()


def test_the_physics_world_gives_an_episode_the_same_result_alone_and_in_a_batch():
    robot = registry.load("panda")
    home = robot.clamp(torch.tensor([PANDA_HOME], dtype=F64))
    g = torch.Generator().manual_seed(2)
    q_t = robot.clamp(home + 0.4 * (2 * torch.rand(3, 7, generator=g, dtype=F64) - 1))
    ep = panda_episodes(3, q_targets=q_t)
    batch = episode.run(rows(ep, [2, 0, 1]), controllers.make("kmf"))
    assert (batch.steps > 5).all()
    for i, b in enumerate([2, 0, 1]):
        alone = episode.run(rows(ep, [b]), controllers.make("kmf"))
        assert int(alone.steps[0]) == int(batch.steps[i]) and bool(alone.success[0]) == bool(batch.success[i])
        assert torch.equal(alone.trace_phase[0], batch.trace_phase[i])
        torch.testing.assert_close(alone.trace_q[0], batch.trace_q[i], rtol=0, atol=0, equal_nan=True)


def test_the_physics_world_refuses_continuum_robots_without_a_backbone_and_unknown_settings():
    ep = tdcr3_episodes(1, seed=0)
    bare = ContinuumRobot(ep.robot.path, spec=ep.robot.spec.model_copy(update={"backbone": None}))
    with pytest.raises(KmfbenchError, match="no backbone") as info:
        worlds.build(dataclasses.replace(ep, robot=bare, world="physics"))
    assert info.value.field == "world"
    with pytest.raises(KmfbenchError, match="unknown setting 'kpp' of world physics.*did you mean 'kp'") as info:
        worlds.build(panda_episodes(1, kpp=100.0))
    assert info.value.field == "kpp"
    with pytest.raises(KmfbenchError, match="greater than or equal to 1") as info:
        worlds.build(panda_episodes(1, kp=0.0))
    assert info.value.field == "kp"


# --------------------------------------------------------------- batch invariance


PRESETS = sorted(controllers.PRESETS)
#: screws plans with inverse kinematics at every control step (more than a second a step
#: here): its budget covers the 9 moves and the first planned step
BUDGET = {"screws": 10}
#: the slowest (seconds per episode: screws' plans, the oracle's inverse kinematics with the
#: continuum robot's autograd Jacobians) check one reaching episode, the others two
SLOW = {("screws", "tdcr3"), ("screws", "kmf9-nuisances"), ("oracle", "tdcr3"), ("screws", "panda-physics")}


def _invariance_episodes(world):
    """Episodes 0 and 1 reach (budget 20: on kmf9 kmf succeeds in one and runs out in the
    other), episode 2 starts at its target (it ends before the first step)."""
    if world == "tdcr3":
        ep = tdcr3_episodes(3, seed=2, budget=20)
    elif world == "panda-physics":  # gravity, a 1 kg payload, soft servos; its start is where it settles
        robot = registry.load("panda")
        home = robot.clamp(torch.tensor([PANDA_HOME], dtype=F64))
        g = torch.Generator().manual_seed(3)
        q_t = robot.clamp(home + 0.5 * (2 * torch.rand(3, 7, generator=g, dtype=F64) - 1))
        ep = panda_episodes(3, q_targets=q_t, budget=12, payload=1.0)
        targets = ep.targets.clone()
        targets[2] = worlds.build(rows(ep, [2])).poses()[0]
        return dataclasses.replace(ep, targets=targets)
    else:
        g = torch.Generator().manual_seed(1)
        q_t = 1.2 * torch.rand(3, 9, generator=g, dtype=F64) - 0.6
        ep = kmf9_episodes(3, seeds=[4, 7, 5], q_targets=q_t, budget=20, gain_error=0.1, backlash=0.005,
                           noise_mm=1.0, camera="random", actuators="shuffled")
    points = ep.points
    targets = ep.targets.clone()
    targets[2] = ep.robot.fk(ep.q0[2:], points)[0]
    return dataclasses.replace(ep, targets=targets)


@pytest.mark.parametrize("world", ["tdcr3", "kmf9-nuisances", "panda-physics"])
@pytest.mark.parametrize("name", [n if n == "kmf" else pytest.param(n, marks=pytest.mark.slow) for n in PRESETS])
def test_every_preset_is_batch_invariant(name, world):  # the fast loop: kmf on each world
    """Every preset on every world (the kinematic world: tests/test_contract.py): each
    episode's result alone is its result in a batch with the others, in another order."""
    ep = _invariance_episodes(world)
    ep = dataclasses.replace(ep, budget=BUDGET.get(name, ep.budget))
    order = [2, 0] if (name, world) in SLOW else [1, 2, 0]
    batch = episode.run(rows(ep, order), controllers.make(name))
    early = order.index(2)
    assert int(batch.steps[early]) == 0 and bool(batch.success[early])
    assert (batch.steps[[i for i, b in enumerate(order) if b != 2]] > 1).all()
    for i, b in enumerate(order):
        if b == 2:
            continue
        alone = episode.run(rows(ep, [b]), controllers.make(name))
        assert int(alone.steps[0]) == int(batch.steps[i]), (b, alone.steps, batch.steps)
        assert bool(alone.success[0]) == bool(batch.success[i])
        assert torch.equal(alone.phase_steps[0], batch.phase_steps[i])
        assert torch.equal(alone.trace_phase[0], batch.trace_phase[i])
        torch.testing.assert_close(alone.final_dist[0], batch.final_dist[i], rtol=0, atol=TOLERANCE)


# ------------------------------------------------------------------ bad study values


STUDY = textwrap.dedent("""\
    name: bad
    robots: [planar2]
    controllers: [{name: kmf}]
    tasks:
      - name: reach
        targets: {random: {count: 2}}
    """)


@pytest.mark.parametrize("extra, field, words", [
    ("actuation: {gain_error: 1.5}", "actuation.gain_error", "less than 1"),
    ("actuation: {gain_error: -0.1}", "actuation.gain_error", "greater than or equal to 0"),
    ("actuation: {backlash: .nan}", "actuation.backlash", "finite"),
    ("camera: sideways", "camera", "'world' or 'random'"),
    ("actuators: random", "actuators", "'listed' or 'shuffled'"),
    ("world: phyiscs", "world", "unknown world 'phyiscs' (known: kinematic, physics"),
    ("world: {name: physics, kp: 0}", "world.kp", "greater than or equal to 1"),
    ("world: {name: physics, payload: -1}", "world.payload", "greater than or equal to 0"),
    ("world: {name: physics, gravity: .nan}", "world.gravity", "finite"),
    ("world: {name: physics, kpp: 100}", "world.kpp", "unknown setting 'kpp' of world physics"),
    ("world: {name: physics, pickup: {step: 0, payload: 1}}", "world.pickup.step", "greater than or equal to 1"),
])
def test_bad_world_and_nuisance_values_exit_2_naming_the_file_and_field(tmp_path, extra, field, words):
    study = tmp_path / "bad.yaml"
    study.write_text(STUDY + extra + "\n")
    code, out, err = cli("validate", study)
    assert code == 2, out
    line = err.strip()
    assert "\n" not in line and "Traceback" not in line
    assert line.startswith(f"error: {study}: {field}: ") and words in line
    if "phyiscs" in extra:
        assert "did you mean 'physics'" in line


def test_good_world_and_nuisance_values_validate(tmp_path):
    study = tmp_path / "good.yaml"
    study.write_text(STUDY + "world: {name: physics, kp: 5000, payload: 1.0, pickup: {step: 3, payload: 2}}\n"
                     "actuation: {gain_error: 0.1, noise: 0.02, backlash: 0.005}\ncamera: random\n"
                     "actuators: shuffled\nnoise: {mm: 1}\n")
    code, out, err = cli("validate", study)
    assert code == 0, err
    assert "ok: 1 cells, 2 episodes" in out

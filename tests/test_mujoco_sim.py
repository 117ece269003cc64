"""The MuJoCo arm (kmfbench.worlds.mujoco_sim) against statics, friction and kinematics."""

import math
from pathlib import Path

import mujoco
import numpy as np
import pydantic
import pytest
import torch
import yaml

from kmfbench.errors import KmfbenchError
from kmfbench.robots import registry
from kmfbench.worlds.mujoco_sim import ArmSim, PhysicsSettings, settings_from

from .test_urdf_makers import IIWA14, reference_fk

HOME = np.array([0.0, 0.0, 0.0, -1.571, 0.0, 1.571, 0.0])
REACH = np.array([0.3, 0.9, -0.2, -1.2, 0.4, 1.9, 0.5])  # the Panda leaning forward


def _panda(**settings):
    return ArmSim(registry.resolve("panda"), settings=settings)


def _tool(q):
    robot = registry.load("panda")
    return robot.fk_matrices(torch.as_tensor(np.atleast_2d(q)), ["tool"])[:, 0, :3, 3].numpy()


def test_mujoco_kinematics_is_the_robots_fk():
    """The generated MJCF puts every end link where pytorch-kinematics does."""
    rng = np.random.default_rng(3)
    for name in ("panda", "iiwa14", "ur5", "snake20"):
        robot = registry.load(name)
        sim = ArmSim(robot.path, settings={"gravity": 0.0})
        q = robot.clamp(torch.tensor(rng.uniform(-1.5, 1.5, (3, robot.n_joints)))).numpy()
        sim.reset(q)
        ours = robot.fk_matrices(torch.tensor(sim.q), [robot.end_link])[:, 0, :3, 3].numpy()
        np.testing.assert_allclose(sim.link_positions(robot.end_link), ours, atol=1e-12)


def test_without_gravity_the_servos_reach_their_setpoints():
    rng = np.random.default_rng(0)
    robot = registry.load("panda")
    start = robot.clamp(torch.tensor(HOME + rng.uniform(-1, 1, (4, 7)))).numpy()
    goal = robot.clamp(torch.tensor(HOME + rng.uniform(-1, 1, (4, 7)))).numpy()
    sim = _panda(gravity=0.0, settle_speed=1e-6)
    sim.reset(start)
    q, diverged = sim.command(goal)
    assert not diverged.any() and sim.settled.all()
    assert np.abs(q - start).max() > 0.5  # it moved
    assert np.abs(q - goal).max() < 1e-5
    assert np.linalg.norm(_tool(q) - _tool(goal), axis=1).max() < 1e-3
    assert (sim.last_steps % sim.settings.check_every == 0).all() and (sim.last_steps <= sim.max_steps).all()


def _gravity_torque(q, payload):
    """dV/dq of the Panda's links (panda.physics.yaml) and a payload at the tool, from the
    robot's FK (no MuJoCo): the torque the servos must hold at rest, N m."""
    robot = registry.load("panda")
    with open(registry.SHIPPED_ROBOTS / "panda.physics.yaml") as f:
        links = yaml.safe_load(f)["links"]
    q = torch.tensor(q, requires_grad=True)
    T = robot.fk_matrices(q[None], [*links, "tool"])[0]
    V = payload * 9.81 * T[-1, 2, 3]
    for k, e in enumerate(links.values()):
        com = T[k, :3, :3] @ torch.tensor(e["com"], dtype=torch.float64) + T[k, :3, 3]
        V = V + e["mass"] * 9.81 * com[2]
    V.backward()
    return q.grad.numpy()


def test_gravity_sags_the_panda_down_and_more_with_a_payload():
    sags = {}
    for payload in (0.0, 3.0):
        sim = _panda(payload=payload, settle_speed=1e-5)
        sim.reset(HOME[None])
        q, diverged = sim.command(REACH[None])
        assert not diverged.any() and sim.settled.all()
        # at rest, each servo's torque kp (setpoint - q) holds the gravity torque
        held = sim.settings.kp * (REACH - q[0])
        np.testing.assert_allclose(held, _gravity_torque(q[0], payload), atol=0.01)
        d = (_tool(REACH) - _tool(q))[0]
        assert d[2] > 0.9 * np.linalg.norm(d)  # the end effector sits lower, mostly straight down
        sags[payload] = d[2]
    assert 2e-3 < sags[0.0] < 0.05  # a soft servo: millimetres to centimetres
    assert sags[3.0] > sags[0.0] + 5e-3


def test_picking_up_a_payload_sags_further():
    sim = _panda()
    sim.reset(np.stack([REACH, REACH]))
    before = sim.q.copy()
    sim.set_payload(np.array([3.0, 0.0]))
    q, _ = sim.command(np.stack([REACH, REACH]))
    assert _tool(q[0])[0, 2] < _tool(before[0])[0, 2] - 5e-3
    assert np.abs(q[1] - before[1]).max() < 2e-4  # no new load: it stays (within the settling residual)


def test_inertial_parameters_of_the_iiwa_are_drakes():
    """The gravity torques of iiwa14.physics.yaml (in the DH frames) are those of Drake's
    iiwa14 model in Drake's own frames (masses and centres of mass copied from its URDF)."""
    drake = [(5.76, (0, -0.03, 0.12)), (6.35, (0.0003, 0.059, 0.042)), (3.5, (0, 0.03, 0.13)),
             (3.5, (0, 0.067, 0.034)), (3.5, (0.0001, 0.021, 0.076)), (1.8, (0, 0.0006, 0.0004)),
             (1.2, (0, 0, 0.02))]
    sim = ArmSim(registry.resolve("iiwa14"))
    qadr = [sim.model.joint(n).qposadr[0] for n in sim.joint_names]
    dadr = [sim.model.joint(n).dofadr[0] for n in sim.joint_names]
    d = mujoco.MjData(sim.model)
    rng = np.random.default_rng(5)
    for q in rng.uniform(-1.5, 1.5, (3, 7)):
        frames = [reference_fk(IIWA14[:i + 1], q[:i + 1]) for i in range(7)]
        coms = [T[:3, :3] @ np.array(c) + T[:3, 3] for T, (_, c) in zip(frames, drake)]
        tau = [sum(m * 9.81 * np.cross(frames[j][:3, 2], p - frames[j][:3, 3])[2]
                   for (m, _), p in list(zip(drake, coms))[j:]) for j in range(7)]
        d.qpos[qadr] = q
        mujoco.mj_forward(sim.model, d)
        np.testing.assert_allclose(d.qfrc_bias[dadr], tau, atol=1e-9)  # at rest: gravity only


def test_dry_friction_holds_below_its_torque_and_slips_above():
    friction, kp = 5.0, 2000.0
    start = np.array([0.0, 0.3, 0.0, -1.5, 0.0, 1.5, 0.0])
    setpoints = np.stack([start, start, start])
    setpoints[0, 3] += 0.5 * friction / kp  # the servo pulls with half the friction
    setpoints[1, 3] += 2.0 * friction / kp  # and with twice it
    setpoints[2, 3] += 2.0 * friction / kp
    sim = ArmSim(registry.resolve("panda"), settings={"gravity": 0.0, "kp": kp, "frictionloss": friction})
    sim.reset(np.stack([start] * 3))
    q, _ = sim.command(setpoints)
    assert abs(q[0, 3] - start[3]) < 1e-5  # stuck (the servo would move it 1.25e-3 rad)
    slip = q[1, 3] - start[3]
    assert slip > 0.8 * (2.0 - 1.0) * friction / kp  # it slides until the pull falls to the friction
    assert kp * (setpoints[1, 3] - q[1, 3]) < 1.1 * friction
    free = ArmSim(registry.resolve("panda"), settings={"gravity": 0.0, "kp": kp})
    free.reset(start[None])
    qf, _ = free.command(setpoints[1:2])
    assert abs(qf[0, 3] - setpoints[1, 3]) < 2e-4  # without friction it goes all the way
    np.testing.assert_array_equal(q[1], q[2])


def test_an_episode_is_the_same_alone_and_in_any_batch():
    rng = np.random.default_rng(7)
    robot = registry.load("panda")
    start = robot.clamp(torch.tensor(HOME + rng.uniform(-1, 1, (4, 7)))).numpy()
    goals = [robot.clamp(torch.tensor(HOME + rng.uniform(-1, 1, (4, 7)))).numpy() for _ in range(2)]
    payload = np.array([0.0, 1.0, 3.0, 0.5])

    def run(order, threads, cache=256):
        sim = ArmSim(robot.path, threads=threads, model_cache=cache)
        sim.reset(start[order], payload=payload[order])
        out = [sim.q.copy()]
        for g in goals:
            out.append(sim.command(g[order])[0].copy())
        sim.close()
        return out

    batch = run([0, 1, 2, 3], 1)
    shuffled = run([3, 1, 0, 2], 2, cache=1)  # two threads; every model compiled again each time
    alone = run([2], 1)
    for a, b, c in zip(batch, shuffled, alone):
        np.testing.assert_array_equal(a[[3, 1, 0, 2]], b)
        np.testing.assert_array_equal(a[2], c[0])
    assert not np.array_equal(batch[-1][0], batch[-1][1])


def test_inactive_episodes_do_not_move():
    sim = _panda()
    sim.reset(np.stack([HOME, HOME]))
    before = sim.q.copy()
    q, _ = sim.command(np.stack([REACH, REACH]), np.array([True, False]))
    np.testing.assert_array_equal(q[1], before[1])
    assert sim.last_steps[1] == 0 and sim.last_steps[0] > 0
    assert np.abs(q[0] - REACH).max() < 0.05


def test_a_diverging_episode_is_flagged_and_frozen(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # MuJoCo logs its warning to MUJOCO_LOG.TXT in the working folder
    sim = _panda(gravity=0.0, kp=1e6, kv=0.0, armature=0.0, dt=0.01)
    start = np.stack([HOME, HOME])
    sim.reset(start)
    q, diverged = sim.command(start + np.array([[0.1], [0.0]]))
    assert diverged.tolist() == [True, False]
    np.testing.assert_array_equal(q, start)  # put back; the other one at rest all along
    q2, diverged2 = sim.command(start + 0.2)
    assert diverged2[0] and sim.last_steps[0] == 0
    np.testing.assert_array_equal(q2[0], start[0])


def test_a_diverging_episode_says_why_in_its_end_and_not_on_the_console(tmp_path, monkeypatch, capfd):
    """MuJoCo's "Nan, Inf or huge value in QACC" goes into the episode's end reason, not to the
    console (nor to MUJOCO_LOG.TXT); the episode ends, failed."""
    import pandas as pd

    from .clirun import cli

    monkeypatch.chdir(tmp_path)
    sim = _panda(gravity=0.0, kp=1e6, kv=0.0, armature=0.0, dt=0.01)
    start = np.stack([HOME, HOME])
    sim.reset(start)
    _, diverged = sim.command(start + np.array([[0.1], [0.0]]))
    assert diverged.tolist() == [True, False]
    assert sim.why == ["MuJoCo: NaN, Inf or huge value in the accelerations (QACC)", None]
    study = tmp_path / "s.yaml"
    study.write_text(yaml.safe_dump({
        "name": "blowup", "robots": ["panda"], "controllers": [{"name": "broyden"}], "budget": 5, "seeds": 1,
        "world": {"name": "physics", "gravity": 0.0, "kp": 1e6, "kv": 0.0, "armature": 0.0, "dt": 0.01},
        "tasks": [{"name": "reach", "targets": {"config": [0.3, -0.5, 0.2, -2.0, 0.2, 1.8, 0.9]}}]}))
    capfd.readouterr()
    code, _, err = cli("run", study, "--out", tmp_path / "out")
    assert code == 0, err
    row = pd.read_csv(tmp_path / "out" / "results.csv").iloc[0]
    assert not row["success"] and row["end"] == "diverged (MuJoCo: NaN, Inf or huge value in the accelerations " \
                                                  "(QACC))", row["end"]
    console = capfd.readouterr()
    assert "QACC" not in console.out + console.err + err
    assert not (tmp_path / "MUJOCO_LOG.TXT").exists()


@pytest.mark.parametrize("setting, value, limit", [
    ("payload", 1e9, "less than or equal to 1000"), ("kp", 1e9, "less than or equal to 1000000"),
    ("kp", 0.5, "greater than or equal to 1"), ("gravity", 1e4, "at most 100 m/s^2"),
    ("rod_density", 1e6, "less than or equal to 1000"), ("min_link_mass", 1e5, "less than or equal to 1000"),
])
def test_a_physical_absurdity_is_refused_at_validation(tmp_path, setting, value, limit):
    """A 1e9 kg payload (and other values far outside physics) is bad input: exit 2 at
    validate with the setting's range, nothing run (the ranges: docs/worlds.md)."""
    from .clirun import cli

    study = tmp_path / "s.yaml"
    study.write_text(yaml.safe_dump({
        "name": "absurd", "robots": ["panda"], "controllers": [{"name": "broyden"}], "budget": 5,
        "world": {"name": "physics", setting: value},
        "tasks": [{"name": "reach", "targets": {"config": [0.3, -0.5, 0.2, -2.0, 0.2, 1.8, 0.9]}}]}))
    for command in ("validate", "run"):
        code, _, err = cli(command, study, *(("--out", tmp_path / "out") if command == "run" else ()))
        assert code == 2 and len(err.strip().splitlines()) == 1, err
        assert f"world.{setting}" in err and limit in err, err
    assert not (tmp_path / "out").exists()
    doc = (Path(__file__).resolve().parents[1] / "docs" / "worlds.md").read_text()
    assert "A value outside its range" in doc and f"`{setting}`" in doc


def test_gravity_as_a_vector_in_the_base_frame():
    """``gravity: [0, 0, -9.81]`` is the default 9.81 along -z, bit for bit; another direction
    sags the arm another way; ``robots fk --gravity X,Y,Z`` says the same."""
    import json

    from .clirun import cli

    rest = {}
    for g in (9.81, (0.0, 0.0, -9.81), (0.0, -9.81, 0.0)):
        sim = _panda(gravity=g)
        sim.reset(np.stack([HOME]))
        rest[g], _ = sim.command(np.stack([HOME]))
    assert np.array_equal(rest[9.81], rest[(0.0, 0.0, -9.81)])
    assert np.abs(rest[(0.0, -9.81, 0.0)] - rest[9.81]).max() > 1e-3
    joints = ",".join(map(str, HOME))
    outs = [json.loads(cli("robots", "fk", "panda", "--joints", joints, "--world", "physics", "--gravity", g)[1])
            for g in ("9.81", "0,0,-9.81")]
    assert outs[0]["joints"] == outs[1]["joints"] and outs[1]["gravity"] == [0.0, 0.0, -9.81]
    code, _, err = cli("robots", "fk", "panda", "--joints", joints, "--world", "physics", "--gravity", "1,2")
    assert code == 2 and "--gravity" in err and "three" in err
    with pytest.raises(pydantic.ValidationError, match="at most 100"):
        PhysicsSettings(gravity=(0.0, 0.0, -200.0))


def test_mimic_joints_follow_their_leaders(tmp_path):
    urdf = tmp_path / "grip.urdf"
    urdf.write_text(
        '<robot name="grip"><link name="base"/><link name="a"/><link name="b"/>'
        '<joint name="j1" type="revolute"><parent link="base"/><child link="a"/><origin xyz="0 0 0.1"/>'
        '<axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>'
        '<joint name="j2" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0.2 0 0"/>'
        '<axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1" velocity="1"/>'
        '<mimic joint="j1" multiplier="-2" offset="0.1"/></joint></robot>')
    sim = ArmSim(urdf, settings={"gravity": 0.0})
    assert sim.joint_names == ["j1"]
    sim.reset(np.array([[0.0]]))
    q, _ = sim.command(np.array([[0.4]]))
    assert q[0, 0] == pytest.approx(0.4, abs=1e-3)
    j2 = sim._data[0].qpos[sim.model.joint("j2").qposadr[0]]
    assert j2 == pytest.approx(0.1 - 2 * q[0, 0], abs=1e-3)


def test_masses_come_from_the_physics_file_or_the_rod_default():
    panda = _panda()
    assert panda.rod_default_links == [] and panda.mass_source["link_4"] == "physics"
    assert sum(panda.body_masses.values()) == pytest.approx(16.062, abs=1e-3)
    snake = ArmSim(registry.resolve("snake20"), settings={"rod_density": 4.0})
    assert len(snake.rod_default_links) == 20  # 20 links of 0.05 m
    assert sum(snake.body_masses.values()) == pytest.approx(4.0 * 1.0)


@pytest.mark.parametrize("bad, field", [
    ({"payload": -1.0}, "payload"), ({"kp": 0.0}, "kp"), ({"gravity": float("nan")}, "gravity"),
    ({"rod_density": -2.0}, "rod_density"), ({"min_link_mass": 0.0}, "min_link_mass"),
    ({"dt": 0.0}, "dt"), ({"kv": -1.0}, "kv"), ({"frictionloss": -1.0}, "frictionloss"),
    ({"gravty": 9.81}, None),
])
def test_bad_settings_are_refused_naming_the_field(bad, field):
    with pytest.raises(pydantic.ValidationError) as err:
        PhysicsSettings(**bad)
    assert (field or "gravty") in str(err.value)
    with pytest.raises(KmfbenchError) as err2:
        settings_from(bad)
    assert (field or "gravty") in str(err2.value)


def test_bad_inputs_are_refused(tmp_path):
    with pytest.raises(KmfbenchError, match="joint_names"):
        ArmSim(registry.resolve("panda"), ["joint_1", "joint_2"])
    physics = tmp_path / "p.yaml"
    physics.write_text("source: x\nlinks:\n  link_1: {mass: -1.0, com: [0, 0, 0], "
                       "inertia: {xx: 1, yy: 1, zz: 1}}\n")
    with pytest.raises(KmfbenchError, match=r"links\.link_1\.mass"):
        ArmSim(registry.resolve("panda"), physics_file=physics)
    physics.write_text("source: x\nlinks:\n  link_9: {mass: 1.0, com: [0, 0, 0], "
                       "inertia: {xx: 1, yy: 1, zz: 1}}\n")
    with pytest.raises(KmfbenchError, match=r"links\.link_9"):
        ArmSim(registry.resolve("panda"), physics_file=physics)
    sim = _panda()
    sim.reset(HOME[None])
    with pytest.raises(KmfbenchError, match="payload"):
        sim.set_payload(np.array([-1.0]))
    with pytest.raises(KmfbenchError, match="setpoints"):
        sim.command(np.full((1, 7), math.nan))

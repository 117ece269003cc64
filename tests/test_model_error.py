"""The nominal model: a rigid chain's kinematics with calibration errors drawn per episode.

Checked against pytorch-kinematics (no error: the robot's own FK and Jacobian), against
:meth:`Robot.modified` (lengthened origins, an independent build of the chain), against
finite differences (the Jacobian with every error), and in studies: the model-free rows are
the same at every level, the references' are not, bad input is refused.
"""

import math

import numpy as np
import pandas as pd
import pytest
import torch
import yaml

from kmfbench import dq, episode, seeding
from kmfbench.robots import registry
from kmfbench.robots.nominal import ModelErrors, NominalContinuum, NominalRobot, handed

from .clirun import cli

F64 = torch.float64
ALL = ModelErrors(link_length=0.05, joint_offset=0.1, axis=0.05, base_mm=20.0, base_deg=15.0)


def _q(robot, B, seed=0):
    g = torch.Generator().manual_seed(seed)
    return robot.clamp(2 * torch.rand(B, robot.n_joints, generator=g, dtype=F64) - 1)


@pytest.mark.parametrize("name", ["panda", "iiwa14", "kmf9", "ur5"])
def test_without_error_it_is_the_robots_kinematics(name):
    robot = registry.load(name)
    q, links = _q(robot, 5), robot.link_names[1:]
    model = NominalRobot(robot, list(range(5)), ModelErrors())
    assert torch.allclose(model.fk_matrices(q, links), robot.fk_matrices(q, links), atol=1e-12, rtol=0)
    assert torch.allclose(model.jacobian(q, links), robot.jacobian(q, links), atol=1e-12, rtol=0)


def test_a_mimic_joint_follows_its_leader_in_the_model(tmp_path):
    urdf = tmp_path / "grip.urdf"
    urdf.write_text(
        '<robot name="grip"><link name="base"/><link name="a"/><link name="b"/>'
        '<joint name="j1" type="revolute"><parent link="base"/><child link="a"/><origin xyz="0 0 0.1"/>'
        '<axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>'
        '<joint name="j2" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0.2 0 0"/>'
        '<axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/>'
        '<mimic joint="j1" multiplier="-2" offset="0.1"/></joint></robot>')
    robot = registry.load_file(urdf, "grip")
    q = torch.tensor([[0.3], [-0.7]], dtype=F64)
    model = NominalRobot(robot, [0, 1], ModelErrors())
    assert torch.allclose(model.fk(q, ["b"]), robot.fk(q, ["b"]), atol=1e-12, rtol=0)
    assert torch.allclose(model.jacobian(q, ["b"]), robot.jacobian(q, ["b"]), atol=1e-12, rtol=0)


@pytest.mark.parametrize("name", ["panda", "iiwa14"])
def test_link_lengths_are_the_robot_with_its_origins_scaled(name):
    """The model of one episode with a link-length error is :meth:`Robot.modified` with each
    origin scaled by ``1 + level * z``, z its episode's draws."""
    robot = registry.load(name)
    seed, level = 7, 0.1
    model = NominalRobot(robot, [seed], ModelErrors(link_length=level))
    z = torch.randn(len(model.order), generator=seeding.generator(seed, "model-error", "link_length"), dtype=F64)
    origins = {j.child: j.origin for j in robot.description.joints}
    scale = {link: float(1 + level * z[i]) for i, link in enumerate(model.order)
             if i > 0 and np.linalg.norm(origins[link][:3, 3]) > 0}
    reference = robot.modified(scale=scale)
    q, links = _q(reference, 1, seed=3), robot.link_names[1:]
    assert torch.allclose(model.fk_matrices(q, links), reference.fk_matrices(q, links), atol=1e-12, rtol=0)
    assert torch.allclose(model.jacobian(q, links), reference.jacobian(q, links), atol=1e-12, rtol=0)


def test_joint_offsets_and_the_base_are_what_they_say():
    robot = registry.load("panda")
    q, tool = _q(robot, 2), [robot.end_link]
    model = NominalRobot(robot, [3, 4], ModelErrors(joint_offset=0.1))
    # the joints' zeros off by their draws: the robot's FK at q + offset
    joint_frames = [model.index[j.child] for j in robot.description.joints if j.name in robot.joint_names]
    shifted = q + model.offset[:, joint_frames]
    assert torch.allclose(model.fk(q, tool), robot.fk(shifted, tool), atol=1e-12, rtol=0)
    assert bool((model.offset[:, joint_frames].abs() > 0).all())
    # the base: every pose turned by base_deg about a random axis and moved base_mm
    model = NominalRobot(robot, [3, 4], ModelErrors(base_mm=50.0, base_deg=30.0))
    B = model.base
    assert torch.allclose(B[:, :3, 3].norm(dim=-1), torch.full((2,), 0.05, dtype=F64), atol=1e-15)
    angle = torch.acos(((B[:, 0, 0] + B[:, 1, 1] + B[:, 2, 2]) - 1) / 2)
    assert torch.allclose(angle, torch.full((2,), math.radians(30), dtype=F64), atol=1e-12)
    assert torch.allclose(model.fk_matrices(q, tool), B.unsqueeze(1) @ robot.fk_matrices(q, tool), atol=1e-12)


@pytest.mark.parametrize("name", ["panda", "kmf9"])
def test_the_jacobian_with_every_error_is_the_models_derivative(name):
    robot = registry.load(name)
    q, links = _q(robot, 2), robot.link_names[2:]
    model = NominalRobot(robot, [1, 2], ALL)
    J, h = model.jacobian(q, links), 1e-6
    cols = []
    for k in range(robot.n_joints):
        d = torch.zeros_like(q)
        d[:, k] = h
        cols.append(dq.twist(model.fk(q - d, links), model.fk(q + d, links)) / (2 * h))
    assert torch.allclose(J, torch.stack(cols, -1), atol=1e-8, rtol=0)


def test_an_episodes_model_is_the_same_alone_and_in_any_batch():
    robot = registry.load("iiwa14")
    seeds = [5, 9, 11, 2]
    q = _q(robot, 4)
    batch = NominalRobot(robot, seeds, ALL)
    for b in (0, 2, 3):
        alone = NominalRobot(robot, [seeds[b]], ALL)
        assert torch.equal(alone.fk(q[b:b + 1], ["link_7"]), batch.fk(q, ["link_7"])[b:b + 1])
        assert torch.equal(alone.jacobian(q[b:b + 1], ["link_7"]), batch.jacobian(q, ["link_7"])[b:b + 1])
    # R candidate joint vectors per episode (RobotModel.fk_at): the rows of each episode's model
    many = batch.fk(q.repeat_interleave(3, 0), ["link_7"]).view(4, 3, 1, 8)
    assert torch.equal(many[:, 1], batch.fk(q, ["link_7"]))


def test_the_model_is_handed_only_where_the_study_says_nominal_with_errors():
    robot = registry.load("panda")
    ep = episode.Episodes(robot=robot, points=["tool"], q0=_q(robot, 1), targets=robot.fk(_q(robot, 1), ["tool"]),
                          seeds=[0], model_errors={"link_length": 0.1})
    assert isinstance(handed(ep), NominalRobot)
    for kind, errors in (("true", {"link_length": 0.1}), ("nominal", {}), ("nominal", None)):
        ep.model_kind, ep.model_errors = kind, errors
        assert handed(ep) is robot


def test_a_continuum_model_without_error_is_the_robots_and_its_errors_are_what_they_say():
    robot = registry.load("tdcr3")
    g = torch.Generator().manual_seed(1)
    q, links = robot.clamp(0.6 * torch.randn(3, robot.n_joints, generator=g, dtype=F64)), robot.link_names
    exact = NominalContinuum(robot, [0, 1, 2], ModelErrors())
    assert torch.allclose(exact.fk_matrices(q, links), robot.fk_matrices(q, links), atol=1e-12, rtol=0)
    assert torch.allclose(exact.jacobian(q, links), robot.jacobian(q, links), atol=1e-12, rtol=0)
    # segment lengths: the robot with its segments scaled by 1 + level * z (an independent build)
    seed, level = 4, 0.1
    model = NominalContinuum(robot, [seed], ModelErrors(segment_length=level))
    z = torch.randn(robot.n_segments, generator=seeding.generator(seed, "model-error", "segment_length"), dtype=F64)
    reference = robot.modified(scale={f"seg_{k + 1}": float(1 + level * z[k]) for k in range(robot.n_segments)})
    assert torch.allclose(model.fk_matrices(q[:1], links), reference.fk_matrices(q[:1], links), atol=1e-12, rtol=0)
    # every error: the Jacobian is the model's derivative, and an episode's model is the same alone
    errors = ModelErrors(segment_length=0.1, tendon_radius=0.1, tendon_offset=0.2, base_deg=10.0)
    model = NominalContinuum(robot, [5, 6, 7], errors)
    J, h = model.jacobian(q, links[1:]), 1e-6
    cols = []
    for k in range(robot.n_joints):
        d = torch.zeros_like(q)
        d[:, k] = h
        cols.append(dq.twist(model.fk(q - d, links[1:]), model.fk(q + d, links[1:])) / (2 * h))
    assert torch.allclose(J, torch.stack(cols, -1), atol=1e-8, rtol=0)
    alone = NominalContinuum(robot, [6], errors)
    assert torch.equal(alone.fk(q[1:2], links), model.fk(q, links)[1:2])
    assert not torch.allclose(model.fk(q, links), robot.fk(q, links), atol=1e-3)


STUDY = {
    "name": "tiny-model-error", "seed": 0, "robots": ["panda"], "budget": 60, "sigma": 0.01,
    "controllers": [{"name": "broyden"}, {"name": "oracle-servo"}],
    "tasks": [{"name": "reach", "targets": {"random": {"count": 6}}}],
    "sweep": {"error": {"values": {"none": {}, "base 90": {"model.base_deg": 90}}}},
}


def test_model_free_rows_are_the_same_at_every_level_and_the_references_are_not(tmp_path):
    study = tmp_path / "s.yaml"
    study.write_text(yaml.safe_dump(STUDY))
    code, _, err = cli("run", study, "--out", tmp_path / "out")
    assert code == 0, err
    r = pd.read_csv(tmp_path / "out" / "results.csv")
    cols = ["seed", "success", "steps", "final_dist", "pos_err_mm", "rot_err_deg", "end"]

    def rows(ctrl, level):
        return r[(r["controller"] == ctrl) & (r["error"] == level)][cols].reset_index(drop=True)

    pd.testing.assert_frame_equal(rows("broyden", "none"), rows("broyden", "base 90"))
    ref0, ref90 = rows("oracle-servo", "none"), rows("oracle-servo", "base 90")
    assert list(ref0["seed"]) == list(ref90["seed"]) == list(rows("broyden", "none")["seed"])  # paired
    assert ref0["success"].all() and not ref90["success"].any()  # a 90-degree frame error breaks the servo
    report = (tmp_path / "out" / "report.md").read_text()
    assert "## Model error" in report and "### Crossover levels" in report
    assert (tmp_path / "out" / "model_error_base_deg.png").exists()


@pytest.mark.parametrize("change, field, words", [
    ({"model": {"link_length": 0.9}}, "model.link_length", "less than or equal to 0.5"),
    ({"model": {"kind": "true", "base_deg": 10}}, "model", "the true model has no error"),
    ({"model": {"tendon_radius": 0.1}}, "model.tendon_radius", "panda is a rigid chain: its model has no "
                                                                "tendon_radius"),
    ({"model": {"link_lenght": 0.1}}, "model", "did you mean 'link_length'"),
    ({"model": {"flipped": -1}}, "model.flipped", "greater than or equal to 0"),
    ({"model": {"link_length": 0.1}, "robots": ["tdcr3"]}, "model.link_length", "continuum robot"),
    ({"model": True, "world": "physics"}, "model.kind", "no true kinematic model"),
    ({"model": {"gravity": True}}, "model.gravity", "kinematic world has no gravity"),
    ({"model": {"mass": 0.1}, "world": "physics"}, "model.mass", "give gravity: true"),
    ({"model": {"mass": 1.5, "gravity": True}, "world": "physics"}, "model.mass", "less than or equal to 1"),
    ({"model": {"gravity": True}, "world": "physics", "robots": ["tdcr3"]}, "model.gravity", "continuum robot"),
])
def test_bad_model_settings_are_refused_naming_the_field(tmp_path, change, field, words):
    study = tmp_path / "s.yaml"
    data = {**STUDY, **change}
    data.pop("sweep")
    study.write_text(yaml.safe_dump(data))
    for command in ("validate", "run"):
        code, _, err = cli(command, study, *(("--out", tmp_path / "out") if command == "run" else ()))
        assert code == 2 and len(err.strip().splitlines()) == 1, err
        assert f": {field}" in err and words in err, err
    assert not (tmp_path / "out").exists()


def test_the_crossover_is_the_least_level_with_a_paired_interval_above_0(tmp_path):
    """On made-up results: the reference reaches all 40 targets up to base_deg 30, 36 at 60 and 10
    at 90, kmf 38 at every level; the crossover is 90 (at 60 kmf's 38 against 36 on the same
    targets is no evidence), the interval is a paired bootstrap's over the 40 targets (as
    compare's, called here on the same arrays), and a reference that never falls is "none up to"."""
    import json

    from kmfbench.report import crossover
    from kmfbench.report.compare import paired_bootstrap
    from kmfbench.report.loading import load_run

    levels = {"none": 0, "base_deg 30": 30, "base_deg 60": 60, "base_deg 90": 90}
    reaches = {"kmf": {lv: 38 for lv in levels}, "oracle-servo": {"none": 40, "base_deg 30": 40, "base_deg 60": 36,
                                                                   "base_deg 90": 10},
               "oracle-broyden": {lv: 40 for lv in levels}}
    rows, cell = [], 0
    for ctrl, by_level in reaches.items():
        for label, k in by_level.items():
            for seed in range(40):
                ok = seed < k if ctrl != "kmf" else seed >= 2
                rows.append({"study": "x", "cell": cell, "robot": "panda", "controller": ctrl, "arrangement": "",
                             "control_points": "tool", "dof": 7, "task": "reach", "seed": seed, "success": ok,
                             "steps": 10 if ok else 150, "final_dist": 0.0, "pos_err_mm": 0.0, "rot_err_deg": 0.0,
                             "explore_steps": 0, "handed": "none" if ctrl == "kmf" else "model", "error": label})
            cell += 1
    pd.DataFrame(rows).to_csv(tmp_path / "results.csv", index=False)
    study = {"name": "x", "robots": ["panda"], "budget": 150, "sigma": 0.01,
             "controllers": [{"name": "kmf"}, {"name": "oracle-servo"}, {"name": "oracle-broyden"}],
             "tasks": [{"name": "reach", "targets": {"random": {"count": 40}}}],
             "sweep": {"error": {"values": {lab: ({"model.base_deg": v} if v else {}) for lab, v in levels.items()}}}}
    (tmp_path / "study.yaml").write_text(yaml.safe_dump(study))
    (tmp_path / "meta.json").write_text(json.dumps({}))
    _, cross = crossover.tables(load_run(tmp_path))
    servo = cross[cross["reference"] == "oracle-servo"].iloc[0]
    r = pd.DataFrame(rows)

    def at(ctrl, label, col):
        return r[(r["controller"] == ctrl) & (r["error"] == label)][col].to_numpy(float)

    (lo, hi), _ = paired_bootstrap(at("oracle-servo", "base_deg 90", "success"), at("kmf", "base_deg 90", "success"),
                                   at("oracle-servo", "base_deg 90", "steps"), at("kmf", "base_deg 90", "steps"))
    assert servo["level"] == 90 and servo["crossover"] == f"90 ({100 * lo:+.0f} to {100 * hi:+.0f} points)"
    (lo60, _), _ = paired_bootstrap(at("oracle-servo", "base_deg 60", "success"), at("kmf", "base_deg 60", "success"),
                                    at("oracle-servo", "base_deg 60", "steps"), at("kmf", "base_deg 60", "steps"))
    assert lo60 <= 0  # 38 against 36 of 40: not above it with an interval that excludes 0
    hybrid = cross[cross["reference"] == "oracle-broyden"].iloc[0]
    assert hybrid["crossover"] == "none up to 90 (100 % there)"


def test_a_model_wired_otherwise_flips_and_swaps_the_actuators_it_says():
    """``flipped``/``swapped``: the model's FK at S q for a signed permutation S of the enabled
    joints drawn per episode, its Jacobian J(S q) S (finite differences), the same alone and in a
    batch; the disabled joints are left as they are."""
    from kmfbench.robots.nominal import Rewired

    robot = registry.load("panda")
    q, tool = _q(robot, 3), [robot.end_link]
    enabled = [1, 2, 3, 4, 5]
    w = Rewired(robot, [4, 5, 6], enabled, flipped=2, swapped=1)
    for S in w.S:
        assert torch.equal(S.abs().sum(0), torch.ones(7, dtype=F64))  # a signed permutation
        assert int((S.diagonal() == -1).sum()) + int((S.diagonal() == 0).sum()) >= 2
        assert S[0, 0] == 1 and S[6, 6] == 1  # the disabled joints untouched
        assert int((S.diagonal() == 0).sum()) == 2  # one pair exchanged
    assert torch.allclose(w.fk(q, tool), robot.fk((w.S @ q.unsqueeze(-1)).squeeze(-1), tool), atol=1e-12)
    J, h, cols = w.jacobian(q, tool), 1e-6, []
    for k in range(7):
        d = torch.zeros_like(q)
        d[:, k] = h
        cols.append(dq.twist(w.fk(q - d, tool), w.fk(q + d, tool)) / (2 * h))
    assert torch.allclose(J, torch.stack(cols, -1), atol=1e-8, rtol=0)
    alone = Rewired(robot, [5], enabled, flipped=2, swapped=1)
    assert torch.equal(alone.S[0], w.S[1]) and torch.equal(alone.jacobian(q[1:2], tool), J[1:2])
    ep = episode.Episodes(robot=robot, points=tool, q0=q, targets=robot.fk(q, tool), seeds=[4, 5, 6],
                          enabled=enabled, model_errors={"flipped": 1, "base_deg": 10.0})
    model = handed(ep)
    assert isinstance(model, Rewired) and isinstance(model.inner, NominalRobot)


def test_gravity_compensation_with_the_true_masses_holds_the_arm_at_its_setpoints():
    from kmfbench.worlds.mujoco_sim import ArmSim

    robot = registry.load("panda")
    q0 = np.array([[0.0, 0.3, 0.0, -1.8, 0.0, 1.8, 0.5]])
    sag = np.abs(ArmSim(robot, settings={"kp": 200}).reset(q0) - q0).max()
    sim = ArmSim(robot, settings={"kp": 200})
    n = len(sim.compensated_bodies)
    assert n == 7  # link_1 .. link_7 (the hand folded into link_7; the payload not known)
    sim.compensate(np.ones((1, n)))
    held = np.abs(sim.reset(q0) - q0).max()
    heavy = ArmSim(robot, settings={"kp": 200})
    heavy.compensate(np.full((1, n), 1.2))
    over = heavy.reset(q0) - q0
    assert sag > 0.1 and held < 1e-9  # rad: the servo at kp 200 sags; compensated, the arm holds
    assert 0.01 < np.abs(over).max() < sag  # 20 % heavier masses: it overcompensates, by less


def test_with_gravity_true_the_references_are_compensated_and_the_model_free_rows_are_not_moved(tmp_path):
    from kmfbench.worlds.physics import PhysicsWorld

    data = {**STUDY, "world": {"name": "physics", "kp": 200}, "budget": 40,
            "controllers": [{"name": "broyden"}, {"name": "oracle-servo"}],
            "tasks": [{"name": "reach", "targets": {"random": {"count": 2}}}],
            "sweep": {"error": {"values": {"none": {}, "compensated": {"model.gravity": True},
                                           "mass 0.3": {"model.gravity": True, "model.mass": 0.3}}}}}
    study = tmp_path / "s.yaml"
    study.write_text(yaml.safe_dump(data))
    code, _, err = cli("run", study, "--out", tmp_path / "out")
    assert code == 0, err
    r = pd.read_csv(tmp_path / "out" / "results.csv")
    cols = ["seed", "success", "steps", "final_dist", "end"]

    def rows(ctrl, level):
        return r[(r["controller"] == ctrl) & (r["error"] == level)][cols].reset_index(drop=True)

    for level in ("compensated", "mass 0.3"):
        pd.testing.assert_frame_equal(rows("broyden", "none"), rows("broyden", level))
    assert not rows("oracle-servo", "none")["final_dist"].equals(rows("oracle-servo", "compensated")["final_dist"])
    # the mass errors: one ray per episode, the same directions at every level
    ep = episode.Episodes(robot=registry.load("panda"), points=["panda_link8"], q0=torch.zeros(2, 7),
                          targets=torch.zeros(2, 1, 8), seeds=[3, 4], model_errors={"mass": 0.1})
    f1 = PhysicsWorld.mass_factors(ep, 7)
    ep.model_errors = {"mass": 0.2}
    f2 = PhysicsWorld.mass_factors(ep, 7)
    assert np.allclose(f2 - 1.0, 2.0 * (f1 - 1.0)) and not np.allclose(f1, 1.0)
    assert not np.allclose(f1[0], f1[1])

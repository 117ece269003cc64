"""A robot's structure read without torch (what planning a study checks names against),
against pytorch-kinematics' and yourdfpy's own reading of the same files; planning without
torch; the presets' and worlds' parameter models as their classes have them."""

import pytest
from typer.testing import CliRunner

from kmfbench import controllers, worlds
from kmfbench.cli import app
from kmfbench.controllers.base import Controller
from kmfbench.inputs import BUNDLED_STUDIES
from kmfbench.robots import registry
from kmfbench.robots.model import Robot
from kmfbench.robots.structure import UrdfStructure
from kmfbench.worlds.base import World

from .clirun import cli, loaded_after
from .test_urdf_mimic import ROLL_CHAINED, _arm, _joint, _urdf

runner = CliRunner()


def _reference_chain_point(robot: Robot, fraction: float) -> str:
    """The chain point by pytorch-kinematics' frame tree (parents_indices), independently of
    the structure's own walk up the parents."""
    chain = robot.chain
    path = [chain.idx_to_frame[int(i)] for i in chain.parents_indices[chain.frame_to_idx[robot.end_link]]]
    movable = [k for k, name in enumerate(path) if chain.find_frame(name).joint.joint_type != "fixed"
               and chain.find_frame(name).joint.name not in robot.mimics]
    j = max(1, min(len(movable), round(fraction * len(movable))))
    return robot.end_link if j == len(movable) else path[movable[j] - 1]


def _urdfs(tmp_path):
    """Every shipped URDF robot, a tree with mimic joints and helper frames, and two arms."""
    arm, two = tmp_path / "arm.urdf", tmp_path / "two.urdf"
    arm.write_text(_arm(ROLL_CHAINED))
    two.write_text(_urdf(["torso", "l1", "l2", "r1", "r2", "head"],
                         [_joint("h", "torso", "head", kind="fixed"), _joint("l1", "torso", "l1"),
                          _joint("l2", "l1", "l2"), _joint("r1", "torso", "r1"), _joint("r2", "r1", "r2")]))
    shipped = [p for p in registry.robot_files().values() if p.suffix == ".urdf"]
    assert len(shipped) == 9  # with snake100 and snake200
    return [*shipped, arm, two]


def test_a_urdf_structure_names_what_pytorch_kinematics_builds(tmp_path):
    for path in _urdfs(tmp_path):
        s, robot = UrdfStructure(path), Robot(path)
        assert s.link_names == list(robot.chain.get_link_names()), path
        independent = [j.name for j in robot.description.joints if j.type != "fixed" and j.mimic is None]
        assert s.joint_names == independent, path
        assert s.end_effector == robot.end_effector and s.mimics == robot.mimics, path
        if s.end_effector.link is not None:
            for f in (0.0, 0.2, 1 / 3, 0.5, 2 / 3, 0.9, 1.0):
                assert s.chain_point(f) == _reference_chain_point(robot, f), (path, f)


def test_the_shipped_dh_robots_chain_points_are_the_ends_of_their_links():
    kmf9 = registry.structure("kmf9")
    assert [kmf9.chain_point(f) for f in (1 / 3, 2 / 3, 1.0)] == ["link_3", "link_6", "link_9"]
    assert registry.structure("tdcr3").chain_point(2 / 3) == "seg_2"


@pytest.mark.parametrize("links,joints,message", [
    (["a", "b", "c"], [_joint("j1", "a", "b"), _joint("j2", "b", "c"), _joint("j3", "c", "b")], "two parents"),
    (["a", "b", "c", "d"], [_joint("j1", "a", "b"), _joint("j2", "c", "d"), _joint("j3", "d", "c")],
     "the joints form a cycle"),
    (["a", "b", "c"], [_joint("j1", "a", "b")], "expected one root link, found 2"),
])
def test_a_broken_tree_is_refused_when_a_study_is_checked(tmp_path, links, joints, message):
    path = tmp_path / "bad.urdf"
    path.write_text(_urdf(links, joints))
    study = tmp_path / "s.yaml"
    study.write_text(f"name: s\nrobots: [{path}]\ncontrollers: [{{name: kmf}}]\ntasks:\n"
                     "  - {name: t, control_points: [b], targets: {random: {count: 1}}}\n")
    res = runner.invoke(app, ["validate", str(study)])
    assert res.exit_code == 2 and message in res.stderr and str(path) in res.stderr, res.stderr
    assert len(res.stderr.strip().splitlines()) == 1


def test_planning_every_bundled_study_imports_no_torch():
    names = sorted(p.stem for p in BUNDLED_STUDIES.glob("*.yaml"))
    code = f"from kmfbench.studies.plan import plan\nfor n in {names!r}:\n    plan(n)"
    heavy = ("torch", "pytorch_kinematics", "yourdfpy", "trimesh", "mujoco", "matplotlib")
    assert loaded_after(code, heavy) == []


@pytest.mark.parametrize("name", sorted(controllers.PRESETS))
def test_a_presets_parameters_and_check_are_its_classs(name):
    cls, values = controllers.lookup(name)
    params, preset_values, check = controllers.spec(name)
    assert params is cls.Params and preset_values is values and check is None
    # planning skips a preset's check: its class must keep the default, which finds nothing
    assert cls.check.__func__ is Controller.check.__func__
    # and reads whether it needs the model from the preset, without importing the class
    assert controllers.needs_model(name) is cls.needs_model is controllers.PRESETS[name].needs_model


@pytest.mark.parametrize("name", sorted(worlds.BUILTIN))
def test_a_built_in_worlds_settings_and_check_are_its_classs(name):
    cls = worlds.lookup(name)
    settings, check = worlds.spec(name)
    assert settings is cls.Settings
    assert check == cls.check or (cls.check.__func__ is World.check.__func__ and check.__func__ is World.check.__func__)


def test_a_change_that_scales_a_zero_length_origin_is_refused_with_the_link_that_has_the_length(tmp_path):
    """In a standard-DH URDF the offset d of a row sits in the revolute joint's origin (child
    link_i_q), the length a in the fixed joint's (child link_i): the iiwa14's link_5 has no
    length of its own (its forearm, d5 = 0.4 m, leads to link_5_q), kmf9's link_5 has a = 0.05 m."""
    from kmfbench.errors import KmfbenchError

    iiwa = registry.structure("iiwa14")
    with pytest.raises(KmfbenchError, match="scaling 'link_5' changes nothing.*scale 'link_5_q'"):
        iiwa.check_change({"link_5": 1.2}, None)
    iiwa.check_change({"link_5_q": 1.2}, None)
    registry.structure("kmf9").check_change({"link_5": 2.0}, None)
    registry.structure("panda").check_change({"link_5": 1.2}, None)
    study = tmp_path / "zero.yaml"
    study.write_text("name: zero\nrobots: [iiwa14]\ncontrollers: [{name: kmf}]\ntasks:\n  - name: t\n"
                     "    targets: {random: {count: 2, seed: 0}}\n    change: {step: 3, scale: {link_5: 1.2}}\n")
    code, out, err = cli("validate", study)
    assert code == 2 and "\n" not in err.strip() and "Traceback" not in err
    assert err.strip().startswith(f"error: {study}: tasks[0].change: ") and "link_5_q" in err

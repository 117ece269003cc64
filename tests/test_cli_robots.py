"""`kmfbench robots ...` through the CLI, bad input included."""

import json
import math

import numpy as np
import pandas as pd
import pytest
from typer.testing import CliRunner

from kmfbench.cli import app

from .clirun import loaded_after
from .reference import dh_reference
from .test_robots import ROBOTS

runner = CliRunner()


def run(*args, env=None):
    res = runner.invoke(app, [str(a) for a in args], env=env)
    return res.exit_code, res.stdout, res.stderr


def test_fk_prints_poses_that_agree_with_the_dh_product():
    q = [0.1, -0.2, 0.3, 0.4, -0.5, 0.6, -0.7, 0.8, -0.9]
    code, out, _ = run("robots", "fk", "kmf9", "--joints", ",".join(map(str, q)), "--link", "link_9",
                       "--link", "link_3")
    assert code == 0
    data = json.loads(out)
    import yaml
    rows = yaml.safe_load((ROBOTS / "kmf9.dh.yaml").read_text())["joints"]
    ref = dh_reference(rows, "standard", q)
    for link, i in (("link_9", 9), ("link_3", 3)):
        np.testing.assert_allclose(data["links"][link]["position"], ref[i][:3, 3], atol=1e-12)
        w, x, y, z = data["links"][link]["quaternion"]
        R = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                      [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                      [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])
        np.testing.assert_allclose(R, ref[i][:3, :3], atol=1e-12)
        zz, yy, xx = data["links"][link]["euler_zyx"]
        Rz = np.array([[math.cos(zz), -math.sin(zz), 0], [math.sin(zz), math.cos(zz), 0], [0, 0, 1]])
        Ry = np.array([[math.cos(yy), 0, math.sin(yy)], [0, 1, 0], [-math.sin(yy), 0, math.cos(yy)]])
        Rx = np.array([[1, 0, 0], [0, math.cos(xx), -math.sin(xx)], [0, math.sin(xx), math.cos(xx)]])
        np.testing.assert_allclose(Rz @ Ry @ Rx, ref[i][:3, :3], atol=1e-12)


def test_list_show_and_from_dh(tmp_path):
    code, out, _ = run("robots", "list")
    assert code == 0
    for name in ("kmf9", "planar2", "snake20", "panda", "ur5", "iiwa14"):
        assert name in out
    code, out, _ = run("robots", "show", "panda")
    assert code == 0 and "joint_4" in out and "-3.0718" in out and "end effector: tool" in out
    code, out, _ = run("robots", "from-dh", ROBOTS / "ur5.dh.yaml", "-o", tmp_path / "u.urdf")
    assert code == 0 and (tmp_path / "u.urdf").exists()
    code, out, _ = run("robots", "fk", tmp_path / "u.urdf", "--joints", "0,0,0,0,0,0")
    assert code == 0 and "link_6" in out


def test_add_without_kmfbench_robots_goes_to_the_users_data_folder_not_the_package(tmp_path):
    """No KMFBENCH_ROBOTS: robots add copies into robots/ of the platform's data folder for
    kmfbench (XDG_DATA_HOME on Linux), says where, and the package's robots stay as shipped;
    a study then finds the robot by name."""
    from kmfbench.robots import registry

    env = {"XDG_DATA_HOME": str(tmp_path / "data"), "KMFBENCH_ROBOTS": ""}
    shipped = sorted(p.name for p in registry.SHIPPED_ROBOTS.iterdir())
    code, out, err = run("robots", "add", ROBOTS / "planar2.urdf", "--name", "mine", env=env)
    assert code == 0, err
    dest = tmp_path / "data" / "kmfbench" / "robots" / "mine.urdf"
    assert dest.exists() and f"added mine: {dest}" in out
    assert sorted(p.name for p in registry.SHIPPED_ROBOTS.iterdir()) == shipped
    code, out, _ = run("robots", "fk", "mine", "--joints", "0,0", env=env)
    assert code == 0


def test_add_validates_then_copies(tmp_path):
    env = {"KMFBENCH_ROBOTS": str(tmp_path / "reg")}
    code, out, _ = run("robots", "add", ROBOTS / "planar2.urdf", "--name", "myarm", env=env)
    assert code == 0 and (tmp_path / "reg" / "myarm.urdf").exists()
    code, out, _ = run("robots", "fk", "myarm", "--joints", "0,0", env=env)
    assert code == 0
    code, _, err = run("robots", "add", ROBOTS / "planar2.urdf", "--name", "myarm", env=env)
    assert code == 2 and "already exists" in err
    bad = tmp_path / "fixed.urdf"
    bad.write_text('<robot name="f"><link name="a"/><link name="b"/>'
                   '<joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint></robot>')
    code, _, err = run("robots", "add", bad, env=env)
    assert code == 2 and "fixed.urdf" in err and "no movable joint" in err
    assert not (tmp_path / "reg" / "fixed.urdf").exists()


GOOD_ROW = "{type: revolute, d: 0.0, theta: 0.0, a: 0.1, alpha: 0.0}"


@pytest.mark.parametrize("body, field, words", [
    (f"convention: standard\njoints:\n  - {GOOD_ROW}\n", "name", "missing"),
    ("name: x\nconvention: standard\njoints:\n  - {type: revolute, d: 0, theta: 0, a: 0.1}\n",
     "joints[0].alpha", "missing"),
    ("name: x\nconvention: standard\njoints:\n  - {type: revolute, d: 0, theta: 0, a: zero, alpha: 0}\n",
     "joints[0].a", "number"),
    ("name: x\nconvention: standard\njoints:\n  - {type: revolute, d: .nan, theta: 0, a: 0.1, alpha: 0}\n",
     "joints[0].d", "finite"),
    ("name: x\nconvention: standard\njoints:\n  - {type: spherical, d: 0, theta: 0, a: 0.1, alpha: 0}\n",
     "joints[0].type", "revolute"),
    ("name: x\nconvention: craig\njoints:\n  - " + GOOD_ROW + "\n", "convention", "standard"),
    ("name: x\nconvention: standard\njoints:\n  - {type: revolute, d: 0, theta: 0, a: 0.1, alpah: 0}\n",
     "joints[0]", "did you mean 'alpha'"),
    ("name: x\nconvention: standard\njoints:\n  - {type: prismatic, d: 0, theta: 0, a: 0.1, alpha: 0}\n",
     "joints[0]", "prismatic joint needs"),
    ("name: x\nconvention: standard\njoints: [\n", "line", "YAML syntax error"),
    ("name: x\nconvention: standard\njoints: []\n", "joints", "at least 1"),
])
def test_malformed_dh_tables_give_one_line_and_exit_2(tmp_path, body, field, words):
    table = tmp_path / "bad.dh.yaml"
    table.write_text(body)
    out = tmp_path / "bad.urdf"
    code, stdout, err = run("robots", "from-dh", table, "-o", out)
    assert code == 2, stdout
    line = err.strip()
    assert "\n" not in line and "Traceback" not in line
    assert str(table) in line and field in line and words in line
    assert not out.exists()


@pytest.mark.parametrize("text, words", [
    ("<robot name='x'><link name='a'/>", "not a valid URDF"),
    ("this is not xml", "not a valid URDF"),
    ('<robot name="f"><link name="a"/><link name="b"/><joint name="j" type="floating">'
     '<parent link="a"/><child link="b"/></joint></robot>', "not supported"),
    ('<robot name="f"><link name="a"/><joint name="j" type="revolute">'
     '<parent link="a"/><child link="zz"/><axis xyz="0 0 1"/></joint></robot>', "not defined"),
])
def test_malformed_urdfs_give_one_line_and_exit_2(tmp_path, text, words):
    bad = tmp_path / "bad.urdf"
    bad.write_text(text)
    code, _, err = run("robots", "fk", bad, "--joints", "0")
    assert code == 2 and str(bad) in err and words in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1


@pytest.mark.parametrize("args, words", [
    (("robots", "show", "kmf8"), "unknown robot 'kmf8'"),
    (("robots", "fk", "kmf9", "--joints", "0,0"), "kmf9 has 9 joints, got 2"),
    (("robots", "fk", "kmf9", "--joints", "0,0,0,0,0,0,0,0,x"), "comma-separated numbers"),
    (("robots", "fk", "kmf9", "--joints", "0,0,0,0,0,0,0,0,nan"), "finite"),
    (("robots", "fk", "kmf9", "--joints", "0,0,0,0,0,0,0,0,0", "--link", "link_12"),
     "unknown link 'link_12' (kmf9 has link_0..link_9)"),
    (("robots", "fk", "nothere.urdf", "--joints", "0"), "no such URDF file"),
    (("robots", "from-dh", "nothere.yaml", "-o", "x.urdf"), "nothere.yaml: no such file"),
])
def test_bad_names_and_joint_vectors(args, words):
    code, _, err = run(*args)
    assert code == 2 and words in err and len(err.strip().splitlines()) == 1


# ------------------------------------------------------------------- continuum robots


def test_show_and_fk_of_a_continuum_robot_give_its_segments_units_and_poses():
    from .test_continuum import ref_poses_exact

    code, out, _ = run("robots", "show", "tdcr3")
    assert code == 0 and "file: " in out and "tdcr3.tdcr.yaml" in out
    assert "seg_2  length 0.1 m, 3 tendons at radius 0.01 m" in out
    assert "t3_3  [-1.5700, +1.5700] rad of bend (pull = u * 0.01 m, the tendon radius: [-0.0157, +0.0157] m)" in out
    assert "end effector: seg_3" in out
    u = [0.3, -0.2, 0.1, 0.0, 0.5, -0.4, 0.2, 0.0, -0.6]
    code, out, _ = run("robots", "fk", "tdcr3", "--joints", ",".join(map(str, u)), "--link", "seg_1",
                       "--link", "seg_3")
    assert code == 0
    data = json.loads(out)
    assert data["world"] == "kinematic" and data["units"] == ["rad of bend"] * 9
    np.testing.assert_allclose(data["pulls_m"], np.array(u) * 0.01, rtol=0, atol=1e-15)
    import yaml
    segments = yaml.safe_load((ROBOTS / "tdcr3.tdcr.yaml").read_text())["segments"]
    ref = ref_poses_exact(segments, u)
    for link, k in (("seg_1", 0), ("seg_3", 2)):
        np.testing.assert_allclose(data["links"][link]["position"], ref[k][:3, 3], rtol=0, atol=1e-12)


def test_fk_of_a_urdf_robot_gives_its_units():
    code, out, _ = run("robots", "fk", "planar2", "--joints", "0.1,0.2")
    assert code == 0 and json.loads(out)["units"] == ["rad", "rad"] and "pulls_m" not in json.loads(out)
    code, out, _ = run("robots", "show", "panda")
    assert code == 0 and "joint_4  [-3.0718, -0.0698] rad" in out


def test_adding_a_users_continuum_robot_then_a_study_names_it(tmp_path):
    reg = tmp_path / "reg"
    env = {"KMFBENCH_ROBOTS": str(reg)}
    src = tmp_path / "snake.tdcr.yaml"
    src.write_text("name: snake\nsegments:\n"
                   "  - {length: 0.12, tendon_radius: 0.008, tendons: 4, max_pull: 0.01}\n"
                   "  - {length: 0.08, tendon_radius: 0.006, tendons: 3, offset: 0.5, max_pull: 0.008}\n")
    code, out, err = run("robots", "add", src, "--name", "mysnake", env=env)
    assert code == 0, err
    assert (reg / "mysnake.tdcr.yaml").exists() and "added mysnake" in out
    assert "actuators (7, the order --joints expects, in rad of bend): t1_1, t1_2, t1_3, t1_4, t2_1" in out
    assert "end effector: seg_2" in out
    code, out, _ = run("robots", "show", "mysnake", env=env)
    assert code == 0 and "robot: mysnake" in out and "t2_3  [-1.3333, +1.3333] rad of bend (pull = u * 0.006 m" in out
    code, out, _ = run("robots", "fk", "mysnake", "--joints", "0,0,0,0,0,0,0", env=env)
    assert code == 0
    np.testing.assert_allclose(json.loads(out)["links"]["seg_2"]["position"], [0, 0, 0.2], atol=1e-15)
    study = tmp_path / "s.yaml"
    study.write_text("name: s\nrobots: [mysnake]\ncontrollers: [{name: kmf}]\n"
                     "tasks:\n  - name: r\n    control_points: [seg_1, seg_2]\n"
                     "    targets: {random: {count: 3}}\n")
    code, out, err = run("validate", study, env=env)
    assert code == 0, err
    assert "ok: 1 cells, 3 episodes" in out
    study.write_text(study.read_text() + "budget: 40\n")
    code, out, err = run("run", study, "--out", tmp_path / "out", env=env)  # and runs
    assert code == 0, err
    res = pd.read_csv(tmp_path / "out" / "results.csv")
    assert len(res) == 3 and set(res["robot"]) == {"mysnake"} and set(res["control_points"]) == {"seg_1 seg_2"}
    assert res["success"].any()
    code, _, err = run("robots", "add", src, "--name", "mysnake", env=env)
    assert code == 2 and "already exists" in err


@pytest.mark.parametrize("body, field, words", [
    ("name: x\nsegments:\n  - {length: -0.1, tendon_radius: 0.01, tendons: 3, max_pull: 0.01}\n",
     "segments[0].length", "greater than 0"),
    ("name: x\nsegments:\n  - {length: 0.1, tendon_radius: 0.01, tendons: 3, max_pul: 0.01}\n",
     "segments[0]", "did you mean 'max_pull'"),
    ("name: x\nsegments: []\n", "segments", "at least 1"),
])
def test_a_bad_continuum_file_exits_2_naming_the_file_and_field(tmp_path, body, field, words):
    env = {"KMFBENCH_ROBOTS": str(tmp_path / "reg")}
    bad = tmp_path / "bad.tdcr.yaml"
    bad.write_text(body)
    for args in (("robots", "add", bad), ("robots", "show", bad)):
        code, out, err = run(*args, env=env)
        assert code == 2, out
        line = err.strip()
        assert "\n" not in line and "Traceback" not in line
        assert line.startswith(f"error: {bad}: {field}") and words in line
    assert not (tmp_path / "reg" / "bad.tdcr.yaml").exists()


def _tool(*args):
    code, out, err = run("robots", "fk", "panda", *args)
    assert code == 0, err
    return np.array(json.loads(out)["links"]["tool"]["position"]), json.loads(out)


def test_fk_in_the_physics_world_sags_the_panda_below_its_kinematic_pose():
    home = "0,0,0,-0.0698,0,0,0"  # the clamped zero configuration, where the physics world starts
    kin, _ = _tool("--joints", home)
    phys, data = _tool("--joints", home, "--world", "physics")
    heavy, _ = _tool("--joints", home, "--world", "physics", "--payload", "3")
    assert data["world"] == "physics" and data["settled"] and data["payload_kg"] == 0.0
    assert data["setpoints"] == [0.0, 0.0, 0.0, -0.0698, 0.0, 0.0, 0.0]
    assert kin[2] - phys[2] > 1e-4 and heavy[2] < phys[2] - 1e-4  # lower, and lower with 3 kg
    # leaning out (the ready pose), by centimetres; without gravity, at the kinematic pose
    ready = "0,0,0,-1.571,0,1.571,0"
    kin, _ = _tool("--joints", ready)
    phys, data = _tool("--joints", ready, "--world", "physics")
    assert 5e-3 < kin[2] - phys[2] < 0.05
    assert np.abs(np.array(data["joints"]) - np.array(data["setpoints"])).max() > 1e-3  # settled off them
    flat, _ = _tool("--joints", ready, "--world", "physics", "--gravity", "0")
    assert np.linalg.norm(flat - kin) < 1e-4
    # setpoints beyond a limit are clamped, as the physics world clamps its commands
    _, data = _tool("--joints", "0,0,0,0,0,0,0", "--world", "physics")
    assert data["setpoints"][3] == -0.0698


@pytest.mark.parametrize("args, field, words", [
    (("tdcr3", "--joints", "0,0,0,0,0,0,0,0,0", "--world", "physics", "--gravity", "0,9"), "--gravity",
     "one number or three"),
    (("panda", "--joints", "0,0,0,0,0,0,0", "--world", "phyiscs"), "--world", "did you mean 'physics'"),
    (("panda", "--joints", "0,0,0,0,0,0,0", "--payload", "1"), "--payload", "only with --world physics"),
    (("panda", "--joints", "0,0,0,0,0,0,0", "--world", "physics", "--payload", "-1"), "--payload",
     "greater than or equal to 0"),
    (("panda", "--joints", "0,0,0,0,0,0,0", "--world", "physics", "--gravity", "nan"), "--gravity", "finite"),
])
def test_bad_physics_options_of_fk_exit_2(args, field, words):
    code, _, err = run("robots", "fk", *args)
    line = err.strip()
    assert code == 2 and "\n" not in line and line.startswith(f"error: {field}: ") and words in line


# ------------------------------------------------------------------- light commands


def test_list_show_and_add_import_no_torch(tmp_path):
    """`robots list` and `robots show` read the files alone (no torch, pytorch-kinematics or
    yourdfpy, so they start in a fraction of a second); `robots add` checks a file without
    building its kinematics."""
    from .test_urdf_mimic import ROLL_CHAINED, _arm

    arm = tmp_path / "arm.urdf"
    arm.write_text(_arm(ROLL_CHAINED))
    reg = tmp_path / "reg"
    run = ("from typer.testing import CliRunner\nfrom kmfbench.cli import app\n"
           "def run(*args):\n    res = CliRunner().invoke(app, [str(a) for a in args], "
           f"env={{'KMFBENCH_ROBOTS': {str(reg)!r}}})\n    assert res.exit_code == 0, res.output\n")
    show = (run + "from kmfbench.robots import registry\nrun('robots', 'list')\n"
            f"for name in [*registry.robot_files(), {str(arm)!r}]:\n    run('robots', 'show', name)\n")
    heavy = ("torch", "pytorch_kinematics", "yourdfpy", "trimesh")
    assert loaded_after(show, heavy) == []
    add = (run + f"run('robots', 'add', {str(ROBOTS / 'tdcr3.tdcr.yaml')!r}, '--name', 'c')\n"
           f"run('robots', 'add', {str(arm)!r}, '--name', 'a')\n")
    assert loaded_after(add, ("torch", "pytorch_kinematics")) == []
    assert sorted(p.name for p in reg.iterdir()) == ["a.urdf", "c.tdcr.yaml"]


def test_show_prints_the_limits_and_units_that_the_kinematics_use(tmp_path):
    """What `robots show` reads from the file alone (its structure) is what the loaded robot
    computes with, for every registered robot and a URDF with revolute joints with and
    without limits, a continuous joint with limits, a prismatic joint and mimic joints."""
    from kmfbench.robots import registry

    from .test_urdf_mimic import _joint, _urdf

    arm = tmp_path / "arm.urdf"
    arm.write_text(_urdf(["a", "b", "c", "d", "e", "f"], [
        _joint("j1", "a", "b"), _joint("j2", "b", "c", limit=False), _joint("j3", "c", "d", kind="continuous"),
        _joint("j4", "d", "e", kind="prismatic"),
        _joint("j5", "e", "f", mimic='<mimic joint="j1" multiplier="-0.5" offset="0.1"/>')]))
    for name in [*registry.robot_files(), str(arm)]:
        s, robot = registry.structure(name), registry.load(name)
        assert s.joint_names == robot.joint_names and s.units == robot.units, name
        assert s.limits == list(zip(robot.lower.tolist(), robot.upper.tolist())), name
        if s.continuum:
            assert s.radii == robot.unit_scale.tolist() and s.unit == robot.unit, name
    s = registry.structure(str(arm))
    assert s.joint_names == ["j1", "j2", "j3", "j4"] and s.units == ["rad", "rad", "rad", "m"]
    assert s.limits == [(-2.0, 2.0), (-math.inf, math.inf), (-math.inf, math.inf), (-2.0, 2.0)]
    code, out, _ = run("robots", "show", arm)
    assert code == 0 and "  j2  [-inf, +inf] rad" in out and "  j5  = -0.5 * j1 +0.1" in out

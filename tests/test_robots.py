"""Robots: DH tables to URDF to FK, each against an independent reference."""

import math
from pathlib import Path

import numpy as np
import pytest
import torch
import yaml
import yourdfpy

from kmfbench import dq
from kmfbench.robots import dh, registry
from kmfbench.robots.model import Robot

from .reference import dh_reference, fd_jacobian, paper_target, ry

ROBOTS = Path(__file__).resolve().parents[1] / "robots"
F64 = torch.float64


def random_table(rng, convention, n):
    rows = []
    for _ in range(n):
        prismatic = rng.random() < 0.3
        row = {"type": "prismatic" if prismatic else "revolute",
               "d": float(rng.uniform(-0.3, 0.3)), "theta": float(rng.uniform(-3, 3)),
               "a": float(rng.uniform(-0.3, 0.3)), "alpha": float(rng.uniform(-3, 3))}
        if prismatic or rng.random() < 0.5:
            row.update(lower=-1.0, upper=1.0)
        rows.append(row)
    base = {"xyz": rng.uniform(-1, 1, 3).tolist(), "rpy": rng.uniform(-3, 3, 3).tolist()}
    tool = {"xyz": rng.uniform(-1, 1, 3).tolist(), "rpy": rng.uniform(-3, 3, 3).tolist()}
    return {"name": "rand", "convention": convention, "base": base, "tool": tool, "joints": rows}


@pytest.mark.parametrize("convention", ["standard", "modified"])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_urdf_fk_matches_dh_product(tmp_path, convention, seed):
    rng = np.random.default_rng(seed)
    spec = random_table(rng, convention, n=int(rng.integers(2, 8)))
    path = tmp_path / "t.dh.yaml"
    path.write_text(yaml.safe_dump(spec))
    urdf = dh.write_urdf(dh.load_table(path), tmp_path / "t.urdf")
    robot = Robot(urdf)
    n = len(spec["joints"])
    assert robot.joint_names == [f"joint_{i}" for i in range(1, n + 1)]
    q = rng.uniform(-1, 1, (16, n))
    links = [f"link_{i}" for i in range(n + 1)] + ["tool"]
    T = robot.fk_matrices(torch.tensor(q, dtype=F64), links).numpy()
    for b in range(len(q)):
        ref = dh_reference(spec["joints"], convention, q[b], spec["base"], spec["tool"])
        np.testing.assert_allclose(T[b], np.stack(ref), atol=1e-12)


def test_kmf9_is_the_papers_table_1():
    table = dh.load_table(ROBOTS / "kmf9.dh.yaml")
    assert table.convention == "standard" and len(table.joints) == 9
    assert [j.a for j in table.joints] == [0.05] * 9 and {j.d for j in table.joints} == {0.0}
    signs = [round(j.alpha / 1.5708) for j in table.joints]
    assert signs == [1, 1, -1, 1, -1, 1, -1, 1, 0]


def test_a_kmf9_segment_has_another_solution_for_its_rotation():
    # (a + pi, -b, c + pi) on a segment's three joints: the same rotation of the link at its
    # end (within the rounding of alpha = 1.5708 to pi/2), its position about 0.2 m away
    robot = registry.load("kmf9")
    g = torch.Generator().manual_seed(0)
    for seg, link in enumerate(["link_3", "link_6", "link_9"]):
        q = torch.rand(20, 9, generator=g, dtype=torch.float64) * 2 - 1
        f = q.clone()
        j = slice(3 * seg, 3 * seg + 3)
        f[:, j] = q[:, j] * torch.tensor([1.0, -1.0, 1.0], dtype=torch.float64) \
            + torch.tensor([math.pi, 0.0, math.pi], dtype=torch.float64)
        pos_mm, rot_deg = dq.pose_error(robot.fk(q, [link]), robot.fk(f, [link]))
        assert rot_deg.max() < 0.01
        assert 150 < pos_mm.min() and pos_mm.max() < 250


def test_paper_target_is_reached_from_home_with_the_identity_base():
    """The paper prints home (0, 0, 0.45); standard DH at q = 0 gives (0.45, 0, 0).

    Only the identity-base reading makes the paper's target reachable with the last two
    joints from home (its 2-DoF experiment): at q8 = 0.7, q9 = -0.5 rad up to the
    4-digit rounding of the printed target.
    """
    robot = registry.load("kmf9")
    home = dq.to_matrix(robot.fk(torch.zeros(1, 9, dtype=F64), ["link_9"]))[0, 0]
    np.testing.assert_allclose(home[:3, 3], [0.45, 0, 0], atol=1e-12)
    roll = dq.quat_to_euler_zyx(dq.matrix_to_quat(home[:3, :3]))[2]
    assert float(roll.abs()) == pytest.approx(math.pi, abs=1e-4)
    target = paper_target()
    q = torch.zeros(1, 9, dtype=F64)
    q[0, 7:] = torch.tensor([0.7, -0.5])
    pos_mm, rot_deg = dq.pose_error(robot.fk(q, ["link_9"])[0, 0], target)
    assert float(pos_mm) < 0.06 and float(rot_deg) < 0.01
    # the other reading: a base turned so that home is at (0, 0, 0.45) (x -> z)
    g = torch.linspace(-math.pi, math.pi, 181, dtype=F64)
    qq = torch.zeros(181 * 181, 9, dtype=F64)
    qq[:, 7], qq[:, 8] = [a.flatten() for a in torch.meshgrid(g, g, indexing="ij")]
    T = robot.fk_matrices(qq, ["link_9"])[:, 0]
    base = torch.tensor(ry(-math.pi / 2), dtype=F64)
    assert torch.allclose((base @ home)[:3, 3], torch.tensor([0, 0, 0.45], dtype=F64), atol=1e-12)
    turned = dq.from_matrix(base @ T)
    assert float(dq.dist(turned, target.expand_as(turned)).min()) > 0.1


def _yourdfpy_fk(urdf, robot, q, links):
    """yourdfpy's poses of ``links`` at ``q``: each link in its parent's frame (its joint's
    transform, by yourdfpy), chained from the base link. (``get_transform(link, base)`` gives
    the same product, but orders it by a search cubic in the chain's length: seconds per link
    of snake50.)"""
    cfg = {name: float(v) for name, v in zip(robot.joint_names, q)}
    urdf.update_cfg(np.array([cfg[n] for n in urdf.actuated_joint_names]))
    parent = {j.child: j.parent for j in urdf.robot.joints}
    poses = {urdf.base_link: np.eye(4)}

    def pose(link):
        if link not in poses:
            poses[link] = pose(parent[link]) @ urdf.get_transform(link, parent[link])
        return poses[link]

    return np.stack([pose(link) for link in links])


@pytest.mark.parametrize("name", sorted(p.stem for p in ROBOTS.glob("*.urdf")))
def test_every_shipped_robot_loads_and_matches_yourdfpy(name):
    robot = registry.load(name)
    assert robot.n_joints >= 2
    rng = np.random.default_rng(7)
    lo = np.maximum(robot.lower.numpy(), -math.pi)
    hi = np.minimum(robot.upper.numpy(), math.pi)
    q = rng.uniform(lo, hi, (4, robot.n_joints))
    links = robot.link_names
    T = robot.fk_matrices(torch.tensor(q, dtype=F64), links).numpy()
    urdf = yourdfpy.URDF.load(str(robot.path), load_meshes=False)
    for b in range(len(q)):
        np.testing.assert_allclose(T[b], _yourdfpy_fk(urdf, robot, q[b], links), atol=1e-12)


@pytest.mark.parametrize("name", sorted(p.stem for p in ROBOTS.glob("*.dh.yaml")))
def test_shipped_urdf_is_generated_from_its_dh_table(tmp_path, name):
    stem = name.removesuffix(".dh")
    table = dh.load_table(ROBOTS / f"{stem}.dh.yaml")
    out = dh.write_urdf(table, tmp_path / f"{stem}.urdf", source=f"robots/{stem}.dh.yaml")
    assert out.read_text() == (ROBOTS / f"{stem}.urdf").read_text()
    assert table.source, "each shipped DH table cites where it comes from"


def test_batched_fk_equals_one_by_one():
    robot = registry.load("panda")
    q = torch.tensor(np.random.default_rng(3).uniform(-1, 1, (50, 7)), dtype=F64)
    links = ["link_3", "link_5", "tool"]
    batched = robot.fk(q, links)
    single = torch.cat([robot.fk(q[i:i + 1], links) for i in range(50)])
    assert batched.shape == (50, 3, 8)
    assert torch.equal(batched, single)


@pytest.mark.parametrize("name", ["kmf9", "panda", "ur5"])
def test_jacobian_matches_finite_differences_and_pytorch_kinematics(name):
    robot = registry.load(name)
    rng = np.random.default_rng(5)
    q = torch.tensor(rng.uniform(-1, 1, (3, robot.n_joints)), dtype=F64)
    if name == "panda":
        q = robot.clamp(q + torch.tensor([0, 0, 0, -1.5, 0, 1.5, 0], dtype=F64))
    links = [robot.end_link, robot.link_names[len(robot.link_names) // 2]]
    J = robot.jacobian(q, links)
    assert torch.allclose(J, fd_jacobian(robot, q, links), atol=1e-8)
    import pytorch_kinematics as pk
    serial = pk.SerialChain(robot.chain, robot.end_link, dtype=F64)
    assert torch.allclose(J[:, 0], serial.jacobian(q), atol=1e-12)


@pytest.mark.parametrize("name", ["kmf9", "panda", "ur5", "snake50", "tdcr2", "tdcr3"])
def test_the_forward_kinematics_of_rows_alone_are_those_rows_of_the_batch_bit_for_bit(name):
    """The kinematic world computes the poses of an episode's active rows only, so that the
    tail of a batch costs what its active episodes cost: the rows must come out with the
    same last digits alone as in any batch (a single row included)."""
    robot = registry.load(name)
    points = robot.link_names[1:] if robot.continuum else [robot.chain_point(f) for f in (1 / 3, 2 / 3, 1.0)]
    g = torch.Generator().manual_seed(3)
    q = torch.rand(300, robot.n_joints, generator=g, dtype=torch.float64) * 2 - 1
    batch = robot.fk(q, points)
    for k in [1, 2, 3, 5, 8, 17, 299]:
        rows = torch.randperm(300, generator=g)[:k].sort().values
        assert torch.equal(robot.fk(q[rows], points), batch[rows]), k

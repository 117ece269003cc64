"""Tendon-driven continuum robots: constant-curvature kinematics against independent
numpy references, autograd Jacobians against finite differences, the registry, bad files."""

import math
from pathlib import Path

import numpy as np
import pytest
import torch
import yaml

from kmfbench import dq
from kmfbench.errors import KmfbenchError
from kmfbench.robots import registry
from kmfbench.robots.continuum import ContinuumRobot, cos_c, sin_c

F64 = torch.float64
ROBOTS = Path(__file__).resolve().parents[1] / "robots"


def write(tmp_path, segments, name="arm", **extra):
    path = tmp_path / f"{name}.tdcr.yaml"
    path.write_text(yaml.safe_dump({"name": name, "segments": segments, **extra}))
    return path


def seg(length=0.1, radius=0.01, tendons=3, offset=0.0, max_pull=0.02):
    return {"length": length, "tendon_radius": radius, "tendons": tendons, "offset": offset,
            "max_pull": max_pull}


# ------------------------------------------------------------- independent numpy model


def np_rz(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def np_ry(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def ref_bends(segments, u):
    """Least-squares bends (theta, phi) of each segment from actuator values (rad of bend)."""
    rows, pulls = [], []
    S = len(segments)
    k = 0
    for j, sg in enumerate(segments):
        r = sg["tendon_radius"]
        for i in range(sg["tendons"]):
            beta = sg["offset"] + 2 * math.pi * i / sg["tendons"]
            row = np.zeros(2 * S)
            for m in range(j + 1):
                row[2 * m:2 * m + 2] = r * math.cos(beta), r * math.sin(beta)
            rows.append(row)
            pulls.append(u[k] * r)
            k += 1
    kappa = np.linalg.lstsq(np.array(rows), np.array(pulls), rcond=None)[0].reshape(S, 2)
    return [(math.hypot(kx, ky), math.atan2(ky, kx)) for kx, ky in kappa]


def ref_poses_exact(segments, u):
    """Ends of the segments: products of Rz(phi) Ry(theta) Rz(-phi) and the arc's chord."""
    T, out = np.eye(4), []
    for sg, (theta, phi) in zip(segments, ref_bends(segments, u)):
        A = np.eye(4)
        A[:3, :3] = np_rz(phi) @ np_ry(theta) @ np_rz(-phi)
        l = sg["length"]
        if theta == 0:
            A[:3, 3] = (0, 0, l)
        else:
            A[:3, 3] = (l / theta) * np.array([math.cos(phi) * (1 - math.cos(theta)),
                                               math.sin(phi) * (1 - math.cos(theta)), math.sin(theta)])
        T = T @ A
        out.append(T)
    return np.array(out)


def hat(w):
    return np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])


def ref_poses_integrated(segments, u, steps=400):
    """Ends of the segments: RK4 along the backbone, dR/ds = R [w]x, dp/ds = R e_z, with the
    body curvature w = theta / l (-sin phi, cos phi, 0) constant in each segment."""
    R, p, out = np.eye(3), np.zeros(3), []
    e3 = np.array([0, 0, 1.0])
    for sg, (theta, phi) in zip(segments, ref_bends(segments, u)):
        l = sg["length"]
        W = hat(theta / l * np.array([-math.sin(phi), math.cos(phi), 0.0]))
        h = l / steps
        for _ in range(steps):
            k1R, k1p = R @ W, R @ e3
            R2 = R + 0.5 * h * k1R
            k2R, k2p = R2 @ W, R2 @ e3
            R3 = R + 0.5 * h * k2R
            k3R, k3p = R3 @ W, R3 @ e3
            R4 = R + h * k3R
            k4R, k4p = R4 @ W, R4 @ e3
            R = R + h / 6 * (k1R + 2 * k2R + 2 * k3R + k4R)
            p = p + h / 6 * (k1p + 2 * k2p + 2 * k3p + k4p)
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = R, p
        out.append(T)
    return np.array(out)


def random_q(robot, B, seed, spread=1.0):
    g = torch.Generator().manual_seed(seed)
    return spread * (2 * torch.rand(B, robot.n_joints, generator=g, dtype=F64) - 1) * robot.upper


def fd_jacobian(robot, q, links, h=1e-6):
    """Central differences of fk_matrices: rows (v, omega) from dT and R."""
    cols = []
    for m in range(robot.n_joints):
        e = torch.zeros_like(q)
        e[:, m] = h
        Tp, Tm = robot.fk_matrices(q + e, links), robot.fk_matrices(q - e, links)
        dT = (Tp - Tm) / (2 * h)
        R = robot.fk_matrices(q, links)[..., :3, :3]
        W = dT[..., :3, :3] @ R.transpose(-1, -2)
        w = torch.stack((W[..., 2, 1], W[..., 0, 2], W[..., 1, 0]), dim=-1)
        cols.append(torch.cat((dT[..., :3, 3], w), dim=-1))
    return torch.stack(cols, dim=-1)


SPEC3 = yaml.safe_load((ROBOTS / "tdcr3.tdcr.yaml").read_text())["segments"]
MIXED = [seg(0.12, 0.008, 3, 0.2, 0.012), seg(0.09, 0.011, 4, -0.5, 0.017), seg(0.07, 0.006, 5, 1.1, 0.01)]
# two-tendon segments bend in their plane only: the least-norm bends couple the segments
PLANAR = [seg(0.1, 0.01, 2, 0.0, 0.015), seg(0.08, 0.02, 2, 1.0, 0.03), seg(0.06, 0.01, 3, 1.0, 0.015)]


# ------------------------------------------------------------------------ single segment


@pytest.mark.parametrize("tendon", [0, 1, 2])
def test_one_pulled_tendon_bends_one_segment_into_the_arc_towards_it(tmp_path, tendon):
    offset, l = 0.3, 0.15
    robot = ContinuumRobot(write(tmp_path, [seg(l, 0.01, 3, offset, 0.03)]))
    u = torch.zeros(1, 3, dtype=F64)
    u[0, tendon] = 1.2
    T = robot.fk_matrices(u, ["seg_1"])[0, 0].numpy()
    theta, phi = 2 * 1.2 / 3, offset + 2 * math.pi * tendon / 3  # least squares: 2u/n towards it
    tip = (l / theta) * np.array([math.cos(phi) * (1 - math.cos(theta)), math.sin(phi) * (1 - math.cos(theta)),
                                  math.sin(theta)])
    tangent = np.array([math.cos(phi) * math.sin(theta), math.sin(phi) * math.sin(theta), math.cos(theta)])
    assert np.abs(T[:3, 3] - tip).max() < 1e-15
    assert np.abs(T[:3, 2] - tangent).max() < 1e-15
    assert np.abs(T[:3, :3] - np_rz(phi) @ np_ry(theta) @ np_rz(-phi)).max() < 1e-15
    kappa = robot.bends(u)[0, 0]
    assert torch.allclose(kappa, torch.tensor([theta * math.cos(phi), theta * math.sin(phi)], dtype=F64),
                          atol=1e-15)


def test_consistent_pulls_bend_by_their_value_and_the_common_mode_does_nothing(tmp_path):
    beta = [0.4 + 2 * math.pi * i / 5 for i in range(5)]
    robot = ContinuumRobot(write(tmp_path, [seg(0.1, 0.004, 5, 0.4, 0.01)]))
    theta, phi = 0.9, -2.0
    u = torch.tensor([[theta * math.cos(b - phi) for b in beta]], dtype=F64)
    kappa = robot.bends(u)[0, 0]
    assert torch.allclose(kappa, torch.tensor([theta * math.cos(phi), theta * math.sin(phi)], dtype=F64),
                          atol=1e-15)
    # the pulls in m are the shortenings r theta cos(beta - phi)
    assert torch.allclose(robot.pulls(u), 0.004 * u) and robot.unit_scale.tolist() == [0.004] * 5
    assert robot.units == ["rad of bend"] * 5 and robot.unit == "rad of bend"
    T0 = robot.fk_matrices(u, ["seg_1"])
    assert torch.allclose(robot.fk_matrices(u + 0.7, ["seg_1"]), T0, atol=1e-15)
    assert torch.allclose(robot.fk_matrices(torch.full((1, 5), 0.7, dtype=F64), ["seg_1"])[0, 0],
                          torch.tensor([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0.1], [0, 0, 0, 1]], dtype=F64),
                          atol=1e-15, rtol=0)


def test_the_common_mode_of_any_segment_of_tdcr3_moves_nothing():
    robot = registry.load("tdcr3")
    q = random_q(robot, 5, seed=4)
    pts = robot.link_names
    T = robot.fk_matrices(q, pts)
    for j in range(3):
        shifted = q.clone()
        shifted[:, 3 * j:3 * j + 3] += 0.5
        assert torch.allclose(robot.fk_matrices(shifted, pts), T, atol=1e-15)
    straight = robot.fk_matrices(torch.full((1, 9), -0.3, dtype=F64), ["seg_3"])[0, 0]
    assert torch.allclose(straight[:3, 3], torch.tensor([0, 0, 0.3], dtype=F64), atol=1e-16)


# --------------------------------------------------------------- against the references


@pytest.mark.parametrize("segments", [SPEC3, MIXED, PLANAR], ids=["tdcr3", "mixed", "planar"])
def test_poses_match_the_product_of_the_arcs_and_the_integrated_backbone(tmp_path, segments):
    robot = ContinuumRobot(write(tmp_path, segments))
    q = random_q(robot, 6, seed=1)
    q[0] = 0.0  # straight
    q[1, :segments[0]["tendons"]] = 0.0  # the first segment straight, the others bent
    T = robot.fk_matrices(q, robot.link_names[1:]).numpy()
    assert np.all(robot.fk_matrices(q, ["base"]).numpy() == np.eye(4))
    for b in range(q.shape[0]):
        exact = ref_poses_exact(segments, q[b].numpy())
        assert np.abs(T[b] - exact).max() < 1e-12
    for b in (0, 2, 3):
        integrated = ref_poses_integrated(segments, q[b].numpy())
        assert np.abs(T[b, :, :3, 3] - integrated[:, :3, 3]).max() < 1e-9
        assert np.abs(T[b, :, :3, :3] - integrated[:, :3, :3]).max() < 1e-9
    bent = np.abs(T[2, -1, :3, 3] - [0, 0, sum(s["length"] for s in segments)]).max()
    assert bent > 0.01  # the random pose is far from straight: the comparison means something


def test_dual_quaternions_are_the_matrices():
    robot = registry.load("tdcr3")
    q = random_q(robot, 8, seed=2)
    x = robot.fk(q, ["seg_1", "seg_3"])
    assert x.shape == (8, 2, 8) and bool((x[..., 0] >= 0).all())
    assert torch.allclose(dq.to_matrix(x), robot.fk_matrices(q, ["seg_1", "seg_3"]), atol=1e-14)


def test_series_helpers_are_exact_and_smooth_across_the_branch():
    s = torch.tensor([0.0, 1e-12, 1e-6, 1e-3, 0.00999999, 0.01, 0.0100001, 0.5, 2.0, 9.0], dtype=F64,
                     requires_grad=True)
    t = np.sqrt(s.detach().numpy())
    with np.errstate(invalid="ignore", divide="ignore"):
        f1 = np.where(t > 0, np.sin(t) / t, 1.0)
        vers = 2 * np.sin(t / 2) ** 2  # 1 - cos t without the cancellation
        f2 = np.where(t > 0, vers / t ** 2, 0.5)
        d1 = np.where(t > 0, (t * np.cos(t) - np.sin(t)) / (2 * t ** 3), -1 / 6)
        d2 = np.where(t > 0, (t * np.sin(t) - 2 * vers) / (2 * t ** 4), -1 / 24)
    for fn, value, deriv in ((sin_c, f1, d1), (cos_c, f2, d2)):
        y = fn(s)
        (g,) = torch.autograd.grad(y.sum(), s)
        assert np.abs(y.detach().numpy() - value)[4:].max() < 1e-15
        assert float(y[0].detach()) == value[0]
        # the closed-form derivative loses digits to cancellation at small s: compare there loosely
        assert np.abs(g.numpy() - deriv)[[0, 5, 6, 7, 8, 9]].max() < 1e-11
        assert bool(torch.isfinite(g).all())


# --------------------------------------------------------------------------- Jacobians


@pytest.mark.parametrize("where", ["random", "home", "one straight", "planar"])
def test_autograd_jacobian_matches_finite_differences(tmp_path, where):
    robot = ContinuumRobot(write(tmp_path, PLANAR if where == "planar" else MIXED))
    q = random_q(robot, 3, seed=5)
    if where == "home":
        q = torch.zeros(2, robot.n_joints, dtype=F64)
    elif where == "one straight":
        q[:, 3:7] = 0.0
        q[:, :3] = 0.2  # the common mode only: segment 1 straight; segment 2 gets -K_1 = 0
    pts = robot.link_names[1:]
    J = robot.jacobian(q, pts)
    assert J.shape == (q.shape[0], 3, 6, robot.n_joints) and bool(torch.isfinite(J).all())
    assert torch.allclose(J, fd_jacobian(robot, q, pts), atol=1e-8)
    assert float(J.abs().max()) > 0.01


def test_gradient_at_the_straight_home_pose_is_finite_and_right():
    robot = registry.load("tdcr3")
    q = torch.zeros(1, 9, dtype=F64, requires_grad=True)
    tip = robot.fk_matrices(q, ["seg_3"])[0, 0, :3, 3]
    (g,) = torch.autograd.grad(tip[0], q)
    assert bool(torch.isfinite(g).all())
    # at home, a bend kx of segment k (rad) moves the tip along x by kx (l_k / 2 + the length after it)
    P = robot.bends(torch.eye(9, dtype=F64))  # (M, S, 2): d kappa / d u
    expect = sum(P[:, k, 0] * (0.1 / 2 + 0.1 * (2 - k)) for k in range(3))
    assert torch.allclose(g[0], expect, atol=1e-15)
    assert torch.allclose(robot.jacobian(q.detach(), ["seg_3"])[0, 0, 0], expect, atol=1e-15)


def test_joints_moving_is_where_the_jacobian_is_not_zero(tmp_path):
    for robot in (registry.load("tdcr2"), registry.load("tdcr3"), ContinuumRobot(write(tmp_path, PLANAR))):
        q = random_q(robot, 4, seed=6)
        J = robot.jacobian(q, robot.link_names)
        for p, link in enumerate(robot.link_names):
            moving = torch.tensor(robot.joints_moving(link))
            col = J[:, p].abs().amax(dim=(0, 1))
            assert bool((col[~moving] == 0).all())
            assert bool((col[moving] > 1e-4).all())
    robot = registry.load("tdcr3")
    # a tendon of segment j moves seg_j and the points after it, never those before it
    assert robot.joints_moving("seg_1") == [True] * 3 + [False] * 6
    assert robot.joints_moving("seg_2") == [True] * 6 + [False] * 3
    assert robot.joints_moving("seg_3") == [True] * 9 and robot.joints_moving("base") == [False] * 9
    from kmfbench import episode

    assert episode.structure(robot, ["seg_2"], [0, 4, 8]).tolist() == [[True, True, False]]
    # out of their plane two-tendon segments follow the tendons of the later segments
    planar = ContinuumRobot(write(tmp_path, PLANAR))
    assert planar.joints_moving("seg_1") == [True, True, True, True, False, True, True]


# ------------------------------------------------------------------ batches, dtypes, use


def test_batched_fk_is_one_by_one_and_float32_works():
    robot = registry.load("tdcr3")
    q = random_q(robot, 7, seed=7)
    pts = ["seg_3", "seg_1"]
    x, J = robot.fk(q, pts), robot.jacobian(q, pts)
    for b in range(7):
        assert torch.allclose(robot.fk(q[b:b + 1], pts), x[b:b + 1], atol=1e-15, rtol=0)
        assert torch.allclose(robot.jacobian(q[b], pts)[0], J[b], atol=1e-15, rtol=0)
    r32 = robot.to(dtype=torch.float32)
    assert r32.dtype == torch.float32 and r32.lower.dtype == torch.float32 and robot.dtype == F64
    x32 = r32.fk(q.float(), pts)
    assert x32.dtype == torch.float32 and torch.allclose(x32.double(), x, atol=1e-5)
    J32 = r32.jacobian(torch.zeros(2, 9), pts)
    assert J32.dtype == torch.float32 and bool(torch.isfinite(J32).all())
    assert torch.allclose(J32.double(), robot.jacobian(torch.zeros(2, 9, dtype=F64), pts), atol=1e-6)


@pytest.mark.skipif(not torch.cuda.is_available(), reason="needs a CUDA device")
def test_on_a_cuda_device_it_matches_the_cpu():
    robot = registry.load("tdcr3")
    gpu = robot.to("cuda")
    q = random_q(robot, 16, seed=11)
    pts = ["seg_1", "seg_3"]
    assert gpu.zero_config().is_cuda and gpu.device.type == "cuda" and robot.device.type == "cpu"
    x, J = gpu.fk(q.cuda(), pts), gpu.jacobian(q.cuda(), pts)
    assert x.is_cuda and torch.allclose(x.cpu(), robot.fk(q, pts), atol=1e-13)
    assert torch.allclose(J.cpu(), robot.jacobian(q, pts), atol=1e-12)
    assert gpu.modified({"seg_1": 1.2}).lengths.is_cuda


def test_robot_interface_limits_names_and_changes():
    robot = registry.load("tdcr3")
    assert robot.joint_names[:4] == ["t1_1", "t1_2", "t1_3", "t2_1"] and robot.n_joints == 9
    assert robot.end_link == "seg_3" and robot.has_limits and robot.describe_links() == "base, seg_1..seg_3"
    assert torch.allclose(robot.upper, torch.full((9,), 1.57, dtype=F64)) and torch.equal(robot.lower, -robot.upper)
    assert torch.equal(robot.zero_config(), torch.zeros(9, dtype=F64))
    assert torch.equal(robot.clamp(torch.full((1, 9), 5.0, dtype=F64)), robot.upper.unsqueeze(0))
    assert "Webster and Jones 2010" in robot.source
    with pytest.raises(KmfbenchError, match="has 9 actuators, got 2"):
        robot.check_joints(torch.zeros(1, 2), source="--joints")
    with pytest.raises(KmfbenchError, match="unknown link 'seg3'.*did you mean 'seg_3'"):
        robot.link_index("seg3", field="--link[0]")
    longer = robot.modified({"seg_2": 1.5})
    q = random_q(robot, 2, seed=8)
    spec = [dict(s) for s in SPEC3]
    spec[1]["length"] *= 1.5
    for b in range(2):
        exact = ref_poses_exact(spec, q[b].numpy())
        assert np.abs(longer.fk_matrices(q[b:b + 1], ["seg_1", "seg_2", "seg_3"])[0].numpy() - exact).max() < 1e-12
    assert robot.lengths.tolist() == [0.1] * 3  # the original is unchanged
    with pytest.raises(KmfbenchError, match="no joint offsets"):
        robot.modified(offset={"t1_1": 0.1})
    with pytest.raises(KmfbenchError, match="did you mean 'seg_2'"):
        robot.modified({"seg2": 1.1})
    assert robot.chain_point(0.5) == "seg_2" and robot.chain_point(1.0) == "seg_3"


def test_a_servo_reaches_targets_on_tdcr3():
    from kmfbench import controllers, episode

    robot = registry.load("tdcr3")
    q0 = random_q(robot, 4, seed=9, spread=0.4)
    q_t = robot.clamp(q0 + random_q(robot, 4, seed=10, spread=0.2))
    ep = episode.Episodes(robot=robot, points=["seg_3"], q0=q0, targets=robot.fk(q_t, ["seg_3"]),
                          seeds=list(range(4)), budget=40)
    res = episode.run(ep, controllers.make("oracle-servo"))
    assert bool(res.success.all())


# ------------------------------------------------------------------------------ registry


def test_registry_loads_shipped_continuum_robots_and_caches_them():
    files = registry.robot_files()
    assert files["tdcr3"].name == "tdcr3.tdcr.yaml" and files["tdcr2"].name == "tdcr2.tdcr.yaml"
    robot = registry.load("tdcr3")
    assert isinstance(robot, ContinuumRobot) and robot.name == "tdcr3" and registry.load("tdcr3") is robot
    assert registry.load("tdcr2").n_joints == 8
    assert registry.load(str(ROBOTS / "tdcr2.tdcr.yaml")).name == "tdcr2"
    assert registry.provenance("tdcr3")["robot"] == "tdcr3"
    assert registry.load("planar2").n_joints == 2  # URDFs as before
    with pytest.raises(KmfbenchError, match="no such continuum robot file"):
        registry.resolve(str(ROBOTS / "nothere.tdcr.yaml"))


def test_registry_add_validates_then_copies_and_finds_it(tmp_path, monkeypatch):
    reg = tmp_path / "reg"
    monkeypatch.setenv("KMFBENCH_ROBOTS", str(reg))
    src = write(tmp_path, MIXED, name="mixed")
    dest = registry.add(src, name="myarm")
    assert dest == reg / "myarm.tdcr.yaml" and registry.robot_files()["myarm"] == dest
    robot = registry.load("myarm")
    assert isinstance(robot, ContinuumRobot) and robot.name == "myarm" and robot.n_joints == 12
    with pytest.raises(KmfbenchError, match="robot 'myarm' already exists"):
        registry.add(src, name="myarm")
    with pytest.raises(KmfbenchError, match="already exists.*--force to shadow"):
        registry.add(src, name="tdcr3")
    assert registry.add(src, name="tdcr3", force=True) == reg / "tdcr3.tdcr.yaml"
    assert registry.all_robot_files()["tdcr3"][1].resolve() == (registry.SHIPPED_ROBOTS / "tdcr3.tdcr.yaml").resolve()
    assert registry.load("tdcr3").n_joints == 12
    # a URDF of that name in the same folder is replaced by force, not left in front of it
    registry.add(ROBOTS / "planar2.urdf", name="both")
    with pytest.raises(KmfbenchError, match="--force to replace"):
        registry.add(src, name="both")
    registry.add(src, name="both", force=True)
    assert not (reg / "both.urdf").exists() and isinstance(registry.load("both"), ContinuumRobot)
    bad = write(tmp_path, [seg(length=-1.0)], name="bad")
    with pytest.raises(KmfbenchError, match=r"bad\.tdcr\.yaml: segments\[0\]\.length"):
        registry.add(bad)
    assert not (reg / "bad.tdcr.yaml").exists()


# ----------------------------------------------------------------------------- bad files

GOOD = "name: x\nsegments:\n  - {length: 0.1, tendon_radius: 0.01, tendons: 3, max_pull: 0.01}\n"


@pytest.mark.parametrize("body, field, words", [
    ("name: x\nsegments: [\n", "line", "YAML syntax error"),
    ("name: x\nsegments:\n  - {length: 0.1, tendon_radius: 0.01, tendons: 3}\n", "segments[0].max_pull",
     "missing"),
    ("segments:\n  - {length: 0.1, tendon_radius: 0.01, tendons: 3, max_pull: 0.01}\n", "name", "missing"),
    (GOOD + "  - {length: '0.1', tendon_radius: 0.01, tendons: 3, max_pull: 0.01}\n", "segments[1].length",
     "valid number"),
    (GOOD + "  - {length: 0.1, tendon_radius: 0.01, tendons: 2.5, max_pull: 0.01}\n", "segments[1].tendons",
     "valid integer"),
    (GOOD + "  - {length: 0.0, tendon_radius: 0.01, tendons: 3, max_pull: 0.01}\n", "segments[1].length",
     "greater than 0"),
    (GOOD + "  - {length: 0.1, tendon_radius: -0.01, tendons: 3, max_pull: 0.01}\n", "segments[1].tendon_radius",
     "greater than 0"),
    (GOOD + "  - {length: 0.1, tendon_radius: 0.01, tendons: 1, max_pull: 0.01}\n", "segments[1].tendons",
     "greater than or equal to 2"),
    (GOOD + "  - {length: 0.1, tendon_radius: 0.01, tendons: 3, max_pull: 0}\n", "segments[1].max_pull",
     "greater than 0"),
    (GOOD + "  - {length: .nan, tendon_radius: 0.01, tendons: 3, max_pull: 0.01}\n", "segments[1].length",
     "finite"),
    (GOOD + "  - {length: 0.1, tendon_radius: 0.01, tendons: 3, max_pull: .inf}\n", "segments[1].max_pull",
     "finite"),
    ("name: x\nsegments: []\n", "segments", "at least 1"),
    (GOOD + "  - {length: 0.1, tendon_radius: 0.01, tendons: 3, max_pul: 0.01}\n", "segments[1]",
     "unknown key 'max_pul' (did you mean 'max_pull'?)"),
    (GOOD + "tool: 1\n", None, "unknown key 'tool'"),
    ("", None, "empty"),
])
def test_bad_files_name_the_file_and_the_field(tmp_path, body, field, words):
    path = tmp_path / "broken.tdcr.yaml"
    path.write_text(body)
    with pytest.raises(KmfbenchError) as info:
        ContinuumRobot(path)
    msg = str(info.value)
    assert "\n" not in msg and msg.startswith(f"{path}: ") and words in msg
    if field is not None:
        assert msg.startswith(f"{path}: {field}")
    with pytest.raises(KmfbenchError, match="broken.tdcr.yaml"):
        registry.load(str(path))


def test_traces_and_report_give_the_actuators_units_and_the_tendons_pulls_in_m(tmp_path):
    """A study on tdcr2 (tendon radius 0.01 m, tdcr2.tdcr.yaml) and kmf9: joints.csv says rad
    of bend for the tendons with their pulls (value x 0.01) in m, rad for kmf9's joints with
    the same values; the report says both."""
    from .clirun import cli

    study = tmp_path / "units.yaml"
    study.write_text("name: units\nrobots: [tdcr2, kmf9]\ncontrollers: [{name: broyden}]\n"
                     "tasks:\n  - name: random\n    targets: {random: {count: 2, seed: 1}}\nbudget: 15\n")
    code, _, err = cli("run", study, "--out", tmp_path / "out")
    assert code == 0, err
    import pandas as pd
    J = pd.read_csv(next((tmp_path / "out").glob("joints.csv*")))
    R = pd.read_csv(next((tmp_path / "out").glob("results.csv*")))
    robot = J["cell"].map(R.groupby("cell")["robot"].first())
    t, k = J[robot == "tdcr2"], J[robot == "kmf9"]
    assert set(t["unit"]) == {"rad of bend"} and set(t["physical_unit"]) == {"m"}
    assert set(t["joint"]) == {f"t{j}_{i}" for j in (1, 2) for i in range(1, 5)}
    assert np.allclose(t["physical"], 0.01 * t["value"], rtol=1e-5, atol=1e-9) and t["value"].abs().max() > 0.1
    assert set(k["unit"]) == {"rad"} and set(k["physical_unit"]) == {"rad"}
    assert np.array_equal(k["physical"], k["value"])
    report = (tmp_path / "out" / "report.md").read_text()
    assert "tdcr2: 8 actuators in rad of bend (a tendon's pull = value x its radius, 0.01 m)" in report
    assert "kmf9: 9 actuators in rad" in report

"""The loaded continuum plant: the backbone as an elastic rod (kmfbench.robots.rod), checked
against the closed form, the Euler-Bernoulli cantilever, an independent BVP solver of the
planar elastica (SciPy) and Bisshopp and Drucker's tabulated large deflections."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch
import yaml
from scipy.integrate import solve_bvp

from kmfbench import dq
from kmfbench.robots import registry
from kmfbench.robots.continuum import ContinuumRobot
from kmfbench.robots.rod import Rod
from tests.clirun import cli

EI, RHO = 0.0471238898038469, 0.05  # tdcr3's backbone: E = 60 GPa, r = 1 mm; kg/m


def write(tmp_path, segments, backbone, name="rod"):
    spec = {"name": name, "segments": segments}
    if backbone is not None:
        spec["backbone"] = backbone
    p = tmp_path / f"{name}.tdcr.yaml"
    p.write_text(yaml.safe_dump(spec))
    return p


def one_segment(tmp_path, length=0.3, EI=EI, rho=RHO):
    seg = {"length": length, "tendon_radius": 0.01, "tendons": 4, "max_pull": 0.0157}
    return ContinuumRobot(write(tmp_path, [seg], {"bending_stiffness": EI, "linear_density": rho}))


def tip(rod, u):
    return rod.transforms(u)[:, -1, :3, 3]


def planar_elastica(L, EI, kappa0, rho, mp, g):
    """An independent solver: the planar elastica in the x-z plane, the rod along +z at the
    base, theta its angle from z towards x, M its bending moment about y; the distal weight
    n(s) = (rho (L - s) + mp) g is explicit. Returns the tip's (x, z)."""
    g = np.asarray(g, float)

    def f(s, y):
        _, _, th, M = y
        n = (rho * (L - s) + mp)[None, :] * g[:, None]
        return np.vstack((np.sin(th), np.cos(th), kappa0 + M / EI, -(np.cos(th) * n[0] - np.sin(th) * n[1])))

    s = np.linspace(0.0, L, 200)
    y0 = np.zeros((4, len(s)))
    y0[1] = s
    sol = solve_bvp(f, lambda a, b: np.array([a[0], a[1], a[2], b[3]]), s, y0, tol=1e-10, max_nodes=100000)
    assert sol.success, sol.message
    x, z, _, _ = sol.sol(L)
    return x, z


def test_without_gravity_the_rod_is_the_constant_curvature_closed_form():
    robot = registry.load("tdcr3")
    rod = Rod(robot, gravity=(0.0, 0.0, 0.0))
    g = torch.Generator().manual_seed(3)
    q = (2 * torch.rand(16, robot.n_joints, generator=g, dtype=torch.float64) - 1) * robot.upper
    u, ok = rod.settle(q, payload=0.05)
    assert ok.all()
    err = (rod.transforms(u) - robot._all_transforms(q)).abs().max()
    assert err < 1e-12  # the pieces' exponentials compose into the arcs exactly
    L = float(robot.lengths.sum())
    assert (tip(rod, u) - robot.fk_matrices(q, ["seg_3"])[:, 0, :3, 3]).norm(dim=-1).max() < 0.005 * L


@pytest.mark.parametrize("elements", [5, 10])
def test_a_straight_rod_across_gravity_is_the_euler_bernoulli_cantilever(tmp_path, elements):
    robot = one_segment(tmp_path)
    L = 0.3
    straight = torch.zeros(1, 4, dtype=torch.float64)
    # under its own weight, w L^4 / 8 E I (small: gravity scaled down to 1/100)
    rod = Rod(robot, gravity=(-0.0981, 0.0, 0.0), elements=elements)
    u, ok = rod.settle(straight)
    w = RHO * 0.0981
    assert ok.all()
    assert float(-tip(rod, u)[0, 0]) == pytest.approx(w * L ** 4 / (8 * EI), rel=0.03)
    # under a tip load alone, P L^3 / 3 E I
    light = one_segment(tmp_path, rho=1e-12)
    rod = Rod(light, gravity=(-9.81, 0.0, 0.0), elements=elements)
    P = 0.001 * 9.81
    u, ok = rod.settle(straight, payload=0.001)
    assert ok.all()
    assert float(-tip(rod, u)[0, 0]) == pytest.approx(P * L ** 3 / (3 * EI), rel=0.03)


@pytest.mark.parametrize("alpha, dv, dh", [(1.0, 0.3017, 0.0564), (2.0, 0.4935, 0.1606), (5.0, 0.7138, 0.3876)])
def test_large_deflections_of_a_tip_loaded_cantilever_match_bisshopp_and_drucker(tmp_path, alpha, dv, dh):
    """Bisshopp and Drucker, "Large deflection of cantilever beams", Quart. Appl. Math. 3(3),
    272-275 (1945), their table: for P L^2 / E I = alpha, the tip's deflection across the rod
    dv / L and its shortening dh / L. From straight, cold: Newton's Levenberg shift and line
    search carry it."""
    seg = {"length": 1.0, "tendon_radius": 0.01, "tendons": 4, "max_pull": 0.0157}
    robot = ContinuumRobot(write(tmp_path, [seg], {"bending_stiffness": 1.0, "linear_density": 1e-12}))
    rod = Rod(robot, gravity=(-1.0, 0.0, 0.0), elements=40)
    u, ok = rod.settle(torch.zeros(1, 4, dtype=torch.float64), payload=alpha)
    assert ok.all()
    p = tip(rod, u)[0]
    assert float(-p[0]) == pytest.approx(dv, abs=1e-3)
    assert float(1.0 - p[2]) == pytest.approx(dh, abs=1e-3)
    assert abs(float(p[1])) < 1e-12  # planar


def test_a_bent_loaded_rod_matches_an_independent_elastica_solver(tmp_path):
    """A 0.3 m rod of a quarter of tdcr3's stiffness bent by its tendons towards +x (1.2
    rad), its weight and a 20 g payload pulling it along -x and -z (gravity (-6, 0, -7.8)
    m/s^2): the tip agrees with SciPy's solve_bvp on the planar elastica to 0.1 mm (of 0.3 m)."""
    robot = one_segment(tmp_path, EI=EI / 4)
    theta = 1.2
    q = torch.zeros(1, 4, dtype=torch.float64)
    q[0, 0] = theta  # the tendon at 0 rad, alone: bends the segment by 2 u / n = u / 2 towards +x
    q[0, 2] = -theta  # and the opposite one let out: together a bend of theta
    assert robot.bends(q)[0, 0].tolist() == pytest.approx([theta, 0.0])
    gx, gz = -6.0, -7.8
    rod = Rod(robot, gravity=(gx, 0.0, gz), elements=20)
    u, ok = rod.settle(q, payload=0.02)
    assert ok.all()
    x, z = planar_elastica(0.3, EI / 4, theta / 0.3, RHO, 0.02, (gx, gz))
    p = tip(rod, u)[0]
    sag = float((p - robot.fk_matrices(q, ["seg_1"])[0, 0, :3, 3]).norm())
    assert sag > 0.02  # a real load: 2 cm and more away from the closed form
    assert float(p[0]) == pytest.approx(x, abs=1e-4)
    assert float(p[2]) == pytest.approx(z, abs=1e-4)


def test_the_closed_form_gradient_and_hessian_are_the_energys():
    robot = registry.load("tdcr3")
    rod = Rod(robot, gravity=(0.3, -9.81, 2.0), elements=3)
    g = torch.Generator().manual_seed(0)
    q = 2 * torch.rand(3, robot.n_joints, generator=g, dtype=torch.float64) - 1
    u0 = rod.rest_curvature(q)
    u = u0 + 0.5 * torch.randn(u0.shape, generator=g, dtype=torch.float64)
    pay = torch.full((3,), 0.02, dtype=torch.float64)
    G, H = rod._grad_hess(u, u0, pay)

    def f(x, x0, mp):
        return rod._energy(x.view(1, rod.n, 3), x0.view(1, rod.n, 3), mp.view(1))[0]

    Ga = torch.func.vmap(torch.func.grad(f))(u.flatten(1), u0.flatten(1), pay)
    Ha = torch.func.vmap(torch.func.hessian(f))(u.flatten(1), u0.flatten(1), pay)
    assert (G - Ga).abs().max() < 1e-12 * Ga.abs().max()
    assert (H - Ha).abs().max() < 1e-8 * Ha.abs().max()
    assert (H - H.transpose(-1, -2)).abs().max() == 0


def test_an_episodes_rest_shape_is_the_same_alone_and_in_any_batch():
    robot = registry.load("tdcr3")
    rod = Rod(robot, gravity=(0.0, -9.81, 0.0))
    g = torch.Generator().manual_seed(1)
    q = 2 * torch.rand(7, robot.n_joints, generator=g, dtype=torch.float64) - 1
    pay = torch.tensor([0.0, 0.01, 0.05, 0.0, 0.02, 0.1, 0.0], dtype=torch.float64)
    u_all, ok = rod.settle(q, pay)
    assert ok.all()
    for rows in ([4], [0, 4], [6, 4, 2]):
        u, _ = rod.settle(q[rows], pay[rows])
        assert torch.equal(u, u_all[rows])


def test_robots_fk_prints_the_settled_rod(tmp_path):
    q = "0.5,0,0,0,0.3,0,0,0,0"
    kin = json.loads(cli("robots", "fk", "tdcr3", "--joints", q)[1])
    code, out, _ = cli("robots", "fk", "tdcr3", "--joints", q, "--world", "physics", "--gravity", "0,-9.81,0",
                       "--payload", "0.01")
    assert code == 0
    phys = json.loads(out)
    assert phys["settled"] and phys["gravity"] == [0.0, -9.81, 0.0]
    a = np.array(kin["links"]["seg_3"]["position"])
    b = np.array(phys["links"]["seg_3"]["position"])
    assert b[1] < a[1] - 0.02  # sagged along gravity by centimetres
    robot = registry.load("tdcr3")
    rod = Rod(robot, gravity=(0.0, -9.81, 0.0))
    u, _ = rod.settle(torch.tensor([[float(x) for x in q.split(",")]], dtype=torch.float64), 0.01)
    assert b.tolist() == pytest.approx(tip(rod, u)[0].tolist(), abs=1e-9)
    none = json.loads(cli("robots", "fk", "tdcr3", "--joints", q, "--world", "physics", "--gravity", "0")[1])
    assert none["links"]["seg_3"]["position"] == pytest.approx(kin["links"]["seg_3"]["position"], abs=1e-12)


def test_a_continuum_file_without_a_backbone_is_refused_by_the_physics_world(tmp_path):
    seg = {"length": 0.1, "tendon_radius": 0.01, "tendons": 3, "max_pull": 0.0157}
    path = write(tmp_path, [seg], None, name="bare")
    code, _, err = cli("robots", "fk", path, "--joints", "0,0,0", "--world", "physics")
    assert code == 2 and "--world" in err and "no backbone" in err
    study = tmp_path / "s.yaml"
    study.write_text(yaml.safe_dump({"name": "s", "robots": [str(path)], "world": {"name": "physics"},
                                     "controllers": [{"name": "kmf"}], "tasks": [{"name": "t", "targets": {
                                         "random": {"count": 2}}}]}))
    code, _, err = cli("run", study, "--out", tmp_path / "out")
    assert code == 2 and "robots[0]" in err and "no backbone" in err
    assert not (tmp_path / "out").exists()
    both = write(tmp_path, [seg], {"bending_stiffness": 0.05, "youngs_modulus": 6e10, "backbone_radius": 0.001,
                                   "linear_density": 0.05}, name="both")
    code, _, err = cli("robots", "show", both)
    assert code == 2 and "backbone" in err and "not both" in err


def test_the_physics_world_shows_the_sagged_rod_and_hands_the_references_the_closed_form():
    from kmfbench import episode, worlds
    from kmfbench.worlds.physics import settled_poses

    robot = registry.load("tdcr3")
    settings = {"gravity": [0.0, -9.81, 0.0], "payload": 0.01}
    g = torch.Generator().manual_seed(5)
    q = (2 * torch.rand(3, robot.n_joints, generator=g, dtype=torch.float64) - 1) * 0.7 * robot.upper
    points = ["seg_1", "seg_3"]
    targets = settled_poses(robot, q, points, settings)  # what the plant reaches at q: the targets
    ep = episode.Episodes(robot=robot, points=points, q0=q, targets=targets, seeds=[0, 1, 2], world="physics",
                          world_settings=settings)
    world = worlds.build(ep, calibrated=True)
    assert torch.equal(world.observe(), targets)  # at the targets' tendons, the plant is at the targets
    model = world.model().poses()
    assert torch.allclose(model, robot.fk(q, points), atol=0, rtol=0)  # the constant-curvature closed form
    sag = (dq.pose_error(model, world.observe())[0]).amax()
    assert sag > 10.0  # mm: the model does not know the rod sags
    cmd = torch.full((3, robot.n_joints), 0.05, dtype=torch.float64)
    told = world.actuate(cmd, torch.tensor([True, False, True]))
    assert torch.equal(told[1], torch.zeros(robot.n_joints, dtype=torch.float64))
    moved = settled_poses(robot, q[[0, 2]] + 0.05, points, settings)
    # warm from the last rest shape: the same to Newton's tolerance
    assert torch.allclose(world.observe()[[0, 2]], moved, atol=1e-10, rtol=0)
    assert torch.equal(world.observe()[1], targets[1])


def test_kmf_and_broyden_reach_on_the_loaded_rod_and_the_references_meet_the_same_targets(tmp_path):
    import pandas as pd

    study = tmp_path / "s.yaml"
    study.write_text(yaml.safe_dump({
        "name": "s", "robots": ["tdcr3"], "world": {"name": "physics", "gravity": [0, -9.81, 0], "payload": 0.01},
        "controllers": [{"name": "kmf"}, {"name": "broyden"}, {"name": "oracle-servo"}], "budget": 80,
        "sigma": 0.01, "traces": "none", "tasks": [{"name": "t", "targets": {"random": {"count": 2, "seed": 0}}}]}))
    code, _, err = cli("run", study, "--out", tmp_path / "out")
    assert code == 0, err
    df = pd.read_csv(tmp_path / "out" / "results.csv")
    assert (df.groupby("controller")["success"].mean() == 1.0).all()
    starts = df.groupby("controller")["start_dist"].apply(list)
    assert starts["kmf"] == starts["oracle-servo"] == starts["broyden"]

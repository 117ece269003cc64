"""Dual-quaternion algebra: identities as property tests, matrices as the reference."""

import math

import numpy as np
import pytest
import torch
from hypothesis import given, settings
from hypothesis import strategies as st

from kmfbench import dq

F64 = torch.float64
settings.register_profile("kmf", max_examples=60, deadline=None)
settings.load_profile("kmf")

coord = st.floats(-1.0, 1.0, allow_nan=False)
vec4 = st.tuples(coord, coord, coord, coord).filter(lambda v: sum(x * x for x in v) > 0.05)
vec3 = st.tuples(coord, coord, coord)
frac = st.floats(0.0, 1.0)


def quat(v):
    q = torch.tensor(v, dtype=F64)
    return q / q.norm()


def pose(r, t):
    return dq.from_pose(torch.tensor(t, dtype=F64), quat(r))


def same_pose(a, b, tol=1e-9):
    return torch.allclose(dq.to_matrix(a), dq.to_matrix(b), atol=tol)


def rot_matrix(axis, angle):
    return dq.quat_to_matrix(dq.qnormalize(torch.tensor(
        [math.cos(angle / 2), *(math.sin(angle / 2) * np.array(axis) / np.linalg.norm(axis))], dtype=F64)))


@given(vec4, vec3, vec4, vec3)
def test_product_matches_matrix_product(r1, t1, r2, t2):
    a, b = pose(r1, t1), pose(r2, t2)
    assert torch.allclose(dq.to_matrix(dq.mul(a, b)), dq.to_matrix(a) @ dq.to_matrix(b), atol=1e-12)
    assert same_pose(dq.mul(a, dq.conj(a)), dq.identity(dtype=F64))


@given(vec4, vec3)
def test_matrix_and_pose_round_trips(r, t):
    x = pose(r, t)
    y = dq.from_matrix(dq.to_matrix(x))
    assert float(y[0]) >= 0.0
    assert torch.allclose(y, x, atol=1e-12) or torch.allclose(y, -x, atol=1e-12)
    tt, rr = dq.to_pose(x)
    assert torch.allclose(tt, torch.tensor(t, dtype=F64), atol=1e-12)
    assert torch.allclose(rr, quat(r), atol=1e-12)
    # unit dual quaternion: |r| = 1 and <r, d> = 0 (Section 3.2)
    assert abs(float((x[:4] * x[4:]).sum())) < 1e-12


@given(vec4, vec3, vec4, vec3)
def test_rel_and_dist(r1, t1, r2, t2):
    a, b = pose(r1, t1), pose(r2, t2)
    assert torch.allclose(dq.rel(a, a), dq.identity(dtype=F64), atol=1e-12)
    assert float(dq.dist(a, a)) == pytest.approx(0.0, abs=1e-7)
    assert float(dq.dist(a, b)) == pytest.approx(float(dq.dist(b, a)), abs=1e-12)
    # eq. 12 written out: || vec8(identity) - vec8(canonical DQrel) ||
    explicit = (dq.identity(dtype=F64) - dq.canon(dq.rel(a, b))).norm()
    assert float(dq.dist(a, b)) == pytest.approx(float(explicit), abs=1e-10)
    # DQrel is the decoupled displacement: rotation in a's frame, translation in the world
    assert same_pose(dq.apply_rel(a, dq.rel(a, b)), b)
    assert torch.allclose(dq.translation(dq.rel(a, b)), dq.translation(b) - dq.translation(a))


@given(vec4, vec3)
def test_antipodal_quaternions_are_the_same_pose(r, t):
    a = pose(r, t)
    b = dq.from_pose(dq.translation(a), -a[:4])
    assert float(dq.dist(a, b)) == pytest.approx(0.0, abs=1e-7)
    pos, rot = dq.pose_error(a, b)
    assert float(pos) < 1e-9 and float(rot) < 1e-4


def test_dist_small_error_approximation_and_pose_error_units():
    a = dq.identity(dtype=F64)
    b = dq.from_pose(torch.tensor([0.003, 0.0, 0.004], dtype=F64),
                     dq.matrix_to_quat(rot_matrix([0, 0, 1], math.radians(1.0))))
    approx = math.hypot(math.radians(1.0) / 2, 0.005 / 2)
    assert float(dq.dist(a, b)) == pytest.approx(approx, rel=1e-4)
    pos, rot = dq.pose_error(a, b)
    assert float(pos) == pytest.approx(5.0) and float(rot) == pytest.approx(1.0)
    # the paper's sigma = 0.03 is about 6 cm of translation alone
    c = dq.from_pose(torch.tensor([0.06, 0, 0], dtype=F64), a[:4])
    assert float(dq.dist(a, c)) == pytest.approx(0.03)


@given(vec4, frac, frac)
def test_quaternion_powers(r, s1, s2):
    q = dq.qcanon(quat(r))
    one = torch.tensor([1.0, 0, 0, 0], dtype=F64)
    assert torch.allclose(dq.qpow(q, 0.0), one, atol=1e-12)
    assert torch.allclose(dq.qpow(q, 1.0), q, atol=1e-12)
    assert torch.allclose(dq.qmul(dq.qpow(q, s1), dq.qpow(q, s2)), dq.qpow(q, s1 + s2), atol=1e-10)
    # the angle scales: q^s turns by s times the (short) angle of q
    assert float(dq.qangle(dq.qpow(q, s1))) == pytest.approx(s1 * float(dq.qangle(q)), abs=1e-9)


@given(vec4, vec4, frac)
def test_slerp_eq_9(r1, r2, s):
    a, b = dq.qcanon(quat(r1)), quat(r2)
    assert torch.allclose(dq.qslerp(a, b, 0.0), a, atol=1e-12)
    assert float(dq.dist(dq.from_pose(torch.zeros(3, dtype=F64), dq.qslerp(a, b, 1.0)),
                         dq.from_pose(torch.zeros(3, dtype=F64), b))) < 1e-6
    # it turns by s times the (short) angle between a and b
    full = float(dq.qangle(dq.qmul(dq.qconj(a), b)))
    assert float(dq.qangle(dq.qmul(dq.qconj(a), dq.qslerp(a, b, s)))) == pytest.approx(s * full, abs=1e-9)


@given(vec4, vec3, frac, frac)
def test_screw_powers(r, t, s1, s2):
    x = pose(r, t)
    assert same_pose(dq.screw_pow(x, 0.0), dq.identity(dtype=F64))
    assert same_pose(dq.screw_pow(x, 1.0), x)
    assert same_pose(dq.mul(dq.screw_pow(x, s1), dq.screw_pow(x, s2)), dq.screw_pow(x, s1 + s2), 1e-9)


def test_screw_power_of_a_pure_rotation_about_an_offset_axis():
    # a half turn about the z axis through (1, 0, 0): x^0.5 is a quarter turn about it
    R = rot_matrix([0, 0, 1], math.pi / 2)
    c = torch.tensor([1.0, 0, 0], dtype=F64)
    T = torch.eye(4, dtype=F64)
    T[:3, :3] = R @ R
    T[:3, 3] = c - (R @ R) @ c
    half = dq.to_matrix(dq.screw_pow(dq.from_matrix(T), 0.5))
    assert torch.allclose(half[:3, :3], R, atol=1e-12)
    assert torch.allclose(half[:3, 3], c - R @ c, atol=1e-12)


@given(vec4, vec3, vec4, vec3, frac)
def test_sclerp_end_points_and_monotone_distance(r1, t1, r2, t2, s):
    a, b = pose(r1, t1), pose(r2, t2)
    for mode in ("decoupled", "screw"):
        assert same_pose(dq.sclerp(a, b, 0.0, mode), a)
        assert same_pose(dq.sclerp(a, b, 1.0, mode), b)
    d_s = float(dq.dist(a, dq.sclerp(a, b, s)))
    assert d_s <= float(dq.dist(a, b)) + 1e-9
    # the decoupled path moves the position on the straight line
    p = dq.translation(dq.sclerp(a, b, s))
    assert torch.allclose(p, (1 - s) * dq.translation(a) + s * dq.translation(b), atol=1e-12)


@settings(max_examples=25)  # two modes per example, the screw mode's iteration the slow part
@given(vec4, vec3, vec4, vec3, st.floats(0.005, 0.2))
def test_step_toward_is_at_most_step_and_on_the_path(r1, t1, r2, t2, step):
    a, b = pose(r1, t1), pose(r2, t2)
    for mode in ("decoupled", "screw"):
        m = dq.step_toward(a, b, step, mode)
        d = float(dq.dist(a, m))
        total = float(dq.dist(a, b))
        assert d <= step + 1e-9
        if total > step:
            assert d == pytest.approx(step, abs=1e-6)
        else:
            assert same_pose(m, b)


@given(st.lists(st.tuples(vec4, vec3), min_size=1, max_size=5), st.integers(0, 4))
def test_dqlc_one_hot_returns_that_observation(obs, i):
    i = i % len(obs)
    Q = torch.stack([pose(r, t) for r, t in obs])
    w = torch.zeros(len(obs), dtype=F64)
    w[i] = 1.0
    assert same_pose(dq.dqlc(Q, w), Q[i])
    assert same_pose(dq.dqlc(Q, torch.zeros_like(w)), dq.identity(dtype=F64))


def test_dqlc_translation_is_linear_and_rotation_is_ordered_product():
    Q = torch.stack([dq.from_pose(torch.tensor([0.1, 0, 0], dtype=F64),
                                  dq.matrix_to_quat(rot_matrix([0, 0, 1], 0.4))),
                     dq.from_pose(torch.tensor([0, 0.2, 0], dtype=F64),
                                  dq.matrix_to_quat(rot_matrix([1, 0, 0], 0.6)))])
    w = torch.tensor([0.5, 2.0], dtype=F64)
    out = dq.dqlc(Q, w)
    assert torch.allclose(dq.translation(out), torch.tensor([0.05, 0.4, 0], dtype=F64), atol=1e-12)
    R = rot_matrix([0, 0, 1], 0.2) @ rot_matrix([1, 0, 0], 1.2)
    assert torch.allclose(dq.quat_to_matrix(out[:4]), R, atol=1e-12)


def test_gradients_of_dist_through_dqlc_match_finite_differences():
    g = torch.Generator().manual_seed(0)
    r = torch.tensor([1.0, 0, 0, 0], dtype=F64) + 0.3 * torch.randn(2, 4, 4, generator=g, dtype=F64)
    Q = dq.from_pose(0.1 * torch.randn(2, 4, 3, generator=g, dtype=F64), dq.qnormalize(r))
    target = dq.dqlc(Q, torch.tensor([[0.3, -0.2, 0.5, 0.1], [1.0, 0.4, -0.3, 0.2]], dtype=F64)).detach()
    w = torch.randn(2, 4, generator=g, dtype=F64, requires_grad=True)
    assert torch.autograd.gradcheck(lambda w: dq.dist(target, dq.dqlc(Q, w)), (w,))
    # at a zero rotation (identity observations) and at the optimum the gradient is finite
    Qz = dq.from_pose(0.1 * torch.randn(4, 3, generator=g, dtype=F64), dq.identity((4,), F64)[..., :4])
    wz = torch.zeros(4, dtype=F64, requires_grad=True)
    dq.dist(dq.dqlc(Qz, wz), dq.identity(dtype=F64)).backward()
    assert torch.isfinite(wz.grad).all()


@pytest.mark.parametrize("angle", [0.0, math.pi, math.pi - 1e-9])
def test_finite_values_and_gradients_at_zero_and_half_turns(angle):
    r = dq.matrix_to_quat(rot_matrix([0.3, -0.5, 0.8], angle)).requires_grad_(True)
    x = dq.from_pose(torch.tensor([0.1, 0.2, 0.3], dtype=F64), r)
    a = dq.identity(dtype=F64)
    outs = [dq.dist(a, x), dq.qpow(r, 0.3).sum(), dq.screw_pow(x, 0.3).sum(),
            dq.sclerp(a, x, 0.5).sum(), dq.sclerp(a, x, 0.5, "screw").sum(),
            dq.pose_error(a, x)[1], dq.dqlc(torch.stack([x, x]), torch.tensor([0.5, 0.5], dtype=F64)).sum()]
    for out in outs:
        (grad,) = torch.autograd.grad(out, r, retain_graph=True)
        assert torch.isfinite(out).all() and torch.isfinite(grad).all()


def test_batched_shapes_and_float32():
    g = torch.Generator().manual_seed(1)
    t = torch.randn(5, 3, 3, generator=g)
    r = dq.qnormalize(torch.randn(5, 3, 4, generator=g))
    x = dq.from_pose(t, r)
    assert x.shape == (5, 3, 8) and x.dtype == torch.float32
    y = dq.from_pose(t.flip(0), r.flip(0))
    assert dq.dist(x, y).shape == (5, 3) and dq.dist(x, y).dtype == torch.float32
    assert torch.allclose(dq.dist(x, y)[2, 1], dq.dist(x[2, 1], y[2, 1]))
    assert dq.dqlc(x, torch.ones(5, 3)).shape == (5, 8)
    assert dq.to_matrix(x).shape == (5, 3, 4, 4)


def test_euler_zyx_round_trip_and_convention():
    zyx = torch.tensor([0.6202, -0.6009, 2.7578], dtype=F64)
    q = dq.euler_zyx_to_quat(zyx)
    assert torch.allclose(dq.quat_to_euler_zyx(q), zyx, atol=1e-12)
    R = rot_matrix([0, 0, 1], 0.6202) @ rot_matrix([0, 1, 0], -0.6009) @ rot_matrix([1, 0, 0], 2.7578)
    assert torch.allclose(dq.quat_to_matrix(q), R, atol=1e-12)


def test_from_rotvec_inverts_rotvec_and_is_the_identity_at_zero():
    g = torch.Generator().manual_seed(3)
    u = torch.randn(200, 3, generator=g, dtype=torch.float64)
    v = 3.0 * torch.rand(200, 1, generator=g, dtype=torch.float64) * u / u.norm(dim=-1, keepdim=True)
    q = dq.from_rotvec(v)
    assert torch.allclose(q.norm(dim=-1), torch.ones(200, dtype=torch.float64), atol=1e-14)
    assert torch.allclose(dq.rotvec(q), v, atol=1e-12)  # |v| < pi: the short path is v itself
    assert torch.equal(dq.from_rotvec(torch.zeros(2, 3, dtype=torch.float64)),
                       torch.tensor([[1.0, 0, 0, 0]] * 2, dtype=torch.float64))


def test_safe_sqrt_has_a_zero_gradient_at_zero():
    x = torch.tensor([0.0, 4.0], dtype=torch.float64, requires_grad=True)
    y = dq.safe_sqrt(x)
    y.sum().backward()
    assert y.tolist() == [0.0, 2.0] and x.grad.tolist() == [0.0, 0.25]


def test_the_rotation_conversions_agree_with_pytorch_kinematics():
    """dq's own conversions (no kinematics library imported, so that a sealed controller can
    use them) against pytorch-kinematics' (pytorch3d's), on random and edge rotations."""
    from pytorch_kinematics.transforms import rotation_conversions as rc

    g = torch.Generator().manual_seed(0)
    q = torch.randn(500, 4, generator=g, dtype=torch.float64)
    q = torch.cat([q / q.norm(dim=-1, keepdim=True), torch.eye(4, dtype=torch.float64),
                   torch.tensor([[0.0, 0.5 ** 0.5, 0.5 ** 0.5, 0.0]], dtype=torch.float64)])
    R = rc.quaternion_to_matrix(q)
    assert torch.allclose(dq.quat_to_matrix(q), R, atol=1e-15, rtol=0)
    assert torch.allclose(dq.matrix_to_quat(R), dq.qcanon(rc.matrix_to_quaternion(R)), atol=1e-14, rtol=0)
    zyx = rc.matrix_to_euler_angles(R, "ZYX")
    assert torch.allclose(dq.quat_to_euler_zyx(q), zyx, atol=1e-13, rtol=0)
    want = dq.qcanon(rc.matrix_to_quaternion(rc.euler_angles_to_matrix(zyx, "ZYX")))
    assert torch.allclose(dq.euler_zyx_to_quat(zyx), want, atol=1e-14, rtol=0)

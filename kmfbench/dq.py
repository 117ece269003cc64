"""Batched, differentiable dual-quaternion algebra (torch).

Conventions (see the paper, eqs. 7 to 16):

- A quaternion is ``(w, x, y, z)``, shape ``(..., 4)``.
- A unit dual quaternion is ``r + eps/2 * t r`` with ``r`` the rotation and ``t`` the
  translation (a pure quaternion, metres). Its ``vec8`` is ``(r_w, r_x, r_y, r_z, d_w,
  d_x, d_y, d_z)``, shape ``(..., 8)``, the same order as DQ Robotics.
- ``q`` and ``-q`` are the same rotation: distances, powers and interpolation first
  canonicalise to ``w >= 0`` so that every path is the short one.

Every function broadcasts over leading dimensions, works in float32 and float64, and has
finite values and gradients at zero rotations, 180-degree rotations and antipodal pairs.
"""

from __future__ import annotations

import math

import torch

Tensor = torch.Tensor

# --------------------------------------------------------------------------- helpers


def safe_sqrt(sq: Tensor) -> Tensor:
    """``sqrt(sq)`` for ``sq >= 0`` whose gradient at ``sq = 0`` is 0 instead of inf/NaN."""
    pos = sq > 0
    return torch.where(pos, torch.sqrt(torch.where(pos, sq, torch.ones_like(sq))), torch.zeros_like(sq))


def safe_norm(x: Tensor, dim: int = -1, keepdim: bool = False) -> Tensor:
    """Euclidean norm whose gradient at ``x = 0`` is 0 instead of NaN."""
    return safe_sqrt((x * x).sum(dim=dim, keepdim=keepdim))


def _sin_ratio(s: Tensor, phi: Tensor) -> Tensor:
    """``sin(s*phi) / sin(phi)``, smooth at ``phi = 0`` (where it is ``s``); ``phi <= pi/2``."""
    return s * torch.sinc(s * phi / math.pi) / torch.sinc(phi / math.pi)


# ----------------------------------------------------------------------- quaternions


def qmul(a: Tensor, b: Tensor) -> Tensor:
    """Hamilton product ``a b``, shapes ``(..., 4)``."""
    aw, ax, ay, az = a.unbind(-1)
    bw, bx, by, bz = b.unbind(-1)
    return torch.stack(
        (
            aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
        ),
        dim=-1,
    )


def qconj(q: Tensor) -> Tensor:
    """Conjugate ``(w, -x, -y, -z)`` (eq. 2)."""
    return q * q.new_tensor([1.0, -1.0, -1.0, -1.0])


def qnormalize(q: Tensor) -> Tensor:
    """Unit quaternion along ``q``."""
    return q / q.norm(dim=-1, keepdim=True)


def qcanon(q: Tensor) -> Tensor:
    """The representative with ``w >= 0`` of the rotation ``q``."""
    return torch.where(q[..., :1] < 0, -q, q)


def qangle(q: Tensor) -> Tensor:
    """Rotation angle in ``[0, pi]`` (radians) of unit quaternions (..., 4)."""
    return 2.0 * torch.atan2(safe_norm(q[..., 1:]), q[..., 0].abs())


def _half_angle_axis(q: Tensor) -> tuple[Tensor, Tensor, Tensor]:
    """For canonical unit ``q = cos(phi) + n sin(phi)``: ``phi`` in [0, pi/2], ``|v|``, ``v``."""
    v = q[..., 1:]
    vn = safe_norm(v)
    return torch.atan2(vn, q[..., 0]), vn, v


def qpow(q: Tensor, s: Tensor | float) -> Tensor:
    """Fractional power ``q^s = cos(s phi) + n sin(s phi)`` of unit quaternions (short path).

    ``q``: (..., 4); ``s``: broadcastable to ``q.shape[:-1]``.
    """
    q = qcanon(q)
    s = torch.as_tensor(s, dtype=q.dtype, device=q.device)
    phi, _, v = _half_angle_axis(q)
    w = torch.cos(s * phi)
    xyz = _sin_ratio(s, phi).unsqueeze(-1) * v
    return torch.cat((w.unsqueeze(-1), xyz), dim=-1)


def rotvec(q: Tensor) -> Tensor:
    """Rotation vector ``angle * axis`` (..., 3) of unit quaternions (the log map), short path."""
    q = qcanon(q)
    phi = torch.atan2(safe_norm(q[..., 1:]), q[..., 0])
    return 2.0 * q[..., 1:] / torch.sinc(phi / math.pi).unsqueeze(-1)


def from_rotvec(v: Tensor) -> Tensor:
    """Unit quaternions (..., 4) of rotation vectors ``angle * axis`` (..., 3) (the exp
    map, inverse of :func:`rotvec`); the identity at ``v = 0``."""
    ang = v.norm(dim=-1, keepdim=True)
    half = 0.5 * ang
    axis = v / torch.where(ang > 0, ang, torch.ones_like(ang))
    return torch.cat((torch.cos(half), torch.sin(half) * axis), dim=-1)


def qprod(q: Tensor) -> Tensor:
    """Ordered product ``q_1 q_2 ... q_k`` of (..., k, 4) quaternions -> (..., 4), by pairwise
    reduction (log2 k batched products instead of k - 1)."""
    while q.shape[-2] > 1:
        odd = q.shape[-2] % 2
        head = qmul(q[..., 0:q.shape[-2] - odd:2, :], q[..., 1::2, :])
        q = torch.cat((head, q[..., -1:, :]), dim=-2) if odd else head
    return q[..., 0, :]


def qslerp(a: Tensor, b: Tensor, s: Tensor | float) -> Tensor:
    """Spherical linear interpolation ``a (a* b)^s`` (eq. 9), short path."""
    return qmul(a, qpow(qmul(qconj(a), b), s))


def matrix_to_quat(R: Tensor) -> Tensor:
    """Rotation matrices (..., 3, 3) to canonical unit quaternions (..., 4), by Shepperd's
    method: of the four ways to read q from R, the one whose divisor (4 |q_c|, c the largest
    of |w|, |x|, |y|, |z|; of equals, the first) is largest, which is exact to rounding."""
    m = R
    trace = m[..., 0, 0] + m[..., 1, 1] + m[..., 2, 2]
    four = torch.stack((1 + trace, 1 + m[..., 0, 0] - m[..., 1, 1] - m[..., 2, 2],
                        1 - m[..., 0, 0] + m[..., 1, 1] - m[..., 2, 2],
                        1 - m[..., 0, 0] - m[..., 1, 1] + m[..., 2, 2]), -1)  # 4 q_c^2
    d21, d02, d10 = m[..., 2, 1] - m[..., 1, 2], m[..., 0, 2] - m[..., 2, 0], m[..., 1, 0] - m[..., 0, 1]
    s21, s02, s10 = m[..., 2, 1] + m[..., 1, 2], m[..., 0, 2] + m[..., 2, 0], m[..., 1, 0] + m[..., 0, 1]
    # each candidate times 4 q_c (rows: c = w, x, y, z)
    cand = torch.stack((torch.stack((four[..., 0], d21, d02, d10), -1),
                        torch.stack((d21, four[..., 1], s10, s02), -1),
                        torch.stack((d02, s10, four[..., 2], s21), -1),
                        torch.stack((d10, s02, s21, four[..., 3]), -1)), -2)
    c = four.argmax(-1, keepdim=True)  # the first of equal largest
    best = cand.gather(-2, c.unsqueeze(-1).expand(*c.shape[:-1], 1, 4)).squeeze(-2)
    q = best / (2 * four.gather(-1, c).clamp(min=1e-300).sqrt())
    return qcanon(q / q.norm(dim=-1, keepdim=True))


def quat_to_matrix(q: Tensor) -> Tensor:
    """Unit quaternions (..., 4) to rotation matrices (..., 3, 3)."""
    w, x, y, z = q.unbind(-1)
    two = 2.0 / (q * q).sum(-1)
    return torch.stack((1 - two * (y * y + z * z), two * (x * y - z * w), two * (x * z + y * w),
                        two * (x * y + z * w), 1 - two * (x * x + z * z), two * (y * z - x * w),
                        two * (x * z - y * w), two * (y * z + x * w), 1 - two * (x * x + y * y)),
                       -1).unflatten(-1, (3, 3))


def quat_to_euler_zyx(q: Tensor) -> Tensor:
    """ZYX Euler angles ``(z, y, x)`` in radians, ``R = Rz(z) Ry(y) Rx(x)``: (..., 3)."""
    R = quat_to_matrix(q)
    return torch.stack((torch.atan2(R[..., 1, 0], R[..., 0, 0]), torch.asin((-R[..., 2, 0]).clamp(-1.0, 1.0)),
                        torch.atan2(R[..., 2, 1], R[..., 2, 2])), -1)


def euler_zyx_to_quat(zyx: Tensor) -> Tensor:
    """Inverse of :func:`quat_to_euler_zyx`: ``Rz(z) Ry(y) Rx(x)`` as a quaternion."""
    half = 0.5 * zyx
    c, s = torch.cos(half), torch.sin(half)
    zero = torch.zeros_like(half[..., 0])
    qz = torch.stack((c[..., 0], zero, zero, s[..., 0]), -1)
    qy = torch.stack((c[..., 1], zero, s[..., 1], zero), -1)
    qx = torch.stack((c[..., 2], s[..., 2], zero, zero), -1)
    return qcanon(qmul(qmul(qz, qy), qx))


# ------------------------------------------------------------------ dual quaternions

IDENTITY = (1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)


def identity(shape: tuple[int, ...] = (), dtype=torch.float64, device=None) -> Tensor:
    """The identity (zero displacement) dual quaternion, shape ``(*shape, 8)``."""
    return torch.tensor(IDENTITY, dtype=dtype, device=device).expand(*shape, 8).clone()


def split(x: Tensor) -> tuple[Tensor, Tensor]:
    """``vec8`` (..., 8) to its real and dual quaternions (..., 4)."""
    return x[..., :4], x[..., 4:]


def from_pose(t: Tensor, r: Tensor) -> Tensor:
    """Translation (..., 3) metres and rotation (..., 4) to ``r + eps/2 t r`` (eq. 8)."""
    tq = torch.cat((torch.zeros_like(t[..., :1]), t), dim=-1)
    return torch.cat((r, 0.5 * qmul(tq, r)), dim=-1)


def translation(x: Tensor) -> Tensor:
    """Translation ``t = 2 d r*`` (..., 3) of unit dual quaternions."""
    r, d = split(x)
    return 2.0 * qmul(d, qconj(r))[..., 1:]


def to_pose(x: Tensor) -> tuple[Tensor, Tensor]:
    """Unit dual quaternions to ``(t (..., 3), r (..., 4))``."""
    return translation(x), x[..., :4]


def from_matrix(T: Tensor) -> Tensor:
    """Homogeneous transforms (..., 4, 4) to unit dual quaternions (..., 8), ``w >= 0``."""
    return from_pose(T[..., :3, 3], matrix_to_quat(T[..., :3, :3]))


def to_matrix(x: Tensor) -> Tensor:
    """Unit dual quaternions (..., 8) to homogeneous transforms (..., 4, 4)."""
    t, r = to_pose(x)
    top = torch.cat((quat_to_matrix(r), t.unsqueeze(-1)), dim=-1)
    bottom = torch.zeros_like(top[..., :1, :])
    bottom[..., 0, 3] = 1.0
    return torch.cat((top, bottom), dim=-2)


def mul(a: Tensor, b: Tensor) -> Tensor:
    """Dual-quaternion product ``a b``: ``(ra rb, ra db + da rb)``."""
    ra, da = split(a)
    rb, db = split(b)
    return torch.cat((qmul(ra, rb), qmul(ra, db) + qmul(da, rb)), dim=-1)


def conj(x: Tensor) -> Tensor:
    """Quaternion conjugate of both parts (eq. 5); the inverse of a unit dual quaternion."""
    r, d = split(x)
    return torch.cat((qconj(r), qconj(d)), dim=-1)


def canon(x: Tensor) -> Tensor:
    """The representative with ``r_w >= 0`` (both parts flip sign together)."""
    return torch.where(x[..., :1] < 0, -x, x)


def rel(a: Tensor, b: Tensor) -> Tensor:
    """DQrel (eq. 11), the decoupled displacement from pose ``a`` to pose ``b``.

    Rotation ``ra* rb`` (normalised; in the frame of ``a``), translation ``tb - ta`` (world
    frame), assembled as ``r + eps/2 (tb - ta) r``. Not the screw displacement ``a* b``.
    """
    r = qnormalize(qmul(qconj(a[..., :4]), b[..., :4]))
    return from_pose(translation(b) - translation(a), r)


def apply_rel(a: Tensor, x: Tensor) -> Tensor:
    """The pose reached from ``a`` by the decoupled displacement ``x``: ``rel(a, .) = x``."""
    t, r = to_pose(x)
    return from_pose(translation(a) + t, qmul(a[..., :4], r))


def dist_sq(a: Tensor, b: Tensor, rotation_weight: Tensor | None = None) -> Tensor:
    """Square of :func:`dist`; smooth where the distance is zero. ``rotation_weight``: as in
    :func:`rel_dist_sq`."""
    return rel_dist_sq(qmul(qconj(qnormalize(a[..., :4])), qnormalize(b[..., :4])),
                       translation(b) - translation(a), rotation_weight)


def rel_dist_sq(r: Tensor, dt: Tensor, rotation_weight: Tensor | None = None) -> Tensor:
    """``dist^2`` of a displacement given as rotation ``r`` (..., 4, unit) and translation
    ``dt`` (..., 3): ``(1 - c)^2 + |v|^2 + |dt|^2 / 4`` with ``c = |r_w|``, ``v = r_xyz``;
    ``rotation_weight`` (broadcast to ``...``) multiplies the rotation's part (the first two terms).

    ``1 - c`` is computed as ``|v|^2 / (1 + c)``, exact to rounding also for tiny angles.
    """
    v2 = (r[..., 1:] ** 2).sum(-1)
    one_minus_c = v2 / (1.0 + r[..., 0].abs())
    rot = one_minus_c ** 2 + v2
    if rotation_weight is not None:
        rot = rotation_weight * rot
    return rot + 0.25 * (dt * dt).sum(-1)


def dist(a: Tensor, b: Tensor) -> Tensor:
    """DQdist (eq. 12): ``|| vec8(1) - vec8(canon(DQrel(a, b))) ||`` (dimensionless).

    The canonical DQrel has real part ``(c, v)``, ``c = |ra* rb|_w`` the cosine of half the
    rotation angle, and a dual part of norm ``|tb - ta| / 2``, so the distance is
    ``sqrt((1 - c)^2 + |v|^2 + |tb - ta|^2 / 4)``: about ``sqrt((angle/2)^2 + (|dt|/2)^2)``
    for small errors, at most ``sqrt(2 + |dt|^2/4)``. Symmetric; zero on equal poses.
    """
    return safe_sqrt(dist_sq(a, b))


def rel_pow(x: Tensor, s: Tensor | float) -> Tensor:
    """Power of a decoupled displacement: rotation ``r^s``, translation ``s t``."""
    t, r = to_pose(x)
    s = torch.as_tensor(s, dtype=x.dtype, device=x.device)
    return from_pose(s.unsqueeze(-1) * t, qpow(r, s))


def screw_pow(x: Tensor, s: Tensor | float) -> Tensor:
    """Screw power ``x^s`` of unit dual quaternions (rotation ``r^s`` about the screw axis).

    For ``x`` a rotation by ``2 phi`` about a screw axis of direction ``n`` with pitch
    translation ``h = t . n`` and perpendicular part ``t_p = t - h n``, the translation of
    ``x^s`` is ``s h n + rho (cos(g) t_p + sin(g) n x t_p)`` with
    ``rho = sin(s phi) / sin(phi)`` and ``g = (s - 1) phi``; a pure translation gives ``s t``.
    """
    x = canon(x)
    t, r = to_pose(x)
    s = torch.as_tensor(s, dtype=x.dtype, device=x.device)
    phi, vn, v = _half_angle_axis(r)
    n = v / torch.where(vn > 0, vn, torch.ones_like(vn)).unsqueeze(-1)
    h = (t * n).sum(-1, keepdim=True)
    tp = t - h * n
    g = ((s - 1.0) * phi).unsqueeze(-1)
    rho = _sin_ratio(s, phi).unsqueeze(-1)
    ts = s.unsqueeze(-1) * h * n + rho * (torch.cos(g) * tp + torch.sin(g) * torch.cross(n, tp, dim=-1))
    return from_pose(ts, qpow(r, s))


def sclerp(a: Tensor, b: Tensor, s: Tensor | float, mode: str = "decoupled") -> Tensor:
    """Interpolate from pose ``a`` (s = 0) to pose ``b`` (s = 1).

    ``mode="decoupled"`` (the default): slerp of the rotation and lerp of the translation,
    the same structure as DQrel, so that ``dist(a, sclerp(a, b, s))`` grows monotonically
    with ``s`` and a straight translation path is followed. ``mode="screw"``: the true
    screw interpolation ``a (a* b)^s`` (Section 3.4).
    """
    if mode == "decoupled":
        return apply_rel(a, rel_pow(rel(a, b), s))
    if mode == "screw":
        return mul(a, screw_pow(mul(conj(a), b), s))
    raise ValueError(f"unknown interpolation mode {mode!r} (decoupled or screw)")


def step_toward(a: Tensor, b: Tensor, step: Tensor | float, mode: str = "decoupled",
                iters: int = 30) -> Tensor:
    """The pose on the ScLERP path from ``a`` to ``b`` at DQdist ``step`` from ``a``.

    Returns ``b`` itself where it is within ``step``; otherwise bisects the interpolation
    parameter ``s`` (``iters`` halvings) so that the result is at most ``step`` away. On the
    decoupled path the distance has the closed form
    ``dist(s)^2 = 2 - 2 cos(s phi) + s^2 |dt|^2 / 4`` (phi: half the rotation angle).
    """
    step = torch.as_tensor(step, dtype=a.dtype, device=a.device)
    x = rel(a, b)
    t, r = to_pose(x)
    total_sq = rel_dist_sq(r, t)
    lo = torch.zeros_like(total_sq)
    hi = torch.ones_like(total_sq)
    with torch.no_grad():
        if mode == "decoupled":
            phi = qangle(r) / 2
            c2 = 0.25 * (t * t).sum(-1)
        for _ in range(iters):
            mid = 0.5 * (lo + hi)
            if mode == "decoupled":
                d2 = 2.0 - 2.0 * torch.cos(mid * phi) + mid * mid * c2
            else:
                d2 = dist_sq(a, sclerp(a, b, mid, mode))
            far = d2 > step * step
            hi = torch.where(far, mid, hi)
            lo = torch.where(far, lo, mid)
    s = torch.where(total_sq <= step * step, torch.ones_like(lo), lo)
    return sclerp(a, b, s, mode)


def dqlc(Q: Tensor, w: Tensor) -> Tensor:
    """DQLC (eq. 16): ``prod_i r_i^{w_i} + eps/2 (sum_i w_i t_i) prod_i r_i^{w_i}``.

    ``Q``: (..., k, 8) displacements, ``w``: (..., k) weights -> (..., 8). The product is
    ordered (``i = 1`` leftmost). One-hot weights return that displacement.
    """
    t, r = to_pose(Q)
    return from_pose((w.unsqueeze(-1) * t).sum(-2), qprod(qpow(r, w)))


def twist(a: Tensor, b: Tensor) -> Tensor:
    """The world-frame motion from pose ``a`` to pose ``b`` as a 6-vector (..., 6):
    translation ``tb - ta`` (m) and rotation vector of ``rb ra*`` (rad), the rows of a
    geometric Jacobian ``(v, omega)``."""
    r = qmul(b[..., :4], qconj(a[..., :4]))
    return torch.cat((translation(b) - translation(a), rotvec(r)), dim=-1)


def pose_error(a: Tensor, b: Tensor) -> tuple[Tensor, Tensor]:
    """Position error (mm) and rotation error (degrees, in [0, 180]) between poses."""
    pos_mm = 1000.0 * (translation(b) - translation(a)).norm(dim=-1)
    rot = qmul(qconj(a[..., :4]), b[..., :4])
    return pos_mm, torch.rad2deg(qangle(rot))

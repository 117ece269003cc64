"""Tendon-driven continuum robots: constant-curvature segments, batched and differentiable.

A robot file ``NAME.tdcr.yaml`` (in the registry folders, beside the ``NAME.urdf`` robots)::

    name: tdcr3
    source: "where the numbers come from"      # optional
    segments:          # from the base; the tendons of segment j run through segments 1..j
      - {length: 0.1, tendon_radius: 0.01, tendons: 3, offset: 0.0, max_pull: 0.0157}
      - {length: 0.1, tendon_radius: 0.01, tendons: 3, offset: 0.349, max_pull: 0.0157}

``length`` (m, > 0) is the arc length of the segment's backbone, ``tendon_radius`` (m, > 0)
the distance of its tendons from the backbone, ``tendons`` (>= 2) how many there are,
evenly spaced, ``offset`` (rad, default 0) the angle of the first one about the backbone
and ``max_pull`` (m, > 0) the largest pull (shortening) of each.

**Kinematics** (Webster and Jones 2010, constant curvature, inextensible backbone). Tendon
i of segment j (i = 0..n_j-1) sits at the angle ``beta_ji = offset_j + 2 pi i / n_j``
about the backbone, at the distance ``r_j`` (its own segment's ``tendon_radius``) in every
segment it passes through: a tendon is routed at one radius from the base to the end of
its segment. A segment k bent by ``theta_k`` in the plane at the angle ``phi_k`` shortens
it by ``r_j theta_k cos(beta_ji - phi_k)``; its pull is the sum over k = 1..j. With the
bend vector ``kappa_k = (theta_k cos phi_k, theta_k sin phi_k)`` the pulls are linear,
``pulls = C @ kappa``, and the bends are the least-squares solution for the commanded
pulls, ``kappa = pinv(C) @ pulls``. The common mode of a segment's tendons (the same pull
on each) changes no bend: that is a null space of the actuators, as on a real robot. Two
tendons (at 180 degrees) bend their segment in their plane only; there ``pinv`` takes the
least-norm bends.

Segment k's transform is ``Rz(phi) Ry(theta) Rz(-phi)`` with the translation
``(l / theta) (cos phi (1 - cos theta), sin phi (1 - cos theta), sin theta)``, written in
the bend vector ``(kx, ky)`` through ``sin(theta) / theta`` and ``(1 - cos theta) /
theta^2`` as functions of ``theta^2`` (a Taylor series near 0), so that values and
gradients are finite and exact at the straight pose. The pose of the end of segment k is
the product of the segment transforms 1..k; the backbone starts at the origin along +z.

**Actuators** (``joint_names``): ``t<j>_<i>``, 1-based, segment by segment (``t1_1``,
``t1_2``, ..., ``t2_1``, ...). Their unit is the *radian of bend* (``unit``): the value
``u`` of a tendon is its pull divided by its tendon radius (``unit_scale``, m), the pull
that bends one segment by 1 rad towards it when the other tendons follow; so ``pull (m) =
u * unit_scale``. Pulling one tendon of an n-tendon segment alone by ``u`` bends the
segment by ``2 u / n`` (the least-squares share). Limits: ``+-max_pull / tendon_radius``.
Home (``zero_config``) is straight.

**Control points** (``link_names``): ``base`` (the fixed frame at the origin) and
``seg_1`` .. ``seg_S``, the ends of the segments; the end effector is ``seg_S``.
"""

from __future__ import annotations

import copy
import math
from pathlib import Path

import numpy as np
import torch

from kmfbench import dq
from kmfbench.errors import KmfbenchError
from kmfbench.robots.continuum_file import (
    SUFFIX,
    UNIT,
    ContinuumFile,
    ContinuumStructure,
    Segment,
    is_continuum_file,
    load_file,
)

__all__ = ["SUFFIX", "UNIT", "ContinuumFile", "ContinuumRobot", "Segment", "is_continuum_file", "load_file"]

Tensor = torch.Tensor


# ------------------------------------------------------------ smooth functions of theta^2

_SMALL = 1e-2  # theta^2 below which the Taylor series is used (theta < 0.1 rad)
# sin(t) / t and (1 - cos t) / t^2 as series in s = t^2; the first omitted term is below
# 1e-21 for s < 1e-2
_SIN_C = [(-1) ** k / math.factorial(2 * k + 1) for k in range(6)]
_COS_C = [(-1) ** k / math.factorial(2 * k + 2) for k in range(6)]


def _series(s: Tensor, coeffs: list[float]) -> Tensor:
    out = torch.full_like(s, coeffs[-1])
    for c in reversed(coeffs[:-1]):
        out = out * s + c
    return out


def _split(s: Tensor) -> tuple[Tensor, Tensor, Tensor]:
    """The small-branch mask and inputs for either branch that keep the other branch finite."""
    small = s < _SMALL
    s_small = torch.where(small, s, torch.zeros_like(s))
    s_big = torch.where(small, torch.ones_like(s), s)
    return small, s_small, s_big


def sin_c(s: Tensor) -> Tensor:
    """``sin(t) / t`` with ``t = sqrt(s)``, smooth in value and gradient at ``s = 0``."""
    small, s_small, s_big = _split(s)
    t = torch.sqrt(s_big)
    return torch.where(small, _series(s_small, _SIN_C), torch.sin(t) / t)


def cos_c(s: Tensor) -> Tensor:
    """``(1 - cos t) / t^2`` with ``t = sqrt(s)``, smooth in value and gradient at ``s = 0``."""
    small, s_small, s_big = _split(s)
    half = torch.sin(0.5 * torch.sqrt(s_big))
    return torch.where(small, _series(s_small, _COS_C), 2.0 * half * half / s_big)


def segment_transforms(kappa: Tensor, lengths: Tensor) -> Tensor:
    """Constant-curvature segment transforms: bend vectors (..., S, 2) and lengths (S,) ->
    (..., S, 4, 4), each in the frame of the segment's start."""
    kx, ky = kappa.unbind(-1)
    s = kx * kx + ky * ky
    f1, f2 = sin_c(s), cos_c(s)
    one, zero = torch.ones_like(s), torch.zeros_like(s)
    a = f2 * kx * ky
    rows = (
        (1.0 - f2 * kx * kx, -a, f1 * kx, lengths * f2 * kx),
        (-a, 1.0 - f2 * ky * ky, f1 * ky, lengths * f2 * ky),
        (-f1 * kx, -f1 * ky, 1.0 - f2 * s, lengths * f1),
        (zero, zero, zero, one),
    )
    return torch.stack([torch.stack(r, dim=-1) for r in rows], dim=-2)


def geometric_jacobian(dT: Tensor, T: Tensor) -> Tensor:
    """Rows ``(v, omega)`` (B, n, 6, M) from the derivatives ``dT`` (B, n, 4, 4, M) of the
    transforms ``T`` (B, n, 4, 4): the origin's velocity and the axial vector of ``dR R^T``."""
    v = dT[..., :3, 3, :]
    W = torch.einsum("bnijm,bnkj->bnikm", dT[..., :3, :3, :], T[..., :3, :3])  # dR R^T
    w = 0.5 * torch.stack((W[..., 2, 1, :] - W[..., 1, 2, :], W[..., 0, 2, :] - W[..., 2, 0, :],
                           W[..., 1, 0, :] - W[..., 0, 1, :]), dim=-2)
    return torch.cat((v, w), dim=-2)


# --------------------------------------------------------------------------- the robot


class ContinuumRobot(ContinuumStructure):
    """A tendon-driven continuum robot from a ``.tdcr.yaml`` file, used like
    :class:`kmfbench.robots.model.Robot`.

    Attributes: ``name``, ``path``, ``spec`` (the validated file), ``source`` (its
    ``source:``), ``joint_names`` (the actuators ``t<j>_<i>``), ``lower`` and ``upper``
    (M,) in radians of bend, ``unit`` and ``units`` (M,) (``"rad of bend"``),
    ``unit_scale`` (M,) the tendon radius of each actuator in m (``pull = u *
    unit_scale``), ``lengths`` (S,) m, ``link_names`` (``base``, ``seg_1`` ..
    ``seg_S``), ``end_effector`` / ``end_link`` (``seg_S``), ``mimics`` (none) and
    ``notes`` (none), ``dtype`` and ``device``.
    """

    continuum = True

    def __init__(self, path: str | Path, name: str | None = None, dtype: torch.dtype = torch.float64,
                 spec: ContinuumFile | None = None):
        super().__init__(path, name, spec)
        self.dtype = dtype
        segs = self.spec.segments
        S = len(segs)
        radius = np.array(self.radii)
        # pulls (m) = C @ kappa: tendon (j, i) at radius r_j is shortened by every segment k <= j
        C = np.zeros((self.n_joints, 2 * S))
        row = 0
        for j, seg in enumerate(segs):
            for i in range(seg.tendons):
                beta = seg.offset + 2.0 * math.pi * i / seg.tendons
                for k in range(j + 1):
                    C[row, 2 * k:2 * k + 2] = seg.tendon_radius * math.cos(beta), seg.tendon_radius * math.sin(beta)
                row += 1
        # kappa = pinv(C) @ pulls = pinv(C) @ (radius * u)
        P = np.linalg.pinv(C, rcond=1e-10) * radius[None, :]
        P[np.abs(P) < 1e-12 * np.abs(P).max()] = 0.0  # exact zeros where an actuator bends nothing
        self._P = torch.tensor(P, dtype=dtype)  # (2S, M)
        self.lengths = torch.tensor([seg.length for seg in segs], dtype=dtype)
        self.unit_scale = torch.tensor(radius, dtype=dtype)
        self.lower = torch.tensor([lo for lo, _ in self.limits], dtype=dtype)
        self.upper = torch.tensor([hi for _, hi in self.limits], dtype=dtype)
        # which actuators change which segment's bend, then which point they move
        bends = (np.abs(P) > 0).reshape(S, 2, self.n_joints).any(axis=1)  # (S, M)
        self._moving = np.vstack([np.zeros((1, self.n_joints), bool), np.cumsum(bends, axis=0) > 0])

    # ------------------------------------------------------------------ names

    @property
    def has_limits(self) -> bool:
        return True

    @property
    def device(self) -> torch.device:
        return self.lower.device

    def joints_moving(self, link: str) -> list[bool]:
        """For each actuator, whether it moves ``link``: it changes the bend of a segment
        between the base and ``link`` (a tendon of segment j bends segment j and, through
        the tendons of segment j + 1 that run beside it, segment j + 1)."""
        return [bool(x) for x in self._moving[self.link_index(link)]]

    def check_joints(self, q: Tensor, source: str | None = None) -> Tensor:
        """``q`` as a (B, M) tensor of this dtype; the wrong width is an error."""
        q = torch.as_tensor(q, dtype=self.dtype, device=self.device)
        if q.ndim == 1:
            q = q.unsqueeze(0)
        if q.shape[-1] != self.n_joints:
            raise KmfbenchError(f"{self.name} has {self.n_joints} actuators, got {q.shape[-1]} values",
                                source=source)
        if not torch.isfinite(q).all():
            raise KmfbenchError("actuator values must be finite numbers", source=source)
        return q

    def clamp(self, q: Tensor) -> Tensor:
        """Actuator values clamped into the limits."""
        return torch.maximum(torch.minimum(q, self.upper), self.lower)

    def zero_config(self) -> Tensor:
        """Home, straight: (M,) zeros."""
        return torch.zeros(self.n_joints, dtype=self.dtype, device=self.device)

    def pulls(self, q: Tensor) -> Tensor:
        """The tendon pulls in m: (..., M) -> (..., M)."""
        return q.to(self.dtype) * self.unit_scale

    def bends(self, q: Tensor) -> Tensor:
        """The bend vectors ``(theta cos phi, theta sin phi)`` of the segments: (..., M) -> (..., S, 2)."""
        q = q.to(self.dtype)
        if q.shape[-1] != self.n_joints:
            raise KmfbenchError(f"{self.name} has {self.n_joints} actuators, got {q.shape[-1]} values")
        flat = q.reshape(-1, self.n_joints)
        if flat.shape[0] == 1:  # one row's product takes BLAS's matrix-vector path, whose last digits differ
            kappa = (flat.repeat(2, 1) @ self._P.T)[:1]  # from a batch's: as two rows, the batch's digits
        else:
            kappa = flat @ self._P.T
        return kappa.reshape(*q.shape[:-1], self.n_segments, 2)

    # ------------------------------------------------------------------- copies

    def modified(self, scale: dict[str, float] | None = None,
                 offset: dict[str, float] | None = None) -> ContinuumRobot:
        """A copy with changed geometry (the same actuators): ``scale["seg_k"]`` multiplies
        segment k's length. Continuum robots have no joint offsets: ``offset`` must be empty."""
        self.check_change(scale, offset)
        segs = [s.model_copy() for s in self.spec.segments]
        names = self.link_names[1:]
        for link, factor in (scale or {}).items():
            k = names.index(link)
            segs[k] = segs[k].model_copy(update={"length": segs[k].length * factor})
        spec = self.spec.model_copy(update={"segments": segs})
        return ContinuumRobot(self.path, name=self.name, dtype=self.dtype, spec=spec).to(self.device)

    def to(self, device: str | torch.device | None = None, dtype: torch.dtype | None = None) -> ContinuumRobot:
        """A copy whose tensors live on ``device`` with ``dtype``."""
        new = copy.copy(self)
        new.dtype = dtype or self.dtype
        for name in ("lower", "upper", "_P", "lengths", "unit_scale"):
            setattr(new, name, getattr(self, name).to(device=device, dtype=new.dtype))
        return new

    # --------------------------------------------------------------------- FK

    def _all_transforms(self, q: Tensor) -> Tensor:
        """(..., M) -> (..., S + 1, 4, 4): the base (identity) and the end of every segment."""
        seg = segment_transforms(self.bends(q), self.lengths)  # (..., S, 4, 4)
        T = torch.eye(4, dtype=seg.dtype, device=seg.device).expand(seg.shape[:-3] + (4, 4))
        out = [T]
        for k in range(self.n_segments):
            T = T @ seg[..., k, :, :]
            out.append(T)
        return torch.stack(out, dim=-3)

    def _batch(self, q: Tensor) -> Tensor:
        q = torch.as_tensor(q).to(dtype=self.dtype)
        return q.unsqueeze(0) if q.ndim == 1 else q

    def fk_matrices(self, q: Tensor, links: list[str]) -> Tensor:
        """World transforms of ``links``: (B, M) actuator values -> (B, n, 4, 4)."""
        idx = [self.link_index(n) for n in links]
        return self._all_transforms(self._batch(q))[..., idx, :, :]

    def fk(self, q: Tensor, links: list[str]) -> Tensor:
        """Poses of ``links`` as unit dual quaternions: (B, M) -> (B, n, 8), ``w >= 0``."""
        return dq.from_matrix(self.fk_matrices(q, links))

    def jacobian(self, q: Tensor, links: list[str]) -> Tensor:
        """Geometric Jacobians in the world frame, rows ``(v, omega)``: (B, n, 6, M), by
        forward-mode autograd of :meth:`fk_matrices`."""
        idx = [self.link_index(n) for n in links]
        q = self._batch(q)
        lead = q.shape[:-1]
        q = q.reshape(-1, self.n_joints)

        def f(q1: Tensor) -> tuple[Tensor, Tensor]:
            T = self._all_transforms(q1)[idx]
            return T, T

        dT, T = torch.func.vmap(torch.func.jacfwd(f, has_aux=True))(q)  # (B, n, 4, 4, M), (B, n, 4, 4)
        return geometric_jacobian(dT, T).reshape(*lead, len(idx), 6, self.n_joints)

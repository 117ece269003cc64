"""A model unlike its plant: a rigid chain's kinematic model with errors drawn per episode.

The model-based references are handed a *nominal* model (a study's ``model:``,
:class:`~kmfbench.studies.schema.ModelSpec`). The plant is the robot of the study (the
catalogue's, or as a task's ``change`` makes it); the nominal model is that robot with the
errors of a calibration drawn per episode from the episode's own sealed stream
(``seeding.generator(seed, "model-error", kind)``, one stream per kind of error, which no
controller is handed):

- ``link_length``: every joint origin's translation times ``1 + link_length * z`` (a
  relative standard deviation), one ``z`` per joint;
- ``joint_offset``: each revolute joint's zero off by ``joint_offset * z`` rad;
- ``axis``: each movable joint's axis tilted by the rotation vector ``axis * (z1 u + z2 v)``
  (rad; ``u``, ``v`` perpendicular to the axis);
- ``base_mm``, ``base_deg``: the robot's base in the camera's frame that the references are
  told, off by ``base_mm`` mm along a random direction and turned by ``base_deg`` degrees
  about a random axis (fixed sizes, random directions) (rigid chains and continuum robots);
- of a continuum robot (:class:`NominalContinuum`): ``segment_length`` (each segment's length
  times ``1 + segment_length * z``), ``tendon_radius`` (each segment's tendon radius times
  ``1 + tendon_radius * z``) and ``tendon_offset`` (each segment's tendons turned about the
  backbone by ``tendon_offset * z`` rad): the constant-curvature model of a robot built
  otherwise than its file says. The actuators' unit (the pull that bends the file's segment
  by 1 rad) is the plant's; the model maps it to bends by its own tendon geometry;
- of either, the actuators' wiring (:class:`Rewired`): ``flipped`` actuators whose direction the
  model has reversed and ``swapped`` pairs of actuators that it has exchanged, drawn among the
  enabled ones (at most all of them, and half of them in pairs).

The draws are standard normals (and unit directions) scaled by the level, the same at
every level: a sweep of one error's level moves each episode's model along one ray, so that
two levels are paired on the same directions, and the plant, the targets and every
model-free controller's episode are the same at every level.

:class:`NominalRobot` has the robot's FK and geometric Jacobian (rows ``(v, omega)`` in the
base frame) with the per-episode geometry, in products whose rows do not depend on the
batch (elementwise sums, no batched matrix kernel), so that an episode's model is the same
alone and in any batch. With every error 0 it is the robot's kinematics (tested against
pytorch-kinematics to 1e-12, and a lengthened origin against :meth:`Robot.modified`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np
import torch

from kmfbench import dq, seeding
from kmfbench.robots.continuum import geometric_jacobian, segment_transforms

Tensor = torch.Tensor


@dataclass(frozen=True)
class ModelErrors:
    """The sizes of a nominal model's errors (see the module docstring)."""

    link_length: float = 0.0
    joint_offset: float = 0.0
    axis: float = 0.0
    base_mm: float = 0.0
    base_deg: float = 0.0
    segment_length: float = 0.0
    tendon_radius: float = 0.0
    tendon_offset: float = 0.0
    flipped: int = 0
    swapped: int = 0
    mass: float = 0.0  #: of the masses a compensation of gravity uses (the physics world's, not the kinematics')

    def any(self) -> bool:
        """Whether the kinematic model is wrong (its geometry or its wiring)."""
        return any(getattr(self, f.name) != 0 for f in fields(self) if f.name != "mass")

    def geometry(self) -> bool:
        """Whether the model's kinematics is wrong (not only its actuators' wiring)."""
        return any(getattr(self, f.name) != 0 for f in fields(self) if f.name not in ("flipped", "swapped", "mass"))


def _per_row(t: Tensor, n: int, B: int) -> Tensor:
    """Per-episode parameters ``t`` (B, ...) for ``n`` joint vectors, k per episode in order."""
    if n % B:
        raise ValueError(f"{n} joint vectors for a model of {B} episodes")
    return t if n == B else t.repeat_interleave(n // B, dim=0)


def _mm(a: Tensor, b: Tensor) -> Tensor:
    """(..., i, k) @ (..., k, j) as an elementwise sum: each row's product alone."""
    return (a.unsqueeze(-1) * b.unsqueeze(-3)).sum(-2)


def _rotation(axis: Tensor, angle: Tensor) -> Tensor:
    """Rodrigues: unit ``axis`` (..., 3), ``angle`` (...) -> (..., 3, 3)."""
    x, y, z = axis.unbind(-1)
    zero = torch.zeros_like(x)
    K = torch.stack((zero, -z, y, z, zero, -x, -y, x, zero), dim=-1).view(*axis.shape[:-1], 3, 3)
    s, c = torch.sin(angle)[..., None, None], torch.cos(angle)[..., None, None]
    eye = torch.eye(3, dtype=axis.dtype, device=axis.device).expand_as(K)
    return eye + s * K + (1 - c) * _mm(K, K)


def _rotvec(v: Tensor) -> Tensor:
    """Rotation vectors (..., 3) -> (..., 3, 3) (the identity for a zero vector)."""
    angle = v.norm(dim=-1)
    axis = v / angle.clamp(min=1e-300).unsqueeze(-1)
    axis = torch.where(angle.unsqueeze(-1) > 0, axis, torch.tensor([1.0, 0.0, 0.0], dtype=v.dtype, device=v.device))
    return _rotation(axis, angle)


def _unit(v: Tensor) -> Tensor:
    return v / v.norm(dim=-1, keepdim=True)


class NominalRobot:
    """``robot`` (a :class:`~kmfbench.robots.model.Robot`) with the errors ``errors`` drawn for
    each of the episodes ``seeds``: ``fk``, ``fk_matrices`` and ``jacobian`` of the robot's, per
    episode (a joint vector of k B rows is k rows per episode, in episode order: what
    ``RobotModel.fk_at`` asks); every other attribute is the robot's."""

    def __init__(self, robot, seeds: list[int], errors: ModelErrors):
        self.robot, self.errors, self.B = robot, errors, len(seeds)
        dtype = robot.dtype
        desc = robot.description
        links = [link.name for link in desc.links]
        parent_joint = {j.child: j for j in desc.joints}
        root = next(n for n in links if n not in parent_joint)
        children: dict[str, list] = {}
        for j in desc.joints:
            children.setdefault(j.parent, []).append(j)
        order, stack = [], [root]
        while stack:  # every link after its parent
            name = stack.pop()
            order.append(name)
            stack += [j.child for j in reversed(children.get(name, []))]
        self.order = order
        self.index = {n: i for i, n in enumerate(order)}
        full = {n: k for k, n in enumerate(robot._full_names)}
        self.parent, self.kind, self.dof = [-1], ["root"], [-1]
        origins, axes = [np.eye(4)], [np.array([1.0, 0.0, 0.0])]
        for name in order[1:]:
            j = parent_joint[name]
            self.parent.append(self.index[j.parent])
            kind = {"continuous": "revolute"}.get(j.type, j.type)
            self.kind.append(kind)
            self.dof.append(full[j.name] if kind in ("revolute", "prismatic") else -1)
            origins.append(np.eye(4) if j.origin is None else np.asarray(j.origin, float))
            a = np.array([1.0, 0.0, 0.0]) if j.axis is None else np.asarray(j.axis, float)
            axes.append(a / np.linalg.norm(a))
        L = len(order)
        O = torch.tensor(np.stack(origins), dtype=dtype).expand(self.B, L, 4, 4).clone()
        a = torch.tensor(np.stack(axes), dtype=dtype).expand(self.B, L, 3).clone()
        movable = torch.tensor([k in ("revolute", "prismatic") for k in self.kind])
        revolute = torch.tensor([k == "revolute" for k in self.kind])

        def draws(label: str, shape: tuple[int, ...]) -> Tensor:
            return torch.stack([torch.randn(*shape, generator=seeding.generator(s, "model-error", label),
                                            dtype=dtype) for s in seeds])

        e = errors
        if e.link_length:
            O[..., :3, 3] = O[..., :3, 3] * (1 + e.link_length * draws("link_length", (L,))).unsqueeze(-1)
        if e.axis:
            helper = torch.where((a[..., :1].abs() < 0.9), torch.tensor([1.0, 0, 0], dtype=dtype),
                                 torch.tensor([0, 1.0, 0], dtype=dtype))
            u = _unit(torch.cross(a, helper, dim=-1))
            v = torch.cross(a, u, dim=-1)
            z = draws("axis", (L, 2))
            tilt = e.axis * (z[..., :1] * u + z[..., 1:] * v) * movable.view(1, L, 1)
            a = _mm(_rotvec(tilt), a.unsqueeze(-1)).squeeze(-1)
        self.offset = torch.zeros(self.B, L, dtype=dtype)
        if e.joint_offset:
            self.offset = e.joint_offset * draws("joint_offset", (L,)) * revolute.view(1, L)
        base = _base_error(e, seeds, dtype)
        device = robot.lower.device
        self.O, self.a, self.base = O.to(device), a.to(device), base.to(device)
        self.offset = self.offset.to(device)

    def __getattr__(self, name: str):
        return getattr(self.robot, name)

    # ------------------------------------------------------------------- FK

    def _frames(self, q: Tensor) -> tuple[list[Tensor], list[Tensor]]:
        """Each link's world transform (N, 4, 4) and its joint's world axis (N, 3) at joints
        ``q`` (N, m)."""
        q_full = self.robot._full(q)
        N = q_full.shape[0]
        O, a, off, base = (_per_row(t, N, self.B) for t in (self.O, self.a, self.offset, self.base))
        T: list[Tensor] = [base]
        axes: list[Tensor] = [torch.zeros(N, 3, dtype=q_full.dtype, device=q_full.device)]
        for i in range(1, len(self.order)):
            at = _mm(T[self.parent[i]], O[:, i])  # the joint's frame
            axis = a[:, i]
            k = self.dof[i]
            if self.kind[i] == "revolute":
                motion = torch.eye(4, dtype=q_full.dtype, device=q_full.device).expand(N, 4, 4).clone()
                motion[:, :3, :3] = _rotation(axis, q_full[:, k] + off[:, i])
                T.append(_mm(at, motion))
            elif self.kind[i] == "prismatic":
                motion = torch.eye(4, dtype=q_full.dtype, device=q_full.device).expand(N, 4, 4).clone()
                motion[:, :3, 3] = axis * q_full[:, k].unsqueeze(-1)
                T.append(_mm(at, motion))
            else:
                T.append(at)
            axes.append(_mm(at[:, :3, :3], axis.unsqueeze(-1)).squeeze(-1))
        return T, axes

    def fk_matrices(self, q: Tensor, links: list[str]) -> Tensor:
        T, _ = self._frames(q)
        return torch.stack([T[self.index[n]] for n in links], dim=1)

    def fk(self, q: Tensor, links: list[str]) -> Tensor:
        return dq.from_matrix(self.fk_matrices(q, links))

    def jacobian(self, q: Tensor, links: list[str]) -> Tensor:
        """Geometric Jacobians of the model, rows ``(v, omega)`` in the base frame: (N, n, 6, m)."""
        T, axes = self._frames(q)
        N = T[0].shape[0]
        K = len(self.robot._full_names)
        out = []
        for link in links:
            i = self.index[link]
            p = T[i][:, :3, 3]
            cols = torch.zeros(N, 6, K, dtype=p.dtype, device=p.device)
            j = i
            while j > 0:  # the joints on the way from the link to the root
                k = self.dof[j]
                if k >= 0:
                    z, o = axes[j], T[j][:, :3, 3]  # a joint's motion leaves its frame's origin in place
                    if self.kind[j] == "revolute":
                        cols[:, :3, k] = torch.cross(z, p - o, dim=-1)
                        cols[:, 3:, k] = z
                    else:
                        cols[:, :3, k] = z
                j = self.parent[j]
            out.append((cols.unsqueeze(-1) * self.robot._A.view(1, 1, K, -1)).sum(-2))  # d q_full / d q
        return torch.stack(out, dim=1)


def _base_error(errors: ModelErrors, seeds: list[int], dtype) -> Tensor:
    """(B, 4, 4) the base frame's error of each episode."""
    def draws(label: str) -> Tensor:
        return torch.stack([torch.randn(3, generator=seeding.generator(s, "model-error", label), dtype=dtype)
                            for s in seeds])

    base = torch.eye(4, dtype=dtype).expand(len(seeds), 4, 4).clone()
    if errors.base_deg:
        base[:, :3, :3] = _rotvec(_unit(draws("base_axis")) * math.radians(errors.base_deg))
    if errors.base_mm:
        base[:, :3, 3] = _unit(draws("base_position")) * (errors.base_mm / 1000.0)
    return base


class NominalContinuum:
    """A continuum robot (:class:`~kmfbench.robots.continuum.ContinuumRobot`) with the errors
    ``errors`` drawn for each of the episodes ``seeds``: its constant-curvature FK and Jacobian
    with each episode's segment lengths, tendon radii and tendon angles (and base); every other
    attribute is the robot's. Each episode's map from actuators to bends is solved on its own
    (a pseudo-inverse per episode: the same alone and in any batch)."""

    def __init__(self, robot, seeds: list[int], errors: ModelErrors):
        self.robot, self.errors, self.B = robot, errors, len(seeds)
        dtype, device = robot.dtype, robot.lower.device
        segs = robot.spec.segments
        S = len(segs)

        def draws(label: str) -> Tensor:
            return torch.stack([torch.randn(S, generator=seeding.generator(s, "model-error", label), dtype=dtype)
                                for s in seeds])

        length = torch.tensor([seg.length for seg in segs], dtype=dtype).expand(self.B, S)
        radius = torch.tensor([seg.tendon_radius for seg in segs], dtype=dtype).expand(self.B, S)
        offset = torch.tensor([seg.offset for seg in segs], dtype=dtype).expand(self.B, S)
        if errors.segment_length:
            length = length * (1 + errors.segment_length * draws("segment_length"))
        if errors.tendon_radius:
            radius = radius * (1 + errors.tendon_radius * draws("tendon_radius"))
        if errors.tendon_offset:
            offset = offset + errors.tendon_offset * draws("tendon_offset")
        unit = robot.unit_scale.to(dtype=dtype, device="cpu")  # the plant's pull per unit
        P = []
        for b in range(self.B):  # pulls = C kappa, as ContinuumRobot builds it, with this episode's geometry
            C = torch.zeros(robot.n_joints, 2 * S, dtype=dtype)
            row = 0
            for j, seg in enumerate(segs):
                for i in range(seg.tendons):
                    beta = offset[b, j] + 2.0 * math.pi * i / seg.tendons
                    for k in range(j + 1):
                        C[row, 2 * k] = radius[b, j] * torch.cos(beta)
                        C[row, 2 * k + 1] = radius[b, j] * torch.sin(beta)
                    row += 1
            P.append(torch.linalg.pinv(C, rcond=1e-10) * unit.unsqueeze(0))
        self.P = torch.stack(P).to(device)  # (B, 2S, M)
        self.lengths = length.clone().to(device)
        self.base = _base_error(errors, seeds, dtype).to(device)

    def __getattr__(self, name: str):
        return getattr(self.robot, name)

    def _transforms(self, q: Tensor, P: Tensor, lengths: Tensor, base: Tensor) -> Tensor:
        """One row: (M,) actuators -> (S + 1, 4, 4) the base and every segment's end."""
        kappa = (P * q.unsqueeze(0)).sum(-1).view(-1, 2)
        seg = segment_transforms(kappa, lengths)
        T, out = base, [base]
        for k in range(seg.shape[0]):
            T = _mm(T, seg[k])
            out.append(T)
        return torch.stack(out)

    def _params(self, n: int) -> tuple[Tensor, Tensor, Tensor]:
        return tuple(_per_row(t, n, self.B) for t in (self.P, self.lengths, self.base))

    def fk_matrices(self, q: Tensor, links: list[str]) -> Tensor:
        q = q.to(self.robot.dtype)
        idx = [self.robot.link_index(n) for n in links]
        P, L, base = self._params(q.shape[0])
        T = torch.func.vmap(self._transforms)(q, P, L, base)
        return T[:, idx]

    def fk(self, q: Tensor, links: list[str]) -> Tensor:
        return dq.from_matrix(self.fk_matrices(q, links))

    def jacobian(self, q: Tensor, links: list[str]) -> Tensor:
        """Geometric Jacobians of the model, rows ``(v, omega)`` in the base frame: (N, n, 6, M),
        by forward-mode autograd, as :meth:`ContinuumRobot.jacobian`."""
        q = q.to(self.robot.dtype)
        idx = [self.robot.link_index(n) for n in links]
        P, L, base = self._params(q.shape[0])

        def f(q1, P1, L1, B1):
            T = self._transforms(q1, P1, L1, B1)[idx]
            return T, T

        dT, T = torch.func.vmap(torch.func.jacfwd(f, has_aux=True))(q, P, L, base)
        return geometric_jacobian(dT, T)


class Rewired:
    """A robot model (``inner``) that has the actuators wired otherwise than the plant: for
    each episode a signed permutation ``S`` (B, M, M) of the joint vector, the model's FK at
    ``S q`` and its Jacobian ``J(S q) S``; every other attribute is the inner model's."""

    def __init__(self, inner, seeds: list[int], enabled: list[int], flipped: int, swapped: int):
        self.inner, self.B = inner, len(seeds)
        M, dtype = inner.n_joints, inner.dtype
        m = len(enabled)
        S = torch.eye(M, dtype=dtype).expand(self.B, M, M).clone()
        for b, seed in enumerate(seeds):
            order = [enabled[i] for i in torch.randperm(m, generator=seeding.generator(seed, "model-error", "swapped"))]
            for p in range(min(swapped, m // 2)):
                i, j = order[2 * p], order[2 * p + 1]
                S[b, [i, j]] = S[b, [j, i]]
            signs = [enabled[i] for i in torch.randperm(m, generator=seeding.generator(seed, "model-error", "flipped"))]
            for j in signs[:min(flipped, m)]:
                S[b, j] = -S[b, j]
        self.S = S.to(inner.lower.device)

    def __getattr__(self, name: str):
        return getattr(self.inner, name)

    def _S(self, n: int) -> Tensor:
        return _per_row(self.S, n, self.B)

    def _wired(self, q: Tensor) -> Tensor:
        S = self._S(q.shape[0])
        return (S * q.to(S.dtype).unsqueeze(-2)).sum(-1)  # S q, row by row

    def fk_matrices(self, q: Tensor, links: list[str]) -> Tensor:
        return self.inner.fk_matrices(self._wired(q), links)

    def fk(self, q: Tensor, links: list[str]) -> Tensor:
        return self.inner.fk(self._wired(q), links)

    def jacobian(self, q: Tensor, links: list[str]) -> Tensor:
        J = self.inner.jacobian(self._wired(q), links)  # (N, n, 6, M)
        S = self._S(q.shape[0])
        return (J.unsqueeze(-1) * S.view(S.shape[0], 1, 1, *S.shape[1:])).sum(-2)


def handed(ep):
    """The robot model the references of the episodes ``ep`` are handed: the plant's robot
    (``model_kind: true``, or a nominal model without error), else its :class:`NominalRobot`."""
    robot = ep.model_robot or ep.robot
    errors = ModelErrors(**(ep.model_errors or {}))
    if ep.model_kind == "true" or not errors.any():
        return robot
    model = robot
    if errors.geometry():
        kind = NominalContinuum if getattr(robot, "continuum", False) else NominalRobot
        model = kind(robot, list(ep.seeds), errors)
    if errors.flipped or errors.swapped:
        model = Rewired(model, list(ep.seeds), list(ep.enabled), errors.flipped, errors.swapped)
    return model

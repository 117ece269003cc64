"""A robot: a URDF loaded into a pytorch-kinematics chain, with batched FK of control points.

The URDF is checked and parsed by :mod:`kmfbench.robots.urdf` (yourdfpy, float64 origins)
and the pytorch-kinematics frame tree is built from that parse. pytorch-kinematics' own
URDF parser rounds every joint origin to float32 (about 1e-8 m of error per joint);
building the tree from float64 origins makes float64 FK agree with a float64 product of
the transforms to about 1e-15 m.

**Joints.** The robot's joints (``joint_names``, ``n_joints``, the width of every joint
vector ``q``) are its *independent* movable joints, in the order of the file. A mimic joint
(``<mimic joint="leader" multiplier="k" offset="c"/>``) is no joint of its own: it takes
``k * q_leader + c`` in FK and moves when its leader moves; the Jacobian is with respect to
the independent joints (the chain rule through ``k``). A mimic joint's own limits are not
used (the leader's are).

**The default end effector** (``end_link``) and the links along the chain
(``chain_point``) come from the robot's structure
(:class:`kmfbench.robots.structure.UrdfStructure`), read from the file without torch.
"""

from __future__ import annotations

import copy
from collections import defaultdict
from pathlib import Path

import numpy as np
import pytorch_kinematics as pk
import torch
import yourdfpy
from pytorch_kinematics.frame import Frame, Joint, Link
from pytorch_kinematics.transforms import Transform3d

from kmfbench import dq
from kmfbench.errors import KmfbenchError
from kmfbench.robots import urdf as urdf_io
from kmfbench.robots.structure import EndEffector, UrdfStructure

__all__ = ["EndEffector", "Robot"]

_JOINT_TYPES = {"revolute": "revolute", "continuous": "revolute", "prismatic": "prismatic",
                "fixed": "fixed"}


def _build_chain(robot: yourdfpy.Robot, source: str, dtype: torch.dtype) -> pk.Chain:
    """A pytorch-kinematics chain with float64-exact joint origins (every movable joint a DoF),
    of a robot whose structure has been checked (:class:`UrdfStructure`)."""
    children: dict[str, list[yourdfpy.Joint]] = defaultdict(list)
    for j in robot.joints:
        children[j.parent].append(j)
    child_links = {j.child for j in robot.joints}
    roots = [link.name for link in robot.links if link.name not in child_links]

    def frame(link_name: str, joint: yourdfpy.Joint | None) -> Frame:
        f = Frame(link_name)
        f.link = Link(link_name)
        if joint is None:
            f.joint = Joint(dtype=dtype)
        else:
            origin = np.eye(4) if joint.origin is None else np.asarray(joint.origin, dtype=float)
            axis = np.array([1.0, 0, 0]) if joint.axis is None else np.asarray(joint.axis, float)
            if joint.type != "fixed" and not np.linalg.norm(axis) > 0:
                raise KmfbenchError("the axis is zero", source=source, field=f"joint '{joint.name}' <axis> xyz")
            f.joint = Joint(joint.name, offset=Transform3d(matrix=torch.tensor(origin, dtype=dtype)),
                            joint_type=_JOINT_TYPES[joint.type], axis=torch.tensor(axis, dtype=dtype),
                            dtype=dtype, limits=None)
        f.children = [frame(j.child, j) for j in children[link_name]]
        return f

    return pk.Chain(frame(roots[0], None), dtype=dtype)


class Robot(UrdfStructure):
    """A serial (or tree) robot loaded from a URDF: its structure (:class:`UrdfStructure`)
    and its kinematics.

    Attributes: ``name``, ``path``, ``joint_names`` (the m independent movable joints, in
    the order of the file), ``lower`` and ``upper`` (m,) limits (``-inf``/``inf`` where
    none), ``link_names``, ``mimics`` (mimic joint -> ``(leader, multiplier, offset)``),
    ``notes`` (what the URDF check accepted with a remark), ``end_effector`` (the default
    control point and why) and ``end_link`` (that link; an error when ambiguous).
    ``description``: yourdfpy's parse; ``structure``: a robot whose structure this one has
    (a modified copy's).
    """

    def __init__(self, path: str | Path, name: str | None = None, dtype: torch.dtype = torch.float64,
                 description: yourdfpy.Robot | None = None, structure: UrdfStructure | None = None):
        if structure is None:
            root, notes = urdf_io.check(path)
            super().__init__(path, name, root=root, notes=notes)
            description = urdf_io.parse(root, path).robot if description is None else description
        else:
            self.adopt(structure)
            self.name = name or structure.name
        self.dtype = dtype
        self.description = description
        source = str(self.path)
        self.chain = _build_chain(self.description, source, dtype)
        self.lower = torch.tensor([lo for lo, _ in self.limits], dtype=dtype)
        self.upper = torch.tensor([hi for _, hi in self.limits], dtype=dtype)
        # the chain's DoFs (every movable joint, in pytorch-kinematics order) as an affine map
        # of the independent joints: q_full = q @ A.T + b
        self._full_names: list[str] = list(self.chain.get_joint_parameter_names())
        index = {n: i for i, n in enumerate(self.joint_names)}
        A = torch.zeros(len(self._full_names), self.n_joints, dtype=dtype)
        b = torch.zeros(len(self._full_names), dtype=dtype)
        self._leader_of: list[int] = []
        for k, n in enumerate(self._full_names):
            leader, mult, off = self.mimics.get(n, (n, 1.0, 0.0))
            A[k, index[leader]] = mult
            b[k] = off
            self._leader_of.append(index[leader])
        self._A, self._b = A, b
        self._ancestors = {n: {int(i) for i in self.chain.parents_indices[idx]}
                           for idx, n in self.chain.idx_to_frame.items()}

    # ------------------------------------------------------------------ names

    @property
    def has_limits(self) -> bool:
        return bool(torch.isfinite(self.lower).any() or torch.isfinite(self.upper).any())

    def link_index(self, link: str, field: str | None = None) -> int:
        """The frame index of a link; an unknown name is a :class:`KmfbenchError`."""
        if link not in self.chain.frame_to_idx:
            super().link_index(link, field)  # the error
        return self.chain.frame_to_idx[link]

    def _moving_full(self, link: str) -> list[bool]:
        anc = self._ancestors[self.chain.idx_to_frame[self.link_index(link)]]
        return [int(self.chain._dof_frame_indices[k]) in anc for k in range(len(self._full_names))]

    def joints_moving(self, link: str) -> list[bool]:
        """For each joint, whether it moves ``link`` (it, or a joint that mimics it, is on the
        way from the root to ``link``)."""
        out = [False] * self.n_joints
        for k, moves in enumerate(self._moving_full(link)):
            if moves:
                out[self._leader_of[k]] = True
        return out

    def full_config(self, q: torch.Tensor) -> dict[str, torch.Tensor]:
        """Every movable joint's value, mimic joints included: name -> (B,)."""
        full = self._full(q)
        return {n: full[..., k] for k, n in enumerate(self._full_names)}

    def _full(self, q: torch.Tensor) -> torch.Tensor:
        q = q.to(self.dtype)
        return q @ self._A.T + self._b

    def check_joints(self, q: torch.Tensor, source: str | None = None) -> torch.Tensor:
        """``q`` as a (B, m) tensor of this dtype; the wrong width is an error."""
        q = torch.as_tensor(q, dtype=self.dtype)
        if q.ndim == 1:
            q = q.unsqueeze(0)
        if q.shape[-1] != self.n_joints:
            raise KmfbenchError(f"{self.name} has {self.n_joints} joints, got {q.shape[-1]} values",
                                source=source)
        if not torch.isfinite(q).all():
            raise KmfbenchError("joint values must be finite numbers", source=source)
        return q

    def clamp(self, q: torch.Tensor) -> torch.Tensor:
        """Joint values clamped into the limits."""
        return torch.maximum(torch.minimum(q, self.upper), self.lower)

    def zero_config(self) -> torch.Tensor:
        """The zero configuration, clamped into the limits: (m,)."""
        return self.clamp(torch.zeros(self.n_joints, dtype=self.dtype))

    def modified(self, scale: dict[str, float] | None = None,
                 offset: dict[str, float] | None = None) -> Robot:
        """A copy with changed geometry (the same joints, so the same joint vector).

        ``scale[link]`` multiplies the translation of the origin of the joint whose child
        is ``link`` (in a DH robot: the length ``a`` and offset ``d`` that lead to it);
        ``offset[joint]`` turns that joint's origin by the angle (rad) about its axis, a
        fixed offset of its zero.
        """
        self.check_change(scale, offset)
        desc = copy.deepcopy(self.description)
        by_child = {j.child: j for j in desc.joints}
        by_name = {j.name: j for j in desc.joints}
        for link, factor in (scale or {}).items():
            j = by_child[link]
            j.origin = np.array(j.origin if j.origin is not None else np.eye(4), dtype=float)
            j.origin[:3, 3] *= factor
        for name, angle in (offset or {}).items():
            j = by_name[name]
            origin = np.array(j.origin if j.origin is not None else np.eye(4), dtype=float)
            axis = np.asarray(j.axis if j.axis is not None else [1.0, 0, 0], dtype=float)
            turn = torch.tensor(np.concatenate([[np.cos(angle / 2)], np.sin(angle / 2) * axis / np.linalg.norm(axis)]))
            R = np.eye(4)
            R[:3, :3] = dq.quat_to_matrix(turn).numpy()
            j.origin = origin @ R
        return Robot(self.path, name=self.name, dtype=self.dtype, description=desc, structure=self)

    def to(self, device: str | torch.device | None = None, dtype: torch.dtype | None = None) -> Robot:
        """A copy whose tensors (the chain, the limits) live on ``device`` with ``dtype``."""
        new = copy.copy(self)
        new.dtype = dtype or self.dtype
        new.chain = copy.deepcopy(self.chain).to(dtype=new.dtype, device=device)
        for name in ("lower", "upper", "_A", "_b"):
            setattr(new, name, getattr(self, name).to(device=device, dtype=new.dtype))
        return new

    # --------------------------------------------------------------------- FK

    def fk_matrices(self, q: torch.Tensor, links: list[str]) -> torch.Tensor:
        """World transforms of ``links``: (B, m) joint values -> (B, n, 4, 4)."""
        idx = torch.tensor([self.link_index(n) for n in links], dtype=torch.long)
        T = self.chain.forward_kinematics_tensor(self._full(q))  # (frames, B, 4, 4)
        return T[idx].transpose(0, 1)

    def fk(self, q: torch.Tensor, links: list[str]) -> torch.Tensor:
        """Poses of ``links`` as unit dual quaternions: (B, m) -> (B, n, 8), ``w >= 0``."""
        return dq.from_matrix(self.fk_matrices(q, links))

    def jacobian(self, q: torch.Tensor, links: list[str]) -> torch.Tensor:
        """Geometric Jacobians in the world frame, rows ``(v, omega)``: (B, n, 6, m).

        Column j of a link's Jacobian is zero where joint j does not move that link; a
        joint's column includes the motion of the joints that mimic it.
        """
        T = self.chain.forward_kinematics_tensor(self._full(q))  # (frames, B, 4, 4)
        dof = self.chain._dof_frame_indices
        z = torch.einsum("jbik,jk->jbi", T[dof, :, :3, :3], self.chain.axes)  # (m, B, 3)
        o = T[dof, :, :3, 3]
        revolute = self.chain._dof_is_revolute.view(-1, 1, 1)
        out = []
        for link in links:
            fi = self.link_index(link)
            p = T[fi, :, :3, 3]
            jv = torch.where(revolute, torch.cross(z, p.unsqueeze(0) - o, dim=-1), z)
            jw = torch.where(revolute, z, torch.zeros_like(z))
            mask = torch.tensor(self._moving_full(link), dtype=self.dtype).view(-1, 1, 1)
            full = (torch.cat((jv, jw), dim=-1) * mask).permute(1, 2, 0)  # (B, 6, m_full)
            out.append(full @ self._A)  # (B, 6, m): d q_full / d q = A
        return torch.stack(out, dim=1)


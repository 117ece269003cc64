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

**The default end effector** (``end_link``) is the end of the longest chain of movable
joints from the root. Where that chain ends, the links fixed below it are helper frames
(collision or sensor frames, a flange): a fixed leaf is the end effector only if it is the
only one there, otherwise the link of the last movable joint is. Two or more equally long
chains (two arms, a hand with fingers) leave the robot without a default: ``end_link``
raises a :class:`KmfbenchError` listing the candidates, so that a study names its control
points.
"""

from __future__ import annotations

import copy
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytorch_kinematics as pk
import torch
import yourdfpy
from pytorch_kinematics.frame import Frame, Joint, Link
from pytorch_kinematics.transforms import Transform3d

from kmfbench import dq
from kmfbench.errors import KmfbenchError
from kmfbench.inputs import did_you_mean
from kmfbench.robots import urdf as urdf_io

_JOINT_TYPES = {"revolute": "revolute", "continuous": "revolute", "prismatic": "prismatic",
                "fixed": "fixed"}


def _build_chain(robot: yourdfpy.Robot, source: str, dtype: torch.dtype) -> pk.Chain:
    """A pytorch-kinematics chain with float64-exact joint origins (every movable joint a DoF)."""
    names = {link.name for link in robot.links}
    children: dict[str, list[yourdfpy.Joint]] = defaultdict(list)
    child_links = set()
    for j in robot.joints:
        if j.type not in _JOINT_TYPES:
            raise KmfbenchError(f"joint type '{j.type}' is not supported (revolute, continuous,"
                                " prismatic, fixed)", source=source, field=f"joint '{j.name}'")
        for end in (j.parent, j.child):
            if end not in names:
                raise KmfbenchError(f"refers to a link '{end}' that is not defined",
                                    source=source, field=f"joint '{j.name}'")
        if j.child in child_links:
            raise KmfbenchError(f"link '{j.child}' has two parents", source=source,
                                field=f"joint '{j.name}' <child> link")
        child_links.add(j.child)
        children[j.parent].append(j)
    roots = [link.name for link in robot.links if link.name not in child_links]
    if len(roots) != 1:
        raise KmfbenchError(f"expected one root link, found {len(roots)}: {roots}", source=source)

    def frame(link_name: str, joint: yourdfpy.Joint | None, depth: int = 0) -> Frame:
        if depth > 10_000:
            raise KmfbenchError("the joints form a cycle", source=source)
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
        f.children = [frame(j.child, j, depth + 1) for j in children[link_name]]
        return f

    return pk.Chain(frame(roots[0], None), dtype=dtype)


@dataclass
class EndEffector:
    """The default control point and why: ``link`` is None when the robot is ambiguous."""

    link: str | None
    reason: str
    candidates: list[str] = field(default_factory=list)
    branch: str | None = None  #: where the equally long chains part (ambiguous robots)


def _limits(j: yourdfpy.Joint) -> tuple[float, float]:
    lim = j.limit
    if j.type in ("revolute", "prismatic") and lim is not None and lim.lower is not None \
            and lim.upper is not None:
        return float(lim.lower), float(lim.upper)
    return -float("inf"), float("inf")


def _resolve_mimics(robot: yourdfpy.Robot, source: str) -> dict[str, tuple[str, float, float]]:
    """Mimic joint -> (independent leader, multiplier, offset), chains of mimics composed."""
    direct = {j.name: j.mimic for j in robot.joints if j.type != "fixed" and j.mimic is not None}
    out: dict[str, tuple[str, float, float]] = {}
    for name in direct:
        k, c, cur, seen = 1.0, 0.0, name, {name}
        while cur in direct:
            m = direct[cur]
            mult = 1.0 if m.multiplier is None else float(m.multiplier)
            off = 0.0 if m.offset is None else float(m.offset)
            c, k = c + k * off, k * mult  # q_cur = mult * q_next + off
            cur = m.joint
            if cur in seen:
                raise KmfbenchError("mimic joints form a cycle", source=source, field=f"joint '{name}' <mimic>")
            seen.add(cur)
        out[name] = (cur, k, c)
    return out


class Robot:
    continuum = False  #: (a tendon-driven continuum robot is a ContinuumRobot)
    """A serial (or tree) robot loaded from a URDF.

    Attributes: ``name``, ``path``, ``joint_names`` (the m independent movable joints, in
    the order of the file), ``lower`` and ``upper`` (m,) limits (``-inf``/``inf`` where
    none), ``link_names``, ``mimics`` (mimic joint -> ``(leader, multiplier, offset)``),
    ``notes`` (what the URDF check accepted with a remark), ``end_effector`` (the default
    control point and why) and ``end_link`` (that link; an error when ambiguous).
    """

    def __init__(self, path: str | Path, name: str | None = None, dtype: torch.dtype = torch.float64,
                 description: yourdfpy.Robot | None = None):
        self.path = Path(path)
        self.dtype = dtype
        self.notes: list[str] = []
        if description is None:
            parsed, self.notes = urdf_io.read(self.path)
            description = parsed.robot
        self.description = description
        self.name = name or self.description.name or self.path.stem
        source = str(self.path)
        self.chain = _build_chain(self.description, source, dtype)
        self.mimics = _resolve_mimics(self.description, source)
        movable = [j for j in self.description.joints if j.type != "fixed"]
        self.joint_names: list[str] = [j.name for j in movable if j.name not in self.mimics]
        if not self.joint_names:
            raise KmfbenchError("has no movable joint (revolute, continuous or prismatic)", source=source)
        self.link_names: list[str] = list(self.chain.get_link_names())
        by_name = {j.name: j for j in movable}
        #: each joint's unit: rad (revolute, continuous) or m (prismatic)
        self.units: list[str] = ["m" if by_name[n].type == "prismatic" else "rad" for n in self.joint_names]
        bounds = [_limits(by_name[n]) for n in self.joint_names]
        self.lower = torch.tensor([b[0] for b in bounds], dtype=dtype)
        self.upper = torch.tensor([b[1] for b in bounds], dtype=dtype)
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
        self.end_effector = self._default_end()

    # ------------------------------------------------------------ end effector

    def _default_end(self) -> EndEffector:
        kids: dict[str, list[yourdfpy.Joint]] = defaultdict(list)
        for j in self.description.joints:
            kids[j.parent].append(j)
        children = {j.child for j in self.description.joints}
        root = next(link.name for link in self.description.links if link.name not in children)
        height: dict[str, int] = {}

        def h(link: str) -> int:  # most movable joints on a way down from link
            if link not in height:
                height[link] = max((int(j.type != "fixed") + h(j.child) for j in kids[link]), default=0)
            return height[link]

        def leaves(link: str) -> list[str]:
            if not kids[link]:
                return [link]
            return [x for j in kids[link] for x in leaves(j.child)]

        branch: list[str] = []

        def ends(link: str) -> list[str]:  # the child links of the last movable joints
            if h(link) == 0:
                return [link]
            best = h(link)
            tied = [j for j in kids[link] if int(j.type != "fixed") + h(j.child) == best]
            if len(tied) > 1 and not branch:
                branch.append(link)
            return [e for j in tied for e in ends(j.child)]

        def tip(link: str) -> str:
            below = leaves(link)
            return below[0] if len(below) == 1 else link

        found = ends(root)
        n = h(root)
        if len(found) > 1:
            return EndEffector(None, f"{len(found)} chains of {n} movable joints each, parting at "
                               f"{branch[0]}", candidates=[tip(x) for x in found], branch=branch[0])
        last = found[0]
        link = tip(last)
        why = f"the end of the longest chain of movable joints ({n}, from {root})"
        if link != last:
            return EndEffector(link, f"the only link fixed below {last}, {why}")
        extra = [x for x in leaves(last) if x != last]
        if extra:
            why += f"; the links fixed below it ({', '.join(extra)}) are helper frames"
        return EndEffector(link, why)

    @property
    def end_link(self) -> str:
        """The default control point; a :class:`KmfbenchError` for a robot without one."""
        e = self.end_effector
        if e.link is None:
            raise KmfbenchError(f"{self.name} has no single end effector ({e.reason}): name the "
                                f"control points, for example among {', '.join(e.candidates)} or {e.branch}")
        return e.link

    # ------------------------------------------------------------------ names

    @property
    def n_joints(self) -> int:
        return len(self.joint_names)

    @property
    def has_limits(self) -> bool:
        return bool(torch.isfinite(self.lower).any() or torch.isfinite(self.upper).any())

    def link_index(self, link: str, field: str | None = None) -> int:
        """The frame index of a link; an unknown name is a :class:`KmfbenchError`."""
        if link not in self.chain.frame_to_idx:
            raise KmfbenchError(f"unknown link '{link}' ({self.name} has {self.describe_links()})"
                                + did_you_mean(link, self.link_names), field=field)
        return self.chain.frame_to_idx[link]

    def describe_links(self) -> str:
        """A short list of the link names, ranges folded (``link_0..link_9``)."""
        plain = [n for n in self.link_names if not n.endswith("_q")]
        nums = [n for n in plain if n.startswith("link_") and n[5:].isdigit()]
        rest = [n for n in plain if n not in nums]
        parts = []
        if len(nums) > 2:
            idx = sorted(int(n[5:]) for n in nums)
            if idx == list(range(idx[0], idx[-1] + 1)):
                parts.append(f"link_{idx[0]}..link_{idx[-1]}")
                nums = []
        return ", ".join(parts + nums + rest)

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
        desc = copy.deepcopy(self.description)
        by_child = {j.child: j for j in desc.joints}
        by_name = {j.name: j for j in desc.joints}
        for link, factor in (scale or {}).items():
            if link not in by_child:
                raise KmfbenchError(f"unknown link '{link}' ({self.name} has {self.describe_links()})"
                                    + did_you_mean(link, list(by_child)))
            j = by_child[link]
            j.origin = np.array(j.origin if j.origin is not None else np.eye(4), dtype=float)
            j.origin[:3, 3] *= factor
        for name, angle in (offset or {}).items():
            if name not in by_name or by_name[name].type == "fixed":
                raise KmfbenchError(f"unknown joint '{name}' ({self.name} has {', '.join(self.joint_names)})"
                                    + did_you_mean(name, self.joint_names))
            j = by_name[name]
            origin = np.array(j.origin if j.origin is not None else np.eye(4), dtype=float)
            axis = np.asarray(j.axis if j.axis is not None else [1.0, 0, 0], dtype=float)
            turn = torch.tensor(np.concatenate([[np.cos(angle / 2)], np.sin(angle / 2) * axis / np.linalg.norm(axis)]))
            R = np.eye(4)
            R[:3, :3] = dq.quat_to_matrix(turn).numpy()
            j.origin = origin @ R
        return Robot(self.path, name=self.name, dtype=self.dtype, description=desc)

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


def chain_point(robot: Robot, fraction: float) -> str:
    """The link that ends the first ``round(fraction * m)`` movable joints along the chain to
    the end effector: the parent link of the next movable joint (the end effector itself
    for fraction 1). In a standard-DH robot from a DH table this is ``link_i``, the end of
    link i."""
    chain = robot.chain
    path = [chain.idx_to_frame[int(i)] for i in chain.parents_indices[chain.frame_to_idx[robot.end_link]]]
    movable = [k for k, name in enumerate(path) if chain.find_frame(name).joint.joint_type != "fixed"
               and chain.find_frame(name).joint.name not in robot.mimics]
    j = max(1, min(len(movable), round(fraction * len(movable))))
    if j == len(movable):
        return robot.end_link
    return path[movable[j] - 1]

"""A robot: a URDF loaded into a pytorch-kinematics chain, with batched FK of control points.

The URDF is parsed by yourdfpy (float64 origins) and the pytorch-kinematics frame tree is
built from that parse. pytorch-kinematics' own URDF parser rounds every joint origin to
float32 (about 1e-8 m of error per joint); building the tree from float64 origins makes
float64 FK agree with a float64 product of the transforms to about 1e-15 m.
"""

from __future__ import annotations

import copy
from collections import defaultdict
from pathlib import Path

import numpy as np
import pytorch_kinematics as pk
import torch
import yourdfpy
from lxml import etree
from pytorch_kinematics.frame import Frame, Joint, Link
from pytorch_kinematics.transforms import Transform3d

from kmfbench import dq
from kmfbench.errors import KmfbenchError
from kmfbench.inputs import did_you_mean

_JOINT_TYPES = {"revolute": "revolute", "continuous": "revolute", "prismatic": "prismatic",
                "fixed": "fixed"}


def parse_urdf(path: str | Path) -> yourdfpy.URDF:
    """Parse a URDF file without meshes; any failure is a :class:`KmfbenchError`."""
    path = Path(path)
    if not path.is_file():
        raise KmfbenchError("no such file", source=str(path))
    try:  # strict XML first: yourdfpy would quietly recover from a truncated file
        etree.parse(str(path), etree.XMLParser(remove_blank_text=True))
    except etree.XMLSyntaxError as e:
        raise KmfbenchError(f"not a valid URDF: XML error: {e.msg}", source=str(path),
                            field=f"line {e.lineno}") from None
    try:
        urdf = yourdfpy.URDF.load(str(path), build_scene_graph=False, load_meshes=False,
                                  build_collision_scene_graph=False)
    except Exception as e:  # yourdfpy/lxml raise many kinds on malformed files
        raise KmfbenchError(f"not a valid URDF: {' '.join(str(e).split()) or type(e).__name__}",
                            source=str(path)) from None
    if urdf.robot is None or not urdf.robot.links:
        raise KmfbenchError("not a valid URDF: no <link>", source=str(path))
    return urdf


def _build_chain(robot: yourdfpy.Robot, source: str, dtype: torch.dtype) -> pk.Chain:
    """A pytorch-kinematics chain with float64-exact joint origins."""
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
            raise KmfbenchError(f"link '{j.child}' has two parents", source=source)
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
                raise KmfbenchError("joint axis is zero", source=source, field=f"joint '{joint.name}'")
            limits = None
            lim = joint.limit
            if joint.type in ("revolute", "prismatic") and lim is not None \
                    and lim.lower is not None and lim.upper is not None:
                limits = (float(lim.lower), float(lim.upper))
            f.joint = Joint(joint.name, offset=Transform3d(matrix=torch.tensor(origin, dtype=dtype)),
                            joint_type=_JOINT_TYPES[joint.type], axis=torch.tensor(axis, dtype=dtype),
                            dtype=dtype, limits=limits)
        f.children = [frame(j.child, j, depth + 1) for j in children[link_name]]
        return f

    return pk.Chain(frame(roots[0], None), dtype=dtype)


class Robot:
    """A serial (or tree) robot loaded from a URDF.

    Attributes: ``name``, ``path``, ``joint_names`` (the m movable joints, in
    pytorch-kinematics order), ``lower`` and ``upper`` (m,) limits (``-inf``/``inf`` where
    none), ``link_names``, ``end_link`` (the deepest link, the default control point).
    """

    def __init__(self, path: str | Path, name: str | None = None, dtype: torch.dtype = torch.float64,
                 description: yourdfpy.Robot | None = None):
        self.path = Path(path)
        self.dtype = dtype
        self.description = description or parse_urdf(self.path).robot
        self.name = name or self.description.name or self.path.stem
        self.chain = _build_chain(self.description, str(self.path), dtype)
        self.joint_names: list[str] = list(self.chain.get_joint_parameter_names())
        if not self.joint_names:
            raise KmfbenchError("has no movable joint (revolute, continuous or prismatic)",
                                source=str(self.path))
        self.link_names: list[str] = list(self.chain.get_link_names())
        low, high = self.chain.get_joint_limits()
        self.lower = torch.tensor(low, dtype=dtype)
        self.upper = torch.tensor(high, dtype=dtype)
        depth = {n: len(self.chain.parents_indices[i]) for i, n in self.chain.idx_to_frame.items()}
        self.end_link = max(self.link_names, key=lambda n: depth[n])  # first deepest
        self._ancestors = {n: {int(i) for i in self.chain.parents_indices[idx]}
                           for idx, n in self.chain.idx_to_frame.items()}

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

    def joints_moving(self, link: str) -> list[bool]:
        """For each movable joint, whether it moves ``link`` (True for its ancestors)."""
        anc = self._ancestors[self.chain.idx_to_frame[self.link_index(link)]]
        return [int(self.chain._dof_frame_indices[j]) in anc for j in range(self.n_joints)]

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

    # --------------------------------------------------------------------- FK

    def fk_matrices(self, q: torch.Tensor, links: list[str]) -> torch.Tensor:
        """World transforms of ``links``: (B, m) joint values -> (B, n, 4, 4)."""
        idx = torch.tensor([self.link_index(n) for n in links], dtype=torch.long)
        T = self.chain.forward_kinematics_tensor(q.to(self.dtype))  # (frames, B, 4, 4)
        return T[idx].transpose(0, 1)

    def fk(self, q: torch.Tensor, links: list[str]) -> torch.Tensor:
        """Poses of ``links`` as unit dual quaternions: (B, m) -> (B, n, 8), ``w >= 0``."""
        return dq.from_matrix(self.fk_matrices(q, links))

    def jacobian(self, q: torch.Tensor, links: list[str]) -> torch.Tensor:
        """Geometric Jacobians in the world frame, rows ``(v, omega)``: (B, n, 6, m).

        Column j of a link's Jacobian is zero where joint j does not move that link.
        """
        T = self.chain.forward_kinematics_tensor(q.to(self.dtype))  # (frames, B, 4, 4)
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
            mask = torch.tensor(self.joints_moving(link), dtype=self.dtype).view(-1, 1, 1)
            out.append((torch.cat((jv, jw), dim=-1) * mask).permute(1, 2, 0))  # (B, 6, m)
        return torch.stack(out, dim=1)


def chain_point(robot: Robot, fraction: float) -> str:
    """The link that ends the first ``round(fraction * m)`` movable joints along the chain to
    the end effector: the parent link of the next movable joint (the end effector itself
    for fraction 1). In a standard-DH robot from a DH table this is ``link_i``, the end of
    link i."""
    chain = robot.chain
    path = [chain.idx_to_frame[int(i)] for i in chain.parents_indices[chain.frame_to_idx[robot.end_link]]]
    movable = [k for k, name in enumerate(path) if chain.find_frame(name).joint.joint_type != "fixed"]
    j = max(1, min(len(movable), round(fraction * len(movable))))
    if j == len(movable):
        return robot.end_link
    return path[movable[j] - 1]

"""What a robot is made of, without its kinematics: its actuators, its links, its default
end effector, the links along its chain, read from its file without torch.

Planning a study (``kmfbench validate``) checks every name a study gives against these
(control points, joints, a change's links), so it needs no forward kinematics.
:class:`kmfbench.robots.model.Robot` (a URDF) and
:class:`kmfbench.robots.continuum.ContinuumRobot` build their kinematics on them.

**A URDF's structure** (:class:`UrdfStructure`) is read from the checked XML
(:func:`kmfbench.robots.urdf.check`): its *joints* are the independent movable joints in the
order of the file (a mimic joint follows its leader, see :mod:`kmfbench.robots.model`); its
*links* are in depth-first order from the root, each link's children in the order of the
file's joints (pytorch-kinematics' frame order); the *default end effector* is the end of
the longest chain of movable joints from the root. Where that chain ends, the links fixed
below it are helper frames (collision or sensor frames, a flange): a fixed leaf is the end
effector only if it is the only one there, otherwise the link of the last movable joint
is. Two or more equally long chains (two arms, a hand with fingers) leave the robot without
a default, so that a study names its control points.

**A continuum robot's structure** (:class:`~kmfbench.robots.continuum_file.ContinuumStructure`)
comes from its ``NAME.tdcr.yaml`` file (:mod:`kmfbench.robots.continuum_file`).
"""

from __future__ import annotations

import math
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

from kmfbench.errors import KmfbenchError
from kmfbench.inputs import did_you_mean
from kmfbench.robots import urdf as urdf_io


@dataclass
class EndEffector:
    """The default control point and why: ``link`` is None when the robot is ambiguous."""

    link: str | None
    reason: str
    candidates: list[str] = field(default_factory=list)
    branch: str | None = None  #: where the equally long chains part (ambiguous robots)


class Structure:
    """The names of a robot: ``name``, ``path``, ``joint_names`` (its m actuators),
    ``limits`` (each actuator's ``(lower, upper)``, ``-inf``/``inf`` where none), ``units``,
    ``link_names`` (its control points), ``mimics``, ``notes`` and ``end_effector``."""

    continuum = False
    name: str
    path: Path
    joint_names: list[str]
    limits: list[tuple[float, float]]
    units: list[str]
    link_names: list[str]
    mimics: dict[str, tuple[str, float, float]]
    notes: list[str]
    end_effector: EndEffector

    @property
    def n_joints(self) -> int:
        return len(self.joint_names)

    @property
    def end_link(self) -> str:
        """The default control point; a :class:`KmfbenchError` for a robot without one."""
        e = self.end_effector
        if e.link is None:
            raise KmfbenchError(f"{self.name} has no single end effector ({e.reason}): name the "
                                f"control points, for example among {', '.join(e.candidates)} or {e.branch}")
        return e.link

    def link_index(self, link: str, field: str | None = None) -> int:
        """The position of a link in ``link_names``; an unknown name is a :class:`KmfbenchError`."""
        if link not in self.link_names:
            raise KmfbenchError(f"unknown link '{link}' ({self.name} has {self.describe_links()})"
                                + did_you_mean(link, self.link_names), field=field)
        return self.link_names.index(link)

    def describe_links(self) -> str:
        raise NotImplementedError

    def parent(self, link: str) -> str:
        """The link that ``link`` hangs from ("" for the root)."""
        raise NotImplementedError

    def chain_point(self, fraction: float) -> str:
        raise NotImplementedError

    def check_change(self, scale: dict[str, float] | None, offset: dict[str, float] | None) -> None:
        """A :class:`KmfbenchError` where ``modified(scale, offset)`` names what the robot lacks."""
        raise NotImplementedError


# ------------------------------------------------------------------------- URDF


@dataclass
class _Joint:
    name: str
    type: str
    parent: str
    child: str
    mimic: tuple[str, float, float] | None  #: (leader, multiplier, offset)
    length: float  #: the length of its origin's translation (m; nan: unreadable)
    limits: tuple[float, float]  #: (lower, upper); -inf/inf where not both given or not limited


def _bounds(el) -> tuple[float, float]:
    """A joint's ``(lower, upper)``: its ``<limit>``'s where a revolute or prismatic joint gives
    both, else ``(-inf, inf)``."""
    lim = el.find("limit")
    if el.get("type") in ("revolute", "prismatic") and lim is not None \
            and lim.get("lower") is not None and lim.get("upper") is not None:
        return float(lim.get("lower")), float(lim.get("upper"))
    return -math.inf, math.inf


def _origin_length(el) -> float:
    origin = el.find("origin")
    xyz = origin.get("xyz") if origin is not None else None
    if xyz is None:
        return 0.0
    try:
        return math.sqrt(sum(float(v) ** 2 for v in xyz.split()))
    except ValueError:
        return math.nan


def _joints(root) -> list[_Joint]:
    out = []
    for el in root.findall("joint"):
        m = el.find("mimic")
        mimic = None
        if m is not None and el.get("type") != "fixed":
            mult, off = m.get("multiplier"), m.get("offset")
            mimic = (m.get("joint"), 1.0 if mult is None else float(mult), 0.0 if off is None else float(off))
        out.append(_Joint(el.get("name"), el.get("type"), el.find("parent").get("link"),
                          el.find("child").get("link"), mimic, _origin_length(el), _bounds(el)))
    return out


def resolve_mimics(joints: list[_Joint], source: str) -> dict[str, tuple[str, float, float]]:
    """Mimic joint -> (independent leader, multiplier, offset), chains of mimics composed."""
    direct = {j.name: j.mimic for j in joints if j.mimic is not None}
    out: dict[str, tuple[str, float, float]] = {}
    for name in direct:
        k, c, cur, seen = 1.0, 0.0, name, {name}
        while cur in direct:
            leader, mult, off = direct[cur]
            c, k = c + k * off, k * mult  # q_cur = mult * q_next + off
            cur = leader
            if cur in seen:
                raise KmfbenchError("mimic joints form a cycle", source=source, field=f"joint '{name}' <mimic>")
            seen.add(cur)
        out[name] = (cur, k, c)
    return out


class UrdfStructure(Structure):
    """The structure of a URDF (see the module docstring); ``root``: its element as
    :func:`kmfbench.robots.urdf.check` gave it (read from ``path`` when not given)."""

    def __init__(self, path: str | Path, name: str | None = None, root=None, notes: list[str] | None = None):
        self.path = Path(path)
        source = str(self.path)
        if root is None:
            root, notes = urdf_io.check(self.path)
        self.notes = list(notes or [])
        self.name = name or root.get("name") or self.path.stem
        joints = _joints(root)
        links = [el.get("name") for el in root.findall("link")]
        kids: dict[str, list[_Joint]] = defaultdict(list)
        parent_of: dict[str, _Joint] = {}
        for j in joints:
            if j.child in parent_of:
                raise KmfbenchError(f"link '{j.child}' has two parents", source=source,
                                    field=f"joint '{j.name}' <child> link")
            parent_of[j.child] = j
            kids[j.parent].append(j)
        roots = [n for n in links if n not in parent_of]
        if len(roots) != 1:
            raise KmfbenchError(f"expected one root link, found {len(roots)}: {roots}", source=source)
        self.root_link = roots[0]
        order: list[str] = []
        todo = [self.root_link]
        while todo:  # depth first, children in the order of the file
            link = todo.pop()
            order.append(link)
            todo += [j.child for j in reversed(kids[link])]
        if len(order) != len(links):
            raise KmfbenchError("the joints form a cycle", source=source)
        self.link_names = order
        self._kids, self._parent_of = kids, parent_of
        self.mimics = resolve_mimics(joints, source)
        movable = [j for j in joints if j.type != "fixed"]
        independent = [j for j in movable if j.name not in self.mimics]
        self.joint_names = [j.name for j in independent]
        if not self.joint_names:
            raise KmfbenchError("has no movable joint (revolute, continuous or prismatic)", source=source)
        self.limits = [j.limits for j in independent]
        #: each joint's unit: rad (revolute, continuous) or m (prismatic)
        self.units = ["m" if j.type == "prismatic" else "rad" for j in independent]
        self._joint_types = {j.name: j.type for j in joints}
        self.end_effector = self._default_end()

    def adopt(self, other: UrdfStructure) -> None:
        """Take ``other``'s structure (a copy with the same joints and links)."""
        for key in ("path", "notes", "name", "root_link", "link_names", "_kids", "_parent_of", "mimics",
                    "joint_names", "limits", "units", "_joint_types", "end_effector"):
            setattr(self, key, getattr(other, key))

    def _default_end(self) -> EndEffector:
        kids, root = self._kids, self.root_link
        order = [root]  # every link below the root, each after its parent (no recursion: chains of any length)
        for link in order:
            order.extend(j.child for j in kids[link])
        height: dict[str, int] = {}  # most movable joints on a way down from a link
        for link in reversed(order):
            height[link] = max((int(j.type != "fixed") + height[j.child] for j in kids[link]), default=0)

        def below(link: str, expand) -> list[str]:  # depth first, in the file's order: the links expand stops at
            out, stack = [], [link]
            while stack:
                x = stack.pop()
                nxt = expand(x)
                if nxt is None:
                    out.append(x)
                else:
                    stack.extend(reversed(nxt))
            return out

        def leaves(link: str) -> list[str]:
            return below(link, lambda x: [j.child for j in kids[x]] or None)

        branch: list[str] = []

        def tied(link: str) -> list[str] | None:  # the child links on a longest way down, None at its end
            if height[link] == 0:
                return None
            best = [j.child for j in kids[link] if int(j.type != "fixed") + height[j.child] == height[link]]
            if len(best) > 1 and not branch:
                branch.append(link)
            return best

        def tip(link: str) -> str:
            under = leaves(link)
            return under[0] if len(under) == 1 else link

        found = below(root, tied)  # the child links of the last movable joints
        n = height[root]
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

    def parent(self, link: str) -> str:
        return self._parent_of[link].parent if link in self._parent_of else ""

    def path_to(self, link: str) -> list[str]:
        """The links from the root to ``link``, both included."""
        path = [link]
        while path[-1] in self._parent_of:
            path.append(self._parent_of[path[-1]].parent)
        return path[::-1]

    def chain_point(self, fraction: float) -> str:
        """The link that ends the first ``round(fraction * m)`` movable joints along the chain to
        the end effector: the parent link of the next movable joint (the end effector itself
        for fraction 1). In a standard-DH robot from a DH table this is ``link_i``, the end of
        link i."""
        path = self.path_to(self.end_link)
        movable = [k for k, name in enumerate(path) if name in self._parent_of
                   and self._parent_of[name].type != "fixed" and self._parent_of[name].name not in self.mimics]
        j = max(1, min(len(movable), round(fraction * len(movable))))
        if j == len(movable):
            return self.end_link
        return path[movable[j] - 1]

    def check_change(self, scale: dict[str, float] | None, offset: dict[str, float] | None) -> None:
        """``scale`` names links that a joint leads to by an origin of some length (scaling a
        zero-length origin would change nothing), ``offset`` movable joints."""
        for link in scale or {}:
            if link not in self._parent_of:
                raise KmfbenchError(f"unknown link '{link}' ({self.name} has {self.describe_links()})"
                                    + did_you_mean(link, list(self._parent_of)))
            joint = self._parent_of[link]
            if joint.length == 0.0:
                above, hint = joint.parent, ""
                while above in self._parent_of:  # the nearest origin above it that has a length
                    if self._parent_of[above].length != 0.0:
                        hint = f" (scale '{above}': the origin that leads to it has the length)"
                        break
                    above = self._parent_of[above].parent
                raise KmfbenchError(f"scaling '{link}' changes nothing: the origin of joint '{joint.name}' "
                                    f"that leads to it has no length{hint}")
        for name in offset or {}:
            if self._joint_types.get(name, "fixed") == "fixed":
                raise KmfbenchError(f"unknown joint '{name}' ({self.name} has {', '.join(self.joint_names)})"
                                    + did_you_mean(name, self.joint_names))

"""Reading a URDF file: strict checks of the XML, then yourdfpy's float64 parse.

Every problem is a :class:`~kmfbench.errors.KmfbenchError` whose one line names the file
and the element (``joint 'elbow' <axis> xyz``). Checked before anything is built:

- the file is XML whose root is ``<robot>`` (an SDF ``<sdf>`` or MJCF ``<mujoco>`` file
  is named as such), with no xacro markup left (``<xacro:...>`` elements, ``${...}`` or
  ``$(...)`` in an attribute: run xacro first);
- link and joint names are present and unique; a joint has a known type, a parent and a
  child link that exist;
- every number the kinematics or the dynamics read (origins, axes, limits, mimic
  factors, inertias, geometry sizes) is finite; an axis is three numbers, not all zero;
- ``lower <= upper``; a mimic joint follows a movable joint other than itself, and mimic
  chains end.

A revolute joint without ``<limit>`` (or whose ``<limit>`` has neither ``lower`` nor
``upper``) is accepted and treated as continuous; a prismatic joint without them is
accepted as unlimited. Both get a note (:func:`read` returns the notes).
"""

from __future__ import annotations

import io
import math
import re
from collections.abc import Collection
from pathlib import Path
from typing import TYPE_CHECKING

from lxml import etree

from kmfbench.errors import KmfbenchError

if TYPE_CHECKING:
    import yourdfpy

JOINT_TYPES = ("revolute", "continuous", "prismatic", "fixed")
_UNSUPPORTED = ("floating", "planar")

# element -> its numeric attributes, and how many numbers each holds (None: one or more)
_NUMERIC: dict[str, dict[str, int | None]] = {
    "origin": {"xyz": 3, "rpy": 3},
    "axis": {"xyz": 3},
    "limit": {"lower": 1, "upper": 1, "effort": 1, "velocity": 1},
    "mimic": {"multiplier": 1, "offset": 1},
    "dynamics": {"damping": 1, "friction": 1},
    "safety_controller": {"soft_lower_limit": 1, "soft_upper_limit": 1, "k_position": 1, "k_velocity": 1},
    "calibration": {"rising": 1, "falling": 1},
    "mass": {"value": 1},
    "inertia": {k: 1 for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")},
    "box": {"size": 3},
    "cylinder": {"radius": 1, "length": 1},
    "sphere": {"radius": 1},
    "capsule": {"radius": 1, "length": 1},
    "mesh": {"scale": None},
}
_XACRO_EXPR = re.compile(r"\$\{|\$\(")


def _where(el: etree._Element, attr: str | None = None) -> str:
    """``joint 'j2' <axis> xyz``: the joint or link an element belongs to, and the element."""
    owner, path = None, []
    node = el
    while node is not None and node.getparent() is not None:
        parent = node.getparent()
        if parent.getparent() is None and node.tag in ("joint", "link"):
            owner = node
            break
        path.append(f"<{node.tag}>")
        node = parent
    parts = []
    if owner is not None:
        name = owner.get("name")
        parts.append(f"{owner.tag} '{name}'" if name is not None else f"<{owner.tag}> (unnamed)")
    elif node is not None:
        parts.append(f"<{node.tag}>")
    parts += list(reversed(path))
    if attr:
        parts.append(attr)
    return " ".join(parts) or "<robot>"


def _new_name(el: etree._Element, seen: Collection[str], source: str) -> str:
    """The name of a <link> or <joint>: an error where it has none or one already ``seen``."""
    name = el.get("name")
    if not name:
        raise KmfbenchError(f"a <{el.tag}> has no name", source=source, field=_where(el))
    if name in seen:
        raise KmfbenchError(f"duplicate {el.tag} name '{name}'", source=source, field=_where(el, "name"))
    return name


def _numbers(el: etree._Element, attr: str, count: int | None, source: str) -> list[float] | None:
    text = el.get(attr)
    if text is None:
        return None
    parts = text.split()
    try:
        values = [float(p) for p in parts]
    except ValueError:
        raise KmfbenchError(f"not a number: '{text}'", source=source, field=_where(el, attr)) from None
    if count is not None and len(values) != count:
        what = "a number" if count == 1 else f"{count} numbers"
        raise KmfbenchError(f"expected {what}, got {len(values)} ('{text}')", source=source,
                            field=_where(el, attr))
    if not values:
        raise KmfbenchError("expected numbers, got nothing", source=source, field=_where(el, attr))
    if not all(math.isfinite(v) for v in values):
        raise KmfbenchError(f"numbers must be finite, got '{text}'", source=source, field=_where(el, attr))
    return values


def _xml(path: Path) -> etree._Element:
    source = str(path)
    try:
        data = path.read_bytes()
    except OSError as e:
        raise KmfbenchError(f"cannot read: {e.strerror or e}", source=source) from None
    m = re.search(rb"<\s*xacro:([A-Za-z_]+)", data)
    if m:
        line = data[:m.start()].count(b"\n") + 1
        raise KmfbenchError(f"xacro markup <xacro:{m.group(1).decode()}>: run xacro first "
                            "(xacro FILE.urdf.xacro > FILE.urdf)", source=source, field=f"line {line}")
    try:
        root = etree.fromstring(data, etree.XMLParser(remove_blank_text=True, remove_comments=True,
                                                      resolve_entities=False))
    except etree.XMLSyntaxError as e:
        raise KmfbenchError(f"not a valid URDF: XML error: {e.msg}", source=source,
                            field=f"line {e.lineno}") from None
    tag = etree.QName(root).localname if isinstance(root.tag, str) else str(root.tag)
    if tag == "sdf":
        raise KmfbenchError("an SDF file, not a URDF: convert it to URDF first", source=source)
    if tag == "mujoco":
        raise KmfbenchError("an MJCF (MuJoCo) file, not a URDF: convert it to URDF first", source=source)
    if tag != "robot":
        raise KmfbenchError(f"not a URDF: the root element is <{tag}>, not <robot>", source=source)
    default_ns = etree.QName(root).namespace
    if default_ns and "xacro" not in default_ns:  # a default xmlns (Drake's old URDFs): plain names
        for el in root.iter():
            if isinstance(el.tag, str) and etree.QName(el).namespace == default_ns:
                el.tag = etree.QName(el).localname
        etree.cleanup_namespaces(root)
    return root


def check(path: str | Path) -> tuple[etree._Element, list[str]]:
    """Check a URDF file as described in the module docstring: ``(root element, notes)``."""
    path = Path(path)
    source = str(path)
    if not path.is_file():
        raise KmfbenchError("no such file", source=source)
    root = _xml(path)
    for el in root.iter():
        if not isinstance(el.tag, str):
            continue
        if etree.QName(el).namespace and "xacro" in etree.QName(el).namespace:
            raise KmfbenchError(f"xacro markup <xacro:{etree.QName(el).localname}>: run xacro first",
                                source=source, field=_where(el))
        for attr, value in el.attrib.items():
            if _XACRO_EXPR.search(value):
                raise KmfbenchError(f"xacro expression '{value}': run xacro first", source=source,
                                    field=_where(el, attr))
    links = root.findall("link")
    if not links:
        raise KmfbenchError("not a valid URDF: no <link>", source=source)
    link_names: set[str] = set()
    for el in links:
        link_names.add(_new_name(el, link_names, source))
    for owner in [*links, *root.findall("joint")]:  # not <gazebo> or <transmission> content
        for el in owner.iter(*_NUMERIC):
            for attr, count in _NUMERIC[el.tag].items():
                _numbers(el, attr, count, source)

    joints = root.findall("joint")
    types: dict[str, str] = {}
    for el in joints:
        name = _new_name(el, types, source)
        kind = el.get("type")
        if kind in _UNSUPPORTED:
            raise KmfbenchError(f"joint type '{kind}' is not supported (revolute, continuous, prismatic, fixed)",
                                source=source, field=_where(el, "type"))
        if kind not in JOINT_TYPES:
            raise KmfbenchError(f"unknown joint type {kind!r} (revolute, continuous, prismatic, fixed)",
                                source=source, field=_where(el, "type"))
        types[name] = kind
        for end in ("parent", "child"):
            e = el.find(end)
            if e is None or not e.get("link"):
                raise KmfbenchError(f"missing <{end} link=...>", source=source, field=_where(el))
            if e.get("link") not in link_names:
                raise KmfbenchError(f"refers to a link '{e.get('link')}' that is not defined", source=source,
                                    field=_where(e, "link"))
    notes: list[str] = []
    leaders: dict[str, str] = {}
    for el in joints:
        name, kind = el.get("name"), el.get("type")
        axis = el.find("axis")
        if kind != "fixed" and axis is not None:
            xyz = _numbers(axis, "xyz", 3, source)
            if xyz is not None and not any(xyz):
                raise KmfbenchError("the axis is zero", source=source, field=_where(axis, "xyz"))
        lim = el.find("limit")
        lo = _numbers(lim, "lower", 1, source) if lim is not None else None
        hi = _numbers(lim, "upper", 1, source) if lim is not None else None
        if lo is not None and hi is not None and lo[0] > hi[0]:
            raise KmfbenchError(f"lower ({lo[0]:g}) is above upper ({hi[0]:g})", source=source,
                                field=_where(lim))
        mimic = el.find("mimic")
        if kind in ("revolute", "prismatic") and (lo is None) != (hi is None) and mimic is None:
            missing = "lower" if lo is None else "upper"
            raise KmfbenchError(f"<limit> gives one bound, not '{missing}': give both or neither",
                                source=source, field=_where(lim))
        if kind in ("revolute", "prismatic") and lo is None and hi is None and mimic is None:
            what = "treated as continuous" if kind == "revolute" else "treated as unlimited"
            notes.append(f"joint '{name}': {kind} without limits, {what}")
        if mimic is not None:
            if kind == "fixed":
                raise KmfbenchError("a fixed joint cannot mimic another", source=source, field=_where(mimic))
            leader = mimic.get("joint")
            if not leader:
                raise KmfbenchError("missing the joint it follows", source=source, field=_where(mimic, "joint"))
            if leader == name:
                raise KmfbenchError("a joint cannot mimic itself", source=source, field=_where(mimic, "joint"))
            if leader not in types:
                raise KmfbenchError(f"follows a joint '{leader}' that is not defined", source=source,
                                    field=_where(mimic, "joint"))
            if types[leader] == "fixed":
                raise KmfbenchError(f"follows the fixed joint '{leader}'", source=source,
                                    field=_where(mimic, "joint"))
            leaders[name] = leader
    for name in leaders:
        seen = [name]
        while seen[-1] in leaders:
            nxt = leaders[seen[-1]]
            if nxt in seen:
                raise KmfbenchError(f"mimic joints form a cycle: {' -> '.join([*seen, nxt])}", source=source,
                                    field=f"joint '{name}' <mimic> joint")
            seen.append(nxt)
    return root, notes


def read(path: str | Path) -> tuple[yourdfpy.URDF, list[str]]:
    """:func:`check` a URDF, then parse it with yourdfpy without meshes: ``(urdf, notes)``."""
    root, notes = check(path)
    return parse(root, path), notes


def parse(root: etree._Element, path: str | Path) -> yourdfpy.URDF:
    """yourdfpy's parse of a URDF's element as :func:`check` gave it, without meshes."""
    import yourdfpy  # (with trimesh: only where a robot's kinematics are built)

    try:
        urdf = yourdfpy.URDF.load(io.BytesIO(etree.tostring(root)), build_scene_graph=False,
                                  load_meshes=False, build_collision_scene_graph=False)
    except Exception as e:  # yourdfpy/lxml raise many kinds on malformed files
        raise KmfbenchError(f"not a valid URDF: {' '.join(str(e).split()) or type(e).__name__}",
                            source=str(path)) from None
    if urdf.robot is None or not urdf.robot.links:
        raise KmfbenchError("not a valid URDF: no <link>", source=str(path))
    return urdf

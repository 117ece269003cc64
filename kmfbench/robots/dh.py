"""Denavit-Hartenberg tables (YAML) to URDF, through yourdfpy.

A DH table file::

    name: kmf9
    convention: standard        # standard (Denavit-Hartenberg) or modified (Craig)
    source: "where the parameters come from"          # optional
    base: {xyz: [0, 0, 0], rpy: [0, 0, 0]}            # optional
    tool: {xyz: [0, 0, 0], rpy: [0, 0, 0]}            # optional, after the last joint
    joints:                     # one row per joint, metres and radians
      - {type: revolute, d: 0.0, theta: 0.0, a: 0.05, alpha: 1.5708, lower: -3.1416, upper: 3.1416}

``type`` is ``revolute`` (``theta`` is the offset added to q) or ``prismatic`` (``d`` is
the offset added to q). Limits are optional for revolute joints (a joint without them is
written as ``continuous``) and required for prismatic ones.

Names in the generated URDF (N joints):

- ``link_0`` is the base frame of the DH table; ``link_i`` (i = 1..N) is DH frame i.
  In the standard convention frame i sits at the end of link i (on the axis of joint
  i + 1), so ``link_i`` is "the end of link i" and ``link_N`` the end effector. In the
  modified convention frame i sits on the axis of joint i.
- ``joint_i`` is the actuated joint i (parent ``link_{i-1}``).
- Standard convention only: ``joint_i`` moves the helper link ``link_i_q`` (DH frame i-1
  turned by ``theta_i + q_i`` and moved by ``d_i``), and the fixed joint ``link_i_fixed``
  adds ``Tx(a_i) Rx(alpha_i)`` to reach ``link_i``: URDF applies a joint's origin before
  its motion, standard DH after it.
- ``base`` given: a root link ``world`` and the fixed joint ``world_to_base`` to
  ``link_0``. ``tool`` given: the fixed joint ``tool_fixed`` from ``link_N`` to the link
  ``tool``, which is then the end effector.

Standard row i: ``T = Rz(theta_i + q) Tz(d_i) Tx(a_i) Rx(alpha_i)``. Modified row i
(Craig, with ``a`` and ``alpha`` the values of ``a_{i-1}`` and ``alpha_{i-1}``):
``T = Rx(alpha) Tx(a) Rz(theta_i + q) Tz(d_i)``; prismatic joints add q to ``d_i``.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Literal

import numpy as np
import yourdfpy
from pydantic import BaseModel, ConfigDict, Field, model_validator

from kmfbench import inputs
from kmfbench.errors import KmfbenchError

_STRICT = ConfigDict(extra="forbid", allow_inf_nan=False)

# effort (N or N m) and velocity (rad/s or m/s) written into <limit>: URDF requires
# them, kmfbench does not use them.
_EFFORT, _VELOCITY = 100.0, 1.0


class Placement(BaseModel):
    """A fixed transform: translation ``xyz`` (m) and roll-pitch-yaw ``rpy`` (rad, URDF)."""

    model_config = _STRICT
    xyz: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rpy: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def matrix(self) -> np.ndarray:
        return _translate(*self.xyz) @ _rpy(*self.rpy)


class DHJoint(BaseModel):
    """One DH row (metres, radians)."""

    model_config = _STRICT
    type: Literal["revolute", "prismatic"]
    d: float
    theta: float
    a: float
    alpha: float
    lower: float | None = None
    upper: float | None = None

    @model_validator(mode="after")
    def _limits(self) -> DHJoint:
        if (self.lower is None) != (self.upper is None):
            raise ValueError("give both lower and upper, or neither")
        if self.lower is not None and self.lower > self.upper:
            raise ValueError(f"lower ({self.lower}) is above upper ({self.upper})")
        if self.type == "prismatic" and self.lower is None:
            raise ValueError("a prismatic joint needs lower and upper limits (m)")
        return self


class DHTable(BaseModel):
    """A robot as a DH table."""

    model_config = _STRICT
    name: str = Field(min_length=1, pattern=r"^[A-Za-z0-9_.-]+$")
    convention: Literal["standard", "modified"]
    source: str | None = None
    base: Placement | None = None
    tool: Placement | None = None
    joints: list[DHJoint] = Field(min_length=1)


def load_table(path: str | Path) -> DHTable:
    """Read and validate a DH table file (errors name the file and the field)."""
    return inputs.load(DHTable, path)


# ------------------------------------------------------------------- the DH matrices


def _translate(x: float, y: float, z: float) -> np.ndarray:
    T = np.eye(4)
    T[:3, 3] = (x, y, z)
    return T


def _rot(axis: int, angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    T = np.eye(4)
    T[i, i], T[i, j], T[j, i], T[j, j] = c, -s, s, c
    return T


def _rpy(r: float, p: float, y: float) -> np.ndarray:
    return _rot(2, y) @ _rot(1, p) @ _rot(0, r)


def row_parts(row: DHJoint, convention: str) -> tuple[np.ndarray, np.ndarray]:
    """``(before, after)`` fixed transforms of a row: ``T(q) = before @ M(q) @ after``.

    ``M(q)`` is ``Rz(q)`` (revolute) or ``Tz(q)`` (prismatic), about the z axis of the
    frame reached by ``before``.
    """
    offset = _rot(2, row.theta) @ _translate(0, 0, row.d)  # commutes with M(q)
    link = _translate(row.a, 0, 0) @ _rot(0, row.alpha)
    if convention == "standard":
        return offset, link
    return link @ offset, np.eye(4)


# ---------------------------------------------------------------------------- URDF


def to_urdf(table: DHTable) -> yourdfpy.URDF:
    """The URDF model of a DH table (names as in the module docstring)."""
    links = [yourdfpy.Link(name="link_0")]
    joints: list[yourdfpy.Joint] = []
    z = np.array([0.0, 0.0, 1.0])

    def fixed(name: str, parent: str, child: str, origin: np.ndarray) -> yourdfpy.Joint:
        return yourdfpy.Joint(name=name, type="fixed", parent=parent, child=child,
                              origin=origin, axis=z.copy())

    if table.base is not None:
        links.insert(0, yourdfpy.Link(name="world"))
        joints.append(fixed("world_to_base", "world", "link_0", table.base.matrix()))
    for i, row in enumerate(table.joints, start=1):
        before, after = row_parts(row, table.convention)
        moving = f"link_{i}_q" if table.convention == "standard" else f"link_{i}"
        if row.lower is None:
            kind, limit = "continuous", None
        else:
            kind = row.type
            limit = yourdfpy.Limit(effort=_EFFORT, velocity=_VELOCITY,
                                   lower=row.lower, upper=row.upper)
        links.append(yourdfpy.Link(name=moving))
        joints.append(yourdfpy.Joint(name=f"joint_{i}", type=kind, parent=f"link_{i - 1}",
                                     child=moving, origin=before, axis=z.copy(), limit=limit))
        if table.convention == "standard":
            links.append(yourdfpy.Link(name=f"link_{i}"))
            joints.append(fixed(f"link_{i}_fixed", moving, f"link_{i}", after))
    if table.tool is not None:
        n = len(table.joints)
        links.append(yourdfpy.Link(name="tool"))
        joints.append(fixed("tool_fixed", f"link_{n}", "tool", table.tool.matrix()))
    robot = yourdfpy.Robot(name=table.name, links=links, joints=joints)
    return yourdfpy.URDF(robot=robot, build_scene_graph=False, load_meshes=False)


def write_urdf(table: DHTable, path: str | Path, source: str | None = None) -> Path:
    """Write the URDF of ``table`` to ``path`` (a comment names the DH file it came from)."""
    path = Path(path)
    urdf = to_urdf(table)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(path.name + ".tmp")
        urdf.write_xml_file(str(tmp))
        if source:
            text = tmp.read_text()
            head, _, rest = text.partition("\n")
            note = f"<!-- generated by `kmfbench robots from-dh {source}`; edit the table, not this file -->"
            tmp.write_text(f"{head}\n{note}\n{rest}")
        tmp.replace(path)
    except OSError as e:
        raise KmfbenchError(f"cannot write: {e.strerror or e}", source=str(path)) from None
    return path

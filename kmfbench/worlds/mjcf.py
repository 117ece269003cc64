"""The MJCF of a URDF arm (:class:`~kmfbench.worlds.mujoco_sim.ArmSim` compiles and simulates it):
a body per link placed by its joint's origin, a hinge or slide joint per movable joint, a
``<position>`` servo per independent joint, a mimic joint as an equality constraint, and each
link's mass as below.

**Masses.** A link's mass, centre of mass and inertia come from ``NAME.physics.yaml``
beside the URDF where it lists the link (``links: {link: {mass, com, inertia}}``, see
``panda.physics.yaml``), else from the URDF's ``<inertial>``. A robot with no mass in
either gets the *rod default* on every link: a uniform solid cylinder of
``rod_density`` kg/m and radius ``rod_radius`` from the link's origin to each of its
child joints' origins. A link fixed below another is part of that rigid body: its mass
is carried into the body of the nearest movable joint above it. A moving body that ends
up without mass (MuJoCo refuses one) gets ``min_link_mass`` kg, a ball of radius
``rod_radius`` at its origin. ``mass_source`` records each link's source (``physics``,
``urdf``, ``rod``, ``none``); ``rod_default_links``, ``min_mass_links`` and
``body_masses`` (kg per moving body) sum it up. The payload is a point mass at the end
link's origin (its own welded body, whose mass differs between the compiled models).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import mujoco
import numpy as np
from pydantic import BaseModel, Field

from kmfbench import inputs
from kmfbench.errors import KmfbenchError
from kmfbench.robots.model import Robot
from kmfbench.worlds.physics_settings import STRICT, PhysicsSettings

_MIN_MASS = 1e-9  # kg: a moving body lighter than this gets min_link_mass
PAYLOAD_BODY = "kmfbench_payload"
# MuJoCo's own divergence checks (it resets the data and counts a warning)
class _Inertia(BaseModel):
    model_config = STRICT
    xx: float = Field(gt=0)
    yy: float = Field(gt=0)
    zz: float = Field(gt=0)
    xy: float = 0.0
    xz: float = 0.0
    yz: float = 0.0


class _LinkInertial(BaseModel):
    model_config = STRICT
    mass: float = Field(gt=0, le=1e4, description="kg")
    com: tuple[float, float, float] = Field(description="centre of mass in the link frame, m")
    inertia: _Inertia = Field(description="kg m^2, about the centre of mass, axes of the link frame")


class PhysicsFile(BaseModel):
    """``NAME.physics.yaml``: published inertial parameters of a robot's links."""

    model_config = STRICT
    source: str
    links: dict[str, _LinkInertial]


def physics_file_for(urdf: str | Path) -> Path:
    """``NAME.physics.yaml`` beside ``NAME.urdf``."""
    urdf = Path(urdf)
    return urdf.with_name(urdf.stem + ".physics.yaml")


# ------------------------------------------------------------------ the MJCF

def _num(x: float) -> str:
    return repr(float(x))


def _vec(v) -> str:
    return " ".join(_num(x) for x in v)


def _rods(offsets: list[np.ndarray], s: PhysicsSettings):
    """(mass, com, 3x3 inertia about the com) of the rod default, or None (no rod length)."""
    r = s.rod_radius
    parts = []
    for p in offsets:
        n = float(np.linalg.norm(p))
        if n > 0:
            m = s.rod_density * n
            uu = np.outer(p / n, p / n)
            parts.append((m, p / 2.0, 0.5 * m * r * r * uu + m * (3 * r * r + n * n) / 12.0 * (np.eye(3) - uu)))
    return _combine(parts)


def _combine(parts: list[tuple[float, np.ndarray, np.ndarray]]):
    """Masses (m, com, inertia about the com), all in one frame, as one; None if none."""
    mass = sum(m for m, _, _ in parts)
    if not parts or mass <= 0:
        return None
    com = sum(m * c for m, c, _ in parts) / mass
    inertia = np.zeros((3, 3))
    for m, c, i in parts:
        d = c - com
        inertia += i + m * (float(d @ d) * np.eye(3) - np.outer(d, d))
    return mass, com, inertia


def _quat(R: np.ndarray) -> np.ndarray:
    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, np.ascontiguousarray(R, dtype=float).reshape(9))
    return q


def _origin(joint) -> np.ndarray:
    return np.eye(4) if joint.origin is None else np.asarray(joint.origin, float)


class _Spec:
    """The arm as MJCF (a function of the payload), and where each link's mass came from.

    A link's own mass (physics file, URDF or rod default) is carried into the body that
    moves it (the nearest link above it, itself included, hung on a movable joint):
    MuJoCo wants every moving body to have mass of its own, and a link fixed below it is
    part of the same rigid body."""

    def __init__(self, robot: Robot, joint_names: list[str], end_link: str, s: PhysicsSettings,
                 physics: PhysicsFile | None, physics_source: str | None):
        desc = robot.description
        self.source = str(robot.path)
        links = {link.name: link for link in desc.links}
        kids: dict[str, list] = {name: [] for name in links}
        parent_joint: dict[str, Any] = {}
        for j in desc.joints:
            kids[j.parent].append(j)
            parent_joint[j.child] = j
        root = next(name for name in links if name not in parent_joint)
        given = dict(physics.links) if physics is not None else {}
        for name in given:
            if name not in links:
                raise KmfbenchError(f"no link '{name}' in {self.source}" + inputs.did_you_mean(name, links),
                                    source=physics_source, field=f"links.{name}")
            if name == root:
                raise KmfbenchError("is the fixed root link (it has no dynamics)",
                                    source=physics_source, field=f"links.{name}")

        def urdf_mass(link) -> bool:
            return link.inertial is not None and link.inertial.mass is not None and link.inertial.mass > 0

        any_mass = bool(given) or any(urdf_mass(links[n]) for n in links if n != root)
        self.mass_source: dict[str, str] = {}
        own: dict[str, tuple[float, np.ndarray, np.ndarray]] = {}
        for name, link in links.items():
            if name == root:
                continue
            if name in given:
                e = given[name]
                i = e.inertia
                inertia = np.array([[i.xx, i.xy, i.xz], [i.xy, i.yy, i.yz], [i.xz, i.yz, i.zz]])
                own[name] = (e.mass, np.array(e.com, float), inertia)
                self.mass_source[name] = "physics"
            elif urdf_mass(link):
                T = np.eye(4) if link.inertial.origin is None else np.asarray(link.inertial.origin, float)
                R = T[:3, :3]
                inertia = np.zeros((3, 3)) if link.inertial.inertia is None \
                    else np.asarray(link.inertial.inertia, float)
                own[name] = (float(link.inertial.mass), T[:3, 3].copy(), R @ inertia @ R.T)
                self.mass_source[name] = "urdf"
            else:
                rod = None if any_mass else _rods([_origin(j)[:3, 3] for j in kids[name]], s)
                if rod is not None:
                    own[name] = rod
                self.mass_source[name] = "none" if rod is None else "rod"
        # each link's moving body and the transform from that body's frame to the link's
        self.body_of: dict[str, str] = {}
        in_body: dict[str, np.ndarray] = {}

        def walk(name: str, body: str, T: np.ndarray) -> None:
            self.body_of[name], in_body[name] = body, T
            for j in kids[name]:
                if j.type == "fixed":
                    walk(j.child, body, T @ _origin(j))
                else:
                    walk(j.child, j.child, np.eye(4))

        walk(root, root, np.eye(4))
        parts: dict[str, list] = {}
        for name, (m, c, i) in own.items():
            T = in_body[name]
            R = T[:3, :3]
            parts.setdefault(self.body_of[name], []).append((m, R @ c + T[:3, 3], R @ i @ R.T))
        self.inertials: dict[str, tuple[float, np.ndarray, np.ndarray]] = {}
        self.min_mass_links: list[str] = []
        for name in links:
            if name == root or parent_joint[name].type == "fixed":
                continue
            total = _combine(parts.get(name, []))
            if total is None or total[0] < _MIN_MASS:
                m, r = s.min_link_mass, s.rod_radius
                total = (m, np.zeros(3), np.eye(3) * (0.4 * m * r * r))
                self.min_mass_links.append(name)
            self.inertials[name] = total
        self.root, self.kids, self.end_link = root, kids, end_link
        self.robot, self.joint_names, self.s = robot, joint_names, s

    def xml(self, payload: float) -> str:
        s, robot = self.s, self.robot
        top = ET.Element("mujoco", model=robot.name)
        ET.SubElement(top, "compiler", angle="radian", autolimits="true")
        opt = ET.SubElement(top, "option", timestep=_num(s.dt), integrator="implicitfast",
                            gravity=_vec(s.gravity_vector))
        ET.SubElement(opt, "flag", contact="disable")
        world = ET.SubElement(top, "worldbody")
        index = {n: i for i, n in enumerate(robot.joint_names)}

        def body(parent: ET.Element, name: str, joint) -> None:
            attrs = {"name": name}
            if joint is not None and joint.origin is not None:
                T = np.asarray(joint.origin, float)
                attrs["pos"] = _vec(T[:3, 3])
                attrs["quat"] = _vec(_quat(T[:3, :3]))
            el = ET.SubElement(parent, "body", attrs)
            if name in self.inertials:
                m, c, i = self.inertials[name]
                ET.SubElement(el, "inertial", pos=_vec(c), mass=_num(m),
                              fullinertia=_vec((i[0, 0], i[1, 1], i[2, 2], i[0, 1], i[0, 2], i[1, 2])))
            if joint is not None and joint.type != "fixed":
                axis = np.array([1.0, 0, 0]) if joint.axis is None else np.asarray(joint.axis, float)
                ja = {"name": joint.name, "type": "slide" if joint.type == "prismatic" else "hinge",
                      "axis": _vec(axis / np.linalg.norm(axis)), "armature": _num(s.armature),
                      "damping": _num(s.damping), "frictionloss": _num(s.frictionloss),
                      # stiff dry friction: a soft one creeps under a load below it
                      "solimpfriction": "0.9999 0.9999 0.001 0.5 2"}
                dyn = getattr(joint, "dynamics", None)
                if s.urdf_dynamics and dyn is not None:
                    if dyn.damping is not None:
                        ja["damping"] = _num(dyn.damping)
                    if dyn.friction is not None:
                        ja["frictionloss"] = _num(dyn.friction)
                if joint.name in index:
                    lo, hi = float(robot.lower[index[joint.name]]), float(robot.upper[index[joint.name]])
                    if math.isfinite(lo) and math.isfinite(hi):
                        ja["range"] = _vec((lo, hi))
                ET.SubElement(el, "joint", ja)
            if name == self.end_link:
                pb = ET.SubElement(el, "body", name=PAYLOAD_BODY)
                ET.SubElement(pb, "inertial", pos="0 0 0", mass=_num(payload), diaginertia="0 0 0")
            for j in self.kids[name]:
                body(el, j.child, j)

        body(world, self.root, None)
        act = ET.SubElement(top, "actuator")
        for n in self.joint_names:
            ET.SubElement(act, "position", name=n, joint=n, kp=_num(s.kp), kv=_num(s.servo_damping))
        if robot.mimics:
            eq = ET.SubElement(top, "equality")
            for n, (leader, k, c) in robot.mimics.items():
                ET.SubElement(eq, "joint", joint1=n, joint2=leader, polycoef=_vec((c, k, 0, 0, 0)))
        return ET.tostring(top, encoding="unicode")


def checked_joint_names(robot: Robot, joint_names: list[str] | None) -> list[str]:
    """The robot's independent movable joints in the caller's order (default: the file's),
    each named once."""
    if joint_names is None:
        joint_names = list(robot.joint_names)
    joint_names = list(joint_names)
    known = set(robot.joint_names)
    for n in joint_names:
        if n not in known:
            hint = " (a mimic joint follows its leader)" if n in robot.mimics else \
                inputs.did_you_mean(n, known)
            raise KmfbenchError(f"'{n}' is not an independent movable joint of the robot{hint}",
                                source=str(robot.path), field="joint_names")
    if len(set(joint_names)) != len(joint_names) or set(joint_names) != known:
        missing = [n for n in robot.joint_names if n not in joint_names]
        raise KmfbenchError(f"must name every independent movable joint once (missing: {missing})",
                            source=str(robot.path), field="joint_names")
    return joint_names


def checked_link(robot: Robot, link: str, field: str) -> str:
    if link not in robot.link_names:
        raise KmfbenchError(f"no link '{link}'" + inputs.did_you_mean(link, robot.link_names),
                            source=str(robot.path), field=field)
    return link


def physics_of(robot: Robot, physics_file) -> tuple[Path | None, PhysicsFile | None]:
    """The robot's ``physics.yaml`` (``None``: ``NAME.physics.yaml`` beside the URDF where it
    exists; ``True``: that one, required; ``False``: none; else a path) and its contents."""
    physics = None
    path: Path | None = None
    if physics_file is None or physics_file is True:
        cand = physics_file_for(robot.path)
        if cand.is_file():
            path = cand
        elif physics_file is True:
            raise KmfbenchError("no such file", source=str(cand))
    elif physics_file is not False:
        path = Path(physics_file)
    if path is not None:
        physics = inputs.load(PhysicsFile, path)
    return path, physics

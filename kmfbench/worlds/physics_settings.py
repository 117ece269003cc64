"""The ``physics`` world's settings and its check of a study, without torch or MuJoCo
(what planning a study needs; :mod:`kmfbench.worlds.physics` is the world)."""

from __future__ import annotations

from typing import Any

import pydantic
from pydantic import BaseModel, ConfigDict, Field, field_validator

from kmfbench import inputs
from kmfbench.worlds.base import Settings as _Base

STRICT = ConfigDict(extra="forbid", allow_inf_nan=False)  #: unknown keys, NaN and infinities are errors
#: kg: the heaviest payload a setting may name (the heaviest industrial arms carry about a tonne)
MAX_PAYLOAD = 1000.0


class PhysicsSettings(BaseModel):
    """The physics of a simulated arm; unknown keys, NaN and infinities are errors, and so is
    a value far outside physics (each setting's range: docs/worlds.md).

    Angles in rad, lengths in m; for a prismatic joint read N/m for N m/rad and m/s for
    rad/s."""

    model_config = STRICT

    gravity: float | tuple[float, float, float] = Field(
        9.81, description="m/s^2: a number along -z of the world (the root link's frame), or the vector [x, y, z] "
                          "in that frame; at most 100 m/s^2")

    @field_validator("gravity", mode="before")
    @classmethod
    def _gravity(cls, v):
        import math

        number = isinstance(v, (int, float)) and not isinstance(v, bool)
        vector = isinstance(v, (list, tuple)) and len(v) == 3 and all(
            isinstance(x, (int, float)) and not isinstance(x, bool) for x in v)
        if not (number or vector):
            raise ValueError("gravity is a number (m/s^2 along -z) or a vector [x, y, z]")
        if not all(math.isfinite(x) for x in ([v] if number else v)):
            raise ValueError("gravity must be finite numbers")
        size = abs(v) if number else sum(x * x for x in v) ** 0.5
        if number and v < 0:
            raise ValueError("gravity must be >= 0 m/s^2 along -z (give a vector [x, y, z] for another direction)")
        if size > 100:
            raise ValueError(f"gravity of {size:g} m/s^2 is far outside physics (at most 100 m/s^2)")
        return v

    @property
    def gravity_vector(self) -> tuple[float, float, float]:
        """Gravity (m/s^2) as a vector in the root link's frame."""
        g = self.gravity
        return (0.0, 0.0, -float(g)) if isinstance(g, (int, float)) else tuple(float(x) for x in g)
    kp: float = Field(2000.0, ge=1, le=1e6, description="servo stiffness, N m/rad")
    kv: float | None = Field(None, ge=0, le=1e5, description="servo damping, N m s/rad (null: kp / 10)")
    damping: float = Field(0.0, ge=0, le=1e4, description="joint viscous damping, N m s/rad")
    frictionloss: float = Field(0.0, ge=0, le=1e4, description="joint dry friction, N m")
    armature: float = Field(0.1, ge=0, le=100, description="rotor inertia reflected to each joint, kg m^2")
    payload: float = Field(0.0, ge=0, le=MAX_PAYLOAD, description="point mass at the end link's origin, kg")
    rod_density: float = Field(2.0, gt=0, le=1e3, description="rod default: linear density, kg/m")
    rod_radius: float = Field(0.03, gt=0, le=1, description="rod default: radius of the solid cylinder, m")
    min_link_mass: float = Field(0.05, gt=0, le=1e3, description="rod default: the least mass of a moving link, kg")
    dt: float = Field(0.002, gt=0, le=0.05, description="MuJoCo timestep, s")
    settle_speed: float = Field(1e-3, gt=0, description="at rest when every joint speed is below this, rad/s")
    max_settle_time: float = Field(2.0, gt=0, description="simulated time a command may take at most, s")
    check_every: int = Field(10, ge=1, description="substeps between two checks of the speeds")
    max_speed: float = Field(1e3, gt=0, description="a joint faster than this counts as diverged, rad/s")
    rod_elements: int = Field(10, ge=1, le=100, description="continuum robots: pieces of constant curvature "
                                                            "per segment of the elastic backbone")
    urdf_dynamics: bool = Field(False, description="use a joint's URDF <dynamics damping friction> "
                                                   "instead of damping and frictionloss where it has them")

    @property
    def servo_damping(self) -> float:
        """``kv``, or ``kp / 10`` where it is null."""
        return self.kp / 10.0 if self.kv is None else self.kv


def settings_from(data: PhysicsSettings | dict[str, Any] | None, source: str = "physics") -> PhysicsSettings:
    """Settings from a mapping (errors are a :class:`KmfbenchError` naming the field)."""
    if isinstance(data, PhysicsSettings):
        return data
    try:
        return PhysicsSettings.model_validate(data or {})
    except pydantic.ValidationError as err:
        raise inputs.validation_error(err, PhysicsSettings, source) from None


class Pickup(_Base):
    step: int = Field(ge=1, description="after this many steps of an episode")
    payload: float = Field(gt=0, le=MAX_PAYLOAD, description="kg, put on the end link (on top of any payload)")


class Settings(PhysicsSettings):
    pickup: Pickup | None = Field(None, description="a payload picked up during each episode")


def check(robot, task) -> tuple[str, str] | None:
    """A reason the physics world cannot run ``task`` on ``robot`` (:meth:`World.check`; ``task``: a
    study's task, or the episodes)."""
    if getattr(robot, "continuum", False) and robot.spec.backbone is None:
        return "robot", (f"{robot.name}'s file {robot.path} has no backbone: (bending_stiffness, or youngs_modulus "
                         "and backbone_radius, and linear_density), which the physics world's elastic rod needs")
    return None

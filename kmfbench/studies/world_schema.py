"""The study file's sections on the plant and what the references know of it: the world
(``world``), the actuators' nuisances (``actuation``, ``noise``) and the model handed to the
model-based references (``model``); and :class:`Strict`, the base of every study model
(unknown keys and non-finite numbers are errors)."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

_STRICT = ConfigDict(extra="forbid", allow_inf_nan=False)


class Strict(BaseModel):
    model_config = _STRICT


class Noise(Strict):
    """Gaussian tracking noise: standard deviation per position axis (mm) and per rotation
    axis (degrees)."""

    mm: float = Field(0.0, ge=0)
    deg: float = Field(0.0, ge=0)


class Actuation(Strict):
    """The actuators' errors (:mod:`kmfbench.worlds.nuisances`): a fixed gain per actuator
    uniform in ``1 +- gain_error``, relative Gaussian ``noise`` per step, a dead band of
    ``backlash`` (actuator units) at each reversal."""

    gain_error: float = Field(0.0, ge=0, lt=1)
    noise: float = Field(0.0, ge=0, lt=1)
    backlash: float = Field(0.0, ge=0)


class WorldSpec(BaseModel):
    """The world: ``name`` (kinematic, physics, package.module:Class or an entry point) and
    its settings beside it, which the world's own ``Settings`` validate."""

    model_config = ConfigDict(extra="allow", allow_inf_nan=False)
    name: str = Field("kinematic", min_length=1)

    @property
    def settings(self) -> dict[str, Any]:
        return dict(self.model_extra or {})


#: the kinds of error of a nominal model (kmfbench.robots.nominal): of rigid chains, of
#: continuum robots, of either
RIGID_ERRORS = ("link_length", "joint_offset", "axis")
CONTINUUM_ERRORS = ("segment_length", "tendon_radius", "tendon_offset")
BASE_ERRORS = ("base_mm", "base_deg", "flipped", "swapped")  #: and the actuators' wiring: of either
MASS_ERRORS = ("mass",)  #: a rigid chain's, in the physics world with gravity: true


class ModelSpec(Strict):
    """What the model-based references (and any controller that declares ``needs_model``) are
    handed: ``true``, the plant's own kinematics, or the ``nominal`` model, the plant's robot
    with calibration errors of the sizes below drawn per episode from its sealed streams
    (:mod:`kmfbench.robots.nominal`; every size 0: the plant's kinematics). A rigid chain takes
    the rigid and base errors, a continuum robot the continuum and base errors."""

    kind: Literal["nominal", "true"] = "nominal"
    link_length: float = Field(0.0, ge=0, le=0.5, description="relative standard deviation of every joint "
                                                                  "origin's translation")
    joint_offset: float = Field(0.0, ge=0, le=3.14159, description="rad, standard deviation of each revolute "
                                                                       "joint's zero")
    axis: float = Field(0.0, ge=0, le=1.5708, description="rad, standard deviation of each movable joint "
                                                              "axis' tilt (per perpendicular direction)")
    base_mm: float = Field(0.0, ge=0, le=1000.0, description="mm: the base's position in the camera frame that "
                                                                 "the model is told, off along a random direction")
    base_deg: float = Field(0.0, ge=0, le=180.0, description="degrees: the base's orientation told, turned about "
                                                                 "a random axis")
    segment_length: float = Field(0.0, ge=0, le=0.5, description="continuum: relative standard deviation of each "
                                                                     "segment's length")
    tendon_radius: float = Field(0.0, ge=0, le=0.5, description="continuum: relative standard deviation of each "
                                                                    "segment's tendon radius")
    tendon_offset: float = Field(0.0, ge=0, le=3.14159, description="continuum: rad, standard deviation of the "
                                                                        "angle of each segment's tendons")
    flipped: int = Field(0, ge=0, le=1000, description="actuators whose direction the model has reversed "
                                                        "(drawn among the enabled ones; at most all of them)")
    swapped: int = Field(0, ge=0, le=1000, description="pairs of actuators the model has exchanged (at most half "
                                                        "of the enabled ones)")
    gravity: bool = Field(False, description="physics world: the references' servos compensate gravity with the "
                                             "arm's nominal masses (not its payload)")
    mass: float = Field(0.0, ge=0, le=1.0, description="with gravity: relative standard deviation of each moving "
                                                       "body's nominal mass")

    @model_validator(mode="before")
    @classmethod
    def _short_forms(cls, v):
        if v is True or v == "true":
            return {"kind": "true"}
        if v == "nominal":
            return {}
        return v

    @model_validator(mode="after")
    def _true_has_no_error(self) -> ModelSpec:
        if self.kind == "true" and self.any_error():
            raise ValueError("the true model has no error: give kind nominal with error sizes, or none")
        return self

    def errors(self) -> dict[str, float]:
        """The error sizes by name."""
        return {k: getattr(self, k) for k in (*RIGID_ERRORS, *BASE_ERRORS, *CONTINUUM_ERRORS, *MASS_ERRORS)}

    def any_error(self) -> bool:
        return any(v != 0 for v in self.errors().values())

"""The world protocol: what the episode runner drives, and what a world owns.

A world holds everything true about B episodes of one robot: its actuators and their
state, its model, its random streams. The runner asks it, per step, for the poses the
controller sees (:meth:`World.observe`), moves it by a controller's commands
(:meth:`World.actuate`, which returns the commands as the actuators executed them: clamped
at their limits), and reads the true poses for scoring (:meth:`World.poses`) and the state
for traces (:meth:`World.state`). A world that has a model hands it to the model-based
references only (:meth:`World.model`), and says which (:attr:`World.model_kind`).

Worlds are plugins, as controllers are: a study names one at its top level
(``world: kinematic``, ``world: {name: physics, gravity: 9.81}``, ``package.module:Class``,
or an entry point of the group ``kmfbench.worlds``), with its settings in the same mapping,
validated by the world's ``Settings``.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import TYPE_CHECKING, ClassVar

from pydantic import BaseModel, ConfigDict

if TYPE_CHECKING:
    from torch import Tensor

    from kmfbench.controllers.base import Model
    from kmfbench.worlds.episodes import Episodes


class Settings(BaseModel):
    """Base of every world's settings: unknown keys are errors."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


class World(ABC):
    """B episodes of one robot, in lockstep. Shapes: B episodes, m actuators (the enabled
    ones, in the order the controller commands them), n control points, M joints (all)."""

    Settings: ClassVar[type[Settings]] = Settings
    #: what the references' model is: "true" (the world's own) or "nominal" (the robot's
    #: kinematic model, which the world departs from); None where the world has none
    model_kind: ClassVar[str | None] = "true"

    @classmethod
    def check(cls, robot, task) -> tuple[str, str] | None:
        """A reason this world cannot run ``task`` on ``robot``, as ``(field, message)`` with
        ``field`` ``robot`` or a field of the task, or None: checked when a study is planned."""
        return None

    @abstractmethod
    def __init__(self, ep: Episodes, settings: Settings):
        """Start the episodes ``ep`` (their robot, points, starts, enabled actuators, seeds)."""

    @property
    @abstractmethod
    def actuator_names(self) -> list[str]:
        """The m actuators' names."""

    @property
    @abstractmethod
    def units(self) -> list[str]:
        """Each actuator's unit ("rad", "m", "rad of bend", ...): the controllers' commands are in it."""

    @abstractmethod
    def observe(self) -> Tensor:
        """(B, n, 8) the control points' poses as the camera sees them."""

    @abstractmethod
    def actuate(self, cmd: Tensor, active: Tensor) -> Tensor:
        """Move the ``active`` (B,) episodes by the increments ``cmd`` (B, m); the increments as
        the actuators executed them (B, m) (clamped at the limits), which the controller is told."""

    @abstractmethod
    def poses(self) -> Tensor:
        """(B, n, 8) the control points' true poses (for scoring)."""

    @abstractmethod
    def state(self) -> Tensor:
        """(B, M) the robot's joint (or actuator) values, for traces."""

    def targets(self, targets: Tensor) -> Tensor:
        """The targets (B, n, 8) as the controller is given them (in the camera's frame)."""
        return targets

    def model(self) -> Model | None:
        """The model the references are handed (:class:`~kmfbench.controllers.base.Model`), or None."""
        return None

    def structure(self) -> Tensor:
        """(n, m) bool: which actuator moves which point, as a simulator would report it."""
        raise NotImplementedError

    def diverged(self) -> Tensor:
        """(B,) bool: episodes whose simulation failed (they end, failed)."""
        import torch

        return torch.zeros(self.observe().shape[0], dtype=torch.bool)

    def why_diverged(self) -> list[str | None] | None:
        """Per episode, why its simulation failed (a line for the end reason), or None."""
        return None

"""The controller interface: one small, batched protocol for every reaching controller.

The episode runner (:mod:`kmfbench.episode`) drives B episodes in lockstep. Per step it
calls ``act`` with the observed poses of the control points and gets joint-position
increments; it moves the robot, observes again and calls ``observe``. A model-free
controller sees only poses (as a tracking camera would), its targets and the increments
the robot actually made (a joint at its limit moves less than commanded). A model-based
controller declares ``needs_model = True`` and is handed a :class:`Model` in its context.
"""

from __future__ import annotations

import enum
from abc import ABC, abstractmethod
from dataclasses import dataclass
from typing import Any, ClassVar, Protocol

import torch

from kmfbench import dq
from kmfbench.controllers.params import POSITION_FIRST, POSITION_PATIENCE, LeastSquaresServo, Params, Servo  # noqa: F401 (re-exported)
from kmfbench.seeding import derive

Tensor = torch.Tensor


class Phase(enum.IntEnum):
    """What an actuation was for; every phase counts as a step."""

    DISCOVERY = 0  #: moving one actuator to learn which points it moves (eq. 17)
    EXPLORE = 1  #: a pseudo-random primitive (eq. 18)
    CONTROL = 2  #: an actuation computed toward the target


PHASE_NAMES = {int(p): p.name.lower() for p in Phase}


class Model(Protocol):
    """What a model-based controller may ask: the poses and Jacobians of its own
    kinematic model at the true joint values (the model may be stale: see the adaptation
    study)."""

    def joints(self) -> Tensor:
        """(B, m) the current values of the enabled joints."""

    def poses(self) -> Tensor:
        """(B, n, 8) the points' poses by the model's FK at the current joint values."""

    def jacobian(self) -> Tensor:
        """(B, n, 6, m) world-frame geometric Jacobians ``(v, omega)`` of the points."""

    def fk_at(self, q: Tensor) -> Tensor:
        """(B, R, n, 8) the points' poses by the model at R candidate values (B, R, m) of the
        enabled joints (the other joints where they are)."""

    def jacobian_at(self, q: Tensor) -> Tensor:
        """(B, R, n, 6, m) the Jacobians at R candidate values (B, R, m) of the enabled joints."""

    def limits(self) -> tuple[Tensor, Tensor]:
        """(m,), (m,) the enabled joints' lower and upper limits as the plant enforces them
        (infinite where it does not)."""


@dataclass
class Context:
    """What ``reset`` tells a controller about the episodes: no more than a camera, its own
    actuators and the task would tell it.

    ``n_actuators`` (m) enabled actuators; ``n_points`` (n) control points, in the order of
    the study; ``budget`` steps; ``streams`` (B,) the seeds of the controller's own random
    streams, one per episode (:func:`kmfbench.seeding.controller_seed`: a one-way hash of the
    episode's seed, from which none of the plant's streams can be derived; draw from them
    with :meth:`generator`). ``structure`` (n, m) bool, which actuator moves which point, only
    for a controller whose ``wants_structure`` is true (the paper's simulator hands it over:
    ``discovery: given``; the results record it) and for model-based ones; ``model`` only for
    ``needs_model`` controllers.
    """

    n_actuators: int
    n_points: int
    budget: int
    streams: list[int]
    structure: Tensor | None = None
    model: Model | None = None

    def generator(self, b: int, label: str) -> torch.Generator:
        """A CPU generator of episode ``b``'s own stream, for the draws named ``label``."""
        return torch.Generator().manual_seed(derive(self.streams[b], label))


def action_scale(b: Tensor, max_action: float) -> Tensor:
    """(B,) the factor (at most 1) that brings actuations ``b`` (B, m) to at most
    ``max_action`` per actuator, the same for every actuator (the direction is kept)."""
    return (max_action / b.abs().amax(-1).clamp(min=1e-300)).clamp(max=1.0)


class PositionsFirst:
    """The positions-first phase of B episodes: until every control point has once come
    within ``reach`` (m) of its target's position, the intermediate targets keep the points'
    current rotations (and the controller weighs the rotations out of its fit).

    A large rotation to make leads a controller that follows the pose distance downhill
    into another solution for that rotation, where the distance has a local minimum
    (kmf9's segments: ``reports/robustness-10k``); the positions, reached first, choose
    the solution. ``reach`` None: no such phase.

    The phase also ends once it stalls (``patience`` None: never): when, after it has once
    brought the worst point's distance to its target's position below ``1 - STALL_PROGRESS``
    times its value at the phase's first step, that distance has not fallen below
    ``1 - STALL_PROGRESS`` times its smallest value so far for ``patience`` steps in a row.
    The translations alone can stop nearing their targets well outside ``reach`` (the
    Panda's three points from franka_ros's start pose: ``reports/panda-start``); rotations
    and positions together go on from there. A phase that has not yet gained does not
    stall: its controller's model may still be wrong (a robot changed under it:
    ``reports/adaptation``). A controller that checks its predictions calls
    :meth:`missed` after a step its model mispredicted, which starts the count anew.
    """

    STALL_PROGRESS = 0.05  #: the part of its best by which the gap must shrink to count as progress

    def __init__(self, B: int, reach: float | None, device: torch.device | str = "cpu",
                 patience: int | None = None, dtype: torch.dtype = torch.float64):
        self.reach, self.patience = reach, patience
        self.positioned = torch.zeros(B, dtype=torch.bool, device=device)
        self.best = torch.full((B,), float("inf"), dtype=dtype, device=device)
        self.gained = torch.zeros(B, dtype=torch.bool, device=device)
        self.stalled = torch.zeros(B, dtype=torch.long, device=device)

    def targets(self, obs: Tensor, targets: Tensor, rows: Tensor) -> tuple[Tensor, Tensor | None]:
        """The targets (R, n, 8) of the rows (R,) at poses ``obs`` (R, n, 8): toward the
        positions alone where still far, and which rows are (R,) bool (None without a phase).
        One call per control step of those rows."""
        if self.reach is None:
            return targets, None
        gap = (dq.translation(targets) - dq.translation(obs)).norm(dim=-1).amax(-1)
        self.positioned[rows] |= gap <= self.reach
        if self.patience is not None:
            best = self.best[rows]
            better = gap < (1.0 - self.STALL_PROGRESS) * best
            self.gained[rows] |= better & torch.isfinite(best)
            self.best[rows] = torch.where(better, gap, best)
            self.stalled[rows] = torch.where(better | ~self.gained[rows], 0, self.stalled[rows] + 1)
            self.positioned[rows] |= self.stalled[rows] >= self.patience
        far = ~self.positioned[rows]
        moved = dq.from_pose(dq.translation(targets), obs[..., :4])
        return torch.where(far.view(-1, 1, 1), moved, targets), far

    def missed(self, rows: Tensor) -> None:
        """The model of the episodes ``rows`` mispredicted their last step: no stall so far."""
        self.stalled[rows] = 0


class Controller(ABC):
    """A batched reaching controller. Subclasses set ``Params`` (and ``needs_model``)."""

    Params: ClassVar[type[Params]]
    needs_model: ClassVar[bool] = False

    @property
    def wants_structure(self) -> bool:
        """Whether the simulator hands this controller S, which actuator moves which point
        (the paper's ``discovery: given``); the results record it. Default: no."""
        return False

    @classmethod
    def check(cls, params: Params, n_points: int) -> tuple[str, str] | None:
        """A problem of these parameters with ``n_points`` control points, as ``(field,
        message)``, or None: checked when a study is planned."""
        return None

    def __init__(self, params: Params | dict[str, Any] | None = None):
        self.params = params if isinstance(params, self.Params) else self.Params(**(params or {}))

    @abstractmethod
    def reset(self, obs: Tensor, targets: Tensor, ctx: Context) -> None:
        """Start B episodes: ``obs`` and ``targets`` (B, n, 8) unit dual quaternions."""

    @abstractmethod
    def act(self, obs: Tensor, active: Tensor) -> tuple[Tensor, Tensor]:
        """Joint increments (B, m) and their phases (B,) long, for the ``active`` (B,) rows."""

    @abstractmethod
    def observe(self, obs: Tensor, applied: Tensor, active: Tensor) -> None:
        """The poses (B, n, 8) after the step and the increments (B, m) the robot made."""

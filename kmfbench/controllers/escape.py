"""Stalls and the escape from a joint limit, for B episodes in lockstep.

A controller that follows the distance downhill stalls where the way to the target leads
through a joint limit, as the Panda's elbow does from its home (panda_joint4 at its limit, on
the side of the elbow's fold away from targets that need it folded: ``reports/precision``);
the escape puts the stopped joint where the descent may go the other way.
"""

from __future__ import annotations

import torch

from kmfbench.controllers.base import PositionsFirst

Tensor = torch.Tensor

ESCAPE_PATIENCE = 4  #: control steps without a gain before an escape (the positions-first phase's patience)
MAX_ESCAPES = 3  #: escapes in an episode at most (0.8, 1.6, 3.2 rad with the kmf preset's distance)


class Stall:
    """The worst point's best distance to its target and the control steps since it last
    fell below ``1 - STALL_PROGRESS`` times that best, per episode."""

    def __init__(self, B: int, dtype: torch.dtype):
        self.best = torch.full((B,), float("inf"), dtype=dtype)
        self.no_gain = torch.zeros(B, dtype=torch.long)

    def update(self, rows: Tensor, dist: Tensor) -> None:
        """After a control step of the R episodes ``rows``, whose worst point is ``dist`` (R,) off."""
        gain = dist < (1.0 - PositionsFirst.STALL_PROGRESS) * self.best[rows]
        self.best[rows] = torch.where(gain, dist, self.best[rows])
        self.no_gain[rows] = torch.where(gain, 0, self.no_gain[rows] + 1)

    def restart(self, rows: Tensor) -> None:
        self.best[rows] = float("inf")
        self.no_gain[rows] = 0

    def stalled(self) -> Tensor:
        """(B,) bool: no gain for ``ESCAPE_PATIENCE`` control steps."""
        return self.no_gain >= ESCAPE_PATIENCE


def cut_short(cmd: Tensor, applied: Tensor) -> Tensor:
    """(R, m) bool: the actuators that a limit stopped short of their commanded increment."""
    return (cmd - applied.to(cmd.device)).abs() > 1e-9 * cmd.abs().clamp(min=1.0)


class LimitEscape:
    """Once an episode has stalled with its last control step cut short by a limit, its next
    step moves the cut actuators ``distance`` away from their limits (twice as far at each
    later escape, ``MAX_ESCAPES`` at most). ``distance`` None: no escape."""

    def __init__(self, B: int, m: int, distance: float | None, dtype: torch.dtype):
        self.distance = distance
        self.stall = Stall(B, dtype)
        self.pressed = torch.zeros(B, m, dtype=dtype)  #: +1 cut moving up, -1 down, in the last control step
        self.escapes = torch.zeros(B, dtype=torch.long)

    def due(self, candidates: Tensor) -> Tensor:
        """(B,) bool: the ``candidates`` (B,) that escape at this step."""
        if self.distance is None:
            return torch.zeros_like(candidates)
        return candidates & self.stall.stalled() & (self.pressed != 0).any(-1) & (self.escapes < MAX_ESCAPES)

    def command(self, rows: Tensor) -> Tensor:
        """(R, m) the escape moves of the R episodes ``rows``."""
        size = self.distance * 2.0 ** self.escapes[rows].to(self.pressed.dtype)
        out = -self.pressed[rows] * size.unsqueeze(-1)
        self.escapes[rows] += 1
        self.stall.restart(rows)
        self.pressed[rows] = 0
        return out

    def observe(self, rows: Tensor, cut: Tensor, cmd: Tensor, dist: Tensor) -> None:
        """After a control step of the R episodes ``rows``: the actuators a limit cut (R, m),
        their commands (R, m) and the worst point's distance (R,)."""
        self.pressed[rows] = torch.where(cut, torch.sign(cmd), 0.0)
        self.stall.update(rows, dist)

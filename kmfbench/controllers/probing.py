"""Moving each actuator once, one after another, with a retry at a joint limit.

KMF's actuator discovery (eq. 17) and Broyden's initial Jacobian both probe this way, in
lockstep over B episodes: actuator j moves by ``+delta``; if the robot moved it by less
than half of that (a joint limit stopped it), it moves by ``-delta`` next; then j + 1.
An actuator stopped at a limit costs one step more.
"""

from __future__ import annotations

import torch

Tensor = torch.Tensor


class Probing:
    """Probing m actuators by ``delta`` (rad or m) in B episodes.

    ``next`` (B,) long: the actuator each episode probes next (m: done); ``sign`` (B,):
    +1, or -1 once a limit stopped the ``+delta`` move of that actuator.
    """

    def __init__(self, B: int, m: int, delta: float, dtype: torch.dtype, done: bool = False):
        self.m, self.delta = m, delta
        self.next = torch.full((B,), m, dtype=torch.long) if done else torch.zeros(B, dtype=torch.long)
        self.sign = torch.ones(B, dtype=dtype)

    def probing(self) -> Tensor:
        """(B,) bool: the episodes that still probe."""
        return self.next < self.m

    def restart(self, rows: Tensor) -> None:
        """The episodes ``rows`` probe every actuator again, from the first."""
        self.next[rows] = 0
        self.sign[rows] = 1.0

    def command(self, cmd: Tensor, rows: Tensor) -> None:
        """Write the probe of the R episodes ``rows`` into their actuations ``cmd`` (B, m)."""
        cmd[rows, self.next[rows]] = self.delta * self.sign[rows]

    def observe(self, rows: Tensor, applied: Tensor) -> tuple[Tensor, Tensor, Tensor]:
        """After the probes of the episodes ``rows`` with increments made ``applied`` (B, m):
        those stopped on their ``+delta`` move try ``-delta`` next; the others are done with
        their actuator and go on to the next one. Returns those done (R',), the actuator
        each probed (R',) long and the increment the robot made of it (R',)."""
        a = applied[rows, self.next[rows]]
        retry = (a.abs() < 0.5 * self.delta) & (self.sign[rows] > 0)  # at a limit: the other way
        self.sign[rows[retry]] = -1.0
        rows, a = rows[~retry], a[~retry]
        j = self.next[rows]
        self.next[rows] += 1
        self.sign[rows] = 1.0
        return rows, j, a

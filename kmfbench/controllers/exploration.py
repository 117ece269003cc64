"""KMF's exploration: pseudo-random primitives (eq. 18) and the excitation of control steps.

Every random choice of an episode comes from its own stream (:meth:`Context.generator`):
``randoms`` uniform in [-1, 1] per actuator and ``directions`` isotropic Gaussian, drawn in
advance for every step of the budget, consumed one per draw. The "least spanned" direction
is not an eigenvector that ``eigh`` happens to return from a repeated eigenvalue, but the
projection of the episode's next random direction onto the whole eigenspace of the smallest
eigenvalue (:meth:`Memory.least_spanned`), so it depends on the episode alone.
"""

from __future__ import annotations

from typing import Literal

import torch

from kmfbench.controllers.base import Context
from kmfbench.controllers.memory import Memory

Tensor = torch.Tensor


class Exploration:
    """The exploration of B episodes with m actuators, ``delta`` per primitive, ``kind``
    random (uniform per actuator, eq. 18) or orthogonal (along the least spanned direction
    of the latest ``k`` primitives). ``left`` (B,) the exploration steps each episode has
    still to make."""

    def __init__(self, ctx: Context, B: int, m: int, delta: float, kind: Literal["random", "orthogonal"], k: int,
                 dtype: torch.dtype, device: torch.device | str):
        cap = ctx.budget + 1
        self.delta, self.kind, self.k = delta, kind, k
        self.randoms = 2 * torch.stack([torch.rand(cap, m, generator=ctx.generator(b, "kmf-explore"), dtype=dtype,
                                                   device="cpu") for b in range(B)]).to(device) - 1
        self.directions = torch.stack([torch.randn(cap, m, generator=ctx.generator(b, "kmf-direction"), dtype=dtype,
                                                   device="cpu") for b in range(B)]).to(device)
        self.draws = torch.zeros(B, dtype=torch.long)
        self.left = torch.zeros(B, dtype=torch.long)

    def least_spanned(self, memory: Memory, rows: Tensor) -> Tensor:
        """(R, m) the unit actuator direction least represented in the rows' last k primitives."""
        return memory.least_spanned(rows, self.k, self.directions[rows, self.draws[rows]])

    def primitives(self, memory: Memory, rows: Tensor) -> Tensor:
        """(R, m) the next exploration primitives of the R episodes ``rows`` (one draw each)."""
        if self.kind == "orthogonal" and len(rows):
            out = self.delta * self.least_spanned(memory, rows)
        else:
            out = self.delta * self.randoms[rows, self.draws[rows]]
        self.draws[rows] += 1
        self.left[rows] = (self.left[rows] - 1).clamp(min=0)
        return out

    def excitation(self, memory: Memory, rows: Tensor, size: float | Tensor) -> Tensor:
        """(R, m) a move of ``size`` (a number or (R, 1)) along the least spanned direction,
        added to a control actuation (one draw each)."""
        out = size * self.least_spanned(memory, rows)
        self.draws[rows] += 1
        return out

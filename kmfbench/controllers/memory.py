"""The observation memory of B episodes and the neighbour search of the KMF controller.

Every actuation of an episode, of any phase, is one observation: each control point's
pose before it, its DQrel displacement (eq. 11) and the primitive (the increments the
robot made). The local models (eqs. 22 and 23) are built from the observations that
:meth:`Memory.neighbours` picks.
"""

from __future__ import annotations

from typing import Literal

import torch

from kmfbench import dq

Tensor = torch.Tensor

#: eigenvalues of the primitives' Gram matrix within this fraction of the largest of the
#: smallest one count as equal to it (its eigenspace is the "least spanned" subspace)
LEAST_SPANNED_TOL = 1e-8
#: from this many actuators the least spanned direction is found in the primitives' span
#: (its cost k^2 m, against m^3 for the m x m eigendecomposition; the same direction up to
#: rounding, so that the robots below keep their results bit for bit)
SPAN_ROUTE_FROM = 64


class Memory:
    """Up to ``cap`` observations of each of B episodes, n points, m actuators.

    ``pose`` (B, cap, n, 8) each point's pose before (the identity where nothing is
    stored, so that a kernel weighs an unfilled slot finitely), ``disp`` (B, cap, n, 8) its
    displacement (identity where nothing is stored), ``prim`` (B, cap, m) the primitive
    (rad or m), ``count`` (B,) the observations stored; slot ``t`` holds the t-th.
    """

    def __init__(self, B: int, cap: int, n: int, m: int, dtype: torch.dtype):
        self.pose = dq.identity((B, cap, n), dtype)
        self.disp = dq.identity((B, cap, n), dtype)
        self.prim = torch.zeros(B, cap, m, dtype=dtype)
        self.count = torch.zeros(B, dtype=torch.long)

    def store(self, rows: Tensor, before: Tensor, disp: Tensor, prim: Tensor) -> None:
        """Append one observation to each of the R episodes ``rows``: poses before and
        displacements (R, n, 8), primitives (R, m)."""
        slot = self.count[rows]
        self.pose[rows, slot] = before
        self.disp[rows, slot] = disp
        self.prim[rows, slot] = prim
        self.count[rows] += 1

    def neighbours(self, obs: Tensor, rows: Tensor, k: int, by: Literal["pose", "recent"],
                   fused: bool) -> Tensor:
        """Indices (R, n, k) of each point's k neighbours in the R episodes ``rows``.

        ``by="pose"``: nearest by the DQdist of the point's pose before to its current pose
        ``obs`` (R, n, 8); ``"recent"``: the latest observations. ``fused``: one set for
        all points, by the sum of the points' squared DQdist. Of equal scores the older
        observation comes first; where fewer than k exist, the rest are unfilled slots.
        """
        R, n = len(rows), self.pose.shape[2]
        cap = self.pose.shape[1]
        valid = torch.arange(cap).unsqueeze(0) < self.count[rows].unsqueeze(1)  # (R, cap)
        if by == "recent":
            score = -torch.arange(cap, dtype=self.pose.dtype).expand(R, cap).clone()
            score = score.unsqueeze(-1).expand(-1, -1, n)
        else:
            score = dq.dist_sq(self.pose[rows], obs.unsqueeze(1))  # (R, cap, n)
        if fused:
            score = score.sum(-1, keepdim=True).expand(-1, -1, n)
        score = torch.where(valid.unsqueeze(-1), score, torch.inf)
        order = score.sort(dim=1, stable=True).indices  # equal scores: the older observation first
        return order[:, :k].transpose(1, 2)  # (R, n, k)

    def gather(self, rows: Tensor, idx: Tensor) -> tuple[Tensor, Tensor, Tensor]:
        """The neighbours ``idx`` (R, n, k) of the R episodes ``rows``: each point's poses
        before (R, n, k, 8) and displacements (R, n, k, 8), and the primitives (R, n, k, m)."""
        R, n, _ = idx.shape
        r_, i_ = rows.view(R, 1, 1), torch.arange(n).view(1, n, 1)
        return self.pose[r_, idx, i_], self.disp[r_, idx, i_], self.prim[r_, idx]

    def least_spanned(self, rows: Tensor, k: int, u: Tensor) -> Tensor:
        """(R, m) unit actuator direction least represented in the last k primitives.

        The direction ``u`` (R, m) projected onto the eigenspace of the smallest
        eigenvalue of the primitives' Gram matrix ``A^T A`` (the eigenvalues within
        ``LEAST_SPANNED_TOL`` times the largest of it): the projector onto an eigenspace
        is unique where its basis is not, so the direction depends on ``u`` alone. From
        ``SPAN_ROUTE_FROM`` actuators on (and k < m), the same projection from the k x k
        Gram matrix ``A A^T`` (:meth:`_least_spanned_in_span`): ``A^T A`` has the eigenvalue 0
        there, so that the least eigenspace is all but the primitives' directions above the
        tolerance, at a cost in k^2 m, not m^3.
        """
        m = self.prim.shape[-1]
        if m >= SPAN_ROUTE_FROM and k < m:
            return self._least_spanned_in_span(rows, k, u)
        cap = self.prim.shape[1]
        recent = torch.arange(cap).unsqueeze(0) >= (self.count[rows] - k).unsqueeze(1)
        valid = recent & (torch.arange(cap).unsqueeze(0) < self.count[rows].unsqueeze(1))
        A = self.prim[rows] * valid.unsqueeze(-1)  # (R, cap, m)
        lam, V = torch.linalg.eigh(A.transpose(1, 2) @ A)  # ascending eigenvalues
        tol = LEAST_SPANNED_TOL * lam[:, -1:].clamp(min=0)
        V = V * (lam <= lam[:, :1] + tol).unsqueeze(1)  # the columns of the least eigenspace
        d = (V @ (V.transpose(1, 2) @ u.unsqueeze(-1))).squeeze(-1)
        return d / d.norm(dim=-1, keepdim=True).clamp(min=1e-300)

    def _least_spanned_in_span(self, rows: Tensor, k: int, u: Tensor) -> Tensor:
        """:meth:`least_spanned` where k < m: ``u`` less its projection onto the eigenvectors
        ``A^T w / sqrt(lambda)`` of ``A^T A`` whose eigenvalues (those of ``A A^T``, eigenvectors
        w) are above ``LEAST_SPANNED_TOL`` times the largest."""
        R = len(rows)
        slot = self.count[rows].unsqueeze(1) - k + torch.arange(k).unsqueeze(0)  # (R, k): the last k slots
        A = self.prim[rows.view(R, 1), slot.clamp(min=0)] * (slot >= 0).unsqueeze(-1)  # (R, k, m)
        lam, W = torch.linalg.eigh(A @ A.transpose(1, 2))  # (R, k), (R, k, k)
        above = lam > LEAST_SPANNED_TOL * lam[:, -1:].clamp(min=0)
        V = (A.transpose(1, 2) @ W) / lam.clamp(min=1e-300).sqrt().unsqueeze(1) * above.unsqueeze(1)  # (R, m, k)
        d = u - (V @ (V.transpose(1, 2) @ u.unsqueeze(-1))).squeeze(-1)
        return d / d.norm(dim=-1, keepdim=True).clamp(min=1e-300)

"""Damped least squares toward intermediate targets: the step shared by the baselines.

Every control point's intermediate target is the pose on the ScLERP path toward its
target at DQdist ``step`` (as in KMF). The points' world-frame errors (translation in m,
rotation vector in rad: the same balance as DQdist) are stacked, with ``weights`` per
point, and the joint step solves ``min |J dq - e|^2 + damping^2 |dq|^2``.
"""

from __future__ import annotations

import torch

from kmfbench import dq
from kmfbench.controllers.base import action_scale

Tensor = torch.Tensor


def stacked_error(obs: Tensor, targets: Tensor, step: float, interpolation: str = "decoupled") -> Tensor:
    """(B, n, 8) poses and targets -> (B, 6n) errors toward the intermediate targets."""
    inter = dq.step_toward(obs, targets, step, interpolation)
    return dq.twist(obs, inter).flatten(1)


def without_rotations(J: Tensor, e: Tensor, far: Tensor | None) -> tuple[Tensor, Tensor]:
    """The rows J (B, 6n, m) and e (B, 6n) with the points' rotations weighed out where
    ``far`` (B,) (the positions-first phase, :class:`~kmfbench.controllers.base.PositionsFirst`)."""
    if far is None:
        return J, e
    B = e.shape[0]
    keep = torch.ones(B, e.shape[1] // 6, 6, dtype=e.dtype, device=e.device)
    keep[..., 3:] = (~far).to(e.dtype).view(B, 1, 1)
    keep = keep.flatten(1)
    return J * keep.unsqueeze(-1), e * keep


def dls_step(J: Tensor, e: Tensor, damping: float, max_action: float) -> Tensor:
    """``J^T (J J^T + damping^2 I)^-1 e`` scaled to at most ``max_action`` per joint.

    J (B, 6n, m), e (B, 6n) -> (B, m).
    """
    # products as elementwise sums, row by row: no matrix kernel chosen by the batch size
    JJt = (J.unsqueeze(-2) * J.unsqueeze(-3)).sum(-1)
    eye = torch.eye(JJt.shape[-1], dtype=J.dtype)
    x = torch.linalg.solve(JJt + damping ** 2 * eye, e.unsqueeze(-1))
    b = (J * x).sum(-2)
    return b * action_scale(b, max_action).unsqueeze(-1)

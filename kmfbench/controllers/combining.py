"""The two ways the KMF controller turns its points' local models into one actuation.

Both take, for R episodes, n points and k neighbours of m actuators: the neighbours'
displacements ``D`` (R, n, k, 8) and primitives ``A`` (R, n, k, m), which actuator moves
which point ``S`` (R, n, m) (0 or 1), the desired displacements ``want`` (R, n, 8), the
kernel's ridge factors ``factor`` (R, n, k) or None, and ``fit``, :func:`kmfbench.dqreg.solve`
with the fit's options bound, each episode's ``ridge`` (a number or (R,)), and
``rotation_weight`` (R, n) or None, the weight of each point's rotation in its DQdist^2
(see :func:`kmfbench.dqreg.solve`); ``fit`` is also handed the primitives over the
actuators whose actuation its weights give (for its ``action_damping``), and with
``posture`` (R,) each episode's posture damping and ``offset`` (R, m) its joints' offset from
where they started (see :func:`kmfbench.dqreg.solve`; None: none). Both return the
actuation ``b`` (R, m), scaled down to at most ``max_action`` (rad or m) per actuator, and
the weights ``W`` (R, n, k) whose DQLC of each point's neighbours predicts its displacement
under ``b``.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Literal

import torch

from kmfbench.controllers.base import action_scale

Tensor = torch.Tensor


def fused(D: Tensor, A: Tensor, S: Tensor, want: Tensor, factor: Tensor | None, fit: Callable[..., Tensor],
          max_action: float, ridge: float | Tensor, rotation_weight: Tensor | None = None,
          posture: Tensor | None = None, offset: Tensor | None = None) -> tuple[Tensor, Tensor]:
    """Eq. 29: one w for the sum of all points' DQdist on the shared neighbours, ``b = A w``
    over every actuator (S is not needed). On a chain whose actuators each move some point
    these are the actuators of its last point (eq. 29's ``A_n``); on a continuum robot a
    tendon bends its segment and bends the next one back, so that it may move no control
    point by as much as S's threshold asks (a tendon of the first segment, with the ends of
    the second and third as the points), and the fit still needs it."""
    R, n, k, _ = D.shape
    fk = None if factor is None else factor.sum(1) / n  # mean squared distance over the points
    prims = A[:, 0]  # (R, k, m)
    extra = {} if posture is None else {"posture": posture, "offset": offset}  # (R,), (R, m)
    w = fit(D, want, ridge=ridge, ridge_factor=fk, rotation_weight=rotation_weight, primitives=prims,
            **extra)  # (R, k)
    b = (w.unsqueeze(-1) * prims).sum(1)
    W = w.unsqueeze(1).expand(R, n, k)
    scale = action_scale(b, max_action)  # (R,)
    return b * scale.unsqueeze(-1), W * scale.view(R, 1, 1)


def averaged(D: Tensor, A: Tensor, S: Tensor, want: Tensor, factor: Tensor | None, fit: Callable[..., Tensor],
             eta: Tensor, averaging: Literal["per_point", "per_actuator"],
             max_action: float, ridge: float | Tensor, rotation_weight: Tensor | None = None,
             posture: Tensor | None = None, offset: Tensor | None = None) -> tuple[Tensor, Tensor]:
    """Eqs. 26 to 28: one w_i per point, ``b = sum_r eta_r Z(A_r w_r) / den`` with the points'
    weights ``eta`` (R, n) and ``den`` the sum of all etas (``per_point``) or, per actuator,
    of the etas of the points it moves (``per_actuator``). The prediction weights are the
    least-squares ``w`` with ``A_i w = b`` over point i's actuators."""
    R, n, k, _ = D.shape
    fk = None if factor is None else factor.reshape(R * n, k)
    omega = None if rotation_weight is None else rotation_weight.reshape(R * n, 1)
    ridge = ridge.repeat_interleave(n) if torch.is_tensor(ridge) else ridge
    m = A.shape[-1]
    prims = A * S.unsqueeze(2)  # (R, n, k, m): each point's primitives over its actuators
    extra = {} if posture is None else {"posture": posture.repeat_interleave(n),
                                        "offset": offset.repeat_interleave(n, dim=0)}  # each point's fit
    W = fit(D.reshape(R * n, 1, k, 8), want.reshape(R * n, 1, 8), ridge=ridge, ridge_factor=fk,
            rotation_weight=omega, primitives=prims.reshape(R * n, k, m), **extra).view(R, n, k)
    b_i = (W.unsqueeze(-1) * prims).sum(2)  # (R, n, m): Z(A_i w_i)
    if averaging == "per_point":
        den = eta.sum(1, keepdim=True)  # (R, 1)
    else:  # an actuator that moves no point gets 0 / 1
        den = torch.where(S.any(1), (eta.unsqueeze(-1) * S).sum(1), 1.0)  # (R, m)
    b = (eta.unsqueeze(-1) * b_i).sum(1) / den
    scale = action_scale(b, max_action)  # (R,)
    b = b * scale.unsqueeze(-1)
    M = (A * S.unsqueeze(2)).transpose(-1, -2)  # (R, n, m, k)
    rhs = (b.unsqueeze(1) * S).unsqueeze(-1)  # (R, n, m, 1)
    return b, torch.linalg.lstsq(M, rhs, driver="gelsd").solution.squeeze(-1)

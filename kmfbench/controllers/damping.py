"""KMF's dampings: of the actuation's size, of the robot's offset from its start, and the
adaptive ridge of DQreg (a Levenberg-Marquardt damping of the weights)."""

from __future__ import annotations

import torch

from kmfbench.controllers.kmf_params import Damping, Fit

Tensor = torch.Tensor


def action_damping(p: Damping, m: int, n: int) -> float:
    """The ``action`` damping that DQreg is handed for m actuators and n points: relative to
    the mean squared gain ``s / s_a`` over all m actuator directions, or (``scale: rank``)
    over the min(m, 6 n) that move the points. Where the displacements are a Jacobian's
    images of isotropic primitives, ``s / s_a = |J|_F^2 / m`` while the mean nonzero squared
    singular value is ``|J|_F^2 / min(m, 6 n)``: per actuator, the damping of a 50-joint
    snake's end effector would be 6/50 of a 6-joint arm's for the same gains."""
    if p.scale == "rank":
        return p.action * (m / min(m, 6 * n))
    return p.action


def posture_weight(p: Damping, m: int, n: int) -> float:
    """mu_p (m - r) / r, r = min(m, 6 n): the robot's self-motion dimensions per dimension of
    the points' displacements, 0 where the points take every direction."""
    r = min(m, 6 * n)
    return p.posture * (m - r) / r


def tapered(weight: float, left: Tensor, taper: float | None, power: int) -> Tensor:
    """(R,) ``weight`` times ``(left / taper)^power`` where the worst point's distance to its
    target ``left`` (R,) is below ``taper`` (None: no taper)."""
    w = torch.full_like(left, weight)
    if taper is None:
        return w
    return w * (left / taper).clamp(max=1.0) ** power


def adapted_ridge(ridge: Tensor, miss: Tensor, p: Fit) -> Tensor:
    """The adaptive ridge after a control step: halved where the relative miss of the
    prediction is below ``ridge_good``, doubled where it is above ``ridge_bad``, within
    ``[ridge_min, ridge]``."""
    factor = torch.where(miss < p.ridge_good, 0.5, torch.where(miss > p.ridge_bad, 2.0, 1.0)).to(ridge.dtype)
    return (ridge * factor).clamp(min=p.ridge_min, max=p.ridge)

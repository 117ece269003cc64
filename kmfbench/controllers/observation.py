"""What a learned policy sees: the observed poses of the control points and their targets,
flattened into one vector per episode. The gymnasium environments (:mod:`kmfbench.gym`)
build their observations with it, and the ``sb3`` controller (:mod:`kmfbench.controllers.sb3`)
the input of its policy, so that a policy sees in a study's episode what it saw in training."""

from __future__ import annotations

import torch

Tensor = torch.Tensor


def flat_observation(obs: Tensor, targets: Tensor) -> Tensor:
    """(B, 2 n 8) float32 on the CPU: the observed poses (B, n, 8), then the targets (B, n, 8)
    as the controller is given them (in the camera's frame), each pose's eight dual-quaternion
    coefficients in turn."""
    return torch.cat([obs.flatten(1), targets.flatten(1)], dim=1).to(torch.float32).cpu()

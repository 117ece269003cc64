"""``oracle-servo``: damped least squares with the true Jacobian, the classic model-based servo.

It reads the true joint values and the geometric Jacobians of its kinematic model (from
pytorch-kinematics) at every step, and steps toward the same intermediate targets as KMF,
with the same step bound. ``feedback: camera`` (the default) measures the error from the
observed poses, like the model-free controllers: the model enters only through the
Jacobian. ``feedback: model`` computes the current poses from its model and the joint
values (no camera), the classic model-based controller, which a wrong model misleads.
Every step is a control step: it needs no discovery and no exploration.
"""

from __future__ import annotations

from typing import Literal

import torch
from pydantic import Field

from kmfbench.controllers.base import (
    POSITION_FIRST,
    POSITION_PATIENCE,
    Context,
    Controller,
    Params,
    Phase,
    PositionsFirst,
)
from kmfbench.controllers.dls import dls_step, stacked_error, without_rotations

Tensor = torch.Tensor


class OracleParams(Params):
    step: float = Field(0.15, gt=0, description="DQdist to the intermediate target (as the kmf preset)")
    damping: float = Field(0.2, ge=0, description="damping of the least squares (m or rad); 0.2 reached more "
                                                  "random targets than 0.01 or 0.1 on kmf9, and as many on panda, "
                                                  "ur5 and iiwa14")
    max_action: float = Field(0.2, gt=0, description="largest increment of one joint per step (rad or m)")
    interpolation: Literal["decoupled", "screw"] = "decoupled"
    feedback: Literal["camera", "model"] = Field("camera", description="where the current poses come from")
    position_first: float | None = POSITION_FIRST
    position_patience: int | None = POSITION_PATIENCE


class Oracle(Controller):
    Params = OracleParams
    needs_model = True

    def reset(self, obs: Tensor, targets: Tensor, ctx: Context) -> None:
        if ctx.model is None:
            raise ValueError("the oracle needs the model")
        self.model = ctx.model
        self.targets = targets
        self.first = PositionsFirst(obs.shape[0], self.params.position_first, obs.device,
                                    self.params.position_patience, obs.dtype)

    def act(self, obs: Tensor, active: Tensor) -> tuple[Tensor, Tensor]:
        p: OracleParams = self.params
        cur = self.model.poses() if p.feedback == "model" else obs
        targets, far = self.first.targets(cur, self.targets, torch.arange(obs.shape[0], device=obs.device))
        J, e = without_rotations(self.model.jacobian().flatten(1, 2),  # (B, 6n, m)
                                 stacked_error(cur, targets, p.step, p.interpolation), far)
        cmd = dls_step(J, e, p.damping, p.max_action)
        return cmd, torch.full((obs.shape[0],), int(Phase.CONTROL), dtype=torch.long)

    def observe(self, obs: Tensor, applied: Tensor, active: Tensor) -> None:
        pass

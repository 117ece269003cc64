"""``oracle-servo``: damped least squares with the true Jacobian, the classic model-based servo.

It reads the true actuator values and the Jacobians of its world's model at every step
(pytorch-kinematics' geometric Jacobians for a chain, autograd through the closed form for a
continuum robot), and steps toward the same intermediate targets as KMF,
with the same step bound. ``feedback: camera`` (the default) measures the error from the
observed poses, like the model-free controllers: the model enters only through the
Jacobian. ``feedback: model`` computes the current poses from its model and the joint
values (no camera), the classic model-based controller, which a wrong model misleads.
Every step is a control step: it needs no discovery and no exploration.
"""

from __future__ import annotations

import torch

from kmfbench.controllers.base import Context, Controller, Phase, PositionsFirst
from kmfbench.controllers.dls import dls_step, stacked_error, without_rotations
from kmfbench.controllers.params import OracleParams

Tensor = torch.Tensor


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

"""``broyden``: model-free Jacobian estimation (uncalibrated visual servoing).

Jagersand's uncalibrated visual servoing, and the model-less control of continuum
robots of Yip and Camarillo, work this way: an initial Jacobian from one small move of
each actuator (``probe`` rad or m, one after another: m discovery steps, and one more for
an actuator that a joint limit stops, probed the other way then), then after every
move the rank-one Broyden update ``J += (dy - J dq) dq^T / (dq^T dq)`` with ``dy`` the
observed world-frame motion of the points (translation, rotation vector), and a damped
least-squares step toward the same intermediate targets as KMF. It sees only poses and
its own increments. The probes are :class:`~kmfbench.controllers.probing.Probing`, as
KMF's actuator discovery.
"""

from __future__ import annotations

import torch

from kmfbench import dq
from kmfbench.controllers.base import Context, Controller, Phase, PositionsFirst
from kmfbench.controllers.dls import dls_step, stacked_error, without_rotations
from kmfbench.controllers.params import BroydenParams
from kmfbench.controllers.probing import Probing

Tensor = torch.Tensor


class Broyden(Controller):
    Params = BroydenParams

    def reset(self, obs: Tensor, targets: Tensor, ctx: Context) -> None:
        B, n, _ = obs.shape
        self.m = ctx.n_actuators
        self.targets = targets
        self.J = torch.zeros(B, 6 * n, self.m, dtype=obs.dtype)
        self.probe = Probing(B, self.m, self.params.probe, obs.dtype)
        self.before = obs
        self.first = PositionsFirst(B, self.params.position_first, obs.device, self.params.position_patience, obs.dtype)

    def act(self, obs: Tensor, active: Tensor) -> tuple[Tensor, Tensor]:
        p: BroydenParams = self.params
        B = obs.shape[0]
        probing = self.probe.probing()
        cmd = torch.zeros(B, self.m, dtype=obs.dtype)
        self.probe.command(cmd, torch.nonzero(probing).squeeze(-1))
        rows = torch.nonzero(~probing & active).squeeze(-1)
        if len(rows):
            targets, far = self.first.targets(obs[rows], self.targets[rows], rows)
            J, e = without_rotations(self.J[rows], stacked_error(obs[rows], targets, p.step, p.interpolation), far)
            cmd[rows] = dls_step(J, e, p.damping, p.max_action)
        self.before = obs
        self.was_probing = probing
        phase = torch.where(probing, int(Phase.DISCOVERY), int(Phase.CONTROL))
        return cmd, phase

    def observe(self, obs: Tensor, applied: Tensor, active: Tensor) -> None:
        p: BroydenParams = self.params
        dy = dq.twist(self.before, obs).flatten(1)  # (B, 6n)
        rows = torch.nonzero(active & self.was_probing).squeeze(-1)
        if len(rows):  # the initial estimate, one column per probe
            rows, j, a = self.probe.observe(rows, applied)
            moved = a.abs() > 1e-12
            self.J[rows, :, j] = torch.where(moved.unsqueeze(-1), dy[rows] / torch.where(moved, a, 1).unsqueeze(-1), 0)
        rows = torch.nonzero(active & ~self.was_probing).squeeze(-1)
        if len(rows):
            s = applied[rows]
            ss = (s * s).sum(-1, keepdim=True)
            ok = ss.squeeze(-1) > 1e-16
            resid = dy[rows] - (self.J[rows] @ s.unsqueeze(-1)).squeeze(-1)
            upd = p.alpha * resid.unsqueeze(-1) * s.unsqueeze(1) / ss.clamp(min=1e-16).unsqueeze(-1)
            self.J[rows] = self.J[rows] + upd * ok.view(-1, 1, 1)


class ModelBroyden(Broyden):
    """``oracle-broyden``: the hybrid reference, as practitioners run one: the nominal model's
    Jacobian at the current joints plus a correction learned online, ``J = J_model(q) + E``,
    with ``E`` (0 at the start, no probes) corrected by the same rank-one Broyden updates from
    the observed motion, and the same damped least-squares steps (a model-based Jacobian servo
    with online Jacobian correction, or model-less control started from a model). It is handed
    the model (``needs_model``)."""

    needs_model = True

    def reset(self, obs: Tensor, targets: Tensor, ctx: Context) -> None:
        if ctx.model is None:
            raise ValueError("oracle-broyden needs the model")
        super().reset(obs, targets, ctx)
        self.model = ctx.model
        self.E = torch.zeros_like(self.J)
        self.probe = Probing(obs.shape[0], self.m, self.params.probe, obs.dtype, done=True)

    def act(self, obs: Tensor, active: Tensor) -> tuple[Tensor, Tensor]:
        self.J = self.model.jacobian().flatten(1, 2).to(obs.dtype) + self.E  # (B, 6n, m)
        return super().act(obs, active)

    def observe(self, obs: Tensor, applied: Tensor, active: Tensor) -> None:
        before = self.J.clone()
        super().observe(obs, applied, active)
        self.E = self.E + (self.J - before)  # the Broyden update of the correction

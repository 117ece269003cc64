"""The kinematic-model-free (KMF) multi-point controller (AlAttar et al. 2021, Section 4).

Per episode, in lockstep over a batch:

1. **Actuator discovery** (eq. 17): each actuator moves once by the discovery move, one
   after another; a control point "moves" if its DQdist to its pose before exceeds a
   quarter of that move. This gives S (n x m) and ``a_i = s_i . s_i``; it costs m steps,
   and one more for an actuator that a joint limit stops (:mod:`~kmfbench.controllers.probing`).
   ``discovery: given`` takes S from the simulator (as the paper did; the results record
   it), ``none`` takes every actuator to move every point, ``auto`` moves where m <= 6 n.
2. **Exploration** (eq. 18): pseudo-random primitives (:mod:`~kmfbench.controllers.exploration`).
3. **Control**: every actuation, of any phase, is an observation: each point's pose before,
   its DQrel displacement (eq. 11) and the primitive (:mod:`~kmfbench.controllers.memory`).
   For each point the intermediate target is the pose on the ScLERP path toward its target
   at DQdist ``step``; the k observations nearest to the point's current pose form its local
   model (eqs. 22, 23); DQreg (eq. 25) gives the weights, and the two combining modes
   (:mod:`~kmfbench.controllers.combining`: averaged, eqs. 26 to 28; fused, eq. 29) the
   actuation, scaled down to at most ``max_action`` per actuator.
4. **Re-exploration**: where the observed displacement of a point differs from the
   predicted one (the DQLC of its neighbours with the weights that give the applied
   actuation) by more than ``reexplore_threshold``, the next steps explore.

Beyond the paper, all off in ``kmf-paper`` and measured in ``reports/kmf-ablation``: k sized
by the actuators or by min(m, 6 n) (the largest rank of the points' displacements), the
latest observations as neighbours, a kernel, orthogonal exploration and excitation
(:mod:`~kmfbench.controllers.exploration`), positions first
(:class:`~kmfbench.controllers.base.PositionsFirst`), an adaptive ridge and the dampings of the
actuation's size and of the robot's offset from its start (:mod:`~kmfbench.controllers.damping`),
and the escape from a joint limit (:mod:`~kmfbench.controllers.escape`). Each parameter is
described in :mod:`~kmfbench.controllers.kmf_params`.

The controller sees only poses, its targets and the increments the robot made. No decision
depends on the other episodes of a batch or on an arbitrary basis: neighbours of equal
distance are taken oldest first, and the least spanned direction is a projection onto a
whole eigenspace.
"""

from __future__ import annotations

import functools

import torch

from kmfbench import dq, dqreg
from kmfbench.controllers import combining
from kmfbench.controllers.base import Context, Controller, Phase, PositionsFirst
from kmfbench.controllers.damping import action_damping, adapted_ridge, posture_weight, tapered
from kmfbench.controllers.escape import LimitEscape, cut_short
from kmfbench.controllers.exploration import Exploration
from kmfbench.controllers.kmf_params import DISCOVERY_THRESHOLD, LBFGS_TOL, KMFParams
from kmfbench.controllers.memory import Memory
from kmfbench.controllers.probing import Probing

Tensor = torch.Tensor


def neighbour_count(p: KMFParams, m: int, n: int) -> int:
    """k for m actuators and n points."""
    if p.model.k_over_rank is not None:
        return min(m, 6 * n) + p.model.k_over_rank
    if p.model.k_over_actuators is not None:
        return m + p.model.k_over_actuators
    return p.model.k


class KMF(Controller):
    """The KMF multi-point controller (see the module docstring).

    Another controller may hold one and hand it episodes part-way (:meth:`adopt`): it then
    calls :meth:`observe` at every step of every episode (so that the memory holds every
    observation) and :meth:`act` with the episodes it hands over as ``active``.
    """

    Params = KMFParams

    @property
    def wants_structure(self) -> bool:
        return self.params.discovery == "given"

    def reset(self, obs: Tensor, targets: Tensor, ctx: Context) -> None:
        p: KMFParams = self.params
        B, n, _ = obs.shape
        m = ctx.n_actuators
        self.B, self.n, self.m, self.dtype = B, n, m, obs.dtype
        rank = min(m, 6 * n)
        self.k = neighbour_count(p, m, n)
        discovery = p.discovery
        if discovery == "auto":  # the moves where the local model needs all m directions
            discovery = "move" if rank == m else "none"
        steps = p.explore.steps
        if steps == "rank":  # until min(m, 6 n) observations exist: the m moves give as many
            steps = 0 if discovery == "move" else rank
        self.explore_steps = steps
        self.min_obs = min(self.k, p.model.min_observations or self.k)
        self.damping = action_damping(p.damping, m, n)
        self.posture = posture_weight(p.damping, m, n)
        self.offset = torch.zeros(B, m, dtype=obs.dtype)  # q - q_0 since the start or the last escape
        self.targets = targets
        self.memory = Memory(B, ctx.budget + 1, n, m, obs.dtype)
        self.explore = Exploration(ctx, B, m, p.explore.delta, p.explore.kind, self.k, obs.dtype, obs.device)
        disc_delta = p.explore.discovery_delta or p.explore.delta
        self.disc_threshold = DISCOVERY_THRESHOLD * disc_delta
        moves = discovery == "move"
        self.probe = Probing(B, m, disc_delta, obs.dtype, done=not moves)
        if moves:
            self.S = torch.zeros(B, n, m, dtype=torch.bool)
        else:
            structure = ctx.structure if discovery == "given" else torch.ones(n, m, dtype=torch.bool)
            self.S = structure.expand(B, n, m).clone()  # (n, m), or (B, n, m) per episode
            self.explore.left[:] = steps
        self.before = obs
        self.phase = torch.full((B,), -1, dtype=torch.long)
        self.cmd = torch.zeros(B, m, dtype=obs.dtype)
        self.pred = dq.identity((B, n), obs.dtype)
        self.first = PositionsFirst(B, p.positions.first, obs.device, p.positions.patience, obs.dtype)
        self.ridge = torch.full((B,), p.fit.ridge, dtype=obs.dtype, device=obs.device)
        self.escape = LimitEscape(B, m, p.escape.distance, obs.dtype)
        self.escaping = torch.zeros(B, dtype=torch.bool)

    def adopt(self, rows: Tensor, S: Tensor) -> None:
        """The episodes ``rows`` go on from here with the local models, with S (R, n, m) as
        another controller found it: no discovery, no exploration first."""
        self.probe.next[rows] = self.m
        self.S[rows] = S
        self.explore.left[rows] = 0

    # -------------------------------------------------------------------- act

    def act(self, obs: Tensor, active: Tensor) -> tuple[Tensor, Tensor]:
        p: KMFParams = self.params
        discovering = self.probe.probing()
        exploring = ~discovering & ((self.explore.left > 0) | (self.memory.count < self.min_obs))
        escaping = self.escape.due(~discovering & ~exploring)
        phase = torch.full((self.B,), int(Phase.CONTROL), dtype=torch.long)
        phase[exploring | escaping] = int(Phase.EXPLORE)
        phase[discovering] = int(Phase.DISCOVERY)
        cmd = torch.zeros(self.B, self.m, dtype=self.dtype)
        self.probe.command(cmd, torch.nonzero(discovering & active).squeeze(-1))
        rows = torch.nonzero(exploring & active).squeeze(-1)
        cmd[rows] = self.explore.primitives(self.memory, rows)
        rows = torch.nonzero(escaping & active).squeeze(-1)
        if len(rows):
            cmd[rows] = self.escape.command(rows)
        rows = torch.nonzero((phase == Phase.CONTROL) & active).squeeze(-1)
        if len(rows):
            left = dq.dist(obs[rows], self.targets[rows]).amax(-1)  # (R,) the worst point's distance to go
            cmd[rows], self.pred[rows] = self._control(obs[rows], rows, left)
            if p.explore.excite > 0:
                size = tapered(p.explore.excite, left, p.explore.excite_taper, 1).unsqueeze(-1)
                cmd[rows] += self.explore.excitation(self.memory, rows, size)
        self.phase = torch.where(active, phase, -1)  # -1: no step of this controller's
        self.cmd = cmd
        self.escaping = escaping
        return cmd, phase

    def _control(self, obs: Tensor, rows: Tensor, left: Tensor) -> tuple[Tensor, Tensor]:
        """Actuations (R, m) and predicted displacements (R, n, 8) for the control rows, whose
        worst point is ``left`` (R,) from its target."""
        p: KMFParams = self.params
        targets, far = self.first.targets(obs, self.targets[rows], rows)
        ridge, omega = (p.fit.ridge if p.fit.ridge_min is None else self.ridge[rows]), None
        if far is not None:  # positions first: the translations alone fit, with their own ridge
            omega = (~far).to(self.dtype).unsqueeze(-1).expand(-1, self.n)
            ridge = torch.as_tensor(ridge, dtype=self.dtype, device=far.device).expand(far.shape)
            ridge = ridge.masked_fill(far, p.positions.ridge)
        inter = dq.step_toward(obs, targets, p.step, p.interpolation)
        want = dq.rel(obs, inter)  # (R, n, 8) desired displacements
        fused = p.model.combine == "fused"
        idx = self.memory.neighbours(obs, rows, self.k, p.model.neighbours, fused=fused)  # (R, n, k)
        poses, D, A = self.memory.gather(rows, idx)  # (R, n, k, 8), (R, n, k, 8), (R, n, k, m)
        S = self.S[rows].to(self.dtype)  # (R, n, m)
        factor = None
        if p.model.kernel is not None:  # (R, n, k): each neighbour's pose distance, per point
            factor = 1.0 + dq.dist_sq(poses, obs.unsqueeze(2)) / p.model.kernel ** 2
        fit = functools.partial(dqreg.solve, max_iter=p.fit.lbfgs_iters, tol=LBFGS_TOL, proximal=p.fit.proximal,
                                action_damping=self.damping)
        posture, offset = None, None
        if self.posture > 0:
            posture = tapered(self.posture, left.to(self.dtype), p.damping.posture_taper, 2)
            offset = self.offset[rows]
        if fused:
            fit = functools.partial(fit, sum_of=p.model.fused_loss or "distances")
            b, W = combining.fused(D, A, S, want, factor, fit, p.max_action, ridge, omega, posture, offset)
        else:
            b, W = combining.averaged(D, A, S, want, factor, fit, torch.ones(S.shape[:2], dtype=S.dtype),
                                      p.model.averaging or "per_point", p.max_action, ridge, omega, posture, offset)
        return b, dq.dqlc(D, W)

    # ---------------------------------------------------------------- observe

    def observe(self, obs: Tensor, applied: Tensor, active: Tensor) -> None:
        p: KMFParams = self.params
        rows = torch.nonzero(active).squeeze(-1)
        disp = dq.rel(self.before[rows], obs[rows])  # (R, n, 8)
        self.memory.store(rows, self.before[rows], disp, applied[rows])
        self.offset[rows] += applied[rows].to(self.offset.device)
        # after a limit escape the posture damping holds the robot where it escaped to, not at its start
        self.offset[rows[self.escaping[rows]]] = 0.0
        ph = self.phase[rows]

        d = rows[ph == Phase.DISCOVERY]
        if len(d):
            d, j, _ = self.probe.observe(d, applied)
            self.S[d, :, j] = dq.dist(self.before[d], obs[d]) > self.disc_threshold  # (Rd, n) moved
            self.explore.left[d[self.probe.next[d] == self.m]] = self.explore_steps

        c = ph == Phase.CONTROL
        if c.any():
            cr = rows[c]
            if p.escape.distance is not None:
                cmd = self.cmd[cr]  # the escape's state lives with the commands, on the CPU
                dist = dq.dist(obs[cr], self.targets[cr]).amax(-1).to(cmd.device)
                self.escape.observe(cr, cut_short(cmd, applied[cr]), cmd, dist)
            err = dq.dist(self.pred[cr], disp[c]).amax(-1)
            if p.fit.ridge_min is not None:
                pred = self.pred[cr]  # the predicted displacements' own DQdist (from no motion)
                size = dq.safe_sqrt(dq.rel_dist_sq(dq.qnormalize(pred[..., :4]), dq.translation(pred))).amax(-1)
                self.ridge[cr] = adapted_ridge(self.ridge[cr], err / size.clamp(min=1e-12), p.fit)
            bad = cr[err > p.explore.reexplore_threshold]
            self.explore.left[bad] = p.explore.reexplore_steps
            self.first.missed(bad)  # a positions-first phase stalls only where the model predicts
        self.before = torch.where(active.view(-1, 1, 1), obs, self.before)

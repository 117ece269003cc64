"""``screws``: a model-learning planner. It identifies the robot's product of exponentials
from one move of each actuator, plans on it with inverse kinematics, and hands an episode
to ``kmf`` (the paper's local models) where the model fails.

1. **Moves**: each actuator moves once by ``delta``, one after another (and the other way
   where a joint limit stops it: :mod:`~kmfbench.controllers.probing`). Each point's screw
   displacement per move (:mod:`~kmfbench.controllers.poe`) and which points moved (S).
2. **The chain's order**, which the moves do not give (every order reproduces their poses):
   an actuator that moves more points is nearer the base; among actuators that move the
   same points, two hypotheses, as listed and reversed. Each hypothesis is a model; every
   step's observed poses score both (their relative miss, summed), and the controller plans
   on the one that has predicted best so far (of equal scores, the listed order), anew
   where that changes. Where even the best mispredicts a step by more than ``SEARCH_MISS``,
   a local search reorders one run of its order whose actuators move the same points (in
   every order where the run is short, else by swaps of two neighbours), taking the change
   that best predicts the last ``HISTORY`` steps, up to ``SEARCH_PASSES`` changes a step;
   an order that predicts them better (``SEARCH_GAIN``) becomes the rival, which then plans.
   So a chain listed in any order is found from a few of its own steps.
3. **Plan**: inverse kinematics on the model (the oracle's Levenberg-Marquardt, point by
   point along the chain, from the current joints, else from random ones drawn from the
   episode's own stream), then the straight line in joint space to the solution, at most
   ``max_action`` per actuator and step. A step that a joint limit cuts teaches the limit and
   plans anew within the limits met. Arrived short of the target (or with ``plan: false``):
   damped least squares on the model's Jacobian.
4. **A robot that is not its model**: where the model mispredicts a step by more than
   ``MODEL_MISS`` (relative, worst point) or the distance stalls for 4 steps away from any
   limit (a plan that finds no solution on the model leaves least squares, which may), the
   moves are made again from there (``reidentify`` times); where
   that happens again, ``kmf`` takes the episode over for the rest of it, with every
   observation made so far. So the fallback comes at most ``(reidentify + 1) (m + 1) + 4``
   steps after the model first fails, plus the steps a stall takes to show.

It assumes what a chain of lower pairs gives: every actuator a revolute or prismatic joint,
one actuator per joint, poses tracked without much noise. A coupling (mimic joints), a
continuum robot or tracking noise breaks the model, and ``kmf`` carries the episode.
"""

from __future__ import annotations

import itertools
import math

import torch

from kmfbench import dq
from kmfbench.controllers import planner, poe
from kmfbench.controllers.base import Context, Controller, Phase, PositionsFirst, action_scale
from kmfbench.controllers.dls import dls_step, stacked_error, without_rotations
from kmfbench.controllers.escape import Stall, cut_short
from kmfbench.controllers.kmf import KMF
from kmfbench.controllers.kmf_params import DISCOVERY_THRESHOLD, KMF_PRESET
from kmfbench.controllers.params import LeastSquaresServo, ScrewsParams
from kmfbench.controllers.probing import Probing

Tensor = torch.Tensor

PLAN_ITERATIONS = 30  #: Levenberg-Marquardt iterations per stage of the plan (as the oracle's)
PLAN_TOLERANCE = 0.01  #: DQdist at every point within which a plan counts as solved (a model from
#: poses fits a multi-point target only so far)
RESTARTS = 8  #: random starts of the inverse kinematics where the current joints lead to no solution
MODEL_MISS = 0.3  #: relative miss of a step's prediction (worst point) that calls for new moves
SERVO_DAMPING = LeastSquaresServo.model_fields["damping"].default  #: of the least squares on the model's Jacobian
POSITIONS_FIRST = 0.2  #: positions first (m) for those least-squares steps, as kmf's
HYPOTHESES = 2  #: the chain's orders held: the best so far and its rival (at first: as listed and reversed)
HISTORY = 8  #: control steps kept to score an order of the chain on (the latest)
SEARCH_MISS = 0.02  #: relative miss of the best order's prediction (worst point) that starts a search
SEARCH_PASSES = 3  #: changes of the chain's order tried in a row, per step (each reorders one run of it)
SEARCH_GAIN = 0.8  #: a change is taken where its summed miss over the history is below this fraction of the
#: order's before it
PERMUTED = 4  #: a run of at most this many actuators that move the same points is tried in every order;
#: a longer one by swaps of two neighbours


def chain_orders(S: Tensor) -> Tensor:
    """(R, HYPOTHESES, m) the chain's orders from the base that S (R, n, m) allows: by the
    points each actuator moves, most first; of equals, as listed, then reversed."""
    R, _, m = S.shape
    count = S.sum(1).long()  # (R, m)
    idx = torch.arange(m).expand(R, m)
    listed = (-count * m + idx).argsort(-1)
    reversed_ = (-count * m + (m - 1 - idx)).argsort(-1)
    return torch.stack((listed, reversed_), 1)


def relative_miss(before: Tensor, after: Tensor, at: Tensor, to: Tensor) -> Tensor:
    """How far a model's prediction of a step misses, relative to the step: the poses
    ``before`` moved by the model's displacement from joints ``at`` to ``to`` (its poses
    there), against the poses observed ``after``; the worst point's DQdist over the worst
    point's motion."""
    pred = dq.mul(before, dq.mul(dq.conj(at), to))
    return dq.dist(pred, after).amax(-1) / dq.dist(before, after).amax(-1).clamp(min=1e-12)


def reorderings(order: Tensor, count: Tensor) -> Tensor:
    """(C, m) the orders that differ from ``order`` (m,) in one run of actuators whose
    ``count`` (m,) of points moved (along the chain) is the same: every other order of a
    run of at most ``PERMUTED``, the swaps of two neighbours in a longer one."""
    out, m, a = [], len(order), 0
    while a < m:
        b = a + 1
        while b < m and count[b] == count[a]:
            b += 1
        if 1 < b - a <= PERMUTED:
            for perm in itertools.permutations(range(a, b)):
                if list(perm) != list(range(a, b)):
                    out.append(torch.cat((order[:a], order[list(perm)], order[b:])))
        elif b - a > PERMUTED:
            for i in range(a, b - 1):
                o = order.clone()
                o[i], o[i + 1] = order[i + 1], order[i]
                out.append(o)
        a = b
    return torch.stack(out) if out else order.new_zeros(0, m)


class Screws(Controller):
    """The screws planner (see the module docstring)."""

    Params = ScrewsParams

    def reset(self, obs: Tensor, targets: Tensor, ctx: Context) -> None:
        p: ScrewsParams = self.params
        B, n, _ = obs.shape
        m = ctx.n_actuators
        self.B, self.n, self.m, self.dtype, self.ctx = B, n, m, obs.dtype, ctx
        self.targets = targets
        self.kmf = KMF(KMF_PRESET)  # the fallback, which observes every step
        self.kmf.reset(obs, targets, ctx)
        self.local = torch.zeros(B, dtype=torch.bool)  # the episodes kmf has taken over
        self.probe = Probing(B, m, p.delta, obs.dtype)
        self.threshold = DISCOVERY_THRESHOLD * p.delta
        self.start = obs.clone()  # where the moves began: poses, and joints (q - q_0)
        self.origin = torch.zeros(B, m, dtype=obs.dtype)
        self.joints = torch.zeros(B, m, dtype=obs.dtype)  # q - q_0 from the increments made
        self.raw = dq.identity((B, n, m), obs.dtype)  # each move's observed screw displacements
        self.amounts = torch.zeros(B, m, dtype=obs.dtype)
        self.S = torch.zeros(B, n, m, dtype=torch.bool)
        self.orders = torch.arange(m).expand(B, HYPOTHESES, m).clone()
        self.screws = dq.identity((B, HYPOTHESES, n, m), obs.dtype)  # as at the start, per hypothesis
        self.score = torch.zeros(B, HYPOTHESES, dtype=obs.dtype)
        self.hyp = torch.zeros(B, dtype=torch.long)
        self.tested = torch.zeros(B, dtype=torch.bool)  # a step has scored the hypotheses
        self.tied = torch.zeros(B, dtype=torch.bool)  # some neighbours of the chain move the same points
        self.seen_x = torch.zeros(B, HISTORY, 2, m, dtype=obs.dtype)  # the last control steps: joints
        self.seen = dq.identity((B, HISTORY, 2, n), obs.dtype)  # and poses, before and after
        self.n_seen = torch.zeros(B, dtype=torch.long)
        self.lo = torch.full((B, m), -torch.inf, dtype=obs.dtype)  # the limits met (q - q_0)
        self.hi = torch.full((B, m), torch.inf, dtype=obs.dtype)
        self.goal = torch.full((B, m), torch.nan, dtype=obs.dtype)  # the plan's goal (q - q_0); nan: none yet
        self.planning = torch.full((B,), p.plan, dtype=torch.bool)
        self.reidentified = torch.zeros(B, dtype=torch.long)
        self.missed = torch.zeros(B, dtype=torch.bool)
        self.stall = Stall(B, obs.dtype)
        self.pressed = torch.zeros(B, dtype=torch.bool)  # the last control step was cut by a limit
        self.first = PositionsFirst(B, POSITIONS_FIRST, obs.device, 4, obs.dtype)
        self.before, self.cmd = obs, torch.zeros(B, m, dtype=obs.dtype)

    # -------------------------------------------------------------------- act

    def act(self, obs: Tensor, active: Tensor) -> tuple[Tensor, Tensor]:
        p: ScrewsParams = self.params
        stalled = ~self.planning & self.stall.stalled() & ~self.pressed
        suspect = ~self.local & ~self.probe.probing() & (stalled | self.missed) & active
        spent = suspect & (self.reidentified >= p.reidentify)
        if spent.any():  # kmf goes on, with what the moves found
            rows = torch.nonzero(spent).squeeze(-1)
            self.local[rows] = True
            self.kmf.adopt(rows, self.S[rows])
        rows = torch.nonzero(suspect & ~spent).squeeze(-1)
        if len(rows):
            self._moves_anew(rows, obs)
        discovering = self.probe.probing() & ~self.local
        cmd, phase = self.kmf.act(obs, active & self.local)
        cmd = torch.where(self.local.unsqueeze(-1), cmd, 0.0)
        phase = torch.where(self.local, phase, torch.where(discovering, int(Phase.DISCOVERY), int(Phase.CONTROL)))
        self.probe.command(cmd, torch.nonzero(discovering & active).squeeze(-1))
        rows = torch.nonzero(~discovering & ~self.local & active).squeeze(-1)
        if len(rows):
            cmd[rows] = self._control(obs[rows], rows)
        self.cmd, self.phase = cmd, torch.where(active, phase, -1)
        return cmd, phase

    def _moves_anew(self, rows: Tensor, obs: Tensor) -> None:
        self.probe.restart(rows)
        self.start[rows] = obs[rows]
        self.origin[rows] = self.joints[rows]
        self.raw[rows] = dq.identity((len(rows), self.n, self.m), self.dtype)
        self.amounts[rows] = 0.0
        self.goal[rows] = torch.nan
        self.planning[rows] = self.params.plan
        self.reidentified[rows] += 1
        self.missed[rows] = False
        self.stall.restart(rows)

    def _model(self, rows: Tensor, hyp: Tensor | None = None) -> poe.Model:
        """The rows' models under their current hypotheses (or ``hyp`` (R,)), in joints from
        where their moves began."""
        h = self.hyp[rows] if hyp is None else hyp
        o = self.origin[rows]
        return poe.Model(self.start[rows], self.screws[rows, h], self.amounts[rows], self.lo[rows] - o,
                         self.hi[rows] - o, self.orders[rows, h])

    def _plan(self, rows: Tensor) -> None:
        """The goals of the rows' plans: inverse kinematics on their models, point by point in
        the order of their own S, from their joints, else from random ones."""
        x = self.joints[rows] - self.origin[rows]
        goal, err = torch.empty_like(x), torch.empty(len(rows), dtype=x.dtype)
        patterns, which = torch.unique(self.S[rows].flatten(1), dim=0, return_inverse=True)
        for g in range(len(patterns)):  # the rows with the same S
            sel = torch.nonzero(which == g).squeeze(-1)
            S = patterns[g].view(self.n, self.m)
            model = self._model(rows[sel])
            q, d = planner.staged_ik(model, self.targets[rows[sel]], x[sel].unsqueeze(1), S, PLAN_ITERATIONS)
            goal[sel], err[sel] = q[:, 0], d[:, 0]
            # random restarts on a tested hypothesis only: an untested one takes a step on its
            # Jacobian first, whose prediction tests it, and plans again
            unsolved = d[:, 0] >= PLAN_TOLERANCE
            left = torch.nonzero(unsolved & self.tested[rows[sel]]).squeeze(-1)
            goal[sel[unsolved & ~self.tested[rows[sel]]]] = torch.nan
            if len(left):
                draws = torch.stack([torch.rand(RESTARTS, self.m, dtype=x.dtype, device="cpu",
                                                generator=self.ctx.generator(b, "screws-restarts"))
                                     for b in rows[sel[left]].tolist()])
                q, d = planner.staged_ik(self._model(rows[sel[left]]), self.targets[rows[sel[left]]],
                                         math.pi * (2 * draws - 1), S, PLAN_ITERATIONS)
                q, d = planner.nearest_solution(q, d, x[sel[left]], PLAN_TOLERANCE)
                take = d < err[sel[left]]
                goal[sel[left]] = torch.where(take.unsqueeze(-1), q, goal[sel[left]])
                err[sel[left]] = torch.where(take, d, err[sel[left]])
        self.goal[rows] = goal + self.origin[rows]
        self.planning[rows[(err >= PLAN_TOLERANCE) & self.tested[rows]]] = False  # no solution: least squares

    def _control(self, obs: Tensor, rows: Tensor) -> Tensor:
        """Actuations (R, m): along the plan, else damped least squares on the model's Jacobian."""
        p: ScrewsParams = self.params
        targets, far = self.first.targets(obs, self.targets[rows], rows)  # once per control step
        fresh = self.planning[rows] & torch.isnan(self.goal[rows]).any(-1)
        if fresh.any():
            self._plan(rows[fresh])
        b = torch.empty(len(rows), self.m, dtype=self.dtype)
        move = self.goal[rows] - self.joints[rows]
        self.planning[rows[move.abs().amax(-1) < 1e-12]] = False  # arrived
        along = self.planning[rows] & ~torch.isnan(move).any(-1)
        b[along] = move[along] * action_scale(move[along], p.max_action).unsqueeze(-1)
        s = ~along
        if s.any():
            x = (self.joints[rows[s]] - self.origin[rows[s]]).unsqueeze(1)
            J = self._model(rows[s]).jacobian_at(x)[:, 0].flatten(1, 2)
            J, e = without_rotations(J, stacked_error(obs[s], targets[s], p.step, p.interpolation),
                                     None if far is None else far[s])
            b[s] = dls_step(J, e, SERVO_DAMPING, p.max_action)
        return b

    # ---------------------------------------------------------------- observe

    def observe(self, obs: Tensor, applied: Tensor, active: Tensor) -> None:
        self.kmf.observe(obs, applied, active)
        rows = torch.nonzero(active & ~self.local).squeeze(-1)
        x_before = self.joints[rows] - self.origin[rows]
        self.joints[rows] += applied[rows]
        before, ph, cmd = self.before[rows], self.phase[rows], self.cmd[rows]
        cut = cut_short(cmd, applied[rows])
        x = self.joints[rows]  # the limits met: where an actuator stopped short of its increment
        self.hi[rows] = torch.where(cut & (cmd > 0), torch.minimum(self.hi[rows], x), self.hi[rows])
        self.lo[rows] = torch.where(cut & (cmd < 0), torch.maximum(self.lo[rows], x), self.lo[rows])
        self.goal[rows[cut.any(-1) & self.planning[rows]]] = torch.nan  # plan anew within them

        d, bd = rows[ph == Phase.DISCOVERY], before[ph == Phase.DISCOVERY]
        if len(d):
            j = self.probe.next[d]  # a retry at a limit turns the same joint: one screw
            self.raw[d, :, j] = dq.mul(self.raw[d, :, j], dq.mul(dq.conj(bd), obs[d]))
            self.amounts[d, j] += applied[d, j]
            done, j, _ = self.probe.observe(d, applied)
            moved = dq.dist(self.before[done], obs[done]) > self.threshold
            self.S[done, :, j] = moved
            self._hypotheses(done[self.probe.next[done] == self.m])

        c = ph == Phase.CONTROL
        if c.any():
            cr, xb = rows[c], x_before[c]
            self.pressed[cr] = cut[c].any(-1)
            self.stall.update(cr, dq.dist(obs[cr], self.targets[cr]).amax(-1))
            self.stall.restart(cr[self.planning[cr]])  # a stall counts from the plan's end
            self._score(cr, xb, applied[cr], obs[cr])
        self.before = torch.where(active.view(-1, 1, 1), obs, self.before)

    def _hypotheses(self, rows: Tensor) -> None:
        """The rows have made their moves: their models, one per order of the chain."""
        if not len(rows):
            return
        self.orders[rows] = chain_orders(self.S[rows])
        for h in range(HYPOTHESES):
            self.screws[rows, h] = poe.at_start(self.raw[rows], self.orders[rows, h])
        self.score[rows] = 0.0
        self.hyp[rows] = 0
        self.tested[rows] = (self.orders[rows, 0] == self.orders[rows, 1]).all(-1)  # one order: nothing to test
        count = self.S[rows].sum(1).gather(1, self.orders[rows, 0])  # points moved, along the chain
        self.tied[rows] = (count[:, 1:] == count[:, :-1]).any(-1)
        self.n_seen[rows] = 0

    def _score(self, rows: Tensor, xb: Tensor, applied: Tensor, obs: Tensor) -> None:
        """Each hypothesis' prediction of the step the rows made; the best so far plans."""
        span = torch.stack((xb, xb + applied), dim=1)
        slot = self.n_seen[rows] % HISTORY
        self.seen_x[rows, slot] = span
        self.seen[rows, slot] = torch.stack((self.before[rows], obs), dim=1)
        self.n_seen[rows] += 1
        misses = []
        for h in range(HYPOTHESES):
            at = self._model(rows, torch.full((len(rows),), h)).fk_at(span)
            misses.append(relative_miss(self.before[rows], obs, at[:, 0], at[:, 1]))
        miss = torch.stack(misses, -1)  # (R, H)
        self.score[rows] += miss
        self.tested[rows] = True
        best = self.score[rows].argmin(-1)  # of equal scores, the first (the listed order)
        far = torch.nonzero((miss.gather(1, best.unsqueeze(-1)).squeeze(-1) > SEARCH_MISS) & self.tied[rows])
        for i in far.squeeze(-1).tolist():
            found = self._search(int(rows[i]), int(best[i]))
            if found is not None:
                miss[i, 1 - best[i]] = found
                best[i] = self.score[rows[i]].argmin()
        changed = rows[best != self.hyp[rows]]
        self.hyp[rows] = best
        self.goal[changed] = torch.nan
        self.planning[changed] = self.params.plan
        self.missed[rows] = miss.gather(1, best.unsqueeze(-1)).squeeze(-1) > MODEL_MISS

    def _orders_miss(self, r: int, orders: Tensor) -> tuple[Tensor, Tensor]:
        """Episode r's models under the chain's ``orders`` (C, m): their relative misses of
        the steps kept, summed (C,), and of the latest step (C,)."""
        C, K = len(orders), min(int(self.n_seen[r]), HISTORY)
        o = self.origin[r]
        model = poe.Model(self.start[r].expand(C, -1, -1), poe.at_start(self.raw[r].expand(C, -1, -1, -1), orders),
                          self.amounts[r].expand(C, -1), (self.lo[r] - o).expand(C, -1),
                          (self.hi[r] - o).expand(C, -1), orders)
        at = model.fk_at(self.seen_x[r, :K].reshape(1, 2 * K, self.m).expand(C, -1, -1)).unflatten(1, (K, 2))
        miss = relative_miss(self.seen[r, :K, 0], self.seen[r, :K, 1], at[:, :, 0], at[:, :, 1])  # (C, K)
        return miss.sum(-1), miss[:, (int(self.n_seen[r]) - 1) % HISTORY]

    def _search(self, r: int, h: int) -> Tensor | None:
        """Reorderings of runs of episode r's best order ``h`` whose actuators move the same
        points, the best each pass (of equal misses, the first tried: runs from the base, in
        :func:`itertools.permutations`' order); an order that predicts the steps kept better
        becomes the rival hypothesis, both scored anew over those steps. Its miss of the
        latest step, or None where none is found."""
        count = self.S[r].sum(0)
        order = self.orders[r, h]
        start, _ = self._orders_miss(r, order.unsqueeze(0))
        best, last = start, None
        for _ in range(SEARCH_PASSES):
            changed = reorderings(order, count[order])
            if not len(changed):
                break
            total, latest = self._orders_miss(r, changed)
            k = int(total.argmin())
            if not bool(total[k] < SEARCH_GAIN * best):
                break
            order, best, last = changed[k], total[k:k + 1], latest[k]
        if last is None:
            return None
        self.orders[r, 1 - h] = order
        self.screws[r, 1 - h] = poe.at_start(self.raw[r:r + 1], order.unsqueeze(0))[0]
        self.score[r, h], self.score[r, 1 - h] = start[0], best[0]
        return last

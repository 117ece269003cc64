"""``oracle``: inverse kinematics with the true model, then bounded steps in joint space.

The model-based reference that does not fail where a solution exists. At the start of an
episode it solves inverse kinematics for all control points at once: damped
Levenberg-Marquardt on the stacked world-frame errors (translation in m, rotation vector
in rad: the balance of DQdist) of the model's FK, projected onto the joint limits, from
the start configuration, and from ``restarts`` configurations drawn from the episode's own
seeded stream (uniform within the limits, or in +-pi where a joint has none) where the
start leads to no solution. Several points are fitted one after another along the chain
(the point moved by the fewest actuators first, then it and the next, ...): the targets
of a multi-point task fix the proximal joints first. Of the random candidates that reach
within ``tolerance`` (DQdist, every point), it takes the one nearest the start (the
largest joint move smallest: the fewest steps; of equals, the earliest); if none does,
the one with the smallest error. It then moves along
the straight line in joint space to that solution, at most ``max_action`` per joint per
step. Arrived (every joint within :data:`ARRIVED` of the solution) and not within sigma (a
tracking error, a model unlike the robot), it steps as the damped-least-squares servo does.

Its step count is the floor the other controllers are compared against: with the robot's
model, a target is reached in ``ceil(max_j |q*_j - q0_j| / max_action)`` steps.
"""

from __future__ import annotations

import math

import torch

from kmfbench import dq
from kmfbench.controllers.base import Context, Controller, Phase, action_scale
from kmfbench.controllers.dls import dls_step, stacked_error
from kmfbench.controllers.params import PlannerParams

Tensor = torch.Tensor

#: the joint move (rad, or m) within which the planner counts itself arrived at its solution: a
#: kinematic world's joints land on it exactly, joints on soft servos settle 1e-5 to 1e-4 rad
#: from their setpoints (the physics world) and would never arrive at a tighter test
ARRIVED = 1e-3


def solve_ik(model, targets: Tensor, q0: Tensor, iterations: int, points: Tensor | None = None
             ) -> tuple[Tensor, Tensor]:
    """Projected Levenberg-Marquardt from R starts: targets (B, n, 8), q0 (B, R, m) ->
    solutions (B, R, m) and each one's largest DQdist over the ``points`` (n,) bool
    (default all) that it fits (B, R)."""
    lo, hi = model.limits()
    q = torch.maximum(torch.minimum(q0, hi), lo)
    B, R, m = q.shape
    n = targets.shape[1]
    tgt = targets.unsqueeze(1).expand(B, R, n, 8)
    use = torch.ones(n, dtype=torch.bool) if points is None else points
    rows = use.repeat_interleave(6).to(q.dtype)  # (6n,) the rows of the fitted points

    def error(q: Tensor) -> tuple[Tensor, Tensor]:
        pose = model.fk_at(q)
        d = torch.where(use, dq.dist(pose, tgt), 0.0).amax(-1)
        return dq.twist(pose, tgt).flatten(2) * rows, d  # (B, R, 6n), (B, R)

    e, d = error(q)
    cost = (e * e).sum(-1)
    lam = torch.full((B, R), 1e-2, dtype=q.dtype)
    eye = torch.eye(m, dtype=q.dtype)
    for _ in range(iterations):
        J = model.jacobian_at(q).flatten(2, 3) * rows.view(-1, 1)  # (B, R, 6n, m)
        JtJ = (J.unsqueeze(-1) * J.unsqueeze(-2)).sum(-3)  # elementwise: no kernel chosen by the batch size
        g = (J * e.unsqueeze(-1)).sum(-2)
        damp = lam.view(B, R, 1, 1) * (JtJ.diagonal(dim1=-2, dim2=-1).unsqueeze(-1) * eye + 1e-6 * eye)
        step = torch.linalg.solve(JtJ + damp, g.unsqueeze(-1)).squeeze(-1)
        trial = torch.maximum(torch.minimum(q + step, hi), lo)
        e_t, d_t = error(trial)
        cost_t = (e_t * e_t).sum(-1)
        better = cost_t < cost
        q = torch.where(better.unsqueeze(-1), trial, q)
        e = torch.where(better.unsqueeze(-1), e_t, e)
        d = torch.where(better, d_t, d)
        cost = torch.where(better, cost_t, cost)
        lam = torch.where(better, lam / 3, lam * 4).clamp(1e-9, 1e9)
    return q, d


def staged_ik(model, targets: Tensor, q0: Tensor, structure: Tensor, iterations: int) -> tuple[Tensor, Tensor]:
    """Inverse kinematics point by point along the chain: the point moved by the fewest
    actuators first (of equals, the one listed first), then it and the next, and so on,
    each stage from the last one's solution; ``structure`` (n, m) which actuator moves
    which point. Shapes as :func:`solve_ik`."""
    order = sorted(range(structure.shape[0]), key=lambda i: (int(structure[i].sum()), i))
    use = torch.zeros(structure.shape[0], dtype=torch.bool)
    q = q0
    for i in order:
        use = use.clone()
        use[i] = True
        q, d = solve_ik(model, targets, q, iterations, use)
    return q, d


def nearest_solution(q: Tensor, d: Tensor, q_from: Tensor, tolerance: float) -> tuple[Tensor, Tensor]:
    """Of the candidates q (B, R, m) with errors d (B, R), the one each episode takes (B, m),
    with its error (B,): of those within ``tolerance``, the one with the smallest largest
    joint move from ``q_from`` (B, m) (the fewest steps; of equals, the first), else the one
    with the smallest error."""
    solved = d < tolerance
    reach = (q - q_from.unsqueeze(1)).abs().amax(-1)
    best = torch.where(solved.any(-1), torch.where(solved, reach, math.inf).argmin(-1), d.argmin(-1))
    i = torch.arange(q.shape[0])
    return q[i, best], d[i, best]


class Planner(Controller):
    Params = PlannerParams
    needs_model = True

    def reset(self, obs: Tensor, targets: Tensor, ctx: Context) -> None:
        p: PlannerParams = self.params
        if ctx.model is None:
            raise ValueError("the oracle needs the model")
        self.model, self.targets = ctx.model, targets
        q_start = self.model.joints()  # (B, m)
        S = ctx.structure.cpu()
        q, d = staged_ik(self.model, targets, q_start.unsqueeze(1), S, p.iterations)
        goal, err = q[:, 0], d[:, 0]
        rows = torch.nonzero(err >= p.tolerance).squeeze(-1)
        if len(rows) and p.restarts:  # the start led nowhere: random starts from the episode's own stream
            lo, hi = self.model.limits()
            lo = torch.where(torch.isfinite(lo), lo, -math.pi)
            hi = torch.where(torch.isfinite(hi), hi, math.pi)
            draws = torch.stack([torch.rand(p.restarts, ctx.n_actuators, dtype=obs.dtype, device="cpu",
                                            generator=ctx.generator(b, "planner-restarts"))
                                 for b in rows.tolist()]).to(obs.device)
            sub = _Rows(self.model, rows)
            q, d = staged_ik(sub, targets[rows], lo + (hi - lo) * draws, S, p.iterations)
            q_best, d_best = nearest_solution(q, d, q_start[rows], p.tolerance)
            take = d_best < err[rows]
            goal[rows] = torch.where(take.unsqueeze(-1), q_best, goal[rows])
            err[rows] = torch.where(take, d_best, err[rows])
        self.goal, self.ik_error = goal, err
        self.servoing = torch.zeros(obs.shape[0], dtype=torch.bool, device=obs.device)

    def act(self, obs: Tensor, active: Tensor) -> tuple[Tensor, Tensor]:
        p: PlannerParams = self.params
        move = self.goal - self.model.joints()
        cmd = move * action_scale(move, p.max_action).unsqueeze(-1)  # the straight line, bounded
        arrived = move.abs().amax(-1) < ARRIVED
        if p.latch:  # once arrived, servo from there on
            self.servoing |= arrived & active
            arrived = self.servoing
        if (arrived & active).any():  # at the solution and not within sigma: servo
            rows = torch.nonzero(arrived & active).squeeze(-1)
            J = self.model.jacobian()[rows].flatten(1, 2)
            e = stacked_error(obs[rows], self.targets[rows], p.step)
            cmd[rows] = dls_step(J, e, p.damping, p.max_action)
        return cmd, torch.full((obs.shape[0],), int(Phase.CONTROL), dtype=torch.long)

    def observe(self, obs: Tensor, applied: Tensor, active: Tensor) -> None:
        pass


class _Rows:
    """The model access of some episodes (``rows``) only."""

    def __init__(self, model, rows: Tensor):
        self.model, self.rows = model, rows

    def limits(self) -> tuple[Tensor, Tensor]:
        return self.model.limits()

    def _expand(self, q: Tensor) -> Tensor:
        B = self.model.joints().shape[0]
        full = self.model.joints().unsqueeze(1).expand(B, q.shape[1], -1).clone()
        full[self.rows] = q
        return full

    def fk_at(self, q: Tensor) -> Tensor:
        return self.model.fk_at(self._expand(q))[self.rows]

    def jacobian_at(self, q: Tensor) -> Tensor:
        return self.model.jacobian_at(self._expand(q))[self.rows]

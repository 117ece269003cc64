"""L-BFGS for many small independent problems at once, one history per problem.

KMF solves one small DQreg problem (k weights) per episode and step; a batch of episodes
is a batch of independent problems. ``torch.optim.LBFGS`` minimises one function of one
parameter vector, so handed the batch it must minimise the sum of the P losses as one
problem of P*k variables: one line search (one step length for all), one curvature
history whose inner products mix the problems, one stopping test. Every problem's iterates
then depend on the others: add, remove or change one problem of the batch and the answers
of all the others change (``benchmarks/bench_lbfgs.py`` measures by how much). An episode's
result would depend on the episodes it happens to run beside.

:func:`minimize` runs the two-loop recursion (Nocedal and Wright, Algorithm 7.4) with a
separate history, initial inverse Hessian (the preconditioner ``h0``: in DQreg the inverse
Hessian of the linearised problem), step length (backtracking Armijo line search) and
convergence mask for each problem, all as batched tensor operations. Because the gradient
of a sum of independent losses is the stack of their gradients, one backward pass serves
all problems. The reasons for it are two:

- independence from the batch's composition: a problem's iterates depend only on its own
  loss, so a batch gives each problem the answer it gets alone, up to floating point
  (tested against ``torch.optim.LBFGS`` on each problem alone and batch against
  one-by-one);
- speed: one batched evaluation per trial step for all P problems, no slower than
  ``torch.optim.LBFGS`` on the summed loss (with or without the same preconditioner) at
  the same iteration budget and tolerance, and about the batch size faster than
  ``torch.optim.LBFGS`` on each problem alone in a loop, the only way torch's optimiser
  gives independent answers.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import torch

Tensor = torch.Tensor


@dataclass
class Result:
    x: Tensor  #: (P, k) minimisers
    loss: Tensor  #: (P,) final losses
    iterations: Tensor  #: (P,) iterations each problem took
    converged: Tensor  #: (P,) bool, stopped by a tolerance rather than max_iter


def _loss_and_grad(fun: Callable[[Tensor], Tensor], x: Tensor) -> tuple[Tensor, Tensor]:
    with torch.enable_grad():
        x = x.detach().requires_grad_(True)
        f = fun(x)
        (g,) = torch.autograd.grad(f.sum(), x)
    return f.detach(), g.detach()


def _two_loop(g: Tensor, S: Tensor, Y: Tensor, rho: Tensor, h0: Tensor | None) -> Tensor:
    """``-H g`` for each problem. S, Y (P, m, k), rho (P, m): curvature pairs, oldest first;
    an empty slot has rho = 0 and contributes nothing. ``h0`` (P, k, k): the initial
    inverse Hessian, or None for the scaled identity ``gamma I``."""
    m = S.shape[1]
    q = g
    alpha = []
    for i in range(m - 1, -1, -1):  # newest first
        a = rho[:, i] * (S[:, i] * q).sum(-1)
        alpha.append(a)
        q = q - a.unsqueeze(-1) * Y[:, i]
    if h0 is not None:  # row by row, as elementwise products: no kernel choice by batch size
        z = (h0 * q.unsqueeze(-2)).sum(-1)
    else:  # gamma = s.y / y.y of the newest pair (1 where there is none)
        yy = (Y[:, -1] * Y[:, -1]).sum(-1)
        gamma = torch.where(rho[:, -1] > 0, (S[:, -1] * Y[:, -1]).sum(-1) / torch.where(yy > 0, yy, 1), 1)
        z = gamma.unsqueeze(-1) * q
    for i, a in zip(range(m), reversed(alpha)):
        b = rho[:, i] * (Y[:, i] * z).sum(-1)
        z = z + (a - b).unsqueeze(-1) * S[:, i]
    return -z


def minimize(fun: Callable[..., Tensor], x0: Tensor, *, max_iter: int = 50, history: int = 5,
             tol_grad: float = 1e-9, tol_change: float = 1e-14, max_backtracks: int = 30,
             c1: float = 1e-4, h0: Tensor | None = None, rowwise: bool = False) -> Result:
    """Minimise P independent smooth functions of k variables each.

    ``fun``: (P, k) -> (P,), the loss of each problem at its own point (must not couple
    rows); with ``rowwise``, ``fun(x, rows)`` is the loss of the problems ``rows`` (R,)
    long at the points x (R, k), and only the problems not yet stopped (or, in a line
    search, not yet satisfied) are evaluated. ``x0``: (P, k) starting points. ``h0``:
    (P, k, k) initial inverse Hessians (a preconditioner; the default is the usual scaled
    identity). A problem stops when its gradient's largest entry is below ``tol_grad``,
    when its loss or its step changes by less than ``tol_change``, when its line search
    fails, or after ``max_iter`` iterations.
    """
    P, k = x0.shape
    x = x0.detach().clone()

    def evaluate(xs: Tensor, rows: Tensor) -> Tensor:
        if rowwise:
            return fun(xs, rows)
        full = x.detach().clone()
        full[rows] = xs
        return fun(full)[rows]

    everything = torch.arange(P, device=x.device)
    f, g = _loss_and_grad(lambda v: evaluate(v, everything), x)
    S = torch.zeros(P, history, k, dtype=x.dtype, device=x.device)
    Y = torch.zeros_like(S)
    rho = torch.zeros(P, history, dtype=x.dtype, device=x.device)
    active = g.abs().amax(-1) > tol_grad
    converged = ~active
    iters = torch.zeros(P, dtype=torch.long, device=x.device)
    first = torch.ones(P, dtype=torch.bool, device=x.device)
    for _ in range(max_iter):
        rows = torch.nonzero(active).squeeze(-1)
        if not len(rows):
            break
        xa, fa, ga, Sa, Ya, ra = x[rows], f[rows], g[rows], S[rows], Y[rows], rho[rows]
        d = _two_loop(ga, Sa, Ya, ra, None if h0 is None else h0[rows])
        slope = (ga * d).sum(-1)
        bad = slope >= 0  # not a descent direction: restart from steepest descent
        d = torch.where(bad.unsqueeze(-1), -ga, d)
        slope = torch.where(bad, -(ga * ga).sum(-1), slope)
        # first step of a problem: as torch.optim.LBFGS, t = min(1, 1/|g|_1)
        t = torch.ones_like(fa)
        if h0 is None:
            t = torch.where(first[rows], (1.0 / ga.abs().sum(-1).clamp(min=1e-30)).clamp(max=1.0), t)
        # a step may not move further than max(1, |x|) (a trust region: stay in this basin)
        reach = torch.maximum(xa.norm(dim=-1), torch.ones_like(fa))
        t = torch.minimum(t, reach / d.norm(dim=-1).clamp(min=1e-300))
        pending = torch.ones_like(fa, dtype=torch.bool)
        x_new, f_new = xa.clone(), fa.clone()
        for _ in range(max_backtracks):
            p = torch.nonzero(pending).squeeze(-1)  # the line searches still going
            trial = xa[p] + t[p].unsqueeze(-1) * d[p]
            with torch.no_grad():
                f_trial = evaluate(trial, rows[p])
            ok = torch.isfinite(f_trial) & (f_trial <= fa[p] + c1 * t[p] * slope[p])
            x_new[p[ok]] = trial[ok]
            f_new[p[ok]] = f_trial[ok]
            pending[p[ok]] = False
            if not pending.any():
                break
            t = torch.where(pending, 0.5 * t, t)
        failed = pending  # no sufficient decrease found: stop where we are
        m_ = torch.nonzero(~failed).squeeze(-1)  # the problems that moved
        g_new = ga.clone()
        if len(m_):
            rm = rows[m_]
            fm, gm = _loss_and_grad(lambda v, rm=rm: evaluate(v, rm), x_new[m_])
            f_new[m_], g_new[m_] = fm, gm
        moved = ~failed  # (a failed problem keeps its f and g: f_new and g_new start as them)
        s = torch.where(moved.unsqueeze(-1), x_new - xa, torch.zeros_like(xa))
        y = g_new - ga
        sy = (s * y).sum(-1)
        store = moved & (sy > 1e-12 * (y * y).sum(-1).clamp(min=1e-300))
        keep = store.view(-1, 1, 1)
        S[rows] = torch.where(keep, torch.cat((Sa[:, 1:], s.unsqueeze(1)), dim=1), Sa)
        Y[rows] = torch.where(keep, torch.cat((Ya[:, 1:], y.unsqueeze(1)), dim=1), Ya)
        r_new = torch.where(store, 1.0 / torch.where(store, sy, 1), 0)
        rho[rows] = torch.where(store.view(-1, 1), torch.cat((ra[:, 1:], r_new.unsqueeze(1)), dim=1), ra)
        iters[rows] += 1
        small = ((fa - f_new).abs() <= tol_change) | (s.abs().amax(-1) <= tol_change) \
            | (g_new.abs().amax(-1) <= tol_grad)
        x[rows] = torch.where(moved.unsqueeze(-1), x_new, xa)
        f[rows], g[rows] = f_new, g_new
        first[rows] = first[rows] & ~moved
        converged[rows] = converged[rows] | (small & ~failed)
        active[rows] = ~small & ~failed
    return Result(x=x, loss=f, iterations=iters, converged=converged)

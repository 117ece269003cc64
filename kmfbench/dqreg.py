"""DQreg (eqs. 13 to 16, 25 and 29): the weights of a dual-quaternion linear combination.

A problem has n >= 1 control points; point i has k observed displacements ``D[i]`` (k, 8)
and a desired displacement ``g[i]`` (8,). The weights ``w`` (k,) are shared by the points
of one problem and minimise

- one point (eq. 25): ``DQdist(g, DQLC(D, w))^2``: the square has the same minimiser as
  the distance and is smooth where the fit is exact;
- several points, ``fused`` (eq. 29): ``sum_i DQdist(g_i, DQLC(D_i, w))``, the paper's sum
  of distances (``sum_of="squares"`` sums squares instead),

plus ``lambda * |w|^2`` (in :func:`solve`, ``lambda = ridge * s`` with ``s`` the mean squared
size of the k observed displacements, so that ``ridge`` is free of units and of the
primitives' size). The start is the least-squares solution ``w_lin`` of the linearised
problem (rotation vectors and translations combine linearly for small displacements: the
first order of DQLC), refined by L-BFGS on the exact loss. ``proximal`` (mu) adds
``mu * s * |w - w_lin|^2``: the exact optimum also fits the second-order cross terms of
DQLC's ordered product, which come from the order of the neighbours and not from the
robot; the proximal term keeps the refinement near the first-order answer, where the
local linear model holds (``mu = 0``: the plain DQreg of the paper). ``action_damping``
(mu_b), given the neighbours' primitives ``A`` (k, m), adds ``mu_b * (s / s_a) * |A^T w|^2``
(``s_a`` the mean squared size of the k primitives): the size of the actuation ``b = A^T w``
that the weights give, the damping of a damped-least-squares Jacobian controller. Where the
k displacements are exactly linear in their primitives (``D_j = J a_j`` to first order) and
k = m, the linearised solution's actuation is the damped least squares of J with damping
``mu_b * s / s_a``. ``posture`` (mu_p), given the robot's offset ``dq`` (m,) from where it
started, adds ``mu_p * (s / s_a) * |A^T w + dq|^2``: the damping of where the actuation takes
the robot, measured from its start, in place of the actuation's size.
"""

from __future__ import annotations

from typing import Literal

import torch

from kmfbench import dq, lbfgs

Tensor = torch.Tensor


def _linear_parts(x: Tensor) -> Tensor:
    """(..., 8) displacements -> (..., 6): half rotation vector and half translation."""
    return 0.5 * torch.cat((dq.rotvec(x[..., :4]), dq.translation(x)), dim=-1)


def _per_weight(ridge: float | Tensor, P: int, k: int, dtype: torch.dtype) -> Tensor:
    """A ridge given as a number, (P,) or (P, k), as (P, k)."""
    r = torch.as_tensor(ridge, dtype=dtype)
    return (r.unsqueeze(-1) if r.ndim == 1 else r).expand(P, k)


def displacement_scale(D: Tensor) -> Tensor:
    """(P,) mean over the k observations of the squared size of their linearised
    displacements (summed over the n points): about the mean DQdist^2 they moved."""
    return (_linear_parts(D) ** 2).sum(-1).sum(1).mean(-1)


def linear_model(D: Tensor, g: Tensor, ridge: float | Tensor = 0.0, weights: Tensor | None = None,
                 proximal: Tensor | None = None, rotation_weight: Tensor | None = None,
                 penalty: Tensor | None = None, penalty_target: Tensor | None = None) -> tuple[Tensor, Tensor]:
    """The linearised problem ``min_w sum_i c_i |M_i w - y_i|^2 + ridge |w|^2 + |L w - t|^2``.

    D (P, n, k, 8), g (P, n, 8), point weights ``c`` (P, n) (default 1), ``ridge`` a number,
    (P,) or (P, k) (one penalty per weight), ``rotation_weight`` (P, n) the weight of each
    point's rotation rows (their squares: the weight of the rotation's part of DQdist^2),
    ``penalty`` L (P, r, k) or None, ``penalty_target`` t (P, r) (default 0).
    Returns its least-squares solution w (P, k) and the inverse of its Hessian
    (P, k, k), a preconditioner for the exact problem (with ``2 * proximal`` (P,) added to
    the Hessian's diagonal, the proximal term's).
    """
    P, n, k, _ = D.shape
    c = torch.ones(P, n, dtype=D.dtype) if weights is None else weights
    sc = c.sqrt().view(P, n, 1).expand(P, n, 6)
    if rotation_weight is not None:
        rot = rotation_weight.sqrt().unsqueeze(-1).expand(P, n, 3)
        sc = sc * torch.cat((rot, torch.ones(P, n, 3, dtype=D.dtype)), -1)
    M = (sc.unsqueeze(-1) * _linear_parts(D).transpose(-1, -2)).reshape(P, 6 * n, k)
    y = (sc * _linear_parts(g)).reshape(P, 6 * n, 1)
    ridge = _per_weight(ridge, P, k, D.dtype)
    if (ridge > 0).any():
        M = torch.cat((M, torch.diag_embed(ridge.sqrt())), dim=1)
        y = torch.cat((y, torch.zeros(P, k, 1, dtype=D.dtype)), dim=1)
    if penalty is not None:
        M = torch.cat((M, penalty), dim=1)
        t = torch.zeros(P, penalty.shape[1], dtype=D.dtype) if penalty_target is None else penalty_target
        y = torch.cat((y, t.unsqueeze(-1)), dim=1)
    w = torch.linalg.lstsq(M, y, driver="gelsd").solution.squeeze(-1)
    H = 2.0 * M.transpose(-1, -2) @ M
    if proximal is not None:
        H = H + 2.0 * proximal.view(P, 1, 1) * torch.eye(k, dtype=D.dtype)
    scale = H.diagonal(dim1=-2, dim2=-1).mean(-1).clamp(min=1e-300).view(P, 1, 1)
    h0 = torch.linalg.inv(H + 1e-9 * scale * torch.eye(k, dtype=D.dtype))
    return w, h0


class Problem:
    """P DQreg problems with their constants precomputed: D (P, n, k, 8), g (P, n, 8).

    ``loss(w)`` evaluates the same function as :func:`loss` with fewer tensor operations:
    the half angles and axes of the observed rotations and the conjugate desired rotation
    are computed once, so that an evaluation is ``k`` quaternion powers, ``k`` products
    and the distance.
    """

    def __init__(self, D: Tensor, g: Tensor, ridge: float | Tensor = 0.0, sum_of: str = "distances",
                 proximal: Tensor | None = None, center: Tensor | None = None,
                 rotation_weight: Tensor | None = None, penalty: Tensor | None = None,
                 penalty_target: Tensor | None = None):
        t, r = dq.to_pose(D)
        r = dq.qcanon(dq.qnormalize(r))
        vn = dq.safe_norm(r[..., 1:])
        self.phi = torch.atan2(vn, r[..., 0])  # (P, n, k) half angles
        self.axis = r[..., 1:] / torch.where(vn > 0, vn, 1).unsqueeze(-1)
        self.t = t  # (P, n, k, 3)
        self.g_conj = dq.qconj(dq.qnormalize(g[..., :4]))
        self.g_t = dq.translation(g)
        self.ridge = _per_weight(ridge, D.shape[0], D.shape[2], D.dtype)
        self.squares = D.shape[1] == 1 or sum_of == "squares"
        self.proximal, self.center = proximal, center  # (P,), (P, k): mu * s * |w - center|^2
        self.rotation_weight = rotation_weight  # (P, n) or None
        self.penalty, self.penalty_target = penalty, penalty_target  # (P, r, k), (P, r) or None: |L w - t|^2

    def _take(self, name: str, rows: Tensor | None) -> Tensor | None:
        v = getattr(self, name)
        return v if rows is None or v is None else v[rows]

    def fit(self, w: Tensor, rows: Tensor | None = None) -> tuple[Tensor, Tensor]:
        """Rotation (R, n, 4) and translation (R, n, 3) of DQLC at weights w (R, k) of the
        problems ``rows`` (R,) long (default: all P)."""
        a = w.unsqueeze(1) * self._take("phi", rows)
        rw = torch.cat((torch.cos(a).unsqueeze(-1), torch.sin(a).unsqueeze(-1) * self._take("axis", rows)), dim=-1)
        return dq.qprod(rw), (w.unsqueeze(1).unsqueeze(-1) * self._take("t", rows)).sum(-2)

    def point_dist_sq(self, w: Tensor, rows: Tensor | None = None) -> Tensor:
        """(R, n) squared distance of each point's fit to its desired displacement."""
        r, t = self.fit(w, rows)
        return dq.rel_dist_sq(dq.qmul(self._take("g_conj", rows), r), t - self._take("g_t", rows),
                              self._take("rotation_weight", rows))

    def point_dist(self, w: Tensor, rows: Tensor | None = None) -> Tensor:
        return self.point_dist_sq(w, rows).sqrt()

    def loss(self, w: Tensor, rows: Tensor | None = None) -> Tensor:
        """(R,) the loss of the problems ``rows`` (default: all) at their weights w (R, k)."""
        sq = self.point_dist_sq(w, rows)
        if self.squares:
            out = sq.sum(-1)
        else:
            out = dq.safe_sqrt(sq).sum(-1)
        out = out + (self._take("ridge", rows) * w * w).sum(-1)
        if self.proximal is not None:
            out = out + self._take("proximal", rows) * ((w - self._take("center", rows)) ** 2).sum(-1)
        if self.penalty is not None:
            res = self._take("penalty", rows) @ w.unsqueeze(-1)
            if self.penalty_target is not None:
                res = res - self._take("penalty_target", rows).unsqueeze(-1)
            out = out + (res ** 2).sum((-2, -1))
        return out


def loss(w: Tensor, D: Tensor, g: Tensor, ridge: float | Tensor = 0.0,
         sum_of: Literal["distances", "squares"] = "distances", rotation_weight: Tensor | None = None) -> Tensor:
    """The DQreg loss of each problem, from the definitions (eqs. 12, 16, 25, 29):
    w (P, k), D (P, n, k, 8), g (P, n, 8) -> (P,); ``rotation_weight`` (P, n) as in :func:`solve`."""
    fit = dq.dqlc(D, w.unsqueeze(1).expand(-1, D.shape[1], -1))
    sq = dq.dist_sq(g, fit, rotation_weight)  # (P, n)
    if D.shape[1] == 1 or sum_of == "squares":
        out = sq.sum(-1)
    else:
        out = dq.safe_sqrt(sq).sum(-1)
    return out + (_per_weight(ridge, *w.shape, w.dtype) * w * w).sum(-1)


def _actuation_terms(D: Tensor, scale: Tensor, primitives: Tensor | None, action_damping: float,
                     posture: float | Tensor, offset: Tensor | None) -> tuple[Tensor | None, Tensor | None]:
    """The rows L (P, r, k) and targets t (P, r) of the terms ``|L w - t|^2`` on the actuation
    ``b = A^T w``: the action damping ``mu_b c |b|^2`` and the posture damping
    ``mu_p c |b + dq|^2``, ``c = s / s_a`` (None, None: neither)."""
    posture = torch.as_tensor(posture, dtype=D.dtype)
    use_posture = offset is not None and bool((posture != 0).any())
    if not action_damping and not use_posture:
        return None, None
    if primitives is None:
        raise ValueError("action_damping and posture need the primitives")
    s_a = (primitives * primitives).sum(-1).mean(-1)  # (P,)
    At = primitives.transpose(-1, -2)  # (P, m, k)

    def root(mu: float | Tensor) -> Tensor:  # (P,) sqrt(mu * s / s_a)
        return torch.where(s_a > 0, mu * scale / torch.where(s_a > 0, s_a, 1.0), 0.0).sqrt()

    damping = root(action_damping).view(-1, 1, 1) * At if action_damping else None
    if not use_posture:
        return damping, None
    r = root(posture).view(-1, 1)
    rows, target = r.unsqueeze(-1) * At, -r * offset
    if damping is None:
        return rows, target
    return torch.cat((damping, rows), 1), torch.cat((torch.zeros(At.shape[:2], dtype=D.dtype), target), 1)


def solve(D: Tensor, g: Tensor, *, ridge: float | Tensor = 0.0, ridge_factor: Tensor | None = None,
          sum_of: str = "distances", proximal: float = 0.0, rotation_weight: Tensor | None = None,
          init: Literal["linear", "zeros"] = "linear", solver: Literal["batched", "torch"] = "batched",
          max_iter: int = 50, tol: float = 1e-12, primitives: Tensor | None = None,
          action_damping: float = 0.0, posture: float | Tensor = 0.0, offset: Tensor | None = None) -> Tensor:
    """The DQreg weights of P independent problems: D (P, n, k, 8), g (P, n, 8) -> w (P, k).

    ``ridge`` (a number or (P,)) is relative: the penalty is ``ridge * displacement_scale(D) * sum_j f_j w_j^2``
    with ``f = ridge_factor`` (P, k) (default 1): a larger factor makes an observation
    costlier to use (a kernel on its distance gives locally weighted regression).
    ``max_iter = 0`` returns the least-squares solution of the linearised problem.
    ``proximal`` (mu): the term ``mu * displacement_scale(D) * |w - w_lin|^2`` (see above).
    ``rotation_weight`` (P, n): each point's DQdist^2 counts its rotation's part times this
    (default 1; 0 fits the translations alone).
    ``action_damping`` (mu_b) with ``primitives`` A (P, k, m): the term
    ``mu_b * (s / s_a) * |A^T w|^2`` (see above; s_a the mean of the k primitives' squared sizes).
    ``posture`` (mu_p, a number or (P,)) with ``primitives`` and ``offset`` dq (P, m): the term
    ``mu_p * (s / s_a) * |A^T w + dq|^2``.

    ``solver="batched"``: :func:`kmfbench.lbfgs.minimize`, one history and line search
    per problem. ``solver="torch"``: ``torch.optim.LBFGS`` (strong Wolfe line search) on
    each problem alone, in a Python loop: the reference, slower by about the batch size.
    """
    scale = displacement_scale(D)
    ridge = torch.as_tensor(ridge, dtype=D.dtype) * scale  # (P,)
    if ridge_factor is not None:
        ridge = ridge.unsqueeze(-1) * ridge_factor
    prox = proximal * scale if proximal else None
    pen, target = _actuation_terms(D, scale, primitives, action_damping, posture, offset)
    w_lin, h0 = linear_model(D, g, ridge, proximal=prox, rotation_weight=rotation_weight, penalty=pen,
                             penalty_target=target)
    w0 = w_lin if init == "linear" else torch.zeros_like(w_lin)
    if max_iter == 0:
        return w0
    problem = Problem(D, g, ridge, sum_of, proximal=prox, center=w_lin, rotation_weight=rotation_weight,
                      penalty=pen, penalty_target=target)
    if solver == "batched":
        if not problem.squares:  # sum of distances: weigh each point by 1 / (2 dist) at the start
            d = problem.point_dist(w0).clamp(min=1e-6)
            h0 = linear_model(D, g, ridge, weights=0.5 / d, proximal=prox, rotation_weight=rotation_weight,
                              penalty=pen, penalty_target=target)[1]
        return lbfgs.minimize(problem.loss, w0, max_iter=max_iter, tol_grad=tol, tol_change=tol * 1e-3,
                              h0=h0, rowwise=True).x
    if solver == "torch":
        out = []
        for p in range(D.shape[0]):
            w = w0[p:p + 1].clone().requires_grad_(True)
            opt = torch.optim.LBFGS([w], max_iter=max_iter, tolerance_grad=tol,
                                    tolerance_change=tol * 1e-3, history_size=10,
                                    line_search_fn="strong_wolfe")

            def closure(p=p, w=w, opt=opt):
                opt.zero_grad()
                omega = None if rotation_weight is None else rotation_weight[p:p + 1]
                f = loss(w, D[p:p + 1], g[p:p + 1], _per_weight(ridge, *w0.shape, D.dtype)[p:p + 1], sum_of,
                         omega).sum()
                if prox is not None:
                    f = f + prox[p] * ((w - w_lin[p:p + 1]) ** 2).sum()
                if pen is not None:
                    res = pen[p] @ w[0] if target is None else pen[p] @ w[0] - target[p]
                    f = f + (res ** 2).sum()
                f.backward()
                return f

            with torch.enable_grad():
                opt.step(closure)
            out.append(w.detach())
        return torch.cat(out)
    raise ValueError(f"unknown solver {solver!r} (batched or torch)")

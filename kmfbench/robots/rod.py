"""A continuum robot's backbone as an elastic rod that sags: the physics world's loaded plant.

The constant-curvature closed form (:mod:`kmfbench.robots.continuum`) is what the references
are handed; this is the plant the camera sees under ``world: physics``. The backbone is a
Kirchhoff rod (inextensible, unshearable), clamped at the base along +z, of bending
stiffness ``E I`` and torsional stiffness ``G J`` and linear density ``rho`` from the robot
file's ``backbone:`` (:class:`~kmfbench.robots.continuum_file.Backbone`). The tendons set its
*rest* curvature as in the closed form: segment k of bend vector ``(kx, ky)`` (the closed
form's ``theta (cos phi, sin phi)``) and length ``L_k`` has the rest curvature
``u0 = (-ky, kx, 0) / L_k`` in the body frame (the rotation rate about the body's x, y
and z per metre), so that with no load the rod is the closed form exactly. Gravity (a
vector in the base frame) acts on the rod's weight and on a point payload at the tip.

**Statics.** Each segment is cut into ``elements`` pieces of constant curvature ``u_e``
(3 numbers each); a piece's transform is the exponential of the twist ``(u_e, e3)`` over
its length (:func:`element_transforms`: a helical arc, exact). The rest shape minimises
the potential energy

    E(u) = sum_e  h_e / 2 (u_e - u0_e)^T diag(EI, EI, GJ) (u_e - u0_e)  -  sum_n m_n g . p_n

with the weight lumped at the ends of the pieces (half of each piece's mass to each end,
the payload at the tip). :func:`settle` finds the minimum by Newton's method on the
gradient, with its Hessian from autograd (``torch.func``), a Levenberg shift where the
Hessian is not positive definite (Cholesky), and a backtracking line search on the energy;
an episode has converged when its largest Newton step is below ``tol`` rad/m. It starts
from the previous rest shape shifted by the change of the rest curvature, so that a small
command costs two or three Newton steps.

**Checks** (``tests/test_rod.py``): with no gravity it is the closed form (to 1e-12 m); a
straight rod across gravity matches the Euler-Bernoulli cantilever ``w L^4 / 8 E I`` (own
weight) and ``P L^3 / 3 E I`` (tip load) at small deflection; a bent, loaded planar rod
matches an independent solver (SciPy's ``solve_bvp`` on the planar elastica) and the large
deflection of a tip-loaded cantilever tabulated by Bisshopp and Drucker (1945).

**Determinism.** Every operation is per episode (elementwise products, batched Cholesky
per matrix); a converged episode is left alone while the others iterate, and every
decision (the shift, the step length, convergence) is taken from the episode's own numbers.
So an episode's rest shape is the same alone and in any batch.
"""

from __future__ import annotations

import math

import torch

from kmfbench.robots.continuum import _series, _split, cos_c, sin_c

Tensor = torch.Tensor

_TSIN_C = [(-1) ** k / math.factorial(2 * k + 3) for k in range(6)]


def tsin_c(s: Tensor) -> Tensor:
    """``(t - sin t) / t^3`` with ``t = sqrt(s)``, smooth at ``s = 0``."""
    small, s_small, s_big = _split(s)
    t = torch.sqrt(s_big)
    return torch.where(small, _series(s_small, _TSIN_C), (t - torch.sin(t)) / (t * s_big))


# d/ds of (1 - cos t) / t^2 and of (t - sin t) / t^3 (s = t^2), as series below _SMALL
_DCOS_C = [(k + 1) * (-1) ** (k + 1) / math.factorial(2 * k + 4) for k in range(6)]
_DTSIN_C = [(k + 1) * (-1) ** (k + 1) / math.factorial(2 * k + 5) for k in range(6)]


def dcos_c(s: Tensor) -> Tensor:
    small, s_small, s_big = _split(s)
    t = torch.sqrt(s_big)
    return torch.where(small, _series(s_small, _DCOS_C),
                       (t * torch.sin(t) - 2.0 * (1.0 - torch.cos(t))) / (2.0 * s_big * s_big))


def dtsin_c(s: Tensor) -> Tensor:
    small, s_small, s_big = _split(s)
    t = torch.sqrt(s_big)
    return torch.where(small, _series(s_small, _DTSIN_C),
                       ((1.0 - torch.cos(t)) * t - 3.0 * (t - torch.sin(t))) / (2.0 * s_big * s_big * t))


def _skew(a: Tensor) -> Tensor:
    z = torch.zeros_like(a[..., 0])
    return torch.stack((torch.stack((z, -a[..., 2], a[..., 1]), -1), torch.stack((a[..., 2], z, -a[..., 0]), -1),
                        torch.stack((-a[..., 1], a[..., 0], z), -1)), -2)


def piece_derivatives(w: Tensor) -> tuple[Tensor, Tensor]:
    """Of a piece of rotation vector ``w`` (..., 3) (its curvature times its length): the
    rotation's left Jacobian ``J`` (..., 3, 3) (``dR R^T = [J dw]``) and the derivative
    (..., 3, 3) of ``J e3`` (the piece's end, per unit length) by ``w``."""
    wx, wy, wz = w.unbind(-1)
    s = wx * wx + wy * wy + wz * wz
    b, c, db, dc = cos_c(s), tsin_c(s), dcos_c(s), dtsin_c(s)
    I3 = torch.eye(3, dtype=w.dtype, device=w.device)
    W = _skew(w)
    J = I3 + b[..., None, None] * W + c[..., None, None] * (w[..., :, None] * w[..., None, :] - s[..., None, None] * I3)
    # J e3 = e3 + b (w x e3) + c (w w_z - s e3)
    wxe3 = torch.stack((wy, -wx, torch.zeros_like(wx)), -1)
    e3 = I3[2].expand_as(w)
    m = w * wz[..., None] - s[..., None] * e3
    dwxe3 = torch.tensor([[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 0.0]], dtype=w.dtype, device=w.device)
    # d m / d w_k = e_k w_z + w delta_kz - 2 w_k e3
    dm = wz[..., None, None] * I3 + w[..., :, None] * I3[2] - 2.0 * e3[..., :, None] * w[..., None, :]
    dP = (2.0 * db[..., None, None] * wxe3[..., :, None] * w[..., None, :] + b[..., None, None] * dwxe3
          + 2.0 * dc[..., None, None] * m[..., :, None] * w[..., None, :] + c[..., None, None] * dm)
    return J, dP


def element_transforms(u: Tensor, h: Tensor) -> Tensor:
    """Pieces of constant body-frame curvature ``u`` (..., N, 3) (rad/m) and lengths ``h`` (N,)
    -> their transforms (..., N, 4, 4): the exponential of the twist ``(u, e3)`` times ``h``."""
    w = u * h[:, None]
    wx, wy, wz = w.unbind(-1)
    s = wx * wx + wy * wy + wz * wz
    a, b, c = sin_c(s), cos_c(s), tsin_c(s)
    one, zero = torch.ones_like(s), torch.zeros_like(s)
    # R = I + a [w] + b [w]^2, [w]^2 = w w^T - s I; p = h (e3 + b [w] e3 + c [w]^2 e3)
    rows = (
        (1.0 + b * (wx * wx - s), -a * wz + b * wx * wy, a * wy + b * wx * wz, h * (b * wy + c * wx * wz)),
        (a * wz + b * wx * wy, 1.0 + b * (wy * wy - s), -a * wx + b * wy * wz, h * (-b * wx + c * wy * wz)),
        (-a * wy + b * wx * wz, a * wx + b * wy * wz, 1.0 + b * (wz * wz - s), h * (1.0 + c * (wz * wz - s))),
        (zero, zero, zero, one),
    )
    return torch.stack([torch.stack(r, dim=-1) for r in rows], dim=-2)


def _mul(A: Tensor, B: Tensor) -> Tensor:
    """4x4 products as elementwise sums (no batched matrix kernel: rows independent of the batch)."""
    return (A[..., :, :, None] * B[..., None, :, :]).sum(-2)


def chain(u: Tensor, h: Tensor) -> Tensor:
    """The transforms of the ends of the pieces from the base: (..., N, 3) -> (..., N, 4, 4)."""
    E = element_transforms(u, h)
    T, out = E[..., 0, :, :], [E[..., 0, :, :]]
    for k in range(1, E.shape[-3]):
        T = _mul(T, E[..., k, :, :])
        out.append(T)
    return torch.stack(out, dim=-3)


class Rod:
    """The rod statics of one continuum robot's backbone (``robot``: a
    :class:`~kmfbench.robots.continuum.ContinuumRobot` whose file has a ``backbone:``), with
    ``elements`` pieces per segment, under ``gravity`` (m/s^2, a vector in the base frame)."""

    def __init__(self, robot, gravity=(0.0, 0.0, -9.81), elements: int = 10, tol: float = 1e-7,
                 max_iter: int = 60):
        bb = robot.spec.backbone
        if bb is None:
            raise ValueError(f"{robot.name} has no backbone: (stiffness and linear density) in its file")
        self.robot, self.elements, self.tol, self.max_iter = robot, elements, tol, max_iter
        dt = robot.dtype
        S = robot.n_segments
        self.h = (robot.lengths / elements).repeat_interleave(elements)  # (N,)
        self.K = torch.tensor([bb.EI, bb.EI, bb.GJ], dtype=dt)
        self.rho = bb.linear_density
        self.gravity = torch.as_tensor(gravity, dtype=dt).reshape(3)
        m = self.rho * self.h
        self.node_mass = 0.5 * (m + torch.cat((m[1:], m.new_zeros(1))))  # (N,): the ends of the pieces
        self.ends = [elements * (k + 1) - 1 for k in range(S)]  # piece index of each segment's end
        self.n = S * elements

    def rest_curvature(self, q: Tensor) -> Tensor:
        """The tendons' rest curvature: (B, M) actuator values -> (B, N, 3)."""
        kappa = self.robot.bends(q)  # (B, S, 2)
        u = torch.stack((-kappa[..., 1], kappa[..., 0], torch.zeros_like(kappa[..., 0])), dim=-1)
        u = u / self.robot.lengths[:, None]
        return u.repeat_interleave(self.elements, dim=-2)

    def _energy(self, u: Tensor, u0: Tensor, payload: Tensor) -> Tensor:
        """(B, N, 3), (B, N, 3), (B,) -> (B,)."""
        d = u - u0
        elastic = 0.5 * (self.h[:, None] * self.K * d * d).sum((-1, -2))
        p = chain(u, self.h)[..., :3, 3]  # (B, N, 3)
        gp = (p * self.gravity).sum(-1)  # g . p
        return elastic - (self.node_mass * gp).sum(-1) - payload * gp[..., -1]

    def _local_grad(self, u: Tensor, gl: Tensor, a: Tensor, M: Tensor) -> Tensor:
        """The gradient by ``u`` of a piece's own potential ``-gl . (R(u h) a + p(u h) M)``
        (the distal weight ``a``, ``M`` fixed in the frame of its end): (B, N, 3)."""
        w = u * self.h[:, None]
        E = element_transforms(u, self.h)
        J, dP = piece_derivatives(w)
        Ra = (E[..., :3, :3] * a[..., None, :]).sum(-1)
        # d/dw_k: -(J e_k) . (R a x gl) - M gl . dP e_k; then times h for u
        gw = -(J * torch.cross(Ra, gl, dim=-1)[..., :, None]).sum(-2) \
            - M[..., None] * (gl[..., :, None] * dP).sum(-2) * self.h[:, None]
        return gw * self.h[:, None]

    def _local_hessian(self, u: Tensor, gl: Tensor, a: Tensor, M: Tensor, eps: float = 1e-6) -> Tensor:
        """The diagonal blocks (B, N, 3, 3): central differences of :meth:`_local_grad` (the
        gradient is exact; this only steers Newton's steps)."""
        du = eps / self.h  # (N,)
        cols = []
        for k in range(3):
            e = torch.zeros(3, dtype=u.dtype)
            e[k] = 1.0
            step = du[:, None] * e
            cols.append((self._local_grad(u + step, gl, a, M) - self._local_grad(u - step, gl, a, M))
                        / (2.0 * du[:, None]))
        D = torch.stack(cols, dim=-1)
        return 0.5 * (D + D.transpose(-1, -2))

    def _grad_hess(self, u: Tensor, u0: Tensor, payload: Tensor) -> tuple[Tensor, Tensor]:
        """The energy's gradient (B, 3N) and Hessian (B, 3N, 3N), in closed form from the
        rigid motions of the chain (module docstring); its diagonal blocks by central
        differences of each piece's own gradient."""
        B, N = u.shape[:2]
        g = self.gravity
        E = element_transforms(u, self.h)  # (B, N, 4, 4)
        T = chain(u, self.h)
        eye = torch.eye(4, dtype=u.dtype).expand(B, 1, 4, 4)
        Tp = torch.cat((eye, T[:, :-1]), dim=1)  # the start of each piece
        Rp, pp = Tp[..., :3, :3], Tp[..., :3, 3]
        # the local twist of each piece per unit change of its curvature: dE E^-1
        hh = self.h[:, None, None]
        J, dP = piece_derivatives(u * self.h[:, None])
        p = E[..., :3, 3]
        w_loc = J * hh  # (B, N, 3, 3): columns per unit change of u
        v_loc = dP * hh * hh - torch.cross(w_loc, p[..., :, None].expand_as(w_loc), dim=-2)
        # to the base frame: Ad_{T_prev}
        w_sp = (Rp[..., :, :, None] * w_loc[..., None, :, :]).sum(-2)
        v_sp = (Rp[..., :, :, None] * v_loc[..., None, :, :]).sum(-2) + torch.cross(
            pp[..., :, None].expand_as(w_sp), w_sp, dim=-2)
        S = torch.cat((w_sp, v_sp), dim=-2)  # (B, N, 6, 3)
        # the distal weights: mass, first moment, wrench about the origin
        m = self.node_mass.expand(B, N).clone()
        m[:, -1] = m[:, -1] + payload
        pos = T[..., :3, 3]
        Msum = m.flip(-1).cumsum(-1).flip(-1)  # (B, N)
        c = (m[..., None] * pos).flip(-2).cumsum(-2).flip(-2)  # (B, N, 3)
        tau = torch.cross(c, g.expand_as(c), dim=-1)
        F = Msum[..., None] * g
        Wr = torch.cat((tau, F), dim=-1)  # (B, N, 6)
        hk = self.h[:, None] * self.K  # (N, 3)
        G = hk * (u - u0) - (S * Wr[..., :, None]).sum(-2)  # (B, N, 3)
        # off the diagonal (f < e): -S_e^T Q_e^T S_f
        I3 = torch.eye(3, dtype=u.dtype)
        Qww = -_skew(tau) + g[:, None] * c[..., None, :] - (c * g).sum(-1)[..., None, None] * I3
        Qwv = -Msum[..., None, None] * _skew(g).expand(B, N, 3, 3)
        Q = torch.cat((torch.cat((Qww, Qwv), -1), torch.zeros(B, N, 3, 6, dtype=u.dtype)), -2)  # (B, N, 6, 6)
        QS = (Q[..., :, :, None] * S[..., None, :, :]).sum(-2)  # Q_e S_e: (B, N, 6, 3)
        A = -QS.transpose(-1, -2)  # -S_e^T Q_e^T: (B, N, 3, 6)
        Hb = torch.matmul(A.reshape(B, N * 3, 6), S.transpose(1, 2).reshape(B, 6, N * 3))  # (B, 3e, 3f)
        Hb = Hb.view(B, N, 3, N, 3).transpose(2, 3)  # (B, e, f, 3, 3)
        lower = torch.tril(torch.ones(N, N, dtype=torch.bool), diagonal=-1)[None, :, :, None, None]
        Hb = torch.where(lower, Hb, torch.zeros_like(Hb))
        Hb = Hb + Hb.transpose(1, 2).transpose(-1, -2)
        # the diagonal: each piece's own map, the distal weight fixed in the frame of its end
        gl = (Rp * g[:, None]).sum(-2)  # R_prev^T g
        Re, oe = T[..., :3, :3], T[..., :3, 3]
        a = (Re * (c - Msum[..., None] * oe)[..., :, None]).sum(-2)  # R_e^T (c - M o_e)
        D = self._local_hessian(u, gl, a, Msum)
        idx = torch.arange(N)
        Hb[:, idx, idx] = D + torch.diag_embed(hk).expand(B, N, 3, 3)
        H = Hb.transpose(2, 3).reshape(B, 3 * N, 3 * N)
        return G.reshape(B, 3 * N), H

    def settle(self, q: Tensor, payload: Tensor | float = 0.0, start: Tensor | None = None) -> tuple[Tensor, Tensor]:
        """The rest curvature ``u`` (B, N, 3) of the rod at the actuator values ``q`` (B, M)
        with ``payload`` kg at the tip (a number or (B,)), Newton from ``start`` (B, N, 3)
        (default: the rest curvature); and whether each episode converged (B,)."""
        u0 = self.rest_curvature(q)
        B = u0.shape[0]
        payload = torch.as_tensor(payload, dtype=u0.dtype).expand(B).clone()
        u = (u0 if start is None else start).clone()
        done = torch.zeros(B, dtype=torch.bool)
        self.last_iterations = 0  # Newton steps of the slowest episode
        if not bool((self.gravity != 0).any()):  # no load: the rest shape is the tendons' (exactly)
            return u0.clone(), ~done
        eye = torch.eye(3 * self.n, dtype=u0.dtype)
        scale = float(self.K.max() * self.h.max())  # the Hessian's elastic diagonal
        for _ in range(self.max_iter):
            rows = (~done).nonzero().flatten()
            if len(rows) == 0:
                break
            self.last_iterations += 1
            ur, u0r, pr = u[rows], u0[rows], payload[rows]
            G, H = self._grad_hess(ur, u0r, pr)
            shift = torch.zeros(len(rows), dtype=u0.dtype)
            L, info = torch.linalg.cholesky_ex(H)
            for _ in range(40):  # a Levenberg shift where the Hessian is not positive definite
                bad = info != 0
                if not bool(bad.any()):
                    break
                shift = torch.where(bad, torch.where(shift == 0, torch.full_like(shift, 1e-6 * scale), 4.0 * shift),
                                    shift)
                L, info = torch.linalg.cholesky_ex(H + shift[:, None, None] * eye)
            step = -torch.cholesky_solve(G.unsqueeze(-1), L).squeeze(-1).view(-1, self.n, 3)
            e0 = self._energy(ur, u0r, pr)
            alpha = torch.ones(len(rows), dtype=u0.dtype)
            for _ in range(30):  # backtracking: the energy must not rise
                e1 = self._energy(ur + alpha[:, None, None] * step, u0r, pr)
                worse = ~(e1 <= e0 + 1e-14 * e0.abs())
                if not bool(worse.any()):
                    break
                alpha = torch.where(worse, 0.5 * alpha, alpha)
            new = ur + alpha[:, None, None] * step
            size = (alpha[:, None, None] * step).abs().amax((-1, -2))
            finite = torch.isfinite(new).all(-1).all(-1)
            u[rows] = torch.where(finite[:, None, None], new, ur)
            done[rows] = (size < self.tol) | ~finite
        ok = done & torch.isfinite(u).all(-1).all(-1)
        return u, ok

    def transforms(self, u: Tensor) -> Tensor:
        """The base and the end of every segment: (B, N, 3) -> (B, S + 1, 4, 4)."""
        T = chain(u, self.h)[..., self.ends, :, :]
        base = torch.eye(4, dtype=u.dtype).expand(T.shape[:-3] + (1, 4, 4))
        return torch.cat((base, T), dim=-3)

    def backbone(self, u: Tensor) -> Tensor:
        """The backbone's points, the base and the end of every piece: (B, N, 3) -> (B, N + 1, 3)."""
        p = chain(u, self.h)[..., :3, 3]
        return torch.cat((torch.zeros_like(p[..., :1, :]), p), dim=-2)

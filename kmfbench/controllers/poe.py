"""A product-of-exponentials model of a chain from moves of one actuator at a time.

Each move turns one actuator by ``a_j`` and moves every control point it moves by a screw
displacement ``X_ij = P_ij^* P'_ij`` (the point's pose before and after, in the frame of
the pose before). The moves come one after another from the start pose ``P_i0``. Ordered
along the chain from its base, the product of their powers is the robot's product of
exponentials at the start:

    P_i(q_0 + x) = P_i0 X_i1^(x_1 / a_1) X_i2^(x_2 / a_2) ... X_im^(x_m / a_m),

exact for every x where each actuator is a revolute or prismatic joint (a screw). A move
is measured where the earlier moves left the robot: where all earlier moves were of joints
nearer the base, the frames telescope and ``X`` is the screw at the start; where some were
of joints farther out (a chain listed from its tip, or in any order), those joints' offsets
conjugate it, and :func:`at_start` undoes that, given the chain's order. The order is not
in the moves (every order reproduces the poses of the moves themselves); the controller
infers it (:mod:`kmfbench.controllers.screws`). The model knows nothing of joint limits,
and nothing of a robot that changes after the moves; the controller checks each prediction.
"""

from __future__ import annotations

import torch

from kmfbench import dq

Tensor = torch.Tensor


#: how far off unit length (|r| - 1, r . d) a screw may drift before it is put back
UNIT_TOLERANCE = 1e-9


def unit(x: Tensor, tol: float) -> Tensor:
    """The dual quaternions ``x`` (..., 8) put back to unit length (``|r| = 1``, ``r . d = 0``)
    where ``|r| - 1`` or ``r . d`` is off by more than ``tol``, the others bit for bit as they are."""
    r, d = dq.split(x)
    norm = dq.safe_norm(r, keepdim=True)
    rn, dn = r / norm, d / norm
    out = torch.cat((rn, dn - (rn * dn).sum(-1, keepdim=True) * rn), dim=-1)
    return torch.where(((norm - 1).abs() > tol) | ((r * d).sum(-1, keepdim=True).abs() > tol), out, x)


def at_start(screws: Tensor, order: Tensor) -> Tensor:
    """The moves' screws as at the start (R, n, m, 8), from the observed ones ``screws``
    (R, n, m, 8), made one after another in the order of their index, for a chain whose
    actuators from its base are ``order`` (R, m) long: a move's displacement conjugated by
    the product, along the chain, of the moves made before it of the joints beyond it.
    Each depends on those beyond it, so that the rounding compounds along the chain (a chain
    of 100 joints listed from its tip overflows): a screw found more than ``UNIT_TOLERANCE``
    off unit length is put back to it."""
    R, n, m, _ = screws.shape
    r = torch.arange(R)
    out = screws.clone()
    eye = dq.identity((R, n), screws.dtype, screws.device)
    for pos in reversed(range(m)):  # from the tip: the screws beyond are already as at the start
        j = order[:, pos]
        Q = eye
        for later in range(pos + 1, m):
            k = order[:, later]
            moved_before = (k < j).view(R, 1, 1)
            Q = dq.mul(Q, torch.where(moved_before, out[r, :, k], eye))
        out[r, :, j] = unit(dq.mul(dq.mul(Q, screws[r, :, j]), dq.conj(Q)), UNIT_TOLERANCE)
    return out


def poses(start: Tensor, screws: Tensor, amounts: Tensor, x: Tensor) -> Tensor:
    """The points' poses (..., n, 8) at joint offsets ``x`` (..., m) from where the moves
    began: ``start`` (..., n, 8), ``screws`` (..., n, m, 8) the moves' displacements,
    ``amounts`` (..., m) the increments the moves made."""
    powers = dq.screw_pow(screws, (x / amounts).unsqueeze(-2).expand(screws.shape[:-1]))
    out = start
    for j in range(screws.shape[-2]):
        out = dq.mul(out, powers[..., j, :])
    return out


def jacobian(start: Tensor, screws: Tensor, amounts: Tensor, x: Tensor, h: float = 1e-7) -> tuple[Tensor, Tensor]:
    """The model's poses at ``x`` (..., n, 8) and its geometric Jacobian (..., 6 n, m): the
    world-frame twists (translation, rotation vector) of the points per unit of each
    actuator, by forward differences of step ``h``, from the products of the powers before
    and after each actuator's."""
    m = screws.shape[-2]
    s = (x / amounts).unsqueeze(-2).expand(screws.shape[:-1])  # (..., n, m)
    powers = dq.screw_pow(screws, s)
    nudged = dq.screw_pow(screws, s + h / amounts.unsqueeze(-2))
    before = [start]  # start X_1^s_1 ... X_j^s_j for j = 0 .. m
    for j in range(m):
        before.append(dq.mul(before[-1], powers[..., j, :]))
    after = [dq.identity(start.shape[:-1], start.dtype, start.device)]  # X_j^s_j ... X_m^s_m, from j = m + 1
    for j in reversed(range(m)):
        after.append(dq.mul(powers[..., j, :], after[-1]))
    after = after[::-1]  # after[j] = the product from actuator j on
    head = torch.stack(before[:m], dim=-2)  # (..., n, m, 8)
    tail = torch.stack(after[1:], dim=-2)
    here = before[m]
    moved = dq.mul(dq.mul(head, nudged), tail)  # the poses with actuator j nudged
    J = dq.twist(here.unsqueeze(-2), moved) / h  # (..., n, m, 6)
    return here, J.transpose(-1, -2).flatten(-3, -2)


class Model:
    """The models of R episodes as the planner's inverse kinematics asks for them
    (:func:`kmfbench.controllers.planner.solve_ik`): joint offsets ``x`` (R, C, m) from where
    the moves began, C candidates each, within the bounds ``lo``, ``hi`` (R, m) (the joint
    limits met so far; -inf, inf where none). ``screws`` (R, n, m, 8) as at the start
    (:func:`at_start`), ``amounts`` (R, m) the moves' increments, ``order`` (R, m) the
    chain's actuators from its base (default: as listed)."""

    def __init__(self, start: Tensor, screws: Tensor, amounts: Tensor, lo: Tensor, hi: Tensor,
                 order: Tensor | None = None):
        R, n, m, _ = screws.shape
        if order is None:
            order = torch.arange(m).expand(R, m)
        self.order, self.rank = order, order.argsort(-1)
        self.start, self.lo, self.hi = start, lo, hi
        self.screws = screws.gather(2, order.view(R, 1, m, 1).expand(R, n, m, 8))  # along the chain
        self.amounts = amounts.gather(1, order)

    def _args(self, x: Tensor) -> tuple[Tensor, Tensor, Tensor, Tensor]:
        R, C, m = x.shape
        return (self.start.unsqueeze(1).expand(-1, C, -1, -1), self.screws.unsqueeze(1).expand(-1, C, -1, -1, -1),
                self.amounts.unsqueeze(1).expand(-1, C, -1), x.gather(2, self.order.unsqueeze(1).expand(R, C, m)))

    def limits(self) -> tuple[Tensor, Tensor]:
        return self.lo.unsqueeze(1), self.hi.unsqueeze(1)

    def fk_at(self, x: Tensor) -> Tensor:
        """(R, C, n, 8)."""
        return poses(*self._args(x))

    def jacobian_at(self, x: Tensor) -> Tensor:
        """(R, C, n, 6, m), columns as the actuators are listed."""
        R, C, m = x.shape
        J = jacobian(*self._args(x))[1].unflatten(-2, (-1, 6))  # columns along the chain
        return J.gather(-1, self.rank.view(R, 1, 1, 1, m).expand(J.shape))

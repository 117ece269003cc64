"""The robot's screws from KMF's discovery moves: a product-of-exponentials model.

Each discovery move turns one actuator by ``a_j`` and moves every control point it moves by
a screw displacement ``X_ij = P_ij^* P'_ij`` (the point's pose before and after, in the
frame of the pose before). The moves come one after another from the start pose ``P_i0``,
so that, for a chain whose actuators are listed from its base (as a URDF's are), the
ordered product of their powers is the robot's product of exponentials at the start:

    P_i(q_0 + x) = P_i0 X_i1^(x_1 / a_1) X_i2^(x_2 / a_2) ... X_im^(x_m / a_m),

exact for every x where each actuator is a revolute or prismatic joint (a screw), since the
j-th move's displacement is measured where the earlier moves left the robot: the
frames telescope. The model knows nothing of joint limits, and nothing of a robot that
changes after the moves; the controller checks each prediction.
"""

from __future__ import annotations

import torch

from kmfbench import dq

Tensor = torch.Tensor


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
    """The screws models of R episodes as the planner's inverse kinematics asks for them
    (:func:`kmfbench.controllers.planner.solve_ik`): joint offsets ``x`` (R, C, m) from where
    the moves began, C candidates each, within the bounds ``lo``, ``hi`` (R, m) (the joint
    limits met so far; -inf, inf where none)."""

    def __init__(self, start: Tensor, screws: Tensor, amounts: Tensor, lo: Tensor, hi: Tensor):
        self.start, self.screws, self.amounts, self.lo, self.hi = start, screws, amounts, lo, hi

    def rows(self, sel: Tensor) -> Model:
        """The models of the episodes ``sel`` alone."""
        return Model(self.start[sel], self.screws[sel], self.amounts[sel], self.lo[sel], self.hi[sel])

    def _args(self, x: Tensor) -> tuple[Tensor, Tensor, Tensor]:
        C = x.shape[1]
        return (self.start.unsqueeze(1).expand(-1, C, -1, -1), self.screws.unsqueeze(1).expand(-1, C, -1, -1, -1),
                self.amounts.unsqueeze(1).expand(-1, C, -1))

    def limits(self) -> tuple[Tensor, Tensor]:
        return self.lo.unsqueeze(1), self.hi.unsqueeze(1)

    def fk_at(self, x: Tensor) -> Tensor:
        return poses(*self._args(x), x)

    def jacobian_at(self, x: Tensor) -> Tensor:
        """(R, C, n, 6, m)."""
        return jacobian(*self._args(x), x)[1].unflatten(-2, (-1, 6))

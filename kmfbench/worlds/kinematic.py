"""The ``kinematic`` world: exact forward kinematics, quasi-static moves.

URDF robots by pytorch-kinematics (:class:`kmfbench.robots.model.Robot`), tendon-driven
continuum robots by their constant-curvature closed form
(:class:`kmfbench.robots.continuum.ContinuumRobot`). A command moves the enabled actuators
by its increments, clamped at the limits when ``limits`` is on; the disabled ones stay
where they started. The poses are computed for the active episodes only (an ended one keeps
its last), so that the tail of a batch costs what its active episodes cost: a robot's
forward kinematics of rows alone equal those rows of a batch, bit for bit
(``tests/test_robots.py``). The robot may change during an episode (``Episodes.change``). Its
model, for the references, is the robot itself (or ``Episodes.model_robot``), or with a
study's nominal model errors that robot as calibrated wrong per episode
(:mod:`kmfbench.robots.nominal`): differentiable, Jacobians from the robot
(pytorch-kinematics, or autograd for continuum robots).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import torch

from kmfbench.robots import nominal
from kmfbench.worlds.base import Settings, World

if TYPE_CHECKING:
    from kmfbench.worlds.episodes import Episodes

Tensor = torch.Tensor


class RobotModel:
    """The model access of a model-based controller (:class:`~kmfbench.controllers.base.Model`):
    the true joints of the world's episodes, its own robot model's FK and Jacobians."""

    def __init__(self, world: KinematicWorld, robot):
        self.world, self.robot = world, robot

    def joints(self) -> Tensor:
        return self.world.q[:, self.world.enabled]

    def poses(self) -> Tensor:
        return self.robot.fk(self.world.q, self.world.points)

    def jacobian(self) -> Tensor:
        return self.robot.jacobian(self.world.q, self.world.points)[..., self.world.enabled]

    def _full_at(self, q: Tensor) -> Tensor:
        """(B, R, m) enabled-joint values -> (B * R, M) every joint's value."""
        B, R, _ = q.shape
        full = self.world.q.unsqueeze(1).expand(B, R, -1).clone()
        full[..., self.world.enabled] = q
        return full.reshape(B * R, -1)

    def fk_at(self, q: Tensor) -> Tensor:
        B, R, _ = q.shape
        return self.robot.fk(self._full_at(q), self.world.points).view(B, R, len(self.world.points), 8)

    def jacobian_at(self, q: Tensor) -> Tensor:
        B, R, m = q.shape
        J = self.robot.jacobian(self._full_at(q), self.world.points)[..., self.world.enabled]
        return J.view(B, R, len(self.world.points), 6, m)

    def limits(self) -> tuple[Tensor, Tensor]:
        lo, hi = self.robot.lower[self.world.enabled], self.robot.upper[self.world.enabled]
        if not self.world.ep.limits:
            return torch.full_like(lo, -torch.inf), torch.full_like(hi, torch.inf)
        return lo, hi


class KinematicWorld(World):
    """The simulated robot of :mod:`kmfbench.worlds.kinematic`."""

    Settings = Settings

    def __init__(self, ep: Episodes, settings: Settings | None = None):
        self.ep = ep
        self.robot = ep.robot
        self.points = ep.points
        self.model_kind = "true" if ep.model_kind == "true" else "nominal"
        self.enabled = torch.tensor(ep.enabled, dtype=torch.long)
        self.q = ep.robot.check_joints(ep.q0).clone()
        if ep.limits:
            self.q = ep.robot.clamp(self.q)
        self.t = 0
        if ep.change is not None and ep.change.step == 0:
            self.robot = ep.change.robot
        self.true = self.robot.fk(self.q, self.points)

    @property
    def actuator_names(self) -> list[str]:
        return [self.ep.robot.joint_names[j] for j in self.ep.enabled]

    @property
    def units(self) -> list[str]:
        units = getattr(self.ep.robot, "units", None) or ["rad"] * self.ep.robot.n_joints
        return [units[j] for j in self.ep.enabled]

    def observe(self) -> Tensor:
        return self.true

    def poses(self) -> Tensor:
        return self.true

    def state(self) -> Tensor:
        return self.q

    def actuate(self, cmd: Tensor, active: Tensor) -> Tensor:
        q_new = self.q.clone()
        q_new[:, self.enabled] = q_new[:, self.enabled] + cmd
        if self.ep.limits:
            q_new = self.robot.clamp(q_new)
        q_new = torch.where(active.unsqueeze(-1), q_new, self.q)
        applied = (q_new - self.q)[:, self.enabled]
        self.q = q_new
        self.t += 1
        ch = self.ep.change
        if ch is not None and self.t == ch.step:
            self.robot = ch.robot
        rows = active.nonzero().flatten()
        if len(rows) == len(active):
            self.true = self.robot.fk(self.q, self.points)
        else:  # the episodes that ended keep their poses: a batch's tail costs what its active rows cost
            true = self.true.clone()
            true[rows] = self.robot.fk(self.q[rows], self.points)
            self.true = true
        return applied

    def model(self) -> RobotModel:
        return RobotModel(self, nominal.handed(self.ep))

    def structure(self) -> Tensor:
        robot = self.ep.robot
        return torch.tensor([[robot.joints_moving(p)[j] for j in self.ep.enabled] for p in self.points])

"""The ``physics`` world: a URDF arm in MuJoCo under gravity, on soft position servos; a
continuum robot as an elastic rod that sags (:mod:`kmfbench.worlds.rod_sim`).

A command moves the servos' setpoints by its increments (clamped at the joint limits:
what the controller is told); the arm then settles (:class:`~kmfbench.worlds.mujoco_sim.ArmSim`:
until every joint speed is below ``settle_speed`` or ``max_settle_time`` has passed) and
the camera sees the settled poses: the kinematic forward kinematics of the joints where
the arm came to rest, below its setpoints under gravity and its payload. ``pickup`` puts a
payload on the end link after that many steps of every episode, effective from the next
command on. A task's ``change`` (a link lengthened, a joint's zero turned: damage) changes
the arm in MuJoCo after that many steps: it settles at once, at the same setpoints, under its
new geometry, and the camera sees the changed arm. An episode whose simulation diverges
ends, failed (``end: diverged`` in results.csv).

A continuum robot's tendons are its commands (stiff, no servo); its backbone settles under
its weight and payload (``gravity``, ``payload``, ``pickup``; the MuJoCo settings do not
apply to it) and the camera sees the settled ends of its segments.

The references are handed the robot's kinematic model (no gravity, no payload, no servo;
a continuum robot's constant-curvature closed form): a model-based user's nominal model
(``model_kind: nominal``), at the joints the encoders (or the tendons) read.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import torch

from kmfbench import seeding
from kmfbench.errors import KmfbenchError
from kmfbench.robots import nominal
from kmfbench.worlds.base import World
from kmfbench.worlds.kinematic import RobotModel
from kmfbench.worlds.mujoco_sim import ArmSim
from kmfbench.worlds.physics_settings import PhysicsSettings, Pickup, Settings, check
from kmfbench.worlds.rod_sim import RodSim

__all__ = ["PhysicsWorld", "Pickup", "Settings"]

if TYPE_CHECKING:
    from kmfbench.worlds.episodes import Episodes

Tensor = torch.Tensor


class PhysicsWorld(World):
    Settings = Settings
    model_kind = "nominal"

    check = staticmethod(check)

    def __init__(self, ep: Episodes, settings: Settings):
        problem = check(ep.robot, ep)
        if problem is not None:
            raise KmfbenchError(problem[1], field="world")
        self.ep, self.settings = ep, settings
        self.robot, self.points = ep.robot, ep.points
        self.enabled = torch.tensor(ep.enabled, dtype=torch.long)
        self.dtype, self.device = ep.q0.dtype, ep.q0.device
        q0 = ep.robot.check_joints(ep.q0).clone()
        self.setpoints = ep.robot.clamp(q0) if ep.limits else q0
        base = settings.model_dump(exclude={"pickup"})
        self.plant = ep.change.robot if ep.change is not None and ep.change.step == 0 else ep.robot  # the arm now
        if getattr(self.plant, "continuum", False):
            self.sim = RodSim(self.plant, PhysicsSettings(**base))
        else:
            self.sim = ArmSim(self.plant, joint_names=ep.robot.joint_names, settings=PhysicsSettings(**base))
            if ep.model_gravity:
                self.sim.compensate(self.mass_factors(ep, len(self.sim.compensated_bodies)))
        self.q = self._tensor(self.sim.reset(self.setpoints.detach().cpu().numpy()))
        self._diverged = torch.zeros(len(ep.seeds), dtype=torch.bool)
        self.t = 0
        self.true = self._seen()

    @staticmethod
    def mass_factors(ep: Episodes, n_bodies: int) -> np.ndarray:
        """(B, n_bodies) the nominal masses of a compensation of gravity over the true ones:
        ``max(0, 1 + mass * z)``, ``z`` standard normals from each episode's sealed stream (the
        same at every level of ``mass``)."""
        size = float((ep.model_errors or {}).get("mass", 0.0))
        z = np.stack([torch.randn(n_bodies, generator=seeding.generator(s, "model-error", "mass"),
                                  dtype=torch.float64).numpy() for s in ep.seeds])
        return np.maximum(0.0, 1.0 + size * z)

    def _seen(self) -> Tensor:
        """The poses of the control points where the robot came to rest."""
        if isinstance(self.sim, RodSim):
            return self.sim.fk(self.points).to(device=self.device)
        return self.plant.fk(self.q, self.points)

    def _tensor(self, a: np.ndarray) -> Tensor:
        return torch.as_tensor(a, dtype=self.dtype, device=self.device)

    @property
    def actuator_names(self) -> list[str]:
        return [self.robot.joint_names[j] for j in self.ep.enabled]

    @property
    def units(self) -> list[str]:
        return [self.robot.units[j] for j in self.ep.enabled]

    def observe(self) -> Tensor:
        return self.true

    def poses(self) -> Tensor:
        return self.true

    def state(self) -> Tensor:
        return self.q

    def actuate(self, cmd: Tensor, active: Tensor) -> Tensor:
        sp = self.setpoints.clone()
        sp[:, self.enabled] = sp[:, self.enabled] + cmd
        if self.ep.limits:
            sp = self.robot.clamp(sp)
        run = active & ~self._diverged
        sp = torch.where(run.unsqueeze(-1), sp, self.setpoints)
        told = (sp - self.setpoints)[:, self.enabled]
        self.setpoints = sp
        self.t += 1
        sp_np, run_np = sp.detach().cpu().numpy(), run.cpu().numpy()
        q, diverged = self.sim.command(sp_np, run_np)
        ch = self.ep.change
        if ch is not None and self.t == ch.step:  # the arm changes under its setpoints and settles again
            self.sim.set_robot(ch.robot)
            self.plant = ch.robot
            q, diverged = self.sim.command(sp_np, run_np)
        self.q = self._tensor(q)
        self._diverged |= torch.as_tensor(diverged)
        pick = self.settings.pickup
        if pick is not None and self.t == pick.step:  # effective from the next command on
            self.sim.set_payload(np.full(len(self.ep.seeds), self.settings.payload + pick.payload))
        self.true = self._seen()
        return told

    def diverged(self) -> Tensor:
        return self._diverged

    def why_diverged(self) -> list[str | None]:
        return list(self.sim.why)

    def model(self) -> RobotModel:
        return RobotModel(self, nominal.handed(self.ep))

    def structure(self) -> Tensor:
        return torch.tensor([[self.robot.joints_moving(p)[j] for j in self.ep.enabled] for p in self.points])


def settled_poses(robot, q: Tensor, points: list[str], settings: dict) -> Tensor:
    """Where a continuum robot's rod settles at the tendons ``q`` (B, M) under the physics
    world's ``settings`` (its initial payload): the poses of ``points`` (B, n, 8), the targets
    that its plant reaches."""
    base = Settings(**settings).model_dump(exclude={"pickup"})
    sim = RodSim(robot, PhysicsSettings(**base))
    sim.reset(q.detach().cpu().numpy())
    if sim.diverged.any():
        raise KmfbenchError(f"a target's rod did not settle ({sim.why[int(sim.diverged.argmax())]})", field="world")
    return sim.fk(points).to(device=q.device, dtype=q.dtype)

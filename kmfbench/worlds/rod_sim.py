"""A continuum robot under gravity in the physics world: its backbone an elastic rod
(:class:`~kmfbench.robots.rod.Rod`) that the tendons bend and its weight and payload sag.

:class:`RodSim` holds B episodes of one robot, as :class:`~kmfbench.worlds.mujoco_sim.ArmSim`
holds B arms: a command sets the tendons (the rest curvature) of the active episodes and the
rod settles (the static equilibrium, Newton from the last rest shape); the camera sees the
settled ends of the segments. The tendons are stiff (their values are the commands); the
backbone is not. An episode whose rod does not settle (no convergence in ``max_iter``
Newton steps, or a value that is not finite) diverges: it stops, failed.
"""

from __future__ import annotations

import numpy as np
import torch

from kmfbench import dq
from kmfbench.robots.rod import Rod
from kmfbench.worlds.physics_settings import PhysicsSettings

Tensor = torch.Tensor


class RodSim:
    """B episodes of one continuum robot (``robot``, whose file has a ``backbone:``) in the
    physics world's ``settings`` (gravity, payload, ``rod_elements``)."""

    def __init__(self, robot, settings: PhysicsSettings):
        self.settings = settings
        self._use(robot)

    def _use(self, robot) -> None:
        self.robot = robot
        self.rod = Rod(robot, gravity=self.settings.gravity_vector, elements=self.settings.rod_elements)

    @property
    def batch(self) -> int:
        return self.q.shape[0]

    def reset(self, q0, payload=None) -> np.ndarray:
        """B episodes at ``q0`` (B, M), settled; ``payload`` (B,) kg (default: the settings')."""
        q0 = torch.as_tensor(np.atleast_2d(np.asarray(q0, dtype=float)), dtype=self.robot.dtype)
        B = q0.shape[0]
        self.payload = torch.full((B,), float(self.settings.payload), dtype=q0.dtype) if payload is None \
            else torch.as_tensor(np.asarray(payload, dtype=float), dtype=q0.dtype).reshape(B)
        self.q = q0.clone()
        self.u = self.rod.rest_curvature(q0)
        self.diverged = np.zeros(B, bool)
        self.why: list[str | None] = [None] * B
        self.settled = np.zeros(B, bool)
        self._run(np.ones(B, bool))
        return self.q.numpy().copy()

    def set_payload(self, kg) -> None:
        """Each episode's payload (B,) kg from its next command on."""
        self.payload = torch.as_tensor(np.asarray(kg, dtype=float), dtype=self.q.dtype).reshape(self.batch)

    def set_robot(self, robot) -> None:
        """The robot changed (a segment lengthened): the same tendons, a new rod."""
        self._use(robot)

    def command(self, setpoints, active=None) -> tuple[np.ndarray, np.ndarray]:
        """The tendons of the active episodes (B,) to ``setpoints`` (B, M) and the rod settled;
        returns ``(q, diverged)``."""
        sp = torch.as_tensor(np.asarray(setpoints, dtype=float), dtype=self.q.dtype)
        act = np.ones(self.batch, bool) if active is None else np.asarray(active, bool)
        run = act & ~self.diverged
        rows = torch.as_tensor(np.flatnonzero(run))
        if len(rows):
            old = self.rod.rest_curvature(self.q[rows])
            self.q[rows] = sp[rows]
            self.u[rows] = self.u[rows] + self.rod.rest_curvature(sp[rows]) - old
        self._run(run)
        return self.q.numpy().copy(), self.diverged.copy()

    def _run(self, run: np.ndarray) -> None:
        rows = torch.as_tensor(np.flatnonzero(run))
        if not len(rows):
            return
        u, ok = self.rod.settle(self.q[rows], self.payload[rows], start=self.u[rows])
        ok = ok.numpy()
        self.u[rows[torch.as_tensor(ok)]] = u[torch.as_tensor(ok)]
        for i, b in enumerate(rows.tolist()):
            self.settled[b] = bool(ok[i])
            if not ok[i]:
                self.diverged[b] = True
                self.why[b] = f"the rod did not settle in {self.rod.max_iter} Newton steps"

    def fk(self, links: list[str]) -> Tensor:
        """The settled poses of ``links`` (B, n, 8)."""
        return dq.from_matrix(self.fk_matrices(links))

    def fk_matrices(self, links: list[str]) -> Tensor:
        idx = [self.robot.link_index(n) for n in links]
        return self.rod.transforms(self.u)[:, idx]

"""``kmfbench/Reach-v0``: one reaching episode at a time, as a gymnasium environment.

The arguments name a study (:mod:`kmfbench.gym.study`); ``reset(seed=s)`` starts the episode
of seed ``s`` (episode 0 of that study with ``seed: s``), ``reset()`` the seed after the last
one (0 first). The agent is what a model-free controller is in the episode runner: it sees
the observed poses of the control points and their targets as it is given them (in the
camera's frame, with the tracking noise), and commands increments of the actuators, in
their units. docs/gym.md describes the spaces, the reward and the ends.
"""

from __future__ import annotations

from typing import Any

import gymnasium
import numpy as np
import torch

from kmfbench.errors import KmfbenchError
from kmfbench.gym.batch import Cohort, Outcome
from kmfbench.gym.study import ENV_ID, ReachStudy

DEFAULT_MAX_ACTION = 0.2  #: the largest increment of an actuator per step, in its units
DEFAULT_SUCCESS_BONUS = 1.0  #: the reward added at the step where an episode succeeds

INFO_KEYS = ("success", "dist", "pos_err_mm", "rot_err_deg", "steps")


def check_settings(max_action: Any, success_bonus: Any) -> tuple[float, float]:
    """The environment's own arguments, checked."""
    for name, value in (("max_action", max_action), ("success_bonus", success_bonus)):
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not np.isfinite(value):
            raise KmfbenchError(f"expected a finite number, got {value!r}", source=ENV_ID, field=name)
    if max_action <= 0:
        raise KmfbenchError(f"must be above 0, got {max_action!r}", source=ENV_ID, field="max_action")
    return float(max_action), float(success_bonus)


def observation_space(n: int) -> gymnasium.spaces.Box:
    """The observed poses (n, 8) then the targets (n, 8), flattened: a unit dual quaternion's
    real part (its rotation) is within [-1, 1], its dual part unbounded."""
    high = np.tile(np.array([1.0] * 4 + [np.inf] * 4, dtype=np.float32), 2 * n)
    return gymnasium.spaces.Box(-high, high, dtype=np.float32)


def action_space(m: int, max_action: float) -> gymnasium.spaces.Box:
    return gymnasium.spaces.Box(-max_action, max_action, shape=(m,), dtype=np.float32)


def commands(actions: Any, shape: tuple[int, ...], max_action: float, study: ReachStudy) -> torch.Tensor:
    """Actions (shape) as the world's commands: finite, clipped to +-max_action, in the
    world's floating point (a float64 action is taken as it is)."""
    a = np.asarray(actions, dtype=np.float64)
    if a.shape != shape:
        raise KmfbenchError(f"expected an action of shape {shape}, got {a.shape}", source=ENV_ID, field="action")
    if not np.isfinite(a).all():
        raise KmfbenchError("an action is not finite", source=ENV_ID, field="action")
    return torch.as_tensor(np.clip(a, -max_action, max_action)).to(study.dtype)


def info_of(out: Outcome, b: int, seed: int) -> dict[str, Any]:
    return {"success": bool(out.success[b]), "dist": float(out.dist[b]), "pos_err_mm": float(out.pos_err_mm[b]),
            "rot_err_deg": float(out.rot_err_deg[b]), "steps": int(out.steps[b]), "seed": seed}


class ReachEnv(gymnasium.Env):
    """One reaching episode of kmfbench at a time (``kmfbench/Reach-v0``)."""

    metadata = {"render_modes": []}

    def __init__(self, robot: str = "kmf9", *, max_action: float = DEFAULT_MAX_ACTION,
                 success_bonus: float = DEFAULT_SUCCESS_BONUS, **study: Any):
        self.max_action, self.success_bonus = check_settings(max_action, success_bonus)
        self.study = ReachStudy(robot, **study)
        self.observation_space = observation_space(self.study.n)
        self.action_space = action_space(self.study.m, self.max_action)
        self.seed_now: int | None = None  #: the seed of the episode under way
        self._next_seed = 0
        self._cohort: Cohort | None = None
        self._over = True

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        if seed is not None:
            self._next_seed = int(seed)
        self.seed_now, self._next_seed = self._next_seed, self._next_seed + 1
        self._cohort = Cohort(self.study.episodes([self.seed_now]), self.success_bonus)
        self._over = False
        out = self._cohort.start()
        return out.obs[0].numpy(), info_of(out, 0, self.seed_now)

    def step(self, action: Any):
        if self._over or self._cohort is None:
            raise gymnasium.error.ResetNeeded("the episode has ended: call reset()")
        cmd = commands(action, (self.study.m,), self.max_action, self.study)
        out = self._cohort.step(cmd.unsqueeze(0))
        terminated, truncated = bool(out.terminated[0]), bool(out.truncated[0])
        self._over = terminated or truncated
        return (out.obs[0].numpy(), float(out.reward[0]), terminated, truncated,
                info_of(out, 0, self.seed_now))

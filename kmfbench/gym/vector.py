"""``ReachVectorEnv``: N reaching episodes stepped together, in batched worlds.

Sub-environment i is ``kmfbench/Reach-v0`` run on seeds ``s + i``, ``s + i + N``,
``s + i + 2 N``, ... after ``reset(seed=s)`` (``s`` 0 without one): its observations, rewards
and ends are those of the single environment reset with the same seed, for the same actions.
The episodes that start at the same step share one world (a :class:`~kmfbench.gym.batch.Cohort`),
stepped in one batch; an episode that ends is reset at the next step (gymnasium's
``NEXT_STEP`` autoreset: that step ignores its action and returns its new start, reward 0,
neither terminated nor truncated), into a new world with the other episodes that reset at
that step. A world's episodes are independent rows (the runner's batching gives each
episode the same result in any batch), so no episode sees another start or end.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import torch
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from kmfbench.errors import KmfbenchError
from kmfbench.gym.batch import Cohort
from kmfbench.gym.env import (
    DEFAULT_MAX_ACTION,
    DEFAULT_SUCCESS_BONUS,
    INFO_KEYS,
    action_space,
    check_settings,
    commands,
    observation_space,
)
from kmfbench.gym.study import ENV_ID, ReachStudy


class ReachVectorEnv(VectorEnv):
    """``num_envs`` episodes of ``kmfbench/Reach-v0`` in lockstep (the same arguments)."""

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}

    def __init__(self, num_envs: int, robot: str = "kmf9", *, max_action: float = DEFAULT_MAX_ACTION,
                 success_bonus: float = DEFAULT_SUCCESS_BONUS, **study: Any):
        if isinstance(num_envs, bool) or not isinstance(num_envs, (int, np.integer)) or num_envs < 1:
            raise KmfbenchError(f"expected a positive integer, got {num_envs!r}", source=ENV_ID, field="num_envs")
        self.num_envs = int(num_envs)
        self.max_action, self.success_bonus = check_settings(max_action, success_bonus)
        self.study = ReachStudy(robot, **study)
        self.single_observation_space = observation_space(self.study.n)
        self.single_action_space = action_space(self.study.m, self.max_action)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        N = self.num_envs
        self.seeds = list(range(N))  #: each sub-environment's episode under way (its seed)
        self._cohorts: list[Cohort | None] = [None] * N  # each sub-environment's world ...
        self._rows = np.zeros(N, dtype=np.int64)  # ... and its row there
        self._autoreset = np.zeros(N, dtype=bool)
        self._obs = np.zeros(self.observation_space.shape, dtype=np.float32)
        self._started = False

    def _start(self, envs: np.ndarray, seeds: list[int]) -> dict[str, np.ndarray]:
        """Start the sub-environments ``envs`` on ``seeds``, in one new world; their infos."""
        cohort = Cohort(self.study.episodes(seeds), self.success_bonus)
        for row, (i, s) in enumerate(zip(envs, seeds)):
            if self._cohorts[i] is not None:
                self._cohorts[i].leave(int(self._rows[i]))
            self._cohorts[i], self._rows[i], self.seeds[i] = cohort, row, s
        out = cohort.start()
        self._obs[envs] = out.obs.numpy()
        return {k: getattr(out, k).numpy() for k in INFO_KEYS}

    def _infos(self) -> dict[str, np.ndarray]:
        N = self.num_envs
        infos = {"success": np.zeros(N, bool), "dist": np.zeros(N), "pos_err_mm": np.zeros(N),
                 "rot_err_deg": np.zeros(N), "steps": np.zeros(N, np.int64), "seed": np.array(self.seeds)}
        return {**infos, **{f"_{k}": np.ones(N, bool) for k in infos}}

    def reset(self, *, seed: int | list[int | None] | None = None, options: dict[str, Any] | None = None):
        """Reset every sub-environment (or those of ``options["reset_mask"]``): on ``seed + i``
        for an int, each its own for a list (None: the next of its sequence), else each on the
        next seed of its sequence."""
        super().reset(seed=int(seed) if isinstance(seed, (int, np.integer)) else None)
        N = self.num_envs
        mask = np.ones(N, bool)
        if options and "reset_mask" in options:
            mask = np.asarray(options["reset_mask"], dtype=bool)
            if mask.shape != (N,) or not mask.any():
                raise KmfbenchError(f"reset_mask must be {N} booleans, at least one true", source=ENV_ID,
                                    field="options.reset_mask")
            if not self._started and not mask.all():
                raise KmfbenchError("the first reset starts every sub-environment", source=ENV_ID,
                                    field="options.reset_mask")
        if isinstance(seed, (int, np.integer)):
            seed = [int(seed) + i for i in range(N)]
        if seed is not None and len(seed) != N:
            raise KmfbenchError(f"expected {N} seeds, got {len(seed)}", source=ENV_ID, field="seed")
        envs = np.flatnonzero(mask)
        seeds = [self._next(i, None if seed is None else seed[i]) for i in envs]
        infos = self._infos()
        for k, v in self._start(envs, seeds).items():
            infos[k][envs] = v
        infos["seed"] = np.array(self.seeds)
        infos.update({f"_{k}": mask.copy() for k in INFO_KEYS + ("seed",)})
        self._autoreset[envs] = False
        self._started = True
        return self._obs.copy(), infos

    def _next(self, i: int, seed: int | None) -> int:
        """Sub-environment i's next seed: ``seed``, or its last plus N (i before any)."""
        if seed is not None:
            if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
                raise KmfbenchError(f"a seed is a non-negative integer, got {seed!r}", source=ENV_ID, field="seed")
            return int(seed)
        return self.seeds[i] + self.num_envs if self._started else i

    def step(self, actions: Any):
        if not self._started:
            raise KmfbenchError("call reset() before step()", source=ENV_ID)
        N = self.num_envs
        cmd = commands(actions, (N, self.study.m), self.max_action, self.study)
        rewards, terminated, truncated = np.zeros(N), np.zeros(N, bool), np.zeros(N, bool)
        infos = self._infos()
        resetting = np.flatnonzero(self._autoreset)
        groups: dict[int, tuple[Cohort, list[int]]] = {}
        for i in np.flatnonzero(~self._autoreset):
            cohort = self._cohorts[i]
            groups.setdefault(id(cohort), (cohort, []))[1].append(i)
        for cohort, envs in groups.values():
            rows = self._rows[envs]
            c = torch.zeros(len(cohort.steps), self.study.m, dtype=cmd.dtype)
            c[torch.as_tensor(rows)] = cmd[torch.as_tensor(envs)]
            out = cohort.step(c)
            self._obs[envs] = out.obs[rows].numpy()
            rewards[envs], terminated[envs] = out.reward[rows].numpy(), out.terminated[rows].numpy()
            truncated[envs] = out.truncated[rows].numpy()
            for k in INFO_KEYS:
                infos[k][envs] = getattr(out, k)[rows].numpy()
        if len(resetting):
            for k, v in self._start(resetting, [self._next(i, None) for i in resetting]).items():
                infos[k][resetting] = v
            infos["seed"] = np.array(self.seeds)
        self._autoreset = terminated | truncated
        return self._obs.copy(), rewards, terminated, truncated, infos

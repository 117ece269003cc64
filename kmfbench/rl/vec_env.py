"""SB3's ``VecEnv`` around :class:`~kmfbench.gym.vector.ReachVectorEnv`.

Stable-Baselines3 steps its own vector API: ``step`` returns ``(obs, rewards, dones, infos)``
with one ``done`` per sub-environment and resets an ended one in the same step (its ``obs``
is then the next episode's first, the last one in ``infos[i]["terminal_observation"]``, and
``infos[i]["TimeLimit.truncated"]`` says whether the budget ended it rather than a success or
a divergence). ReachVectorEnv resets at the next step (gymnasium's ``NEXT_STEP``); the adapter
resets the ended sub-environments at once (``reset_mask``), each on the next seed of its
sequence, so that no step is lost to an autoreset.

With ``unit=True`` the algorithm acts in [-1, 1] (its action space), each action scaled by the
environment's ``max_action`` before the step: Stable-Baselines3's advice for a bounded action
space, without which PPO's Gaussian (a standard deviation of 1 at the start) is clipped to the
bound and its exploration saturates. SAC squashes into any box and is the same either way.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from gymnasium import spaces
from stable_baselines3.common.vec_env import VecEnv

from kmfbench.gym.vector import ReachVectorEnv


class ReachSb3VecEnv(VecEnv):
    """``env``'s sub-environments for SB3, started on seeds ``seed``, ``seed + 1``, ... (sub-environment
    i on ``seed + i``, then ``seed + i + N``, ...); the algorithm's own seed does not change them."""

    def __init__(self, env: ReachVectorEnv, seed: int = 0, unit: bool = False):
        self.env, self.first_seed = env, int(seed)
        self.unit = unit  #: the algorithm's action in [-1, 1], times env.max_action the environment's
        self.started = False
        self.interactions = 0  #: environment steps taken (each sub-environment's step counts one)
        self.episodes = 0  #: episodes ended
        self.successes = 0  #: of them, reached (the runner's success)
        box = env.single_action_space
        if unit:
            box = spaces.Box(-1.0, 1.0, box.shape, dtype=box.dtype)
        super().__init__(env.num_envs, env.single_observation_space, box)

    def seed(self, seed: int | None = None) -> list[int | None]:
        """The episodes are the study's (``seed`` of the constructor): the algorithm's seed sets its own
        streams only."""
        return [None] * self.num_envs

    def reset(self) -> np.ndarray:
        obs, infos = self.env.reset(seed=None if self.started else self.first_seed)
        self.started = True
        self.reset_infos = [{"seed": int(s)} for s in infos["seed"]]
        return obs

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = actions

    def step_wait(self):
        actions = self._actions
        if self.unit:
            actions = np.clip(np.asarray(actions, dtype=np.float64), -1.0, 1.0) * self.env.max_action
        obs, rewards, terminated, truncated, info = self.env.step(actions)
        dones = terminated | truncated
        infos: list[dict[str, Any]] = [{} for _ in range(self.num_envs)]
        self.interactions += self.num_envs
        for i in np.flatnonzero(dones):
            infos[i] = {"terminal_observation": obs[i].copy(), "TimeLimit.truncated": bool(truncated[i]),
                        "is_success": bool(info["success"][i]), "seed": int(info["seed"][i])}
        if dones.any():
            self.episodes += int(dones.sum())
            self.successes += int(info["success"][dones].sum())
            obs, _ = self.env.reset(options={"reset_mask": dones})
        return obs, rewards.astype(np.float32), dones, infos

    def close(self) -> None:
        self.env.close()

    def _indices(self, indices) -> list[int]:
        if indices is None:
            return list(range(self.num_envs))
        return [indices] if isinstance(indices, int) else list(indices)

    def get_attr(self, attr_name: str, indices=None) -> list[Any]:
        return [getattr(self.env, attr_name)] * len(self._indices(indices))

    def set_attr(self, attr_name: str, value: Any, indices=None) -> None:
        setattr(self.env, attr_name, value)

    def env_method(self, method_name: str, *method_args, indices=None, **method_kwargs) -> list[Any]:
        raise NotImplementedError("the sub-environments are rows of batched worlds: no method of one alone")

    def env_is_wrapped(self, wrapper_class, indices=None) -> list[bool]:
        return [False] * len(self._indices(indices))

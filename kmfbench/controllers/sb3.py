"""``sb3``: a trained Stable-Baselines3 policy as a controller (docs/rl.md).

The policy sees what it saw in training (``kmfbench/Reach-v0``, ``kmfbench train``): the
observed poses of the control points and their targets as the controller is given them,
flattened by :func:`kmfbench.controllers.observation.flat_observation`, the function the
environments build their observations with. At each step ``policy.predict(obs,
deterministic=True)`` gives the actions, which, clipped to ``+-max_action``, are the
increments (phase ``control``); a policy that acts in [-1, 1] (``actions: unit``, as
``kmfbench train`` trains them) has its actions clipped to [-1, 1] and scaled by
``max_action``. Like every model-free controller it sees nothing of the plant.

The policy is asked for one episode at a time by default: its float32 network gives a row
other last bits in a batch of another size (4e-8 in the final distances of
``kmfbench check-controller``'s batch), and an episode's result must not depend on the
episodes beside it. ``batched: true`` asks for the whole batch in one call (about 100 times
faster per episode; the results then depend on the batching in their last bits).

stable-baselines3 is an optional extra (``pip install 'kmfbench[rl]'``), imported when a
policy is loaded, never when this module is.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import torch

from kmfbench.controllers.base import Context, Controller, Phase
from kmfbench.controllers.observation import flat_observation
from kmfbench.controllers.params import Sb3Params
from kmfbench.errors import KmfbenchError

Tensor = torch.Tensor

ALGOS = ("ppo", "sac")  #: the algorithms whose policies load (their stable-baselines3 classes)
_LOADED: dict[tuple[str, str, int], Any] = {}  #: (file, algo, its mtime) -> the loaded model


def algo_class(algo: str) -> Any:
    """The stable-baselines3 class of ``algo`` (``ppo``: PPO, ``sac``: SAC)."""
    try:
        import stable_baselines3
    except ImportError:
        raise KmfbenchError("the sb3 controller needs stable-baselines3: pip install 'kmfbench[rl]'",
                            field="params.policy") from None
    if algo not in ALGOS:
        raise KmfbenchError(f"unknown algorithm '{algo}' (ppo or sac)", field="params.algo")
    return getattr(stable_baselines3, algo.upper())


def load_policy(path: str | Path, algo: str) -> Any:
    """The model saved at ``path`` by ``algo``, on the CPU (loaded once per file and its mtime)."""
    p = Path(path)
    if not p.is_file():
        raise KmfbenchError(f"no such policy file: {p}", field="params.policy")
    key = (str(p.resolve()), algo, p.stat().st_mtime_ns)
    if key not in _LOADED:
        cls = algo_class(algo)
        try:
            _LOADED[key] = cls.load(p, device="cpu")
        except Exception as e:  # a file of another algorithm, or no policy at all
            raise KmfbenchError(f"cannot load {p} as a {algo} policy ({type(e).__name__}: {e})".splitlines()[0],
                                field="params.policy") from None
    return _LOADED[key]


class Sb3(Controller):
    """A trained Stable-Baselines3 policy: the observation of ``kmfbench/Reach-v0`` in, the
    increments out (clipped to ``max_action``), every step a control step."""

    Params = Sb3Params

    def reset(self, obs: Tensor, targets: Tensor, ctx: Context) -> None:
        p = self.params
        if p.policy is None:
            raise KmfbenchError("sb3 has no policy: give params.policy (a .zip) or a study's trained: file",
                                field="params.policy")
        self.model = load_policy(p.policy, p.algo)
        want_obs, want_act = tuple(self.model.observation_space.shape), tuple(self.model.action_space.shape)
        have_obs, have_act = (2 * ctx.n_points * 8,), (ctx.n_actuators,)
        if (want_obs, want_act) != (have_obs, have_act):
            raise KmfbenchError(f"{p.policy} was trained on observations {want_obs} and actions {want_act}; these "
                                f"episodes have {have_obs} ({ctx.n_points} points) and {have_act} actuators",
                                field="params.policy")
        self.targets = targets

    def act(self, obs: Tensor, active: Tensor) -> tuple[Tensor, Tensor]:
        x = flat_observation(obs, self.targets).numpy()
        B, m = obs.shape[0], self.params.max_action
        if self.params.batched:
            actions, _ = self.model.predict(x, deterministic=True)
        else:  # one episode at a time: its actions the same bits in any batch (the runner's contract)
            actions = np.zeros((B, self.model.action_space.shape[0]), dtype=np.float32)
            for b in active.nonzero().flatten().tolist():
                actions[b] = self.model.predict(x[b:b + 1], deterministic=True)[0][0]
        a = torch.as_tensor(actions).to(torch.float64)
        a = a.clamp(-1.0, 1.0) * m if self.params.actions == "unit" else a.clamp(-m, m)
        cmd = a.to(device=obs.device, dtype=obs.dtype)
        return cmd, torch.full((B,), int(Phase.CONTROL), dtype=torch.long, device=obs.device)

    def observe(self, obs: Tensor, applied: Tensor, active: Tensor) -> None:
        pass

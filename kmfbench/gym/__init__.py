"""Gymnasium environments of kmfbench's reaching episodes (docs/gym.md).

Importing this package registers ``kmfbench/Reach-v0`` (:class:`~kmfbench.gym.env.ReachEnv`,
with :class:`~kmfbench.gym.vector.ReachVectorEnv` as its vector entry point)::

    import gymnasium
    import kmfbench.gym

    env = gymnasium.make("kmfbench/Reach-v0", robot="kmf9", chain_fractions=[0.33, 0.67, 1.0])
    envs = gymnasium.make_vec("kmfbench/Reach-v0", num_envs=64, robot="kmf9")

The environments' modules (and torch) are imported when one is made.
"""

from __future__ import annotations

import importlib
from typing import Any

import gymnasium

ENV_ID = "kmfbench/Reach-v0"


def register_envs() -> None:
    """Register ``kmfbench/Reach-v0`` with gymnasium (once)."""
    if ENV_ID not in gymnasium.registry:
        gymnasium.register(ENV_ID, entry_point="kmfbench.gym.env:ReachEnv",
                           vector_entry_point="kmfbench.gym.vector:ReachVectorEnv")


register_envs()

__all__ = ["ENV_ID", "ReachEnv", "ReachVectorEnv", "register_envs"]


_LAZY = {"ReachEnv": "kmfbench.gym.env", "ReachVectorEnv": "kmfbench.gym.vector"}  #: imported on first use


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

"""Robots: DH tables to URDF, URDF to batched kinematics, and the registry.

Importing this package loads no torch: :class:`Robot` (and the registry) load on first use.
"""

from __future__ import annotations

import importlib
from typing import Any

_LAZY = {"Robot": "kmfbench.robots.model", "load": "kmfbench.robots.registry",
         "resolve": "kmfbench.robots.registry", "robot_files": "kmfbench.robots.registry"}

__all__ = ["Robot", "load", "resolve", "robot_files"]


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

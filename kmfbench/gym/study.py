"""The study an environment's arguments name, planned by the study planner.

``gymnasium.make("kmfbench/Reach-v0", robot=..., **kwargs)`` names a study of one robot and
one task with random targets: the task's fields (``control_points``, ``chain_fractions``,
``start``, ``enabled``, ``change``), the random targets' range (``low``, ``high``) and the
study's settings of the plant (``world``, ``sigma``, ``budget``, ``noise``, ``actuation``,
``camera``, ``actuators``, ``limits``, ``dtype``, ``device``). :class:`ReachStudy` plans that
study with :func:`kmfbench.studies.plan.plan`, so that every check and message is the
planner's, and builds the episode of seed ``s`` with :func:`kmfbench.studies.build.episodes`:
episode 0 of the same study with ``seed: s``.
"""

from __future__ import annotations

import dataclasses
import json
import tempfile
from pathlib import Path
from typing import Any

import torch

from kmfbench.errors import KmfbenchError
from kmfbench.gym import ENV_ID
from kmfbench.inputs import did_you_mean
from kmfbench.studies import build
from kmfbench.studies import plan as planning
from kmfbench.studies.plan import Cell
from kmfbench.worlds.episodes import Episodes

TASK_NAME = "reach"  #: the task's name (an episode's streams are hashes of the seed with it)
#: the arguments that are the study's settings, the task's fields and the random targets' range
STUDY_KEYS = ("world", "sigma", "budget", "noise", "actuation", "camera", "actuators", "limits", "dtype", "device")
TASK_KEYS = ("control_points", "chain_fractions", "start", "enabled", "change")
TARGET_KEYS = ("low", "high")
#: a field of the planned study -> the argument it comes from
_FIELDS = (("tasks[0].targets.random.", ""), ("tasks[0].targets.random", "low"), ("tasks[0].", ""),
           ("robots[0]", "robot"), ("robots", "robot"))


def study_dict(robot: str, kwargs: dict[str, Any]) -> dict[str, Any]:
    """The study that ``robot`` and the environment's ``kwargs`` name (seed 0, one random
    target; the controller is a placeholder that no episode runs)."""
    known = ("robot", *STUDY_KEYS, *TASK_KEYS, *TARGET_KEYS)
    for key in kwargs:
        if key not in known:
            raise KmfbenchError(f"unknown argument '{key}' (known: {', '.join(known)})" + did_you_mean(key, known),
                                source=ENV_ID)
    random = {"count": 1, **{k: kwargs[k] for k in TARGET_KEYS if k in kwargs}}
    task = {"name": TASK_NAME, **{k: kwargs[k] for k in TASK_KEYS if k in kwargs}, "targets": {"random": random}}
    return {"name": "reach", "seed": 0, "robots": [robot], "controllers": [{"name": "broyden"}], "tasks": [task],
            "device": "cpu", "traces": "none", **{k: kwargs[k] for k in STUDY_KEYS if k in kwargs}}


def _argument(field: str | None) -> str | None:
    """The argument a field of the planned study comes from (``tasks[0].start`` -> ``start``)."""
    for prefix, name in _FIELDS:
        if field is not None and field.startswith(prefix):
            return name + field[len(prefix):]
    return field


def _plain(value: Any) -> Any:
    if hasattr(value, "tolist"):  # numpy and torch values
        return value.tolist()
    raise KmfbenchError(f"cannot read a {type(value).__name__} as a study value", source=ENV_ID)


def plan_cell(study: dict[str, Any]) -> Cell:
    """The one cell of ``study``, planned from a study file (raises :class:`KmfbenchError`
    naming the environment and the argument)."""
    text = json.dumps(study, default=_plain)  # JSON is YAML
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "reach.yaml"
        path.write_text(text)
        try:
            cells = planning.plan(path).cells
        except KmfbenchError as e:
            raise KmfbenchError(e.message, source=ENV_ID, field=_argument(e.field)) from None
    assert len(cells) == 1
    return cells[0]


class ReachStudy:
    """An environment's study, planned: its cell, the shapes of its episodes and the episodes
    of any seeds (B episodes of seeds ``seeds``, each that of :meth:`cell_for` its seed)."""

    def __init__(self, robot: str = "kmf9", **kwargs: Any):
        self.kwargs = {"robot": robot, **kwargs}
        self.cell = plan_cell(study_dict(robot, kwargs))
        try:
            probe, _ = build.episodes(self.cell, 0, 1)
        except KmfbenchError as e:
            raise KmfbenchError(e.message, source=ENV_ID, field=_argument(e.field) or "robot") from None
        self.points: list[str] = list(probe.points)
        self.actuators: list[str] = [probe.robot.joint_names[j] for j in probe.enabled]
        self.n, self.m = len(self.points), len(self.actuators)
        self.sigma, self.budget = probe.sigma, probe.budget
        self.dtype, self.device = probe.q0.dtype, probe.q0.device

    def cell_for(self, seed: int) -> Cell:
        """The cell of the study with ``seed: seed``: its episode 0 is the episode of ``seed``."""
        return dataclasses.replace(self.cell, spec=self.cell.spec.model_copy(update={"seed": int(seed)}))

    def episodes(self, seeds: list[int]) -> Episodes:
        """The episodes of ``seeds``, one row each, as one batch."""
        eps = [build.episodes(self.cell_for(s), 0, 1)[0] for s in seeds]
        return dataclasses.replace(eps[0], q0=torch.cat([e.q0 for e in eps]),
                                   targets=torch.cat([e.targets for e in eps]),
                                   seeds=[e.seeds[0] for e in eps])

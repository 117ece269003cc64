"""A study's controllers that run trained policies: ``{name: sb3, trained: PATH/trained.yaml}``
(docs/rl.md).

``trained.yaml`` is written by ``kmfbench train`` (:mod:`kmfbench.rl.train`): one policy per
robot, task and the values of the sweep axes that change the episodes. When a study is
planned, each cell of such a controller takes the policy of its robot, task, world and sweep
values (``params.policy``, with the algorithm, the action bound, how its actions scale and ``trained_steps``, the
interactions its training spent); the study's own row records the interactions of every
policy its cells run. A cell that the file has no policy for is an error naming the field; a
``trained.yaml`` not written yet, or a policy it lists that is not on disk (trained
elsewhere, or not yet: the policies of a committed report are not committed), is returned as
missing, which ``kmfbench validate`` reports and ``kmfbench run`` refuses
(:func:`kmfbench.studies.plan.check_policies`).

A relative ``trained:`` path is relative to the study file, but a bundled study's (one of
``kmfbench/data/studies``, a read-only template) to the current folder, where ``kmfbench
train`` writes (``reports/<study>-trained/`` by default).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from kmfbench import controllers, inputs
from kmfbench.controllers.params import Params, Sb3Params
from kmfbench.errors import KmfbenchError
from kmfbench.inputs import BUNDLED_STUDIES
from kmfbench.studies.schema import Study

TRAINED_FILE = "trained.yaml"  #: what ``kmfbench train`` writes beside its policies
#: the parts of a study a sweep may set without changing the episodes a policy is trained on
#: (the controllers' parameters, the model the references are handed, the study's seeds, which
#: training does not use, and how a run is batched, traced and placed)
NOT_EPISODES = ("controllers", "model", "seed", "seeds", "traces", "shard_size", "device")


def episode_axes(study: Study) -> list[str]:
    """The sweep axes that change the episodes a policy meets (a path outside
    :data:`NOT_EPISODES`): a policy is trained for each of their values."""
    out = []
    for name, axis in study.sweep.items():
        paths = [path for _, value in axis.labelled() for path, _ in axis.settings(value)]
        if any(path.split(".")[0].split("[")[0] not in NOT_EPISODES for path in paths):
            out.append(name)
    return out


def trained_path(trained: str, source: str) -> Path:
    """Where ``trained:`` points: relative to the study file, a bundled study's to the current folder."""
    path = Path(trained)
    if path.is_absolute():
        return path
    folder = Path(source).resolve().parent
    return path if folder == BUNDLED_STUDIES.resolve() else Path(source).parent / path


@dataclass
class Missing:
    """A policy that a trained controller's cells run and that is not on disk, or the
    ``trained.yaml`` itself (``policy`` None: not written yet)."""

    field: str  #: ``controllers[i].trained``
    trained: Path  #: the trained.yaml that lists it
    policy: Path | None

    def __str__(self) -> str:
        if self.policy is None:
            return f"no such file: {self.trained}"
        return f"{self.trained}: no such policy file: {self.policy}"


def load(path: Path, source: str, field: str) -> dict[str, Any]:
    """A ``trained.yaml`` (on disk), read and checked for its shape."""
    data = inputs.load_yaml(path)
    if not isinstance(data, dict) or not isinstance(data.get("policies"), list):
        raise KmfbenchError(f"{path} is no trained.yaml of kmfbench train (it has no policies)", source=source,
                            field=field)
    return data


def _entry(data: dict, path: Path, cell: Any, axes: list[str], source: str, field: str) -> dict[str, Any]:
    """The policy of the cell's robot, task, world and sweep values."""
    for e in data["policies"]:
        if not isinstance(e, dict):
            continue
        if e.get("robot") == cell.robot and e.get("task") == cell.task.name and e.get("world", "kinematic") == \
                cell.world and all(cell.sweep.get(k) == v for k, v in (e.get("sweep") or {}).items()):
            if list(e.get("points") or []) != list(cell.points):
                raise KmfbenchError(f"{path}: the policy {e.get('policy')} controls {e.get('points')}, the cell "
                                    f"{cell.points}", source=source, field=field)
            return e
    where = "".join(f", {k} = {cell.sweep[k]}" for k in axes if k in cell.sweep)
    raise KmfbenchError(f"{path} has no policy of {cell.robot}, task {cell.task.name}, world {cell.world}{where} "
                        f"(train it with kmfbench train)", source=source, field=field)


def resolve(study: Study, cells: list, params: list[Params], source: str,
            use_trained: bool = True) -> tuple[list[Params], list[Missing]]:
    """Each cell of a controller with ``trained:`` given its policy (its ``params`` and
    ``controller.params``, which a sealed controller is made from); the study's rows'
    parameters returned, a trained row's with the interactions of every policy its cells run,
    and the policies listed but not on disk. An ``sb3`` row with neither a policy nor
    ``trained:`` is an error. ``use_trained`` false (the tuning split, ``kmfbench train``):
    the ``trained:`` files are not read."""
    out, missing = list(params), []
    for ci, spec in enumerate(study.controllers):
        field = f"controllers[{ci}].trained"
        own = params[ci]
        if spec.trained is None:
            if isinstance(own, Sb3Params) and own.policy is None:
                raise KmfbenchError("give the policy (a .zip) or trained: (a trained.yaml of kmfbench train)",
                                    source=source, field=f"controllers[{ci}].params.policy")
            continue
        if not use_trained:
            continue
        if not isinstance(own, Sb3Params):
            raise KmfbenchError(f"controller '{spec.name}' runs no trained policy (sb3 does)", source=source,
                                field=field)
        if spec.tuned is not None:
            raise KmfbenchError("give trained: or tuned:, not both", source=source, field=field)
        if "policy" in spec.params:
            raise KmfbenchError("trained: gives each cell its policy: drop params.policy", source=source,
                                field=f"controllers[{ci}].params.policy")
        path = trained_path(spec.trained, source)
        if not path.is_file():  # not trained yet: run refuses, validate says so
            missing.append(Missing(field=field, trained=path, policy=None))
            continue
        data = load(path, source, field)
        axes = episode_axes(study)
        # how its policies act: a trained.yaml written before `actions` was recorded acted in the box
        how = {"algo": data.get("algorithm"), "max_action": data.get("max_action", 0.2),
               "actions": data.get("actions", "box")}
        spent: dict[str, int] = {}
        for cell in cells:
            if cell.label != spec.display:
                continue
            e = _entry(data, path, cell, axes, source, field)
            policy = (path.parent / str(e.get("policy"))).resolve()
            if not policy.is_file() and all(m.policy != policy for m in missing):
                missing.append(Missing(field=field, trained=path, policy=policy))
            spent[str(policy)] = int(e.get("interactions") or 0)
            values = controllers.merged({**how, "policy": str(policy), "trained_steps": spent[str(policy)]},
                                        cell.controller.params)  # the cell's own: a sweep may set some
            cell.params = controllers.params_for(spec.name, values, field=f"controllers[{ci}].params")
            cell.controller = cell.controller.model_copy(update={"params": values})
        row = controllers.merged({**how, "trained_steps": sum(spent.values())}, spec.params)
        out[ci] = controllers.params_for(spec.name, row, field=f"controllers[{ci}].params")
    return out, missing

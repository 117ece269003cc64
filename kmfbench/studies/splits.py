"""The fair protocol's inputs (docs/tuning.md): a study's ``split`` (the study on its tuning or
its test part, the split checked), and the ``tuned:`` files its controllers name (written by
``kmfbench tune``, :mod:`kmfbench.studies.tuning`): a shipped one by name, or a path relative
to the study."""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

from kmfbench import inputs
from kmfbench.errors import KmfbenchError
from kmfbench.studies.schema import ControllerSpec, Study

TUNED = "tuned"  #: the package's data folder of shipped tuned files (``tuned: fair``)


def tuned_path(tuned: str, source: str) -> Path:
    """A ``tuned:`` file: a shipped one by name (``fair``: ``kmfbench/data/tuned/fair.yaml``),
    else a path relative to the study file."""
    if "/" not in tuned and not tuned.endswith((".yaml", ".yml")):
        from importlib import resources

        return Path(str(resources.files("kmfbench") / "data" / TUNED / f"{tuned}.yaml"))
    path = Path(tuned)
    return path if path.is_absolute() else Path(source).parent / path


def tuned_entry(spec: ControllerSpec, source: str, field: str) -> dict[str, Any]:
    """The entry of a ``tuned.yaml`` (``spec.tuned``) for the controller (by its label, else
    its name): ``params``, or ``per`` (a sweep axis) and ``values`` (its params per value)."""
    path = tuned_path(spec.tuned, source)
    if not path.is_file():
        raise KmfbenchError(f"no such file: {path}", source=source, field=field)
    data = inputs.load_yaml(path)
    found = (data.get("controllers") or {}) if isinstance(data, dict) else {}
    for key in (spec.display, spec.name):
        entry = found.get(key)
        if isinstance(entry, dict) and (isinstance(entry.get("params"), dict) or isinstance(entry.get("values"), dict)):
            if entry.get("preset", spec.name) != spec.name:
                raise KmfbenchError(f"{path} tuned '{key}' as the controller '{entry.get('preset')}', not "
                                    f"'{spec.name}'", source=source, field=field)
            return entry
    raise KmfbenchError(f"{path} has no tuned parameters of '{spec.display}' (it has: "
                        f"{', '.join(found) or 'none'})", source=source, field=field)


def split_raw(study: Study, raw: dict, part: str, source: str) -> dict:
    """The study file's data on one part of its split: its robots, seed and random-target
    counts; the split checked (another seed for the test split, a robot it holds out)."""
    split = study.split
    if split.test.seed == split.tune.seed:
        raise KmfbenchError(f"the test split's seed is the tuning split's ({split.test.seed}): the same targets "
                            "and streams; give it another", source=source, field="split.test.seed")
    if not set(split.test.robots) - set(split.tune.robots):
        raise KmfbenchError("the test split holds out no robot: name at least one that the tuning split does not "
                            "have", source=source, field="split.test.robots")
    chosen = getattr(split, part)
    data = copy.deepcopy(raw)
    data["robots"], data["seed"] = list(chosen.robots), chosen.seed
    if chosen.count is not None:
        for task in data.get("tasks", []):
            random = (task.get("targets") or {}).get("random") if isinstance(task, dict) else None
            if isinstance(random, dict):
                random["count"] = chosen.count
    return data

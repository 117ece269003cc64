"""``kmfbench tune``: every model-free controller of a study tuned with the same budget on the
study's tuning split (``split.tune``), by Optuna's seeded TPE sampler.

Each trial runs every cell of the tuning split for one controller with the trial's parameters
(each cell one batch), and scores it by the **objective**: the mean over the split's episodes
of the steps to success, a failure counted as twice the budget (:func:`score`), so that
success and speed both count and a failure weighs more than the slowest success. Every
controller gets ``trials`` trials on the same episodes (a controller that runs fewer
episodes, ``episodes:``, is refused); the first trial of each is its preset's own values, so
that the best is never worse than the preset on the tuning split. Its search space is the
controller's (:func:`kmfbench.controllers.search_space`); one with none is evaluated once at
its own values and says so. The model-based references are not tuned (they have the model),
nor a controller that names a ``tuned:`` file already (the rows that run the result) or a
``trained:`` one (its policies are trained by ``kmfbench train``).

The trials are kept in an Optuna storage (``--storage``; default SQLite in the output folder),
so that a tune stopped (Ctrl-C) keeps the trials done and resumes where it stopped.
``tuned.yaml`` records per controller its best parameters, the objective there and at the
preset's values, the trials spent and the space; and the split, the sampler's seed and the
commit. A study names it: ``controllers: [{name: kmf, tuned: tuned.yaml}]``.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from pathlib import Path
from typing import Any

import yaml

from kmfbench import controllers
from kmfbench.errors import KmfbenchError
from kmfbench.studies import plan as planning
from kmfbench.studies.provenance import _git

OBJECTIVE = ("the mean over the tuning split's episodes of the steps to success, a failure counted as twice "
             "the budget")


def score(rows: list[dict], budget: int) -> float:
    """The objective of a trial's episode rows (``success``, ``steps``): lower is better."""
    return sum(float(r["steps"]) if r["success"] else 2.0 * budget for r in rows) / len(rows)


def nested(flat: dict[str, Any]) -> dict[str, Any]:
    """``{"a.b": 1}`` -> ``{"a": {"b": 1}}``."""
    out: dict[str, Any] = {}
    for path, v in flat.items():
        d = out
        *head, last = path.split(".")
        for k in head:
            d = d.setdefault(k, {})
        d[last] = v
    return out


def _at(params: dict[str, Any], path: str) -> Any:
    for k in path.split("."):
        params = params[k]
    return params


def tune(study: str | Path, out: Path, trials: int, seed: int = 0, storage: str | None = None,
         echo: Callable[[str], None] = print, per: str | None = None,
         only: list[str] | None = None) -> dict[str, Any]:
    """Tune the study's model-free controllers; writes ``out/tuned.yaml`` and returns its data.
    ``per``: a sweep axis; each controller is tuned apart for each of its values (on that value's
    cells of the tuning split, the same trials for each). ``only``: the labels of the controllers
    to tune (the others left for another process on the same storage)."""
    import optuna

    from kmfbench.studies.cells import run_shard

    if trials < 1:
        raise KmfbenchError("at least 1 trial", field="--trials")
    p = planning.plan(study, part="tune")
    if p.study.split is None:
        raise KmfbenchError("the study has no split: give it split: {tune: {robots, seed, count}, test: {...}} "
                            "to tune on targets and robots that the test does not use", source=p.source,
                            field="split")
    if per is not None and per not in p.study.sweep:
        raise KmfbenchError(f"no sweep axis '{per}' (the study's: {', '.join(p.study.sweep) or 'none'})",
                            source=p.source, field="--per")
    planning.check_kinematics(p)
    free = [(ci, spec) for ci, spec in enumerate(p.study.controllers)
            if not controllers.needs_model(spec.name) and spec.tuned is None and spec.trained is None]
    if only:
        unknown = [o for o in only if o not in {spec.display for _, spec in free}]
        if unknown:
            raise KmfbenchError(f"no model-free controller '{unknown[0]}' to tune (the study's: "
                                f"{', '.join(spec.display for _, spec in free)})", source=p.source,
                                field="--controller")
        free = [(ci, spec) for ci, spec in free if spec.display in only]
    if not free:
        raise KmfbenchError("no model-free controller to tune (the references have the model)", source=p.source,
                            field="controllers")
    for ci, spec in free:
        if spec.episodes is not None:
            raise KmfbenchError("a controller tuned on fewer episodes than the others would not have the same "
                                "budget: drop episodes", source=p.source, field=f"controllers[{ci}].episodes")
    out.mkdir(parents=True, exist_ok=True)
    storage = storage or f"sqlite:///{(out / 'tune.db').resolve()}"
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    budget = p.study.budget
    values = [None] if per is None else [label for label, _ in p.study.sweep[per].labelled()]
    found: dict[str, Any] = {}
    interrupted = False
    for ci, spec in free:
        space = controllers.search_space(spec.name)
        own = p.params[ci].model_dump()
        per_value: dict[str, Any] = {}
        for value in values:
            cells = [c for c in p.cells if c.label == spec.display and (value is None or c.sweep[per] == value)]
            name = f"{p.study.name}:{spec.display}" + ("" if value is None else f":{per}={value}")
            label = spec.display if value is None else f"{spec.display} ({per} = {value})"
            entry, interrupted = _optimize(optuna, name, storage, seed, trials, space, own, spec, cells, budget,
                                           label, echo, run_shard)
            if entry is not None:
                per_value[value] = entry
            if interrupted or entry is None:
                break
        if per_value:
            common = {"preset": spec.name}
            if per is None:
                entry = {**common, **per_value[None]}
            else:
                entry = {**common, "per": per, "values": per_value}
            entry["space"] = {k: {"low": lo, "high": hi, "log": log} for k, (lo, hi, log) in space.items()} or None
            entry["note"] = None if space else ("no search space declared: evaluated at its own values, tuned "
                                                "over nothing")
            found[spec.display] = entry
        if interrupted:
            break
    data = {
        "study": p.study.name,
        "split": p.study.split.tune.model_dump(),
        "objective": OBJECTIVE,
        "budget": budget,
        "sampler": {"name": "TPESampler", "seed": seed},
        "trials_per_controller": trials,
        "per": per,
        "storage": storage,
        "commit": _git("rev-parse", "HEAD"),
        "interrupted": interrupted,
        "controllers": found,
    }
    text = yaml.safe_dump(data, sort_keys=False, allow_unicode=True)
    tmp = out / "tuned.yaml.tmp"
    tmp.write_text(text)
    tmp.replace(out / "tuned.yaml")
    return data


def _optimize(optuna, name, storage, seed, trials, space, own, spec, cells, budget, label, echo, run_shard):
    """One controller's trials on ``cells``: its best entry (None where no trial completed) and
    whether a Ctrl-C stopped them (the trials done kept)."""
    episodes = sum(c.n_episodes for c in cells)

    def evaluate(values: dict[str, Any]) -> float:
        over = controllers.merged(spec.params, nested(values))
        params = controllers.params_for(spec.name, over)
        rows = []
        for cell in cells:
            c = dataclasses.replace(cell, params=params, controller=spec.model_copy(update={"params": over}))
            rows += run_shard(planning.Shard(c, 0, 0, c.n_episodes)).results
        return score(rows, budget)

    opt = optuna.create_study(study_name=name, storage=storage, load_if_exists=True, direction="minimize",
                              sampler=optuna.samplers.TPESampler(seed=seed))
    done = [t for t in opt.trials if t.state == optuna.trial.TrialState.COMPLETE]
    if not done:
        opt.enqueue_trial({k: float(_at(own, k)) for k in space}, skip_if_exists=True)

    def objective(trial) -> float:
        return evaluate({k: trial.suggest_float(k, lo, hi, log=log) for k, (lo, hi, log) in space.items()})

    def progress(study_, trial) -> None:
        n = len([t for t in study_.trials if t.state == optuna.trial.TrialState.COMPLETE])
        echo(f"{label}: trial {n}/{trials}: {trial.value:.2f} (best {study_.best_value:.2f})")

    todo = (trials if space else 1) - len(done)
    interrupted = False
    try:
        if todo > 0:
            opt.optimize(objective, n_trials=todo, callbacks=[progress], catch=())
    except KeyboardInterrupt:
        interrupted = True
    complete = [t for t in opt.trials if t.state == optuna.trial.TrialState.COMPLETE]
    if not complete:
        return None, interrupted
    best = min(complete, key=lambda t: (t.value, t.number))
    first = min(complete, key=lambda t: t.number)
    entry = {
        "params": controllers.merged(spec.params, nested(dict(best.params))),
        "objective": round(float(best.value), 6),
        "objective_at_preset": round(float(first.value), 6) if first.number == 0 else None,
        "trials": len(complete),
        "episodes_per_trial": episodes,
    }
    return entry, interrupted

"""Expanding a study into cells: every check of a study, before anything is written.

A cell is one (sweep point, robot, controller, task); its episodes (one per seed, or one
per random target) run in shards. Everything a cell needs is plain data (picklable), so
that a cell can be sent to another process, with its controller's parameters resolved
and validated here, once; :mod:`kmfbench.studies.build` builds the tensors where it runs.
All checks that need a robot (link and joint names, vector lengths, controller
parameters) happen here, on the robots' structure (:mod:`kmfbench.robots.structure`) and
the controllers' and worlds' parameter models: planning imports no torch (``kmfbench
validate`` runs in a fraction of a second) unless the study names a user's controller or
world, or a CUDA device.
"""

from __future__ import annotations

import copy
import functools
import itertools
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from kmfbench import contract, controllers, inputs, worlds
from kmfbench.controllers.params import Params
from kmfbench.errors import KmfbenchError
from kmfbench.inputs import BUNDLED_STUDIES
from kmfbench.robots import registry
from kmfbench.robots.structure import Structure
from kmfbench.studies import schema, trained
from kmfbench.studies.fields import _at_sweep, set_path  # noqa: F401 (set_path: the planner's, re-exported)
from kmfbench.studies.schema import DEVICE_PATTERN, ControllerSpec, Study, Task
from kmfbench.studies.splits import split_raw, tuned_entry  # noqa: F401 (re-exported)
from kmfbench.studies.tasks import check_task, control_points

if TYPE_CHECKING:
    from kmfbench.controllers.base import Controller


@dataclass
class Cell:
    """One cell of a study: the validated study it belongs to (with the cell's sweep values
    applied), its robot, controller and task (picklable). The study's settings are read
    from ``spec`` (``cell.budget`` is ``cell.spec.budget``), never copied."""

    index: int
    spec: Study  #: the study, its sweep values applied
    robot: str  #: registry name or URDF path, as in the study
    controller: ControllerSpec
    params: Params | None  #: its parameters: preset, overrides and defaults, validated
    task: Task
    sweep: dict[str, str] = field(default_factory=dict)  #: column -> label of the value
    requested_device: str = "cpu"  #: the torch device as the study (or ``--device``) gives it
    points: list[str] = field(default_factory=list)  #: the task's control points on the robot, as planned
    traces: str = field(init=False)  #: the study's traces, ``auto`` resolved for this cell

    def __post_init__(self) -> None:
        traces = self.spec.traces
        if traces == "auto":  # full traces where they stay small
            traces = "full" if self.n_episodes <= contract.FULL_TRACES_UP_TO else "summary"
        self.traces = traces

    study = property(lambda self: self.spec.name, doc="the study's name")
    seed = property(lambda self: self.spec.seed, doc="the study's seed")
    seeds = property(lambda self: self.spec.seed_list(), doc="the study's seeds (for fixed targets)")
    budget = property(lambda self: self.spec.budget)
    sigma = property(lambda self: self.spec.sigma)
    noise_mm = property(lambda self: self.spec.noise.mm)
    noise_deg = property(lambda self: self.spec.noise.deg)
    limits = property(lambda self: self.spec.limits)
    world = property(lambda self: self.spec.world.name, doc="the world's name")
    world_settings = property(lambda self: self.spec.world.settings, doc="and its settings")
    model = property(lambda self: self.spec.model, doc="what the model-based references are handed")
    gain_error = property(lambda self: self.spec.actuation.gain_error, doc="the nuisances")
    actuation_noise = property(lambda self: self.spec.actuation.noise)
    backlash = property(lambda self: self.spec.actuation.backlash)
    camera = property(lambda self: self.spec.camera)
    actuators = property(lambda self: self.spec.actuators)
    shard_size = property(lambda self: self.spec.shard_size, doc="episodes per batch at most")
    dtype = property(lambda self: self.spec.dtype)

    @property
    def label(self) -> str:
        return self.controller.display

    @property
    def device(self) -> str:
        """The torch device the cell runs on: ``auto`` resolved where it is asked (where it runs)."""
        return resolve_device(self.requested_device)

    @property
    def controller_class(self) -> type[Controller]:
        """The class the controller's name resolves to (imported on first use)."""
        return controllers.lookup(self.controller.name)[0]

    def make_controller(self) -> Controller:
        """A fresh instance of the cell's controller with its parameters (sealed where the study says)."""
        if self.controller.sealed:
            from kmfbench.sealed import SealedController

            return SealedController(self.controller.name, self.controller.params)
        return self.controller_class(self.params)

    @property
    def n_episodes(self) -> int:
        return len(self.ids)

    @property
    def ids(self) -> list[int]:
        """The ``seed`` column of each episode, in order: the target's index for random
        targets, else the study's seeds (the first ``controller.episodes`` of them where set)."""
        t = self.task.targets
        ids = list(range(t.random.count)) if t.random is not None else list(self.seeds)
        return ids[:self.controller.episodes] if self.controller.episodes else ids

    def shards(self) -> list[Shard]:
        """The cell's episodes in batches of at most ``shard_size``, in order."""
        n = self.n_episodes
        return [Shard(self, i, lo, min(lo + self.shard_size, n))
                for i, lo in enumerate(range(0, n, self.shard_size))]


@dataclass
class Shard:
    """Episodes ``lo`` to ``hi - 1`` of a cell: the unit of work of an executor."""

    cell: Cell
    index: int
    lo: int
    hi: int


@dataclass
class Plan:
    study: Study
    source: str
    cells: list[Cell]
    params: list[Params]  #: the validated parameters of each of the study's controllers
    untrained: list[trained.Missing] = field(default_factory=list)  #: trained files not on disk

    @property
    def n_episodes(self) -> int:
        return sum(c.n_episodes for c in self.cells)


# ------------------------------------------------------------------------ plan


def study_path(path: str | Path) -> Path:
    """A study file, or the name of a bundled study (``paper-robustness``) -> its path."""
    p = Path(path)
    if not p.exists() and p.suffix == "" and len(p.parts) == 1 and (BUNDLED_STUDIES / f"{p}.yaml").is_file():
        return BUNDLED_STUDIES / f"{p}.yaml"
    if not p.exists() and p.suffix == "" and len(p.parts) == 1:
        names = sorted(q.stem for q in BUNDLED_STUDIES.glob("*.yaml"))
        raise KmfbenchError(f"no such file or bundled study (bundled: {', '.join(names)})"
                            + inputs.did_you_mean(str(p), names), source=str(p))
    return p


def load(path: str | Path) -> tuple[Study, dict]:
    path = study_path(path)
    raw = inputs.load_yaml(path)
    return inputs.parse(Study, raw, str(path)), raw


def resolve_device(spec: str, field: str = "device", source: str | None = None) -> str:
    """A study's ``device`` as a torch device on this machine: ``auto`` is CUDA where it is
    available, else the CPU; a CUDA device that is not there is an error."""
    if not re.fullmatch(DEVICE_PATTERN, spec):
        raise KmfbenchError(f"unknown device '{spec}' (auto, cpu, cuda or cuda:N)", source=source, field=field)
    if spec == "cpu":
        return spec
    return _resolved(spec, field, source)


@functools.cache
def _resolved(spec: str, field: str, source: str | None) -> str:
    import torch

    if spec == "auto":
        return "cuda" if torch.cuda.is_available() else "cpu"
    if not torch.cuda.is_available():
        raise KmfbenchError(f"device '{spec}': this machine has no CUDA device that torch can use "
                            "(use cpu or auto)", source=source, field=field)
    index = int(spec.partition(":")[2] or 0)
    if index >= torch.cuda.device_count():
        raise KmfbenchError(f"device '{spec}': this machine has {torch.cuda.device_count()} CUDA devices",
                            source=source, field=field)
    return spec


def plan(path: str | Path, device: str | None = None, controllers: bool = True, part: str = "test") -> Plan:
    """Validate a study file (or a bundled study by name) and expand it into cells (raises
    :class:`KmfbenchError`). ``device`` replaces the study's device (``--device``).
    ``controllers=False`` leaves the controllers unresolved (their cells' class and
    parameters ``None``): enough to rebuild the episodes of a run whose controller or
    parameters are not at hand here (the report's pose figure). A study with a ``split`` is
    planned on its ``part``: ``test`` (what ``kmfbench run`` runs) or ``tune``."""
    path = study_path(path)
    source = str(path)
    study, raw = load(path)
    if study.split is not None:
        raw = split_raw(study, raw, part, source)
        study = inputs.parse(Study, raw, source)
    if device is not None:
        resolve_device(device, field="--device")
        raw = {**raw, "device": device}
        study = study.model_copy(update={"device": device})
    if study.device != "auto":  # (auto is resolved where the cells run)
        resolve_device(study.device, source=source)
    axes = list(study.sweep.items())
    cells: list[Cell] = []
    robots: dict[str, Structure] = {}
    checked: Checked = {}  # each controller looked up once
    for combo in itertools.product(*[axis.labelled() for _, axis in axes]):
        labels = {name: label for (name, _), (label, _) in zip(axes, combo)}
        where = ", ".join(f"{n} = {lab}" for n, lab in labels.items())
        variant = study
        if axes:
            data = copy.deepcopy(raw)
            data.pop("sweep", None)
            for (name, axis), (_, value) in zip(axes, combo):
                try:
                    for path, v in axis.settings(value):
                        set_path(data, path, v)
                except ValueError as e:
                    raise KmfbenchError(str(e), source=source, field=f"sweep.{name}.path") from None
            try:
                variant = inputs.parse(Study, data, source)
            except KmfbenchError as e:
                raise _at_sweep(e, axes, combo, source, where) from None
        try:
            cells += _cells(variant, labels, robots, checked, source, start=len(cells), device=study.device,
                            controllers=controllers, use_tuned=part != "tune")
        except KmfbenchError as e:
            if not axes:
                raise
            raise _at_sweep(e, axes, combo, source, where) from None
    params = [_check_controller(spec, ci, source, checked, part != "tune")[1]
              for ci, spec in enumerate(study.controllers)] \
        if controllers else []
    missing: list[trained.Missing] = []
    if controllers:  # each cell of a controller with trained: its policy (not on the tuning split)
        params, missing = trained.resolve(study, cells, params, source, use_trained=part != "tune")
    return Plan(study=study, source=source, cells=cells, params=params, untrained=missing)


def _cells(variant: Study, labels: dict[str, str], robots: dict[str, Structure],
           checked: Checked, source: str,
           start: int, device: str, controllers: bool = True, use_tuned: bool = True) -> list[Cell]:
    cells = []
    try:
        worlds.settings_for(variant.world.name, variant.world.settings, field="world")
        _, world_check = worlds.spec(variant.world.name, field="world")
    except KmfbenchError as e:
        raise e.at(source=source) from None
    resolved = [_check_controller(spec, ci, source, checked, use_tuned, labels) if controllers else (None, None)
                for ci, spec in enumerate(variant.controllers)]
    model = variant.model
    if model.kind == "true" and variant.world.name == "physics":
        raise KmfbenchError("the physics world has no true kinematic model to hand over (its arm sags under "
                            "gravity on soft servos): its references get the nominal one", source=source,
                            field="model.kind")
    if model.gravity and variant.world.name != "physics":
        raise KmfbenchError(f"the {variant.world.name} world has no gravity for the references to compensate "
                            "(world: physics)", source=source, field="model.gravity")
    if model.mass and not model.gravity:
        raise KmfbenchError("a mass error is an error of the masses the references compensate gravity with: "
                            "give gravity: true", source=source, field="model.mass")
    for ri, robot_name in enumerate(variant.robots):
        if robot_name not in robots:
            robots[robot_name] = _robot(robot_name, source, f"robots[{ri}]")
        robot = robots[robot_name]
        if robot.continuum and model.gravity:
            raise KmfbenchError(f"{robot.name} is a continuum robot: its tendons have no servos to compensate "
                                "gravity with", source=source, field="model.gravity")
        theirs = schema.CONTINUUM_ERRORS if robot.continuum else (*schema.RIGID_ERRORS, *schema.MASS_ERRORS)
        wrong = [k for k, v in model.errors().items() if v and k not in (*theirs, *schema.BASE_ERRORS)]
        if wrong:
            kind = "a continuum robot" if robot.continuum else "a rigid chain"
            raise KmfbenchError(f"{robot.name} is {kind}: its model has no {wrong[0]} (its errors: "
                                f"{', '.join((*theirs, *schema.BASE_ERRORS))})", source=source,
                                field=f"model.{wrong[0]}")
        for ci, spec in enumerate(variant.controllers):
            check, params = resolved[ci]
            for ti, task in enumerate(variant.tasks):
                check_task(task, robot, f"tasks[{ti}]", source)
                problem = world_check(robot, task)
                if problem is not None:
                    field = f"robots[{ri}]" if problem[0] == "robot" else f"tasks[{ti}].{problem[0]}"
                    raise KmfbenchError(f"{problem[1]} (world {variant.world.name})", source=source, field=field)
                problem = check(params, len(control_points(task, robot))) if check is not None else None
                if problem is not None:
                    raise KmfbenchError(f"{problem[1]} (in {task.name})", source=source,
                                        field=f"controllers[{ci}].params.{problem[0]}")
                cells.append(Cell(index=start + len(cells), spec=variant, robot=robot_name, controller=spec,
                                  params=params, task=task, sweep=labels, requested_device=device,
                                  points=control_points(task, robot)))
    return cells


def _robot(name: str, source: str, field: str) -> Structure:
    try:
        return registry.structure(name, field=field)
    except KmfbenchError as e:
        raise e.at(source=source, field=field) from None


Checked = dict[tuple[int, str], tuple["controllers.Check | None", Params]]  #: (index, spec) -> check, params


def _check_controller(spec: ControllerSpec, i: int, source: str, checked: Checked, use_tuned: bool = True,
                      labels: dict[str, str] | None = None) -> tuple[controllers.Check | None, Params]:
    """The controller's ``check`` (None for a preset) and its validated parameters, looked up
    once per controller and parameters (``checked``: a sweep's variants share them); errors
    name the study's field (``controllers[i].name`` for a name that resolves to no controller).
    A controller tuned per sweep axis (``kmfbench tune --per``) takes the parameters of its
    cell's value of that axis (``labels``); without labels (the study's own row), its preset's."""
    field = f"controllers[{i}].tuned"
    entry = tuned_entry(spec, source, field) if spec.tuned is not None and use_tuned else None
    value = None
    if entry is not None and entry.get("per") is not None and labels is not None:
        axis = entry["per"]
        if axis not in labels:
            raise KmfbenchError(f"{spec.tuned} was tuned per {axis}, a sweep axis this study does not have",
                                source=source, field=field)
        value = labels[axis]
    key = (i, spec.model_dump_json(), use_tuned, value)
    if key not in checked:
        try:
            _, _, check = controllers.spec(spec.name, field=f"controllers[{i}].name")
            if spec.sealed and controllers.needs_model(spec.name, field=f"controllers[{i}].name"):
                raise KmfbenchError(f"controller '{spec.name}' needs the model (needs_model): it cannot run "
                                    "sealed; drop 'sealed: true'", field=f"controllers[{i}].sealed")
            overrides = spec.params
            if entry is not None and (entry.get("per") is None or value is not None):
                found = entry if value is None else (entry.get("values") or {}).get(value)
                if not isinstance(found, dict) or not isinstance(found.get("params"), dict):
                    raise KmfbenchError(f"{spec.tuned} has no tuned parameters of '{spec.display}' at "
                                        f"{entry['per']} = {value}", field=field)
                overrides = controllers.merged(found["params"], spec.params)
            checked[key] = check, controllers.params_for(spec.name, overrides, field=f"controllers[{i}].params")
        except KmfbenchError as e:
            raise e.at(source=source) from None
    return checked[key]


def check_kinematics(plan: Plan) -> None:
    """Build every robot's kinematics (torch, pytorch-kinematics): what a file's structure
    passes and its kinematics refuse is an error here, before a run writes anything."""
    for name in dict.fromkeys(c.robot for c in plan.cells):
        try:
            registry.load(name)
        except KmfbenchError as e:
            field = f"robots[{plan.study.robots.index(name)}]" if name in plan.study.robots else "robots"
            raise e.at(source=plan.source, field=field) from None


def check_policies(plan: Plan) -> None:
    """Every trained policy the cells run is on disk: else an error naming the controller,
    before a run writes anything."""
    if plan.untrained:
        m = plan.untrained[0]
        more = f" (and {len(plan.untrained) - 1} more)" if len(plan.untrained) > 1 else ""
        raise KmfbenchError(f"{m}{more}; train it with kmfbench train (docs/rl.md)", source=plan.source,
                            field=m.field)


def resolved_points(plan: Plan) -> list[dict]:
    """The links each task controls on each robot, once per distinct set: ``{task, robot,
    links}``, with ``where`` (the values of the sweep axes that give them) where a sweep
    varies them (only the axes that change the links are named)."""
    groups: dict[tuple[str, str], list[Cell]] = {}
    for c in plan.cells:
        groups.setdefault((c.task.name, c.robot), []).append(c)
    out = []
    for (task, robot), cells in groups.items():
        sets = list(dict.fromkeys(tuple(c.points) for c in cells))
        if len(sets) == 1:
            out.append({"task": task, "robot": robot, "links": list(sets[0])})
            continue
        axes = [k for k in cells[0].sweep
                if any(len({tuple(c.points) for c in cells if c.sweep[k] == v}) < len(sets)
                       for v in {c.sweep[k] for c in cells})]
        for links in sets:
            where = list(dict.fromkeys(", ".join(f"{k} = {c.sweep[k]}" for k in axes)
                                       for c in cells if tuple(c.points) == links))
            out.append({"task": task, "robot": robot, "links": list(links), "where": where})
    return out


def cell_points(cell: Cell) -> list[str]:
    """The control points of a cell's task on its robot (as planned)."""
    return cell.points or control_points(cell.task, registry.structure(cell.robot))



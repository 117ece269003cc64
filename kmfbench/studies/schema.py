"""The study file: pydantic models, unknown keys rejected.

A study names robots, controllers (registry presets with parameter overrides) and tasks;
a sweep turns any field into a grid axis. Every (robot, controller, task, sweep point)
is a cell; a cell runs its episodes as one batch. See ``studies/*.yaml`` for examples
and ``docs`` in the README for every field.
"""

from __future__ import annotations

import fnmatch
from typing import Any, Literal

from pydantic import Field, field_validator, model_validator

from kmfbench.contract import DEFAULT_BUDGET, DEFAULT_SIGMA, FULL_TRACES_UP_TO, SHARD_SIZE
from kmfbench.studies.world_schema import (  # noqa: F401 (re-exported: the study file's sections)
    BASE_ERRORS,
    CONTINUUM_ERRORS,
    MASS_ERRORS,
    RIGID_ERRORS,
    Actuation,
    ModelSpec,
    Noise,
    Strict,
    WorldSpec,
)

DEVICE_PATTERN = r"^(auto|cpu|cuda(:\d+)?)$"  #: a study's ``device`` and ``--device``


class Pose(Strict):
    """A target pose: position (m) and orientation as ZYX Euler angles (rad) or a
    quaternion (w, x, y, z)."""

    xyz: tuple[float, float, float]
    euler_zyx: tuple[float, float, float] | None = None
    quaternion: tuple[float, float, float, float] | None = None

    @model_validator(mode="after")
    def _one_orientation(self) -> Pose:
        if (self.euler_zyx is None) == (self.quaternion is None):
            raise ValueError("give the orientation as euler_zyx or as quaternion (one of them)")
        if self.quaternion is not None and sum(c * c for c in self.quaternion) < 1e-12:
            raise ValueError("quaternion must not be zero")
        return self


class RandomTargets(Strict):
    """``count`` targets: the FK of actuator vectors drawn uniformly in ``[low, high]`` for the
    enabled actuators, the others at the start values. On a URDF robot ``low`` and ``high``
    are joint values (rad or m, within the joint limits; default -1 and 1); on a continuum
    robot, fractions of each actuator's range (-1 its lower limit, 1 its upper; default -0.7
    and 0.7)."""

    count: int = Field(ge=1)
    low: float | None = None
    high: float | None = None
    seed: int = 0

    @model_validator(mode="after")
    def _range(self) -> RandomTargets:
        if self.low is not None and self.high is not None and self.low > self.high:
            raise ValueError(f"low ({self.low}) is above high ({self.high})")
        return self


class Targets(Strict):
    """Exactly one of: ``config`` (a joint vector whose FK gives every point's target),
    ``poses`` (a pose per control point, by link name), ``random``."""

    config: list[float] | None = None
    poses: dict[str, Pose] | None = None
    random: RandomTargets | None = None

    @model_validator(mode="after")
    def _exactly_one(self) -> Targets:
        given = [k for k in ("config", "poses", "random") if getattr(self, k) is not None]
        if len(given) != 1:
            raise ValueError(f"give exactly one of config, poses, random (got {', '.join(given) or 'none'})")
        return self


class Enabled(Strict):
    """Which joints the controller actuates: the ``last`` n, the ``first`` n, or ``joints``
    by name. Omitted: all of them."""

    last: int | None = Field(None, ge=1)
    first: int | None = Field(None, ge=1)
    joints: list[str] | None = Field(None, min_length=1)

    @model_validator(mode="after")
    def _one(self) -> Enabled:
        if sum(v is not None for v in (self.last, self.first, self.joints)) != 1:
            raise ValueError("give one of last, first, joints")
        return self


class Change(Strict):
    """The robot changes during each episode: after ``step`` actuations (0: from the start,
    a robot unlike its model), ``scale`` multiplies the length leading to a link (by link
    name) and ``offset`` turns a joint's zero (rad). The targets are then poses of the
    changed robot (reachable after the change)."""

    step: int = Field(ge=0)
    scale: dict[str, float] = Field(default_factory=dict)
    offset: dict[str, float] = Field(default_factory=dict)

    @model_validator(mode="after")
    def _something(self) -> Change:
        if not self.scale and not self.offset:
            raise ValueError("give scale or offset (or both)")
        for link, f in self.scale.items():
            if f <= 0:
                raise ValueError(f"scale of '{link}' must be positive, got {f}")
        return self


class Task(Strict):
    """A reaching task: where the robot starts, which points it controls, what they reach."""

    name: str = Field(min_length=1)
    control_points: list[str] | None = Field(None, min_length=1,
                                             description="links to control (default: the end effector)")
    chain_fractions: list[float] | None = Field(
        None, min_length=1, description="instead of control_points, for any robot: the link ending the first "
                                        "round(f * m) of the m joints along the chain, for each f in (0, 1]")
    arrangement: str | None = Field(None, description="a label for the control points in reports")
    start: list[float] | None = Field(None, description="start joint vector (default: zero, clamped)")
    enabled: Enabled | None = None
    targets: Targets
    change: Change | None = None

    @field_validator("control_points")
    @classmethod
    def _unique(cls, v):
        if v is not None and len(set(v)) != len(v):
            raise ValueError("a control point is listed twice")
        return v

    @field_validator("chain_fractions")
    @classmethod
    def _fractions(cls, v):
        if v is not None and any(not 0 < f <= 1 for f in v):
            raise ValueError("chain fractions must be in (0, 1]")
        return v

    @model_validator(mode="after")
    def _points_once(self) -> Task:
        if self.control_points is not None and self.chain_fractions is not None:
            raise ValueError("give control_points or chain_fractions, not both")
        return self


class ControllerSpec(Strict):
    """A controller by registry name (a preset) with parameter overrides."""

    name: str
    label: str | None = Field(None, description="name in the results (default: name)")
    params: dict[str, Any] = Field(default_factory=dict)
    episodes: int | None = Field(None, ge=1, description="only the first this many episodes of each task (the "
                                                         "same targets as the other controllers' first ones): a "
                                                         "slow controller in a large study; the report says so")
    sealed: bool = Field(False, description="run in a child process that cannot import the robot, world or "
                                            "kinematics modules (kmfbench.sealed; slower, for audits)")
    tuned: str | None = Field(None, description="a tuned.yaml of `kmfbench tune` (relative to the study file, or "
                                                "a shipped one by name: fair): "
                                                "the parameters it found for this controller (by label, else "
                                                "name), under the study's own params")
    trained: str | None = Field(None, description="a trained.yaml of `kmfbench train` (relative to the study file; "
                                                  "a bundled study's to the current folder): "
                                                  "each cell runs the policy trained for its robot, task and sweep "
                                                  "values (sb3; docs/rl.md)")

    @property
    def display(self) -> str:
        return self.label or self.name


class SweepAxis(Strict):
    """A grid axis: the field ``path`` (as in error messages: ``tasks[0].enabled.last``;
    ``[*]`` for every element) takes each of ``values`` (a list, or a mapping label -> value).
    Without ``path``, each value is a mapping of paths to their values (``{}``: none set), so
    that one axis can vary several fields, one at a time (each nuisance alone)."""

    path: str | None = Field(None, min_length=1)
    values: list[Any] | dict[str, Any]

    @field_validator("values")
    @classmethod
    def _not_empty(cls, v):
        if len(v) == 0:
            raise ValueError("an empty sweep: give at least one value")
        return v

    @model_validator(mode="after")
    def _paths(self) -> SweepAxis:
        if self.path is None:
            values = self.values.values() if isinstance(self.values, dict) else self.values
            if not isinstance(self.values, dict) or not all(isinstance(v, dict) for v in values):
                raise ValueError("without path, give values as a mapping label -> {path: value, ...}")
        return self

    def settings(self, value: Any) -> list[tuple[str, Any]]:
        """The (path, value) pairs that one of the values sets."""
        return [(self.path, value)] if self.path is not None else list(value.items())

    def labelled(self) -> list[tuple[str, Any]]:
        if isinstance(self.values, dict):
            return list(self.values.items())
        return [(_label(v), v) for v in self.values]


def _label(v: Any) -> str:
    if isinstance(v, dict) and len(v) == 1:
        return str(next(iter(v.values())))
    if isinstance(v, list):
        return " ".join(map(str, v))
    return str(v)


class ReferenceValue(Strict):
    """A published number for the cells whose columns equal ``match``."""

    match: dict[str, str | int | float] = Field(default_factory=dict)
    value: float


class Reference(Strict):
    """Published numbers to stand beside ours (for example the paper's tables), for the
    controllers they describe: ``controllers`` lists preset names or labels, or patterns
    (``*``, ``?``, ``[...]``) matched against preset names. The default, ``kmf*``, is every
    preset of the KMF family (the paper ran only its own controller)."""

    source: str
    metric: Literal["steps", "success_rate"]
    note: str | None = None
    controllers: list[str] = Field(default_factory=lambda: ["kmf*"], min_length=1,
                                   description="the controllers the numbers describe")
    values: list[ReferenceValue] = Field(min_length=1)

    @field_validator("controllers")
    @classmethod
    def _names(cls, v):
        if any(not c.strip() for c in v):
            raise ValueError("a controller name is empty")
        return v

    def describes(self, preset: str, label: str) -> bool:
        """Whether these numbers describe the controller ``label`` (of preset ``preset``)."""
        for c in self.controllers:
            if any(ch in c for ch in "*?["):
                if fnmatch.fnmatchcase(preset, c):
                    return True
            elif c in (preset, label):
                return True
        return False


class ResolvedPoints(Strict):
    """The links a task controls on a robot, as the study resolved them (a record)."""

    task: str
    robot: str
    links: list[str]
    where: list[str] | None = Field(None, description="the sweep values with these links, where they vary")


class SplitPart(Strict):
    """The robots, seed and random targets of one split of a study."""

    robots: list[str] = Field(min_length=1)
    seed: int = Field(description="the study's seed for this split: its targets and every episode's streams")
    count: int | None = Field(None, ge=1, description="random targets per task (default: the tasks' own count)")


class Split(Strict):
    """A tuning split and a test split: ``kmfbench tune`` tunes on ``tune``, ``kmfbench run``
    runs ``test``; the test split has another seed and at least one robot the tuning split
    does not have."""

    tune: SplitPart
    test: SplitPart


class Study(Strict):
    """A study file."""

    name: str = Field(min_length=1, pattern=r"^[A-Za-z0-9_.-]+$")
    description: str = ""
    notes: str | None = Field(None, description="findings to print at the end of the report (markdown)")
    seed: int = 0
    robots: list[str] = Field(min_length=1)
    controllers: list[ControllerSpec] = Field(min_length=1)
    tasks: list[Task] = Field(min_length=1)
    seeds: int | list[int] = Field(1, description="episodes per fixed-target task: a count or the seeds")
    budget: int = Field(DEFAULT_BUDGET, ge=1, description="steps (actuations) per episode")
    sigma: float = Field(DEFAULT_SIGMA, gt=0, description="success radius, DQdist, at every control point")
    noise: Noise = Field(default_factory=Noise)
    world: WorldSpec = Field(default_factory=WorldSpec, description="kinematic, physics, package.module:Class, "
                                                                    "or {name: ..., settings}")
    actuation: Actuation = Field(default_factory=Actuation)
    model: ModelSpec = Field(default_factory=ModelSpec, description="what the model-based references are "
                                                                      "handed: true, or nominal with error sizes")
    camera: Literal["world", "random"] = Field("world", description="random: poses and targets in a camera frame "
                                                                    "drawn per episode")
    actuators: Literal["listed", "shuffled"] = Field("listed", description="shuffled: the actuators in an order "
                                                                           "drawn per episode")
    limits: Literal["auto", "on", "off"] = Field(
        "auto", description="clamp to joint limits: auto = where the robot has them")
    sweep: dict[str, SweepAxis] = Field(default_factory=dict)
    split: Split | None = Field(None, description="a tuning and a test split (robots, seed, target count): "
                                                  "run runs the test split, tune tunes on the other")
    reference: list[Reference] = Field(default_factory=list)
    scaling: bool = Field(False, description="the report's median steps and success against the robots' "
                                             "actuators (scaling.png) and each controller's slope")
    device: str = Field("auto", pattern=DEVICE_PATTERN,
                        description="torch device: auto (CUDA where available, else the CPU), cpu, cuda, cuda:N")
    dtype: Literal["float64", "float32"] = Field("float64", description="floating point of every tensor")
    traces: Literal["auto", "full", "summary", "none"] = Field(
        "auto", description="per-step traces: full (steps.csv: every step of every episode), summary "
                            "(steps_summary.csv: per-step quartiles per cell, and steps.csv for the first "
                            "episodes of each cell), none; auto: full for a cell of at most "
                            f"{FULL_TRACES_UP_TO:,} episodes, summary above")
    shard_size: int = Field(SHARD_SIZE, ge=1, description="episodes run as one batch at most: a cell's episodes "
                                                    "run in shards of this size (the results do not depend "
                                                    "on it), and each shard is one task on Ray")
    resolved_control_points: list[ResolvedPoints] | None = Field(
        None, description="written by `kmfbench run` into a run's study.yaml: the links each task controls on "
                          "each robot (chain_fractions and the end effector resolved); a record, resolved "
                          "anew whenever the study is planned")

    def sigma_axis(self) -> str | None:
        """The name of the sweep axis that sets the success radius (its path ``sigma``), or None:
        the one rule by which the report finds a sigma sweep (the axis' column in results.csv)."""
        return next((name for name, axis in self.sweep.items() if axis.path == "sigma"), None)

    def sigmas(self) -> list[float]:
        """The success radii of the study's cells: a sigma sweep's values, else ``sigma``."""
        axis = self.sigma_axis()
        return [float(v) for _, v in self.sweep[axis].labelled()] if axis else [self.sigma]

    @field_validator("world", mode="before")
    @classmethod
    def _world_by_name(cls, v):
        return {"name": v} if isinstance(v, str) else v

    @field_validator("robots", mode="before")
    @classmethod
    def _one_robot(cls, v):
        return [v] if isinstance(v, str) else v

    @field_validator("seeds")
    @classmethod
    def _seeds(cls, v):
        if isinstance(v, int) and v < 1:
            raise ValueError("seeds must be at least 1")
        if isinstance(v, list) and (not v or len(set(v)) != len(v)):
            raise ValueError("seeds must be a non-empty list without repeats")
        return v

    @model_validator(mode="after")
    def _names(self) -> Study:
        names = [t.name for t in self.tasks]
        if len(set(names)) != len(names):
            raise ValueError("two tasks have the same name")
        labels = [c.display for c in self.controllers]
        if len(set(labels)) != len(labels):
            raise ValueError("two controllers have the same label: give each a distinct label")
        return self

    def seed_list(self) -> list[int]:
        return list(range(self.seeds)) if isinstance(self.seeds, int) else list(self.seeds)

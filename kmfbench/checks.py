"""The controller contract, checked on any controller: ``kmfbench check-controller NAME``.

A controller (a preset, ``package.module:Class`` or an entry point) passes when

- **batch invariance**: the same episodes alone, in one batch with episodes that finish
  early (at the start and after a few steps), and in reverse order give the same steps,
  success and phase of every step, and final distances within 1e-9;
- **joint limits**: on a robot pushed against its joint limits, its commands are finite
  (B, m) increments with valid phases and the joints stay within the limits;
- **phases**: the phases of an episode's steps add up to its steps;
- **determinism**: the same episodes (same seeds) twice give identical results;
- **sealed**: unless it declares ``needs_model``, it runs in a child process that cannot
  import the robot, world or kinematics modules (:mod:`kmfbench.sealed`), handed only
  what the seal allows, and acts there as in process.

:func:`check` runs every check and returns one :class:`Outcome` each.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import torch

from kmfbench import controllers, episode
from kmfbench.controllers.base import Controller, Phase
from kmfbench.errors import KmfbenchError
from kmfbench.robots import registry
from kmfbench.sealed import SealedController

F64 = torch.float64
POINTS = ["link_3", "link_6", "link_9"]
TOLERANCE = 1e-9  #: final distances alone and in a batch agree within this (DQdist)


@dataclass
class Outcome:
    name: str
    passed: bool
    detail: str


def mixed_batch(budget: int = 80) -> tuple[episode.Episodes, list[int]]:
    """Seven kmf9 episodes with three points: three random reaching episodes (their rows
    are returned) among four that finish early, two at the start and two after a few steps."""
    robot = registry.load("kmf9")
    g = torch.Generator().manual_seed(11)
    q_far = 1.2 * torch.rand(3, 9, generator=g, dtype=F64) - 0.6
    q0 = torch.zeros(7, 9, dtype=F64)
    q_t = torch.zeros(7, 9, dtype=F64)
    far = [1, 3, 5]
    q_t[far] = q_far
    q_t[4, 7:] = torch.tensor([0.25, -0.2], dtype=F64)  # near: a few steps
    q_t[6, 8] = 0.3
    # rows 0 and 2 start at their targets: done before the first step
    ep = episode.Episodes(robot=robot, points=POINTS, q0=q0, targets=robot.fk(q_t, POINTS),
                          seeds=[100, 5, 101, 6, 102, 7, 103], budget=budget)
    return ep, far


def rows(ep: episode.Episodes, index: list[int]) -> episode.Episodes:
    """The episodes ``index`` of ``ep``, in that order."""
    return dataclasses.replace(ep, q0=ep.q0[index], targets=ep.targets[index], seeds=[ep.seeds[b] for b in index])


def limits_batch() -> episode.Episodes:
    """Six panda episodes whose targets lie near the limits of joints 4 and 6."""
    robot = registry.load("panda")
    q0 = robot.clamp(torch.zeros(6, 7, dtype=F64))
    q_t = q0.clone()
    q_t[:, 3], q_t[:, 5] = -0.1, 0.05
    q_t[:, 0] = torch.linspace(-1, 1, 6, dtype=F64)
    pts = ["link_4", "tool"]
    return episode.Episodes(robot=robot, points=pts, q0=q0, targets=robot.fk(q_t, pts), seeds=list(range(6)),
                            budget=60)


def _differences(a: episode.Result, ra: int, b: episode.Result, rb: int) -> list[str]:
    out = []
    if int(a.steps[ra]) != int(b.steps[rb]):
        out.append(f"steps {int(a.steps[ra])} != {int(b.steps[rb])}")
    if bool(a.success[ra]) != bool(b.success[rb]):
        out.append("success differs")
    if not torch.equal(a.trace_phase[ra], b.trace_phase[rb]):
        out.append("phases differ")
    gap = float((a.final_dist[ra] - b.final_dist[rb]).abs().max())
    if not gap <= TOLERANCE:
        out.append(f"final distances differ by {gap:.3g}")
    return out


def batch_invariance(make: Callable[[], Controller], kept: list[episode.Result] | None = None) -> Outcome:
    """The mixed batch alone, reversed and one episode at a time; the batch's result is
    appended to ``kept`` (the determinism check runs it once more)."""
    ep, far = mixed_batch()
    batch = episode.run(ep, make())
    if kept is not None:
        kept.append(batch)
    order = list(range(len(ep.seeds)))[::-1]
    rev = episode.run(rows(ep, order), make())
    problems = []
    for b in range(len(ep.seeds)):
        one = episode.run(rows(ep, [b]), make())
        for label, other, row in (("alone", one, 0), ("reversed", rev, len(order) - 1 - b)):
            problems += [f"episode {b} {label}: {d}" for d in _differences(other, row, batch, b)]
    if problems:
        return Outcome("batch invariance", False, "; ".join(problems[:3]) + (" ..." if len(problems) > 3 else ""))
    return Outcome("batch invariance", True, f"{len(ep.seeds)} episodes alone, in a batch with early finishers "
                                             "and reversed agree")


class _Recorder(Controller):
    """Wraps a controller; keeps what it commands."""

    Params = controllers.Params

    def __init__(self, inner: Controller):
        self.inner, self.problems = inner, []
        self.needs_model = inner.needs_model  # the runner hands the model to what the inner one needs

    @property
    def wants_structure(self) -> bool:
        return self.inner.wants_structure

    def reset(self, obs, targets, ctx):
        self.m = ctx.n_actuators
        self.inner.reset(obs, targets, ctx)

    def act(self, obs, active):
        cmd, phase = self.inner.act(obs, active)
        B = obs.shape[0]
        if tuple(cmd.shape) != (B, self.m):
            self.problems.append(f"act returned increments of shape {tuple(cmd.shape)}, not {(B, self.m)}")
        elif not torch.isfinite(cmd[active]).all():
            self.problems.append("act returned non-finite increments")
        if tuple(phase.shape) != (B,) or not bool(((phase >= 0) & (phase <= max(Phase))).all()):
            self.problems.append(f"act returned phases outside {[int(p) for p in Phase]}")
        return cmd, phase

    def observe(self, obs, applied, active):
        self.inner.observe(obs, applied, active)


def joint_limits(make: Callable[[], Controller]) -> Outcome:
    ep = limits_batch()
    rec = _Recorder(make())
    res = episode.run(ep, rec)
    q = res.trace_q[~res.trace_q.isnan().any(-1)]
    robot = ep.robot
    inside = bool(((q >= robot.lower - 1e-12) & (q <= robot.upper + 1e-12)).all())
    problems = list(dict.fromkeys(rec.problems)) + ([] if inside else ["joints left their limits"])
    if problems:
        return Outcome("joint limits", False, "; ".join(problems))
    return Outcome("joint limits", True, "panda pushed against its limits: finite commands, joints within them")


def phases(results: list[episode.Result]) -> Outcome:
    for res in results:
        if not torch.equal(res.phase_steps.sum(-1), res.steps):
            return Outcome("phases", False, "the phase counts do not add up to the steps")
        counted = (res.trace_phase >= 0).sum(-1)
        if not torch.equal(counted, res.steps):
            return Outcome("phases", False, "the steps with a phase are not the steps taken")
    return Outcome("phases", True, "every episode's phases add up to its steps")


def determinism(make: Callable[[], Controller],
                first: episode.Result | None = None) -> tuple[Outcome, list[episode.Result]]:
    """The mixed batch twice (``first``: its result from an earlier run) gives identical results."""
    ep, _ = mixed_batch()
    a = first if first is not None else episode.run(ep, make())
    b = episode.run(ep, make())
    same = all(torch.equal(getattr(a, f), getattr(b, f)) for f in ("steps", "success", "phase_steps", "trace_phase"))
    same = same and all(torch.allclose(getattr(a, f), getattr(b, f), rtol=0, atol=0, equal_nan=True)
                        for f in ("final_dist", "trace_dist", "trace_q"))
    if not same:
        return Outcome("determinism", False, "the same episodes twice gave different results"), [a, b]
    return Outcome("determinism", True, "the same seeds twice gave identical results"), [a, b]


def sealed(name: str, overrides: dict[str, Any] | None, cls: type[Controller],
           make: Callable[[], Controller]) -> Outcome:
    """The controller in a child process that cannot import the robot, world or kinematics
    modules (:mod:`kmfbench.sealed`), driven with what the seal allows: it runs, and gives
    the results it gives in process."""
    if cls.needs_model:
        return Outcome("sealed", True, "declares needs_model: it is handed the model by design (not sealed)")
    ep, _ = mixed_batch(budget=20)
    try:
        ctrl = SealedController(name, overrides)
        try:
            res = episode.run(ep, ctrl)
        finally:
            ctrl.close()
    except KmfbenchError as e:
        return Outcome("sealed", False, str(e))
    ref = episode.run(ep, make())
    problems = [f"episode {b}: {d}" for b in range(len(ep.seeds)) for d in _differences(res, b, ref, b)]
    if problems:
        return Outcome("sealed", False, "sealed, it acts otherwise than in process: " + "; ".join(problems[:3]))
    return Outcome("sealed", True, "runs in a process that cannot import a robot, world or kinematics module, "
                                   "as in process")


def check(name: str, overrides: dict[str, Any] | None = None, field: str | None = None) -> list[Outcome]:
    """Every contract check of the controller ``name`` with parameter ``overrides``
    (a :class:`~kmfbench.errors.KmfbenchError` for a name or parameters that are wrong;
    ``field`` names where the overrides came from)."""
    cls, _ = controllers.lookup(name)
    params = controllers.params_for(name, overrides, field=field)

    def make() -> Controller:
        return cls(params.model_copy(deep=True))

    out: list[Outcome] = []
    kept: list[episode.Result] = []
    for run in (lambda: batch_invariance(make, kept), lambda: joint_limits(make)):
        out.append(_guarded(run, out))
    det: list[episode.Result] = []

    def determinism_and_keep() -> Outcome:
        outcome, results = determinism(make, kept[0] if kept else None)
        det.extend(results)
        return outcome

    out.append(_guarded(determinism_and_keep, out))
    out.append(_guarded(lambda: phases(det) if det else Outcome("phases", False, "no results to check"), out))
    out.append(_guarded(lambda: sealed(name, overrides, cls, make), out))
    return out


_NAMES = ["batch invariance", "joint limits", "determinism", "phases", "sealed"]


def _guarded(run: Callable[[], Outcome], done: list[Outcome]) -> Outcome:
    """A check's outcome; an exception of the controller is a failure of that check."""
    try:
        return run()
    except Exception as e:
        return Outcome(_NAMES[len(done)], False, f"raised {type(e).__name__}: {e}")

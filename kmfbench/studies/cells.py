"""Running one shard of a cell: its episodes as one batch, to rows for the output files.

A cell's episodes run in shards of at most ``shard_size`` (:meth:`Cell.shards`); an
episode's result does not depend on the batch it runs in, so the rows are the same for any
shard size. Per-step traces follow the cell's ``traces`` policy:

- ``full``: ``steps.csv`` rows for every step of every episode;
- ``summary``: ``steps.csv`` rows for the first :data:`TRACED_EPISODES` episodes of the cell
  only, and a histogram of every point's distance at every step (carried forward after
  an episode ends) over all episodes; histograms add up exactly across shards, and
  ``steps_summary.csv`` gives their quartiles per cell;
- ``none``: no per-step rows.

In all three, ``joints.csv`` keeps the enabled joints' values over the cell's first
episode and over its first success and first failure (:func:`joint_traced`), and
``poses.csv`` the same episodes' every link at the start and where they ended, and their
targets (:func:`pose_rows`): the pose figure's data, so that a report needs no robot.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import torch

from kmfbench import dq, episode
from kmfbench.contract import RESULT_COLUMNS
from kmfbench.controllers.base import PHASE_NAMES
from kmfbench.studies.build import episodes
from kmfbench.studies.plan import Shard

TRACED_EPISODES = 3  #: episodes of each cell whose steps ``traces: summary`` keeps in full
#: the distance histogram: bin 0 below 10**HIST_LOW, then HIST_PER_DECADE bins per decade
HIST_LOW, HIST_HIGH, HIST_PER_DECADE = -6, 1, 100
HIST_BINS = 1 + (HIST_HIGH - HIST_LOW) * HIST_PER_DECADE


@dataclass
class CellOutput:
    """What one shard of a cell gives."""

    cell: int
    results: list[dict]
    steps: list[list]
    joints: list[list]
    host: str = ""
    shard: int = 0
    hist: np.ndarray | None = None  #: (budget + 1, n, HIST_BINS) int64 counts (summary)
    poses: list[list] = field(default_factory=list)  #: poses.csv rows
    wall_s: float = 0.0  #: the shard's run time (in meta.json's ``cell_wall_s``: results.csv holds no time)


def _g(x) -> float:
    """A value of the written files to 6 significant digits (the steps to a success and its
    errors in mm and degrees need no more; a run writes the same bytes on any machine)."""
    return float(f"{float(x):.6g}")


def distance_histogram(res: episode.Result) -> np.ndarray:
    """(T + 1, n, HIST_BINS) counts of the episodes' distances at each step, an episode's
    last distance carried forward after it ends."""
    B, T1, n = res.trace_dist.shape
    t = torch.arange(T1).view(1, T1, 1).expand(B, T1, n)
    last = res.steps.view(B, 1, 1).to(t.device)
    d = res.trace_dist.gather(1, torch.minimum(t, last)).double().cpu()
    edge = torch.log10(d.clamp(min=10.0 ** HIST_LOW)) - HIST_LOW
    b = (1 + torch.floor(edge * HIST_PER_DECADE)).long().clamp(0, HIST_BINS - 1)
    b = torch.where(d < 10.0 ** HIST_LOW, 0, b)
    flat = (torch.arange(T1).view(1, T1, 1) * n + torch.arange(n).view(1, 1, n)) * HIST_BINS + b
    return torch.bincount(flat.flatten(), minlength=T1 * n * HIST_BINS).view(T1, n, HIST_BINS).numpy()


def histogram_quantiles(counts: np.ndarray, qs: tuple[float, ...] = (0.25, 0.5, 0.75)) -> np.ndarray:
    """(..., HIST_BINS) counts -> (..., len(qs)) quantiles: the geometric middle of the bin
    holding each (within 1.2 % of the true quantile); NaN where there are no counts."""
    total = counts.sum(-1, keepdims=True)
    cum = counts.cumsum(-1)
    out = []
    for q in qs:
        k = (cum < np.maximum(q * total, 1e-300)).sum(-1)  # the first bin reaching the quantile
        mid = 10.0 ** (HIST_LOW + (k - 0.5) / HIST_PER_DECADE)
        out.append(np.where(total[..., 0] > 0, np.where(k == 0, 10.0 ** HIST_LOW, mid), math.nan))
    return np.stack(out, -1)


def joint_traced(success: torch.Tensor, first_shard: bool) -> list[int]:
    """The episodes of a shard whose joints ``joints.csv`` keeps: the cell's first episode
    (in its first shard), and the shard's first success and first failure, in order. The
    first success and the first failure of a cell are so always among them."""
    picks = [0] if first_shard else []
    for want in (True, False):
        hit = torch.nonzero(success == want).flatten()
        if len(hit):
            picks.append(int(hit[0]))
    return sorted(set(picks))


def actuator_units(robot) -> tuple[list[str], list[str], list[float], list[str]]:
    """A robot's actuators: names, units (rad, m, rad of bend), the factor to physical units
    and those units (a tendon's pull in m: its radius; 1 for a joint)."""
    names = robot.joint_names
    units = list(getattr(robot, "units", None) or ["rad"] * len(names))
    scale = getattr(robot, "unit_scale", None)
    scale = [1.0] * len(names) if scale is None else [float(x) for x in scale]
    physical = ["rad" if u == "rad" else "m" for u in units]  # a tendon's pull, a prismatic joint's travel
    return names, units, scale, physical


def pose_rows(cell: int, seed: int, ep: episode.Episodes, b: int, q_end: dict[str, float], steps: int) -> list[list]:
    """``poses.csv`` rows of episode ``b`` of ``ep``: every link at the start and at its last
    joints ``q_end`` (the enabled joints' values as joints.csv holds them; the others where
    they started), on the robot as it was then (changed, where the change came at or before
    its last step), and its targets."""
    robot = ep.robot
    q0 = ep.q0[b:b + 1].cpu()
    end = q0.clone()
    for name, value in q_end.items():
        end[0, robot.joint_names.index(name)] = value
    plant = ep.change.robot if ep.change is not None and steps >= ep.change.step else robot
    links = robot.link_names
    rows = []
    for kind, r, q in (("start", robot, q0), ("end", plant, end)):
        poses = r.fk(q.to(r.lower.device), links)[0].cpu()
        for link, pose in zip(links, poses):
            rows.append([cell, seed, kind, link, robot.parent(link), *map(_g, dq.translation(pose)),
                         *map(_g, pose[:4])])
    for point, pose in zip(ep.points, ep.targets[b].cpu()):
        rows.append([cell, seed, "target", point, "", *map(_g, dq.translation(pose)), *map(_g, pose[:4])])
    return rows


def run_shard(shard: Shard) -> CellOutput:
    """Run one shard of a cell's episodes as one batch, on the cell's device."""
    if shard.cell.device == "cpu":
        return _run_shard(shard)
    with torch.device(shard.cell.device):  # every tensor made without a device is made there
        return _run_shard(shard)


def _run_shard(shard: Shard) -> CellOutput:
    cell = shard.cell
    ep, ids = episodes(cell, shard.lo, shard.hi)
    ctrl = cell.make_controller()
    try:
        res = episode.run(ep, ctrl).cpu()
    finally:
        if hasattr(ctrl, "close"):  # a sealed controller's child process
            ctrl.close()
    B = len(ids)
    arrangement = cell.sweep.get("arrangement", cell.task.arrangement or "")
    extra = {k: v for k, v in cell.sweep.items() if k not in RESULT_COLUMNS}
    base = {"study": cell.study, "cell": cell.index, "robot": cell.robot, "controller": cell.label,
            "arrangement": arrangement, "control_points": " ".join(ep.points), "dof": len(ep.enabled),
            "task": cell.task.name}
    rows = []
    for b, row in enumerate(episode.result_rows(res)):
        row = {k: _g(v) if isinstance(v, float) else v for k, v in row.items()}
        rows.append({**base, "seed": ids[b], **row, **extra})
    traced = {"full": range(B), "none": range(0),
              "summary": range(max(0, min(TRACED_EPISODES, shard.hi) - shard.lo))}[cell.traces]
    steps = []
    for b in traced:
        for t in range(int(res.steps[b]) + 1):
            phase = int(res.trace_phase[b, t])
            name = PHASE_NAMES.get(phase, "start")
            for i, point in enumerate(ep.points):
                steps.append([cell.index, ids[b], t, point, _g(res.trace_dist[b, t, i]),
                              _g(res.trace_pos_mm[b, t, i]), _g(res.trace_rot_deg[b, t, i]), name])
    names, units, scale, physical = actuator_units(ep.robot)
    traced_joints = joint_traced(res.success, shard.lo == 0)
    joints = [[cell.index, ids[b], t, names[j], _g(res.trace_q[b, t, j]), units[j],
               _g(res.trace_q[b, t, j] * scale[j]), physical[j]]
              for b in traced_joints for t in range(int(res.steps[b]) + 1) for j in ep.enabled]
    poses = [row for b in traced_joints
             for row in pose_rows(cell.index, ids[b], ep, b,
                                  {names[j]: _g(res.trace_q[b, int(res.steps[b]), j]) for j in ep.enabled},
                                  int(res.steps[b]))]
    hist = distance_histogram(res) if cell.traces == "summary" else None
    return CellOutput(cell=cell.index, results=rows, steps=steps, joints=joints, shard=shard.index, hist=hist,
                      wall_s=res.wall_s, poses=poses)

"""Running a study: cells through the episode runner, results written as each cell finishes.

Files in the output folder (the contract in ARCHITECTURE.md):

- ``results.csv``: one row per episode (:data:`RESULT_COLUMNS`, then one column per sweep);
- ``steps.csv``: one row per step and control point (:data:`STEP_COLUMNS`), step 0 = start;
- ``joints.csv``: the enabled joints' values in the first episode of each cell, per step
  (:data:`JOINT_COLUMNS`), for the joint-position figure;
- ``study.yaml`` (the resolved study), ``meta.json`` (provenance), ``report.md`` and figures.

Each finished cell's rows are appended and flushed to disk (``fsync``) before the next
cell starts, so an interrupted run keeps every finished cell and ``--resume`` runs only
the cells not yet in ``results.csv``.
"""

from __future__ import annotations

import csv
import io
import json
import os
import platform
import shutil
import socket
import subprocess
import sys
import time
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from datetime import datetime, timezone
from importlib import metadata
from pathlib import Path

import torch
import yaml

from kmfbench import controllers, episode
from kmfbench.controllers.base import PHASE_NAMES
from kmfbench.errors import KmfbenchError
from kmfbench.studies.plan import Cell, Plan, episodes

RESULT_COLUMNS = ["study", "cell", "robot", "controller", "arrangement", "control_points", "dof", "task",
                  "seed", "success", "steps", "final_dist", "pos_err_mm", "rot_err_deg", "explore_steps",
                  "wall_s", "discovery_steps", "control_steps", "ee_pos_err_mm", "ee_rot_err_deg"]
STEP_COLUMNS = ["cell", "seed", "step", "point", "dist", "pos_err_mm", "rot_err_deg", "phase"]
JOINT_COLUMNS = ["cell", "seed", "step", "joint", "value"]
TIMING_COLUMNS = ["wall_s"]


@dataclass
class CellOutput:
    cell: int
    results: list[dict]
    steps: list[list]
    joints: list[list]


def run_cell(cell: Cell) -> CellOutput:
    """Run one cell's episodes as one batch."""
    ep, ids = episodes(cell)
    ctrl = controllers.make(cell.controller.name, cell.controller.params)
    res = episode.run(ep, ctrl)
    B = len(ids)
    arrangement = cell.sweep.get("arrangement", cell.task.arrangement or "")
    extra = {k: v for k, v in cell.sweep.items() if k not in RESULT_COLUMNS}
    base = {"study": cell.study, "cell": cell.index, "robot": cell.robot, "controller": cell.label,
            "arrangement": arrangement, "control_points": " ".join(ep.points), "dof": len(ep.enabled),
            "task": cell.task.name}
    rows = []
    for b, row in enumerate(episode.result_rows(res)):
        rows.append({**base, "seed": ids[b], **row, "wall_s": res.wall_s / B, **extra})
    steps = []
    for b in range(B):
        for t in range(int(res.steps[b]) + 1):
            phase = int(res.trace_phase[b, t])
            name = PHASE_NAMES.get(phase, "start")
            for i, point in enumerate(ep.points):
                steps.append([cell.index, ids[b], t, point, float(res.trace_dist[b, t, i]),
                              float(res.trace_pos_mm[b, t, i]), float(res.trace_rot_deg[b, t, i]), name])
    names = ep.robot.joint_names
    joints = [[cell.index, ids[0], t, names[j], float(res.trace_q[0, t, j])]
              for t in range(int(res.steps[0]) + 1) for j in ep.enabled]
    return CellOutput(cell=cell.index, results=rows, steps=steps, joints=joints)


# ------------------------------------------------------------------ the files


def _fmt(v):
    if isinstance(v, float):
        return repr(v)
    return v


def append_csv(path: Path, header: list[str], rows: Iterable[list]) -> None:
    """Append rows (writing the header first if the file is new), then flush to disk."""
    new = not path.exists() or path.stat().st_size == 0
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    if new:
        w.writerow(header)
    for r in rows:
        w.writerow([_fmt(v) for v in r])
    with open(path, "a", newline="") as f:
        f.write(buf.getvalue())
        f.flush()
        os.fsync(f.fileno())


def write_atomic(path: Path, text: str) -> None:
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "w") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    tmp.replace(path)


def result_header(plan: Plan) -> list[str]:
    """The standard columns, then one per sweep axis (an axis named like a standard column,
    such as ``arrangement`` or ``dof``, fills that column instead)."""
    return RESULT_COLUMNS + [k for k in plan.study.sweep if k not in RESULT_COLUMNS]


def write_cell(out: Path, plan: Plan, co: CellOutput) -> None:
    header = result_header(plan)
    append_csv(out / "steps.csv", STEP_COLUMNS, co.steps)
    append_csv(out / "joints.csv", JOINT_COLUMNS, co.joints)
    # results last: a cell counts as finished once its rows are in results.csv
    append_csv(out / "results.csv", header, [[r.get(c, "") for c in header] for r in co.results])


def finished_cells(out: Path) -> set[int]:
    path = out / "results.csv"
    if not path.exists():
        return set()
    with open(path, newline="") as f:
        return {int(r["cell"]) for r in csv.DictReader(f) if r.get("cell", "").isdigit()}


def _drop_unfinished(out: Path, done: set[int]) -> None:
    """Remove rows of cells that did not finish (an interrupted write) from steps/joints."""
    for name in ("steps.csv", "joints.csv"):
        path = out / name
        if not path.exists():
            continue
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
        if not rows:
            continue
        keep = [rows[0]] + [r for r in rows[1:] if r and r[0].isdigit() and int(r[0]) in done]
        buf = io.StringIO()
        csv.writer(buf, lineterminator="\n").writerows(keep)
        write_atomic(path, buf.getvalue())


# -------------------------------------------------------------------- provenance


def _git(*args: str) -> str | None:
    try:
        root = Path(__file__).resolve().parents[2]
        out = subprocess.run(["git", *args], cwd=root, capture_output=True, text=True, timeout=10)
        return out.stdout.strip() if out.returncode == 0 else None
    except (OSError, subprocess.SubprocessError):
        return None


def provenance(plan: Plan, executor: str, argv: list[str]) -> dict:
    versions = {}
    for pkg in ("kmfbench", "torch", "pytorch-kinematics", "yourdfpy", "pandas", "numpy", "pydantic",
                "typer", "matplotlib", "ray"):
        try:
            versions[pkg] = metadata.version(pkg)
        except metadata.PackageNotFoundError:
            pass
    dirty = _git("status", "--porcelain")
    return {
        "study": plan.study.name,
        "study_file": plan.source,
        "command": " ".join(["kmfbench", *argv]),
        "executor": executor,
        "seed": plan.study.seed,
        "seeds": plan.study.seed_list(),
        "cells": len(plan.cells),
        "episodes": plan.n_episodes,
        "versions": versions,
        "python": sys.version.split()[0],
        "git_commit": _git("rev-parse", "HEAD"),
        "git_dirty": bool(dirty) if dirty is not None else None,
        "machine": {"host": socket.gethostname(), "platform": platform.platform(),
                    "processor": platform.machine(), "cpus": os.cpu_count(),
                    "torch_threads": torch.get_num_threads()},
        "hosts": [socket.gethostname()],
        "start": datetime.now(timezone.utc).isoformat(timespec="seconds"),
        "end": None,
    }


def resolved_yaml(plan: Plan) -> str:
    data = plan.study.model_dump(mode="json", exclude_none=True)
    return yaml.safe_dump(data, sort_keys=False)


# ---------------------------------------------------------------------- the run


def prepare(plan: Plan, out: Path, resume: bool) -> set[int]:
    """Make ``out`` ready; returns the cells already finished there (``resume``)."""
    study_text = resolved_yaml(plan)
    out.mkdir(parents=True, exist_ok=True)
    if resume:
        old = out / "study.yaml"
        if old.exists() and old.read_text() != study_text:
            raise KmfbenchError(f"cannot resume: {out} holds the results of a different study "
                                f"(its study.yaml differs from {plan.source}); choose another --out",
                                source=str(out))
        done = finished_cells(out)
        _drop_unfinished(out, done)
        return done
    # a fresh run: earlier results are moved aside, not deleted
    old_files = [p for p in out.iterdir() if p.is_file()]
    if any(p.name == "results.csv" for p in old_files):
        backup = out / ".previous"
        shutil.rmtree(backup, ignore_errors=True)
        backup.mkdir()
        for p in old_files:
            p.replace(backup / p.name)
    write_atomic(out / "study.yaml", study_text)
    return set()


def run_local(cells: list[Cell]) -> Iterator[CellOutput]:
    for cell in cells:
        yield run_cell(cell)


def execute(plan: Plan, out: Path, executor: str = "local", resume: bool = False, argv: list[str] | None = None,
            progress: Callable[[int, int], None] | None = None, address: str | None = None) -> dict:
    """Run the cells not yet finished in ``out`` and write their files; returns meta."""
    done = prepare(plan, out, resume)
    meta = provenance(plan, executor, argv or [])
    meta_path = out / "meta.json"
    if resume and meta_path.exists():
        meta["resumed_from"] = json.loads(meta_path.read_text()).get("start")
    write_atomic(meta_path, json.dumps(meta, indent=2))
    todo = [c for c in plan.cells if c.index not in done]
    if executor == "local":
        stream = run_local(todo)
    else:
        from kmfbench.studies.executors import run_ray

        stream = run_ray(todo, address=address, meta=meta)
    n_done = len(done)
    if progress:
        progress(n_done, len(plan.cells))
    t0 = time.perf_counter()
    for co in stream:
        write_cell(out, plan, co)
        n_done += 1
        if progress:
            progress(n_done, len(plan.cells))
    meta["end"] = datetime.now(timezone.utc).isoformat(timespec="seconds")
    meta["run_s"] = round(time.perf_counter() - t0, 3)
    write_atomic(meta_path, json.dumps(meta, indent=2))
    return meta

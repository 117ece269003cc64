"""Running a study: cells through the episode runner, results written as each cell finishes.

Files in the output folder (their names and columns are :mod:`kmfbench.contract`):

- ``results.csv``: one row per episode (``RESULT_COLUMNS``, then one column per sweep);
- ``steps.csv``: one row per step and control point (``STEP_COLUMNS``), step 0 = start;
- ``joints.csv``: the enabled joints' values in the first episode of each cell, per step
  (``JOINT_COLUMNS``), for the joint-position figure;
- ``poses.csv``: every link's pose at the start and the end of the same episodes, and their
  targets (``POSE_COLUMNS``), for the pose figure;
- ``study.yaml`` (the resolved study), ``meta.json`` (provenance), ``report.md`` and figures.

Each finished cell's rows are appended and flushed to disk (``fsync``) before the next
cell starts, so an interrupted run keeps every finished cell and ``--resume`` runs only
the cells not yet in ``results.csv``.
"""

from __future__ import annotations

import csv
import io
import json
import lzma
import os
import shutil
import socket
import time
from collections.abc import Callable, Iterable
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

from kmfbench import contract
from kmfbench.contract import JOINT_COLUMNS, POSE_COLUMNS, RESULT_COLUMNS, STEP_COLUMNS, SUMMARY_COLUMNS
from kmfbench.errors import KmfbenchError
from kmfbench.studies.cells import CellOutput, histogram_quantiles
from kmfbench.studies.executors import CellFailure, run_local, run_processes, run_ray
from kmfbench.studies.plan import Plan, cell_points
from kmfbench.studies.provenance import provenance, resolved_yaml

SHARDS_DIR = ".shards"  #: per-shard distance histograms (traces: summary), merged at the end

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


def _shard_file(out: Path, cell: int, shard: int) -> Path:
    return out / SHARDS_DIR / f"cell{cell}-shard{shard}.npz"


def write_shard(out: Path, plan: Plan, co: CellOutput) -> None:
    header = result_header(plan)
    if co.hist is not None:
        path = _shard_file(out, co.cell, co.shard)
        path.parent.mkdir(exist_ok=True)
        tmp = path.with_name(path.name + ".tmp.npz")
        np.savez_compressed(tmp, counts=co.hist.astype(np.int32))  # mostly empty bins: small on disk
        tmp.replace(path)
    if co.steps:
        append_csv(out / contract.STEPS, STEP_COLUMNS, co.steps)
    if co.joints:
        append_csv(out / contract.JOINTS, JOINT_COLUMNS, co.joints)
    if co.poses:
        append_csv(out / contract.POSES, POSE_COLUMNS, co.poses)
    # results last: a shard counts as finished once its rows are in results.csv
    append_csv(out / contract.RESULTS, header, [[r.get(c, "") for c in header] for r in co.results])


def _read_rows(path: Path) -> tuple[list[str], list[list[str]]]:
    """Header and complete rows of a CSV file (a last line cut short by a kill is dropped)."""
    text = path.read_text() if path.exists() else ""
    if text and not text.endswith("\n"):
        text = text[: text.rfind("\n") + 1]
    rows = list(csv.reader(io.StringIO(text)))
    return (rows[0], rows[1:]) if rows else ([], [])


def _rewrite(path: Path, header: list[str], rows: list[list[str]]) -> None:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    w.writerows(rows)
    write_atomic(path, buf.getvalue())


def _positions(plan: Plan) -> dict[tuple[str, str], int]:
    """(cell, seed) as written in the CSV files -> the episode's position in its cell."""
    return {(str(c.index), str(s)): i for c in plan.cells for i, s in enumerate(c.ids)}


def finished_shards(out: Path, plan: Plan) -> set[tuple[int, int]]:
    """The (cell, shard) pairs whose every episode is in ``results.csv``; rows of other
    shards, there and in steps.csv and joints.csv, are removed (an interrupted run's
    partial writes)."""
    header, rows = _read_rows(out / contract.RESULTS)
    if not header:
        return set()
    pos = _positions(plan)
    size = {c.index: c.shard_size for c in plan.cells}

    def shard_of(r: list[str], h: list[str]) -> tuple[int, int] | None:
        if len(r) != len(h):
            return None
        key = (r[h.index("cell")], r[h.index("seed")])
        return (int(key[0]), pos[key] // size[int(key[0])]) if key in pos else None

    counts: dict[tuple[int, int], int] = {}
    for r in rows:
        k = shard_of(r, header)
        if k is not None:
            counts[k] = counts.get(k, 0) + 1
    expected = {(c.index, s.index): s.hi - s.lo for c in plan.cells for s in c.shards()}
    done = {k for k, n in counts.items() if expected.get(k) == n}
    for name in contract.EPISODE_FILES:
        h, rs = _read_rows(out / name)
        if h:
            _rewrite(out / name, h, [r for r in rs if shard_of(r, h) in done])
    return done


def _joint_episodes(out: Path, pos: dict[tuple[str, str], int]) -> set[tuple[str, str]]:
    """(cell, seed) of each cell's first episode, first success and first failure, by the
    results: the episodes whose joints ``joints.csv`` keeps, whatever the shards were."""
    header, rows = _read_rows(out / contract.RESULTS)
    if not header:
        return set()
    c, s, ok = header.index("cell"), header.index("seed"), header.index("success")
    firsts: dict[tuple[str, str], tuple[int, tuple[str, str]]] = {}
    for r in rows:
        key = (r[c], r[s])
        for kind in ("first", r[ok]):
            slot = (r[c], kind)
            if slot not in firsts or pos.get(key, -1) < firsts[slot][0]:
                firsts[slot] = (pos.get(key, -1), key)
    return {key for _, key in firsts.values()}


def finalize(out: Path, plan: Plan) -> None:
    """Order the rows of every CSV by cell and episode (stable: an episode's steps stay in
    order), whatever order the shards finished in; write ``steps_summary.csv`` from the
    shards' distance histograms."""
    pos = _positions(plan)
    kept = _joint_episodes(out, pos)
    for name in contract.EPISODE_FILES:
        header, rows = _read_rows(out / name)
        if header:
            c, s = header.index("cell"), header.index("seed")
            if name in (contract.JOINTS, contract.POSES):  # the shards' candidates -> the cell's first success
                # and failure
                rows = [r for r in rows if (r[c], r[s]) in kept]
            _rewrite(out / name, header, sorted(rows, key=lambda r: (int(r[c]), pos.get((r[c], r[s]), -1))))
    summary = []
    for cell in plan.cells:
        files = [_shard_file(out, cell.index, s.index) for s in cell.shards()]
        if cell.traces != "summary" or not all(f.exists() for f in files):
            continue
        counts = sum(np.load(f)["counts"].astype(np.int64) for f in files)  # (T + 1, n, bins)
        q = histogram_quantiles(counts)
        points = cell_points(cell)
        for t in range(counts.shape[0]):
            for i, point in enumerate(points):
                summary.append([cell.index, t, point, int(counts[t, i].sum()),
                                *(float(f"{v:.4g}") for v in q[t, i])])
    path = out / contract.STEPS_SUMMARY
    if summary:
        _rewrite(path, SUMMARY_COLUMNS, summary)
    elif path.exists():
        path.unlink()
    compress(out)


def uncompress(out: Path) -> None:
    """The packed files of a finished run (``.xz``, an older run's ``.gz``) back to plain CSV,
    to resume into."""
    for name in (*contract.TRACE_FILES, contract.RESULTS):
        for suffix in contract.PACKED_READ:
            packed = out / (name + suffix)
            if packed.exists() and not (out / name).exists():
                write_atomic(out / name, contract.unpack(packed))
            packed.unlink(missing_ok=True)


def compress(out: Path) -> None:
    """The traces (``steps.csv``, ``joints.csv``, ``steps_summary.csv``, ``poses.csv``) packed
    with xz (LZMA, preset 6), and ``results.csv`` too where it holds more than
    :data:`contract.RESULTS_PACK_ROWS` rows, each the same bytes for the same rows (an xz
    stream holds no time stamp): a run writes exactly the files a committed report holds."""
    for name in (*contract.TRACE_FILES, contract.RESULTS):
        path, packed = out / name, out / (name + contract.PACKED)
        if not path.exists():
            continue
        for suffix in contract.PACKED_READ:  # an older run's packing of the same file
            if suffix != contract.PACKED:
                (out / (name + suffix)).unlink(missing_ok=True)
        data = path.read_bytes()
        if name == contract.RESULTS and data.count(b"\n") - 1 <= contract.RESULTS_PACK_ROWS:
            packed.unlink(missing_ok=True)
            continue
        tmp = packed.with_suffix(contract.PACKED + ".tmp")
        tmp.write_bytes(lzma.compress(data, preset=6))
        tmp.replace(packed)
        path.unlink()


def write_failures(out: Path, failures: list[CellFailure]) -> None:
    path = out / contract.FAILURES
    if failures:
        write_atomic(path, json.dumps([f.__dict__ for f in failures], indent=2))
    elif path.exists():
        path.unlink()


# ---------------------------------------------------------------------- the run


def prepare(plan: Plan, out: Path, resume: bool) -> set[tuple[int, int]]:
    """Make ``out`` ready; returns the (cell, shard) pairs already finished there (``resume``)."""
    study_text = resolved_yaml(plan)
    out.mkdir(parents=True, exist_ok=True)
    if resume:
        old = out / contract.STUDY
        if old.exists() and old.read_text() != study_text:
            raise KmfbenchError(f"cannot resume: {out} holds the results of a different study "
                                f"(its study.yaml differs from {plan.source}); choose another --out",
                                source=str(out))
        uncompress(out)
        for name, columns in ((contract.RESULTS, result_header(plan)), (contract.STEPS, STEP_COLUMNS),
                              (contract.JOINTS, JOINT_COLUMNS), (contract.POSES, POSE_COLUMNS)):
            header = ""
            if (out / name).exists():
                with open(out / name) as f:
                    header = f.readline().strip()
            if header and header != ",".join(columns):
                raise KmfbenchError(f"cannot resume: {out / name} has other columns than this version of "
                                    f"kmfbench writes ({header}); run anew or choose another --out",
                                    source=str(out / name))
        return finished_shards(out, plan)
    # a fresh run: earlier results are moved aside, not deleted
    old_files = [p for p in out.iterdir() if p.is_file() or p.name == SHARDS_DIR]
    if any(p.name in contract.packed_names(contract.RESULTS) for p in old_files):
        backup = out / ".previous"
        shutil.rmtree(backup, ignore_errors=True)
        backup.mkdir()
        for p in old_files:
            p.replace(backup / p.name)
    shutil.rmtree(out / SHARDS_DIR, ignore_errors=True)
    write_atomic(out / contract.STUDY, study_text)
    return set()


def auto_executor(shards: int, episodes: int) -> str:
    """``--executor auto``: the process pool where there are two cores or more, two shards or
    more and at least :data:`contract.POOL_FROM` episodes to run (below, the pool's start
    costs more than it saves), else this process."""
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    return "processes" if cores > 1 and shards > 1 and episodes >= contract.POOL_FROM else "local"


def execute(plan: Plan, out: Path, executor: str = "local", resume: bool = False,
            argv: list[str] | None = None, progress: Callable[[int, int], None] | None = None,
            address: str | None = None, workers: int | None = None) -> dict:
    """Run the shards not yet finished in ``out`` and write their files; returns meta.

    ``meta["failed"]`` lists the cells that failed (after a retry on Ray); their errors are
    in ``failures.json`` and the report.
    """
    done = prepare(plan, out, resume)
    shards = [s for c in plan.cells for s in c.shards()]
    todo = [s for s in shards if (s.cell.index, s.index) not in done]
    if executor == "auto":
        executor = auto_executor(len(todo), sum(s.hi - s.lo for s in todo))
    meta = provenance(plan, executor, argv or [])
    meta_path = out / contract.META
    wall: dict[str, float] = {}  #: seconds spent on each cell's shards (of this run and the one resumed)
    if resume and meta_path.exists():
        old = json.loads(meta_path.read_text())
        meta["resumed_from"] = old.get("start")
        wall = {k: float(v) for k, v in (old.get("cell_wall_s") or {}).items()}
    write_atomic(meta_path, json.dumps(meta, indent=2))
    if executor == "local":
        stream = run_local(todo)
    elif executor == "processes":
        stream = run_processes(todo, workers=workers)
    else:
        stream = run_ray(todo, address=address)
    n_done = len(shards) - len(todo)
    if progress:
        progress(n_done, len(shards))
    t0 = time.perf_counter()
    failures: list[CellFailure] = []
    hosts = set(meta["hosts"])
    for item in stream:
        if isinstance(item, CellFailure):
            failures.append(item)
        else:
            write_shard(out, plan, item)
            hosts.add(item.host or socket.gethostname())
            wall[str(item.cell)] = wall.get(str(item.cell), 0.0) + item.wall_s
        n_done += 1
        if progress:
            progress(n_done, len(shards))
    finalize(out, plan)
    write_failures(out, failures)
    meta["hosts"] = sorted(hosts)
    meta["failed"] = sorted({f.cell for f in failures})
    meta["end"] = datetime.now(timezone.utc).isoformat(timespec="seconds")
    meta["run_s"] = round(time.perf_counter() - t0, 3)
    meta["cell_wall_s"] = {k: round(wall[k], 3) for k in sorted(wall, key=int)}
    write_atomic(meta_path, json.dumps(meta, indent=2))
    return meta

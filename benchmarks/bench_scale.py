"""Episodes per second and peak memory of whole runs, from 100 to 100,000 episodes.

    python benchmarks/bench_scale.py [--sizes 1e2 1e3 1e4 1e5] [--devices cpu cuda]
                                     [--controller kmf] [--shard-size 1000]
                                     [--executor local|processes] [--workers N] [--out FILE.jsonl]
    python benchmarks/bench_scale.py --defaults --sizes 1e5   # what `kmfbench run` does unflagged

The paper's robustness task (kmf9, three control points at the ends of links 3, 6 and 9,
random targets with joints uniform in +-1 rad, budget 150 steps) as one cell of N
episodes, run by ``kmfbench run`` with ``traces: summary`` in shards of ``shard-size``,
each size in a fresh process. ``--defaults``: the study sets neither ``traces`` nor
``shard_size`` and the executor is ``auto``, as a study run without flags. Its peak
resident memory is that of the whole process tree (the run and its worker processes,
summed), sampled every 100 ms from /proc; where there is
no /proc, the largest of the run's and its workers' own peaks. Devices: those given that
this machine has (CUDA only where torch sees it). One JSON line per size and device:
episodes, seconds (the run, without starting Python), episodes per second, peak resident
memory (MB), success rate and median steps.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import textwrap
import time
from pathlib import Path

import torch
from _stamp import stamp

from kmfbench.studies.schema import Study

ROOT = Path(__file__).resolve().parents[1]

STUDY = textwrap.dedent("""\
    name: scale
    seed: 0
    robots: [kmf9]
    controllers: [{{name: {controller}}}]
    tasks:
      - name: random-targets
        control_points: [link_3, link_6, link_9]
        targets: {{random: {{count: {count}, low: -1.0, high: 1.0, seed: 0}}}}
    budget: 150
    device: {device}
    """)
FLAGGED = "traces: summary\nshard_size: {shard}\n"  #: the study's lines that --defaults leaves out

CHILD = textwrap.dedent("""\
    import json, resource, sys, time
    from pathlib import Path
    from kmfbench.report.loading import found
    from kmfbench.studies.plan import plan
    from kmfbench.studies.run import execute
    study, out, executor, workers = sys.argv[1:]
    t0 = time.perf_counter()
    meta = execute(plan(study), Path(out), executor=executor, workers=int(workers) or None)
    seconds = time.perf_counter() - t0
    import pandas as pd
    res = pd.read_csv(found(out, "results.csv"))
    peak = max(resource.getrusage(r).ru_maxrss for r in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN))
    print(json.dumps({"seconds": seconds, "peak_rss_mb": peak / 1024,
                      "success_rate": float((res["success"].astype(str) == "True").mean()),
                      "median_steps": float(res["steps"].median()), "device": meta["device"],
                      "executor": meta["executor"]}))
    """)


def _children(pid: int) -> list[int]:
    kids = []
    for task in Path(f"/proc/{pid}/task").iterdir():
        kids += [int(c) for c in (task / "children").read_text().split()]
    return kids


def _tree_rss_mb(root: int) -> float | None:
    """Resident memory (MB) of process ``root`` and all its descendants, from /proc."""
    if not Path(f"/proc/{root}").exists():
        return None
    tree, todo = set(), [root]
    while todo:
        pid = todo.pop()
        if pid not in tree:
            tree.add(pid)
            try:
                todo += _children(pid)
            except OSError:  # ended meanwhile
                pass
    kb = 0
    for pid in tree:
        try:
            for line in Path(f"/proc/{pid}/status").read_text().splitlines():
                if line.startswith("VmRSS:"):
                    kb += int(line.split()[1])
        except OSError:
            pass
    return kb / 1024


def _run_sampled(cmd: list[str]) -> tuple[subprocess.CompletedProcess, float | None]:
    """Run ``cmd``, sampling the resident memory of its process tree; returns the process
    and the largest sample (None without /proc)."""
    with tempfile.TemporaryFile("w+") as out, tempfile.TemporaryFile("w+") as err:
        proc = subprocess.Popen(cmd, cwd=ROOT, stdout=out, stderr=err, text=True)
        peak = None
        while proc.poll() is None:
            rss = _tree_rss_mb(proc.pid)
            if rss is not None:
                peak = rss if peak is None else max(peak, rss)
            time.sleep(0.1)
        out.seek(0)
        err.seek(0)
        return subprocess.CompletedProcess(cmd, proc.returncode, out.read(), err.read()), peak


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", nargs="+", type=float, default=[1e2, 1e3, 1e4, 1e5])
    ap.add_argument("--devices", nargs="+", default=["cpu", "cuda"])
    ap.add_argument("--controller", default="kmf")
    ap.add_argument("--shard-size", type=int, default=1000)
    ap.add_argument("--executor", choices=["local", "processes", "auto"], default="local")
    ap.add_argument("--defaults", action="store_true",
                    help="the study's default traces and shard size, and --executor auto")
    ap.add_argument("--workers", type=int, default=0, help="worker processes (0: one per CPU)")
    ap.add_argument("--out", type=Path, help="also append the JSON lines to this file")
    args = ap.parse_args()
    if args.defaults:
        args.executor = "auto"
    devices = [d for d in args.devices if d == "cpu" or (d.startswith("cuda") and torch.cuda.is_available())]
    skipped = [d for d in args.devices if d not in devices]
    if skipped:
        print(f"skipped (not on this machine): {', '.join(skipped)}", file=sys.stderr)
    for device in devices:
        for size in args.sizes:
            n = int(size)
            with tempfile.TemporaryDirectory() as tmp:
                study = Path(tmp) / "scale.yaml"
                flagged = "" if args.defaults else FLAGGED.format(shard=args.shard_size)
                study.write_text(STUDY.format(controller=args.controller, count=n, device=device) + flagged)
                proc, tree_peak = _run_sampled([sys.executable, "-c", CHILD, str(study), str(Path(tmp) / "out"),
                                                args.executor, str(args.workers)])
            if proc.returncode != 0:
                print(proc.stderr, file=sys.stderr)
                raise SystemExit(proc.returncode)
            child = json.loads(proc.stdout.strip().splitlines()[-1])
            shard = Study.model_fields["shard_size"].default if args.defaults else args.shard_size
            line = {"device": device, "device_name": child["device"]["name"], "controller": args.controller,
                    "episodes": n, "defaults": args.defaults, "shard_size": shard,
                    "executor": child["executor"],  # what auto chose, with --defaults
                    # the pool starts no more workers than there are shards
                    "workers": min(args.workers or os.cpu_count(), math.ceil(n / shard))
                    if child["executor"] == "processes" else 1,
                    "cpus": os.cpu_count(),
                    "seconds": round(child["seconds"], 2), "episodes_per_s": round(n / child["seconds"], 1),
                    "peak_rss_mb": round(tree_peak if tree_peak is not None else child["peak_rss_mb"], 1),
                    "success_rate": child["success_rate"],
                    "median_steps": child["median_steps"]}
            print(json.dumps(line), flush=True)
            if args.out:
                with open(args.out, "a") as f:
                    f.write(json.dumps({**line, **stamp()}) + "\n")


if __name__ == "__main__":
    main()

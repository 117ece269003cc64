"""The same study three ways: locally, on Ray, and interrupted then resumed.

    python benchmarks/check_executors.py [--study studies/paper-dof-sweep.yaml] [--out /tmp/kmfbench-executors]

Runs the study (1) with the local executor, (2) with ``--executor ray`` on a local Ray
instance, (3) locally again, interrupted with SIGINT once some cells have finished, then
``--resume``d. It prints the wall time of each and whether results.csv (without the
timing column), steps.csv and joints.csv are identical to the local run's. The last line
is one JSON object.
"""

from __future__ import annotations

import argparse
import json
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]


def kmfbench(*args: str) -> float:
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-m", "kmfbench.cli", *args], cwd=ROOT, check=True,
                   stdout=subprocess.DEVNULL)
    return time.perf_counter() - t0


def same(a: Path, b: Path) -> bool:
    ra = pd.read_csv(a / "results.csv")
    rb = pd.read_csv(b / "results.csv")
    return ra.equals(rb) and all((a / f).read_bytes() == (b / f).read_bytes() for f in ("steps.csv", "joints.csv"))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--study", default="studies/paper-dof-sweep.yaml")
    ap.add_argument("--out", default="/tmp/kmfbench-executors")
    args = ap.parse_args()
    out = Path(args.out)
    shutil.rmtree(out, ignore_errors=True)
    local, ray_dir, resumed = out / "local", out / "ray", out / "resumed"
    t_local = kmfbench("run", args.study, "--out", str(local))
    t_ray = kmfbench("run", args.study, "--out", str(ray_dir), "--executor", "ray")
    n_cells = pd.read_csv(local / "results.csv")["cell"].nunique()
    proc = subprocess.Popen([sys.executable, "-m", "kmfbench.cli", "run", args.study, "--out", str(resumed)],
                            cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    results = resumed / "results.csv"
    while proc.poll() is None:
        if results.exists() and pd.read_csv(results)["cell"].nunique() >= max(1, n_cells // 3):
            proc.send_signal(signal.SIGINT)
            break
        time.sleep(0.05)
    proc.wait()
    kept = pd.read_csv(results)["cell"].nunique() if results.exists() else 0
    t_resume = kmfbench("run", args.study, "--out", str(resumed), "--resume")
    report = {"study": args.study, "cells": n_cells, "local_s": round(t_local, 1), "ray_s": round(t_ray, 1),
              "ray_equals_local": same(local, ray_dir), "interrupted_exit_code": proc.returncode,
              "cells_kept_at_interrupt": kept, "resume_s": round(t_resume, 1),
              "resumed_equals_local": same(local, resumed)}
    print(f"{args.study}: {n_cells} cells; local {t_local:.1f} s, ray {t_ray:.1f} s (both including start-up)")
    print(f"ray results identical to local: {report['ray_equals_local']}")
    print(f"interrupted (exit {proc.returncode}) with {kept} of {n_cells} cells kept; resumed in {t_resume:.1f} s; "
          f"identical to local: {report['resumed_equals_local']}")
    print(json.dumps(report))


if __name__ == "__main__":
    main()

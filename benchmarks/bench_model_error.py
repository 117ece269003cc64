"""The model-error study's cost: its largest cells run again, one at a time, timed.

Reads the committed run's per-cell wall times (``reports/model-error/meta.json``), takes the
``--cells`` slowest (200 episodes each, one batch) and runs each again in this process, one
after another. Prints each wall time beside the committed one; the goal is under 2 minutes a
cell on 2 cores.

    python benchmarks/bench_model_error.py [--cells 3] [--json OUT]
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

from _stamp import stamp

from kmfbench.studies import plan as planning
from kmfbench.studies.cells import run_shard

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--cells", type=int, default=3)
    ap.add_argument("--study", default="model-error")
    ap.add_argument("--json", type=Path)
    a = ap.parse_args()
    folder = ROOT / "reports" / a.study
    walls = json.loads((folder / "meta.json").read_text())["cell_wall_s"]
    p = planning.plan(folder / "study.yaml", device="cpu")
    slowest = sorted(walls, key=lambda c: -walls[c])[:a.cells]
    out = []
    for index in slowest:
        cell = p.cells[int(index)]
        t = time.perf_counter()
        for shard in cell.shards():
            run_shard(shard)
        wall = time.perf_counter() - t
        row = {"cell": int(index), "robot": cell.robot, "controller": cell.label, **cell.sweep,
               "episodes": cell.n_episodes, "wall_s": round(wall, 1), "committed_wall_s": walls[index]}
        out.append(row)
        print(json.dumps(row), flush=True)
    print(f"largest cell: {max(r['wall_s'] for r in out):.1f} s (goal: under 120 s on 2 cores)")
    if a.json:
        a.json.write_text(json.dumps({**stamp(), "cells": out}, indent=2) + "\n")


if __name__ == "__main__":
    main()

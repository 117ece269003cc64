"""The cost of a tune: ``--trials`` trials of one controller on a study's tuning split, timed.

Runs ``kmfbench tune`` (in this process) on a copy of the study that keeps only the named
controller and, of a study swept over worlds, one world (``--world``, the kinematic one by default),
its tuning split ``--count`` targets per robot and cell (17: 102 episodes a trial on the fair
study's three robots and two arrangements), into a fresh folder, and prints the wall time, the
trials, the episodes per trial and the best objective. The goal: a 40-trial tune of one
controller on a kinematic split of about 100 episodes under 5 minutes on 2 cores.

    python benchmarks/bench_tune.py [--study fair] [--controller kmf] [--trials 40] [--world kinematic]
                                   [--count 17] [--json OUT]
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import yaml
from _stamp import stamp

from kmfbench.studies import plan as planning
from kmfbench.studies.tuning import tune


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--study", default="fair")
    ap.add_argument("--controller", default="kmf")
    ap.add_argument("--trials", type=int, default=40)
    ap.add_argument("--world", default="kinematic",
                    help="the value of the study's world axis to keep (the others dropped), if it has one")
    ap.add_argument("--count", type=int, default=17, help="the tuning split's targets per robot and cell")
    ap.add_argument("--json", type=Path)
    a = ap.parse_args()
    path = planning.study_path(a.study)
    data = yaml.safe_load(path.read_text())
    worlds = data.get("sweep", {}).get("world")
    if worlds is not None:
        worlds["values"] = {a.world: worlds["values"][a.world]}
    data["split"]["tune"]["count"] = a.count
    data["controllers"] = [c for c in data["controllers"] if c["name"] == a.controller and "tuned" not in c][:1]
    with tempfile.TemporaryDirectory() as tmp:
        study = Path(tmp) / path.name
        study.write_text(yaml.safe_dump(data))
        t = time.perf_counter()
        out = tune(study, Path(tmp) / "out", trials=a.trials, echo=lambda _: None)
        wall = time.perf_counter() - t
    entry = out["controllers"][a.controller]
    result = {"study": a.study, "world": a.world if worlds is not None else None, "controller": a.controller,
              "trials": entry["trials"],
              "episodes_per_trial": entry["episodes_per_trial"], "wall_s": round(wall, 1),
              "objective": entry["objective"], "objective_at_preset": entry["objective_at_preset"]}
    print(json.dumps(result, indent=2))
    if a.json:
        a.json.write_text(json.dumps({**stamp(), **result}, indent=2) + "\n")


if __name__ == "__main__":
    main()

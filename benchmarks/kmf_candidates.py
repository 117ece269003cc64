"""kmf's preset against parameter candidates and broyden, on every world, side by side in one run.

    python benchmarks/kmf_candidates.py [--targets 150] [--only physics] [--json OUT]
    python benchmarks/kmf_candidates.py --candidate 'first=0.4: {"positions": {"first": 0.4}}'
    python benchmarks/kmf_candidates.py --only physics-all --candidate 'first=0.3: {"positions": {"first": 0.3}}'

The question it measures: where does kmf need more steps than broyden (the physics
study's goal: kmf's median at most broyden's), and what do candidate values of kmf's
parameters change there and everywhere else. One set of parameters for every world: each
candidate runs unchanged on

- ``kinematic``: the Panda, the iiwa14, the UR5 and kmf9, with the end effector and with
  three points (chain fractions 0.34, 0.67, 1), random targets (joints uniform in +-1 rad within
  the limits), sigma 0.01;
- ``unbundled``: a 7-joint arm from a random DH table (seeded here, not shipped);
- ``robustness``: kmf9's three points link_3, link_6, link_9 (the paper's robustness setting,
  ``reports/robustness-10k`` at ``--targets`` x 8 targets), sigma 0.03;
- ``hyper-redundancy``: the snakes snake20 and snake50, the end effector and three points,
  joints uniform in +-0.5 rad, sigma 0.03 (``reports/hyper-redundancy``'s 100 targets);
- ``precision``: kmf9 and the Panda, the end effector and three points, sigma 0.003
  (``reports/precision``'s 100 targets);
- ``continuum``: tdcr2 and tdcr3, the end effector and three points, sigma 0.01;
- ``nuisances``: the Panda's three points with a 10 % gain error, backlash 0.005 rad, 1 mm
  tracking noise, an unknown camera frame;
- ``physics``: the Panda and the iiwa14 in MuJoCo, the end effector and three points, no
  payload and 3 kg, sigma 0.01: the physics study's 200 targets;
- ``physics-all`` (only when named in ``--only``): every cell of the physics study at sigma
  0.01, kmf9 and the payloads of 1 kg and 3 kg picked up at step 10 as well (24 cells).

The targets are the bundled studies' (task ``random-targets``, study seed 0): the robustness
setting's are robustness-10k's first, the physics, hyper-redundancy and precision settings' those
studies': their kmf and broyden episodes are checked against the committed reports' rows.

Each setting is one study (budget 150, no traces) run by ``kmfbench.run`` on every core. Prints
per setting and cell the success, the median steps (a failure counted at the budget) and the
medians of the phases, a mark where a kmf variant's median is above broyden's, and last one
JSON line (``--json`` also writes it to a file).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import tempfile
import time
from pathlib import Path

import pandas as pd
import yaml
from _stamp import stamp

import kmfbench
from kmfbench.report.loading import found
from kmfbench.studies.plan import study_path

#: label -> kmf parameter overrides; the preset itself runs as ``kmf``
CANDIDATES: dict[str, dict] = {
    "first=0.4,step=0.2": {"positions": {"first": 0.4}, "step": 0.2},
    "first=0.4,reexplore=0.1": {"positions": {"first": 0.4}, "explore": {"reexplore_threshold": 0.1}},
    "first=0.4,reexplore=0.1,step=0.2": {"positions": {"first": 0.4}, "explore": {"reexplore_threshold": 0.1},
                                         "step": 0.2},
}
THREE = [0.34, 0.67, 1.0]


def random_dh(folder: Path, seed: int = 7) -> str:
    """A 7-joint arm from a random DH table (standard DH: a in 0.05..0.35 m, d in 0..0.3 m,
    twists of +-90 degrees or 0), written as ``folder/dh7rand.dh.yaml`` and its URDF; returns the URDF's path."""
    import random

    from kmfbench.robots import dh

    rng = random.Random(seed)
    joints = [{"type": "revolute", "d": round(rng.uniform(0.0, 0.3), 3), "theta": 0.0,
               "a": round(rng.uniform(0.05, 0.35), 3), "alpha": rng.choice([1.5708, -1.5708, 0.0]),
               "lower": -2.9, "upper": 2.9} for _ in range(7)]
    path = folder / "dh7rand.dh.yaml"
    path.write_text(yaml.safe_dump({"name": "dh7rand", "convention": "standard",
                                    "source": "benchmarks/kmf_candidates.py, random.Random(7)", "joints": joints}))
    return str(dh.write_urdf(dh.load_table(path), folder / "dh7rand.urdf"))


def settings(targets: int, folder: Path) -> dict[str, dict]:
    arrangements = {"path": "tasks[0].chain_fractions", "values": {"end effector": [1.0], "three points": THREE}}
    random_targets = {"random": {"count": targets, "seed": 1}}
    return {
        "kinematic": {"robots": ["panda", "iiwa14", "ur5", "kmf9"], "sigma": 0.01,
                      "tasks": [{"name": "random-targets", "targets": random_targets}],
                      "sweep": {"arrangement": arrangements}},
        "unbundled": {"robots": [random_dh(folder)], "sigma": 0.01,
                      "tasks": [{"name": "random-targets", "targets": random_targets}],
                      "sweep": {"arrangement": arrangements}},
        "robustness": {"robots": ["kmf9"], "sigma": 0.03,
                       "tasks": [{"name": "random-targets", "control_points": ["link_3", "link_6", "link_9"],
                                  "targets": {"random": {"count": 8 * targets, "low": -1.0, "high": 1.0,
                                                         "seed": 0}}}]},
        "hyper-redundancy": {"robots": ["snake20", "snake50"], "sigma": 0.03,
                             "tasks": [{"name": "random-targets",
                                        "targets": {"random": {"count": 100, "low": -0.5, "high": 0.5, "seed": 0}}}],
                             "sweep": {"arrangement": {"path": "tasks[0].chain_fractions",
                                                       "values": {"ee": [1.0], "3-points": THREE}}}},
        "precision": {"robots": ["kmf9", "panda"], "sigma": 0.003,
                      "tasks": [{"name": "random-targets",
                                 "targets": {"random": {"count": 100, "low": -1.0, "high": 1.0, "seed": 0}}}],
                      "sweep": {"arrangement": {"path": "tasks[0].chain_fractions",
                                                "values": {"ee": [1.0], "3-points": THREE}}}},
        "continuum": {"robots": ["tdcr2", "tdcr3"], "sigma": 0.01,
                      "tasks": [{"name": "random-targets", "targets": random_targets}],
                      "sweep": {"arrangement": arrangements}},
        "nuisances": {"robots": ["panda"], "sigma": 0.01,
                      "tasks": [{"name": "random-targets", "chain_fractions": THREE, "targets": random_targets}],
                      "sweep": {"nuisance": {"values": {
                          "gain error 10 %": {"actuation.gain_error": 0.1},
                          "backlash 0.005": {"actuation.backlash": 0.005},
                          "noise 1 mm": {"noise.mm": 1.0},
                          "camera random": {"camera": "random"}}}}},
        "physics": physics(["panda", "iiwa14"], PHYSICS_PAYLOADS, arrangements),
        "physics-all": physics(["panda", "iiwa14", "kmf9"], None, arrangements),
    }


#: the payloads of the ``physics`` setting (``physics-all``: every one of the study's)
PHYSICS_PAYLOADS = ["0 kg", "3 kg"]


def physics(robots: list[str], payloads: list[str] | None, arrangements: dict) -> dict:
    """The physics study's cells at sigma 0.01 (its 200 targets) for these robots and payloads
    (None: all), the payload sweep read from the bundled study."""
    sweep = yaml.safe_load(study_path("physics").read_text())["sweep"]["payload"]["values"]
    return {"robots": robots, "sigma": 0.01, "world": {"name": "physics"},
            "tasks": [{"name": "random-targets", "targets": {"random": {"count": 200, "seed": 0}}}],
            "sweep": {"arrangement": arrangements,
                      "payload": {"values": {k: v for k, v in sweep.items() if payloads is None or k in payloads}}}}


#: settings that run only when ``--only`` names them
NAMED_ONLY = {"physics-all"}


def run_setting(name: str, body: dict, candidates: dict[str, dict], folder: Path) -> pd.DataFrame:
    controllers = [{"name": "kmf"}] + [{"name": "kmf", "label": label, "params": params}
                                       for label, params in candidates.items()] + [{"name": "broyden"}]
    study = {"name": f"candidates-{name}", "seed": 0, "controllers": controllers, "budget": 150,
             "traces": "none", **body}
    path = folder / f"{name}.yaml"
    path.write_text(yaml.safe_dump(study, sort_keys=False))
    out = kmfbench.run(str(path), out=folder / name, executor="processes")
    return pd.read_csv(found(out, "results.csv"))


#: settings whose kmf and broyden episodes are a committed report's: (report, its rows that are these)
COMMITTED = {
    "physics": ("reports/physics", lambda r: (r["sigma"] == 0.01) & r["payload"].isin(PHYSICS_PAYLOADS)),
    "physics-all": ("reports/physics", lambda r: r["sigma"] == 0.01),
    "robustness": ("reports/robustness-10k", lambda r: r["seed"] >= 0),
    "hyper-redundancy": ("reports/hyper-redundancy", lambda r: r["seed"] >= 0),
    "precision": ("reports/precision", lambda r: r["sigma"] == 0.003),
}


def against_committed(name: str, df: pd.DataFrame) -> str | None:
    """How many of the setting's kmf and broyden episodes equal the committed report's rows
    of the same episodes (success and steps); None where the setting has no such report."""
    if name not in COMMITTED:
        return None
    folder, rows = COMMITTED[name]
    old = pd.read_csv(found(Path(__file__).resolve().parents[1] / folder, "results.csv"))
    old = old[rows(old) & old["controller"].isin(["kmf", "broyden"])]
    keys = ["controller", "robot", "seed"] + [c for c in ("arrangement", "payload") if c in df.columns]
    new = df[df["controller"].isin(["kmf", "broyden"])]
    both = new.merge(old, on=keys, suffixes=("", "_old"))
    same = ((both["success"] == both["success_old"]) & (both["steps"] == both["steps_old"])).sum()
    return f"{same} of {len(new)} kmf and broyden episodes as in {folder} ({len(both)} found there)"


def summarise(df: pd.DataFrame) -> pd.DataFrame:
    df = df.copy()
    df["robot"] = df["robot"].map(lambda r: Path(r).stem)  # a robot given by its file: the file's name
    df["points"] = df["control_points"].str.split().str.len()
    axes = [c for c in ("robot", "points", "nuisance", "payload") if c in df.columns]
    g = df.groupby(axes + ["controller"], sort=False)
    return g.agg(n=("success", "size"), success=("success", "mean"), steps=("steps", "median"),
                 discovery=("discovery_steps", "median"), explore=("explore_steps", "median"),
                 control=("control_steps", "median")).reset_index()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--targets", type=int, default=150, help="random targets per cell (physics: its study's 200)")
    ap.add_argument("--only", nargs="*", help="the settings to run (default: all)")
    ap.add_argument("--candidate", action="append", default=[],
                    help="'LABEL: {json of kmf params}' (default: the two built in)")
    ap.add_argument("--json", help="also write the JSON line to this file")
    a = ap.parse_args()
    candidates = CANDIDATES
    if a.candidate:
        candidates = {}
        for c in a.candidate:
            label, _, params = c.partition(":")
            candidates[label.strip()] = json.loads(params)
    record: dict = {"candidates": candidates, "targets": a.targets, "settings": {}}
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        for name, body in settings(a.targets, folder).items():
            if (a.only and name not in a.only) or (name in NAMED_ONLY and not a.only):
                continue
            t0 = time.perf_counter()
            df = run_setting(name, body, candidates, folder)
            wall = time.perf_counter() - t0
            s = summarise(df)
            check = against_committed(name, df)
            keys = [c for c in s.columns if c in ("robot", "points", "nuisance", "payload")]
            ref = {tuple(r[k] for k in keys): r["steps"] for _, r in s[s.controller == "broyden"].iterrows()}
            s["above_broyden"] = [r["controller"] != "broyden" and r["steps"] > ref.get(tuple(r[k] for k in keys),
                                                                                      math.inf)
                                  for _, r in s.iterrows()]
            print(f"\n## {name} ({wall:.0f} s)" + (f": {check}" if check else ""))
            print(s.to_string(index=False, float_format=lambda v: f"{v:.3f}"))
            record["settings"][name] = {"wall_s": round(wall, 1), "committed": check,
                                        "cells": s.to_dict(orient="records")}
            sys.stdout.flush()
    line = json.dumps(record, default=str)
    print(line)
    if a.json:
        Path(a.json).write_text(json.dumps({**stamp(), **record}, indent=1, default=str) + "\n")


if __name__ == "__main__":
    main()

"""Batched episodes against a Python loop of single episodes, and where the time goes.

    python benchmarks/bench_episodes.py [--controller kmf-paper] [--combine averaged]

The paper's robustness setting (``studies/paper-robustness.yaml``: kmf9, three control
points at the ends of links 3, 6 and 9, 100 random targets with joints uniform in +-1 rad,
budget 150 steps)
run (a) as one batch of 100 episodes and (b) one episode at a time, in the same process
with the same seeds; the per-episode results of the two must agree. Then a profile of
the batched run splits its time into FK, neighbour search, DQreg (L-BFGS) and the rest.
The last line is one JSON object.
"""

from __future__ import annotations

import argparse
import cProfile
import dataclasses
import json
import pstats
import sys
import time
from pathlib import Path

import torch

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from kmfbench import controllers, episode  # noqa: E402
from kmfbench.studies.build import episodes  # noqa: E402
from kmfbench.studies.plan import plan  # noqa: E402


def one(ep: episode.Episodes, b: int) -> episode.Episodes:
    return dataclasses.replace(ep, q0=ep.q0[b:b + 1], targets=ep.targets[b:b + 1], seeds=[ep.seeds[b]])


def profile_split(ep: episode.Episodes, make) -> dict[str, float]:
    prof = cProfile.Profile()
    prof.enable()
    episode.run(ep, make())
    prof.disable()
    stats = pstats.Stats(prof)
    total = max(v[3] for v in stats.stats.values())  # the outermost cumulative time

    def cum(func_name: str, file_part: str) -> float:
        return sum(v[3] for (f, _, name), v in stats.stats.items() if name == func_name and file_part in f)

    parts = {"fk_s": cum("fk", "robots/model.py"),
             "neighbours_s": cum("neighbours", "controllers/memory.py"),
             "dqreg_lbfgs_s": cum("solve", "dqreg.py"),
             "intermediate_targets_s": cum("step_toward", "dq.py")}
    parts["other_s"] = total - sum(parts.values())
    parts["total_s"] = total
    return parts


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--controller", default="kmf-paper")
    ap.add_argument("--combine", default="averaged", choices=["averaged", "fused"])
    ap.add_argument("--episodes", type=int, default=100)
    args = ap.parse_args()
    cell = next(c for c in plan(ROOT / "studies" / "paper-robustness.yaml").cells
                if c.task.targets.random.high == 1.0)  # targets with joints uniform in +-1 rad
    ep, _ = episodes(cell)
    if args.episodes < len(ep.seeds):
        ep = dataclasses.replace(ep, q0=ep.q0[:args.episodes], targets=ep.targets[:args.episodes],
                                 seeds=ep.seeds[:args.episodes])
    B = len(ep.seeds)

    def make():
        return controllers.make(args.controller, {"model": {"combine": args.combine}})

    t0 = time.perf_counter()
    batched = episode.run(ep, make())
    batched_s = time.perf_counter() - t0
    t0 = time.perf_counter()
    singles = [episode.run(one(ep, b), make()) for b in range(B)]
    loop_s = time.perf_counter() - t0
    same_steps = sum(int(s.steps[0]) == int(batched.steps[b]) for b, s in enumerate(singles))
    same_success = sum(bool(s.success[0]) == bool(batched.success[b]) for b, s in enumerate(singles))
    print(f"{args.controller} ({args.combine}), {B} episodes of kmf9 with 3 control points, torch threads "
          f"{torch.get_num_threads()}")
    print(f"batched: {batched_s:.2f} s; loop of single episodes: {loop_s:.2f} s; speedup {loop_s / batched_s:.1f}x")
    print(f"per-episode agreement of batch and loop: steps {same_steps}/{B}, success {same_success}/{B}")
    split = profile_split(ep, make)
    total = split["total_s"]
    print("batched run under cProfile (profiling adds overhead; shares are what matter):")
    for k in ("fk_s", "neighbours_s", "dqreg_lbfgs_s", "intermediate_targets_s", "other_s"):
        print(f"  {k[:-2]:22s} {split[k]:7.2f} s  {100 * split[k] / total:5.1f} %")
    steps = batched.steps.float()
    print(json.dumps({
        "controller": args.controller, "combine": args.combine, "episodes": B,
        "batched_s": round(batched_s, 3), "loop_s": round(loop_s, 3), "speedup": round(loop_s / batched_s, 2),
        "success_rate": float(batched.success.float().mean()), "median_steps": float(steps.median()),
        "agree_steps": same_steps, "agree_success": same_success,
        "profile_share": {k[:-2]: round(split[k] / total, 3) for k in split if k != "total_s"},
    }))


if __name__ == "__main__":
    main()

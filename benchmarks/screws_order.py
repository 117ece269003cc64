"""The screws planner with the actuators listed from the base, from the tip, and shuffled.

kmf9, three points (link_3, link_6, link_9), random targets (joints uniform in +-1 rad),
budget 150, sigma 0.03: success and median steps per listing order, and the compute per
episode of screws beside kmf's on the same episodes, measured side by side.

    python benchmarks/screws_order.py [--targets 100] [--json OUT]

The compute ratio is screws' wall time over kmf's on the same episodes, base to tip.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from pathlib import Path

import torch
from _stamp import stamp

from kmfbench import controllers, episode, seeding
from kmfbench.robots import registry

POINTS = ["link_3", "link_6", "link_9"]


def episodes(count: int, enabled: list[int]) -> episode.Episodes:
    robot = registry.load("kmf9")
    g = torch.Generator().manual_seed(0)
    q_t = 2 * torch.rand(count, 9, generator=g, dtype=torch.float64) - 1
    return episode.Episodes(robot=robot, points=POINTS, q0=torch.zeros(count, 9, dtype=torch.float64),
                            targets=robot.fk(q_t, POINTS), enabled=enabled,
                            seeds=[seeding.derive("screws-order", i) for i in range(count)])


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--targets", type=int, default=100)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args()
    torch.set_num_threads(1)
    out = {}
    g = torch.Generator().manual_seed(1)
    orders = {"base to tip": list(range(9)), "tip to base": list(range(9))[::-1],
              "shuffled": torch.randperm(9, generator=g).tolist()}
    for label, enabled in orders.items():
        for name in ("screws", "kmf"):
            if name == "kmf" and label != "base to tip":
                continue
            t0 = time.perf_counter()
            res = episode.run(episodes(args.targets, enabled), controllers.make(name))
            wall = time.perf_counter() - t0
            steps = res.steps[res.success].tolist()
            med = statistics.median(steps) if steps else float("nan")
            out[f"{label}, {name}"] = {"success": float(res.success.double().mean()), "median_steps": med,
                                       "ms_per_episode": round(1000 * wall / args.targets, 1), "order": enabled}
            print(f"{label:12s} {name:7s} success {100 * res.success.double().mean():5.1f} %  median steps {med:5.1f}"
                  f"  {1000 * wall / args.targets:7.1f} ms per episode  (order {enabled})", flush=True)
    ratio = out["base to tip, screws"]["ms_per_episode"] / out["base to tip, kmf"]["ms_per_episode"]
    print(f"screws' compute over kmf's (base to tip, same episodes): {ratio:.2f}x")
    out["compute_ratio"] = round(ratio, 2)
    if args.json:
        args.json.write_text(json.dumps({**stamp(), **out}, indent=1))


if __name__ == "__main__":
    main()

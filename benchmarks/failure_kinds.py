"""Where robustness-10k's failures end: each segment of kmf9 in its own solution or in the other one.

    python benchmarks/failure_kinds.py [--report reports/robustness-10k] [--controllers kmf broyden ...]

kmf9's three segments are each three revolute joints (DH alpha +-pi/2, a = 0.05 m): the
joint values (a + pi, -b, c + pi) give the link at a segment's end the rotation that
(a, b, c) give it, about 0.2 m away (tests/test_robots.py), the other solution: a local
minimum of the distance where DQdist is about 0.1, that controllers reaching along the
distance's slope do not leave.
The failed episodes of each controller's cell are run again (the same episodes: they fail
again), and each segment's final joints are classed against the target's joint values
(the study's random draw): "same" within 0.5 rad of them, "flipped" within 0.5 rad of the
other solution, else "other". Prints the counts per controller, the failures by the rotation
the worst point had to make at the start, and, last, one JSON line.
"""

from __future__ import annotations

import argparse
import json
import math
from collections import Counter
from pathlib import Path

import torch

from kmfbench import dq, episode, seeding
from kmfbench.report.loading import load_run
from kmfbench.studies.build import episodes
from kmfbench.studies.plan import plan

TOL = 0.5  #: rad
BINS = [0, 90, 120, 150, 165, 181]  #: degrees: the worst point's rotation to make at the start


def wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


def kind(q: list[float], qt: list[float]) -> str:
    a, b, c = q
    at, bt, ct = qt
    if max(abs(wrap(a - at)), abs(b - bt), abs(wrap(c - ct))) < TOL:
        return "same"
    if max(abs(wrap(a - at - math.pi)), abs(b + bt), abs(wrap(c - ct - math.pi))) < TOL:
        return "flipped"
    return "other"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--report", type=Path, default=Path("reports/robustness-10k"))
    ap.add_argument("--controllers", nargs="+", default=["kmf", "kmf-local", "kmf-local-rotations-from-the-start",
                                                         "broyden", "broyden-positions-first"])
    args = ap.parse_args()
    torch.set_num_threads(1)
    p = plan(args.report / "study.yaml")
    res = load_run(args.report).results  # results.csv or its .gz, success as bool
    out = {}
    for cell in p.cells:
        if cell.label not in args.controllers:
            continue
        ep, _ = episodes(cell)
        t = cell.task.targets
        g = seeding.generator(cell.seed, cell.task.name, "targets", t.random.seed)
        q_t = -1 + 2 * torch.rand(t.random.count, len(ep.enabled), generator=g, dtype=ep.robot.dtype)
        failed = [int(s) for s in res[(res.cell == cell.index) & ~res.success].seed]
        rows = torch.tensor(failed, dtype=torch.long)
        again = episode.Episodes(robot=ep.robot, points=ep.points, q0=ep.q0[rows], targets=ep.targets[rows],
                                 seeds=[ep.seeds[i] for i in failed], enabled=ep.enabled, budget=ep.budget,
                                 sigma=ep.sigma)
        r = episode.run(again, cell.make_controller())
        assert not r.success.any(), "a failed episode succeeded when run again"
        counts: Counter = Counter()
        for i, f in enumerate(failed):
            q = r.trace_q[i, int(r.steps[i])].tolist()
            counts[" ".join(kind(q[3 * s:3 * s + 3], q_t[f, 3 * s:3 * s + 3].tolist()) for s in range(3))] += 1
        some = sum(n for k, n in counts.items() if "flipped" in k)
        # the failures by the rotation the worst point had to make at the start
        _, rot = dq.pose_error(ep.robot.fk(ep.q0, ep.points), ep.targets)
        worst = rot.amax(-1)
        fails = torch.zeros(len(worst), dtype=torch.bool)
        fails[rows] = True
        by_rotation = {}
        for lo, hi in zip(BINS[:-1], BINS[1:]):
            inside = (worst >= lo) & (worst < hi)
            by_rotation[f"{lo}-{hi}"] = [int((inside & fails).sum()), int(inside.sum())]
        print(f"{cell.label}: {len(failed)} failures, {some} with a segment in its other solution "
              f"({100 * some / max(len(failed), 1):.0f} %); segments 1, 2, 3 at the end:")
        for k, n in counts.most_common():
            print(f"  {k:<24} {n}")
        print("  failed / episodes by the worst point's start rotation (deg): "
              + ", ".join(f"{k}: {a} / {b}" for k, (a, b) in by_rotation.items()))
        out[cell.label] = {"failures": len(failed), "some_segment_flipped": some, "kinds": dict(counts),
                           "by_start_rotation_deg": by_rotation}
    print(json.dumps(out))


if __name__ == "__main__":
    main()

"""The per-step cost of a controller against the robot's actuators: snakes of the kmf9 pattern.

    python benchmarks/bench_redundancy.py [--robots snake20 snake200] [--episodes 1000] [--steps 40]

For each robot, ``--episodes`` episodes in one batch reach targets at joint vectors uniform
in +-1 rad (far: no episode ends within ``--steps``), with the end effector alone and with
three points along the chain; the batch runs ``--steps`` steps. Per step: the wall time of
the whole step and of the controller's part (its act and observe; the rest is the world's
forward kinematics and the runner), in ms, and each as a multiple of the first robot's.

Then why the steps grow with m: kmf's actuation lies in the span of its k = 6 n + 3 latest
primitives (n points), a k-dimensional subspace of the m actuators. On the true Jacobian J
(6 n x m) at 20 configurations (joints uniform in +-0.5 rad), for a random task-space step e,
the least-norm actuation within a random k-dimensional subspace P, ``P (J P)^+ e``, against
the least-norm one over all m actuators, ``J^+ e`` (the oracle's): the median ratio of their
norms over 20 subspaces each. The larger the joint motion for the same task step, the
larger the local model's linearisation error. The last line is one JSON object.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import torch

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from _stamp import stamp  # noqa: E402

from kmfbench import controllers, episode  # noqa: E402
from kmfbench.robots import registry  # noqa: E402

F64 = torch.float64


def timed(ctrl):
    """``ctrl`` with its act and observe timed into ``ctrl.spent`` (s)."""
    ctrl.spent = 0.0
    for name in ("act", "observe"):
        f = getattr(ctrl, name)

        def wrapped(*a, _f=f):
            t0 = time.perf_counter()
            out = _f(*a)
            ctrl.spent += time.perf_counter() - t0
            return out

        setattr(ctrl, name, wrapped)
    return ctrl


def control_points(robot, arrangement: str) -> list[str]:
    """The end effector (``ee``), or the links ending a third, two thirds and all of the chain."""
    return [robot.end_link] if arrangement == "ee" else [robot.chain_point(f) for f in (0.34, 0.67, 1.0)]


def measure(robot_name: str, arrangement: str, B: int, steps: int, controller: str) -> dict:
    robot = registry.load(robot_name)
    m = robot.n_joints
    pts = control_points(robot, arrangement)
    g = torch.Generator().manual_seed(0)
    q_t = 2 * torch.rand(B, m, generator=g, dtype=F64) - 1
    ep = episode.Episodes(robot=robot, points=pts, q0=torch.zeros(B, m, dtype=F64), targets=robot.fk(q_t, pts),
                          seeds=list(range(B)), budget=steps)
    ctrl = timed(controllers.make(controller))
    t0 = time.perf_counter()
    res = episode.run(ep, ctrl)
    wall = time.perf_counter() - t0
    taken = int(res.steps.max())
    return {"robot": robot_name, "actuators": m, "arrangement": arrangement, "episodes": B, "steps": taken,
            "ended_early": int((res.steps < steps).sum()), "step_ms": round(1e3 * wall / taken, 2),
            "controller_step_ms": round(1e3 * ctrl.spent / taken, 2)}


def subspace_ratio(robot_name: str, arrangement: str, configs: int = 20, draws: int = 20) -> tuple[int, float]:
    """k = min(m, 6 n + 3) and the median of |P (J P)^+ e| / |J^+ e| over configurations,
    subspaces P of dimension k and task steps e (see the module docstring)."""
    robot = registry.load(robot_name)
    m = robot.n_joints
    pts = control_points(robot, arrangement)
    k = min(m, 6 * len(pts) + 3)
    g = torch.Generator().manual_seed(1)
    q = torch.rand(configs, m, generator=g, dtype=F64) - 0.5
    J = robot.jacobian(q, pts).reshape(configs, 6 * len(pts), m)
    ratios = []
    for c in range(configs):
        e = torch.randn(J.shape[1], generator=g, dtype=F64)
        best = torch.linalg.pinv(J[c]) @ e
        for _ in range(draws):
            P = torch.linalg.qr(torch.randn(m, k, generator=g, dtype=F64))[0]
            ratios.append(float((P @ (torch.linalg.pinv(J[c] @ P) @ e)).norm() / best.norm()))
    return k, float(torch.tensor(ratios).median())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robots", nargs="+", default=["snake20", "snake50", "snake100", "snake200"])
    ap.add_argument("--episodes", type=int, default=1000)
    ap.add_argument("--steps", type=int, default=40)
    ap.add_argument("--controller", default="kmf")
    args = ap.parse_args()
    rows = [measure(r, a, args.episodes, args.steps, args.controller) for a in ("ee", "3-points") for r in args.robots]
    for a in ("ee", "3-points"):
        first = next(r for r in rows if r["arrangement"] == a)
        for r in rows:
            if r["arrangement"] == a:
                r["step_vs_first"] = round(r["step_ms"] / first["step_ms"], 2)
                r["controller_vs_first"] = round(r["controller_step_ms"] / first["controller_step_ms"], 2)
    print(f"{'robot':>9} {'m':>4} {'points':>9} {'ms/step':>9} {'x first':>8} {'controller ms':>14} {'x first':>8}")
    for r in rows:
        print(f"{r['robot']:>9} {r['actuators']:>4} {r['arrangement']:>9} {r['step_ms']:>9} {r['step_vs_first']:>8} "
              f"{r['controller_step_ms']:>14} {r['controller_vs_first']:>8}")
    print(f"{'robot':>9} {'m':>4} {'points':>9} {'k':>4} {'|subspace step| / |least-norm step|':>38}")
    for r in rows:
        r["subspace_k"], ratio = subspace_ratio(r["robot"], r["arrangement"])
        r["subspace_step_ratio"] = round(ratio, 2)
        print(f"{r['robot']:>9} {r['actuators']:>4} {r['arrangement']:>9} {r['subspace_k']:>4} "
              f"{r['subspace_step_ratio']:>38}")
    print(json.dumps({"benchmark": "redundancy", "controller": args.controller, **stamp(),
                      "rows": rows}))


if __name__ == "__main__":
    main()

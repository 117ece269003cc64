"""Episodes per second per world and preset, side by side in one run.

- kinematic: kmf9 with three points (link_3, link_6, link_9), joints uniform in +-1 rad;
- continuum: tdcr3 with every segment's end, pulls uniform in +-70 % of their limits;
- physics: the Panda's end effector in MuJoCo (gravity, servos), joints uniform in +-1 rad,
  and the physics world's overhead: the wall time of its episodes against MuJoCo's own
  stepping (``mj_step``) of the same number of substeps, measured beside it.

``--continuum-10k`` also times 10,000 tdcr3 episodes of kmf through ``kmfbench run`` with the
process pool (every core), as a user runs them.

    python benchmarks/bench_worlds.py [--episodes 100] [--physics-episodes 20] [--continuum-10k] [--json OUT]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import torch

from kmfbench import controllers, episode, seeding, worlds
from kmfbench.robots import registry
from kmfbench.studies.build import target_range

F64 = torch.float64
PRESETS = ["kmf", "kmf-paper", "screws", "broyden", "oracle", "oracle-servo"]


def episodes(robot_name: str, points: list[str] | None, count: int, **kw) -> episode.Episodes:
    robot = registry.load(robot_name)
    pts = points or [robot.end_link]
    enabled = list(range(robot.n_joints))
    lo, hi = target_range(robot, enabled, None, None)
    g = torch.Generator().manual_seed(0)
    q_t = lo + (hi - lo) * torch.rand(count, robot.n_joints, generator=g, dtype=F64)
    q0 = robot.clamp(torch.zeros(count, robot.n_joints, dtype=F64))
    return episode.Episodes(robot=robot, points=pts, q0=q0, targets=robot.fk(q_t, pts),
                            seeds=[seeding.derive("bench-worlds", i) for i in range(count)], **kw)


def timed(ep: episode.Episodes, name: str) -> dict:
    t0 = time.perf_counter()
    res = episode.run(ep, controllers.make(name))
    wall = time.perf_counter() - t0
    B = len(ep.seeds)
    return {"preset": name, "episodes": B, "wall_s": round(wall, 3), "episodes_per_s": round(B / wall, 2),
            "success": round(float(res.success.double().mean()), 4)}


def physics_overhead(count: int) -> dict:
    """The physics world's episodes (oracle-servo: a cheap controller) against MuJoCo stepping
    the same substeps directly, on the same machine in the same run."""
    ep = episodes("panda", None, count, budget=30, world="physics")
    built = {}
    real_build = worlds.build

    def keep(e, calibrated=False):
        built["world"] = w = real_build(e, calibrated)
        return w

    worlds.build = keep
    try:
        t0 = time.perf_counter()
        episode.run(ep, controllers.make("oracle-servo"))
        wall = time.perf_counter() - t0
    finally:
        worlds.build = real_build
    sim = built["world"].sim
    steps = int(sim.total_steps.sum())  # every episode's substeps
    raw = sim.raw_step_seconds(steps)  # MuJoCo stepping as many substeps of one episode directly
    return {"episodes": count, "substeps": steps, "world_s": round(wall, 3), "mujoco_s": round(raw, 3),
            "overhead": round(wall / raw, 3)}


def continuum_10k() -> dict:
    study = """name: bench-continuum-10k
robots: [tdcr3]
controllers: [{name: kmf}]
tasks: [{name: random, chain_fractions: [0.34, 0.67, 1.0], targets: {random: {count: 10000, seed: 0}}}]
budget: 150
sigma: 0.01
traces: summary
"""
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "study.yaml"
        path.write_text(study)
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-c", "from kmfbench.cli import app; app()", "run", str(path), "--out",
                        str(Path(d) / "out"), "--executor", "processes"], check=True, capture_output=True)
        return {"episodes": 10000, "wall_s": round(time.perf_counter() - t0, 1)}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--episodes", type=int, default=100)
    ap.add_argument("--physics-episodes", type=int, default=20)
    ap.add_argument("--continuum-10k", action="store_true")
    ap.add_argument("--json", type=Path)
    args = ap.parse_args()
    torch.set_num_threads(1)
    out: dict = {"machine": {"cpus": torch.get_num_threads()}, "worlds": {}}
    cases = {"kinematic (kmf9, 3 points)": episodes("kmf9", ["link_3", "link_6", "link_9"], args.episodes),
             "continuum (tdcr3, 3 points)": episodes("tdcr3", ["seg_1", "seg_2", "seg_3"], args.episodes)}
    for label, ep in cases.items():
        rows = out["worlds"][label] = [timed(ep, name) for name in PRESETS]
        for r in rows:
            print(f"{label:30s} {r['preset']:13s} {r['episodes_per_s']:9.2f} episodes/s  ({r['episodes']} in "
                  f"{r['wall_s']} s, success {100 * r['success']:.1f} %)", flush=True)
    ep = episodes("panda", None, args.physics_episodes, world="physics")
    rows = out["worlds"]["physics (panda, end effector)"] = [timed(ep, name) for name in ("kmf", "broyden",
                                                                                         "oracle-servo")]
    for r in rows:
        print(f"{'physics (panda, end effector)':30s} {r['preset']:13s} {r['episodes_per_s']:9.2f} episodes/s  "
              f"({r['episodes']} in {r['wall_s']} s, success {100 * r['success']:.1f} %)", flush=True)
    o = out["physics_overhead"] = physics_overhead(args.physics_episodes)
    print(f"physics world against MuJoCo's own stepping of the same {o['substeps']} substeps: {o['world_s']} s / "
          f"{o['mujoco_s']} s = {o['overhead']}x", flush=True)
    if args.continuum_10k:
        c = out["continuum_10k"] = continuum_10k()
        print(f"10,000 tdcr3 episodes of kmf through kmfbench run: {c['wall_s']} s", flush=True)
    if args.json:
        args.json.write_text(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()

"""Episodes per second per world and preset, side by side in one run.

- kinematic: kmf9 with three points (link_3, link_6, link_9), joints uniform in +-1 rad;
- continuum: tdcr3 with every segment's end, pulls uniform in +-70 % of their limits;
- physics: the Panda's end effector in MuJoCo (gravity, servos), joints uniform in +-1 rad,
  and the physics world's overhead: the wall time of its episodes (controller, settle checks
  and measurement included) against MuJoCo's own stepping (bare ``mj_step``) of the same
  substeps: the same commands replayed from the same start, measured beside it. Also printed
  against the old yardstick, as many substeps of a robot at rest in one call (cheaper for
  MuJoCo than the motion: its solver converges at once).

``--continuum-10k`` also times 10,000 tdcr3 episodes of kmf through ``kmfbench run`` with the
process pool (every core), as a user runs them; ``--panda-1000`` 1,000 Panda episodes of kmf
in the physics world (gravity, servos; sigma 0.01) the same way.

    python benchmarks/bench_worlds.py [--episodes 100] [--physics-episodes 20] [--continuum-10k] [--panda-1000]
                                       [--json OUT]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import mujoco
import pandas as pd
import torch
from _stamp import stamp

from kmfbench import controllers, episode, seeding, worlds
from kmfbench.robots import registry
from kmfbench.studies.build import target_range
from kmfbench.worlds.mujoco_sim import ArmSim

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
    the same commands again, bare, on the same machine in the same run: each episode's
    commands (its model, setpoints and the substeps it settled in) are recorded as they run,
    then stepped again with ``mj_step`` from a copy of the episode's start."""
    ep = episodes("panda", None, count, budget=30, world="physics")
    built, log = {}, {}  # the world; per MjData: its start state and its commands
    real_build, real_settle = worlds.build, ArmSim._settle

    def keep(e, calibrated=False):
        built["world"] = w = real_build(e, calibrated)
        return w

    def settle(sim, m, d, setpoint):
        start = (d.qpos.copy(), d.qvel.copy(), d.act.copy(), d.ctrl.copy(), d.qacc_warmstart.copy(), d.time)
        out = real_settle(sim, m, d, setpoint)
        log.setdefault(id(d), (start, []))[1].append((m, setpoint.copy(), out[0]))
        return out

    worlds.build, ArmSim._settle = keep, settle
    try:
        t0 = time.perf_counter()
        episode.run(ep, controllers.make("oracle-servo"))
        wall = time.perf_counter() - t0
    finally:
        worlds.build, ArmSim._settle = real_build, real_settle
    sim = built["world"].sim
    steps = int(sim.total_steps.sum())  # every episode's substeps
    replay, replayed = replay_seconds(log.values())  # MuJoCo stepping the same motion, bare
    assert replayed == steps
    at_rest = sim.raw_step_seconds(steps)  # as many substeps of one episode at rest, in one call
    return {"episodes": count, "substeps": steps, "world_s": round(wall, 3), "mujoco_s": round(replay, 3),
            "overhead": round(wall / replay, 3), "mujoco_at_rest_s": round(at_rest, 3),
            "overhead_against_rest": round(wall / at_rest, 3)}


def replay_seconds(episodes) -> tuple[float, int]:
    """Wall seconds of ``mj_step`` stepping each episode's recorded commands again from a copy
    of its start (setpoints, then as many substeps as the command settled in, under its
    model), and the substeps."""
    todo = []
    for (qpos, qvel, act, ctrl, warm, t), commands in episodes:
        d = mujoco.MjData(commands[0][0])
        d.qpos[:], d.qvel[:], d.act[:], d.ctrl[:], d.qacc_warmstart[:], d.time = qpos, qvel, act, ctrl, warm, t
        todo.append((d, commands))
    t0 = time.perf_counter()
    for d, commands in todo:
        for m, sp, n in commands:
            d.ctrl[:] = sp
            mujoco.mj_step(m, d, nstep=n)
    return time.perf_counter() - t0, sum(n for _, commands in todo for _, _, n in commands)


CONTINUUM_10K = """name: bench-continuum-10k
robots: [tdcr3]
controllers: [{name: kmf}]
tasks: [{name: random, chain_fractions: [0.34, 0.67, 1.0], targets: {random: {count: 10000, seed: 0}}}]
budget: 150
sigma: 0.01
traces: summary
"""

PANDA_1000 = """name: bench-panda-1000
robots: [panda]
controllers: [{name: kmf}]
world: {name: physics}
tasks: [{name: random, targets: {random: {count: 1000, seed: 0}}}]
budget: 150
sigma: 0.01
traces: summary
"""


def through_run(study: str) -> dict:
    """A study run by ``kmfbench run`` with the process pool (every core), as a user runs it:
    its episodes, wall time and success rate."""
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "study.yaml"
        path.write_text(study)
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-c", "from kmfbench.cli import app; app()", "run", str(path), "--out",
                        str(Path(d) / "out"), "--executor", "processes"], check=True, capture_output=True)
        wall = time.perf_counter() - t0
        res = pd.read_csv(next((Path(d) / "out").glob("results.csv*")))
        return {"episodes": len(res), "wall_s": round(wall, 1), "success": round(float(res["success"].mean()), 4),
                "median_steps": float(res["steps"].median())}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--episodes", type=int, default=100)
    ap.add_argument("--physics-episodes", type=int, default=20)
    ap.add_argument("--continuum-10k", action="store_true")
    ap.add_argument("--panda-1000", action="store_true")
    ap.add_argument("--worlds", default="kinematic,continuum,physics",
                    help="which worlds to time, comma-separated (default: all three)")
    ap.add_argument("--json", type=Path, help="write the figures there (merged into the file's earlier ones)")
    args = ap.parse_args()
    torch.set_num_threads(1)
    worlds_asked = set(args.worlds.split(","))
    out: dict = {"machine": {"cpus": os.cpu_count(), "torch_threads": torch.get_num_threads()}, "worlds": {}}
    cases = {"kinematic (kmf9, 3 points)": ("kmf9", ["link_3", "link_6", "link_9"]),
             "continuum (tdcr3, 3 points)": ("tdcr3", ["seg_1", "seg_2", "seg_3"])}
    for label, (robot, points) in cases.items():
        if label.split()[0] not in worlds_asked:
            continue
        ep = episodes(robot, points, args.episodes)
        rows = out["worlds"][label] = [timed(ep, name) for name in PRESETS]
        for r in rows:
            print(f"{label:30s} {r['preset']:13s} {r['episodes_per_s']:9.2f} episodes/s  ({r['episodes']} in "
                  f"{r['wall_s']} s, success {100 * r['success']:.1f} %)", flush=True)
    if "physics" not in worlds_asked:
        return finish(out, args)
    ep = episodes("panda", None, args.physics_episodes, world="physics")
    rows = out["worlds"]["physics (panda, end effector)"] = [timed(ep, name) for name in ("kmf", "broyden",
                                                                                         "oracle-servo")]
    for r in rows:
        print(f"{'physics (panda, end effector)':30s} {r['preset']:13s} {r['episodes_per_s']:9.2f} episodes/s  "
              f"({r['episodes']} in {r['wall_s']} s, success {100 * r['success']:.1f} %)", flush=True)
    o = out["physics_overhead"] = physics_overhead(args.physics_episodes)
    print(f"physics world against MuJoCo's own stepping of the same {o['substeps']} substeps (replayed): "
          f"{o['world_s']} s / {o['mujoco_s']} s = {o['overhead']}x; against as many substeps at rest: "
          f"{o['mujoco_at_rest_s']} s, {o['overhead_against_rest']}x", flush=True)
    if args.continuum_10k:
        c = out["continuum_10k"] = through_run(CONTINUUM_10K)
        print(f"10,000 tdcr3 episodes of kmf through kmfbench run: {c['wall_s']} s "
              f"(success {100 * c['success']:.1f} %)", flush=True)
    if args.panda_1000:
        c = out["physics_panda_1000"] = through_run(PANDA_1000)
        print(f"1,000 Panda episodes of kmf in the physics world through kmfbench run: {c['wall_s']} s "
              f"(success {100 * c['success']:.1f} %, median {c['median_steps']} steps)", flush=True)
    finish(out, args)


def finish(out: dict, args) -> None:
    if args.json:
        old = json.loads(args.json.read_text()) if args.json.exists() else {}
        old.setdefault("worlds", {}).update(out.pop("worlds"))
        old.update(out)
        old.update(stamp())
        args.json.write_text(json.dumps(old, indent=1))


if __name__ == "__main__":
    main()

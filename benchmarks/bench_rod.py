"""The loaded continuum plant's speed: settled commands per second of tdcr3's elastic rod.

B episodes of tdcr3 in the physics world's rod (:class:`kmfbench.worlds.rod_sim.RodSim`,
its default 10 pieces per segment), gravity across the robot (0, -9.81, 0) and a 10 g payload,
start at random tendons (uniform in +-70 % of the limits) and settle; then each of
``--commands`` commands moves every tendon by a uniform +-0.05 rad of bend (a controller's
step) and the rods settle again. Prints the settled commands per second (episodes times
commands over the wall time), the Newton steps per command, and the mean and largest
sag of the tip from the constant-curvature closed form. The goal is 200 settled commands
per second on 2 CPU cores.

    python benchmarks/bench_rod.py [--batch 200] [--commands 20] [--threads 2] [--json OUT]
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import torch
from _stamp import stamp

from kmfbench.robots import registry
from kmfbench.worlds.physics_settings import PhysicsSettings
from kmfbench.worlds.rod_sim import RodSim


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--batch", type=int, default=200)
    ap.add_argument("--commands", type=int, default=20)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--json", type=Path)
    a = ap.parse_args()
    torch.set_num_threads(a.threads)
    robot = registry.load("tdcr3")
    sim = RodSim(robot, PhysicsSettings(gravity=[0.0, -9.81, 0.0], payload=0.01))
    g = torch.Generator().manual_seed(0)
    q = (2 * torch.rand(a.batch, robot.n_joints, generator=g, dtype=torch.float64) - 1) * 0.7 * robot.upper
    t = time.perf_counter()
    sim.reset(q.numpy())
    cold = time.perf_counter() - t
    newton = [0]
    settle = sim.rod.settle

    def counted(*args, **kw):
        out = settle(*args, **kw)
        newton[0] += sim.rod.last_iterations
        return out

    sim.rod.settle = counted
    t = time.perf_counter()
    for _ in range(a.commands):
        q = robot.clamp(q + 0.05 * (2 * torch.rand(q.shape, generator=g, dtype=torch.float64) - 1))
        sim.command(q.numpy())
    wall = time.perf_counter() - t
    assert not sim.diverged.any()
    sag = (sim.fk_matrices(["seg_3"])[:, 0, :3, 3] - robot.fk_matrices(q, ["seg_3"])[:, 0, :3, 3]).norm(dim=-1)
    out = {"robot": "tdcr3", "batch": a.batch, "commands": a.commands, "threads": a.threads,
           "settled_commands_per_s": round(a.batch * a.commands / wall, 1), "cold_start_s": round(cold, 3),
           "newton_steps_per_command": round(newton[0] / a.commands, 2),
           "tip_sag_mm_mean": round(float(sag.mean()) * 1e3, 2), "tip_sag_mm_max": round(float(sag.max()) * 1e3, 2)}
    print(json.dumps(out, indent=2))
    if a.json:
        a.json.write_text(json.dumps({**stamp(), **out}, indent=2) + "\n")


if __name__ == "__main__":
    main()

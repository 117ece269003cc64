"""Environment steps per second of the vector environment ``kmfbench.gym.ReachVectorEnv``.

kmf9 with three points (``chain_fractions: [0.33, 0.67, 1.0]``, joints uniform in +-1 rad),
the kinematic world, budget 150, uniformly random actions within +-0.2 rad: N sub-environments
stepped for about ``--seconds`` each, from ``reset(seed=0)``, the autoresets included (random
actions spend the budget, so every 150 steps all N start anew). Prints one line per N, then
one JSON object.

    python benchmarks/bench_gym.py [--sizes 1 64 1024] [--seconds 10] [--device cpu] [--json OUT]
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

from _stamp import stamp

from kmfbench.gym import ReachVectorEnv

KWARGS = {"robot": "kmf9", "chain_fractions": [0.33, 0.67, 1.0], "budget": 150}


def measure(n: int, seconds: float, device: str) -> dict:
    t0 = time.perf_counter()
    envs = ReachVectorEnv(n, **KWARGS, device=device)
    envs.reset(seed=0)
    t_reset = time.perf_counter() - t0
    envs.action_space.seed(0)
    steps, episodes = 0, 0
    t0 = time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        _, _, terminated, truncated, _ = envs.step(envs.action_space.sample())
        steps += 1
        episodes += int((terminated | truncated).sum())
    wall = time.perf_counter() - t0
    return {"num_envs": n, "steps": steps, "env_steps_per_s": n * steps / wall, "episodes_ended": episodes,
            "make_and_reset_s": t_reset, "wall_s": wall}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[1, 64, 1024], help="numbers of sub-environments N")
    ap.add_argument("--seconds", type=float, default=10.0, help="stepping time per N (after its reset)")
    ap.add_argument("--device", default="cpu", help="torch device of the worlds")
    ap.add_argument("--json", type=Path, help="also write the JSON object there")
    a = ap.parse_args()
    result = {**stamp(), "device": a.device,
              "budget": KWARGS["budget"], "runs": []}
    for n in a.sizes:
        r = measure(n, a.seconds, a.device)
        result["runs"].append(r)
        print(f"N = {n:>5}: {r['env_steps_per_s']:10,.0f} env steps/s ({r['steps']} vector steps in "
              f"{r['wall_s']:.1f} s, {r['episodes_ended']} episodes ended; make and reset "
              f"{r['make_and_reset_s']:.2f} s)")
    line = json.dumps(result)
    if a.json is not None:
        a.json.write_text(line + "\n")
    print(line)


if __name__ == "__main__":
    main()

"""FK accuracy and batched FK speed.

    python benchmarks/bench_fk.py [--samples 1000]

Accuracy: kmf9, panda and ur5 FK (float64) of every DH frame against a plain float64
numpy product of the DH matrices, at 1000 random joint vectors; beside it the error of
pytorch-kinematics' own URDF parser, which rounds joint origins to float32.
Speed: `Robot.fk` of three control points on kmf9 (joint values to dual quaternions),
B = 1, 100, 10000, median of repeated runs. The last line is one JSON object.
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import time
from pathlib import Path

import numpy as np
import pytorch_kinematics as pk
import torch

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from kmfbench.robots import dh, registry  # noqa: E402
from tests.reference import dh_reference  # noqa: E402


def fk_errors(name: str, n: int = 1000) -> tuple[float, float]:
    table = dh.load_table(ROOT / "robots" / f"{name}.dh.yaml")
    rows = [j.model_dump() for j in table.joints]
    tool = table.tool.model_dump() if table.tool else None
    robot = registry.load(name)
    rng = np.random.default_rng(0)
    q = rng.uniform(np.maximum(robot.lower.numpy(), -math.pi), np.minimum(robot.upper.numpy(), math.pi),
                    (n, robot.n_joints))
    links = [f"link_{i}" for i in range(len(rows) + 1)] + (["tool"] if tool else [])
    ours = robot.fk_matrices(torch.tensor(q), links).numpy()
    theirs_chain = pk.build_chain_from_urdf(robot.path.read_bytes()).to(dtype=torch.float64)
    T = theirs_chain.forward_kinematics_tensor(torch.tensor(q))
    idx = [theirs_chain.frame_to_idx[link] for link in links]
    theirs = T[idx].transpose(0, 1).numpy()
    ref = np.stack([np.stack(dh_reference(rows, table.convention, qi, tool=tool)) for qi in q])
    return float(np.abs(ours - ref).max()), float(np.abs(theirs - ref).max())


def fk_time(batch: int, repeats: int) -> float:
    robot = registry.load("kmf9")
    links = ["link_3", "link_6", "link_9"]
    q = torch.rand(batch, robot.n_joints, dtype=torch.float64, generator=torch.Generator().manual_seed(0))
    robot.fk(q, links)  # warm up
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        robot.fk(q, links)
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=1000, help="random joint vectors of the accuracy check")
    a = ap.parse_args()
    result = {"torch_threads": torch.get_num_threads()}
    for name in ("kmf9", "panda", "ur5"):
        ours, theirs = fk_errors(name, a.samples)
        result[f"{name}_fk_err_float64"] = ours
        result[f"{name}_fk_err_pk_parser"] = theirs
        print(f"{name}: max |T - T_dh| over {a.samples} configurations: kmfbench {ours:.1e}, "
              f"pytorch-kinematics' own parser {theirs:.1e}")
    for batch, repeats in ((1, 200), (100, 100), (10000, 10)):
        t = fk_time(batch, repeats)
        result[f"fk_ms_B{batch}"] = t * 1e3
        print(f"kmf9 FK of 3 control points, B = {batch:>5}: {t * 1e3:8.3f} ms "
              f"({t / batch * 1e6:7.2f} us per configuration)")
    print(json.dumps(result))


if __name__ == "__main__":
    main()

"""What kmf's control steps near the target do in a report's end-effector cells, failed and successful episodes.

    python benchmarks/near_target_steps.py [--report reports/precision] [--sigma 0.003] [--near 0.03]
                                           [--controllers kmf kmf-undamped]
    python benchmarks/near_target_steps.py --report reports/hyper-redundancy --sigma 0.03 --near 0.1

The episodes of each end-effector cell of the ``--controllers`` (labels) at ``--sigma`` are run again (the same
episodes, the same results: checked against the report's results.csv). For each control
step that starts within ``--near`` (DQdist) of the target, two things are measured with the
true kinematics, which kmf itself never sees:

- the part of the increment kmf commanded that lies in the null space of the true
  geometric Jacobian of the control point at the pose before it (``|N dq| / |dq|``, N the
  projector onto the null space; 1: the step moves joints without moving the point to
  first order; the commanded increment, not the one made, which a joint limit can cut).
  The null space does not depend on how rotations and translations are weighed against
  each other: the rows of the Jacobian span the same space either way;
- whether the step took the point farther from its target (DQdist after > before).

Prints, per cell, the median over failed and over successful episodes of each episode's
median null-space part and share of steps away from the target; for comparison, the
null-space part of a direction drawn at random, ``sqrt(null dimension / m)`` (the null
dimension from the median rank of those Jacobians); and, last, one JSON line.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import torch

from kmfbench import episode
from kmfbench.controllers import Phase
from kmfbench.report.loading import load_run
from kmfbench.studies.build import episodes
from kmfbench.studies.plan import cell_points, plan


def null_part(J: torch.Tensor, dq_: torch.Tensor) -> torch.Tensor:
    """(S,) ``|N dq| / |dq|`` for Jacobians J (S, r, m) and increments dq (S, m), N the
    projector onto J's null space (the rank from J's singular values, relative 1e-9)."""
    _, s, Vh = torch.linalg.svd(J, full_matrices=True)
    rank = (s > 1e-9 * s[:, :1]).sum(-1)  # (S,)
    rows = torch.arange(J.shape[-1]).unsqueeze(0) >= rank.unsqueeze(-1)  # (S, m): the null rows of Vh
    coef = (Vh @ dq_.unsqueeze(-1)).squeeze(-1) * rows
    return coef.norm(dim=-1) / dq_.norm(dim=-1).clamp(min=1e-300)


def median(x: list[float]) -> float:
    return float(torch.tensor(x, dtype=torch.float64).median()) if x else float("nan")


def rounded(x: float) -> float | None:
    """``x`` to 3 decimals, None for NaN (no such episode), for the JSON line."""
    return None if x != x else round(x, 3)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--report", type=Path, default=Path("reports/precision"))
    ap.add_argument("--sigma", type=float, default=0.003)
    ap.add_argument("--near", type=float, default=0.03, help="DQdist to the target below which a step counts")
    ap.add_argument("--controllers", nargs="+", default=["kmf-local", "kmf-local-undamped"], help="the cells' labels")
    args = ap.parse_args()
    torch.set_num_threads(1)
    p = plan(args.report / "study.yaml")
    res = load_run(args.report).results  # results.csv or its .gz, success as bool
    out = {}
    for cell in p.cells:
        if cell.label not in args.controllers or cell.sigma != args.sigma or len(cell_points(cell)) != 1:
            continue
        ep, _ = episodes(cell)
        controller = cell.make_controller()
        commanded = []  # per step: (B, m) the increments commanded
        act = controller.act

        def recorded(obs, active, act=act, commanded=commanded):
            cmd, phase = act(obs, active)
            commanded.append(cmd.clone())
            return cmd, phase

        controller.act = recorded
        r = episode.run(ep, controller)
        cmds = torch.stack(commanded, 1)  # (B, T, m): step t + 1's command at t
        committed = res[res.cell == cell.index].sort_values("seed").success
        assert committed.tolist() == r.success.tolist(), "the episodes' outcomes differ from the report's"
        per = {"failed": {"null": [], "away": []}, "succeeded": {"null": [], "away": []}}
        ranks = []
        for b in range(len(r.success)):
            T = int(r.steps[b])
            d = r.trace_dist[b, :T + 1].amax(-1)  # (T + 1,)
            ctl = (r.trace_phase[b, 1:T + 1] == int(Phase.CONTROL)) & (d[:-1] < args.near)
            s = torch.nonzero(ctl).squeeze(-1)
            if not len(s):
                continue
            before = r.trace_q[b, s]  # (S, M)
            J = ep.robot.jacobian(before, ep.points)[..., ep.enabled].flatten(1, 2)  # (S, 6n, m)
            frac = null_part(J, cmds[b, s])
            ranks += torch.linalg.matrix_rank(J).tolist()
            key = "succeeded" if r.success[b] else "failed"
            per[key]["null"].append(median(frac.tolist()))
            per[key]["away"].append(float((d[s + 1] > d[s]).double().mean()))
        row = {k: {"episodes": len(v["null"]), "median_null_part": median(v["null"]),
                   "median_share_away": median(v["away"])} for k, v in per.items()}
        m = len(ep.enabled)
        isotropic = ((m - median(ranks)) / m) ** 0.5
        out[f"{cell.robot} {cell.label}"] = {
            **{k: {n: (rounded(x) if isinstance(x, float) else x) for n, x in v.items()} for k, v in row.items()},
            "random_direction_null_part": rounded(isotropic)}
        failures = int((~r.success).sum())
        print(f"{cell.robot}, {cell.label} (cell {cell.index}, {failures} failures of {len(r.success)}), "
              f"control steps within {args.near} of the target:")
        for k, v in per.items():
            v = row[k]
            print(f"  {k:<9} {v['episodes']:3d} episodes: median null-space part {v['median_null_part']:.2f}, "
                  f"median share of steps away from the target {v['median_share_away']:.2f}")
        print(f"  a direction drawn at random: null-space part {isotropic:.2f}")
    print(json.dumps(out))


if __name__ == "__main__":
    main()

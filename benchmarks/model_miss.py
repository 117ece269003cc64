"""How well kmf's local model predicts its control steps, far from the target and near it.

    python benchmarks/model_miss.py [--study robustness-10k] [--label kmf] [--episodes 300]
    python benchmarks/model_miss.py --study hyper-redundancy --cell 21 --episodes 100

Runs the first ``--episodes`` episodes of the study's cell ``--cell`` (by default its first
cell of ``--label``) and measures, for every control step, how far the observed displacement of the
control points (their world-frame twists, stacked: translation in m, rotation vector in
rad) lies from three predictions of it, relative to its size:

- kmf's own: the DQLC of its neighbours with the weights of the actuation it applied;
- the true Jacobian's, ``J(q) dq`` at the joints before the step, which kmf never sees
  (how far the step itself is from linear);
- a least-squares Jacobian fitted to the same neighbours' twists and primitives (the best
  linear model that kmf's observations hold, with the model's error on them).

The steps are grouped by the worst point's DQdist to its target before the step. For the
same episodes it also counts the steps of any phase (discovery and exploration included)
that start in each group, for kmf and for the damped least-squares servo with the true
Jacobian (``oracle-servo`` with kmf's positions-first radius): where kmf spends its steps
beyond the servo's. Prints one line per group and,
last, one JSON line.
"""

from __future__ import annotations

import argparse
import json

import torch

from kmfbench import dq, episode
from kmfbench.controllers import Phase, make
from kmfbench.studies.build import episodes
from kmfbench.studies.plan import plan

BANDS = ((0.3, float("inf")), (0.1, 0.3), (0.0, 0.1))  #: (lo, hi]: the worst point's DQdist before a step


def twists(before: torch.Tensor, after: torch.Tensor) -> torch.Tensor:
    """(R, n, 8) poses before and after -> (R, 6n) world-frame twists (translation, rotation vector)."""
    return dq.twist(before, after).flatten(1)


def least_squares_jacobian(T: torch.Tensor, A: torch.Tensor) -> torch.Tensor:
    """The Jacobian (R, 6n, m) that maps the primitives A (R, k, m) to the twists T (R, k, 6n)
    best in least squares (a ridge of 1e-9 of the primitives' squared size for rank)."""
    AtA = A.transpose(1, 2) @ A
    lam = 1e-9 * AtA.diagonal(dim1=1, dim2=2).sum(-1).view(-1, 1, 1)
    eye = torch.eye(A.shape[-1], dtype=A.dtype)
    return torch.linalg.solve(AtA + lam * eye, A.transpose(1, 2) @ T).transpose(1, 2)


def steps_per_band(r: episode.Result) -> list[float]:
    """Mean steps per episode (any phase) that start in each band."""
    T = r.trace_phase.shape[1] - 1
    d = r.trace_dist.amax(-1)[:, :-1]
    valid = torch.arange(T).unsqueeze(0) < r.steps.unsqueeze(1)
    return [float((valid & (d > lo) & (d <= hi)).sum(1).double().mean()) for lo, hi in BANDS]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--study", default="robustness-10k")
    ap.add_argument("--label", default="kmf",
                    help="the cell's controller label (a kmf controller on its local models)")
    ap.add_argument("--cell", type=int, help="the cell's index (default: the first of --label)")
    ap.add_argument("--episodes", type=int, default=300)
    args = ap.parse_args()
    torch.set_num_threads(1)
    cells = plan(args.study).cells
    cell = cells[args.cell] if args.cell is not None else next(c for c in cells if c.label == args.label)
    ep, _ = episodes(cell, 0, args.episodes)
    kmf = cell.make_controller()
    if kmf.params.model.neighbours != "recent":
        raise SystemExit("model_miss.py reads the latest k observations: a kmf with neighbours: recent")
    kmf.needs_model = True  # for the true Jacobian's prediction only: kmf itself never reads it
    rows_out: list[torch.Tensor] = []
    reset, act, observe = kmf.reset, kmf.act, kmf.observe
    state: dict = {}

    def reset_(obs, targets, ctx):
        state["model"] = ctx.model
        reset(obs, targets, ctx)

    def act_(obs, active):
        state["J"] = state["model"].jacobian().flatten(1, 2).clone()  # (B, 6n, m) at the joints before
        return act(obs, active)

    def observe_(obs, applied, active):
        rows = torch.nonzero(active & (kmf.phase == Phase.CONTROL)).squeeze(-1)
        if len(rows):
            before = kmf.before[rows]
            seen = twists(before, obs[rows])
            own = twists(before, dq.apply_rel(before, kmf.pred[rows]))
            true = (state["J"][rows] @ applied[rows].unsqueeze(-1)).squeeze(-1)
            # the k neighbours kmf's fit used (the latest k: the preset's neighbours: recent)
            idx = kmf.memory.count[rows].unsqueeze(1) - 1 - torch.arange(kmf.k)  # (R, k); < 0: none yet
            held = (idx >= 0).to(obs.dtype).unsqueeze(-1)
            idx = idx.clamp(min=0)
            P = kmf.memory.pose[rows.unsqueeze(1), idx]  # (R, k, n, 8)
            T = dq.twist(P, dq.apply_rel(P, kmf.memory.disp[rows.unsqueeze(1), idx])).flatten(2)  # (R, k, 6n)
            J_ls = least_squares_jacobian(T * held, kmf.memory.prim[rows.unsqueeze(1), idx] * held)
            fitted = (J_ls @ applied[rows].unsqueeze(-1)).squeeze(-1)
            size = seen.norm(dim=-1).clamp(min=1e-300)
            d = dq.dist(before, kmf.targets[rows]).amax(-1)
            rows_out.append(torch.stack([d, (own - seen).norm(dim=-1) / size, (true - seen).norm(dim=-1) / size,
                                         (fitted - seen).norm(dim=-1) / size], -1))
        observe(obs, applied, active)

    kmf.reset, kmf.act, kmf.observe = reset_, act_, observe_
    r = episode.run(ep, kmf)
    servo = episode.run(ep, make("oracle-servo", {"position_first": kmf.params.positions.first}))
    rec = torch.cat(rows_out)
    q = torch.tensor([0.25, 0.5, 0.75], dtype=torch.float64)
    print(f"{args.study}, cell {cell.index}: {cell.label} on {cell.robot} with {len(ep.points)} points "
          f"({len(r.success)} episodes): kmf reaches "
          f"{float(r.success.double().mean()):.1%} in a median {float(r.steps.double().median()):.0f} steps, "
          f"oracle-servo {float(servo.success.double().mean()):.1%} in {float(servo.steps.double().median()):.0f}")
    out = {"kmf_success": float(r.success.double().mean()), "kmf_median_steps": float(r.steps.double().median()),
           "servo_median_steps": float(servo.steps.double().median()), "bands": []}
    kmf_steps, servo_steps = steps_per_band(r), steps_per_band(servo)
    for (lo, hi), ks, ss in zip(BANDS, kmf_steps, servo_steps):
        x = rec[(rec[:, 0] > lo) & (rec[:, 0] <= hi)]
        quart = [[round(float(v), 3) for v in torch.quantile(x[:, i].double(), q)] for i in (1, 2, 3)]
        print(f"  DQdist in ({lo}, {hi}]: steps (any phase) per episode kmf {ks:.2f}, oracle-servo {ss:.2f}; "
              f"{len(x)} control steps, relative miss [quartiles]: kmf's model {quart[0]}, "
              f"the true Jacobian {quart[1]}, least squares on kmf's {kmf.k} neighbours {quart[2]}")
        out["bands"].append({"lo": lo, "hi": None if hi == float("inf") else hi, "kmf_steps": round(ks, 2),
                             "servo_steps": round(ss, 2), "control_steps": len(x), "miss_kmf": quart[0],
                             "miss_true_jacobian": quart[1], "miss_least_squares": quart[2]})
    print(json.dumps(out))


if __name__ == "__main__":
    main()

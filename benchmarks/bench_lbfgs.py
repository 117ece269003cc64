"""DQreg on a batch: per-problem L-BFGS against torch.optim.LBFGS.

    python benchmarks/bench_lbfgs.py [--problems 200] [--k 4] [--points 1]

P independent DQreg problems (random observed displacements of up to 0.1 rad and 5 cm, a
desired displacement off their span) solved three ways:

- ``batched``: kmfbench.lbfgs.minimize, one history, line search and convergence mask per
  problem (the default in KMF);
- ``torch alone``: torch.optim.LBFGS (strong Wolfe) on each problem alone, in a loop: the
  reference optimum;
- ``torch summed``: torch.optim.LBFGS on the sum of the P losses, one parameter tensor.

For each, the time and how far each problem's loss stays above the reference optimum,
with the same iteration budget. The last line is one JSON object.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from kmfbench import dq, dqreg  # noqa: E402


def problems(P: int, n: int, k: int, seed: int = 0):
    g = torch.Generator().manual_seed(seed)
    F = torch.float64
    rv = 0.1 * torch.randn(P, n, k, 3, generator=g, dtype=F)
    ang = rv.norm(dim=-1, keepdim=True)
    r = torch.cat((torch.cos(ang / 2), torch.sin(ang / 2) * rv / ang), -1)
    D = dq.from_pose(0.05 * torch.randn(P, n, k, 3, generator=g, dtype=F), r)
    w = torch.randn(P, k, generator=g, dtype=F)
    off = dq.from_pose(0.02 * torch.randn(P, n, 3, generator=g, dtype=F), dq.identity((P, n), F)[..., :4])
    return D, dq.apply_rel(dq.dqlc(D, w.unsqueeze(1).expand(-1, n, -1)), off)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--problems", type=int, default=200)
    ap.add_argument("--k", type=int, default=4)
    ap.add_argument("--points", type=int, default=1)
    ap.add_argument("--iters", type=int, default=50)
    args = ap.parse_args()
    D, g = problems(args.problems, args.points, args.k)
    loss = dqreg.Problem(D, g, sum_of="squares").loss
    out = {}
    t0 = time.perf_counter()
    ref = dqreg.solve(D, g, sum_of="squares", solver="torch", max_iter=500, tol=1e-14)
    out["torch_alone_s"] = time.perf_counter() - t0
    f_ref = loss(ref)
    t0 = time.perf_counter()
    w_b = dqreg.solve(D, g, sum_of="squares", solver="batched", max_iter=args.iters, tol=1e-12)
    out["batched_s"] = time.perf_counter() - t0
    w = dqreg.linear_init(D, g).clone().requires_grad_(True)
    opt = torch.optim.LBFGS([w], max_iter=args.iters, tolerance_grad=1e-12, tolerance_change=1e-15,
                            history_size=10, line_search_fn="strong_wolfe")

    def closure():
        opt.zero_grad()
        f = loss(w).sum()
        f.backward()
        return f

    t0 = time.perf_counter()
    opt.step(closure)
    out["torch_summed_s"] = time.perf_counter() - t0
    scale = f_ref.clamp(min=1e-12)
    for name, x in (("batched", w_b), ("torch_summed", w.detach())):
        excess = (loss(x) - f_ref) / scale
        out[f"{name}_excess_median"] = float(excess.median())
        out[f"{name}_excess_max"] = float(excess.max())
        out[f"{name}_within_1e-6"] = float((excess < 1e-6).float().mean())
    print(f"{args.problems} problems, k = {args.k}, {args.points} point(s), iteration budget {args.iters}")
    print(f"torch.optim.LBFGS on each problem alone (reference, up to 500 iterations): {out['torch_alone_s']:.2f} s")
    for name in ("batched", "torch_summed"):
        print(f"{name:13s}: {out[name + '_s']:.2f} s; loss above the reference, relative: median "
              f"{out[name + '_excess_median']:.1e}, max {out[name + '_excess_max']:.1e}; problems within 1e-6: "
              f"{100 * out[name + '_within_1e-6']:.0f} %")
    print(json.dumps({k: (round(v, 6) if isinstance(v, float) else v) for k, v in out.items()}))


if __name__ == "__main__":
    main()

"""float32 against float64: what the cheaper dtype keeps of the robustness task's results.

    python benchmarks/bench_dtype.py [--episodes 1000] [--controllers kmf broyden oracle] [--device cpu]

The paper's robustness task (kmf9, three control points, joints uniform in +-1 rad, 150
steps) run twice per controller, with ``dtype: float64`` and ``dtype: float32``, the same
episodes. Prints per controller: the success rate and median steps of each, the Wilson
95 % intervals, how many episodes agree on success and on steps, and the seconds; last,
one JSON line. float32 is a named option because of what this measures: success rates
stay within their intervals while single episodes do not.
"""

from __future__ import annotations

import argparse
import json
import tempfile
import textwrap
import time
from pathlib import Path

import pandas as pd
import torch

from kmfbench.report.statistics import wilson
from kmfbench.studies.plan import plan
from kmfbench.studies.run import execute

STUDY = textwrap.dedent("""\
    name: dtype-{dtype}
    seed: 0
    robots: [kmf9]
    controllers: [{controllers}]
    tasks:
      - name: random-targets
        control_points: [link_3, link_6, link_9]
        targets: {{random: {{count: {count}, low: -1.0, high: 1.0, seed: 0}}}}
    budget: 150
    traces: none
    dtype: {dtype}
    device: {device}
    """)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=1000)
    ap.add_argument("--controllers", nargs="+", default=["kmf", "broyden", "oracle"])
    ap.add_argument("--device", default="cpu")
    args = ap.parse_args()
    runs, secs = {}, {}
    with tempfile.TemporaryDirectory() as tmp:
        for dtype in ("float64", "float32"):
            study = Path(tmp) / f"{dtype}.yaml"
            study.write_text(STUDY.format(dtype=dtype, count=args.episodes, device=args.device,
                                          controllers=", ".join(f"{{name: {c}}}" for c in args.controllers)))
            t0 = time.perf_counter()
            execute(plan(study), Path(tmp) / dtype)
            secs[dtype] = time.perf_counter() - t0
            runs[dtype] = pd.read_csv(Path(tmp) / dtype / "results.csv")
    out = {"episodes": args.episodes, "device": args.device, "seconds": {k: round(v, 1) for k, v in secs.items()}}
    for c in args.controllers:
        a = runs["float64"][runs["float64"].controller == c].set_index("seed")
        b = runs["float32"][runs["float32"].controller == c].set_index("seed").loc[a.index]
        row = {}
        for name, r in (("float64", a), ("float32", b)):
            k, n = int(r.success.sum()), len(r)
            lo, hi = wilson(k, n)
            row[name] = {"success": k / n, "ci": [round(lo, 4), round(hi, 4)], "median_steps": float(r.steps.median())}
        row["same_success"] = int((a.success == b.success).sum())
        row["same_steps"] = int((a.steps == b.steps).sum())
        out[c] = row
        print(f"{c}: float64 {100 * row['float64']['success']:.1f} % [{100 * row['float64']['ci'][0]:.1f}, "
              f"{100 * row['float64']['ci'][1]:.1f}], {row['float64']['median_steps']:g} steps; float32 "
              f"{100 * row['float32']['success']:.1f} % [{100 * row['float32']['ci'][0]:.1f}, "
              f"{100 * row['float32']['ci'][1]:.1f}], {row['float32']['median_steps']:g} steps; the same success "
              f"in {row['same_success']} of {len(a)} episodes, the same steps in {row['same_steps']}")
    print(f"seconds: float64 {secs['float64']:.1f}, float32 {secs['float32']:.1f} (torch threads "
          f"{torch.get_num_threads()})")
    print(json.dumps(out))


if __name__ == "__main__":
    main()

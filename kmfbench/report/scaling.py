"""Steps and success against the robots' actuators (a study with ``scaling: true``).

Per controller and per value of the other cell columns (arrangement, task, sweep values),
the median steps over each robot's episodes (a failure counts the whole budget) and the
success rate, against the robot's number of actuators m; the slope of the median steps per
actuator is the least-squares line through those points. A median at the budget is
censored (the line through it understates the growth): the table says how many are.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from kmfbench import contract
from kmfbench.report.loading import Run
from kmfbench.report.tables import md


def points(run: Run) -> tuple[pd.DataFrame, list[str]]:
    """(controller, the other columns, robot, dof) -> median steps and success; the other columns."""
    r = run.results
    other = [c for c in run.identity if c not in ("controller", "robot", "dof")]
    keys = ["controller", *other, "robot", "dof"]
    out = (r.groupby(keys, sort=False)
           .agg(median_steps=("steps", "median"), success=("success", "mean"))
           .reset_index())
    return out, other


def slopes(pts: pd.DataFrame, other: list[str], budget: int) -> pd.DataFrame:
    """Per controller and other columns: the least-squares slope of median steps against m
    (steps per actuator), the robots at the budget, and the median steps and success at the
    fewest and the most actuators."""
    rows = []
    for key, g in pts.groupby(["controller", *other], sort=False):
        g = g.sort_values("dof")
        m, s = g["dof"].to_numpy(float), g["median_steps"].to_numpy(float)
        slope = float(np.polyfit(m, s, 1)[0]) if len(g) > 1 and np.ptp(m) > 0 else float("nan")
        lo, hi = g.iloc[0], g.iloc[-1]
        key = key if isinstance(key, tuple) else (key,)
        rows.append({**dict(zip(["controller", *other], key)),
                     "steps per actuator": f"{slope:+.3f}",
                     "at the budget": f"{int((s >= budget).sum())} of {len(g)}",
                     f"m = {int(lo['dof'])}": f"{lo['median_steps']:g} ({100 * lo['success']:.0f} %)",
                     f"m = {int(hi['dof'])}": f"{hi['median_steps']:g} ({100 * hi['success']:.0f} %)"})
    return pd.DataFrame(rows)


def figure(pts: pd.DataFrame, other: list[str], path: Path, budget: int) -> None:
    from kmfbench.report.figures import plt, save

    groups = list(pts.groupby(other, sort=False)) if other else [((), pts)]
    fig, axes = plt.subplots(2, len(groups), figsize=(4.2 * len(groups), 6.4), squeeze=False,
                             layout="constrained", sharex=True)
    for i, (key, g) in enumerate(groups):
        key = key if isinstance(key, tuple) else (key,)
        title = ", ".join(f"{c} {v}" for c, v in zip(other, key)) or "all"
        for ctrl, h in g.groupby("controller", sort=False):
            h = h.sort_values("dof")
            axes[0, i].plot(h["dof"], h["median_steps"], "o-", label=ctrl)
            axes[1, i].plot(h["dof"], 100 * h["success"], "o-", label=ctrl)
        axes[0, i].axhline(budget, color="grey", ls=":", lw=1)
        axes[0, i].set_title(title, fontsize=9)
        axes[0, i].set_ylabel("median steps (failures at the budget)")
        axes[1, i].set_ylabel("success (%)")
        axes[1, i].set_xlabel("actuators m (log scale)")
        ms = sorted(int(x) for x in g["dof"].unique())
        for ax in axes[:, i]:
            ax.set_xscale("log")
            ax.set_xticks(ms, [str(x) for x in ms])
            ax.minorticks_off()
            ax.grid(alpha=0.3)
        axes[1, i].set_ylim(-3, 103)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside right upper", fontsize=8)
    save(fig, path)


def section(run: Run) -> list[str]:
    """The report's lines "Against the actuators" and its figure, where the study asks."""
    if not run.study.scaling or "dof" not in run.results or run.results["dof"].nunique() < 2:
        return []
    budget = run.study.budget
    pts, other = points(run)
    figure(pts, other, run.dir / contract.FIGURE_SCALING, budget)
    return ["## Against the actuators", "",
            "Per controller, the least-squares slope of the median steps (over each robot's episodes, a "
            "failure counted as the budget) against the robot's actuators m, the robots whose median is "
            "at the budget (censored: there the slope understates the growth), and the median steps "
            "(success) at the fewest and the most actuators.", "", md(slopes(pts, other, budget)), "",
            f"![steps and success against the actuators]({contract.FIGURE_SCALING})", "",
            "Median steps (top, the dotted line the budget) and success rate (bottom) against the robots' "
            f"actuators, one line per controller, one column per {', '.join(other) or 'study'}. From "
            f"`{contract.RESULTS}`. Regenerate: `kmfbench report {run.dir}`.", ""]

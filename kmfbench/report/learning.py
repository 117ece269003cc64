"""Success and steps against the training interactions (a study with trained policies).

Where a study's controllers ran policies trained for different numbers of environment
interactions (``sb3`` rows with ``trained:``, docs/rl.md), each of its cells is one point: the
interactions its policy's training spent (``meta.json``'s ``cell_params``, else the row's
``trained_steps``) against its success rate and median steps on the study's targets, one line
per algorithm and per value of the other cell columns. The controllers that train on nothing
(kmf, broyden, the references) stand beside them as horizontal lines: their interactions
are 0.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from kmfbench import contract
from kmfbench.report.loading import Run
from kmfbench.report.statistics import wilson
from kmfbench.report.tables import md


def _params(run: Run) -> tuple[dict[int, dict], dict[str, dict]]:
    """Each cell's own parameters (where a sweep or a policy changed them) and each row's."""
    cells = {int(k): v for k, v in (run.meta.get("cell_params") or {}).items()}
    rows = {c["label"]: c.get("params") or {} for c in run.meta.get("controllers", []) if "label" in c}
    return cells, rows


def points(run: Run) -> tuple[pd.DataFrame, list[str]] | None:
    """(the other columns, controller, algorithm, interactions) -> episodes, successes, median
    steps; the other columns. None where fewer than two training budgets were run."""
    r = run.results
    cells, rows = _params(run)

    def trained(cell: int, ctrl: str) -> tuple[str | None, int]:
        p = cells.get(cell) or rows.get(ctrl) or {}
        return (p.get("algo"), int(p["trained_steps"])) if "trained_steps" in p else (None, 0)

    keys = r[["cell", "controller"]].drop_duplicates()
    found = [trained(int(c), k) for c, k in keys.itertuples(index=False)]
    if len({steps for algo, steps in found if algo is not None}) < 2:
        return None
    other = [c for c in run.identity if c != "controller"]
    keys = keys.assign(algorithm=[algo or "" for algo, _ in found], interactions=[steps for _, steps in found])
    r = r.merge(keys, on=["cell", "controller"], how="left")  # each row keeps its place
    out = (r.groupby([*other, "controller", "algorithm", "interactions"], sort=False)
           .agg(episodes=("success", "size"), successes=("success", "sum"), median_steps=("steps", "median"))
           .reset_index())
    return out, other


def table(pts: pd.DataFrame, other: list[str]) -> pd.DataFrame:
    rows = []
    for _, p in pts.iterrows():
        lo, hi = wilson(int(p["successes"]), int(p["episodes"]))
        rows.append({**{c: p[c] for c in other}, "controller": p["controller"],
                     "training interactions": f"{int(p['interactions']):,}",
                     "success": f"{100 * p['successes'] / p['episodes']:.1f} % [{100 * lo:.1f}, {100 * hi:.1f}]",
                     "median steps": f"{p['median_steps']:g}", "episodes": int(p["episodes"])})
    return pd.DataFrame(rows)


def figure(pts: pd.DataFrame, other: list[str], path: Path, budget: int) -> None:
    from kmfbench.report.figures import plt, save

    groups = list(pts.groupby(other, sort=False)) if other else [((), pts)]
    fig, axes = plt.subplots(2, len(groups), figsize=(4.4 * len(groups), 6.4), squeeze=False,
                             layout="constrained", sharex=True)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, (key, g) in enumerate(groups):
        key = [str(v) for v in (key if isinstance(key, tuple) else (key,))]
        shown = [v for v in dict.fromkeys(key) if not any(v != w and v in w for w in key)]  # "kmf9" in "kmf9, ..."
        axes[0, i].set_title(", ".join(shown) or "all", fontsize=9)
        learners = g[g["algorithm"] != ""]
        for j, (algo, h) in enumerate(learners.groupby("algorithm", sort=False)):
            h = h.sort_values("interactions")
            style = dict(color=colours[j % len(colours)], marker="o", label=algo)
            axes[0, i].plot(h["interactions"], 100 * h["successes"] / h["episodes"], **style)
            axes[1, i].plot(h["interactions"], h["median_steps"], **style)
        fixed = g[g["algorithm"] == ""]
        for j, (_, h) in enumerate(fixed.iterrows()):
            style = dict(color=colours[(j + 3) % len(colours)], ls="--", lw=1.2,
                         label=f"{h['controller']} (no training)")
            axes[0, i].axhline(100 * h["successes"] / h["episodes"], **style)
            axes[1, i].axhline(h["median_steps"], **style)
        axes[0, i].set_ylim(-3, 103)
        axes[1, i].axhline(budget, color="grey", ls=":", lw=1)
        for ax in axes[:, i]:
            ax.set_xscale("log")
            ax.grid(alpha=0.3)
    axes[0, 0].set_ylabel("success on the study's targets (%)")
    axes[1, 0].set_ylabel("median steps (failures at the budget)")
    fig.supxlabel("training interactions (environment steps, log scale)", fontsize=10)
    handles, labels = [], []
    for ax in axes[0]:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            if lab not in labels:
                handles.append(h)
                labels.append(lab)
    fig.legend(handles, labels, loc="outside right upper", fontsize=8)
    save(fig, path)


def section(run: Run) -> list[str]:
    """The report's lines "Against the training interactions" and its figure, where the study ran
    trained policies of two training budgets or more."""
    found = points(run)
    if found is None:
        return []
    pts, other = found
    figure(pts, other, run.dir / contract.FIGURE_LEARNING, run.study.budget)
    return ["## Against the training interactions", "",
            "Per cell, the environment interactions that its policy's training spent (0 for the controllers "
            "that train on nothing), its success rate with a Wilson 95 % interval and its median steps (a "
            "failure counted as the budget) on the study's targets, none of them met in training.", "",
            md(table(pts, other)), "",
            f"![success and steps against the training interactions]({contract.FIGURE_LEARNING})", "",
            "Success (top) and median steps (bottom, the dotted line the budget) against the training "
            "interactions, one line per algorithm; dashed, the controllers that train on nothing. From "
            f"`{contract.RESULTS}` and `{contract.META}`'s `cell_params`. Regenerate: "
            f"`kmfbench report {run.dir}`.", ""]

"""The report's figures (matplotlib, written as PNG files)."""

from __future__ import annotations

import math
import textwrap
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from kmfbench import contract  # noqa: E402
from kmfbench.report.loading import Run  # noqa: E402
from kmfbench.report.statistics import wilson  # noqa: E402

DPI = 110  #: the figures' resolution, lowered where a figure would exceed the size cap
MAX_PIXELS = 2.5e6  #: a figure of many panels is drawn at a lower resolution
MIN_DPI = 10


def write_png(fig, path: Path, dpi: float) -> None:
    """``fig`` at ``dpi`` as a PNG of 256 colours (a chart's flat colours and their
    antialiasing; a third of the bytes of full colour), the same bytes for the same figure:
    its pixels as Agg draws them for ``savefig``, quantised without dithering."""
    from PIL import Image

    fig.set_dpi(dpi)
    fig.canvas.draw()
    rgb = Image.fromarray(np.asarray(fig.canvas.buffer_rgba())[..., :3])
    rgb.quantize(256, method=Image.Quantize.FASTOCTREE, dither=Image.Dither.NONE).save(path, format="PNG",
                                                                                       optimize=True)


def save(fig, path: Path) -> None:
    """Write ``fig`` as a PNG (:func:`write_png`) of at most :data:`contract.MAX_FIGURE_BYTES`:
    at :data:`DPI`, or at a resolution that keeps it under :data:`MAX_PIXELS` and the cap (the
    size of a PNG goes about with its pixels, so a figure that is too large is drawn again at
    the resolution that scales it under the cap)."""
    w, h = fig.get_size_inches()
    dpi = min(DPI, math.sqrt(MAX_PIXELS / (w * h)))
    write_png(fig, path, dpi)
    while path.stat().st_size > contract.MAX_FIGURE_BYTES and dpi > MIN_DPI:
        dpi = max(MIN_DPI, dpi * 0.9 * math.sqrt(contract.MAX_FIGURE_BYTES / path.stat().st_size))
        write_png(fig, path, dpi)
    plt.close(fig)


def _label(row: dict, cols: list[str]) -> str:
    return ", ".join(str(row[c]) if c in ("robot", "controller", "task") else f"{c} {row[c]}" for c in cols) or "all"


def _facets(run: Run) -> tuple[list[str], list[str]]:
    """Columns that split figures into panels (every varying cell column but the
    controller, and but dof where the robot fixes it), and the lines of a panel (one per
    controller)."""
    ident = run.identity
    r = run.results
    implied = "robot" in ident and "dof" in ident and (r.groupby("robot")["dof"].nunique() == 1).all()
    panel = [c for c in ident if c != "controller" and not (c == "dof" and implied)]
    return panel, ["controller"]


def _grid(n: int):
    cols = min(3 if n <= 6 else 4, n)
    rows = math.ceil(n / cols)
    w, h = (5.2, 3.8) if n <= 6 else (4.0, 3.0)  # many panels: smaller ones, drawn at a readable resolution
    fig, axes = plt.subplots(rows, cols, figsize=(w * cols, h * rows), squeeze=False, layout="constrained")
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    return fig, list(axes.flat[:n])


def _ee_quartiles(run: Run, budget: int) -> dict[int, np.ndarray]:
    """cell -> (3, budget + 1) quartiles over the episodes of the last control point's
    distance (carried forward after an episode ends), from ``steps_summary.csv`` where the
    run kept summary traces, else from the full traces."""
    last_point = run.results.groupby("cell")["control_points"].first().str.split().str[-1]
    out = {}
    if run.summary is not None:
        for cell, g in run.summary.groupby("cell"):
            g = g[g["point"] == last_point.get(cell)].set_index("step").reindex(range(budget + 1)).ffill()
            out[int(cell)] = g[["dist_q25", "dist_median", "dist_q75"]].to_numpy().T
        return out
    for cell, c in _ee_curves(run, budget, last_point).items():
        if len(c):
            out[cell] = np.stack([np.nanpercentile(c, 25, axis=0), np.nanmedian(c, axis=0),
                                  np.nanpercentile(c, 75, axis=0)])
    return out


def _ee_curves(run: Run, budget: int, last_point: pd.Series) -> dict[int, np.ndarray]:
    """cell -> (episodes, budget + 1) distance of the last control point, carried forward."""
    out = {}
    st = run.steps
    for cell, g in st.groupby("cell"):
        g = g[g["point"] == last_point.get(cell)]
        piv = g.pivot_table(index="seed", columns="step", values="dist")
        piv = piv.reindex(columns=range(budget + 1)).ffill(axis=1)
        out[int(cell)] = piv.to_numpy()
    return out


def _panels(run: Run, cells: pd.DataFrame):
    """A figure with one panel per combination of the panel columns:
    ``(fig, [(ax, title, cells)], line columns)``."""
    panel, lines = _facets(run)
    groups = list(cells.groupby(panel, sort=False)) if panel else [((), cells)]
    fig, axes = _grid(len(groups))
    n_lines = cells["controller"].nunique()
    colors = plt.get_cmap("tab10" if n_lines <= 10 else "tab20").colors
    for ax in axes:
        ax.set_prop_cycle(color=colors)
    return fig, [(ax, _title(run, panel, key), g) for ax, (key, g) in zip(axes, groups)], lines


def _finish(fig, axes_titles, path: Path) -> None:
    """Titles wrapped to their panel's width; one legend for the figure, outside the panels,
    where every panel draws the same lines (else a legend per panel)."""
    labels = [tuple(ax.get_legend_handles_labels()[1]) for ax, _, _ in axes_titles]
    shared = len(set(labels)) == 1 and labels[0]
    for ax, title, _ in axes_titles:
        cols = ax.get_subplotspec().get_gridspec().ncols
        size = 10 if cols <= 3 else 8
        chars = int(0.85 * fig.get_figwidth() / cols * 72 / (0.6 * size))  # about what a panel holds
        ax.set_title(textwrap.fill(title, max(chars, 20)), fontsize=size)
        ax.grid(alpha=0.3)
        if not shared:
            many = len(ax.get_lines()) > 9
            ax.legend(fontsize=5 if many else 7, ncol=2 if many else 1)
    if shared:
        handles, names = axes_titles[0][0].get_legend_handles_labels()
        fig.legend(handles, names, loc="outside right upper", fontsize=8)
    save(fig, path)


def _sigma_lines(ax, run: Run, frame: pd.DataFrame) -> None:
    """A dotted line at each success radius of the rows of ``frame``: the study's sigma, or
    each value of its sigma sweep."""
    values = sorted(set(run.sigma(frame)))
    for i, v in enumerate(values):
        ax.axhline(v, color="k", ls=":", lw=1, label="success radius (sigma)" if i == 0 else None)
        ax.annotate(f"{v:g}", xy=(1, v), xycoords=("axes fraction", "data"), ha="right", va="bottom", fontsize=6)


def figure_distance(run: Run, cells: pd.DataFrame, path: Path, budget: int) -> None:
    fig, panels, lines = _panels(run, cells)
    quartiles = _ee_quartiles(run, budget)
    x = np.arange(budget + 1)
    for ax, _, g in panels:
        for _, row in g.iterrows():
            if int(row["cell"]) not in quartiles:
                continue
            q1, med, q3 = quartiles[int(row["cell"])]
            (ln,) = ax.plot(x, med, lw=1.5, label=_label(row, lines))
            ax.fill_between(x, q1, q3, color=ln.get_color(), alpha=0.15, lw=0)
        _sigma_lines(ax, run, g)
        ax.set_yscale("log")
        ax.set_xlabel("step")
        ax.set_ylabel("DQdist of the last control point")
    _finish(fig, panels, path)


def _title(run: Run, panel: list[str], key) -> str:
    if not panel:
        return run.study.name
    values = key if isinstance(key, tuple) else (key,)
    return ", ".join(str(v) if c in ("robot", "task") else f"{c} {v}" for c, v in zip(panel, values))


def figure_success_budget(run: Run, cells: pd.DataFrame, path: Path, budget: int) -> None:
    fig, panels, lines = _panels(run, cells)
    b = np.arange(budget + 1)
    for ax, _, g in panels:
        for _, row in g.iterrows():
            r = run.results[run.results["cell"] == row["cell"]]
            ok = np.sort(r.loc[r["success"], "steps"].to_numpy())
            rate = np.searchsorted(ok, b, side="right") / max(len(r), 1)
            ax.step(b, 100 * rate, where="post", lw=1.5, label=_label(row, lines))
        ax.set_xlabel("step budget")
        ax.set_ylabel("success %")
        ax.set_ylim(-2, 102)
    _finish(fig, panels, path)


def figure_joints(run: Run, cells: pd.DataFrame, path: Path) -> list[int]:
    """Actuator positions over the first episode of up to three cells (the paper's Figure 7), in
    their units (``joints.csv``'s ``unit``; rad or m in a run written before it had one)."""
    J, st = run.joints, run.steps
    first = cells["controller"].iloc[0]
    picks = []
    for _, g in cells.groupby("task", sort=False):
        g = g[g["controller"] == first] if (g["controller"] == first).any() else g
        n_points = g["cell"].map(run.results.groupby("cell")["control_points"].first().str.split().str.len())
        picks.append(int(g.loc[n_points.idxmax(), "cell"]))
    picks = picks[:3]
    fig, axes = _grid(len(picks))
    for ax, cell in zip(axes, picks):
        jc = J[J["cell"] == cell]
        jc = jc[jc["seed"] == jc["seed"].iloc[0]]  # the cell's first episode (rows are in episode order)
        piv = jc.pivot_table(index="step", columns="joint", values="value", sort=False)
        units = jc.groupby("joint", sort=False)["unit"].first() if "unit" in jc else None
        one = units is not None and units.nunique() == 1
        for name in piv.columns:
            label = name if units is None or one else f"{name} ({units[name]})"
            ax.plot(piv.index, piv[name], lw=1.2, label=label)
        ph = st[(st["cell"] == cell) & (st["seed"] == jc["seed"].iloc[0])].drop_duplicates("step")
        for s in ph.loc[ph["phase"].isin(["explore", "discovery"]), "step"]:
            ax.axvspan(s - 1, s, color="orange", alpha=0.15, lw=0)
        row = cells[cells["cell"] == cell].iloc[0]
        ax.set_title(f"cell {cell}: {row['controller']}, {row['task']}, seed {jc['seed'].iloc[0]}", fontsize=9)
        ax.set_xlabel("step (shaded: discovery and exploration)")
        ax.set_ylabel(f"actuator position ({units.iloc[0] if one else 'rad or m'})")
        ax.legend(fontsize=6, ncol=2)
        ax.grid(alpha=0.3)
    save(fig, path)
    return picks


def figure_success_sigma(run: Run, cells: pd.DataFrame, path: Path, axis: str) -> None:
    """Success rate against the success radius (the sweep ``axis`` that sets sigma), one line
    per controller with its Wilson 95 % interval, a panel per group of the other columns."""
    panel, lines = _facets(run)
    panel = [c for c in panel if c != axis]
    groups = list(cells.groupby(panel, sort=False)) if panel else [((), cells)]
    fig, axes = _grid(len(groups))
    n_lines = cells["controller"].nunique()
    colors = plt.get_cmap("tab10" if n_lines <= 10 else "tab20").colors
    titled = []
    for ax, (key, g) in zip(axes, groups):
        ax.set_prop_cycle(color=colors)
        for ctrl, c in g.groupby("controller", sort=False):
            c = c.assign(s=run.sigma(c)).sort_values("s")
            k = (c["success"] * c["episodes"]).round().astype(int)
            ci = np.array([wilson(int(a), int(n)) for a, n in zip(k, c["episodes"])]).reshape(-1, 2)
            (ln,) = ax.plot(c["s"], 100 * c["success"], marker="o", ms=3, lw=1.5, label=str(ctrl))
            ax.fill_between(c["s"], 100 * ci[:, 0], 100 * ci[:, 1], color=ln.get_color(), alpha=0.15, lw=0)
        ax.set_xscale("log")
        ax.set_xlabel("sigma (DQdist)")
        ax.set_ylabel("success %")
        ax.set_ylim(-2, 102)
        titled.append((ax, _title(run, panel, key), g))
    _finish(fig, titled, path)


def figure_failures(run: Run, path: Path) -> None:
    """Per controller: each episode's worst-point DQdist at the start against where it
    ended, successes and failures apart; the failures' cluster shows where they stall."""
    r = run.results
    names = list(dict.fromkeys(r["controller"]))
    fig, axes = _grid(len(names))
    for ax, name in zip(axes, names):
        g = r[r["controller"] == name]
        ok, bad = g[g["success"]], g[~g["success"]]
        floor = 1e-4  # final distances below it drawn at it (an exact solution is 1e-16 away)
        ok, bad = ok.assign(final_dist=ok["final_dist"].clip(lower=floor)), \
            bad.assign(final_dist=bad["final_dist"].clip(lower=floor))
        ax.scatter(ok["start_dist"], ok["final_dist"], s=4, alpha=0.3, color="tab:green", lw=0,
                   label=f"successes ({len(ok)})", rasterized=True)
        ax.scatter(bad["start_dist"], bad["final_dist"], s=8, alpha=0.7, color="tab:red", lw=0,
                   label=f"failures ({len(bad)})", rasterized=True)
        _sigma_lines(ax, run, g)
        ax.set_yscale("log")
        ax.set_xlabel("worst point's DQdist at the start")
        ax.set_ylabel("worst point's final DQdist")
        ax.set_title(name, fontsize=9)
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    # the panels compare controllers: one scale for all (the start's range and the finals')
    starts = r["start_dist"].to_numpy(float)
    finals = r["final_dist"].clip(lower=1e-4).to_numpy(float)
    finite = np.isfinite(starts) & np.isfinite(finals)
    if finite.any():
        pad = 0.03 * max(float(starts[finite].max() - starts[finite].min()), 1e-6)
        for ax in axes:
            ax.set_xlim(float(starts[finite].min()) - pad, float(starts[finite].max()) + pad)
            ax.set_ylim(float(finals[finite].min()) / 1.5, max(float(finals[finite].max()), *run.sigma(r)) * 1.5)
    save(fig, path)

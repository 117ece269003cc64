"""The model-error section of a report: where a controller without a model beats one with it.

A study whose sweep axis sets the nominal model's errors (``model.link_length``,
``model.base_deg``, ...: :class:`~kmfbench.studies.schema.ModelSpec`), each value one kind of
error at one level (``{}``: none), gets per robot, arrangement and error kind each
controller's success and median steps at every level, and the *crossover level* of each
reference against ``kmf`` (or the study's first model-free controller where it has no kmf): the
least level at which that controller's success is above the reference's
with a paired 95 % interval of the difference (a bootstrap over the shared targets) that
excludes 0. Where there is none, "none up to L" with the reference's success at L.
"""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd

from kmfbench.report.compare import paired_bootstrap
from kmfbench.report.loading import Run
from kmfbench.report.statistics import percent, success_text, wilson

FREE = "kmf"  #: the model-free controller the references are measured against (else the study's first)
#: the physics world's gaps that its references do not model, swept as errors: the setting, its
#: value without the gap, and whether the gap grows as the value falls (softer servos)
WORLD_GAPS = {"world.kp": (2000.0, True), "world.payload": (0.0, False), "world.frictionloss": (0.0, False)}


def _kind(path: str) -> str:
    return path.removeprefix("model.").removeprefix("world.")


def severity(kind: str, level: float) -> float:
    """The order of the levels of a kind, the least error first."""
    falls = any(_kind(p) == kind and f for p, (_, f) in WORLD_GAPS.items())
    return -level if falls else level


def error_axis(run: Run) -> tuple[str, dict[str, tuple[str, float]]] | None:
    """The sweep axis of model errors and each of its labels -> (kind, level); None where
    the study has none. A value that sets no model error is level 0 of every kind."""
    for name, axis in run.study.sweep.items():
        labelled = axis.labelled()
        levels = {}
        for label, value in labelled:
            settings = value if axis.path is None else {axis.path: value}
            if not isinstance(settings, dict) or not all(str(k).startswith("model.") or k in WORLD_GAPS
                                                         for k in settings):
                break
            if len(settings) > 1:
                break
            if settings:
                (path, level), = settings.items()
                levels[str(label)] = (_kind(str(path)), float(level))
            else:
                levels[str(label)] = ("none", 0.0)
        else:
            if any(k != "none" for k, _ in levels.values()):
                return name, levels
    return None


def _references(run: Run) -> list[str]:
    """The controllers that were handed the model (results.csv's ``handed``), in study order."""
    res = run.results
    if "handed" not in res:
        return []
    return [str(c) for c in dict.fromkeys(res.loc[res["handed"] == "model", "controller"])]


def tables(run: Run) -> tuple[pd.DataFrame, pd.DataFrame] | None:
    """(levels, crossovers): one row per group, error kind, level and controller with its
    success and median steps; one row per group, error kind and reference with its crossover
    level against kmf."""
    found = error_axis(run)
    if found is None:
        return None
    axis, levels = found
    res = run.results.copy()
    res[axis] = res[axis].astype(str)
    res["kind"] = res[axis].map(lambda x: levels[x][0])
    res["level"] = res[axis].map(lambda x: levels[x][1])
    base = {_kind(p): v for p, (v, _) in WORLD_GAPS.items()}  # a gap's level where the value sets none
    group = [c for c in ("robot", "arrangement") if c in res and res[c].nunique() > 1] or ["robot"]
    kinds = [k for k in dict.fromkeys(k for k, _ in levels.values()) if k != "none"]
    refs = _references(run)
    free_ones = [c for c in dict.fromkeys(res["controller"].astype(str)) if c not in refs]
    free_name = FREE if FREE in free_ones else (free_ones[0] if free_ones else FREE)
    rows, cross = [], []
    for key, g in res.groupby(group, sort=False):
        key = key if isinstance(key, tuple) else (key,)
        ident = dict(zip(group, map(str, key)))
        for kind in kinds:
            sub = g[(g["kind"] == kind) | (g["kind"] == "none")].copy()
            sub.loc[sub["kind"] == "none", "level"] = base.get(kind, 0.0)
            for (ctrl, level), c in sub.groupby(["controller", "level"], sort=False):
                k, n = int(c["success"].sum()), len(c)
                lo, hi = wilson(k, n)
                rows.append({**ident, "error": kind, "level": level, "controller": str(ctrl), "k": k, "n": n,
                             "success": k / n, "lo": lo, "hi": hi, "steps": float(c["steps"].median())})
            free = sub[sub["controller"] == free_name]
            if free.empty:
                continue
            for ref in refs:
                r = sub[sub["controller"] == ref]
                if r.empty:
                    continue
                found_level, last = None, None
                for level in sorted(r["level"].unique(), key=lambda v: severity(kind, v)):
                    a = r[r["level"] == level].set_index("seed")
                    b = free[free["level"] == level].set_index("seed")
                    shared = a.index.intersection(b.index)
                    if not len(shared):
                        continue
                    a, b = a.loc[shared], b.loc[shared]
                    (s_lo, s_hi), _ = paired_bootstrap(a["success"].to_numpy(float), b["success"].to_numpy(float),
                                                       a["steps"].to_numpy(float), b["steps"].to_numpy(float))
                    last = (level, float(a["success"].mean()), s_lo, s_hi, len(shared))
                    if s_lo > 0 and found_level is None:
                        found_level = last
                if last is None:
                    continue
                if found_level is not None:
                    level, ref_rate, s_lo, s_hi, n = found_level
                    exact = level == base.get(kind, 0.0)
                    text = (f"{_level(level)} ({100 * s_lo:+.0f} to {100 * s_hi:+.0f} points)" if not exact else
                            f"{_level(level)}, none swept ({100 * s_lo:+.0f} to {100 * s_hi:+.0f} points)")
                else:
                    level, ref_rate, _, _, _ = last
                    text = f"none up to {_level(level)} ({percent(ref_rate)} % there)"
                cross.append({**ident, "error": kind, "reference": ref, "against": free_name, "crossover": text,
                              "level": found_level[0] if found_level is not None else math.nan})
    return pd.DataFrame(rows), pd.DataFrame(cross)


def _level(x: float) -> str:
    return f"{x:g}"


def level_table(levels: pd.DataFrame, group: list[str], kind: str) -> pd.DataFrame:
    """Success (count where not all) and median steps per controller (rows) and level (columns)
    of one group and error kind."""
    t = levels[levels["error"] == kind].copy()
    t["cell"] = [f"{success_text(k, n)}, {s:g}" for k, n, s in zip(t["k"], t["n"], t["steps"])]
    wide = t.pivot_table(index=[*group, "controller"], columns="level", values="cell", aggfunc="first", sort=False)
    wide = wide[sorted(wide.columns, key=lambda v: severity(kind, v))]
    wide.columns = [_level(c) for c in wide.columns]
    return wide.reset_index()


def figure(levels: pd.DataFrame, kind: str, group: list[str], path: Path) -> None:
    """Success (with its Wilson interval) and median steps against the level of one error
    kind: a column of panels per group (robot, arrangement), a line per controller."""
    import matplotlib.pyplot as plt

    from kmfbench.report.figures import save

    t = levels[levels["error"] == kind]
    keys = list(dict.fromkeys(tuple(r) for r in t[group].itertuples(index=False)))
    fig, axes = plt.subplots(2, len(keys), figsize=(3.2 * len(keys), 5.2), squeeze=False, sharex=True)
    ctrls = list(dict.fromkeys(t["controller"]))
    colors = {c: plt.cm.tab10(i % 10) for i, c in enumerate(ctrls)}
    for j, key in enumerate(keys):
        g = t[(t[group] == pd.Series(key, index=group)).all(axis=1)]
        for ctrl, c in g.groupby("controller", sort=False):
            c = c.sort_values("level")
            x = c["level"].to_numpy()
            if severity(kind, 1.0) < 0:  # the gap grows to the right: softer servos
                axes[0, j].set_xscale("log")
                axes[1, j].set_xscale("log")
                axes[0, j].set_xlim(max(x) * 1.2, min(x) / 1.2)
            style = "-" if ctrl in ("kmf", "broyden", "screws") else "--"
            axes[0, j].plot(x, 100 * c["success"], style, marker="o", ms=3, color=colors[ctrl], label=ctrl)
            axes[0, j].fill_between(x, 100 * c["lo"], 100 * c["hi"], color=colors[ctrl], alpha=0.12)
            axes[1, j].plot(x, c["steps"], style, marker="o", ms=3, color=colors[ctrl])
        axes[0, j].set_title(", ".join(map(str, key)), fontsize=9)
        axes[0, j].set_ylim(-3, 103)
        axes[1, j].set_xlabel(kind)
    axes[0, 0].set_ylabel("success % (95 % CI)")
    axes[1, 0].set_ylabel("median steps")
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=min(len(labels), 7), fontsize=8, frameon=False)
    fig.suptitle(f"model error: {kind} (solid: model-free; dashed: handed the nominal model)", fontsize=10)
    fig.tight_layout(rect=(0, 0.06, 1, 0.95))
    save(fig, path)


def section(run: Run) -> list[str]:
    """The report's lines of the model-error section (none where the study sweeps no model error)."""
    from kmfbench.report.tables import md

    out = tables(run)
    if out is None:
        return []
    levels, cross = out
    group = [c for c in ("robot", "arrangement") if c in levels and levels[c].nunique() > 1] or ["robot"]
    lines = ["## Model error", "",
             "The model-based references are handed a nominal model with the errors of the sweep's level "
             "(the same directions at every level, drawn per episode from its sealed stream); the model-free "
             "controllers see no model, so their rows are the same at every level. The **crossover** of a "
             "reference is the least level at which the model-free controller's success is above the reference's "
             "with a paired 95 % interval (bootstrap over the shared targets) that excludes 0, with that interval "
             "of the difference in percentage points; \"none up to L\": it is nowhere above it with such an "
             "interval, up to the largest level L swept, where the reference's success is given.", ""]
    if not cross.empty:
        wide = cross.pivot_table(index=[*group, "error"], columns="reference", values="crossover",
                                 aggfunc="first", sort=False).reset_index()
        wide.columns.name = None
        against = ", ".join(dict.fromkeys(cross["against"]))
        lines += ["### Crossover levels", "", f"Of each reference (columns) against {against}:", "",
                  md(wide.fillna("-")), ""]
    for kind in dict.fromkeys(levels["error"]):
        name = f"model_error_{kind}.png"
        figure(levels, kind, group, run.dir / name)
        lines += [f"### {kind}", "", f"![success and steps against {kind}]({name})", "",
                  f"Success (count where not all) and median steps (a failure counts the budget) per level of "
                  f"`{kind}`:", "", md(level_table(levels, group, kind)), ""]
    return lines


__all__ = ["error_axis", "figure", "level_table", "section", "tables"]

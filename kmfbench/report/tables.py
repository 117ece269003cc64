"""The report's tables: pandas frames of the cells, formatted for markdown."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from kmfbench.report.loading import IDENTITY, Run
from kmfbench.report.references import attach_reference, reference_matches
from kmfbench.report.statistics import episode_stats, newcombe, percent, success_text, wilson
from kmfbench.studies.schema import Study


def cell_table(run: Run) -> pd.DataFrame:
    """One row per cell: its identity columns and statistics over its episodes."""
    keys = ["cell", *[c for c in IDENTITY + run.sweep_columns if c in run.results]]
    rows = [{**dict(zip(keys, key)), **episode_stats(g)} for key, g in run.results.groupby(keys, sort=False)]
    table = pd.DataFrame(rows).sort_values("cell").reset_index(drop=True)
    return attach_reference(table, run.study)


def summary_table(run: Run) -> pd.DataFrame:
    keys = [c for c in ("robot", "controller") if c == "controller" or run.results[c].nunique() > 1]
    rows = [{**dict(zip(keys, key if isinstance(key, tuple) else (key,))), **episode_stats(g)}
            for key, g in run.results.groupby(keys, sort=False)]
    return pd.DataFrame(rows)


def against_first(cells: pd.DataFrame, ident: list[str]) -> pd.DataFrame:
    """Each controller's cells beside the same cells of the study's first controller:
    the change in success rate (percentage points, 95 % interval) and in median steps."""
    first = cells["controller"].iloc[0]
    group = [c for c in ident if c != "controller"]
    ref = {tuple(r[c] for c in group): r for _, r in cells[cells["controller"] == first].iterrows()}
    rows = []
    for _, r in cells[cells["controller"] != first].iterrows():
        b = ref.get(tuple(r[c] for c in group))
        if b is None:
            continue
        k1, n1, k2, n2 = round(r["success"] * r["episodes"]), r["episodes"], round(b["success"] * b["episodes"]), \
            b["episodes"]
        lo, hi = newcombe(k1, n1, k2, n2)
        rows.append({**{c: str(r[c]) for c in ["controller", *group]},
                     "success": success_text(k1, n1),
                     f"change vs {first}, points [95% CI]": f"{100 * (r['success'] - b['success']):+.0f} "
                                                            f"[{100 * lo:+.0f}, {100 * hi:+.0f}]",
                     "steps median": _num(r["steps_median"]),
                     f"change vs {first}, steps": f"{r['steps_median'] - b['steps_median']:+.1f}"})
    return pd.DataFrame(rows)


def ranking(cells: pd.DataFrame, ident: list[str]) -> pd.DataFrame:
    """One row per group of cells (robot and the other identity columns but the
    controller): its controllers in order of success rate, then of median steps."""
    group = [c for c in ident if c != "controller"]
    rows = []
    for key, g in cells.groupby(group, sort=False):
        g = g.sort_values(["success", "steps_median"], ascending=[False, True], kind="stable")
        row = dict(zip(group, map(str, key if isinstance(key, tuple) else (key,))))
        row.update({f"rank {n}": str(c) for n, c in enumerate(g["controller"], 1)})
        rows.append(row)
    return pd.DataFrame(rows).fillna("-")


def _paper_value(value: float, metric: str) -> str:
    return f"{value:.0f} steps" if metric == "steps" else f"{percent(value)} %"


def _success(rate: float, n: int) -> str:
    """:func:`success_text` of a stored rate over ``n`` episodes (``k`` = round(rate n))."""
    return "-" if math.isnan(rate) else success_text(round(rate * n), n)


def _with_interval(rate: float, n: int, lo: float, hi: float) -> str:
    """The success rate with its count (where not all) and its interval: ``99.5 %, 199/200 [97, 99.9]``."""
    return f"{_success(rate, n)} [{percent(lo)}, {percent(hi)}]"


def _ours(row: pd.Series, metric: str) -> str:
    if metric == "steps":
        return f"{_num(row['steps_median'])} ({_success(row['success'], row['episodes'])})"
    return _with_interval(row["success"], row["episodes"], row["success_lo"], row["success_hi"])


def beside_reference(run: Run, cells: pd.DataFrame, ident: list[str]) -> pd.DataFrame:
    """One row per published number and group of cells it describes (the cells' identity
    columns but the controller): the number, then each controller it describes."""
    refs = run.study.reference
    group = [c for c in ident if c != "controller"]
    several = len(refs) > 1
    rows: dict[tuple, dict] = {}
    for i, j, r in reference_matches(cells, run.study):
        c = cells.loc[r]
        ref = refs[i]
        key = (i, j, *(str(c[g]) for g in group))
        row = rows.setdefault(key, {**({"source": str(i + 1)} if several else {}),
                                    **{g: str(c[g]) for g in group},
                                    "paper": _paper_value(ref.values[j].value, ref.metric)})
        row[str(c["controller"])] = _ours(c, ref.metric)
    out = pd.DataFrame(list(rows.values()))
    ctrls = [c for c in dict.fromkeys(cells["controller"].astype(str)) if c in out]
    return out[[c for c in out.columns if c not in ctrls] + ctrls].fillna("-")


def change_text(run: Run, changes: dict[str, int]) -> str:
    """Per controller and task: success and steps, and how the episodes fared after the
    change (tasks without a change are the reference). The robot changes after ``at``
    actuations: the pose observed after the ``at``-th is the changed robot's, so an episode
    of ``at`` steps ended after the change (in 0 steps of it), one of fewer before it."""
    rows = []
    for (ctrl, task), g in run.results.groupby(["controller", "task"], sort=False):
        at = changes.get(task)
        n, k = len(g), int(g["success"].sum())
        lo, hi = wilson(k, n)
        row = {"controller": ctrl, "task": task, "change at step": "-" if at is None else str(at),
               "success [95% CI]": _with_interval(k / n, n, lo, hi),
               "steps median": _num(float(g["steps"].median()))}
        if at is not None:
            after = g[g["steps"] >= at]
            row["done before the change"] = f"{n - len(after)}"
            row["reached after it"] = f"{int(after['success'].sum())} of {len(after)}"
            ok = after[after["success"]]
            row["steps after it, successes"] = _num(float((ok["steps"] - at).median())) if len(ok) else "-"
        else:
            row["done before the change"] = row["reached after it"] = row["steps after it, successes"] = "-"
        rows.append(row)
    return md(pd.DataFrame(rows))


def _num(x: float, nd: int | None = None) -> str:
    """``x`` with ``nd`` decimals; without ``nd``, a count's median or quartile as it is (12, 12.5,
    16.25), never rounded to a whole step."""
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    return f"{x:.{nd}f}" if nd is not None else f"{x:.2f}".rstrip("0").rstrip(".")


def _format(table: pd.DataFrame, ident: list[str]) -> pd.DataFrame:
    out = pd.DataFrame()
    for c in ident:
        out[c] = table[c].astype(str)
    out["n"] = table["episodes"]
    out["success [95% CI]"] = [_with_interval(s, n, lo, hi) for s, n, lo, hi in
                               zip(table["success"], table["episodes"], table["success_lo"], table["success_hi"])]
    out["steps median [IQR]"] = [f"{_num(m)} [{_num(a)}, {_num(b)}]"
                                 for m, a, b in zip(table["steps_median"], table["steps_q1"], table["steps_q3"])]
    out["steps, successes"] = [_num(x) for x in table["steps_median_success"]]
    out["pos err mm, worst point"] = [_num(x, 1) for x in table["pos_err_mm"]]
    out["rot err deg, worst point"] = [_num(x, 2) for x in table["rot_err_deg"]]
    return out


def md(df: pd.DataFrame) -> str:
    return df.to_markdown(index=False, disable_numparse=True)


def _leaves(d: dict, prefix: str = "") -> dict:
    """A nested parameter mapping as dotted paths to its values: ``{"model.k": 4, ...}``."""
    out = {}
    for k, v in d.items():
        if isinstance(v, dict):
            out.update(_leaves(v, f"{prefix}{k}."))
        else:
            out[f"{prefix}{k}"] = v
    return out


def _changed(values: dict, base: dict) -> str:
    """The dotted paths whose value in ``values`` differs from ``base``, as ``path=value``."""
    a, b = _leaves(values), _leaves(base)
    return ", ".join(f"{k}={v}" for k, v in a.items() if k not in b or b[k] != v) or "-"


def controller_table(study: Study, meta: dict) -> pd.DataFrame:
    """Each controller of the study: its preset, the preset's values (where they differ from
    the class defaults) and the study's own (where they differ from the preset), from
    meta.json's record of each controller as it ran; a run recorded without one shows the
    parameters the study lists. Where a controller ran a trained policy (``trained_steps``),
    the environment interactions its training spent (every policy its cells ran), 0 for the
    others."""
    record = {c["label"]: c for c in meta.get("controllers", []) if "preset" in c}
    rows = []
    for spec in study.controllers:
        name, label, params = spec.name, spec.display, spec.params
        c = record.get(label)
        if c is None:
            rows.append({"controller": label, "preset": name, "the preset's values": "-",
                         "the study's values": _changed(params, {})})
            continue
        own = _changed(c["params"], c["preset"]) if c.get("per") is None else \
            f"tuned per {c['per']} ({spec.tuned}: each value's own)"
        rows.append({"controller": label, "preset": name,
                     "the preset's values": _changed(c["preset"], c["defaults"]), "the study's values": own})
    trained = {c["label"]: c["params"]["trained_steps"] for c in record.values()
               if isinstance(c.get("params"), dict) and "trained_steps" in c["params"]}
    if trained:  # a trained policy's interactions beside the others' 0 (a study without one: no column)
        for row in rows:
            row["training interactions"] = f"{int(trained.get(row['controller'], 0)):,}"
    return pd.DataFrame(rows)


def start_table(run: Run, ident: list[str]) -> pd.DataFrame | None:
    """How far the targets start: DQdist of the last control point (and of the worst one)
    from its target at the start, median and quartiles over the episodes of each group."""
    r = run.results
    if "ee_start_dist" not in r or r["ee_start_dist"].nunique() <= 1:
        return None
    keys = [c for c in ident if c != "controller"] + (["task"] if "task" not in ident else [])
    keys = [k for k in dict.fromkeys(keys) if k in r]
    first = r[r["controller"] == r["controller"].iloc[0]]  # every controller gets the same targets
    rows = []
    for key, g in (first.groupby(keys, sort=False) if keys else [((), first)]):
        values = key if isinstance(key, tuple) else (key,)
        row = dict(zip(keys, values))
        for col, name in (("ee_start_dist", "end effector"), ("start_dist", "worst point")):
            q1, med, q3 = np.percentile(g[col], [25, 50, 75])
            row[f"start DQdist, {name}: median [IQR]"] = f"{med:.3f} [{q1:.3f}, {q3:.3f}]"
        row["episodes"] = len(g)
        rows.append(row)
    return pd.DataFrame(rows)


def failure_table(run: Run, ident: list[str]) -> pd.DataFrame | None:
    """The cells where episodes failed: how many, how far the failures started against the
    successes (worst point's DQdist at the start, median), where they stalled (worst
    point's final DQdist and error, median) and how their steps split into discovery,
    exploration and control (means)."""
    r = run.results
    if r["success"].all():
        return None
    rows = []
    for _, g in r.groupby("cell", sort=True):
        bad, ok = g[~g["success"]], g[g["success"]]
        if not len(bad):
            continue
        first = g.iloc[0]
        row = {c: first[c] for c in ident if c in g}
        row["failed"] = f"{len(bad)} of {len(g)}"
        if "start_dist" in g:
            row["start DQdist: failures / successes"] = (
                f"{bad['start_dist'].median():.3f} / " + (f"{ok['start_dist'].median():.3f}" if len(ok) else "-"))
        row["stalled at DQdist"] = f"{bad['final_dist'].median():.3f}"
        if {"pos_err_mm", "rot_err_deg"} <= set(g):
            row["stalled at mm, deg"] = f"{bad['pos_err_mm'].median():.0f}, {bad['rot_err_deg'].median():.1f}"
        phases = ("discovery_steps", "explore_steps", "control_steps")
        if set(phases) <= set(g):
            row["discovery / explore / control steps"] = " / ".join(f"{bad[c].mean():.0f}" for c in phases)
        rows.append(row)
    return pd.DataFrame(rows)

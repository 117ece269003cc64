"""``kmfbench compare DIR_A DIR_B``: two runs' shared cells side by side, paired on their
shared targets.

Cells match on their identity columns (robot, controller, task, arrangement, dof and the
sweep columns); the cells only one run has are left out and named. Within a cell, the
episodes of the same ``seed`` (the same target, the same start) are pairs. For each cell:
the success rates, the difference B - A with a paired bootstrap 95 % interval and the exact
McNemar test on the pairs whose outcome differs; the median steps (over all episodes, a
failure counting the whole budget) and a paired bootstrap 95 % interval of the difference
of the medians; a verdict. A cell without shared targets is compared as two independent
samples (Newcombe's interval, independent bootstraps) and marked so.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from kmfbench import contract
from kmfbench.errors import KmfbenchError
from kmfbench.report.loading import IDENTITY, Run, load_run
from kmfbench.report.statistics import newcombe, success_text
from kmfbench.report.tables import md

BOOTSTRAP = 2000  #: resamples of the bootstrap of the median steps
SEED = 0  #: its seed

RULE = ("B is **better** where the success interval of B - A lies above 0, or where it does not lie below 0 "
        "and the interval of the steps difference lies below 0 (fewer steps); **worse** where the success "
        "interval lies below 0, or where it does not lie above 0 and the steps interval lies above 0; "
        "otherwise **no evidence of a change**. Each row is a separate 95 % test (no correction for the "
        "number of rows).")


def _keys(run: Run) -> list[str]:
    return [c for c in IDENTITY + run.sweep_columns if c in run.results]


def _describe(key: tuple, cols: list[str]) -> str:
    return ", ".join(f"{c} {v if v != '' else '(none)'}" for c, v in zip(cols, key))


def match(a: Run, b: Run) -> tuple[list[str], dict[tuple, pd.DataFrame], dict[tuple, pd.DataFrame]]:
    """The identity columns and each run's cells by them; raises :class:`KmfbenchError` where
    a column is in one run only or no cell is shared."""
    ka, kb = _keys(a), _keys(b)
    if set(ka) != set(kb):
        only_a, only_b = sorted(set(ka) - set(kb)), sorted(set(kb) - set(ka))
        side = (f"{a.dir} has the column {', '.join(only_a)} that {b.dir} lacks" if only_a
                else f"{b.dir} has the column {', '.join(only_b)} that {a.dir} lacks")
        raise KmfbenchError(f"the cells do not match: {side}", source=str(b.dir / contract.RESULTS),
                            field="columns")
    ca, cb = _cells(a, ka), _cells(b, ka)
    if not any(k in cb for k in ca):
        first = next(iter(ca))
        raise KmfbenchError(f"the cells do not match: none of A's {len(ca)} cells is in {b.dir}, first: "
                            f"{_describe(first, ka)}", source=str(a.dir / contract.RESULTS), field="cell")
    return ka, ca, cb


def _cells(run: Run, keys: list[str]) -> dict[tuple, pd.DataFrame]:
    r = run.results.copy()
    for c in keys:
        r[c] = r[c].astype(str)
    return {k if isinstance(k, tuple) else (k,): g for k, g in r.groupby(keys, sort=False)}


def bootstrap_median_diff(a: np.ndarray, b: np.ndarray, n: int = BOOTSTRAP, seed: int = SEED,
                          chunk: int = 200) -> tuple[float, float]:
    """Percentile bootstrap 95 % interval of median(b) - median(a), the two resampled
    independently (seeded)."""
    rng = np.random.default_rng(seed)
    diffs = []
    for lo in range(0, n, chunk):
        m = min(chunk, n - lo)
        ma = np.median(a[rng.integers(0, len(a), (m, len(a)))], axis=1)
        mb = np.median(b[rng.integers(0, len(b), (m, len(b)))], axis=1)
        diffs.append(mb - ma)
    d = np.concatenate(diffs)
    lo, hi = np.percentile(d, [2.5, 97.5])
    return float(lo), float(hi)


def paired_bootstrap(sa: np.ndarray, sb: np.ndarray, ta: np.ndarray, tb: np.ndarray, n: int = BOOTSTRAP,
                     seed: int = SEED, chunk: int = 200) -> tuple[tuple[float, float], tuple[float, float]]:
    """Percentile bootstrap 95 % intervals of mean(sb) - mean(sa) (success) and median(tb) -
    median(ta) (steps), resampling the pairs (row i of each array is one target) together."""
    rng = np.random.default_rng(seed)
    ds, dt = [], []
    for lo in range(0, n, chunk):
        idx = rng.integers(0, len(sa), (min(chunk, n - lo), len(sa)))
        ds.append(sb[idx].mean(1) - sa[idx].mean(1))
        dt.append(np.median(tb[idx], axis=1) - np.median(ta[idx], axis=1))
    s_lo, s_hi = np.percentile(np.concatenate(ds), [2.5, 97.5])
    t_lo, t_hi = np.percentile(np.concatenate(dt), [2.5, 97.5])
    return (float(s_lo), float(s_hi)), (float(t_lo), float(t_hi))


def mcnemar(only_a: int, only_b: int) -> float:
    """Exact two-sided McNemar p-value: of the pairs whose outcome differs, ``only_a`` reached
    with A alone and ``only_b`` with B alone; a binomial test of them against one half."""
    n = only_a + only_b
    if n == 0:
        return 1.0
    tail = sum(math.comb(n, i) for i in range(min(only_a, only_b) + 1)) / 2 ** n
    return min(1.0, 2 * tail)


def verdict(success_ci: tuple[float, float], steps_ci: tuple[float, float]) -> str:
    """:data:`RULE`."""
    (s_lo, s_hi), (t_lo, t_hi) = success_ci, steps_ci
    if s_lo > 0 or (s_hi >= 0 and t_hi < 0):
        return "better"
    if s_hi < 0 or (s_lo <= 0 and t_lo > 0):
        return "worse"
    return "no evidence of a change"


def compare_table(a: Run, b: Run) -> tuple[pd.DataFrame, list[tuple], list[tuple], list[str]]:
    """The shared cells' rows, the cells left out (only in A, only in B) and the columns."""
    keys, ca, cb = match(a, b)
    shared = [k for k in ca if k in cb]
    only_a, only_b = [k for k in ca if k not in cb], [k for k in cb if k not in ca]
    show = [c for c in keys if c == "controller" or pd.concat([a.results[c], b.results[c]]).nunique() > 1]
    rows = []
    for key in shared:
        ga, gb = ca[key], cb[key]
        na, ka, nb, kb = len(ga), int(ga["success"].sum()), len(gb), int(gb["success"].sum())
        pa = ga.drop_duplicates("seed").set_index("seed")
        pb = gb.drop_duplicates("seed").set_index("seed")
        common = [s for s in pa.index if s in pb.index]
        row = {c: v for c, v in zip(keys, key) if c in show}
        row.update({"n A / B": f"{na} / {nb}", "success A": success_text(ka, na), "success B": success_text(kb, nb)})
        sa, sb = ga["steps"].to_numpy(float), gb["steps"].to_numpy(float)
        if common:
            xa, xb = pa.loc[common, "success"].to_numpy(bool), pb.loc[common, "success"].to_numpy(bool)
            ta, tb = pa.loc[common, "steps"].to_numpy(float), pb.loc[common, "steps"].to_numpy(float)
            s_ci, t_ci = paired_bootstrap(xa.astype(float), xb.astype(float), ta, tb)
            d_s, d_t = xb.mean() - xa.mean(), np.median(tb) - np.median(ta)
            alone_a, alone_b = int((xa & ~xb).sum()), int((xb & ~xa).sum())
            row.update({"paired": f"{len(common)}", "reached by A / B alone": f"{alone_a} / {alone_b}",
                        "McNemar p": f"{mcnemar(alone_a, alone_b):.3g}"})
        else:  # no shared target: two independent samples
            s_ci, t_ci = newcombe(kb, nb, ka, na), bootstrap_median_diff(sa, sb)
            d_s, d_t = kb / nb - ka / na, np.median(sb) - np.median(sa)
            row.update({"paired": "0 (independent)", "reached by A / B alone": "-", "McNemar p": "-"})
        row.update({
            "B - A, points [95% CI]": f"{100 * d_s:+.0f} [{100 * s_ci[0]:+.0f}, {100 * s_ci[1]:+.0f}]",
            "steps median A": f"{np.median(sa):.1f}",
            "steps median B": f"{np.median(sb):.1f}",
            "B - A, steps [95% CI]": f"{d_t:+.1f} [{t_ci[0]:+.1f}, {t_ci[1]:+.1f}]",
            "verdict": verdict(s_ci, t_ci),
        })
        rows.append(row)
    return pd.DataFrame(rows), only_a, only_b, keys


def _provenance(run: Run) -> str:
    m = run.meta
    commit = str(m.get("git_commit") or "unknown")[:10] + (" (uncommitted changes)" if m.get("git_dirty") else "")
    return (f"`{run.dir}`: study {run.study.name}, {run.results['cell'].nunique()} cells, "
            f"{len(run.results)} episodes, commit {commit}, finished {m.get('end', 'unknown')}")


def _flat(d, prefix: str = "") -> dict[str, str]:
    if isinstance(d, dict):
        out = {}
        for k, v in d.items():
            out.update(_flat(v, f"{prefix}.{k}" if prefix else str(k)))
        return out
    if isinstance(d, list) and any(isinstance(v, (dict, list)) for v in d):
        out = {}
        for i, v in enumerate(d):
            out.update(_flat(v, f"{prefix}[{i}]"))
        return out
    return {prefix: str(d)}


def study_differences(a: Run, b: Run) -> list[str]:
    """The fields of the two resolved studies that differ (description and notes aside)."""
    skip = ("description", "notes", "reference")
    fa = {k: v for k, v in _flat(a.study.model_dump(mode="json", exclude_none=True)).items() if not k.startswith(skip)}
    fb = {k: v for k, v in _flat(b.study.model_dump(mode="json", exclude_none=True)).items() if not k.startswith(skip)}
    return [f"`{k}`: {fa.get(k, '(absent)')} -> {fb.get(k, '(absent)')}"
            for k in sorted(set(fa) | set(fb)) if fa.get(k) != fb.get(k)]


def _left_out(cells: list[tuple], keys: list[str], where: str) -> str | None:
    if not cells:
        return None
    shown = "; ".join(_describe(k, keys) for k in cells[:3])
    more = f" and {len(cells) - 3} more" if len(cells) > 3 else ""
    return f"{len(cells)} cells only in {where}, left out: {shown}{more}."


def compare(dir_a: str | Path, dir_b: str | Path) -> str:
    """The comparison as markdown (raises :class:`KmfbenchError` where no cell is shared)."""
    a, b = load_run(dir_a), load_run(dir_b)
    table, only_a, only_b, keys = compare_table(a, b)
    diffs = study_differences(a, b)
    counts = table["verdict"].value_counts()
    left = [x for x in (_left_out(only_a, keys, "A"), _left_out(only_b, keys, "B")) if x]
    lines = [f"# {a.study.name} (A) against {b.study.name} (B)", "",
             f"- A: {_provenance(a)}", f"- B: {_provenance(b)}", "",
             "What differs in the studies: " + ("; ".join(diffs) if diffs else "nothing (the same resolved study)")
             + ".", "",
             f"The cells both runs have: {len(table)}. " + (" ".join(left) if left else "None left out."), "",
             "Per shared cell, paired on the targets both runs ran (the same `seed`: the same target and start): "
             "success rates with the difference B - A in percentage points and a paired percentile bootstrap 95 % "
             "interval, the targets reached by one run alone and the exact McNemar p-value on them; median steps "
             "over all episodes (a failure counts the whole budget) with the difference B - A and its paired "
             f"bootstrap 95 % interval ({BOOTSTRAP} resamples of the pairs, seed {SEED}). A cell without shared "
             "targets is compared as two independent samples (Newcombe's hybrid score interval, independent "
             f"bootstraps). {RULE}", "",
             md(table), "",
             f"{len(table)} cells: " + ", ".join(f"{counts.get(v, 0)} {v}" for v in
                                                 ("better", "worse", "no evidence of a change")) + ".",
             ""]
    from kmfbench.report.aggregate import between_runs

    _, ca, cb = match(a, b)
    lines += between_runs(ca, cb, a.study.budget, b.study.budget)
    lines += [f"Regenerate: `kmfbench compare {a.dir} {b.dir}`.", ""]
    return "\n".join(lines)

"""The aggregate statistics of a report, by rliable (Agarwal et al., "Deep reinforcement learning
at the edge of the statistical precipice", NeurIPS 2021): per controller the interquartile mean
(IQM) of the steps to success with a stratified bootstrap 95 % interval over the cells, the
probability that one controller needs fewer steps than another with its interval, and the
performance profile (the share of episodes solved within k steps, for every k).

A *task* in rliable's sense is a cell of the study without its controller (its robot,
arrangement, task and sweep values); its *runs* are the episodes (their seeds). Every
controller's scores are a (runs x tasks) matrix on the tasks that every controller ran, each
task cut to the episodes every controller has there (the first seeds: the same targets), so
that the comparison is on shared targets. The score of an episode is its steps to success,
a failure counted as the budget. The bootstrap resamples runs within each task, seeded (the
same report every time).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from kmfbench.report.loading import Run

REPS = 2000  #: bootstrap replications
SEED = 0


def stratified_bootstrap(arrays: tuple[np.ndarray, ...], func, reps: int = REPS, seed: int = SEED,
                         size: float = 0.95, chunk: int = 100) -> tuple[np.ndarray, np.ndarray]:
    """The percentile interval of ``func(*arrays)`` under the stratified bootstrap of rliable's
    ``StratifiedBootstrap``: the runs (rows) resampled with replacement within each task
    (column), the same draw for every array (paired); seeded by ``seed``. ``func`` takes
    (chunk, runs, tasks) arrays and returns one statistic (or row of them) per replication."""
    n, T = arrays[0].shape
    rng = np.random.default_rng(seed)
    cols = np.arange(T)
    out = []
    for start in range(0, reps, chunk):
        idx = rng.integers(0, n, size=(min(chunk, reps - start), n, T))
        out.append(np.asarray(func(*(a[idx, cols] for a in arrays))).reshape(len(idx), -1))
    stats = np.concatenate(out)
    alpha = 100 * (1 - size) / 2
    return np.percentile(stats, alpha, axis=0), np.percentile(stats, 100 - alpha, axis=0)


def iqm(x: np.ndarray) -> np.ndarray:
    """rliable's ``aggregate_iqm`` (the 25 % trimmed mean of every score) of each (runs, tasks)
    matrix of a batch (B, runs, tasks)."""
    import scipy.stats

    return scipy.stats.trim_mean(x.reshape(len(x), -1), proportiontocut=0.25, axis=1)


def probability_of_improvement(x: np.ndarray, y: np.ndarray) -> np.ndarray | float:
    """rliable's ``metrics.probability_of_improvement`` (the Mann-Whitney U statistic of each task
    over ``n * m``, averaged over the tasks: ties count half), computed for every task at once
    by sorting (``tests/test_aggregate.py`` holds it equal to rliable's); of (runs, tasks)
    matrices a number, of (B, runs, tasks) batches one per matrix."""
    one = x.ndim == 2
    if one:
        x, y = x[None], y[None]
    B, n, T = x.shape
    m = y.shape[1]
    span = float(max(np.abs(x).max(), np.abs(y).max())) * 4 + 4
    off = (np.arange(B)[:, None] * T + np.arange(T)[None, :]) * span  # (B, T): each (matrix, task) apart
    ys = np.sort(y + off[:, None, :], axis=1).transpose(0, 2, 1).ravel()
    xs = (x + off[:, None, :]).ravel()
    base = np.broadcast_to((np.arange(B)[:, None] * T + np.arange(T)[None, :])[:, None, :] * m, x.shape).ravel()
    less = np.searchsorted(ys, xs, "left") - base
    equal = np.searchsorted(ys, xs, "right") - base - less
    p = ((less + 0.5 * equal).reshape(B, n, T).sum(axis=1) / (n * m)).mean(axis=1)
    return float(p[0]) if one else p


def scores(run: Run) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray], list[str]]:
    """Per controller the (runs x tasks) matrices of the steps to success (failures at the
    budget) and of the steps to solve (a failure: ``budget + 1``, never solved within the
    budget), and the tasks' names."""
    res = run.results
    keys = [c for c in run.identity if c != "controller"]
    budget = float(run.study.budget)
    ok = res["success"].astype(bool)
    res = res.assign(score=np.where(ok, res["steps"].astype(float), budget),
                     solve=np.where(ok, res["steps"].astype(float), budget + 1.0),
                     ctrl=res["controller"].astype(str),
                     task=res[keys].astype(str).agg(" | ".join, axis=1) if keys else "all")
    ctrls = list(dict.fromkeys(res["ctrl"]))
    shared: dict[str, list] = {}
    for t, sub in res.groupby("task", sort=False):
        per = [set(sub.loc[sub["ctrl"] == c, "seed"]) for c in ctrls]
        if all(per):
            shared[str(t)] = sorted(set.intersection(*per))
    tasks = list(shared)
    n = min((len(v) for v in shared.values()), default=0)
    steps, solve = {}, {}
    for c in ctrls:
        mine = res[res["ctrl"] == c].set_index(["task", "seed"])
        idx = [(t, shared[t][i]) for i in range(n) for t in tasks]
        steps[c] = mine.loc[idx, "score"].to_numpy(float).reshape(n, len(tasks))
        solve[c] = mine.loc[idx, "solve"].to_numpy(float).reshape(n, len(tasks))
    return steps, solve, tasks


def tables(run: Run) -> tuple[pd.DataFrame, pd.DataFrame, dict, int, int] | None:
    """(IQM table, probability-of-improvement table, profiles, runs, tasks), or None where the
    run has one controller or fewer than two shared targets a task."""
    sc, solve, tasks = scores(run)
    if len(sc) < 2 or not tasks or next(iter(sc.values())).shape[0] < 2:
        return None
    from rliable import metrics  # its metrics need numpy and scipy only

    rows = []
    for c in sc:
        lo, hi = stratified_bootstrap((sc[c],), iqm)
        rows.append({"controller": c, "IQM steps": f"{metrics.aggregate_iqm(sc[c]):.1f}",
                     "[95% CI]": f"[{lo[0]:.1f}, {hi[0]:.1f}]", "median steps": f"{np.median(sc[c]):g}",
                     "episodes": sc[c].size})
    first = next(iter(sc))
    prows = []
    for c in sc:
        if c == first:
            continue
        x, y = -sc[first], -sc[c]
        lo, hi = stratified_bootstrap((x, y), probability_of_improvement)
        prows.append({"controller": first, "over": c,
                      "P(fewer steps)": f"{metrics.probability_of_improvement(x, y):.2f}",
                      "[95% CI]": f"[{lo[0]:.2f}, {hi[0]:.2f}]"})
    budget = run.study.budget
    ks = np.arange(budget + 1)

    def profile(x):  # (B, runs, tasks) steps to solve -> (B, budget + 1): the share solved within k steps
        B = len(x)
        flat = x.astype(np.int64).reshape(B, -1)
        counts = np.bincount((flat + (budget + 2) * np.arange(B)[:, None]).ravel(), minlength=B * (budget + 2))
        return np.cumsum(counts.reshape(B, budget + 2)[:, :budget + 1], axis=1) / flat.shape[1]

    prof = {c: profile(solve[c][None])[0] for c in sc}
    prof_ci = {c: stratified_bootstrap((solve[c],), profile) for c in sc}
    n_runs = next(iter(sc.values())).shape[0]
    return pd.DataFrame(rows), pd.DataFrame(prows), {"k": ks, "profile": prof, "ci": prof_ci}, n_runs, len(tasks)


def between_runs(ca: dict, cb: dict, budget_a: int, budget_b: int) -> list[str]:
    """``kmfbench compare``'s aggregate lines: the cells both runs have (their dicts of cell key ->
    rows), each cut to the targets both ran (the first seeds), A's and B's IQM of the steps to
    success (a failure at its run's budget) with its interval, and the probability that B needs
    fewer steps than A with its interval; none where fewer than two targets are shared a cell."""
    shared = {}
    for key, ra in ca.items():
        rb = cb.get(key)
        if rb is not None:
            seeds = sorted(set(ra["seed"]) & set(rb["seed"]))
            if seeds:
                shared[key] = (ra.set_index("seed"), rb.set_index("seed"), seeds)
    n = min((len(v[2]) for v in shared.values()), default=0)
    if n < 2:
        return []

    def matrix(i: int, budget: int) -> np.ndarray:
        cols = []
        for rows in shared.values():
            r = rows[i].loc[rows[2][:n]]
            cols.append(np.where(r["success"].astype(bool), r["steps"].astype(float), float(budget)))
        return np.stack(cols, axis=1)

    from rliable import metrics

    from kmfbench.report.tables import md

    A, B = matrix(0, budget_a), matrix(1, budget_b)
    rows = []
    for name, m in (("A", A), ("B", B)):
        lo, hi = stratified_bootstrap((m,), iqm)
        rows.append({"run": name, "IQM steps": f"{metrics.aggregate_iqm(m):.1f}",
                     "[95% CI]": f"[{lo[0]:.1f}, {hi[0]:.1f}]", "episodes": m.size})
    lo, hi = stratified_bootstrap((-B, -A), probability_of_improvement)
    p = metrics.probability_of_improvement(-B, -A)
    return ["## Aggregate", "",
            f"By rliable's metrics over the {len(shared)} shared cells, {n} shared targets each (the first seeds): "
            "the interquartile mean of the steps to success (a failure counted as its run's budget) with a stratified "
            f"bootstrap 95 % interval ({REPS} replications, paired: the same draw for A and B).", "",
            md(pd.DataFrame(rows)), "",
            "Probability that B needs fewer steps than A on a target of a shared cell drawn at random (ties count "
            f"half): {p:.2f} [{lo[0]:.2f}, {hi[0]:.2f}]; above 0.5, B is faster or succeeds more.", ""]


def section(run: Run, path: Path) -> list[str]:
    """The report's lines (and the figure at ``path``)."""
    found = tables(run)
    if found is None:
        return []
    iqm, poi, profiles, n_runs, n_tasks = found
    figure(profiles, path)
    from kmfbench.report.tables import md

    first = poi["controller"].iloc[0]
    return [
        "## Aggregate statistics", "",
        f"By rliable (Agarwal et al., NeurIPS 2021), over the {n_tasks} {'cell' if n_tasks == 1 else 'cells'} that "
        f"every controller ran (a cell without its controller), {n_runs} shared targets each (the first seeds where "
        "a controller ran fewer): "
        "the steps to success, a failure counted as the budget. **IQM**: the interquartile mean of those "
        f"steps with a stratified bootstrap 95 % interval ({REPS} replications, runs resampled within each cell).",
        "", md(iqm), "",
        f"**Probability of improvement**: the chance that {first} needs fewer steps than the other controller "
        "on a target of a cell drawn at random (ties count half; Mann-Whitney per cell, averaged over the "
        f"cells), with its stratified bootstrap 95 % interval; above 0.5: {first} "
        "is faster or succeeds more.", "", md(poi), "",
        f"![performance profiles]({path.name})", "",
        "Performance profiles: the share of the shared targets solved within k steps, per controller, with a "
        f"bootstrap 95 % band. From `results.csv`. Regenerate: `kmfbench report {run.dir}`.", ""]


def figure(profiles: dict, path: Path) -> None:
    """The performance profiles, one line per controller with its 95 % band."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from kmfbench.report.figures import write_png

    n = len(profiles["profile"])
    cols = 1 if n <= 12 else 2  # the legend beside the axes, never over the lines
    fig, ax = plt.subplots(figsize=(6.4 + 2.2 * cols, max(4.0, 0.19 * n / cols + 0.8)), layout="constrained")
    ax.set_prop_cycle(color=plt.get_cmap("tab10" if n <= 10 else "tab20").colors)
    for c, y in profiles["profile"].items():
        lo, hi = profiles["ci"][c]
        line, = ax.plot(profiles["k"], y, label=c)
        ax.fill_between(profiles["k"], lo, hi, color=line.get_color(), alpha=0.2, linewidth=0)
    ax.set_xlabel("steps k")
    ax.set_ylabel("share of episodes solved within k steps")
    ax.set_ylim(0, 1.02)
    ax.grid(alpha=0.3)
    fig.legend(fontsize="small", loc="outside right upper", ncol=cols)
    write_png(fig, path, 100)
    plt.close(fig)

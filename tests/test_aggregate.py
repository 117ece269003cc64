"""The report's aggregate statistics (kmfbench.report.aggregate) against rliable's metrics and an
independent bootstrap."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.stats
from rliable import metrics

from kmfbench.report import aggregate


def test_the_iqm_and_the_probability_of_improvement_are_rliables():
    rng = np.random.default_rng(0)
    x = rng.integers(3, 40, size=(25, 6)).astype(float)  # steps: many ties
    y = rng.integers(3, 40, size=(25, 6)).astype(float)
    assert aggregate.iqm(x[None])[0] == pytest.approx(metrics.aggregate_iqm(x), abs=1e-12)
    assert aggregate.probability_of_improvement(x, y) == pytest.approx(metrics.probability_of_improvement(x, y),
                                                                         abs=1e-12)
    assert aggregate.probability_of_improvement(x, x) == pytest.approx(0.5)
    xb, yb = rng.integers(3, 40, size=(2, 4, 25, 6)).astype(float)  # a batch of 4 pairs of matrices
    assert aggregate.probability_of_improvement(xb, yb) == pytest.approx(
        [metrics.probability_of_improvement(a, b) for a, b in zip(xb, yb)], abs=1e-12)


def test_the_stratified_bootstrap_resamples_within_each_task_and_matches_scipy_on_one():
    # one task: the percentile interval of the mean, as scipy's bootstrap gives it
    x = np.random.default_rng(1).normal(10.0, 2.0, size=(60, 1))
    lo, hi = aggregate.stratified_bootstrap((x,), lambda a: a.mean(axis=(1, 2)))
    ref = scipy.stats.bootstrap((x[:, 0],), np.mean, method="percentile", n_resamples=20000,
                                random_state=np.random.default_rng(2)).confidence_interval
    assert lo[0] == pytest.approx(ref.low, abs=0.08) and hi[0] == pytest.approx(ref.high, abs=0.08)
    # tasks constant within themselves: resampled within each, the mean never moves
    const = np.tile(np.array([[1.0, 5.0, 20.0]]), (30, 1))
    lo, hi = aggregate.stratified_bootstrap((const,), lambda a: a.mean(axis=(1, 2)))
    assert lo[0] == hi[0] == pytest.approx(26.0 / 3)
    # the same seed, the same interval
    again = aggregate.stratified_bootstrap((x,), lambda a: a.mean(axis=(1, 2)))
    assert again[0][0] == aggregate.stratified_bootstrap((x,), lambda a: a.mean(axis=(1, 2)))[0][0]


def test_a_report_gives_the_iqm_the_probability_of_improvement_and_the_profiles():
    """On the committed paper-dof-sweep report: the section is there, and the profile is the share
    of each controller's shared targets solved within k steps, counted from results.csv."""
    from pathlib import Path

    from kmfbench.report.loading import load_run

    folder = Path(__file__).resolve().parents[1] / "reports" / "paper-dof-sweep"
    run = load_run(folder)
    iqm, poi, profiles, runs, tasks = aggregate.tables(run)
    assert (runs, tasks) == (20, 8)  # 20 targets in each of the 8 cells (2 to 9 joints) every controller ran
    text = (folder / "report.md").read_text()
    assert "## Aggregate statistics" in text and (folder / "performance_profiles.png").exists()
    for _, row in iqm.iterrows():
        assert f"| {row['controller']}" in text and row["[95% CI]"] in text
    first = iqm["controller"].iloc[0]
    assert list(poi["over"]) == [c for c in iqm["controller"] if c != first]
    res = run.results
    for c in ("kmf", "broyden"):
        mine = res[res["controller"] == c]
        for k in (5, 10, 20):
            solved = (mine["success"].astype(bool) & (mine["steps"] <= k)).mean()
            assert profiles["profile"][c][k] == pytest.approx(solved)
        assert np.all(np.diff(profiles["profile"][c]) >= 0)


def test_compare_gives_the_aggregate_of_the_shared_cells(tmp_path):
    """A run against itself: the same IQM and a probability of 0.5; against a copy whose successes
    take one step fewer: B faster, a probability above 0.5 with an interval above 0.5."""
    import shutil
    from pathlib import Path

    import pandas as pd

    from kmfbench.report.compare import compare

    src = Path(__file__).resolve().parents[1] / "reports" / "paper-dof-sweep"
    runs = {}
    for name in ("a", "b"):
        d = tmp_path / name
        d.mkdir()
        for f in ("results.csv", "study.yaml", "meta.json"):
            shutil.copy(src / f, d / f)
        runs[name] = d
    same = compare(runs["a"], runs["b"])
    assert "## Aggregate" in same and "over the 56 shared cells, 20 shared targets each" in same
    assert "0.50 [0.50, 0.50]" in same
    r = pd.read_csv(runs["b"] / "results.csv")
    r.loc[r["success"].astype(bool) & (r["steps"] > 1), "steps"] -= 1
    r.to_csv(runs["b"] / "results.csv", index=False)
    faster = compare(runs["a"], runs["b"])
    line = next(x for x in faster.splitlines() if x.startswith("Probability that B needs fewer steps"))
    p, lo = float(line.split(": ")[1].split()[0]), float(line.split("[")[1].split(",")[0])
    assert p > 0.5 and lo > 0.5

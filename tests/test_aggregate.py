"""The report's aggregate statistics (kmfbench.report.aggregate) against rliable's metrics and an
independent bootstrap."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.stats
import yaml
from rliable import metrics

from kmfbench.report import aggregate

from .clirun import cli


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
    lo, hi = aggregate.stratified_bootstrap((x,), lambda a: a.mean(axis=(1, 2)), batched=True)
    ref = scipy.stats.bootstrap((x[:, 0],), np.mean, method="percentile", n_resamples=20000,
                                random_state=np.random.default_rng(2)).confidence_interval
    assert lo[0] == pytest.approx(ref.low, abs=0.08) and hi[0] == pytest.approx(ref.high, abs=0.08)
    # tasks constant within themselves: resampled within each, the mean never moves
    const = np.tile(np.array([[1.0, 5.0, 20.0]]), (30, 1))
    lo, hi = aggregate.stratified_bootstrap((const,), lambda a: a.mean(axis=(1, 2)), batched=True)
    assert lo[0] == hi[0] == pytest.approx(26.0 / 3)
    # the same seed, the same interval
    again = aggregate.stratified_bootstrap((x,), lambda a: a.mean(axis=(1, 2)), batched=True)
    assert again[0][0] == aggregate.stratified_bootstrap((x,), lambda a: a.mean(axis=(1, 2)), batched=True)[0][0]


def test_a_report_gives_the_iqm_the_probability_of_improvement_and_the_profiles(tmp_path):
    study = tmp_path / "s.yaml"
    study.write_text(yaml.safe_dump({
        "name": "agg", "robots": ["kmf9"], "budget": 40, "sigma": 0.03,
        "controllers": [{"name": "kmf"}, {"name": "oracle-servo"}],
        "tasks": [{"name": "reach", "targets": {"random": {"count": 4}}}],
        "sweep": {"arrangement": {"path": "tasks[0].chain_fractions", "values": {"ee": [1.0], "2": [0.5, 1.0]}}}}))
    code, _, err = cli("run", study, "--out", tmp_path / "out")
    assert code == 0, err
    text = (tmp_path / "out" / "report.md").read_text()
    assert "## Aggregate statistics" in text and "over the 2 cells that every controller ran" in text
    assert (tmp_path / "out" / "performance_profiles.png").exists()
    from kmfbench.report.loading import load_run

    iqm, poi, profiles, runs, tasks = aggregate.tables(load_run(tmp_path / "out"))
    assert (runs, tasks) == (4, 2)
    assert list(iqm["controller"]) == ["kmf", "oracle-servo"] and list(poi["over"]) == ["oracle-servo"]
    prof = profiles["profile"]["oracle-servo"]
    assert prof[0] == 0 and np.all(np.diff(prof) >= 0) and prof[-1] <= 1
    res = load_run(tmp_path / "out").results
    mine = res[res["controller"] == "kmf"]
    k = 20
    assert profiles["profile"]["kmf"][k] == pytest.approx((mine["success"].astype(bool) & (mine["steps"] <= k)).mean())
    code, _, err = cli("report", tmp_path / "out")
    assert code == 0 and (tmp_path / "out" / "report.md").read_text() == text  # the same bytes again

"""Shards: a cell's episodes in batches of any size give the same rows; traces by policy."""

import shutil
import textwrap

import numpy as np
import pandas as pd
import pytest
import torch
from typer.testing import CliRunner

from kmfbench import episode
from kmfbench.cli import app
from kmfbench.report.loading import found, read_text
from kmfbench.studies import cells as cells_mod
from kmfbench.studies.plan import plan
from kmfbench.studies.run import execute

runner = CliRunner()

STUDY = textwrap.dedent("""\
    name: shards
    seed: 3
    robots: [kmf9]
    controllers: [{name: kmf}, {name: broyden}]
    tasks:
      - name: arch
        control_points: [link_3, link_6, link_9]
        targets: {random: {count: 9, low: -0.7, high: 0.7}}
      - name: fixed
        targets: {config: [0, 0, 0, 0, 0, 0, 0.3, 0.4, -0.2]}
    seeds: [4, 1, 3]
    budget: 40
    """)


def run(tmp_path, name, extra="", command=False):
    """The study's files, run by ``execute`` (what ``kmfbench run`` runs before it writes the
    report), or by the command itself."""
    study = tmp_path / f"{name}.yaml"
    study.write_text(STUDY + extra)
    out = tmp_path / name
    if command:
        res = runner.invoke(app, ["run", str(study), "--out", str(out)])
        assert res.exit_code == 0, res.stderr
    else:
        assert execute(plan(study), out)["failed"] == []
    return out


def rows(out, name="results.csv"):
    return pd.read_csv(out / name)


@pytest.fixture(scope="module")
def whole(tmp_path_factory):
    return run(tmp_path_factory.mktemp("whole"), "whole")


@pytest.fixture(scope="module")
def sharded(tmp_path_factory):
    """The study's runs in shards of 2 and of 7 episodes (a cell of 9 episodes in 5 and in
    2 shards, one of 3 in 2 and in 1), each run once for the tests that read them."""
    d = tmp_path_factory.mktemp("sharded")
    done = {}

    def get(size):
        if size not in done:
            done[size] = run(d, f"size{size}", f"shard_size: {size}\n")
        return done[size]

    return get


@pytest.mark.parametrize("size", [2, pytest.param(7, marks=pytest.mark.slow)])  # the fast loop: one size
def test_any_shard_size_gives_the_same_rows(whole, sharded, size):
    out = sharded(size)
    pd.testing.assert_frame_equal(rows(out), rows(whole))
    for name in ("steps.csv", "joints.csv"):
        assert read_text(out, name) == read_text(whole, name), name
    # fixed seeds keep the study's order [4, 1, 3], not a sorted one
    assert list(rows(out).query("task == 'fixed'")["seed"][:3]) == [4, 1, 3]


@pytest.mark.slow  # two spawned interpreters; the same rows from other shards, quicker: the tests above
def test_a_pool_of_worker_processes_gives_the_same_files(whole, tmp_path):
    study = tmp_path / "pool.yaml"
    study.write_text(STUDY + "shard_size: 4\n")
    out = tmp_path / "pool"
    res = runner.invoke(app, ["run", str(study), "--out", str(out), "--executor", "processes", "--workers", "2"])
    assert res.exit_code == 0, res.stderr
    pd.testing.assert_frame_equal(rows(out), rows(whole))
    for name in ("steps.csv", "joints.csv"):
        assert read_text(out, name) == read_text(whole, name), name


def test_a_resumed_sharded_run_gives_the_same_rows(whole, sharded, tmp_path):
    out = tmp_path / "cut"
    shutil.copytree(sharded(2), out)
    text = (out / "results.csv").read_text().splitlines(keepends=True)
    # as a kill would leave it: the last shards gone, one shard half written, a line cut short
    (out / "results.csv").write_text("".join(text[:8]) + text[8][:10])
    res = runner.invoke(app, ["run", str(sharded(2).parent / "size2.yaml"), "--out", str(out), "--resume"])
    assert res.exit_code == 0, res.stderr
    pd.testing.assert_frame_equal(rows(out), rows(whole))
    assert read_text(out, "steps.csv") == read_text(whole, "steps.csv")


@pytest.mark.slow  # two more runs; the histogram's quartiles, quicker: test_histogram_quantiles_of_known_values
def test_summary_traces_keep_quartiles_and_a_few_episodes(whole, tmp_path):
    a = run(tmp_path, "summary2", "traces: summary\nshard_size: 2\n")
    b = run(tmp_path, "summary9", "traces: summary\n")
    assert read_text(a, "steps_summary.csv") == read_text(b, "steps_summary.csv")
    pd.testing.assert_frame_equal(rows(a), rows(whole))
    steps = pd.read_csv(found(a, "steps.csv"))
    assert steps.groupby("cell")["seed"].nunique().max() == cells_mod.TRACED_EPISODES
    full = pd.read_csv(found(whole, "steps.csv"))
    kept = full.merge(steps[["cell", "seed"]].drop_duplicates())
    pd.testing.assert_frame_equal(steps.reset_index(drop=True), kept.reset_index(drop=True))
    # the quartiles agree with those of the full traces (distance carried forward) to a bin
    summ = pd.read_csv(found(a, "steps_summary.csv"))
    res = pd.read_csv(whole / "results.csv")
    cell = int(res["cell"].iloc[0])
    last = full[full["cell"] == cell].pivot_table(index=["seed", "step"], columns="point", values="dist")
    piv = last["link_9"].unstack("step").reindex(columns=range(41)).ffill(axis=1).to_numpy()
    ours = summ[(summ["cell"] == cell) & (summ["point"] == "link_9")].sort_values("step")
    for col, q in (("dist_q25", 25), ("dist_median", 50), ("dist_q75", 75)):
        exact = np.percentile(piv, q, axis=0, method="inverted_cdf")
        low = exact < 10.0 ** cells_mod.HIST_LOW  # below the lowest bin (an exact arrival): that bin's value
        assert np.allclose(ours[col].to_numpy()[~low], exact[~low], rtol=0.025), col
        assert (ours[col].to_numpy()[low] <= 10.0 ** cells_mod.HIST_LOW).all(), col
    per_cell = res.groupby("cell").size()
    assert (summ["episodes"].to_numpy() == per_cell.loc[summ["cell"]].to_numpy()).all()


def test_no_traces(tmp_path, whole):
    out = run(tmp_path, "none", "traces: none\n", command=True)
    assert found(out, "steps.csv") is None and found(out, "steps_summary.csv") is None
    pd.testing.assert_frame_equal(rows(out), rows(whole))
    assert (out / "report.md").exists()


def test_histogram_quantiles_of_known_values():
    d = torch.tensor([1e-3, 2e-3, 5e-3, 1e-2], dtype=torch.float64)
    res = episode.Result(success=None, steps=torch.zeros(4, dtype=torch.long), phase_steps=None,
                         final_dist=None, final_pos_mm=None, final_rot_deg=None,
                         trace_dist=d.view(4, 1, 1), trace_pos_mm=None, trace_rot_deg=None, trace_phase=None,
                         trace_q=None)
    counts = cells_mod.distance_histogram(res)
    assert counts.sum() == 4
    q = cells_mod.histogram_quantiles(counts)[0, 0]
    assert np.allclose(q, [1e-3, 2e-3, 5e-3], rtol=0.012)


def test_a_cuda_device_where_there_is_none_is_one_line_and_exit_2(tmp_path):
    if torch.cuda.is_available():
        pytest.skip("this machine has CUDA")
    study = tmp_path / "s.yaml"
    study.write_text(STUDY)
    for args in (["--device", "cuda"], ["--device", "gpu"]):
        res = runner.invoke(app, ["run", str(study), "--out", str(tmp_path / "out"), *args])
        assert res.exit_code == 2 and len(res.stderr.strip().splitlines()) == 1, res.stderr
        assert "--device" in res.stderr and "Traceback" not in res.stderr
    study.write_text(STUDY + "device: cuda:1\n")
    res = runner.invoke(app, ["validate", str(study)])
    assert res.exit_code == 2 and "device" in res.stderr and len(res.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "out").exists()


def test_meta_records_the_device(whole):
    import json

    meta = json.loads((whole / "meta.json").read_text())
    assert meta["device"]["device"] == ("cuda" if torch.cuda.is_available() else "cpu")
    assert meta["device"]["dtype"] == "float64" and meta["device"]["name"]


@pytest.mark.skipif(not torch.cuda.is_available(), reason="needs CUDA")
def test_cpu_and_cuda_give_the_same_episodes(whole, tmp_path):
    study = tmp_path / "gpu.yaml"
    study.write_text(STUDY + "device: cuda\nshard_size: 4\n")
    res = runner.invoke(app, ["run", str(study), "--out", str(tmp_path / "gpu")])
    assert res.exit_code == 0, res.stderr
    a, b = rows(tmp_path / "gpu"), rows(whole)
    assert (a["steps"] == b["steps"]).all() and (a["success"] == b["success"]).all()
    assert np.allclose(a["final_dist"], b["final_dist"], atol=1e-9, rtol=0)


def test_auto_traces_are_full_up_to_the_stated_episodes_per_cell_then_summary(tmp_path):
    """traces: auto (the default): a cell of FULL_TRACES_UP_TO episodes keeps full traces, one
    of one more the summary; a study that names its traces keeps them."""
    from kmfbench import contract

    n = contract.FULL_TRACES_UP_TO
    study = tmp_path / "t.yaml"
    body = ("name: t\nrobots: [planar2]\ncontrollers: [{name: broyden}, {name: broyden, label: b2, episodes: 5}]\n"
            "tasks:\n  - name: r\n    targets: {random: {count: COUNT}}\n")
    for count, traces in ((n, ["full", "full"]), (n + 1, ["summary", "full"])):
        study.write_text(body.replace("COUNT", str(count)))
        assert [c.traces for c in plan(study).cells] == traces
    study.write_text(body.replace("COUNT", str(n + 1)) + "traces: full\n")
    assert [c.traces for c in plan(study).cells] == ["full", "full"]


def test_auto_executor_takes_the_pool_only_where_it_pays(monkeypatch):
    from kmfbench import contract
    from kmfbench.studies import run as running

    monkeypatch.setattr(running.os, "sched_getaffinity", lambda pid: {0, 1}, raising=False)
    assert running.auto_executor(2, contract.POOL_FROM) == "processes"
    assert running.auto_executor(1, 10 * contract.POOL_FROM) == "local"  # one shard: one core works
    assert running.auto_executor(5, contract.POOL_FROM - 1) == "local"  # the pool's start costs more
    monkeypatch.setattr(running.os, "sched_getaffinity", lambda pid: {0}, raising=False)
    assert running.auto_executor(5, 10 * contract.POOL_FROM) == "local"

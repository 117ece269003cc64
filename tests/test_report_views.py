"""The pose figure, figures that scale, `kmfbench compare` and `kmfbench index`."""

import json
import shutil
import textwrap

import numpy as np
import pandas as pd
import pytest
import yaml

from kmfbench import contract, report
from kmfbench.report import compare as comparing
from kmfbench.report import poses as posing
from kmfbench.report.loading import load_run
from kmfbench.report.statistics import episode_stats, success_text
from kmfbench.report.tables import _format, cell_table
from kmfbench.studies.schema import Study

from .clirun import cli

PAIR = textwrap.dedent("""\
    name: pair
    description: How kmf fares on planar2 before and after a change of step. A second sentence.
    seed: 2
    robots: [planar2]
    controllers:
      - {name: kmf}
    tasks:
      - name: random
        targets: {random: {count: 20, low: -1, high: 1}}
      - name: reach
        targets: {config: [0.9, -0.7]}
    seeds: 4
    budget: 40
    """)


@pytest.fixture(scope="module")
def pair(tmp_path_factory):
    """Two real runs of kmf: the default largest increment, and 0.02 rad per step (far slower)."""
    d = tmp_path_factory.mktemp("pair")
    (d / "a.yaml").write_text(PAIR)
    (d / "b.yaml").write_text(PAIR.replace("{name: kmf}", "{name: kmf, params: {max_action: 0.02}}"))
    for name in ("a", "b"):
        code, _, err = cli("run", d / f"{name}.yaml", "--out", d / "reports" / name)
        assert code == 0, err
    return d / "reports" / "a", d / "reports" / "b"


FIGURES = (contract.FIGURE_DISTANCE, contract.FIGURE_SUCCESS_BUDGET, contract.FIGURE_JOINTS, contract.FIGURE_POSES)


def test_figures_exist_are_small_and_come_back_from_the_files_alone(pair, tmp_path):
    a, _ = pair
    d = tmp_path / "copy"
    shutil.copytree(a, d)
    sizes = {}
    for name in FIGURES:
        assert (d / name).exists(), name
        sizes[name] = (d / name).stat().st_size
        assert 5_000 < sizes[name] <= contract.MAX_FIGURE_BYTES, name
        (d / name).unlink()
    text_before = (d / contract.REPORT).read_text().replace(str(a), str(d))
    code, _, err = cli("report", d)
    assert code == 0, err
    for name in FIGURES:
        assert (d / name).exists(), name
        assert abs((d / name).stat().st_size - sizes[name]) <= 0.05 * sizes[name], name
    text = (d / contract.REPORT).read_text()
    assert text == text_before
    # every figure has a caption that says what it shows and how to regenerate it
    for name in FIGURES:
        caption = text.split(f"]({name})", 1)[1].split("\n\n", 2)[1]
        assert f"Regenerate: `kmfbench report {d}`" in caption and len(caption) > 150, name


def test_the_pose_figure_shows_a_success_and_a_failure_by_the_stated_rule(pair):
    a, _ = pair
    run = load_run(a)
    cells = cell_table(run)
    shown = posing.poses(run, cells)
    r = run.results
    # one cell per task (two tasks), and in each its first success and first failure held in joints.csv
    assert sorted({p.cell for p in shown}) == sorted(r["cell"].unique().tolist())
    for p in shown:
        rc = r[(r["cell"] == p.cell) & (r["success"] == p.success)]
        assert p.seed == rc["seed"].iloc[0]
        # the start is the robot's home; the end is the FK of the joints that joints.csv ends on
        assert np.allclose(p.start[-1], [0.55, 0, 0], atol=1e-6)
        J = run.joints[(run.joints["cell"] == p.cell) & (run.joints["seed"] == p.seed)]
        q = J[J["step"] == J["step"].max()]["value"].to_numpy()
        ee = [0.30 * np.cos(q[0]) + 0.25 * np.cos(q[0] + q[1]), 0.30 * np.sin(q[0]) + 0.25 * np.sin(q[0] + q[1])]
        assert np.allclose(p.points_end[-1][:2], ee, atol=1e-6)
        # a success ends within sigma of its target: 0.03 DQdist is at most 60 mm
        gap = np.linalg.norm(p.points_end[-1] - p.targets[-1][:3, 3])
        assert (gap < 0.06) if p.success else (p.final_dist > 0.03)
    reach = [p for p in shown if r.loc[r["cell"] == p.cell, "task"].iloc[0] == "reach"]
    target = [0.30 * np.cos(0.9) + 0.25 * np.cos(0.2), 0.30 * np.sin(0.9) + 0.25 * np.sin(0.2), 0]
    assert reach and np.allclose(reach[0].targets[-1][:3, 3], target, atol=1e-6)  # poses.csv: 6 digits


def test_the_pose_figure_draws_a_run_whose_controller_parameters_or_robot_this_code_lacks(pair, tmp_path):
    a, _ = pair
    d = tmp_path / "old"
    shutil.copytree(a, d)
    study = yaml.safe_load((d / contract.STUDY).read_text())
    study["controllers"][0]["params"]["a_parameter_of_another_version"] = 1
    (d / contract.STUDY).write_text(yaml.safe_dump(study))
    (d / contract.FIGURE_POSES).unlink()
    text = report.write_report(d).read_text()
    assert (d / contract.FIGURE_POSES).exists() and "No pose figure" not in text
    # the figure is drawn from poses.csv: a robot that is not at hand here does not matter
    study["robots"] = ["no-such-robot"]
    (d / contract.STUDY).write_text(yaml.safe_dump(study))
    (d / contract.FIGURE_POSES).unlink()
    text = report.write_report(d).read_text()
    assert (d / contract.FIGURE_POSES).exists() and "No pose figure" not in text
    # a folder without it (a run of an earlier version) says so
    (d / (contract.POSES + contract.PACKED)).unlink()
    (d / contract.FIGURE_POSES).unlink()
    text = report.write_report(d).read_text()
    assert not (d / contract.FIGURE_POSES).exists() and f"No pose figure: no {contract.POSES}" in text


def synthetic_run(d, episodes=10_000):
    """A run of 32 cells and ``episodes`` episodes with summary traces and a sigma sweep:
    2 robots x 4 controllers x 4 sigmas x 1 arrangement (8 panels of 4 lines)."""
    rng = np.random.default_rng(0)
    cells = [(ro, c, s, ar) for ro in ("kmf9", "panda") for c in ("kmf", "broyden", "oracle", "servo")
             for s in (0.03, 0.01, 0.003, 0.001) for ar in ("ee",)]
    per = episodes // len(cells)
    rows, summary = [], []
    for i, (ro, c, s, ar) in enumerate(cells):
        steps = rng.integers(3, 151, per)
        success = rng.random(per) < 0.9 - 40 * s
        rows.append(pd.DataFrame({
            "study": "big", "cell": i, "robot": ro, "controller": c, "arrangement": ar,
            "control_points": "link_9" if ar == "ee" else "link_3 link_6 link_9", "dof": 9, "task": "t",
            "seed": np.arange(per), "success": success, "steps": np.where(success, steps, 150),
            "final_dist": rng.random(per) * 0.1, "pos_err_mm": rng.random(per) * 50,
            "rot_err_deg": rng.random(per), "explore_steps": 2, "sigma": s}))
        med = 0.5 * np.exp(-np.arange(151) / (10 + 5 * i % 7))
        summary.append(pd.DataFrame({"cell": i, "step": np.arange(151), "point": "link_9", "episodes": per,
                                     "dist_q25": med / 2, "dist_median": med, "dist_q75": med * 2}))
    pd.concat(rows).to_csv(d / contract.RESULTS, index=False)
    pd.concat(summary).to_csv(d / contract.STEPS_SUMMARY, index=False)
    study = {"name": "big", "description": "Many cells. Many episodes.", "budget": 150, "sigma": 0.03,
             "robots": ["kmf9"],
             "controllers": [{"name": c} for c in ("kmf", "broyden", "oracle", "servo")],
             "tasks": [{"name": "t", "targets": {"config": [0.1] * 9}}],
             "sweep": {"sigma": {"path": "sigma", "values": [0.03, 0.01, 0.003, 0.001]},
                       "arrangement": {"path": "tasks[0].chain_fractions", "values": {"ee": [1.0]}}}}
    (d / contract.STUDY).write_text(yaml.safe_dump(study))
    return d


@pytest.mark.slow  # the cap on one figure, quicker: test_a_figure_that_would_be_too_large_is_drawn_smaller
def test_figures_of_10000_episodes_in_32_cells_stay_under_the_cap(tmp_path):
    d = synthetic_run(tmp_path)
    text = report.write_report(d).read_text()
    for name in (contract.FIGURE_DISTANCE, contract.FIGURE_SUCCESS_BUDGET, contract.FIGURE_SUCCESS_SIGMA):
        assert (d / name).exists(), name
        assert (d / name).stat().st_size <= contract.MAX_FIGURE_BYTES, (name, (d / name).stat().st_size)
        assert f"]({name})" in text
    assert "sigma" in text.split(f"]({contract.FIGURE_SUCCESS_SIGMA})")[1].split("\n\n")[1]
    assert not (d / contract.FIGURE_POSES).exists()  # no joints.csv: no poses


def test_a_figure_that_would_be_too_large_is_drawn_smaller(tmp_path):
    from kmfbench.report.figures import plt, save

    fig, ax = plt.subplots(figsize=(12, 12))
    ax.imshow(np.random.default_rng(0).random((1000, 1000, 3)), interpolation="nearest")  # incompressible
    save(fig, tmp_path / "big.png")
    assert 100_000 < (tmp_path / "big.png").stat().st_size <= contract.MAX_FIGURE_BYTES


def table_rows(text):
    """The rows of the first table in ``text``."""
    lines, seen = [], False
    for ln in text.splitlines():
        if ln.startswith("|"):
            lines.append(ln)
            seen = True
        elif seen:
            break
    header = [c.strip() for c in lines[0].strip("|").split("|")]
    return [dict(zip(header, (c.strip() for c in ln.strip("|").split("|")))) for ln in lines[2:]]


def test_compare_two_real_runs(pair, tmp_path):
    a, b = pair
    code, out, err = cli("compare", a, b, "--out", tmp_path / "cmp.md")
    assert code == 0, err
    assert (tmp_path / "cmp.md").read_text() == out
    assert "`controllers[0].params.max_action`: 0.2 -> 0.02" in out
    rows = {r["task"]: r for r in table_rows(out)}
    assert set(rows) == {"random", "reach"}
    ra, rb = load_run(a).results, load_run(b).results
    for task, row in rows.items():
        sa, sb = ra.loc[ra["task"] == task, "steps"], rb.loc[rb["task"] == task, "steps"]
        assert row["steps median A"] == f"{sa.median():.1f}" and row["steps median B"] == f"{sb.median():.1f}"
        assert row["n A / B"] == f"{len(sa)} / {len(sb)}"
    # at most 0.02 rad per joint and step is far slower: more steps on both tasks
    assert rows["reach"]["verdict"] == "worse" and rows["random"]["verdict"] == "worse"
    # a run against itself: no change, intervals about zero
    code, out, _ = cli("compare", a, a)
    assert code == 0
    assert {r["verdict"] for r in table_rows(out)} == {"no evidence of a change"}
    assert all(r["B - A, steps [95% CI]"].startswith("+0.0 [") for r in table_rows(out))
    # the other way round the verdict turns
    code, out, _ = cli("compare", b, a)
    assert {r["verdict"] for r in table_rows(out)} == {"better"}


def test_verdict_rule():
    v = comparing.verdict
    assert v((0.1, 0.3), (5, 9)) == "better"  # success up beats steps up
    assert v((-0.1, 0.2), (-9, -1)) == "better"
    assert v((-0.1, 0.2), (-9, 1)) == "no evidence of a change"
    assert v((-0.1, 0.2), (0, 0)) == "no evidence of a change"
    assert v((-0.3, -0.1), (-9, -1)) == "worse"
    assert v((-0.1, 0.2), (1, 9)) == "worse"


def test_bootstrap_is_seeded_and_covers_a_known_shift():
    rng = np.random.default_rng(1)
    x = rng.integers(0, 100, 400).astype(float)
    lo, hi = comparing.bootstrap_median_diff(x, x + 10)
    assert lo <= 10 <= hi and hi - lo < 20
    assert comparing.bootstrap_median_diff(x, x + 10) == (lo, hi)


def test_compare_leaves_out_the_cells_one_run_lacks_and_refuses_runs_that_share_none(pair, tmp_path):
    a, _ = pair
    other = tmp_path / "other"
    shutil.copytree(a, other)
    r = pd.read_csv(other / contract.RESULTS)
    r.loc[r["task"] == "reach", "task"] = "reach-far"
    r.to_csv(other / contract.RESULTS, index=False)
    code, out, err = cli("compare", a, other)
    assert code == 0, err
    assert [row["task"] for row in table_rows(out)] == ["random"]  # the shared cells only
    assert "cells only in A, left out: " in out and "task reach" in out and "only in B" in out
    r["task"] = "elsewhere"
    r.to_csv(other / contract.RESULTS, index=False)
    code, out, err = cli("compare", a, other)
    assert code == 2 and out == ""
    line, = err.strip().splitlines()
    assert "do not match" in line and "task random" in line and str(a / contract.RESULTS) in line
    assert "Traceback" not in err
    r["dof_extra"] = 1
    r.drop(columns=["dof"]).to_csv(other / contract.RESULTS, index=False)
    code, _, err = cli("compare", a, other)
    assert code == 2 and "column dof" in err and len(err.strip().splitlines()) == 1
    code, _, err = cli("compare", a, tmp_path / "nothing")
    assert code == 2 and "results.csv" in err and len(err.strip().splitlines()) == 1


def test_mcnemar_is_the_exact_binomial_test_of_the_discordant_pairs():
    # 1 target reached by A alone, 9 by B alone: 2 (C(10, 0) + C(10, 1)) / 2^10 = 22 / 1024
    assert comparing.mcnemar(1, 9) == pytest.approx(22 / 1024, abs=1e-15)
    assert comparing.mcnemar(9, 1) == comparing.mcnemar(1, 9)
    assert comparing.mcnemar(0, 0) == 1.0 and comparing.mcnemar(5, 5) == 1.0


def test_pairing_sees_a_shift_that_independent_samples_hide():
    """Each target's steps in B are A's plus 2: paired, the interval of the median difference
    is [2, 2]; the targets themselves spread from 5 to 145, so that two independent samples
    of 40 cannot tell a shift of 2 from nothing."""
    rng = np.random.default_rng(3)
    ta = rng.integers(5, 146, 40).astype(float)
    tb = ta + 2
    ok = np.ones(40)
    s_ci, t_ci = comparing.paired_bootstrap(ok, ok, ta, tb)
    assert s_ci == (0.0, 0.0) and t_ci == (2.0, 2.0)
    lo, hi = comparing.bootstrap_median_diff(ta, tb)
    assert lo < 0 < hi


def test_index_has_one_line_per_study_folder(pair, tmp_path):
    a, b = pair
    reports = tmp_path / "reports"
    for d in (a, b):
        shutil.copytree(d, reports / d.name)
    (reports / "notes").mkdir()  # not a study folder
    code, out, err = cli("index", reports)
    assert code == 0, err
    text = (reports / contract.INDEX).read_text()
    rows = table_rows(text)
    assert [r["study"] for r in rows] == ["[a](a/report.md)", "[b](b/report.md)"]
    for r, d in zip(rows, (a, b)):
        meta = load_run(d).meta
        assert r["what it asks"] == "How kmf fares on planar2 before and after a change of step."
        assert r["finished"] == meta["end"] and meta["git_commit"][:10] in r["commit"]
        assert f'src="{d.name}/{contract.FIGURE_DISTANCE}"' in r["main figure"]
        res = load_run(d).results
        assert r["headline"].startswith(f"model-free: kmf: {success_text(res['success'].sum(), len(res))} [")
        assert "reference" not in r["headline"]  # no controller of these was handed the model
    before = text
    (reports / contract.INDEX).unlink()
    assert cli("index", reports)[0] == 0 and (reports / contract.INDEX).read_text() == before
    code, _, err = cli("index", tmp_path / "empty-nothing")
    assert code == 2 and len(err.strip().splitlines()) == 1


def test_the_success_radius_lines_follow_a_sigma_sweep():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from kmfbench.report.figures import _sigma_lines
    from kmfbench.report.loading import Run

    def run(**kw):
        study = Study(name="s", robots=["kmf9"], controllers=[{"name": "kmf"}],
                     tasks=[{"name": "t", "targets": {"config": [0.1] * 9}}], **kw)
        return Run(None, pd.DataFrame(), None, None, study, {})

    swept = run(sweep={"radius": {"path": "sigma", "values": {"loose": 0.03, "tight": 0.003}}}, sigma=0.05)
    fig, (a, b) = plt.subplots(1, 2)
    _sigma_lines(a, swept, pd.DataFrame({"radius": ["tight", "loose", "tight"]}))  # labels -> their values
    _sigma_lines(b, run(sigma=0.05), pd.DataFrame({"cell": [0, 1]}))
    assert sorted(line.get_ydata()[0] for line in a.get_lines()) == [0.003, 0.03]
    assert [line.get_ydata()[0] for line in b.get_lines()] == [0.05]
    assert [line.get_label() for line in a.get_lines()][0] == "success radius (sigma)"  # one legend for all panels
    assert sorted(t.get_text() for t in a.texts) == ["0.003", "0.03"]  # each line says its value
    plt.close(fig)


def test_the_index_headline_puts_the_best_reference_beside_the_best_model_free_controller():
    """broyden 2 of 2 (median 10 steps) beats kmf 1 of 2 among the model-free controllers; oracle,
    handed the model, is the reference, 1 of 2 (median of 4 and 150: 77); Wilson intervals."""
    from types import SimpleNamespace

    from kmfbench.report.index import headline

    R = pd.DataFrame({"controller": ["kmf", "kmf", "broyden", "broyden", "oracle", "oracle"],
                      "handed": ["none", "none", "none", "none", "model", "model"],
                      "success": [True, False, True, True, True, False], "steps": [5, 150, 9, 11, 4, 150]})
    for c in ("pos_err_mm", "rot_err_deg", "explore_steps"):
        R[c] = 0.0
    text = headline(SimpleNamespace(results=R))
    assert text.startswith("model-free: broyden (best of 2): 100 % [34, 100] of 2 episodes, median 10 steps; ")
    assert text.endswith("reference: oracle: 50 %, 1/2 [9, 91] of 2 episodes, median 77 steps")



def test_the_report_package_imports_neither_the_planner_nor_the_registries():
    """A report is a function of its folder: the report package imports no study planner, no
    controller registry, no robot or world module, only the study schema (and its world part) that
    reads its study.yaml (checked in a fresh interpreter; the pose figure alone plans the study's
    episodes again, when it is drawn, to rebuild the start and the targets)."""
    import subprocess
    import sys

    code = ("import sys, kmfbench.report, kmfbench.report.assembly, kmfbench.report.index, kmfbench.report.compare\n"
            "bad = [m for m in sys.modules if m.startswith(('kmfbench.studies.', 'kmfbench.controllers', "
            "'kmfbench.robots', 'kmfbench.worlds', 'pytorch_kinematics', 'mujoco')) "
            "and m not in ('kmfbench.studies.schema', 'kmfbench.studies.world_schema')]\n"
            "print(','.join(bad))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip()
    assert out == "", out


def test_the_controller_table_separates_the_presets_values_from_the_studys():
    from kmfbench.report.tables import controller_table

    study = Study(name="s", robots=["kmf9"], tasks=[{"name": "t", "targets": {"config": [0.1] * 9}}],
                  controllers=[{"name": "kmf", "label": "kmf-s", "params": {}}, {"name": "broyden"}])
    meta = {"controllers": [
        {"label": "kmf-s", "params": {"step": 0.1, "model": {"k": 4, "combine": "fused"}},
         "preset": {"step": 0.15, "model": {"k": 4, "combine": "fused"}},
         "defaults": {"step": 0.1, "model": {"k": 4, "combine": "averaged"}}}]}
    t = controller_table(study, meta).set_index("controller")
    assert t.loc["kmf-s", "the preset's values"] == "step=0.15, model.combine=fused"
    assert t.loc["kmf-s", "the study's values"] == "step=0.1"
    assert t.loc["broyden", "the preset's values"] == "-"  # no record: what the study lists


def test_a_median_of_steps_is_printed_as_it_is_not_rounded_to_a_whole_step():
    # four episodes of 10, 12, 13 and 150 steps (the last a failure): median 12.5, quartiles
    # 11.5 and 47.25, the successes' median 12
    g = pd.DataFrame({"success": [True, True, True, False], "steps": [10, 12, 13, 150],
                      "pos_err_mm": [1.0, 2.0, 3.0, 40.0], "rot_err_deg": [0.1, 0.2, 0.3, 4.0],
                      "explore_steps": [0, 1, 0, 9]})
    stats = episode_stats(g)
    row = _format(pd.DataFrame([{"controller": "kmf", "episodes": 4, **stats}]), ["controller"]).iloc[0]
    assert row["steps median [IQR]"] == "12.5 [11.5, 47.25]"
    assert row["steps, successes"] == "12"


def one_cell_run(d, successes, episodes=200):
    """A run folder of one cell, kmf on kmf9: its first ``successes`` seeds succeed."""
    d.mkdir(parents=True)
    seed = np.arange(episodes)
    pd.DataFrame({"study": "one", "cell": 0, "robot": "kmf9", "controller": "kmf", "arrangement": "",
                  "control_points": "link_9", "dof": 9, "task": "t", "seed": seed, "success": seed < successes,
                  "steps": np.where(seed < successes, 10 + seed % 5, 40), "final_dist": 0.01, "pos_err_mm": 5.0,
                  "rot_err_deg": 1.0, "explore_steps": 2}).to_csv(d / contract.RESULTS, index=False)
    study = {"name": "one", "description": "One cell.", "budget": 40, "sigma": 0.03, "robots": ["kmf9"],
             "controllers": [{"name": "kmf"}], "tasks": [{"name": "t", "targets": {"config": [0.1] * 9}}]}
    (d / contract.STUDY).write_text(yaml.safe_dump(study))
    return d


def test_compare_gives_the_count_of_a_rate_short_of_all(tmp_path):
    """A: 200 of 200; B: 199 of 200 (the last target failed): B's rate reads 99.5 with its
    count, A's 100 %."""
    a, b = one_cell_run(tmp_path / "a", 200), one_cell_run(tmp_path / "b", 199)
    code, out, err = cli("compare", a, b)
    assert code == 0, err
    row, = table_rows(out)
    assert (row["success A"], row["success B"]) == ("100 %", "99.5 %, 199/200")
    assert row["reached by A / B alone"] == "1 / 0"
    code, out, err = cli("compare", b, a)
    row, = table_rows(out)
    assert (row["success A"], row["success B"]) == ("99.5 %, 199/200", "100 %")


def test_the_index_headline_gives_the_count_of_a_rate_short_of_all(tmp_path):
    reports = tmp_path / "reports"
    one_cell_run(reports / "all", 200)
    one_cell_run(reports / "nearly", 199)
    one_cell_run(reports / "none", 0, episodes=50)
    code, _, err = cli("index", reports)
    assert code == 0, err
    rows = {r["study"]: r["headline"] for r in table_rows((reports / contract.INDEX).read_text())}
    assert rows == {"all": "model-free: kmf: 100 % [98, 100] of 200 episodes, median 12 steps",
                    "nearly": "model-free: kmf: 99.5 %, 199/200 [97, 99.9] of 200 episodes, median 12 steps",
                    "none": "model-free: kmf: 0 %, 0/50 [0, 7] of 50 episodes, median 40 steps"}


SCALING = textwrap.dedent("""\
    name: scaling
    seed: 1
    robots: [planar2, kmf9, snake20]
    controllers:
      - {name: oracle-servo}
      - {name: broyden}
    tasks:
      - name: random
        targets: {random: {count: 4, low: -0.5, high: 0.5}}
    budget: 30
    traces: none
    scaling: true
    """)


def test_the_scaling_section_gives_each_controllers_slope_of_median_steps_against_the_actuators(tmp_path):
    """The slope of each controller's median steps against m is the least-squares line
    through its robots' medians from results.csv (numpy's, here), the figure is drawn, and a
    study without `scaling: true` has neither."""
    (tmp_path / "s.yaml").write_text(SCALING)
    code, _, err = cli("run", tmp_path / "s.yaml", "--out", tmp_path / "s")
    assert code == 0, err
    text = (tmp_path / "s" / contract.REPORT).read_text()
    assert "## Against the actuators" in text and (tmp_path / "s" / contract.FIGURE_SCALING).exists()
    res = pd.read_csv(tmp_path / "s" / contract.RESULTS)
    rows = {r["controller"]: r for r in table_rows(text.split("## Against the actuators")[1])}
    assert set(rows) == {"oracle-servo", "broyden"}
    for ctrl, g in res.groupby("controller"):
        med = g.groupby("dof")["steps"].median()
        assert sorted(med.index) == [2, 9, 20]
        slope = np.polyfit(med.index.to_numpy(float), med.to_numpy(float), 1)[0]
        assert rows[ctrl]["steps per actuator"] == f"{slope:+.3f}"
        assert rows[ctrl]["m = 20"].startswith(f"{med[20]:g} (")
    t = tmp_path / "t"  # the same files, the study without scaling: true
    shutil.copytree(tmp_path / "s", t, ignore=shutil.ignore_patterns("*.png", contract.REPORT))
    study = t / contract.STUDY
    study.write_text(study.read_text().replace("scaling: true", "scaling: false"))
    assert "Against the actuators" not in report.write_report(t).read_text()
    assert not (t / contract.FIGURE_SCALING).exists()


def test_a_figure_is_written_in_256_colours_and_the_same_bytes_each_time(tmp_path):
    from PIL import Image

    from kmfbench.report.figures import plt, write_png

    def draw(path):
        fig, ax = plt.subplots(figsize=(4, 3))
        x = np.linspace(0, 10, 200)
        ax.plot(x, np.sin(x), label="sin")
        ax.fill_between(x, np.sin(x) - 0.2, np.sin(x) + 0.2, alpha=0.2)
        ax.legend()
        write_png(fig, path, 100)
        plt.close(fig)

    draw(tmp_path / "a.png")
    draw(tmp_path / "b.png")
    assert (tmp_path / "a.png").read_bytes() == (tmp_path / "b.png").read_bytes()
    image = Image.open(tmp_path / "a.png")
    assert image.mode == "P" and image.size == (400, 300)
    assert len(image.getcolors(256)) <= 256


LEARNING = textwrap.dedent("""\
    name: learning
    seed: 2
    robots: [planar2]
    controllers:
      - {name: oracle-servo}
      - {name: broyden, label: learner-a}
      - {name: broyden, label: learner-b, params: {step: 0.1}}
    tasks:
      - name: random
        targets: {random: {count: 6, low: -0.5, high: 0.5}}
    budget: 25
    traces: none
    """)


def test_the_learning_section_puts_each_cells_training_interactions_beside_its_success(tmp_path):
    """Cells that ran policies of two training budgets (their interactions in meta.json's
    cell_params, as a study with trained: records them; set here on two broyden rows, which
    need no stable-baselines3) are one line per algorithm, the untrained controller a line at 0:
    the table's success and median steps are those of results.csv, and a run with one budget
    has no such section."""
    (tmp_path / "s.yaml").write_text(LEARNING)
    code, _, err = cli("run", tmp_path / "s.yaml", "--out", tmp_path / "s")
    assert code == 0, err
    assert "Against the training interactions" not in (tmp_path / "s" / contract.REPORT).read_text()
    res = pd.read_csv(tmp_path / "s" / contract.RESULTS)
    cells = res.groupby("controller")["cell"].first().to_dict()
    meta_path = tmp_path / "s" / contract.META
    meta = json.loads(meta_path.read_text())
    meta["cell_params"] = {str(cells["learner-a"]): {"algo": "ppo", "trained_steps": 1_000},
                           str(cells["learner-b"]): {"algo": "ppo", "trained_steps": 100_000}}
    meta_path.write_text(json.dumps(meta))
    text = report.write_report(tmp_path / "s").read_text()
    assert "## Against the training interactions" in text and (tmp_path / "s" / contract.FIGURE_LEARNING).exists()
    rows = {r["controller"]: r for r in table_rows(text.split("## Against the training interactions")[1])}
    assert set(rows) == {"oracle-servo", "learner-a", "learner-b"}
    spent = {"oracle-servo": "0", "learner-a": "1,000", "learner-b": "100,000"}
    for ctrl, g in res.groupby("controller"):
        assert rows[ctrl]["training interactions"] == spent[ctrl]
        assert rows[ctrl]["success"].startswith(f"{100 * g['success'].mean():.1f} % [")
        assert rows[ctrl]["median steps"] == f"{g['steps'].median():g}"
    meta["cell_params"] = {k: {"algo": "ppo", "trained_steps": 1_000} for k in meta["cell_params"]}
    meta_path.write_text(json.dumps(meta))
    (tmp_path / "s" / contract.FIGURE_LEARNING).unlink()
    assert "Against the training interactions" not in report.write_report(tmp_path / "s").read_text()
    assert not (tmp_path / "s" / contract.FIGURE_LEARNING).exists()

"""Studies through the CLI: the file contract, determinism, reports and bad input."""

import hashlib
import json
import shutil
import textwrap
from pathlib import Path

import pandas as pd
import pytest
import torch
import yaml

from kmfbench.contract import JOINT_COLUMNS, RESULT_COLUMNS, STEP_COLUMNS
from kmfbench.report.loading import found, read_text
from kmfbench.studies import plan as planning
from kmfbench.studies.run import execute

from .clirun import cli

STUDIES = Path(__file__).resolve().parents[1] / "studies"

TINY = textwrap.dedent("""\
    name: tiny
    description: Two controllers, a fixed and a random task, a sweep of k.
    seed: 3
    robots: [planar2]
    controllers:
      - {name: kmf-paper}
      - {name: kmf-paper, label: fused, params: {model: {combine: fused}}}
    tasks:
      - name: reach
        targets: {config: [0.9, -0.7]}
      - name: random
        control_points: [link_1, link_2]
        targets: {random: {count: 3, low: -1, high: 1}}
    seeds: 2
    budget: 40
    sweep:
      k:
        path: controllers[*].params.model.k
        values: [3, 4]
    reference:
      - source: a made-up table
        metric: steps
        values:
          - {match: {task: reach, k: 4}, value: 20}
    """)


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory):
    d = tmp_path_factory.mktemp("tiny")
    study = d / "tiny.yaml"
    study.write_text(TINY)
    code, out, err = cli("run", study, "--out", d / "out")
    assert code == 0, err
    return study, d / "out"


def test_a_tiny_study_writes_the_contract(tiny_run):
    study, out = tiny_run
    for name in ("results.csv", "steps.csv", "joints.csv", "study.yaml", "meta.json", "report.md",
                 "distance.png", "success_budget.png", "joints.png"):
        assert found(out, name) is not None, name
    for name in ("steps.csv", "joints.csv"):  # the traces, packed with xz (no time stamp: the same bytes)
        assert (out / (name + ".xz")).exists() and not (out / name).exists(), name
        packed = out / (name + ".xz")
        assert packed.read_bytes()[:6] == b"\xfd7zXZ\x00" and len(pd.read_csv(packed)) > 0  # pandas reads it
    res = pd.read_csv(out / "results.csv")
    assert list(res.columns) == RESULT_COLUMNS + ["k"]
    meta = json.loads((out / "meta.json").read_text())  # every controller's parameters as it ran, complete
    from kmfbench.controllers.kmf_params import KMFParams
    fused = KMFParams(model={"combine": "fused"}).model_dump(mode="json")
    assert [c["label"] for c in meta["controllers"]] == ["kmf-paper", "fused"]
    assert meta["controllers"][1]["params"] == fused and meta["controllers"][0]["params"] == KMFParams().model_dump(
        mode="json")
    assert meta["controllers"][0]["class"] == "kmfbench.controllers.kmf.KMF"
    assert meta["worlds"] == [{"name": "kinematic", "settings": {}}] and meta["executor"] == "local"
    swept = {int(c): p["model"]["k"] for c, p in meta["cell_params"].items()}  # the cells the sweep changed
    assert swept == {int(c): int(k) for c, k in res.groupby("cell")["k"].first().items() if k != 4}
    # 2 controllers x 2 tasks x 2 values of k; reach: 2 seeds, random: 3 targets
    assert res["cell"].nunique() == 8 and len(res) == 4 * 2 + 4 * 3
    assert set(res["k"]) == {3, 4} and set(res["controller"]) == {"kmf-paper", "fused"}
    assert set(res.loc[res["task"] == "random", "control_points"]) == {"link_1 link_2"}
    assert (res["steps"] == res["discovery_steps"] + res["explore_steps"] + res["control_steps"]).all()
    steps = pd.read_csv(found(out, "steps.csv"))
    assert list(steps.columns) == STEP_COLUMNS
    assert set(steps["phase"]) <= {"start", "discovery", "explore", "control"}
    # every episode has a step row per step (0 = start) and control point
    ep = res.iloc[0]
    rows = steps[(steps["cell"] == ep["cell"]) & (steps["seed"] == ep["seed"])]
    assert len(rows) == (ep["steps"] + 1) * len(ep["control_points"].split())
    assert list(pd.read_csv(found(out, "joints.csv")).columns) == JOINT_COLUMNS
    meta = json.loads((out / "meta.json").read_text())
    for key in ("versions", "git_commit", "command", "seed", "start", "end", "machine", "executor"):
        assert key in meta, key
    assert meta["versions"]["torch"].startswith("2.")
    machine = meta["machine"]
    assert machine["cpu_model"] and machine["torch_threads"] == torch.get_num_threads()
    assert machine["lapack"] and machine["cpu_capability"] == torch.backends.cpu.get_cpu_capability()
    robot = meta["robots"]["planar2"]  # the file that ran, and its hash, checked here independently
    assert robot["sha256"] == hashlib.sha256(Path(robot["path"]).read_bytes()).hexdigest()
    resolved = yaml.safe_load((out / "study.yaml").read_text())
    assert resolved["budget"] == 40 and resolved["sigma"] == 0.03  # defaults filled in
    report = (out / "report.md").read_text()
    assert "20 steps" in report and "kmfbench run" in report and "[95% CI]" in report


@pytest.mark.slow  # the figures drawn again; a report rebuilt from its files, quicker: tests/test_report_views.py
def test_report_rebuilds_the_same_report_from_the_files(tiny_run):
    _, out = tiny_run
    before = (out / "report.md").read_text()
    (out / "report.md").unlink()
    code, _, err = cli("report", out)
    assert code == 0, err
    assert (out / "report.md").read_text() == before


def test_the_report_states_the_success_radius_and_a_swept_one_as_swept():
    from kmfbench.report.assembly import success_radius
    from kmfbench.studies.schema import Study

    def study(**kw):
        return Study(name="s", robots=["kmf9"], controllers=[{"name": "kmf"}],
                     tasks=[{"name": "t", "targets": {"config": [0.1] * 9}}], **kw)

    assert success_radius(study()) == "DQdist 0.03 of its target (about 60 mm or 3.4 degrees)"
    swept = study(sweep={"sigma": {"path": "sigma", "values": [0.03, 0.003]}})
    assert swept.sigma_axis() == "sigma" and swept.sigmas() == [0.03, 0.003]
    assert success_radius(swept) == ("DQdist sigma of its target, sigma swept over 0.03 (about 60 mm or 3.4 "
                                     "degrees), 0.003 (about 6 mm or 0.34 degrees)")
    labelled = study(sweep={"radius": {"path": "sigma", "values": {"wide": 0.01, "tight": 0.001}},
                            "sigma": {"path": "budget", "values": [10, 20]}})  # an axis named sigma that is not one
    assert labelled.sigma_axis() == "radius"
    assert "swept over 0.01 (about 20 mm or 1.1 degrees), 0.001 (about 2 mm" in success_radius(labelled)


@pytest.fixture(scope="module")
def rerun(tiny_run, tmp_path_factory):
    """The tiny study run again (the files of ``kmfbench run`` but the report), into a copy
    of its first run's folder."""
    study, out = tiny_run
    again = tmp_path_factory.mktemp("rerun") / "out"
    shutil.copytree(out, again)
    first = (out / "results.csv").read_text()
    assert execute(planning.plan(study), again)["failed"] == []
    return again, first


def test_the_same_study_twice_gives_the_same_results(tiny_run, rerun):
    _, out = tiny_run
    again, _ = rerun
    a = pd.read_csv(out / "results.csv")
    b = pd.read_csv(again / "results.csv")
    pd.testing.assert_frame_equal(a, b)
    assert read_text(out, "steps.csv") == read_text(again, "steps.csv")


def test_validate(tmp_path):
    study = tmp_path / "tiny.yaml"
    study.write_text(TINY)
    code, out, _ = cli("validate", study)
    assert code == 0 and "8 cells" in out and "20 episodes" in out
    # the control points, the end effector and chain fractions resolved, per task and robot
    assert "  reach, planar2: link_2\n" in out and "  random, planar2: link_1, link_2\n" in out
    fractions = edit(TINY, "control_points: [link_1, link_2]", "chain_fractions: [0.5, 1.0]")
    study.write_text(fractions)
    assert "  random, planar2: link_1, link_2\n" in cli("validate", study)[1]


def test_the_control_points_are_named_in_study_yaml_and_the_report(tiny_run):
    _, out = tiny_run
    resolved = yaml.safe_load((out / "study.yaml").read_text())["resolved_control_points"]
    assert resolved == [{"task": "reach", "robot": "planar2", "links": ["link_2"]},
                        {"task": "random", "robot": "planar2", "links": ["link_1", "link_2"]}]
    report = (out / "report.md").read_text()
    section = report.split("## Control points")[1].split("## ")[0]
    assert "| planar2 | reach  | link_2         |" in section and "| planar2 | random | link_1, link_2 |" in section
    # the record does not bind: the study is resolved anew when it is planned again
    assert planning.plan(out / "study.yaml").n_episodes == 20


def test_a_robot_whose_kinematics_fail_stops_the_run_before_it_writes(tmp_path, monkeypatch):
    """What a robot file's structure passes and its kinematics refuse stops ``run`` with exit 2,
    naming the file and the field, with nothing written."""
    from kmfbench.errors import KmfbenchError
    from kmfbench.robots import registry

    def refuse(name, field=None):
        raise KmfbenchError("refused by the kinematics", source="planar2.urdf")

    monkeypatch.setattr(registry, "load", refuse)
    study = tmp_path / "tiny.yaml"
    study.write_text(TINY)
    assert cli("validate", study)[0] == 0  # the structure is fine
    code, _, err = cli("run", study, "--out", tmp_path / "out")
    assert code == 2 and err.strip().splitlines() == ["error: planar2.urdf: robots[0]: refused by the kinematics"]
    assert not (tmp_path / "out").exists()


def test_bundled_studies_validate():
    for path in sorted(STUDIES.glob("*.yaml")):
        planning.plan(path)


def edit(text, old, new):
    assert old in text
    return text.replace(old, new)


BAD = [
    ("yaml", lambda t: t + "robots: [\n", "line", "YAML syntax error"),
    ("unknown key", lambda t: edit(t, "budget: 40", "budgett: 40"), "",
     "unknown key 'budgett' (did you mean 'budget'?)"),
    ("nested unknown key", lambda t: edit(t, "name: reach\n", "name: reach\n    control_point: [link_2]\n"),
     "tasks[0]", "did you mean 'control_points'"),
    ("wrong type", lambda t: edit(t, "budget: 40", "budget: forty"), "budget", "integer"),
    ("unknown robot", lambda t: edit(t, "robots: [planar2]", "robots: [planar3]"), "robots[0]",
     "unknown robot 'planar3'"),
    ("unknown controller", lambda t: edit(t, "- {name: kmf-paper}", "- {name: kmf-papr}"), "controllers[0].name",
     "unknown controller 'kmf-papr'"),
    ("unknown parameter", lambda t: edit(t, "params: {model: {combine: fused}}",
                                         "params: {model: {combine: fused, kk: 3}}"),
     "controllers[1].params", "unknown parameter 'model.kk'"),
    ("bad parameter value", lambda t: edit(t, "params: {model: {combine: fused}}",
                                           "params: {model: {combine: fusion}}"),
     "controllers[1].params.model.combine", "fused"),
    ("unknown link", lambda t: edit(t, "control_points: [link_1, link_2]", "control_points: [link_1, link_12]"),
     "tasks[1].control_points[1]", "unknown link 'link_12' (planar2 has link_0..link_2)"),
    ("nan target", lambda t: edit(t, "config: [0.9, -0.7]", "config: [.nan, -0.7]"), "tasks[0].targets.config[0]",
     "finite"),
    ("short target", lambda t: edit(t, "config: [0.9, -0.7]", "config: [0.9]"), "tasks[0].targets.config",
     "planar2 has 2 joints, got 1"),
    ("empty sweep", lambda t: edit(t, "values: [3, 4]", "values: []"), "sweep.k.values", "empty sweep"),
    ("bad sweep value", lambda t: edit(t, "values: [3, 4]", "values: [3, 0]"), "sweep.k.values", "k = 0"),
    ("sweep path to an unknown parameter", lambda t: edit(t, "path: controllers[*].params.model.k",
                                                         "path: controllers[*].params.model.kk"),
     "sweep.k.path", "controllers[*].params.model.kk: unknown parameter 'model.kk' of kmf-paper (did you mean "
                     "'model.k'?)"),
    ("sweep path to an unknown key", lambda t: edit(t, "path: controllers[*].params.model.k", "path: budgett"),
     "sweep.k.path", "budgett: unknown key 'budgett' (did you mean 'budget'?)"),
    ("sweep path into a list the study lacks", lambda t: edit(t, "path: controllers[*].params.model.k",
                                                             "path: taskss[0].budget"),
     "sweep.k.path", "no list 'taskss' to index (did you mean 'tasks'?)"),
    ("a setting that does nothing", lambda t: edit(t, "- {name: kmf-paper}",
                                                   "- {name: kmf-paper, params: {fit: {ridge_good: 0.2}}}"),
     "controllers[0].params.fit", "ridge_good does nothing without ridge_min"),
    ("adaptive ridge above its top", lambda t: edit(t, "- {name: kmf-paper}",
                                                    "- {name: kmf-paper, params: {fit: {ridge_min: 0.1}}}"),
     "controllers[0].params.fit", "ridge_min 0.1 is above ridge 0.01"),
    ("bad sweep path", lambda t: edit(t, "path: controllers[*].params.model.k", "path: controllers[7].params.model.k"),
     "sweep.k.path", "no element [7]"),
    ("a model-based controller sealed", lambda t: edit(t, "- {name: kmf-paper}\n", "- {name: kmf-paper}\n"
                                                       "  - {name: oracle-servo, sealed: true}\n"),
     "controllers[1].sealed", "controller 'oracle-servo' needs the model (needs_model): it cannot run sealed"),
]


@pytest.mark.parametrize("name, change, field, words", BAD, ids=[b[0] for b in BAD])
def test_bad_study_files_give_one_line_and_exit_2_and_lose_nothing(tmp_path, name, change, field, words):
    out = tmp_path / "out"
    out.mkdir()
    (out / "results.csv").write_text("precious\n")
    study = tmp_path / "study.yaml"
    study.write_text(change(TINY))
    for command in ("validate", "run"):
        args = (command, study, "--out", out) if command == "run" else (command, study)
        code, stdout, err = cli(*args)
        assert code == 2, (stdout, err)
        line = err.strip()
        assert len(line.splitlines()) == 1 and "Traceback" not in line
        assert str(study) in line and field in line and words in line, line
    assert (out / "results.csv").read_text() == "precious\n"
    assert sorted(p.name for p in out.iterdir()) == ["results.csv"]


def test_missing_study_file(tmp_path):
    code, _, err = cli("run", tmp_path / "nope.yaml")
    assert code == 2 and "nope.yaml: no such file" in err


def test_a_fresh_run_keeps_the_previous_results(rerun):
    again, first = rerun
    assert (again / ".previous" / "results.csv").read_text() == first
    assert (again / "results.csv").read_text() == first  # the same bytes again: no time in results.csv
    assert {"study.yaml", "meta.json"} <= {p.name for p in (again / ".previous").iterdir()}


def test_set_path_wildcards_and_errors():
    data = {"tasks": [{"name": "a"}, {"name": "b"}], "controllers": [{"name": "x"}]}
    planning.set_path(data, "tasks[*].enabled.last", 3)
    planning.set_path(data, "controllers[0].params.k", 8)
    assert data["tasks"][1]["enabled"] == {"last": 3} and data["controllers"][0]["params"] == {"k": 8}
    with pytest.raises(ValueError):
        planning.set_path(data, "tasks[5].name", "c")
    with pytest.raises(ValueError):
        planning.set_path(data, "tasks..name", "c")


#: meta.json's fields that a rerun of the same study on the same commit changes: its times
TIME_FIELDS = {"start", "end", "run_s", "cell_wall_s"}


@pytest.mark.slow  # two runs with their figures; the rows alone: test_the_same_study_twice_gives_the_same_results
def test_a_rerun_into_a_git_tracked_folder_changes_nothing_but_the_times(tmp_path):
    """The bundled paper-dof-sweep, cut to two seeds, two sweep values and two controllers
    (summary traces as the bundled one), run twice into a folder under git, the second time in
    other batches (a pool of two worker processes instead of this one): the second run writes
    the same file set and the same bytes (results, traces, report, figures), but meta.json's
    times, command and executor."""
    import subprocess

    raw = yaml.safe_load((STUDIES / "paper-dof-sweep.yaml").read_text())
    raw.update(seeds=2, controllers=[{"name": "kmf"}, {"name": "oracle"}])
    raw["sweep"]["dof"]["values"] = [2, 3]
    study = tmp_path / "paper-dof-sweep.yaml"
    study.write_text(yaml.safe_dump(raw, sort_keys=False))
    repo = tmp_path / "repo"
    out = repo / "reports" / "paper-dof-sweep"

    def git(*args: str) -> str:
        return subprocess.run(["git", "-C", str(repo), *args], check=True, capture_output=True, text=True).stdout

    code, _, err = cli("run", study, "--out", out, "--executor", "local")
    assert code == 0, err
    repo.mkdir(exist_ok=True)
    git("init", "-q")
    git("add", "-A")
    git("-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "first run")
    first = json.loads((out / "meta.json").read_text())
    assert (out / "steps_summary.csv.xz").exists() and not (out / "steps_summary.csv").exists()
    code, _, err = cli("run", study, "--out", out, "--executor", "processes", "--workers", 2)
    assert code == 0, err
    shutil.rmtree(out / ".previous")  # the first run's files, moved aside (kept out of a commit by .gitignore)
    changed = git("status", "--porcelain", "--untracked-files=all").splitlines()
    assert changed == [" M reports/paper-dof-sweep/meta.json"], changed
    second = json.loads((out / "meta.json").read_text())
    how = TIME_FIELDS | {"command", "executor", "hosts"}
    assert {k: v for k, v in first.items() if k not in how} == {k: v for k, v in second.items() if k not in how}
    assert (first["executor"], second["executor"]) == ("local", "processes")
    assert set(second["cell_wall_s"]) == {str(i) for i in range(second["cells"])}

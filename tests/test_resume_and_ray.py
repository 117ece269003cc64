"""Nothing lost: interrupted runs resume to the same files; Ray gives the local results.

Everything but the Ray executor's own tests runs without Ray installed: those skip (their
fixture asks for ``ray``), the rest need only the local executor.
"""

import json
import shutil
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import pandas as pd
import pytest
from typer.testing import CliRunner

from kmfbench import report
from kmfbench.cli import app
from kmfbench.report.loading import read_text
from kmfbench.studies.plan import plan
from kmfbench.studies.run import execute

runner = CliRunner()
ROOT = Path(__file__).resolve().parents[1]

SWEEP = textwrap.dedent("""\
    name: sweep
    seed: 5
    robots: [kmf9]
    controllers: [{name: kmf}]
    tasks:
      - name: arch
        control_points: [link_3, link_6, link_9]
        targets: {random: {count: 4, low: -0.8, high: 0.8}}
    budget: 40
    sweep:
      step:
        path: controllers[0].params.step
        values: [0.05, 0.1, 0.15]
    """)

# `kmfbench run ...` in a fresh interpreter that sends itself a signal at a known point of
# the second cell: amid its episodes (at its fifth step), or once its steps are on disk and
# its results not yet (the partial files a kill leaves)
INTERRUPTED = textwrap.dedent("""\
    import os, signal, sys
    from kmfbench import episode
    from kmfbench.cli import app
    from kmfbench.studies import run as running
    sig, point = signal.Signals[sys.argv[1]], sys.argv[2]
    cells = []

    def interrupt():
        os.kill(os.getpid(), sig)

    def run_episodes(ep, ctrl, run=episode.run):
        cells.append(ep)
        if point == "computing" and len(cells) == 2:
            act, steps = ctrl.act, []

            def act_and_interrupt(obs, active):
                steps.append(None)
                if len(steps) == 5:
                    interrupt()
                return act(obs, active)

            ctrl.act = act_and_interrupt
        return run(ep, ctrl)

    def append_csv(path, header, rows, append=running.append_csv):
        append(path, header, rows)
        if point == "writing" and len(cells) == 2 and path.name == "steps.csv":
            interrupt()

    episode.run, running.append_csv = run_episodes, append_csv
    app(["run", *sys.argv[3:]], prog_name="kmfbench")
    """)

SMALL = textwrap.dedent("""\
    name: small
    seed: 2
    robots: [planar2, kmf9]
    controllers: [{name: kmf}, {name: broyden}]
    tasks:
      - name: random
        targets: {random: {count: 3, low: -0.6, high: 0.6}}
    budget: 30
    """)


def same_files(a: Path, b: Path) -> None:
    ra = pd.read_csv(a / "results.csv")
    rb = pd.read_csv(b / "results.csv")
    pd.testing.assert_frame_equal(ra, rb)
    for name in ("steps.csv", "joints.csv"):
        assert read_text(a, name) == read_text(b, name), name


@pytest.fixture(scope="module")
def sweep_study(tmp_path_factory):
    d = tmp_path_factory.mktemp("sweep")
    study = d / "sweep.yaml"
    study.write_text(SWEEP)
    ref = d / "reference"
    assert execute(plan(study), ref)["failed"] == []  # the files `kmfbench run` writes, less the report
    return study, ref


@pytest.mark.slow  # a fresh interpreter, two runs; a resume after a cut, quicker: tests/test_shards.py
@pytest.mark.parametrize("sig, point", [("SIGINT", "computing"), ("SIGKILL", "writing")])
def test_an_interrupted_run_resumes_to_the_files_of_an_uninterrupted_one(sweep_study, tmp_path, sig, point):
    study, ref = sweep_study
    out = tmp_path / "out"
    # a background shell starts its jobs with SIGINT ignored: give the child the default
    proc = subprocess.run([sys.executable, "-c", INTERRUPTED, sig, point, str(study), "--out", str(out)],
                          cwd=ROOT, capture_output=True, text=True, timeout=300,
                          preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    if sig == "SIGINT":
        assert proc.returncode == 130 and "--resume" in proc.stderr and "Traceback" not in proc.stderr, proc.stderr
    else:
        assert proc.returncode == -signal.SIGKILL, proc.stderr
    # the first cell finished; the second one's steps are on disk only where it was killed writing
    assert set(pd.read_csv(out / "results.csv")["cell"]) == {0}
    assert set(pd.read_csv(out / "steps.csv")["cell"]) == ({0, 1} if point == "writing" else {0})
    res = runner.invoke(app, ["run", str(study), "--out", str(out), "--resume"])
    assert res.exit_code == 0, res.stderr
    same_files(out, ref)
    meta = json.loads((out / "meta.json").read_text())
    assert meta["resumed_from"]


def test_resume_refuses_another_study(sweep_study, tmp_path):
    study, ref = sweep_study
    other = tmp_path / "other.yaml"
    other.write_text(SWEEP.replace("budget: 40", "budget: 41"))
    before = (ref / "results.csv").read_text()
    res = runner.invoke(app, ["run", str(other), "--out", str(ref), "--resume"])
    assert res.exit_code == 2
    assert "different study" in res.stderr and len(res.stderr.strip().splitlines()) == 1
    assert (ref / "results.csv").read_text() == before


def test_resume_refuses_files_with_other_columns(sweep_study, tmp_path):
    """A run folder whose joints.csv has the columns of an older kmfbench (no units) is not
    appended to: exit 2, one line naming the file, nothing changed."""
    study, ref = sweep_study
    out = tmp_path / "old"
    shutil.copytree(ref, out)
    old = read_text(out, "joints.csv").splitlines()
    (out / "joints.csv.xz").unlink(missing_ok=True)
    (out / "joints.csv").write_text("\n".join(["cell,seed,step,joint,value"] +
                                              [",".join(r.split(",")[:5]) for r in old[1:]]) + "\n")
    before = (out / "joints.csv").read_text()
    res = runner.invoke(app, ["run", str(study), "--out", str(out), "--resume"])
    assert res.exit_code == 2 and "joints.csv" in res.stderr and "other columns" in res.stderr, res.stderr
    assert len(res.stderr.strip().splitlines()) == 1 and "Traceback" not in res.stderr
    assert (out / "joints.csv").read_text() == before


def plan_with_a_vanishing_robot(tmp_path):
    """A plan whose first robot's URDF is deleted after planning: its cells (0, 1) fail."""
    urdf = tmp_path / "arm.urdf"
    urdf.write_text((ROOT / "robots" / "planar2.urdf").read_text())
    study = tmp_path / "s.yaml"
    study.write_text(SMALL.replace("robots: [planar2, kmf9]", f"robots: [{urdf}, kmf9]"))
    p = plan(study)
    urdf.unlink()
    return p


def test_a_failing_cell_is_reported_and_the_others_kept(tmp_path):
    """A cell whose robot file vanished after planning fails; the run goes on, exits 1."""
    meta = execute(plan_with_a_vanishing_robot(tmp_path), tmp_path / "out")
    assert meta["failed"] == [0, 1]
    res = pd.read_csv(tmp_path / "out" / "results.csv")
    assert sorted(res["cell"].unique()) == [2, 3]
    failures = json.loads((tmp_path / "out" / "failures.json").read_text())
    assert [f["cell"] for f in failures] == [0, 1]
    assert all("no such" in f["error"].lower() for f in failures)
    text = report.write_report(tmp_path / "out").read_text()
    assert "## Failed cells" in text
    assert "2 cells failed" in text and "--resume" in text
    failed_section = text.split("## Failed cells", 1)[1]
    assert "no such" in failed_section.lower()


# the CLI in a fresh interpreter where `import ray` fails, as where Ray is not installed
WITHOUT_RAY = textwrap.dedent("""\
    import json, sys
    sys.modules["ray"] = None
    from typer.testing import CliRunner
    from kmfbench.cli import app
    study, out = sys.argv[1:]
    local = CliRunner().invoke(app, ["run", study, "--out", out + "/local"])
    ray = CliRunner().invoke(app, ["run", study, "--out", out + "/ray", "--executor", "ray"])
    print(json.dumps({"local": [local.exit_code, local.stderr], "ray": [ray.exit_code, ray.stderr],
                      "ray_imported": sys.modules["ray"] is not None}))
    """)


@pytest.mark.slow  # a fresh interpreter; the local executor runs without Ray wherever Ray is not installed
def test_without_ray_the_local_executor_runs_and_the_ray_executor_says_what_is_missing(tmp_path):
    study = tmp_path / "small.yaml"
    study.write_text(SMALL.replace("robots: [planar2, kmf9]", "robots: [planar2]"))
    proc = subprocess.run([sys.executable, "-c", WITHOUT_RAY, str(study), str(tmp_path)], cwd=ROOT,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout.strip().splitlines()[-1])
    assert out["local"][0] == 0, out["local"][1]
    assert pd.read_csv(tmp_path / "local" / "results.csv")["cell"].nunique() == 2
    assert json.loads((tmp_path / "local" / "meta.json").read_text())["executor"] == "local"
    code, err = out["ray"]
    assert code == 2 and "needs Ray" in err and len(err.strip().splitlines()) == 1
    assert not out["ray_imported"]


@pytest.fixture(scope="module")
def local_ray():
    ray = pytest.importorskip("ray")
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    yield
    ray.shutdown()


@pytest.mark.slow  # Ray's start; the local executor's rows by shard, quicker: tests/test_shards.py
def test_ray_gives_the_local_results_shard_by_shard(local_ray, tmp_path):
    """Each shard of two episodes is a Ray task; the rows equal a local run's in one shard."""
    study, sharded = tmp_path / "small.yaml", tmp_path / "sharded.yaml"
    study.write_text(SMALL)
    sharded.write_text(SMALL + "shard_size: 2\n")
    assert runner.invoke(app, ["run", str(study), "--out", str(tmp_path / "local")]).exit_code == 0
    res = runner.invoke(app, ["run", str(sharded), "--out", str(tmp_path / "ray"), "--executor", "ray"])
    assert res.exit_code == 0, res.stderr
    same_files(tmp_path / "local", tmp_path / "ray")
    meta = json.loads((tmp_path / "ray" / "meta.json").read_text())
    assert meta["executor"] == "ray" and meta["hosts"]


@pytest.mark.slow  # Ray's start; a failing cell, run locally: test_a_failing_cell_is_reported_and_the_others_kept
def test_ray_retries_a_failing_cell_then_reports_it(local_ray, tmp_path):
    meta = execute(plan_with_a_vanishing_robot(tmp_path), tmp_path / "out", executor="ray")
    assert meta["failed"] == [0, 1]
    failures = json.loads((tmp_path / "out" / "failures.json").read_text())
    assert all(f["attempts"] == 2 for f in failures)
    assert sorted(pd.read_csv(tmp_path / "out" / "results.csv")["cell"].unique()) == [2, 3]
    assert all("no such" in f["error"].lower() for f in failures)
    text = report.write_report(tmp_path / "out").read_text()
    assert "## Failed cells" in text
    assert "no such" in text.split("## Failed cells", 1)[1].lower()

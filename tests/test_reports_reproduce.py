"""The committed reports are results of the code as it stands: the first episodes of the first
cell of kmf, kmf-paper and screws in committed studies, run again here, give the rows of the
report's results.csv (steps and success exactly, final distances within 1e-9)."""

from pathlib import Path

import pandas as pd
import pytest

from kmfbench.report.loading import found
from kmfbench.studies import plan as planning
from kmfbench.studies.cells import run_shard
from kmfbench.studies.plan import Shard
from kmfbench.studies.provenance import resolved_yaml

from .clirun import loaded_after

ROOT = Path(__file__).resolve().parents[1]
CASES = [("paper-robustness", "kmf"), ("paper-robustness", "kmf-paper"), ("paper-dof-sweep", "screws"),
         ("continuum", "kmf"), ("nuisances", "kmf")]
EPISODES = 3


@pytest.mark.parametrize("study, preset", CASES, ids=[f"{s}-{p}" for s, p in CASES])
def test_the_first_episodes_of_a_committed_report_come_out_again(study, preset):
    folder = ROOT / "reports" / study
    path = found(folder, "results.csv")
    if path is None:
        pytest.skip(f"{study} has no committed report")
    p = planning.plan(folder / "study.yaml", device="cpu")
    cell = next(c for c in p.cells if c.controller.name == preset)
    rows = run_shard(Shard(cell, 0, 0, min(EPISODES, cell.n_episodes))).results
    committed = pd.read_csv(path)
    committed = committed[committed["cell"] == cell.index].set_index("seed")
    for r in rows:
        c = committed.loc[r["seed"]]
        assert (bool(c["success"]), int(c["steps"])) == (r["success"], r["steps"]), (study, preset, r["seed"])
        assert abs(float(c["final_dist"]) - r["final_dist"]) < 1e-9


REPORTS = sorted(p.parent.name for p in (ROOT / "reports").glob("*/study.yaml"))


@pytest.mark.parametrize("study", REPORTS)
def test_a_committed_report_ran_the_study_the_code_resolves_now(study):
    """Each committed report's study.yaml is the study as the current code resolves it: every
    cell's parameters (a preset's values included) and the notes. A preset or a bundled study
    that changes without its reports run again fails here."""
    committed = (ROOT / "reports" / study / "study.yaml").read_text()
    assert resolved_yaml(planning.plan(study)) == committed, (
        f"reports/{study} is not the current study: run it again (kmfbench run {study})")


@pytest.mark.slow  # every figure of a committed report drawn again, in a fresh interpreter
def test_a_committed_report_comes_back_byte_for_byte_from_its_folder_alone(tmp_path):
    """adaptation's report.md and figures (the pose figure included: from poses.csv; a robot
    that changes during its episodes), rebuilt from a copy of its run files only (results,
    traces, study.yaml, meta.json) in a fresh interpreter, from a working folder beside the copy:
    the committed bytes (the figures where this matplotlib is the one that drew them, as
    meta.json records), and the report imports neither the study's planning, nor the robot
    registry, nor any controller, nor torch."""
    import json
    import shutil
    from importlib import metadata

    from kmfbench import contract

    folder = ROOT / "reports" / "adaptation"
    inputs = [p for p in folder.iterdir() if p.is_file() and p.suffix not in (".md", ".png")]
    outputs = sorted(p.name for p in folder.iterdir() if p.suffix in (".md", ".png"))
    assert contract.REPORT in outputs and contract.FIGURE_POSES in outputs
    copy = tmp_path / "reports" / "adaptation"  # the same relative path from tmp_path
    copy.mkdir(parents=True)
    for p in inputs:
        shutil.copy(p, copy / p.name)
    code = (f"import os\nos.chdir({str(tmp_path)!r})\n"
            "from kmfbench import report\nreport.write_report('reports/adaptation')")
    assert loaded_after(code, ("kmfbench.studies.plan", "kmfbench.studies.build", "kmfbench.controllers",
                               "kmfbench.robots", "pytorch_kinematics", "mujoco", "torch")) == []
    assert sorted(p.name for p in copy.iterdir() if p.suffix in (".md", ".png")) == outputs
    assert (copy / contract.REPORT).read_bytes() == (folder / contract.REPORT).read_bytes()
    drew = json.loads((folder / contract.META).read_text())["versions"].get("matplotlib")
    if drew == metadata.version("matplotlib"):
        for name in outputs:
            assert (copy / name).read_bytes() == (folder / name).read_bytes(), name


def test_the_reports_rotation_matrices_are_the_kinematics_own():
    """The pose figure's numpy rotation matrices (the report imports no torch) are, bit for bit,
    kmfbench.dq's of the same quaternions: random ones, unnormalised ones and the identity."""
    import numpy as np
    import torch

    from kmfbench import dq
    from kmfbench.report.poses import quat_to_matrix

    q = np.random.default_rng(0).normal(size=(500, 4))
    q[:250] /= np.linalg.norm(q[:250], axis=1, keepdims=True)
    q[0] = (1.0, 0.0, 0.0, 0.0)
    R = quat_to_matrix(q)
    assert np.array_equal(R, dq.quat_to_matrix(torch.tensor(q)).numpy())
    assert np.array_equal(R[0], np.eye(3))
    assert np.allclose(R @ np.swapaxes(R, 1, 2), np.eye(3), atol=1e-12)

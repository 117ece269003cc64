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

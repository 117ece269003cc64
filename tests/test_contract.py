"""The controller contract: every preset passes ``kmfbench check-controller``.

Every preset (and any preset added later: the list is read from the registry) runs the
same episodes in one batch, interleaved with episodes that finish early (at the start, and
after a few steps), so that the masking of finished episodes is exercised; in the reversed
batch; and each alone: the steps, the success, the phase of every step and the final
distances must agree. It stays within the joint limits, is deterministic, its phases add up,
and a model-free one acts sealed as in process (:mod:`kmfbench.checks`).
"""

import pytest
import torch

from kmfbench import controllers, episode
from kmfbench.checks import limits_batch, mixed_batch
from tests.clirun import cli

F64 = torch.float64


# the planners' and kmf-paper's checks take longest (the whole suite runs them; the fast
# loop checks the other presets here and kmf on every world, tests/test_worlds.py)
SLOW = {"screws", "kmf-paper"}


def test_the_mixed_batch_exercises_the_masking():
    ep, far = mixed_batch()
    batch = episode.run(ep, controllers.make("broyden"))
    assert int(batch.steps[0]) == 0 and int(batch.steps[2]) == 0  # done before the first step
    assert int(batch.steps[[4, 6]].max()) < int(batch.steps[far].max())  # the near ones end first


@pytest.mark.parametrize("name", [pytest.param(n, marks=pytest.mark.slow) if n in SLOW else n
                                  for n in sorted(controllers.PRESETS)])
def test_every_preset_passes_check_controller(name):
    """``kmfbench check-controller NAME`` on every shipped preset, the model-based ones
    included: batch invariance (every episode alone, in a batch with early finishers and
    reversed), joint limits, determinism, phases and the seal."""
    code, out, err = cli("check-controller", name)
    assert code == 0, out + err
    lines = out.splitlines()
    for check in ("batch invariance", "joint limits", "determinism", "phases", "sealed"):
        assert any(line.startswith(f"PASS  {check}:") for line in lines), out
    assert f"{name}: 5 of 5 checks passed" in out


def test_a_model_based_check_is_handed_the_model():
    """The joint-limits check's recorder passes ``needs_model`` on: a controller that needs
    the model gets one (it died on ``None.jacobian`` when it did not)."""
    from kmfbench.checks import _Recorder

    inner = controllers.make("oracle-servo")
    rec = _Recorder(inner)
    assert rec.needs_model is True and type(inner).needs_model is True
    ep = limits_batch()
    res = episode.run(ep, rec)
    assert not rec.problems and bool((res.steps > 0).all())


def test_the_least_spanned_direction_does_not_rest_on_an_arbitrary_basis():
    """After discovery the primitives' Gram matrix is delta^2 I: every direction is "least
    spanned", and eigh's first eigenvector is whatever rounding makes it. The direction
    must not move when the primitives move by 1e-15, nor with the episode's neighbours."""
    from kmfbench.controllers.base import Context

    m, B = 9, 3
    ctrl = controllers.make("kmf")
    obs = torch.zeros(B, 1, 8, dtype=F64)
    obs[..., 0] = 1
    ctx = Context(n_actuators=m, n_points=1, streams=[4, 4, 9], budget=30,
                  structure=torch.ones(1, m, dtype=torch.bool))
    ctrl.reset(obs, obs, ctx)
    g = torch.Generator().manual_seed(0)
    prim = 0.05 * torch.eye(m, dtype=F64).expand(B, m, m).clone()
    prim[1] += 1e-15 * torch.randn(m, m, generator=g, dtype=F64)  # rounding-sized
    prim[2] = prim[1]
    ctrl.memory.prim[:, :m] = prim
    ctrl.memory.count[:] = m
    d = ctrl.explore.least_spanned(ctrl.memory, torch.arange(B))
    assert torch.allclose(d.norm(dim=-1), torch.ones(B, dtype=F64))
    assert torch.allclose(d[0], d[1], atol=1e-9)  # same seed: the same direction
    assert not torch.allclose(d[1], d[2], atol=1e-3)  # its own seed's direction
    # with one direction spanned least, that direction (up to its sign) is the answer
    prim[:, 3] *= 0.1
    ctrl.memory.prim[:, :m] = prim
    d = ctrl.explore.least_spanned(ctrl.memory, torch.arange(B))
    assert torch.allclose(d.abs(), torch.eye(m, dtype=F64)[3].expand(B, m), atol=1e-9)


# docs/studies.md's list of the output files' columns, written out here as it gives them
README_RESULT_COLUMNS = """study, cell, robot, controller, arrangement,
  control_points, dof, task, seed, success, steps, final_dist, pos_err_mm, rot_err_deg,
  explore_steps, discovery_steps, control_steps, ee_pos_err_mm, ee_rot_err_deg,
  start_dist, ee_start_dist, handed, end"""
README_STEP_COLUMNS = "cell, seed, step, point, dist, pos_err_mm, rot_err_deg, phase"
README_JOINT_COLUMNS = "cell, seed, step, joint, value, unit, physical, physical_unit"
README_SUMMARY_COLUMNS = """cell, step, point, episodes, dist_q25,
  dist_median, dist_q75"""


def _columns(text: str) -> list[str]:
    return [c.strip() for c in " ".join(text.split()).split(",")]


def test_the_output_columns_are_the_docs():
    from pathlib import Path

    from kmfbench import contract

    docs = " ".join((Path(__file__).resolve().parents[1] / "docs" / "studies.md").read_text().split())
    for literal, columns in ((README_RESULT_COLUMNS, contract.RESULT_COLUMNS),
                             (README_STEP_COLUMNS, contract.STEP_COLUMNS),
                             (README_JOINT_COLUMNS, contract.JOINT_COLUMNS),
                             (README_SUMMARY_COLUMNS, contract.SUMMARY_COLUMNS)):
        assert _columns(literal) == columns
        assert " ".join(literal.split()) in docs  # the docs still say so
    units = {c.name: c.unit for c in contract.RESULT_COLUMNS_DOC}
    assert units["pos_err_mm"] == "mm" and units["rot_err_deg"] == "deg" and units["final_dist"] == "DQdist"


def test_the_defaults_and_the_unit_conversion():
    import math

    from kmfbench import contract, episode
    from kmfbench.studies.schema import Study

    assert contract.DEFAULT_BUDGET == 150 and contract.DEFAULT_SIGMA == 0.03
    assert Study.model_fields["budget"].default == 150 and Study.model_fields["sigma"].default == 0.03
    assert episode.Episodes.__dataclass_fields__["sigma"].default == 0.03
    # the README: DQdist 0.03 is about 60 mm of translation or 3.4 degrees of rotation
    assert round(contract.dqdist_mm(0.03)) == 60 and f"{contract.dqdist_deg(0.03):.1f}" == "3.4"
    # and each is the distance of that motion alone, by dq.dist
    from kmfbench import dq

    t = dq.from_pose(torch.tensor([contract.dqdist_mm(0.03) / 1000, 0, 0], dtype=F64), dq.identity((), F64)[:4])
    angle = math.radians(contract.dqdist_deg(0.03))
    r = dq.from_pose(torch.zeros(3, dtype=F64), dq.from_rotvec(torch.tensor([0, 0, angle], dtype=F64)))
    one = dq.identity((), F64)
    assert float(dq.dist(one, t)) == pytest.approx(0.03, abs=1e-12)
    assert float(dq.dist(one, r)) == pytest.approx(0.03, abs=1e-12)

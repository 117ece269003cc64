"""The presets: kmf-paper keeps the paper's structure; the tuned kmf beats it."""

from math import comb

import pytest
import torch

from kmfbench import controllers, episode
from kmfbench.controllers.kmf import KMF
from kmfbench.robots import registry

F64 = torch.float64


def test_kmf_paper_keeps_the_papers_structure():
    ctrl = controllers.make("kmf-paper")
    p = ctrl.params
    assert isinstance(ctrl, KMF)
    assert p.model.k == 4 and p.model.k_over_actuators is None  # "k = 4 nearest neighbours" (Section 5)
    assert p.model.neighbours == "pose"  # nearest observations, not the latest
    assert p.model.combine == "averaged" and p.model.averaging in (None, "per_point")  # eqs. 26-28, equal weights
    assert p.discovery == "move"  # eq. 17, counted as steps
    assert p.explore.kind == "random" and p.explore.excite == 0  # eq. 18 primitives only
    assert p.fit.lbfgs_iters > 0 and p.fit.proximal == 0  # DQreg by L-BFGS, as printed
    assert p.damping.action == 0 and p.damping.posture == 0 and p.escape.distance is None
    assert controllers.make("kmf-paper", {"model": {"combine": "fused"}}).params.model.combine == "fused"


def test_the_presets_have_their_true_names_and_the_old_name_warns():
    assert set(controllers.PRESETS) == {"kmf", "kmf-paper", "screws", "broyden", "oracle", "oracle-servo",
                                        "oracle-broyden"}
    with pytest.warns(FutureWarning, match="'kmf-local' is now called 'kmf'"):
        old = controllers.make("kmf-local")
    assert old.params == controllers.make("kmf").params and isinstance(old, KMF)
    from kmfbench.controllers.screws import Screws

    screws = controllers.make("screws")
    assert isinstance(screws, Screws) and not isinstance(screws, KMF)


def one_sided_fisher(k1: int, k2: int, n: int) -> float:
    """P(successes of the first >= k1 | the total) for two groups of n (hypergeometric)."""
    total = k1 + k2
    den = comb(2 * n, total)
    return sum(comb(n, a) * comb(n, total - a) for a in range(k1, min(n, total) + 1)) / den


@pytest.mark.slow  # 2 x 30 episodes of up to 150 steps; each preset reaching, quicker: tests/test_kmf.py
def test_tuned_kmf_beats_kmf_paper_on_a_fixed_robustness_set():
    robot = registry.load("kmf9")
    n = 30
    g = torch.Generator().manual_seed(2024)
    q_t = 2 * torch.rand(n, 9, generator=g, dtype=F64) - 1
    pts = ["link_3", "link_6", "link_9"]

    def successes(name):
        ep = episode.Episodes(robot=robot, points=pts, q0=torch.zeros(n, 9, dtype=F64),
                              targets=robot.fk(q_t, pts), seeds=list(range(n)), budget=150)
        return int(episode.run(ep, controllers.make(name)).success.sum())

    tuned, paper = successes("kmf"), successes("kmf-paper")
    assert tuned >= 0.9 * n
    assert tuned > paper and one_sided_fisher(tuned, paper, n) < 0.01, (tuned, paper)

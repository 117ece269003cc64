"""The report's statistics against published worked examples, and what its tables claim.

Sources of the expected values:

- Wilson score interval: R. G. Newcombe, "Two-sided confidence intervals for the single
  proportion: comparison of seven methods", Statistics in Medicine 17 (1998) 857-872,
  Table I, method 3 (score interval without continuity correction).
- Difference of two independent proportions: R. G. Newcombe, "Interval estimation for
  the difference between independent proportions: comparison of eleven methods",
  Statistics in Medicine 17 (1998) 873-890, Table II, method 10 (the hybrid score
  interval from the two Wilson intervals).

Both tables print four decimals.
"""

import math
import statistics

import pandas as pd
import pytest
import yaml

from kmfbench import report
from kmfbench.studies.schema import Reference

# (k, n, lower, upper): Newcombe (1998a), Table I, method 3
WILSON_TABLE_I = [
    (81, 263, 0.2553, 0.3662),
    (15, 148, 0.0624, 0.1605),
    (0, 20, 0.0000, 0.1611),
    (1, 29, 0.0061, 0.1718),
    (29, 29, 0.8830, 1.0000),
]

# (k1, n1, k2, n2, lower, upper) for k1/n1 - k2/n2: Newcombe (1998b), Table II, method 10
NEWCOMBE_TABLE_II = [
    (56, 70, 48, 80, 0.0524, 0.3339),
    (9, 10, 3, 10, 0.1705, 0.8090),
    (5, 56, 0, 29, -0.0381, 0.1926),
    (0, 10, 0, 20, -0.1611, 0.2775),
    (0, 10, 0, 10, -0.2775, 0.2775),
    (10, 10, 0, 20, 0.6791, 1.0000),
    (10, 10, 0, 10, 0.6075, 1.0000),
]


def test_z_is_the_975_percent_normal_quantile():
    assert report.Z95 == pytest.approx(statistics.NormalDist().inv_cdf(0.975), abs=1e-12)


@pytest.mark.parametrize("k, n, lo, hi", WILSON_TABLE_I)
def test_wilson_interval_matches_newcombe_table_i(k, n, lo, hi):
    got = report.wilson(k, n)
    assert got[0] == pytest.approx(lo, abs=5e-5)
    assert got[1] == pytest.approx(hi, abs=5e-5)


@pytest.mark.parametrize("k, n", [(81, 263), (15, 148), (1, 29), (7, 20), (19, 20)])
def test_wilson_limits_are_where_the_score_test_is_at_z(k, n):
    """The Wilson interval inverts the score test: at each limit p, |k/n - p| equals
    z * sqrt(p (1 - p) / n)."""
    for p in report.wilson(k, n):
        assert abs(k / n - p) == pytest.approx(report.Z95 * math.sqrt(p * (1 - p) / n), rel=1e-9)


def test_wilson_of_no_trials_is_undefined():
    assert all(math.isnan(x) for x in report.wilson(0, 0))


@pytest.mark.parametrize("k1, n1, k2, n2, lo, hi", NEWCOMBE_TABLE_II)
def test_newcombe_interval_matches_newcombe_table_ii(k1, n1, k2, n2, lo, hi):
    got = report.newcombe(k1, n1, k2, n2)
    assert got[0] == pytest.approx(lo, abs=5e-5)
    assert got[1] == pytest.approx(hi, abs=5e-5)
    assert got[0] <= k1 / n1 - k2 / n2 <= got[1]


def test_newcombe_interval_turns_with_the_order_of_the_proportions():
    lo, hi = report.newcombe(56, 70, 48, 80)
    lo2, hi2 = report.newcombe(48, 80, 56, 70)
    assert (lo2, hi2) == pytest.approx((-hi, -lo), abs=1e-15)


# ------------------------------------------------------------- what the report says


@pytest.mark.parametrize("controllers, preset, label, expected", [
    (None, "kmf", "kmf", True),
    (None, "kmf-paper", "kmf-paper-fused", True),
    (None, "broyden", "broyden", False),
    (None, "oracle", "kmf-like-oracle", False),  # a pattern looks at the preset, not the label
    (["kmf-paper"], "kmf-paper", "kmf-paper-averaged", True),
    (["kmf-paper"], "kmf", "kmf", False),
    (["fused"], "kmf-paper", "fused", True),  # a plain name may be a label
    (["broyden", "kmf"], "broyden", "broyden", True),
])
def test_a_reference_describes_the_controllers_it_names(controllers, preset, label, expected):
    given = {} if controllers is None else {"controllers": controllers}
    ref = Reference.model_validate({"source": "s", "metric": "steps", "values": [{"value": 1}], **given})
    assert ref.describes(preset, label) is expected


def fake_run(d, controllers, reference):
    """A run folder with two tasks per controller, without steps or joints files."""
    rows = []
    for c, (_, label) in enumerate(controllers):
        for t, task in enumerate(["near", "far"]):
            for seed in range(4):
                rows.append({"study": "fake", "cell": 2 * c + t, "robot": "kmf9", "controller": label,
                             "arrangement": "", "control_points": "link_3 link_9", "dof": 9, "task": task,
                             "seed": seed, "success": seed < 3, "steps": 10 + 5 * c + seed, "final_dist": 0.01,
                             "pos_err_mm": 5.0 + c, "rot_err_deg": 1.0, "explore_steps": 2})
    pd.DataFrame(rows).to_csv(d / "results.csv", index=False)
    target = {"targets": {"config": [0.1] * 9}}
    study = {"name": "fake", "budget": 40, "sigma": 0.03, "robots": ["kmf9"],
             "controllers": [{"name": n, "label": lab, "params": {}} for n, lab in controllers],
             "tasks": [{"name": "near", **target}, {"name": "far", **target}], "reference": reference}
    (d / "study.yaml").write_text(yaml.safe_dump(study))
    return d


def tables(text):
    """Each markdown table of a report as (header, rows)."""
    out, cur = [], []
    for line in text.splitlines() + [""]:
        if line.startswith("|"):
            cur.append([c.strip() for c in line.strip("|").split("|")])
        elif cur:
            out.append((cur[0], cur[2:]))
            cur = []
    return out


def section(text, title):
    return text.split(f"## {title}\n", 1)[1].split("\n## ", 1)[0]


def test_the_paper_column_stands_only_beside_the_controllers_it_describes(tmp_path):
    controllers = [("kmf-paper", "kmf-paper-fused"), ("kmf", "kmf"), ("broyden", "broyden"), ("oracle", "oracle")]
    ref = [{"source": "A table", "metric": "steps", "values": [{"match": {"task": "near"}, "value": 21}]},
           {"source": "A section", "metric": "success_rate", "values": [{"match": {}, "value": 0.82}]}]
    text = report.write_report(fake_run(tmp_path, controllers, ref)).read_text()
    beside = section(text, "Beside the published numbers")
    (header, rows), = tables(beside)
    assert header == ["source", "task", "paper", "kmf-paper-fused", "kmf"]
    # kmf-paper-fused, task near: seeds 0..3 take 10..13 steps (median 11.5), 3 of 4 succeed
    assert rows[0] == ["1", "near", "21 steps", "11.5 (75 %, 3/4)", "16.5 (75 %, 3/4)"]
    # success 3 of 4: the Wilson interval of the same counts, 0.3006 to 0.9544
    assert [round(x, 4) for x in report.wilson(3, 4)] == [0.3006, 0.9544]
    assert rows[1][:3] == ["2", "near", "82 %"] and rows[1][3] == "75 %, 3/4 [30, 95]"
    assert [r[1] for r in rows] == ["near", "near", "far"]
    assert "broyden" not in beside and "oracle" not in beside
    assert "82 %" not in section(text, "Cells") and "paper" not in tables(section(text, "Cells"))[0][0]
    assert "(beside kmf-paper-fused, kmf)" in beside


def test_a_reference_that_describes_no_cell_says_so(tmp_path):
    ref = [{"source": "Elsewhere", "metric": "steps", "controllers": ["oracle"], "values": [{"value": 3}]}]
    text = report.write_report(fake_run(tmp_path, [("kmf", "kmf"), ("broyden", "broyden")], ref)).read_text()
    beside = section(text, "Beside the published numbers")
    assert "describe none of its cells" in beside and "(beside no cell here)" in beside
    assert "3 steps" not in text


def test_no_table_is_printed_twice_and_errors_name_the_worst_point(tmp_path):
    # one cell per controller: the summary would repeat the cells table
    controllers = [("kmf", "kmf"), ("broyden", "broyden")]
    d = fake_run(tmp_path, controllers, [{"source": "S", "metric": "success_rate", "values": [{"value": 0.8}]}])
    res = pd.read_csv(d / "results.csv")
    res[res["task"] == "near"].to_csv(d / "results.csv", index=False)
    text = report.write_report(d).read_text()
    found = tables(text)
    bodies = [tuple(map(tuple, rows)) for _, rows in found]
    assert len(bodies) == len(set(bodies))
    for (h1, r1), (h2, r2) in ((a, b) for i, a in enumerate(found) for b in found[i + 1:]):
        shared = [c for c in h1 if c in h2 and c not in ("controller", "task", "robot")]
        if shared:
            def pick(h, r, cols=tuple(shared)):
                return {tuple(row[h.index(c)] for c in cols) for row in r}

            assert pick(h1, r1) != pick(h2, r2), (h1, h2)
    cells_header = tables(section(text, "Cells"))[0][0]
    assert "pos err mm, worst point" in cells_header and "rot err deg, worst point" in cells_header
    assert "worst control point" in section(text, "Cells")
    assert "its row under [Cells](#cells) is its summary" in section(text, "Summary")


def test_episode_stats_of_a_known_group():
    from kmfbench.report.statistics import episode_stats

    g = pd.DataFrame({"success": [True, True, True, False], "steps": [10, 20, 30, 150],
                      "pos_err_mm": [1.0, 2.0, 3.0, 90.0], "rot_err_deg": [0.1, 0.2, 0.3, 9.0],
                      "explore_steps": [2, 2, 4, 8]})
    s = episode_stats(g)
    assert s["episodes"] == 4 and s["success"] == 0.75
    assert (s["success_lo"], s["success_hi"]) == report.wilson(3, 4)
    assert (s["steps_q1"], s["steps_median"], s["steps_q3"]) == (17.5, 25.0, 60.0)  # linear interpolation
    assert s["steps_median_success"] == 20.0 and s["pos_err_mm"] == 2.5 and s["explore_steps"] == 4.0


def test_reference_values_match_cells_by_value_and_by_controller():
    from kmfbench.report.references import attach_reference, reference_matches

    table = pd.DataFrame({"controller": ["kmf", "oracle", "kmf", "paper-fused"], "dof": [2, 2, 3, 2],
                          "arrangement": ["1", "1", "1", "3"]})
    from kmfbench.studies.schema import Study

    study = Study.model_validate({
        "name": "s", "robots": ["kmf9"], "tasks": [{"name": "t", "targets": {"config": [0.1] * 9}}],
        "controllers": [{"name": "kmf"}, {"name": "oracle"}, {"name": "kmf-paper", "label": "paper-fused"}],
        "reference": [{"source": "T2", "metric": "steps", "values": [{"match": {"dof": 2}, "value": 21},
                                                                          {"match": {"dof": "3"}, "value": 35}]},
                           {"source": "T3", "metric": "success_rate",
                            "values": [{"match": {"arrangement": 3, "dof": 2}, "value": 0.8}]}]})
    # kmf* by default: the oracle row is described by no reference; "3" matches 3 and 3.0
    assert reference_matches(table, study) == [(0, 0, 0), (0, 0, 3), (0, 1, 2), (1, 0, 3)]
    out = attach_reference(table, study)  # where two describe a row, the first
    assert out["paper"][0] == 21 and math.isnan(out["paper"][1]) and out["paper"][2] == 35
    assert out["paper"][3] == 21 and out["paper_metric"].tolist() == ["steps", "", "steps", "steps"]


def test_the_failure_table_gives_the_failures_medians_beside_the_successes():
    import pandas as pd

    from kmfbench.report.loading import Run
    from kmfbench.report.tables import failure_table

    res = pd.DataFrame({"cell": [0] * 5 + [1] * 2, "controller": ["a"] * 5 + ["b"] * 2,
                        "success": [True, True, False, False, False, True, True],
                        "start_dist": [0.2, 0.4, 0.9, 0.7, 0.8, 0.3, 0.3],
                        "final_dist": [0.01, 0.02, 0.05, 0.07, 0.06, 0.01, 0.02],
                        "pos_err_mm": [5, 6, 90, 110, 100, 4, 4], "rot_err_deg": [1, 1, 2, 4, 3, 1, 1],
                        "discovery_steps": [9] * 7, "explore_steps": [1, 1, 3, 6, 0, 1, 1],
                        "control_steps": [10, 12, 138, 135, 141, 9, 9]})
    table = failure_table(Run(None, res, None, None, {}, {}), ["controller"])
    assert len(table) == 1  # cell 1 has no failure
    row = table.iloc[0]
    assert row["controller"] == "a" and row["failed"] == "3 of 5"
    assert row["start DQdist: failures / successes"] == "0.800 / 0.300"
    assert row["stalled at DQdist"] == "0.060" and row["stalled at mm, deg"] == "100, 3.0"
    assert row["discovery / explore / control steps"] == "9 / 3 / 138"
    assert failure_table(Run(None, res[res["cell"] == 1], None, None, {}, {}), ["controller"]) is None


def test_an_episode_that_ends_at_the_changes_step_ended_on_the_changed_robot():
    """The robot changes after 10 actuations (the kinematic world: the pose observed after the
    tenth is the changed robot's): 9 steps is before the change, 10 steps after it (0 steps
    of it), 14 steps after it (4 of them)."""
    import pandas as pd

    from kmfbench.report.loading import Run
    from kmfbench.report.tables import change_text

    res = pd.DataFrame({"controller": ["a"] * 4, "task": ["t"] * 4, "steps": [9, 10, 14, 40],
                        "success": [True, True, True, False]})
    header, rows = tables(change_text(Run(None, res, None, None, None, {}), {"t": 10}))[0]
    got = dict(zip(header, rows[0]))
    assert got["done before the change"] == "1"
    assert got["reached after it"] == "2 of 3"
    assert got["steps after it, successes"] == "2"  # the median of 0 and 4


def test_the_report_says_which_traces_each_cell_kept_from_the_files():
    """traces: auto, cell 0 small (every episode's steps), cell 1 large (quartiles and its
    first 3 episodes' steps): the report's line says so, from the files alone."""
    import pandas as pd

    from kmfbench.report.assembly import traces_text
    from kmfbench.report.loading import Run
    from kmfbench.studies.schema import Study

    study = Study(name="s", robots=["kmf9"], controllers=[{"name": "kmf"}], traces="auto",
                  tasks=[{"name": "t", "targets": {"config": [0.1] * 9}}])
    results = pd.DataFrame({"cell": [0] * 5 + [1] * 8})
    steps = pd.DataFrame({"cell": [0] * 5 + [1] * 3, "seed": [0, 1, 2, 3, 4, 0, 1, 2]})
    summary = pd.DataFrame({"cell": [1, 1]})
    assert traces_text(Run(None, results, steps, None, study, {}, summary)) == (
        "Per-step traces (`traces: auto`): every episode's steps for 1 of 2 cells (`steps.csv`); per-step "
        "quartiles for 1 of 2 cells (`steps_summary.csv`), with the steps of their first 3 episodes.")
    assert traces_text(Run(None, results, steps, None, study, {}, None)).endswith(
        "every episode's steps for every cell (`steps.csv`).")
    assert traces_text(Run(None, results, None, None, study, {}, None)) == "No per-step traces (`traces: auto`)."


# ------------------------------------------------------------- success rates as text


@pytest.mark.parametrize("k, n, text", [
    (200, 200, "100 %"),
    (1, 1, "100 %"),
    (199, 200, "99.5 %, 199/200"),
    (1999, 2000, "99.95 %, 1999/2000"),
    (176, 200, "88 %, 176/200"),
    (0, 50, "0 %, 0/50"),
    (1, 1000, "0.1 %, 1/1000"),
    (1, 3, "33 %, 1/3"),
    (9995, 10000, "99.95 %, 9995/10000"),
    (1, 20001, "0.005 %, 1/20001"),
])
def test_a_success_rate_reads_100_only_when_every_episode_succeeded(k, n, text):
    from kmfbench.report.statistics import success_text

    assert success_text(k, n) == text


@pytest.mark.parametrize("x, text", [
    (1.0, "100"), (1 - 1e-12, "100"), (0.0, "0"), (1e-12, "0"), (0.88, "88"),
    (0.9991, "99.9"), (0.99951, "99.95"), (0.9996, "99.96"), (0.00018, "0.02"), (0.0049, "0.5"),
    (float("nan"), "-"),
])
def test_an_interval_end_reads_100_only_at_1_and_0_only_at_0(x, text):
    from kmfbench.report.statistics import percent

    assert percent(x) == text


def nearly_all_run(d, outcomes, reference=()):
    """A run folder of one task per controller: ``outcomes`` maps each (preset, label) to its
    (successes, episodes); the first seeds succeed."""
    rows = []
    for c, ((_, label), (k, n)) in enumerate(outcomes.items()):
        for seed in range(n):
            rows.append({"study": "nearly", "cell": c, "robot": "kmf9", "controller": label, "arrangement": "",
                         "control_points": "link_9", "dof": 9, "task": "t", "seed": seed, "success": seed < k,
                         "steps": 10 + seed % 7 if seed < k else 40, "final_dist": 0.01, "pos_err_mm": 5.0,
                         "rot_err_deg": 1.0, "explore_steps": 2})
    pd.DataFrame(rows).to_csv(d / "results.csv", index=False)
    study = {"name": "nearly", "budget": 40, "sigma": 0.03, "robots": ["kmf9"],
             "controllers": [{"name": n, "label": lab, "params": {}} for n, lab in outcomes],
             "tasks": [{"name": "t", "targets": {"config": [0.1] * 9}}], "reference": list(reference)}
    (d / "study.yaml").write_text(yaml.safe_dump(study))
    return d


def test_a_report_shows_one_failure_in_200_and_never_reads_100_for_it(tmp_path):
    """kmf 200 of 200, broyden 199 of 200 (Wilson 0.9722 to 0.9991): every table that prints
    broyden's success rate gives its count, and none of them reads 100 for it."""
    outcomes = {("kmf", "kmf"): (200, 200), ("broyden", "broyden"): (199, 200)}
    ref = [{"source": "S", "metric": "success_rate", "controllers": ["kmf", "broyden"], "values": [{"value": 0.9}]},
           {"source": "T", "metric": "steps", "controllers": ["kmf", "broyden"], "values": [{"value": 12}]}]
    text = report.write_report(nearly_all_run(tmp_path, outcomes, ref)).read_text()
    assert [round(x, 4) for x in report.wilson(199, 200)] == [0.9722, 0.9991]

    (header, rows), = tables(section(text, "Cells"))
    got = {r[header.index("controller")]: r[header.index("success [95% CI]")] for r in rows}
    assert got == {"kmf": "100 % [98, 100]", "broyden": "99.5 %, 199/200 [97, 99.9]"}

    (header, rows), = tables(section(text, "Against kmf"))
    assert [r[header.index("success")] for r in rows] == ["99.5 %, 199/200"]

    (header, rows), = tables(section(text, "Beside the published numbers"))
    beside = {r[header.index("source")]: r[header.index("broyden")] for r in rows}
    assert beside == {"1": "99.5 %, 199/200 [97, 99.9]", "2": "13 (99.5 %, 199/200)"}
    assert rows[0][header.index("kmf")] == "100 % [98, 100]"

    for title in ("Cells", "Against kmf", "Beside the published numbers"):
        for _, rows in tables(section(text, title)):
            for r in rows:
                if "broyden" in r:
                    assert not any(c == "100" or c.startswith("100 ") or "100]" in c or "(100" in c
                                   for c in r), (title, r)


def test_the_table_around_a_change_gives_the_count_where_not_all_succeeded():
    from kmfbench.report.loading import Run
    from kmfbench.report.tables import change_text

    res = pd.DataFrame({"controller": ["a"] * 200, "task": ["t"] * 200, "steps": [5] * 199 + [40],
                        "success": [True] * 199 + [False]})
    header, rows = tables(change_text(Run(None, res, None, None, None, {}), {"t": 10}))[0]
    assert dict(zip(header, rows[0]))["success [95% CI]"] == "99.5 %, 199/200 [97, 99.9]"

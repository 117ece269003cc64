"""kmfbench tune: equal budgets on a tuning split, seeded, resumable; splits checked; tuned.yaml used."""

from __future__ import annotations

import pandas as pd
import pytest
import yaml

from kmfbench.studies import plan as planning

from .clirun import cli

STUDY = {
    "name": "tiny-fair", "robots": ["kmf9"], "budget": 40, "sigma": 0.03,
    "controllers": [{"name": "kmf"}, {"name": "broyden"}, {"name": "oracle-servo"}],
    "tasks": [{"name": "reach", "targets": {"random": {"count": 10}}}],
    "split": {"tune": {"robots": ["kmf9"], "seed": 1, "count": 3},
              "test": {"robots": ["kmf9", "ur5"], "seed": 2, "count": 2}},
}


def write(tmp_path, **change):
    data = {**STUDY, **change}
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_tune_is_seeded_equal_for_every_controller_and_its_parameters_are_what_a_study_runs(tmp_path):
    study = write(tmp_path)
    runs = []
    for out in ("a", "b"):
        code, stdout, err = cli("tune", study, "--trials", 2, "--out", tmp_path / out)
        assert code == 0, err
        runs.append(yaml.safe_load((tmp_path / out / "tuned.yaml").read_text()))
    a, b = runs
    assert a["controllers"] == b["controllers"]  # the same seed, the same trials and best parameters
    assert set(a["controllers"]) == {"kmf", "broyden"}  # the reference, which has the model, is not tuned
    for entry in a["controllers"].values():
        assert entry["trials"] == 2 and entry["episodes_per_trial"] == 3  # the same budget for each
        assert entry["objective"] <= entry["objective_at_preset"]  # trial 0 is the preset's own values
    assert a["split"] == {"robots": ["kmf9"], "seed": 1, "count": 3}
    # a study names the tuned parameters; its own params stay on top
    tuned = dict(STUDY, controllers=[{"name": "kmf", "tuned": "a/tuned.yaml", "params": {"max_action": 0.1}},
                                     {"name": "broyden", "tuned": "a/tuned.yaml"}])
    path = tmp_path / "t.yaml"
    path.write_text(yaml.safe_dump(tuned))
    p = planning.plan(path)
    kmf, broyden = p.params
    assert kmf.step == a["controllers"]["kmf"]["params"]["step"] and kmf.max_action == 0.1
    assert broyden.damping == a["controllers"]["broyden"]["params"]["damping"]
    # a tune stopped resumes from its storage: asking for more trials adds only the missing ones
    code, _, err = cli("tune", study, "--trials", 3, "--out", tmp_path / "a")
    assert code == 0, err
    more = yaml.safe_load((tmp_path / "a" / "tuned.yaml").read_text())
    assert all(e["trials"] == 3 for e in more["controllers"].values())
    assert err.count("trial 3/3") == 2 and "trial 1/3" not in err


def test_run_runs_the_test_split_on_its_own_robots_and_seed(tmp_path):
    study = write(tmp_path)
    code, _, err = cli("run", study, "--out", tmp_path / "out")
    assert code == 0, err
    r = pd.read_csv(tmp_path / "out" / "results.csv")
    assert set(r["robot"]) == {"kmf9", "ur5"} and len(r) == 2 * 3 * 2
    tune = planning.plan(study, part="tune")
    assert {c.robot for c in tune.cells} == {"kmf9"} and tune.study.seed == 1
    assert {c.n_episodes for c in tune.cells} == {3}


@pytest.mark.parametrize("change, field, words", [
    ({"split": {"tune": {"robots": ["kmf9"], "seed": 1}, "test": {"robots": ["kmf9", "ur5"], "seed": 1}}},
     "split.test.seed", "the tuning split's"),
    ({"split": {"tune": {"robots": ["kmf9", "ur5"], "seed": 1}, "test": {"robots": ["ur5"], "seed": 2}}},
     "split.test.robots", "holds out no robot"),
    ({"split": {"tune": {"robots": ["kmf9"], "seed": 1}, "test": {"robots": ["ur5"], "sed": 2}}},
     "split.test", "sed"),
    ({"controllers": [{"name": "kmf", "tuned": "nowhere.yaml"}]}, "controllers[0].tuned", "no such file"),
])
def test_bad_splits_and_tuned_files_are_refused_naming_the_field(tmp_path, change, field, words):
    study = write(tmp_path, **change)
    second = "tune" if "split" in change else "run"  # tune does not read a tuned file: run does
    for args in (("validate", study), (second, study, "--out", tmp_path / "out")):
        code, _, err = cli(*args)
        assert code == 2 and len(err.strip().splitlines()) == 1, err
        assert f": {field}" in err and words in err, err
    assert not (tmp_path / "out").exists()


def test_tune_refuses_no_split_no_trials_and_unequal_episodes(tmp_path):
    bare = {k: v for k, v in STUDY.items() if k != "split"}
    path = tmp_path / "bare.yaml"
    path.write_text(yaml.safe_dump(bare))
    code, _, err = cli("tune", path, "--out", tmp_path / "o1")
    assert code == 2 and ": split: " in err and "no split" in err
    code, _, err = cli("tune", write(tmp_path), "--trials", 0, "--out", tmp_path / "o2")
    assert code == 2 and "--trials" in err
    fewer = write(tmp_path, controllers=[{"name": "kmf", "episodes": 1}, {"name": "broyden"}])
    code, _, err = cli("tune", fewer, "--out", tmp_path / "o3")
    assert code == 2 and "controllers[0].episodes" in err and "same budget" in err
    for o in ("o1", "o2", "o3"):
        assert not (tmp_path / o / "tuned.yaml").exists()


def test_tune_leaves_the_rows_that_run_a_tune_alone(tmp_path):
    """A controller that names a tuned.yaml (the rows that run a tune's result) is not tuned, and
    its file is not read on the tuning split (it may not exist before the tune that writes it)."""
    study = write(tmp_path, controllers=[{"name": "kmf", "label": "kmf-tuned", "tuned": "later/tuned.yaml"},
                                         {"name": "broyden"}])
    code, _, err = cli("tune", study, "--trials", 1, "--out", tmp_path / "later")
    assert code == 0, err
    data = yaml.safe_load((tmp_path / "later" / "tuned.yaml").read_text())
    assert list(data["controllers"]) == ["broyden"]
    code, _, err = cli("validate", study)  # now the file exists: kmf-tuned has no entry of its own
    assert code == 2 and "controllers[0].tuned" in err and "no tuned parameters of 'kmf-tuned'" in err


def test_the_fair_study_runs_the_tuned_parameters_it_ships():
    """fair.yaml: one set for every world, tuned on the union of the three worlds' tuning cells
    (3 robots x 2 arrangements x 3 worlds x 8 targets = 144 episodes a trial); fair-per-world.yaml:
    a set per world (48 episodes a trial in each); the same 40 trials for every controller."""
    from importlib import resources

    def shipped(name):
        return yaml.safe_load((resources.files("kmfbench") / "data" / "tuned" / f"{name}.yaml").read_text())

    union, per = shipped("fair"), shipped("fair-per-world")
    p = planning.plan("fair")
    assert union["split"] == per["split"] == p.study.split.tune.model_dump()
    assert per["per"] == "world" and union["per"] is None
    assert set(union["controllers"]) == set(per["controllers"]) == {"kmf", "broyden", "kmf-paper"}
    for name in ("kmf", "broyden", "kmf-paper"):
        entry = union["controllers"][name]
        assert entry["trials"] == union["trials_per_controller"] == 40
        assert entry["episodes_per_trial"] == 144  # the same budget for each
        values = per["controllers"][name]["values"]
        assert set(values) == {"kinematic", "nuisances", "physics"}
        assert {(v["trials"], v["episodes_per_trial"]) for v in values.values()} == {(40, 48)}
        for c in p.cells:
            if c.label == f"{name}-tuned":
                assert c.params.step == entry["params"]["step"]
            elif c.label == f"{name}-per-world":
                assert c.params.step == values[c.sweep["world"]]["params"]["step"]
            elif c.label == name:
                assert c.params.step not in (entry["params"]["step"], values[c.sweep["world"]]["params"]["step"])


def test_tune_per_sweep_axis_gives_each_value_its_own_parameters_and_a_study_runs_them(tmp_path):
    study = write(tmp_path, sweep={"world": {"values": {"plain": {}, "noisy": {"noise.mm": 1.0}}}},
                  controllers=[{"name": "kmf"}, {"name": "broyden"}])
    code, _, err = cli("tune", study, "--trials", 2, "--per", "world", "--controller", "kmf",
                       "--out", tmp_path / "per")
    assert code == 0, err
    data = yaml.safe_load((tmp_path / "per" / "tuned.yaml").read_text())
    assert data["per"] == "world" and list(data["controllers"]) == ["kmf"]  # only the one asked for
    entry = data["controllers"]["kmf"]
    assert entry["per"] == "world" and set(entry["values"]) == {"plain", "noisy"}
    for v in entry["values"].values():
        assert v["trials"] == 2 and v["episodes_per_trial"] == 3  # each value's own cells, the same budget
    assert "kmf (world = noisy): trial 2/2" in err
    # the row that runs it takes, in each cell, the parameters of its cell's value
    ran = dict(STUDY, sweep={"world": {"values": {"plain": {}, "noisy": {"noise.mm": 1.0}}}},
               controllers=[{"name": "kmf", "label": "kmf-per-world", "tuned": "per/tuned.yaml"}])
    path = tmp_path / "ran.yaml"
    path.write_text(yaml.safe_dump(ran))
    entry["values"]["noisy"]["params"]["step"] = 0.123  # (the same seed: each value meets the same candidates)
    (tmp_path / "per" / "tuned.yaml").write_text(yaml.safe_dump(data))
    p = planning.plan(path)
    for c in p.cells:
        assert c.params.step == entry["values"][c.sweep["world"]]["params"]["step"]
    assert {c.params.step for c in p.cells if c.sweep["world"] == "noisy"} == {0.123}
    # a study without the axis cannot run it; an unknown axis or controller is refused
    bare = tmp_path / "bare.yaml"
    bare.write_text(yaml.safe_dump(dict(ran, sweep={})))
    code, _, err = cli("validate", bare)
    assert code == 2 and "controllers[0].tuned" in err and "tuned per world" in err
    for args, field in ((("--per", "wrold"), "--per"), (("--controller", "kmf-x"), "--controller")):
        code, _, err = cli("tune", study, "--trials", 1, *args, "--out", tmp_path / "bad")
        assert code == 2 and f": {field}: " in err, err
        assert not (tmp_path / "bad" / "tuned.yaml").exists()

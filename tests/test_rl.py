"""Reinforcement-learning baselines (docs/rl.md): `kmfbench train` writes one policy per robot and
task and trained.yaml, deterministically; the `sb3` controller sees in the episode runner what
the environment gives the policy; a study's `trained:` runs each cell's policy and records its
training interactions; SB3's same-step autoreset. The tests that train or run a policy need
stable-baselines3 (the optional extra `rl`) and are skipped without it; the others (bad input,
the planner's resolution, no stable-baselines3 at import) run everywhere."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import torch
import yaml

from kmfbench import controllers, episode
from kmfbench.rl import TRAIN_SEED_OFFSET
from kmfbench.studies import plan as planning

from .clirun import cli, loaded_after

STEPS, ENVS, BUDGET = 2000, 8, 30  #: PPO's rollouts are 128 steps of each sub-environment: 2 x 1,024
STUDY = {"name": "rl-kmf9", "seed": 3, "robots": ["kmf9"], "budget": BUDGET,
         "controllers": [{"name": "broyden"}, {"name": "sb3", "trained": "trained/trained.yaml"},
                         {"name": "sb3", "label": "sb3-sealed", "trained": "trained/trained.yaml", "sealed": True}],
         "tasks": [{"name": "ee", "targets": {"random": {"count": 3}}}]}


def write(path: Path, data: dict) -> Path:
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


@pytest.fixture(scope="module")
def sb3():
    return pytest.importorskip("stable_baselines3")


@pytest.fixture(scope="module")
def trained(sb3, tmp_path_factory):
    """The study and its PPO policy, trained by the command line (kmf9, end effector, budget 30)."""
    root = tmp_path_factory.mktemp("rl")
    study = write(root / "study.yaml", STUDY)
    code, out, err = cli("train", study, "--algo", "ppo", "--steps", STEPS, "--envs", ENVS, "--out", root / "trained")
    assert code == 0, out + err
    return study, root / "trained", yaml.safe_load((root / "trained" / "trained.yaml").read_text())


def held_out_observations(args: dict, seeds: list[int]) -> np.ndarray:
    from kmfbench.gym.env import ReachEnv

    env = ReachEnv(**args)
    return np.stack([env.reset(seed=s)[0] for s in seeds])


def test_train_writes_each_policy_and_trained_yaml(trained):
    study, out, data = trained
    assert {k: data[k] for k in ("study", "algorithm", "steps", "seed", "envs", "max_action", "actions")} == \
        {"study": "rl-kmf9", "algorithm": "ppo", "steps": STEPS, "seed": 0, "envs": ENVS, "max_action": 0.2,
         "actions": "unit"}
    assert data["split"] == {"part": "study", "robots": ["kmf9"], "seed": 3,
                             "first_episode_seed": TRAIN_SEED_OFFSET + 3}
    assert data["wall_s"] > 0 and "commit" in data and "reward" in data and "objective" in data
    [p] = data["policies"]
    assert {k: p[k] for k in ("robot", "task", "world", "sweep", "points", "policy")} == \
        {"robot": "kmf9", "task": "ee", "world": "kinematic", "sweep": {}, "points": ["link_9"],
         "policy": "kmf9-ee.zip"}
    assert p["interactions"] == 2 * 128 * ENVS == data["interactions"]  # whole rollouts: at least the steps asked
    # every episode ends within the budget: the episodes that ended account for all but the last ones under way
    assert p["episodes"] * BUDGET >= p["interactions"] - ENVS * BUDGET and 0 <= p["successes"] <= p["episodes"]
    assert sorted(f.name for f in out.iterdir()) == ["kmf9-ee.zip", "trained.yaml"]  # nothing left half-written


def test_the_same_seed_trains_the_same_policy(trained, tmp_path):
    from stable_baselines3 import PPO

    from kmfbench.rl.train import env_arguments

    study, out, _ = trained
    args = env_arguments(planning.plan(study).cells[0])
    obs = held_out_observations(args, [7, 8, 9, 10])
    actions = {}
    for label, seed, folder in (("first", 0, out), ("again", 0, tmp_path / "a"), ("seed 1", 1, tmp_path / "b")):
        if folder != out:
            code, o, e = cli("train", study, "--steps", STEPS, "--envs", ENVS, "--seed", seed, "--out", folder)
            assert code == 0, o + e
        actions[label] = PPO.load(folder / "kmf9-ee.zip", device="cpu").predict(obs, deterministic=True)[0]
    assert np.array_equal(actions["first"], actions["again"])
    assert not np.array_equal(actions["first"], actions["seed 1"])  # the seed matters: the check above can fail


class Recorder(controllers.Controller):
    """Wraps a controller; keeps what it commands."""

    Params = controllers.Params

    def __init__(self, inner):
        self.inner, self.commands = inner, []

    def reset(self, obs, targets, ctx):
        self.inner.reset(obs, targets, ctx)

    def act(self, obs, active):
        cmd, phase = self.inner.act(obs, active)
        self.commands.append(cmd[0].clone())
        return cmd, phase

    def observe(self, obs, applied, active):
        self.inner.observe(obs, applied, active)


def test_the_sb3_controller_acts_as_the_policy_on_the_environments_observation(trained):
    """A held-out seed: the environment stepped by ``policy.predict`` on its observations, and
    the sb3 controller in the episode runner on the same episode, command the same increments
    step for step, and end alike. The policy acts in [-1, 1] (``kmfbench train``'s ``unit``): its
    action times the bound is the increment."""
    from kmfbench.gym.env import ReachEnv
    from kmfbench.rl.train import env_arguments

    study, out, _ = trained
    policy = out / "kmf9-ee.zip"
    model = controllers.lookup("sb3")[0](controllers.params_for("sb3", {"policy": str(policy), "actions": "unit"}))
    args = env_arguments(planning.plan(study).cells[0])
    env = ReachEnv(**args)
    seed = 5
    obs, _ = env.reset(seed=seed)
    from kmfbench.controllers.sb3 import load_policy

    sb3_model = load_policy(policy, "ppo")
    env_actions, done = [], False
    while not done:
        a = sb3_model.predict(obs, deterministic=True)[0]
        env_actions.append(np.clip(a.astype(np.float64), -1.0, 1.0) * 0.2)
        obs, _, terminated, truncated, info = env.step(env_actions[-1])
        done = terminated or truncated
    rec = Recorder(model)
    res = episode.run(env.study.episodes([seed]), rec)
    assert len(env_actions) == int(res.steps[0]) == info["steps"] > 1
    assert np.array_equal(np.stack(env_actions), torch.stack(rec.commands).numpy())
    assert float(res.final_dist[0].max()) == pytest.approx(info["dist"], abs=1e-12)
    assert bool(res.success[0]) == info["success"]


def test_the_adapter_resets_an_ended_episode_in_the_same_step(sb3):
    """SB3's semantics: the step that ends an episode returns the next episode's first
    observation, the last one in ``terminal_observation`` and ``TimeLimit.truncated`` true where
    the budget ended it; sub-environment i runs seeds s + i, then s + i + N."""
    from kmfbench.gym.env import ReachEnv
    from kmfbench.gym.vector import ReachVectorEnv
    from kmfbench.rl.vec_env import ReachSb3VecEnv

    args = {"robot": "kmf9", "budget": 3, "control_points": ["link_9"]}
    venv = ReachSb3VecEnv(ReachVectorEnv(2, **args), seed=40)
    single = ReachEnv(**args)
    assert np.array_equal(venv.reset(), np.stack([single.reset(seed=s)[0] for s in (40, 41)]))
    action = np.full((2, 9), 0.01, dtype=np.float32)
    for step in range(3):
        obs, rewards, dones, infos = venv.step(action)
        assert dones.tolist() == [step == 2] * 2
    assert venv.episodes == 2 and venv.interactions == 6
    for i, s in enumerate((40, 41)):
        single.reset(seed=s)
        for _ in range(3):
            final, _, terminated, truncated, _ = single.step(action[i])
        assert truncated and not terminated
        assert infos[i]["TimeLimit.truncated"] is True and np.array_equal(infos[i]["terminal_observation"], final)
        assert np.array_equal(obs[i], single.reset(seed=s + 2)[0])  # the next seed of its sequence, at once
    obs, _, dones, infos = venv.step(action)
    assert dones.tolist() == [False, False] and infos == [{}, {}]


def test_a_unit_adapter_scales_its_actions_by_the_bound(sb3):
    """``unit=True``: the algorithm's space is [-1, 1] and its action a steps the world as a x
    max_action (beyond 1, as the bound): the same observations and rewards as the box adapter
    stepped by those increments."""
    from kmfbench.gym.vector import ReachVectorEnv
    from kmfbench.rl.vec_env import ReachSb3VecEnv

    args = {"robot": "kmf9", "budget": 5, "control_points": ["link_9"], "max_action": 0.1}
    unit, box = (ReachSb3VecEnv(ReachVectorEnv(2, **args), seed=7, unit=u) for u in (True, False))
    assert (unit.action_space.low.min(), unit.action_space.high.max()) == (-1.0, 1.0)
    assert box.action_space.high.max() == pytest.approx(0.1)
    unit.reset(), box.reset()
    a = np.random.default_rng(0).uniform(-1.5, 1.5, (2, 9)).astype(np.float32)
    o1, r1, _, _ = unit.step(a)
    o2, r2, _, _ = box.step(np.clip(a.astype(np.float64), -1, 1) * 0.1)
    assert np.array_equal(o1, o2) and np.array_equal(r1, r2)
    o3, _, _, _ = box.step(a)  # the unit action taken as an increment: clipped at 0.1, another pose
    assert not np.array_equal(o1, o3)


@pytest.mark.slow  # a run of three controllers, one sealed
def test_a_study_with_trained_runs_and_records_the_training_interactions(trained, tmp_path):
    study, _, data = trained
    code, out, err = cli("run", study, "--out", tmp_path / "run", "--executor", "local")
    assert code == 0, out + err
    rows = pd.read_csv(tmp_path / "run" / "results.csv")
    assert rows.groupby("controller").size().to_dict() == {"broyden": 3, "sb3": 3, "sb3-sealed": 3}
    a, b = (rows[rows.controller == c].reset_index() for c in ("sb3", "sb3-sealed"))
    assert a[["steps", "success", "final_dist"]].equals(b[["steps", "success", "final_dist"]])  # sealed alike
    resolved = yaml.safe_load((tmp_path / "run" / "study.yaml").read_text())
    assert resolved["controllers"][1]["params"]["trained_steps"] == data["interactions"] > 0
    meta = json.loads((tmp_path / "run" / "meta.json").read_text())
    sb3_cell = rows[rows.controller == "sb3"].cell.iloc[0]
    assert meta["cell_params"][str(sb3_cell)]["policy"] == str((study.parent / "trained" / "kmf9-ee.zip").resolve())
    report = (tmp_path / "run" / "report.md").read_text()
    assert "training interactions" in report and f"| {data['interactions']:,}" in report


def test_train_refuses_bad_input_with_one_line(tmp_path):
    study = write(tmp_path / "s.yaml", STUDY)
    refs = write(tmp_path / "refs.yaml", {**STUDY, "controllers": [{"name": "oracle"}]})
    for args, field in ((["--algo", "dqn"], "--algo"), (["--steps", "0"], "--steps"), (["--envs", "0"], "--envs"),
                        (["--actions", "tanh"], "--actions")):
        code, out, err = cli("train", study, *args, "--out", tmp_path / "out")
        assert code == 2 and err.startswith(f"error: {field}:") and len(err.strip().splitlines()) == 1, err
    code, out, err = cli("train", refs, "--out", tmp_path / "out")
    assert code == 2 and "controllers: nothing model-free to train on" in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "out" / "trained.yaml").exists()


def test_a_training_that_fails_leaves_no_trained_yaml_nor_policies(sb3, tmp_path, monkeypatch):
    """The second of two policies fails: neither the first policy nor trained.yaml is written."""
    from kmfbench.rl import train as training

    calls = []

    def fake(cell, algo, steps, seed, envs, first, path, unit):
        calls.append(cell.task.name)
        if len(calls) == 2:
            raise KeyboardInterrupt
        path.write_bytes(b"a policy")
        return {"interactions": 1, "episodes": 0, "successes": 0, "wall_s": 0.0}

    monkeypatch.setattr(training, "_train_one", fake)
    study = write(tmp_path / "s.yaml", {**STUDY, "tasks": [*STUDY["tasks"], {**STUDY["tasks"][0], "name": "ee2"}]})
    with pytest.raises(KeyboardInterrupt):
        training.train(study, tmp_path / "out", steps=10, echo=lambda line: None)
    assert calls == ["ee", "ee2"] and list((tmp_path / "out").iterdir()) == []


def _fake_trained(folder: Path, robot: str = "kmf9") -> None:
    folder.mkdir()
    (folder / "p.zip").write_bytes(b"not read when planning")
    write(folder / "trained.yaml", {"algorithm": "sac", "max_action": 0.1, "policies": [
        {"robot": robot, "task": "ee", "world": "kinematic", "sweep": {}, "points": ["link_9"], "policy": "p.zip",
         "interactions": 123}]})


def test_the_planner_gives_each_cell_its_policy_and_names_the_field_it_lacks(tmp_path):
    _fake_trained(tmp_path / "trained")
    p = planning.plan(write(tmp_path / "s.yaml", STUDY))
    cell = next(c for c in p.cells if c.label == "sb3")
    assert cell.params.policy == str((tmp_path / "trained" / "p.zip").resolve())
    assert (cell.params.algo, cell.params.max_action, cell.params.trained_steps) == ("sac", 0.1, 123)
    assert cell.params.actions == "box"  # a trained.yaml that says nothing of its actions acted in the box
    assert cell.controller.params["policy"] == cell.params.policy  # what a sealed controller is made from
    assert p.params[1].policy is None and p.params[1].trained_steps == 123  # the study's row: the total
    assert planning.plan(tmp_path / "s.yaml", part="tune").cells[1].params.policy is None  # train plans so
    bad = [({**STUDY, "robots": ["kmf9", "panda"]}, "controllers[1].trained", "no policy of panda"),
           ({**STUDY, "controllers": [{"name": "sb3"}]}, "controllers[0].params.policy", "give the policy"),
           ({**STUDY, "controllers": [{"name": "kmf", "trained": "trained/trained.yaml"}]}, "controllers[0].trained",
            "runs no trained policy"),
           ]
    for data, field, said in bad:
        code, out, err = cli("validate", write(tmp_path / "bad.yaml", data))
        assert code == 2 and f"{field}: " in err and said in err and len(err.strip().splitlines()) == 1, err


def test_nothing_imports_stable_baselines3_until_a_policy_is_trained_or_run(tmp_path):
    """kmfbench, its controllers (sb3's module too), the environments, the rl package, the command
    line's help and a study with sb3 planned: none imports stable-baselines3 (CI runs without it)."""
    _fake_trained(tmp_path / "trained")
    study = write(tmp_path / "s.yaml", STUDY)
    code = ("import kmfbench, kmfbench.controllers.sb3, kmfbench.gym, kmfbench.rl, kmfbench.cli\n"
            "from typer.testing import CliRunner\n"
            "from kmfbench.cli import app\n"
            "assert CliRunner().invoke(app, ['--help']).exit_code == 0\n"
            "assert CliRunner().invoke(app, ['train', '--help']).exit_code == 0\n"
            f"assert CliRunner().invoke(app, ['validate', {str(study)!r}]).exit_code == 0\n")
    assert loaded_after(code, ("stable_baselines3",)) == []


def test_a_policy_not_on_disk_is_listed_by_validate_and_refused_by_run(tmp_path):
    """trained.yaml lists the policy, its file is gone (the policies of a committed report are not
    committed): validate passes and names it, run exits 2 naming the field and writes nothing."""
    _fake_trained(tmp_path / "trained")
    (tmp_path / "trained" / "p.zip").unlink()
    study = write(tmp_path / "s.yaml", STUDY)
    code, out, err = cli("validate", study)
    missing = str((tmp_path / "trained" / "p.zip").resolve())
    assert code == 0 and "to train before it runs (1 files not on disk" in out, out + err
    assert f"controllers[1].trained: {missing}" in out
    code, out, err = cli("run", study, "--out", tmp_path / "run")
    assert code == 2 and len(err.strip().splitlines()) == 1, err
    assert "controllers[1].trained: " in err and f"no such policy file: {missing}" in err
    assert not (tmp_path / "run").exists()


def test_a_bundled_studys_trained_path_is_relative_to_the_current_folder(tmp_path, monkeypatch):
    """A bundled study is a read-only template: its relative trained: paths are the current
    folder's (where kmfbench train writes); any other study's are its own folder's."""
    from kmfbench.inputs import BUNDLED_STUDIES
    from kmfbench.studies.trained import trained_path

    assert trained_path("r/t.yaml", str(BUNDLED_STUDIES / "rl-baselines.yaml")) == Path("r/t.yaml")
    assert trained_path("r/t.yaml", str(tmp_path / "s.yaml")) == tmp_path / "r" / "t.yaml"
    monkeypatch.chdir(tmp_path)  # no reports/rl-baselines-trained/ here: six trained.yaml to write
    code, out, err = cli("validate", "rl-baselines")
    assert code == 0 and "to train before it runs (6 files not on disk" in out, out + err
    assert "controllers[3].trained: reports/rl-baselines-trained/ppo-1e4/trained.yaml (not written yet)" in out
    code, out, err = cli("run", "rl-baselines", "--out", tmp_path / "run")
    assert code == 2 and "controllers[3].trained: no such file: reports/rl-baselines-trained/ppo-1e4/trained.yaml " \
        "(and 5 more); train it with kmfbench train" in err, err
    assert not (tmp_path / "run").exists()

"""The gymnasium environments (kmfbench.gym, docs/gym.md): an environment's episode of seed s is
the study's episode of that seed, driven as the episode runner drives it; the vector
environment's sub-environments are single environments, autoreset included."""

from __future__ import annotations

import sys
import warnings
from pathlib import Path

import gymnasium
import numpy as np
import pytest
import torch
from gymnasium.utils.env_checker import check_env

import kmfbench.gym
from kmfbench import controllers, dq, episode, worlds
from kmfbench.errors import KmfbenchError
from kmfbench.gym import ENV_ID, ReachEnv, ReachVectorEnv
from kmfbench.studies import build
from kmfbench.studies import plan as planning

ROOT = Path(__file__).resolve().parents[1]
KMF9 = {"robot": "kmf9", "chain_fractions": [0.33, 0.67, 1.0]}
#: the warnings check_env gives every kmfbench environment: the dual parts are unbounded
KNOWN_WARNINGS = ("minimum value is -infinity", "maximum value is infinity")


def study_file(tmp_path: Path, seed: int, robot: str, extra: str = "") -> Path:
    """A study file, written out by hand, of the episode that an environment's seed names."""
    fractions = "[0.33, 0.67, 1.0]" if robot == "kmf9" else "[0.34, 0.67, 1.0]"
    path = tmp_path / f"reach-{seed}.yaml"
    path.write_text(f"name: mine\nseed: {seed}\nrobots: [{robot}]\ncontrollers: [{{name: kmf}}]\n"
                    f"tasks:\n  - name: reach\n    chain_fractions: {fractions}\n"
                    f"    targets: {{random: {{count: 1}}}}\ndevice: cpu\n{extra}")
    return path


def study_episode(tmp_path: Path, seed: int, robot: str = "kmf9", extra: str = ""):
    return build.episodes(planning.plan(study_file(tmp_path, seed, robot, extra)).cells[0], 0, 1)[0]


class Recorder:
    """A controller that hands its commands through, recording them and what it was shown."""

    def __init__(self, inner):
        self.inner, self.cmds, self.obs = inner, [], []
        self.needs_model, self.wants_structure = inner.needs_model, inner.wants_structure

    def reset(self, obs, targets, ctx):
        self.obs.append(obs.clone())
        self.targets = targets.clone()
        self.inner.reset(obs, targets, ctx)

    def act(self, obs, active):
        cmd, phase = self.inner.act(obs, active)
        self.cmds.append(cmd[0].clone())
        return cmd, phase

    def observe(self, obs, applied, active):
        self.obs.append(obs.clone())
        self.inner.observe(obs, applied, active)


def runner_trace(tmp_path, seed, robot, extra, budget, controller="broyden"):
    """A controller through the episode runner on the study's episode of ``seed``: its result
    and what it commanded and saw."""
    ep = study_episode(tmp_path, seed, robot, f"budget: {budget}\n{extra}")
    rec = Recorder(controllers.make(controller))
    return episode.run(ep, rec).cpu(), rec


def test_reset_meets_the_study_episode_of_its_seed(tmp_path):
    extra = "camera: random\nnoise: {mm: 1.0}\n"
    env = gymnasium.make(ENV_ID, **KMF9, camera="random", noise={"mm": 1.0})
    assert env.observation_space.shape == (2 * 3 * 8,) and env.action_space.shape == (9,)
    for seed in (0, 7):
        ep = study_episode(tmp_path, seed, extra=extra)
        world = worlds.build(ep)
        seen = torch.cat([world.observe().flatten(1), world.targets(ep.targets).flatten(1)], 1)
        obs, info = env.reset(seed=seed)
        assert np.array_equal(obs, seen[0].to(torch.float32).numpy())  # what the controller is shown, no more
        truth = dq.dist(world.poses(), ep.targets).amax(-1)
        assert info["seed"] == seed and info["steps"] == 0 and info["dist"] == float(truth[0])
    again, _ = env.reset()  # the seed after the last
    assert np.array_equal(again, env.reset(seed=8)[0])
    assert not np.array_equal(again, env.reset(seed=7)[0])
    fresh = gymnasium.make(ENV_ID, **KMF9, camera="random", noise={"mm": 1.0})
    assert np.array_equal(fresh.reset()[0], env.reset(seed=0)[0])  # 0 first


@pytest.mark.parametrize("robot, extra, kwargs, budget, seed, controller, end", [
    ("kmf9", "actuation: {gain_error: 0.1}\nnoise: {mm: 1.0}\n", {"actuation": {"gain_error": 0.1},
                                                                  "noise": {"mm": 1.0}}, 60, 5, "broyden", "reached"),
    ("tdcr3", "actuators: shuffled\n", {"actuators": "shuffled"}, 40, 1, "broyden", "reached"),
    ("kmf9", "world: physics\n", {"world": "physics"}, 6, 2, "broyden", "budget"),
    ("kmf9", "sigma: 0.02\nnoise: {mm: 8.0}\n", {"sigma": 0.02, "noise": {"mm": 8.0}}, 60, 5, "kmf", "stopped"),
], ids=["kmf9-nuisances", "tdcr3-shuffled", "kmf9-physics", "kmf9-stopped-on-noise"])
def test_a_controllers_commands_give_the_runners_episode(tmp_path, robot, extra, kwargs, budget, seed, controller,
                                                         end):
    """Every way an episode ends: reached, stopped (observed within sigma, truly not: no bonus)
    and the budget spent."""
    res, rec = runner_trace(tmp_path, seed, robot, extra, budget, controller)
    assert episode.end_reason(res, 0) == end
    fractions = KMF9["chain_fractions"] if robot == "kmf9" else [0.34, 0.67, 1.0]
    env = gymnasium.make(ENV_ID, robot=robot, chain_fractions=fractions, budget=budget, max_action=10.0,
                         success_bonus=5.0, **kwargs)
    obs, info = env.reset(seed=seed)
    assert info["dist"] == float(res.trace_dist[0, 0].max())
    worst = [float(dq.dist(o, rec.targets).amax(-1)[0]) for o in rec.obs]  # the observed worst distance
    for t, cmd in enumerate(rec.cmds, 1):
        obs, reward, terminated, truncated, info = env.step(cmd.numpy())
        assert info["dist"] == float(res.trace_dist[0, t].max()), t
        bonus = 5.0 if terminated and info["success"] else 0.0
        assert reward == worst[t - 1] - worst[t] + bonus, t
        if terminated or truncated:
            break
    assert info["steps"] == t == int(res.steps[0])
    assert (terminated, truncated) == (end != "budget", end == "budget")
    assert info["success"] == (end == "reached")
    assert info["dist"] == float(res.final_dist[0].max())
    assert info["pos_err_mm"] == float(res.final_pos_mm[0].max())
    assert info["rot_err_deg"] == float(res.final_rot_deg[0].max())


@pytest.mark.parametrize("kwargs", [
    KMF9,
    {**KMF9, "actuation": {"gain_error": 0.1, "backlash": 0.005}, "noise": {"mm": 1.0}, "camera": "random"},
    {"robot": "tdcr2", "chain_fractions": [0.5, 1.0], "budget": 20},
    {"robot": "kmf9", "world": {"name": "physics", "payload": 0.5}, "budget": 5},
], ids=["kinematic", "nuisances", "tdcr2", "physics"])
def test_the_environment_passes_gymnasiums_checker(kwargs):
    env = gymnasium.make(ENV_ID, **kwargs)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped)
    unexpected = [str(w.message) for w in caught if not any(k in str(w.message) for k in KNOWN_WARNINGS)]
    assert not unexpected, unexpected


@pytest.mark.parametrize("kwargs, field, words", [
    ({"robot": "kmf99"}, "robot", "did you mean 'kmf9'"),
    ({"worlds": "physics"}, None, "unknown argument 'worlds'"),
    ({"sigma": -1}, "sigma", "greater than 0"),
    ({"chain_fractions": [1.5]}, "chain_fractions", "(0, 1]"),
    ({"control_points": ["link_99"]}, "control_points[0]", "unknown link"),
    ({"world": {"name": "physics", "payload": 1e9}}, "world.payload", "1000"),
    ({"actuation": {"gain_eror": 0.1}}, "actuation", "did you mean 'gain_error'"),
    ({"low": 1.0, "high": 0.0}, "low", "above high"),
    ({"max_action": 0}, "max_action", "above 0"),
])
def test_bad_arguments_say_which_and_why(kwargs, field, words):
    with pytest.raises(KmfbenchError) as err:
        gymnasium.make(ENV_ID, **kwargs)
    assert err.value.source == ENV_ID and err.value.field == field and words in err.value.message


def test_actions_are_clipped_checked_and_an_ended_episode_needs_a_reset():
    env = ReachEnv(**KMF9, budget=2, max_action=0.1)
    env.reset(seed=3)
    big = [env.step(np.full(9, 5.0)) for _ in range(2)]
    env.reset(seed=3)
    clipped = [env.step(np.full(9, 0.1)) for _ in range(2)]
    assert [c[4] for c in clipped] == [b[4] for b in big] and clipped[0][4]["steps"] == 1
    assert (clipped[0][2], clipped[0][3]) == (False, False) and (clipped[1][2], clipped[1][3]) == (False, True)
    with pytest.raises(gymnasium.error.ResetNeeded):
        env.step(np.zeros(9))
    env.reset()
    for bad in (np.zeros(8), np.full(9, np.nan)):
        with pytest.raises(KmfbenchError, match="action"):
            env.step(bad)


def test_an_episode_that_starts_at_its_target_is_not_moved():
    env = ReachEnv(**KMF9, low=0.0, high=0.0, budget=5, success_bonus=2.0)  # the target: the start
    obs, info = env.reset(seed=0)
    res = episode.run(env.study.episodes([0]), controllers.make("broyden"))
    assert int(res.steps[0]) == 0 and bool(res.success[0]) and info["dist"] == 0.0
    after, reward, terminated, truncated, info = env.step(np.full(9, 0.2))
    assert np.array_equal(after, obs) and (reward, terminated, truncated) == (2.0, True, False)
    assert info["success"] and info["steps"] == 0


def test_the_vector_environment_is_its_single_environments(tmp_path):
    """Sub-environment 0 reaches its target (broyden's commands) and is reset while the others
    go on; every sub-environment gives what the single environment gives on its seeds."""
    res, rec = runner_trace(tmp_path, 4, "kmf9", "", 20)
    assert bool(res.success[0]) and int(res.steps[0]) < 19
    N, seed, kwargs = 3, 4, {**KMF9, "budget": 20, "max_action": 10.0}
    envs = gymnasium.make_vec(ENV_ID, num_envs=N, **kwargs)
    assert isinstance(envs, ReachVectorEnv)
    assert envs.metadata["autoreset_mode"] == gymnasium.vector.AutoresetMode.NEXT_STEP
    assert envs.observation_space.shape == (N, 48) and envs.action_space.shape == (N, 9)
    rng = np.random.default_rng(0)
    actions = rng.uniform(-0.2, 0.2, (24, N, 9))
    actions[:len(rec.cmds), 0] = np.stack([c.numpy() for c in rec.cmds])
    obs, info = envs.reset(seed=seed)
    trace = [(obs, None, None, None, info)]
    for a in actions:
        trace.append(envs.step(a))
    single = ReachEnv(**kwargs)
    for i in range(N):
        o, _ = single.reset(seed=seed + i)
        assert np.array_equal(o, trace[0][0][i])
        ended = False
        for t, a in enumerate(actions, 1):
            o_v, r_v, te_v, tr_v, info_v = trace[t]
            if ended:  # the next step starts the sub-environment's next seed, its action ignored
                o, inf = single.reset(seed=int(info_v["seed"][i]))
                r, te, tr = 0.0, False, False
            else:
                o, r, te, tr, inf = single.step(a[i])
            assert np.array_equal(o, o_v[i]) and r == r_v[i] and (te, tr) == (te_v[i], tr_v[i]), (i, t)
            assert inf["dist"] == info_v["dist"][i] and inf["seed"] == info_v["seed"][i], (i, t)
            ended = te or tr
    seeds = np.array([step[4]["seed"] for step in trace])
    assert seeds[-1].tolist() == [4 + N, 5 + N, 6 + N]  # each went on to its seed plus N
    assert seeds[int(res.steps[0]) + 1, 0] == 4 + N and seeds[int(res.steps[0]) + 1, 1] == 5  # 0 alone reset
    assert bool(trace[int(res.steps[0])][2][0]) and bool(trace[int(res.steps[0])][4]["success"][0])


def test_resetting_some_sub_environments_leaves_the_others():
    kwargs = {**KMF9, "budget": 10}
    a, b = ReachVectorEnv(3, **kwargs), ReachVectorEnv(3, **kwargs)
    a.reset(seed=0)
    b.reset(seed=0)
    acts = np.random.default_rng(1).uniform(-0.2, 0.2, (6, 3, 9))
    for t, act in enumerate(acts):
        if t == 3:
            obs, info = b.reset(seed=[None, 40, None], options={"reset_mask": np.array([False, True, False])})
            assert info["seed"][1] == 40 and info["_seed"].tolist() == [False, True, False]
        oa, ra, *_ = a.step(act)
        ob, rb, *_ = b.step(act)
        assert np.array_equal(oa[[0, 2]], ob[[0, 2]]) and np.array_equal(ra[[0, 2]], rb[[0, 2]]), t
    assert not np.array_equal(oa[1], ob[1])
    assert np.array_equal(b.step(acts[0])[0][1], _stepped(ReachEnv(**kwargs), 40, [*acts[3:], acts[0]]))


def _stepped(env, seed, actions):
    env.reset(seed=seed)
    for act in actions:
        obs = env.step(act[1])[0]
    return obs


def test_importing_the_package_registers_the_environment():
    tomllib = pytest.importorskip("tomllib") if sys.version_info >= (3, 11) else pytest.importorskip("tomli")
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    gymnasium.registry.pop(ENV_ID)
    kmfbench.gym.register_envs()
    spec = gymnasium.spec(ENV_ID)
    assert spec.entry_point == "kmfbench.gym.env:ReachEnv" and spec.vector_entry_point.endswith(":ReachVectorEnv")
    assert isinstance(gymnasium.make(f"kmfbench.gym:{ENV_ID}").unwrapped, ReachEnv)
    assert "gymnasium>=1,<2" in project["optional-dependencies"]["gym"]
    assert "gymnasium>=1,<2" in project["optional-dependencies"]["test"]

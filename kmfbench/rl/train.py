"""``kmfbench train``: one Stable-Baselines3 policy (PPO or SAC) per robot, task and episode-changing
sweep values of a study, on the episodes of its tuning split (docs/rl.md).

The study is planned on its tuning part (``split.tune``: its robots and seed; a study without
a split: its own robots and seed), its ``tuned:`` and ``trained:`` files unread. Each distinct
(robot, task, values of the sweep axes that change the episodes: its world, nuisances, control
points) of its model-free controllers' cells is one environment, ``ReachVectorEnv`` with the
cell's settings (its world and every nuisance, the task's control points, start, enabled
actuators, change and random targets' range), stepped in batched worlds through
:class:`~kmfbench.rl.vec_env.ReachSb3VecEnv`. Its episodes are those of seeds
``TRAIN_SEED_OFFSET + seed``, ``+ 1``, ... of the environment (above any study's seeds, so that
no training episode is one the study runs); the algorithm's ``seed`` sets its own streams.

It writes into the output folder each policy, ``<robot>-<task>[-<sweep values>].zip``, and
``trained.yaml`` (the algorithm, the interactions asked and spent, the seeds, the commit, the
wall time, the split and per policy its file and the interactions its training spent), all at
the end: a training stopped or failed leaves no ``trained.yaml`` (nor policies) of its own.
"""

from __future__ import annotations

import re
import shutil
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any, get_args

import yaml

from kmfbench import controllers
from kmfbench.controllers.params import Sb3Params
from kmfbench.errors import KmfbenchError
from kmfbench.gym.env import DEFAULT_MAX_ACTION, DEFAULT_SUCCESS_BONUS
from kmfbench.gym.study import STUDY_KEYS
from kmfbench.rl import ALGOS, TRAIN_SEED_OFFSET
from kmfbench.studies import plan as planning
from kmfbench.studies.provenance import _git
from kmfbench.studies.trained import TRAINED_FILE, episode_axes

#: the algorithms' settings other than stable-baselines3's defaults: PPO's rollouts of 128 steps
#: per sub-environment (2,048 interactions with 16), minibatches of 256; SAC's replay buffer no
#: larger than the interactions
HYPERPARAMETERS: dict[str, dict[str, Any]] = {
    "ppo": {"policy": "MlpPolicy", "n_steps": 128, "batch_size": 256},
    "sac": {"policy": "MlpPolicy", "buffer_size": 1_000_000},
}
REWARD = ("the decrease of the worst control point's observed DQdist to its target at each step, plus "
          f"{DEFAULT_SUCCESS_BONUS:g} at the step where an episode succeeds (kmfbench/Reach-v0)")
OBJECTIVE = "the expected discounted return of that reward (gamma 0.99), as the algorithm maximises it"


def file_name(robot: str, task: str, values: list[str]) -> str:
    """A policy's file: ``<robot>-<task>[-<value>...].zip``, in safe characters."""
    stem = "-".join([Path(robot).stem if Path(robot).suffix else robot, task, *values])
    return re.sub(r"[^A-Za-z0-9_.=+-]+", "_", stem) + ".zip"


def env_arguments(cell: planning.Cell) -> dict[str, Any]:
    """The arguments of ``kmfbench/Reach-v0`` that give a cell's episodes (random targets in the
    task's range; a task of fixed targets trains on random targets in the default range)."""
    study = cell.spec.model_dump(mode="json", exclude_none=True)
    args = {k: study[k] for k in STUDY_KEYS if k in study}
    args["device"] = "cpu"
    task = cell.task.model_dump(mode="json", exclude_none=True)
    args.update({k: task[k] for k in ("start", "enabled", "change") if k in task})
    args["control_points"] = list(cell.points)
    random = cell.task.targets.random
    if random is not None:
        args.update({k: v for k, v in (("low", random.low), ("high", random.high)) if v is not None})
    robot = Path(cell.robot)
    args["robot"] = str(robot.resolve()) if robot.suffix and robot.exists() else cell.robot
    return args


def environments(p: planning.Plan) -> list[dict[str, Any]]:
    """One entry per policy to train: robot, task, world, sweep values and a cell of it."""
    axes = episode_axes(p.study)
    out: dict[tuple, dict[str, Any]] = {}
    for c in p.cells:
        if controllers.needs_model(c.controller.name):
            continue
        sweep = {a: c.sweep[a] for a in axes}
        key = (c.robot, c.task.name, tuple(sweep.items()))
        out.setdefault(key, {"robot": c.robot, "task": c.task.name, "world": c.world, "sweep": sweep, "cell": c})
    return list(out.values())


#: how a policy acts: in [-1, 1] scaled by max_action, or in the box itself (the sb3 controller's values)
ACTIONS = get_args(Sb3Params.model_fields["actions"].annotation)


def check_options(algo: str, steps: int, envs: int, actions: str = "unit") -> None:
    if actions not in ACTIONS:
        raise KmfbenchError(f"unknown actions '{actions}' (unit or box)", field="--actions")
    if algo not in ALGOS:
        raise KmfbenchError(f"unknown algorithm '{algo}' (ppo or sac)", field="--algo")
    if isinstance(steps, bool) or not isinstance(steps, int) or steps < 1:
        raise KmfbenchError(f"at least 1 interaction, got {steps!r}", field="--steps")
    if isinstance(envs, bool) or not isinstance(envs, int) or envs < 1:
        raise KmfbenchError(f"at least 1 environment, got {envs!r}", field="--envs")


def train(study: str | Path, out: Path, algo: str = "ppo", steps: int = 100_000, seed: int = 0, envs: int = 16,
          actions: str = "unit", echo: Callable[[str], None] = print) -> dict[str, Any]:
    """Train the study's policies; writes them and ``out/trained.yaml``, returns its data. ``actions``:
    ``unit``, the policy acts in [-1, 1], scaled by the action bound (Stable-Baselines3's advice);
    ``box``, in the bound itself (PPO's Gaussian is then clipped to it)."""
    check_options(algo, steps, envs, actions)
    p = planning.plan(study, part="tune")
    todo = environments(p)
    if not todo:
        raise KmfbenchError("nothing model-free to train on: every controller of the study has the model (a policy "
                            "is trained on the episodes of its model-free controllers)", source=p.source,
                            field="controllers")
    try:
        import stable_baselines3  # noqa: F401
    except ImportError:
        raise KmfbenchError("kmfbench train needs stable-baselines3: pip install 'kmfbench[rl]'",
                            field="--algo") from None
    planning.check_kinematics(p)
    split = p.study.split.tune if p.study.split is not None else None
    base = split.seed if split is not None else p.study.seed
    start = time.perf_counter()
    out.mkdir(parents=True, exist_ok=True)
    policies = []
    with tempfile.TemporaryDirectory(prefix=".training-", dir=out) as tmp:
        for t in todo:
            name = file_name(t["robot"], t["task"], list(t["sweep"].values()))
            entry = _train_one(t["cell"], algo, steps, seed, envs, TRAIN_SEED_OFFSET + base, Path(tmp) / name,
                               unit=actions == "unit")
            policies.append({"robot": t["robot"], "task": t["task"], "world": t["world"], "sweep": t["sweep"],
                             "points": list(t["cell"].points), "policy": name, **entry})
            where = "".join(f", {k} = {v}" for k, v in t["sweep"].items())
            echo(f"{t['robot']}, {t['task']}{where}: {entry['interactions']} interactions, {entry['episodes']} "
                 f"episodes ({entry['successes']} reached) in {entry['wall_s']:.1f} s: {name}")
        for e in policies:
            shutil.move(str(Path(tmp) / e["policy"]), out / e["policy"])
    data = {
        "study": p.study.name,
        "source": str(study),
        "algorithm": algo,
        "steps": steps,
        "seed": seed,
        "envs": envs,
        "hyperparameters": HYPERPARAMETERS[algo],
        "max_action": DEFAULT_MAX_ACTION,
        "actions": actions,
        "reward": REWARD,
        "objective": OBJECTIVE,
        "split": {"part": "tune" if split is not None else "study", "robots": list(p.study.robots), "seed": base,
                  "first_episode_seed": TRAIN_SEED_OFFSET + base},
        "commit": _git("rev-parse", "HEAD"),
        "torch_threads": _threads(),
        "wall_s": round(time.perf_counter() - start, 3),
        "interactions": sum(e["interactions"] for e in policies),
        "policies": policies,
    }
    tmp_yaml = out / f"{TRAINED_FILE}.tmp"
    tmp_yaml.write_text(yaml.safe_dump(data, sort_keys=False, allow_unicode=True))
    tmp_yaml.replace(out / TRAINED_FILE)
    return data


def _threads() -> int:
    """torch's CPU threads: a policy is reproduced, float for float, with the same number."""
    import torch

    return torch.get_num_threads()


def _train_one(cell: planning.Cell, algo: str, steps: int, seed: int, envs: int, first: int,
               path: Path, unit: bool = True) -> dict[str, Any]:
    """One policy on a cell's episodes, saved at ``path``: what its training spent."""
    from stable_baselines3 import PPO, SAC

    from kmfbench.gym.vector import ReachVectorEnv
    from kmfbench.rl.vec_env import ReachSb3VecEnv

    began = time.perf_counter()
    venv = ReachSb3VecEnv(ReachVectorEnv(envs, **env_arguments(cell), max_action=DEFAULT_MAX_ACTION), seed=first,
                          unit=unit)
    kwargs = dict(HYPERPARAMETERS[algo])
    if algo == "sac":
        kwargs["buffer_size"] = min(kwargs["buffer_size"], steps + envs)
    model = (PPO if algo == "ppo" else SAC)(env=venv, seed=seed, device="cpu", verbose=0, **kwargs)
    model.learn(total_timesteps=steps)
    model.save(path)
    venv.close()
    return {"interactions": int(model.num_timesteps), "episodes": venv.episodes, "successes": venv.successes,
            "wall_s": round(time.perf_counter() - began, 3)}

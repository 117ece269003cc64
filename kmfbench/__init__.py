"""kmfbench: a benchmark suite for kinematic-model-free robot reaching controllers."""

import os

# Without MKL's conditional numerical reproducibility, a batched matrix product or
# eigendecomposition gives a matrix at a 16-byte-misaligned place in its batch other last
# digits than the same matrix alone, and an episode's result would depend on its batch.
# MKL reads this at its first call: kmfbench is imported before torch computes anything
# (the CLI, the tests' conftest); a user's own setting is kept.
os.environ.setdefault("MKL_CBWR", "AUTO,STRICT")

__version__ = "0.1.0"

#: the public API, imported on first use (so that ``import kmfbench`` and the command line's
#: ``--help`` stay fast): see :func:`run`, :func:`load_study`, :func:`make_controller`,
#: :class:`Episodes` and :func:`run_episodes`
__all__ = ["Episodes", "load_study", "make_controller", "run", "run_episodes"]


def run(study, out=None, executor: str = "local"):
    """Run a study (a file or a bundled study's name) as ``kmfbench run`` does; returns the
    output folder (default ``reports/<study name>``) with its results and report."""
    from pathlib import Path

    from kmfbench import report
    from kmfbench.studies.plan import check_kinematics, check_policies, plan
    from kmfbench.studies.run import execute

    p = plan(study)
    check_policies(p)
    check_kinematics(p)
    folder = Path(out) if out is not None else Path("reports") / p.study.name
    execute(p, folder, executor=executor)
    report.write_report(folder)
    return folder


def load_study(study):
    """A study validated and expanded into its cells (:class:`kmfbench.studies.plan.Plan`)."""
    from kmfbench.studies.plan import plan

    return plan(study)


def make_controller(name: str, params: dict | None = None):
    """A controller by name (a preset, ``package.module:Class`` or an entry point) with its
    parameter overrides (nested as its parameters are)."""
    from kmfbench import controllers

    return controllers.make(name, params)


def run_episodes(episodes, controller):
    """Run :class:`Episodes` with a controller: :func:`kmfbench.episode.run`."""
    from kmfbench.episode import run as _run

    return _run(episodes, controller)


def __getattr__(name: str):
    if name == "Episodes":
        from kmfbench.episode import Episodes

        return Episodes
    raise AttributeError(f"module 'kmfbench' has no attribute '{name}'")

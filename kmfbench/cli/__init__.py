"""The ``kmfbench`` command line (typer): the study commands here, ``kmfbench robots`` in
:mod:`kmfbench.cli.robots`.

Bad input of any kind exits with code 2 and one line on stderr naming the file and the
field; a traceback means a bug in kmfbench.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from kmfbench import contract
from kmfbench.cli.group import _Group
from kmfbench.cli.robots import robots_app
from kmfbench.errors import KmfbenchError

app = typer.Typer(cls=_Group, no_args_is_help=True, add_completion=False,
                  help="Benchmark kinematic-model-free reaching controllers on robots from DH "
                       "tables or URDFs.")
app.add_typer(robots_app, name="robots")


@app.command("validate")
def validate(study: Annotated[Path, typer.Argument(help="study file (YAML)")]) -> None:
    """Check a study file (and every robot, link, controller and parameter it names) without running it."""
    from kmfbench.studies.plan import plan, resolved_points

    p = plan(study)
    typer.echo(f"{study}: ok: {len(p.cells)} cells, {p.n_episodes} episodes")
    typer.echo("control points (task, robot: links):")
    for r in resolved_points(p):
        where = f"  ({'; '.join(r['where'])})" if "where" in r else ""
        typer.echo(f"  {r['task']}, {r['robot']}: {', '.join(r['links'])}{where}")
    if p.untrained:  # the study is sound; kmfbench run needs these trained first
        typer.echo(f"to train before it runs ({len(p.untrained)} files not on disk; kmfbench train, docs/rl.md):")
        for m in p.untrained:
            typer.echo(f"  {m.field}: {m.trained} (not written yet)" if m.policy is None else
                       f"  {m.field}: {m.policy} (listed in {m.trained})")


@app.command("run")
def run(
    study: Annotated[Path, typer.Argument(help="study file (YAML)")],
    out: Annotated[Path | None, typer.Option(help="output folder (default: reports/<study name>)")] = None,
    executor: Annotated[str, typer.Option(help="auto (processes where there are 2 cores, 2 shards and 100 "
                                               "episodes or more, else local), local (in this process), "
                                               "processes (a pool on this machine) or ray")] = "auto",
    workers: Annotated[int | None, typer.Option(min=1, help="worker processes (with --executor processes; "
                                                            "default: one per CPU)")] = None,
    address: Annotated[str | None, typer.Option(help="Ray cluster address (with --executor ray)")] = None,
    resume: Annotated[bool, typer.Option(help="skip the shards already finished in the output folder")] = False,
    device: Annotated[str | None, typer.Option(help="torch device: auto, cpu, cuda or cuda:N (default: the "
                                                     "study's, auto)")] = None,
) -> None:
    """Run a study: results.csv, steps.csv, study.yaml, meta.json, report.md and figures."""
    import sys

    from kmfbench import report
    from kmfbench.studies.plan import check_kinematics, check_policies, plan
    from kmfbench.studies.run import execute

    if executor not in ("auto", "local", "processes", "ray"):
        raise KmfbenchError(f"unknown executor '{executor}' (auto, local, processes or ray)", field="--executor")
    p = plan(study, device=device)
    check_policies(p)  # before anything is written
    check_kinematics(p)
    out = out or Path("reports") / p.study.name
    progress = None
    bar = None
    if sys.stdout.isatty():
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TimeElapsedColumn

        bar = Progress("[progress.description]{task.description}", BarColumn(), MofNCompleteColumn(),
                       TimeElapsedColumn())
        task = bar.add_task(p.study.name, total=sum(len(c.shards()) for c in p.cells))
        bar.start()

        def progress(done: int, total: int) -> None:
            bar.update(task, completed=done)
    try:
        meta = execute(p, out, executor=executor, resume=resume, argv=sys.argv[1:], progress=progress,
                       address=address, workers=workers)
    except KeyboardInterrupt:
        if bar is not None:
            bar.stop()
        typer.echo(f"interrupted: the finished shards are in {out}; continue with "
                   f"`kmfbench run {study} --out {out} --resume`", err=True)
        raise typer.Exit(130) from None
    finally:
        if bar is not None:
            bar.stop()
    from kmfbench.report.loading import found

    if found(out, contract.RESULTS) is None:
        typer.echo(f"error: every cell failed; the errors are in {out / contract.FAILURES}", err=True)
        raise typer.Exit(1)
    path = report.write_report(out)
    typer.echo(f"{p.study.name}: {len(p.cells)} cells, {p.n_episodes} episodes in {meta['run_s']:.1f} s; "
               f"wrote {path}")
    if meta["failed"]:
        typer.echo(f"error: {len(meta['failed'])} cells failed ({', '.join(map(str, meta['failed']))}); "
                   f"their errors are in {out / contract.FAILURES} and the report", err=True)
        raise typer.Exit(1)


@app.command("tune")
def tune(
    study: Annotated[Path, typer.Argument(help="study file (YAML) with a split")],
    trials: Annotated[int, typer.Option(min=1, help="trials per controller (the same for every one)")] = 40,
    seed: Annotated[int, typer.Option(help="the TPE sampler's seed")] = 0,
    out: Annotated[Path | None, typer.Option(help="output folder (default: reports/<study name>-tuned)")] = None,
    storage: Annotated[str | None, typer.Option(help="Optuna storage URL (default: SQLite tune.db in the output "
                                                     "folder); a tune stopped resumes from it")] = None,
    per: Annotated[str | None, typer.Option(help="a sweep axis: tune each controller apart for each of its values "
                                                 "(per world, say)")] = None,
    controller: Annotated[list[str] | None, typer.Option(help="tune only this controller (by label; repeat the "
                                                              "option; another process may tune the others on "
                                                              "the same storage)")] = None,
) -> None:
    """Tune every model-free controller of a study with the same budget on its tuning split
    (Optuna TPE, seeded); writes tuned.yaml (docs/tuning.md)."""
    from kmfbench.studies import plan as planning
    from kmfbench.studies.tuning import tune as run_tune

    name = planning.load(planning.study_path(study))[0].name
    out = out or Path("reports") / f"{name}-tuned"
    data = run_tune(study, out, trials=trials, seed=seed, storage=storage, per=per, only=controller,
                    echo=lambda line: typer.echo(line, err=True))
    for label, entry in data["controllers"].items():
        for value, e in (entry.get("values") or {None: entry}).items():
            at = "" if value is None else f" at {per} = {value}"
            typer.echo(f"{label}{at}: objective {e['objective']:.2f} after {e['trials']} trials "
                       f"(at the preset's values {e['objective_at_preset']})")
    typer.echo(f"{'interrupted: ' if data['interrupted'] else ''}wrote {out / 'tuned.yaml'}")


@app.command("train")
def train(
    study: Annotated[Path, typer.Argument(help="study file (YAML): trained on its tuning split, else its own robots")],
    algo: Annotated[str, typer.Option(help="ppo or sac (Stable-Baselines3)")] = "ppo",
    steps: Annotated[int, typer.Option(help="environment interactions per policy (at least 1)")] = 100_000,
    seed: Annotated[int, typer.Option(help="the algorithm's seed (its network and sampling)")] = 0,
    envs: Annotated[int, typer.Option(help="sub-environments stepped together (at least 1)")] = 16,
    out: Annotated[Path | None, typer.Option(help="output folder (default: reports/<study name>-trained)")] = None,
    actions: Annotated[str, typer.Option(help="unit: the policy acts in [-1, 1], scaled by the action bound; box: "
                                              "in the bound itself")] = "unit",
) -> None:
    """Train a Stable-Baselines3 policy per robot, task and world of a study on the episodes of its
    tuning split; writes the policies and trained.yaml, which a study's {name: sb3, trained: ...}
    runs (docs/rl.md)."""
    from kmfbench.rl.train import check_options
    from kmfbench.rl.train import train as run_train
    from kmfbench.studies import plan as planning

    check_options(algo, steps, envs, actions)
    name = planning.load(planning.study_path(study))[0].name
    out = out or Path("reports") / f"{name}-trained"
    data = run_train(study, out, algo=algo, steps=steps, seed=seed, envs=envs, actions=actions,
                     echo=lambda line: typer.echo(line, err=True))
    typer.echo(f"{len(data['policies'])} {algo} policies, {data['interactions']} interactions in "
               f"{data['wall_s']:.1f} s; wrote {out / 'trained.yaml'}")


@app.command("report")
def report_cmd(out: Annotated[Path, typer.Argument(help="output folder of `kmfbench run`")]) -> None:
    """Rebuild report.md and its figures from the files of a run."""
    from kmfbench import report

    typer.echo(f"wrote {report.write_report(out)}")


@app.command("compare")
def compare_cmd(
    dir_a: Annotated[Path, typer.Argument(help="output folder of the first run (A, before)")],
    dir_b: Annotated[Path, typer.Argument(help="output folder of the second run (B, after)")],
    out: Annotated[Path | None, typer.Option(help="also write the comparison to this markdown file")] = None,
) -> None:
    """Two runs' matching cells side by side: success and median steps, their differences with 95 %
    intervals and a verdict per cell; exit 2 where the cells do not match."""
    from kmfbench.report.compare import compare

    text = compare(dir_a, dir_b)
    typer.echo(text.rstrip("\n"))
    if out is not None:
        out.write_text(text)


@app.command("index")
def index_cmd(reports: Annotated[Path, typer.Argument(help="folder of study folders (e.g. reports)")]) -> None:
    """Write REPORTS/README.md: one line per study folder (what it asks, its headline, its main
    figure, when and on which commit it ran)."""
    from kmfbench.report.index import write_index

    typer.echo(f"wrote {write_index(reports)}")


@app.command("check-controller")
def check_controller(
    name: Annotated[str, typer.Argument(help="a preset, package.module:Class or an entry point in the group "
                                             "kmfbench.controllers")],
    params: Annotated[str | None, typer.Option(help="parameter overrides as a YAML mapping, e.g. "
                                                    "'{probe: 0.01}'")] = None,
) -> None:
    """Run the controller contract checks (batch invariance, joint limits, phases, determinism,
    sealed: in a process that cannot import a robot or its model) on a controller; exit 1 when
    one fails."""
    import yaml

    from kmfbench import checks

    overrides = None
    if params is not None:
        try:
            overrides = yaml.safe_load(params)
        except yaml.YAMLError as e:
            raise KmfbenchError(f"not YAML: {getattr(e, 'problem', None) or e}", field="--params") from None
        if not isinstance(overrides, dict):
            raise KmfbenchError(f"expected a mapping, got {type(overrides).__name__}", field="--params")
    try:
        outcomes = checks.check(name, overrides, field="--params")
    except KmfbenchError as e:
        raise e.at(source=name) from None
    for o in outcomes:
        typer.echo(f"{'PASS' if o.passed else 'FAIL'}  {o.name}: {o.detail}")
    failed = [o.name for o in outcomes if not o.passed]
    typer.echo(f"{name}: {len(outcomes) - len(failed)} of {len(outcomes)} checks passed"
               + (f"; failed: {', '.join(failed)}" if failed else ""))
    if failed:
        raise typer.Exit(1)


# ------------------------------------------------------------------------- robots


def main() -> None:  # pragma: no cover - the console script
    app()


if __name__ == "__main__":  # pragma: no cover
    main()

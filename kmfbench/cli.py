"""The ``kmfbench`` command line (typer).

Bad input of any kind exits with code 2 and one line on stderr naming the file and the
field; a traceback means a bug in kmfbench.
"""

from __future__ import annotations

import importlib
import json
import re
from pathlib import Path
from typing import Annotated

import typer
from typer.core import TyperGroup

from kmfbench import contract
from kmfbench.errors import KmfbenchError

# click's exceptions, as this typer raises them (typer >= 0.2x carries its own copy of click)
_click_errors = importlib.import_module(typer.BadParameter.__module__)
_UsageError = _click_errors.UsageError
_NoArgsIsHelp = getattr(_click_errors, "NoArgsIsHelpError", ())  # help for a bare group: shown as it is


def _param_field(param) -> str | None:
    """An option as the user writes it (``--workers``), an argument as the usage line (``STUDY``)."""
    if param is None:
        return None
    if getattr(param, "param_type_name", None) == "option":
        opts = [*param.opts, *getattr(param, "secondary_opts", [])]
        return next((o for o in opts if o.startswith("--")), opts[0] if opts else param.name)
    return (param.name or "").upper() or None


def _sentence(text: str) -> str:
    """click's message as kmfbench writes one: one line, lower case, no full stop, a
    suggestion in parentheses."""
    text = " ".join(str(text).split())
    text = re.sub(r"\.? ?Did you mean (.+?)\?$", r" (did you mean \1?)", text)
    text = text.rstrip(".")
    if len(text) > 1 and text[0].isupper() and not text[1].isupper():
        text = text[0].lower() + text[1:]
    return text


def _usage_error(e) -> KmfbenchError:
    """A usage error of click's (a bad option value, an unknown option, a missing argument)
    as a :class:`KmfbenchError` naming the option."""
    ctx = getattr(e, "ctx", None)
    see = f" (see '{ctx.command_path} --help')" if ctx is not None else ""
    param = getattr(e, "param", None)
    hint = getattr(e, "param_hint", None)
    field = (hint if isinstance(hint, str) else next(iter(hint), None)) if hint else _param_field(param)
    if isinstance(e, _click_errors.MissingParameter):
        what = getattr(param, "param_type_name", None) or e.param_type or "parameter"
        return KmfbenchError(f"missing {what}" + (f": {_sentence(e.message)}" if e.message else "") + see,
                             field=field)
    if isinstance(e, _click_errors.BadParameter):
        return KmfbenchError(_sentence(e.message), field=field)
    if isinstance(e, _click_errors.NoSuchOption):
        close = f" (did you mean '{e.possibilities[0]}'?)" if e.possibilities else ""
        return KmfbenchError(f"no such option{close}{see}", field=e.option_name)
    if isinstance(e, _click_errors.BadOptionUsage):
        message = e.message.replace(f"Option {e.option_name!r} ", "").replace(f"option {e.option_name!r} ", "")
        return KmfbenchError(_sentence(message) + see, field=e.option_name)
    return KmfbenchError(_sentence(e.message) + see)


class _Group(TyperGroup):
    """Turns a :class:`KmfbenchError` anywhere below, and click's usage errors (a bad option
    value, an unknown option or command, a missing argument), into one line ``error: ...``
    on stderr and exit code 2."""

    @staticmethod
    def _fail(e: KmfbenchError):
        typer.echo(f"error: {e}", err=True)
        raise typer.Exit(2) from None

    def make_context(self, *args, **kwargs):
        try:
            return super().make_context(*args, **kwargs)
        except _NoArgsIsHelp:
            raise
        except _UsageError as e:
            self._fail(_usage_error(e))

    def invoke(self, ctx):
        try:
            return super().invoke(ctx)
        except KmfbenchError as e:
            self._fail(e)
        except _NoArgsIsHelp:
            raise
        except _UsageError as e:
            self._fail(_usage_error(e))


app = typer.Typer(cls=_Group, no_args_is_help=True, add_completion=False,
                  help="Benchmark kinematic-model-free reaching controllers on robots from DH "
                       "tables or URDFs.")
robots_app = typer.Typer(cls=_Group, no_args_is_help=True, help="The robot registry and kinematics.")
app.add_typer(robots_app, name="robots")


def _parse_joints(text: str, field: str = "--joints") -> list[float]:
    try:
        values = [float(v) for v in text.replace(" ", "").split(",") if v != ""]
    except ValueError:
        raise KmfbenchError(f"expected comma-separated numbers, got '{text}'", field=field) from None
    return values


# ------------------------------------------------------------------------ studies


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
    from kmfbench.studies.plan import check_kinematics, plan
    from kmfbench.studies.run import execute

    if executor not in ("auto", "local", "processes", "ray"):
        raise KmfbenchError(f"unknown executor '{executor}' (auto, local, processes or ray)", field="--executor")
    p = plan(study, device=device)
    check_kinematics(p)  # before anything is written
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


@robots_app.command("list")
def robots_list() -> None:
    """List the robots in the registry (a user's file that shadows another is marked)."""
    from kmfbench.robots import registry

    files = registry.all_robot_files()
    width = max((len(n) for n in files), default=0)
    for name, paths in files.items():
        path = paths[0]
        table = path.with_name(f"{name}.dh.yaml")
        line = f"{name:{width}s}  {path}" + (f"  (from {table.name})" if table.exists() else "")
        if len(paths) > 1:
            line += f"  (shadows {', '.join(str(p) for p in paths[1:])})"
        typer.echo(line)


def _unit_text(robot, j: int) -> str:
    """Joint ``j``'s unit; for a continuum robot's tendon, what a unit is as a pull."""
    unit = robot.units[j]
    if robot.continuum:
        r = robot.radii[j]
        lo, hi = robot.limits[j]
        return f"{unit} (pull = u * {r:g} m, the tendon radius: [{lo * r:+.4f}, {hi * r:+.4f}] m)"
    return unit


@robots_app.command("show")
def robots_show(name: Annotated[str, typer.Argument(help="registry name, URDF or .tdcr.yaml path")]) -> None:
    """Show a robot's joints or tendons (the order --joints expects) with their limits and units,
    mimic joints, links (a continuum robot's segments) and the default end effector."""
    from kmfbench.robots import registry

    robot = registry.structure(name)  # the file alone: no kinematics, no torch
    continuum = robot.continuum
    kind = "actuators" if continuum else "joints"
    typer.echo(f"robot: {robot.name}\n{'file' if continuum else 'urdf'}: {robot.path}")
    if continuum:
        if robot.source:
            typer.echo(f"source: {robot.source}")
        typer.echo(f"segments ({robot.n_segments}, from the base; constant curvature):")
        for k, seg in enumerate(robot.spec.segments, start=1):
            typer.echo(f"  seg_{k}  length {seg.length:g} m, {seg.tendons} tendons at radius "
                       f"{seg.tendon_radius:g} m, offset {seg.offset:g} rad, max pull {seg.max_pull:g} m")
    typer.echo(f"{kind} ({robot.n_joints}, in the order --joints expects):")
    width = max(len(n) for n in [*robot.joint_names, *robot.mimics])
    for j, jn in enumerate(robot.joint_names):
        lo, hi = robot.limits[j]
        typer.echo(f"  {jn:{width}s}  [{lo:+.4f}, {hi:+.4f}] {_unit_text(robot, j)}")
    if robot.mimics:
        typer.echo(f"mimic joints ({len(robot.mimics)}, not actuated: value = multiplier * leader + offset):")
        for mn, (leader, k, c) in robot.mimics.items():
            typer.echo(f"  {mn:{width}s}  = {k:+g} * {leader} {c:+g}")
    for note in robot.notes:
        typer.echo(f"note: {note}")
    e = robot.end_effector
    typer.echo(f"links: {robot.describe_links()}")
    if e.link is not None:
        typer.echo(f"end effector: {e.link} ({e.reason})")
    else:
        typer.echo(f"end effector: none, ambiguous ({e.reason}); candidates: {', '.join(e.candidates)} "
                   f"(or {e.branch}); a study names its control points")


@robots_app.command("from-dh")
def robots_from_dh(
    table: Annotated[Path, typer.Argument(help="DH table (YAML)")],
    out: Annotated[Path, typer.Option("-o", "--out", help="URDF file to write")],
) -> None:
    """Write the URDF of a DH table."""
    from kmfbench.robots import dh
    from kmfbench.robots.model import Robot

    t = dh.load_table(table)
    dh.write_urdf(t, out, source=str(table))
    robot = Robot(out)
    typer.echo(f"wrote {out}: {robot.n_joints} joints, links {robot.describe_links()}")


@robots_app.command("add")
def robots_add(
    urdf: Annotated[Path, typer.Argument(help="URDF file or continuum robot file (NAME.tdcr.yaml)")],
    name: Annotated[str | None, typer.Option(help="registry name (default: file name)")] = None,
    force: Annotated[bool, typer.Option(help="replace or shadow a robot of the same name")] = False,
) -> None:
    """Check a robot file (a URDF loads and has movable joints; a .tdcr.yaml validates) and copy
    it into the registry: the first KMFBENCH_ROBOTS folder, else the user's folder in the
    platform's data folder (on Linux ~/.local/share/kmfbench/robots), never the package."""
    from kmfbench.robots import registry

    dest = registry.add(urdf, name=name, force=force)
    robot = registry.load_structure(dest, registry.registry_name(dest))
    typer.echo(f"added {robot.name}: {dest}")
    if robot.continuum:
        typer.echo(f"segments: {robot.n_segments}; links {robot.describe_links()}")
        typer.echo(f"actuators ({robot.n_joints}, the order --joints expects, in {robot.unit}): "
                   f"{', '.join(robot.joint_names)}")
    else:
        typer.echo(f"joints ({robot.n_joints}, the order --joints expects): {', '.join(robot.joint_names)}")
    if robot.mimics:
        typer.echo(f"mimic joints (follow their leader): {', '.join(robot.mimics)}")
    for note in robot.notes:
        typer.echo(f"note: {note}")
    e = robot.end_effector
    typer.echo(f"end effector: {e.link}" if e.link is not None
               else f"end effector: ambiguous, candidates {', '.join(e.candidates)}: name the control points")


def _settled(robot, q, payload: float | None, gravity: float | list[float] | None):
    """The physics world's rest: the servos commanded from home (the clamped zero
    configuration, settled) to the setpoints ``q`` (1, M), clamped at the limits (a continuum
    robot's tendons set and its rod settled); returns the setpoints, the joints where the arm
    came to rest, whether it did, and the settled transforms of a continuum robot's points
    (``None`` for an arm: its joints' FK)."""
    import torch

    from kmfbench import worlds
    from kmfbench.worlds import physics_settings

    given = {"payload": payload, "gravity": gravity}
    settings = {k: v for k, v in given.items() if v is not None}
    try:
        parsed = worlds.settings_for("physics", settings)
    except KmfbenchError as e:
        raise KmfbenchError(e.message, field=f"--{e.field}" if e.field in given else "--world") from None
    problem = physics_settings.check(robot, None)
    if problem is not None:
        raise KmfbenchError(problem[1], field="--world")
    setpoints = robot.clamp(q)
    if getattr(robot, "continuum", False):
        from kmfbench.worlds.rod_sim import RodSim

        sim = RodSim(robot, parsed)
    else:
        from kmfbench.worlds.mujoco_sim import ArmSim

        sim = ArmSim(robot, settings=settings)
    sim.reset(robot.clamp(robot.zero_config()).unsqueeze(0).cpu().numpy())
    rest, diverged = sim.command(setpoints.cpu().numpy())
    if diverged.any():
        raise KmfbenchError(f"the simulation diverged ({sim.why[0]})", source=str(robot.path), field="--world")
    T = sim.fk_matrices(robot.link_names) if getattr(robot, "continuum", False) else None
    return setpoints, torch.as_tensor(rest, dtype=q.dtype), bool(sim.settled[0]), T


def _poses(robot, q, links: list[str], settled=None) -> dict:
    import torch

    from kmfbench import dq

    if settled is None:
        T = robot.fk_matrices(q, links)[0]
    else:
        T = settled[0, [robot.link_index(ln) for ln in links]]
    if not torch.isfinite(T).all():
        raise KmfbenchError("the pose is not finite", source=str(robot.path))
    out = {}
    for ln, Ti in zip(links, T):
        quat = dq.matrix_to_quat(Ti[:3, :3])
        out[ln] = {"position": Ti[:3, 3].tolist(), "quaternion": quat.tolist(),
                   "euler_zyx": dq.quat_to_euler_zyx(quat).tolist()}
    return out


@robots_app.command("fk")
def robots_fk(
    name: Annotated[str, typer.Argument(help="registry name, URDF or .tdcr.yaml path")],
    joints: Annotated[str, typer.Option(help="joint values, comma-separated, in the order and units of "
                                             "`robots show` (rad or m; a continuum robot's tendons in rad of "
                                             "bend); mimic joints follow their leader")],
    link: Annotated[list[str] | None,
                    typer.Option(help="link to report (repeatable; default: the end effector)")] = None,
    world: Annotated[str, typer.Option(help="kinematic (the joints' FK) or physics (MuJoCo: the servos "
                                            "commanded from home to the joints as setpoints, under gravity; "
                                            "the poses where the arm comes to rest; a continuum robot's "
                                            "backbone as an elastic rod that sags)")] = "kinematic",
    payload: Annotated[float | None, typer.Option(help="with --world physics: kg at the end link "
                                                       "(default 0)")] = None,
    gravity: Annotated[str | None, typer.Option(help="with --world physics: m/s^2 along -z (default 9.81), or "
                                                     "the vector X,Y,Z in the robot's base frame")] = None,
) -> None:
    """Print, as JSON, each link's position (m), quaternion (w, x, y, z) and ZYX Euler angles
    (rad), with the joints' units (a continuum robot's tendon pulls in m); with --world physics
    at the joints where the arm settles (a continuum robot: where its rod settles)."""
    import torch

    from kmfbench.robots import registry

    if world not in ("kinematic", "physics"):
        from kmfbench.inputs import did_you_mean

        raise KmfbenchError(f"unknown world '{world}' (kinematic or physics)"
                            + did_you_mean(world, ["kinematic", "physics"]), field="--world")
    if world == "kinematic":
        for opt, v in (("--payload", payload), ("--gravity", gravity)):
            if v is not None:
                raise KmfbenchError("only with --world physics", field=opt)
    robot = registry.load(name)
    q = robot.check_joints(torch.tensor([_parse_joints(joints)], dtype=torch.float64), source="--joints")
    if link:
        links = link
    else:
        try:
            links = [robot.end_link]
        except KmfbenchError as e:
            raise e.at(field="--link") from None
    for i, ln in enumerate(links):
        robot.link_index(ln, field=f"--link[{i}]")
    data = {"robot": robot.name, "world": world}
    if world == "physics":
        g = None if gravity is None else _parse_joints(gravity, field="--gravity")
        if g is not None and len(g) not in (1, 3):
            raise KmfbenchError(f"expected one number or three (X,Y,Z), got {len(g)}", field="--gravity")
        g = None if g is None else (g[0] if len(g) == 1 else g)
        setpoints, rest, settled, shape = _settled(robot, q, payload, g)
        data |= {"setpoints": setpoints[0].tolist(), "joints": rest[0].tolist(), "settled": settled,
                 "payload_kg": payload or 0.0, "gravity": 9.81 if g is None else g}
        q = rest
    else:
        data["joints"] = q[0].tolist()
    data |= {"joint_names": robot.joint_names, "units": robot.units}
    if getattr(robot, "continuum", False):
        data["pulls_m"] = robot.pulls(q)[0].tolist()
    data["links"] = _poses(robot, q, links, shape if world == "physics" else None)
    typer.echo(json.dumps(data, indent=2, allow_nan=False))


def main() -> None:  # pragma: no cover - the console script
    app()


if __name__ == "__main__":  # pragma: no cover
    main()

"""``kmfbench robots``: the registry (list, show, add, from-dh) and a robot's kinematics (fk)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer

from kmfbench.cli.group import _Group
from kmfbench.errors import KmfbenchError

robots_app = typer.Typer(cls=_Group, no_args_is_help=True, help="The robot registry and kinematics.")


def _parse_joints(text: str, field: str = "--joints") -> list[float]:
    try:
        values = [float(v) for v in text.replace(" ", "").split(",") if v != ""]
    except ValueError:
        raise KmfbenchError(f"expected comma-separated numbers, got '{text}'", field=field) from None
    return values


# ------------------------------------------------------------------------ studies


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

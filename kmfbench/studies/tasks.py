"""A task on a robot: its control points, and every check of its names and lengths against the
robot's structure (no kinematics)."""

from __future__ import annotations

from kmfbench import inputs
from kmfbench.errors import KmfbenchError
from kmfbench.robots.structure import Structure
from kmfbench.studies.schema import Task


def control_points(task: Task, robot: Structure) -> list[str]:
    """The task's control points on this robot (default: the end effector)."""
    if task.chain_fractions is not None:
        points = [robot.chain_point(f) for f in task.chain_fractions]
        return list(dict.fromkeys(points))  # two fractions may name the same link
    return task.control_points or [robot.end_link]


def check_task(task: Task, robot: Structure, field: str, source: str) -> None:
    def err(msg: str, sub: str) -> KmfbenchError:
        return KmfbenchError(msg, source=source, field=f"{field}.{sub}")

    try:
        points = control_points(task, robot)
    except KmfbenchError as e:
        raise err(e.message, "control_points") from None
    for j, link in enumerate(points):
        try:
            robot.link_index(link)
        except KmfbenchError as e:
            raise err(e.message, f"control_points[{j}]") from None
    M = robot.n_joints
    if task.start is not None and len(task.start) != M:
        raise err(f"{robot.name} has {M} joints, got {len(task.start)} values", "start")
    if task.enabled is not None:
        e = task.enabled
        if e.joints is not None:
            for j, name in enumerate(e.joints):
                if name not in robot.joint_names:
                    raise err(f"unknown joint '{name}' ({robot.name} has {', '.join(robot.joint_names)})"
                              + inputs.did_you_mean(name, robot.joint_names), f"enabled.joints[{j}]")
        for key in ("last", "first"):
            v = getattr(e, key)
            if v is not None and v > M:
                raise err(f"{robot.name} has {M} joints, cannot enable {v}", f"enabled.{key}")
    t = task.targets
    if t.config is not None and len(t.config) != M:
        raise err(f"{robot.name} has {M} joints, got {len(t.config)} values", "targets.config")
    if t.poses is not None:
        for link in t.poses:
            if link not in points:
                raise err(f"'{link}' is not a control point of this task ({', '.join(points)})",
                          f"targets.poses.{link}")
        for link in points:
            if link not in t.poses:
                raise err(f"no pose for control point '{link}'", "targets.poses")
    if task.change is not None:
        try:
            robot.check_change(task.change.scale, task.change.offset)
        except KmfbenchError as e:
            raise err(e.message, "change") from None

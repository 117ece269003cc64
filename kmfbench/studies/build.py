"""Building a cell's episodes: the tensors of its targets, starts and seeds.

Where a shard runs (this process, a Ray worker), :func:`episodes` turns the plain data
of a :class:`~kmfbench.studies.plan.Cell` into :class:`~kmfbench.episode.Episodes`.
"""

from __future__ import annotations

import torch
from torch import Tensor

from kmfbench import dq, seeding
from kmfbench.robots import registry
from kmfbench.robots.model import Robot
from kmfbench.studies.plan import Cell, control_points
from kmfbench.studies.schema import Task
from kmfbench.worlds.episodes import Change, Episodes


def enabled_joints(task: Task, robot: Robot) -> list[int]:
    """The actuated joints: as the task says, by default those that move a control point
    (the union of the ways from the root to the control points)."""
    e = task.enabled
    M = robot.n_joints
    if e is None:
        moving = [robot.joints_moving(p) for p in control_points(task, robot)]
        return [j for j in range(M) if any(m[j] for m in moving)]
    if e.last is not None:
        return list(range(M - e.last, M))
    if e.first is not None:
        return list(range(e.first))
    return [robot.joint_names.index(n) for n in e.joints]


#: random targets' default range: joint values on a URDF robot; fractions of each actuator's
#: range (-1 its lower limit, 1 its upper) on a continuum robot
URDF_RANGE, CONTINUUM_RANGE = (-1.0, 1.0), (-0.7, 0.7)


def _reachable(cell: Cell, plant, q: Tensor, points: list[str]) -> Tensor:
    """The poses of ``points`` that the plant reaches at the actuator values ``q``: its
    forward kinematics, or where a continuum robot's loaded rod settles in the physics world."""
    if cell.world == "physics" and getattr(plant, "continuum", False):
        from kmfbench.worlds.physics import settled_poses

        return settled_poses(plant, q, points, cell.world_settings)
    return plant.fk(q, points)


def target_range(robot, enabled: list[int], low: float | None, high: float | None) -> tuple[Tensor, Tensor]:
    """The (m,) bounds random targets are drawn in (see :class:`~kmfbench.studies.schema.RandomTargets`)."""
    lo_l, hi_l = robot.lower[enabled], robot.upper[enabled]
    if getattr(robot, "continuum", False):
        f_lo, f_hi = (CONTINUUM_RANGE[0] if low is None else low), (CONTINUUM_RANGE[1] if high is None else high)
        mid, half = (lo_l + hi_l) / 2, (hi_l - lo_l) / 2
        return mid + f_lo * half, mid + f_hi * half
    low = URDF_RANGE[0] if low is None else low
    high = URDF_RANGE[1] if high is None else high
    return (torch.clamp(torch.full_like(lo_l, low), min=lo_l), torch.clamp(torch.full_like(hi_l, high), max=hi_l))


def episodes(cell: Cell, lo: int = 0, hi: int | None = None) -> tuple[Episodes, list[int]]:
    """The cell's episodes ``lo`` to ``hi - 1`` (default: all) and the value of the ``seed``
    column of each. An episode is the same whichever slice it is built in."""
    robot = registry.load(cell.robot)
    if cell.device != "cpu" or cell.dtype != "float64":
        robot = robot.to(cell.device, getattr(torch, cell.dtype))
    task = cell.task
    points = control_points(task, robot)
    change = None
    if task.change is not None:
        change = Change(step=task.change.step, robot=robot.modified(task.change.scale, task.change.offset))
    plant_after = change.robot if change is not None else robot  # the targets' robot
    enabled = enabled_joints(task, robot)
    start = torch.tensor(task.start, dtype=robot.dtype) if task.start is not None else robot.zero_config()
    start = robot.clamp(start) if cell.limits != "off" else start
    t = task.targets
    ids = cell.ids[lo:hi]
    B = len(ids)
    if t.random is not None:
        ep_seeds = [seeding.derive(cell.seed, task.name, "random", i) for i in ids]
        low, high = target_range(robot, enabled, t.random.low, t.random.high)
        g = seeding.generator(cell.seed, task.name, "targets", t.random.seed)
        u = torch.rand(t.random.count, len(enabled), generator=g, dtype=robot.dtype,
                       device="cpu")[lo:hi].to(robot.lower.device)  # all drawn, then cut
        q_t = start.expand(B, -1).clone()
        q_t[:, enabled] = low + (high - low) * u
        targets = _reachable(cell, plant_after, q_t, points)
    else:
        ep_seeds = [seeding.derive(cell.seed, task.name, s) for s in ids]
        if t.config is not None:
            targets = _reachable(cell, plant_after, torch.tensor([t.config], dtype=robot.dtype),
                                 points).expand(B, -1, -1)
        else:
            poses = []
            for link in points:
                p = t.poses[link]
                r = (dq.euler_zyx_to_quat(torch.tensor(p.euler_zyx, dtype=robot.dtype)) if p.euler_zyx is not None
                     else dq.qnormalize(torch.tensor(p.quaternion, dtype=robot.dtype)))
                poses.append(dq.from_pose(torch.tensor(p.xyz, dtype=robot.dtype), r))
            targets = torch.stack(poses).expand(B, -1, -1)
    limits = cell.limits == "on" or (cell.limits == "auto" and robot.has_limits)
    ep = Episodes(robot=robot, points=points, q0=start.expand(B, -1).clone(), targets=targets.clone(),
                  seeds=ep_seeds, enabled=enabled, budget=cell.budget, sigma=cell.sigma,
                  noise_mm=cell.noise_mm, noise_deg=cell.noise_deg, limits=limits, change=change,
                  world=cell.world, world_settings=cell.world_settings, gain_error=cell.gain_error,
                  actuation_noise=cell.actuation_noise, backlash=cell.backlash, camera=cell.camera,
                  actuators=cell.actuators, model_kind=cell.model.kind, model_errors=cell.model.errors(),
                  model_gravity=cell.model.gravity)
    return ep, ids

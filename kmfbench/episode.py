"""B reaching episodes in lockstep, as tensors.

Each episode has its own start configuration, targets for its control points, seed and
budget. The robot is actuated by joint-position increments of its enabled joints (the
paper's primitives); the disabled joints stay where they started. The control points'
poses are observed as dual quaternions, with optional Gaussian tracking noise: the
simulated camera. An episode stops moving at the first step where every observed control
point is within ``sigma`` (DQdist) of its target; it succeeds if the true poses are then
within ``sigma``. Every actuation counts as a step. Joint limits are enforced by the
plant (a clamped step is still a step) when ``limits`` is on.
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass

import torch

from kmfbench import dq, seeding, worlds
from kmfbench.controllers.base import Context, Controller, Phase
from kmfbench.errors import KmfbenchError
from kmfbench.robots.model import Robot
from kmfbench.worlds.episodes import Change, Episodes  # noqa: F401 (the runner's input, re-exported)

Tensor = torch.Tensor


@dataclass
class Result:
    """Per episode (B,) and per step traces (B, budget + 1, ...); NaN after an episode ends."""

    success: Tensor  #: (B,) bool
    steps: Tensor  #: (B,) actuations taken
    phase_steps: Tensor  #: (B, 3) steps of each Phase
    final_dist: Tensor  #: (B, n) true DQdist to the targets at the end
    final_pos_mm: Tensor  #: (B, n)
    final_rot_deg: Tensor  #: (B, n)
    trace_dist: Tensor  #: (B, T + 1, n), index 0 = start
    trace_pos_mm: Tensor
    trace_rot_deg: Tensor
    trace_phase: Tensor  #: (B, T + 1) long, -1 where no step (index 0 and after the end)
    trace_q: Tensor  #: (B, T + 1, M) joint values
    wall_s: float = 0.0
    handed: str = "none"  #: what the simulator handed the controller beyond the seal: none, structure, model
    diverged: Tensor | None = None  #: (B,) bool: the simulation failed (the episode ended, failed)
    why_diverged: list[str | None] | None = None  #: (B,) the simulator's reason where it failed
    model_kind: str | None = None  #: the model the references were handed: true or nominal

    def cpu(self) -> Result:
        """The same result with every tensor on the CPU."""
        return dataclasses.replace(self, **{f.name: getattr(self, f.name).cpu() for f in dataclasses.fields(self)
                                            if isinstance(getattr(self, f.name), torch.Tensor)})


def structure(robot: Robot, points: list[str], enabled: list[int]) -> Tensor:
    """(n, m) bool: which enabled joint moves which point (from the kinematic tree)."""
    return torch.tensor([[robot.joints_moving(p)[j] for j in enabled] for p in points])


def run(ep: Episodes, controller: Controller) -> Result:
    """Run the episodes to the end with ``controller``."""
    t_start = time.perf_counter()
    world = worlds.build(ep, calibrated=controller.needs_model)
    B, n, T = len(ep.seeds), len(ep.points), ep.budget
    q = world.state()
    dtype = q.dtype
    targets = ep.targets.to(dtype)
    seen = world.targets(targets)  # as the controller is given them
    ctx = Context(n_actuators=len(ep.enabled), n_points=n, budget=T,
                  streams=[seeding.controller_seed(s) for s in ep.seeds])
    if controller.needs_model or controller.wants_structure:  # the simulator hands S over
        ctx.structure = world.structure()
    if controller.needs_model:
        ctx.model = world.model()

    nan = float("nan")
    tr_dist = torch.full((B, T + 1, n), nan, dtype=dtype)
    tr_pos, tr_rot = tr_dist.clone(), tr_dist.clone()
    tr_phase = torch.full((B, T + 1), -1, dtype=torch.long)
    tr_q = torch.full((B, T + 1, q.shape[1]), nan, dtype=dtype)
    steps = torch.zeros(B, dtype=torch.long)
    phase_steps = torch.zeros(B, 3, dtype=torch.long)
    success = torch.zeros(B, dtype=torch.bool)
    done = torch.zeros(B, dtype=torch.bool)

    diverged = torch.zeros(B, dtype=torch.bool)

    def record(t: int, rows: Tensor) -> None:
        true = world.poses()
        d = dq.dist(true, targets)
        pos, rot = dq.pose_error(true, targets)
        tr_dist[rows, t], tr_pos[rows, t], tr_rot[rows, t] = d[rows], pos[rows], rot[rows]
        tr_q[rows, t] = world.state()[rows]

    def check(active: Tensor, obs: Tensor) -> None:
        reached = (dq.dist(obs, seen) < ep.sigma).all(-1) & active
        truly = (dq.dist(world.poses(), targets) < ep.sigma).all(-1)
        success[reached] = truly[reached]
        done[reached] = True
        failed = world.diverged().cpu() & active
        diverged[failed] = True
        success[failed] = False
        done[failed] = True

    all_rows = torch.ones(B, dtype=torch.bool)
    record(0, all_rows)
    obs = world.observe()
    check(all_rows, obs)
    controller.reset(obs, seen, ctx)
    for t in range(1, T + 1):
        active = ~done
        if not active.any():
            break
        cmd, phase = checked_act(controller, obs, active, len(ep.enabled))
        cmd = torch.where(active.unsqueeze(-1), cmd.to(dtype), torch.zeros_like(cmd, dtype=dtype))
        applied = world.actuate(cmd, active)
        obs = world.observe()
        controller.observe(obs, applied, active)
        steps += active.long()
        phase_steps[active, phase[active]] += 1
        tr_phase[active, t] = phase[active]
        record(t, active)
        check(active, obs)
    # each episode's final errors where it ended (a robot changed after that step is not its)
    last = steps.view(B, 1, 1).expand(B, 1, n)
    d_end, pos_end, rot_end = (tr.gather(1, last).squeeze(1) for tr in (tr_dist, tr_pos, tr_rot))
    return Result(success=success, steps=steps, phase_steps=phase_steps, final_dist=d_end,
                  final_pos_mm=pos_end, final_rot_deg=rot_end, trace_dist=tr_dist,
                  trace_pos_mm=tr_pos, trace_rot_deg=tr_rot, trace_phase=tr_phase, trace_q=tr_q,
                  wall_s=time.perf_counter() - t_start,
                  handed="model" if ctx.model is not None else "structure" if ctx.structure is not None else "none",
                  diverged=diverged, why_diverged=world.why_diverged(),
                  model_kind=world.model_kind if ctx.model is not None else None)


class ControllerError(KmfbenchError):
    """A controller returned what the episode runner cannot use (a shape, a dtype, a NaN)."""


def checked_act(controller: Controller, obs: Tensor, active: Tensor, m: int) -> tuple[Tensor, Tensor]:
    """``controller.act``, its output checked: actions (B, m) floating point and finite in
    the active rows, phases (B,) integers of :class:`Phase`; anything else is a
    :class:`ControllerError` that names the controller, what it returned and what was due."""
    name = type(controller).__name__
    out = controller.act(obs, active)
    if not (isinstance(out, tuple) and len(out) == 2):
        raise ControllerError(f"{name}.act returned {type(out).__name__}, expected (actions, phases)")
    cmd, phase = out
    B = obs.shape[0]
    if not isinstance(cmd, torch.Tensor) or tuple(cmd.shape) != (B, m) or not cmd.is_floating_point():
        got = (f"a {cmd.dtype} tensor of shape {tuple(cmd.shape)}" if isinstance(cmd, torch.Tensor)
               else type(cmd).__name__)
        raise ControllerError(f"{name}.act returned actions as {got}, expected a floating-point tensor of shape "
                              f"(B, m) = ({B}, {m})")
    if not isinstance(phase, torch.Tensor) or tuple(phase.shape) != (B,) or phase.is_floating_point() \
            or phase.dtype == torch.bool:
        got = (f"a {phase.dtype} tensor of shape {tuple(phase.shape)}" if isinstance(phase, torch.Tensor)
               else type(phase).__name__)
        raise ControllerError(f"{name}.act returned phases as {got}, expected an integer tensor of shape (B,) = "
                              f"({B},)")
    bad = active & ~torch.isfinite(cmd).all(-1)
    if bad.any():
        raise ControllerError(f"{name}.act returned non-finite actions for {int(bad.sum())} active episode(s), "
                              f"first row {int(torch.nonzero(bad)[0])}")
    odd = active & ((phase < min(Phase)) | (phase > max(Phase)))  # Phase is 0, 1, 2
    if odd.any():
        raise ControllerError(f"{name}.act returned phase {int(phase[odd][0])}, not one of "
                              f"{', '.join(f'{p.name.lower()}={int(p)}' for p in Phase)}")
    return cmd, phase.long()


def end_reason(res: Result, b: int) -> str:
    """How episode b ended: reached (success), stopped (its observed poses were within sigma,
    its true ones not), budget (every step spent) or diverged (its simulation failed; with the
    simulator's reason in parentheses where it gives one, e.g. MuJoCo's warning)."""
    if res.diverged is not None and bool(res.diverged[b]):
        why = res.why_diverged[b] if res.why_diverged is not None else None
        return f"diverged ({why})" if why else "diverged"
    if bool(res.success[b]):
        return "reached"
    return "stopped" if int(res.steps[b]) < res.trace_dist.shape[1] - 1 else "budget"


def result_rows(res: Result) -> list[dict]:
    """One dict per episode with the results.csv metrics (worst control point first)."""
    rows = []
    for b in range(res.success.shape[0]):
        worst = int(res.final_dist[b].argmax())
        rows.append({
            "success": bool(res.success[b]),
            "steps": int(res.steps[b]),
            "final_dist": float(res.final_dist[b, worst]),
            "pos_err_mm": float(res.final_pos_mm[b].max()),
            "rot_err_deg": float(res.final_rot_deg[b].max()),
            "ee_pos_err_mm": float(res.final_pos_mm[b, -1]),
            "ee_rot_err_deg": float(res.final_rot_deg[b, -1]),
            "discovery_steps": int(res.phase_steps[b, Phase.DISCOVERY]),
            "explore_steps": int(res.phase_steps[b, Phase.EXPLORE]),
            "control_steps": int(res.phase_steps[b, Phase.CONTROL]),
            "start_dist": float(res.trace_dist[b, 0].max()),
            "ee_start_dist": float(res.trace_dist[b, 0, -1]),
            "handed": res.handed,
            "end": end_reason(res, b),
        })
    return rows

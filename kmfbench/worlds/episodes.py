"""What a world builds its plant from: B episodes on one robot (their starts, targets, seeds,
budget and the settings of their world, nuisances and model), and a change of the plant's
kinematics during them. The episode runner (:mod:`kmfbench.episode`) runs them; the worlds
read them. It sits below both, so that the world side never imports the runner.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import torch

from kmfbench.contract import DEFAULT_BUDGET, DEFAULT_SIGMA
from kmfbench.robots.model import Robot

Tensor = torch.Tensor


@dataclass
class Change:
    """The plant's kinematics change: from step ``step`` on (after that many actuations; 0:
    from the start) the robot is ``robot`` (same joints, other geometry)."""

    step: int
    robot: Robot


@dataclass
class Episodes:
    """B episodes on one robot. Shapes: ``q0`` (B, M) all joints, ``targets`` (B, n, 8)."""

    robot: Robot
    points: list[str]
    q0: Tensor
    targets: Tensor
    seeds: list[int]
    enabled: list[int] | None = None  #: indices of the actuated joints (default: all)
    budget: int = DEFAULT_BUDGET
    sigma: float = DEFAULT_SIGMA
    noise_mm: float = 0.0  #: std of the tracking noise on each position axis
    noise_deg: float = 0.0  #: std of the tracking noise on each rotation axis
    limits: bool = True  #: clamp to the robot's joint limits
    change: Change | None = None
    model_robot: Robot | None = None  #: a model-based controller's model (default: robot)
    model_kind: str = "nominal"  #: what the references are handed: the nominal model, or the plant's (true)
    #: the nominal model's error sizes (:class:`kmfbench.robots.nominal.ModelErrors`; none: exact)
    model_errors: dict[str, float] | None = None
    #: the references' servos compensate gravity with the nominal masses (the physics world;
    #: :func:`kmfbench.worlds.build` keeps it for the references' worlds only)
    model_gravity: bool = False
    world: str = "kinematic"  #: the world's name (:mod:`kmfbench.worlds`)
    world_settings: dict = dataclasses.field(default_factory=dict)  #: its settings
    gain_error: float = 0.0  #: the nuisances (:mod:`kmfbench.worlds.nuisances`)
    actuation_noise: float = 0.0
    backlash: float = 0.0
    camera: str = "world"
    actuators: str = "listed"

    def __post_init__(self):
        if self.enabled is None:
            self.enabled = list(range(self.robot.n_joints))
        B, n = len(self.seeds), len(self.points)
        if tuple(self.q0.shape) != (B, self.robot.n_joints) or tuple(self.targets.shape) != (B, n, 8):
            raise ValueError(f"q0 {tuple(self.q0.shape)} and targets {tuple(self.targets.shape)} do not fit "
                             f"{B} seeds, {n} points and {self.robot.n_joints} joints")

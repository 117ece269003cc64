"""The parameters of the built-in controllers, without torch: what a study's ``params`` are
checked against when it is planned (:mod:`kmfbench.controllers` names them by preset).
Each controller's module says what its parameters do; kmf's are in
:mod:`kmfbench.controllers.kmf_params`.
"""

from __future__ import annotations

from typing import ClassVar, Literal

from pydantic import BaseModel, ConfigDict, Field

#: the ``position_first`` parameter of the baselines that take kmf's phase as an option
POSITION_FIRST = Field(None, gt=0, description="positions first (m), as kmf's: the rotations weigh nothing in the "
                                               "step until every point has come within this distance of its "
                                               "target's position")
#: and its end on a stall (kmf's too)
POSITION_PATIENCE = Field(4, ge=1, description="positions first also ends after this many steps in a row in which "
                                               "the worst point's distance to its target's position has not fallen "
                                               "below 0.95 times its best, once it has fallen below 0.95 times its "
                                               "first (a stalled phase; null: only within reach)")


#: a search space: dotted parameter path -> (low, high, log scale)
Space = dict[str, tuple[float, float, bool]]


class Params(BaseModel):
    """Base of every controller's parameters: unknown keys are errors. ``search_space``: what
    ``kmfbench tune`` searches (none by default: a controller that declares nothing is tuned
    over nothing)."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)
    search_space: ClassVar[Space] = {}


class Servo(Params):
    """The servo toward intermediate targets that kmf, screws, broyden and the references share:
    each step aims at the pose at DQdist ``step`` along the ScLERP path to the target and
    moves no actuator by more than ``max_action``."""

    step: float = Field(0.15, gt=0, description="DQdist from the current pose to the intermediate target")
    interpolation: Literal["decoupled", "screw"] = Field(
        "decoupled", description="ScLERP of the intermediate targets: decoupled (translation and rotation "
                                 "apart) or screw (along the screw motion)")
    max_action: float = Field(0.2, gt=0, description="largest increment of one actuator per step (its units)")


class LeastSquaresServo(Servo):
    """:class:`Servo` by damped least squares on a Jacobian (broyden's estimate, the true model's,
    screws' model's), with kmf's positions-first phase as an option."""

    damping: float = Field(0.2, ge=0, description="damping of the least squares (m or rad); 0.2 reached more "
                                                  "random targets than 0.01 or 0.1 on kmf9, and as many on panda, "
                                                  "ur5 and iiwa14 (oracle-servo)")
    position_first: float | None = POSITION_FIRST
    position_patience: int | None = POSITION_PATIENCE


class BroydenParams(LeastSquaresServo):
    search_space: ClassVar[Space] = {"step": (0.05, 0.4, True), "damping": (0.01, 1.0, True),
                                     "probe": (0.005, 0.1, True), "alpha": (0.2, 1.0, False)}
    probe: float = Field(0.02, gt=0, description="size of the initial move of each actuator (its units)")
    damping: float = Field(0.1, ge=0, description="damping of the least squares (m or rad); 0.1 reached more "
                                                  "random targets on kmf9 than 0.01")
    alpha: float = Field(1.0, gt=0, le=1, description="Broyden update gain")


class OracleParams(LeastSquaresServo):
    feedback: Literal["camera", "model"] = Field("camera", description="where the current poses come from")


class PlannerParams(Params):
    restarts: int = Field(8, ge=0, description="where the start does not lead to a solution, inverse kinematics "
                                               "from this many random configurations")
    iterations: int = Field(30, ge=1, description="Levenberg-Marquardt iterations per stage")
    tolerance: float = Field(1e-6, gt=0, description="DQdist at every point that counts as solved")
    max_action: float = Field(0.2, gt=0, description="largest increment of one joint per step (rad or m)")
    step: float = Field(0.15, gt=0, description="DQdist to the intermediate target of the servo fallback")
    damping: float = Field(0.2, ge=0, description="damping of the servo fallback (as oracle-servo)")
    latch: bool = Field(False, description="once arrived at its solution and not within sigma, servo from then "
                                           "on (false: back to the solution between servo steps, as the committed "
                                           "reports ran)")


class ScrewsParams(Servo):
    search_space: ClassVar[Space] = {"step": (0.05, 0.4, True), "delta": (0.01, 0.2, True),
                                     "max_action": (0.05, 0.5, True)}
    delta: float = Field(0.05, gt=0, description="the move of each actuator (its units), as kmf's discovery")
    plan: bool = Field(True, description="inverse kinematics on the model and the straight line to its solution; "
                                         "false: damped least squares on the model's Jacobian at every step")
    reidentify: int = Field(1, ge=0, description="new moves where the model fails, at most this many times; then "
                                                 "kmf takes the episode over")


class Sb3Params(Params):
    """A trained Stable-Baselines3 policy (:mod:`kmfbench.controllers.sb3`, docs/rl.md)."""

    policy: str | None = Field(None, description="the saved policy (the .zip of `kmfbench train` or of "
                                                  "stable-baselines3's save); a study's `trained:` sets it per cell")
    algo: Literal["ppo", "sac"] = Field("ppo", description="the algorithm that trained it (the class that loads it)")
    max_action: float = Field(0.2, gt=0, description="the environment's action bound it was trained with: each "
                                                     "increment clipped to +-this (the actuators' units)")
    actions: Literal["box", "unit"] = Field("box", description="what the policy's actions are: `box`, the increments "
                                                                "themselves; `unit`, in [-1, 1], times max_action "
                                                                "(`kmfbench train`'s)")
    batched: bool = Field(False, description="one predict for the whole batch (faster; an episode's last bits then "
                                             "depend on the batch) rather than one per episode")
    trained_steps: int = Field(0, ge=0, description="the environment interactions its training spent (a record, "
                                                    "set from trained.yaml; the report shows it)")

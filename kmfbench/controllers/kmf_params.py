"""The KMF controller's parameters, one sub-model per concept (see :mod:`kmfbench.controllers.kmf`).

A study overrides them by their nesting, for example
``params: {model: {k_over_rank: null, k_over_actuators: 3}, damping: {action: 0.0}}``.
Each sub-model rejects a setting that would do nothing (a taper without the thing it
tapers, a loss of a mode that is not used). Angles in rad, joint increments in the
actuators' own units (rad, m, or a world's declared unit).

The paper gives k = 4 and sigma; the other defaults of ``kmf-paper`` were chosen by a
coordinate search on the paper's robustness setting and its 9-DoF single-point task (other
targets than the studies use); those of ``kmf`` by ``reports/kmf-ablation``.
"""

from __future__ import annotations

from typing import Any, ClassVar, Literal

from pydantic import Field, field_validator, model_validator

from kmfbench.controllers.params import POSITION_PATIENCE, Params, Servo

#: DQdist that counts as "moved" in the discovery, as a fraction of the discovery move:
#: half of what a revolute or prismatic joint's move gives every point it moves
DISCOVERY_THRESHOLD = 0.25
#: L-BFGS gradient tolerance of DQreg (the iteration count, not this, ends a solve in practice)
LBFGS_TOL = 1e-10


def _unused(p: Params, fields: tuple[str, ...], why: str) -> None:
    """Refuse ``fields`` set away from their defaults where they would do nothing (``why``)
    (at its default a field may be written out, as a run's resolved study.yaml does)."""
    for f in fields:
        if getattr(p, f) != type(p).model_fields[f].default:
            raise ValueError(f"{f} does nothing {why}")


class LocalModel(Params):
    """The local model: which observations, how many, one fit for all points or one each."""

    k: int = Field(4, ge=1, description="neighbours in each local model (the paper: 4)")
    k_over_actuators: int | None = Field(None, ge=0, description="when set, k = the number of actuators + this")
    k_over_rank: int | None = Field(
        None, ge=0, description="when set, k = min(m, 6 n) + this: m actuators, n points, min(m, 6 n) the largest "
                                "rank the points' displacements can have (a snake's end effector needs 9, not 53)")
    neighbours: Literal["pose", "recent"] = Field(
        "pose", description="nearest by the point's pose before (pose) or the latest observations (recent)")
    kernel: float | None = Field(
        None, gt=0, description="locally weighted fit: the ridge on an observation's weight grows by "
                                "(1 + (d / kernel)^2), d the DQdist of its pose before from the current pose")
    min_observations: int | None = Field(
        None, ge=1, description="control starts once this many observations exist (default: k); until k exist, "
                                "the local model uses all of them")
    combine: Literal["averaged", "fused"] = Field(
        "averaged", description="averaged: eqs. 26-28, one fit per point; fused: eq. 29, one fit for all points")
    fused_loss: Literal["distances", "squares"] | None = Field(
        None, description="fused: the sum of DQdist (eq. 29; the default) or of its squares")
    averaging: Literal["per_point", "per_actuator"] | None = Field(
        None, description="averaged: the denominator of eq. 26; per_point (the default) as printed (the zero padding Z "
                                 "dilutes an actuator that moves only some points: with three points, the joints "
                                 "that move only the end effector get b_3 / 3); per_actuator, an average over the "
                                 "points that actuator moves")

    @model_validator(mode="after")
    def _meaningful(self) -> LocalModel:
        if self.k_over_rank is not None and self.k_over_actuators is not None:
            raise ValueError("give k_over_rank or k_over_actuators, not both")
        if self.combine == "fused" and self.averaging is not None:
            raise ValueError("averaging does nothing with combine: fused")
        if self.combine == "averaged" and self.fused_loss is not None:
            raise ValueError("fused_loss does nothing with combine: averaged")
        return self


class Fit(Params):
    """DQreg (eq. 25): the ridge on the weights, L-BFGS, the proximal term."""

    lbfgs_iters: int = Field(20, ge=0, description="L-BFGS iterations per DQreg solve (0: the least-squares "
                                                   "solution of the linearised DQreg only)")
    proximal: float = Field(0.0, ge=0, description="mu of the proximal term mu * s * |w - w_lin|^2 of the L-BFGS "
                                                   "solve (s: the neighbours' squared displacements, w_lin: the "
                                                   "linearised solution); 0: the paper's plain DQreg")
    ridge: float = Field(0.01, ge=0, description="ridge on the weights w, relative to the neighbours' squared "
                                                 "displacements (unique fits where neighbours are degenerate); "
                                                 "with ridge_min, the largest ridge")
    ridge_min: float | None = Field(
        None, gt=0, description="an adaptive ridge (a Levenberg-Marquardt damping): halved, down to ridge_min, "
                                "after a control step whose relative miss (predicted against observed "
                                "displacement, worst point) is below ridge_good, doubled up to ridge above "
                                "ridge_bad (default: fixed)")
    ridge_good: float = Field(0.3, gt=0, description="relative miss below which the adaptive ridge halves")
    ridge_bad: float = Field(0.6, gt=0, description="relative miss above which the adaptive ridge doubles")

    @model_validator(mode="after")
    def _meaningful(self) -> Fit:
        if self.ridge_min is None:
            _unused(self, ("ridge_good", "ridge_bad"), "without ridge_min (a fixed ridge)")
        elif self.ridge_min > self.ridge:
            raise ValueError(f"ridge_min {self.ridge_min} is above ridge {self.ridge}")
        if self.ridge_good > self.ridge_bad:
            raise ValueError(f"ridge_good {self.ridge_good} is above ridge_bad {self.ridge_bad}")
        if self.lbfgs_iters == 0 and self.proximal > 0:
            raise ValueError("proximal does nothing with lbfgs_iters 0 (no L-BFGS refinement)")
        return self


class Explore(Params):
    """Pseudo-random primitives (eq. 18), re-exploration on a failed prediction, excitation."""

    delta: float = Field(0.02, gt=0, description="exploration primitive half-range (actuator units)")
    steps: int | Literal["rank"] = Field(
        2, description="exploration steps after discovery (rank: until the observations number min(m, 6 n))")
    kind: Literal["random", "orthogonal"] = Field(
        "random", description="random: uniform in [-delta, delta] per actuator (eq. 18); orthogonal: delta along "
                              "the actuator direction the neighbours' primitives span least")
    reexplore_steps: int = Field(2, ge=0, description="exploration steps on a failed prediction")
    reexplore_threshold: float = Field(
        0.005, gt=0, description="DQdist between predicted and observed displacement that re-explores")
    excite: float = Field(0.0, ge=0, description="a move of this size along the actuator direction the neighbours "
                                                 "span least, added to each control actuation")
    excite_taper: float | None = Field(
        None, gt=0, description="where the worst point's DQdist to its target d is below this, the excite move is "
                                "excite * d / excite_taper (default: it does not shrink)")
    discovery_delta: float | None = Field(None, gt=0, description="the discovery move (default: delta)")

    @field_validator("steps", mode="before")
    @classmethod
    def _steps(cls, v: object) -> object:
        if v == "rank" or (isinstance(v, int) and not isinstance(v, bool) and v >= 0):
            return v
        raise ValueError("steps is a number of steps (an integer >= 0) or 'rank'")

    @model_validator(mode="after")
    def _meaningful(self) -> Explore:
        if self.excite == 0:
            _unused(self, ("excite_taper",), "without excite")
        return self


class Positions(Params):
    """Positions first (:class:`~kmfbench.controllers.base.PositionsFirst`)."""

    first: float | None = Field(
        None, gt=0, description="until every point has once come within this distance (m) of its target's "
                                "position, the intermediate targets keep the current rotations and DQreg fits the "
                                "translations alone, with the ridge `ridge` (default: no such phase)")
    patience: int | None = POSITION_PATIENCE
    ridge: float = Field(1.0, ge=0, description="the ridge of DQreg while positions come first")

    @model_validator(mode="after")
    def _meaningful(self) -> Positions:
        if self.first is None:
            _unused(self, ("patience", "ridge"), "without first (no positions-first phase)")
        return self


class Damping(Params):
    """The damping of the actuation's size and of the robot's offset from its start."""

    action: float = Field(
        0.0, ge=0, description="mu_b of mu_b * (s / s_a) * |b|^2 added to DQreg (b the actuation the weights give, "
                               "s the neighbours' squared displacements, s_a their primitives'): damped least "
                               "squares, which keeps moves along a redundant robot's self-motion small near a "
                               "target; 0: none, as the paper")
    scale: Literal["actuators", "rank"] = Field(
        "actuators", description="what `action` is relative to: the mean squared gain over all m actuator "
                                 "directions, or (rank) over the min(m, 6 n) that move the points")
    posture: float = Field(
        0.0, ge=0, description="mu_p of mu_p * ((m - r) / r) * (s / s_a) * |q + b - q_0|^2 added to DQreg "
                               "(q - q_0 the increments made since the start or the last limit escape, "
                               "r = min(m, 6 n)): keeps a redundant robot near where it started; 0 where the "
                               "points take every direction; 0: none, as the paper")
    posture_taper: float | None = Field(
        None, gt=0, description="where the worst point's DQdist to its target d is below this, the posture damping "
                                "is multiplied by (d / posture_taper)^2 (default: it is not)")

    @model_validator(mode="after")
    def _meaningful(self) -> Damping:
        if self.posture == 0:
            _unused(self, ("posture_taper",), "without posture")
        return self


class Escape(Params):
    """The escape from a joint limit where the descent stalls pressed against it."""

    distance: float | None = Field(
        None, gt=0, description="once the worst point's DQdist to its target has not fallen below 0.95 times its "
                                "best for 4 control steps and the last one was cut short by a limit, the next step "
                                "moves the cut actuators this far away from their limits, twice as far at each "
                                "later escape, 3 times at most (default: no escape)")


class KMFParams(Servo):
    """Parameters of the KMF controller (the servo's ``step`` as the paper's, 0.1)."""

    search_space: ClassVar[dict[str, tuple[float, float, bool]]] = {
        "step": (0.05, 0.4, True), "explore.delta": (0.01, 0.2, True), "fit.proximal": (0.3, 30.0, True),
        "damping.action": (1e-3, 0.1, True), "damping.posture": (2e-3, 0.2, True)}

    discovery: Literal["move", "given", "none", "auto"] = Field(
        "move", description="actuator discovery (eq. 17): move each actuator once; given: S from the simulator "
                            "(the results record it); none: no moves, every actuator taken to move every point; "
                            "auto: move where m <= 6 n, none where m > 6 n")
    step: float = Field(0.1, gt=0, description="DQdist from the current pose to the intermediate target")
    model: LocalModel = Field(default_factory=LocalModel)
    fit: Fit = Field(default_factory=Fit)
    explore: Explore = Field(default_factory=Explore)
    positions: Positions = Field(default_factory=Positions)
    damping: Damping = Field(default_factory=Damping)
    escape: Escape = Field(default_factory=Escape)

    @model_validator(mode="after")
    def _meaningful(self) -> KMFParams:
        if self.discovery in ("given", "none") and self.explore.discovery_delta is not None:
            raise ValueError(f"explore.discovery_delta does nothing with discovery: {self.discovery}")
        return self


#: the ``kmf`` preset: the paper's local models at their best (``reports/kmf-ablation``)
KMF_PRESET: dict[str, Any] = {
    "discovery": "auto", "step": 0.2,
    "model": {"neighbours": "recent", "k_over_rank": 3, "combine": "fused", "fused_loss": "squares",
              "min_observations": 1},
    "fit": {"lbfgs_iters": 5, "proximal": 3.0, "ridge_min": 1e-4},
    "explore": {"steps": "rank", "kind": "orthogonal", "delta": 0.05, "reexplore_threshold": 0.05,
                "reexplore_steps": 1, "excite": 0.02, "excite_taper": 0.15},
    "positions": {"first": 0.3},
    "damping": {"action": 0.01, "scale": "rank", "posture": 0.02, "posture_taper": 0.15},
    "escape": {"distance": 0.8},
}

#: what ``kmfbench tune`` searches for ``kmf-paper``: the paper's method keeps its structure
#: (no damping, no proximal term); its servo step and its moves' size are what it leaves open
PAPER_SPACE: dict[str, tuple[float, float, bool]] = {"step": (0.05, 0.4, True), "explore.delta": (0.01, 0.2, True)}

"""The kinematic-model-free (KMF) multi-point controller (AlAttar et al. 2021, Section 4).

Per episode, in lockstep over a batch:

1. **Actuator discovery** (eq. 17): each actuator moves once by ``discovery_delta``, one
   after another; a control point "moves" if its DQdist to its pose before exceeds
   ``discovery_threshold``. This gives S (n x m) and ``a_i = s_i . s_i``. It costs m
   steps, and one more for an actuator that a joint limit stops (it moves the other way
   then). ``discovery: given`` takes S from the simulator instead (as the paper did);
   ``discovery: none`` makes no moves and takes every actuator to move every point;
   ``discovery: auto`` moves where m <= 6 n and makes no moves where m > 6 n.
2. **Exploration** (eq. 18): ``explore_steps`` pseudo-random primitives, uniform in
   ``[-delta, delta]`` per actuator (joint-position increments, as in the paper).
3. **Control**: every actuation, of any phase, is stored as an observation: each point's
   pose before, its DQrel displacement (eq. 11) and the primitive. For each point i the
   intermediate target is the pose on the ScLERP path toward its target at DQdist
   ``step``; the k observations nearest to the point's current pose (by DQdist of the
   pose before) form psi_i (eq. 22) and A_i (eq. 23); DQreg (eq. 25) gives w_i; and
   ``b_i = A_i w_i`` (eq. 24) over the a_i actuators that move point i.
   ``combine: averaged`` applies ``b = sum_r eta_r Z(b_r) / sum_r eta_r`` (eqs. 26 to 28,
   the last row of H, points ordered by a_i); ``averaging`` says what the denominator
   sums over (see :class:`KMFParams`); ``combine: fused`` fits one w to the sum of
   all points' DQdist on the neighbours of the whole arrangement (eq. 29) and applies
   ``b = A_n w``, n the point that the most actuators move (of several such points, the
   one listed last). ``b`` is scaled down to at most ``max_action`` per actuator.
4. **Re-exploration**: after a control step, if the observed displacement of some point
   differs from the predicted one by more than ``reexplore_threshold`` (DQdist), the next
   ``reexplore_steps`` steps explore. The prediction is the DQLC of the point's neighbours
   with the weights that give the applied actuation: ``w`` itself in the fused mode (times
   the ``max_action`` scaling); in the averaged mode, where the applied ``b`` mixes the
   points' actuations, the least-squares ``w`` with ``A_i w = b`` on the point's a_i
   actuators (the local model's prediction for what was actually done).

The episode runner applies the stopping test (every point within sigma of its target).
The controller sees only poses, its targets and the increments the robot made.

No decision depends on the other episodes of a batch or on an arbitrary basis: the
nearest neighbours of equal distance are taken oldest first, and the "least spanned"
direction is not an eigenvector that ``eigh`` happens to return from a repeated
eigenvalue (after discovery the primitives' Gram matrix is ``delta^2 I``) but the
projection of the episode's own random direction onto the whole eigenspace of the
smallest eigenvalue (eigenvalues within ``1e-8`` of the largest count as equal).

Beyond the paper (all off in ``kmf-paper``, measured in ``reports/kmf-ablation``):
``k_over_actuators`` sizes k by the number of actuators, ``k_over_rank`` by min(m, 6 n), the
largest rank the n points' displacements under m actuators can have (a 50-joint snake's
end effector needs 9 neighbours, not 53, which span a path too long to be linear), and
``explore_steps: rank`` explores until that many observations exist; ``discovery: none``
spends no steps on S, which the fused mode needs only to choose its point (on a chain the
last point moves with every actuator, whatever S says), and ``discovery: auto`` makes the
moves only where the local model needs every actuator's direction anyway (m <= 6 n): each
move turns one joint, a screw whose powers DQLC reproduces exactly, so that the
observations of the moves, in the chain's order, make DQLC the robot's product of
exponentials at the start (where m > 6 n, min(m, 6 n) orthogonal exploration steps cost
fewer steps than m moves); ``neighbours: recent`` takes the
latest observations instead of the nearest; ``kernel`` weighs the neighbours by pose
distance through their ridge penalties (locally weighted regression);
``exploration: orthogonal`` explores along the actuator direction the neighbours span
least; ``excite`` adds a small move along that direction to every control actuation
(``excite_taper``: smaller in proportion to the distance left near the target), and
``dither`` uniform noise; ``position_first`` fits the translations alone, toward
intermediate targets that keep the current rotations, until every point has come within
that distance of its target's position (a large rotation to make otherwise leads a chain
of three-joint segments into the segments' other solution for that rotation, where the
distance has a local minimum: ``reports/robustness-10k``) or, with ``position_patience``,
until the phase stalls, its distance no longer falling while the local model predicts its
steps (``reports/panda-start``); ``ridge_min`` adapts each episode's
ridge as a Levenberg-Marquardt damping, halved after a control step that its local model
predicted well and doubled after one it missed, between ``ridge_min`` and ``ridge`` (a small
ridge lets the last steps to the target use the directions its neighbours span least, a
large one keeps an unreliable model's steps short); ``action_damping`` adds the size of the
actuation the weights give to DQreg's objective, as damped least squares does: near a target a
local model fitted to the recent moves credits moves along a redundant robot's self-motion
with displacements they do not make (``benchmarks/near_target_steps.py``), and the damping
keeps such moves small (``damping_scale: rank`` makes it relative to the local model's mean
squared gain over the directions that move the points, not over all actuators, so that a
hyper-redundant robot is damped as much as an arm: ``reports/hyper-redundancy``); ``posture``
damps where the actuation takes the robot, measured from where it started (the sum of the
increments it has made, which the controller knows; from where a limit escape took it, after
one), beside the actuation's size: a
hyper-redundant robot whose local model credits its self-motion with displacements it does
not make otherwise drifts, step by small step, into coiled configurations far from its start,
where the model from its recent moves fails (snake50's three points: ``reports/hyper-redundancy``);
it is in proportion to the robot's self-motion dimensions per dimension of the points'
displacements, (m - r) / r with r = min(m, 6 n), so 0 where the points take every direction,
and ``posture_taper`` makes it vanish, in proportion to the square of the distance left, near
the target, which it would otherwise hold the points off;
``limit_escape`` moves an actuator that a joint limit stopped away from that limit, once
the worst point has stalled there for ``escape_patience`` control steps (twice as far at
each later escape, ``max_escapes`` at most): a controller that follows the distance
downhill stalls where the way to the target leads through a joint limit, as the Panda's
elbow does from its home (panda_joint4 at its limit, on the side of the elbow's fold away
from targets that need it folded: ``reports/precision``), and the escape puts the joint
where the descent may go the other way; ``min_observations`` starts control before k
observations exist; ``lbfgs_iters: 0`` keeps the least-squares solution of the linearised
DQreg (the start of L-BFGS) without refining it.

``model: screws`` (the ``kmf`` preset; ``kmf-local`` keeps the local models) reads the
discovery moves differently: each turns one actuator, and the ordered product of powers of
the moves' screw displacements (each point's pose after over its pose before, in the frame
before) is the robot's product of exponentials, its forward kinematics at every joint
vector, exact for a chain of revolute and prismatic joints whose actuators are listed from
its base (:mod:`~kmfbench.controllers.screws`). The controller knows the increments it made
(``q - q_0``) and so where it is on that model. With ``plan`` it solves inverse kinematics on
the model (the oracle's Levenberg-Marquardt, point by point along the chain, with random
restarts from its own stream) and moves along the straight line in joint space to the
solution; it learns a joint limit where one cuts a step (the retry of a discovery move
included) and plans anew within the limits met; arrived short of the target, or without
``plan``, it takes the damped least-squares step on the model's Jacobian. Where the model
mispredicts a control step (relative miss beyond ``screws_miss``), has no solution within
``plan_tolerance``, or the distance stalls away from any limit, the moves are made again
from there (``reidentify`` times: a robot that changed); where that happens again, the
episode goes on with the local models above.

The pieces: the observations and the neighbour search in :mod:`~kmfbench.controllers.memory`,
the discovery moves in :mod:`~kmfbench.controllers.probing` (shared with ``broyden``), the
two combining modes in :mod:`~kmfbench.controllers.combining`.
"""

from __future__ import annotations

import functools
import math
from typing import Literal

import torch
from pydantic import Field, field_validator

from kmfbench import dq, dqreg, seeding
from kmfbench.controllers import combining, planner, screws
from kmfbench.controllers.base import (
    POSITION_PATIENCE,
    Context,
    Controller,
    Params,
    Phase,
    PositionsFirst,
    action_scale,
)
from kmfbench.controllers.dls import dls_step, stacked_error, without_rotations
from kmfbench.controllers.memory import Memory
from kmfbench.controllers.probing import Probing

Tensor = torch.Tensor

PLAN_ITERATIONS = 30  #: Levenberg-Marquardt iterations per stage of the plan (as the oracle's)


class KMFParams(Params):
    """Parameters of the KMF controller. Angles in rad (joint increments in rad or m).

    The paper gives k = 4 and sigma; the other defaults were chosen by a coordinate search
    on the paper's robustness setting and its 9-DoF single-point task (other targets than
    the studies use), see the README.
    """

    k: int = Field(4, ge=1, description="neighbours in each local model (the paper: 4)")
    k_over_actuators: int | None = Field(
        None, ge=0, description="when set, k = the number of actuators + this (overrides k)")
    k_over_rank: int | None = Field(
        None, ge=0, description="when set, k = min(m, 6 n) + this (overrides k and k_over_actuators): m actuators, "
                                "n points, min(m, 6 n) the largest rank the points' displacements can have")
    combine: Literal["averaged", "fused"] = Field(
        "averaged", description="averaged: eqs. 26-28, one fit per point; fused: eq. 29, one fit")
    delta: float = Field(0.02, gt=0, description="exploration primitive half-range (rad or m)")
    explore_steps: int | Literal["rank"] = Field(
        2, description="exploration steps after discovery (rank: until the observations number min(m, 6 n), "
                       "the local model's largest rank)")
    reexplore_steps: int = Field(2, ge=0, description="exploration steps on a failed prediction")
    reexplore_threshold: float = Field(
        0.005, gt=0, description="DQdist between predicted and observed displacement that re-explores")
    step: float = Field(0.1, gt=0, description="DQdist from the current pose to the intermediate target")
    interpolation: Literal["decoupled", "screw"] = Field(
        "decoupled", description="ScLERP of the intermediate targets")
    max_action: float = Field(0.2, gt=0, description="largest increment of one actuator per step (rad or m)")
    neighbours: Literal["pose", "recent"] = Field(
        "pose", description="nearest by the point's pose before (pose) or the latest observations (recent)")
    kernel: float | None = Field(
        None, gt=0, description="locally weighted fit: the ridge on an observation's weight grows by "
                                "(1 + (d / kernel)^2), d the DQdist of its pose before from the current pose")
    exploration: Literal["random", "orthogonal"] = Field(
        "random", description="random: uniform in [-delta, delta] per actuator (eq. 18); orthogonal: delta "
                              "along the actuator direction the neighbours' primitives span least")
    dither: float = Field(0.0, ge=0, description="uniform noise in [-dither, dither] added to each control "
                                                 "actuation (rad or m), to keep the local model excited")
    excite: float = Field(0.0, ge=0, description="a move of this size (rad or m) along the actuator direction "
                                                 "the neighbours span least, added to each control actuation")
    excite_taper: float | None = Field(
        None, gt=0, description="where the worst point's DQdist to its target d is below this, the excite move "
                                "is excite * d / excite_taper: it shrinks as the target nears (default: it does "
                                "not)")
    min_observations: int | None = Field(
        None, ge=1, description="control starts once this many observations exist (default: k); until k "
                                "exist, the local model uses all of them")
    position_first: float | None = Field(
        None, gt=0, description="positions first: until every control point has once come within this distance "
                                "(m) of its target's position, the intermediate targets keep the current "
                                "rotations and DQreg fits the displacements' translations alone, with the ridge "
                                "position_ridge (default: rotations and translations from the start)")
    position_patience: int | None = POSITION_PATIENCE
    position_ridge: float = Field(1.0, ge=0, description="the ridge of DQreg while positions come first (see ridge)")
    discovery: Literal["move", "given", "none", "auto"] = Field(
        "move", description="actuator discovery (eq. 17): move each actuator once; given: S from the simulator; "
                            "none: no moves, every actuator taken to move every point; auto: move where m <= 6 n "
                            "(the local model needs every actuator's direction), none where m > 6 n")
    discovery_delta: float | None = Field(None, gt=0, description="discovery move (default: delta)")
    discovery_threshold: float | None = Field(
        None, gt=0, description="DQdist that counts as moved (default: discovery_delta / 4, half of "
                                "what a revolute or prismatic joint's move gives every point it moves)")
    eta: list[float] | None = Field(None, description="averaging weights of the points, ordered by a_i "
                                                      "(the last row of H; default: equal)")
    averaging: Literal["per_point", "per_actuator"] = Field(
        "per_point", description="averaged mode, the denominator of eq. 26: per_point, as printed, "
                                 "b'_j = sum_r eta_r Z(b_r)_j / sum_r eta_r over all points, so that the zero "
                                 "padding Z dilutes an actuator that moves only some points (with three equal "
                                 "etas, the joints that move only the end effector get b_3 / 3); per_actuator, "
                                 "b'_j = sum_r eta_r Z(b_r)_j / sum_{r: j moves r} eta_r, an average over the "
                                 "points that actuator j moves")
    ridge: float = Field(0.01, ge=0, description="ridge term on the weights w, relative to the neighbours' squared "
                                               "displacements: makes the fit unique when neighbours are degenerate "
                                               "(a point's unmoved observations); with ridge_min, the largest ridge")
    ridge_min: float | None = Field(
        None, gt=0, description="an adaptive ridge: each episode's ridge starts at ridge and is halved (down to "
                                "ridge_min) after a control step whose relative miss (DQdist between the predicted "
                                "and the observed displacement over the predicted one's, worst point) is below "
                                "ridge_good, doubled (up to ridge) where it is above ridge_bad (default: fixed)")
    ridge_good: float = Field(0.3, gt=0, description="relative miss below which the adaptive ridge halves")
    ridge_bad: float = Field(0.6, gt=0, description="relative miss above which the adaptive ridge doubles")
    fused_loss: Literal["distances", "squares"] = Field(
        "distances", description="fused mode: sum of DQdist (eq. 29) or of its squares (L-BFGS only: the "
                                 "linearised fit is least squares)")
    lbfgs_iters: int = Field(20, ge=0, description="L-BFGS iterations per DQreg solve (0: the least-squares "
                                                   "solution of the linearised DQreg only)")
    lbfgs_tol: float = Field(1e-10, gt=0, description="L-BFGS gradient tolerance")
    proximal: float = Field(0.0, ge=0, description="mu of the proximal term mu * s * |w - w_lin|^2 of the L-BFGS "
                                                   "solve (s: the neighbours' squared displacements, w_lin: the "
                                                   "linearised solution); 0: the paper's plain DQreg")
    action_damping: float = Field(
        0.0, ge=0, description="mu_b of the damping mu_b * (s / s_a) * |b|^2 added to DQreg, b the actuation "
                               "that the weights give (s: the neighbours' squared displacements, s_a: their "
                               "primitives' squared sizes): the damped least squares of a Jacobian controller, "
                               "which keeps moves that the local model credits with motion they do not make "
                               "(along the robot's self-motion, near a target) small; 0: none, as the paper")
    posture: float = Field(
        0.0, ge=0, description="mu_p of the posture damping mu_p * ((m - r) / r) * (s / s_a) * |q + b - q_0|^2 added "
                               "to DQreg (q - q_0: the sum of the increments the robot has made since its start or its "
                               "last limit escape, r = min(m, 6 n)): "
                               "it keeps a redundant robot near where it started, as far as the points' targets "
                               "allow; (m - r) / r, the robot's self-motion dimensions per dimension of the points' "
                               "displacements, makes it 0 where the points take every direction (m <= 6 n); "
                               "0: none, as the paper")
    posture_taper: float | None = Field(
        None, gt=0, description="where the worst point's DQdist to its target d is below this, the posture damping "
                                "is multiplied by (d / posture_taper)^2, so that it does not hold the points off "
                                "their targets (default: it is not)")
    damping_scale: Literal["actuators", "rank"] = Field(
        "actuators", description="what action_damping is relative to: actuators, s / s_a (the mean squared gain of "
                                 "the local model over all m actuator directions); rank, m / min(m, 6 n) times "
                                 "that, its mean squared gain over the min(m, 6 n) directions that move the points "
                                 "(the mean of the nonzero squared singular values), the same relative damping on "
                                 "every robot however redundant")
    limit_escape: float | None = Field(
        None, gt=0, description="escape from a joint limit (rad or m): once the worst point's DQdist to its target "
                                "has not fallen below 0.95 times its best for escape_patience control steps and "
                                "the last control step was cut short by a limit, the next step moves the cut "
                                "actuators this far away from their limits, twice as far at each later escape of "
                                "the episode, max_escapes times at most (default: no escape)")
    escape_patience: int = Field(4, ge=1, description="control steps without a 5 % gain before a limit escape")
    max_escapes: int = Field(3, ge=1, description="limit escapes in an episode at most")
    model: Literal["local", "screws"] = Field(
        "local", description="local: the paper's local models of the neighbours (eqs. 22 to 25); screws (with "
                             "discovery moves): the product of exponentials of the moves' screw displacements "
                             "(kmfbench.controllers.screws) and a damped least-squares step on its Jacobian")
    screws_damping: float = Field(0.2, ge=0, description="damping of the least squares on the screws' Jacobian "
                                                         "(m or rad, as oracle-servo's)")
    plan: bool = Field(False, description="with the screws model: inverse kinematics on it (the oracle's, with "
                                          "restarts from the episode's stream in +-pi about the start, within the "
                                          "joint limits met so far), then the straight line in joint space to its "
                                          "solution, max_action per step; a step that a joint limit cuts plans "
                                          "anew with that limit; arrived short of the target, the least-squares "
                                          "step")
    plan_tolerance: float = Field(0.01, gt=0, description="plan: the DQdist at every point within which the "
                                                          "inverse kinematics counts as solved (a model from noisy "
                                                          "poses fits a multi-point target only so far)")
    restarts: int = Field(8, ge=0, description="plan: random starts of the inverse kinematics where the "
                                               "current joints lead to no solution")
    reidentify: int = Field(1, ge=0, description="with the screws model: after a control step that it mispredicts "
                                                 "by more than screws_miss, or escape_patience control steps without "
                                                 "a 5 % gain away from any joint limit, the discovery moves are made "
                                                 "again from there and the model rebuilt (the robot may have "
                                                 "changed), at most this many times")
    screws_miss: float = Field(0.3, gt=0, description="relative miss of the screws model (DQdist between the "
                                                      "predicted and the observed pose after a control step over the "
                                                      "step's, worst point) that calls for new discovery moves")
    solver: Literal["batched", "torch"] = Field(
        "batched", description="batched: one L-BFGS history per problem; torch: torch.optim.LBFGS alone")

    @field_validator("explore_steps", mode="before")
    @classmethod
    def _explore_steps(cls, v: object) -> object:
        if v == "rank" or (isinstance(v, int) and not isinstance(v, bool) and v >= 0):
            return v
        raise ValueError("explore_steps is a number of steps (an integer >= 0) or 'rank'")


class KMF(Controller):
    """The KMF multi-point controller (see the module docstring)."""

    Params = KMFParams

    @classmethod
    def check(cls, params: KMFParams, n_points: int) -> tuple[str, str] | None:
        if params.eta is not None and len(params.eta) != n_points:
            return "eta", f"eta has {len(params.eta)} weights for {n_points} control points"
        if params.ridge_min is not None and params.ridge_min > params.ridge:
            return "ridge_min", f"ridge_min {params.ridge_min} is above ridge {params.ridge}"
        if params.ridge_good > params.ridge_bad:
            return "ridge_good", f"ridge_good {params.ridge_good} is above ridge_bad {params.ridge_bad}"
        return None

    # ------------------------------------------------------------------ reset

    def reset(self, obs: Tensor, targets: Tensor, ctx: Context) -> None:
        p: KMFParams = self.params
        B, n, _ = obs.shape
        m = ctx.n_actuators
        self.B, self.n, self.m, self.dtype = B, n, m, obs.dtype
        rank = min(m, 6 * n)
        self.k = p.k if p.k_over_actuators is None else m + p.k_over_actuators
        if p.k_over_rank is not None:
            self.k = rank + p.k_over_rank
        discovery = p.discovery
        if discovery == "auto":  # the moves where the local model needs all m directions
            discovery = "move" if rank == m else "none"
        explore_steps = p.explore_steps
        if explore_steps == "rank":  # until min(m, 6 n) observations exist: the m moves give as many
            explore_steps = 0 if discovery == "move" else rank
        self.min_obs = min(self.k, p.min_observations or self.k)
        self.damping = action_damping(p, m, n)
        self.posture = p.posture * (m - rank) / rank
        self.offset = torch.zeros(B, m, dtype=obs.dtype)  # q - q_0: the sum of the increments made
        self.targets = targets
        cap = ctx.budget + 1
        self.memory = Memory(B, cap, n, m, obs.dtype)
        # every exploratory primitive of episode b is drawn from its own seed
        self.randoms = torch.stack([torch.rand(cap, m, generator=seeding.generator(s, "kmf-explore"),
                                               dtype=obs.dtype, device="cpu") for s in ctx.seeds]).to(obs.device)
        self.randoms = 2 * self.randoms - 1
        # and every random direction (isotropic: projected onto an eigenspace it stays so)
        self.directions = torch.stack([torch.randn(cap, m, generator=seeding.generator(s, "kmf-direction"),
                                                   dtype=obs.dtype, device="cpu") for s in ctx.seeds]).to(obs.device)
        self.draws = torch.zeros(B, dtype=torch.long)
        disc_delta = p.discovery_delta or p.delta
        self.disc_threshold = p.discovery_threshold or disc_delta / 4
        given = discovery != "move"
        self.explore_steps = explore_steps
        self.probe = Probing(B, m, disc_delta, obs.dtype, done=given)
        if given:
            structure = ctx.structure if discovery == "given" else torch.ones(n, m, dtype=torch.bool)
            self.S = structure.unsqueeze(0).expand(B, n, m).clone()
            self.explore_left = torch.full((B,), explore_steps, dtype=torch.long)
        else:
            self.S = torch.zeros(B, n, m, dtype=torch.bool)
            self.explore_left = torch.zeros(B, dtype=torch.long)
        self.before = obs
        self.phase = torch.full((B,), -1, dtype=torch.long)
        self.pred = dq.identity((B, n), obs.dtype)
        self.first = PositionsFirst(B, p.position_first, obs.device, p.position_patience, obs.dtype)
        self.ridge = torch.full((B,), p.ridge, dtype=obs.dtype, device=obs.device)
        # the limit escape: the best worst-point distance, steps without gain, the actuators
        # a limit cut in the last control step (+1: cut moving up, -1: down), escapes made
        self.best = torch.full((B,), float("inf"), dtype=obs.dtype)
        self.no_gain = torch.zeros(B, dtype=torch.long)
        self.pressed = torch.zeros(B, m, dtype=obs.dtype)
        self.escapes = torch.zeros(B, dtype=torch.long)
        self.cmd = torch.zeros(B, m, dtype=obs.dtype)
        self.escaping = torch.zeros(B, dtype=torch.bool)
        # the screws model: the start poses, each actuator's discovery displacements and increments
        self.start = obs
        self.joints = torch.zeros(B, m, dtype=obs.dtype)  # q - q_0 since the start (never reset)
        self.screws = dq.identity((B, n, m), obs.dtype)
        self.amounts = torch.zeros(B, m, dtype=obs.dtype)
        self.origin = torch.zeros(B, m, dtype=obs.dtype)  # the joints (q - q_0) where the moves began
        self.screwed = p.model == "screws" and not given
        self.local = torch.full((B,), not self.screwed, dtype=torch.bool)  # the episodes on the local models
        # the joint limits met so far (q - q_0), the plan's goal (q - q_0; nan: none yet)
        self.lo = torch.full((B, m), -torch.inf, dtype=obs.dtype)
        self.hi = torch.full((B, m), torch.inf, dtype=obs.dtype)
        self.goal = torch.full((B, m), torch.nan, dtype=obs.dtype)
        self.planning = torch.full((B,), self.screwed and p.plan, dtype=torch.bool)
        self.reidentified = torch.zeros(B, dtype=torch.long)
        self.missed = torch.zeros(B, dtype=torch.bool)  # the screws model mispredicted the last control step
        self.seeds = ctx.seeds

    # -------------------------------------------------------------------- act

    def act(self, obs: Tensor, active: Tensor) -> tuple[Tensor, Tensor]:
        p: KMFParams = self.params
        B, m = self.B, self.m
        if self.screwed:  # a miss, or a stall away from the limits: the moves anew, from here; after
            # reidentify of them, the local models (the robot is not a chain of screws that stays put)
            stalled = ~self.planning & (self.no_gain >= p.escape_patience) & (self.pressed == 0).all(-1)
            suspect = ~self.local & ~self.probe.probing() & (stalled | self.missed) & active
            spent = suspect & (self.reidentified >= p.reidentify)
            self.local |= spent
            self.missed &= ~spent
            rows = torch.nonzero(suspect & ~spent).squeeze(-1)
            if len(rows):
                self.probe.restart(rows)
                self.start[rows] = obs[rows]
                self.origin[rows] = self.joints[rows]
                self.screws[rows] = dq.identity((len(rows), self.n, m), self.dtype)
                self.amounts[rows] = 0.0
                self.goal[rows] = torch.nan
                self.planning[rows] = p.plan
                self.reidentified[rows] += 1
                self.missed[rows] = False
                self.no_gain[rows] = 0
                self.best[rows] = float("inf")
        discovering = self.probe.probing()
        exploring = ~discovering & ((self.explore_left > 0) | (self.memory.count < self.min_obs))
        phase = torch.full((B,), int(Phase.CONTROL), dtype=torch.long)
        phase[exploring] = int(Phase.EXPLORE)
        phase[discovering] = int(Phase.DISCOVERY)
        cmd = torch.zeros(B, m, dtype=self.dtype)

        self.probe.command(cmd, torch.nonzero(discovering & active).squeeze(-1))

        escaping = torch.zeros(B, dtype=torch.bool)
        if p.limit_escape is not None:  # a stall at a limit: away from it, in place of a control step
            escaping = (~discovering & ~exploring & (self.no_gain >= p.escape_patience) & (self.pressed != 0).any(-1)
                        & (self.escapes < p.max_escapes))
            phase[escaping] = int(Phase.EXPLORE)
        rows = torch.nonzero(exploring & active).squeeze(-1)
        if p.exploration == "orthogonal" and len(rows):
            cmd[rows] = p.delta * self._least_spanned(rows)
        else:
            cmd[rows] = p.delta * self.randoms[rows, self.draws[rows]]
        self.draws[rows] += 1
        self.explore_left[rows] = (self.explore_left[rows] - 1).clamp(min=0)

        rows = torch.nonzero(escaping & active).squeeze(-1)
        if len(rows):
            size = p.limit_escape * 2.0 ** self.escapes[rows].to(self.dtype)
            cmd[rows] = -self.pressed[rows] * size.unsqueeze(-1)
            self.escapes[rows] += 1
            self.no_gain[rows] = 0
            self.best[rows] = float("inf")
            self.pressed[rows] = 0
            if self.screwed:  # a plan anew from where the escape goes
                self.goal[rows] = torch.nan
                self.planning[rows] = p.plan

        rows = torch.nonzero((phase == Phase.CONTROL) & active).squeeze(-1)
        if len(rows):
            left = dq.dist(obs[rows], self.targets[rows]).amax(-1)  # (R,) the worst point's distance to go
            local = self.local[rows]
            if (~local).any():  # the screws model knows every direction: no dither, no excitation
                cmd[rows[~local]] = self._screws_control(obs[rows[~local]], rows[~local])
            left, rows = left[local], rows[local]
            if len(rows):
                cmd[rows], self.pred[rows] = self._control(obs[rows], rows, left)
            if p.dither > 0:
                cmd[rows] += p.dither * self.randoms[rows, self.draws[rows]]
            if p.excite > 0:
                size = p.excite
                if p.excite_taper is not None:
                    size = p.excite * (left.unsqueeze(-1) / p.excite_taper).clamp(max=1.0)
                cmd[rows] += size * self._least_spanned(rows)
            if p.dither > 0 or p.excite > 0:
                self.draws[rows] += 1
        self.before = obs
        self.phase = phase
        self.cmd = cmd
        self.escaping = escaping
        return cmd, phase

    def _least_spanned(self, rows: Tensor) -> Tensor:
        """(R, m) unit actuator direction least represented in the last k primitives, from
        each episode's next random direction (see :meth:`Memory.least_spanned`)."""
        return self.memory.least_spanned(rows, self.k, self.directions[rows, self.draws[rows]])

    def _model(self, rows: Tensor) -> screws.Model:
        """The screws models of the rows, in joints from where their moves began."""
        o = self.origin[rows]
        return screws.Model(self.start[rows], self.screws[rows], self.amounts[rows], self.lo[rows] - o,
                            self.hi[rows] - o)

    def _plan(self, rows: Tensor) -> None:
        """The goals of the rows' plans: inverse kinematics on their screws models, point by
        point in the order of their own S, from their joints, else from random ones."""
        p: KMFParams = self.params
        model = self._model(rows)
        x = self.joints[rows] - self.origin[rows]
        goal, err = torch.empty_like(x), torch.empty(len(rows), dtype=x.dtype)
        patterns, which = torch.unique(self.S[rows].flatten(1), dim=0, return_inverse=True)
        for g in range(len(patterns)):  # the rows with the same S
            sel = torch.nonzero(which == g).squeeze(-1)
            S = patterns[g].view(self.n, self.m)
            q, d = planner.staged_ik(model.rows(sel), self.targets[rows[sel]], x[sel].unsqueeze(1), S, PLAN_ITERATIONS)
            goal[sel], err[sel] = q[:, 0], d[:, 0]
            left = sel[d[:, 0] >= p.plan_tolerance]
            if len(left) and p.restarts:
                draws = torch.stack([torch.rand(p.restarts, self.m, dtype=x.dtype, device="cpu",
                                                generator=seeding.generator(self.seeds[b], "kmf-restarts"))
                                     for b in rows[left].tolist()])
                q, d = planner.staged_ik(model.rows(left), self.targets[rows[left]], math.pi * (2 * draws - 1), S,
                                         PLAN_ITERATIONS)
                q, d = planner.nearest_solution(q, d, x[left], p.plan_tolerance)
                take = d < err[left]
                goal[left] = torch.where(take.unsqueeze(-1), q, goal[left])
                err[left] = torch.where(take, d, err[left])
        self.goal[rows] = goal + self.origin[rows]
        # no solution on the model: the least-squares step, and the model is suspect (new moves)
        unsolved = rows[err >= p.plan_tolerance]
        self.planning[unsolved] = False
        self.missed[unsolved] = True

    def _screws_control(self, obs: Tensor, rows: Tensor) -> Tensor:
        """Actuations (R, m) from the screws models: along the plan, else the damped least
        squares on the model's Jacobian toward the intermediate targets."""
        p: KMFParams = self.params
        targets, far = self.first.targets(obs, self.targets[rows], rows)  # once per control step
        fresh = self.planning[rows] & torch.isnan(self.goal[rows]).any(-1)
        if fresh.any():
            self._plan(rows[fresh])
        b = torch.empty(len(rows), self.m, dtype=self.dtype)
        move = self.goal[rows] - self.joints[rows]
        arrived = move.abs().amax(-1) < 1e-12
        self.planning[rows[arrived]] = False
        along = self.planning[rows]  # (the plan may have found no solution)
        # the straight line to the plan's goal, bounded
        b[along] = move[along] * action_scale(move[along], p.max_action).unsqueeze(-1)
        s = ~along
        if s.any():  # the damped least squares on the model's Jacobian
            x = (self.joints[rows[s]] - self.origin[rows[s]]).unsqueeze(1)
            J = self._model(rows[s]).jacobian_at(x)[:, 0].flatten(1, 2)
            sf = None if far is None else far[s]
            J, e = without_rotations(J, stacked_error(obs[s], targets[s], p.step, p.interpolation), sf)
            b[s] = dls_step(J, e, p.screws_damping, p.max_action)
        return b

    def _control(self, obs: Tensor, rows: Tensor, left: Tensor) -> tuple[Tensor, Tensor]:
        """Actuations (R, m) and predicted displacements (R, n, 8) for the control rows, whose
        worst point is ``left`` (R,) from its target."""
        p: KMFParams = self.params
        targets, far = self.first.targets(obs, self.targets[rows], rows)
        ridge, omega = (p.ridge if p.ridge_min is None else self.ridge[rows]), None
        if far is not None:  # positions first: the translations alone fit, with position_ridge
            omega = (~far).to(self.dtype).unsqueeze(-1).expand(-1, self.n)
            ridge = torch.as_tensor(ridge, dtype=self.dtype, device=far.device).expand(far.shape)
            ridge = ridge.masked_fill(far, p.position_ridge)
        inter = dq.step_toward(obs, targets, p.step, p.interpolation)
        want = dq.rel(obs, inter)  # (R, n, 8) desired displacements
        idx = self.memory.neighbours(obs, rows, self.k, p.neighbours, fused=p.combine == "fused")  # (R, n, k)
        poses, D, A = self.memory.gather(rows, idx)  # (R, n, k, 8), (R, n, k, 8), (R, n, k, m)
        S = self.S[rows].to(self.dtype)  # (R, n, m)
        factor = None
        if p.kernel is not None:  # (R, n, k): each neighbour's pose distance, per point
            factor = 1.0 + dq.dist_sq(poses, obs.unsqueeze(2)) / p.kernel ** 2
        fit = functools.partial(dqreg.solve, solver=p.solver, max_iter=p.lbfgs_iters, tol=p.lbfgs_tol,
                                proximal=p.proximal, action_damping=self.damping)
        posture, offset = None, None
        if self.posture > 0:
            posture = torch.full((len(rows),), self.posture, dtype=self.dtype)
            if p.posture_taper is not None:
                posture = posture * (left.to(posture.device) / p.posture_taper).clamp(max=1.0) ** 2
            offset = self.offset[rows]
        if p.combine == "fused":
            b, W = combining.fused(D, A, S, want, factor, functools.partial(fit, sum_of=p.fused_loss),
                                   p.max_action, ridge, omega, posture, offset)
        else:
            b, W = combining.averaged(D, A, S, want, factor, fit, combining.eta_weights(S, p.eta), p.averaging,
                                      p.max_action, ridge, omega, posture, offset)
        return b, dq.dqlc(D, W)

    # ---------------------------------------------------------------- observe

    def observe(self, obs: Tensor, applied: Tensor, active: Tensor) -> None:
        p: KMFParams = self.params
        rows = torch.nonzero(active).squeeze(-1)
        disp = dq.rel(self.before[rows], obs[rows])  # (R, n, 8)
        self.memory.store(rows, self.before[rows], disp, applied[rows])
        self.offset[rows] += applied[rows].to(self.offset.device)
        x_before = self.joints[rows] - self.origin[rows]
        self.joints[rows] += applied[rows]
        # after a limit escape the posture damping holds the robot where it escaped to, not at its start
        self.offset[rows[self.escaping[rows]]] = 0.0
        ph = self.phase[rows]

        d = rows[ph == Phase.DISCOVERY]
        if len(d):
            j = self.probe.next[d]  # each move's screw (a retry at a limit turns the same joint)
            X = dq.mul(dq.conj(self.before[d]), obs[d])  # (Rd, n, 8)
            self.screws[d, :, j] = dq.mul(self.screws[d, :, j], X)
            self.amounts[d, j] += applied[d, j]
            d, j, _ = self.probe.observe(d, applied)
            moved = dq.dist(self.before[d], obs[d]) > self.disc_threshold  # (Rd, n)
            self.S[d, :, j] = moved
            finished = d[self.probe.next[d] == self.m]
            self.explore_left[finished] = self.explore_steps

        c = ph == Phase.CONTROL
        if p.limit_escape is not None or self.screwed:
            cmd = self.cmd[rows]  # the escape's state lives with the commands, on the CPU
            cut = (cmd - applied[rows].to(cmd.device)).abs() > 1e-9 * cmd.abs().clamp(min=1.0)  # stopped short
        if self.screwed:  # the limits met: where a joint stopped short of its increment
            x = self.joints[rows]
            self.hi[rows] = torch.where(cut & (cmd > 0), torch.minimum(self.hi[rows], x), self.hi[rows])
            self.lo[rows] = torch.where(cut & (cmd < 0), torch.maximum(self.lo[rows], x), self.lo[rows])
            replan = rows[cut.any(-1) & self.planning[rows]]
            self.goal[replan] = torch.nan
        if (p.limit_escape is not None or self.screwed) and c.any():
            cr = rows[c]
            self.pressed[cr] = torch.where(cut[c], torch.sign(cmd[c]), 0.0)
            d = dq.dist(obs[cr], self.targets[cr]).amax(-1).to(cmd.device)
            gain = d < (1.0 - PositionsFirst.STALL_PROGRESS) * self.best[cr]
            self.best[cr] = torch.where(gain, d, self.best[cr])
            self.no_gain[cr] = torch.where(gain, 0, self.no_gain[cr] + 1)
            if self.screwed:  # the stall counts from the plan's end
                along = cr[self.planning[cr]]
                self.no_gain[along] = 0
                self.best[along] = float("inf")
        sc = c & ~self.local[rows]
        if sc.any():  # the screws model's prediction of the pose after the increments made
            cr, xb = rows[sc], x_before[sc]
            model = self._model(cr)
            at = model.fk_at(torch.stack((xb, xb + applied[cr]), dim=1))
            pred = dq.mul(self.before[cr], dq.mul(dq.conj(at[:, 0]), at[:, 1]))
            miss = dq.dist(pred, obs[cr]).amax(-1) / dq.dist(self.before[cr], obs[cr]).amax(-1).clamp(min=1e-12)
            self.missed[cr] = miss > p.screws_miss
        c = c & self.local[rows]
        if c.any():
            cr = rows[c]
            err = dq.dist(self.pred[cr], disp[c]).amax(-1)
            if p.ridge_min is not None:
                pred = self.pred[cr]  # the predicted displacements' own DQdist (from no motion)
                size = dq.safe_sqrt(dq.rel_dist_sq(dq.qnormalize(pred[..., :4]), dq.translation(pred))).amax(-1)
                self.ridge[cr] = adapted_ridge(self.ridge[cr], err / size.clamp(min=1e-12), p)
            bad = cr[err > p.reexplore_threshold]
            self.explore_left[bad] = p.reexplore_steps
            self.first.missed(bad)  # a positions-first phase stalls only where the model predicts


def action_damping(p: KMFParams, m: int, n: int) -> float:
    """The ``action_damping`` that DQreg is handed for m actuators and n points: relative to
    the mean squared gain ``s / s_a`` over all m actuator directions, or (``damping_scale:
    rank``) over the min(m, 6 n) that move the points. Where the displacements are a
    Jacobian's images of isotropic primitives, ``s / s_a = |J|_F^2 / m`` while the mean
    nonzero squared singular value is ``|J|_F^2 / min(m, 6 n)``: per actuator, the damping of
    a 50-joint snake's end effector would be 6/50 of a 6-joint arm's for the same gains."""
    if p.damping_scale == "rank":
        return p.action_damping * (m / min(m, 6 * n))
    return p.action_damping


def adapted_ridge(ridge: Tensor, miss: Tensor, p: KMFParams) -> Tensor:
    """The adaptive ridge after a control step (a Levenberg-Marquardt damping): halved where
    the relative miss of the prediction is below ``ridge_good``, doubled where it is above
    ``ridge_bad``, within ``[ridge_min, ridge]``."""
    factor = torch.where(miss < p.ridge_good, 0.5, torch.where(miss > p.ridge_bad, 2.0, 1.0)).to(ridge.dtype)
    return (ridge * factor).clamp(min=p.ridge_min, max=p.ridge)

"""Controllers by name: a study names one and overrides its parameters.

A name is one of

- a preset (:data:`PRESETS`): a built-in controller class and the parameter values it
  starts from;
- ``package.module:Class``: a :class:`Controller` subclass in the user's own package
  (importable where the study runs);
- the name of an entry point in the group ``kmfbench.controllers`` (:data:`ENTRY_POINTS`)
  that an installed package declares, pointing at such a class.

Every controller's parameters are validated by its ``Params`` model, with the same
one-line errors (unknown parameter, wrong value) for all three kinds.
"""

from __future__ import annotations

import importlib
from importlib import metadata
from typing import Any

import pydantic

from kmfbench.controllers.base import Context, Controller, Params, Phase
from kmfbench.controllers.broyden import Broyden
from kmfbench.controllers.kmf import KMF
from kmfbench.controllers.oracle import Oracle
from kmfbench.controllers.planner import Planner
from kmfbench.errors import KmfbenchError
from kmfbench.inputs import did_you_mean, field_path, first_error

ENTRY_POINTS = "kmfbench.controllers"  #: the entry-point group of users' controllers

#: kmf-local's parameters (the local models at their best), on which kmf builds
_KMF_LOCAL: dict[str, Any] = {"discovery": "auto", "explore_steps": "rank", "neighbours": "recent", "k_over_rank": 3,
                               "combine": "fused", "fused_loss": "squares", "min_observations": 1,
                               "excite": 0.02, "excite_taper": 0.15, "exploration": "orthogonal",
                               "delta": 0.05, "reexplore_threshold": 0.05, "reexplore_steps": 1, "step": 0.15,
                               "lbfgs_iters": 5, "proximal": 3.0, "position_first": 0.2, "ridge_min": 1e-4,
                               "action_damping": 0.01, "damping_scale": "rank", "limit_escape": 0.8,
                               "posture": 0.02, "posture_taper": 0.15}

#: name -> (class, preset parameters)
PRESETS: dict[str, tuple[type[Controller], dict[str, Any]]] = {
    # the paper's structure: k = 4, one fit per point, averaged (eqs. 26 to 28); the values
    # the paper leaves open are the class defaults, chosen by measurement
    "kmf-paper": (KMF, {}),
    # the paper's local models at their best (see reports/kmf-ablation): discovery moves where the local model
    # needs every actuator's direction (m <= 6 n); where fewer suffice, no moves (the fused
    # fit needs no S on a chain: its last point moves with every actuator) but min(m, 6 n)
    # orthogonal exploration steps, as many as the local model's largest rank; a local model
    # from the latest min(m, 6 n) + 3 observations, one fit for all points (DQreg on the sum
    # of squared DQdist by L-BFGS from the linearised solution, with a proximal term that
    # keeps it near that solution), control from the first observation on with a small move
    # along the least explored direction added to each actuation (shrinking within one step
    # of the target, so that it does not push the robot off a target it is about to reach), one exploration step
    # along that direction when a prediction fails, and positions first: the translations
    # alone are fitted (with a larger ridge) until every point has come within 0.2 m of its
    # target, so that a large rotation does not lead the arm into the wrong solution, or
    # until that phase stalls (4 steps without a 5 % gain: the class default); an
    # adaptive ridge, from 0.01 down to 1e-4 while the local model predicts well; and a
    # damping of the actuation's size (as damped least squares), so that near a target a
    # redundant robot is not moved along its self-motion, which the model credits with a
    # motion it does not make, relative to the model's gain over the directions that move
    # the points (not over all actuators: a snake's 50 joints would thin it out); and an
    # escape from a joint limit where it stalls pressed against one, 0.8 rad away, then
    # 1.6 and 3.2 (the Panda's elbow from its home: reports/precision); and, on a redundant
    # robot, a damping of its offset from where it started, so that a snake does not drift
    # into coils along the self-motion its model misjudges (0 where m <= 6 n, fading within
    # DQdist 0.15 of the target: reports/hyper-redundancy)
    "kmf-local": (KMF, _KMF_LOCAL),
    # the default: the discovery moves on every robot, and the product of exponentials of their
    # screw displacements as the robot's model (exact for a chain of revolute and prismatic
    # joints whose actuators are listed from its base); inverse kinematics on it, the straight
    # line in joint space to the solution, planned anew at each joint limit met; new moves
    # where the model mispredicts a step or stalls, and where it does so again, kmf-local's
    # local models for the rest of the episode (reports/kmf-ablation)
    "kmf": (KMF, {**_KMF_LOCAL, "model": "screws", "discovery": "move", "plan": True}),
    # the model-based references: inverse kinematics, then joint-space steps (the floor of
    # the step counts); the classic damped-least-squares servo with the true Jacobian
    "oracle": (Planner, {}),
    "oracle-servo": (Oracle, {}),
    "broyden": (Broyden, {}),
}


def _checked(cls: Any, name: str, field: str | None) -> type[Controller]:
    if not (isinstance(cls, type) and issubclass(cls, Controller)):
        raise KmfbenchError(f"'{name}' is not a kmfbench Controller subclass", field=field)
    params = getattr(cls, "Params", None)
    if not (isinstance(params, type) and issubclass(params, Params)):
        raise KmfbenchError(f"controller '{name}' has no Params (a subclass of kmfbench.controllers.Params)",
                            field=field)
    if getattr(cls, "__abstractmethods__", None):
        raise KmfbenchError(f"controller '{name}' does not define {', '.join(sorted(cls.__abstractmethods__))}",
                            field=field)
    return cls


def _import(name: str, field: str | None) -> type[Controller]:
    """``package.module:Class`` -> the class."""
    module_name, _, attr = name.partition(":")
    if not module_name or not attr:
        raise KmfbenchError(f"'{name}': expected package.module:Class", field=field)
    try:
        module = importlib.import_module(module_name)
    except Exception as e:  # the user's module: any error on import is theirs to see
        raise KmfbenchError(f"cannot import '{module_name}' for controller '{name}' "
                            f"({type(e).__name__}: {e})", field=field) from None
    obj: Any = module
    for part in attr.split("."):
        if not hasattr(obj, part):
            raise KmfbenchError(f"module '{module_name}' has no '{attr}'" + did_you_mean(
                part, [n for n in dir(obj) if not n.startswith("_")]), field=field)
        obj = getattr(obj, part)
    return _checked(obj, name, field)


def entry_points() -> dict[str, metadata.EntryPoint]:
    """The controllers that installed packages declare, by entry-point name."""
    return {ep.name: ep for ep in metadata.entry_points(group=ENTRY_POINTS)}


def lookup(name: str, field: str | None = None) -> tuple[type[Controller], dict[str, Any]]:
    """A controller name (preset, ``package.module:Class`` or entry point) -> its class and
    the parameter values it starts from."""
    if name in PRESETS:
        return PRESETS[name]
    if ":" in name:
        return _import(name, field), {}
    eps = entry_points()
    if name in eps:
        try:
            cls = eps[name].load()
        except Exception as e:
            raise KmfbenchError(f"cannot load the entry point '{name}' ({eps[name].value}) of controller "
                                f"'{name}' ({type(e).__name__}: {e})", field=field) from None
        return _checked(cls, name, field), {}
    known = [*PRESETS, *eps]
    raise KmfbenchError(f"unknown controller '{name}' (known: {', '.join(known)}; or package.module:Class)"
                        + did_you_mean(name, known), field=field)


def params_for(name: str, overrides: dict[str, Any] | None = None, field: str | None = None) -> Params:
    """The validated parameters of a controller with ``overrides``."""
    cls, preset = lookup(name, field)
    try:
        return cls.Params(**{**preset, **(overrides or {})})
    except pydantic.ValidationError as err:
        e = first_error(err)
        loc = field_path(tuple(e["loc"]))
        if e["type"] == "extra_forbidden":
            msg = f"unknown parameter '{loc}' of {name}" + did_you_mean(loc, cls.Params.model_fields)
            raise KmfbenchError(msg, field=field) from None
        msg = e["msg"].removeprefix("Value error, ")
        raise KmfbenchError(f"{msg} (got {e.get('input')!r})", field=f"{field}.{loc}" if field else loc) from None


def make(name: str, overrides: dict[str, Any] | None = None) -> Controller:
    """A controller instance by name with parameter overrides."""
    cls, _ = lookup(name)
    return cls(params_for(name, overrides))


__all__ = ["ENTRY_POINTS", "PRESETS", "Context", "Controller", "Params", "Phase", "entry_points", "lookup", "make",
           "params_for"]

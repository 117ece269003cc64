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
import warnings
from importlib import metadata
from typing import Any

import pydantic

from kmfbench.controllers.base import Context, Controller, Params, Phase
from kmfbench.controllers.broyden import Broyden
from kmfbench.controllers.kmf import KMF
from kmfbench.controllers.kmf_params import KMF_PRESET
from kmfbench.controllers.oracle import Oracle
from kmfbench.controllers.planner import Planner
from kmfbench.controllers.screws import Screws
from kmfbench.errors import KmfbenchError
from kmfbench.inputs import did_you_mean, field_path, first_error

ENTRY_POINTS = "kmfbench.controllers"  #: the entry-point group of users' controllers

#: name -> (class, preset parameters); docs/controllers.md says what each is and why
PRESETS: dict[str, tuple[type[Controller], dict[str, Any]]] = {
    # the paper as printed: k = 4, one fit per point, averaged (eqs. 26 to 28); the values
    # the paper leaves open are the class defaults, chosen by measurement
    "kmf-paper": (KMF, {}),
    # the paper's method at its best: discovery moves where the local model needs every
    # actuator's direction (m <= 6 n), else min(m, 6 n) orthogonal exploration steps; a local
    # model of the latest min(m, 6 n) + 3 observations, one fit for all points (DQreg on the
    # sum of squared DQdist by L-BFGS, with a proximal term), control from the first
    # observation on with a small excitation, positions first (0.2 m), an adaptive ridge,
    # the dampings of the actuation's size and of a redundant robot's offset from its start,
    # and the escape from a joint limit (kmfbench.controllers.kmf_params)
    "kmf": (KMF, KMF_PRESET),
    # a model-learning planner: the discovery moves read as the robot's product of
    # exponentials, inverse kinematics on it, kmf where the model fails
    # (kmfbench.controllers.screws)
    "screws": (Screws, {}),
    # the model-based references: inverse kinematics, then joint-space steps (the floor of
    # the step counts); the classic damped-least-squares servo with the true Jacobian
    "oracle": (Planner, {}),
    "oracle-servo": (Oracle, {}),
    "broyden": (Broyden, {}),
}

#: former names -> their preset (they work, with a warning, for one release)
ALIASES = {"kmf-local": "kmf"}


def merged(base: dict[str, Any], overrides: dict[str, Any]) -> dict[str, Any]:
    """``base`` with ``overrides`` applied, nested mappings merged key by key."""
    out = dict(base)
    for key, value in overrides.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = merged(out[key], value)
        else:
            out[key] = value
    return out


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
    if name in ALIASES:
        warnings.warn(f"controller '{name}' is now called '{ALIASES[name]}'; the old name goes in the next "
                      "release", FutureWarning, stacklevel=2)
        name = ALIASES[name]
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
        return cls.Params(**merged(preset, overrides or {}))
    except pydantic.ValidationError as err:
        e = first_error(err)
        loc = field_path(tuple(e["loc"]))
        if e["type"] == "extra_forbidden":
            model = cls.Params  # the sub-model the unknown key is in, for the suggestion
            for part in e["loc"][:-1]:
                sub = model.model_fields.get(part) if isinstance(part, str) else None
                ann = getattr(sub, "annotation", None)
                if not (isinstance(ann, type) and issubclass(ann, pydantic.BaseModel)):
                    break
                model = ann
            prefix = loc.rsplit(".", 1)[0] + "." if "." in loc else ""
            msg = f"unknown parameter '{loc}' of {name}" + did_you_mean(
                e["loc"][-1], model.model_fields).replace(" (did you mean '", f" (did you mean '{prefix}")
            raise KmfbenchError(msg, field=field) from None
        msg = e["msg"].removeprefix("Value error, ")
        raise KmfbenchError(f"{msg} (got {e.get('input')!r})", field=f"{field}.{loc}" if field else loc) from None


def make(name: str, overrides: dict[str, Any] | None = None) -> Controller:
    """A controller instance by name with parameter overrides."""
    cls, _ = lookup(name)
    return cls(params_for(name, overrides))


__all__ = ["ALIASES", "ENTRY_POINTS", "PRESETS", "Context", "Controller", "Params", "Phase", "entry_points", "lookup",
           "make", "merged", "params_for"]

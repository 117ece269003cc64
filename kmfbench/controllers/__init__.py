"""Controllers by name: a study names one and overrides its parameters.

A name is one of

- a preset (:data:`PRESETS`, and :data:`TRAINED`: those that run a trained policy): a
  built-in controller class and the parameter values it starts from;
- ``package.module:Class``: a :class:`Controller` subclass in the user's own package
  (importable where the study runs);
- the name of an entry point in the group ``kmfbench.controllers`` (:data:`ENTRY_POINTS`)
  that an installed package declares, pointing at such a class.

Every controller's parameters are validated by its ``Params`` model, with the same
one-line errors (unknown parameter, wrong value) for all three kinds. A preset's
parameters are checked without importing its class (nor torch): planning a study needs
only :func:`spec`; :class:`Controller`, :class:`Context`, :class:`Phase` and the classes load
on first use.
"""

from __future__ import annotations

import importlib
import warnings
from collections.abc import Callable
from importlib import metadata
from typing import TYPE_CHECKING, Any, NamedTuple

import pydantic

from kmfbench.controllers import params as _p
from kmfbench.controllers.kmf_params import KMF_PRESET, PAPER_SPACE, KMFParams
from kmfbench.controllers.params import Params
from kmfbench.errors import KmfbenchError
from kmfbench.inputs import did_you_mean, field_path, first_error

if TYPE_CHECKING:
    from kmfbench.controllers.base import Controller

ENTRY_POINTS = "kmfbench.controllers"  #: the entry-point group of users' controllers

class Preset(NamedTuple):
    """A preset: its class (``module:Class``, imported where it runs), the class's ``Params``
    and the parameter values it starts from."""

    target: str
    params: type[Params]
    values: dict[str, Any]
    needs_model: bool = False  #: as its class declares it (known without importing the class)
    #: what ``kmfbench tune`` searches (None: its ``Params.search_space``): dotted path -> (low, high, log)
    space: dict[str, tuple[float, float, bool]] | None = None


#: name -> preset; docs/controllers.md says what each is and why
PRESETS: dict[str, Preset] = {
    # the paper as printed: k = 4, one fit per point, averaged (eqs. 26 to 28); the values
    # the paper leaves open are the class defaults, chosen by measurement
    "kmf-paper": Preset("kmfbench.controllers.kmf:KMF", KMFParams, {}, space=PAPER_SPACE),
    # the paper's method at its best: servo steps of DQdist 0.2, discovery moves where the
    # local model needs every actuator's direction (m <= 6 n), else min(m, 6 n) orthogonal
    # exploration steps; a local model of the latest min(m, 6 n) + 3 observations, one fit for all points (DQreg on the
    # sum of squared DQdist by L-BFGS, with a proximal term), control from the first
    # observation on with a small excitation, positions first (0.3 m), an adaptive ridge,
    # the dampings of the actuation's size and of a redundant robot's offset from its start,
    # and the escape from a joint limit (kmfbench.controllers.kmf_params)
    "kmf": Preset("kmfbench.controllers.kmf:KMF", KMFParams, KMF_PRESET),
    # a model-learning planner: the discovery moves read as the robot's product of
    # exponentials, inverse kinematics on it, kmf where the model fails
    # (kmfbench.controllers.screws)
    "screws": Preset("kmfbench.controllers.screws:Screws", _p.ScrewsParams, {}),
    # the model-based references: inverse kinematics, then joint-space steps (the floor of
    # the step counts); the classic damped-least-squares servo with the true Jacobian
    "oracle": Preset("kmfbench.controllers.planner:Planner", _p.PlannerParams, {}, needs_model=True),
    "oracle-servo": Preset("kmfbench.controllers.oracle:Oracle", _p.OracleParams, {}, needs_model=True),
    "broyden": Preset("kmfbench.controllers.broyden:Broyden", _p.BroydenParams, {}),
    # the hybrid reference: broyden started from the model's Jacobian (no probes), corrected
    # online from the observed motion
    "oracle-broyden": Preset("kmfbench.controllers.broyden:ModelBroyden", _p.BroydenParams, {}, needs_model=True),
}

#: presets that run a trained policy: each needs its policy's file (``params.policy``, or a
#: study's ``trained:``) and an optional extra (``pip install 'kmfbench[rl]'``), so they are
#: kept apart from :data:`PRESETS`, every one of which runs as it is (docs/rl.md)
TRAINED: dict[str, Preset] = {
    # a Stable-Baselines3 policy (PPO or SAC) trained by `kmfbench train` on the study's
    # environment (kmfbench.controllers.sb3)
    "sb3": Preset("kmfbench.controllers.sb3:Sb3", _p.Sb3Params, {}),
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
    from kmfbench.controllers.base import Controller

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


def _canonical(name: str) -> str:
    if name in ALIASES:
        warnings.warn(f"controller '{name}' is now called '{ALIASES[name]}'; the old name goes in the next "
                      "release", FutureWarning, stacklevel=3)
        return ALIASES[name]
    return name


def _preset(name: str) -> Preset | None:
    """The preset of that name (of :data:`PRESETS` or :data:`TRAINED`), or None."""
    return PRESETS.get(name) or TRAINED.get(name)


def lookup(name: str, field: str | None = None) -> tuple[type[Controller], dict[str, Any]]:
    """A controller name (preset, ``package.module:Class`` or entry point) -> its class and
    the parameter values it starts from."""
    name = _canonical(name)
    preset = _preset(name)
    if preset is not None:
        module, _, attr = preset.target.partition(":")
        return getattr(importlib.import_module(module), attr), preset.values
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
    known = [*PRESETS, *TRAINED, *eps]
    raise KmfbenchError(f"unknown controller '{name}' (known: {', '.join(known)}; or package.module:Class)"
                        + did_you_mean(name, known), field=field)


Check = Callable[[Params, int], "tuple[str, str] | None"]  #: ``Controller.check``: (params, n points) -> problem


def spec(name: str, field: str | None = None) -> tuple[type[Params], dict[str, Any], Check | None]:
    """What planning needs of a controller: its ``Params``, the values it starts from and its
    ``check`` (None for a preset, whose class keeps the default, which finds nothing). A
    preset's class is not imported; a user's class is."""
    name = _canonical(name)
    preset = _preset(name)
    if preset is not None:
        return preset.params, preset.values, None
    cls, values = lookup(name, field)
    return cls.Params, values, cls.check


def search_space(name: str, field: str | None = None) -> dict[str, tuple[float, float, bool]]:
    """What ``kmfbench tune`` searches for the controller ``name``: dotted parameter path ->
    (low, high, log scale); the preset's own, else its ``Params.search_space`` (empty: nothing
    to tune)."""
    name = _canonical(name)
    preset = _preset(name)
    if preset is not None and preset.space is not None:
        return dict(preset.space)
    params, _, _ = spec(name, field)
    return dict(getattr(params, "search_space", {}) or {})


def needs_model(name: str, field: str | None = None) -> bool:
    """Whether the controller ``name`` declares ``needs_model`` (a preset's class is not imported)."""
    name = _canonical(name)
    preset = _preset(name)
    if preset is not None:
        return preset.needs_model
    return bool(lookup(name, field)[0].needs_model)


def params_for(name: str, overrides: dict[str, Any] | None = None, field: str | None = None) -> Params:
    """The validated parameters of a controller with ``overrides``."""
    params, preset, _ = spec(name, field)
    try:
        return params(**merged(preset, overrides or {}))
    except pydantic.ValidationError as err:
        e = first_error(err)
        loc = field_path(tuple(e["loc"]))
        if e["type"] == "extra_forbidden":
            model = params  # the sub-model the unknown key is in, for the suggestion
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


_LAZY = ("Context", "Controller", "Phase")  #: from kmfbench.controllers.base, on first use

__all__ = ["ALIASES", "ENTRY_POINTS", "PRESETS", "TRAINED", "Context", "Controller", "Params", "Phase", "Preset",
           "entry_points", "lookup", "make", "merged", "params_for", "spec"]


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        from kmfbench.controllers import base

        return getattr(base, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

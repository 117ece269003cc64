"""Worlds by name: the plants that the episode runner drives (:class:`~kmfbench.worlds.base.World`).

A study's ``world`` is one of

- ``kinematic`` (the default): exact forward kinematics, URDF robots by pytorch-kinematics
  and continuum robots by their closed form (:mod:`kmfbench.worlds.kinematic`);
- ``physics``: MuJoCo, with gravity, servos, friction and payloads (:mod:`kmfbench.worlds.physics`);
- ``package.module:Class``: a :class:`World` subclass of the user's own;
- the name of an entry point in the group ``kmfbench.worlds`` (:data:`ENTRY_POINTS`).

Every world takes the nuisances of real hardware (:mod:`kmfbench.worlds.nuisances`) around it.
A built-in world's settings and check are read without importing it (nor torch):
planning a study needs only :func:`spec`.
"""

from __future__ import annotations

import importlib
from importlib import metadata
from typing import TYPE_CHECKING, Any

import pydantic

from kmfbench.errors import KmfbenchError
from kmfbench.inputs import did_you_mean, field_path, first_error
from kmfbench.worlds import physics_settings
from kmfbench.worlds.base import Settings, World

if TYPE_CHECKING:
    from kmfbench.worlds.episodes import Episodes

ENTRY_POINTS = "kmfbench.worlds"  #: the entry-point group of users' worlds
BUILTIN = {"kinematic": "kmfbench.worlds.kinematic:KinematicWorld", "physics": "kmfbench.worlds.physics:PhysicsWorld"}
#: a built-in world's settings and check (as its class has them: tests/test_structure.py)
_BUILTIN_SPEC = {"kinematic": (Settings, World.check),
                 "physics": (physics_settings.Settings, physics_settings.check)}


def _checked(obj: Any, name: str, field: str | None) -> type[World]:
    if not (isinstance(obj, type) and issubclass(obj, World)):
        raise KmfbenchError(f"'{name}' is not a kmfbench World subclass", field=field)
    if getattr(obj, "__abstractmethods__", None):
        raise KmfbenchError(f"world '{name}' does not define {', '.join(sorted(obj.__abstractmethods__))}",
                            field=field)
    return obj


def _import(spec: str, name: str, field: str | None) -> type[World]:
    module_name, _, attr = spec.partition(":")
    if not module_name or not attr:
        raise KmfbenchError(f"'{spec}': expected package.module:Class", field=field)
    try:
        module = importlib.import_module(module_name)
    except Exception as e:  # the user's module: any error on import is theirs to see
        raise KmfbenchError(f"cannot import '{module_name}' for world '{name}' ({type(e).__name__}: {e})",
                            field=field) from None
    if not hasattr(module, attr):
        raise KmfbenchError(f"module '{module_name}' has no '{attr}'", field=field)
    return _checked(getattr(module, attr), name, field)


def lookup(name: str, field: str | None = None) -> type[World]:
    """A world's name (built in, ``package.module:Class`` or entry point) -> its class."""
    if name in BUILTIN:
        return _import(BUILTIN[name], name, field)
    if ":" in name:
        return _import(name, name, field)
    eps = {ep.name: ep for ep in metadata.entry_points(group=ENTRY_POINTS)}
    if name in eps:
        try:
            cls = eps[name].load()
        except Exception as e:
            raise KmfbenchError(f"cannot load the entry point '{name}' of world '{name}' ({type(e).__name__}: {e})",
                                field=field) from None
        return _checked(cls, name, field)
    known = [*BUILTIN, *eps]
    raise KmfbenchError(f"unknown world '{name}' (known: {', '.join(known)}; or package.module:Class)"
                        + did_you_mean(name, known), field=field)


def spec(name: str, field: str | None = None) -> tuple[type[Settings], Any]:
    """What planning needs of a world: its ``Settings`` and its ``check(robot, task)``; a
    built-in world's class is not imported, a user's is."""
    if name in _BUILTIN_SPEC:
        return _BUILTIN_SPEC[name]
    cls = lookup(name, field)
    return cls.Settings, cls.check


def settings_for(name: str, settings: dict[str, Any], field: str | None = None) -> Settings:
    """The validated settings of the world ``name``."""
    model, _ = spec(name, field)
    try:
        return model(**settings)
    except pydantic.ValidationError as err:
        e = first_error(err)
        loc = field_path(tuple(e["loc"]))
        where = f"{field}.{loc}" if field else loc
        if e["type"] == "extra_forbidden":
            raise KmfbenchError(f"unknown setting '{loc}' of world {name}"
                                + did_you_mean(loc, model.model_fields), field=where) from None
        raise KmfbenchError(f"{e['msg'].removeprefix('Value error, ')} (got {e.get('input')!r})",
                            field=where) from None


def build(ep: Episodes, calibrated: bool = False) -> World:
    """The world of the episodes ``ep``, with their nuisances (``calibrated``: the camera's
    frame and the actuators' order known, as the model-based references have them)."""
    import dataclasses

    import torch

    from kmfbench.worlds.nuisances import NuisancedWorld, Nuisances

    cls = lookup(ep.world)
    if ep.model_gravity and not calibrated:  # only the references' servos compensate gravity
        ep = dataclasses.replace(ep, model_gravity=False)
    world = cls(ep, settings_for(ep.world, ep.world_settings))
    nz = Nuisances(gain_error=ep.gain_error, actuation_noise=ep.actuation_noise, backlash=ep.backlash,
                   noise_mm=ep.noise_mm, noise_deg=ep.noise_deg, camera=ep.camera, actuators=ep.actuators)
    if nz == Nuisances():
        return world
    robot = ep.robot
    lo, hi = robot.lower[ep.enabled], robot.upper[ep.enabled]
    if not ep.limits:
        lo, hi = torch.full_like(lo, -torch.inf), torch.full_like(hi, torch.inf)
    start = world.state()[:, ep.enabled]
    return NuisancedWorld(world, nz, list(ep.seeds), ep.budget, lo, hi, start, calibrated)


__all__ = ["BUILTIN", "ENTRY_POINTS", "Nuisances", "Settings", "World", "build", "lookup", "settings_for", "spec"]


def __getattr__(name: str) -> Any:
    if name in ("Nuisances", "NuisancedWorld"):
        from kmfbench.worlds import nuisances

        return getattr(nuisances, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

"""The robot registry: the shipped robot files (package data) and the user's folders.

A robot is a URDF file ``NAME.urdf`` or a tendon-driven continuum robot file
``NAME.tdcr.yaml`` (:mod:`kmfbench.robots.continuum`); its registry name is the file name
without ``.urdf`` or ``.tdcr.yaml``. A DH table that generated a URDF sits beside it as
``NAME.dh.yaml``. The shipped robots are package data in
``kmfbench/data/robots/`` (``robots/`` in a source checkout links there), read through
``importlib.resources`` so that an installed wheel has them. Before them comes the user's
folder, ``robots`` in the platform's data folder for kmfbench (``platformdirs``; on Linux
``~/.local/share/kmfbench/robots``), and before that the folders of ``KMFBENCH_ROBOTS``
(separated by ``:``). ``robots add`` copies into the first of ``KMFBENCH_ROBOTS``, else
into the user's folder (never into the installed package), and refuses a name that any
registry folder already has unless forced.
Within one folder a URDF comes before a continuum file of the same name.
"""

from __future__ import annotations

import functools
import hashlib
import os
import shutil
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING

import platformdirs

from kmfbench.errors import KmfbenchError
from kmfbench.inputs import did_you_mean
from kmfbench.robots import urdf as urdf_io
from kmfbench.robots.continuum_file import SUFFIX as CONTINUUM_SUFFIX
from kmfbench.robots.continuum_file import ContinuumStructure, is_continuum_file
from kmfbench.robots.structure import Structure, UrdfStructure

if TYPE_CHECKING:
    from kmfbench.robots.continuum import ContinuumRobot
    from kmfbench.robots.model import Robot

SHIPPED_ROBOTS = Path(str(resources.files("kmfbench") / "data" / "robots"))


def user_dirs() -> list[Path]:
    """The folders named in ``KMFBENCH_ROBOTS``, in order."""
    return [Path(p) for p in os.environ.get("KMFBENCH_ROBOTS", "").split(os.pathsep) if p]


def user_folder() -> Path:
    """The user's robot folder: ``robots`` in the platform's data folder for kmfbench."""
    return platformdirs.user_data_path("kmfbench", appauthor=False) / "robots"


def robot_dirs() -> list[Path]:
    """The registry folders, searched in order: ``KMFBENCH_ROBOTS``, the user's folder, then
    the shipped robots."""
    return [*user_dirs(), user_folder(), SHIPPED_ROBOTS]


def registry_name(path: str | Path) -> str:
    """A robot file's registry name: its file name without ``.urdf`` or ``.tdcr.yaml``."""
    path = Path(path)
    if is_continuum_file(path):
        return path.name[:-len(CONTINUUM_SUFFIX)]
    return path.stem


def _files_in(folder: Path) -> list[Path]:
    found = [*folder.glob("*.urdf"), *folder.glob(f"*{CONTINUUM_SUFFIX}")]
    return sorted(found, key=lambda p: (registry_name(p), is_continuum_file(p)))


def all_robot_files() -> dict[str, list[Path]]:
    """Registry name -> every robot file of that name, in search order (the first one is used)."""
    out: dict[str, list[Path]] = {}
    for d in robot_dirs():
        if d.is_dir():
            for p in _files_in(d):
                out.setdefault(registry_name(p), []).append(p)
    return out


def robot_files() -> dict[str, Path]:
    """Registry name -> robot file path (earlier folders win)."""
    return {name: paths[0] for name, paths in all_robot_files().items()}


def resolve(name_or_path: str, field: str | None = None) -> Path:
    """A registry name or a path to a ``.urdf`` or ``.tdcr.yaml`` file -> the file's path."""
    known = robot_files()
    if name_or_path in known:
        return known[name_or_path]
    p = Path(name_or_path)
    if is_continuum_file(p):
        if not p.is_file():
            raise KmfbenchError(f"no such continuum robot file '{name_or_path}'", field=field)
        return p
    if p.suffix.lower() == ".urdf" or os.sep in name_or_path:
        if not p.is_file():
            raise KmfbenchError(f"no such URDF file '{name_or_path}'", field=field)
        return p
    raise KmfbenchError(f"unknown robot '{name_or_path}' (known: {', '.join(known)})"
                        + did_you_mean(name_or_path, known), field=field)


def load_file(path: str | Path, name: str | None = None) -> Robot | ContinuumRobot:
    """A robot from its file, uncached: a :class:`ContinuumRobot` for ``*.tdcr.yaml``, a
    URDF :class:`Robot` otherwise."""
    if is_continuum_file(path):
        from kmfbench.robots.continuum import ContinuumRobot

        return ContinuumRobot(path, name=name)
    from kmfbench.robots.model import Robot

    return Robot(path, name=name)


def load_structure(path: str | Path, name: str | None = None) -> Structure:
    """A robot's structure from its file, uncached, without torch
    (:mod:`kmfbench.robots.structure`)."""
    if is_continuum_file(path):
        return ContinuumStructure(path, name=name)
    return UrdfStructure(path, name=name)


def check_file(path: str | Path, name: str | None = None) -> Structure:
    """Every check that :func:`load_file` makes of a robot file, without building its
    kinematics (no torch): a continuum file validates; a URDF passes
    :func:`kmfbench.robots.urdf.check`, its links form a tree with a movable joint, and
    yourdfpy parses it (as :class:`~kmfbench.robots.model.Robot` does). Returns its structure."""
    if is_continuum_file(path):
        return ContinuumStructure(path, name=name)
    root, notes = urdf_io.check(path)
    found = UrdfStructure(path, name=name, root=root, notes=notes)
    urdf_io.parse(root, path)
    return found


@functools.lru_cache(maxsize=32)
def _load_cached(path: str, mtime_ns: int, name: str) -> Robot | ContinuumRobot:
    return load_file(path, name=name)


def load(name_or_path: str, field: str | None = None) -> Robot | ContinuumRobot:
    """Load a robot by registry name or file path (cached while the file is unchanged)."""
    path = resolve(name_or_path, field=field)
    return _load_cached(str(path.resolve()), path.stat().st_mtime_ns, registry_name(path))


@functools.lru_cache(maxsize=64)
def _structure_cached(path: str, mtime_ns: int, name: str) -> Structure:
    return load_structure(path, name=name)


def structure(name_or_path: str, field: str | None = None) -> Structure:
    """A robot's structure by registry name or file path, read without torch (cached while
    the file is unchanged): its names and topology, every check of its file but the
    kinematics' (:mod:`kmfbench.robots.structure`)."""
    path = resolve(name_or_path, field=field)
    return _structure_cached(str(path.resolve()), path.stat().st_mtime_ns, registry_name(path))


def _folder_kind(folder: Path) -> str:
    if folder.resolve() == SHIPPED_ROBOTS.resolve():
        return "shipped"
    if any(folder.resolve() == d.resolve() for d in user_dirs()):
        return "KMFBENCH_ROBOTS"
    if folder.resolve() == user_folder().resolve():
        return "user"
    return "file"


def provenance(name_or_path: str) -> dict:
    """Where a robot comes from: its registry name, file, folder, which kind of folder
    (``shipped``, ``KMFBENCH_ROBOTS``, ``user`` or ``file`` for a path given directly), the sha256
    of the file, and the files of the same name that it shadows."""
    path = resolve(name_or_path)
    data = path.read_bytes()
    known = all_robot_files().get(registry_name(path), [])
    registered = any(path.resolve() == p.resolve() for p in known)
    shadows = [str(p.resolve()) for p in known[1:]] if registered and path.resolve() == known[0].resolve() else []
    return {"robot": registry_name(path), "path": str(path.resolve()), "folder": str(path.resolve().parent),
            "origin": _folder_kind(path.parent) if registered else "file",
            "sha256": hashlib.sha256(data).hexdigest(), "shadows": shadows}


def add(urdf: str | Path, name: str | None = None, force: bool = False) -> Path:
    """Validate a robot file (:func:`check_file`), then copy it into the registry: a URDF or a
    continuum robot file ``*.tdcr.yaml``.

    A name that any registry folder already has (a shipped robot included) needs
    ``force``: the new file then replaces or shadows it. Replacing removes a file of the
    other kind with that name from the destination folder (which would otherwise come
    first or stay beside it)."""
    urdf = Path(urdf)
    continuum = is_continuum_file(urdf)
    # raises on a malformed file (or a URDF without movable joints)
    check_file(urdf)
    name = name or registry_name(urdf)
    if not name.replace("_", "").replace("-", "").isalnum():
        raise KmfbenchError(f"robot name '{name}' must be letters, digits, '_' or '-'", field="--name")
    dest_dir = robot_dirs()[0]
    dest = dest_dir / (f"{name}{CONTINUUM_SUFFIX}" if continuum else f"{name}.urdf")
    other = dest_dir / (f"{name}.urdf" if continuum else f"{name}{CONTINUUM_SUFFIX}")
    existing = all_robot_files().get(name, [])
    if existing and not force:
        where = ", ".join(str(p) for p in existing)
        here = [p for p in (dest, other) if p.exists()]
        verb = "replace" if any(p.resolve() == h.resolve() for p in existing for h in here) else "shadow"
        raise KmfbenchError(f"robot '{name}' already exists at {where} (use --force to {verb} it)",
                            field="--name")
    dest_dir.mkdir(parents=True, exist_ok=True)
    tmp = dest.with_name(dest.name + ".tmp")
    shutil.copyfile(urdf, tmp)
    tmp.replace(dest)
    if other.exists():
        other.unlink()
    return dest

"""The robot registry: the URDF files in the top-level ``robots/`` folder.

A robot's registry name is its file name without ``.urdf``. A DH table that generated it
sits beside it as ``NAME.dh.yaml``. ``KMFBENCH_ROBOTS`` (folders separated by ``:``)
puts other folders first; ``robots add`` copies into the first of them.
"""

from __future__ import annotations

import functools
import os
import shutil
from pathlib import Path

from kmfbench.errors import KmfbenchError
from kmfbench.inputs import did_you_mean
from kmfbench.robots.model import Robot

REPO_ROBOTS = Path(__file__).resolve().parents[2] / "robots"


def robot_dirs() -> list[Path]:
    """The registry folders, searched in order."""
    extra = [Path(p) for p in os.environ.get("KMFBENCH_ROBOTS", "").split(os.pathsep) if p]
    return [*extra, REPO_ROBOTS]


def robot_files() -> dict[str, Path]:
    """Registry name -> URDF path (earlier folders win)."""
    out: dict[str, Path] = {}
    for d in robot_dirs():
        if d.is_dir():
            for p in sorted(d.glob("*.urdf")):
                out.setdefault(p.stem, p)
    return out


def resolve(name_or_path: str, field: str | None = None) -> Path:
    """A registry name or a path to a ``.urdf`` file -> the file's path."""
    known = robot_files()
    if name_or_path in known:
        return known[name_or_path]
    p = Path(name_or_path)
    if p.suffix.lower() == ".urdf" or os.sep in name_or_path:
        if not p.is_file():
            raise KmfbenchError(f"no such URDF file '{name_or_path}'", field=field)
        return p
    raise KmfbenchError(f"unknown robot '{name_or_path}' (known: {', '.join(known)})"
                        + did_you_mean(name_or_path, known), field=field)


@functools.lru_cache(maxsize=32)
def _load_cached(path: str, mtime_ns: int, name: str) -> Robot:
    return Robot(path, name=name)


def load(name_or_path: str, field: str | None = None) -> Robot:
    """Load a robot by registry name or URDF path (cached while the file is unchanged)."""
    path = resolve(name_or_path, field=field)
    return _load_cached(str(path.resolve()), path.stat().st_mtime_ns, path.stem)


def add(urdf: str | Path, name: str | None = None, force: bool = False) -> Path:
    """Validate a URDF (it loads and has a movable joint), then copy it into the registry."""
    urdf = Path(urdf)
    Robot(urdf)  # raises on a malformed file or one without movable joints
    name = name or urdf.stem
    if not name.replace("_", "").replace("-", "").isalnum():
        raise KmfbenchError(f"robot name '{name}' must be letters, digits, '_' or '-'")
    dest_dir = robot_dirs()[0]
    dest = dest_dir / f"{name}.urdf"
    if dest.exists() and not force:
        raise KmfbenchError(f"robot '{name}' already exists at {dest} (use --force to replace it)")
    dest_dir.mkdir(parents=True, exist_ok=True)
    tmp = dest.with_name(dest.name + ".tmp")
    shutil.copyfile(urdf, tmp)
    tmp.replace(dest)
    return dest

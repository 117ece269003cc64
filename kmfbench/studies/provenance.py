"""A run's provenance: ``meta.json`` (the machine, its numerics, the versions, the commit, the
robot files, each controller as it ran, the worlds) and ``study.yaml`` (the study resolved,
every default filled in)."""

from __future__ import annotations

import json
import os
import platform
import re
import socket
import subprocess
import sys
import warnings
from datetime import datetime, timezone
from importlib import metadata
from pathlib import Path

import torch
import yaml

from kmfbench import controllers, worlds
from kmfbench.errors import KmfbenchError
from kmfbench.inputs import portable_name
from kmfbench.robots import registry
from kmfbench.studies.plan import Plan, resolved_points, tuned_entry


def _git(*args: str) -> str | None:
    """git in the working folder (where the study is run from), None outside a checkout."""
    try:
        out = subprocess.run(["git", *args], cwd=Path.cwd(), capture_output=True, text=True, timeout=10)
        return out.stdout.strip() if out.returncode == 0 else None
    except (OSError, subprocess.SubprocessError):
        return None


def _cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def numerics() -> dict:
    """What decides the last bits of a float64 result on this machine: the CPU, the vector
    instructions torch's kernels use, the BLAS and LAPACK behind torch and its threads
    (and the environment variables that pin them, where set)."""
    config = torch.__config__.show()

    def build(key: str) -> str | None:
        found = re.search(rf"\b{key}=([^,\s]+)", config)
        return found.group(1) if found else None

    return {"cpu_model": _cpu_model(), "cpu_capability": torch.backends.cpu.get_cpu_capability(),
            "blas": build("BLAS_INFO"), "lapack": build("LAPACK_INFO"),
            "mkl": torch.backends.mkl.is_available(),
            "torch_threads": torch.get_num_threads(), "torch_interop_threads": torch.get_num_interop_threads(),
            "env": {k: os.environ[k] for k in ("MKL_CBWR", "ATEN_CPU_CAPABILITY", "OMP_NUM_THREADS",
                                               "MKL_NUM_THREADS") if k in os.environ}}


def device_info(plan: Plan) -> dict:
    """The torch device the cells run on (``auto`` resolved), its name and the dtype."""
    device = plan.cells[0].device if plan.cells else "cpu"
    name = torch.cuda.get_device_name(torch.device(device)) if device.startswith("cuda") else _cpu_model()
    return {"device": device, "name": name, "dtype": plan.study.dtype, "requested": plan.study.device}


def robot_files(plan: Plan) -> dict:
    """Each robot of the study: its file, folder and sha256 (:func:`registry.provenance`);
    a file that is gone is recorded as such."""
    out = {}
    for name in dict.fromkeys(c.robot for c in plan.cells):
        try:
            out[name] = registry.provenance(name)
        except (KmfbenchError, OSError):
            out[name] = {"robot": name, "path": None, "sha256": None}
    return out


def controller_record(plan: Plan) -> list[dict]:
    """Each controller of the study as it ran: its label, preset or class, whether it ran
    sealed, its complete parameters (the preset's, the study's and the class defaults), the
    preset's own and the class defaults (for the report's table)."""
    classes = {c.label: c.controller_class for c in plan.cells}
    out = []
    for spec, params in zip(plan.study.controllers, plan.params):
        cls = classes.get(spec.display)
        with warnings.catch_warnings():  # an alias has warned when the study was planned
            warnings.simplefilter("ignore", FutureWarning)
            preset = controllers.params_for(spec.name)
        per = None
        if spec.tuned is not None:
            per = tuned_entry(spec, plan.source, "tuned").get("per")
        out.append({"label": spec.display, "name": spec.name, **({"per": per} if per else {}),
                    "class": f"{cls.__module__}.{cls.__qualname__}" if cls is not None else None,
                    "sealed": spec.sealed, "params": params.model_dump(mode="json"),
                    "preset": preset.model_dump(mode="json"), "defaults": type(params)().model_dump(mode="json")})
    return out


def cell_params(plan: Plan) -> dict[str, dict]:
    """The complete parameters of each cell whose controller a sweep changed (by cell index)."""
    base = {spec.display: params.model_dump(mode="json") for spec, params in zip(plan.study.controllers, plan.params)}
    out = {}
    for c in plan.cells:
        p = c.params.model_dump(mode="json")
        if p != base.get(c.label):
            out[str(c.index)] = p
    return out


def world_record(plan: Plan) -> list[dict]:
    """Each world the cells ran in (a sweep may vary it), with its settings complete."""
    out, seen = [], set()
    for c in plan.cells:
        key = (c.world, json.dumps(c.world_settings, sort_keys=True, default=str))
        if key in seen:
            continue
        seen.add(key)
        settings = worlds.settings_for(c.world, c.world_settings)
        out.append({"name": c.world, "settings": settings.model_dump(mode="json")})
    return out


def run_environment(plan: Plan, robots: dict) -> dict[str, str]:
    """The environment variables the run needed to find its inputs: ``KMFBENCH_ROBOTS`` (the
    folders its robots came from, where they came from there) and ``PYTHONPATH`` (the entries
    that its controllers' and worlds' modules were imported from)."""
    import importlib.util

    out = {}
    robot_dirs = [r["folder"] for r in robots.values() if r.get("origin") == "KMFBENCH_ROBOTS"]
    if robot_dirs:
        out["KMFBENCH_ROBOTS"] = os.pathsep.join(dict.fromkeys(robot_dirs))
    entries = [Path(p).resolve() for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]
    names = [spec.name for spec in plan.study.controllers] + [c.world for c in plan.cells]
    used = []
    for name in dict.fromkeys(names):
        module = name.partition(":")[0] if ":" in name else None
        if module is None:
            continue
        try:
            found = importlib.util.find_spec(module)
        except (ImportError, ValueError):
            continue
        origin = Path(found.origin).resolve() if found is not None and found.origin else None
        used += [str(e) for e in entries if origin is not None and e in origin.parents]
    if used:
        out["PYTHONPATH"] = os.pathsep.join(dict.fromkeys(used))
    return out


def provenance(plan: Plan, executor: str, argv: list[str]) -> dict:
    versions = {}
    for pkg in ("kmfbench", "torch", "pytorch-kinematics", "yourdfpy", "pandas", "numpy", "pydantic",
                "typer", "matplotlib", "ray"):
        try:
            versions[pkg] = metadata.version(pkg)
        except metadata.PackageNotFoundError:
            pass
    dirty = _git("status", "--porcelain", "--", ".", ":(exclude)reports")  # the code, not the outputs
    return {
        "study": plan.study.name,
        "study_file": portable_name(plan.source),
        "command": " ".join(["kmfbench", *argv]),
        "executor": executor,
        "seed": plan.study.seed,
        "seeds": plan.study.seed_list(),
        "cells": len(plan.cells),
        "episodes": plan.n_episodes,
        "versions": versions,
        "python": sys.version.split()[0],
        "git_commit": _git("rev-parse", "HEAD"),
        "git_dirty": bool(dirty) if dirty is not None else None,
        "machine": {"host": socket.gethostname(), "platform": platform.platform(),
                    "processor": platform.machine(), "cpus": os.cpu_count(), **numerics()},
        "robots": (robots := robot_files(plan)),
        "environment": run_environment(plan, robots),
        "controllers": controller_record(plan),
        "cell_params": cell_params(plan),
        "worlds": world_record(plan),
        "device": device_info(plan),
        "hosts": [socket.gethostname()],
        "start": datetime.now(timezone.utc).isoformat(timespec="seconds"),
        "end": None,
    }


def resolved_yaml(plan: Plan) -> str:
    """The study with every default filled in, each controller's parameters complete (its
    preset, the overrides and the class defaults): a record that outlives later defaults."""
    data = plan.study.model_dump(mode="json", exclude_none=True)
    for spec, params in zip(data["controllers"], plan.params):
        spec["params"] = params.model_dump(mode="json")
    data["resolved_control_points"] = resolved_points(plan)
    return yaml.safe_dump(data, sort_keys=False)

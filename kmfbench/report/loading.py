"""A run's files as pandas frames: what every part of the report reads."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from kmfbench import contract, inputs
from kmfbench.errors import KmfbenchError
from kmfbench.studies.schema import Study

#: the columns that tell cells apart (those that vary in a run)
IDENTITY = ["robot", "controller", "task", "arrangement", "dof"]


@dataclass
class Run:
    dir: Path
    results: pd.DataFrame
    steps: pd.DataFrame | None
    joints: pd.DataFrame | None
    study: Study  #: study.yaml, read through the study schema
    meta: dict
    summary: pd.DataFrame | None = None  #: steps_summary.csv (traces: summary)
    poses: pd.DataFrame | None = None  #: poses.csv

    @property
    def sweep_columns(self) -> list[str]:
        return [k for k in self.study.sweep if k not in IDENTITY and k in self.results]

    def sigma(self, frame: pd.DataFrame) -> pd.Series:
        """The success radius of each row of ``frame`` (float): its sigma sweep's value (the
        column of :meth:`Study.sigma_axis` holds the value's label), else the study's sigma."""
        axis = self.study.sigma_axis()
        if axis is None or axis not in frame.columns:
            return pd.Series(self.study.sigma, index=frame.index, dtype=float)
        value = {str(label): float(v) for label, v in self.study.sweep[axis].labelled()}
        return frame[axis].astype(str).map(value).astype(float)

    @property
    def identity(self) -> list[str]:
        """The columns that tell cells apart and vary in this run (controller always)."""
        cols = [c for c in IDENTITY + self.sweep_columns if c in self.results]
        return [c for c in cols if c == "controller" or self.results[c].nunique() > 1]


def found(d: str | Path, name: str) -> Path | None:
    """``d/name``, or its packed copy ``d/name.xz`` (as a finished run keeps its traces; an
    older run's ``d/name.gz``)."""
    d = Path(d)
    return next((d / n for n in contract.packed_names(name) if (d / n).exists()), None)


def read_text(d: str | Path, name: str) -> str:
    """The text of ``d/name`` or of its packed copy."""
    path = found(d, name)
    if path is None:
        raise FileNotFoundError(Path(d) / name)
    return contract.unpack(path)


def _csv(d: Path, name: str) -> pd.DataFrame | None:
    path = found(d, name)
    return pd.read_csv(path) if path is not None else None


def load_run(d: str | Path) -> Run:
    d = Path(d)
    path = found(d, contract.RESULTS)
    if path is None:
        raise KmfbenchError(f"no {contract.RESULTS} here: not the output folder of `kmfbench run`", source=str(d))
    results = pd.read_csv(path, keep_default_na=False, na_values=[""])
    results["success"] = results["success"].astype(str).str.lower() == "true"
    for c in ("arrangement", "task", "controller", "robot"):
        if c in results:
            results[c] = results[c].astype(object).where(results[c].notna(), "").astype(str)
    steps, joints, summary, poses = (_csv(d, n) for n in (contract.STEPS, contract.JOINTS, contract.STEPS_SUMMARY,
                                                          contract.POSES))
    if not (d / contract.STUDY).exists():
        raise KmfbenchError(f"no {contract.STUDY} here: not the output folder of `kmfbench run`", source=str(d))
    study = inputs.parse(Study, inputs.load_yaml(d / contract.STUDY), str(d / contract.STUDY))
    meta = json.loads((d / contract.META).read_text()) if (d / contract.META).exists() else {}
    if poses is not None:
        poses["parent"] = poses["parent"].fillna("").astype(str)
    return Run(d, results, steps, joints, study, meta, summary, poses)

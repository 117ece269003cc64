"""The published numbers of a study's ``reference`` beside the cells they describe."""

from __future__ import annotations

import math

import pandas as pd

from kmfbench.studies.schema import Study


def _matches(row: pd.Series, match: dict) -> bool:
    for col, want in match.items():
        if col not in row or pd.isna(row[col]):
            return False
        have = row[col]
        try:
            if float(have) != float(want):
                return False
        except (TypeError, ValueError):
            if str(have) != str(want):
                return False
    return True


def presets(study: Study) -> dict[str, str]:
    """Controller label (as in results.csv) -> its preset name, from the study."""
    return {c.display: c.name for c in study.controllers}


def reference_matches(table: pd.DataFrame, study: Study) -> list[tuple[int, int, int]]:
    """``(reference, value, row)`` for every row of ``table`` that a reference value
    describes: its columns equal the value's ``match`` and its controller is one the
    reference names."""
    preset = presets(study)
    out = []
    for i, ref in enumerate(study.reference):
        for j, v in enumerate(ref.values):
            for r, row in table.iterrows():
                ctrl = str(row["controller"])
                if ref.describes(preset.get(ctrl, ctrl), ctrl) and _matches(row, v.match):
                    out.append((i, j, r))
    return out


def attach_reference(table: pd.DataFrame, study: Study) -> pd.DataFrame:
    """Add ``paper`` (and ``paper_metric``) from the study's reference numbers, on the rows
    they describe only (NaN elsewhere); where several describe a row, the first."""
    table = table.copy()
    table["paper"] = math.nan
    table["paper_metric"] = ""
    refs = study.reference
    for i, j, r in reversed(reference_matches(table, study)):
        table.at[r, "paper"] = refs[i].values[j].value
        table.at[r, "paper_metric"] = refs[i].metric
    return table

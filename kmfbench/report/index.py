"""``kmfbench index REPORTS_DIR``: ``REPORTS_DIR/README.md``, one line per study folder,
from the folders' files alone."""

from __future__ import annotations

import re
from pathlib import Path

import pandas as pd

from kmfbench import contract
from kmfbench.errors import KmfbenchError
from kmfbench.report.loading import Run, found, load_run
from kmfbench.report.statistics import episode_stats, percent, success_text
from kmfbench.report.tables import md

#: the main figure of a report, the first of these that the folder has
MAIN_FIGURES = (contract.FIGURE_SUCCESS_SIGMA, contract.FIGURE_DISTANCE, contract.FIGURE_SUCCESS_BUDGET)
THUMB_WIDTH = 160  #: pixels


def first_sentence(text: str | None) -> str:
    text = " ".join((text or "").split())
    m = re.match(r"(.+?[.?!])(\s|$)", text)
    return (m.group(1) if m else text) or "-"


def _best(results: pd.DataFrame) -> str | None:
    """The controller of ``results`` with the highest success rate over all its episodes, then
    the fewest median steps (of equals, the first in the study), with its interval."""
    rows = [{"controller": c, **episode_stats(g)} for c, g in results.groupby("controller", sort=False)]
    if not rows:
        return None
    t = pd.DataFrame(rows).sort_values(["success", "steps_median"], ascending=[False, True], kind="stable")
    best = t.iloc[0]
    of = f" (best of {len(t)})" if len(t) > 1 else ""
    n = int(best["episodes"])
    return (f"{best['controller']}{of}: {success_text(round(best['success'] * n), n)} "
            f"[{percent(best['success_lo'])}, {percent(best['success_hi'])}] of {n} episodes, median "
            f"{best['steps_median']:g} steps")


def headline(run: Run) -> str:
    """The best model-free controller and, beside it, the best reference (a controller handed
    the model: results.csv's ``handed``; by name, ``oracle*``, in a run written before it)."""
    R = run.results
    model = R["handed"].eq("model") if "handed" in R else R["controller"].str.startswith("oracle")
    parts = [f"{kind}: {best}" for kind, rows in (("model-free", R[~model]), ("reference", R[model]))
             if (best := _best(rows)) is not None]
    return "; ".join(parts)


def line(run: Run, name: str) -> dict[str, str]:
    meta = run.meta
    figure = next((f for f in MAIN_FIGURES if (run.dir / f).exists()), None)
    thumb = (f'<a href="{name}/{figure}"><img src="{name}/{figure}" width="{THUMB_WIDTH}"></a>' if figure
             else "-")
    commit = str(meta.get("git_commit") or "-")[:10] + (" (uncommitted changes)" if meta.get("git_dirty") else "")
    report = f"[{name}]({name}/{contract.REPORT})" if (run.dir / contract.REPORT).exists() else name
    return {"study": report, "what it asks": first_sentence(run.study.description),
            "headline": headline(run), "main figure": thumb, "finished": str(meta.get("end") or "-"),
            "commit": f"`{commit}`" if commit != "-" else "-"}


def write_index(reports: str | Path) -> Path:
    """Write ``reports/README.md`` from the study folders under ``reports``."""
    reports = Path(reports)
    if not reports.is_dir():
        raise KmfbenchError("not a folder", source=str(reports))
    rows = []
    for d in sorted(p for p in reports.iterdir() if p.is_dir() and not p.name.startswith(".")):
        if found(d, contract.RESULTS) is None:
            continue
        rows.append(line(load_run(d), d.name))
    if not rows:
        raise KmfbenchError(f"no study folder here (a folder with {contract.RESULTS})", source=str(reports))
    text = "\n".join([
        "# Reports", "",
        f"One line per study folder: what the study asks (the first sentence of its description), its headline "
        f"(the model-free controller with the highest success rate over all its episodes, Wilson 95 % interval, "
        f"then the fewest median steps, and beside it the best reference, a controller handed the model), its "
        f"main figure, when it finished and the commit it ran on ({contract.META}). "
        f"Regenerate: `kmfbench index {reports}`.", "",
        md(pd.DataFrame(rows)), ""])
    path = reports / contract.INDEX
    path.write_text(text)
    return path

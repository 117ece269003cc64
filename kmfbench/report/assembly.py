"""``report.md``: the tables and figures of a run, assembled from its files alone."""

from __future__ import annotations

import json
import shlex
from pathlib import Path

import pandas as pd

from kmfbench import contract
from kmfbench.errors import KmfbenchError
from kmfbench.inputs import portable_name
from kmfbench.report import aggregate, crossover, learning, scaling
from kmfbench.report.figures import (
    figure_distance,
    figure_failures,
    figure_joints,
    figure_success_budget,
    figure_success_sigma,
)
from kmfbench.report.loading import Run, load_run
from kmfbench.report.poses import RULE, describe, figure_poses
from kmfbench.report.references import reference_matches
from kmfbench.report.tables import (
    _format,
    against_first,
    beside_reference,
    cell_table,
    change_text,
    controller_table,
    failure_table,
    md,
    ranking,
    start_table,
    summary_table,
)
from kmfbench.studies.schema import Study


def success_radius(study: Study) -> str:
    """The success radius in words: the study's sigma, or the values a sweep gives it."""
    def about(v: float) -> str:
        return f"about {contract.dqdist_mm(v):.0f} mm or {contract.dqdist_deg(v):.2g} degrees"

    if study.sigma_axis():
        return "DQdist sigma of its target, sigma swept over " + ", ".join(f"{v:g} ({about(v)})"
                                                                           for v in study.sigmas())
    return f"DQdist {study.sigma:g} of its target ({about(study.sigma)})"


def traces_text(run: Run) -> str:
    """Which per-step traces the run kept, read from its files (``traces: auto`` decides per
    cell by its number of episodes): the cells with every episode's steps, and those with
    per-step quartiles and the steps of their first episodes only."""
    n = run.results["cell"].nunique()
    said = f"(`traces: {run.study.traces}`)"
    summary = set(run.summary["cell"]) if run.summary is not None else set()
    traced = set(run.steps["cell"]) if run.steps is not None else set()
    if not summary and not traced:
        return f"No per-step traces {said}."
    parts = []
    full = len(traced - summary)
    if full:
        parts.append(f"every episode's steps for {'every cell' if full == n else f'{full} of {n} cells'} "
                     f"(`{contract.STEPS}`)")
    if summary:
        first = 0 if not traced & summary else \
            int(run.steps[run.steps["cell"].isin(summary)].groupby("cell")["seed"].nunique().max())
        parts.append(f"per-step quartiles for {'every cell' if len(summary) == n else f'{len(summary)} of {n} cells'} "
                     f"(`{contract.STEPS_SUMMARY}`)" + (f", with the steps of their first {first} episodes" if first
                                                        else ""))
    return f"Per-step traces {said}: " + "; ".join(parts) + "."


def points_table(run: Run) -> pd.DataFrame | None:
    """One row per robot, task (and arrangement) and the links its episodes controlled, from
    results.csv."""
    res = run.results
    if "control_points" not in res:
        return None
    keys = [c for c in ("robot", "task", "arrangement") if c in res and res[c].fillna("").astype(str).ne("").any()]
    table = res[[*keys, "control_points"]].astype(str).drop_duplicates().reset_index(drop=True)
    table["links"] = table.pop("control_points").str.split().str.join(", ")
    order = {r: i for i, r in enumerate(dict.fromkeys(table["robot"]))} if "robot" in table else {}
    if order:  # each robot's rows together, robots as they first appear
        table = table.sort_values("robot", key=lambda col: col.map(order), kind="stable").reset_index(drop=True)
    return table


def write_report(d: str | Path) -> Path:
    """Write ``report.md`` and its figures into ``d`` from the files there."""
    run = load_run(d)
    st = run.study
    budget = st.budget
    cells = cell_table(run)
    ident = run.identity
    refs = st.reference
    matches = reference_matches(cells, st)
    meta = run.meta
    study_file = portable_name(meta.get("study_file", f"studies/{st.name}.yaml"))
    env = "".join(f"{k}={shlex.quote(v)} " for k, v in sorted((meta.get("environment") or {}).items()))
    rerun = f"{env}kmfbench run {study_file} --out {run.dir}"
    lines = [f"# {st.name}", ""]
    if st.description:
        lines += [st.description.strip(), ""]
    lines += [f"Regenerate the run: `{rerun}`. This report from its files: `kmfbench report {run.dir}`.", ""]
    lines += [f"{len(cells)} cells, {len(run.results)} episodes; budget {budget} steps, success when every "
              f"control point is within {success_radius(st)}. {traces_text(run)}",
              ""]
    dirty = " (with uncommitted changes)" if meta.get("git_dirty") else ""
    prov = [f"commit {str(meta.get('git_commit'))[:10]}{dirty}" if meta.get("git_commit") else None,
            f"torch {meta.get('versions', {}).get('torch')}" if meta.get("versions") else None,
            f"{meta['machine']['cpus']} CPUs" if meta.get("machine") else None]
    if any(prov):  # the run's times stay in meta.json: a rerun writes this report's bytes again
        lines += [f"Provenance ({contract.META}, with the run's times): " + "; ".join(p for p in prov if p) + ".",
                  ""]
    errors = ("`pos err mm, worst point` and `rot err deg, worst point` are medians over the episodes of "
              "the final position and rotation errors of the worst control point (the largest over the points).")
    summary = summary_table(run)
    lines += ["## Summary", ""]
    if len(summary) < len(cells):
        lines += [f"Per controller, over all its episodes (`{rerun}`); {errors}", "",
                  md(_format(summary, [c for c in ("robot", "controller") if c in summary])), ""]
    else:
        lines += ["Each controller ran one cell: its row under [Cells](#cells) is its summary.", ""]
    lines += crossover.section(run)
    if refs:
        lines += ["## Beside the published numbers", ""]
        if matches:
            lines += ["Each published number (a single run) beside the cells it describes, of the controllers it "
                      "describes only; ours over seeds or targets. For steps: our median steps over all episodes "
                      "(a failure counts the whole budget) and, in parentheses, the success rate; for a success "
                      "rate: ours with its Wilson 95 % interval.", "", md(beside_reference(run, cells, ident)), ""]
        else:
            lines += ["The study's published numbers describe none of its cells.", ""]
        for i, r in enumerate(refs):
            described = ", ".join(dict.fromkeys(str(cells.at[row, "controller"]) for i2, _, row in matches if i2 == i))
            lines += [("1. " if len(refs) > 1 else "- ") + r.source + f" (beside {described or 'no cell here'})"
                      + (f": {' '.join(r.note.split())}" if r.note else "")]
        lines += [""]
    if cells["controller"].nunique() > 1:
        first = cells["controller"].iloc[0]
        lines += [f"## Against {first}", "", f"Each controller beside {first} (the study's first) on the same "
                  "cells: the change of the success rate in percentage points with a 95 % interval (Newcombe), "
                  "and of the median steps.", "", md(against_first(cells, ident)), ""]
    lines += aggregate.section(run, run.dir / contract.FIGURE_PROFILES)
    lines += scaling.section(run)
    lines += learning.section(run)
    if "robot" in ident:
        lines += ["## Ranking per robot", "", "Controllers ranked within each robot" +
                  (" and arrangement" if "arrangement" in ident else "") +
                  " by success rate, then median steps (their numbers are under Cells):", "",
                  md(ranking(cells, ident)), ""]
    starts = start_table(run, ident)
    if starts is not None:
        lines += ["## Where the episodes start", "", "DQdist from each target at the start, over the episodes "
                  "(the same targets for every controller):", "", md(starts), ""]
    points = points_table(run)
    if points is not None:
        lines += ["## Control points", "", "The links each task controls on each robot (`chain_fractions` and "
                  "the end effector resolved; `control_points` in results.csv):", "", md(points), ""]
    lines += ["## Controllers", "", "Each controller's preset, the preset's values where they differ from the "
              "controller's defaults, and the study's own where they differ from the preset (dotted paths into the "
              f"nested parameters; every value as it ran: `{contract.STUDY}`, `{contract.META}`).", "",
              md(controller_table(st, run.meta)), ""]
    failed = failure_table(run, ident)
    if failed is not None:
        lines += ["## Where the failures are", "", "The cells where episodes failed: the worst point's distance "
                  "at the start of the failures against the successes (medians), where the failures stalled "
                  "(the worst point's final distance, position and rotation error, medians) and how their "
                  "steps split (means); the figure `failures.png` shows every episode.", "", md(failed), ""]
    changes = {t.name: t.change.step for t in st.tasks if t.change is not None}
    if changes:
        lines += ["## Before and after the change", "", change_text(run, changes), ""]
    lines += ["## Cells", "", f"One row per cell (`{rerun}`). Steps count every actuation (discovery, "
              f"exploration, control); `steps, successes` is the median over successful episodes only; {errors}", ""]
    lines += [md(_format(cells, ["cell", *ident])), ""]
    lines += ["## Figures", "", f"Every figure is redrawn from this folder's files by `kmfbench report {run.dir}`.", ""]
    again = f"Regenerate: `kmfbench report {run.dir}`."
    if run.steps is not None or run.summary is not None:
        figure_distance(run, cells, run.dir / contract.FIGURE_DISTANCE, budget)
        source = contract.STEPS_SUMMARY if run.summary is not None else contract.STEPS
        lines += [f"![distance against steps]({contract.FIGURE_DISTANCE})", "",
                  "DQdist of the last control point (the end effector) against steps: median over the "
                  "episodes of each cell, shaded between the quartiles; a finished episode keeps its last "
                  f"distance (the paper's Figures 3 and 6). From `{source}`. {again}", ""]
    figure_success_budget(run, cells, run.dir / contract.FIGURE_SUCCESS_BUDGET, budget)
    lines += [f"![success against budget]({contract.FIGURE_SUCCESS_BUDGET})", "",
              "Success rate against the step budget: the share of a cell's episodes that reached within b "
              f"steps, one line per controller. From `{contract.RESULTS}`. {again}", ""]
    axis = st.sigma_axis()
    if axis in run.sweep_columns and len(st.sigmas()) > 1:
        figure_success_sigma(run, cells, run.dir / contract.FIGURE_SUCCESS_SIGMA, axis)
        lines += [f"![success against sigma]({contract.FIGURE_SUCCESS_SIGMA})", "",
                  f"Success rate against the success radius sigma (the sweep axis `{axis}`, log scale), one "
                  "line per controller, shaded over its Wilson 95 % interval. From "
                  f"`{contract.RESULTS}`. {again}", ""]
    if failed is not None and "start_dist" in run.results:
        figure_failures(run, run.dir / contract.FIGURE_FAILURES)
        lines += [f"![failures]({contract.FIGURE_FAILURES})", "",
                  "Each episode's worst-point DQdist at the start against where it ended, one panel per "
                  "controller, failures in red (below the dotted sigma line: within sigma only after the "
                  f"budget ran out, or observed within it through tracking noise). From `{contract.RESULTS}`. "
                  f"{again}", ""]
    if run.joints is not None and run.steps is not None and len(run.joints):
        picks = figure_joints(run, cells, run.dir / contract.FIGURE_JOINTS)
        lines += [f"![actuator positions]({contract.FIGURE_JOINTS})", "",
                  f"Actuator positions over the first episode of cells {', '.join(map(str, picks))} "
                  "(the first controller's cell with the most control points, per task; the paper's Figure 7), "
                  "in the units the controllers work in; the shaded steps are discovery and exploration. From "
                  f"`{contract.JOINTS}` and `{contract.STEPS}`. {again}", ""]
        lines += actuator_units(run)
    if run.joints is not None and len(run.joints):
        try:
            shown = figure_poses(run, cells, run.dir / contract.FIGURE_POSES)
        except KmfbenchError as e:
            lines += [f"No pose figure: {e.message}.", ""]
        else:
            if shown:
                lines += [f"![poses]({contract.FIGURE_POSES})", "",
                          "The robot as a stick figure (forward kinematics of every link): dashed grey at the "
                          "start, solid where the episode ended (green: a success; red: a failure, where it "
                          "stalled), hollow and filled dots its control points there, crosses their targets with "
                          "the targets' x, y, z axes in red, green, blue (the paper's Figures 4, 5 and 8). "
                          f"Episodes: {RULE}; here {describe(shown)}. From `{contract.POSES}`: the forward "
                          f"kinematics of the start and of the last joints in `{contract.JOINTS}`. {again}", ""]
    if st.notes:
        lines += ["## Notes", "", st.notes.strip(), ""]
    failures_path = run.dir / contract.FAILURES
    if failures_path.exists():
        failures = json.loads(failures_path.read_text())
        lines += ["## Failed cells", "", f"{len(failures)} cells failed; their results are missing above, and "
                  f"`{rerun} --resume` runs them again.", ""]
        lines += [md(pd.DataFrame([{"cell": f["cell"], "attempts": f["attempts"], "error": f["error"]}
                                   for f in failures])), ""]
    path = run.dir / contract.REPORT
    path.write_text("\n".join(lines))
    return path


def actuator_units(run: Run) -> list[str]:
    """The report's line on the actuators' units, per robot, from ``joints.csv`` (none for a
    run written before it had units)."""
    J = run.joints
    if J is None or "unit" not in J or not len(J):
        return []
    robot = J["cell"].map(run.results.groupby("cell")["robot"].first())
    parts = []
    for name, g in J.assign(robot=robot).groupby("robot", sort=False):
        units = g.drop_duplicates("joint")
        kinds = units.groupby("unit", sort=False)["joint"].count()
        text = ", ".join(f"{k} actuators in {u}" for u, k in kinds.items())
        tendons = g[(g["unit"] == "rad of bend") & (g["value"].abs() > 1e-3)]
        if (units["unit"] == "rad of bend").any():
            r = (tendons["physical"] / tendons["value"]).groupby(tendons["joint"]).median()
            radius = (f" (a tendon's pull = value x its radius, {r.min():.3g} to {r.max():.3g} m)" if r.min() < r.max()
                      else f" (a tendon's pull = value x its radius, {r.min():.3g} m)") if len(r) else ""
            text += f"{radius}; `physical` in {contract.JOINTS} gives the pulls in m"
        parts.append(f"{name}: {text}")
    return [f"Actuators and their units: {'; '.join(parts)}.", ""]

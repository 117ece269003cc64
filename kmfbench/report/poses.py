"""The pose figure: the robot as a 3-D stick figure (FK of every link) at the start and
where an episode ended, with its control points and their targets (the paper's Figures 4,
5 and 8).

Every link's position at the start and where the episode ended, and the targets, come
from ``poses.csv`` (written by the run for the episodes ``joints.csv`` keeps: each cell's
first success and first failure), so the figure needs neither the robot nor the study's
planning.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from kmfbench import contract
from kmfbench.errors import KmfbenchError
from kmfbench.report.loading import Run

#: how the cells are chosen, as the caption states it
RULE = ("of the study's first controller, the cell with the most control points (the first such) in each of "
        "the first two tasks (where the study has one task: of the first two arrangements); in each such cell, "
        "its first success and its first failure (as in joints.csv)")


@dataclass
class Pose:
    cell: int
    seed: int
    success: bool
    steps: int
    final_dist: float
    title: str
    start: np.ndarray  #: (L, 3) every link at the start
    end: np.ndarray  #: (L, 3) every link where the episode ended
    segments: list[tuple[int, int]]  #: (parent, child) link indices
    points_start: np.ndarray  #: (n, 3) control points at the start
    points_end: np.ndarray  #: (n, 3) where they ended
    targets: np.ndarray  #: (n, 4, 4) the targets' poses


def quat_to_matrix(q: np.ndarray) -> np.ndarray:
    """Quaternions (..., 4), w first, to rotation matrices (..., 3, 3) (:func:`kmfbench.dq.quat_to_matrix`
    in numpy: the report needs no torch)."""
    w, x, y, z = np.moveaxis(q, -1, 0)
    two = 2.0 / (w * w + x * x + y * y + z * z)
    return np.stack((1 - two * (y * y + z * z), two * (x * y - z * w), two * (x * z + y * w),
                     two * (x * y + z * w), 1 - two * (x * x + z * z), two * (y * z - x * w),
                     two * (x * z - y * w), two * (y * z + x * w), 1 - two * (x * x + y * y)),
                    -1).reshape(q.shape[:-1] + (3, 3))


def pick_cells(run: Run, cells: pd.DataFrame) -> list[int]:
    """The cells the figure shows (:data:`RULE`)."""
    first = cells["controller"].iloc[0]
    mine = cells[cells["controller"] == first]
    n_points = mine["cell"].map(run.results.groupby("cell")["control_points"].first().str.split().str.len())
    keys = next(([c] for c in ("task", "arrangement") if c in mine and mine[c].nunique() > 1), [])
    picks = []
    for _, g in mine.groupby(keys, sort=False) if keys else [((), mine)]:
        picks.append(int(g.loc[n_points[g.index].idxmax(), "cell"]))
    return picks[:2]


def _episodes(run: Run, picks: list[int]) -> list[tuple[int, int]]:
    """(cell, seed) of each picked cell's first success and first failure that joints.csv holds."""
    J, r = run.joints, run.results
    out = []
    for cell in picks:
        held = set(J.loc[J["cell"] == cell, "seed"])
        rc = r[(r["cell"] == cell) & r["seed"].isin(held)]
        for ok in (True, False):
            hit = rc[rc["success"] == ok]
            if len(hit):
                out.append((cell, int(hit["seed"].iloc[0])))
    return out


def poses(run: Run, cells: pd.DataFrame) -> list[Pose]:
    """The episodes of the figure, with every link's position at the start and the end; a
    :class:`KmfbenchError` where the run has no ``poses.csv``."""
    if run.poses is None:
        raise KmfbenchError(f"no {contract.POSES} (a run of an earlier version of kmfbench: run it again)",
                            source=str(run.dir))
    P = run.poses
    r = run.results.set_index(["cell", "seed"])
    out = []
    for cell_index, seed in _episodes(run, pick_cells(run, cells)):
        mine = P[(P["cell"] == cell_index) & (P["seed"] == seed)]
        start, end, target = (mine[mine["pose"] == kind] for kind in ("start", "end", "target"))
        if not len(start) or len(start) != len(end):
            raise KmfbenchError(f"{contract.POSES} has no poses of cell {cell_index}, seed {seed}, "
                                f"which {contract.JOINTS} keeps", source=str(run.dir))
        links = list(start["link"])
        index = {n: i for i, n in enumerate(links)}
        segments = [(index[p], index[c]) for c, p in zip(start["link"], start["parent"]) if p in index]
        xyz = ["x", "y", "z"]
        p_start, p_end = start[xyz].to_numpy(float), end[xyz].to_numpy(float)
        T = np.zeros((len(target), 4, 4))
        T[:, :3, :3] = quat_to_matrix(target[["qw", "qx", "qy", "qz"]].to_numpy(float))
        T[:, :3, 3] = target[xyz].to_numpy(float)
        T[:, 3, 3] = 1.0
        pts = [index[p] for p in target["link"]]
        row = r.loc[(cell_index, seed)]
        verdict = (f"reached in {int(row['steps'])} steps" if row["success"]
                   else f"failed: stalled at DQdist {float(row['final_dist']):.3f} after {int(row['steps'])} steps")
        out.append(Pose(cell=cell_index, seed=seed, success=bool(row["success"]), steps=int(row["steps"]),
                        final_dist=float(row["final_dist"]),
                        title=f"cell {cell_index}: {row['controller']}, {row['task']}, seed {seed}\n{verdict}",
                        start=p_start, end=p_end, segments=segments, points_start=p_start[pts],
                        points_end=p_end[pts], targets=T))
    return out


def figure_poses(run: Run, cells: pd.DataFrame, path: Path) -> list[Pose]:
    """Write the pose figure; returns the episodes it shows (none: no figure)."""
    from kmfbench.report.figures import plt, save

    shown = poses(run, cells)
    if not shown:
        return shown
    cols = min(2, len(shown))
    rows = -(-len(shown) // cols)
    fig = plt.figure(figsize=(4.6 * cols, 4.2 * rows), layout="constrained")
    for i, p in enumerate(shown):
        ax = fig.add_subplot(rows, cols, i + 1, projection="3d")
        color = "tab:green" if p.success else "tab:red"
        for a, b in p.segments:
            ax.plot(*np.stack([p.start[a], p.start[b]]).T, color="0.6", lw=1.5, ls="--")
            ax.plot(*np.stack([p.end[a], p.end[b]]).T, color=color, lw=2.2)
        ax.plot([], [], color="0.6", ls="--", label="start")
        ax.plot([], [], color=color, label="end" if p.success else "end (where it stalled)")
        ax.scatter(*p.points_start.T, s=18, facecolors="none", edgecolors="0.4", label="control points, start")
        ax.scatter(*p.points_end.T, s=22, color=color, label="control points, end")
        T = p.targets
        ax.scatter(*T[:, :3, 3].T, s=45, marker="x", color="k", label="targets")
        span = np.ptp(np.concatenate([p.start, p.end, T[:, :3, 3]]), axis=0).max()
        for k, c in enumerate(("r", "g", "b")):  # the targets' orientations: x, y, z axes
            ends = T[:, :3, 3] + 0.12 * span * T[:, :3, k]
            for a, b in zip(T[:, :3, 3], ends):
                ax.plot(*np.stack([a, b]).T, color=c, lw=1)
        allp = np.concatenate([p.start, p.end, T[:, :3, 3]])
        mid = (allp.max(0) + allp.min(0)) / 2
        half = max(span / 2, 1e-3) * 1.1
        ax.set_xlim(mid[0] - half, mid[0] + half)
        ax.set_ylim(mid[1] - half, mid[1] + half)
        ax.set_zlim(mid[2] - half, mid[2] + half)
        ax.set_box_aspect((1, 1, 1))
        ax.set_xlabel("x (m)", fontsize=7)
        ax.set_ylabel("y (m)", fontsize=7)
        ax.set_zlabel("z (m)", fontsize=7)
        ax.tick_params(labelsize=6)
        ax.set_title(p.title, fontsize=8)
        ax.legend(fontsize=6, loc="upper left")
    save(fig, path)
    return shown


def describe(shown: list[Pose]) -> str:
    return "; ".join(f"cell {p.cell} seed {p.seed} ({'success' if p.success else 'failure'})" for p in shown)


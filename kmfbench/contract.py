"""The output contract of a run: file names, their columns with units, the defaults.

The runner (:mod:`kmfbench.studies.cells`, :mod:`kmfbench.studies.run`), the report and
the command line read these names from here; the README's table of the files is checked
against them (``tests/test_contract.py``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

# ------------------------------------------------------------------- the files

RESULTS = "results.csv"  #: one row per episode
STEPS = "steps.csv"  #: one row per step and control point
JOINTS = "joints.csv"  #: the enabled joints over the first episode, first success and first failure of each cell
STEPS_SUMMARY = "steps_summary.csv"  #: per-step quartiles per cell (traces: summary)
POSES = "poses.csv"  #: every link's pose at the start and the end of the episodes joints.csv keeps, and their targets
STUDY = "study.yaml"  #: the resolved study
META = "meta.json"  #: provenance
REPORT = "report.md"
FAILURES = "failures.json"  #: the cells that failed, where some did
FIGURE_DISTANCE = "distance.png"
FIGURE_SUCCESS_BUDGET = "success_budget.png"
FIGURE_JOINTS = "joints.png"
FIGURE_POSES = "poses.png"
FIGURE_SUCCESS_SIGMA = "success_sigma.png"  #: where the study sweeps sigma
FIGURE_FAILURES = "failures.png"  #: where episodes failed: their start and final distances
FIGURE_PROFILES = "performance_profiles.png"  #: the share solved within k steps, per controller
FIGURE_SCALING = "scaling.png"  #: median steps and success against the actuators (scaling: true)
FIGURE_LEARNING = "learning.png"  #: success and steps against the training interactions (trained policies)
INDEX = "README.md"  #: ``kmfbench index``: one line per study folder
MAX_FIGURE_BYTES = 300_000  #: no PNG larger
#: the CSV files whose rows carry ``cell`` and ``seed`` (ordered, resumed by shard)
EPISODE_FILES = (RESULTS, STEPS, JOINTS, POSES)
#: the traces: packed with xz (LZMA) when a run ends (``NAME.xz``), as every report keeps them
TRACE_FILES = (STEPS, JOINTS, STEPS_SUMMARY, POSES)
RESULTS_PACK_ROWS = 5_000  #: results.csv is packed too where it holds more rows than this
PACKED = ".xz"  #: the suffix of a packed CSV (xz, a third to a half of gzip's size on these files)
#: the suffixes a packed CSV is read from: xz, and gzip (the runs of kmfbench 0.x before xz)
PACKED_READ = (".xz", ".gz")


def packed_names(name: str) -> tuple[str, ...]:
    """``name`` and its packed copies, in the order a reader looks for them."""
    return (name, *(name + s for s in PACKED_READ))


def unpack(path: Path) -> str:
    """The text of a CSV file, packed (``.xz``, ``.gz``) or not."""
    import gzip
    import lzma

    if path.suffix == ".xz":
        return lzma.decompress(path.read_bytes()).decode()
    if path.suffix == ".gz":
        return gzip.decompress(path.read_bytes()).decode()
    return path.read_text()


@dataclass(frozen=True)
class Column:
    name: str
    unit: str  #: "" where the value has none (a label, a count, a flag)
    meaning: str


def _names(columns: tuple[Column, ...]) -> list[str]:
    return [c.name for c in columns]


RESULT_COLUMNS_DOC: tuple[Column, ...] = (
    Column("study", "", "the study's name"),
    Column("cell", "", "the cell's index in the study"),
    Column("robot", "", "registry name or URDF path"),
    Column("controller", "", "the controller's label (its preset where it has none)"),
    Column("arrangement", "", "the task's label of its control points, or the sweep's"),
    Column("control_points", "", "the control points' links, separated by spaces"),
    Column("dof", "", "actuated joints"),
    Column("task", "", "the task's name"),
    Column("seed", "", "the episode's seed, or its random target's index"),
    Column("success", "", "every control point within sigma (true poses) within the budget"),
    Column("steps", "steps", "actuations taken, of every phase"),
    Column("final_dist", "DQdist", "the worst control point's distance to its target at the end"),
    Column("pos_err_mm", "mm", "the largest final position error over the control points"),
    Column("rot_err_deg", "deg", "the largest final rotation error over the control points"),
    Column("explore_steps", "steps", "exploration steps"),
    Column("discovery_steps", "steps", "discovery steps"),
    Column("control_steps", "steps", "control steps"),
    Column("ee_pos_err_mm", "mm", "the last control point's final position error"),
    Column("ee_rot_err_deg", "deg", "the last control point's final rotation error"),
    Column("start_dist", "DQdist", "the worst control point's distance to its target at the start"),
    Column("ee_start_dist", "DQdist", "the last control point's distance to its target at the start"),
    Column("handed", "", "what the simulator handed the controller beyond the seal: model (the model-based "
                         "references), structure (which actuator moves which point: discovery given, as the "
                         "paper's simulator did) or none"),
    Column("end", "", "how the episode ended: reached, stopped (its observed poses within sigma, its true ones "
                      "not), budget (every step spent) or diverged (its simulation failed; the simulator's reason in "
                      "parentheses where it gives one)"),
)
STEP_COLUMNS_DOC: tuple[Column, ...] = (
    Column("cell", "", "the cell's index"),
    Column("seed", "", "as in results.csv"),
    Column("step", "steps", "0 = the start"),
    Column("point", "", "the control point's link"),
    Column("dist", "DQdist", "distance to the target (6 significant digits)"),
    Column("pos_err_mm", "mm", "position error"),
    Column("rot_err_deg", "deg", "rotation error"),
    Column("phase", "", "discovery, explore or control (start at step 0)"),
)
JOINT_COLUMNS_DOC: tuple[Column, ...] = (
    Column("cell", "", "the cell's index"),
    Column("seed", "", "as in results.csv"),
    Column("step", "steps", "0 = the start"),
    Column("joint", "", "the joint's (actuator's) name"),
    Column("value", "unit", "the actuator's position, in the unit the controllers work in"),
    Column("unit", "", "rad (revolute joint), m (prismatic joint) or rad of bend (a tendon: its pull over its "
                       "radius, the pull that bends one segment by 1 rad)"),
    Column("physical", "physical_unit", "the position in physical units: a tendon's pull in m, a joint's value"),
    Column("physical_unit", "", "rad or m"),
)
POSE_COLUMNS_DOC: tuple[Column, ...] = (
    Column("cell", "", "the cell's index"),
    Column("seed", "", "as in results.csv"),
    Column("pose", "", "start, end (where the episode ended: the forward kinematics of its last joints in "
                       "joints.csv) or target (a control point's)"),
    Column("link", "", "the link, or the control point of a target"),
    Column("parent", "", "the link it hangs from (empty: the root, or a target)"),
    Column("x", "m", "position"),
    Column("y", "m", "position"),
    Column("z", "m", "position"),
    Column("qw", "", "orientation, a unit quaternion"),
    Column("qx", "", ""),
    Column("qy", "", ""),
    Column("qz", "", ""),
)
SUMMARY_COLUMNS_DOC: tuple[Column, ...] = (
    Column("cell", "", "the cell's index"),
    Column("step", "steps", "0 = the start"),
    Column("point", "", "the control point's link"),
    Column("episodes", "", "episodes counted"),
    Column("dist_q25", "DQdist", "first quartile of the distance over the episodes"),
    Column("dist_median", "DQdist", "median"),
    Column("dist_q75", "DQdist", "third quartile"),
)

RESULT_COLUMNS = _names(RESULT_COLUMNS_DOC)  #: then one column per other sweep axis
STEP_COLUMNS = _names(STEP_COLUMNS_DOC)
JOINT_COLUMNS = _names(JOINT_COLUMNS_DOC)
POSE_COLUMNS = _names(POSE_COLUMNS_DOC)
SUMMARY_COLUMNS = _names(SUMMARY_COLUMNS_DOC)

# ---------------------------------------------------------------- the defaults

DEFAULT_BUDGET = 150  #: steps per episode
DEFAULT_SIGMA = 0.03  #: success radius, DQdist at every control point
FULL_TRACES_UP_TO = 1000  #: ``traces: auto``: full traces for a cell of at most this many episodes, summary above
SHARD_SIZE = 2500  #: a study's default ``shard_size``: episodes run as one batch at most
POOL_FROM = 100  #: ``--executor auto``: the process pool from this many episodes (and 2 cores, 2 shards) on

# ------------------------------------------------------------------- the units


def dqdist_mm(d: float) -> float:
    """The translation alone (mm) that has DQdist ``d``: ``|dt| / 2 = d``."""
    return 2000 * d


def dqdist_deg(d: float) -> float:
    """The rotation alone (degrees) that has DQdist ``d``: ``2 sin(angle / 4) = d``."""
    return math.degrees(4 * math.asin(d / 2))

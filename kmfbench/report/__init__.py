"""Reports: tables (pandas, markdown) and figures (matplotlib) from a run's files alone.

``kmfbench report DIR`` rebuilds ``DIR/report.md`` and its PNG figures from
``results.csv``, ``steps.csv`` (or ``steps.csv.xz``, as the committed reports keep it),
``steps_summary.csv`` (summary traces), ``joints.csv``, ``study.yaml`` and ``meta.json``.
Success rates carry a Wilson 95 % interval; steps are medians with the interquartile
range over all episodes (an episode that fails counts its whole budget).

- :mod:`~kmfbench.report.loading`: the files as frames (:class:`Run`);
- :mod:`~kmfbench.report.statistics`: Wilson and Newcombe intervals, a group's summary;
- :mod:`~kmfbench.report.references`: the published numbers beside the cells they describe;
- :mod:`~kmfbench.report.tables`, :mod:`~kmfbench.report.figures` and
  :mod:`~kmfbench.report.poses` (the robot's poses);
- :mod:`~kmfbench.report.assembly`: ``report.md``;
- :mod:`~kmfbench.report.compare` (``kmfbench compare``) and
  :mod:`~kmfbench.report.index` (``kmfbench index``).
"""

from kmfbench.report.assembly import write_report
from kmfbench.report.loading import Run, load_run
from kmfbench.report.statistics import Z95, newcombe, wilson

__all__ = ["Run", "Z95", "load_run", "newcombe", "wilson", "write_report"]

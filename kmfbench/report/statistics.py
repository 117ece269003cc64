"""The report's statistics: binomial intervals, the summary of a group of episodes, and
success rates as text (:func:`success_text`, :func:`percent`).

Tested against the worked examples of Newcombe (1998) in ``tests/test_report_stats.py``.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

Z95 = 1.959963984540054  #: the 97.5 % quantile of the standard normal
ENDS = 1e-9  #: a proportion this close to 0 or 1 is 0 or 1 (an interval's end of no or every success)


def _fewest(v: float) -> str:
    """``v``, strictly between 0 and 100, with the fewest decimals that read neither 0 nor 100."""
    for d in range(0, 17):
        s = f"{v:.{d}f}"
        if 0 < float(s) < 100:
            return s
    return repr(v)


def percent(x: float) -> str:
    """A proportion ``x`` in percent, without the sign: whole where that reads true, with as
    many decimals as it takes otherwise, so that it reads 100 only at 1 and 0 only at 0
    (within :data:`ENDS`): 0.9991 -> ``99.9``, 0.0002 -> ``0.02``, 0.88 -> ``88``."""
    if x is None or math.isnan(x):
        return "-"
    if x >= 1 - ENDS:
        return "100"
    if x <= ENDS:
        return "0"
    return _fewest(100 * x)


def success_text(k: int, n: int) -> str:
    """A success rate of ``k`` successes in ``n`` episodes: ``100 %`` where every episode
    succeeded; otherwise the percentage with the fewest decimals that read neither 100 nor
    0 (unless none succeeded) and the count: 199/200 -> ``99.5 %, 199/200``, 1999/2000 ->
    ``99.95 %, 1999/2000``, 176/200 -> ``88 %, 176/200``, 0/50 -> ``0 %, 0/50``."""
    k, n = int(k), int(n)
    if n <= 0:
        return "-"
    if k == n:
        return "100 %"
    return f"{'0' if k == 0 else _fewest(100 * k / n)} %, {k}/{n}"


def wilson(k: int, n: int, z: float = Z95) -> tuple[float, float]:
    """Wilson score interval of a binomial proportion k / n."""
    if n == 0:
        return (math.nan, math.nan)
    p = k / n
    den = 1 + z * z / n
    mid = (p + z * z / (2 * n)) / den
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / den
    return (max(0.0, mid - half), min(1.0, mid + half))


def newcombe(k1: int, n1: int, k2: int, n2: int) -> tuple[float, float]:
    """95 % interval of the difference of two proportions k1/n1 - k2/n2 (Newcombe's
    hybrid score interval, from the two Wilson intervals)."""
    p1, p2 = k1 / n1, k2 / n2
    l1, u1 = wilson(k1, n1)
    l2, u2 = wilson(k2, n2)
    d = p1 - p2
    return d - math.sqrt((p1 - l1) ** 2 + (u2 - p2) ** 2), d + math.sqrt((u1 - p1) ** 2 + (p2 - l2) ** 2)


def episode_stats(g: pd.DataFrame) -> dict:
    """Success (with its Wilson interval), steps (median and quartiles over all episodes;
    median over the successes), median final errors and mean exploration of the episodes
    (rows of results.csv) ``g``."""
    n, k = len(g), int(g["success"].sum())
    lo, hi = wilson(k, n)
    q1, med, q3 = np.percentile(g["steps"], [25, 50, 75])
    ok = g[g["success"]]
    return {"episodes": n, "success": k / n, "success_lo": lo, "success_hi": hi,
            "steps_median": med, "steps_q1": q1, "steps_q3": q3,
            "steps_median_success": float(ok["steps"].median()) if len(ok) else math.nan,
            "pos_err_mm": float(g["pos_err_mm"].median()), "rot_err_deg": float(g["rot_err_deg"].median()),
            "explore_steps": float(g["explore_steps"].mean())}

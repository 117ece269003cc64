"""Every script under benchmarks/ runs at the current code: each at a tiny size, in its own
process, must exit 0 and print its figures (a script that a change broke fails here, not in a
user's hands). About three minutes in all on 2 cores, so outside the default run and CI's budget:
``python -m pytest -m bench`` runs them."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

#: each script with arguments that make it tiny (its defaults are the figures' sizes)
TINY: dict[str, list[str]] = {
    "bench_dtype.py": ["--episodes", "3", "--controllers", "kmf"],
    "bench_episodes.py": ["--episodes", "2"],
    "bench_fk.py": ["--samples", "20"],
    "bench_gym.py": ["--sizes", "1", "4", "--seconds", "0.5"],
    "bench_lbfgs.py": ["--problems", "8", "--iters", "5", "--repeat", "1"],
    "bench_model_error.py": ["--study", "paper-dof-sweep", "--cells", "1"],
    "bench_perturbation.py": ["--episodes", "2"],
    "bench_redundancy.py": ["--robots", "snake20", "kmf9", "--episodes", "2", "--steps", "2"],
    "bench_rod.py": ["--batch", "3", "--commands", "2", "--threads", "1"],
    "bench_scale.py": ["--sizes", "6", "--devices", "cpu"],
    "bench_tune.py": ["--trials", "2", "--count", "1"],
    "bench_worlds.py": ["--episodes", "3", "--physics-episodes", "1"],
    "check_executors.py": None,  # Ray and an interrupted run: minutes; run by hand
    "failure_kinds.py": [],
    "kmf_candidates.py": ["--targets", "2", "--only", "continuum"],
    "model_miss.py": ["--episodes", "2"],
    "near_target_steps.py": [],
    "screws_order.py": ["--targets", "2"],
}


def test_every_benchmark_script_is_listed():
    scripts = (p.name for p in (ROOT / "benchmarks").glob("*.py") if not p.name.startswith("_"))  # _: helpers
    assert sorted(TINY) == sorted(scripts)


@pytest.mark.bench
@pytest.mark.slow
@pytest.mark.parametrize("script", sorted(s for s, a in TINY.items() if a is not None))
def test_the_benchmark_runs_at_the_current_code(script, tmp_path):
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    r = subprocess.run([sys.executable, str(ROOT / "benchmarks" / script), *TINY[script]], cwd=ROOT, env=env,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    assert r.stdout.strip(), "printed nothing"

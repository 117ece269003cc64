"""What a benchmark's JSON says of where it was measured: the commit (and whether the working
tree had changes other than in benchmarks/results/, where the scripts write), torch, its CPU
threads, the machine. Imported by the scripts beside it."""

from __future__ import annotations

import os
import platform
import subprocess
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]


def stamp() -> dict[str, Any]:
    import torch

    def git(*args: str) -> str:
        return subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True).stdout.strip()

    changed = git("status", "--porcelain", "--untracked-files=no", "--", ".", ":(exclude)benchmarks/results")
    return {"commit": git("rev-parse", "HEAD"), "dirty": bool(changed), "torch": torch.__version__,
            "torch_threads": torch.get_num_threads(), "machine": platform.machine(), "cpus": os.cpu_count()}

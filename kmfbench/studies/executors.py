"""Executors: where a study's cells run. ``local`` runs them one after another in this
process; ``ray`` runs each cell as a Ray task (``pip install -e ".[ray]"``) on a local
Ray instance or on a cluster (``address``) and yields each result as it arrives.

A cell that fails is yielded as a :class:`CellFailure` and the other cells go on. On Ray a
failing cell (an exception, or a worker that died) is first tried once more; locally it is
not, as the same code in the same process fails the same way.
"""

from __future__ import annotations

import os
import socket
import traceback
from collections.abc import Iterator
from dataclasses import dataclass

from kmfbench.errors import KmfbenchError
from kmfbench.studies.cells import CellOutput, run_cell
from kmfbench.studies.plan import Cell

ATTEMPTS = 2  #: a failing cell is tried this many times


@dataclass
class CellFailure:
    cell: int
    error: str  #: the last line of the error
    detail: str  #: the traceback
    attempts: int


def _describe(e: BaseException) -> tuple[str, str]:
    line = " ".join(str(e).split()) or type(e).__name__
    return f"{type(e).__name__}: {line}", "".join(traceback.format_exception(e))


def run_local(cells: list[Cell]) -> Iterator[CellOutput | CellFailure]:
    for cell in cells:
        try:
            yield run_cell(cell)
        except Exception as e:  # a failing cell must not stop the study
            error, detail = _describe(e)
            yield CellFailure(cell.index, error, detail, attempts=1)


def _remote_cell(cell: Cell) -> CellOutput:
    import torch

    torch.set_num_threads(1)  # one cell per CPU: no thread oversubscription
    out = run_cell(cell)
    out.host = socket.gethostname()
    return out


def run_ray(cells: list[Cell], address: str | None = None, num_cpus: int | None = None
            ) -> Iterator[CellOutput | CellFailure]:
    try:
        import ray
    except ImportError:
        raise KmfbenchError("the ray executor needs Ray: pip install -e \".[ray]\"", field="--executor") from None
    started = False
    if not ray.is_initialized():
        kwargs = {"address": address} if address else {"num_cpus": num_cpus or os.cpu_count()}
        try:
            ray.init(include_dashboard=False, log_to_driver=False, configure_logging=False, **kwargs)
        except (ConnectionError, RuntimeError, ValueError) as e:
            raise KmfbenchError(f"cannot start or join Ray: {' '.join(str(e).split())}", field="--address") from None
        started = True
    task = ray.remote(num_cpus=1, max_retries=0)(_remote_cell)
    try:
        pending = {task.remote(c): (c, 1) for c in cells}
        while pending:
            done, _ = ray.wait(list(pending), num_returns=1)
            ref = done[0]
            cell, attempt = pending.pop(ref)
            try:
                yield ray.get(ref)
            except Exception as e:  # a task error or a dead worker
                if attempt < ATTEMPTS:
                    pending[task.remote(cell)] = (cell, attempt + 1)
                    continue
                cause = getattr(e, "cause", None) or e
                error, detail = _describe(cause)
                yield CellFailure(cell.index, error, detail, attempts=attempt)
    finally:
        if started:
            ray.shutdown()

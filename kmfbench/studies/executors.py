"""Executors: where a study's shards run (a shard: at most ``shard_size`` episodes of one
cell). ``local`` runs them one after another in this process; ``processes`` runs them in
a pool of worker processes on this machine (``workers``, default one per CPU, each with
one torch thread); ``ray`` runs each shard as a Ray task (``pip install -e ".[ray]"``,
with one GPU per task when the study runs on CUDA) on a local Ray instance or on a cluster
(``address``). The pool and Ray yield each result as it arrives.

A shard that fails is yielded as a :class:`CellFailure` of its cell and the others go on.
On Ray a failing shard (an exception, or a worker that died) is first tried once more;
locally it is not, as the same code in the same process fails the same way; in the pool a
shard whose worker died fails with the pool's error (the others that were running with it
too, as the pool cannot go on).
"""

from __future__ import annotations

import multiprocessing
import os
import socket
import traceback
from collections.abc import Iterator
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass

from kmfbench.errors import KmfbenchError
from kmfbench.studies.cells import CellOutput, run_shard
from kmfbench.studies.plan import Shard

ATTEMPTS = 2  #: a failing shard is tried this many times on Ray


@dataclass
class CellFailure:
    cell: int
    error: str  #: the last line of the error
    detail: str  #: the traceback
    attempts: int


def _describe(e: BaseException) -> tuple[str, str]:
    line = " ".join(str(e).split()) or type(e).__name__
    return f"{type(e).__name__}: {line}", "".join(traceback.format_exception(e))


def run_local(shards: list[Shard]) -> Iterator[CellOutput | CellFailure]:
    for shard in shards:
        try:
            yield run_shard(shard)
        except Exception as e:  # a failing shard must not stop the study
            error, detail = _describe(e)
            yield CellFailure(shard.cell.index, error, detail, attempts=1)


def _one_thread() -> None:
    import torch

    torch.set_num_threads(1)  # one shard per CPU: no thread oversubscription


def run_processes(shards: list[Shard], workers: int | None = None) -> Iterator[CellOutput | CellFailure]:
    """The shards in a pool of ``workers`` processes (default: one per CPU), as they finish."""
    if not shards:
        return
    workers = min(workers or os.cpu_count() or 1, len(shards))
    # spawn: a fresh interpreter per worker, never a fork of a process with torch's threads
    ctx = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=workers, mp_context=ctx, initializer=_one_thread) as pool:
        futures = {pool.submit(run_shard, s): s for s in shards}
        try:
            for fut in as_completed(futures):
                shard = futures[fut]
                try:
                    yield fut.result()
                except Exception as e:  # the shard's error, or a dead worker
                    error, detail = _describe(e)
                    yield CellFailure(shard.cell.index, error, detail, attempts=1)
        finally:
            for fut in futures:
                fut.cancel()


def _remote_shard(shard: Shard) -> CellOutput:
    _one_thread()
    out = run_shard(shard)
    out.host = socket.gethostname()
    return out


def run_ray(shards: list[Shard], address: str | None = None, num_cpus: int | None = None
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
    gpu = any(s.cell.device.startswith("cuda") for s in shards)
    task = ray.remote(num_cpus=1, num_gpus=1 if gpu else 0, max_retries=0)(_remote_shard)
    try:
        pending = {task.remote(s): (s, 1) for s in shards}
        while pending:
            done, _ = ray.wait(list(pending), num_returns=1)
            ref = done[0]
            shard, attempt = pending.pop(ref)
            try:
                yield ray.get(ref)
            except Exception as e:  # a task error or a dead worker
                if attempt < ATTEMPTS:
                    pending[task.remote(shard)] = (shard, attempt + 1)
                    continue
                cause = getattr(e, "cause", None) or e
                error, detail = _describe(cause)
                yield CellFailure(shard.cell.index, error, detail, attempts=attempt)
    finally:
        if started:
            ray.shutdown()

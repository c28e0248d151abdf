"""The engine campaigns and sweeps run on: chunks of runs on a Dask cluster, one row a run.

:func:`run_points` sends chunks of runs (:class:`~nhm_sym.experiments.campaign_runs.Point`,
run by :func:`run_chunk` with the spec's run function) to a Dask cluster (a
:class:`~dask.distributed.LocalCluster` of single-threaded worker processes by default, or
the scheduler at ``scheduler``) and collects them as they complete, with a progress bar.
A run that raises or stops early is a row with its cause (``error``, ``stop_reason``); a
worker lost mid-chunk costs that chunk, which the scheduler reruns elsewhere; a chunk that
kills worker after worker (Dask's ``allowed-failures``) becomes rows naming that. The rows
come back in index order, so a table depends on its points only, not on how many workers
ran it or in which order.
"""

from __future__ import annotations

import logging
import math
import os
import sys
from collections.abc import Callable, Sequence
from typing import Any

from ..errors import ParameterError
from .campaign_runs import CAMPAIGN_SCENARIOS, RUNNERS, CampaignSpec, Metrics, Point, metric_columns

__all__ = ["DEFAULT_CHUNK", "MAX_RUNS", "WORKER_ENVIRON", "ChunkFn", "run_chunk", "run_points"]

MAX_RUNS = 10**6
"""The most runs a campaign or a grid takes: a table of a million rows of some forty
columns is gigabytes in memory, and at a few runs per second per core a day of a
machine's cores. A finite but absurd ``runs`` or ``points`` is refused, naming it, before
anything is drawn or built."""

DEFAULT_CHUNK = 20
"""Runs per Dask task: a few tenths of a second of work each for the ideal loop, long
against the scheduler's ~1 ms per task, short enough that a lost worker costs little."""

WORKER_ENVIRON: dict[str, str] = {"MALLOC_MMAP_THRESHOLD_": str(16 * 2**20)}
"""Set in each local worker's environment before it starts. Dask sets glibc's trim
threshold for its workers (``distributed.nanny.pre-spawn-environ``), and setting it also
fixes glibc's mmap threshold at 128 KiB: every array of a run above that (its states on
the output grid, a few hundred KB) would be a fresh mapping, faulted in page by page and
unmapped again. Up to 16 MiB they stay on the heap (BENCHMARKS.md measures the cost).
A user's own cluster (``scheduler``) keeps its workers' settings."""


def _row(point: Point, m: Metrics | None, stop: str | None, error: str,
         runner: str = "ideal") -> dict[str, Any]:  # fmt: skip
    metrics = m if m is not None else {k: math.nan for k in metric_columns(runner)}
    if m is None:
        metrics["completed"] = False
        if runner in CAMPAIGN_SCENARIOS:
            metrics["limit_cycle"] = False
    return {"run": point.index, "design": point.design, **dict(point.inputs), **metrics,
            "stop_reason": stop or "", "error": error}  # fmt: skip


def run_chunk(spec: CampaignSpec, points: Sequence[Point]) -> list[dict[str, Any]]:
    """Run ``points`` one after the other; a run that raises is a row with its cause."""
    runner = RUNNERS[spec.runner]
    out = []
    for p in points:
        try:
            m, stop = runner(p, spec)
        except Exception as err:  # noqa: BLE001 - any failure of one run is that run's row
            out.append(_row(p, None, None, f"{type(err).__name__}: {err}", spec.runner))
            continue
        out.append(_row(p, m, stop, "", spec.runner))
    return out


ChunkFn = Callable[[CampaignSpec, Sequence[Point]], list[dict[str, Any]]]


def _client(workers: int, scheduler: str | None) -> tuple[Any, Any]:
    import dask  # the engine's only imports of Dask: here and in run_points
    from dask.distributed import Client, LocalCluster

    if scheduler is not None:
        return Client(scheduler), None
    environ = {f"distributed.nanny.pre-spawn-environ.{k}": v for k, v in WORKER_ENVIRON.items()}
    with dask.config.set(environ):
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=":0", silence_logs=logging.ERROR)  # fmt: skip
    return Client(cluster), cluster


def run_points(
    points: Sequence[Point],
    spec: CampaignSpec,
    *,
    workers: int | None = None,
    scheduler: str | None = None,
    chunk: int = DEFAULT_CHUNK,
    progress: bool | None = None,
    chunk_fn: ChunkFn = run_chunk,
) -> list[dict[str, Any]]:
    """Every point's row, in index order, run in chunks of ``chunk`` on a Dask cluster.

    ``workers``: processes of the local cluster (default: the cores); ``scheduler``: the
    address of a running Dask scheduler instead. ``chunk_fn`` runs one chunk (a test's
    may kill its worker). A chunk lost for good gives rows whose ``error`` says so.
    """
    from dask.distributed import as_completed
    from tqdm import tqdm

    if spec.runner not in RUNNERS:
        raise ParameterError(f"campaign: unknown runner {spec.runner!r}; known: {list(RUNNERS)}")
    if len(points) > MAX_RUNS:
        raise ParameterError(f"campaign: {len(points)} runs is more than {MAX_RUNS:.0e} "
                             "(experiments.campaign.MAX_RUNS)")  # fmt: skip
    if isinstance(chunk, bool) or not isinstance(chunk, int) or chunk < 1:
        raise ParameterError(f"campaign: chunk = {chunk!r} must be an integer >= 1")
    n = _workers(workers)
    chunks = [tuple(points[i : i + chunk]) for i in range(0, len(points), chunk)]
    client, cluster = _client(n, scheduler)
    rows: list[dict[str, Any]] = []
    try:
        futures = {client.submit(chunk_fn, spec, c, pure=False): c for c in chunks}
        quiet = None if progress is None else not progress
        bar = tqdm(total=len(points), unit="run", disable=quiet, file=sys.stderr, leave=False)
        for fut in as_completed(futures):
            try:
                rows += fut.result()
            except Exception as err:  # noqa: BLE001 - a lost chunk is rows naming why
                why = f"chunk lost: {type(err).__name__}: {err}"
                rows += [_row(p, None, None, why, spec.runner) for p in futures[fut]]
            bar.update(len(futures[fut]))
        bar.close()
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    return sorted(rows, key=lambda r: int(r["run"]))


def _workers(workers: int | None) -> int:
    if workers is None:
        return os.cpu_count() or 1
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ParameterError(f"campaign: workers = {workers!r} must be an integer >= 1")
    return workers

"""Monte Carlo campaigns on Dask (``nhm-sym campaign``), and the engine the sweep runs on.

A campaign is a list of :class:`Point` (a run's index, design and inputs) and a
:class:`CampaignSpec` (which run function, how long). Its inputs are drawn on the client
(:func:`~nhm_sym.experiments.distributions.draw`: one ``SeedSequence`` child per run), so
the table depends on the seed only, not on how many workers ran it or in which order.
The sweep's grid is a fixed design of experiments on the same engine.

The engine (:func:`run_points`) sends chunks of runs to a Dask cluster (a
:class:`~dask.distributed.LocalCluster` of single-threaded worker processes by default, or
the scheduler at ``scheduler``) and collects them as they complete, with a progress bar.
A run that raises or stops early is a row with its cause (``error``, ``stop_reason``); a
worker lost mid-chunk costs that chunk, which the scheduler reruns elsewhere; a chunk that
kills worker after worker (Dask's ``allowed-failures``) becomes rows naming that.

Run functions are registered by name in :data:`RUNNERS`: ``ideal`` (the compiled ideal
loop, :func:`nhm_sym.sim.simulate`'s backend ``continuous-compiled``, with the drawn plant
parameters), ``rig`` (the compiled sampled loop, backend ``sampled-compiled``, under the
``rig`` preset with
the drawn plant parameters, valve bandwidth and noise seed); the rows of both add
:data:`RIG_METRICS` to the step metrics. ``sweep`` (the sweep's relative friction and
leakage deviations through :func:`~nhm_sym.experiments.runs.run_step`), ``rig_grid``
(the rig grid of :mod:`~nhm_sym.experiments.rig_sweep`: friction, leakage, valve bandwidth
and sample rate under the spec's scenario, measured by the rig targets' metrics) and
``rig_file_grid`` (the grid of a rig file, ``sweep --rig``: the plant's parameters the
point sets over the file's, on the file's loop, measured alike).
"""

from __future__ import annotations

import logging
import math
import os
import sys
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import asdict, dataclass, fields, replace
from typing import Any

import numpy as np

from .. import sim
from ..errors import ParameterError
from ..params import Parameters
from ..rig import Rig
from ..sim.compiled.continuous import DEFAULT_INTEGRATOR, INTEGRATORS, compile_continuous
from ..sim.compiled.sampled import compile_sampled
from ..sim.scenario import SCENARIOS, Scenario
from .distributions import applicable, draw, plant_parameters, rig_distributions
from .metrics import RigMetrics, StepMetrics, rig_metrics, step_metrics
from .rig_targets import (
    RIG_FINAL_ERROR,
    RIG_JITTER,
    RIG_PEAK_ERROR,
    RigPointMetrics,
    point_metrics,
    rig_run,
)
from .runs import STEP, T_END, output_of, run_step
from .targets import PRESSURE_CLEARANCE, TARGET_FINAL_ERROR, TARGET_OVERSHOOT, TARGET_SETTLING

__all__ = [
    "CAMPAIGN_SCENARIOS",
    "DEFAULT_CHUNK",
    "MAX_RUNS",
    "METRICS",
    "RIG_INTERVAL",
    "RIG_METRICS",
    "RUNNERS",
    "WORKER_ENVIRON",
    "Campaign",
    "CampaignSpec",
    "Point",
    "campaign",
    "meets_targets",
    "metric_columns",
    "run_chunk",
    "target_checks",
    "rig_file_scenario",
    "run_points",
    "scenario_of",
]

RIG_INTERVAL = "ros2"
"""A ``rig`` campaign's plant interval: the fixed-step ROS2, an order of magnitude cheaper
than CVODES restarted per sample and within the tolerances its tests state of it."""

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

METRICS: tuple[str, ...] = tuple(f.name for f in fields(StepMetrics))
"""The metric columns, every field of :class:`~nhm_sym.experiments.metrics.StepMetrics`."""
CAMPAIGN_SCENARIOS: tuple[str, ...] = ("ideal", "rig")
"""What ``campaign`` runs: its rows hold the step and the oscillation metrics and are
checked against that scenario's targets (the sweep's runners are the engine's only)."""
RIG_METRICS: tuple[str, ...] = tuple(f.name for f in fields(RigMetrics) if f.name != "step")
"""The further columns of an ``ideal`` or ``rig`` campaign: the rest of
:class:`~nhm_sym.experiments.metrics.RigMetrics` (a frequency that is not there is NaN)."""


@dataclass(frozen=True)
class CampaignSpec:
    """How every run of a campaign is run: the run function's name and the run's length, s;
    ``scenario``: the base scenario of a ``rig_grid`` run (None: the ``rig`` preset);
    ``interval``: how a ``rig`` run integrates the plant between samples
    (:data:`nhm_sym.sim.scenario.INTERVAL_INTEGRATORS`; :data:`RIG_INTERVAL` by default);
    ``integrator``: an ``ideal`` run's compiled integrator
    (:data:`nhm_sym.sim.compiled.continuous.INTEGRATORS`); ``rig``: the rig file a ``rig``
    run is on (None: the paper's rig, the ``rig`` preset)."""

    runner: str = "ideal"
    t_end: float = T_END
    scenario: Scenario | None = None
    interval: str = RIG_INTERVAL
    integrator: str = DEFAULT_INTEGRATOR
    rig: Rig | None = None


@dataclass(frozen=True)
class Point:
    """One run: its index in the campaign, the design and the inputs (name, value)."""

    index: int
    design: str
    inputs: tuple[tuple[str, float], ...]


def scenario_of(spec: CampaignSpec, noise_seed: int = 0) -> sim.Scenario:
    """The loop of a campaign run, the valve's stroke limiting the spool, quiet: the ideal
    loop, or for ``rig`` the preset with the run's sensor noise seed and the spec's
    interval."""
    if spec.runner == "rig":
        scenario = replace(
            sim.SCENARIOS["rig"],
            t_end=spec.t_end,
            spool_limit=Parameters().xv_max,
            progress=False,
            seed=noise_seed,
            interval_integrator=spec.interval,
        )
        return scenario if spec.rig is None else spec.rig.over(scenario)
    return sim.Scenario(t_end=spec.t_end, spool_limit=Parameters().xv_max, progress=False)


Metrics = dict[str, Any]


def _oscillating(m: RigMetrics) -> Metrics:
    """The step metrics and, over the last second, the oscillation metrics of one run."""
    extra = {k: _plain(v) for k, v in asdict(m).items() if k != "step"}
    return {**asdict(m.step), **extra}


def _run_ideal(point: Point, spec: CampaignSpec) -> tuple[Metrics, str | None]:
    actual = plant_parameters(dict(point.inputs))
    plant = sim.designs()[point.design].plants[0]
    r = sim.simulate(plant, point.design, STEP, scenario_of(spec), actual=actual,
                     backend="compiled", integrator=spec.integrator)  # fmt: skip
    # the rig's oscillation metrics too: a design that hunts in the ideal loop shows there
    return _oscillating(rig_metrics(r, output_of(point.design), STEP)), r.stop_reason


def _run_rig(point: Point, spec: CampaignSpec) -> tuple[Metrics, str | None]:
    x = dict(point.inputs)
    # the drawn valve bandwidth included; the seed is no parameter
    actual = plant_parameters(x, None if spec.rig is None else spec.rig.params)
    plant = sim.designs()[point.design].plants[0]
    scenario = scenario_of(spec, int(x["noise_seed"]))
    r = sim.simulate(plant, point.design, STEP, scenario, actual=actual, backend="compiled",
                     rig=spec.rig)  # fmt: skip
    return _oscillating(rig_metrics(r, output_of(point.design), STEP)), r.stop_reason


def _plain(v: Any) -> float | bool:
    """A metric as the table holds it: a Python float or bool (None, no frequency: NaN)."""
    if v is None:
        return math.nan
    return bool(v) if isinstance(v, (bool, np.bool_)) else float(v)


def _run_sweep(point: Point, spec: CampaignSpec) -> tuple[Metrics, str | None]:
    x = dict(point.inputs)
    r = run_step(point.design, x["friction"], x["leakage"], t_end=spec.t_end)
    return asdict(step_metrics(r, output_of(point.design))), r.stop_reason


def _run_rig_grid(point: Point, spec: CampaignSpec) -> tuple[Metrics, str | None]:
    x = dict(point.inputs)
    base = spec.scenario or SCENARIOS["rig"]
    scenario = replace(base, control_rate=x["control_rate"], valve=True,
                       valve_bandwidth=x["valve_bandwidth"])  # fmt: skip
    r = rig_run(point.design, scenario, spec.t_end, x["friction"], x["leakage"])
    return asdict(point_metrics(r, output_of(point.design))), r.stop_reason


def rig_file_scenario(spec: CampaignSpec) -> sim.Scenario:
    """The loop of a ``rig_file_grid`` run before its rig file is laid over it: the spec's
    base scenario (default the ``rig`` preset; the file sets the rate, delay, sensors and
    valve) for the spec's length, quiet, the spool limited to the file's stroke."""
    assert spec.rig is not None
    base = spec.scenario or SCENARIOS["rig"]
    return replace(base, t_end=spec.t_end, spool_limit=spec.rig.params.xv_max, progress=False)


def _run_rig_file_grid(point: Point, spec: CampaignSpec) -> tuple[Metrics, str | None]:
    if spec.rig is None:
        raise ParameterError("campaign: runner 'rig_file_grid' needs the spec's rig file")
    # the plant: the file's parameters with the point's; the law keeps the file's
    actual = plant_parameters(dict(point.inputs), spec.rig.params)
    plant = sim.designs()[point.design].plants[0]
    r = sim.simulate(plant, point.design, STEP, rig_file_scenario(spec), actual=actual,
                     backend="compiled", rig=spec.rig)  # fmt: skip
    return asdict(point_metrics(r, output_of(point.design), actual)), r.stop_reason


RUNNERS: dict[str, Callable[[Point, CampaignSpec], tuple[Metrics, str | None]]] = {
    "ideal": _run_ideal,
    "rig": _run_rig,
    "sweep": _run_sweep,
    "rig_grid": _run_rig_grid,
    "rig_file_grid": _run_rig_file_grid,
}
"""Run function by name: a point and the spec to the metric columns and the stop reason."""


def metric_columns(runner: str) -> tuple[str, ...]:
    """The metric columns of a campaign run by ``runner``."""
    if runner in ("rig_grid", "rig_file_grid"):
        return tuple(f.name for f in fields(RigPointMetrics))
    return METRICS + RIG_METRICS if runner in CAMPAIGN_SCENARIOS else METRICS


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


def target_checks(row: Mapping[str, Any], ps: float, scenario: str) -> dict[str, bool]:
    """Each step target for one run (``ps``: its supply pressure, Pa): issue 5's for an
    ``ideal`` run; issue 12's rig targets for a ``rig`` run, with the final error read at
    the last sample (one noisy sample: stricter than the targets' mean over the last
    0.5 s)."""
    if scenario not in CAMPAIGN_SCENARIOS:
        known = list(CAMPAIGN_SCENARIOS)
        raise ParameterError(f"targets: scenario = {scenario!r}; known: {known}")
    ran = bool(row["completed"]) and not row["error"]
    pressures = (ran and PRESSURE_CLEARANCE < row["min_pressure"]
                 and row["peak_pressure"] < ps - PRESSURE_CLEARANCE)  # fmt: skip
    if scenario == "rig":
        return {
            "final_error": ran and row["final_error"] <= RIG_FINAL_ERROR,
            "peak_error": ran and row["peak_error"] <= RIG_PEAK_ERROR,
            "jitter": ran and max(row["jitter_step"], row["jitter_std"]) <= RIG_JITTER,
            "pressures": bool(pressures),
        }
    return {
        "final_error": ran and row["final_error"] <= TARGET_FINAL_ERROR,
        "settling": ran and row["settling"] <= TARGET_SETTLING,
        "overshoot": ran and row["overshoot"] <= TARGET_OVERSHOOT,
        "spool": ran and row["max_spool"] <= Parameters().xv_max,
        "pressures": bool(pressures),
    }


def meets_targets(row: Mapping[str, Any], ps: float, scenario: str) -> bool:
    """Whether a run met every step target of :func:`target_checks`."""
    return all(target_checks(row, ps, scenario).values())


@dataclass(frozen=True)
class Campaign:
    """A campaign's table (one row a run: inputs, seed, metrics, causes) and its cost;
    ``rig``: the rig file's record (:meth:`nhm_sym.rig.Rig.record`) of a campaign on one."""

    design: str
    seed: int
    inputs: tuple[str, ...]
    rows: tuple[Mapping[str, Any], ...]
    wall_time: float
    workers: int | None
    scenario: str = "ideal"
    rig: Mapping[str, Any] | None = None

    @property
    def columns(self) -> tuple[str, ...]:
        """``run, design, seed``, the inputs, the metrics, ``meets_targets``, the causes."""
        return ("run", "design", "seed", *self.inputs, *metric_columns(self.scenario),
                "meets_targets", "stop_reason", "error")  # fmt: skip


def campaign(
    design: str = "ours",
    runs: int = 100,
    seed: int = 0,
    *,
    scenario: str = "ideal",
    t_end: float = T_END,
    workers: int | None = None,
    scheduler: str | None = None,
    chunk: int = DEFAULT_CHUNK,
    progress: bool | None = None,
    chunk_fn: ChunkFn = run_chunk,
    interval: str = RIG_INTERVAL,
    integrator: str = DEFAULT_INTEGRATOR,
    rig: Rig | None = None,
) -> Campaign:
    """``runs`` closed loops of ``design`` on its first plant, every uncertain input drawn.

    ``scenario``: ``ideal`` (the continuous loop, compiled) or ``rig`` (the sampled rig
    preset, compiled; the valve bandwidth and the noise seed drawn too; ``interval``: its
    plant interval, ``"ros2"`` or ``"cvodes"``; ``integrator``: the ideal loop's,
    ``"bdf2"`` or ``"cvodes"``). Same ``seed``, same table, whatever ``workers``.

    ``rig`` (:func:`nhm_sym.load_rig`, ``scenario="rig"`` only): the runs are on that rig
    (its sampling, sensors and valve; the law keeps its parameters) and draw its
    ``[uncertainty]`` instead of the paper's rig's (:func:`rig_distributions`); the targets
    are judged at its supply.
    """
    if design not in sim.designs():
        raise ParameterError(f"campaign: unknown design {design!r}; known: {list(sim.designs())}")
    if scenario not in CAMPAIGN_SCENARIOS:
        known = list(CAMPAIGN_SCENARIOS)
        raise ParameterError(f"campaign: unknown scenario {scenario!r}; known: {known}")
    if rig is not None and not isinstance(rig, Rig):
        raise ParameterError(f"campaign: rig must be a Rig (nhm_sym.load_rig), got {rig!r}")
    if rig is not None and scenario != "rig":
        raise ParameterError(f"campaign: a rig file is a sampled rig; scenario = {scenario!r} "
                             "must be 'rig' with it")  # fmt: skip
    if not isinstance(runs, bool) and isinstance(runs, int) and runs > MAX_RUNS:
        raise ParameterError(f"campaign: runs = {runs!r} is more than {MAX_RUNS:.0e} "
                             "(experiments.campaign.MAX_RUNS)")  # fmt: skip
    started = time.perf_counter()
    table_of = None if rig is None else rig_distributions(rig)
    draws = draw(seed, runs, scenario) if table_of is None else draw(seed, runs, scenario, table_of)
    names = tuple(u.name for u in (applicable(scenario) if table_of is None else table_of))
    points = [Point(i, design, tuple(d.items())) for i, d in enumerate(draws)]
    if interval not in sim.scenario.INTERVAL_INTEGRATORS:
        raise ParameterError(f"campaign: interval = {interval!r}; known: "
                             f"{list(sim.scenario.INTERVAL_INTEGRATORS)}")  # fmt: skip
    if integrator not in INTEGRATORS:
        raise ParameterError(f"campaign: integrator = {integrator!r}; known: "
                             f"{list(INTEGRATORS)}")  # fmt: skip
    spec = CampaignSpec(scenario, t_end, interval=interval, integrator=integrator, rig=rig)
    # compiled once here, loaded by the workers from the cache (a remote one compiles its own)
    plant = sim.designs()[design].plants[0]
    if rig is None:
        prepared = sim.prepare(plant, design, STEP, scenario_of(spec))
    else:
        params, on, gains = sim.on_rig(rig, design, scenario_of(spec), None, None)
        prepared = sim.prepare(plant, design, STEP, on, params=params, gains=gains)
    if scenario == "rig":
        compile_sampled(prepared)
    else:
        compile_continuous(prepared, integrator)
    rows = run_points(points, spec, workers=workers, scheduler=scheduler, chunk=chunk,
                      progress=progress, chunk_fn=chunk_fn)  # fmt: skip
    table = []
    nominal_ps = Parameters().ps if rig is None else rig.params.ps
    for r, d in zip(rows, draws, strict=True):
        ps = d.get("ps", nominal_ps)
        table.append({**r, "seed": seed, "meets_targets": meets_targets(r, ps, scenario)})
    wall = time.perf_counter() - started
    return Campaign(design, seed, names, tuple(table), wall, workers, scenario,
                    None if rig is None else rig.record())  # fmt: skip

"""Monte Carlo campaigns on Dask (``nhm-sym campaign``), and the engine the sweep runs on.

A campaign is a list of :class:`~nhm_sym.experiments.campaign_runs.Point` (a run's index,
design and inputs) and a :class:`~nhm_sym.experiments.campaign_runs.CampaignSpec` (which
run function, how long). Its inputs are drawn on the client
(:func:`~nhm_sym.experiments.distributions.draw`: one ``SeedSequence`` child per run), so
the table depends on the seed only, not on how many workers ran it or in which order.
The sweep's grid is a fixed design of experiments on the same engine.

Here: :func:`campaign` (draw, run, judge; its table a :class:`Campaign`) and the targets a
row is judged against (:func:`target_checks`). The run functions and what a run is are
:mod:`~nhm_sym.experiments.campaign_runs`'s, the Dask engine
(:func:`~nhm_sym.experiments.campaign_engine.run_points`)
:mod:`~nhm_sym.experiments.campaign_engine`'s; both are re-exported here, where the
sweeps, the reports and the tests import them.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from .. import sim
from ..errors import ParameterError
from ..params import Parameters
from ..rig import Rig
from ..sim.compiled.continuous import DEFAULT_INTEGRATOR, INTEGRATORS, compile_continuous
from ..sim.compiled.sampled import compile_sampled
from .campaign_engine import (
    DEFAULT_CHUNK,
    MAX_RUNS,
    WORKER_ENVIRON,
    ChunkFn,
    run_chunk,
    run_points,
)
from .campaign_runs import (
    CAMPAIGN_SCENARIOS,
    METRICS,
    RIG_INTERVAL,
    RIG_METRICS,
    RUNNERS,
    CampaignSpec,
    Point,
    metric_columns,
    rig_file_scenario,
    scenario_of,
)
from .distributions import applicable, draw, rig_distributions
from .rig_targets import RIG_FINAL_ERROR, RIG_JITTER, RIG_PEAK_ERROR
from .runs import STEP, T_END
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

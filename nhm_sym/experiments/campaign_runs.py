"""The runs a campaign is made of: what a run is, the loop it runs on, the run functions.

A run is a :class:`Point` (its index, design and inputs) under a :class:`CampaignSpec`
(which run function, how long, on which loop). Run functions are registered by name in
:data:`RUNNERS`: ``ideal`` (the compiled ideal loop, :func:`nhm_sym.sim.simulate`'s backend
``continuous-compiled``, with the drawn plant parameters), ``rig`` (the compiled sampled
loop, backend ``sampled-compiled``, under the ``rig`` preset with the drawn plant
parameters, valve bandwidth and noise seed); the rows of both add :data:`RIG_METRICS` to
the step metrics. ``sweep`` (the sweep's relative friction and leakage deviations through
:func:`~nhm_sym.experiments.runs.run_step`), ``rig_grid`` (the rig grid of
:mod:`~nhm_sym.experiments.rig_sweep`: friction, leakage, valve bandwidth and sample rate
under the spec's scenario, measured by the rig targets' metrics) and ``rig_file_grid``
(the grid of a rig file, ``sweep --rig``: the plant's parameters the point sets over the
file's, on the file's loop, measured alike). :func:`metric_columns` names the columns each
gives. Running many of them is :mod:`~nhm_sym.experiments.campaign_engine`'s.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import asdict, dataclass, fields, replace
from typing import Any

import numpy as np

from .. import sim
from ..errors import ParameterError
from ..params import Parameters
from ..rig import Rig
from ..sim.compiled.continuous import DEFAULT_INTEGRATOR
from ..sim.scenario import SCENARIOS, Scenario
from .distributions import plant_parameters
from .metrics import RigMetrics, StepMetrics, rig_metrics, step_metrics
from .rig_targets import RigPointMetrics, point_metrics, rig_run
from .runs import STEP, T_END, output_of, run_step

__all__ = [
    "CAMPAIGN_SCENARIOS",
    "METRICS",
    "RIG_INTERVAL",
    "RIG_METRICS",
    "RUNNERS",
    "CampaignSpec",
    "Metrics",
    "Point",
    "metric_columns",
    "rig_file_scenario",
    "scenario_of",
]

RIG_INTERVAL = "ros2"
"""A ``rig`` campaign's plant interval: the fixed-step ROS2, an order of magnitude cheaper
than CVODES restarted per sample and within the tolerances its tests state of it."""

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

"""Velocities on a rig: backward difference, filtered difference and observer, side by side.

Each design that needs velocities runs the 10 mm step of :mod:`.runs` on the targets'
plant (friction +20 %, leakage +10 %, LuGre), 3 s, the command limited to the valve's
stroke, under each condition of :func:`conditions` and each velocity method of
:data:`~nhm_sym.sim.scenario.VELOCITY_METHODS` at its default bandwidth
(:func:`~nhm_sym.sim.sampled.velocity.default_bandwidth`). Measured: the RMS of the velocity
the controller gets (before the delay) against the plant's true velocity at the same
samples, over the whole run (every velocity input, the worst); spool jitter, final and
peak error (:func:`~.metrics.rig_metrics`). The README's velocity table is its markdown.

In a loop that rings, an estimator's error is mostly its lag on the ringing;
:func:`estimator_table` measures the estimators alone instead: on the 1 kHz samples of a
continuous run (the ideal loop, which settles), read through the rig's sensors with a
given pressure noise, against the true velocity.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from .. import sim
from ..errors import ParameterError
from ..params import Parameters
from ..sim.sampled.loop import VELOCITY_OF, sensors_for
from ..sim.sampled.sensors import NoiseSource
from ..sim.sampled.velocity import estimator
from ..sim.scenario import SCENARIOS, VELOCITY_METHODS, Scenario
from .metrics import RigMetrics, rig_metrics
from .runs import STEP, T_END, TARGET_CASE, output_of

__all__ = [
    "VELOCITY_COLUMNS",
    "VELOCITY_DESIGNS",
    "VelocityRow",
    "EstimatorRow",
    "conditions",
    "estimator_errors",
    "estimator_table",
    "estimator_table_markdown",
    "run_velocity_row",
    "velocity_error_rms",
    "velocity_table",
    "velocity_table_markdown",
]

VELOCITY_DESIGNS: tuple[str, ...] = ("ours_reduced", "ours")
"""Designs whose laws read velocities (the rig designs of issue 12 need none)."""


def conditions() -> dict[str, Scenario]:
    """Condition label -> its scenario: the ``rig`` preset; the rig without the valve
    (the designs of today do not survive the valve); that with exact pressure readings
    (what the observer's model needs: the rig's pressure noise enters it as a force); and
    the rig's sensors alone at 5 kHz without delay or valve, where both designs hold
    (the rig table's "sensor noise" row), so the estimators act in a loop that settles."""
    rig = SCENARIOS["rig"]
    no_valve = replace(rig, valve=False, valve_bandwidth=None, valve_damping=None)
    return {
        "rig": rig,
        "rig, no valve": no_valve,
        "rig, no valve, exact pressures": replace(no_valve, pressure_noise=0.0),
        "rig sensors @ 5 kHz": replace(no_valve, control_rate=5000.0, delay_samples=0),
    }


@dataclass(frozen=True)
class VelocityRow:
    """One design, condition and velocity method: what it measured."""

    design: str
    condition: str
    velocity: str
    stop_reason: str | None
    velocity_error: float
    metrics: RigMetrics


def velocity_error_rms(r: sim.SimulationResult) -> float:
    """m/s: RMS of each estimated velocity input against the true velocity, the worst one
    (``r``: a sampled run, its :attr:`~nhm_sym.sim.SimulationResult.samples`)."""
    samples = r.samples
    if samples is None:
        raise ParameterError("velocity_error_rms needs a sampled run (its samples)")
    states = list(r.names["states"])
    worst = math.nan
    for j, name in enumerate(samples.inputs):
        if name not in VELOCITY_OF or name not in states:
            continue
        n = min(len(samples.measured), len(r.t))
        err = samples.measured[1:n, j] - r.states[1:n, states.index(name)]
        rms = float(np.sqrt(np.mean(err**2))) if err.size else math.nan
        worst = rms if math.isnan(worst) else max(worst, rms)
    return worst


def run_velocity_row(design: str, condition: str, velocity: str,
                     t_end: float = T_END) -> VelocityRow:  # fmt: skip
    """One run of the table."""
    base = conditions()[condition]
    sc = replace(base, t_end=t_end, spool_limit=Parameters().xv_max, progress=False,
                 velocity=velocity)  # fmt: skip
    plant = sim.designs()[design].plants[0]
    r = sim.simulate(plant, design, STEP, sc, friction=TARGET_CASE["friction"],
                     leakage=TARGET_CASE["leakage"])  # fmt: skip
    m = rig_metrics(r, output_of(design), STEP)
    return VelocityRow(design, condition, velocity, r.stop_reason, velocity_error_rms(r), m)


def velocity_table(designs: Sequence[str] = VELOCITY_DESIGNS,
                   labels: Sequence[str] | None = None) -> list[VelocityRow]:  # fmt: skip
    """Every design under every condition (default all) with every velocity method."""
    labels = list(conditions()) if labels is None else list(labels)
    return [run_velocity_row(d, c, v) for d in designs for c in labels for v in VELOCITY_METHODS]


VELOCITY_COLUMNS = ("design", "condition", "velocity", "velocity error mm/s RMS",
                    "spool jitter um/sample", "spool std um", "final error mm",
                    "peak error mm", "stop")  # fmt: skip


def _cells(r: VelocityRow) -> list[str]:
    def f(v: float | None, scale: float) -> str:
        return "-" if v is None or not math.isfinite(v) else format(v * scale, ".3g")

    s, m = r.metrics.step, r.metrics
    stop = "" if r.stop_reason is None else r.stop_reason.split(" (")[0].split(":")[0]
    return [r.design, r.condition, r.velocity, f(r.velocity_error, 1e3), f(m.jitter_step, 1e6),
            f(m.jitter_std, 1e6), f(s.final_error, 1e3), f(s.peak_error, 1e3), stop]  # fmt: skip


def velocity_table_markdown(rows: Sequence[VelocityRow]) -> str:
    """The table as GitHub markdown (the README's)."""
    lines = ["| " + " | ".join(VELOCITY_COLUMNS) + " |", "|" + "---|" * len(VELOCITY_COLUMNS)]
    lines += ["| " + " | ".join(_cells(r)) + " |" for r in rows]
    return "\n".join(lines) + "\n"


@dataclass(frozen=True)
class EstimatorRow:
    """One design, pressure noise and velocity method: the estimator's error alone."""

    design: str
    pressure_noise: float
    velocity: str
    rms: float
    """m/s, over the run after its first 0.1 s (the estimators' start), worst velocity."""


ESTIMATOR_RATE = 1000.0
"""Hz: the rig's sample rate, at which the estimators are compared alone."""
ESTIMATOR_START = 0.1
"""s of each estimator's start left out of its RMS (over ten time constants)."""


def estimator_errors(design: str, pressure_noise: float,
                     methods: Sequence[str] = VELOCITY_METHODS) -> dict[str, float]:  # fmt: skip
    """Method -> m/s RMS velocity error on a continuous run of ``design`` read by the rig's
    sensors with ``pressure_noise`` Pa RMS, at :data:`ESTIMATOR_RATE` (module docstring)."""
    plant = sim.designs()[design].plants[0]
    Ts = 1.0 / ESTIMATOR_RATE
    sc = Scenario(t_end=T_END, output_step=Ts, spool_limit=Parameters().xv_max, progress=False)
    r = sim.simulate(plant, design, STEP, sc, friction=TARGET_CASE["friction"],
                     leakage=TARGET_CASE["leakage"])  # fmt: skip
    info = sim.function_info(sim.plants()[plant])
    port = info.inputs[0]
    rig = replace(SCENARIOS["rig"], pressure_noise=pressure_noise)
    sensors = sensors_for(port.elements, port.units, port.roles, rig)
    names = list(port.elements)
    velocities = [v for v in VELOCITY_OF if v in names]
    out = {}
    for method in methods:
        est = estimator(method, info, [VELOCITY_OF[v] for v in velocities], Ts, None,
                        Parameters())  # fmt: skip
        noise = NoiseSource(sensors)
        rows = []
        for x in r.states:  # one step per sample, every velocity from it
            got_k = est.step(dict(zip(sensors.measured, sensors.measure(x, noise), strict=True)))
            rows.append([got_k[VELOCITY_OF[v]] for v in velocities])
        got = np.array(rows)
        true = r.states[:, [names.index(v) for v in velocities]]
        keep = r.t >= ESTIMATOR_START
        out[method] = float(np.sqrt(np.mean((got[keep] - true[keep]) ** 2, axis=0)).max())
    return out


def estimator_table(designs: Sequence[str] = VELOCITY_DESIGNS,
                    pressure_noises: Sequence[float] = (0.2e5, 0.02e5, 0.0)
                    ) -> list[EstimatorRow]:  # fmt: skip
    """Every design and pressure noise (Pa RMS; default the rig's 0.2 bar, a tenth of it,
    none) with every method."""
    return [EstimatorRow(d, pn, m, e) for d in designs for pn in pressure_noises
            for m, e in estimator_errors(d, pn).items()]  # fmt: skip


def estimator_table_markdown(rows: Sequence[EstimatorRow]) -> str:
    """The estimators-alone table as GitHub markdown: one row per design and noise."""
    lines = ["| design | pressure noise bar RMS | " + " | ".join(
        f"{m} mm/s RMS" for m in VELOCITY_METHODS) + " |",
        "|" + "---|" * (2 + len(VELOCITY_METHODS))]  # fmt: skip
    keys = sorted({(r.design, r.pressure_noise) for r in rows},
                  key=lambda k: (VELOCITY_DESIGNS.index(k[0]) if k[0] in VELOCITY_DESIGNS
                                 else len(VELOCITY_DESIGNS), -k[1]))  # fmt: skip
    for d, pn in keys:
        cells = {r.velocity: r.rms for r in rows if (r.design, r.pressure_noise) == (d, pn)}
        lines.append(f"| {d} | {pn / 1e5:g} | "
                     + " | ".join(format(cells[m] * 1e3, ".3g") for m in VELOCITY_METHODS)
                     + " |")  # fmt: skip
    return "\n".join(lines) + "\n"

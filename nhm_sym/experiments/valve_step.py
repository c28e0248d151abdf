"""The spool as a chain step, measured: the comparison behind the rig design's choice.

The shipped reduced rig design (``ours_rig_reduced``) leaves the valve out of its chain and
keeps its loop below the valve's bandwidth by the gain rule. The alternative the issue
names, the spool as a further step with a first-order valve model whose state the
controller integrates itself
(:func:`~nhm_sym.designs.ours.rig_valve_step.ours_rig_valve_step_design`), is not emitted
(the sampled loop has no slot for a controller's own model states), so it is run here in a
loop of its own: the rig's sensors
(:class:`~nhm_sym.sim.sampled.sensors.NoiseSource`, the same seeded streams as the
simulator's), one sample of delay, the command held over each sample, the valve plant
integrated by CVODES (:class:`~nhm_sym.controller_ref.HeldPlant`),
the estimate by forward Euler as the simulator does, and the controller's valve model
exactly (``xv += (1 - exp(-wm Ts)) (uc - xv)``). Both designs' laws are the sympy
expressions through ``lambdify``, so the one-step design run here is also an independent
implementation of what the simulator runs (``tests/test_valve_step.py``).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import numpy as np
import sympy as sp

from .. import sim
from ..controller_ref import HeldPlant
from ..designs.ours import rig, rig_valve_step
from ..params import Parameters
from ..plant import P
from ..signals import StepSignal
from ..sim.sampled.loop import sensors_for
from ..sim.sampled.sensors import DelayLine, NoiseSource
from ..symbols import NOMINAL, Z, sym
from . import oscillation
from .runs import TARGET_CASE

__all__ = ["FINAL_WINDOW", "HarnessRun", "VariantMetrics", "compare", "run_variant"]

FINAL_WINDOW = 0.5
"""s: the final error is the mean ``|y - target|`` over the run's last half second."""

PLANT = "nhm_reduced_plant_lugre_valve"
STEP = StepSignal(amplitude=0.01)


@dataclass(frozen=True)
class HarnessRun:
    """Per sample: times, the plant's valve-plant states after the sample, the commands."""

    t: np.ndarray
    states: np.ndarray
    commands: np.ndarray
    names: tuple[str, ...]


@dataclass(frozen=True)
class VariantMetrics:
    """``final`` (m), ``peak`` (m, largest ``|y - r|``), the spool's ``jitter`` and ``std`` (m)."""

    variant: str
    valve_bandwidth: float
    spool_gain: float | None
    final: float
    peak: float
    jitter: float
    std: float


def _values(extra: dict[str, float]) -> dict[sp.Symbol, float]:
    par = Parameters()
    out: dict[sp.Symbol, float] = {s: par.value(s.name) for s in P.values()}
    out |= {s: par.value(s.name) for s in NOMINAL.values()}
    gains = rig.GAINS_REDUCED | rig_valve_step.VALVE_STEP_GAINS
    out |= {sym(k): g.value for k, g in gains.items()}
    return out | {sym(k): v for k, v in extra.items()}


def _laws(
    variant: str, spool_gain: float | None
) -> tuple[Callable[..., float], tuple[Callable[..., float], ...]]:
    """``(law, estimates' rates)`` of ``variant`` as numpy functions of
    ``(y1, p1, p3, r, *estimates[, xv])``."""
    _, _, y1, _, _, _, p3, _, p1, _ = Z
    r = tuple(sym(f"r{i}") for i in range(4))
    if variant == "one":
        # the chains compared, without the one-step design's pressure guard (which the
        # valve-step design has no counterpart of)
        d, values = rig.ours_rig_reduced_design(saturated=False, guarded=False), _values({})
        args: tuple[sp.Basic | tuple[sp.Symbol, ...], ...] = (y1, p1, p3, r, *d.estimates)
    else:
        d = rig_valve_step.ours_rig_valve_step_design()
        args = (y1, p1, p3, r, *d.estimates, sym("xv1"))
        values = _values({} if spool_gain is None else {"L2": spool_gain})
    law = sp.lambdify(args, d.law[0].xreplace(values), "math")
    rates = tuple(sp.lambdify(args, d.adaptation[q].xreplace(values), "math")
                  for q in d.estimates)  # fmt: skip
    return law, rates


def run_variant(variant: str, valve_bandwidth: float = 80.0, spool_gain: float | None = None,
                t_end: float = 3.0, noise: bool = True, seed: int = 0) -> HarnessRun:  # fmt: skip
    """One 10 mm step of ``variant`` (``"one"``: the shipped design, ``"two"``: the valve step)
    on the rig preset's rate, delay, sensors and a valve of ``valve_bandwidth`` Hz, the
    targets' case (LuGre, Coulomb +20 %, leakage +10 %), from the hold."""
    if variant not in ("one", "two"):
        raise ValueError(f"variant must be 'one' or 'two', got {variant!r}")
    scenario = sim.SCENARIOS["rig"]
    if not noise:
        scenario = replace(
            scenario, position_noise=0.0, position_resolution=0.0, pressure_noise=0.0
        )
    scenario = replace(scenario, seed=seed, valve_bandwidth=valve_bandwidth, t_end=t_end)
    par = replace(Parameters(), f_v=valve_bandwidth)
    actual = par.perturbed(friction=TARGET_CASE["friction"], leakage=TARGET_CASE["leakage"])
    start = sim.simulate("reduced_lugre", "ours_rig_reduced", STEP, replace(
        scenario, t_end=scenario.output_step * 4, progress=False), friction=TARGET_CASE["friction"],
        leakage=TARGET_CASE["leakage"])  # fmt: skip
    info = sim.function_info(PLANT)
    names = info.inputs[0].elements
    sensors = sensors_for(names, info.inputs[0].units, info.inputs[0].roles, scenario)
    source = NoiseSource(sensors)
    dt = 1.0 / float(scenario.control_rate or 1.0)
    plant = HeldPlant(PLANT, actual, dt, start.states[0], par.xv_max)
    measured = sensors.measured
    pick = [measured.index(n) for n in ("y1", "p1", "p3")]
    delay: DelayLine | None = None
    law, rates = _laws(variant, spool_gain)
    wm = rig_valve_step.VALVE_STEP_GAINS["wm"].value
    q, xv = [0.0] * len(rates), float(plant.x[names.index("xv1")])
    n = int(round(t_end / dt))
    ts, xs, us = np.zeros(n), np.zeros((n, len(names))), np.zeros(n)
    for k in range(n):
        reading = sensors.measure(plant.x, source)
        delay = (
            DelayLine(scenario.delay_samples, reading) if delay is None else delay
        )  # as the simulator
        fed = delay.push(reading)
        y, p1, p3 = (float(fed[i]) for i in pick)
        ref = tuple(float(v) for v in STEP.derivatives(k * dt, 3))
        tail: tuple[float, ...] = (*q, xv) if variant == "two" else tuple(q)
        args: tuple[float | tuple[float, ...], ...] = (y, p1, p3, ref, *tail)
        u = min(par.xv_max, max(-par.xv_max, law(*args)))
        q = [qk + dt * rate(*args) for qk, rate in zip(q, rates, strict=True)]
        xv += (1.0 - math.exp(-wm * dt)) * (u - xv)
        plant.advance(np.array([u]))
        ts[k], xs[k], us[k] = (k + 1) * dt, plant.x, u
    return HarnessRun(ts, xs, us, names)


def metrics(run: HarnessRun, variant: str, valve_bandwidth: float,
            spool_gain: float | None) -> VariantMetrics:  # fmt: skip
    """The comparison's numbers of one run (:mod:`.oscillation`'s spool jitter, last second)."""
    y = run.states[:, run.names.index("y1")]
    e = y - STEP.derivatives(run.t, 3)[0]
    final = float(np.mean(np.abs(y[run.t > run.t[-1] - FINAL_WINDOW] - STEP.amplitude)))
    jit = oscillation.spool_jitter(run.t, run.states[:, run.names.index("xv1")])
    return VariantMetrics(variant, valve_bandwidth, spool_gain, final, float(np.max(np.abs(e))),
                          jit.rms_step, jit.std)  # fmt: skip


def compare(
    valves: Sequence[float] = (60.0, 80.0, 150.0),
    spool_gains: Sequence[float] = (150.0, 300.0, 600.0, 1000.0),
) -> list[VariantMetrics]:
    """The one-step design at each valve, the valve step at each spool gain (80 Hz) and at
    the README's gain at each valve."""
    rows = [metrics(run_variant("one", fv), "one", fv, None) for fv in valves]
    rows += [metrics(run_variant("two", 80.0, g), "two", 80.0, g) for g in spool_gains]
    g0 = rig_valve_step.VALVE_STEP_GAINS["L2"].value
    rows += [metrics(run_variant("two", fv, g0), "two", fv, g0) for fv in valves if fv != 80.0]
    return rows

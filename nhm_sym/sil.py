"""Software in the loop: the compiled C controller on the rig, checked against its reference.

:func:`run_sil` closes the loop of a design on its plant at the scenario's control rate
with the stateful C controller (:class:`nhm_sym.controller.Controller`, the generated
``<prefix>_step``) as the controller, under the rig's sensors, exactly as the sampled
loop (:mod:`nhm_sym.sim.sampled.loop`) feeds its law: per sample the sensors read the plant
(:func:`~nhm_sym.sim.sampled.loop.sensors_for`: seeded noise, quantization), an unmeasured
velocity is the backward difference of its measured position, the vector goes through
the :class:`~nhm_sym.sim.sampled.sensors.DelayLine`, and the command is held over the sample
while :class:`~nhm_sym.controller_ref.HeldPlant` (CVODES) integrates the plant.

At every sample the independent implementation of the same discrete update
(:class:`~nhm_sym.controller_ref.ReferenceController`: the law's CasADi function, the
filter from ``expm``, the bounds from the manifest) is started from the C's state and fed
the same measurement; the largest differences of command, estimates and reference over
the run are in :attr:`SilRun.differences`. A sample the C refuses (a measurement out of
its domain) is applied as the C's documented safe command and counted in
:attr:`SilRun.refused`; the reference is not compared there.

What differs from :func:`~nhm_sym.sim.sampled.loop.run_sampled` (whose law is the continuous
law with a sampled analytic reference and Euler estimates): the controller is the C's
own discrete update (its reference filter driven by the set point, the projection and
the anti-windup); a stop (piston at its end stop, pressure at 0 or supply, a CVODES
failure) is found at the sample, not interpolated between samples; a servo-valve plant's
spool is projected onto its stroke after each sample (the plant's rate clamp holds it
there), without locating the impact inside the sample.
"""

from __future__ import annotations

import math
import time
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .controller import DEFAULT_RATE, Controller, MeasurementError
from .controller_ref import HeldPlant, ReferenceController
from .errors import ParameterError
from .manifest import FunctionInfo, designs
from .params import Parameters
from .rig_gains import RigLimits
from .signals import StepSignal
from .sim.events import check_inside, stop_events
from .sim.gain_rules import rig_limits
from .sim.prepared import prepare
from .sim.result import SimulationResult, SolverStats
from .sim.sampled.loop import inputs_rule, sensors_for
from .sim.sampled.sensors import DelayLine, NoiseSource
from .sim.scenario import SCENARIOS, Scenario

__all__ = ["SIL_SCENARIO", "SilRun", "run_sil"]

SIL_SCENARIO: Scenario = SCENARIOS["rig"]
"""The default: issue 11's rig (1 kHz, one sample of delay, noisy quantized positions,
noisy pressures, no velocity sensor, the 80 Hz servo valve), 3 s."""


@dataclass(frozen=True)
class SilRun:
    """A software-in-the-loop run.

    ``result``: the run as the simulator records one (states, the C's estimates and
    reference at each sample before its step, the commands applied, the law's errors from
    the reference evaluation), for :func:`nhm_sym.experiments.metrics.rig_metrics`.
    ``differences``: per quantity (``u``, ``dhat``, ``ref``: after each step) the largest
    C-minus-reference difference over the compared samples, relative to the element's
    largest magnitude over the run, the worst element. ``refused``: samples the C
    refused. ``precision``: the C's ``real``.
    """

    result: SimulationResult
    differences: Mapping[str, float]
    refused: int
    compared: int
    precision: str


def _relative(got: list[np.ndarray], want: list[np.ndarray]) -> float:
    if not got:
        return 0.0
    g, w = np.array(got, dtype=float), np.array(want, dtype=float)
    scale = np.abs(w).max(axis=0)
    diff = np.abs(g - w).max(axis=0)
    # an element that is 0 throughout in the reference: its difference is its own scale
    scale = np.where(scale > 0, scale, 1.0)
    return float((diff / scale).max())


class _Spools:
    """A servo-valve plant's spools projected onto the closed stroke after each sample."""

    def __init__(self, names: tuple[str, ...], roles: tuple[str, ...], limit: float) -> None:
        self.pos = [i for i, r in enumerate(roles) if r == "spool"]
        self.rate = [names.index("d" + names[i]) for i in self.pos]
        self.limit = limit

    def project(self, x: np.ndarray) -> np.ndarray:
        for i, j in zip(self.pos, self.rate, strict=True):
            if abs(x[i]) >= self.limit:
                side = math.copysign(1.0, x[i])
                x[i] = side * self.limit
                if x[j] * side > 0:
                    x[j] = 0.0
        return x


def run_sil(
    design: str,
    scenario: Scenario = SIL_SCENARIO,
    *,
    setpoint: float = 0.01,
    friction: float = 0.2,
    leakage: float = 0.1,
    params: Parameters | None = None,
    gains: Mapping[str, float] | None = None,
    rate: float = DEFAULT_RATE,
    precision: str = "double",
    build_dir: Path | None = None,
) -> SilRun:
    """``design``'s C controller on its plant (perturbed by ``friction``/``leakage``, the
    targets' case by default) under ``scenario``'s rig from rest at 0 to ``setpoint`` (m).

    The controller knows the nominal ``params`` (and ``gains``); the plant is
    ``params.perturbed(friction, leakage)``. ``rate``: rad/s of the C's reference filter.

    Raises
    ------
    ParameterError
        If the scenario is not sampled, or a value is out of range.
    DesignError
        If the scenario does not measure, or cannot difference, an input of the law.
    """
    if not scenario.sampled or scenario.control_rate is None:
        raise ParameterError("run_sil needs a sampled scenario: set control_rate (Hz)")
    started = time.perf_counter()
    dt = 1.0 / scenario.control_rate
    if design not in designs():
        raise ParameterError(f"design = {design!r}: known {list(designs())}")
    # the run's setup is the simulator's: plant (its valve twin), parameters, start
    prepared = prepare(designs()[design].plants[0], design, StepSignal(amplitude=setpoint),
                       scenario, friction=friction, leakage=leakage, params=params,
                       gains=gains)  # fmt: skip
    nominal, actual, plant_fn = prepared.nominal, prepared.actual, prepared.plant
    pinfo, cinfo = prepared.pinfo, prepared.cinfo
    assert cinfo is not None
    xport = pinfo.inputs[0]
    plant = HeldPlant(plant_fn, actual, dt, tuple(float(v) for v in prepared.x0), nominal.xv_max)
    events = stop_events(xport.elements, xport.roles, dict(xport.limits), actual, xport.elements)
    check_inside(events, plant.x)
    spools = _Spools(xport.elements, xport.roles, nominal.xv_max)
    sensors = sensors_for(xport.elements, xport.units, xport.roles, scenario)
    noise = NoiseSource(sensors)
    rule = inputs_rule(cinfo.inputs[0].elements, sensors.measured, cinfo.name)
    loop = _Loop(design, dt, nominal, gains, rate, precision, build_dir, setpoint,
                 rig_limits(scenario, nominal))  # fmt: skip
    n_samples = int(math.floor(scenario.t_end * scenario.control_rate + 1e-9))
    prev: dict[str, float] | None = None
    delay: DelayLine | None = None
    reason: str | None = None
    stop: float | None = None
    failed = False
    for k in range(n_samples + 1):
        t = k * dt
        hit = next((ev for ev in events if not ev.g(plant.x) > 0), None)
        if hit is not None:
            stop, reason, failed = t, f"{hit.describe(plant.x)} at t = {t:.4f} s", hit.failure
            break
        reading = dict(zip(sensors.measured, sensors.measure(plant.x, noise), strict=True))
        prev = reading if prev is None else prev
        xm = np.array([reading[n] if how == "read" else (reading[n] - prev[n]) / dt
                       for how, n in rule])  # fmt: skip
        prev = reading
        delay = DelayLine(scenario.delay_samples, xm) if delay is None else delay
        u = loop.sample(t, delay.push(xm), plant.x)
        if k == n_samples:
            break
        try:
            plant.x = spools.project(plant.advance(u).copy())
        except RuntimeError as err:
            stop, failed = t, True
            reason = f"cvodes failed after t = {t:.4f} s: {str(err).strip().splitlines()[-1]}"
            break
    meta = {
        "plant": plant_fn,
        "design": design,
        "method": "sil",
        "precision": precision,
        "setpoint": setpoint,
        "friction": friction,
        "leakage": leakage,
        "rate": rate,
        "t_end": scenario.t_end,
        "control_rate": scenario.control_rate,
        "delay_samples": scenario.delay_samples,
        "seed": scenario.seed,
        "valve": scenario.valve,
        # the C controller applies the same rule to the same gains (Controller's
        # limited_gains at this rig's limits), so the prepared run's record is its
        "gains": prepared.meta["gains"],
        "gains_in_force": prepared.meta["gains_in_force"],
        "params_in_force": prepared.meta["params_in_force"],
        "plant_params_in_force": prepared.meta["plant_params_in_force"],
    }
    stats = SolverStats(len(loop.t), 0, 0, time.perf_counter() - started)
    result = loop.result(pinfo, cinfo, reason, stop, stats, meta, failed)
    return SilRun(result, loop.differences(), loop.refused, loop.compared, precision)


class _Loop:
    """The C controller and its reference, stepped together; what they did, per sample."""

    def __init__(self, design: str, dt: float, nominal: Parameters,
                 gains: Mapping[str, float] | None, rate: float, precision: str,
                 build_dir: Path | None, setpoint: float, rig: RigLimits) -> None:  # fmt: skip
        self.setpoint = setpoint
        self.first = True
        self.args = (design, dt, nominal, gains, rate, precision, build_dir, rig)
        self.refused = self.compared = 0
        self.t: list[float] = []
        self.rows: dict[str, list[np.ndarray]] = {k: [] for k in ("x", "d", "u", "e", "r")}
        self.pairs: dict[str, tuple[list[np.ndarray], list[np.ndarray]]] = {
            k: ([], []) for k in ("u", "dhat", "ref")
        }

    def _open(self, y0: np.ndarray) -> None:
        design, dt, nominal, gains, rate, precision, build_dir, rig = self.args
        self.c = Controller(design, dt, nominal, gains=gains, rig=rig, rate=rate, y0=y0,
                            precision=precision, build_dir=build_dir)  # fmt: skip
        self.ref = ReferenceController(design, dt, self.c.p, rate, y0)
        self.first = False

    def sample(self, t: float, fed: np.ndarray, x: np.ndarray) -> np.ndarray:
        """The command for the measurement ``fed`` (the plant's true state ``x`` recorded)."""
        if self.first:
            self._open(fed)  # the controller starts at rest at its first measurement
        ref0 = np.array(self.c.state.reference, dtype=float)
        d0 = np.array(self.c.estimates, dtype=float)
        try:
            u = self.c.step(fed, self.setpoint)
            ok = True
        except MeasurementError as err:
            u, ok = np.asarray(err.command, dtype=float), False
            self.refused += 1
        u = np.asarray(u, dtype=float)
        e = np.full(self.c.info.output("e").size, np.nan)
        if ok:
            self.ref.ref, self.ref.dhat = ref0.copy(), d0.copy()
            ur = self.ref.step(fed, self.setpoint)
            e = np.asarray(self.ref.e, dtype=float)
            for key, a, b in (("u", u, ur), ("dhat", self.c.estimates, self.ref.dhat),
                              ("ref", self.c.state.reference, self.ref.ref)):  # fmt: skip
                self.pairs[key][0].append(np.array(a, dtype=float))
                self.pairs[key][1].append(np.array(b, dtype=float))
            self.compared += 1
        self.t.append(t)
        for key, v in (("x", x), ("d", d0), ("u", u), ("e", e), ("r", ref0)):
            self.rows[key].append(np.array(v, dtype=float))
        return u

    def differences(self) -> dict[str, float]:
        return {k: _relative(*v) for k, v in self.pairs.items()}

    def result(self, pinfo: FunctionInfo, cinfo: FunctionInfo, reason: str | None,
               stop: float | None, stats: SolverStats, meta: Mapping[str, object],
               failed: bool) -> SimulationResult:  # fmt: skip
        n_ref = cinfo.input("r").size
        est, err, xport = cinfo.input("dhat"), cinfo.output("e"), pinfo.inputs[0]
        names = {"states": xport.elements, "estimates": est.elements,
                 "inputs": pinfo.inputs[1].elements, "errors": err.elements, "virtual": (),
                 "reference": tuple(f"r_d{i}" for i in range(n_ref))}  # fmt: skip
        units = {"states": xport.units, "estimates": est.units, "inputs": pinfo.inputs[1].units,
                 "errors": err.units, "virtual": (),
                 "reference": tuple("m" if i == 0 else f"m/s^{i}" for i in range(n_ref))
                 }  # fmt: skip

        def block(key: str, width: int) -> np.ndarray:
            return np.array(self.rows[key], dtype=float).reshape(len(self.t), width)

        return SimulationResult(
            t=np.array(self.t, dtype=float), states=block("x", len(names["states"])),
            estimates=block("d", len(names["estimates"])),
            inputs=block("u", len(names["inputs"])), errors=block("e", len(names["errors"])),
            virtual=np.zeros((len(self.t), 0)), reference=block("r", n_ref), names=names,
            units=units, stop_reason=reason, stop_time=stop, stats=stats, meta=meta,
            failed=failed,
        )  # fmt: skip

"""The sampled loop: a rig's controller at its sample rate around the continuous plant.

Per controller sample ``k`` at ``t_k = k / control_rate``:

1. the sensors read the plant's true state (:class:`~nhm_sym.sim.sampled.sensors.SensorSpec`:
   seeded noise, then quantization) and the controller's input vector is formed: a
   measured element as read, an unmeasured velocity as the scenario's ``velocity``
   estimator makes it from the readings (:mod:`nhm_sym.sim.sampled.velocity`): by default the
   **backward difference** of its measured (noisy, quantized) position,
   ``(y_k - y_{k-1}) / Ts`` (0 at the first sample), or that difference filtered, or the
   emitted model-based observer on the measured positions and pressures;
2. the input vector goes through a :class:`~nhm_sym.sim.sampled.sensors.DelayLine` of ``delay``
   samples (the first sample fills it);
3. the emitted control law is evaluated once on it; its spool command is held over
   ``[t_k, t_{k+1})`` (zero-order hold) and its estimates are integrated per sample,
   ``dhat_{k+1} = dhat_k + Ts dhat'_k`` (forward Euler, what a rig's controller runs),
   then clipped to their projection bounds (the emitted controller's projection after the
   update: the projection's layer alone does not stop an Euler step);
4. the plant is integrated over the interval by one CasADi CVODES integrator, created
   once and called per sample, on the state scaled by the per-state absolute tolerances
   (as :mod:`nhm_sym.sim.continuous.cvodes`); or, with ``interval_integrator="ros2"``, by the
   fixed-step
   Rosenbrock method of :mod:`nhm_sym.sim.sampled.rosenbrock` (what the campaigns run compiled).

A valve plant's hard stop (:class:`nhm_sym.plant.ValveStop`): the right-hand side clamps
the spool's rates at the stop; the **impact rule** is applied here. When an interval
ends with a spool at its stop that started inside, the impact time is bisected, the
spool set onto the stop with zero rate there, and the rest of the interval integrated
from it. Every interval ends with the spool projected onto its closed stroke (the
clamp holds it only to the integrator's local error; :mod:`nhm_sym.sim.spool_stop`).
ROS2 projects after each of its steps instead and locates no impact.

A run stops and keeps its samples, as the continuous loop does, when a piston reaches
its end stop or a pressure leaves ``[0, ps]`` (located between two samples by linear
interpolation), when CVODES fails, or when the control law returns a non-finite value
(the sample is not applied: the estimates and the plant keep their last good values).
"""

from __future__ import annotations

import math
import time
from collections.abc import Mapping, Sequence
from typing import Any

import casadi as ca
import numpy as np

from ...errors import DesignError
from ...manifest import FunctionInfo, estimate_bound_indices, load_function
from ...signals import ReferenceSignal
from ..events import crossing
from ..prepared import PreparedRun
from ..result import ControllerSamples, SimulationResult, SolverStats
from ..scenario import Scenario, progress_bar
from ..spool_stop import STOP_REACHED_REL, project_spools, reached, spool_indices
from .interval import held_input_cvodes
from .rosenbrock import Ros2Plant
from .sensors import Channel, DelayLine, NoiseSource, SensorSpec
from .velocity import estimator

__all__ = [
    "IMPACT_BISECTIONS",
    "SAMPLED_MAX_STEPS",
    "STOP_REACHED_REL",
    "VELOCITY_OF",
    "SpoolStops",
    "collect_samples",
    "cvodes_options",
    "inputs_rule",
    "law_inputs_rule",
    "run_sampled",
    "sample_law",
    "sensors_for",
]

SAMPLED_MAX_STEPS = 5000
"""CVODES steps per sample interval: an interval of 1 ms takes a few; the cap only bounds a
call that is stuck (it then fails and the run stops)."""

IMPACT_BISECTIONS = 40
"""Halvings locating a spool's impact inside a sample interval: 1 ms / 2^40 < 1 fs."""

VELOCITY_OF: Mapping[str, str] = {"v": "x", "v1": "y1", "v2": "y2"}
"""Velocity state -> the position it is the rate of: what a velocity estimator reads."""


def sensors_for(names: Sequence[str], units: Sequence[str], roles: Sequence[str],
                scenario: Scenario) -> SensorSpec:  # fmt: skip
    """The scenario's sensors on a plant's states (by role; spools and bristles unmeasured)."""
    channels = []
    for n, u, role in zip(names, units, roles, strict=True):
        if role in ("position", "piston"):
            channels.append(Channel(n, u, scenario.position_noise, scenario.position_resolution))
        elif role == "pressure":
            channels.append(Channel(n, u, scenario.pressure_noise, scenario.pressure_resolution))
        elif role == "velocity":
            channels.append(Channel(n, u, measured=scenario.velocity_sensors))
        else:
            channels.append(Channel(n, u, measured=False))
    return SensorSpec(tuple(channels), scenario.seed)


def cvodes_options(rtol: float) -> dict[str, Any]:
    """The interval's CVODES options, the Python and the compiled loop's alike: per-state
    tolerances through the scaling (``abstol`` 1 on the scaled state). Not ``expand``: SX
    folds the Python loop's constant scaling differently from the compiled loop's
    symbolic one, and the two would no longer be the same run to the last bit."""
    return {"abstol": 1.0, "reltol": rtol, "max_num_steps": SAMPLED_MAX_STEPS,
            "show_eval_warnings": False, "disable_internal_warnings": True}  # fmt: skip


class _Plant:
    """CVODES over one sample interval with the command held: ``x(t+h) = F(x(t), u, pp, h)``."""

    def __init__(self, pinfo: FunctionInfo, mask: np.ndarray, scale: np.ndarray,
                 rtol: float) -> None:  # fmt: skip
        self._F = held_input_cvodes(pinfo, "nhm_sampled_plant", cvodes_options(rtol),
                                    period=None, scale=scale, mask=mask)  # fmt: skip
        self._scale = scale
        self.calls = 0

    def step(self, x: np.ndarray, u: np.ndarray, pp: np.ndarray, h: float) -> np.ndarray:
        # the integrator's stats are not read per call: fetching them costs a third of a call
        self.calls += 1
        res = self._F(x0=x / self._scale, p=np.concatenate([u, pp, [h]]))
        out: np.ndarray = np.asarray(res["xf"]).ravel() * self._scale
        return out


class SpoolStops:
    """The spools' hard stops of a valve plant: the impact rule and the projection."""

    def __init__(self, names: Sequence[str], roles: Sequence[str], limit: float) -> None:
        self.spools = spool_indices(names, roles)
        self.pos = [i for i, _ in self.spools]
        self.limit = limit

    def reached(self, x: np.ndarray) -> bool:
        return reached(x, self.spools, self.limit)

    def project(self, x: np.ndarray) -> np.ndarray:
        """Spools onto the closed stroke; one on its stop moving outward stops (no rebound)."""
        return project_spools(x, self.spools, self.limit)

    def interval(self, plant: _Plant | Ros2Plant, x: np.ndarray, u: np.ndarray, pp: np.ndarray,
                 h: float) -> np.ndarray:  # fmt: skip
        """``x`` after ``h`` s with the impact rule: each impact located, then restarted."""
        for _ in range(len(self.pos) + 1):
            xe = plant.step(x, u, pp, h)
            if not self.pos or self.reached(x) or not self.reached(xe):
                return self.project(xe)
            lo, hi = 0.0, h  # inside at lo, on the stop at hi
            for _ in range(IMPACT_BISECTIONS):
                mid = 0.5 * (lo + hi)
                if self.reached(plant.step(x, u, pp, mid)):
                    hi = mid
                else:
                    lo = mid
            x, h = self.project(plant.step(x, u, pp, hi)), h - hi
            if h <= 0:
                return x
        return self.project(plant.step(x, u, pp, h))


def _approach(plant: _Plant | Ros2Plant, x: np.ndarray, u: np.ndarray, pp: np.ndarray,
              h: float) -> tuple[float, np.ndarray]:  # fmt: skip
    """The longest step (bisected :data:`IMPACT_BISECTIONS` times) CVODES can take, its state."""
    lo, hi, xe = 0.0, h, x
    for _ in range(IMPACT_BISECTIONS):
        mid = 0.5 * (lo + hi)
        try:
            xm = plant.step(x, u, pp, mid)
        except RuntimeError:
            hi = mid
            continue
        lo, xe = mid, xm
    return lo, xe


def sample_law(cinfo: FunctionInfo, vinfo: FunctionInfo | None, reference: ReferenceSignal,
                pv: np.ndarray) -> ca.Function:  # fmt: skip
    """``(t, xm, dhat, pc) -> (u, dhat', e, xd, r)``: one sample of the control law."""
    fc = load_function(cinfo.name)
    t = ca.MX.sym("t")
    xm = ca.MX.sym("xm", cinfo.inputs[0].size)
    dhat = ca.MX.sym("dhat", cinfo.input("dhat").size)
    pc = ca.MX.sym("pc", cinfo.params.size)
    r = reference.casadi(t, cinfo.input("r").size - 1)
    u, dd, e = fc(xm, r, dhat, pc)
    xd = load_function(vinfo.name)(xm, r, dhat, ca.DM(pv)) if vinfo else ca.MX(0, 1)
    return ca.Function("nhm_sampled_ctrl", [t, xm, dhat, pc], [u, dd, e, xd, r]).expand()


def inputs_rule(inputs: Sequence[str], measured: Sequence[str],
                law: str) -> list[tuple[str, str]]:  # fmt: skip
    """Per law input: ``("read", name)`` or ``("diff", its position)``; a DesignError for an
    input the sensors do not give and no position differences."""
    out = []
    for n in inputs:
        if n in measured:
            out.append(("read", n))
        elif n in VELOCITY_OF and VELOCITY_OF[n] in measured:
            out.append(("diff", VELOCITY_OF[n]))
        else:
            raise DesignError(
                f"controller {law} needs {n!r}, which this scenario does not measure "
                f"(measured: {list(measured)}) and cannot difference"
            )
    return out


def law_inputs_rule(cinfo: FunctionInfo, sensors: SensorSpec) -> list[tuple[str, str]]:
    """:func:`inputs_rule` of a law's state port under ``sensors``."""
    return inputs_rule(cinfo.inputs[0].elements, sensors.measured, cinfo.name)


def run_sampled(prepared: PreparedRun,
                note: Mapping[str, object] | None = None) -> SimulationResult:  # fmt: skip
    """Backend ``sampled-python``: the sampled loop of the module docstring over
    ``scenario.t_end``; ``note`` is added to the result's ``meta``.

    ``prepared.mask``: 1 per integrated plant state and estimate (the estimates' entries
    freeze the adaptation); ``prepared.atol``: per plant state and estimate, the plant's
    scale in CVODES.
    """
    p = prepared
    pinfo, cinfo, vinfo, reference = p.pinfo, p.cinfo, p.vinfo, p.reference
    assert cinfo is not None
    pv, pp, pc, x0, d0, mask, atol = p.pv, p.pp, p.pc, p.x0, p.dhat0, p.mask, p.atol
    events, scenario, params = list(p.events), p.scenario, p.actual
    meta = {**p.meta, **(note or {})}
    started = time.perf_counter()
    assert scenario.control_rate is not None
    Ts = 1.0 / scenario.control_rate
    n_samples = int(math.floor(scenario.t_end * scenario.control_rate + 1e-9))
    xport = pinfo.inputs[0]
    n = xport.size
    ros2 = scenario.interval_integrator == "ros2"
    plant: _Plant | Ros2Plant = (Ros2Plant(pinfo, mask[:n], atol[:n], scenario.fixed_step) if ros2
                                 else _Plant(pinfo, mask[:n], atol[:n], scenario.rtol))  # fmt: skip
    stops = SpoolStops(xport.elements, xport.roles, params.xv_max)
    ctrl = sample_law(cinfo, vinfo, reference, pv)
    sensors = sensors_for(xport.elements, xport.units, xport.roles, scenario)
    rule = law_inputs_rule(cinfo, sensors)
    velocity = estimator(scenario.velocity, pinfo, [n for how, n in rule if how == "diff"], Ts,
                         scenario.velocity_bandwidth, params)  # fmt: skip
    noise = NoiseSource(sensors)
    dmask = mask[n:]
    bound = estimate_bound_indices(cinfo)
    limits = None if bound is None else list(bound)
    rows: dict[str, list[np.ndarray]] = {k: [] for k in ("x", "d", "u", "e", "xd", "r", "m", "f")}
    ts: list[float] = []
    x, dhat = stops.project(x0), d0.copy()
    delay: DelayLine | None = None
    reason: str | None = None
    stop: float | None = None
    failed = False  # a non-finite value or a solver failure, not a physical stop
    bar = progress_bar(scenario.t_end, scenario.progress)
    try:
        for k in range(n_samples + 1):
            t = k * Ts
            if ts:
                hit = crossing(events, ts[-1], rows["x"][-1], t, x)
                if hit is not None:
                    te, xe, what, failed = hit
                    ts.append(te)
                    for key in ("d", "u", "e", "xd", "r", "m", "f"):
                        rows[key].append(rows[key][-1])
                    rows["x"].append(xe)
                    stop, reason = te, f"{what} at t = {te:.4f} s"
                    break
            reading = dict(zip(sensors.measured, sensors.measure(x, noise), strict=True))
            vel = velocity.step(reading)
            xm = np.array([reading[name] if how == "read" else vel[name] for how, name in rule])
            delay = DelayLine(scenario.delay_samples, xm) if delay is None else delay
            fed = delay.push(xm)
            u, dd, e, xd, r = (np.asarray(v, dtype=float).ravel() for v in ctrl(t, fed, dhat, pc))
            if scenario.spool_limit is not None:  # the command's stroke, as the continuous loop
                u = np.clip(u, -scenario.spool_limit, scenario.spool_limit)
            ts.append(t)
            for key, v in (("x", x), ("d", dhat), ("u", u), ("e", e), ("xd", xd), ("r", r),
                           ("m", xm), ("f", fed)):  # fmt: skip
                rows[key].append(v)
            if not (np.all(np.isfinite(u)) and np.all(np.isfinite(dd))):
                stop, reason = t, f"control law returned a non-finite value at t = {t:.4f} s"
                failed = True
                break
            if k == n_samples:
                break
            try:  # ROS2 projects the spools itself, after each of its steps
                x = plant.step(x, u, pp, Ts) if ros2 else stops.interval(plant, x, u, pp, Ts)
            except RuntimeError as err:
                # as close to the failure as CVODES gets: an event just before it is found
                h, xe = _approach(plant, x, u, pp, Ts)
                hit = crossing(events, t, x, t + h, xe) if h > 0 else None
                if hit is not None:
                    te, xh, what, failed = hit
                    stop, reason = te, f"{what} at t = {te:.4f} s"
                    ts.append(te)
                    for key in ("d", "u", "e", "xd", "r", "m", "f"):
                        rows[key].append(rows[key][-1])
                    rows["x"].append(xh)
                else:
                    stop = t + h
                    reason = (f"cvodes failed after t = {t + h:.6f} s: "
                              f"{str(err).strip().splitlines()[-1]}")  # fmt: skip
                    failed = True
                break
            if not np.all(np.isfinite(x)):
                stop, reason = t + Ts, f"non-finite plant state at t = {t + Ts:.4f} s"
                failed = True
                break
            dhat = dhat + Ts * dmask * dd
            if limits is not None:  # projection after the update, as the emitted controller
                dhat = np.clip(dhat, -pc[limits], pc[limits])
            bar.update(t + Ts - bar.n)
    finally:
        bar.close()
    wall = time.perf_counter() - started
    # integrator calls in the place of RHS evaluations: CVODES's own counts are not fetched
    stats = SolverStats(plant.calls, 0, 0, wall)
    return collect_samples(pinfo, cinfo, vinfo, ts, rows, reason, stop, stats, meta, failed)


def collect_samples(
    pinfo: FunctionInfo, cinfo: FunctionInfo, vinfo: FunctionInfo | None, ts: list[float],
    rows: dict[str, list[np.ndarray]], reason: str | None, stop: float | None,
    stats: SolverStats, meta: Mapping[str, object], failed: bool,
) -> SimulationResult:  # fmt: skip
    """The :class:`SimulationResult` of a sampled run's rows (a list a signal, a row a
    sample), with what the controller saw (:class:`ControllerSamples`)."""
    xport = pinfo.inputs[0]
    est = cinfo.input("dhat")
    n_ref = cinfo.input("r").size
    err = cinfo.output("e")
    names = {
        "states": xport.elements, "estimates": est.elements,
        "inputs": pinfo.inputs[1].elements, "errors": err.elements,
        "virtual": vinfo.output("xd").elements if vinfo else (),
        "reference": tuple(f"r_d{i}" for i in range(n_ref)),
    }  # fmt: skip
    units = {
        "states": xport.units, "estimates": est.units, "inputs": pinfo.inputs[1].units,
        "errors": err.units, "virtual": vinfo.output("xd").units if vinfo else (),
        "reference": tuple("m" if i == 0 else f"m/s^{i}" for i in range(n_ref)),
    }  # fmt: skip

    def block(key: str, width: int) -> np.ndarray:
        return np.array(rows[key], dtype=float).reshape(len(ts), width)

    inputs = cinfo.inputs[0].elements
    return SimulationResult(
        t=np.array(ts, dtype=float),
        states=block("x", len(names["states"])),
        estimates=block("d", len(names["estimates"])),
        inputs=block("u", len(names["inputs"])),
        errors=block("e", len(names["errors"])),
        virtual=block("xd", len(names["virtual"])),
        reference=block("r", n_ref),
        names=names,
        units=units,
        stop_reason=reason,
        stop_time=stop,
        stats=stats,
        meta=dict(meta),
        failed=failed,
        samples=ControllerSamples(inputs, block("m", len(inputs)), block("f", len(inputs))),
    )

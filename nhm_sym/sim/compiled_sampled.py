"""The sampled (rig) loop as one compiled CasADi call: what :mod:`nhm_sym.sim.sampled` does
per sample, without Python between the samples.

One sample of the rig's loop is a function of what the loop carries (plant state,
estimates, the last reading, the delay line) and of what it is given (the sample's time,
its pre-drawn sensor noise, whether it is the first): sensors (noise, then quantization
by ``step * rint(value / step)``, ties to even as numpy), the backward difference of an
unmeasured velocity, the delay line, the control law once, the command's stroke, the
plant over the interval by CVODES with the command held, the estimates by forward Euler.
That sample is chained over the run by ``Function.mapaccum``; the plant's integrator and
the sample's arithmetic are compiled by CasADi's JIT (the system compiler, ``-O2``, no
``-ffast-math``) and cached on disk as :mod:`nhm_sym.sim.compiled` caches its loops. The
noise is drawn beforehand by the same seeded :class:`~nhm_sym.sim.sensors.NoiseSource`
(a channel's stream is the same drawn at once or one value per sample).

Each operation is the Python loop's, in its order, so a run is that loop's run up to the
last bits (the same CVODES with the same right-hand side and Jacobian expressions,
compiled instead of interpreted). That is the only way to reproduce it sample for sample:
with noise, quantization and a limit cycle the rig loop is sensitive, and CVODES at
another tolerance already moves its samples by the size of the signals within a fraction
of a second. The cost is CVODES restarted at every sample, as in the Python loop; what is
saved is Python between the samples.

With ``interval="ros2"`` the plant's interval is the fixed-step Rosenbrock method of
:mod:`nhm_sym.sim.rosenbrock` (the Python loop runs the same update in numpy): no
restart, no step-size search, an order of magnitude cheaper, and what the campaigns run.
It agrees with the CVODES loop in its metrics, not per sample (the tests state how far).
What the Python loop decides per sample is decided here on the returned
trajectory:

- a piston at its end stop or a pressure out of ``[0, ps]`` between two samples: the run
  is cut there exactly as the Python loop cuts it (event located by the same linear
  interpolation, the last sample's signals kept);
- anything else the Python loop treats specially (a spool reaching its hard stop, whose
  impact rule restarts the interval; a non-finite law output or plant state; CVODES
  failing in an interval) before that: the run is redone by
  :func:`~nhm_sym.sim.sampled.run_sampled`, whose result is returned (``meta["backend"]``
  says which ran).
"""

from __future__ import annotations

import contextlib
import io
import sys
import time
from collections.abc import Mapping, Sequence
from dataclasses import replace
from typing import Any

import casadi as ca
import numpy as np

from .. import checked
from ..errors import ParameterError
from ..params import Parameters
from ..signals import ReferenceSignal
from .api import (
    PAPER_STEP,
    _check_carries,
    _check_options,
    _resolve_plant,
    _rig_meta,
    _with_valve,
    changed_params,
    versions,
)
from .arguments import real
from .cvodes import _crossing
from .events import (
    END_STOP_CLEARANCE,
    PRESSURE_MARGIN,
    Event,
    absolute_tolerances,
    check_inside,
    stop_events,
)
from .functions import FunctionInfo, designs, function_info, param_vector
from .result import SimulationResult, SolverStats
from .ruled import ruled_gains
from .sampled import SampledRun, _collect, _Stops, run_sampled, sensors_for
from .sampled_function import CompiledSampled, compiled_sampled
from .scenario import SCENARIOS, Scenario
from .sensors import NoiseSource
from .spool_stop import STOP_REACHED_REL
from .start import check_compatible, initial

__all__ = [
    "CompiledSampled",
    "compiled_sampled",
    "prepare",
    "run_compiled_sampled",
    "simulate",
    "simulate_sampled",
]


def _candidates(pinfo: FunctionInfo, params: Parameters, X: np.ndarray) -> np.ndarray:
    """Samples where a stop event may fire (its bounds, vectorized); :func:`_crossing` decides."""
    port = pinfo.inputs[0]
    limits = dict(port.limits)
    hit: np.ndarray = ~np.all(np.isfinite(X), axis=1)
    for i, (n, role) in enumerate(zip(port.elements, port.roles, strict=True)):
        if role == "piston":
            hit |= np.abs(X[:, i]) >= params.value(limits[n]) - END_STOP_CLEARANCE
        elif role == "pressure":
            hit |= (X[:, i] <= PRESSURE_MARGIN) | (X[:, i] >= params.ps - PRESSURE_MARGIN)
    return np.nonzero(hit)[0]


Hit = tuple[float, np.ndarray, str, bool]


def _first_event(events: list[Event], pinfo: FunctionInfo, params: Parameters, t: np.ndarray,
                 X: np.ndarray) -> tuple[int, Hit] | None:  # fmt: skip
    for k in _candidates(pinfo, params, X):
        if k > 0:
            hit = _crossing(events, t[k - 1], X[k - 1], t[k], X[k])
            if hit is not None:
                return int(k), hit
    return None


def _special(stops: _Stops, X: np.ndarray, u: np.ndarray, dd: np.ndarray,
             impacts: bool) -> tuple[int, str] | None:  # fmt: skip
    """The first sample the Python loop treats otherwise than this one (see the module), and
    what: ``j`` for a spool at its stop (if the interval locates ``impacts``: CVODES's, not
    ROS2's) or a non-finite state at sample ``j``, ``j + 1`` for a non-finite law output at
    ``j`` (that sample is still recorded, an event at it wins)."""
    reach = stops.limit * (1 - STOP_REACHED_REL)
    found: list[tuple[int, str]] = []
    spool = np.nonzero(np.any(np.abs(X[:, stops.pos]) >= reach, axis=1))[0]
    if impacts and spool.size:
        found.append((int(spool[0]), f"a spool at its stop at sample {int(spool[0])}"))
    state = np.nonzero(~np.all(np.isfinite(X), axis=1))[0]
    if state.size:
        found.append((int(state[0]), f"a non-finite plant state at sample {int(state[0])}"))
    law = np.nonzero(~(np.all(np.isfinite(u), axis=1) & np.all(np.isfinite(dd), axis=1)))[0]
    if law.size:
        found.append((int(law[0]) + 1, f"a non-finite law output at sample {int(law[0])}"))
    return min(found) if found else None


def run_compiled_sampled(
    pinfo: FunctionInfo, cinfo: FunctionInfo, vinfo: FunctionInfo | None,
    reference: ReferenceSignal, pv: np.ndarray, pp: np.ndarray, pc: np.ndarray,
    x0: np.ndarray, d0: np.ndarray, mask: np.ndarray, events: list[Event], atol: np.ndarray,
    scenario: Scenario, params: Parameters, meta: Mapping[str, object],
) -> SampledRun:  # fmt: skip
    """:func:`~nhm_sym.sim.sampled.run_sampled`, its arguments, compiled (see the module)."""
    started = time.perf_counter()
    cl = compiled_sampled(pinfo, cinfo, vinfo, reference, tuple(float(v) for v in pv),
                          _shape(scenario))  # fmt: skip
    xport = pinfo.inputs[0]
    n, nd, N = xport.size, len(d0), cl.n_samples
    stops = _Stops(xport.elements, xport.roles, params.xv_max)
    sensors = sensors_for(xport.elements, xport.units, xport.roles, scenario)
    noise = NoiseSource(sensors)
    W = np.array([noise.draw(name, N + 1) for name in sensors.measured]).reshape(-1, N + 1)
    assert scenario.control_rate is not None
    Ts = 1.0 / scenario.control_rate
    T = np.arange(N + 1) * Ts
    x = stops.project(x0)
    carry0 = np.concatenate([x, d0, np.zeros(len(cl.measured) + cl.delay * cinfo.inputs[0].size)])
    first = np.zeros(N)
    first[0] = 1.0

    def fallback(why: str) -> SampledRun:  # the Python loop's run; meta says why it ran
        out = {**meta, "backend": "casadi", "compiled_fallback": why}
        return run_sampled(pinfo, cinfo, vinfo, reference, pv, pp, pc, x0, d0, mask, events,
                           atol, scenario, params, out)  # fmt: skip

    said = io.StringIO()  # CasADi dumps a failing call's inputs here; kept only on success
    args = [carry0, T[:N], W[:, :N], first, pp, pc, atol[:n], mask, T[N], W[:, N]]
    with contextlib.redirect_stderr(said):
        outputs = _evaluate(cl.run, args)
    if outputs is None:  # CVODES failed in some interval: the Python loop says where and why
        return fallback("cvodes failed")
    sys.stderr.write(said.getvalue())
    R = np.vstack([outputs[1], outputs[2]])
    widths = [n, nd, cinfo.output("u").size, cinfo.output("e").size,
              vinfo.output("xd").size if vinfo else 0, cinfo.input("r").size,
              cinfo.inputs[0].size, cinfo.inputs[0].size, nd]  # fmt: skip
    X, D, U, E, XD, Rr, M, F, DD = np.split(R, np.cumsum(widths)[:-1], axis=1)
    found = _first_event(events, pinfo, params, T, X)
    special = _special(stops, X, U, DD, scenario.interval == "cvodes")
    if special is not None and (found is None or special[0] <= found[0]):
        return fallback(special[1])
    if scenario.spool_limit is not None:
        U = np.clip(U, -scenario.spool_limit, scenario.spool_limit)
    ts, reason, stop = list(T), None, None
    blocks = {"x": X, "d": D, "u": U, "e": E, "xd": XD, "r": Rr, "m": M, "f": F}
    if found is not None:  # cut as the Python loop cuts: the last sample's signals kept
        k, (te, xe, what, failed) = found
        ts = [*T[:k], te]
        blocks = {key: np.vstack([b[:k], b[k - 1 : k]]) for key, b in blocks.items()}
        blocks["x"][-1] = xe
        reason, stop = f"{what} at t = {te:.4f} s", te
    rows = {key: list(b) for key, b in blocks.items()}
    stats = SolverStats(len(ts) - 1, 0, 0, time.perf_counter() - started)
    out = {**meta, "backend": "compiled", "compiled": cl.key}
    return _collect(pinfo, cinfo, vinfo, ts, rows, reason, stop, stats, out,
                    found is not None and found[1][3])  # fmt: skip


def _evaluate(f: ca.Function, args: list[np.ndarray]) -> list[np.ndarray] | None:
    """``f``'s outputs on ``args`` through CasADi's buffer interface (no copies to and from
    DM: on a 3000-sample run those cost a sixth of the run), None if ``f`` failed.

    An input or output of ``size1 x size2`` is a C-order numpy array of shape
    ``(size2, size1)``: CasADi's column-major layout (a row a sample).
    """
    buf: Any  # casadi's stub wants a byte size the binding does not take
    buf, trigger = f.buffer()
    keep = []
    for i, a in enumerate(args):
        arr = np.ascontiguousarray(np.asarray(a, dtype=float).T)
        assert arr.size == f.nnz_in(i) and f.sparsity_in(i).is_dense()
        keep.append(arr)
        buf.set_arg(i, arr.data)
    out = []
    for k in range(f.n_out()):
        assert f.sparsity_out(k).is_dense()
        res = np.zeros((f.size2_out(k), f.size1_out(k)))
        out.append(res)
        buf.set_res(k, res.data)
    try:
        trigger()
    except RuntimeError:
        return None
    return out if buf.ret() == 0 else None


def _shape(scenario: Scenario) -> Scenario:
    """What of ``scenario`` shapes the compiled function: not the noise (it is an input),
    the seed, the valve's bandwidth (a plant parameter) or the progress bar."""
    return replace(scenario, seed=0, progress=False, position_noise=0.0, pressure_noise=0.0,
                   valve_bandwidth=None, valve_damping=None)  # fmt: skip


def _functions(plant: str, design: str, scenario: Scenario) -> tuple[FunctionInfo, ...]:
    """The plant's, the law's and (or None) the virtual law's function info."""
    if not isinstance(scenario, Scenario) or not scenario.sampled:
        raise ParameterError("the compiled sampled loop needs a Scenario with control_rate")
    plant_fn = _resolve_plant(plant, scenario.valve)
    if design not in designs():
        raise ParameterError(f"unknown design {design!r}; known: {list(designs())}")
    info = designs()[design]
    _check_carries(design, plant_fn, info.plants)
    pinfo, cinfo = function_info(plant_fn), function_info(info.controller)
    check_compatible(design, cinfo, pinfo)
    return pinfo, cinfo, *((function_info(info.virtual),) if info.virtual else ())


def prepare(plant: str, design: str, reference: ReferenceSignal = PAPER_STEP,
            scenario: Scenario = SCENARIOS["rig"], params: Parameters | None = None,
            ) -> CompiledSampled:  # fmt: skip
    """Compile (or load from the cache) the loop :func:`simulate_sampled` of these runs."""
    pinfo, cinfo, *virtual = _functions(plant, design, scenario)
    vinfo = virtual[0] if virtual else None
    nominal = _with_valve(params or Parameters(), scenario)
    gains = ruled_gains(designs()[design], scenario, nominal, None)
    pv = param_vector(vinfo, nominal, gains) if vinfo is not None else np.zeros(0)
    return compiled_sampled(pinfo, cinfo, vinfo, reference, tuple(float(v) for v in pv),
                            _shape(scenario))  # fmt: skip


def simulate_sampled(
    plant: str = "reduced_lugre",
    design: str = "paper_reduced",
    reference: ReferenceSignal = PAPER_STEP,
    scenario: Scenario = SCENARIOS["rig"],
    *,
    leakage: float = 0.0,
    friction: float = 0.0,
    adaptive: bool = True,
    params: Parameters | None = None,
    actual: Parameters | None = None,
    gains: Mapping[str, float] | None = None,
    x0: Sequence[float] | None = None,
    label: str = "",
) -> SampledRun:
    """:func:`nhm_sym.sim.simulate_sampled` of ``design`` on ``plant``, compiled.

    ``params``: the controller's nominal parameters (default Table II, the scenario's
    valve bandwidth and damping where it sets them); ``actual``: the plant's (default
    ``params.perturbed(friction, leakage)``; if given, ``friction`` and ``leakage`` must be
    0). ``gains``: design constants by name; the rest are the emitted defaults, or, for a
    design with a gain rule, the rule's for ``scenario`` (:mod:`.ruled`), as
    :func:`nhm_sym.sim.simulate` does.

    Raises
    ------
    ParameterError, ShapeError, DomainError, DesignError
        On invalid arguments, before anything is integrated.
    """
    _check_options(design, scenario, reference)
    pinfo, cinfo, *virtual = _functions(plant, design, scenario)
    vinfo = virtual[0] if virtual else None
    leakage = real("leakage", leakage, -1.0)
    friction = real("friction", friction, -1.0)
    nominal = _with_valve(params or Parameters(), scenario)
    if actual is not None and (leakage or friction):
        raise ParameterError("give friction and leakage inside `actual`, not both")
    if actual is not None and not isinstance(actual, Parameters):
        raise ParameterError(f"actual must be a Parameters object, got {actual!r}")
    actual = actual or nominal.perturbed(friction=friction, leakage=leakage)
    info = designs()[design]
    pp = param_vector(pinfo, actual)
    checked.check_params(pinfo.name, pinfo.params.elements, pp,
                         rules=checked.manifest_rules(pinfo.name))  # fmt: skip
    gains = ruled_gains(info, scenario, nominal, gains)
    pv = param_vector(vinfo, nominal, gains) if vinfo is not None else np.zeros(0)
    x_init, pc, d_init = initial(pinfo, cinfo, actual, nominal, reference.start, x0, None,
                                 None, gains, info.bounds, info.preload)  # fmt: skip
    checked.check_params(cinfo.name, cinfo.params.elements, pc,
                         rules=checked.manifest_rules(cinfo.name))  # fmt: skip
    port, est = pinfo.inputs[0], cinfo.input("dhat")
    names, units = port.elements + est.elements, port.units + est.units
    mask = np.ones(len(names))
    if not adaptive:
        mask[port.size :] = 0.0
    events = stop_events(port.elements, port.roles, dict(port.limits), actual, names)
    check_inside(events, x_init)
    X0 = np.concatenate([x_init, d_init])
    atol = absolute_tolerances(names, units, port.roles, X0, scenario.rtol)
    meta = {
        "plant": pinfo.name, "design": design, "reference": repr(reference),
        "t_end": scenario.t_end, "leakage": leakage, "friction": friction, "adaptive": adaptive,
        "method": f"sampled {scenario.interval}", "rtol": scenario.rtol, "jacobian": True,
        "spool_limit": scenario.spool_limit, "frozen": [], "label": label,
        "params": changed_params(nominal), "x0": [float(v) for v in x_init],
        "dhat0": [float(v) for v in d_init], "versions": versions(), **_rig_meta(scenario),
    }  # fmt: skip
    return run_compiled_sampled(pinfo, cinfo, vinfo, reference, pv, pp, pc, x_init, d_init,
                                mask, events, atol, scenario, actual, meta)  # fmt: skip


def simulate(*args: Any, **options: Any) -> SimulationResult:
    """:func:`simulate_sampled`'s :class:`SimulationResult` (its arguments)."""
    return simulate_sampled(*args, **options).result

"""The sampled (rig) loop as one compiled CasADi call: what :mod:`nhm_sym.sim.sampled.loop` does
per sample, without Python between the samples.

One sample of the rig's loop is a function of what the loop carries (plant state,
estimates, the last reading, the delay line) and of what it is given (the sample's time,
its pre-drawn sensor noise, whether it is the first): sensors (noise, then quantization
by ``step * rint(value / step)``, ties to even as numpy), the backward difference of an
unmeasured velocity, the delay line, the control law once, the command's stroke, the
plant over the interval by CVODES with the command held, the estimates by forward Euler.
That sample is chained over the run by ``Function.mapaccum``; the plant's integrator and
the sample's arithmetic are compiled by CasADi's JIT (the system compiler, ``-O2``, no
``-ffast-math``) and cached on disk as :mod:`nhm_sym.sim.compiled.cache` keeps them. The
noise is drawn beforehand by the same seeded :class:`~nhm_sym.sim.sampled.sensors.NoiseSource`
(a channel's stream is the same drawn at once or one value per sample).

Each operation is the Python loop's, in its order, so a run is that loop's run up to the
last bits (the same CVODES with the same right-hand side and Jacobian expressions,
compiled instead of interpreted). That is the only way to reproduce it sample for sample:
with noise, quantization and a limit cycle the rig loop is sensitive, and CVODES at
another tolerance already moves its samples by the size of the signals within a fraction
of a second. The cost is CVODES restarted at every sample, as in the Python loop; what is
saved is Python between the samples.

With ``interval_integrator="ros2"`` the plant's interval is the fixed-step Rosenbrock method of
:mod:`nhm_sym.sim.sampled.rosenbrock` (the Python loop runs the same update in numpy): no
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
  :func:`~nhm_sym.sim.sampled.loop.run_sampled`, whose result is returned (``meta["backend"]``
  says which ran).
"""

from __future__ import annotations

import contextlib
import io
import sys
import time
from dataclasses import replace
from typing import Any

import casadi as ca
import numpy as np

from ...manifest import FunctionInfo
from ...params import Parameters
from ..events import END_STOP_CLEARANCE, PRESSURE_MARGIN, Event, crossing
from ..prepared import PreparedRun
from ..result import SimulationResult, SolverStats
from ..sampled.loop import SpoolStops, collect_samples, run_sampled, sensors_for
from ..sampled.sensors import NoiseSource
from ..scenario import Scenario
from ..spool_stop import STOP_REACHED_REL
from .sampled_function import CompiledSampled, compiled_sampled

__all__ = ["CompiledSampled", "compile_sampled", "compiled_sampled", "run_compiled_sampled"]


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
            hit = crossing(events, t[k - 1], X[k - 1], t[k], X[k])
            if hit is not None:
                return int(k), hit
    return None


def _special(stops: SpoolStops, X: np.ndarray, u: np.ndarray, dd: np.ndarray,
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


def run_compiled_sampled(prepared: PreparedRun) -> SimulationResult:
    """Backend ``sampled-compiled``: :func:`~nhm_sym.sim.sampled.loop.run_sampled` of
    ``prepared``, compiled (see the module)."""
    p = prepared
    pinfo, cinfo, vinfo, reference = p.pinfo, p.cinfo, p.vinfo, p.reference
    assert cinfo is not None
    pv, pp, pc, x0, d0, mask, atol = p.pv, p.pp, p.pc, p.x0, p.dhat0, p.mask, p.atol
    events, scenario, params = list(p.events), p.scenario, p.actual
    meta = p.meta
    started = time.perf_counter()
    cl = compiled_sampled(pinfo, cinfo, vinfo, reference, tuple(float(v) for v in pv),
                          _shape(scenario))  # fmt: skip
    xport = pinfo.inputs[0]
    n, nd, N = xport.size, len(d0), cl.n_samples
    stops = SpoolStops(xport.elements, xport.roles, params.xv_max)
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

    def fallback(why: str) -> SimulationResult:  # the Python loop's run; meta says why it ran
        return run_sampled(prepared, {"backend": "casadi", "compiled_fallback": why})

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
    special = _special(stops, X, U, DD, scenario.interval_integrator == "cvodes")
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
    return collect_samples(pinfo, cinfo, vinfo, ts, rows, reason, stop, stats, out,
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


def compile_sampled(prepared: PreparedRun) -> CompiledSampled:
    """Compile (or load from the cache) the loop :func:`run_compiled_sampled` runs for
    ``prepared`` (and every run that differs from it only in the plant's parameters, the
    start, the noise seed or the valve's bandwidth): a campaign's warm-up."""
    p = prepared
    assert p.cinfo is not None
    return compiled_sampled(p.pinfo, p.cinfo, p.vinfo, p.reference,
                            tuple(float(v) for v in p.pv), _shape(p.scenario))  # fmt: skip

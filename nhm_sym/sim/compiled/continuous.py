"""The closed loop in compiled code: an integrator over C generated from the assembled loop.

The backend ``continuous-compiled`` of :func:`nhm_sym.sim.simulate`
(:func:`run_compiled_continuous`) runs what ``continuous-python`` runs, from the same
:class:`~nhm_sym.sim.prepared.PreparedRun` to the same result, but the closed loop
(reference, law, valve stroke, plant) and its Jacobian are C, integrated by one of
:data:`INTEGRATORS`:

- ``"bdf2"`` (the default): the variable-step BDF2 of :mod:`nhm_sym.sim.compiled.bdf2`, C that
  calls the loop's CasADi generated C directly, built once with the system compiler;
- ``"cvodes"``: CasADi's CVODES over the same C, compiled once with ``-O2`` (CasADi's
  ``shell`` JIT) and serialized with the binary embedded.

Both are kept under names made of a hash of everything that shapes them
(:func:`~.cache.cache_dir`). Later runs, in this process or any other on the machine (the
campaign's workers), load them in milliseconds.

One call integrates the whole output grid; the stop events are then checked on the
samples and located between the two that bracket the first crossing, as
:func:`nhm_sym.sim.continuous.cvodes.integrate_cvodes` does. A run the integrator cannot finish (a
state past a bound where the model has no meaning) is redone by that chunked
integrator, which finds where it failed.

What shapes a compiled loop is fixed per :class:`CompiledLoop` (plant, design,
reference, scenario, the controller's nominal parameters and gains); what a run varies
(the plant's parameters, the start) are the integrator's parameters.
"""

from __future__ import annotations

import hashlib
import json
import time
from dataclasses import dataclass, replace
from functools import lru_cache
from typing import Any

import casadi as ca
import numpy as np

from ...errors import ParameterError
from ...manifest import FunctionInfo, designs, function_info, param_vector
from ...params import Parameters
from ...signals import ReferenceSignal
from ..continuous.assembly import Evaluator, Loop, assemble
from ..continuous.cvodes import integrate_cvodes
from ..events import (
    END_STOP_CLEARANCE,
    PRESSURE_MARGIN,
    Event,
    crossing,
)
from ..prepared import PAPER_STEP, PreparedRun
from ..result import Run, SimulationResult, SolverStats
from ..scenario import SCENARIOS, Scenario, output_grid
from ..start import check_compatible
from .bdf2 import Bdf2, build
from .cache import cache_dir, cached, jit_options

__all__ = [
    "COMPILED_MAX_STEPS",
    "DEFAULT_INTEGRATOR",
    "INTEGRATORS",
    "CompiledLoop",
    "compile_continuous",
    "compiled_loop",
    "run_compiled_continuous",
]

COMPILED_MAX_STEPS = 1_000_000
"""Integrator steps per run: far above what a 3 s run of the complete system takes (the
benchmark records it); the cap only bounds a run that is stuck, which then falls back to
the chunked integrator."""

INTEGRATORS = ("bdf2", "cvodes")
"""The compiled loop's integrators (see the module)."""

DEFAULT_INTEGRATOR = "bdf2"
"""What :func:`simulate` and the ideal campaigns use: BDF2, several times cheaper than
CVODES on the complete system's loop (BENCHMARKS.md)."""


@dataclass(frozen=True)
class CompiledLoop:
    """A closed loop compiled for one plant, design, reference and scenario.

    ``integrator``: over the grid from ``x0 / scale`` with ``[scale, pp, pc, mask]``, CVODES
    (a ``casadi.Function``) or :class:`~nhm_sym.sim.compiled.bdf2.Bdf2`; ``method``: its name in
    :data:`INTEGRATORS`; ``loop``: the assembled loop, its ``outputs`` compiled too;
    ``grid``: output times.
    """

    plant: FunctionInfo
    controller: FunctionInfo | None
    design: str | None
    loop: Loop
    integrator: ca.Function | Bdf2
    method: str
    outputs: _Outputs
    grid: np.ndarray
    key: str


@lru_cache(maxsize=16)
def compiled_loop(
    plant: str,
    design: str,
    reference: ReferenceSignal = PAPER_STEP,
    scenario: Scenario = SCENARIOS["ideal"],
    nominal: Parameters | None = None,
    gains: tuple[tuple[str, float], ...] = (),
    integrator: str = DEFAULT_INTEGRATOR,
) -> CompiledLoop:
    """The compiled loop of the emitted ``plant`` under ``design`` (compiled once per
    machine, cached).

    ``nominal``: the controller's parameters (its virtual control's ``p`` is built in);
    ``gains``: design constants as ``(name, value)`` pairs; ``integrator``: one of
    :data:`INTEGRATORS`.
    """
    if integrator not in INTEGRATORS:
        raise ParameterError(f"integrator = {integrator!r}: choose one of {INTEGRATORS}")
    nominal = nominal or Parameters()
    pinfo = function_info(plant)
    fns = designs()[design]
    cinfo = function_info(fns.controller)
    vinfo = function_info(fns.virtual) if fns.virtual else None
    check_compatible(design, cinfo, pinfo)
    pv = param_vector(vinfo, nominal, dict(gains)) if vinfo is not None else np.zeros(0)
    loop = assemble(pinfo, cinfo, vinfo, reference, pv, scenario.spool_limit)
    grid = output_grid(scenario.t_end, scenario.output_step)
    nX, n_pp, n_pc = len(loop.names), pinfo.params.size, cinfo.params.size
    t, xs = ca.SX.sym("t"), ca.SX.sym("x", nX)
    par = ca.SX.sym("p", 2 * nX + n_pp + n_pc)
    scale, pp = par[:nX], par[nX : nX + n_pp]
    pc, mask = par[nX + n_pp : nX + n_pp + n_pc], par[nX + n_pp + n_pc :]
    ode = loop.rhs(t, xs * scale, pp, pc, mask) / scale
    opts: dict[str, Any] = {"abstol": 1.0, "reltol": scenario.rtol,
                            "max_num_steps": COMPILED_MAX_STEPS, "show_eval_warnings": False,
                            "disable_internal_warnings": True}  # fmt: skip
    dae = {"x": xs, "t": t, "p": par, "ode": ode}
    ode_fn = ca.Function("ode", [t, xs, par], [ode])
    digest = hashlib.sha256()
    for part in (ca.CasadiMeta.version(), repr(jit_options("")), ode_fn.serialize(),
                 loop.outputs.serialize(), grid.tobytes().hex()):  # fmt: skip
        digest.update(str(part).encode())
    key = digest.hexdigest()[:20]
    folder = cache_dir()
    name = f"nhm_cl_{key}"
    integ: ca.Function | Bdf2
    if integrator == "bdf2":
        integ = Bdf2(build(ode_fn, folder, name), nX, par.numel())
    else:
        tag = hashlib.sha256(json.dumps(opts, sort_keys=True).encode()).hexdigest()[:8]
        cv = f"{name}_cvodes_{tag}"
        integ = cached(folder / f"{cv}.casadi", lambda: ca.integrator(
            cv, "cvodes", dae, 0.0, grid[1:], {**opts, **jit_options(cv)}))  # fmt: skip
    out = loop.outputs
    ins = out.sx_in()
    outputs = cached(folder / f"{name}_out.casadi", lambda: ca.Function(
        f"{name}_out", ins, out.call(ins), jit_options(f"{name}_out")))  # fmt: skip
    loop = replace(loop, outputs=outputs)
    return CompiledLoop(pinfo, cinfo, design, loop, integ, integrator, _Outputs(outputs, len(grid)),
                        grid, key)  # fmt: skip


class _Outputs:
    """The loop's outputs on the whole grid at once, through the buffer interface.

    A shorter run (stopped early) is padded with its last sample and cut back.
    """

    def __init__(self, f: ca.Function, n: int) -> None:
        self.n = n
        self._f = f.map(f"{f.name()}_map", "serial", n, [2, 3], [])
        buf: Any  # casadi's stub wants a byte size the binding does not take
        buf, self._eval = self._f.buffer()
        self._buf = buf
        self._t = np.zeros(n)
        self._X = np.zeros((n, f.size1_in(1)))
        self._p = [np.zeros(f.size1_in(2)), np.zeros(f.size1_in(3))]
        for i, a in enumerate([self._t, self._X, *self._p]):
            self._buf.set_arg(i, a.data)
        self._out = [np.zeros((n, f.size1_out(k))) for k in range(f.n_out())]
        for k, a in enumerate(self._out):
            self._buf.set_res(k, a.data)

    def __call__(
        self, t: np.ndarray, X: np.ndarray, pp: np.ndarray, pc: np.ndarray
    ) -> list[np.ndarray]:
        """``r, u, e, xd``, one row a sample."""
        m = len(t)
        self._t[:m], self._t[m:] = t, t[-1]
        self._X[:m], self._X[m:] = X, X[-1]
        self._p[0][:], self._p[1][:] = pp, pc
        self._eval()
        return [np.array(a[:m]) for a in self._out]


def _margins(cl: CompiledLoop, actual: Parameters, X: np.ndarray) -> np.ndarray:
    """Per sample, True where some stop event may have fired (the events' bounds, vectorized).

    The candidate sample is then decided by the events themselves (:func:`_locate`).
    """
    port = cl.plant.inputs[0]
    limits = dict(port.limits)
    hit: np.ndarray = ~np.all(np.isfinite(X), axis=1)
    for i, (n, role) in enumerate(zip(port.elements, port.roles, strict=True)):
        if role == "piston":
            hit |= np.abs(X[:, i]) >= actual.value(limits[n]) - END_STOP_CLEARANCE
        elif role == "pressure":
            hit |= (X[:, i] <= PRESSURE_MARGIN) | (X[:, i] >= actual.ps - PRESSURE_MARGIN)
    return hit


def _locate(
    cl: CompiledLoop, actual: Parameters, events: list[Event], X: np.ndarray
) -> tuple[int, tuple[float, np.ndarray, str, bool]] | None:
    """The first sample where an event fires: where, what, and whether it is a failure."""
    for k in np.nonzero(_margins(cl, actual, X))[0]:
        if k == 0:
            continue
        hit = crossing(events, cl.grid[k - 1], X[k - 1], cl.grid[k], X[k])
        if hit is not None:
            return int(k), hit
    return None


def _integrate(
    cl: CompiledLoop, actual: Parameters, fixed: list[np.ndarray], X0: np.ndarray,
    events: list[Event], atol: np.ndarray, scenario: Scenario,
) -> Run:  # fmt: skip
    start = time.perf_counter()
    par = np.concatenate([atol, *fixed])
    if isinstance(cl.integrator, Bdf2):
        run = cl.integrator.run(X0 / atol, par, cl.grid, scenario.rtol, COMPILED_MAX_STEPS)
        X = run.z * atol
        st = run.stats
        counts = (st["rhs"], st["jac"], st["lu"])
        # a run that stopped short may have met a stop event before: then it is complete
        found = _locate(cl, actual, events, X)
        if not run.completed and found is None:
            return integrate_cvodes(cl.loop, fixed, X0, cl.grid, events, atol, scenario)
    else:
        try:
            res = cl.integrator(x0=X0 / atol, p=par)
        except RuntimeError:
            # CVODES stopped short of t_end: the chunked integrator finds where and why
            return integrate_cvodes(cl.loop, fixed, X0, cl.grid, events, atol, scenario)
        cv = cl.integrator.stats()
        counts = (int(cv.get("nfevals", 0)), int(cv.get("n_call_jacF", 0)),
                  int(cv.get("nlinsetups", 0)))  # fmt: skip
        X = np.vstack([X0, np.array(res["xf"]).T * atol])
        found = _locate(cl, actual, events, X)
    t, reason, stop, failed = cl.grid, None, None, False
    if found is not None:
        k, (te, xe, what, failed) = found
        t, X = np.append(cl.grid[:k], te), np.vstack([X[:k], xe])
        reason, stop = f"{what} at t = {te:.4f} s", te
    return Run(t, X, reason, stop, SolverStats(*counts, time.perf_counter() - start), failed)


def compile_continuous(prepared: PreparedRun, integrator: str = DEFAULT_INTEGRATOR
                       ) -> CompiledLoop:  # fmt: skip
    """Compile (or load from the cache) the loop :func:`run_compiled_continuous` runs for
    ``prepared`` (and every run that differs from it only in the plant's parameters or
    the start): a campaign's warm-up."""
    p = prepared
    if p.design is None:
        raise ParameterError("the compiled loop needs a design (open loop: backend='python')")
    gains = tuple(sorted((p.gains or {}).items()))
    return compiled_loop(p.plant, p.design, p.reference, p.scenario, p.nominal, gains, integrator)


def run_compiled_continuous(prepared: PreparedRun, integrator: str = DEFAULT_INTEGRATOR
                            ) -> SimulationResult:  # fmt: skip
    """Backend ``continuous-compiled``: the continuous loop of ``prepared``, compiled (see
    the module), integrated by ``integrator`` (one of :data:`INTEGRATORS`;
    ``scenario.method`` is the Python loop's, not used here; ``scenario.rtol`` is)."""
    started = time.perf_counter()
    p, scenario = prepared, prepared.scenario
    cl = compile_continuous(p, integrator)
    X0 = p.X0
    fixed = [p.pp, p.pc, p.mask]
    events = list(p.events)
    setup = p.setup_time + time.perf_counter() - started
    d0 = Evaluator(cl.loop.rhs, fixed)(0.0, X0)
    if not np.all(np.isfinite(d0)):
        bad = [f"d{n}" for n, v in zip(cl.loop.names, d0, strict=True) if not np.isfinite(v)]
        why = f"non-finite value in {', '.join(bad)} at t = 0.0000 s"
        run = Run(np.array([0.0]), X0[None, :], why, 0.0, SolverStats(1, 0, 0, 0.0))
    else:
        run = _integrate(cl, p.actual, fixed, X0, events, p.atol, scenario)
    run = Run(run.t, run.X, run.stop_reason, run.stop_time, replace(run.stats, setup_time=setup),
              run.failed)  # fmt: skip
    meta = {**p.meta, "method": cl.method, "backend": "compiled", "jacobian": True,
            "compiled": cl.key}  # fmt: skip
    return _collect(cl, run, p.pp, p.pc, meta)


def _collect(
    cl: CompiledLoop, run: Run, pp: np.ndarray, pc: np.ndarray, meta: dict[str, object]
) -> SimulationResult:
    """The :class:`SimulationResult` of ``run``, as :func:`nhm_sym.sim.simulate` returns it."""
    loop = cl.loop
    r, u, e, xd = cl.outputs(run.t, run.X, pp, pc)
    names = {"states": loop.names[: loop.n_plant], "estimates": loop.names[loop.n_plant :],
             **loop.output_names}  # fmt: skip
    units = {"states": loop.units[: loop.n_plant], "estimates": loop.units[loop.n_plant :],
             **loop.output_units}  # fmt: skip
    return SimulationResult(
        t=np.array(run.t, dtype=float), states=np.array(run.X[:, : loop.n_plant]),
        estimates=np.array(run.X[:, loop.n_plant :]), inputs=u, errors=e, virtual=xd,
        reference=r, names=names, units=units, stop_reason=run.stop_reason,
        stop_time=run.stop_time, stats=run.stats, meta=meta, failed=run.failed,
    )  # fmt: skip

"""Backend ``continuous-python``: the continuous loop stepped from Python.

The closed loop is assembled as one CasADi function of ``(t, X)`` (:mod:`.assembly`): the
reference (:mod:`nhm_sym.signals`, in closed form), the controller (``nhm_*_ctrl``) and
the plant (``nhm_*plant*``), with the adaptive estimates as integrated states after the
plant's. Sympy is not used at run time: the right-hand side is the emitted function,
evaluated through CasADi's low-overhead buffer interface, so the solvers (``solve_ivp``'s
LSODA, Radau and BDF, stepped here; or CasADi's CVODES) spend their time integrating.

A run stops, and keeps its data up to that point, when a piston reaches its end stop,
a pressure leaves ``[0, ps]``, or a value stops being finite; ``stop_reason`` says
which and when.
"""

from __future__ import annotations

import math
import time
from dataclasses import replace

import numpy as np

from ...errors import ParameterError
from ..prepared import PreparedRun
from ..result import Run, SimulationResult, SolverStats
from ..scenario import output_grid
from .assembly import Evaluator, Loop, assemble
from .cvodes import integrate_cvodes
from .scipy_stepper import integrate_scipy

__all__ = ["check_integrable", "loop_result", "run_continuous"]


def check_integrable(prepared: PreparedRun) -> None:
    """Refuse what ``scenario.method`` cannot integrate (before anything is assembled)."""
    if prepared.coulomb and prepared.scenario.method == "cvodes":
        raise ParameterError(
            f"method 'cvodes' cannot integrate the stick-slip of the Coulomb plant "
            f"{prepared.plant!r} (it needs a restart at each switch); use LSODA, Radau or BDF, "
            f"or a LuGre plant"
        )


def run_continuous(prepared: PreparedRun) -> SimulationResult:
    """The continuous loop of ``prepared`` integrated by ``scenario.method``."""
    check_integrable(prepared)
    started = time.perf_counter()
    p, scenario = prepared, prepared.scenario
    loop = assemble(p.pinfo, p.cinfo, p.vinfo, p.reference, p.pv, scenario.spool_limit)
    X0 = p.X0
    fixed = [p.pp, p.pc, p.mask]
    grid = output_grid(scenario.t_end, scenario.output_step)
    events = list(p.events)
    setup = p.setup_time + time.perf_counter() - started
    d0 = Evaluator(loop.rhs, fixed)(0.0, X0)
    if not np.all(np.isfinite(d0)):
        # nothing can be integrated from here; say which rates and stop at once
        bad = [f"d{n}" for n, v in zip(loop.names, d0, strict=True) if not math.isfinite(v)]
        why = f"non-finite value in {', '.join(bad)} at t = 0.0000 s"
        run = Run(np.array([0.0]), X0[None, :], why, 0.0, SolverStats(1, 0, 0, 0.0), True)
    elif scenario.method == "cvodes":
        run = integrate_cvodes(loop, fixed, X0, grid, events, p.atol, scenario)
    else:
        roles = p.pinfo.inputs[0].roles
        velocities = [i for i, r in enumerate(roles) if r == "velocity"] if p.coulomb else []
        run = integrate_scipy(loop, fixed, X0, grid, events, p.atol, scenario, velocities)
    reason = run.stop_reason
    if run.failed and reason is not None:  # name the state the run failed in
        reason += "; state: " + ", ".join(
            f"{n} = {v:.6g} {u}" for n, u, v in zip(loop.names, loop.units, run.X[-1], strict=True)
        )
    run = Run(run.t, run.X, reason, run.stop_time, replace(run.stats, setup_time=setup),
              run.failed)  # fmt: skip
    return loop_result(loop, run, p.pp, p.pc, dict(p.meta))


def loop_result(
    loop: Loop, run: Run, pp: np.ndarray, pc: np.ndarray, meta: dict[str, object]
) -> SimulationResult:
    """The :class:`SimulationResult` of a continuous ``run`` of ``loop``: the outputs
    (reference, inputs, errors, virtual controls) evaluated on its samples."""
    N = len(run.t)
    if N:
        F = loop.outputs.map(N)
        r, u, e, xd = (
            np.array(v, dtype=float).reshape(-1, N).T for v in F(run.t[None, :], run.X.T, pp, pc)
        )
    else:  # pragma: no cover - the initial sample is always there
        r = u = e = xd = np.zeros((0, 0))
    names = {
        "states": loop.names[: loop.n_plant],
        "estimates": loop.names[loop.n_plant :],
        **loop.output_names,
    }
    units = {
        "states": loop.units[: loop.n_plant],
        "estimates": loop.units[loop.n_plant :],
        **loop.output_units,
    }
    return SimulationResult(
        t=np.array(run.t, dtype=float),
        states=np.array(run.X[:, : loop.n_plant]),
        estimates=np.array(run.X[:, loop.n_plant :]),
        inputs=u.reshape(N, -1) if u.size else np.zeros((N, len(names["inputs"]))),
        errors=e.reshape(N, -1) if e.size else np.zeros((N, 0)),
        virtual=xd.reshape(N, -1) if xd.size else np.zeros((N, 0)),
        reference=r.reshape(N, -1),
        names=names,
        units=units,
        stop_reason=run.stop_reason,
        stop_time=run.stop_time,
        stats=run.stats,
        failed=run.failed,
        meta=meta,
    )

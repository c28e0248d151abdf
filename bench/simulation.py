"""Closed-loop simulation cost: the simulator's CasADi right-hand side, our compiled C
through ctypes, and a pure-Python (lambdify) right-hand side, on the same problem.

The simulator (:func:`nhm_sym.sim.simulate`) runs first and fixes the problem:
initial state, parameter vectors, tolerances, output grid and the simulated span
(a run that stops at an end stop is compared over the span it reached). The other
two right-hand sides integrate that same problem with the same ``solve_ivp`` method
and tolerances here; they have no analytic Jacobian, so the solver differences it,
as it would for any user's Python right-hand side. Their final states are compared
with the simulator's, so each row is the same trajectory.
"""

from __future__ import annotations

import multiprocessing
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import scipy.integrate

from nhm_sym.catalog import function_spec
from nhm_sym.params import Parameters
from nhm_sym.testing.lambdified import lambdify_spec

from . import available, binding, cloop

T_END = 3.0
"""s of simulated time (issue 6, item 3)."""

AGREEMENT = 1e-2
"""Largest accepted deviation of a bench-side run's end plant state from the simulator's,
relative to each state's range over the run (plus its absolute tolerance). The runs
take different steps (differenced vs exact Jacobian): over a stable run they agree to
~1e-4, over a diverging one (the paper's full design, unstable within 20 ms) the step
differences grow to ~3e-3; a different closed loop (a wrong parameter vector, inputs
wired to the wrong states) ends O(1) away."""

BATCH_PROCESSES = 2
"""Worker processes of the batch measurement: the machine's cores."""


@dataclass(frozen=True)
class Problem:
    """What the simulator integrated, for the bench-side right-hand sides to redo."""

    plant: str
    controller: str
    measured: tuple[int, ...]
    n_plant: int
    n_ref: int
    pp: np.ndarray
    pc: np.ndarray
    x0: np.ndarray
    t_end: float
    grid: np.ndarray
    atol: np.ndarray


def _atol(names: Sequence[str], units: Sequence[str], n_plant: int, x0: np.ndarray) -> np.ndarray:
    """The simulator's absolute tolerances (its public constants, same rule)."""
    from nhm_sym import sim

    out = np.empty(len(names))
    for i, (n, un) in enumerate(zip(names, units, strict=True)):
        if i >= n_plant:
            out[i] = sim.DEFAULT_RTOL * max(abs(x0[i]), sim.ESTIMATE_ATOL_FLOOR)
        elif n in ("s1", "s2"):
            out[i] = sim.BRISTLE_ATOL
        else:
            out[i] = sim.ATOL_BY_UNIT[un]
    return out


def compared_index(result: Any) -> int:
    """Index of the sample the bench-side runs end at: the last one, or for a run the
    simulator stopped at an event, the last regular sample before the event (beyond it
    the state leaves the domain and the right-hand sides turn NaN)."""
    return len(result.t) - 1 if result.stop_reason is None else max(len(result.t) - 2, 0)


def _problem(result: Any, plant: str, controller: str) -> Problem:
    from nhm_sym import sim

    last = compared_index(result)
    pinfo, cinfo = sim.function_info(plant), sim.function_info(controller)
    nominal = Parameters()
    x_names = pinfo.inputs[0].elements
    measured = tuple(x_names.index(n) for n in cinfo.inputs[0].elements)
    x0 = np.concatenate([result.states[0], result.estimates[0]])
    names = result.names["states"] + result.names["estimates"]
    units = result.units["states"] + result.units["estimates"]
    return Problem(
        plant=plant, controller=controller, measured=measured, n_plant=len(x_names),
        n_ref=cinfo.input("r").size - 1,
        pp=sim.param_vector(pinfo, nominal), pc=sim.param_vector(cinfo, nominal), x0=x0,
        t_end=float(result.t[last]), grid=np.asarray(result.t[: last + 1], dtype=float),
        atol=_atol(names, units, len(result.names["states"]), x0),
    )  # fmt: skip


Evaluate = Callable[..., Sequence[np.ndarray]]


def _rhs(problem: Problem, ctrl: Evaluate, plant: Evaluate) -> Callable[..., np.ndarray]:
    """``X' = [f(x, u, pp), dhat']`` with ``(u, dhat', e) = law(x_measured, r(t), dhat, pc)``."""
    from nhm_sym.sim import PAPER_STEP

    n = problem.n_plant
    idx = np.array(problem.measured)
    calls = [0]

    def rhs(t: float, X: np.ndarray) -> np.ndarray:
        calls[0] += 1
        x = X[:n]
        r = PAPER_STEP.derivatives(t, problem.n_ref)
        u, dd, _ = ctrl(x[idx], r, X[n:], problem.pc)
        (xdot,) = plant(x, u, problem.pp)
        return np.concatenate([xdot, dd])

    rhs.calls = calls  # type: ignore[attr-defined]
    return rhs


def _integrate(problem: Problem, rhs: Callable[..., np.ndarray], method: str) -> dict[str, Any]:
    from nhm_sym.sim import DEFAULT_RTOL

    t0 = time.perf_counter()
    sol = scipy.integrate.solve_ivp(
        rhs, (0.0, problem.t_end), problem.x0, method=method, t_eval=problem.grid,
        rtol=DEFAULT_RTOL, atol=problem.atol,
    )  # fmt: skip
    wall = time.perf_counter() - t0
    if sol.status != 0:
        raise RuntimeError(f"bench-side {method} run failed at t = {sol.t[-1]}: {sol.message}")
    return {
        "wall_seconds": wall, "rhs_evaluations": int(rhs.calls[0]),  # type: ignore[attr-defined]
        "jacobian_evaluations": int(sol.njev), "lu_decompositions": int(sol.nlu),
        "final": sol.y[:, -1],
    }  # fmt: skip


def _deviation(final: np.ndarray, want: np.ndarray, traj: np.ndarray, atol: np.ndarray) -> float:
    """Largest deviation of the plant states at the end, relative to each one's range.

    Only the plant states: an estimate that stays at ~1e-12 (a dead zone, a projection)
    has no range to measure against, and its last bits follow the solver's steps."""
    n = traj.shape[1]
    final, want, atol = final[:n], want[:n], atol[:n]
    scale = np.ptp(traj, axis=0) + atol
    return float(np.max(np.abs(final - want) / scale))


def _ctypes_pair(problem: Problem, build_dir: Path) -> tuple[Evaluate, Evaluate]:
    """Controller and plant of our C through :class:`bench.binding.LeanCall`.

    Outside the domain our C refuses (a status, no outputs) where CasADi and lambdify
    return NaN (square roots of negative pressures); the lean call gives NaN there too,
    so the solver sees the same thing from every right-hand side and shortens the step.
    """
    from nhm_sym.testing import cbuild

    specs = [function_spec(problem.controller), function_spec(problem.plant)]
    lib = cbuild.build_library(specs, build_dir, flags=cloop.FLAGS["O2"])
    calls = [binding.LeanCall(lib.path, s) for s in specs]

    def ctrl(*a: Any) -> Sequence[np.ndarray]:
        return calls[0](*a)[1]

    def plant(*a: Any) -> Sequence[np.ndarray]:
        return calls[1](*a)[1]

    return ctrl, plant


def cases() -> list[tuple[str, str, str]]:
    """``(design, plant, controller)`` of every ideal-loop design the simulator knows: the
    reduced designs on the reduced LuGre plant, the two-input designs on the full LuGre
    plant. Not the rig designs (a gain rule): held in the ideal loop, their chambers sit
    on the bypass's root at a zero pressure difference, where the integrators compared
    here part ways by design (a non-Lipschitz point); the rig sections time them."""
    from nhm_sym import sim

    out = []
    for design, fns in sim.designs().items():
        if fns.gain_rule:
            continue
        two_inputs = sim.function_info(fns.controller).output("u").size == 2
        plant = sim.plants()["full_lugre" if two_inputs else "reduced_lugre"]
        out.append((design, plant, fns.controller))
    return out


def closed_loop(quick: bool, method: str = "LSODA") -> dict[str, Any]:
    """Section 3: every design, 3 s (``quick``: 0.05 s, the paper's reduced design only),
    three right-hand sides."""
    missing = available.simulator_missing()
    if missing is not None:
        return {"missing": missing, "rows": []}
    from nhm_sym.sim import PAPER_STEP, Scenario, simulate

    c_missing = available.our_c_missing()
    rows = []
    t_end = 0.05 if quick else T_END
    # the smoke run: one case, the one cheapest to derive (the paper's reduced design)
    chosen = [c for c in cases() if c[0] == "paper_reduced"] if quick else cases()
    for design, plant, controller in chosen:
        row: dict[str, Any] = {"design": design, "plant": plant, "t_requested": t_end}
        calls = []
        for _ in range(2):  # cold (loads the emitted functions), then warm: what a user waits
            t0 = time.perf_counter()
            res = simulate(
                plant, design, PAPER_STEP, Scenario(t_end, method=method, progress=False)
            )
            calls.append(time.perf_counter() - t0)
        row["casadi"] = {
            "cold_call_seconds": calls[0], "call_seconds": calls[1],
            "setup_seconds": float(getattr(res.stats, "setup_time", float("nan"))),
            "wall_seconds": res.stats.wall_time,
            "rhs_evaluations": res.stats.rhs_evaluations,
            "jacobian_evaluations": res.stats.jacobian_evaluations,
            "lu_decompositions": res.stats.lu_decompositions,
        }  # fmt: skip
        # the same right-hand side with the Jacobian differenced, as the other rows must
        differenced = Scenario(t_end, method=method, progress=False, jacobian=False)
        nojac = simulate(plant, design, PAPER_STEP, differenced)
        row["casadi_nojac"] = {
            "wall_seconds": nojac.stats.wall_time,
            "rhs_evaluations": nojac.stats.rhs_evaluations,
            "jacobian_evaluations": nojac.stats.jacobian_evaluations,
            "lu_decompositions": nojac.stats.lu_decompositions,
            "t_reached": float(nojac.t[-1]),
            "_states": np.asarray(nojac.states)[: compared_index(nojac) + 1],
        }
        row["t_reached"] = float(res.t[-1])
        row["stop_reason"] = res.stop_reason
        problem = _problem(res, plant, controller)
        traj = np.asarray(res.states)[: compared_index(res) + 1]
        want = traj[-1]
        nojac_states = row["casadi_nojac"].pop("_states")
        if len(nojac_states) == len(traj):  # same span: both stopped at the same sample
            row["casadi_nojac"]["deviation"] = _deviation(
                nojac_states[-1], want, traj, problem.atol
            )
        row["t_compared"] = problem.t_end
        others: list[tuple[str, Evaluate, Evaluate]] = []
        if c_missing is None:
            c, p = _ctypes_pair(problem, cloop.BUILD_DIR / "sim_lib" / design)
            others.append(("our_c_ctypes", c, p))
        else:
            row["our_c_ctypes"] = {"missing": c_missing}
        lam_c, lam_p = lambdify_spec(function_spec(controller)), lambdify_spec(function_spec(plant))
        others.append(("lambdify", lam_c, lam_p))
        for label, c, p in others:
            run = _integrate(problem, _rhs(problem, c, p), method)
            run["deviation"] = _deviation(run.pop("final"), want, traj, problem.atol)
            if not run["deviation"] <= AGREEMENT:  # NaN fails too
                raise RuntimeError(
                    f"{design}: the {label} run ends {run['deviation']:.3g} (relative) away "
                    "from the simulator's: not the same closed loop"
                )
            row[label] = run
        rows.append(row)
    return {"missing": None, "method": method, "rows": rows}


def batch_design() -> str:
    """The reduced design the batch runs: ours once the simulator knows it (it tracks for
    the whole 3 s), else the paper's (which stops at an end stop within 0.2 s)."""
    from nhm_sym.sim import designs

    ours = [d for d, fns in designs().items() if fns.controller == available.OUR_DESIGN[0]]
    return ours[0] if ours else "paper_reduced"


def _one_reduced_run(args: tuple[str, float]) -> float:
    from nhm_sym.sim import PAPER_STEP, Scenario, simulate

    design, leakage = args
    res = simulate(
        "reduced_lugre", design, PAPER_STEP, Scenario(T_END, progress=False), leakage=leakage
    )
    return float(res.t[-1])


def batch(quick: bool) -> dict[str, Any]:
    """Section 5: reduced-case closed-loop simulations per second, on 2 processes.

    Through :func:`nhm_sym.experiments.sweep` (our reduced design over its friction and leakage
    grid, pool start included) when it exists; else a process pool of
    :func:`nhm_sym.sim.simulate` over leakage deviations.
    """
    missing = available.simulator_missing()
    if missing is not None:
        return {"missing": missing}
    if available.sweep_missing() is None and available.our_design_missing() is None:
        return _batch_sweep(quick)
    return _batch_pool(quick)


def _batch_sweep(quick: bool) -> dict[str, Any]:
    from nhm_sym import experiments as sweep

    design = "ours_reduced"
    points = 2 if quick else sweep.DEFAULT_POINTS
    t0 = time.perf_counter()
    results = sweep.sweep((design,), points=points, workers=BATCH_PROCESSES, t_end=T_END)
    wall = time.perf_counter() - t0
    return {
        "missing": None, "via": f"nhm_sym.experiments.sweep, {points} x {points} grid of friction "
        "and leakage, process pool start included", "design": design,
        "processes": BATCH_PROCESSES, "runs": len(results), "wall_seconds": wall,
        "per_second": len(results) / wall, "t_requested": T_END,
        "completed": sum(bool(r.completed) for r in results),
    }  # fmt: skip


def _batch_pool(quick: bool) -> dict[str, Any]:
    design = batch_design()
    n_runs = 4 if quick else 40
    jobs = [(design, float(v)) for v in np.linspace(-0.2, 0.2, n_runs)]
    ctx = multiprocessing.get_context("spawn")  # a fresh interpreter per worker, as a user's
    pool = ctx.Pool(BATCH_PROCESSES)
    try:
        pool.map(_one_reduced_run, [(design, 0.0)] * BATCH_PROCESSES)  # warm: imports, loading
        t0 = time.perf_counter()
        reached = pool.map(_one_reduced_run, jobs, chunksize=1)
        wall = time.perf_counter() - t0
    finally:
        pool.close()
        pool.join()
    return {
        "missing": None, "via": "multiprocessing pool of nhm_sym.sim.simulate, warmed, "
        "leakage -20..+20 %", "design": design, "processes": BATCH_PROCESSES, "runs": n_runs,
        "wall_seconds": wall, "per_second": n_runs / wall, "t_requested": T_END,
        "completed": sum(t >= T_END * (1 - 1e-9) for t in reached),
    }  # fmt: skip

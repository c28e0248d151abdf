"""The public entry point :func:`simulate`: checks the arguments, starts, integrates, collects.

The closed loop is assembled as one CasADi function of ``(t, X)``: the reference
(:mod:`nhm_sym.signals`, in closed form), the controller (``nhm_*_ctrl``),
and the plant (``nhm_*plant*``), with the adaptive estimates as integrated states
after the plant's. Sympy is not used at run time: the right-hand side is the emitted
function, evaluated through CasADi's low-overhead buffer interface, so the solvers
(``solve_ivp``'s LSODA, Radau and BDF, stepped here; or CasADi's CVODES) spend their
time integrating.

Uncertainty follows Assumption 1: the plant's ``C_i, c_i`` come from
``Parameters.perturbed(friction, leakage)``; the controller's ``p`` vector keeps the
nominal values (``C0i, c0i``, the interval midpoints) and the design's gains.

A run stops, and keeps its data up to that point, when a piston reaches its end stop,
a pressure leaves ``[0, ps]``, or a value stops being finite; ``stop_reason`` says
which and when.
"""

from __future__ import annotations

import dataclasses
import importlib.metadata
import math
import time
from collections.abc import Mapping, Sequence
from dataclasses import replace
from functools import cache
from typing import Any

import numpy as np

from .. import checked, generated
from ..errors import DesignError, ParameterError
from ..params import Parameters
from ..signals import RampHoldSignal, ReferenceSignal, SineSignal, StepSequence, StepSignal
from .arguments import real
from .cvodes import integrate_cvodes
from .events import absolute_tolerances, check_inside, stop_events
from .functions import FunctionInfo, designs, function_info, param_vector, plants
from .loop import Evaluator, Loop, assemble
from .result import Run, SimulationResult, SolverStats
from .ruled import ruled_gains
from .sampled import SampledRun, run_sampled
from .scenario import SCENARIOS, Scenario, output_grid
from .scipy_stepper import integrate_scipy
from .start import check_compatible, initial, integration_mask

__all__ = ["PAPER_STEP", "simulate", "simulate_sampled"]

PAPER_STEP = StepSignal(amplitude=0.01)
"""The paper's reference: a 10 mm step (section IV), through (a/(s+a))^4 with a = 20 rad/s."""


def _resolve_plant(plant: str, valve: bool = False) -> str:
    """The emitted plant function; with ``valve``, the servo-valve plant of the same kind."""
    known = plants()
    if plant in known.values():
        plant = next(k for k, v in known.items() if v == plant)
    if plant not in known:
        raise ParameterError(
            f"unknown plant {plant!r}; known: {sorted(known)} or {sorted(known.values())}"
        )
    if valve and not plant.endswith("_valve"):
        plant += "_valve"
        if plant not in known:
            raise ParameterError(f"scenario.valve: no servo-valve plant {plant!r} is emitted")
    return known[plant]


def _with_valve(params: Parameters, scenario: Scenario) -> Parameters:
    """``params`` with the scenario's valve bandwidth and damping, where it sets them."""
    if scenario.valve_bandwidth is not None:
        params = replace(params, f_v=scenario.valve_bandwidth)
    if scenario.valve_damping is not None:
        params = replace(params, zeta_v=scenario.valve_damping)
    return params


def simulate(
    plant: str = "reduced_lugre",
    design: str | None = "paper_reduced",
    reference: ReferenceSignal = PAPER_STEP,
    scenario: Scenario = SCENARIOS["ideal"],
    *,
    leakage: float = 0.0,
    friction: float = 0.0,
    adaptive: bool = True,
    params: Parameters | None = None,
    gains: Mapping[str, float] | None = None,
    x0: Sequence[float] | None = None,
    dhat0: Sequence[float] | None = None,
    spool: Sequence[float] | None = None,
    frozen: Sequence[str] = (),
    label: str = "",
    compiled: bool = False,
) -> SimulationResult:
    """Simulate ``plant`` under ``design`` tracking ``reference`` as ``scenario`` says.

    Parameters
    ----------
    plant : str
        ``"reduced"``, ``"reduced_lugre"``, ``"full"``, ``"full_lugre"`` (or the emitted
        name, ``"nhm_reduced_plant_lugre"``...).
    design : str or None
        A design of the manifest (:func:`designs`); None runs the plant open loop with
        ``spool`` held.
    reference : StepSignal, RampHoldSignal or SineSignal
        Evaluated with as many derivatives as the design's ``r`` port takes.
    scenario : Scenario
        How the loop is run: duration, output grid, solver, tolerance, valve stroke
        (default :data:`SCENARIOS` ``["ideal"]``).
    leakage, friction : float
        Relative deviation of the plant's ``c_i`` and ``C_i`` from nominal (``0.1`` is
        +10 %); > -1. The controller keeps the nominal values.
    adaptive : bool
        False freezes the estimates at ``dhat0``.
    params : Parameters, optional
        Nominal parameters (default Table II).
    gains : mapping, optional
        Design constants by name (``{"L1": 10.0}``); the rest keep the emitted defaults.
    x0 : sequence, optional
        Initial plant state (bristle states included); default the hold equilibrium of
        the plant at ``reference.start`` (velocities zero, spool feeding the rod side).
    dhat0 : sequence, optional
        Initial estimates (the paper's ``s_j0``), >= 0; default zeros.
    spool : sequence, optional
        Open loop only: the spool positions held, m; default the hold spool.
    frozen : sequence of str
        Plant states whose derivatives are set to zero (held at ``x0``).
    label : str
        Stored in ``meta``.
    compiled : bool
        Run the loop compiled (built once per machine, then cached): a sampled scenario by
        :mod:`nhm_sym.sim.compiled_sampled` (its CVODES interval is this loop's up to the
        last bits; its ROS2 interval the same update as this one's), the continuous loop by
        :mod:`nhm_sym.sim.compiled` (CVODES; no ``gains``). Neither takes ``dhat0``,
        ``spool`` or ``frozen``.

    Returns
    -------
    SimulationResult
        ``stop_reason`` is None if ``t_end`` was reached.

    Raises
    ------
    ParameterError, ShapeError, DomainError, DesignError
        On invalid arguments, before anything is integrated.
    """
    if compiled:
        return _compiled(plant, design, reference, scenario, leakage, friction, adaptive,
                         params, gains, x0, dhat0, spool, frozen, label)  # fmt: skip
    run = _simulate(plant, design, reference, scenario, leakage, friction, adaptive, params,
                    gains, x0, dhat0, spool, frozen, label)  # fmt: skip
    return run.result if isinstance(run, SampledRun) else run


def _compiled(
    plant: str, design: str | None, reference: ReferenceSignal, scenario: Scenario,
    leakage: float, friction: float, adaptive: bool, params: Parameters | None,
    gains: Mapping[str, float] | None, x0: Sequence[float] | None,
    dhat0: Sequence[float] | None, spool: Sequence[float] | None, frozen: Sequence[str],
    label: str,
) -> SimulationResult:  # fmt: skip
    """:func:`simulate` with ``compiled=True``: the options the compiled loops take."""
    given = [k for k, v in (("dhat0", dhat0), ("spool", spool)) if v is not None]
    if tuple(frozen):
        given.append("frozen")
    if design is None:
        raise ParameterError("compiled=True needs a design (the open loop runs uncompiled)")
    if not scenario.sampled and gains:
        given.append("gains")
    if given:
        raise ParameterError(f"compiled=True does not take {', '.join(given)}; drop it or "
                             "run compiled=False")  # fmt: skip
    # imported here: both compiled loops build on this module
    if scenario.sampled:
        from .compiled_sampled import simulate_sampled

        return simulate_sampled(plant, design, reference, scenario, leakage=leakage,
                                friction=friction, adaptive=adaptive, params=params,
                                gains=gains, x0=x0, label=label).result  # fmt: skip
    from .compiled import simulate as simulate_compiled

    return simulate_compiled(plant, design, reference, scenario, leakage=leakage,
                             friction=friction, adaptive=adaptive, params=params,
                             x0=None if x0 is None else tuple(x0), label=label)  # fmt: skip


def simulate_sampled(
    plant: str = "reduced_lugre",
    design: str = "paper_reduced",
    reference: ReferenceSignal = PAPER_STEP,
    scenario: Scenario = SCENARIOS["rig"],
    **options: Any,
) -> SampledRun:
    """:func:`simulate` of a sampled scenario, with what the controller saw per sample.

    ``options`` are :func:`simulate`'s keyword arguments.
    """
    if not isinstance(scenario, Scenario) or not scenario.sampled or design is None:
        raise ParameterError("simulate_sampled needs a design and a Scenario with control_rate")
    keys = ("leakage", "friction", "adaptive", "params", "gains", "x0", "dhat0", "spool",
            "frozen", "label")  # fmt: skip
    unknown = sorted(set(options) - set(keys))
    if unknown:
        raise ParameterError(f"unknown options {unknown}; known: {list(keys)}")
    defaults: dict[str, Any] = {"leakage": 0.0, "friction": 0.0, "adaptive": True,
                                "params": None, "gains": None, "x0": None, "dhat0": None,
                                "spool": None, "frozen": (), "label": ""}  # fmt: skip
    a = {**defaults, **options}
    run = _simulate(plant, design, reference, scenario, *(a[k] for k in keys))
    assert isinstance(run, SampledRun)
    return run


def _simulate(
    plant: str, design: str | None, reference: ReferenceSignal, scenario: Scenario,
    leakage: float, friction: float, adaptive: bool, params: Parameters | None,
    gains: Mapping[str, float] | None, x0: Sequence[float] | None,
    dhat0: Sequence[float] | None, spool: Sequence[float] | None, frozen: Sequence[str],
    label: str,
) -> SimulationResult | SampledRun:  # fmt: skip
    started = time.perf_counter()
    _check_options(design, scenario, reference)
    plant_fn = _resolve_plant(plant, scenario.valve)
    if scenario.sampled and design is None:
        raise ParameterError("a sampled scenario (control_rate) needs a design")
    leakage = real("leakage", leakage, -1.0)
    friction = real("friction", friction, -1.0)
    nominal = _with_valve(params or Parameters(), scenario)
    actual = nominal.perturbed(friction=friction, leakage=leakage)

    pinfo = function_info(plant_fn)
    cinfo = vinfo = None
    coulomb = _friction(plant_fn) == "coulomb"
    if coulomb and scenario.method == "cvodes":
        raise ParameterError(
            f"method 'cvodes' cannot integrate the stick-slip of the Coulomb plant {plant!r} "
            f"(it needs a restart at each switch); use LSODA, Radau or BDF, or a LuGre plant"
        )
    if design is not None:
        fns = designs()[design]
        _check_carries(design, plant_fn, fns.plants)
        cinfo = function_info(fns.controller)
        vinfo = function_info(fns.virtual) if fns.virtual else None
        check_compatible(design, cinfo, pinfo)
        gains = ruled_gains(designs()[design], scenario, nominal, gains)
    pp = param_vector(pinfo, actual)
    # the same rules the emitted C applies: a gain of -1 or a NaN must not run silently
    checked.check_params(
        pinfo.name, pinfo.params.elements, pp, rules=checked.manifest_rules(pinfo.name)
    )
    pv = param_vector(vinfo, nominal, gains) if vinfo is not None else np.zeros(0)
    info = designs()[design] if design is not None else None
    bounds = info is not None and info.bounds
    preload = info.preload if info is not None else None
    x_init, pc, d_init = initial(
        pinfo, cinfo, actual, nominal, reference.start, x0, dhat0, spool, gains, bounds, preload
    )
    if cinfo is not None:
        checked.check_params(
            cinfo.name, cinfo.params.elements, pc, rules=checked.manifest_rules(cinfo.name)
        )
    loop = assemble(pinfo, cinfo, vinfo, reference, pv, scenario.spool_limit)
    X0 = np.concatenate([x_init, d_init])
    mask = integration_mask(pinfo, loop, frozen, adaptive)
    x_port = pinfo.inputs[0]
    events = stop_events(x_port.elements, x_port.roles, dict(x_port.limits), actual, loop.names)
    check_inside(events, x_init)
    atol = absolute_tolerances(loop.names, loop.units, x_port.roles, X0, scenario.rtol)
    grid = output_grid(scenario.t_end, scenario.sample_time)
    fixed = [pp, pc, mask]
    meta = {
        "plant": plant_fn, "design": design, "reference": repr(reference),
        "t_end": scenario.t_end, "leakage": leakage, "friction": friction, "adaptive": adaptive,
        "method": f"sampled {scenario.interval}" if scenario.sampled else scenario.method,
        "backend": "casadi", "rtol": scenario.rtol,
        "jacobian": scenario.jacobian, "sample_time": scenario.sample_time,
        "spool_limit": scenario.spool_limit, "frozen": list(frozen), "label": label,
        "params": changed_params(nominal), "gains": _changed_gains(cinfo, vinfo, gains),
        "x0": [float(v) for v in x_init], "dhat0": [float(v) for v in d_init],
        "spool": None if spool is None else [float(v) for v in spool],
        "seed": None, "versions": versions(),
    }  # fmt: skip
    if scenario.sampled:
        meta.update(_rig_meta(scenario))
        assert cinfo is not None
        sampled = run_sampled(pinfo, cinfo, vinfo, reference, pv, pp, pc, x_init, d_init, mask,
                              events, atol, scenario, actual, meta)  # fmt: skip
        return sampled
    if scenario.valve:
        meta.update(_rig_meta(scenario))
    setup = time.perf_counter() - started
    d0 = Evaluator(loop.rhs, fixed)(0.0, X0)
    if not np.all(np.isfinite(d0)):
        # nothing can be integrated from here; say which rates and stop at once
        bad = [f"d{n}" for n, v in zip(loop.names, d0, strict=True) if not math.isfinite(v)]
        why = f"non-finite value in {', '.join(bad)} at t = 0.0000 s"
        run = Run(np.array([0.0]), X0[None, :], why, 0.0, SolverStats(1, 0, 0, 0.0), True)
    elif scenario.method == "cvodes":
        run = integrate_cvodes(loop, fixed, X0, grid, events, atol, scenario)
    else:
        velocities = [i for i, r in enumerate(x_port.roles) if r == "velocity"] if coulomb else []
        run = integrate_scipy(loop, fixed, X0, grid, events, atol, scenario, velocities)
    reason = run.stop_reason
    if run.failed and reason is not None:  # name the state the run failed in
        reason += "; state: " + ", ".join(
            f"{n} = {v:.6g} {u}" for n, u, v in zip(loop.names, loop.units, run.X[-1], strict=True)
        )
    run = Run(run.t, run.X, reason, run.stop_time, replace(run.stats, setup_time=setup),
              run.failed)  # fmt: skip
    return _result(loop, run, pp, pc, meta)


def _rig_meta(scenario: Scenario) -> dict[str, Any]:
    keys = ("control_rate", "delay", "position_noise", "position_step", "pressure_noise",
            "pressure_step", "velocity_sensors", "seed", "valve", "valve_bandwidth",
            "valve_damping", "interval", "fixed_step")  # fmt: skip
    return {k: getattr(scenario, k) for k in keys}


def changed_params(params: Parameters) -> dict[str, Any]:
    """Every nominal parameter that differs from Table II's defaults, by name."""
    default = Parameters()
    out: dict[str, Any] = {}
    for f in dataclasses.fields(Parameters):
        value = getattr(params, f.name)
        if value != getattr(default, f.name):
            out[f.name] = list(value) if isinstance(value, tuple) else value
    return out


def _changed_gains(
    cinfo: FunctionInfo | None, vinfo: FunctionInfo | None, gains: Mapping[str, float] | None
) -> dict[str, float]:
    """The design constants given that differ from the emitted defaults."""
    defaults: dict[str, float] = {}
    for info in (vinfo, cinfo):
        if info is not None:
            defaults.update(zip(info.params.elements, info.defaults, strict=True))
    return {k: float(v) for k, v in (gains or {}).items() if defaults.get(k) != float(v)}


def versions() -> dict[str, str]:
    """The versions that make a run: this package, the numerics, what made generated/."""
    import casadi
    import scipy

    out = {"nhm_sym": _package_version(), "numpy": np.__version__, "scipy": scipy.__version__,
           "casadi": str(casadi.__version__)}  # type: ignore[attr-defined]  # fmt: skip
    made = generated.manifest().get("versions", {})
    out.update({f"generated {k}": str(v) for k, v in made.items()})
    return out


@cache
def _package_version() -> str:
    # read once a process: the lookup scans the installed distributions, and every run paid it
    try:
        return importlib.metadata.version("nhm-sym")
    except importlib.metadata.PackageNotFoundError:  # pragma: no cover - a source checkout
        return "unknown"


def _friction(plant_fn: str) -> str | None:
    """The plant's friction model (``coulomb`` or ``lugre``) as the manifest records it."""
    for entry in generated.manifest().get("plants", {}).values():
        if entry["function"] == plant_fn:
            return str(entry.get("friction"))
    return None


def _check_carries(design: str, plant_fn: str, fits: Sequence[str]) -> None:
    """The registry's plants of ``design`` must include ``plant_fn``; else name those that do."""
    known = plants()
    short = next((n for n, f in known.items() if f == plant_fn), plant_fn)
    # a valve scenario runs the servo-valve twin of a plant the design carries
    if short.removesuffix("_valve") not in fits:
        raise DesignError(
            f"design {design!r} does not run on plant {short!r}; it runs on "
            f"{', '.join(repr(n) for n in fits)} (use plant {fits[0]!r})"
        )


def _check_options(design: str | None, scenario: Any, reference: Any) -> None:
    known = designs()
    if design is not None and design not in known:
        raise DesignError(f"unknown design {design!r}; known: {sorted(known)}")
    if not isinstance(scenario, Scenario):
        raise ParameterError(f"scenario must be a Scenario, got {scenario!r}")
    if not isinstance(reference, (StepSignal, RampHoldSignal, SineSignal, StepSequence)):
        raise ParameterError(
            f"reference must be a StepSignal, RampHoldSignal or SineSignal, got {reference!r}"
        )


def _result(
    loop: Loop, run: Run, pp: np.ndarray, pc: np.ndarray, meta: dict[str, Any]
) -> SimulationResult:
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

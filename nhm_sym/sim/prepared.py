"""A run set up once: what every backend of :func:`nhm_sym.sim.simulate` integrates.

:func:`prepare` checks the arguments and builds a :class:`PreparedRun`: the plant and
design (their manifest entries), the reference, the scenario, the law's nominal
parameters and the plant's actual ones, the gains the run uses (the scenario's gain rule
under the caller's), the parameter vectors, the start (plant state, estimates), which
states are integrated, the stop events, the per-state absolute tolerances and what the
result records of how the run was made. Nothing is integrated; every backend
(:mod:`nhm_sym.sim.backends`) reads the same object, so they cannot start differently.

Uncertainty follows Assumption 1: the plant's ``C_i, c_i`` come from
``Parameters.perturbed(friction, leakage)`` (or ``actual``, given whole); the
controller's ``p`` vector keeps the nominal values (``C0i, c0i``, the interval midpoints)
and the design's gains.
"""

from __future__ import annotations

import dataclasses
import importlib.metadata
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from functools import cache
from typing import Any

import numpy as np

from .. import checked, generated
from ..errors import DesignError, ParameterError
from ..manifest import DesignInfo, FunctionInfo, designs, function_info, param_vector, plants
from ..params import Parameters
from ..signals import RampHoldSignal, ReferenceSignal, SineSignal, StepSequence, StepSignal
from .arguments import real
from .events import Event, absolute_tolerances, check_inside, stop_events
from .gain_rules import ruled_gains
from .scenario import SCENARIOS, Scenario
from .start import check_compatible, initial, integration_mask

__all__ = [
    "PAPER_STEP",
    "PreparedRun",
    "changed_params",
    "gains_in_force",
    "params_in_force",
    "prepare",
    "versions",
]

PAPER_STEP = StepSignal(amplitude=0.01)
"""The paper's reference: a 10 mm step (section IV), through (a/(s+a))^4 with a = 20 rad/s."""


@dataclass(frozen=True, eq=False)
class PreparedRun:
    """One run, set up and checked (see the module); arrays are read-only.

    ``plant``: the emitted plant function (the servo-valve twin under a valve scenario);
    ``design``: None in open loop. ``nominal``: the law's parameters (the scenario's valve
    bandwidth and damping in them); ``actual``: the plant's. ``gains``: the design
    constants the run uses, by name (None: the emitted defaults). ``pp``, ``pc``, ``pv``:
    the plant's, the law's (or, open loop, the held spool) and the virtual law's parameter
    vectors. ``x0``, ``dhat0``: the start. ``names``, ``units``: of the integrated vector
    (plant states, then estimates); ``mask``: 1 per integrated element, 0 frozen.
    ``events``: the stop events; ``atol``: the absolute tolerance per element.
    ``given``: the options given that only the Python loops take (``dhat0``, ``spool``,
    ``frozen``). ``meta``: what the result records; ``setup_time``: s spent here.
    """

    plant: str
    design: str | None
    reference: ReferenceSignal
    scenario: Scenario
    nominal: Parameters
    actual: Parameters
    gains: Mapping[str, float] | None
    pinfo: FunctionInfo
    cinfo: FunctionInfo | None
    vinfo: FunctionInfo | None
    pp: np.ndarray
    pc: np.ndarray
    pv: np.ndarray
    x0: np.ndarray
    dhat0: np.ndarray
    names: tuple[str, ...]
    units: tuple[str, ...]
    mask: np.ndarray
    events: tuple[Event, ...]
    atol: np.ndarray
    given: tuple[str, ...]
    meta: Mapping[str, Any]
    setup_time: float

    def __post_init__(self) -> None:
        for name in ("pp", "pc", "pv", "x0", "dhat0", "mask", "atol"):
            getattr(self, name).setflags(write=False)

    @property
    def info(self) -> DesignInfo | None:
        """The design's manifest entry (None in open loop)."""
        return designs()[self.design] if self.design is not None else None

    @property
    def X0(self) -> np.ndarray:
        """The integrated vector at the start: plant state, then estimates."""
        return np.concatenate([self.x0, self.dhat0])

    @property
    def coulomb(self) -> bool:
        """Whether the plant has Coulomb friction (its stick-slip needs restarts)."""
        return _friction(self.plant) == "coulomb"


def prepare(
    plant: str = "reduced_lugre",
    design: str | None = "paper_reduced",
    reference: ReferenceSignal = PAPER_STEP,
    scenario: Scenario | str = "ideal",
    *,
    leakage: float = 0.0,
    friction: float = 0.0,
    adaptive: bool = True,
    params: Parameters | None = None,
    actual: Parameters | None = None,
    gains: Mapping[str, float] | None = None,
    x0: Sequence[float] | None = None,
    dhat0: Sequence[float] | None = None,
    spool: Sequence[float] | None = None,
    frozen: Sequence[str] = (),
    label: str = "",
) -> PreparedRun:
    """Set up ``plant`` under ``design`` tracking ``reference`` as ``scenario`` says.

    The arguments are :func:`nhm_sym.sim.simulate`'s (which see), without the backend and
    the integrator: those choose how the prepared run is integrated, not what it is.

    Raises
    ------
    ParameterError, ShapeError, DomainError, DesignError
        On invalid arguments, before anything is integrated.
    """
    started = time.perf_counter()
    scenario = scenario_of(scenario)
    _check_options(design, scenario, reference)
    plant_fn = resolve_plant(plant, scenario.valve)
    if scenario.sampled and design is None:
        raise ParameterError("a sampled scenario (control_rate) needs a design")
    leakage = real("leakage", leakage, -1.0)
    friction = real("friction", friction, -1.0)
    nominal = _with_valve(params or Parameters(), scenario)
    if actual is not None:
        if not isinstance(actual, Parameters):
            raise ParameterError(f"actual must be a Parameters object, got {actual!r}")
        if leakage or friction:
            raise ParameterError("give friction and leakage inside `actual`, not both")
    else:
        actual = nominal.perturbed(friction=friction, leakage=leakage)
    pinfo = function_info(plant_fn)
    cinfo = vinfo = info = None
    if design is not None:
        info = designs()[design]
        _check_carries(design, plant_fn, info.plants)
        cinfo = function_info(info.controller)
        vinfo = function_info(info.virtual) if info.virtual else None
        check_compatible(design, cinfo, pinfo)
        gains = ruled_gains(info, scenario, nominal, gains)
    pp = param_vector(pinfo, actual)
    # the same rules the emitted C applies: a gain of -1 or a NaN must not run silently
    checked.check_params(
        pinfo.name, pinfo.params.elements, pp, rules=checked.manifest_rules(pinfo.name)
    )
    pv = param_vector(vinfo, nominal, gains) if vinfo is not None else np.zeros(0)
    bounds = info is not None and info.bounds
    preload = info.preload if info is not None else None
    x_init, pc, d_init = initial(
        pinfo, cinfo, actual, nominal, reference.start, x0, dhat0, spool, gains, bounds, preload
    )
    if cinfo is not None:
        checked.check_params(
            cinfo.name, cinfo.params.elements, pc, rules=checked.manifest_rules(cinfo.name)
        )
    port = pinfo.inputs[0]
    est = cinfo.input("dhat") if cinfo is not None else None
    names = port.elements + (est.elements if est is not None else ())
    units = port.units + (est.units if est is not None else ())
    mask = integration_mask(pinfo, len(names), frozen, adaptive)
    events = stop_events(port.elements, port.roles, dict(port.limits), actual, names)
    check_inside(events, x_init)
    X0 = np.concatenate([x_init, d_init])
    atol = absolute_tolerances(names, units, port.roles, X0, scenario.rtol)
    given = tuple(k for k, v in (("dhat0", dhat0), ("spool", spool)) if v is not None)
    given += ("frozen",) if tuple(frozen) else ()
    meta = {
        "plant": plant_fn, "design": design, "reference": repr(reference),
        "t_end": scenario.t_end, "leakage": leakage, "friction": friction, "adaptive": adaptive,
        "method": (f"sampled {scenario.interval_integrator}" if scenario.sampled
                   else scenario.method),
        "backend": "casadi", "rtol": scenario.rtol,
        "jacobian": scenario.jacobian, "output_step": scenario.output_step,
        "spool_limit": scenario.spool_limit, "frozen": list(frozen), "label": label,
        "params": changed_params(nominal), "params_in_force": params_in_force(nominal),
        "plant_params_in_force": params_in_force(actual),
        "gains": _changed_gains(cinfo, vinfo, gains),
        "gains_in_force": gains_in_force(((vinfo, pv), (cinfo, pc))),
        "x0": [float(v) for v in x_init], "dhat0": [float(v) for v in d_init],
        "spool": None if spool is None else [float(v) for v in spool],
        "seed": None, "versions": versions(),
    }  # fmt: skip
    if scenario.sampled or scenario.valve:
        meta.update(_rig_meta(scenario))
    return PreparedRun(
        plant_fn, design, reference, scenario, nominal, actual, gains, pinfo, cinfo, vinfo,
        pp, pc, pv, x_init, d_init, names, units, mask, tuple(events), atol, given, meta,
        time.perf_counter() - started,
    )  # fmt: skip


def scenario_of(scenario: Scenario | str) -> Scenario:
    """``scenario`` itself, or the preset of :data:`SCENARIOS` it names."""
    if isinstance(scenario, str):
        if scenario not in SCENARIOS:
            raise ParameterError(f"unknown scenario {scenario!r}; known: {sorted(SCENARIOS)}")
        return SCENARIOS[scenario]
    if not isinstance(scenario, Scenario):
        raise ParameterError(f"scenario must be a Scenario or a preset name, got {scenario!r}")
    return scenario


def with_integrator(prepared: PreparedRun, scenario: Scenario) -> PreparedRun:
    """``prepared`` under ``scenario`` (the same run with another integrator named in it)."""
    meta = {**prepared.meta, "method": f"sampled {scenario.interval_integrator}" if scenario.sampled
            else scenario.method}  # fmt: skip
    if scenario.sampled or scenario.valve:
        meta.update(_rig_meta(scenario))
    return replace(prepared, scenario=scenario, meta=meta)


def resolve_plant(plant: str, valve: bool = False) -> str:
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


def _rig_meta(scenario: Scenario) -> dict[str, Any]:
    keys = ("control_rate", "delay_samples", "position_noise", "position_resolution",
            "pressure_noise", "pressure_resolution", "velocity_sensors", "seed", "valve",
            "valve_bandwidth", "valve_damping", "interval_integrator", "fixed_step")  # fmt: skip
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


def params_in_force(params: Parameters) -> dict[str, Any]:
    """Every physical parameter of ``params`` by name, SI: each scalar, and each interval
    of Assumption 1 as ``[lower, upper]`` (what a run's JSON records of the law's and the
    plant's parameters, whether Table II's, a ``--param``'s or a rig file's)."""
    out: dict[str, Any] = {}
    for f in dataclasses.fields(Parameters):
        value = getattr(params, f.name)
        out[f.name] = [float(v) for v in value] if isinstance(value, tuple) else float(value)
    return out


def gains_in_force(
    parts: Sequence[tuple[FunctionInfo | None, np.ndarray]],
) -> dict[str, float]:
    """Every design constant the run's law uses, by name, as the parameter vectors hold
    them (the emitted default, the scenario's gain rule or the caller's value): each
    ``(info, p)`` a function's (the virtual control, the controller) and its ``p``."""
    physical = Parameters.units()
    out: dict[str, float] = {}
    for info, p in parts:
        if info is not None:
            out.update((n, float(v)) for n, v in zip(info.params.elements, p, strict=True)
                       if n not in physical)  # fmt: skip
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
            f"reference must be a StepSignal, RampHoldSignal, SineSignal or StepSequence, "
            f"got {reference!r}"
        )

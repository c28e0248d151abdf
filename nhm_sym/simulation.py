"""Closed-loop simulation of a plant under a design, through the emitted CasADi functions.

The closed loop is assembled as one CasADi function of ``(t, X)``: the reference
(:mod:`nhm_sym.reference_signals`, in closed form), the controller (``nhm_*_ctrl``),
and the plant (``nhm_*plant*``), with the adaptive estimates as integrated states
after the plant's. Sympy is not used at run time: the right-hand side is the emitted
function, evaluated through CasADi's low-overhead buffer interface (about 1-2 us a
call), so the solvers (``solve_ivp``'s LSODA, Radau and BDF, stepped here; or CasADi's
CVODES) spend their time integrating.

Uncertainty follows Assumption 1: the plant's ``C_i, c_i`` come from
``Parameters.perturbed(friction, leakage)``; the controller's ``p`` vector keeps the
nominal values (``C0i, c0i``, the interval midpoints) and the design's gains.

A run stops, and keeps its data up to that point, when a piston reaches its end stop,
a pressure leaves ``[0, ps]``, or a value stops being finite; ``stop_reason`` says
which and when.
"""

from __future__ import annotations

import json
import math
import sys
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from functools import cache
from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np
import scipy.integrate
import scipy.optimize
from tqdm import tqdm

from . import checked, equilibrium, generated
from .errors import DesignError, DomainError, ParameterError, ShapeError
from .params import Parameters
from .reference_signals import RampHold, Reference, Sine, Step

__all__ = [
    "DESIGNS",
    "METHODS",
    "PAPER_CASES",
    "PLANTS",
    "Case",
    "SimulationResult",
    "SolverStats",
    "describe",
    "read_csv",
    "run_paper_cases",
    "simulate",
    "simulate_report",
]

# --------------------------------------------------------------------------- names

PLANTS: dict[str, str] = {
    "reduced": "nhm_reduced_plant",
    "reduced_lugre": "nhm_reduced_plant_lugre",
    "full": "nhm_plant",
    "full_lugre": "nhm_plant_lugre",
}
"""Plant name -> emitted plant function. The emitted names are accepted as well."""


@dataclass(frozen=True)
class DesignFunctions:
    """The emitted functions of one design: the control law and its virtual controls.

    ``bounds``: the estimates are bounds of ``|Delta|`` (the paper's), so they start >= 0;
    signed estimates (our designs' projected ones) may start anywhere.
    """

    controller: str
    virtual: str | None
    bounds: bool = True


DESIGNS: dict[str, DesignFunctions] = {
    "paper": DesignFunctions("nhm_paper_ctrl", "nhm_paper_virtual"),
    "paper_reduced": DesignFunctions("nhm_paper_reduced_ctrl", "nhm_paper_reduced_virtual"),
    "ours": DesignFunctions("nhm_ctrl", "nhm_virtual", bounds=False),
    "ours_reduced": DesignFunctions("nhm_reduced_ctrl", "nhm_reduced_virtual", bounds=False),
}
"""Design name -> its emitted functions. ``design=None`` runs the plant open loop."""

METHODS: tuple[str, ...] = ("LSODA", "Radau", "BDF", "cvodes")
"""Integrators: the ``solve_ivp`` methods for stiff systems, and CasADi's CVODES."""

BACKENDS: tuple[str, ...] = ("casadi",)
"""Who evaluates the right-hand side: the emitted CasADi functions."""

# --------------------------------------------------------------------------- tolerances

DEFAULT_RTOL = 1e-6
"""Relative tolerance: pressures of ~50 bar to 5 Pa, far below the 10 Pa absolute floor's
effect on the force (A1 * 10 Pa = 0.015 N against 50 N of friction)."""

ATOL_BY_UNIT: dict[str, float] = {"m": 1e-9, "m/s": 1e-8, "Pa": 10.0}
"""Absolute tolerances per state unit (MATH.md section 5: these were needed): 1 nm is
1e-7 of the 10 mm step, 10 nm/s is 1e-7 of its peak speed, 10 Pa is 1e-6 of supply."""

BRISTLE_ATOL = 1e-10
"""LuGre bristle deflection, m: the Coulomb level is C1/sigma0 = 0.5 mm; 1e-10 m resolves
the bristle force sigma0*s to 1e-5 N, well under the 50 N friction."""

ESTIMATE_ATOL_FLOOR = 1.0
"""Adaptive estimates get ``atol = rtol * max(|Dhat0|, 1)`` in their own unit (m/s^2,
Pa/s, ...): their scale is not known up front, so the relative tolerance governs."""

END_STOP_CLEARANCE = 1e-3
"""m. A piston within 1 mm of its end stop stops the run: the chamber there is 1 % of its
mid-stroke volume, the pressure dynamics stiffen as 1/V, and the model has no end-stop
contact force, so what it predicts beyond is not the machine."""

PRESSURE_MARGIN = 1e3
"""Pa (0.01 bar). A pressure within this of 0 or of supply stops the run: outside
``[0, ps]`` the valve flows take square roots of negative numbers, so the solvers cannot
step across the bound, they can only approach it; the margin lets the event fire."""

DEFAULT_SAMPLE_TIME = 1e-3
"""s. Output grid of the result: 1 kHz, 50 samples per 1/L = 50 ms of the paper's gains."""

PROGRESS_DELAY = 3.0
"""s of wall time before the progress bar appears: short runs stay quiet."""

REJECT_RATE = 1e100
"""Stands in for a NaN or infinite right-hand side at a solver's trial point (a pressure
stepped below zero takes sqrt of a negative number): LSODA accepts a step whose error
estimate is NaN, while this finite, enormous rate makes every solver reject the step and
shorten it. Small enough that a step times it cannot overflow."""

STALL_STEP = 1e-12
"""s. An accepted step this short after a non-finite right-hand side means the solver is
shrinking its step towards a rate it cannot integrate (an estimate's rate of -inf while
the states stay finite): the run stops there instead of creeping on forever. The
fastest mode of the plant is ~1e-4 s; no healthy step comes near this."""

MAX_BAD_EVALUATIONS = 500
"""Non-finite right-hand sides in a row, with no step accepted, before a run is given up:
a solver rejecting its way towards a rate it cannot integrate (Radau can loop inside one
step) stops with the cause instead of hanging. A healthy rejection sequence needs tens."""

CVODES_CHUNK = 50
"""Output samples per CVODES call; events are checked between calls on the samples."""

CVODES_MAX_STEPS = 20000
"""CVODES steps per call (one chunk of 50 ms): the paper's case needs at most a few hundred
(about 800 RHS evaluations in its longest run); the cap only bounds a call that is stuck."""

CVODES_PROBE_STEPS = 200
"""Steps allowed per bisection probe: a probe past a bound fails fast instead of creeping."""

CVODES_BISECTIONS = 30
"""Halvings of an interval CVODES failed in: 1 ms / 2^30 = 1 ps, as close to the failure
point as it gets, so an event just before a bound is found."""


# --------------------------------------------------------------------------- functions


@dataclass(frozen=True)
class PortInfo:
    """One port of an emitted function: its name, element names and units."""

    name: str
    elements: tuple[str, ...]
    units: tuple[str, ...]

    @property
    def size(self) -> int:
        return len(self.elements)


@dataclass(frozen=True)
class FunctionInfo:
    """What an emitted function takes and returns (the manifest entry, typed)."""

    name: str
    inputs: tuple[PortInfo, ...]
    params: PortInfo
    defaults: tuple[float, ...]
    outputs: tuple[PortInfo, ...]

    def input(self, name: str) -> PortInfo:
        return next(p for p in self.inputs if p.name == name)

    def output(self, name: str) -> PortInfo:
        return next(p for p in self.outputs if p.name == name)


def _entry(name: str) -> dict[str, Any]:
    """The manifest entry of ``name`` (ports, element names, units, parameter defaults)."""
    return generated.entry(name)


def _function(name: str) -> ca.Function:
    """The emitted CasADi function ``name``, as committed under ``generated/``.

    This is the one place that decides where functions come from.
    """
    return generated.load(name)


@cache
def function_info(name: str) -> FunctionInfo:
    """Ports, element names, units and parameter defaults of an emitted function."""
    e = _entry(name)

    def port(d: Mapping[str, Any]) -> PortInfo:
        return PortInfo(str(d["name"]), tuple(d["elements"]), tuple(d["units"]))

    return FunctionInfo(
        name=name,
        inputs=tuple(port(p) for p in e["inputs"]),
        params=port(e["params"]),
        defaults=tuple(float(v) for v in e["params"]["defaults"]),
        outputs=tuple(port(p) for p in e["outputs"]),
    )


def param_vector(
    info: FunctionInfo, params: Parameters, gains: Mapping[str, float] | None = None
) -> np.ndarray:
    """``p`` of ``info``: physical values from ``params``, design constants from ``gains``.

    Design constants not in ``gains`` keep the emitted defaults.
    """
    gains = dict(gains or {})
    physical = Parameters.units()
    out = []
    for name, default in zip(info.params.elements, info.defaults, strict=True):
        if name in gains:
            out.append(float(gains.pop(name)))
        elif name in physical:
            out.append(params.value(name))
        else:
            out.append(default)
    if gains:
        raise ParameterError(
            f"{info.name}: unknown design constant(s) {sorted(gains)}; it takes "
            f"{[n for n in info.params.elements if n not in physical]}"
        )
    return np.array(out, dtype=float)


# --------------------------------------------------------------------------- results


@dataclass(frozen=True)
class SolverStats:
    """Cost of a run: right-hand-side and Jacobian evaluations, LU factorizations, wall time.

    ``wall_time`` is the integration, s; ``setup_time`` what came before it (assembling
    the closed loop, the hold equilibrium), s.
    """

    rhs_evaluations: int
    jacobian_evaluations: int
    lu_decompositions: int
    wall_time: float
    setup_time: float = 0.0


@dataclass(frozen=True)
class Case:
    """A named scenario: the plant's leakage off nominal by ``leakage``, adaptation on/off."""

    label: str
    leakage: float
    adaptive: bool
    friction: float = 0.0


PAPER_STEP = Step(amplitude=0.01)
"""The paper's reference: a 10 mm step (section IV), through (a/(s+a))^4 with a = 20 rad/s."""

PAPER_CASES: tuple[Case, ...] = (
    Case("leakage known", 0.0, True),
    Case("+10 % leakage, adaptive", 0.10, True),
    Case("+1 % leakage, non-adaptive", 0.01, False),
)
"""The three cases of the paper's Fig. 4 (section IV)."""

_GROUPS = ("states", "estimates", "inputs", "errors", "virtual", "reference")


@dataclass(frozen=True, eq=False)
class SimulationResult:
    """Every signal of a run on its output grid, with element names from the manifest.

    Arrays are read-only, shape ``(len(t), n)`` per group. ``stop_reason`` is None when
    the run reached ``t_end``, otherwise a sentence naming the cause and the time.
    """

    t: np.ndarray
    states: np.ndarray
    estimates: np.ndarray
    inputs: np.ndarray
    errors: np.ndarray
    virtual: np.ndarray
    reference: np.ndarray
    names: Mapping[str, tuple[str, ...]]
    units: Mapping[str, tuple[str, ...]]
    stop_reason: str | None
    stop_time: float | None
    stats: SolverStats
    meta: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        for g in ("t", *_GROUPS):
            arr = getattr(self, g)
            arr.setflags(write=False)
        for g in _GROUPS:
            arr = getattr(self, g)
            if arr.shape != (len(self.t), len(self.names[g])):
                raise ShapeError(
                    f"SimulationResult.{g}: shape {arr.shape}, expected "
                    f"({len(self.t)}, {len(self.names[g])})"
                )

    @property
    def completed(self) -> bool:
        """Whether the run reached ``t_end``."""
        return self.stop_reason is None

    def columns(self) -> tuple[str, ...]:
        """Column names of :meth:`table`: ``t`` then every group's elements."""
        return ("t",) + tuple(n for g in _GROUPS for n in self.names[g])

    def table(self) -> np.ndarray:
        """Every signal side by side, columns as :meth:`columns`."""
        return np.column_stack([self.t] + [getattr(self, g) for g in _GROUPS])

    def __getitem__(self, name: str) -> np.ndarray:
        """One signal by element name (``result["y1"]``, ``result["e3"]``, ``result["t"]``)."""
        if name == "t":
            return self.t
        for g in _GROUPS:
            if name in self.names[g]:
                block: np.ndarray = getattr(self, g)
                return block[:, self.names[g].index(name)]
        raise KeyError(f"no signal {name!r}; known: {list(self.columns())}")

    def to_csv(self, path: str | Path, timings: bool = True) -> Path:
        """Write every signal as CSV; header of element names, metadata as ``#`` lines.

        ``timings=False`` writes the wall and setup times as 0, so that a committed CSV
        changes only when the simulation does.
        """
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        stats = vars(self.stats) if timings else {**vars(self.stats), "wall_time": 0.0,
                                                   "setup_time": 0.0}  # fmt: skip
        meta = {
            "names": {g: list(self.names[g]) for g in _GROUPS},
            "units": {g: list(self.units[g]) for g in _GROUPS},
            "stop_reason": self.stop_reason,
            "stop_time": self.stop_time,
            "stats": stats,
            "meta": dict(self.meta),
        }
        with path.open("w") as fh:
            fh.write("# nhm-sym simulation\n")
            fh.write("# meta: " + json.dumps(meta, sort_keys=True) + "\n")
            fh.write(",".join(self.columns()) + "\n")
            # %.17g round-trips every double exactly
            np.savetxt(fh, self.table(), fmt="%.17g", delimiter=",")
        return path

    def summary(self) -> dict[str, float | str | None]:
        """Final errors, peak pressures, final estimates and how the run ended."""
        out: dict[str, float | str | None] = {"stop_reason": self.stop_reason}
        out["t_last"] = float(self.t[-1])
        for n in self.names["errors"]:
            out[f"{n}_final"] = float(self[n][-1])
            out[f"{n}_peak"] = float(np.max(np.abs(self[n])))
        for n, unit in zip(self.names["states"], self.units["states"], strict=True):
            if unit == "Pa":
                out[f"{n}_max"] = float(np.max(self[n]))
                out[f"{n}_min"] = float(np.min(self[n]))
        for n in self.names["estimates"]:
            out[f"{n}_final"] = float(self[n][-1])
        return out


def read_csv(path: str | Path) -> SimulationResult:
    """Read a file written by :meth:`SimulationResult.to_csv`."""
    path = Path(path)
    with path.open() as fh:
        first = fh.readline()
        second = fh.readline()
        header = fh.readline().strip().split(",")
        if not first.startswith("# nhm-sym simulation") or not second.startswith("# meta: "):
            raise ShapeError(f"{path}: not an nhm-sym simulation CSV")
        meta = json.loads(second[len("# meta: ") :])
        data = np.loadtxt(fh, delimiter=",", ndmin=2)
    names = {g: tuple(meta["names"][g]) for g in _GROUPS}
    expected = ["t"] + [n for g in _GROUPS for n in names[g]]
    if header != expected:
        raise ShapeError(f"{path}: header {header} does not match its metadata {expected}")
    if data.shape[1] != len(header):
        raise ShapeError(f"{path}: {data.shape[1]} columns for {len(header)} names")
    cols, k = {}, 1
    for g in _GROUPS:
        cols[g] = data[:, k : k + len(names[g])].copy()
        k += len(names[g])
    return SimulationResult(
        t=data[:, 0].copy(),
        **cols,
        names=names,
        units={g: tuple(meta["units"][g]) for g in _GROUPS},
        stop_reason=meta["stop_reason"],
        stop_time=meta["stop_time"],
        stats=SolverStats(**meta["stats"]),
        meta=meta["meta"],
    )


# --------------------------------------------------------------------------- closed loop


@dataclass(frozen=True)
class _Loop:
    """The assembled closed loop ``X' = mask * F(t, X, pp, pc)`` and its outputs."""

    plant: FunctionInfo
    controller: FunctionInfo | None
    virtual: FunctionInfo | None
    names: tuple[str, ...]
    units: tuple[str, ...]
    n_plant: int
    rhs: ca.Function
    jac: ca.Function
    outputs: ca.Function
    output_names: Mapping[str, tuple[str, ...]]
    output_units: Mapping[str, tuple[str, ...]]


def _assemble(
    plant: FunctionInfo,
    controller: FunctionInfo | None,
    virtual: FunctionInfo | None,
    reference: Reference,
    pv: np.ndarray,
    spool_limit: float | None = None,
) -> _Loop:
    """Compose plant and controller into one function of ``(t, X, pp, pc, mask)``.

    ``pc`` is the controller's ``p`` vector, or the held spool in open loop. MX
    composition then ``expand()`` gives a flat SX function whatever the loaded type.
    ``spool_limit`` (m) saturates the spool the plant sees, as the valve's stroke does.
    """
    x_port = plant.inputs[0]
    n_plant = x_port.size
    est: tuple[str, ...] = ()
    n_ref = 0
    if controller is not None:
        est = controller.input("dhat").elements
        n_ref = controller.input("r").size - 1
    nX = n_plant + len(est)
    fp = _function(plant.name)
    t = ca.MX.sym("t")
    X = ca.MX.sym("X", nX)
    pp = ca.MX.sym("pp", plant.params.size)
    mask = ca.MX.sym("mask", nX)
    x = X[:n_plant]
    if controller is None:
        pc = ca.MX.sym("pc", plant.inputs[1].size)
        u = pc
        dd = ca.MX(0, 1)
        r = reference.casadi(t, 0)
        e = ca.MX(0, 1)
        xd = ca.MX(0, 1)
    else:
        fc = _function(controller.name)
        pc = ca.MX.sym("pc", controller.params.size)
        measured = [
            x_port.elements.index(n) for n in controller.input(controller.inputs[0].name).elements
        ]
        xm = ca.vertcat(*[x[i] for i in measured])
        r = reference.casadi(t, n_ref)
        dhat = X[n_plant:]
        u, dd, e = fc(xm, r, dhat, pc)
        if virtual is not None:
            xd = _function(virtual.name)(xm, r, dhat, ca.DM(pv))
        else:
            xd = ca.MX(0, 1)
    if spool_limit is not None:
        u = ca.fmin(ca.fmax(u, -spool_limit), spool_limit)
    xdot = fp(x, u, pp)
    F = mask * ca.vertcat(xdot, dd)
    args = [t, X, pp, pc, mask]
    rhs = ca.Function("nhm_closed_loop", args, [F]).expand()
    jac = ca.Function("nhm_closed_loop_jac", args, [ca.densify(ca.jacobian(F, X))]).expand()
    outputs = ca.Function("nhm_closed_loop_out", [t, X, pp, pc], [r, u, e, xd]).expand()
    names = x_port.elements + est
    units = x_port.units + tuple(_estimate_unit(controller, n) for n in est)
    ref_names = tuple(f"r_d{i}" for i in range(n_ref + 1))
    ref_units = tuple("m" if i == 0 else f"m/s^{i}" for i in range(n_ref + 1))
    out_names: dict[str, tuple[str, ...]] = {
        "reference": ref_names,
        "inputs": plant.inputs[1].elements,
        "errors": controller.output("e").elements if controller else (),
        "virtual": virtual.output("xd").elements if virtual else (),
    }
    out_units: dict[str, tuple[str, ...]] = {
        "reference": ref_units,
        "inputs": plant.inputs[1].units,
        "errors": controller.output("e").units if controller else (),
        "virtual": virtual.output("xd").units if virtual else (),
    }
    return _Loop(plant, controller, virtual, names, units, n_plant, rhs, jac, outputs,
                 out_names, out_units)  # fmt: skip


def _estimate_unit(controller: FunctionInfo | None, name: str) -> str:
    assert controller is not None
    port = controller.input("dhat")
    return port.units[port.elements.index(name)]


class _Evaluator:
    """Calls a CasADi function through its buffer: numpy in, numpy out, no per-call allocation."""

    def __init__(self, f: ca.Function, fixed: Sequence[np.ndarray]) -> None:
        buf: Any  # casadi's stub wants a byte size the binding does not take
        buf, self._eval = f.buffer()
        self._buf = buf
        self._t = np.zeros(1)
        self._x = np.zeros(f.size1_in(1))
        self._fixed = [np.ascontiguousarray(a, dtype=float) for a in fixed]
        for i, a in enumerate([self._t, self._x, *self._fixed]):
            self._buf.set_arg(i, a.data)
        self._out = np.zeros(f.nnz_out(0))
        self._buf.set_res(0, self._out.data)
        self.calls = 0

    def __call__(self, t: float, x: np.ndarray) -> np.ndarray:
        self._t[0] = t
        self._x[:] = x
        self._eval()
        self.calls += 1
        return self._out.copy()


@dataclass(frozen=True)
class _Event:
    """A terminal event: ``g(y) > 0`` inside, ``<= 0`` stops; ``describe`` words the cause."""

    g: Callable[[np.ndarray], float]
    describe: Callable[[np.ndarray], str]


def _events(
    names: Sequence[str], units: Sequence[str], params: Parameters, all_names: Sequence[str]
) -> list[_Event]:
    """End stops of the pistons, pressures near 0 or supply, non-finite values (last).

    ``names``, ``units``: the plant's states; ``all_names``: every integrated state.
    """
    out: list[_Event] = []
    ps = params.ps
    for i, (n, un) in enumerate(zip(names, units, strict=True)):
        if n in ("y1", "y2"):
            limit = params.value("y0" + n[1]) - END_STOP_CLEARANCE

            def g_end(y: np.ndarray, i: int = i, limit: float = limit) -> float:
                return float(limit - abs(y[i]))

            def d_end(y: np.ndarray, i: int = i, n: str = n, limit: float = limit) -> str:
                side = "+" if y[i] > 0 else "-"
                return (
                    f"piston {n} at its end stop ({n} = {y[i] * 1e3:.2f} mm, "
                    f"{side}{limit * 1e3:.0f} mm is {END_STOP_CLEARANCE * 1e3:g} mm from the stop)"
                )

            out.append(_Event(g_end, d_end))
        elif un == "Pa":

            def g_low(y: np.ndarray, i: int = i) -> float:
                return float(y[i] - PRESSURE_MARGIN)

            def d_low(y: np.ndarray, i: int = i, n: str = n) -> str:
                return f"pressure {n} below zero ({n} = {y[i] / 1e5:.4f} bar)"

            def g_high(y: np.ndarray, i: int = i) -> float:
                return float(ps - PRESSURE_MARGIN - y[i])

            def d_high(y: np.ndarray, i: int = i, n: str = n) -> str:
                return f"pressure {n} above supply ({n} = {y[i] / 1e5:.4f} bar > {ps / 1e5:g} bar)"

            out += [_Event(g_low, d_low), _Event(g_high, d_high)]

    def g_finite(y: np.ndarray) -> float:
        return 1.0 if bool(np.all(np.isfinite(y))) else -1.0

    def d_finite(y: np.ndarray) -> str:
        bad = [n for n, v in zip(all_names, y, strict=True) if not math.isfinite(v)]
        return f"non-finite value in {', '.join(bad) or 'the state'}"

    out.append(_Event(g_finite, d_finite))
    return out


def _check_inside(events: Sequence[_Event], x0: np.ndarray) -> None:
    """The initial state must be strictly inside every event's region, or no event could fire."""
    for ev in events:
        if not ev.g(x0) > 0:
            raise DomainError(f"initial state outside the simulation domain: {ev.describe(x0)}")


def _atol(
    names: Sequence[str], units: Sequence[str], n_plant: int, x0: np.ndarray, rtol: float
) -> np.ndarray:
    out = np.empty(len(names))
    for i, (n, un) in enumerate(zip(names, units, strict=True)):
        if i >= n_plant:
            out[i] = rtol * max(abs(x0[i]), ESTIMATE_ATOL_FLOOR)
        elif n in ("s1", "s2"):
            out[i] = BRISTLE_ATOL
        elif un in ATOL_BY_UNIT:
            out[i] = ATOL_BY_UNIT[un]
        else:
            raise ParameterError(f"no absolute tolerance for state {n!r} [{un}]")
    return out


# --------------------------------------------------------------------------- integration


@dataclass(frozen=True)
class _Run:
    """Raw integration output: samples, how it ended, cost."""

    t: np.ndarray
    X: np.ndarray  # (len(t), nX)
    stop_reason: str | None
    stop_time: float | None
    stats: SolverStats


def _progress(t_end: float, progress: bool | None) -> tqdm:
    # disable=None: tqdm shows the bar only on a TTY
    return tqdm(total=t_end, unit="s", unit_scale=False, delay=PROGRESS_DELAY,
                disable=None if progress is None else not progress, leave=False,
                bar_format="{l_bar}{bar}| {n:.4g} of {total:.4g} s simulated [{elapsed}]",
                file=sys.stderr)  # fmt: skip


_SOLVERS: dict[str, type[scipy.integrate.OdeSolver]] = {
    "LSODA": scipy.integrate.LSODA,
    "Radau": scipy.integrate.Radau,
    "BDF": scipy.integrate.BDF,
}


class _Rhs:
    """The right-hand side as the scipy solvers call it, counting and guarding.

    A non-finite rate at a trial point (past a bound) is replaced by
    :data:`REJECT_RATE` so that the step is rejected; the first occurrence is kept
    for the stop message. A non-finite Jacobian entry (``d sqrt(p)/dp`` at ``p = 0``)
    becomes 0: an inexact Jacobian only slows Newton down.
    """

    def __init__(self, loop: _Loop, fixed: list[np.ndarray]) -> None:
        self.f = _Evaluator(loop.rhs, fixed)
        self.jf = _Evaluator(loop.jac, fixed)
        self.names = loop.names
        self.bad: tuple[float, list[str]] | None = None
        self.bad_in_a_row = 0

    def __call__(self, t: float, y: np.ndarray) -> np.ndarray:
        out = self.f(t, y)
        finite = np.isfinite(out)
        if not np.all(finite):
            self.bad_in_a_row += 1
            if self.bad_in_a_row > MAX_BAD_EVALUATIONS:
                raise ArithmeticError(
                    f"{MAX_BAD_EVALUATIONS} non-finite right-hand sides in a row near t = {t:.4f} s"
                )
            if self.bad is None:
                self.bad = (
                    t,
                    [f"d{n}" for n, ok in zip(self.names, finite, strict=True) if not ok],
                )
            out[~finite] = REJECT_RATE
        return out

    def jac(self, t: float, y: np.ndarray) -> np.ndarray:
        n = len(y)
        J = self.jf(t, y).reshape((n, n), order="F")
        J[~np.isfinite(J)] = 0.0
        return J


def _locate(ev: _Event, sol: Any, t_old: float, t_new: float) -> float:
    """Where ``ev.g`` crosses zero on the step's dense output (brentq, as ``solve_ivp``)."""
    ga, gb = ev.g(sol(t_old)), ev.g(sol(t_new))
    if not (ga > 0 and gb <= 0 and math.isfinite(gb)):
        return t_new  # the interpolant disagrees with the step's end points: take the end
    return float(scipy.optimize.brentq(lambda tt: ev.g(sol(tt)), t_old, t_new, xtol=1e-14))


def _integrate_scipy(
    loop: _Loop, fixed: list[np.ndarray], x0: np.ndarray, t_end: float, grid: np.ndarray,
    events: list[_Event], method: str, rtol: float, atol: np.ndarray, jacobian: bool,
    progress: bool | None,
) -> _Run:  # fmt: skip
    """Step a ``solve_ivp`` solver (LSODA, Radau, BDF) by hand, sampling its dense output.

    This is ``solve_ivp``'s own loop with terminal events, written out so that a run
    keeps its samples when a step raises (an overflow in an LU factorization) and
    stops on a non-finite state, which ``solve_ivp`` can do neither of.
    """
    start = time.perf_counter()
    rhs = _Rhs(loop, fixed)
    solver = _SOLVERS[method](rhs, 0.0, x0, t_end, rtol=rtol, atol=atol,
                              jac=rhs.jac if jacobian else None)  # fmt: skip
    ts, Xs = [0.0], [x0.copy()]
    last = (0.0, x0.copy())  # the latest accepted state
    g = [ev.g(x0) for ev in events]
    k = 1  # next output sample
    reason: str | None = None
    stop: float | None = None
    bar = _progress(t_end, progress)
    try:
        while reason is None and solver.status == "running":
            try:
                # overflow past a bound is handled by the checks below, not worth a warning
                with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
                    message = solver.step()
            except (ValueError, ArithmeticError, np.linalg.LinAlgError) as err:
                reason = _failure(method, last[0], str(err), rhs)
                break
            if solver.status == "failed":
                reason = _failure(method, last[0], str(message), rhs)
                break
            t_old, t_new, y = float(solver.t_old), float(solver.t), solver.y
            if not np.all(np.isfinite(y)):
                reason = f"{events[-1].describe(y)} at t = {t_new:.4f} s"
                stop = t_new
                if last[0] > ts[-1]:  # the data end at the last finite state
                    ts.append(last[0])
                    Xs.append(last[1])
                break
            last = (t_new, y.copy())
            rhs.bad_in_a_row = 0
            if rhs.bad is not None and t_new - t_old < STALL_STEP:
                reason = _failure(method, t_new, "the step collapsed below 1e-12 s", rhs)
                stop = t_new
                break
            sol = solver.dense_output()
            g_new = [ev.g(y) for ev in events]
            hits = [(_locate(ev, sol, t_old, t_new), i) for i, ev in enumerate(events)
                    if g[i] > 0 and not g_new[i] > 0]  # fmt: skip
            t_cut = min(hits)[0] if hits else t_new
            j = k
            while j < len(grid) and grid[j] <= t_cut:
                j += 1
            if j > k:
                ts.extend(float(v) for v in grid[k:j])
                Xs.extend(np.atleast_2d(sol(grid[k:j]).T))
                k = j
            if hits:
                te, i = min(hits)
                ye = sol(te)
                if te > ts[-1]:
                    ts.append(te)
                    Xs.append(ye)
                reason, stop = f"{events[i].describe(ye)} at t = {te:.4f} s", te
            g = g_new
            bar.update(t_new - bar.n)
    finally:
        bar.close()
    if reason is not None and stop is None:  # a failure: keep the last accepted state
        stop = last[0]
        if last[0] > ts[-1]:
            ts.append(last[0])
            Xs.append(last[1])
    stats = SolverStats(rhs.f.calls, rhs.jf.calls, int(getattr(solver, "nlu", 0)),
                        time.perf_counter() - start)  # fmt: skip
    return _Run(np.array(ts), np.array(Xs), reason, stop, stats)


def _failure(method: str, t: float, message: str, rhs: _Rhs) -> str:
    """Why a solver stopped: non-finite rates if it met any, else its own message."""
    if rhs.bad is not None:
        tb, names = rhs.bad
        return (
            f"non-finite value in {', '.join(names)} (the right-hand side, first at a trial "
            f"point t = {tb:.4f} s); {method} stopped at t = {t:.4f} s: {message}"
        )
    return f"{method} failed at t = {t:.4f} s: {message}"


class _Cvodes:
    """CVODES on the state scaled by ``atol``, in a time scaled to the interval.

    CasADi's CVODES takes one scalar ``abstol``: integrating ``X / atol`` with
    ``abstol = 1`` gives each state its own absolute tolerance. Time is
    ``t = t0 + h tau``, ``tau in [0, 1]``, with ``t0`` and ``h`` parameters, so two
    integrators serve every interval: one over a chunk of ``CVODES_CHUNK`` samples
    and one over a single interval.
    """

    def __init__(
        self, loop: _Loop, fixed: list[np.ndarray], scale: np.ndarray, rtol: float
    ) -> None:
        nX = len(scale)
        xs, tau = ca.MX.sym("xs", nX), ca.MX.sym("tau")
        t0, h = ca.MX.sym("t0"), ca.MX.sym("h")
        par = ca.MX.sym("par", sum(a.size for a in fixed))
        split, k = [], 0
        for a in fixed:
            split.append(par[k : k + a.size])
            k += a.size
        ode = h * loop.rhs(t0 + h * tau, xs * scale, *split) / scale
        dae = {"x": xs, "t": tau, "p": ca.vertcat(t0, h, par), "ode": ode}
        # Warnings off: a NaN at a trial point past a bound is a recoverable failure
        # (CVODES shortens the step); how a run ends is reported in stop_reason.
        opts = {"abstol": 1.0, "reltol": rtol, "max_num_steps": CVODES_MAX_STEPS,
                "show_eval_warnings": False, "disable_internal_warnings": True}  # fmt: skip
        chunk = [(i + 1) / CVODES_CHUNK for i in range(CVODES_CHUNK)]
        self._chunk = ca.integrator("nhm_cvodes_chunk", "cvodes", dae, 0.0, chunk, opts)
        self._one = ca.integrator("nhm_cvodes_one", "cvodes", dae, 0.0, [1.0], opts)
        probe = {**opts, "max_num_steps": CVODES_PROBE_STEPS}
        self._probe = ca.integrator("nhm_cvodes_probe", "cvodes", dae, 0.0, [1.0], probe)
        self._p = np.concatenate(fixed)
        self._scale = scale
        self.counts = np.zeros(3, dtype=int)  # RHS, Jacobian, linear-solver setups

    def _call(self, F: ca.Function, x: np.ndarray, t0: float, h: float) -> np.ndarray:
        try:
            res = F(x0=x / self._scale, p=np.concatenate([[t0, h], self._p]))
        finally:
            st = F.stats()
            self.counts += [int(st.get("nfevals", 0)), int(st.get("n_call_jacF", 0)),
                            int(st.get("nlinsetups", 0))]  # fmt: skip
        xf: np.ndarray = np.array(res["xf"]).T * self._scale
        return xf

    def run(
        self, x: np.ndarray, times: np.ndarray
    ) -> tuple[list[tuple[float, np.ndarray]], str | None]:
        """``(t, x)`` at ``times[1:]`` from ``x`` at ``times[0]``; on failure, up to it.

        After a failure the failed interval is bisected ``CVODES_BISECTIONS`` times, so
        the samples come as close to where CVODES stopped as it can integrate (an event
        just before a bound is then found between them).
        """
        t0, n = float(times[0]), len(times) - 1
        uniform = np.allclose(np.diff(times), (times[-1] - t0) / n, rtol=1e-9, atol=0.0)
        if n == CVODES_CHUNK and uniform:
            try:
                block = self._call(self._chunk, x, t0, float(times[-1] - t0))
                return [(float(t), xb) for t, xb in zip(times[1:], block, strict=True)], None
            except RuntimeError:
                pass  # redo sample by sample, below
        out: list[tuple[float, np.ndarray]] = []
        for a, b in zip(times[:-1], times[1:], strict=True):
            try:
                x = self._call(self._one, x, float(a), float(b - a))[0]
            except RuntimeError as err:
                out += self._approach(x, float(a), float(b))
                return out, str(err).strip().splitlines()[-1]
            out.append((float(b), x))
        return out, None

    def _approach(self, x: np.ndarray, lo: float, hi: float) -> list[tuple[float, np.ndarray]]:
        out = []
        for _ in range(CVODES_BISECTIONS):
            mid = 0.5 * (lo + hi)
            try:
                x = self._call(self._probe, x, lo, mid - lo)[0]
            except RuntimeError:
                hi = mid
                continue
            out.append((mid, x))
            lo = mid
        return out


def _crossing(
    events: Sequence[_Event], t_a: float, x_a: np.ndarray, t_b: float, x_b: np.ndarray
) -> tuple[float, np.ndarray, str] | None:
    """The first event whose ``g`` turns ``<= 0`` at ``x_b``, located by linear interpolation."""
    for ev in events:
        gb = ev.g(x_b)
        if gb > 0:
            continue
        if not math.isfinite(gb) or not np.all(np.isfinite(x_b)):
            return t_b, x_b, ev.describe(x_b)
        ga = ev.g(x_a)
        w = ga / (ga - gb) if ga != gb else 1.0
        xe = x_a + w * (x_b - x_a)
        return t_a + w * (t_b - t_a), xe, ev.describe(xe)
    return None


def _integrate_cvodes(
    loop: _Loop, fixed: list[np.ndarray], x0: np.ndarray, t_end: float, grid: np.ndarray,
    events: list[_Event], rtol: float, atol: np.ndarray, progress: bool | None,
) -> _Run:  # fmt: skip
    """CVODES, ``CVODES_CHUNK`` output samples per call; events checked on the samples.

    Event times are located by linear interpolation between the two samples that
    bracket the crossing (to within ``sample_time``; ``solve_ivp`` does better).
    """
    start = time.perf_counter()
    cv = _Cvodes(loop, fixed, atol, rtol)
    bar = _progress(t_end, progress)
    ts, Xs = [0.0], [x0.copy()]
    reason: str | None = None
    stop: float | None = None
    i = 0
    try:
        while i < len(grid) - 1 and reason is None:
            n = min(CVODES_CHUNK, len(grid) - 1 - i)
            samples, failure = cv.run(Xs[-1], grid[i : i + n + 1])
            for tb, xb in samples:
                hit = _crossing(events, ts[-1], Xs[-1], tb, xb)
                if hit is not None:
                    te, xe, what = hit
                    ts.append(te)
                    Xs.append(xe)
                    stop, reason = te, f"{what} at t = {te:.4f} s"
                    break
                ts.append(tb)
                Xs.append(xb)
            if reason is None and failure is not None:
                stop = ts[-1]
                reason = f"cvodes failed after t = {stop:.6f} s: {failure}"
            bar.update(ts[-1] - bar.n)
            i += n
    finally:
        bar.close()
    wall = time.perf_counter() - start
    c = cv.counts
    stats = SolverStats(int(c[0]), int(c[1]), int(c[2]), wall)
    return _Run(np.array(ts), np.array(Xs), reason, stop, stats)


# --------------------------------------------------------------------------- public API


def _resolve_plant(plant: str) -> str:
    if plant in PLANTS:
        return PLANTS[plant]
    if plant in PLANTS.values():
        return plant
    raise ParameterError(
        f"unknown plant {plant!r}; known: {sorted(PLANTS)} or {sorted(PLANTS.values())}"
    )


def _vector(name: str, value: Sequence[float], size: int, names: Sequence[str]) -> np.ndarray:
    try:
        arr = np.asarray(value, dtype=float).reshape(-1)
    except (TypeError, ValueError) as err:
        raise ShapeError(f"{name} is not numeric: {err}") from None
    if arr.shape != (size,):
        raise ShapeError(f"{name} must have {size} entries ({', '.join(names)}), got {arr.size}")
    for i, v in enumerate(arr):
        if not math.isfinite(v):
            raise DomainError(f"{name}[{i}] ({names[i]}) = {v} is not finite")
    return arr


def _real(name: str, value: float, lo: float | None = None, lo_open: bool = True) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ParameterError(f"{name} = {value!r} must be a finite real number")
    if lo is not None and not (value > lo if lo_open else value >= lo):
        raise ParameterError(f"{name} = {value!r} must be {'>' if lo_open else '>='} {lo}")
    return float(value)


def simulate(
    plant: str = "reduced_lugre",
    design: str | None = "paper_reduced",
    reference: Reference = PAPER_STEP,
    t_end: float = 3.0,
    *,
    leakage: float = 0.0,
    friction: float = 0.0,
    adaptive: bool = True,
    params: Parameters | None = None,
    gains: Mapping[str, float] | None = None,
    x0: Sequence[float] | None = None,
    dhat0: Sequence[float] | None = None,
    spool: Sequence[float] | None = None,
    spool_limit: float | None = None,
    frozen: Sequence[str] = (),
    method: str = "LSODA",
    backend: str = "casadi",
    rtol: float = DEFAULT_RTOL,
    sample_time: float = DEFAULT_SAMPLE_TIME,
    jacobian: bool = True,
    progress: bool | None = None,
    label: str = "",
) -> SimulationResult:
    """Simulate ``plant`` under ``design`` tracking ``reference`` for ``t_end`` seconds.

    Parameters
    ----------
    plant : str
        ``"reduced"``, ``"reduced_lugre"``, ``"full"``, ``"full_lugre"`` (or the emitted
        name, ``"nhm_reduced_plant_lugre"``...).
    design : str or None
        A key of :data:`DESIGNS`; None runs the plant open loop with ``spool`` held.
    reference : Step, RampHold or Sine
        Evaluated with as many derivatives as the design's ``r`` port takes.
    t_end : float
        s, > 0.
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
    spool_limit : float, optional
        m, > 0: the plant's valve stroke, the spool it sees is saturated at +-spool_limit
        (``Parameters.xv_max`` is 1 mm). None, the default, is the paper's model: no limit.
    frozen : sequence of str
        Plant states whose derivatives are set to zero (held at ``x0``).
    method : {"LSODA", "Radau", "BDF", "cvodes"}
        ``solve_ivp`` method, or CasADi's CVODES integrator.
    backend : {"casadi"}
        Who evaluates the right-hand side.
    rtol : float
        Relative tolerance; absolute tolerances are per state (:data:`ATOL_BY_UNIT`).
    sample_time : float
        s, spacing of the output grid.
    jacobian : bool
        Give the implicit solvers the exact CasADi Jacobian (else they difference).
    progress : bool or None
        Progress bar after :data:`PROGRESS_DELAY` s of wall time: None shows it on a TTY.
    label : str
        Stored in ``meta``.

    Returns
    -------
    SimulationResult
        ``stop_reason`` is None if ``t_end`` was reached.

    Raises
    ------
    ParameterError, ShapeError, DomainError, DesignError
        On invalid arguments, before anything is integrated.
    """
    started = time.perf_counter()
    plant_fn = _resolve_plant(plant)
    _check_options(design, method, backend, reference)
    t_end = _real("t_end", t_end, 0.0)
    leakage = _real("leakage", leakage, -1.0)
    friction = _real("friction", friction, -1.0)
    rtol = _real("rtol", rtol, 0.0)
    if not rtol < 1:
        raise ParameterError(f"rtol = {rtol!r} must be < 1")
    sample_time = _real("sample_time", sample_time, 0.0)
    if sample_time > t_end:
        raise ParameterError(f"sample_time = {sample_time!r} s is longer than t_end = {t_end!r} s")
    nominal = params or Parameters()
    actual = nominal.perturbed(friction=friction, leakage=leakage)

    pinfo = function_info(plant_fn)
    cinfo = vinfo = None
    if design is not None:
        fns = DESIGNS[design]
        cinfo = function_info(fns.controller)
        vinfo = function_info(fns.virtual) if fns.virtual else None
        _check_compatible(design, cinfo, pinfo)
    pp = param_vector(pinfo, actual)
    # the same rules the emitted C applies: a gain of -1 or a NaN must not run silently
    checked.check_params(pinfo.name, pinfo.params.elements, pp, _entry(pinfo.name)["source"])
    pv = param_vector(vinfo, nominal, gains) if vinfo is not None else np.zeros(0)
    bounds = design is not None and DESIGNS[design].bounds
    x_init, pc, d_init = _initial(
        pinfo, cinfo, actual, nominal, reference.start, x0, dhat0, spool, gains, bounds
    )
    if cinfo is not None:
        checked.check_params(cinfo.name, cinfo.params.elements, pc, _entry(cinfo.name)["source"])
    if spool_limit is not None:
        spool_limit = _real("spool_limit", spool_limit, 0.0)
    loop = _assemble(pinfo, cinfo, vinfo, reference, pv, spool_limit)
    X0 = np.concatenate([x_init, d_init])
    mask = _mask(pinfo, loop, frozen, adaptive)
    x_port = pinfo.inputs[0]
    events = _events(x_port.elements, x_port.units, actual, loop.names)
    _check_inside(events, x_init)
    atol = _atol(loop.names, loop.units, loop.n_plant, X0, rtol)
    grid = _grid(t_end, sample_time)
    fixed = [pp, pc, mask]
    setup = time.perf_counter() - started
    d0 = _Evaluator(loop.rhs, fixed)(0.0, X0)
    if not np.all(np.isfinite(d0)):
        # nothing can be integrated from here; say which rates and stop at once
        bad = [f"d{n}" for n, v in zip(loop.names, d0, strict=True) if not math.isfinite(v)]
        why = f"non-finite value in {', '.join(bad)} at t = 0.0000 s"
        run = _Run(np.array([0.0]), X0[None, :], why, 0.0, SolverStats(1, 0, 0, 0.0))
    elif method == "cvodes":
        run = _integrate_cvodes(loop, fixed, X0, t_end, grid, events, rtol, atol, progress)
    else:
        run = _integrate_scipy(
            loop, fixed, X0, t_end, grid, events, method, rtol, atol, jacobian, progress
        )
    run = _Run(run.t, run.X, run.stop_reason, run.stop_time, replace(run.stats, setup_time=setup))
    return _result(loop, run, pp, pc, {
        "plant": plant_fn, "design": design, "reference": repr(reference), "t_end": t_end,
        "leakage": leakage, "friction": friction, "adaptive": adaptive, "method": method,
        "backend": backend, "rtol": rtol, "jacobian": jacobian, "frozen": list(frozen),
        "label": label,
    })  # fmt: skip


def _check_options(design: str | None, method: str, backend: str, reference: Any) -> None:
    if design is not None and design not in DESIGNS:
        raise DesignError(f"unknown design {design!r}; known: {sorted(DESIGNS)}")
    if method not in METHODS:
        raise ParameterError(f"unknown method {method!r}; known: {list(METHODS)}")
    if backend not in BACKENDS:
        raise ParameterError(f"unknown backend {backend!r}; known: {list(BACKENDS)}")
    if method == "cvodes" and backend != "casadi":
        raise ParameterError(f"method 'cvodes' integrates CasADi functions; backend {backend!r}")
    if not isinstance(reference, (Step, RampHold, Sine)):
        raise ParameterError(f"reference must be a Step, RampHold or Sine, got {reference!r}")


def _initial(
    pinfo: FunctionInfo, cinfo: FunctionInfo | None, actual: Parameters, nominal: Parameters,
    position: float, x0: Sequence[float] | None, dhat0: Sequence[float] | None,
    spool: Sequence[float] | None, gains: Mapping[str, float] | None, bounds: bool,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:  # fmt: skip
    """Initial plant state, the ``pc`` vector (controller parameters or held spool), estimates.

    The default initial state is the *plant's* hold equilibrium (its actual leakage),
    the rest state a machine would be in before the run starts; for a law that holds an
    internal preload (a parameter ``Fpre``, N) the springs already carry it, so the run
    does not start with a step in the squeeze set point.
    """
    x_port, u_port = pinfo.inputs[0], pinfo.inputs[1]
    hold = None
    if x0 is None or (cinfo is None and spool is None):
        preload = 0.0
        if cinfo is not None and "Fpre" in cinfo.params.elements:
            pc = param_vector(cinfo, nominal, gains)
            preload = float(pc[cinfo.params.elements.index("Fpre")])
        hold = equilibrium.hold_equilibrium(pinfo.name, actual, position, preload=preload)
    if x0 is not None:
        x_init = _vector("x0", x0, x_port.size, x_port.elements)
    else:
        assert hold is not None
        x_init = np.array(hold.x, dtype=float)
    if cinfo is None:
        if dhat0 is not None:
            raise ParameterError("dhat0 is given but there is no design (open loop)")
        if gains:
            raise ParameterError("gains are given but there is no design (open loop)")
        if spool is None:
            assert hold is not None
            return x_init, np.array(hold.u, dtype=float), np.zeros(0)
        u = _vector("spool", spool, u_port.size, u_port.elements)
        for i, v in enumerate(u):
            if abs(v) > nominal.xv_max:
                raise DomainError(
                    f"spool[{i}] ({u_port.elements[i]}) = {v!r} m exceeds the stroke "
                    f"xv_max = {nominal.xv_max} m"
                )
        return x_init, u, np.zeros(0)
    if spool is not None:
        raise ParameterError("spool is only for open loop (design=None)")
    est = cinfo.input("dhat")
    d_init = (
        np.zeros(est.size) if dhat0 is None else _vector("dhat0", dhat0, est.size, est.elements)
    )
    for i, v in enumerate(d_init if bounds else ()):
        if v < 0:
            raise DomainError(
                f"dhat0[{i}] ({est.elements[i]}) = {v!r} must be >= 0: it bounds |Delta|"
            )
    return x_init, param_vector(cinfo, nominal, gains), d_init


def _mask(pinfo: FunctionInfo, loop: _Loop, frozen: Sequence[str], adaptive: bool) -> np.ndarray:
    """1 for integrated states, 0 for frozen ones (named states; estimates if not adaptive)."""
    names = pinfo.inputs[0].elements
    mask = np.ones(len(loop.names))
    if isinstance(frozen, str):
        raise ParameterError(f"frozen = {frozen!r} must be a sequence of state names")
    for n in frozen:
        if n not in names:
            raise ParameterError(f"frozen state {n!r} is not a state of {pinfo.name}: {names}")
        mask[names.index(n)] = 0.0
    if not adaptive:
        mask[loop.n_plant :] = 0.0
    return mask


def _grid(t_end: float, sample_time: float) -> np.ndarray:
    """Output times ``0, dt, 2 dt, ...`` and ``t_end`` itself."""
    n = int(math.floor(t_end / sample_time + 1e-9))
    grid = np.linspace(0.0, n * sample_time, n + 1)
    return grid if grid[-1] >= t_end else np.append(grid, t_end)


def _check_compatible(design: str, c: FunctionInfo, p: FunctionInfo) -> None:
    measured = c.inputs[0].elements
    missing = [n for n in measured if n not in p.inputs[0].elements]
    if missing:
        raise DesignError(
            f"design {design!r} measures {list(measured)}; plant {p.name} has no {missing}"
        )
    if c.output("u").size != p.inputs[1].size:
        raise DesignError(
            f"design {design!r} drives {list(c.output('u').elements)}; plant {p.name} takes "
            f"{list(p.inputs[1].elements)}"
        )


def _result(
    loop: _Loop, run: _Run, pp: np.ndarray, pc: np.ndarray, meta: dict[str, Any]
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
        meta=meta,
    )


def run_paper_cases(
    t_end: float = 3.0, method: str = "LSODA", reference: Reference = PAPER_STEP, **kw: Any
) -> tuple[SimulationResult, ...]:
    """The paper's section IV: ``paper_reduced`` on the reduced LuGre plant, the three cases."""
    return tuple(
        simulate("reduced_lugre", "paper_reduced", reference, t_end, leakage=c.leakage,
                 friction=c.friction, adaptive=c.adaptive, method=method, label=c.label, **kw)
        for c in PAPER_CASES
    )  # fmt: skip


def describe(result: SimulationResult) -> str:
    """A few lines on what a run did: how it ended, errors, pressures, cost."""
    s = result.summary()
    m = result.meta
    lines = [
        f"{m.get('label') or m.get('design')}: plant {m.get('plant')}, design {m.get('design')}, "
        f"leakage {m.get('leakage', 0):+.0%}, adaptive {m.get('adaptive')}, {m.get('method')}",
        f"  ended: {result.stop_reason or 'reached t_end = ' + str(m.get('t_end')) + ' s'}",
    ]
    errs = ", ".join(
        f"{n} {s[f'{n}_final']:.4g} {u}"
        for n, u in zip(result.names["errors"], result.units["errors"], strict=True)
    )
    if errs:
        lines.append(f"  final errors: {errs}")
    press = ", ".join(
        f"{n} {s[f'{n}_min'] / 1e5:.2f}..{s[f'{n}_max'] / 1e5:.2f} bar"  # type: ignore[operator]
        for n, u in zip(result.names["states"], result.units["states"], strict=True)
        if u == "Pa"
    )
    lines.append(f"  pressures: {press}")
    st = result.stats
    lines.append(
        f"  cost: {st.wall_time:.3f} s wall, {st.rhs_evaluations} RHS, "
        f"{st.jacobian_evaluations} Jacobians, {st.lu_decompositions} LU"
    )
    return "\n".join(lines)


def simulate_report(
    plant: str = "reduced_lugre",
    design: str | None = "paper_reduced",
    t_end: float = 3.0,
    amplitude: float = 0.01,
    leakage: float | None = None,
    adaptive: bool = True,
    method: str = "LSODA",
    csv: Path | None = None,
) -> str:
    """The CLI's ``simulate``: the paper's three cases, or one run if ``leakage`` is given."""
    ref = Step(amplitude)
    if leakage is None and plant == "reduced_lugre" and design == "paper_reduced":
        results = run_paper_cases(t_end=t_end, method=method, reference=ref)
    else:
        results = (
            simulate(
                plant, design, ref, t_end, leakage=leakage or 0.0, adaptive=adaptive, method=method
            ),
        )
    if csv is not None:
        for i, r in enumerate(results):
            r.to_csv(csv if len(results) == 1 else csv.with_name(f"{csv.stem}_{i + 1}{csv.suffix}"))
    return "\n".join(describe(r) for r in results)

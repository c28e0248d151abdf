"""Closed-loop simulation of a plant under a design, through the emitted CasADi functions.

One entry point runs a loop: :func:`simulate` (:mod:`.backends`), which is
:func:`prepare` (:mod:`.prepared`: a frozen :class:`PreparedRun`, everything a run is,
checked once) then :func:`run` by one of :data:`BACKENDS`. Shared by every backend:
:mod:`.scenario` (how a loop is run: :class:`Scenario`, :data:`SCENARIOS`), :mod:`.start`
(initial state), :mod:`.events` (stop events, tolerances), :mod:`.gain_rules` (the gains
a scenario's rig implies), :mod:`.result` (:class:`SimulationResult`, CSV). The loops:
:mod:`.continuous` (assembled closed loop, ``solve_ivp`` and CVODES steppers),
:mod:`.sampled` (the rig's sampled loop: sensors, velocity estimation, the plant over one
sample), :mod:`.compiled` (both loops compiled to C, cached on disk).

The typed manifest every run reads is :mod:`nhm_sym.manifest`.
"""

from ..manifest import (
    DesignInfo,
    FunctionInfo,
    PortInfo,
    designs,
    function_info,
    param_vector,
    plants,
)
from .backends import BACKENDS, SAME_ANSWER_REL, choose_backend, on_rig, run, simulate
from .events import (
    ATOL_BY_UNIT,
    BRISTLE_ATOL,
    DEFAULT_RTOL,
    END_STOP_CLEARANCE,
    ESTIMATE_ATOL_FLOOR,
    PRESSURE_MARGIN,
)
from .prepared import PAPER_STEP, PreparedRun, prepare
from .result import ControllerSamples, SimulationResult, SolverStats, read_csv
from .scenario import DEFAULT_OUTPUT_STEP, INTERVAL_INTEGRATORS, METHODS, SCENARIOS, Scenario

__all__ = [
    "on_rig",
    "ATOL_BY_UNIT",
    "BACKENDS",
    "BRISTLE_ATOL",
    "DEFAULT_RTOL",
    "DEFAULT_OUTPUT_STEP",
    "END_STOP_CLEARANCE",
    "ESTIMATE_ATOL_FLOOR",
    "INTERVAL_INTEGRATORS",
    "METHODS",
    "PAPER_STEP",
    "PRESSURE_MARGIN",
    "SAME_ANSWER_REL",
    "SCENARIOS",
    "ControllerSamples",
    "DesignInfo",
    "FunctionInfo",
    "PortInfo",
    "PreparedRun",
    "Scenario",
    "SimulationResult",
    "SolverStats",
    "choose_backend",
    "designs",
    "function_info",
    "param_vector",
    "plants",
    "prepare",
    "read_csv",
    "run",
    "simulate",
]

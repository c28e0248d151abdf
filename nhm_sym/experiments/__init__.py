"""Experiments on the emitted functions: runs, step metrics, targets, the robustness sweep.

Simulation only: no experiment imports a plot; the figures are :mod:`nhm_sym.plots`', and
:mod:`nhm_sym.reporting` composes both and writes the files. Modules: :mod:`.runs` (one run of
a design, its start), :mod:`.metrics` (step metrics, one definition for every caller),
:mod:`.targets` (the targets as named constants, measured), :mod:`.sweep` (the grid),
:mod:`.oscillation` (jitter, ripple, limit cycles and saturation of sampled signals),
:mod:`.distributions` (what a campaign samples, as data), :mod:`.campaign` (Monte Carlo
campaigns on Dask, the engine the sweep runs on), :mod:`.campaign_table` (its table,
worst cases, rank correlations), :mod:`.rig_targets` (issue 12's rig
targets, measured), :mod:`.rig_sweep` (the robust grid on the rig).
"""

from .metrics import (
    LIMIT_CYCLE_THRESHOLD,
    SETTLING_BAND,
    RigMetrics,
    StepMetrics,
    rig_metrics,
    step_metrics,
)
from .runs import (
    OURS,
    STEP,
    T_END,
    TARGET_CASE,
    initial_state,
    output_of,
    preload_of,
    preloaded_hold,
    run_step,
    squeeze_setpoint,
)
from .sweep import (
    DEFAULT_POINTS,
    FRICTION_SPAN,
    LEAKAGE_SPAN,
    SweepPoint,
    Worst,
    grid,
    read_csv,
    sweep,
    worst,
    write_csv,
)
from .targets import (
    HOLD,
    PRESSURE_CLEARANCE,
    TARGET_FINAL_ERROR,
    TARGET_OVERSHOOT,
    TARGET_SETTLING,
    Targets,
    estimate_bounds,
    estimate_drift,
    measure_targets,
)

__all__ = [
    "DEFAULT_POINTS",
    "FRICTION_SPAN",
    "HOLD",
    "LEAKAGE_SPAN",
    "OURS",
    "PRESSURE_CLEARANCE",
    "SETTLING_BAND",
    "STEP",
    "TARGET_CASE",
    "TARGET_FINAL_ERROR",
    "TARGET_OVERSHOOT",
    "TARGET_SETTLING",
    "T_END",
    "StepMetrics",
    "RigMetrics",
    "LIMIT_CYCLE_THRESHOLD",
    "SweepPoint",
    "Targets",
    "Worst",
    "estimate_bounds",
    "estimate_drift",
    "grid",
    "initial_state",
    "measure_targets",
    "output_of",
    "preload_of",
    "preloaded_hold",
    "read_csv",
    "run_step",
    "squeeze_setpoint",
    "step_metrics",
    "rig_metrics",
    "sweep",
    "worst",
    "write_csv",
]

"""``excite``: an experiment a rig plays through its own controller, designed for its unknowns.

The experiment is a reference for the rig's controller (the rig design of its plant), a
:class:`~nhm_sym.signals.StepSequence` of filtered steps: the loop keeps the pistons where
the reference puts them, so the experiment cannot run into an end stop as an open-loop
command sequence would. Candidates are random step sequences (levels of random size and
sign, holds of random length: moves at many speeds separate Coulomb from viscous friction,
holds under load show leakage and offsets); each is run on the rig file's model (the
product's sampled loop, noise included) and must keep the pistons inside
:data:`STROKE_USE` of their half stroke, the chamber pressures inside
``[PRESSURE_MARGIN, 1 - PRESSURE_MARGIN]`` of the supply and the commands inside
:data:`COMMAND_USE` of the spool stroke. The expected standard errors are the
Gauss-Newton information of that simulated log (the statistics identify computes, before
any experiment); the candidate that identifies the most unknowns, then with the smallest
sum of ``log(std error / prior std)``, is the experiment. The baseline it is compared with
is a plain step sequence: steps of the paper's 10 mm up, back, down, back, equally long.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import ParameterError, SimulationError
from ..rig import Rig, quantities
from ..signals import StepSequence
from .estimate import SEGMENT_SAMPLES, segment_functions
from .log import Log
from .model import rig_model
from .statistics import CORRELATION_LIMIT, IDENTIFIED_FRACTION, information, parameter_covariance
from .synthetic import simulate_log

__all__ = [
    "COMMAND_USE",
    "PRESSURE_MARGIN",
    "STEP_AMPLITUDE",
    "STROKE_USE",
    "Design",
    "ExperimentResult",
    "design_experiment",
    "expected",
    "experiment_report",
    "step_sequence",
    "write_experiment",
]

STROKE_USE = 0.8
"""The pistons stay within this fraction of their half stroke: clear of the end stops by a
fifth of it (the complete system's pistons already sit off the mass by their preload's
squeeze, about half the paper's half stroke)."""

PRESSURE_MARGIN = 0.005
"""Chamber pressures stay this fraction of the supply away from 0 and the supply (clear of
cavitation and of the relief). Small: the rig designs hold a piston with both chambers
near a bar (their pressure regulation's level), about 1 % of the paper's supply."""

COMMAND_USE = 0.9
"""Commands stay within this fraction of the spool stroke (the model has no spool stop)."""

STEP_AMPLITUDE = 0.01
"""m: the plain step sequence's step, the paper's 10 mm."""

LEVEL_FRACTION = 0.25
"""A candidate's levels are drawn within this fraction of the half stroke."""

FILTER_RATE = 20.0
"""rad/s: the steps' filter rate (twice the paper's reference filter: faster moves)."""

DWELL_S = (0.25, 0.8)
"""s: the shortest and longest hold of a candidate's levels."""

SHRINK = 0.7
"""A candidate outside its bounds is tried again with its levels scaled by this."""

MAX_SHRINKS = 4
"""Tries of a candidate before it is dropped."""


@dataclass(frozen=True)
class Design:
    """One experiment and what it is expected to give: per unknown, the standard error and
    whether it is identified; ``peaks``: the largest piston use of the half stroke, the
    pressure margin used and the command's use of the spool stroke."""

    reference: StepSequence
    std_error: np.ndarray
    identified: tuple[bool, ...]
    peaks: dict[str, float]

    def score(self, prior: np.ndarray) -> tuple[int, float]:
        """``(identified count, -sum log(se/prior))``: larger is better."""
        ratio = np.where(np.isfinite(self.std_error), self.std_error / prior, 1e6)
        return sum(self.identified), -float(np.sum(np.log(ratio)))


@dataclass(frozen=True)
class ExperimentResult:
    """The designed experiment and the plain step sequence, on the rig ``rig``."""

    rig: Rig
    unknown: tuple[str, ...]
    units: tuple[str, ...]
    prior: np.ndarray
    length_s: float
    designed: Design
    steps: Design
    tried: int


def step_sequence(length_s: float, amplitude: float = STEP_AMPLITUDE) -> StepSequence:
    """The plain step sequence: ``+a, 0, -a, 0`` repeated, eight equal holds over the length."""
    dwell = length_s / 8
    levels = [amplitude, 0.0, -amplitude, 0.0] * 2
    return StepSequence(tuple(0.1 + dwell * i for i in range(8)), tuple(levels), FILTER_RATE)


def _candidate(rng: np.random.Generator, length_s: float, stroke: float) -> StepSequence:
    times: list[float] = []
    levels: list[float] = []
    t = 0.1
    while t < length_s - DWELL_S[0]:
        times.append(t)
        magnitude = rng.uniform(0.1, 1.0) * LEVEL_FRACTION * stroke
        sign = -1.0 if levels and levels[-1] > 0 else 1.0
        levels.append(sign * magnitude if rng.uniform() < 0.85 else 0.0)
        t += rng.uniform(*DWELL_S)
    return StepSequence(tuple(times), tuple(levels), FILTER_RATE)


def _scaled(ref: StepSequence, factor: float) -> StepSequence:
    return StepSequence(ref.times, tuple(v * factor for v in ref.levels), ref.rate)


def _run_inside(rig: Rig, reference: StepSequence, length_s: float,
                seed: int) -> tuple[Log, np.ndarray, dict[str, float]] | str:  # fmt: skip
    """The run of ``reference`` on the rig file's model and its peaks, or why it is out of
    its bounds."""
    try:
        log, states = simulate_log(rig, reference, length_s, seed)
    except SimulationError as err:  # a run that stops (an end stop, cavitation) is out
        return str(err)
    model = rig_model(rig, ())
    p = rig.params
    strokes = {"y1": p.y01, "y2": p.y02}
    use = max(float(np.max(np.abs(states[:, model.states.index(n)]))) / s
              for n, s in strokes.items() if n in model.states)  # fmt: skip
    pressures = states[:, [i for i, r in enumerate(model.roles) if r == "pressure"]]
    margin = float(min(pressures.min(), p.ps - pressures.max())) / p.ps
    command = float(np.max(np.abs(log.commands))) / p.xv_max
    if use > STROKE_USE or margin < PRESSURE_MARGIN or command > COMMAND_USE:
        return (f"piston use {use:.0%} of half stroke (<= {STROKE_USE:.0%}), pressure margin "
                f"{margin:.1%} of supply (>= {PRESSURE_MARGIN:.1%}), command use "
                f"{command:.0%} of spool stroke (<= {COMMAND_USE:.0%})")  # fmt: skip
    return log, states, {"stroke_use": use, "pressure_margin": margin, "command_use": command}


def _design(rig: Rig, reference: StepSequence, log: Log, states: np.ndarray,
            peaks: dict[str, float]) -> Design:  # fmt: skip
    """The expected standard errors of the rig file's unknowns from a simulated log."""
    model = rig_model(rig)
    d = rig.delay_samples
    M = SEGMENT_SAMPLES
    n_seg = (log.t.size - d) // M
    n = n_seg * M
    U = log.commands[:n]
    order = [log.channels.index(m) for m in model.measured]
    Y = log.readings[d : d + n][:, order]
    X = (states[:n:M] / model.x_scale).T
    seg = segment_functions(model, M).expand()
    info = information(model, seg, X, U, Y, np.zeros(len(model.unknown)), M)
    cov, _ = parameter_covariance(info, len(model.states))
    diag = np.diag(cov)
    se_q = np.sqrt(np.where(np.isfinite(diag), diag, np.inf))
    with np.errstate(invalid="ignore"):
        corr = cov / np.outer(se_q, se_q)
    ok = []
    for i in range(len(se_q)):
        others = [abs(corr[i, j]) for j in range(len(se_q)) if j != i and np.isfinite(corr[i, j])]
        ok.append(bool(se_q[i] <= IDENTIFIED_FRACTION
                       and (not others or max(others) <= CORRELATION_LIMIT)))  # fmt: skip
    return Design(reference, se_q * model.theta_scale, tuple(ok), peaks)


def expected(rig: Rig, reference: StepSequence, length_s: float,
             seed: int = 0) -> Design | None:  # fmt: skip
    """Run ``reference`` on the rig file's model; None if it leaves its bounds, else the
    expected standard errors of the rig file's unknowns from the simulated log."""
    got = _run_inside(rig, reference, length_s, seed)
    return None if isinstance(got, str) else _design(rig, reference, *got)


def design_experiment(rig: Rig, length_s: float = 10.0, candidates: int = 4,
                      seed: int = 0) -> ExperimentResult:  # fmt: skip
    """The best of ``candidates`` random step sequences that keep inside the bounds, and the
    plain step sequence, each with its expected standard errors (module docstring)."""
    if not rig.unknown:
        raise ParameterError(f"{rig.source}: the rig file marks no unknowns ([identify] unknown)")
    if not (isinstance(candidates, int) and candidates >= 1):
        raise ParameterError(f"candidates = {candidates!r} must be an integer >= 1")
    if not (math.isfinite(length_s) and length_s >= 1.0):
        raise ParameterError(f"length = {length_s!r} s must be at least 1 s")
    model = rig_model(rig)
    stroke = min(rig.params.y01, rig.params.y02)
    rng = np.random.default_rng(seed)
    best: Design | None = None
    tried = 0
    miss = ""
    for _ in range(candidates):
        ref = _candidate(rng, length_s, stroke)
        got: Design | None = None
        for _ in range(MAX_SHRINKS):
            tried += 1
            run = _run_inside(rig, ref, length_s, seed)
            if not isinstance(run, str):
                got = _design(rig, ref, *run)
                break
            miss = run
            ref = _scaled(ref, SHRINK)
        if got is not None and (best is None or got.score(model.theta_scale) > best.score(
                model.theta_scale)):  # fmt: skip
            best = got
    if best is None:
        raise ParameterError(f"no candidate experiment of {candidates} kept inside the bounds "
                             f"after {MAX_SHRINKS} shrinks each (the last: {miss}); try a "
                             "longer --length or more --candidates")  # fmt: skip
    plain = step_sequence(length_s)
    run = _run_inside(rig, plain, length_s, seed)
    if isinstance(run, str):
        raise ParameterError(f"the plain step sequence leaves the bounds on this rig: {run}")
    steps = _design(rig, plain, *run)
    units = tuple(_units(model.unknown))
    return ExperimentResult(rig, model.unknown, units, model.theta_scale, length_s, best, steps,
                            tried)  # fmt: skip


def _units(keys: Sequence[str]) -> list[str]:
    q = quantities()
    return [q[k].unit for k in keys]


def experiment_report(result: ExperimentResult) -> str:
    """The designed experiment against the step sequence: expected standard errors."""
    d, s = result.designed, result.steps
    lines = [f"excite: {result.length_s:g} s, {len(d.reference.levels)} steps, "
             f"{result.tried} candidate runs; expected standard errors (before the experiment)",
             "",
             f"{'unknown':<18} {'prior std':>11} {'designed':>11}  {'steps':>11}   unit",
             ]  # fmt: skip
    for i, k in enumerate(result.unknown):
        mark_d = " " if d.identified[i] else "*"
        mark_s = " " if s.identified[i] else "*"
        lines.append(f"{k:<18} {result.prior[i]:11.3g} {d.std_error[i]:11.3g}{mark_d} "
                     f"{s.std_error[i]:11.3g}{mark_s}  {result.units[i]}")  # fmt: skip
    lines += ["* not identified (std error above half the prior's, or a correlation above "
              f"{CORRELATION_LIMIT:g})",
              f"identified: designed {sum(d.identified)} of {len(d.identified)}, steps "
              f"{sum(s.identified)} of {len(s.identified)}",
              f"designed: piston use {d.peaks['stroke_use']:.0%} of half stroke (<= "
              f"{STROKE_USE:.0%}), pressure margin {d.peaks['pressure_margin']:.1%} of supply "
              f"(>= {PRESSURE_MARGIN:.1%}), command use {d.peaks['command_use']:.0%} of spool "
              f"stroke (<= {COMMAND_USE:.0%})"]  # fmt: skip
    return "\n".join(lines)


def write_experiment(result: ExperimentResult, path: str | Path) -> None:
    """The designed reference at the rig's rate: ``time_s, r_m, r_d1_m_per_s, ...``."""
    ref = result.designed.reference
    n = 4  # r .. r'''': what the rig designs' reference ports take (the full chain's)
    t = np.arange(0.0, result.length_s + 1e-12, 1.0 / result.rig.rate_Hz)
    r = ref.derivatives(t, n)
    header = ["time_s", "r_m"] + [f"r_d{j}_m_per_s{j}" for j in range(1, n + 1)]
    with Path(path).open("w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(header)
        for i in range(t.size):
            w.writerow([repr(float(t[i]))] + [repr(float(v)) for v in r[:, i]])

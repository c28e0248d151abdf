"""The rig targets: each measurement against signals built to known values, the real rig
run's values recomputed here from the run, and the command line's table."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest

from nhm_sym import sim
from nhm_sym.cli import main
from nhm_sym.errors import ParameterError
from nhm_sym.experiments import rig_targets as rt
from nhm_sym.experiments.runs import STEP
from nhm_sym.experiments.targets import estimate_bounds
from nhm_sym.params import Parameters
from nhm_sym.sim.result import SimulationResult, SolverStats

DT = 1e-3
T_STEP, T_HOLD = 3.0, 30.0
F_ERR, A_ERR, E0 = 50.0, 0.5, 5e-6  # Hz (its peaks on samples), relative, m: e > 0
F_SPOOL, A_SPOOL = 120.0, 2e-6  # Hz, m
BOUNDS = estimate_bounds("ours_reduced")  # Fmax1, Dmax1 at the emitted defaults
MEAN_REL_TOL = 1e-9
"""A positive sine-modulated error over whole periods: its mean is E0 up to rounding."""
STD_REL_TOL = 1e-3
"""A sampled sine's standard deviation over whole periods against A / sqrt(2): exact up to
the window's one-sample end effect (1/1000)."""


def _synthetic(
    t_end: float,
    error: float = E0,
    spool: float = A_SPOOL,
    fhat: Callable[[np.ndarray], np.ndarray] | None = None,
    stop: str | None = None,
) -> SimulationResult:
    """A run of ``ours_reduced``'s signals: ``y1 = r + error (1 + A_ERR sin)`` on a settled
    reference, the spool a sine of amplitude ``spool``, pressures mid-range, ``Fhat1`` as
    ``fhat(t)`` (default a constant third of its bound), ``Dhat1`` zero."""
    t = np.arange(round(t_end / DT) + 1) * DT
    r = np.full_like(t, STEP.initial + STEP.amplitude)
    y = r + error * (1 + A_ERR * np.sin(2 * math.pi * F_ERR * t))
    xv = spool * np.sin(2 * math.pi * F_SPOOL * t)
    z = np.zeros_like(t)
    states = np.column_stack([y, z, np.full_like(t, 3e6), np.full_like(t, 4e6), z, xv, z])
    f = fhat(t) if fhat is not None else np.full_like(t, BOUNDS[0] / 3)
    names = {"states": ("y1", "v1", "p3", "p1", "s1", "xv1", "dxv1"),
             "estimates": ("Fhat1", "Dhat1"), "inputs": ("uc1",), "errors": (),
             "virtual": (), "reference": ("r_d0",)}  # fmt: skip
    units = {"states": ("m", "m/s", "Pa", "Pa", "m", "m", "m/s"), "estimates": ("N", "Pa/s"),
             "inputs": ("m",), "errors": (), "virtual": (), "reference": ("m",)}  # fmt: skip
    return SimulationResult(
        t=t, states=states, estimates=np.column_stack([f, z]), inputs=xv[:, None],
        errors=np.zeros((len(t), 0)), virtual=np.zeros((len(t), 0)), reference=r[:, None],
        names=names, units=units, stop_reason=stop, stop_time=None if stop is None else t[-1],
        stats=SolverStats(0, 0, 0, 0.0),
    )  # fmt: skip


def _by_name(r: rt.RigTargets) -> dict[str, rt.Target]:
    return {t.key: t for t in r.targets}


def _evaluate(**long: Any) -> dict[str, rt.Target]:
    out = rt.evaluate("ours_reduced", "rig", _synthetic(T_STEP + T_HOLD, **long),
                      _synthetic(T_STEP), T_STEP)  # fmt: skip
    return _by_name(out)


def test_every_target_of_known_signals_is_measured_as_constructed() -> None:
    got = _evaluate(fhat=lambda t: BOUNDS[0] / 3 + 0.01 * BOUNDS[0] * (t / (T_STEP + T_HOLD)))
    assert got["final_error"].value == pytest.approx(E0, rel=MEAN_REL_TOL)
    assert got["peak_error"].value == pytest.approx(E0 * (1 + A_ERR), rel=1e-6)
    assert got["jitter_step"].value == pytest.approx(
        2 * A_SPOOL * math.sin(math.pi * F_SPOOL * DT) / math.sqrt(2), rel=STD_REL_TOL
    )
    assert got["jitter_std"].value == pytest.approx(A_SPOOL / math.sqrt(2), rel=STD_REL_TOL)
    # a ramp of 1 % of the bound over 33 s moves 10/33 % of it in the last 10 s
    est = got["estimates"]
    assert est.value == pytest.approx(0.01 * rt.DRIFT_WINDOW / (T_STEP + T_HOLD), rel=1e-3)
    assert "30 s hold" in est.name
    assert got["ideal_final_error"].value == pytest.approx(E0 * (1 + A_ERR * math.sin(
        2 * math.pi * F_ERR * T_STEP)), rel=1e-9)  # fmt: skip
    assert all(t.met for t in got.values())


@pytest.mark.parametrize(
    ("change", "missed"),
    [
        # a mean error twice the target (its peak, 1.5 times that, far below 0.3 mm)
        ({"error": 2 * rt.RIG_FINAL_ERROR}, {"final_error", "ideal_final_error"}),
        # a peak of 1.5 times the mean, 0.375 mm: above 0.3 mm, and 3.75 % of the step
        ({"error": 0.25e-3}, {"final_error", "ideal_final_error", "peak_error", "ideal_overshoot"}),
        ({"spool": 3 * rt.RIG_JITTER}, {"jitter_step", "jitter_std"}),
        # drift: 3 % of the bound in the last 10 s
        ({"fhat": lambda t: 0.003 * BOUNDS[0] * t}, {"estimates"}),
        # outside the bound, at rest
        ({"fhat": lambda t: np.full_like(t, 1.01 * BOUNDS[0])}, {"estimates"}),
        # stopped in the hold: the step is measured, the hold is not held
        ({"stop": "piston y1 at its end stop at t = 33 s"}, {"estimates"}),
    ],
)
def test_each_target_fails_past_its_limit(change: dict[str, Any], missed: set[str]) -> None:
    """Only the targets the change crosses fail (the ideal run shares the error)."""
    long = _synthetic(T_STEP + T_HOLD, **change)
    ideal = _synthetic(T_STEP, error=change.get("error", E0))
    got = _by_name(rt.evaluate("ours_reduced", "rig", long, ideal, T_STEP))
    assert {k for k, t in got.items() if not t.met} == missed


def test_a_run_stopped_in_the_step_fails_every_step_target() -> None:
    long = _synthetic(2.0, stop="pressure p1 below zero at t = 2.000 s")
    got = _by_name(rt.evaluate("ours_reduced", "rig", long, _synthetic(T_STEP), T_STEP))
    for key in ("final_error", "peak_error", "jitter_step", "jitter_std", "pressures",
                "estimates"):  # fmt: skip
        assert not got[key].met, key
    assert got["final_error"].value == math.inf


T_SHORT, HOLD_SHORT = 1.0, rt.DRIFT_WINDOW
"""s: the shortest run the targets take (the jitter's last second) and hold (the drift's
window), so that CI runs the real loop in seconds."""


@pytest.fixture(scope="module")
def rig_long() -> SimulationResult:
    scenario = dataclasses.replace(sim.SCENARIOS["rig"], t_end=T_SHORT + HOLD_SHORT,
                                   spool_limit=Parameters().xv_max, progress=False)  # fmt: skip
    return sim.simulate("reduced_lugre", "ours_reduced", STEP, scenario, friction=0.2,
                        leakage=0.1)  # fmt: skip


def test_the_first_seconds_of_a_long_rig_run_are_the_short_run(rig_long: SimulationResult) -> None:
    """Why the step targets may be read off the hold run: the noise is drawn sample by
    sample, so the long run's head is the short run, sample for sample."""
    scenario = dataclasses.replace(sim.SCENARIOS["rig"], t_end=T_SHORT,
                                   spool_limit=Parameters().xv_max, progress=False)  # fmt: skip
    short = sim.simulate("reduced_lugre", "ours_reduced", STEP, scenario, friction=0.2,
                         leakage=0.1)  # fmt: skip
    head = rt.head(rig_long, T_SHORT)
    assert head.completed and len(head.t) == len(short.t)
    for g in ("t", "states", "estimates", "inputs", "reference"):
        assert np.array_equal(getattr(head, g), getattr(short, g)), g


def test_measured_rig_targets_are_the_runs_values(rig_long: SimulationResult) -> None:
    """``measure_rig_targets`` on the rig against each value recomputed here from the run."""
    got = _by_name(rt.measure_rig_targets("ours_reduced", t_end=T_SHORT, hold=HOLD_SHORT))
    t, y, r = rig_long.t, rig_long["y1"], rig_long["r_d0"]
    step = t <= T_SHORT + 1e-9
    last_half = step & (t >= T_SHORT - 0.5 - 1e-9)
    assert got["final_error"].value == pytest.approx(np.mean(np.abs(y - r)[last_half]),
                                                            rel=1e-12)  # fmt: skip
    assert got["peak_error"].value == pytest.approx(np.max(np.abs(y - r)[step]))
    xv = rig_long["xv1"][step][-1000:]
    assert got["jitter_std"].value == pytest.approx(np.std(xv), rel=1e-9)
    # one step per sample of the last second, the first from the sample before it
    steps = np.diff(rig_long["xv1"][step][-1001:])
    assert got["jitter_step"].value == pytest.approx(np.sqrt(np.mean(steps**2)), rel=1e-9)
    p = np.vstack([rig_long[n][step] for n in ("p3", "p1")])
    assert got["pressures"].value == pytest.approx(np.min(p))
    d = rig_long.estimates
    i0 = int(np.argmin(np.abs(t - (t[-1] - rt.DRIFT_WINDOW))))
    drift = np.max(np.abs(d[-1] - d[i0]) / np.asarray(BOUNDS))
    assert got["estimates"].value == pytest.approx(drift, rel=1e-9)


@pytest.mark.parametrize(
    ("kw", "match"),
    [
        ({"design": "nope"}, "unknown design"),
        ({"scenario": "lab"}, "unknown scenario"),
        ({"t_end": 0.5}, "t_end"),
        ({"hold": 5.0}, "hold"),
    ],
)
def test_bad_arguments_are_refused(kw: dict[str, Any], match: str) -> None:
    args = {"design": "ours_reduced", **kw}
    with pytest.raises(ParameterError, match=match):
        rt.measure_rig_targets(args.pop("design"), **args)


def test_cli_targets_prints_every_target(monkeypatch, capsys) -> None:  # type: ignore[no-untyped-def]
    """The command's table and verdict (the runs shortened: the full one takes a minute)."""
    measure = rt.measure_rig_targets

    def short(design: str, scenario: Any = "rig", **kw: Any) -> rt.RigTargets:
        return measure(design, scenario, t_end=T_SHORT, hold=HOLD_SHORT, label=kw.get("label"))

    monkeypatch.setattr(rt, "measure_rig_targets", short)
    assert main(["targets", "--design", "ours_reduced", "--seed", "3"]) == 0
    out = capsys.readouterr().out
    assert "| ours_reduced | rig (seed=3) | final error, mean over" in out
    assert "| ours_reduced | ideal | overshoot | <= 2 % |" in out
    rows = rt.evaluate("ours_reduced", "rig", _synthetic(33.0), _synthetic(3.0)).targets
    assert out.count("| ours_reduced |") == len(rows)
    assert "ours_reduced: misses" in out or "ours_reduced: meets every target" in out

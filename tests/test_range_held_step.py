"""Where the reduced rig design's small steps at slow valves miss (issue 26; docs/valve_range.md,
what the measurements point to): at the run's start, not in the move. Every run of the range
starts at rest with the estimates at zero on a plant whose leakage is off the law's; taken
after a hold at the set point (``Corner(..., hold=...)``, ``nhm-sym range --hold S``) the same
step peaks inside the issue's target, and its figures are read from where it starts. And the
hold's refusals."""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

import numpy as np
import pytest

from nhm_sym.errors import ParameterError
from nhm_sym.experiments import valve_range as vr

ISSUE_PEAK = 0.3e-3
"""m, the issue's peak-error target on the steps."""

HOLD = 3.0
"""s at the set point before the step: many times the loop's integral time there
(``1/sqrt(g)`` = 2/L with the gain rule's ``g = L^2/4``; ``L`` is about 11 1/s at
:data:`SLOW`)."""

SLOW = vr.Corner(10.0, 1000.0, 1, "step 1 mm", "low friction", damping=0.5)
"""A 10 Hz valve at 1 kHz, one sample, the 1 mm step on the grid's +50 % leakage corner."""
STEP = 1e-3
"""m, :data:`SLOW`'s step from zero."""
BAND = 0.02
"""Issue 26: a step settles into 2 % of its amplitude."""
SAME = 1e-12
"""Relative: the figures typed here do the product's arithmetic on the same samples."""


@pytest.fixture(scope="module")
def held() -> tuple[vr.Corner, Any]:
    """:data:`SLOW` held :data:`HOLD` s, and its run (shared: one run a few seconds long)."""
    corner = replace(SLOW, hold=HOLD)
    return corner, vr.run_corner("ours_rig_reduced", corner)


def _peak_after(result, start: float) -> float:
    t = result.t
    e = np.abs(result["y1"] - result["r_d0"])
    return float(e[t >= start].max())


def test_the_small_step_misses_from_the_start_and_meets_after_a_hold(
    held: tuple[vr.Corner, Any],
) -> None:
    """From the start the 1 mm step's error passes the target (the leakage bias taken up by
    the slow loop); after the hold the step's own peak is inside it, and on the law's own
    plant (the nominal case) it is inside it from the start."""
    start = vr.measure_one("ours_rig_reduced", SLOW)
    assert start.completed and start.peak_error > ISSUE_PEAK
    _, run = held
    assert run.completed
    assert math.isclose(float(run.t[-1]), vr.T_END + HOLD, rel_tol=1e-9)
    r = run["r_d0"]
    before = run.t < HOLD
    assert np.all(r[before] == r[0]), "the reference moved before the hold's end"
    assert r[-1] > r[0] + 0.9 * STEP, "the step did not happen after the hold"
    assert _peak_after(run, HOLD) <= ISSUE_PEAK
    nominal = replace(SLOW, case="nominal")
    m = vr.measure_one("ours_rig_reduced", nominal)
    assert m.completed and m.peak_error <= ISSUE_PEAK


def test_a_held_steps_figures_are_read_from_where_it_starts(
    held: tuple[vr.Corner, Any],
) -> None:
    """The metrics of a held run are the step's own: its peak over the run from the hold's
    end (the start's transient left out), its settling counted from there, typed here apart
    from :func:`~nhm_sym.experiments.valve_range.corner_metrics`."""
    corner, run = held
    m = vr.corner_metrics("ours_rig_reduced", corner, run)
    t, y = run.t, run["y1"]
    moving = t >= HOLD
    e = np.abs(y - run["r_d0"])
    assert m.peak_error == pytest.approx(float(e[moving].max()), rel=SAME)
    assert float(e.max()) > m.peak_error, "the start's transient should be the run's largest error"
    out = np.nonzero(moving & (np.abs(y - STEP) > BAND * STEP))[0]
    assert m.settling == pytest.approx(float(t[out[-1] + 1]) - HOLD, rel=SAME)
    assert 0 < m.settling < vr.T_END


@pytest.mark.parametrize("hold", [-1.0, math.nan, math.inf, True, "3", 61.0])
def test_a_bad_hold_is_refused_naming_it(hold: object) -> None:
    with pytest.raises(ParameterError, match="hold = "):
        replace(SLOW, hold=hold)


def test_a_sine_cannot_be_held() -> None:
    with pytest.raises(ParameterError, match="only a step can be held"):
        vr.Corner(10.0, 1000.0, 1, "sine 5 mm 2 Hz", "target", hold=HOLD)


def test_a_held_corner_says_so() -> None:
    from nhm_sym.experiments.valve_range_table import describe

    assert "step 1 mm after a 3 s hold" in describe(replace(SLOW, hold=HOLD))
    assert "hold" not in describe(SLOW)

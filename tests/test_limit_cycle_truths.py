"""The limit-cycle verdict on simulated loops whose answer is known.

Genuine cycles: the rig table's loops that ring (docs/rig.md): ``ours_reduced`` sampled at
1 kHz without noise, and ``ours`` on the rig with its noise (the weakest line of the
table's cycles, a friction cycle with harmonics). Not cycles: the slow corners of the valve
range that the one-second rule flagged (docs/valve_range.md): without sensor noise none of
them oscillates, with it the "cycle" grew with the noise level and followed the seed. They
are run at the rig's noise, seeds 0-3.
"""

from __future__ import annotations

import pytest

from nhm_sym.experiments import oscillation
from nhm_sym.experiments import valve_range as vr
from nhm_sym.experiments.metrics import LIMIT_CYCLE_THRESHOLD
from nhm_sym.experiments.rig_effects import run_row
from nhm_sym.experiments.runs import output_of

CYCLE_FREQ_TOL = 1.0
"""Hz: a cycle's line read off the one-second window (a bin), against the rig table's."""

NOISE_MADE = [
    ("ours_rig_reduced", vr.Corner(30.0, 1000.0, 5, "step 10 mm", "target", 0.9)),
    ("ours_rig_reduced", vr.Corner(30.0, 1000.0, 1, "step 10 mm", "low friction", 0.9)),
    ("ours_rig_reduced", vr.Corner(150.0, 250.0, 1, "step 10 mm", "target", 0.9)),
    ("ours_rig_reduced", vr.Corner(150.0, 250.0, 1, "sine 5 mm 2 Hz", "target", 0.9)),
    ("ours_rig", vr.Corner(30.0, 1000.0, 1, "sine 5 mm 2 Hz", "target", 0.9)),
]
"""Corners the one-second rule flagged in the committed range (figures/range.csv)."""

SEEDS = range(4)


@pytest.mark.parametrize(
    ("design", "row", "frequency"),
    [("ours_reduced", "sampled 1 kHz", 47.0), ("ours", "rig", 30.0)],
)
def test_a_loop_that_rings_is_still_a_limit_cycle(design: str, row: str, frequency: float) -> None:
    m = run_row(design, row).metrics
    assert m.limit_cycle
    assert m.cycle_frequency == pytest.approx(frequency, abs=CYCLE_FREQ_TOL)


@pytest.mark.parametrize(("design", "corner"), NOISE_MADE)
def test_a_slow_loops_noise_is_no_limit_cycle(design: str, corner: vr.Corner) -> None:
    """Not flagged with any seed; on the steps, the one-second rule's four tests alone pass
    with at least one seed of these corners' (the line test is what tells them apart)."""
    line_like = 0
    for seed in SEEDS:
        run = vr.run_corner(design, corner, seed=seed)
        m = vr.corner_metrics(design, corner, run, seed=seed)
        assert m.completed and not m.limit_cycle, (design, corner, seed)
        if corner.is_step:
            lc = oscillation.limit_cycle(run.t, run[output_of(design)], LIMIT_CYCLE_THRESHOLD)
            assert not lc.present and lc.frequency is not None
            line_like += (
                lc.amplitude > LIMIT_CYCLE_THRESHOLD
                and lc.peak_fraction >= oscillation.PEAK_FRACTION
                and lc.frequency * oscillation.WINDOW >= oscillation.MIN_PERIODS
                and lc.sustain >= oscillation.SUSTAIN_RATIO
            )
    assert line_like >= 1 or not corner.is_step

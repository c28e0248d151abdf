"""The reduced rig design's pressure guard in closed loop (issue 26, item 2): both chambers
stay above 1 bar at the points of the valve range where they had sunk lowest, and on the
sines the spool's jitter stays inside its target (docs/valve_range.md, the reduced design's
pressure guard, has the figures before and after).

The points are the range's: the 5 mm, 2 Hz sine at 250 Hz with one sample on the grid's
low-friction, high-leakage plant, where the guard reading the reference's own velocity let
the chambers sink below 1 bar (at a reversal the reference crosses the creep band within
two samples), and the 10 mm step on the same plant at a 10 Hz valve, where the law without
the guard runs the move's end through the emptied chambers."""

from __future__ import annotations

import pytest

from nhm_sym.designs.ours.common import chambers
from nhm_sym.errors import DesignError
from nhm_sym.experiments import valve_range as vr
from nhm_sym.symbols import sym

FLOOR = 1e5
"""Pa: the issue's pressure band's lower edge, 1 bar."""

POINTS = [  # (point, the noise seed at which it sank lowest)
    (vr.Corner(150.0, 250.0, 1, "sine 5 mm 2 Hz", "low friction", damping=0.9), 0),
    (vr.Corner(150.0, 250.0, 1, "sine 5 mm 2 Hz", "low friction", damping=0.5), 2),
    (vr.Corner(30.0, 250.0, 1, "sine 5 mm 2 Hz", "low friction", damping=0.5), 2),
    (vr.Corner(10.0, 1000.0, 1, "step 10 mm", "low friction", damping=0.9), 0),
]


@pytest.mark.parametrize(
    ("corner", "seed"),
    POINTS,
    ids=[f"{c.valve:g}Hz-{c.damping:g}-{c.reference}" for c, _ in POINTS],
)
def test_the_reduced_design_keeps_both_chambers_above_1_bar(corner: vr.Corner, seed: int) -> None:
    """Every chamber above 1 bar over the whole run and the run completed; on the sine the
    jitter target met too (the guard's opening is not switched on the noise)."""
    design = "ours_rig_reduced"
    m = vr.measure_one(design, corner, seed)
    assert m.completed
    assert m.min_pressure > FLOOR, f"{corner}: lowest pressure {m.min_pressure / 1e5:.3f} bar"
    if not corner.is_step:
        assert vr.checks(m)["jitter"], (m.jitter_step, m.jitter_std)


def test_the_chambers_are_named_for_each_cylinder_and_no_other() -> None:
    """The guard and the leakage shapes read a cylinder's chambers through one accessor:
    (p3, p1) for cylinder 1, (p4, p2) for cylinder 2, in the state's order; any other
    cylinder is refused, naming it."""
    assert chambers(1) == (sym("p3"), sym("p1"))
    assert chambers(2) == (sym("p4"), sym("p2"))
    for bad in (0, 3):
        with pytest.raises(DesignError, match=f"cylinder i = {bad}"):
            chambers(bad)

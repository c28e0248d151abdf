"""The operating points of issue 13's benchmark (``bench/hoisting.py``): every law and plant
has one at each point, and a servo-valve plant's is its plant's with the spools at rest.

No timing here (the machine is shared): the points are inputs, checked for what they claim
against the CasADi functions, so a benchmark row cannot time an error path or a different
state from its plant's.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))  # bench/ is a folder of the repository, not an installed package

from bench import hoisting  # noqa: E402
from bench.run import benchmarked_functions  # noqa: E402
from nhm_sym import checked  # noqa: E402

SAME_FLOWS_RTOL = 1e-12
"""The valve plant's plant states' derivatives against its plant's with the spool states as
the openings: the same expressions of the same numbers, so equal up to the order in which
the two were derived and simplified (a few roundings)."""


@pytest.fixture(scope="module")
def points() -> dict[str, dict[str, list[np.ndarray]]]:
    return hoisting.operating_points()[0]


def _derivative(name: str, inputs: list[np.ndarray]) -> np.ndarray:
    out: Any = checked.evaluate(name, *inputs)
    (value,) = out.values()
    return np.asarray(value, dtype=float)


def test_every_benchmarked_function_has_every_point(points: dict[str, Any]) -> None:
    for point in hoisting.POINTS:
        missing = [n for n in benchmarked_functions() if n not in points[point]]
        assert not missing, f"{point}: no inputs for {missing}"


@pytest.mark.parametrize("point", hoisting.POINTS)
def test_valve_point_is_its_plants_with_the_spools_at_rest(
    points: dict[str, Any], point: str
) -> None:
    """Spool rate and acceleration exactly 0 (at rest where commanded), the rest of the state
    derivative its plant's at the same state with the spools' openings, and the openings
    the plant's own (just inside the stroke where those are at it)."""
    valves = [n for n in points[point] if n.endswith(hoisting.VALVE_SUFFIX)]
    assert len(valves) == 4, valves
    stroke = hoisting.Parameters().xv_max
    for name in valves:
        plant = name.removesuffix(hoisting.VALVE_SUFFIX)
        x, uc, _ = points[point][name]
        px, pu, pp = points[point][plant]
        n = len(px)
        np.testing.assert_array_equal(x[:n], px)
        np.testing.assert_array_equal(x[n::2], uc)  # commanded where it is
        # moved by the margin at most (twice it: the product with the stroke rounds)
        assert np.all(np.abs(uc - pu) <= 2 * hoisting.STROKE_MARGIN * stroke), (uc, pu)
        assert np.all(np.abs(uc) < stroke)  # strictly inside: the loop's variants stay in
        got = _derivative(name, points[point][name])
        np.testing.assert_array_equal(got[n:], 0.0)
        want = _derivative(plant, [px, uc, pp])
        np.testing.assert_allclose(got[:n], want, rtol=SAME_FLOWS_RTOL, atol=0)

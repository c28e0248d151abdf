"""What ``nhm-sym analyze`` says about its poles and margins (issue 28): a subset said to be
one, a pole on the unit circle explained, the gain margin with its units."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from nhm_sym.analysis.linear import margins, radius_tolerance
from nhm_sym.reporting.analysis import ON_CIRCLE, analyze_hold, analyze_report, resolve_sampling

DESIGN, RATE = "ours", 2000.0
"""Our full design at 2 kHz: a loop with more distinct poles than the default count, and a
pole on the unit circle to the printed digits (the hold does not pin the mass's position)."""

EIG_ROUNDING = 1e-12
"""Two eigenvalue solvers on the same 16 x 16 loop matrix agree on |z| to rounding times
its conditioning; the printed |z| - 1 has two digits."""

ROW = re.compile(r"^  (\d\.\d{6})   ([+-]\d\.\d{6})(\+-|  )(\d\.\d{6})j")
"""A pole row of the table: |z|, Re z, whether a conjugate pair, |Im z|."""


@pytest.fixture(scope="module")
def lin():  # type: ignore[no-untyped-def]
    return analyze_hold(DESIGN, resolve_sampling(rate=RATE))


def _distinct(lin) -> np.ndarray:  # type: ignore[no-untyped-def]
    """The closed loop's eigenvalues from numpy, a conjugate pair or repeated value once."""
    z = np.linalg.eigvals(lin.A)
    keys = {(round(v.real, 12), round(abs(v.imag), 12)) for v in z}
    return np.array(sorted((complex(a, b) for a, b in keys), key=abs, reverse=True))


def _rows(text: str) -> list[re.Match[str]]:
    return [m for line in text.splitlines() if (m := ROW.match(line))]


def test_a_subset_of_the_poles_is_said_to_be_one(lin) -> None:  # type: ignore[no-untyped-def]
    distinct = _distinct(lin)
    count = 3
    assert distinct.size > count
    text = analyze_report(DESIGN, rate=RATE, count=count)
    assert (f"the {count} slowest-decaying of {distinct.size} distinct of the "
            f"{lin.A.shape[0]} eigenvalues") in text  # fmt: skip
    rows = _rows(text)
    assert len(rows) == count
    np.testing.assert_allclose([float(m.group(1)) for m in rows], abs(distinct[:count]),
                               atol=5e-7)  # fmt: skip


def test_every_pole_shown_is_said_to_be_all(lin) -> None:  # type: ignore[no-untyped-def]
    distinct = _distinct(lin)
    text = analyze_report(DESIGN, rate=RATE, count=100)
    assert f"all {distinct.size} distinct of the {lin.A.shape[0]} eigenvalues" in text
    assert len(_rows(text)) == distinct.size


def test_a_pole_on_the_unit_circle_is_marked_and_explained(lin) -> None:  # type: ignore[no-untyped-def]
    text = analyze_report(DESIGN, rate=RATE, count=100)
    lines = [line for line in text.splitlines() if ROW.match(line)]
    near = [z for z in _distinct(lin) if abs(abs(z) - 1.0) <= ON_CIRCLE]
    assert near, "this loop has a pole at |z| = 1.000000"
    marked = [line for line in lines if "|z| - 1 = " in line]
    assert len(marked) == len(near)
    for line, z in zip(marked, near, strict=True):
        assert line.startswith("  1.000000")
        printed = float(line.split("|z| - 1 = ")[1])
        assert abs(printed - (abs(z) - 1.0)) <= EIG_ROUNDING
    unmarked = [line for line in lines if "|z| - 1" not in line]
    assert all(not line.startswith("  1.000000") for line in unmarked)
    tol = radius_tolerance(lin)
    assert (
        f"counts |z| <= 1 + {tol:.1e} (the Jacobian's and the eigenvalues' rounding) as "
        "not unstable"
    ) in " ".join(text.split())


def test_gain_margin_is_given_as_a_factor_and_in_db(lin) -> None:  # type: ignore[no-untyped-def]
    text = analyze_report(DESIGN, rate=RATE)
    assert "gain margin: the factor the loop gain may grow by, and in dB" in text
    for m in margins(lin):
        assert f"{m.gain:.3g} ({20 * math.log10(m.gain):+.1f} dB)" in text

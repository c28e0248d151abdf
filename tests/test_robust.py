"""The robust terms' forms and the bound the smoothed ``|e|`` leaves, against sympy's own
functions and a numerical maximisation (nothing here builds a chain)."""

from __future__ import annotations

import numpy as np
import scipy.optimize
import sympy as sp

from nhm_sym.robust import ABS_SMOOTHING_BOUND, absval, sgn, smooth_signs

eps = sp.Symbol("eps", positive=True)


def test_sgn_and_absval_forms() -> None:
    e = sp.Symbol("e", real=True)
    assert sgn(e, "exact", eps) == sp.sign(e) and sgn(e, "smooth", eps) == sp.tanh(e / eps)
    assert absval(e, "exact", eps) == sp.Abs(e)
    assert absval(e, "smooth", eps) == e * sp.tanh(e / eps)
    v1, v2 = sp.symbols("v1 v2", real=True)
    got = smooth_signs(sp.sign(v1) + sp.sign(v2) + sp.sign(v1 + v2), {v1: eps})
    assert got == sp.tanh(v1 / eps) + sp.sign(v2) + sp.sign(v1 + v2)


def test_abs_smoothing_bound_is_the_maximum_gap() -> None:
    """``max_e (|e| - e tanh(e/eps))/eps``, found numerically, lies just under the constant."""
    res = scipy.optimize.minimize_scalar(
        lambda z: -(abs(z) - z * np.tanh(z)), bounds=(0.01, 5.0), method="bounded",
        options={"xatol": 1e-12},
    )  # fmt: skip
    gap = -res.fun
    # the maximiser solves 1 - tanh z = z sech^2 z
    assert np.isclose(1 - np.tanh(res.x), res.x / np.cosh(res.x) ** 2, atol=1e-9)
    assert np.isclose(res.x, 0.6392, atol=1e-4)  # the e/eps the docstring of the bound names
    assert gap <= ABS_SMOOTHING_BOUND < gap + 1e-4
    zs = np.linspace(-20, 20, 40001)
    assert np.all(np.abs(zs) - zs * np.tanh(zs) <= ABS_SMOOTHING_BOUND)
    assert np.all(np.abs(zs) - zs * np.tanh(zs) >= 0)

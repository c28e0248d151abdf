"""LuGre friction (Astrom and Canudas de Wit 2008): steady state and bristle stability.

At steady sliding (``s' = 0``) LuGre must reduce to Stribeck friction
``g(v) sgn(v) + sigma2 v``, written out here independently; the bristle equation
must be a stable first-order lag towards that steady state, with the invariant set
``|s| <= Fs/sigma0``.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest
import scipy.integrate
import sympy as sp

from nhm_sym.params import Parameters
from nhm_sym.plant import P, lugre_friction, nhm_plant
from nhm_sym.symbols import Z, sym

STEADY_REL_TOL = 1e-6
"""Simulated bristle at constant speed vs the analytic steady force: the integrator's rtol
(1e-10) amplified by sigma0*s ~ Fs over a force of the same size, with margin for the
residual exp(-t/tau) after 40 time constants (~4e-18)."""

SPEEDS = (-0.5, -0.02, -0.01, -1e-3, 1e-4, 5e-3, 0.01, 0.05, 0.3)
"""Speeds across the Stribeck curve (vs = 0.01 m/s): stiction, knee and Coulomb regions."""

v, s = sym("v_"), sym("s_")


def _stribeck(i: int, vv: sp.Expr) -> sp.Expr:
    """``g(v) sgn(v) + sigma2 v``, ``g = Fc + (Fs - Fc) exp(-(v/vs)^2)``, Fc = C_i, Fs = 1.2 Fc."""
    Fc = P[f"C{i}"]
    Fs = P["Fs_ratio"] * Fc
    g = Fc + (Fs - Fc) * sp.exp(-((vv / P["vs"]) ** 2))
    return g * sp.sign(vv) + P[f"D{i}"] * vv


@pytest.mark.parametrize("i", [1, 2])
@pytest.mark.parametrize("sign", [1, -1])
def test_steady_state_is_stribeck_friction(i: int, sign: int) -> None:
    """Solve ``s' = 0`` for ``s`` on each side of v = 0 and compare the force symbolically."""
    speed = sign * sp.Symbol("speed", positive=True)
    F, ds = lugre_friction(i, speed, s)
    (s_ss,) = sp.solve(ds, s)
    assert sp.simplify(ds.xreplace({s: s_ss})) == 0
    assert sp.simplify(F.xreplace({s: s_ss}) - _stribeck(i, speed)) == 0


def test_steady_force_limits_stiction_and_coulomb() -> None:
    """``F_ss -> Fs`` as v -> 0+ (stiction) and ``F_ss - sigma2 v -> Fc`` as v -> oo."""
    speed = sp.Symbol("speed", positive=True)
    F, ds = lugre_friction(1, speed, s)
    (s_ss,) = sp.solve(ds, s)
    # the limits need the signs of the parameters, which the project's real symbols leave open
    pos = {sy: sp.Symbol(sy.name, positive=True) for sy in P.values()}
    Fss = F.xreplace({s: s_ss}).xreplace(pos)
    Fc, Fs = pos[P["C1"]], pos[P["Fs_ratio"]] * pos[P["C1"]]
    assert sp.simplify(sp.limit(Fss, speed, 0, "+") - Fs) == 0
    assert sp.simplify(sp.limit(Fss - pos[P["D1"]] * speed, speed, sp.oo) - Fc) == 0


def _numeric(params: Parameters) -> Callable[[float, float], tuple[float, float]]:
    """``(F, s')`` of cylinder 1's LuGre model at ``params``, with numpy."""
    vals = {sy: params.value(n) for n, sy in P.items()}
    F, ds = lugre_friction(1, v, s)
    f = sp.lambdify([v, s], [F.xreplace(vals), ds.xreplace(vals)], modules="numpy")
    return lambda vv, ss: tuple(float(a) for a in f(vv, ss))  # type: ignore[return-value]


def _g(params: Parameters, speed: float) -> float:
    return float(params.C1 * (1 + (params.Fs_ratio - 1) * np.exp(-((speed / params.vs) ** 2))))


def test_bristle_is_a_stable_lag_towards_steady_state(params: Parameters) -> None:
    """``d s'/ds = -sigma0 |v|/g(v) < 0`` for v != 0: linear in s, exponentially stable."""
    F, ds = lugre_friction(1, v, s)
    assert sp.diff(ds, s, 2) == 0
    slope = sp.lambdify(v, sp.diff(ds, s).xreplace({sy: params.value(n) for n, sy in P.items()}))
    grid = np.concatenate([-np.logspace(-6, 0, 50), np.logspace(-6, 0, 50)])
    rates = np.array([slope(g) for g in grid])
    assert np.all(rates < 0)
    # the slowest lag is at high speed, where g = Fc: sigma0 |v| / Fc
    assert np.isclose(rates[-1], -params.sigma0 * 1.0 / params.C1, rtol=1e-12)


def test_bristle_set_within_stiction_deflection_is_invariant(params: Parameters) -> None:
    """On ``|s| = Fs/sigma0`` the bristle never moves outward: ``s s' <= 0`` since ``g <= Fs``."""
    f = _numeric(params)
    edge = params.Fs_ratio * params.C1 / params.sigma0
    grid = np.concatenate([-np.logspace(-6, 1, 80), [0.0], np.logspace(-6, 1, 80)])
    for sb in (edge, -edge):
        outward = np.array([sb * f(g, sb)[1] for g in grid])
        assert np.all(outward <= 1e-18 * edge), outward.max()


@pytest.mark.parametrize("speed", SPEEDS)
def test_simulated_bristle_settles_on_the_stribeck_force(params: Parameters, speed: float) -> None:
    f = _numeric(params)
    g = _g(params, speed)
    tau = g / (params.sigma0 * abs(speed))  # time constant of the bristle lag
    sol = scipy.integrate.solve_ivp(
        lambda t, y: [f(speed, y[0])[1]],
        (0.0, 40 * tau), [0.0], method="LSODA", rtol=1e-10, atol=1e-16,
    )  # fmt: skip
    assert sol.success
    force = f(speed, sol.y[0, -1])[0]
    expected = g * np.sign(speed) + params.D1 * speed  # Stribeck, written out
    assert abs(force - expected) <= STEADY_REL_TOL * abs(expected)
    s_ss = g * np.sign(speed) / params.sigma0  # s' = 0 solved by hand
    assert abs(sol.y[0, -1] - s_ss) <= STEADY_REL_TOL * abs(s_ss)


def test_bristle_stays_bounded_under_oscillating_speed(params: Parameters) -> None:
    """A stick-slip-like velocity through zero: the bristle stays inside ``Fs/sigma0``."""
    f = _numeric(params)
    edge = params.Fs_ratio * params.C1 / params.sigma0

    def rhs(t: float, y: np.ndarray) -> list[float]:
        return [f(0.05 * np.sin(2 * np.pi * 5 * t), y[0])[1]]

    sol = scipy.integrate.solve_ivp(rhs, (0.0, 0.4), [0.0], method="LSODA", rtol=1e-9,
                                    atol=1e-14, max_step=1e-3)  # fmt: skip
    assert sol.success
    assert np.max(np.abs(sol.y[0])) <= edge * (1 + 1e-6)
    assert np.max(np.abs(sol.y[0])) > 0.5 * edge  # it does reach the stiction deflection


def test_lugre_plant_reduces_to_coulomb_plant_at_steady_bristles() -> None:
    """With Fs = Fc the Stribeck curve is flat: at s = s_ss(v) LuGre is the Coulomb plant."""
    full, lugre = nhm_plant(), nhm_plant("lugre")
    s1, s2 = sym("s1"), sym("s2")
    speed1, speed2 = sp.Symbol("w1", positive=True), -sp.Symbol("w2", positive=True)
    rep: dict[sp.Basic, sp.Basic] = {Z[3]: speed1, Z[5]: speed2, P["Fs_ratio"]: sp.S.One}
    for si, ds in ((s1, lugre.rhs[10]), (s2, lugre.rhs[11])):
        (sol,) = sp.solve(ds.xreplace(rep), si)
        rep[si] = sol
    for a, b in zip(full.rhs, lugre.rhs[:10], strict=True):
        assert sp.simplify((a - b).xreplace(rep)) == 0
    assert lugre.state_names[10:] == ("s1", "s2") and lugre.state_units[10:] == ("m", "m")

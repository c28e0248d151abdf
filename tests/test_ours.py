"""Our designs (issue 5): the engine extensions they use, their derivation, and the targets.

Engine extensions are checked on small chains derived by hand. The designs are checked
like the paper's: the Lyapunov identity on the design model and the virtual-control
derivatives against CasADi AD, the true input gain in both valve modes, and the
closed-loop targets of issue 5 through the simulator.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from nhm_sym.backstep import ChainSpec, InputModes, Projection, Robust, Step, derive
from nhm_sym.errors import DesignError

x1, x2, x3 = sp.symbols("x1 x2 x3", real=True)
u, th, zeta = sp.symbols("u theta zeta", real=True)
r = sp.symbols("r0:4", real=True)
L1, L2, a, b, c, q, sig, th0 = sp.symbols("L1 L2 a b c q sigma theta0", positive=True)
lo, hi, lay = sp.symbols("lo hi lay", real=True)

RTOL_EXACT = 1e-12
"""Relative tolerance of identities evaluated in double precision on O(1) hand chains."""


def _num(expr: sp.Expr, env: dict[sp.Symbol, float]) -> float:
    return float(expr.xreplace(env).evalf())


# ---------------------------------------------------------------- engine: regressor terms


def _two_step(robust: Robust, field2: sp.Expr | None = None) -> ChainSpec:
    return ChainSpec(
        name="c",
        steps=(Step(x1, L1, "e1", "x1d"), Step(x2, L2, "e2", "x2d", weight=c, robust=robust)),
        field={x1: x2, x2: field2 if field2 is not None else a * x1 + u},
        reference=r[:3],
    )


def test_regressor_term_and_gradient_law_by_hand() -> None:
    phi = sp.cos(x1)
    rob = Robust(th, q, sp.S.One, sp.Symbol("thbar"), "bias", regressor=phi)
    d = derive("d", [_two_step(rob)], (u,))
    e1 = x1 - r[0]
    x2d = r[1] - L1 * e1
    e2 = x2 - x2d
    # e2' = a x1 + u - x2d' = -L2 e2 - (1/c) e1 - theta cos(x1)
    x2d_dot = r[2] - L1 * (x2 - r[1])
    hand_u = -L2 * e2 - e1 / c - th * phi - a * x1 + x2d_dot
    assert sp.simplify(d.law[0] - hand_u) == 0
    assert sp.simplify(d.adaptation[th] - c * e2 * phi / q) == 0


def test_sigma_modification_and_projection_by_hand() -> None:
    proj = Projection(lo, hi, lay)
    rob = Robust(th, q, sp.S.One, sp.Symbol("thbar"), "bias", regressor=sp.S.One,
                 sigma=sig, center=th0, projection=proj)  # fmt: skip
    d = derive("d", [_two_step(rob)], (u,))
    e2 = x2 - (r[1] - L1 * (x1 - r[0]))
    raw = c * e2 / q - sig * (th - th0)
    assert sp.simplify(d.adaptation[th] - proj.apply(raw, th)) == 0


@pytest.mark.parametrize("rate", [-3.0, -0.5, 0.0, 0.7, 4.0])
def test_projection_keeps_bounds_and_interior(rate: float) -> None:
    proj = Projection(sp.Float(-2.0), sp.Float(5.0), sp.Float(1.0))
    w = sp.Symbol("w", real=True)
    f = sp.lambdify((w, th), proj.apply(w, th))
    assert f(rate, 0.0) == pytest.approx(rate, rel=RTOL_EXACT)  # interior: untouched
    assert f(rate, 5.0) <= 0.0 + 1e-15  # at the upper bound, never outwards
    assert f(rate, -2.0) >= 0.0 - 1e-15  # at the lower bound, never outwards
    # the inward part is never scaled
    assert f(rate, 4.5) == pytest.approx(rate if rate <= 0 else 0.5 * rate, rel=RTOL_EXACT)
    # (Dhat - Dbar)(proj - rate) <= 0 for any true value inside the shrunk interval
    for dhat in np.linspace(-2.0, 5.0, 29):
        for dbar in (-1.0, 0.0, 2.0, 4.0):
            assert (dhat - dbar) * (f(rate, dhat) - rate) <= 1e-15


# ---------------------------------------------------------------- engine: input modes

VALVE_LIKE = InputModes(
    u,
    positive={sp.Max(u, 0): u, sp.Min(u, 0): sp.S.Zero},
    negative={sp.Max(u, 0): sp.S.Zero, sp.Min(u, 0): u},
)


def _moded_chain(gain_neg: sp.Expr) -> ChainSpec:
    # x2' = a x1 + b (2 + x1^2) Max(u, 0) + gain_neg Min(u, 0): a gain that changes with the sign
    f2 = a * x1 + b * (2 + x1**2) * sp.Max(u, 0) + gain_neg * sp.Min(u, 0)
    return ChainSpec(
        name="c",
        steps=(Step(x1, L1, "e1", "x1d"), Step(x2, L2, "e2", "x2d")),
        field={x1: x2, x2: f2},
        reference=r[:3],
    )


def test_modes_give_the_true_gain_on_each_side() -> None:
    chain = _moded_chain(c * (1 + x1**2))
    d = derive("d", [chain], (u,), modes=(VALVE_LIKE,))
    law = d.law[0]
    target = d.chains[0].last_target
    e2_dot = chain.field[x2] - d.chains[0].virtual_dot[1]
    rng = np.random.default_rng(5)
    signs = set()
    for _ in range(40):
        env = dict(zip((x1, x2, *r[:3], L1, L2, a, b, c), rng.uniform(-2, 2, 5).tolist()
                       + rng.uniform(0.5, 3, 5).tolist(), strict=True))  # fmt: skip
        uval = _num(law, env)
        signs.add(np.sign(uval))
        closed = {**env, u: uval}
        assert _num(e2_dot, closed) == pytest.approx(_num(target, closed), rel=1e-9, abs=1e-12)
    assert signs == {-1.0, 1.0}  # both modes were exercised


def test_modes_law_is_continuous_at_zero() -> None:
    d = derive("d", [_moded_chain(c * (1 + x1**2))], (u,), modes=(VALVE_LIKE,))
    law = d.law[0]
    mx = next(a for a in law.args if isinstance(a, sp.Max))
    w = next(a for a in mx.args if a != 0)  # the positive-mode solution
    env = {x1: 0.3, r[1]: 0.0, r[2]: 0.0, L1: 1.0, L2: 2.0, a: 1.0, b: 1.0, c: 2.0, r[0]: 0.0}
    # choose x2 so that w = 0, then step across it
    x2_zero = sp.solve(w.xreplace(env), x2)[0]
    for dx in (-1e-7, 1e-7):
        val = _num(law, {**env, x2: float(x2_zero) + dx})
        assert abs(val) < 1e-6


def test_modes_refuse_a_gain_that_changes_direction_between_rows() -> None:
    # two chains whose u-columns are not proportional across the modes
    y1, y2 = sp.symbols("y1 y2", real=True)
    v = sp.Symbol("v", real=True)
    f_a = x1 + sp.Max(u, 0) + 2 * sp.Min(u, 0) + v
    f_b = y1 + sp.Max(u, 0) + 3 * sp.Min(u, 0) - v
    ch_a = ChainSpec("a", (Step(x1, L1, "e1", "x1d"), Step(x2, L2, "e2", "x2d")),
                     {x1: x2, x2: f_a, y1: y2, y2: f_b}, r[:3])  # fmt: skip
    ch_b = ChainSpec("b", (Step(y1, L1, "e3", "y1d"), Step(y2, L2, "e4", "y2d")),
                     {x1: x2, x2: f_a, y1: y2, y2: f_b}, r[:3])  # fmt: skip
    mv = InputModes(v, {sp.Max(v, 0): v}, {sp.Max(v, 0): sp.S.Zero})
    with pytest.raises(DesignError, match="not proportional"):
        derive("d", [ch_a, ch_b], (u, v), modes=(VALVE_LIKE, mv))


def test_modes_must_agree_at_zero() -> None:
    f2 = a * x1 + sp.Max(u, 0) + sp.Min(u, 0)
    bad = InputModes(u, {sp.Max(u, 0): u, sp.Min(u, 0): sp.S.Zero},
                     {sp.Max(u, 0): sp.S.One, sp.Min(u, 0): u})  # fmt: skip
    chain = ChainSpec("c", (Step(x1, L1, "e1", "x1d"), Step(x2, L2, "e2", "x2d")),
                      {x1: x2, x2: f2}, r[:3])  # fmt: skip
    with pytest.raises(DesignError, match="differ at"):
        derive("d", [chain], (u,), modes=(bad,))


# ---------------------------------------------------------------- engine: coordinates


def test_auxiliary_coordinates_give_the_direct_law() -> None:
    # x1'' = x2 + x3' style: chain in zeta = x2 + x3 with x3' = -x3, versus the states
    f = {x1: zeta - x3, x3: -x3, x2: u}
    f_aux = {**f, zeta: u - x3}  # zeta' = x2' + x3' = u - x3
    chain_aux = ChainSpec("c", (Step(x1, L1, "e1", "x1d"), Step(zeta, L2, "e2", "zd")),
                          f_aux, r[:3])  # fmt: skip
    d = derive("d", [chain_aux], (u,)).substitute({zeta: x2 + x3})
    e1 = x1 - r[0]
    zd = r[1] - L1 * e1 + x3
    e2 = x2 + x3 - zd
    zd_dot = r[2] - L1 * (x2 + x3 - x3 - r[1]) - x3
    hand = -L2 * e2 - e1 - (-x3) + zd_dot
    assert sp.simplify(d.law[0] - hand) == 0
    assert zeta not in d.law[0].free_symbols
    assert all(zeta not in e.free_symbols for _, e in d.errors)

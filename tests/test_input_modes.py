"""The input modes (:mod:`nhm_sym.input_modes`) on small hand chains: the law uses each
side's gain, is continuous at zero, and the engine refuses modes it cannot choose by sign."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from nhm_sym.backstep import ChainSpec, Step, derive
from nhm_sym.errors import DesignError
from nhm_sym.input_modes import InputModes

x1, x2 = sp.symbols("x1 x2", real=True)
u = sp.Symbol("u", real=True)
r = sp.symbols("r0:4", real=True)
L1, L2, a, b, c = sp.symbols("L1 L2 a b c", positive=True)


def _num(expr: sp.Expr, env: dict[sp.Symbol, float]) -> float:
    return float(expr.xreplace(env).evalf())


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

"""The generic backstepping engine, on small chains derived by hand.

Nothing here is hydraulic. Each derived quantity is compared with a hand
derivation (written out below) or with an independent mechanism: time derivatives
are recomputed by making the states functions of ``t`` and letting sympy
differentiate in ``t``, a route that shares no code with
:func:`nhm_sym.backstep.total_derivative`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import pytest
import sympy as sp

from nhm_sym.backstep import ChainSpec, Step, derive, total_derivative
from nhm_sym.errors import DesignError, NhmError
from nhm_sym.robust import Robust

t = sp.Symbol("t", real=True)
x1, x2, x3, y1, y2 = sp.symbols("x1 x2 x3 y1 y2", real=True)
u, w1, w2 = sp.symbols("u w1 w2", real=True)
r = sp.symbols("r0:4", real=True)
L1, L2, L3, a, eps, q, c = sp.symbols("L1 L2 L3 a eps q c", positive=True)
Dhat, Dbar = sp.symbols("Dhat Dbar", real=True)


def _zero(e: sp.Expr) -> bool:
    return bool(sp.simplify(e) == 0)


def time_derivative(
    expr: sp.Expr,
    field: Mapping[sp.Symbol, sp.Expr],
    reference: Sequence[sp.Symbol],
    adaptation: Mapping[sp.Symbol, sp.Expr],
) -> sp.Expr:
    """``d/dt expr`` by turning every state into ``s(t)`` and differentiating in ``t``."""
    moving = [*field, *adaptation, *reference]
    fun = {s: sp.Function(f"{s.name}_t", real=True)(t) for s in moving}
    back = {f: s for s, f in fun.items()}
    d = sp.diff(expr.xreplace(fun), t)
    rates = {sp.Derivative(fun[s], t): rate for s, rate in {**field, **adaptation}.items()}
    rates |= {
        sp.Derivative(fun[ri], t): rn for ri, rn in zip(reference[:-1], reference[1:], strict=True)
    }
    d = d.xreplace(rates).xreplace(back)
    return d.replace(lambda e: isinstance(e, sp.DiracDelta), lambda e: sp.S.Zero)


# ---------------------------------------------------------------- total_derivative


def test_total_derivative_by_hand() -> None:
    expr = r[0] * x1**2 + Dhat * sp.sin(x2) + c * x1
    field = {x1: x2, x2: -x1}
    adaptation = {Dhat: x1**2}
    hand = r[1] * x1**2 + 2 * r[0] * x1 * x2 + x1**2 * sp.sin(x2) - Dhat * sp.cos(x2) * x1
    hand += c * x2  # c is a constant: it has no rate
    got = total_derivative(expr, field, r[:2], adaptation)
    assert _zero(got - hand)
    assert _zero(got - time_derivative(expr, field, r[:2], adaptation))


def test_total_derivative_drops_the_dirac_of_sgn() -> None:
    field = {x1: x2, x2: -x1}
    got = total_derivative(sp.sign(x1) * x2 + sp.Abs(x1), field, r[:1], {})
    assert not got.has(sp.DiracDelta)
    assert _zero(got - (-sp.sign(x1) * x1 + sp.sign(x1) * x2))


def test_total_derivative_of_sgn_and_abs_whose_argument_sympy_cannot_call_real() -> None:
    """``x/k`` with a real ``k`` might be ``x/0``: sympy leaves ``d sign(x/k)/dx`` unevaluated.

    The engine must still drop the Dirac part and give ``d|a|/dt = sgn(a) a'``; the paper's
    exact-form errors are all of this kind (they divide by real parameters).
    """
    k = sp.Symbol("k", real=True)
    assert (x1 / k).is_extended_real is None  # the premise: sympy cannot tell
    field = {x1: x2, x2: -x1}
    got = total_derivative(sp.sign(x1 / k) * x2 + sp.Abs(x2 / k), field, r[:1], {})
    assert not got.atoms(sp.Derivative, sp.re, sp.im, sp.DiracDelta)
    assert _zero(got - (-sp.sign(x1 / k) * x1 + sp.sign(x2 / k) * (-x1) / k))


def test_exact_form_chain_over_real_parameters_has_no_unevaluated_derivative() -> None:
    k = sp.Symbol("k", real=True)
    spec = ChainSpec(
        "real", (Step(x1, L1, "e1", "x1d"),
                 Step(x2, L2, "e2", "x2d", robust=Robust(Dhat, q, eps, Dbar, "D")),
                 Step(x3, L3, "e3", "x3d", robust=Robust(w1, q, eps, w2, "D'"))),
        {x1: x2 / k, x2: x3 / k, x3: u}, r, form="exact", adaptation="paper",
    )  # fmt: skip
    d = derive("real", [spec], [u])
    for e in (*d.chains[0].virtual_dot, *d.law):
        assert not e.atoms(sp.Derivative, sp.re, sp.im, sp.DiracDelta)
    assert d.law[0].has(sp.sign)


def test_total_derivative_needs_the_next_reference_derivative() -> None:
    with pytest.raises(DesignError, match=r"r\^\(2\)"):
        total_derivative(r[1] * x1, {x1: x2}, r[:2], {})
    assert total_derivative(r[1] * x1, {x1: x2}, r[:3], {}) == r[2] * x1 + r[1] * x2


# ---------------------------------------------------------------- hand-derived chains


def _double_integrator(**kw: object) -> ChainSpec:
    return ChainSpec(
        name="di",
        steps=(Step(x1, L1, "e1", "x1d"), Step(x2, L2, "e2", "x2d", **kw)),  # type: ignore[arg-type]
        field={x1: x2, x2: u},
        reference=r[:3],
    )


def test_double_integrator_by_hand() -> None:
    """x1' = x2, x2' = u.

    By hand: e1 = x1 - r; V1 = e1^2/2, x2d = r' - L1 e1; e2 = x2 - x2d,
    x2d' = r'' - L1 (x2 - r'); V = V1 + e2^2/2, V' = -L1 e1^2 + e1 e2 + e2 (u - x2d'),
    so u = x2d' - e1 - L2 e2.
    """
    d = derive("di", [_double_integrator()], [u])
    (c0,) = d.chains
    e1 = x1 - r[0]
    x2d = r[1] - L1 * e1
    e2 = x2 - x2d
    x2d_dot = r[2] - L1 * (x2 - r[1])
    law = x2d_dot - e1 - L2 * e2
    assert _zero(c0.errors[0] - e1) and _zero(c0.errors[1] - e2)
    assert c0.virtual == (r[0], c0.virtual[1]) and _zero(c0.virtual[1] - x2d)
    assert _zero(c0.virtual_dot[0] - r[1]) and _zero(c0.virtual_dot[1] - x2d_dot)
    assert _zero(d.law[0] - law)
    assert c0.couplings == (1,)
    assert _zero(c0.lyapunov - (e1**2 + e2**2) / 2)
    assert d.input_gain == sp.Matrix([[1]])
    assert c0.error_matrix() == sp.Matrix([[-L1, 1], [-1, -L2]])
    named = c0.named()
    assert set(named) == {"e1", "e2", "x1d", "x2d", "x1d_dot", "x2d_dot"}
    assert d.named()["u"] == d.law[0] and "V_di" in d.named()


def _robust_chain(
    form: str = "smooth", adaptation: str = "smooth", weight: sp.Expr = 1
) -> ChainSpec:
    """x1' = x2, x2' = x3 + a sin(x1), x3' = (2 + cos x1) u, robust term at step 2."""
    return ChainSpec(
        name="rb",
        steps=(
            Step(x1, L1, "e1", "x1d"),
            Step(x2, L2, "e2", "x2d", weight=weight, robust=Robust(Dhat, q, eps, Dbar, "D")),
            Step(x3, L3, "e3", "x3d"),
        ),
        field={x1: x2, x2: x3 + a * sp.sin(x1), x3: (2 + sp.cos(x1)) * u},
        reference=r,
        form=form,  # type: ignore[arg-type]
        adaptation=adaptation,  # type: ignore[arg-type]
    )


@pytest.mark.parametrize("form", ["smooth", "exact"])
def test_robust_chain_by_hand(form: str) -> None:
    """A robust term at step 2 and its adaptation; derivatives by the t-route, law by hand.

    By hand: x2d = r' - L1 e1; x3d = -a sin x1 + x2d' - e1 - L2 e2 - Dhat s(e2);
    Dhat' = a(e2)/q; u = (x3d' - e2 - L3 e3)/(2 + cos x1), with s = tanh(./eps),
    a(e) = e tanh(e/eps) (smooth) or s = sgn, a(e) = |e| (exact, adaptation "paper").
    """
    adaptation = "smooth" if form == "smooth" else "paper"
    d = derive("rb", [_robust_chain(form, adaptation)], [u])
    (c0,) = d.chains
    s = sp.tanh if form == "smooth" else None
    e1 = x1 - r[0]
    x2d = r[1] - L1 * e1
    e2 = x2 - x2d
    field = {x1: x2, x2: x3 + a * sp.sin(x1), x3: (2 + sp.cos(x1)) * u}
    x2d_dot = time_derivative(x2d, field, r, {})
    s2 = s(e2 / eps) if s is not None else sp.sign(e2)
    dhat_dot = e2 * sp.tanh(e2 / eps) / q if form == "smooth" else sp.Abs(e2) / q
    x3d = -a * sp.sin(x1) + x2d_dot - e1 - L2 * e2 - Dhat * s2
    e3 = x3 - x3d
    x3d_dot = time_derivative(x3d, field, r, {Dhat: dhat_dot})
    law = (x3d_dot - e2 - L3 * e3) / (2 + sp.cos(x1))
    assert _zero(c0.virtual[1] - x2d) and _zero(c0.virtual[2] - x3d)
    assert _zero(c0.virtual_dot[2] - x3d_dot)
    assert _zero(c0.adaptation[Dhat] - dhat_dot)
    assert _zero(d.law[0] - law)
    assert _zero(d.input_gain[0, 0] - (2 + sp.cos(x1)))
    assert _zero(c0.lyapunov - (e1**2 + e2**2 + e3**2 + q * (Dhat - Dbar) ** 2) / 2)
    assert c0.virtual_dot[2].has(sp.tanh if form == "smooth" else sp.sign)
    assert not any(e.has(sp.DiracDelta) for e in c0.virtual_dot)


def test_exact_form_is_the_smooth_form_with_tanh_replaced_by_sgn() -> None:
    """Up to the step whose derivative first differentiates the robust term, the two agree."""
    smooth = derive("rb", [_robust_chain("smooth")], [u]).chains[0]
    exact = derive("rb", [_robust_chain("exact", "paper")], [u]).chains[0]
    e2 = smooth.errors[1]
    to_sgn = {sp.tanh(e2 / eps): sp.sign(e2)}
    assert _zero(exact.virtual[2] - smooth.virtual[2].xreplace(to_sgn))
    assert smooth.virtual[2].has(sp.tanh) and not exact.virtual[2].has(sp.tanh)
    assert exact.virtual[2].has(sp.sign)


# ---------------------------------------------------------------- the Lyapunov identity


@pytest.mark.parametrize("weight", [sp.S.One, w2])
def test_lyapunov_identity_with_weights(weight: sp.Expr) -> None:
    """Along the closed loop, ``V' = -sum w_k L_k e_k^2 - w2 Dbar a(e2)`` (smooth adaptation).

    With a weight on step 2, the cross terms ``b_k e_k e_{k+1}`` must still cancel:
    the engine scales the next step's back-coupling by ``w_{k}/w_{k+1}``.
    """
    d = derive("rb", [_robust_chain(weight=weight)], [u])
    (c0,) = d.chains
    field = {x1: x2, x2: x3 + a * sp.sin(x1), x3: ((2 + sp.cos(x1)) * u).xreplace({u: d.law[0]})}
    Vdot = time_derivative(c0.lyapunov, field, r, c0.adaptation)
    e1, e2, e3 = c0.errors
    expected = -(L1 * e1**2 + weight * L2 * e2**2 + L3 * e3**2)
    expected -= weight * Dbar * e2 * sp.tanh(e2 / eps)
    assert sp.expand(Vdot - expected) == 0
    # the error system is M e - Dhat s(e2) e_2 with M from the couplings and weights
    M = c0.error_matrix()
    assert M == sp.Matrix([[-L1, 1, 0], [-1 / weight, -L2, 1], [0, -weight, -L3]])


# ---------------------------------------------------------------- several inputs


def test_coupled_inputs_are_solved_jointly() -> None:
    """Two chains, x2' = u + w, y2' = u - w: B = [[1, 1], [1, -1]]; each e_last' hits its target."""
    cx = ChainSpec("cx", (Step(x1, L1, "e1", "x1d"), Step(x2, L2, "e2", "x2d")),
                   {x1: x2, x2: u + w1}, r[:3])  # fmt: skip
    cy = ChainSpec("cy", (Step(y1, L1, "f1", "y1d"), Step(y2, L3, "f2", "y2d")),
                   {y1: y2, y2: u - w1}, r[:3])  # fmt: skip
    d = derive("two", [cx, cy], [u, w1])
    assert d.input_gain == sp.Matrix([[1, 1], [1, -1]])
    for chain, xf in zip(d.chains, (x2, y2), strict=True):
        lhs = chain.spec.field[xf].xreplace(dict(zip(d.inputs, d.law, strict=True)))
        e_last_dot = lhs - chain.virtual_dot[-1]
        assert _zero(e_last_dot - chain.last_target)
    # hand: with Tx = x2d' - e1 - L2 e2 and Ty likewise, u = (Tx + Ty)/2, w = (Tx - Ty)/2
    tx = d.chains[0].virtual_dot[1] + d.chains[0].last_target
    ty = d.chains[1].virtual_dot[1] + d.chains[1].last_target
    assert _zero(d.law[0] - (tx + ty) / 2) and _zero(d.law[1] - (tx - ty) / 2)


# ---------------------------------------------------------------- ill-posed chains


def test_next_state_not_entering_raises() -> None:
    spec = ChainSpec("bad", (Step(x1, L1, "e1", "x1d"), Step(x2, L2, "e2", "x2d")),
                     {x1: sp.sin(x1), x2: u}, r[:3])  # fmt: skip
    with pytest.raises(DesignError, match=r"'bad', step 1.*x2 does not enter"):
        derive("bad", [spec], [u])


def test_non_affine_chain_raises() -> None:
    spec = ChainSpec("bad", (Step(x1, L1, "e1", "x1d"), Step(x2, L2, "e2", "x2d")),
                     {x1: x2**3, x2: u}, r[:3])  # fmt: skip
    with pytest.raises(DesignError, match="not affine in x2"):
        derive("bad", [spec], [u])


def test_law_not_affine_in_the_input_raises() -> None:
    spec = ChainSpec("bad", (Step(x1, L1, "e1", "x1d"), Step(x2, L2, "e2", "x2d")),
                     {x1: x2, x2: sp.sin(u)}, r[:3])  # fmt: skip
    with pytest.raises(DesignError, match="not affine in u"):
        derive("bad", [spec], [u])


def test_input_that_does_not_reach_raises() -> None:
    cx = ChainSpec("cx", (Step(x1, L1, "e1", "x1d"), Step(x2, L2, "e2", "x2d")),
                   {x1: x2, x2: u}, r[:3])  # fmt: skip
    cy = ChainSpec("cy", (Step(y1, L1, "f1", "y1d"), Step(y2, L3, "f2", "y2d")),
                   {y1: y2, y2: -y1}, r[:3])  # fmt: skip
    with pytest.raises(DesignError, match="does not reach"):
        derive("two", [cx, cy], [u, w1])


def test_singular_input_gain_raises() -> None:
    cx = ChainSpec("cx", (Step(x1, L1, "e1", "x1d"), Step(x2, L2, "e2", "x2d")),
                   {x1: x2, x2: u + w1}, r[:3])  # fmt: skip
    cy = ChainSpec("cy", (Step(y1, L1, "f1", "y1d"), Step(y2, L3, "f2", "y2d")),
                   {y1: y2, y2: 2 * u + 2 * w1}, r[:3])  # fmt: skip
    with pytest.raises(DesignError, match="singular"):
        derive("two", [cx, cy], [u, w1])


def test_chain_and_input_counts_must_match() -> None:
    with pytest.raises(DesignError, match="1 chains for 2 inputs"):
        derive("di", [_double_integrator()], [u, w1])


def test_too_few_reference_derivatives_raise() -> None:
    with pytest.raises(DesignError, match=r"r \.\. r\^\(2\)"):
        ChainSpec("di", (Step(x1, L1, "e1", "x1d"), Step(x2, L2, "e2", "x2d")),
                  {x1: x2, x2: u}, r[:2])  # fmt: skip


def test_single_step_chain_is_the_output_loop() -> None:
    """One step, ``x1' = a x1 + b u``: the law gives ``e1' = -L1 e1`` on the model."""
    a, b = sp.symbols("a b", positive=True)
    d = derive("one", [ChainSpec("one", (Step(x1, L1, "e1", "x1d"),), {x1: a * x1 + b * u},
                                 r[:2])], (u,))  # fmt: skip
    closed = (a * x1 + b * u).xreplace({u: d.law[0]}) - r[1]
    assert sp.simplify(closed + L1 * (x1 - r[0])) == 0


def test_empty_chain_and_missing_field_raise() -> None:
    with pytest.raises(DesignError, match="at least one step"):
        ChainSpec("none", (), {x1: u}, r[:2])
    with pytest.raises(DesignError, match="no field entry for state x2"):
        ChainSpec("gap", (Step(x1, L1, "e1", "x1d"), Step(x2, L2, "e2", "x2d")), {x1: x2}, r[:3])


def test_design_error_is_an_nhm_error() -> None:
    assert issubclass(DesignError, NhmError)


def test_uncertain_terms_are_dropped_from_the_field() -> None:
    spec = ChainSpec("unc", (Step(x1, L1, "e1", "x1d"), Step(x2, L2, "e2", "x2d")),
                     {x1: x2 + a * sp.sin(x1), x2: u}, r[:3],
                     uncertain={x1: a * sp.sin(x1)})  # fmt: skip
    assert spec.known_field() == {x1: x2, x2: u}
    d = derive("unc", [spec], [u])
    assert _zero(d.chains[0].virtual[1] - (r[1] - L1 * (x1 - r[0])))  # no -a sin(x1) compensation

"""The paper's designs (full u1/u2 chains and the reduced chain of Fig. 3), checked independently.

* Every analytic derivative ``z_k^d'`` against CasADi's forward AD (``jtimes``) of
  the virtual control along the chain's declared field, the reference chain and the
  adaptation laws, at seeded random in-domain points; and against central finite
  differences of ``z_k^d(t)`` along a trajectory integrated with scipy.
* The closed loop: ``e'`` by AD along the field with ``u`` = the law, against the
  error system (31)/(46) ``e' = M e - Dhat tanh(e/eps)``, and ``M`` against (31)/(46)
  transcribed from docs/design.md#the-papers-error-systems.
* The Lyapunov identity with the smooth adaptation law, and the bound the paper's
  ``|e|/q`` law leaves.
* The last step's input gain, and the sizes of the expressions.

Relative errors are measured against the rounding scale of the quantity: for an AD
directional derivative ``J wdot`` the scale is ``|J| |wdot|`` (the sum of the absolute
contributions), so cancellation between large terms does not make a correct result
look wrong, and a missing term is still seen at its own size.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np
import pytest
import scipy.integrate
import scipy.optimize
import sympy as sp

from nhm_sym import catalog
from nhm_sym.backstep import ChainResult, Design
from nhm_sym.derivation_report import cse_ops
from nhm_sym.designs import paper
from nhm_sym.emit.casadi import to_casadi
from nhm_sym.params import Parameters
from nhm_sym.plant import P, nhm_plant, reduced_plant, state_space
from nhm_sym.robust import ABS_SMOOTHING_BOUND
from nhm_sym.symbols import Z
from nhm_sym.testing.sampling import PRESSURE_MARGIN, STROKE_FRACTION, random_inputs

N_POINTS = 128
"""Random in-domain points per check (the issue asks for >= 100)."""
EPS = float(np.finfo(float).eps)
AD_REL_TOL = 64 * EPS
"""Analytic vs AD derivative, relative to the rounding scale (the sum of the magnitudes of
the chain-rule terms): both sides are exact up to rounding, each term a few roundings deep,
so they agree to a small multiple of eps of that scale; 64 eps leaves a few times the
deepest expression's (z9d') worst, and a term lost or wrong by more than that fails."""
LOOP_REL_TOL = 256 * EPS
"""Closed-loop error system and Lyapunov identity, relative to their rounding scales: the
law divides by B and the AD side cancels z9' against z9d' (terms of 1e9 Pa/s), a few more
roundings than the derivatives, and the paper law's |e| is a kink; 256 eps leaves a few
times the worst of the three chains."""
CONVERSION_REL_TOL = 1024 * EPS
"""CasADi conversion against lambdify of the same design expressions, relative to the
rounding scale: two evaluation orders of expressions holding ``1 - tanh(a)**2``, which both
evaluate cancelling near a saturated tanh, so each side's rounding is amplified there and
they drift further apart than analytic and AD derivatives do; 1024 eps leaves a few times
the worst chain."""
TEETH = 1e3
"""A deliberately wrong derivative (a dropped input or adaptation rate) must miss by at
least this many tolerances, or the check could not tell right from wrong."""
TINY = np.finfo(float).tiny
CONVERSION_POINTS = 16
"""Points at which the CasADi conversion is compared with sympy's own evaluation (slow)."""

FD_STEP = 2e-7
"""s, central-difference step: 1/2300 of the fastest time scale of the trajectory (the
hydraulic mode, ~2.2e3 rad/s, asserted in the test), so the truncation error (h w)^2/6 is
~3e-8 relative; the integrator's error (rtol 1e-13) over 2h adds ~1e-13/(h w) = 2e-10."""
FD_REL_TOL = 1e-6
"""Finite difference vs analytic derivative along the trajectory: 30x the truncation
estimate above, and still 3 orders below what dropping the input costs (checked)."""
FD_HORIZON = 5e-3
"""s, length of the simulated trajectory."""
FD_TIMES = 25
"""Points along the trajectory at which the finite difference is taken."""

# A first prototype measured count_ops 1,267 (z9d) and 12,493 (z9d') before cse, 202 and 600
# after. Bands of about +-25 % catch both an expression blow-up and a lost block of terms.
Z9D_OPS = (950, 1600)
Z9D_DOT_OPS = (9400, 16000)
Z9D_CSE_MAX = 300
Z9D_DOT_CSE_MAX = 1000  # the guard is 2000; the prototype needed 600
SEED = 20091216  # CDC 2009


# ---------------------------------------------------------------- compiled chains


@dataclass(frozen=True)
class Chain:
    """One chain of a design compiled to CasADi, with its AD references.

    Every function takes ``(z, r, rn, dhat, u)``: states in the plant's order, the
    reference ``r0 .. rn`` of the design, the next reference derivative ``r^(n+1)``, the
    adaptive estimates of the design, and the spool inputs.
    """

    design: Design
    chain: ChainResult
    plant_states: tuple[sp.Symbol, ...]
    derivative: ca.Function
    """-> (AD of z_k^d, analytic z_k^d', scale, AD with u = 0, AD with Dhat' = 0)"""
    virtual: ca.Function
    """-> (z_k^d for every step, e, known field, adaptation rates)"""
    loop: ca.Function
    """-> (AD e', M e - Dhat s(e), scale, AD V', -sum w L e^2, V scale, smoothing gap, bound)"""
    field_jacobian: ca.Function
    """-> d(known field)/dz, for the time scales of a trajectory"""


def _sym_inputs(design: Design, states: Sequence[sp.Symbol]) -> tuple[list[ca.SX], dict[Any, Any]]:
    ref = max((c.spec.reference for c in design.chains), key=len)
    z = ca.SX.sym("z", len(states))
    r = ca.SX.sym("r", len(ref))
    rn = ca.SX.sym("rn")
    dhat = ca.SX.sym("dhat", len(design.estimates))
    u = ca.SX.sym("u", len(design.inputs))
    env: dict[Any, Any] = {}
    for group, xs in ((states, z), (ref, r), (design.estimates, dhat), (design.inputs, u)):
        for i, s in enumerate(group):
            env[s] = xs[i]
    return [z, r, rn, dhat, u], env


def compile_chain(
    design: Design, index: int, states: Sequence[sp.Symbol], values: dict[sp.Symbol, float]
) -> Chain:
    """Build the CasADi functions of chain ``index``; constants enter as numbers."""
    c = design.chains[index]
    args, env = _sym_inputs(design, states)
    z, r, rn, dhat, u = args
    env |= values
    env |= {s.robust.bound: 0.0 for s in c.spec.steps if s.robust is not None}  # Dbar = 0
    known = c.spec.known_field()
    est = design.estimates
    field = ca.vertcat(*to_casadi([known[s] for s in states], env))
    adapt = ca.vertcat(*to_casadi([design.adaptation[e] for e in est], env))
    w = ca.vertcat(z, r, dhat)

    def rates(f: Any, a: Any) -> Any:
        return ca.vertcat(f, r[1:], rn, a)

    wdot = rates(field, adapt)
    zd = ca.vertcat(*to_casadi(list(c.virtual[1:]), env))
    zd_dot = ca.vertcat(*to_casadi(list(c.virtual_dot[1:]), env))
    scale = ca.mtimes(ca.fabs(ca.jacobian(zd, w)), ca.fabs(wdot))
    no_u = ca.jtimes(zd, w, ca.substitute(wdot, u, ca.DM.zeros(u.shape)))
    no_adapt = ca.jtimes(zd, w, rates(field, ca.DM.zeros(adapt.shape)))
    derivative = ca.Function(
        "derivative", args, [ca.jtimes(zd, w, wdot), zd_dot, scale, no_u, no_adapt]
    )
    e = ca.vertcat(*to_casadi(list(c.errors), env))
    virtual = ca.Function("virtual", args, [zd, e, field, adapt])

    # closed loop: the field with u = the law
    law = ca.vertcat(*to_casadi(list(design.law), env))
    wdot_cl = ca.substitute(wdot, u, law)
    e_dot = ca.jtimes(e, w, wdot_cl)
    M = ca.SX(np.zeros((len(c.errors), len(c.errors))))
    Msym = c.error_matrix()
    for i in range(Msym.rows):
        for j in range(Msym.cols):
            if Msym[i, j] != 0:
                M[i, j] = to_casadi([Msym[i, j]], env)[0]
    robust = []
    gap, bound = ca.SX(0), ca.SX(0)
    wL = ca.SX(0)
    for k, s in enumerate(c.spec.steps):
        weight = to_casadi([s.weight], env)[0]
        wL += weight * to_casadi([s.gain], env)[0] * e[k] ** 2
        if s.robust is None:
            robust.append(ca.SX(0))
            continue
        dh, eps = env[s.robust.estimate], to_casadi([s.robust.eps], env)[0]
        robust.append(dh * ca.tanh(e[k] / eps))
        gap += weight * dh * (ca.fabs(e[k]) - e[k] * ca.tanh(e[k] / eps))
        bound += weight * dh * ABS_SMOOTHING_BOUND * eps
    expected = ca.mtimes(M, e) - ca.vertcat(*robust)
    e_scale = (
        ca.mtimes(ca.fabs(ca.jacobian(e, w)), ca.fabs(wdot_cl))
        + ca.mtimes(ca.fabs(M), ca.fabs(e))
        + ca.fabs(ca.vertcat(*robust))
    )
    V = to_casadi([c.lyapunov], env)[0]
    V_dot = ca.jtimes(V, w, wdot_cl)
    V_scale = ca.mtimes(ca.fabs(ca.jacobian(V, w)), ca.fabs(wdot_cl))
    loop = ca.Function("loop", args, [e_dot, expected, e_scale, V_dot, -wL, V_scale, gap, bound])
    jac = ca.Function("field_jacobian", args, [ca.jacobian(field, z)])
    return Chain(design, c, tuple(states), derivative, virtual, loop, jac)


def rel_err(a: np.ndarray, b: np.ndarray, scale: np.ndarray) -> np.ndarray:
    """``|a - b| / max(|a|, |b|, scale)``: relative to the rounding scale of the quantity."""
    floor = np.maximum.reduce([np.abs(a), np.abs(b), np.abs(scale), np.full_like(a, TINY)])
    out: np.ndarray = np.abs(a - b) / floor
    return out


@dataclass(frozen=True)
class Points:
    """Columns of random in-domain inputs ``(z, r, rn, dhat, u)`` for the mapped functions."""

    columns: tuple[np.ndarray, ...]

    @property
    def n(self) -> int:
        return int(self.columns[0].shape[1])


def sample_points(virtual_spec: str, plant_spec: str, n: int, seed: int) -> Points:
    """``n`` points from :func:`nhm_sym.testing.sampling.random_inputs` (states, references,
    estimates).

    ``r^(n+1)`` and the spools are drawn like the sampler draws their neighbours: the next
    reference derivative at the size a filtered step reaches, spools over both modes.
    """
    rng = np.random.default_rng(seed)
    vspec, pspec = catalog.function_spec(virtual_spec), catalog.function_spec(plant_spec)
    cols: list[list[np.ndarray]] = [[], [], [], [], []]
    for _ in range(n):
        z, r, dhat, _p = random_inputs(vspec, rng)
        u = random_inputs(pspec, rng)[1]
        rn = rng.uniform(-1, 1, 1) * 0.01 * 20.0 ** len(r)
        for col, val in zip(cols, (z, r, rn, dhat, u), strict=True):
            col.append(val)
    return Points(tuple(np.array(c).T for c in cols))


def evaluate(f: ca.Function, pts: Points) -> list[np.ndarray]:
    return [np.asarray(o) for o in f.map(pts.n)(*pts.columns)]


# ---------------------------------------------------------------- fixtures

CASES = {
    # name: (design fixture, chain index, virtual spec, plant spec, plant states)
    "paper-u1": ("paper_smooth", 0, "nhm_paper_virtual", "nhm_plant", Z),
    "paper-u2": ("paper_smooth", 1, "nhm_paper_virtual", "nhm_plant", Z),
    "reduced": ("paper_reduced_smooth", 0, "nhm_paper_reduced_virtual", "nhm_reduced_plant",
                reduced_plant().states),
}  # fmt: skip


@pytest.fixture(scope="module", params=sorted(CASES))
def case(request: pytest.FixtureRequest, values: dict[sp.Symbol, float]) -> tuple[Chain, Points]:
    fixture, index, vspec, pspec, states = CASES[request.param]
    design = request.getfixturevalue(fixture)
    chain = compile_chain(design, index, states, values)
    return chain, sample_points(vspec, pspec, N_POINTS, SEED + index)


# ---------------------------------------------------------------- (a) derivatives vs AD


def test_virtual_derivatives_match_casadi_ad(case: tuple[Chain, Points]) -> None:
    chain, pts = case
    ad, analytic, scale, no_u, no_adapt = evaluate(chain.derivative, pts)
    err = rel_err(ad, analytic, scale)
    names = [s.virtual + "'" for s in chain.chain.spec.steps[1:]]
    worst = dict(zip(names, err.max(axis=1), strict=True))
    print(f"\n{chain.chain.spec.name} AD vs analytic, worst relative error: {worst}")
    assert np.all(np.isfinite(ad)) and np.all(np.isfinite(analytic))
    assert err.max() <= AD_REL_TOL, worst
    # teeth: the last virtual control's derivative sees the input (u1 through z7' in z9d'),
    # the ones after a robust step see the adaptation rates
    assert rel_err(no_u[-1], analytic[-1], scale[-1]).min() > TEETH * AD_REL_TOL
    first_robust = next(k for k, s in enumerate(chain.chain.spec.steps) if s.robust is not None)
    for k in range(first_robust, len(names)):
        assert rel_err(no_adapt[k], analytic[k], scale[k]).max() > TEETH * AD_REL_TOL, names[k]


def test_casadi_conversion_matches_sympy_evaluation(
    case: tuple[Chain, Points], values: dict[sp.Symbol, float]
) -> None:
    """The AD checks run on CasADi conversions; ``sympy.lambdify`` evaluates the same
    expressions without the converter, so a conversion slip cannot hide in both sides."""
    chain, pts = case
    c, d = chain.chain, chain.design
    ref = max((ch.spec.reference for ch in d.chains), key=len)
    exprs = [e.xreplace(values) for e in (*c.virtual[1:], *c.virtual_dot[1:])]
    mods = [{"SignedSqrt": lambda a: np.sign(a) * np.sqrt(np.abs(a))}, "numpy"]
    args = [list(chain.plant_states), list(ref), list(d.estimates), list(d.inputs)]
    f = sp.lambdify(args, exprs, modules=mods, cse=True)
    z, r, rn, dhat, u = (col[:, :CONVERSION_POINTS] for col in pts.columns)
    sub = Points((z, r, rn, dhat, u))
    zd = evaluate(chain.virtual, sub)[0]
    _, zd_dot, scale, _, _ = evaluate(chain.derivative, sub)
    by_sympy = np.array([f(z[:, j], r[:, j], dhat[:, j], u[:, j]) for j in range(sub.n)]).T
    n = zd.shape[0]
    err_zd = rel_err(by_sympy[:n], zd, zd)
    err_dot = rel_err(by_sympy[n:], zd_dot, scale)
    print(f"\n{c.spec.name} CasADi vs lambdify: z_k^d {err_zd.max():.2e}, "
          f"z_k^d' {err_dot.max():.2e}")  # fmt: skip
    assert err_zd.max() <= CONVERSION_REL_TOL and err_dot.max() <= CONVERSION_REL_TOL


def test_exact_form_derivatives_match_casadi_ad(values: dict[sp.Symbol, float]) -> None:
    """Exact form (``sgn``, ``|e|``): CasADi differentiates ``sign`` to 0 and ``fabs`` to
    ``sign``, which is what the engine does away from the switching surfaces (hit with
    probability zero by random points)."""
    designs = [
        (paper.paper_design(form="exact"), 0, "nhm_paper_virtual", "nhm_plant", Z),
        (paper.paper_design(form="exact", adaptation="paper"), 1, "nhm_paper_virtual",
         "nhm_plant", Z),
        (paper.paper_reduced_design(form="exact", adaptation="paper"), 0,
         "nhm_paper_reduced_virtual", "nhm_reduced_plant", reduced_plant().states),
    ]  # fmt: skip
    for design, index, vspec, pspec, states in designs:
        chain = compile_chain(design, index, states, values)
        assert any(e.has(sp.sign) for e in chain.chain.virtual_dot)
        pts = sample_points(vspec, pspec, N_POINTS, SEED + 7)
        ad, analytic, scale, _, _ = evaluate(chain.derivative, pts)
        err = rel_err(ad, analytic, scale)
        print(f"\nexact {design.name}/{design.chains[index].spec.name} AD vs analytic, "
              f"worst {err.max():.2e}")  # fmt: skip
        assert err.max() <= AD_REL_TOL


# ---------------------------------------------------------------- (a) derivatives vs FD


def _sine_reference(
    n: int, amplitude: float = 0.01, omega: float = 20.0
) -> Callable[[float], np.ndarray]:
    """``r^(k)(t)`` of ``amplitude sin(omega t)``, k = 0 .. n, analytically."""
    k = np.arange(n + 1)
    return lambda t: amplitude * omega**k * np.sin(omega * t + k * np.pi / 2)


def _steady_point(chain: Chain, params: Parameters) -> tuple[np.ndarray, np.ndarray]:
    """A state moving steadily along the chain's known field, and the spools that keep it so.

    Pistons at the centre, the mass at rest, piston speeds +-5 cm/s (50 eps_v away from the
    smoothed sgn), pressures and spools solving the piston and pressure rows of the known
    field: the trajectory then stays smooth for the whole horizon, no speed and no
    pressure difference crosses zero.
    """
    names = [s.name for s in chain.plant_states]
    speeds = {"v1": 0.05, "v2": -0.05}
    pressure = [i for i, n in enumerate(names) if n.startswith("p")]
    n_u = len(chain.design.inputs)
    rows = pressure + [i for i, n in enumerate(names) if n in speeds]
    z0 = np.zeros(len(names))
    for i, n in enumerate(names):
        z0[i] = speeds.get(n, 0.0)
    r_dim = int(chain.derivative.size1_in(1))
    dhat0 = np.zeros(int(chain.derivative.size1_in(3)))
    zero_r = np.zeros(r_dim)
    scale = np.array([params.beta if i in pressure else 1.0 for i in rows])

    def residual(wv: np.ndarray) -> np.ndarray:
        z = z0.copy()
        z[pressure] = wv[: len(pressure)] * params.ps
        u = wv[len(pressure) :] * params.xv_max
        f = np.asarray(chain.virtual(z, zero_r, 0.0, dhat0, u)[2]).ravel()
        out: np.ndarray = f[rows] / scale
        return out

    guess = np.concatenate([[0.3 if names[i] in ("p1", "p2") else 0.4 for i in pressure],
                            0.1 * np.ones(n_u)])  # fmt: skip
    sol = scipy.optimize.least_squares(residual, guess, xtol=1e-14, ftol=1e-14, gtol=1e-14)
    assert np.max(np.abs(sol.fun)) < 1e-6, sol.fun
    z0[pressure] = sol.x[: len(pressure)] * params.ps
    return z0, sol.x[len(pressure) :] * params.xv_max


def test_virtual_derivatives_match_finite_differences(
    case: tuple[Chain, Points], params: Parameters
) -> None:
    chain, pts = case
    z0, u0 = _steady_point(chain, params)
    n_r = int(chain.derivative.size1_in(1))
    ref = _sine_reference(n_r)  # r0 .. r^(n), and r^(n+1) as the last entry
    rng = np.random.default_rng(SEED)
    dhat0 = pts.columns[3][:, 0]
    nz = len(z0)

    def u_of(t: float) -> np.ndarray:  # a smooth input around the steady spools
        out: np.ndarray = u0 * (1 + 0.1 * np.sin(2 * np.pi * 100 * t))
        return out

    def args_at(t: float, y: np.ndarray) -> tuple[np.ndarray, ...]:
        rr = ref(t)
        return (y[:nz], rr[:n_r], rr[n_r:], y[nz:], u_of(t))

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        _, _, f, a = chain.virtual(*args_at(t, y))
        return np.concatenate([np.asarray(f).ravel(), np.asarray(a).ravel()])

    y0 = np.concatenate([z0, dhat0])
    atol = np.array([1e-15 if s.name[0] in "xyv" else 1e-6 for s in chain.plant_states]
                    + [1e-12] * len(dhat0))  # fmt: skip
    sol = scipy.integrate.solve_ivp(rhs, (0.0, FD_HORIZON + FD_STEP), y0, method="DOP853",
                                    rtol=1e-13, atol=atol, dense_output=True)  # fmt: skip
    assert sol.success, sol.message
    times = np.sort(rng.uniform(FD_STEP, FD_HORIZON, FD_TIMES))
    # the premise of FD_STEP: the fastest mode of the field, times the step, is small
    jacobians = [np.asarray(chain.field_jacobian(*args_at(t, sol.sol(t)))) for t in (0, FD_HORIZON)]
    omega = max(float(np.max(np.abs(np.linalg.eigvals(j)))) for j in jacobians)
    assert (omega * FD_STEP) ** 2 / 6 <= FD_REL_TOL / 20, omega

    def virtual_at(t: float) -> np.ndarray:
        return np.asarray(chain.virtual(*args_at(t, sol.sol(t)))[0]).ravel()

    worst = 0.0
    for t in times:
        fd = (virtual_at(t + FD_STEP) - virtual_at(t - FD_STEP)) / (2 * FD_STEP)
        args = args_at(t, sol.sol(t))
        _, analytic, scale, no_u, _ = (np.asarray(o).ravel() for o in chain.derivative(*args))
        err = rel_err(fd, analytic, scale)
        worst = max(worst, float(err.max()))
        assert err.max() <= FD_REL_TOL, (t, err)
        assert rel_err(fd[-1:], no_u[-1:], scale[-1:]).max() > TEETH * FD_REL_TOL
        # the premise of the step size: no smoothed sign switches inside the window
        speeds = [args[0][i] for i, s in enumerate(chain.plant_states) if s.name in ("v1", "v2")]
        assert min(abs(v) for v in speeds) > 10 * paper.GAINS["eps_v"].value
    print(f"\n{chain.chain.spec.name} FD vs analytic along a trajectory, worst {worst:.2e}")


# ---------------------------------------------------------------- (b) closed loop


def test_closed_loop_reproduces_the_error_system(case: tuple[Chain, Points]) -> None:
    """(31)/(46) with the corrected sign: ``e' = M e - Dhat tanh(e/eps)`` along the known field."""
    chain, pts = case
    e_dot, expected, scale, *_ = evaluate(chain.loop, pts)
    err = rel_err(e_dot, expected, scale)
    names = [s.error for s in chain.chain.spec.steps]
    print(f"\n{chain.chain.spec.name} closed loop, worst per row: "
          f"{dict(zip(names, err.max(axis=1).round(15), strict=True))}")  # fmt: skip
    assert err.max() <= LOOP_REL_TOL


def _transcribed_matrix(name: str) -> sp.Matrix:
    """(31) and (46) as docs/design.md#the-papers-error-systems writes them.

    Rows e1, e2, e3, e4, e9 (u1) and e1, e2, e5, e6, e10 (u2).
    """
    ss = state_space()
    G = paper.G
    if name == "u1":
        a13, a25 = ss["a13"], ss["a25"]
        return sp.Matrix([
            [-G["L1"], 1, 0, 0, 0],
            [-1, -G["L2"], a13, 0, 0],
            [0, -a13, -G["L3"], 1, 0],
            [0, 0, -1, -G["L4"], a25],
            [0, 0, 0, -a25, -G["L5"]],
        ])  # fmt: skip
    if name == "u2":
        a15, a35 = ss["a15"], ss["a35"]
        return sp.Matrix([
            [-G["L1"], 1, 0, 0, 0],
            [-1, -G["L6"], a15, 0, 0],
            [0, -a15, -G["L7"], 1, 0],
            [0, 0, -1, -G["L8"], a35],
            [0, 0, 0, -a35, -G["L9"]],
        ])  # fmt: skip
    # the reduced chain: y1 -> y1' -> p1, couplings 1 and a25 (the first half of (31))
    a25 = ss["a25"]
    return sp.Matrix([[-G["L1"], 1, 0], [-1, -G["L2"], a25], [0, -a25, -G["L3"]]])


@pytest.mark.parametrize(("fixture", "index", "name"),
                         [("paper_smooth", 0, "u1"), ("paper_smooth", 1, "u2"),
                          ("paper_reduced_smooth", 0, "reduced")])  # fmt: skip
def test_error_matrix_is_31_and_46(
    request: pytest.FixtureRequest, fixture: str, index: int, name: str
) -> None:
    chain = request.getfixturevalue(fixture).chains[index]
    M = chain.error_matrix()
    assert sp.simplify(M - _transcribed_matrix(name)) == sp.zeros(*M.shape)
    robust = [s.robust.estimate.name if s.robust else None for s in chain.spec.steps]
    expected = {"u1": [None, "Dhat1", None, "Dhat2", "Dhat3"],
                "u2": [None, "Dhat4", None, "Dhat5", "Dhat6"],
                "reduced": [None, "Dhat1", "Dhat2"]}[name]  # fmt: skip
    assert robust == expected


# ---------------------------------------------------------------- (c) Lyapunov


def test_lyapunov_identity_with_smooth_adaptation(case: tuple[Chain, Points]) -> None:
    """``V' = -sum w_k L_k e_k^2`` along the closed loop (nominal field, ``Dbar = 0``)."""
    chain, pts = case
    *_, V_dot, expected, scale, gap, _bound = evaluate(chain.loop, pts)
    err = rel_err(V_dot, expected, scale)
    print(f"\n{chain.chain.spec.name} Lyapunov identity, worst {err.max():.2e}")
    assert err.max() <= LOOP_REL_TOL
    assert np.all(V_dot <= np.abs(scale) * LOOP_REL_TOL)  # and so V' <= 0


PLACED_SCALES = {"r": 0.1, "dhat": 0.01, "mechanics": 0.01}
"""Points with placed errors start near rest (references, estimates and the mechanical
states scaled down from the sampler's): there the rebuilt states stay inside the stroke
and the pressure range (the smoothed sgn of the robust terms has a steep slope, ~1/eps,
that the next virtual controls inherit)."""
PEAK = 0.6392
"""``e/eps`` at which ``|e| - e tanh(e/eps)`` peaks (0.27846 eps), see ABS_SMOOTHING_BOUND."""


def _points_with_errors(
    chain: Chain, pts: Points, params: Parameters, values: dict[sp.Symbol, float]
) -> Points:
    """States rebuilt so that each robust step's error sits at ``PEAK * eps``.

    ``z_k = z_k^d + e_k`` step by step: ``z_k^d`` depends only on earlier chain states and
    on states outside the chain, so one pass in chain order fixes every error; the
    non-robust errors keep the values the scaled sample gives them. Points leaving the
    physical domain (the sampler's margins) are dropped.
    """
    z, r, rn, dhat, u = (c.copy() for c in pts.columns)
    r *= PLACED_SCALES["r"]
    rn *= PLACED_SCALES["r"]
    dhat *= PLACED_SCALES["dhat"]
    mech = [i for i, s in enumerate(chain.plant_states) if s.name[0] in "xyv"]
    z[mech] *= PLACED_SCALES["mechanics"]
    steps = chain.chain.spec.steps
    idx = [chain.plant_states.index(s.state) for s in steps]
    _, e, _, _ = evaluate(chain.virtual, Points((z, r, rn, dhat, u)))
    for k, s in enumerate(steps):
        if s.robust is not None:
            eps = float(sp.sympify(s.robust.eps).xreplace(values))
            e[k] = PEAK * eps * np.where(e[k] >= 0, 1.0, -1.0)
    for k in range(1, len(steps)):
        zd, _, _, _ = evaluate(chain.virtual, Points((z, r, rn, dhat, u)))
        z[idx[k]] = zd[k - 1] + e[k]
    ok = np.ones(z.shape[1], dtype=bool)
    for i, s in enumerate(chain.plant_states):
        if s.name in ("y1", "y2"):
            ok &= np.abs(z[i]) < STROKE_FRACTION * params.value("y0" + s.name[1])
        if s.name.startswith("p"):
            ok &= (z[i] > PRESSURE_MARGIN * params.ps) & (z[i] < (1 - PRESSURE_MARGIN) * params.ps)
    return Points(tuple(c[:, ok] for c in (z, r, rn, dhat, u)))


LAW_CASES = {"paper-u1": ("paper_law", 0, Z), "paper-u2": ("paper_law", 1, Z),
             "reduced": ("paper_reduced_law", 0, reduced_plant().states)}  # fmt: skip


@pytest.mark.parametrize("name", sorted(LAW_CASES))
def test_lyapunov_with_the_papers_adaptation_stays_within_the_smoothing_bound(
    request: pytest.FixtureRequest,
    name: str,
    values: dict[sp.Symbol, float],
    params: Parameters,
) -> None:
    """``Dhat' = |e|/q``: ``V' = -sum w L e^2 + sum w Dhat (|e| - e tanh(e/eps))`` exactly,
    and the excess lies in ``[0, sum w Dhat ABS_SMOOTHING_BOUND eps]``; at errors placed at
    the peak of the smoothing gap it reaches the bound (so the law does not satisfy the
    identity, as docs/errata.md#adaptation-that-only-grows-and-a-discontinuous-sign says)."""
    fixture, index, states = LAW_CASES[name]
    chain = compile_chain(request.getfixturevalue(fixture), index, states, values)
    vspec, pspec = CASES[name][2], CASES[name][3]
    pts = sample_points(vspec, pspec, N_POINTS, SEED + 11)
    placed = _points_with_errors(chain, pts, params, values)
    assert placed.n >= N_POINTS // 2, placed.n
    worst = 0.0
    for p in (pts, placed):
        *_, V_dot, neg_wLe2, scale, gap, bound = evaluate(chain.loop, p)
        err = rel_err(V_dot, neg_wLe2 + gap, scale)
        worst = max(worst, float(err.max()))
        assert err.max() <= LOOP_REL_TOL
        excess = V_dot - neg_wLe2
        assert np.all(excess >= -LOOP_REL_TOL * scale)
        assert np.all(excess <= bound + LOOP_REL_TOL * scale)
    # at the placed points the measured excess of V' fills the bound: the paper's law does
    # not give V' = -sum w L e^2, and the bound is tight
    fill = float(np.min(excess / bound))
    assert fill > 0.999 * 0.27846 / ABS_SMOOTHING_BOUND, fill
    print(f"\n{name} paper law: identity worst {worst:.2e}, excess/bound >= {fill:.5f} "
          f"at {placed.n} placed points")  # fmt: skip


# ---------------------------------------------------------------- (d) input gain


def _positive(e: sp.Expr) -> sp.Expr:
    return e.xreplace({s: sp.Symbol(s.name, positive=True) for s in P.values()})


def test_last_step_gain_is_g93_minus_phi1_g73(paper_smooth: Design) -> None:
    """z9d holds -a24/a25 z7 = phi1 z7, and z7' holds g73 u1, so B = g93 - phi1 g73.

    See docs/errata.md#the-input-gain-of-the-last-step.
    """
    ss = state_space()
    B = paper_smooth.input_gain
    assert sp.simplify(_positive(B[0, 0] - (ss["g93"] - P["phi1"] * ss["g73"]))) == 0
    assert sp.simplify(_positive(B[0, 0] - ss["g93"])) != 0  # the paper's (33) is not it
    assert B[0, 1] == 0 and B[1, 0] == 0


def test_last_step_gain_of_the_u2_chain(paper_smooth: Design) -> None:
    """By hand: z10d = (... - a34 z8 ...)/a35, so z10d' holds -(a34/a35) g83 u2, and
    e10' = z10' - z10d' has the gain g103 + (a34/a35) g83 = g103 - phi2 g83 (a34/a35 = -phi2).
    """
    ss = state_space()
    B = paper_smooth.input_gain
    assert sp.simplify(_positive(ss["a34"] / ss["a35"] + P["phi2"])) == 0
    assert sp.simplify(_positive(B[1, 1] - (ss["g103"] + ss["a34"] / ss["a35"] * ss["g83"]))) == 0
    assert sp.simplify(_positive(B[1, 1] - (ss["g103"] - P["phi2"] * ss["g83"]))) == 0


def test_reduced_gain_is_g93_minus_phi1_g73(paper_reduced_smooth: Design) -> None:
    ss = state_space()
    B = paper_reduced_smooth.input_gain
    assert B.shape == (1, 1)
    assert sp.simplify(_positive(B[0, 0] - (ss["g93"] - P["phi1"] * ss["g73"]))) == 0


def test_gain_is_positive_over_the_domain(
    paper_smooth: Design, values: dict[sp.Symbol, float]
) -> None:
    """g93 > 0 and -phi1 g73 > 0: the true gain never vanishes inside the domain."""
    B = paper_smooth.input_gain
    f = sp.lambdify([Z], [B[0, 0].xreplace(values), B[1, 1].xreplace(values)])
    rng = np.random.default_rng(SEED)
    plant_states = nhm_plant().states
    assert plant_states == Z
    for _ in range(50):
        z = random_inputs(catalog.function_spec("nhm_plant"), rng)[0]
        assert all(g > 0 for g in f(z))


# ---------------------------------------------------------------- (e) sizes


def test_expression_sizes_stay_in_the_measured_range(paper_smooth: Design) -> None:
    c = paper_smooth.chains[0]
    named = c.named()
    ops = {k: int(sp.count_ops(named[k])) for k in ("z9d", "z9d_dot")}
    cse = {k: cse_ops([named[k]]) for k in ("z9d", "z9d_dot")}
    print(f"\nz9d, z9d': count_ops {ops}, after cse {cse}")
    assert Z9D_OPS[0] <= ops["z9d"] <= Z9D_OPS[1]
    assert Z9D_DOT_OPS[0] <= ops["z9d_dot"] <= Z9D_DOT_OPS[1]
    assert cse["z9d"] <= Z9D_CSE_MAX and cse["z9d_dot"] <= Z9D_DOT_CSE_MAX
    other = paper_smooth.chains[1].named()
    assert abs(sp.count_ops(other["z10d_dot"]) - ops["z9d_dot"]) <= 0.05 * ops["z9d_dot"]


def test_named_results_are_inspectable(paper_smooth: Design, paper_reduced_smooth: Design) -> None:
    named = paper_smooth.named()
    for k in ("z2d_dot", "z3d_dot", "z4d_dot", "z9d_dot", "z5d_dot", "z6d_dot", "z10d_dot",
              "u1", "u2", "V_u1", "V_u2", "e9", "e10"):  # fmt: skip
        assert k in named and isinstance(named[k], sp.Expr), k
    assert {"y1d", "v1d", "p1d", "p1d_dot", "u1", "e3"} <= set(paper_reduced_smooth.named())
    assert paper_smooth.estimates == tuple(sp.Symbol(f"Dhat{j}", real=True) for j in range(1, 7))
    # the names hold what the paper calls them: e_k = z_k - z_k^d, z1d = r, u_i the law, and
    # V = sum e^2/2 + sum q_j (Dhat_j - Dbar_j)^2/2 (unit weights), typed from the paper
    x, v, y1, v1, y2, v2, p3, p4, p1, p2 = Z
    r0, q, dbar, dhat = sp.Symbol("r0", real=True), paper.G, {}, {}
    for j in range(1, 7):
        dbar[j], dhat[j] = sp.Symbol(f"Dbar{j}", real=True), sp.Symbol(f"Dhat{j}", real=True)
    errors = {
        "e1": (x, "z1d"), "e2": (v, "z2d"), "e3": (y1, "z3d"), "e4": (v1, "z4d"),
        "e9": (p1, "z9d"), "e5": (y2, "z5d"), "e6": (v2, "z6d"), "e10": (p2, "z10d"),
    }  # fmt: skip
    for e, (state, virtual) in errors.items():
        assert sp.expand(named[e] - (state - named[virtual])) == 0, e
    assert named["z1d"] == r0
    assert (named["u1"], named["u2"]) == paper_smooth.law
    chains = {"V_u1": (("e1", "e2", "e3", "e4", "e9"), (1, 2, 3)),
              "V_u2": (("e1", "e2", "e5", "e6", "e10"), (4, 5, 6))}  # fmt: skip
    for name, (errs, js) in chains.items():
        V = (
            sum(named[e] ** 2 for e in errs) / 2
            + sum(q[f"q{j}"] * (dhat[j] - dbar[j]) ** 2 for j in js) / 2
        )
        assert sp.expand(named[name] - V) == 0, name
    red = paper_reduced_smooth.named()
    for e, (state, virtual) in {"e1": (y1, "y1d"), "e2": (v1, "v1d"), "e3": (p1, "p1d")}.items():
        assert sp.expand(red[e] - (state - red[virtual])) == 0, e
    assert red["y1d"] == r0 and red["u1"] == paper_reduced_smooth.law[0]


def test_virtual_controls_depend_only_on_measured_and_design_quantities(
    paper_smooth: Design,
) -> None:
    """No input in any virtual control, and an input only in the last derivative."""
    for c in paper_smooth.chains:
        for xd in c.virtual:
            assert not xd.free_symbols & set(paper_smooth.inputs)
        for xd_dot in c.virtual_dot[:-1]:
            assert not xd_dot.free_symbols & set(paper_smooth.inputs)
    assert set(paper_smooth.inputs) & paper_smooth.chains[0].virtual_dot[-1].free_symbols

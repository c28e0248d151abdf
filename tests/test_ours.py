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

from nhm_sym.backstep import ChainSpec, Step, derive
from nhm_sym.robust import Projection, Robust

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


# ================================================================ our designs

# The rest of this file needs the designs and the simulator; imports are here so the
# engine checks above stay independent of them.
from dataclasses import dataclass  # noqa: E402
from typing import Any  # noqa: E402

import casadi as ca  # noqa: E402

from nhm_sym import (  # noqa: E402
    catalog,
    equilibrium,
    generated,
    sim,  # noqa: E402
)
from nhm_sym import experiments as sw  # noqa: E402
from nhm_sym.backstep import Design  # noqa: E402
from nhm_sym.designs.ours import full, reduced, specs  # noqa: E402
from nhm_sym.emit.casadi import to_casadi  # noqa: E402
from nhm_sym.params import Parameters  # noqa: E402
from nhm_sym.plant import state_space  # noqa: E402
from nhm_sym.rig_gains import hydraulic_frequency  # noqa: E402
from nhm_sym.signals import StepSignal  # noqa: E402
from nhm_sym.symbols import NOMINAL, PARAM  # noqa: E402
from nhm_sym.testing.sampling import random_inputs  # noqa: E402

N_POINTS = 128
"""Seeded in-domain points per identity check."""
EPS = float(np.finfo(float).eps)
AD_REL_TOL = 256 * EPS
"""Analytic virtual-control derivatives against CasADi AD, relative to the rounding scale
(the sum of the chain-rule terms' magnitudes): both exact up to rounding. The full design's
derivatives are derived in auxiliary (force) coordinates and mapped back, more roundings
deep than the paper's; 256 eps leaves a few times the worst seen, far below a lost term."""
LOOP_REL_TOL = 512 * EPS
"""Lyapunov identity and closed-loop error system, relative to their rounding scales: the
law inverts the input gain in both valve modes and the weighted rows scale errors by
coupling frequencies, a few more roundings than the derivatives; 512 eps leaves a few times
the worst row (issue 5 asked for 1e-9, five orders looser)."""
TEETH = 1e3
"""A deliberately wrong check (an input or adaptation rate dropped) must miss by this much."""
SEED = 5_2009
SIGMAS = ("sF1", "sD1", "sF", "sD")
"""Sigma-modification rates: zero for the identity, which holds for the pure gradient laws."""


@dataclass(frozen=True)
class Compiled:
    """A design of ours with its design model compiled to CasADi, constants as numbers.

    Functions take ``(z, r, rn, dhat)``: states, reference ``r0..rn``, the next reference
    derivative, estimates; ``u`` is the law.
    """

    design: Design
    which: str
    loop: ca.Function
    """-> (AD V', -sum w L e^2, V' scale, AD e', M e - theta phi, e' scale, u, V' at 0.99 u)"""
    derivative: ca.Function
    """-> (AD x_k^d', analytic x_k^d', scale, AD with u = 0, AD with no adaptation)"""


def _values(which: str) -> dict[sp.Symbol, float]:
    p = Parameters()
    gains, G = (reduced.GAINS, reduced.G) if which == "reduced" else (full.GAINS, full.G)
    out = {s: p.value(n) for n, s in PARAM.items()}
    out |= {s: p.value(n) for n, s in NOMINAL.items()}
    out |= {G[n]: (0.0 if n in SIGMAS else g.value) for n, g in gains.items()}
    return out


def _compile(design: Design, which: str) -> Compiled:
    values = _values(which)
    model = specs.design_model_spec(which)
    states = model.inputs[0].entries
    ref = model.inputs[2].entries
    z, r, rn = ca.SX.sym("z", len(states)), ca.SX.sym("r", len(ref)), ca.SX.sym("rn")
    est = design.estimates
    dhat = ca.SX.sym("dhat", len(est))
    env: dict[Any, Any] = dict(values)
    for group, xs in ((states, z), (ref, r), (est, dhat)):
        env |= {s: xs[i] for i, s in enumerate(group)}
    for c in design.chains:  # Dbar = 0
        env |= {s.robust.bound: 0.0 for s in c.spec.steps if s.robust is not None}
    law = ca.vertcat(*to_casadi(list(design.law), env))
    env_u = env | {ui: law[i] for i, ui in enumerate(design.inputs)}
    field = ca.vertcat(*to_casadi(list(model.outputs[0].entries), env_u))
    adapt = ca.vertcat(*to_casadi([design.adaptation[e] for e in est], env))
    w = ca.vertcat(z, r, dhat)
    wdot = ca.vertcat(field, r[1:], rn, adapt)

    def scale_of(f: Any, rate: Any) -> Any:
        return ca.mtimes(ca.fabs(ca.jacobian(f, w)), ca.fabs(rate))

    V = to_casadi([sum((c.lyapunov for c in design.chains), sp.S.Zero)], env)[0]
    wL, e_all, expected = ca.SX(0), [], []
    for c in design.chains:
        e = to_casadi(list(c.errors), env)
        M = c.error_matrix()
        for k, s in enumerate(c.spec.steps):
            wL += to_casadi([s.weight * s.gain], env)[0] * e[k] ** 2
            row = sum((to_casadi([M[k, j]], env)[0] * e[j] for j in range(M.cols)
                       if M[k, j] != 0), ca.SX(0))  # fmt: skip
            if s.robust is not None:
                row -= env[s.robust.estimate] * to_casadi([s.robust.regressor], env)[0]
            expected.append(row)
        e_all += e
    e_vec = ca.vertcat(*e_all)
    # teeth: the same loop with a 1 % error on the input gain
    env_bad = env | {ui: 0.99 * law[i] for i, ui in enumerate(design.inputs)}
    field_bad = ca.vertcat(*to_casadi(list(model.outputs[0].entries), env_bad))
    v_dot_bad = ca.jtimes(V, w, ca.vertcat(field_bad, r[1:], rn, adapt))
    loop = ca.Function("loop", [z, r, rn, dhat], [
        ca.jtimes(V, w, wdot), -wL, scale_of(V, wdot),
        ca.jtimes(e_vec, w, wdot), ca.vertcat(*expected), scale_of(e_vec, wdot), law, v_dot_bad,
    ])  # fmt: skip
    closed = dict(zip(design.inputs, design.law, strict=True))
    xd, xd_dot = [], []
    for c in design.chains:
        xd += list(c.virtual[1:])
        xd_dot += [d.xreplace(closed) for d in c.virtual_dot[1:]]
    xd_c = ca.vertcat(*to_casadi(xd, env))
    xd_dot_c = ca.vertcat(*to_casadi(xd_dot, env))
    env_u0 = env | {ui: 0.0 for ui in design.inputs}
    field_u0 = ca.vertcat(*to_casadi(list(model.outputs[0].entries), env_u0))
    derivative = ca.Function("derivative", [z, r, rn, dhat], [
        ca.jtimes(xd_c, w, wdot), xd_dot_c, scale_of(xd_c, wdot),
        ca.jtimes(xd_c, w, ca.vertcat(field_u0, r[1:], rn, adapt)),
        ca.jtimes(xd_c, w, ca.vertcat(field, r[1:], rn, ca.DM.zeros(adapt.shape))),
    ])  # fmt: skip
    return Compiled(design, which, loop, derivative)


def _points(c: Compiled, n: int, seed: int) -> list[np.ndarray]:
    """In-domain states and references (nhm_sym.testing.sampling); estimates inside the projection.

    Every other point has ``r'`` chosen so that piston 1's desired velocity ``psi_1`` is
    within ``3 eps_f`` of zero: there ``tanh(psi_1/eps_f)`` is not saturated and every
    term its derivatives bring (the reference's rates among them) counts.
    """
    rng = np.random.default_rng(seed)
    ctrl = catalog.function_spec("nhm_reduced_ctrl" if c.which == "reduced" else "nhm_ctrl")
    bounds = np.array(sw.estimate_bounds("ours_reduced" if c.which == "reduced" else "ours"))
    g = {k: v.value for k, v in (reduced.GAINS if c.which == "reduced" else full.GAINS).items()}
    state = ctrl.inputs[0].elements
    cols: list[list[np.ndarray]] = [[], [], [], []]
    for i in range(n):
        z, r, _, _ = random_inputs(ctrl, rng)
        if i % 2:
            at = dict(zip(state, z, strict=True))
            if c.which == "reduced":  # psi = r' - L1 (y1 - r)
                offset = g["L1"] * (at["y1"] - r[0])
            else:  # psi_1 = r' - L1 (x - r) - L5 (y1 - y2 - sigma_r)/2
                squeeze = at["y1"] - at["y2"] - sw.squeeze_setpoint("ours")
                offset = g["L1"] * (at["x"] - r[0]) + g["L5"] * squeeze / 2
            r[1] = offset + rng.uniform(-3, 3) * g["eps_f"]
        rn = rng.uniform(-1, 1, 1) * 0.01 * 20.0 ** len(r)
        dhat = rng.uniform(-0.5, 0.5, len(bounds)) * bounds  # inside [-(max - layer), max - layer]
        for col, val in zip(cols, (z, r, rn, dhat), strict=True):
            col.append(val)
    return [np.array(col).T for col in cols]


def _rel(a: np.ndarray, b: np.ndarray, scale: np.ndarray) -> np.ndarray:
    floor = np.maximum.reduce([np.abs(a), np.abs(b), np.abs(scale),
                               np.full_like(a, np.finfo(float).tiny)])  # fmt: skip
    out: np.ndarray = np.abs(a - b) / floor
    return out


@pytest.fixture(scope="module", params=["reduced", "full"])
def compiled(request: pytest.FixtureRequest) -> tuple[Compiled, list[np.ndarray]]:
    which = request.param
    design = (reduced.ours_reduced_design(saturated=False) if which == "reduced"
              else full.ours_design(saturated=False))  # fmt: skip
    c = _compile(design, which)
    return c, _points(c, N_POINTS, SEED + (which == "full"))


def _evaluate(f: ca.Function, pts: list[np.ndarray]) -> list[np.ndarray]:
    return [np.asarray(o) for o in f.map(pts[0].shape[1])(*pts)]


def test_lyapunov_identity_on_the_design_model(compiled: tuple[Compiled, list[np.ndarray]]) -> None:
    """``V' = -sum w_k L_k e_k^2`` along the closed loop on the design model (Dbar = 0,
    sigma = 0, estimates inside the projection), both valve modes exercised."""
    c, pts = compiled
    v_dot, expected, scale, *_, u, v_dot_bad = _evaluate(c.loop, pts)
    err = _rel(v_dot, expected, scale)
    print(f"\n{c.which}: Lyapunov identity, worst relative error {err.max():.2e}")
    assert np.all(np.isfinite(v_dot)) and err.max() <= LOOP_REL_TOL
    assert np.all(expected <= 0)
    assert np.median(_rel(v_dot_bad, expected, scale)) > TEETH * LOOP_REL_TOL
    for row in u:  # every input in both of its modes
        assert (row > 0).any() and (row < 0).any()


def test_closed_loop_error_system(compiled: tuple[Compiled, list[np.ndarray]]) -> None:
    """Every error obeys its designed row ``e_k' = (M e)_k - theta_k phi_k``: the law uses
    the true input gain in whichever mode each valve is."""
    c, pts = compiled
    _, _, _, e_dot, expected, scale, *_ = _evaluate(c.loop, pts)
    err = _rel(e_dot, expected, scale)
    print(f"\n{c.which}: error system, worst relative error per row {err.max(axis=1)}")
    assert err.max() <= LOOP_REL_TOL


def test_virtual_derivatives_match_casadi_ad(compiled: tuple[Compiled, list[np.ndarray]]) -> None:
    """The engine's ``x_k^d'`` (derived in auxiliary coordinates for the full design) against
    CasADi's AD of ``x_k^d`` along the design model in the plant's states."""
    c, pts = compiled
    ad, analytic, scale, no_u, no_adapt = _evaluate(c.derivative, pts)
    err = _rel(ad, analytic, scale)
    print(f"\n{c.which}: virtual derivatives vs AD, worst {err.max(axis=1)}")
    assert err.max() <= AD_REL_TOL
    # teeth: the last virtual controls read the friction estimates' laws; in the reduced
    # design p1d' also reads u1 (through p3'), in the full one no x_n^d' reads a pressure
    # rate (the force coordinates F_D, F_S take them), so none reads the inputs
    last = [len(analytic) - 1] if c.which == "reduced" else [2, 4]
    for i in last:
        assert _rel(no_adapt[i], analytic[i], scale[i]).max() > TEETH * AD_REL_TOL
        reads_u = _rel(no_u[i], analytic[i], scale[i])
        if c.which == "reduced":
            assert reads_u.min() > TEETH * AD_REL_TOL
        else:
            assert reads_u.max() <= AD_REL_TOL


def test_reduced_input_gain_is_the_true_one_not_g93() -> None:
    """In the positive mode the last step's gain is ``g93 - phi1 g73``.

    See docs/errata.md#the-input-gain-of-the-last-step.
    """
    d = catalog.design("ours_reduced")
    ss = state_space()
    nominal = {PARAM["c1"]: NOMINAL["c01"]}
    hand = (ss["g93"] - PARAM["phi1"] * ss["g73"]).xreplace(nominal)
    assert sp.simplify(d.input_gain[0, 0] - hand) == 0
    assert sp.simplify(d.input_gain[0, 0] - ss["g93"]) != 0


def test_hydraulic_frequency_by_hand() -> None:
    p = Parameters()
    k_h = p.beta * p.A1 * (1 / p.y01 + p.phi1 / p.y01)  # A^2/V summed at mid-stroke
    assert hydraulic_frequency(p) == pytest.approx(np.sqrt(k_h / p.m1), rel=1e-12)
    assert 2100 < hydraulic_frequency(p) < 2200  # 341 Hz, docs/ideal-designs.md's number
    assert reduced.GAINS["L3"].value < hydraulic_frequency(p)


# ---------------------------------------------------------------- closed-loop targets

SETTLING_SLACK = 5e-3
"""s. The full design's x cannot settle before its reference (a 5th-order filter, which
takes 0.530 s to settle to 2 % itself); it may lag it by at most this."""
SQUEEZE_BOUND = 1e-4
"""m. |y1 - y2 - sigma_r| over the run, 0.1 mm: 1 % of the step (measured: 30 um)."""
REST_ERROR_TOL = 1e-12
"""m, the errors at the preloaded hold scaled to metres by their Lyapunov weights: rounding
of the hold's pressures (solved to ~1e-15 relative) and of O(0.1 m) positions."""
CREEP_REL_TOL = 0.01
"""At the pressure minimum the pushing cylinder creeps (0.2 mm/s): its chambers agree and
its force is preload plus friction, up to the piston's inertia and the damper's force at
the creep speed, both below 0.1 %; 1 % leaves room for the output grid's sampling."""


@pytest.fixture(scope="module", params=["ours_reduced", "ours"])
def targets(request: pytest.FixtureRequest) -> sw.Targets:
    return sw.measure_targets(request.param)


def _reference_settling(order: int) -> float:
    """2 % settling time of the filtered step r itself, (a/(s+a))^order."""
    t = np.arange(0.0, 2.0, 1e-4)
    r = StepSignal(amplitude=0.01, order=order).derivatives(t, 0)[0]
    outside = np.nonzero(np.abs(r - 0.01) > sw.SETTLING_BAND * 0.01)[0]
    return float(t[outside[-1] + 1])


def test_targets_of_issue_5(targets: sw.Targets) -> None:
    """LuGre in every cylinder, leakage +10 %, Coulomb +20 %, 10 mm filtered step, 3 s."""
    m = targets.metrics
    print(f"\n{targets.design}:", *(f"\n  {'met ' if ok else 'MISS'} {n}: {g}"
                                  for n, _, g, ok in targets.rows()))  # fmt: skip
    assert m.completed
    assert m.final_error <= sw.TARGET_FINAL_ERROR
    assert m.overshoot <= sw.TARGET_OVERSHOOT
    assert m.max_spool <= Parameters().xv_max
    assert m.peak_pressure < Parameters().ps - sw.PRESSURE_CLEARANCE
    assert targets.estimate_drift < 1e-3  # no growth over the 30 s hold
    # adaptive beats adaptation off on the same uncertain plant
    assert targets.off.final_error > 10 * m.final_error
    assert targets.off.peak_error > 2 * m.peak_error
    assert m.min_pressure > sw.PRESSURE_CLEARANCE
    if targets.design == "ours_reduced":
        assert m.settling <= sw.TARGET_SETTLING
    else:
        assert m.settling <= _reference_settling(5) + SETTLING_SLACK
        # the preload's floor holds with the target plant's friction above C1,lo
        assert m.min_pressure > full.CREEP_PRESSURE
        assert targets.squeeze_peak < SQUEEZE_BOUND


def test_full_reference_alone_settles_after_the_target() -> None:
    """Why the full design's 2 % settling misses 0.5 s: its chain needs r .. r^(4), so its
    step goes through (a/(s+a))^5, which itself settles in 0.530 s; the reduced chain's
    (a/(s+a))^4 settles in 0.454 s."""
    assert _reference_settling(5) == pytest.approx(0.530, abs=1e-3)
    assert _reference_settling(4) == pytest.approx(0.454, abs=1e-3)
    assert sim.function_info("nhm_ctrl").input("r").size == 5


def test_stiction_leaves_no_steady_error() -> None:
    """At rest the LuGre bristles hold the piston against the controller with more than the
    controller's nominal Coulomb level, yet the error is gone: the friction estimate
    supplies that force at zero error (a tanh compensation could not)."""
    res = sw.run_step("ours_reduced")
    p = Parameters().perturbed(**sw.TARGET_CASE)
    bristle_force = p.sigma0 * abs(res["s1"][-1])
    assert bristle_force > p.C01
    assert abs(res["Fhat1"][-1]) > 0.5 * p.C01
    assert abs(res["y1"][-1] - 0.01) < 1e-6


# ---------------------------------------------------------------- the preload (full design)


def test_preload_force_by_hand() -> None:
    """``Fpre = max(0, max_i((1 - phi_i) A_i p_creep - C_i,lo))``, and the law holds it."""
    p = Parameters()
    hand = (1 - p.phi1) * p.A1 * full.CREEP_PRESSURE - p.C1_range[0]
    assert full.preload_force(p) == pytest.approx(hand, rel=RTOL_EXACT)
    assert sw.preload_of("ours") == pytest.approx(hand, rel=RTOL_EXACT)  # the emitted default
    assert sw.preload_of("ours_reduced") == 0.0 and sw.preload_of("paper") == 0.0
    # the cylinder that needs more sets it; a floor the friction alone covers needs none
    big2 = p.replace(A2=2 * p.A2)
    assert full.preload_force(big2) == pytest.approx(
        (1 - p.phi2) * 2 * p.A2 * full.CREEP_PRESSURE - p.C2_range[0], rel=RTOL_EXACT
    )
    assert full.preload_force(p, creep_pressure=0.5e5) == 0.0
    # the set point is the squeeze at which both springs carry Fpre
    values = _values("full")
    sigma_r = float(full.squeeze_setpoint().xreplace(values))
    assert sigma_r == pytest.approx(hand / p.k1 + hand / p.k2, rel=RTOL_EXACT)
    assert sw.squeeze_setpoint("ours") == pytest.approx(sigma_r, rel=RTOL_EXACT)


def test_preloaded_hold_is_the_rest_of_the_closed_loop() -> None:
    """At the preloaded hold the emitted plant is at rest, both springs carry Fpre, and the
    emitted law, with zero errors, commands exactly the hold spool: no kick at t = 0."""
    p = Parameters()
    x0 = np.array(sw.preloaded_hold(p, sw.preload_of("ours")))
    plant = sim.function_info("nhm_plant_lugre")
    names = plant.inputs[0].elements
    z = dict(zip(names, x0, strict=True))
    f_pre = sw.preload_of("ours")
    assert p.k1 * (z["y1"] - z["x"]) == pytest.approx(f_pre, rel=1e-12)
    assert p.k2 * (z["x"] - z["y2"]) == pytest.approx(f_pre, rel=1e-12)
    ctrl = sim.function_info("nhm_ctrl")
    pc = sim.param_vector(ctrl, p)
    z10 = x0[: ctrl.input("z").size]
    u, _, e = (np.asarray(v).ravel() for v in generated.load("nhm_ctrl")(
        z10, np.zeros(ctrl.input("r").size), np.zeros(ctrl.input("dhat").size), pc))  # fmt: skip
    # each error in metres: divided by the coupling frequencies up its chain (sqrt of w_k)
    g = {k: v.value for k, v in full.GAINS.items()}
    to_m = np.cumprod([1.0, g["W2"], g["W3"], g["W4"], 1.0, g["W6"], g["W7"]])
    to_m[4:] = np.cumprod([1.0, g["W6"], g["W7"]])
    print("\nerrors at the preloaded hold, in metres:", e / to_m)
    assert np.max(np.abs(e / to_m)) < REST_ERROR_TOL
    rates = np.asarray(generated.load("nhm_plant_lugre")(x0, u, sim.param_vector(plant, p)))
    scale = np.array([p.beta if n.startswith("p") else 1.0 for n in names])
    assert np.max(np.abs(rates.ravel() / scale)) < 1e-9


def test_relaxed_start_would_kick() -> None:
    """Why runs start preloaded (the simulator's default for a law with ``Fpre``): from the
    relaxed hold the 94 mm squeeze set point is a step at t = 0 that drives the spools to
    their stroke; from the preloaded hold it is not."""
    p = Parameters()
    kw: dict[str, Any] = dict(friction=0.2, leakage=0.1)
    scenario = sim.Scenario(0.1, spool_limit=p.xv_max, progress=False)
    relaxed_hold = equilibrium.hold_equilibrium("nhm_plant_lugre", p.perturbed(0.2, 0.1), 0.0)
    relaxed = sim.simulate("full_lugre", "ours", StepSignal(0.0), scenario, x0=relaxed_hold.x, **kw)
    pre = sim.simulate("full_lugre", "ours", StepSignal(0.0), scenario, **kw)
    assert np.allclose(pre.states[0], sw.initial_state("ours", 0.2, 0.1), rtol=1e-12)
    assert np.max(np.abs(relaxed.inputs)) == pytest.approx(p.xv_max, rel=1e-9)
    assert np.max(np.abs(pre.inputs)) < 0.5 * p.xv_max


def test_creeping_cylinder_pressure_is_its_force_over_the_annulus() -> None:
    """The mechanism the preload is sized by: at the run's lowest pressure the pushing
    cylinder creeps with its chambers short-circuited by the bypass (p1 = p3 = p), and
    ``(1 - phi1) A1 p`` is the preload plus its LuGre friction, at least ``C1``."""
    res = sw.run_step("ours")
    p = Parameters()
    actual = p.perturbed(**sw.TARGET_CASE)
    pressures = np.vstack([res[n] for n in ("p1", "p3", "p2", "p4")])
    k = int(np.argmin(np.min(pressures, axis=0)))
    p1, p3, v1, s1 = res["p1"][k], res["p3"][k], res["v1"][k], res["s1"][k]
    assert np.argmin(pressures[:, k]) in (0, 1)  # cylinder 1 pushes the +10 mm step
    assert abs(p1 - p3) < CREEP_REL_TOL * p1
    g = actual.C1 * (1 + (actual.Fs_ratio - 1) * np.exp(-((v1 / actual.vs) ** 2)))
    s_dot = v1 - actual.sigma0 * abs(v1) * s1 / g
    friction = actual.sigma0 * s1 + actual.sigma1 * s_dot + actual.D1 * v1
    annulus = (1 - p.phi1) * p.A1
    assert annulus * min(p1, p3) == pytest.approx(sw.preload_of("ours") + friction,
                                                  rel=CREEP_REL_TOL)  # fmt: skip
    assert min(p1, p3) > (sw.preload_of("ours") + actual.C1) / annulus * (1 - CREEP_REL_TOL)

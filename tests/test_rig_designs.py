"""Our rig designs (nhm_sym.designs.ours.rig): the quasi-static field, the closed-loop error
system and the Lyapunov identity on the design model, the emitted law against sympy, and the
issue's rig targets measured in the sampled loop."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from functools import cache

import numpy as np
import pytest
import sympy as sp

from nhm_sym import generated, sim
from nhm_sym.backstep import Design, total_derivative
from nhm_sym.designs.ours import rig
from nhm_sym.experiments.metrics import rig_metrics
from nhm_sym.params import Parameters
from nhm_sym.plant import P, nhm_plant, reduced_plant
from nhm_sym.signals import StepSignal
from nhm_sym.symbols import NOMINAL, U, Z, sym

IDENTITY_RTOL = 1e-9
"""Relative: the error system and the Lyapunov identity hold exactly; what is left is the
rounding of terms of size ``L e`` (1e-3 m/s) against cancellations of the same size."""

LAW_RTOL = 1e-11
"""Relative, emitted CasADi law vs the lambdified sympy law: rounding of ~100 operations."""

N_POINTS = 40
"""Random points per check, both valve modes among them."""

x, v, y1, v1, y2, v2, p3, p4, p1, p2 = Z
r = tuple(sym(f"r{i}") for i in range(5))


@cache
def _design(full: bool, saturated: bool) -> Design:
    """The law without the reduced design's pressure guard: the design model's identities
    are the chain's (test_rig_independent_field checks the guard on the emitted law)."""
    if full:
        return rig.ours_rig_design(saturated)
    return rig.ours_rig_reduced_design(saturated, guarded=False)


LEAD_GAINS = ("Tm", "Tv", "Tv2")
"""The reference's shift past the rig's lags (tests/test_rig_lead.py): zero on the design
model, whose identities are those of the lag-free loop."""


LEAKAGE_GAIN_PER_GQ = 0.5
"""The leakage estimates' gain ``gC`` tried, of the chain's ``gQ``: the rule's is zero at the
rig preset, where ``V`` would divide by it; half of ``gQ`` tells the two gains apart."""


def _params(G: dict[str, sp.Symbol], gains: dict, lead: bool = False) -> dict[sp.Symbol, float]:
    """Table II, the nominal values and ``gains``; the lead gains zero unless ``lead``."""
    par = Parameters()
    out: dict[sp.Symbol, float] = {s: par.value(s.name) for s in P.values()}
    out |= {s: par.value(s.name) for s in NOMINAL.values()}
    out |= {G[k]: g.value if lead or k not in LEAD_GAINS else 0.0 for k, g in gains.items()}
    # the leakage gains (zero at the rig preset, where Chat stays put) at a share of gQ
    out |= {G[k]: LEAKAGE_GAIN_PER_GQ * gains["gQ" + k[2:]].value
            for k in gains if k.startswith("gC")}  # fmt: skip
    return out


def _points(
    rng: np.random.Generator, full: bool, lead: bool = False
) -> list[dict[sp.Symbol, float]]:
    """Inside the domain: pistons within +-50 mm, pressures within (5, 75) bar. ``lead``:
    the reference's higher derivatives too, of the size a 20 rad/s filter gives a 10 mm
    step (else zero: the design model's identities are those of the lag-free loop, and
    the complete design's lead past its mass is a plant constant, not a gain)."""
    pts = []
    for _ in range(N_POINTS):
        pt = {y1: rng.uniform(-0.05, 0.05), p1: rng.uniform(5e5, 7.5e6),
              p3: rng.uniform(5e5, 7.5e6), r[0]: rng.uniform(-0.02, 0.02),
              r[1]: rng.uniform(-0.1, 0.1), sym("Qhat1"): rng.uniform(-0.02, 0.02),
              sym("Chat1"): rng.uniform(-0.02, 0.02)}  # fmt: skip
        pt |= {r[2]: 0.0, r[3]: 0.0, r[4]: 0.0}
        if lead:
            pt |= {r[2]: rng.uniform(-1.0, 1.0), r[3]: rng.uniform(-20.0, 20.0),
                   r[4]: rng.uniform(-400.0, 400.0)}  # fmt: skip
        if full:
            pt |= {x: rng.uniform(-0.05, 0.05), y2: rng.uniform(-0.1, 0.0),
                   p2: rng.uniform(5e5, 7.5e6), p4: rng.uniform(5e5, 7.5e6),
                   sym("QhatM"): rng.uniform(-0.02, 0.02),
                   sym("QhatS"): rng.uniform(-0.02, 0.02),
                   sym("ChatM"): rng.uniform(-0.02, 0.02),
                   sym("ChatS"): rng.uniform(-0.02, 0.02)}  # fmt: skip
        pts.append(pt)
    return pts


def test_quasi_static_velocity_zeroes_the_pressure_row() -> None:
    """The derived velocity is the one at which the plant's own chamber row vanishes."""
    rows = dict(zip(reduced_plant().states, reduced_plant().rhs, strict=True))
    vq = rig.quasi_static_velocity(rows[p1], v1)
    assert sp.simplify(rows[p1].xreplace({v1: vq})) == 0
    full = dict(zip(nhm_plant().states, nhm_plant().rhs, strict=True))
    assert sp.simplify(full[p2].xreplace({v2: rig.quasi_static_velocity(full[p2], v2)})) == 0
    # the mass row: x'' = 0 gives (k1 (y1 - x) + k2 (y2 - x) + d1 v1 + d2 v2)/(d1 + d2)
    mass = rig.quasi_static_velocity(full[v], v)
    k1, k2, d1, d2 = P["k1"], P["k2"], P["d1"], P["d2"]
    by_hand = (k1 * (y1 - x) + k2 * (y2 - x) + d1 * v1 + d2 * v2) / (d1 + d2)
    assert sp.simplify(mass - by_hand) == 0


def test_reduced_field_is_the_valve_flow_by_hand() -> None:
    """``y1' = (Q1 - q5 - c01 (p1 - p3))/A1``, restated from the valve and orifice laws with
    their roots regularised as the design model says."""
    par = Parameters()
    f = sp.lambdify((y1, p1, p3, U[0]), rig.reduced_rig_field()[y1].xreplace(
        _params(rig.GR, rig.GAINS_REDUCED)), "numpy")  # fmt: skip
    k = par.Cd * par.w * np.sqrt(2 / par.rho)
    reg = rig.GAINS_REDUCED["dp_reg"].value
    rng = np.random.default_rng(11)
    for _ in range(N_POINTS):
        pa, pb, u = rng.uniform(5e5, 7.5e6), rng.uniform(5e5, 7.5e6), rng.uniform(-1e-3, 1e-3)

        def root(d: float) -> float:  # the valve's root with its slope bounded at zero
            return float((d**2 + reg**2) ** 0.25)

        q = k * u * (root(par.ps - pa) if u >= 0 else root(pa))
        dp = pa - pb
        q5 = par.Cd1 * par.Ad1 * np.sqrt(2 / par.rho) * dp * (dp**2 + reg**2) ** -0.25
        want = (q - q5 - par.c01 * dp) / par.A1
        assert f(0.0, pa, pb, u) == pytest.approx(want, rel=IDENTITY_RTOL)


def _numeric(exprs: list[sp.Expr], values: dict) -> Callable[[dict], list[float]]:
    """``exprs`` with ``values`` substituted, evaluated at a point by numpy (lambdify)."""
    fixed = [sp.sympify(e).xreplace(values) for e in exprs]
    free = sorted(set().union(*(e.free_symbols for e in fixed)), key=str)
    f = sp.lambdify(free, fixed, "numpy")
    return lambda pt: [float(v) for v in f(*(pt[s] for s in free))]


def _closed(d: Design, field: dict, G: dict, gains: dict) -> Callable[[dict], tuple]:
    law = {u: ex for u, ex in zip(d.inputs, d.law, strict=True)}
    rows = [field[c.spec.steps[0].state].xreplace(law) - c.virtual_dot[0] for c in d.chains]
    targets = [c.last_target for c in d.chains]
    f = _numeric([*rows, *targets, d.law[0]], _params(G, gains))
    n = len(rows)

    def at(pt: dict) -> tuple:
        ev = f(pt)
        return ev[:n], ev[n : 2 * n], ev[2 * n]

    return at


@pytest.mark.parametrize("which", ["reduced", "full"])
def test_error_system_on_the_design_model(which: str) -> None:
    """With the raw law in the design field: ``e' = -L e - Qhat - Chat phi`` for every chain,
    both modes."""
    full = which == "full"
    d = _design(full, False)
    field = rig.full_rig_field() if full else rig.reduced_rig_field()
    G, gains = (rig.GF, rig.GAINS_FULL) if full else (rig.GR, rig.GAINS_REDUCED)
    at = _closed(d, field, G, gains)
    signs = set()
    for pt in _points(np.random.default_rng(5), full):
        rates, targets, u0 = at(pt)
        for got, want in zip(rates, targets, strict=True):
            assert got == pytest.approx(want, rel=IDENTITY_RTOL, abs=1e-15)
        signs.add(u0 > 0)
    assert signs == {True, False}, "both valve modes are exercised"


def test_target_is_the_loop_with_the_estimate() -> None:
    """The step target is ``-L e - Qhat - Chat phi`` (so ``Qhat`` cancels a flow bias and
    ``Chat`` a leakage deviation, ``phi = (p3 - p1 - dp_hold)/(ps/3)`` with the rest's
    ``dp_hold = ps (1 - phi1)/(1 + phi1)``), the error against the reference as old as the
    measurement, ``r(t - Tm)`` to third order."""
    d = rig.ours_rig_reduced_design(saturated=False)
    age = rig.GR["Tm"]
    e = y1 - (r[0] - age * r[1] + age**2 / 2 * r[2] - age**3 / 6 * r[3])
    hold = P["ps"] * (1 - P["phi1"]) / (1 + P["phi1"])
    shape = (p3 - p1 - hold) / (P["ps"] / 3)
    want = -rig.GR["L1"] * e - sym("Qhat1") - sym("Chat1") * shape
    assert sp.simplify(d.chains[0].last_target - want) == 0


@pytest.mark.parametrize("which", ["reduced", "full"])
def test_lyapunov_identity(which: str) -> None:
    """``V' = -sum L e^2 - sum sQ (Qhat^2/gQ + Chat^2/gC)`` on the design model with the
    design's own adaptation laws, the estimates inside their projections' interior, no
    uncertainty left (``Qbar = Cbar = 0``)."""
    full = which == "full"
    G, gains = (rig.GF, rig.GAINS_FULL) if full else (rig.GR, rig.GAINS_REDUCED)
    # the lag-free loop's identity: the measurement's age zero before differentiating
    d = _design(full, False).substitute({G[k]: sp.S.Zero for k in LEAD_GAINS})
    field = rig.full_rig_field() if full else rig.reduced_rig_field()
    law = {u: ex for u, ex in zip(d.inputs, d.law, strict=True)}
    suffixes = ("M", "S") if full else ("1",)
    # the design's own adaptation laws (projected; the points keep the estimates inside,
    # where the projection passes the raw law; test_rig_independent_field checks the layer)
    raw = dict(d.adaptation)
    assert set(raw) == {sym(f"{q}hat{s}") for s in suffixes for q in "QC"}
    V = sp.Add(*(c.lyapunov for c in d.chains)).xreplace(
        {sym(f"{q}bar{s}"): 0 for s in suffixes for q in "QC"}
    )
    states = {s: f.xreplace(law) for s, f in field.items() if s != sym("sigma")}
    if full:
        states[y1] = field[sym("sigma")].xreplace(law)  # sigma = y1 - y2 with y2 held
    ref = list(r) if full else list(r[:4])
    Vdot = total_derivative(V, states, ref, raw)
    want = sp.Add(*(
        -G[f"L{s}"] * c.errors[0] ** 2
        - G[f"sQ{s}"] * (sym(f"Qhat{s}") ** 2 / G[f"gQ{s}"] + sym(f"Chat{s}") ** 2 / G[f"gC{s}"])
        for c, s in zip(d.chains, suffixes, strict=True)
    ))  # fmt: skip
    f = _numeric([Vdot, want], _params(G, gains))
    for pt in _points(np.random.default_rng(8), full):
        got, exp = f(pt)
        assert got == pytest.approx(exp, rel=IDENTITY_RTOL, abs=1e-18)


@pytest.mark.parametrize(("which", "fn"), [("reduced", "nhm_rig_reduced_ctrl"),
                                           ("full", "nhm_rig_ctrl")])  # fmt: skip
def test_emitted_law_equals_sympy(which: str, fn: str) -> None:
    """Every emitted output (``u``, ``dhat_dot``, ``e``) against the lambdified (saturated)
    sympy design as it ships (the reduced one with its pressure guard), both modes; every
    third point of the reduced design's about the guard's thresholds (a chamber at 0.5-10 bar,
    the reference creeping), where the guard is on, in its blend or off."""
    full = which == "full"
    d = rig.ours_rig_design(True) if full else rig.ours_rig_reduced_design(True)
    G, gains = (rig.GF, rig.GAINS_FULL) if full else (rig.GR, rig.GAINS_REDUCED)
    info = sim.function_info(fn)
    f = generated.load(fn)
    states = nhm_plant().states if full else reduced_plant().states
    refs = info.inputs[1].size
    est = d.estimates
    values = _params(G, gains, lead=True)
    pv = sim.param_vector(info, Parameters())
    names = list(info.params.elements)
    for k in (k for k in gains if k.startswith("gC")):  # the same leakage gain on both sides
        pv[names.index(k)] = values[G[k]]
    # every output: the law, the design's own adaptation laws (estimate order), its errors
    errors = [ex for _, ex in d.errors]
    assert tuple(n for n, _ in d.errors) == tuple(info.output("e").elements)
    outputs = (list(d.law), [d.adaptation[s] for s in est], errors)
    lam = [sp.lambdify((states, r[:refs], est), [ex.xreplace(values) for ex in exprs], "numpy")
           for exprs in outputs]  # fmt: skip
    guard_rng = np.random.default_rng(13)
    v_guard = rig.GAINS_REDUCED["v_guard"].value
    for k, pt in enumerate(_points(np.random.default_rng(3), full, lead=True)):
        if not full and k % 3 == 0:
            pt |= {p1: guard_rng.uniform(0.5e5, 10e5), p3: guard_rng.uniform(0.5e5, 10e5),
                   r[1]: guard_rng.uniform(-2 * v_guard, 2 * v_guard)}  # fmt: skip
        xs = [pt.get(s, 0.0) for s in states]
        rs = [pt.get(s, 0.0) for s in r[:refs]]
        es = [pt[s] for s in est]
        for k, (port, want) in enumerate(zip(("u", "dhat_dot", "e"), lam, strict=True)):
            got = np.array(f(xs, rs, es, pv)[k]).ravel()
            np.testing.assert_allclose(got, np.array(want(xs, rs, es), dtype=float).ravel(),
                                       rtol=LAW_RTOL, atol=1e-18, err_msg=port)  # fmt: skip


# ----------------------------------------------------------------- the rig targets (issue 12)

FINAL_ERROR = 10e-6
"""m, mean |e| over the last 0.5 s (issue 12's target)."""
PEAK_ERROR = 0.3e-3
"""m, the largest tracking error over the run."""
JITTER = 10e-6
"""m, both the RMS sample-to-sample spool change and the spool's std over the last second."""
PRESSURE_MARGIN = 1e5
"""Pa: every chamber inside (1 bar, ps - 1 bar)."""
OVERSHOOT = 2.0
"""%, on the ideal loop."""

CASES = [("ours_rig_reduced", "reduced_lugre", "y1"), ("ours_rig", "full_lugre", "x")]
STEP = StepSignal(amplitude=0.01)
FINAL_WINDOW = 0.5
"""s: the final error is the mean ``|y - target|`` over the run's last half second."""


def _final(res: sim.SimulationResult, output: str) -> float:
    late = res.t > res.t[-1] - FINAL_WINDOW
    return float(np.mean(np.abs(res[output][late] - (STEP.initial + STEP.amplitude))))


@pytest.mark.parametrize(("design", "plant", "output"), CASES)
def test_rig_targets_on_the_rig_preset(design: str, plant: str, output: str) -> None:
    """Issue 12's case: rig preset, LuGre, Coulomb +20 %, leakage +10 %, spool +-1 mm, 3 s."""
    sc = replace(sim.SCENARIOS["rig"], spool_limit=Parameters().xv_max, progress=False)
    res = sim.simulate(plant, design, STEP, sc, friction=0.2, leakage=0.1)
    assert res.stop_reason is None
    m = rig_metrics(res, output, STEP)
    assert _final(res, output) <= FINAL_ERROR
    assert m.step.peak_error <= PEAK_ERROR
    assert m.jitter_step <= JITTER and m.jitter_std <= JITTER
    assert not m.limit_cycle
    ps = Parameters().ps
    assert PRESSURE_MARGIN < m.step.min_pressure and m.step.peak_pressure < ps - PRESSURE_MARGIN


@pytest.mark.parametrize(("design", "plant", "output"), CASES)
def test_ideal_targets_still_hold(design: str, plant: str, output: str) -> None:
    """The ideal loop, the gain rule applied to it: final error and overshoot as before."""
    sc = replace(sim.SCENARIOS["ideal"], spool_limit=Parameters().xv_max, progress=False)
    res = sim.simulate(plant, design, STEP, sc, friction=0.2, leakage=0.1)
    m = rig_metrics(res, output, STEP)
    assert res.stop_reason is None
    assert _final(res, output) <= FINAL_ERROR and 100 * m.step.overshoot <= OVERSHOOT

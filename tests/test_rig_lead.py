"""The rig designs' reference lead (issue 26): the spool a valve makes of the led command is
the lag-free law's, the error is taken against the reference as old as the measurement, the
rule's coefficients are the lags' inverse, and the slow-valve corners the issue measured."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from nhm_sym import generated, sim
from nhm_sym.designs.ours import rig
from nhm_sym.experiments import valve_range as vr
from nhm_sym.params import Parameters
from nhm_sym.plant import P, nhm_plant
from nhm_sym.rig_gains import RigLimits, reference_lead, rig_gains
from nhm_sym.symbols import NOMINAL, Z, sym

x, v, y1, v1, y2, v2, p3, p4, p1, p2 = Z
r = tuple(sym(f"r{i}") for i in range(5))

REL = 1e-12
"""Relative: the rule's lead is a handful of closed-form operations."""

VALVE_FOLLOW_REL = 1e-6
"""Relative to the spool's swing: the valve integrated at rtol 1e-10 after its transient has
decayed by e^-15; within a valve mode the law is affine in the velocity it asks, so the
led command's spool is the lag-free law's exactly (what is left is the integration)."""

LAG_SEEN = 1e-2
"""Relative: the same valve driven by the lag-free law misses it by more than this (a
proportional valve's lag is real: the test could not pass with the lead doing nothing)."""

FD_REL = 1e-6
"""Relative: central differences of the emitted law (step 1e-4 of each derivative's size)
against the lead's coefficients; the law is affine in each higher derivative, so only
rounding is left."""


def _values(G: dict[str, sp.Symbol], gains: dict, **lead: float) -> dict[sp.Symbol, float]:
    par = Parameters()
    out: dict[sp.Symbol, float] = {s: par.value(s.name) for s in P.values()}
    out |= {s: par.value(s.name) for s in NOMINAL.values()}
    out |= {G[k]: g.value for k, g in gains.items()}
    return out | {G[k]: val for k, val in lead.items()}


@pytest.mark.parametrize("direction", [1.0, -1.0])
def test_the_valve_makes_the_lag_free_spool_of_the_led_command(direction: float) -> None:
    """A 10 Hz valve of damping 0.5 driven by the reduced law, the pressures held, the piston
    on the reference: its spool is the law without lead, in both valve modes."""
    fv, zv = 10.0, 0.5
    w = 2 * math.pi * fv
    d = rig.ours_rig_reduced_design(saturated=False)
    G, gains = rig.GR, rig.GAINS_REDUCED
    held = {p1: 2.0e6, p3: 3.5e6, sym("Qhat1"): 1e-3, sym("Chat1"): 5e-4}
    led = d.law[0].xreplace(_values(G, gains, Tm=0.0, Tv=2 * zv / w, Tv2=1 / w**2) | held)
    plain = d.law[0].xreplace(_values(G, gains, Tm=0.0, Tv=0.0, Tv2=0.0) | held)
    args = (y1, *r[:4])
    f_led, f_plain = sp.lambdify(args, led, "math"), sp.lambdify(args, plain, "math")
    wr = 2 * math.pi * 2.0
    ramp, amp = direction * 0.05, 0.02 / wr  # r' = +-0.05 + 0.02 cos: one sign throughout

    def ref(t: float) -> tuple[float, float, float, float]:
        s, c = math.sin(wr * t), math.cos(wr * t)
        return (ramp * t + amp * s, ramp + amp * wr * c, -amp * wr**2 * s, -amp * wr**3 * c)

    def valve(f):  # type: ignore[no-untyped-def]
        def rhs(t: float, q: np.ndarray) -> list[float]:
            rr = ref(t)
            return [q[1], w**2 * (f(rr[0], *rr) - q[0]) - 2 * zv * w * q[1]]

        return rhs

    t_eval = np.linspace(0.5, 1.0, 501)  # e^(-zv w t) < e^-15 from 0.5 s
    want = np.array([f_plain(ref(t)[0], *ref(t)) for t in t_eval])
    swing = float(np.ptp(want)) + float(np.max(np.abs(want)))
    for f, follows in ((f_led, True), (f_plain, False)):
        sol = solve_ivp(valve(f), (0.0, 1.0), [0.0, 0.0], t_eval=t_eval, rtol=1e-10, atol=1e-14,
                        method="DOP853")  # fmt: skip
        miss = float(np.max(np.abs(sol.y[0] - want))) / swing
        assert (miss < VALVE_FOLLOW_REL) if follows else (miss > LAG_SEEN), miss
    assert np.all(np.sign(want) == direction), "one valve mode over the whole run"


def test_the_error_is_against_the_reference_as_old_as_the_measurement() -> None:
    """``e1 = y1 - r(t - Tm)`` for a 5 mm, 2 Hz sine and five samples at 250 Hz, up to the
    third-order series' remainder ``A (w Tm)^4 / 4!``."""
    d = rig.ours_rig_reduced_design(saturated=False)
    age, amp, w = 5 / 250.0, 0.005, 2 * math.pi * 2.0
    e1 = dict(d.errors)["e1"].xreplace({rig.GR["Tm"]: age})
    f = sp.lambdify((y1, *r[:4]), e1, "math")
    bound = amp * (w * age) ** 4 / math.factorial(4)
    for t in np.linspace(0.0, 0.5, 41):
        ders = [amp * w**k * math.sin(w * t + k * math.pi / 2) for k in range(4)]
        got = f(0.001, *ders)
        assert abs(got - (0.001 - amp * math.sin(w * (t - age)))) <= bound * (1 + 1e-9)


def test_the_complete_design_leads_past_its_mass_and_valve() -> None:
    """The emitted ``nhm_rig_ctrl``: each higher derivative of the reference enters as the
    lead polynomial ``(1 + Tv s + Tv2 s^2)(1 + tau_m s)`` says, ``tau_m`` the plant's own
    mass lag (its mass row's velocity coefficient, ``-(d1 + d2)/m``)."""
    rows = dict(zip(nhm_plant().states, nhm_plant().rhs, strict=True))
    assert sp.simplify(rig.mass_lag() + 1 / sp.diff(rows[v], v)) == 0
    par = Parameters()
    tau = par.value("m") / (par.value("d1") + par.value("d2"))
    info = sim.function_info("nhm_rig_ctrl")
    f = generated.load("nhm_rig_ctrl")
    pv = sim.param_vector(info, par)
    names = list(info.params.elements)
    tv, tv2 = pv[names.index("Tv")], pv[names.index("Tv2")]
    pv[names.index("Tm")] = 0.0  # r0 carries no r1 then: each r_k enters through r1 alone
    want = {2: tv + tau, 3: tv2 + tv * tau, 4: tv2 * tau}
    xs = [0.0, 0.0, 0.047, 0.0, -0.047, 0.0, 2e6, 2e6, 3e6, 3e6]
    base = np.array([0.0, 0.03, 0.2, -2.0, 10.0])
    est = [1e-3, 4e-4, -1e-3, -2e-4]

    def u(rr: np.ndarray) -> np.ndarray:
        return np.asarray(np.array(f(xs, rr, est, pv)[0]).ravel(), dtype=float)

    def slope(k: int, h: float) -> np.ndarray:
        up, dn = base.copy(), base.copy()
        up[k] += h
        dn[k] -= h
        return np.asarray((u(up) - u(dn)) / (2 * h))

    du1 = slope(1, 1e-6)
    for k, c in want.items():
        np.testing.assert_allclose(slope(k, abs(base[k]) * 1e-4), c * du1, rtol=FD_REL)


def test_the_rule_leads_by_the_inverse_of_the_lags() -> None:
    """``Tv``, ``Tv2``: the first coefficients of ``(1 + 2 zeta s/w + s^2/w^2) e^(s h)``,
    expanded by sympy; ``Tm = delay/rate``; nothing for an ideal loop."""
    s = sp.Symbol("s")
    for rate, delay, fv, zv in ((250.0, 5, 10.0, 0.5), (1000.0, 1, 80.0, 0.7),
                                (5000.0, 3, 150.0, 0.9)):  # fmt: skip
        w, h = 2 * sp.pi * fv, sp.Rational(1, 2) / sp.nsimplify(rate)
        series = sp.series((1 + 2 * sp.nsimplify(zv) * s / w + s**2 / w**2) * sp.exp(h * s),
                           s, 0, 3).removeO()  # fmt: skip
        got = reference_lead(RigLimits(rate, delay, fv, zv))
        assert got["Tv"] == pytest.approx(float(series.coeff(s, 1)), rel=REL)
        assert got["Tv2"] == pytest.approx(float(series.coeff(s, 2)), rel=REL)
        assert got["Tm"] == pytest.approx(delay / rate, rel=REL)
        assert rig_gains(RigLimits(rate, delay, fv, zv))["Tv"] == got["Tv"]
    ideal = reference_lead(RigLimits(sample_rate=None, delay=0, valve_bandwidth=None))
    assert ideal == {"Tm": 0.0, "Tv": 0.0, "Tv2": 0.0}


def test_a_run_takes_the_lead_of_its_rig() -> None:
    """The simulator's rule hands a run the lead of its scenario, as the loop gain."""
    from nhm_sym.sim.gain_rules import ruled_gains

    par = Parameters()
    slow = sim.SCENARIOS["rig"].__class__(**{**sim.SCENARIOS["rig"].__dict__,
                                             "control_rate": 250.0, "delay_samples": 5,
                                             "valve_bandwidth": 10.0})  # fmt: skip
    for design in ("ours_rig_reduced", "ours_rig"):
        got = ruled_gains(sim.designs()[design], slow, par, None)
        assert got is not None
        want = reference_lead(RigLimits(250.0, 5, 10.0, 0.7))
        for k, val in want.items():
            assert got[k] == pytest.approx(val, rel=REL), (design, k)


ISSUE_PEAK = 0.3e-3
"""m, the issue's peak-error target on the 10 mm step."""


@pytest.mark.parametrize(("design", "valve"), [("ours_rig_reduced", 20.0), ("ours_rig", 10.0)])
def test_a_proportional_valve_at_a_plc_rate_meets_the_peak_error(design: str, valve: float) -> None:
    """The issue's case (1 kHz, one sample, the rule told the truth about the valve; the rig
    targets' plant): 0.39 mm (20 Hz, reduced) and 0.88 mm (10 Hz, complete) of peak error
    without the lead (docs/valve_range.md); inside 0.3 mm with it."""
    c = vr.Corner(valve, 1000.0, 1, "step 10 mm", "target")
    m = vr.measure_one(design, c)
    assert m.completed and m.peak_error <= ISSUE_PEAK
    assert vr.checks(m)["jitter"] and vr.checks(m)["final error"]


# --------------------------------------------- the leakage estimates (issue 26, item B)

ROUNDING_REL = 1e-12
"""Relative: the law with and without the leakage estimate at rest differs by the rounding
of a term that is zero there (its regressor, a difference of two pressures' ratios)."""

LEARN_REL = 0.2
"""Relative to the true deviation: the estimates are sigma-modified and the run's other
deviations (LuGre friction, the valve's lag, compression) load them too."""


def _emitted(name: str) -> tuple:
    info = sim.function_info(name)
    return info, generated.load(name), sim.param_vector(info, Parameters())


@pytest.mark.parametrize("name", ["nhm_rig_reduced_ctrl", "nhm_rig_ctrl"])
def test_the_leakage_estimate_is_silent_at_rest(name: str) -> None:
    """At the plant's own hold equilibrium (solved numerically from the plant, the complete
    system at its emitted preload), the emitted law and the estimates' rates do not read the
    leakage estimates: their regressor vanishes at rest, so the loop's linearisation there,
    and its margins, are the single-estimate loop's."""
    from nhm_sym.equilibrium import hold_equilibrium

    info, f, pv = _emitted(name)
    names = list(info.params.elements)
    for k in (k for k in names if k.startswith("gC")):  # zero at the preset: tried at gQ
        pv[names.index(k)] = pv[names.index("gQ" + k[2:])]
    full = name == "nhm_rig_ctrl"
    preload = float(pv[names.index("Fpre")]) if full else 0.0
    plant = "nhm_plant" if full else "nhm_reduced_plant"
    x = list(hold_equilibrium(plant, Parameters(), 0.0, preload=preload).x)
    estimates = list(info.inputs[2].elements)
    rr = [0.001, 0.0, 0.0, 0.0, 0.0][: info.inputs[1].size]  # an error, so the rates act
    base = [1e-3 if n.startswith("Q") else 0.0 for n in estimates]
    leak = [v if n.startswith("Q") else 0.02 for n, v in zip(estimates, base, strict=True)]
    u0, rate0, _ = (np.array(a, dtype=float).ravel() for a in f(x, rr, base, pv))
    u1, rate1, _ = (np.array(a, dtype=float).ravel() for a in f(x, rr, leak, pv))
    np.testing.assert_allclose(u1, u0, rtol=ROUNDING_REL, atol=1e-18)
    for k, n in enumerate(estimates):
        sigma = pv[names.index("sQ" + n[-1])]
        if n.startswith("C"):  # only the sigma-modification: -sQ Chat
            assert rate1[k] == pytest.approx(-sigma * 0.02, rel=1e-9)
            assert rate0[k] == pytest.approx(0.0, abs=1e-18)
        else:
            assert rate1[k] == pytest.approx(rate0[k], rel=ROUNDING_REL)


def _true_leakage(preload: float) -> tuple[float, float]:
    """m/s: the grid's +50 % leakage (``0.5 c01``) as a piston velocity, split as the estimates
    hold it: ``0.5 c01 (p_rod - p_pis)/A1`` is ``0.5 c01 dp_hold/A1`` at rest (the bias's part)
    plus ``0.5 c01 (ps/3)/A1`` per unit of the regressor (the leakage estimate's)."""
    par = Parameters()
    hold = (par.ps * (1 - par.phi1) - 2 * preload / par.A1) / (1 + par.phi1)
    return 0.5 * par.c01 * hold / par.A1, 0.5 * par.c01 * (par.ps / 3) / par.A1


def test_the_leakage_estimates_learn_the_leakage() -> None:
    """On the low-friction, high-leakage grid corner (leakage +50 %), a 30 Hz valve, 1 kHz
    (where the gain rule gives the leakage estimates the full ``g``: the loop alone is too
    slow to reject the leakage), the 5 mm, 2 Hz sine: the reduced design's ``Qhat1`` takes
    the leakage at rest and ``Chat1`` its change with the pressures (:func:`_true_leakage`);
    the complete system's mass reads the two pistons' leakage at rest with opposite signs
    (``QhatM`` near zero) and ``ChatM`` takes its change. The squeeze's two estimates are not
    told apart on a sine: its regressor ``phi_1 - phi_2`` is the same in both directions of
    travel, so only their sum along it is identified (not tested)."""
    for design in ("ours_rig_reduced", "ours_rig"):
        c = vr.Corner(30.0, 1000.0, 1, "sine 5 mm 2 Hz", "low friction")
        res = vr.run_corner(design, c)
        last = res.t >= res.t[-1] - 1.0
        mean = {n: float(np.mean(res[n][last])) for n in res.names["estimates"]}
        if design == "ours_rig_reduced":
            rest, shape = _true_leakage(0.0)
            assert mean["Qhat1"] == pytest.approx(rest, rel=LEARN_REL), mean
            assert mean["Chat1"] == pytest.approx(shape, rel=LEARN_REL), mean
        else:
            info, _, pv = _emitted("nhm_rig_ctrl")
            rest, shape = _true_leakage(float(pv[list(info.params.elements).index("Fpre")]))
            assert mean["ChatM"] == pytest.approx(shape, rel=LEARN_REL), mean
            assert abs(mean["QhatM"]) <= LEARN_REL * rest, mean


SINE_RMS = 50e-6
"""m, the issue's RMS error target on the sines."""


@pytest.mark.parametrize("design", ["ours_rig_reduced", "ours_rig"])
def test_a_30_hz_valve_tracks_the_sine_at_the_high_leakage_corner(design: str) -> None:
    """30 Hz, 1 kHz, one sample, the 5 mm, 2 Hz sine on the grid's low-friction, high-leakage
    corner: 214 um (reduced) and 222 um (complete) of RMS error with the flow bias alone
    (docs/valve_range.md); inside 50 um with the leakage estimate."""
    c = vr.Corner(30.0, 1000.0, 1, "sine 5 mm 2 Hz", "low friction")
    m = vr.measure_one(design, c)
    assert m.completed and m.rms_error <= SINE_RMS
    assert vr.checks(m)["jitter"] and vr.checks(m)["pressures"]

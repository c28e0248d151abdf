"""The rig designs' emitted laws along a quasi-static field typed here, not the engine's.

test_rig_designs differentiates along the engine's own field (``rig.reduced_rig_field``,
``rig.full_rig_field``). Here the field is written in numpy from docs/model.md and
docs/ours.md, "The rig designs": each piston at the velocity its chamber's flow continuity
gives with ``p' = 0`` (eq. 1: valve flow in both modes, minus bypass and nominal leakage,
over the area; cylinder 2 mounted the other way round), the pressures' roots with their
slopes bounded (``sqrt(d) -> (d^2 + dp_reg^2)^(1/4)``, ``ssqrt(d) -> d (d^2 + dp_reg^2)^(-1/4)``)
and, for the complete system, the mass quasi-static behind its dampers,
``x' = (k1 (y1 - x) + k2 (y2 - x) + d1 y1' + d2 y2')/(d1 + d2)``. A constant flow bias
``Qbar`` (a velocity) is added to each output's rate: the uncertainty ``Qhat`` estimates.

At seeded in-domain points, with the emitted ``u`` (unclipped points), ``e`` and
``dhat_dot``:

- the error system the docs state: ``e' = -L e - Qhat + Qbar`` for each output;
- the Lyapunov function ``V = sum e^2/2 + sum (Qhat - Qbar)^2/(2 gQ)`` along that field and
  the emitted adaptation: ``V' = -sum L e^2 - sum sQ Qhat (Qhat - Qbar)/gQ`` with the
  estimates inside their projections, and ``V'`` no larger than that in the layer and on
  the bound, for ``|Qbar| <= Qmax - Qlay`` (the projection's Lyapunov property).
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
import pytest

from nhm_sym import generated, sim
from nhm_sym.params import Parameters

SEED = 4242
N_POINTS = 200
ROUNDING_ULPS = 512.0
"""The rate of an error against the documented one, relative to the terms' magnitudes (the
valve's inverse divides by a flow gain and the field multiplies it back; the mass row sums
spring and damper terms of 1e2 m/s against a result of 1e-3): a few hundred epsilons of
those magnitudes, far below a wrong term (a leakage of 1e-11 m^3/(s Pa) at 10 bar moves a
rate by 7e-3 m/s, 1e13 epsilons of it)."""
NEAR = 2e-3
"""m: the output's distance from its reference (and the squeeze's from its set point)."""
GAIN_RTOL = 1e-12
"""The rule is a few closed-form operations; a double root is found to its square root."""
QBARS = (0.0, 0.01, -0.03)
"""m/s: no bias, a small one and one near the bound's inner edge (Qmax - Qlay = 0.045)."""

Params = Mapping[str, float]


def root(d: np.ndarray, p: Params) -> np.ndarray:
    """A pressure's root with its slope bounded at zero (rig.py, the design model)."""
    return (d**2 + p["dp_reg"] ** 2) ** 0.25


def signed_root(d: np.ndarray, p: Params) -> np.ndarray:
    return d * (d**2 + p["dp_reg"] ** 2) ** -0.25


def piston_velocity(i: int, u: np.ndarray, p_pis: np.ndarray, p_rod: np.ndarray, p: Params):
    """``y_i'`` that holds ``p_pis' = 0``: ``(Q_pis - q_bypass - c0i dp)/A_i``, sign by mounting.

    Valve flow into the piston side (docs/model.md): ``K x sqrt(ps - p)`` for ``x >= 0``,
    ``K x sqrt(p)`` for ``x < 0``, ``K = Cd w sqrt(2/rho)``; the bypass
    ``Cd_i Ad_i sqrt(2/rho) ssqrt(p_pis - p_rod)``; leakage ``c0i (p_pis - p_rod)``.
    Cylinder 1's piston chamber grows with ``y1`` (``V1 = A1 (y01 + y1)``), cylinder 2's
    shrinks (``V2 = A2 (y02 - y2)``).
    """
    k = p["Cd"] * p["w"] * np.sqrt(2 / p["rho"])
    q_valve = k * u * np.where(u >= 0, root(p["ps"] - p_pis, p), root(p_pis, p))
    dp = p_pis - p_rod
    q_bypass = p[f"Cd{i}"] * p[f"Ad{i}"] * np.sqrt(2 / p["rho"]) * signed_root(dp, p)
    q_net = q_valve - q_bypass - p[f"c0{i}"] * dp
    return (1.0 if i == 1 else -1.0) * q_net / p[f"A{i}"]


class Rig:
    def __init__(self, name: str) -> None:
        entry = generated.entry(name)
        self.f = generated.load(name)
        self.pv = np.array(entry["params"]["defaults"])
        self.p = dict(zip(entry["params"]["elements"], self.pv, strict=True))
        self.states = tuple(entry["inputs"][0]["elements"])
        self.n_ref = len(entry["inputs"][1]["elements"])
        self.full = name == "nhm_rig_ctrl"
        self.suffixes = ("M", "S") if self.full else ("1",)

    def points(self, rng: np.random.Generator, region: str) -> tuple[np.ndarray, ...]:
        """Near the loop's operating points, where the law leaves most spools unclipped:
        pressures in (5, 75) bar, the output within +-50 mm and 2 mm of the reference,
        the complete system's pistons 2 mm about the preload's offsets from the mass."""
        n = N_POINTS
        s = {k: rng.uniform(5e5, 7.5e6, n) for k in self.states if k.startswith("p")}
        out = rng.uniform(-0.05, 0.05, n)
        near = lambda: rng.uniform(-NEAR, NEAR, n)  # noqa: E731
        if self.full:
            p = self.p
            s |= {"x": out, "y1": out + p["Fpre"] / p["k1"] + near(),
                  "y2": out - p["Fpre"] / p["k2"] + near()}  # fmt: skip
        else:
            s["y1"] = out
        for k in self.states:
            s.setdefault(k, rng.uniform(-0.1, 0.1, n))  # velocities: the law reads none
        z = np.array([s[k] for k in self.states])
        r = np.vstack([out + near()] +
                      [rng.uniform(-0.1, 0.1, n) for _ in range(self.n_ref - 1)])  # fmt: skip
        dhat = []
        for s in self.suffixes:
            bound, layer = self.p[f"Qmax{s}"], self.p[f"Qlay{s}"]
            lo, hi = {"inside": (0.0, bound - layer), "layer": (bound - layer, bound),
                      "bound": (bound, bound)}[region]  # fmt: skip
            dhat.append(rng.choice([-1.0, 1.0], n) * rng.uniform(lo, hi, n))
        return z, r, np.array(dhat)

    def __call__(self, z, r, dhat):
        u, rate, e = self.f.map(z.shape[1])(z, r, dhat, self.pv)
        return np.array(u), np.array(rate), np.array(e)

    def rates(self, z: np.ndarray, u: np.ndarray, qbar: float) -> tuple[list, list]:
        """The outputs' rates on the quasi-static field plus ``qbar``, and their scales."""
        s = dict(zip(self.states, z, strict=True))
        p = self.p
        if not self.full:
            v1 = piston_velocity(1, u[0], s["p1"], s["p3"], p)
            return [v1 + qbar], [np.abs(v1) + abs(qbar)]
        v1 = piston_velocity(1, u[0], s["p1"], s["p3"], p)
        v2 = piston_velocity(2, u[1], s["p2"], s["p4"], p)
        terms = [p["k1"] * (s["y1"] - s["x"]), p["k2"] * (s["y2"] - s["x"]),
                 p["d1"] * v1, p["d2"] * v2]  # fmt: skip
        x_dot = sum(terms) / (p["d1"] + p["d2"])
        x_scale = sum(np.abs(t) for t in terms) / (p["d1"] + p["d2"])
        return [x_dot + qbar, v1 - v2 + qbar], [x_scale + abs(qbar), np.abs(v1) + np.abs(v2)]


@pytest.fixture(scope="module", params=["nhm_rig_reduced_ctrl", "nhm_rig_ctrl"])
def rig(request: pytest.FixtureRequest) -> Rig:
    return Rig(request.param)


def _unclipped(rig: Rig, u: np.ndarray) -> np.ndarray:
    return np.all(np.abs(u) < rig.p["xv_max"], axis=0)


@pytest.mark.parametrize("qbar", QBARS)
def test_error_system_along_the_independent_field(rig: Rig, qbar: float) -> None:
    """``e' = -L e - Qhat + Qbar``, the reference's rate ``r'`` for the mass position and
    none for the squeeze (its set point is constant); both valve modes."""
    rng = np.random.default_rng([SEED, rig.full, QBARS.index(qbar)])
    z, r, dhat = rig.points(rng, "inside")
    u, _, e = rig(z, r, dhat)
    keep = _unclipped(rig, u)
    assert keep.sum() >= N_POINTS // 4, "too few unclipped points"
    assert (u[:, keep] > 0).any() and (u[:, keep] < 0).any(), "both valve modes"
    rates, scales = rig.rates(z, u, qbar)
    ref_rates = [r[1], np.zeros_like(r[1])]
    eps = np.finfo(float).eps
    for k, s in enumerate(rig.suffixes):
        got = rates[k] - ref_rates[k]
        want = -rig.p[f"L{s}"] * e[k] - dhat[k] + qbar
        scale = scales[k] + np.abs(ref_rates[k]) + np.abs(rig.p[f"L{s}"] * e[k]) + np.abs(dhat[k])
        err = np.abs(got - want)[keep]
        assert np.all(err <= ROUNDING_ULPS * eps * scale[keep]), (
            f"chain {s}: worst {np.max(err / (eps * scale[keep])):.0f} eps of the scale"
        )


@pytest.mark.parametrize("region", ["inside", "layer", "bound"])
@pytest.mark.parametrize("qbar", QBARS)
def test_lyapunov_along_the_independent_field(rig: Rig, qbar: float, region: str) -> None:
    """V' from the emitted law and the emitted adaptation, along the typed field: the
    identity inside the projection, the inequality in its layer and on its bound."""
    rng = np.random.default_rng([SEED + 1, rig.full, QBARS.index(qbar), len(region)])
    z, r, dhat = rig.points(rng, region)
    u, dhat_dot, e = rig(z, r, dhat)
    keep = _unclipped(rig, u)
    rates, scales = rig.rates(z, u, qbar)
    ref_rates = [r[1], np.zeros_like(r[1])]
    eps = np.finfo(float).eps
    v_dot, want, scale = 0.0, 0.0, 0.0
    for k, s in enumerate(rig.suffixes):
        g, sig = rig.p[f"gQ{s}"], rig.p[f"sQ{s}"]
        e_dot = rates[k] - ref_rates[k]
        terms = [e[k] * e_dot, (dhat[k] - qbar) * dhat_dot[k] / g]
        v_dot = v_dot + sum(terms)
        want = want - rig.p[f"L{s}"] * e[k] ** 2 - sig * dhat[k] * (dhat[k] - qbar) / g
        scale = scale + np.abs(e[k]) * (scales[k] + np.abs(ref_rates[k])) + np.abs(terms[1])
        scale = scale + rig.p[f"L{s}"] * e[k] ** 2 + np.abs(e[k] * dhat[k])
    slack = (ROUNDING_ULPS * eps * scale)[keep]
    if region == "inside":
        assert np.all(np.abs(v_dot - want)[keep] <= slack)
    else:  # the projection only takes away: (Qhat - Qbar)(proj - raw) <= 0
        assert np.all((v_dot - want)[keep] <= slack)
        assert np.any((v_dot - want)[keep] < -slack), "the projection acted somewhere"


def _hydraulic_frequency(p: Params, par: Parameters, i: int) -> float:
    """``omega_h = sqrt(beta A^2 (1/V_pis + phi^2/V_rod)/m_i)`` at mid-stroke (docs/ours.md)."""
    a, phi, y0, m = (
        par.value(f"A{i}"),
        par.value(f"phi{i}"),
        par.value(f"y0{i}"),
        par.value(f"m{i}"),
    )
    return math.sqrt(par.beta * a**2 * (1 / (a * y0) + phi**2 / (phi * a * y0)) / m)


def test_emitted_gains_follow_the_documented_rule(rig: Rig) -> None:
    """README, 'Our rig designs': at the ``rig`` preset each loop's gain is the smallest of
    ``0.2 rad / T_d``, ``omega_h/20`` and (complete system) ``((d1 + d2)/m)/4``, with
    ``T_d = (delay + 1/2)/f_s + 2 zeta_v/omega_v``; loop and estimate are the pair
    ``s^2 + L s + g`` with a double root at ``-L/2``."""
    sc = sim.SCENARIOS["rig"]
    par = Parameters()
    assert sc.control_rate and sc.valve_bandwidth and sc.valve_damping
    dead = (sc.delay + 0.5) / sc.control_rate + 2 * sc.valve_damping / (
        2 * math.pi * sc.valve_bandwidth)  # fmt: skip
    limits = [0.2 / dead, min(_hydraulic_frequency(rig.p, par, i) for i in (1, 2)) / 20]
    if rig.full:
        limits.append((par.value("d1") + par.value("d2")) / par.value("m") / 4)
    for s in rig.suffixes:
        loop, g = rig.p[f"L{s}"], rig.p[f"gQ{s}"]
        assert loop == pytest.approx(min(limits), rel=GAIN_RTOL), s
        roots = np.roots([1.0, loop, g])
        np.testing.assert_allclose(roots.real, [-loop / 2] * 2, rtol=GAIN_RTOL**0.5)
        assert np.max(np.abs(roots.imag)) <= GAIN_RTOL**0.5 * loop

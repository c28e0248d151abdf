"""The rig designs' emitted laws along a quasi-static field typed here, not the engine's.

test_rig_designs differentiates along the engine's own field (``rig.reduced_rig_field``,
``rig.full_rig_field``). Here the field is written in numpy from docs/model.md and
docs/ours.md, "The rig designs": each piston at the velocity its chamber's flow continuity
gives with ``p' = 0`` (eq. 1: valve flow in both modes, minus bypass and nominal leakage,
over the area; cylinder 2 mounted the other way round), the pressures' roots with their
slopes bounded (``sqrt(d) -> (d^2 + dp_reg^2)^(1/4)``, ``ssqrt(d) -> d (d^2 + dp_reg^2)^(-1/4)``)
and, for the complete system, the mass quasi-static behind its dampers,
``x' = (k1 (y1 - x) + k2 (y2 - x) + d1 y1' + d2 y2')/(d1 + d2)``. The uncertainty the
estimates take up is added to each output's rate: a constant flow bias ``Qbar`` (a
velocity, ``Qhat``'s) and a leakage deviation ``Cbar phi`` (``Chat``'s), ``phi`` the
leakage's shape as docs/valve_range.md writes it: per piston
``phi_i = s_i (p_rod_i - p_pis_i - dp_hold)/(ps/3)``, ``dp_hold = (ps (1 - phi) - 2 F/A)/(1 + phi)``
(``F`` the preload, zero on the reduced design; ``s_2 = -1``, cylinder 2 mounted the other
way), read by the mass as ``(d1 phi_1 + d2 phi_2)/(d1 + d2)`` and by the squeeze as
``phi_1 - phi_2``.

The reference's lead as docs/valve_range.md writes it ("What the designs do about the
valve"): the tracking error is taken against the reference as old as the measurement,
``r_m = r(t - Tm) = sum_k (-Tm)^k r^(k)/k!`` through the last derivative the law reads, and
the velocity the law asks is the reference's led past the hold and the valve (and, for the
complete system, the mass behind its dampers, ``Tx = m/(d1 + d2)``):
``r_led = r' + Tv r'' + Tv2 r'''`` (reduced),
``r_led = r' + (Tv + Tx) r'' + (Tv2 + Tv Tx) r''' + Tv2 Tx r''''`` (complete).

At seeded in-domain points, with the emitted ``u`` (unclipped points), ``e`` and
``dhat_dot``, at the emitted lead and with its gains zeroed:

- the errors: ``e = y - r_m`` for the mass position, ``y1 - y2 - sigma_r`` for the squeeze;
- the closed loop the law makes of that field: ``y' = r_led - L e - Qhat - Chat phi + Qbar
  + Cbar phi`` for each output (the squeeze without ``r_led``: its set point is constant);
- the Lyapunov function ``V = sum e^2/2 + sum ((Qhat - Qbar)^2/gQ + (Chat - Cbar)^2/gC)/2``
  along that field and the emitted adaptation: ``V' = -sum L e^2 - sum sQ (Qhat (Qhat -
  Qbar)/gQ + Chat (Chat - Cbar)/gC) + e (r_led - r_m')`` (``gC`` > 0 tried: the rule's is zero
  at the rig preset, where ``Chat`` stays put and leaves ``V``)
  with the estimates inside their projections (the last term the lead's feedforward beyond
  the aged reference's own rate, which the lags it leads past take up on a rig, none on
  the reduced design with the lead zeroed), and ``V'`` no larger than that in the layer and
  on the bound, for ``|Qbar| <= Qmax - Qlay`` (the projection's Lyapunov property);
- the reduced design's pressure guard as docs/valve_range.md writes it: the command
  ``u - s max(0, u - c)``, ``s = min(max(u/(u_guard/4), 0), 1)``,
  ``c = max(u_guard m/blend, -u_guard)``,
  ``m = max((min(p1, p3) - p_guard)/p_guard, (|r_led| - v_guard)/v_guard)``, against the law
  with the guard's thresholds out of reach; the two checks above where it leaves the law.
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
CBAR_PER_QBAR = -0.5
"""The leakage deviation tried with each ``Qbar``: of the other sign, half its size (a
velocity at ``phi = 1``), so that a law swapping the two estimates' terms is caught."""
REFERENCE_SPANS = (0.1, 1.0, 20.0, 400.0, 8000.0)
"""The reference's derivatives (m/s, m/s^2, ...) of the size the 20 rad/s reference filter
gives a 10 mm step, one more than the complete law reads (the aged reference's rate)."""
NO_LEAD = {"Tm": 0.0, "Tv": 0.0, "Tv2": 0.0}
"""The lead's gains zeroed, as the gain rule gives them in the ideal loop."""
LEAKAGE_GAIN_PER_GQ = 0.5
"""The leakage estimates' gain ``gC`` tried, of the chain's ``gQ``: the rule's is zero at the
rig preset, which would hide the term; half of ``gQ`` catches a law reading ``gQ`` for it."""
GUARD_BLEND = 0.05
"""Of the guard's thresholds: the margin over which its ceiling rises from ``-u_guard`` to
``+u_guard`` (docs/valve_range.md)."""
GUARD_RAMP = 0.25
"""Of ``u_guard``: the law's own command to the piston side over which the guard's share rises
from none to all (docs/valve_range.md)."""
OUT_OF_REACH = 1e-9
"""Pa and m/s: the guard's thresholds set where no chamber and no reference gets (a margin of
1e14 and more), which leaves the law without the guard."""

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


def leakage_shape(i: int, p_pis: np.ndarray, p_rod: np.ndarray, p: Params,
                  force: float = 0.0) -> np.ndarray:  # fmt: skip
    """``s_i (p_rod - p_pis - dp_hold)/(ps/3)``, ``dp_hold`` the rest's (see the module)."""
    a, phi = p[f"A{i}"], p[f"phi{i}"]
    hold = (p["ps"] * (1 - phi) - 2 * force / a) / (1 + phi)
    return (1.0 if i == 1 else -1.0) * (p_rod - p_pis - hold) / (p["ps"] / 3)


def measured_reference(r: np.ndarray, p: Params) -> np.ndarray:
    """``r(t - Tm)`` by its Taylor series over the rows of ``r`` (r, r', r'', ...)."""
    return sum((-p["Tm"]) ** k / math.factorial(k) * r[k] for k in range(len(r)))


def measured_reference_rate(r: np.ndarray, r_next: np.ndarray, p: Params) -> np.ndarray:
    """The rate of :func:`measured_reference`: each term's next derivative, ``r_next`` the
    one after the last row of ``r`` (the reference has it; the law does not read it)."""
    higher = [*r[1:], r_next]
    return sum((-p["Tm"]) ** k / math.factorial(k) * higher[k] for k in range(len(r)))


def led_velocity(r: np.ndarray, p: Params, full: bool) -> np.ndarray:
    """The velocity the law asks, as docs/valve_range.md writes it."""
    if not full:
        return r[1] + p["Tv"] * r[2] + p["Tv2"] * r[3]
    lag = p["m"] / (p["d1"] + p["d2"])
    return (r[1] + (p["Tv"] + lag) * r[2] + (p["Tv2"] + p["Tv"] * lag) * r[3]
            + p["Tv2"] * lag * r[4])  # fmt: skip


class Rig:
    def __init__(self, name: str, lead: bool = True) -> None:
        entry = generated.entry(name)
        self.name = name
        self.f = generated.load(name)
        self.p = dict(zip(entry["params"]["elements"], entry["params"]["defaults"], strict=True))
        if not lead:
            self.p |= NO_LEAD
        self.suffixes = ("M", "S") if name == "nhm_rig_ctrl" else ("1",)
        self.p |= {f"gC{s}": LEAKAGE_GAIN_PER_GQ * self.p[f"gQ{s}"] for s in self.suffixes}
        self.pv = np.array([self.p[k] for k in entry["params"]["elements"]])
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
        assert self.n_ref <= len(REFERENCE_SPANS), self.name
        spans = REFERENCE_SPANS[: self.n_ref]  # r' .. and the one after the law's last
        r = np.vstack([out + near()] + [rng.uniform(-span, span, n) for span in spans])
        dhat = []
        for s in self.suffixes:
            bound, layer = self.p[f"Qmax{s}"], self.p[f"Qlay{s}"]
            lo, hi = {"inside": (0.0, bound - layer), "layer": (bound - layer, bound),
                      "bound": (bound, bound)}[region]  # fmt: skip
            for _ in ("Qhat", "Chat"):
                dhat.append(rng.choice([-1.0, 1.0], n) * rng.uniform(lo, hi, n))
        return z, r, np.array(dhat)

    def shapes(self, z: np.ndarray) -> list:
        """Per output: the leakage's shape ``phi`` its ``Chat`` multiplies (see the module)."""
        s = dict(zip(self.states, z, strict=True))
        p = self.p
        if not self.full:
            return [leakage_shape(1, s["p1"], s["p3"], p)]
        phi1 = leakage_shape(1, s["p1"], s["p3"], p, p["Fpre"])
        phi2 = leakage_shape(2, s["p2"], s["p4"], p, p["Fpre"])
        return [(p["d1"] * phi1 + p["d2"] * phi2) / (p["d1"] + p["d2"]), phi1 - phi2]

    def reference_rates(self, r: np.ndarray) -> tuple[list, list]:
        """Per output: the velocity the law asks (docs) and the rate of the reference its
        error is taken against; the squeeze's set point is constant (both zero)."""
        refs, r_next = r[: self.n_ref], r[self.n_ref]
        zero = np.zeros_like(r[0])
        led = [led_velocity(refs, self.p, self.full), zero]
        aged = [measured_reference_rate(refs, r_next, self.p), zero]
        return led[: len(self.suffixes)], aged[: len(self.suffixes)]

    def errors(self, z: np.ndarray, r: np.ndarray) -> list:
        """``y - r(t - Tm)`` for the mass position, ``y1 - y2 - sigma_r`` for the squeeze."""
        s = dict(zip(self.states, z, strict=True))
        aged = measured_reference(r[: self.n_ref], self.p)
        if not self.full:
            return [s["y1"] - aged]
        sigma_r = self.p["Fpre"] * (1 / self.p["k1"] + 1 / self.p["k2"])
        return [s["x"] - aged, s["y1"] - s["y2"] - sigma_r]

    def __call__(self, z, r, dhat, p: Params | None = None):
        pv = self.pv if p is None else np.array([p[k] for k in self.p])
        u, rate, e = self.f.map(z.shape[1])(z, r[: self.n_ref], dhat, pv)
        return np.array(u), np.array(rate), np.array(e)

    def guard_ceiling(self, z: np.ndarray, r: np.ndarray) -> np.ndarray:
        """m: the reduced design's pressure guard's ceiling on the command (the module's
        docstring); no ceiling on the complete system."""
        if self.full:
            return np.full(z.shape[1], np.inf)
        s, p = dict(zip(self.states, z, strict=True)), self.p
        margin = np.maximum((np.minimum(s["p1"], s["p3"]) - p["p_guard"]) / p["p_guard"],
                            (np.abs(led_velocity(r, p, False)) - p["v_guard"])
                            / p["v_guard"])  # fmt: skip
        return np.maximum(p["u_guard"] / GUARD_BLEND * margin, -p["u_guard"])

    def without_guard(self) -> Params:
        """The parameters with the guard's thresholds out of reach: the law without it."""
        return (
            self.p | {"p_guard": OUT_OF_REACH, "v_guard": OUT_OF_REACH} if not self.full else self.p
        )

    def unguarded(self, z: np.ndarray, r: np.ndarray, dhat: np.ndarray) -> np.ndarray:
        """Where the guard leaves the law's command as it is: the law's own command (without
        the guard) to the rod side, or to the piston side below the ceiling."""
        u_law, _, _ = self(z, r, dhat, self.without_guard())
        return np.all((u_law <= 0) | (u_law < self.guard_ceiling(z, r)), axis=0)

    def rates(self, z: np.ndarray, u: np.ndarray, qbar: float) -> tuple[list, list]:
        """The outputs' rates on the quasi-static field plus the uncertainty (``qbar`` and
        the leakage deviation ``CBAR_PER_QBAR qbar`` along its shape), and their scales."""
        s = dict(zip(self.states, z, strict=True))
        p = self.p
        bias = [qbar + CBAR_PER_QBAR * qbar * phi for phi in self.shapes(z)]
        if not self.full:
            v1 = piston_velocity(1, u[0], s["p1"], s["p3"], p)
            return [v1 + bias[0]], [np.abs(v1) + np.abs(bias[0])]
        v1 = piston_velocity(1, u[0], s["p1"], s["p3"], p)
        v2 = piston_velocity(2, u[1], s["p2"], s["p4"], p)
        terms = [p["k1"] * (s["y1"] - s["x"]), p["k2"] * (s["y2"] - s["x"]),
                 p["d1"] * v1, p["d2"] * v2]  # fmt: skip
        x_dot = sum(terms) / (p["d1"] + p["d2"])
        x_scale = sum(np.abs(t) for t in terms) / (p["d1"] + p["d2"])
        return [x_dot + bias[0], v1 - v2 + bias[1]], [
            x_scale + np.abs(bias[0]),
            np.abs(v1) + np.abs(v2) + np.abs(bias[1]),
        ]


RIGS = {"reduced": ("nhm_rig_reduced_ctrl", True), "complete": ("nhm_rig_ctrl", True),
        "reduced-no-lead": ("nhm_rig_reduced_ctrl", False),
        "complete-no-lead": ("nhm_rig_ctrl", False)}  # fmt: skip
"""Each design at its emitted lead and with the lead's gains zeroed."""


@pytest.fixture(scope="module", params=list(RIGS.values()), ids=list(RIGS))
def rig(request: pytest.FixtureRequest) -> Rig:
    return Rig(*request.param)


def _unclipped(rig: Rig, u: np.ndarray) -> np.ndarray:
    return np.all(np.abs(u) < rig.p["xv_max"], axis=0)


def test_errors_against_the_aged_reference(rig: Rig) -> None:
    """The emitted errors are the docs' ``y - r(t - Tm)`` (and the squeeze's), to rounding
    of the positions' size."""
    z, r, dhat = rig.points(np.random.default_rng([SEED + 2, rig.full, rig.p["Tm"] > 0]),
                            "inside")  # fmt: skip
    _, _, e = rig(z, r, dhat)
    eps = np.finfo(float).eps
    positions = np.array([z[rig.states.index(k)] for k in ("x", "y1", "y2") if k in rig.states])
    for k, want in enumerate(rig.errors(z, r)):
        scale = np.abs(want) + np.max(np.abs(positions), axis=0) + np.abs(r[0])
        assert np.all(np.abs(e[k] - want) <= ROUNDING_ULPS * eps * scale), rig.suffixes[k]


@pytest.mark.parametrize("qbar", QBARS)
def test_error_system_along_the_independent_field(rig: Rig, qbar: float) -> None:
    """``y' = r_led - L e - Qhat - Chat phi + Qbar + Cbar phi``, ``r_led`` the velocity the
    law asks for the mass position and none for the squeeze (its set point is constant);
    both valve modes."""
    rng = np.random.default_rng([SEED, rig.full, QBARS.index(qbar)])
    z, r, dhat = rig.points(rng, "inside")
    u, _, e = rig(z, r, dhat)
    keep = _unclipped(rig, u) & rig.unguarded(z, r, dhat)
    assert keep.sum() >= N_POINTS // 4, "too few unclipped, unguarded points"
    assert (u[:, keep] > 0).any() and (u[:, keep] < 0).any(), "both valve modes"
    rates, scales = rig.rates(z, u, qbar)
    ref_rates, _ = rig.reference_rates(r)
    shapes = rig.shapes(z)
    eps = np.finfo(float).eps
    for k, s in enumerate(rig.suffixes):
        got = rates[k] - ref_rates[k]
        qhat, chat = dhat[2 * k] * 1.0, dhat[2 * k + 1] * shapes[k]
        want = -rig.p[f"L{s}"] * e[k] - qhat - chat + qbar + CBAR_PER_QBAR * qbar * shapes[k]
        scale = (scales[k] + np.abs(ref_rates[k]) + np.abs(rig.p[f"L{s}"] * e[k])
                 + np.abs(qhat) + np.abs(chat))  # fmt: skip
        err = np.abs(got - want)[keep]
        assert np.all(err <= ROUNDING_ULPS * eps * scale[keep]), (
            f"chain {s}: worst {np.max(err / (eps * scale[keep])):.0f} eps of the scale"
        )


@pytest.mark.parametrize("region", ["inside", "layer", "bound"])
@pytest.mark.parametrize("qbar", QBARS)
def test_lyapunov_along_the_independent_field(rig: Rig, qbar: float, region: str) -> None:
    """V' from the emitted law and the emitted adaptation, along the typed field, the error
    against the aged reference: the identity inside the projection, the inequality in its
    layer and on its bound."""
    rng = np.random.default_rng([SEED + 1, rig.full, QBARS.index(qbar), len(region)])
    z, r, dhat = rig.points(rng, region)
    u, dhat_dot, e = rig(z, r, dhat)
    keep = _unclipped(rig, u) & rig.unguarded(z, r, dhat)
    rates, scales = rig.rates(z, u, qbar)
    led, aged_rates = rig.reference_rates(r)
    shapes = rig.shapes(z)
    eps = np.finfo(float).eps
    v_dot, want, scale = 0.0, 0.0, 0.0
    for k, s in enumerate(rig.suffixes):
        gs, sig = (rig.p[f"gQ{s}"], rig.p[f"gC{s}"]), rig.p[f"sQ{s}"]
        e_dot = rates[k] - aged_rates[k]  # it cancels against want's: a check of y' - r_led
        truth = (qbar, CBAR_PER_QBAR * qbar)
        est = (dhat[2 * k], dhat[2 * k + 1])
        est_dot = (dhat_dot[2 * k], dhat_dot[2 * k + 1])
        adapt = [(th - tr) * th_dot / g
                 for th, tr, th_dot, g in zip(est, truth, est_dot, gs, strict=True)]  # fmt: skip
        v_dot = v_dot + e[k] * e_dot + sum(adapt)
        want = want - rig.p[f"L{s}"] * e[k] ** 2
        want = want - sum(sig * th * (th - tr) / g
                          for th, tr, g in zip(est, truth, gs, strict=True))  # fmt: skip
        want = want + e[k] * (led[k] - aged_rates[k])
        scale = scale + np.abs(e[k]) * (scales[k] + np.abs(aged_rates[k]) + np.abs(led[k]))
        scale = scale + sum(np.abs(a) for a in adapt) + rig.p[f"L{s}"] * e[k] ** 2
        scale = scale + np.abs(e[k]) * (np.abs(est[0]) + np.abs(est[1] * shapes[k]))
    slack = (ROUNDING_ULPS * eps * scale)[keep]
    if region == "inside":
        assert np.all(np.abs(v_dot - want)[keep] <= slack)
    else:  # the projection only takes away: (theta - theta_bar)(proj - raw) <= 0
        assert np.all((v_dot - want)[keep] <= slack)
        assert np.any((v_dot - want)[keep] < -slack), "the projection acted somewhere"


def test_pressure_guard_against_the_typed_rule() -> None:
    """The reduced design's command is the guard's ``u - s max(0, u - c)`` of the law without
    it (its thresholds out of reach), clipped to the stroke, at points where the guard is on,
    in its blend and off: low and rest-level pressures, creeping and moving references, both
    valve modes."""
    rig = Rig("nhm_rig_reduced_ctrl", True)
    rng = np.random.default_rng([SEED + 3])
    z, r, dhat = rig.points(rng, "inside")
    n, p = z.shape[1], rig.p
    low = rng.random(n) < 0.5  # half the points with a chamber about the guard's threshold
    for name in ("p1", "p3"):
        i = rig.states.index(name)
        z[i, low] = rng.uniform(0.5e5, 2 * p["p_guard"], low.sum())
    creep = rng.random(n) < 0.5  # half with the velocity the law asks about the creep's
    asked = rng.uniform(-2 * p["v_guard"], 2 * p["v_guard"], creep.sum())
    r[1, creep] += asked - led_velocity(r, p, False)[creep]
    # a third on the reference, estimates at zero, asking a creep forward in the band where
    # the law turns between the valve's modes, so its own command is small, of either sign:
    # both chambers below p_guard, or (one in four) the piston side in the ceiling's blend,
    # where the guard's share and a ceiling above -u_guard both matter
    still = rng.random(n) < 1 / 3
    edge = still & (rng.random(n) < 1 / 4)
    for name in ("p1", "p3"):
        z[rig.states.index(name), still] = rng.uniform(0.5e5, p["p_guard"], still.sum())
    z[rig.states.index("p1"), edge] = p["p_guard"] * rng.uniform(1 - GUARD_BLEND, 1, edge.sum())
    z[rig.states.index("p3"), edge] = rng.uniform(p["p_guard"], 2 * p["p_guard"], edge.sum())
    r[0, still] = z[rig.states.index("y1"), still]
    dhat[:, still] = 0.0
    asked = rng.uniform(0.0, p["v_guard"] / 2, still.sum())
    r[1, still] += asked - led_velocity(r, p, False)[still]
    u, _, _ = rig(z, r, dhat)
    u_law, _, _ = rig(z, r, dhat, rig.without_guard())
    c = rig.guard_ceiling(z, r)
    share = np.clip(u_law[0] / (GUARD_RAMP * p["u_guard"]), 0.0, 1.0)
    want = u_law[0] - share * np.maximum(0.0, u_law[0] - c)
    want = np.clip(want, -p["xv_max"], p["xv_max"])
    eps = np.finfo(float).eps
    scale = np.abs(u_law[0]) + np.abs(c) + p["u_guard"]
    assert np.all(np.abs(u[0] - want) <= ROUNDING_ULPS * eps * scale)
    full = (u_law[0] >= GUARD_RAMP * p["u_guard"]) & (c == -p["u_guard"])
    blend = (u_law[0] > 0) & (c > -p["u_guard"]) & (c < u_law[0])
    untouched = (u_law[0] > 0) & (c >= u_law[0])
    rod_side_below = (u_law[0] < 0) & (c < u_law[0])  # a capped command there would be c
    counts = (full.sum(), blend.sum(), untouched.sum(), rod_side_below.sum())
    assert counts[0] >= 5 and counts[1] >= 2 and counts[2] >= 5 and counts[3] >= 5, counts
    assert np.all(np.abs(u[0, full] + p["u_guard"]) <= ROUNDING_ULPS * eps * scale[full])
    assert np.all(u[0, u_law[0] <= 0] == u_law[0, u_law[0] <= 0]), (
        "the rod side's mode is the law's"
    )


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
    dead = (sc.delay_samples + 0.5) / sc.control_rate + 2 * sc.valve_damping / (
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

"""Our complete law's virtual controls along a 10-state field typed here, not the engine's.

The design model of docs/ours.md for the complete machine, in plain CasADi from eqs.
(1)-(6) as docs/model.md writes them (both cylinders, cylinder 2 mounted the other way
round, the mass between two springs and dampers): nominal ``C0i, c0i``, both valve modes,
the signed bypass roots, Coulomb friction on the desired piston velocities
``psi_i = vr +- sr/2`` with ``vr = r' - L1 (x - r)`` and ``sr = -L5 (y1 - y2 - sigma_r)``
(``sigma_r = Fpre (1/k1 + 1/k2)``). The estimates move by their documented laws
(``FhatM' = gFM e3``, ``DhatM' = gDM e4``, ``FhatS' = gFS e6``, ``DhatS' = gDS e7``,
sigma-modified, projected; the layer of the leakage estimates a tenth of their bounds).
Along that field, the reference ``r^(i)' = r^(i+1)`` and the estimates' laws, at seeded
in-domain points with the spools unclipped, CasADi AD of each emitted virtual control
(``vd``, ``zetad``, ``F_Dd``, ``sigma_dotd``, ``F_Sd``) equals its emitted derivative.

No virtual control reads a pressure (the two last steps are the piston forces, solved for
the spools), so the chamber rows enter only the last steps: those are checked at the
emitted spools against the closed loop the weights and couplings of docs/ours.md imply.
"""

from __future__ import annotations

from typing import Any

import casadi as ca
import numpy as np
import pytest

from nhm_sym import generated

LAW, VIRTUAL = "nhm_ctrl", "nhm_virtual"
SEED = 1414
N_POINTS = 400
EPS = float(np.finfo(float).eps)
ROUNDING_ULPS = 512.0
"""Relative to the rounding scale (the chain rule's term magnitudes summed), as in
test_ours_independent_field: the force rows cancel terms of 1e9 Pa/s times areas."""


def ssqrt(d: Any) -> Any:
    return ca.sign(d) * ca.sqrt(ca.fabs(d))


def chamber_rates(i: int, z: dict[str, Any], u: Any, p: dict[str, float]) -> tuple[Any, Any]:
    """``(p_pis', p_rod')`` of cylinder ``i`` (docs/model.md: flow continuity, eq. 6)."""
    s = 1.0 if i == 1 else -1.0  # cylinder 2's piston chamber shrinks as y2 grows
    pis, rod = ("p1", "p3") if i == 1 else ("p2", "p4")
    y, v = z[f"y{i}"], z[f"v{i}"]
    k = p["Cd"] * p["w"] * np.sqrt(2.0 / p["rho"])
    pos, neg = ca.fmax(u, 0), ca.fmin(u, 0)
    q_pis = k * (pos * ca.sqrt(p["ps"] - z[pis]) + neg * ca.sqrt(z[pis]))
    q_rod = k * (pos * ca.sqrt(z[rod]) + neg * ca.sqrt(p["ps"] - z[rod]))
    dp = z[pis] - z[rod]
    q_bypass = p[f"Cd{i}"] * p[f"Ad{i}"] * np.sqrt(2.0 / p["rho"]) * ssqrt(dp)
    leak = p[f"c0{i}"] * dp
    a, phi, y0 = p[f"A{i}"], p[f"phi{i}"], p[f"y0{i}"]
    v_pis, v_rod = a * (y0 + s * y), phi * a * (y0 - s * y)
    d_pis = p["beta"] / v_pis * (q_pis - q_bypass - leak - s * a * v)
    d_rod = p["beta"] / v_rod * (-q_rod + q_bypass + leak + s * phi * a * v)
    return d_pis, d_rod


def design_field(z: dict[str, Any], r: Any, u: Any, p: dict[str, float]) -> dict[str, Any]:
    """docs/ours.md's design model of the complete machine: every state's rate."""
    sigma_r = p["Fpre"] * (1 / p["k1"] + 1 / p["k2"])
    vr = r[1] - p["L1"] * (z["x"] - r[0])
    sr = -p["L5"] * (z["y1"] - z["y2"] - sigma_r)
    psi = {1: vr + sr / 2, 2: vr - sr / 2}
    f1 = p["k1"] * (z["y1"] - z["x"]) + p["d1"] * (z["v1"] - z["v"])
    f2 = p["k2"] * (z["x"] - z["y2"]) + p["d2"] * (z["v"] - z["v2"])
    fr = {i: p[f"C0{i}"] * ca.tanh(psi[i] / p["eps_f"]) + p[f"D{i}"] * z[f"v{i}"] for i in (1, 2)}
    hyd1 = p["A1"] * z["p1"] - p["phi1"] * p["A1"] * z["p3"]
    hyd2 = p["A2"] * z["p2"] - p["phi2"] * p["A2"] * z["p4"]
    dp1, dp3 = chamber_rates(1, z, u[0], p)
    dp2, dp4 = chamber_rates(2, z, u[1], p)
    return {
        "x": z["v"], "v": (f1 - f2) / p["m"],
        "y1": z["v1"], "v1": (hyd1 - fr[1] - f1) / p["m1"],
        "y2": z["v2"], "v2": (-hyd2 - fr[2] + f2) / p["m2"],
        "p3": dp3, "p4": dp4, "p1": dp1, "p2": dp2,
    }  # fmt: skip


def projected(rate: Any, theta: Any, bound: float, layer: float) -> Any:
    up = ca.fmin(1, ca.fmax(0, (bound - theta) / layer))
    down = ca.fmin(1, ca.fmax(0, (theta + bound) / layer))
    return ca.fmax(rate, 0) * up + ca.fmin(rate, 0) * down


class Loop:
    def __init__(self) -> None:
        entry = generated.entry(LAW)
        self.pv = np.array(entry["params"]["defaults"])
        p = dict(zip(entry["params"]["elements"], self.pv, strict=True))
        plant = generated.entry("nhm_plant")["params"]
        for name, value in zip(plant["elements"], plant["defaults"], strict=True):
            p.setdefault(name, value)  # the plant's own constants the law does not carry
        self.p = p
        self.states = tuple(entry["inputs"][0]["elements"])
        self.x, self.r, self.dhat = ca.SX.sym("x", 10), ca.SX.sym("r", 5), ca.SX.sym("dhat", 4)
        self.u, _, self.e = generated.load(LAW)(self.x, self.r, self.dhat, self.pv)
        self.xd = generated.load(VIRTUAL)(self.x, self.r, self.dhat, self.pv)
        self.names = tuple(generated.entry(VIRTUAL)["outputs"][0]["elements"])
        z = {n: self.x[i] for i, n in enumerate(self.states)}
        field = design_field(z, self.r, self.u, p)
        self.f = ca.vertcat(*[field[n] for n in self.states])
        e = {n: self.e[i] for i, n in enumerate(entry["outputs"][2]["elements"])}
        d = self.dhat
        self.dhat_dot = ca.vertcat(
            projected(p["gFM"] * e["e3"] - p["sF"] * d[0], d[0], p["Fmax"], p["Flay"]),
            projected(p["gDM"] * e["e4"] - p["sD"] * d[1], d[1], p["DmaxM"], p["DmaxM"] / 10),
            projected(p["gFS"] * e["e6"] - p["sF"] * d[2], d[2], p["Fmax"], p["Flay"]),
            projected(p["gDS"] * e["e7"] - p["sD"] * d[3], d[3], p["DmaxS"], p["DmaxS"] / 10),
        )  # fmt: skip
        self.r_dot = ca.vertcat(self.r[1], self.r[2], self.r[3], self.r[4], 0)

    def rate_of(self, expr: Any) -> tuple[Any, Any]:
        total, scale = 0, 0
        for var, vel in ((self.x, self.f), (self.r, self.r_dot), (self.dhat, self.dhat_dot)):
            J = ca.jacobian(expr, var)
            total = total + ca.mtimes(J, vel)
            scale = scale + ca.mtimes(ca.fabs(J), ca.fabs(vel))
        return total, scale


@pytest.fixture(scope="module")
def loop() -> Loop:
    return Loop()


def _points(loop: Loop) -> list[np.ndarray]:
    """In-domain points near the preloaded hold: the pistons the preload's offsets from
    the mass, pressures in (5, 75) bar, velocities small, estimates inside their bounds;
    kept where both spools are unclipped (the emitted derivatives are the raw law's)."""
    p = loop.p
    law = generated.load(LAW)
    rng = np.random.default_rng(SEED)
    bounds = (p["Fmax"], p["DmaxM"], p["Fmax"], p["DmaxS"])
    xs, rs, ds = [], [], []
    while len(xs) < N_POINTS:
        x = rng.uniform(-0.03, 0.03)
        z = {"x": x, "v": rng.uniform(-0.01, 0.01),
             "y1": x + p["Fpre"] / p["k1"] + rng.uniform(-1e-3, 1e-3),
             "v1": rng.uniform(-0.01, 0.01),
             "y2": x - p["Fpre"] / p["k2"] + rng.uniform(-1e-3, 1e-3),
             "v2": rng.uniform(-0.01, 0.01)}  # fmt: skip
        z |= {k: rng.uniform(5e5, 7.5e6) for k in ("p1", "p2", "p3", "p4")}
        zv = np.array([z[n] for n in loop.states])
        r = np.array([x + rng.uniform(-1e-4, 1e-4), *rng.uniform(-1e-3, 1e-3, 4)])
        d = np.array([rng.uniform(-0.8, 0.8) * b for b in bounds])
        u = np.asarray(law(zv, r, d, loop.pv)[0]).ravel()
        if np.all(np.abs(u) < 0.99 * p["xv_max"]):
            xs.append(zv)
            rs.append(r)
            ds.append(d)
    return [np.array(xs).T, np.array(rs).T, np.array(ds).T]


def test_virtual_derivatives_along_the_independent_field(loop: Loop) -> None:
    pairs = [(i, loop.names[i]) for i in range(0, len(loop.names), 2)]
    rates, scales, emitted = [], [], []
    for i, name in pairs:
        assert loop.names[i + 1] == f"{name}_dot"
        rate, scale = loop.rate_of(loop.xd[i])
        rates.append(rate)
        scales.append(scale)
        emitted.append(loop.xd[i + 1])
    outs = [ca.vertcat(*rates), ca.vertcat(*scales), ca.vertcat(*emitted), loop.u]
    f = ca.Function("f", [loop.x, loop.r, loop.dhat], outs)
    pts = _points(loop)
    ad, scale, got, u = (np.asarray(o) for o in f.map(pts[0].shape[1])(*pts))
    assert (u > 0).any() and (u < 0).any(), "both valve modes"
    bound = ROUNDING_ULPS * EPS * np.maximum(scale, np.abs(ad))
    err = np.abs(got - ad)
    k, j = np.unravel_index(np.argmax(err / bound), err.shape)
    assert np.all(err <= bound), (
        f"{pairs[k][1]}' at point {j}: emitted {got[k, j]!r}, along the typed field "
        f"{ad[k, j]!r} ({err[k, j] / (EPS * max(scale[k, j], abs(ad[k, j]))):.0f} eps)"
    )


def test_last_steps_close_as_the_weights_say(loop: Loop) -> None:
    """The two last errors at the emitted spools, along the typed field (pressure rows
    included): with couplings 1 and weights ``w_k = w_(k-1)/W_k^2`` (docs/ours.md), each
    cross term cancels only if ``e4' = -W4^2 e3 - L4 e4 - DhatM`` and
    ``e7' = -W7^2 e6 - L7 e7 - DhatS`` (the leakage estimates' regressor is 1)."""
    p = loop.p
    errors = ("e1", "e2", "e3", "e4", "e5", "e6", "e7")
    e = {n: loop.e[i] for i, n in enumerate(errors)}
    rates, wants, scales = [], [], []
    for last, prev, k, estimate in (("e4", "e3", 4, 1), ("e7", "e6", 7, 3)):
        rate, scale = loop.rate_of(e[last])
        terms = [-(p[f"W{k}"] ** 2) * e[prev], -p[f"L{k}"] * e[last], -loop.dhat[estimate]]
        rates.append(rate)
        wants.append(sum(terms))
        scales.append(scale + sum(ca.fabs(t) for t in terms))
    outs = [ca.vertcat(*rates), ca.vertcat(*wants), ca.vertcat(*scales)]
    f = ca.Function("f", [loop.x, loop.r, loop.dhat], outs)
    pts = _points(loop)
    got, want, scale = (np.asarray(o) for o in f.map(pts[0].shape[1])(*pts))
    err = np.abs(got - want)
    assert np.all(err <= ROUNDING_ULPS * EPS * np.maximum(scale, np.abs(want))), (
        f"worst {np.max(err / (EPS * np.maximum(scale, np.abs(want)))):.0f} eps"
    )

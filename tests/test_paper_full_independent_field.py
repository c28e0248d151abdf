"""The paper's complete chain along a 10-state field typed here, not the engine's.

test_independent_field does this for the reduced paper design; here the complete one
(docs/design.md, "The paper's designs as engine instances"): two chains on the 10-state
plant of eqs. (1)-(6), u1 ``x -> x' -> y1 -> y1' -> p1`` and u2 ``x -> x' -> y2 -> y2' -> p2``.
The field is typed in plain CasADi from docs/model.md as the paper's model takes it:
nominal ``C0i, c0i``, the valve's positive mode only (``Q = K x sqrt(ps - p)`` into the
piston side, ``K x sqrt(p_rod)`` out of the rod side), the signed bypass root, the piston
velocities' ``sgn`` smoothed to ``tanh(v/eps_v)``. Each chain differentiates ``x''`` without
the terms the paper declares uncertain, the mass terms in the other cylinder's states
(``Delta1 = a14 z4 + a15 z5 + a16 z6`` for u1, ``Delta4 = a13 z3 + a14 z4 + a16 z6`` for
u2). The estimates move by the smooth law ``Dhat_j' = e tanh(e/eps)/q_j`` at the step each
sits on (``Dhat1, Dhat4`` on ``e2``, ``Dhat2`` on ``e4``, ``Dhat3`` on ``e9``, ``Dhat5`` on
``e6``, ``Dhat6`` on ``e10``). At seeded in-domain points, CasADi AD of each emitted virtual
control along its chain's field equals the emitted derivative; and the error systems (31)
and (46) of docs/design.md hold, row by row, at the emitted ``u``.
"""

from __future__ import annotations

from typing import Any

import casadi as ca
import numpy as np
import pytest

from nhm_sym import generated

LAW, VIRTUAL = "nhm_paper_ctrl", "nhm_paper_virtual"
SEED = 1732
N_POINTS = 300
EPS = float(np.finfo(float).eps)
ROUNDING_ULPS = 512.0
"""Relative to the rounding scale (the chain rule's term magnitudes summed), as in
test_independent_field."""
CHAIN_OF = {"z2d": "u1", "z3d": "u1", "z4d": "u1", "z9d": "u1",
            "z5d": "u2", "z6d": "u2", "z10d": "u2"}  # fmt: skip
"""Which chain's field each emitted virtual control is differentiated along (``z2d``,
``r' - L1 e1``, reads no rate of ``x'``: either)."""


def ssqrt(d: Any) -> Any:
    return ca.sign(d) * ca.sqrt(ca.fabs(d))


def chamber_rates(i: int, z: dict[str, Any], u: Any, p: dict[str, float]) -> tuple[Any, ...]:
    """``(p_pis', p_rod')`` of cylinder ``i`` in the paper's positive valve mode, and the
    magnitudes each sums (flows of 1e-4 m^3/s cancelling: rounding's scale)."""
    s = 1.0 if i == 1 else -1.0
    pis, rod = ("p1", "p3") if i == 1 else ("p2", "p4")
    k = p["Cd"] * p["w"] * np.sqrt(2.0 / p["rho"])
    q_pis, q_rod = k * u * ca.sqrt(p["ps"] - z[pis]), k * u * ca.sqrt(z[rod])
    dp = z[pis] - z[rod]
    q_bypass = p[f"Cd{i}"] * p[f"Ad{i}"] * np.sqrt(2.0 / p["rho"]) * ssqrt(dp)
    leak = p[f"c0{i}"] * dp
    a, phi, y0 = p[f"A{i}"], p[f"phi{i}"], p[f"y0{i}"]
    y, v = z[f"y{i}"], z[f"v{i}"]
    v_pis, v_rod = a * (y0 + s * y), phi * a * (y0 - s * y)
    flows = ca.fabs(q_bypass) + ca.fabs(leak)
    return (p["beta"] / v_pis * (q_pis - q_bypass - leak - s * a * v),
            p["beta"] / v_rod * (-q_rod + q_bypass + leak + s * phi * a * v),
            p["beta"] / v_pis * (ca.fabs(q_pis) + flows + ca.fabs(a * v)),
            p["beta"] / v_rod * (ca.fabs(q_rod) + flows + ca.fabs(phi * a * v)))  # fmt: skip


def paper_field(z: dict[str, Any], u: Any, p: dict[str, float], chain: str) -> dict[str, Any]:
    """Every state's rate; ``x''`` as chain ``chain`` knows it (its Delta left out)."""
    k1, k2, d1, d2 = p["k1"], p["k2"], p["d1"], p["d2"]
    f1 = k1 * (z["y1"] - z["x"]) + d1 * (z["v1"] - z["v"])
    f2 = k2 * (z["x"] - z["y2"]) + d2 * (z["v"] - z["v2"])
    # m x'' = F1 - F2; each chain keeps the terms in x, x' and its own piston position
    own = {"u1": k1 * z["y1"], "u2": k2 * z["y2"]}[chain]
    x_dd = (own - (k1 + k2) * z["x"] - (d1 + d2) * z["v"]) / p["m"]
    fr = {i: p[f"C0{i}"] * ca.tanh(z[f"v{i}"] / p["eps_v"]) + p[f"D{i}"] * z[f"v{i}"]
          for i in (1, 2)}  # fmt: skip
    hyd1 = p["A1"] * z["p1"] - p["phi1"] * p["A1"] * z["p3"]
    hyd2 = p["A2"] * z["p2"] - p["phi2"] * p["A2"] * z["p4"]
    dp1, dp3, s1, s3 = chamber_rates(1, z, u[0], p)
    dp2, dp4, s2, s4 = chamber_rates(2, z, u[1], p)
    return {
        "x": z["v"], "v": x_dd,
        "y1": z["v1"], "v1": (hyd1 - fr[1] - f1) / p["m1"],
        "y2": z["v2"], "v2": (-hyd2 - fr[2] + f2) / p["m2"],
        "p3": dp3, "p4": dp4, "p1": dp1, "p2": dp2,
        "scale": {"p3": s3, "p4": s4, "p1": s1, "p2": s2},
    }  # fmt: skip


class Loop:
    def __init__(self) -> None:
        entry = generated.entry(LAW)
        self.pv = np.array(entry["params"]["defaults"])
        p = dict(zip(entry["params"]["elements"], self.pv, strict=True))
        plant = generated.entry("nhm_plant")["params"]
        for name, value in zip(plant["elements"], plant["defaults"], strict=True):
            p.setdefault(name, value)
        self.p = p
        self.states = tuple(entry["inputs"][0]["elements"])
        self.x, self.r, self.dhat = ca.SX.sym("x", 10), ca.SX.sym("r", 6), ca.SX.sym("dhat", 6)
        self.u, _, e = generated.load(LAW)(self.x, self.r, self.dhat, self.pv)
        self.e = {n: e[i] for i, n in enumerate(entry["outputs"][2]["elements"])}
        self.xd = generated.load(VIRTUAL)(self.x, self.r, self.dhat, self.pv)
        self.names = tuple(generated.entry(VIRTUAL)["outputs"][0]["elements"])
        z = {n: self.x[i] for i, n in enumerate(self.states)}
        self.fields = {c: paper_field(z, self.u, p, c) for c in ("u1", "u2")}
        steps = (("e2", "eps_vel"), ("e4", "eps_vel"), ("e9", "eps_p"), ("e2", "eps_vel"),
                 ("e6", "eps_vel"), ("e10", "eps_p"))  # fmt: skip
        self.dhat_dot = ca.vertcat(*[
            self.e[err] * ca.tanh(self.e[err] / p[eps]) / p[f"q{j + 1}"]
            for j, (err, eps) in enumerate(steps)
        ])  # fmt: skip
        self.r_dot = ca.vertcat(*[self.r[i] for i in range(1, 6)], 0)

    def rate_of(self, expr: Any, chain: str) -> tuple[Any, Any]:
        """``(d/dt expr, rounding scale)``; a pressure row's scale is its flows' sum."""
        field = self.fields[chain]
        f = ca.vertcat(*[field[n] for n in self.states])
        fs = ca.vertcat(*[field["scale"].get(n, ca.fabs(field[n])) for n in self.states])
        total, scale = 0, 0
        for var, vel, mag in ((self.x, f, fs), (self.r, self.r_dot, ca.fabs(self.r_dot)),
                              (self.dhat, self.dhat_dot, ca.fabs(self.dhat_dot))):  # fmt: skip
            J = ca.jacobian(expr, var)
            total = total + ca.mtimes(J, vel)
            scale = scale + ca.mtimes(ca.fabs(J), mag)
        return total, scale


@pytest.fixture(scope="module")
def loop() -> Loop:
    return Loop()


@pytest.fixture(scope="module")
def points(loop: Loop) -> list[np.ndarray]:
    """In the domain: pistons within +-50 mm, velocities +-0.1 m/s, pressures in (5, 75)
    bar, the reference within 20 mm and moderate derivatives, estimates >= 0."""
    rng = np.random.default_rng(SEED)
    n = N_POINTS
    span = {"x": 0.05, "y1": 0.05, "y2": 0.05, "v": 0.1, "v1": 0.1, "v2": 0.1}
    z = np.array([rng.uniform(5e5, 7.5e6, n) if s.startswith("p")
                  else rng.uniform(-span[s], span[s], n) for s in loop.states])  # fmt: skip
    r = np.vstack([rng.uniform(-0.02, 0.02, n)] + [rng.uniform(-0.1, 0.1, n) for _ in range(5)])
    d = rng.uniform(0.0, 10.0, (6, n))
    return [z, r, d]


def _check(what: str, got: np.ndarray, want: np.ndarray, scale: np.ndarray) -> None:
    bound = ROUNDING_ULPS * EPS * np.maximum(scale, np.abs(want))
    err = np.abs(got - want)
    assert np.all(np.isfinite(got)) and np.all(np.isfinite(want)), what
    k, i = np.unravel_index(np.argmax(err / bound), err.shape)
    assert np.all(err <= bound), (
        f"{what}: row {k} at point {i}: {got[k, i]!r} vs {want[k, i]!r}, "
        f"{err[k, i] / (EPS * max(scale[k, i], abs(want[k, i]))):.0f} eps of the scale"
    )


def test_virtual_derivatives_along_the_independent_fields(loop: Loop, points) -> None:
    rates, scales, emitted, order = [], [], [], []
    for i in range(0, len(loop.names), 2):
        name = loop.names[i]
        assert loop.names[i + 1] == f"{name}_dot"
        rate, scale = loop.rate_of(loop.xd[i], CHAIN_OF[name])
        rates.append(rate)
        scales.append(scale)
        emitted.append(loop.xd[i + 1])
        order.append(name)
    assert set(order) == set(CHAIN_OF)
    outs = [ca.vertcat(*rates), ca.vertcat(*scales), ca.vertcat(*emitted)]
    f = ca.Function("f", [loop.x, loop.r, loop.dhat], outs)
    ad, scale, got = (np.asarray(o) for o in f.map(points[0].shape[1])(*points))
    _check("virtual derivatives", got, ad, scale)


def test_error_systems_31_and_46_at_the_emitted_law(loop: Loop, points) -> None:
    """Every row of (31) and (46) as docs/design.md writes them, at the emitted ``u``, each
    chain along its own field, with the Table III couplings docs/model.md defines:
    ``a13 = k1/m``, ``a15 = k2/m`` (of ``z3``, ``z5`` in ``z2'``), ``a25 = A1/m1`` and
    ``a35 = -A2/m2`` (of ``z9`` in ``z4'`` and ``z10`` in ``z6'``: cylinder 2's piston
    force, ``-(A2 p2 - phi2 A2 p4)``, pushes the other way)."""
    p, e, d = loop.p, loop.e, loop.dhat

    def s(err: str, eps: str) -> Any:
        return ca.tanh(e[err] / p[eps])

    a13, a15 = p["k1"] / p["m"], p["k2"] / p["m"]
    a25, a35 = p["A1"] / p["m1"], -p["A2"] / p["m2"]
    rows = {
        ("e1", "u1"): (-p["L1"] * e["e1"], e["e2"]),
        ("e2", "u1"): (-e["e1"], -p["L2"] * e["e2"], a13 * e["e3"], -d[0] * s("e2", "eps_vel")),
        ("e3", "u1"): (-a13 * e["e2"], -p["L3"] * e["e3"], e["e4"]),
        ("e4", "u1"): (-e["e3"], -p["L4"] * e["e4"], a25 * e["e9"], -d[1] * s("e4", "eps_vel")),
        ("e9", "u1"): (-a25 * e["e4"], -p["L5"] * e["e9"], -d[2] * s("e9", "eps_p")),
        ("e2", "u2"): (-e["e1"], -p["L6"] * e["e2"], a15 * e["e5"], -d[3] * s("e2", "eps_vel")),
        ("e5", "u2"): (-a15 * e["e2"], -p["L7"] * e["e5"], e["e6"]),
        ("e6", "u2"): (-e["e5"], -p["L8"] * e["e6"], a35 * e["e10"], -d[4] * s("e6", "eps_vel")),
        ("e10", "u2"): (-a35 * e["e6"], -p["L9"] * e["e10"], -d[5] * s("e10", "eps_p")),
    }
    rates, wants, scales = [], [], []
    for (err, chain), terms in rows.items():
        rate, scale = loop.rate_of(e[err], chain)
        rates.append(rate)
        wants.append(sum(terms))
        scales.append(scale + sum(ca.fabs(t) for t in terms))
    outs = [ca.vertcat(*rates), ca.vertcat(*wants), ca.vertcat(*scales)]
    f = ca.Function("f", [loop.x, loop.r, loop.dhat], outs)
    got, want, sc = (np.asarray(o) for o in f.map(points[0].shape[1])(*points))
    _check("error systems (31), (46)", got, want, sc)

"""Our reduced law along a field typed here from the model's equations, not the engine's.

test_ours differentiates along the engine's design field. Here the design model of
docs/ours.md ("The design model") is written in plain CasADi from eqs. (1)-(6) as
docs/model.md states them: the reduced plant (mass fixed), nominal ``C01``, ``c01``, both
valve modes, the signed bypass root, and Coulomb friction on the *desired* velocity,
``C01 tanh(psi/eps_f)`` with ``psi = r' - L1 (y1 - r)``. The estimates move by their
documented laws (``Fhat1' = gF1 e2``, ``Dhat1' = gD1 e3``, sigma-modified, projected), and a
true leakage bias ``Dbar`` (Pa/s, in the piston chamber) is added to the field (see
:data:`BIASES` for why a friction deviation is not). At seeded points near the loop, the
spool unclipped:

- CasADi AD of the emitted ``v1d``, ``p1d`` equals the emitted ``v1d_dot``, ``p1d_dot``
  (no bias: the design model itself);
- AD of the emitted errors at the emitted ``u`` obeys the error system docs/ours.md writes,
  ``e1' = -L1 e1 + e2``, ``e2' = -W2^2 e1 - L2 e2 + b e3 - Fhat1/m1``,
  ``e3' = -(W3^2/b) e2 - L3 e3 + Dbar - Dhat1``, ``b = A1/m1``;
- ``V = e1^2/2 + w2 e2^2/2 + w3 e3^2/2 + qF Fhat1^2/2 + qD (Dhat1 - Dbar)^2/2``, weights
  ``w = (1, 1/W2^2, b^2/(W2^2 W3^2))`` and ``q`` of the gradient law (``qF = w2/(m1 gF1)``,
  ``qD = w3/gD1``), has ``V' = -L1 e1^2 - w2 L2 e2^2 - w3 L3 e3^2 - qF sF1 Fhat1^2
  - qD sD1 Dhat1 (Dhat1 - Dbar)`` with the estimates inside their projections, and no more
  than that in the layers.
"""

from __future__ import annotations

from typing import Any

import casadi as ca
import numpy as np
import pytest

from nhm_sym import generated

LAW, VIRTUAL = "nhm_reduced_ctrl", "nhm_reduced_virtual"
SEED = 2718
N_CANDIDATES = 4000
"""Candidate points; those with the spool unclipped and the pressures in range are kept."""
MIN_POINTS = 100
EPS = float(np.finfo(float).eps)
ROUNDING_ULPS = 512.0
"""Relative to the rounding scale, the sum of the chain rule's (and the rows') term
magnitudes: both sides are exact up to rounding a few operations deep; the pressure rows
cancel terms of 1e9 Pa/s. A wrong term is off by orders of magnitude more."""
BIASES = ((0.0, 0.0), (0.0, 2e8), (0.0, -5e8))
"""(Fbar N, Dbar Pa/s): none, and leakage biases inside the projection's inner bound
(``Dmax1 - Dlay1 = 9e8 Pa/s``). A friction deviation ``Fbar`` is not among them: it moves
``v1'``, which the pressure step's virtual control ``p1d`` differentiates along the design
model, so it enters ``e3'`` through ``dp1d/dv1`` too and the identity holds only on the
model (``Fbar = 0``); the leakage bias enters the last row alone."""


def design_field(x: Any, r: Any, u: Any, p: dict[str, float], bias: tuple[float, float]) -> Any:
    """docs/ours.md's design model of the reduced plant, plus the true deviations ``bias``."""
    y1, v1, p3, p1 = (x[i] for i in range(4))
    k = p["Cd"] * p["w"] * np.sqrt(2.0 / p["rho"])  # eq. (2), both modes (docs/model.md)
    pos, neg = ca.fmax(u, 0), ca.fmin(u, 0)
    q_piston = k * (pos * ca.sqrt(p["ps"] - p1) + neg * ca.sqrt(p1))  # into the piston side
    q_rod = k * (pos * ca.sqrt(p3) + neg * ca.sqrt(p["ps"] - p3))  # out of the rod side
    dp = p1 - p3
    q_bypass = p["Cd1"] * p["Ad1"] * np.sqrt(2.0 / p["rho"]) * ca.sign(dp) * ca.sqrt(ca.fabs(dp))
    leak = p["c01"] * dp
    a, phi = p["A1"], p["phi1"]
    v_piston, v_rod = a * (p["y01"] + y1), phi * a * (p["y01"] - y1)  # eq. (6)
    psi = r[1] - p["L1"] * (y1 - r[0])  # the desired velocity (docs/ours.md)
    friction = p["C01"] * ca.tanh(psi / p["eps_f"]) + p["D1"] * v1 - bias[0]
    spring = p["k1"] * y1 + p["d1"] * v1  # eq. (5), the mass fixed: x = x' = 0
    dv1 = (a * p1 - phi * a * p3 - friction - spring) / p["m1"]
    dp1 = p["beta"] / v_piston * (q_piston - q_bypass - leak - a * v1) + bias[1]
    dp3 = p["beta"] / v_rod * (-q_rod + q_bypass + leak + phi * a * v1)
    return ca.vertcat(v1, dv1, dp3, dp1)


def projected(rate: Any, theta: Any, bound: float, layer: float) -> Any:
    """The documented projection: the outward part scaled to zero across the layer."""
    up = ca.fmin(1, ca.fmax(0, (bound - theta) / layer))
    down = ca.fmin(1, ca.fmax(0, (theta + bound) / layer))
    return ca.fmax(rate, 0) * up + ca.fmin(rate, 0) * down


class Loop:
    """The emitted law along the typed field; the estimates move by the documented laws,
    or with ``emitted=True`` by the law's own ``dhat_dot`` output (the design's own)."""

    def __init__(self, bias: tuple[float, float], emitted: bool = False) -> None:
        entry = generated.entry(LAW)
        self.pv = np.array(entry["params"]["defaults"])
        self.p = p = dict(zip(entry["params"]["elements"], self.pv, strict=True))
        # the plant's parameters the law does not carry: Table II, as the manifest has them
        plant = generated.entry("nhm_reduced_plant")["params"]
        for name, value in zip(plant["elements"], plant["defaults"], strict=True):
            p.setdefault(name, value)
        self.x, self.r, self.dhat = ca.SX.sym("x", 4), ca.SX.sym("r", 4), ca.SX.sym("dhat", 2)
        u, rate, e = generated.load(LAW)(self.x, self.r, self.dhat, self.pv)
        self.u, self.rate, self.e = u, rate, e
        self.xd = generated.load(VIRTUAL)(self.x, self.r, self.dhat, self.pv)
        self.f = design_field(self.x, self.r, u, p, bias)
        fhat, dhat = self.dhat[0], self.dhat[1]
        self.dhat_dot = rate if emitted else ca.vertcat(
            projected(p["gF1"] * e[1] - p["sF1"] * fhat, fhat, p["Fmax1"], p["Flay1"]),
            projected(p["gD1"] * e[2] - p["sD1"] * dhat, dhat, p["Dmax1"], p["Dlay1"]),
        )  # fmt: skip
        self.r_dot = ca.vertcat(self.r[1], self.r[2], self.r[3], 0)  # r''' never read: checked

    def rate_of(self, expr: Any) -> tuple[Any, Any]:
        """``(d/dt expr, rounding scale)`` along the field, the reference and the estimates."""
        total, scale = 0, 0
        for var, vel in ((self.x, self.f), (self.r, self.r_dot), (self.dhat, self.dhat_dot)):
            J = ca.jacobian(expr, var)
            total = total + ca.mtimes(J, vel)
            scale = scale + ca.mtimes(ca.fabs(J), ca.fabs(vel))
        return total, scale

    def function(self, outs: list[Any]) -> ca.Function:
        return ca.Function("f", [self.x, self.r, self.dhat], outs)


def _points(region: str) -> list[np.ndarray]:
    """Near the loop: each state a small step off its desired value (read from the emitted
    virtual controls in order), the spool unclipped, the pressures inside (5, 75) bar."""
    loop = Loop((0.0, 0.0))
    p = loop.p
    virtual = generated.load(VIRTUAL)
    law = generated.load(LAW)
    rng = np.random.default_rng([SEED, len(region)])
    xs, rs, ds = [], [], []
    for _ in range(N_CANDIDATES):
        r = np.array([rng.uniform(-0.02, 0.02), rng.uniform(-0.05, 0.05),
                      rng.uniform(-1.0, 1.0), rng.uniform(-50.0, 50.0)])  # fmt: skip
        d = []
        for bound, layer in ((p["Fmax1"], p["Flay1"]), (p["Dmax1"], p["Dlay1"])):
            lo, hi = (0.0, bound - layer) if region == "inside" else (bound - layer, bound)
            d.append(rng.choice([-1.0, 1.0]) * rng.uniform(lo, hi))
        x = np.array([r[0] + rng.uniform(-1e-4, 1e-4), 0.0, rng.uniform(5e5, 7.5e6), 0.0])
        x[1] = float(virtual(x, r, d, loop.pv)[0]) + rng.uniform(-2e-3, 2e-3)
        x[3] = float(virtual(x, r, d, loop.pv)[2]) + rng.uniform(-2e4, 2e4)
        if not 5e5 < x[3] < 7.5e6:
            continue
        if abs(float(law(x, r, d, loop.pv)[0])) >= 0.99 * p["xv_max"]:
            continue
        xs.append(x)
        rs.append(r)
        ds.append(d)
    assert len(xs) >= MIN_POINTS, f"{len(xs)} usable points"
    return [np.array(xs).T, np.array(rs).T, np.array(ds).T]


@pytest.fixture(scope="module")
def inside() -> list[np.ndarray]:
    return _points("inside")


@pytest.fixture(scope="module")
def layer() -> list[np.ndarray]:
    return _points("layer")


def _eval(f: ca.Function, pts: list[np.ndarray]) -> list[np.ndarray]:
    return [np.asarray(o) for o in f.map(pts[0].shape[1])(*pts)]


def _assert_close(what: str, got: np.ndarray, want: np.ndarray, scale: np.ndarray) -> None:
    bound = ROUNDING_ULPS * EPS * np.maximum(scale, np.abs(want))
    err = np.abs(got - want)
    assert np.all(np.isfinite(got)) and np.all(np.isfinite(want)), what
    k, i = np.unravel_index(np.argmax(err / bound), err.shape)
    assert np.all(err <= bound), (
        f"{what}: row {k} at point {i}: {got[k, i]!r} vs {want[k, i]!r}, "
        f"{err[k, i] / (EPS * max(scale[k, i], abs(want[k, i]))):.0f} eps of the scale"
    )


def test_the_virtual_controls_never_read_the_last_reference_derivative() -> None:
    """The reference's third derivative enters only ``p1d'``: the field never needs its
    fourth (set to 0 in ``r_dot``)."""
    loop = Loop((0.0, 0.0))
    for expr in (loop.xd[0], loop.xd[2], loop.e):
        assert not ca.depends_on(expr, loop.r[3])


def test_virtual_derivatives_along_the_independent_field(inside: list[np.ndarray]) -> None:
    loop = Loop((0.0, 0.0))
    (v1d_dot, s1), (p1d_dot, s2) = loop.rate_of(loop.xd[0]), loop.rate_of(loop.xd[2])
    f = loop.function([ca.vertcat(v1d_dot, p1d_dot), ca.vertcat(s1, s2),
                       ca.vertcat(loop.xd[1], loop.xd[3]), loop.u])  # fmt: skip
    ad, scale, emitted, u = _eval(f, inside)
    assert (u > 0).any() and (u < 0).any(), "both valve modes"
    _assert_close("virtual derivatives", emitted, ad, scale)


def _error_rows(loop: Loop, bias: tuple[float, float]) -> list[tuple[Any, ...]]:
    p = loop.p
    e1, e2, e3 = loop.e[0], loop.e[1], loop.e[2]
    b = p["A1"] / p["m1"]
    fhat, dhat = loop.dhat[0], loop.dhat[1]
    return [
        (-p["L1"] * e1, e2),
        (-(p["W2"] ** 2) * e1, -p["L2"] * e2, b * e3, (bias[0] - fhat) / p["m1"]),
        (-(p["W3"] ** 2) / b * e2, -p["L3"] * e3, bias[1] - dhat),
    ]


@pytest.mark.parametrize("bias", BIASES)
def test_error_system_along_the_independent_field(
    inside: list[np.ndarray], bias: tuple[float, float]
) -> None:
    loop = Loop(bias)
    rows = _error_rows(loop, bias)
    want = ca.vertcat(*[sum(r) for r in rows])
    want_scale = ca.vertcat(*[sum(ca.fabs(t) for t in r) for r in rows])
    e_dot, scale = loop.rate_of(loop.e)
    got, sc, expected = _eval(loop.function([e_dot, scale + want_scale, want]), inside)
    _assert_close(f"error system with bias {bias}", got, expected, sc)


def _lyapunov(loop: Loop, bias: tuple[float, float]) -> tuple[Any, Any, Any]:
    p = loop.p
    b = p["A1"] / p["m1"]
    w = (1.0, 1 / p["W2"] ** 2, b**2 / (p["W2"] ** 2 * p["W3"] ** 2))
    q = (w[1] / (p["m1"] * p["gF1"]), w[2] / p["gD1"])
    sig = (p["sF1"], p["sD1"])
    e = [loop.e[k] for k in range(3)]
    th = [loop.dhat[j] - bias[j] for j in range(2)]
    V = sum(w[k] * e[k] ** 2 / 2 for k in range(3)) + sum(q[j] * th[j] ** 2 / 2 for j in range(2))
    V_dot, scale = loop.rate_of(V)
    terms = [-p[f"L{k + 1}"] * w[k] * e[k] ** 2 for k in range(3)]
    terms += [-q[j] * sig[j] * loop.dhat[j] * th[j] for j in range(2)]
    return V_dot, scale + sum(ca.fabs(t) for t in terms), sum(terms)


@pytest.mark.parametrize("bias", BIASES)
def test_lyapunov_identity_from_the_designs_own_adaptation(
    inside: list[np.ndarray], bias: tuple[float, float]
) -> None:
    """The estimates at the law's own ``dhat_dot`` (test_documented_laws holds it to the
    documented laws): ``V'`` as the module says, inside the projections."""
    loop = Loop(bias, emitted=True)
    got, sc, want = _eval(loop.function(list(_lyapunov(loop, bias))), inside)
    _assert_close(f"V' with bias {bias}", got, want, sc)


@pytest.mark.parametrize("bias", BIASES)
def test_projection_layer_only_lowers_v_dot(
    layer: list[np.ndarray], bias: tuple[float, float]
) -> None:
    """In the layers the projection takes away: ``(theta - bar)(proj - raw) <= 0`` for a
    true value inside the inner bounds, so ``V'`` stays at or below the identity's value."""
    loop = Loop(bias, emitted=True)
    got, sc, want = _eval(loop.function(list(_lyapunov(loop, bias))), layer)
    slack = ROUNDING_ULPS * EPS * sc
    assert np.all(got - want <= slack)
    assert np.any(got - want < -slack), "the projection acted"

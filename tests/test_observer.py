"""The emitted velocity observers: error dynamics, the discrete update, convergence.

The error dynamics are read off the emitted CasADi function by AD (not restated from
the derivation). The update is compared sample by sample with a numpy implementation
whose mechanics are typed here from the physics (masses, springs, dampers, piston
areas), not taken from the plant's sympy rows.
"""

from __future__ import annotations

import math

import casadi as ca
import numpy as np
import pytest
import scipy.linalg

from nhm_sym import checked, generated, sim
from nhm_sym.catalog import function_spec
from nhm_sym.errors import DomainError, ParameterError
from nhm_sym.experiments.runs import STEP
from nhm_sym.observer import (
    DEFAULT_BANDWIDTH,
    DEFAULT_DAMPING,
    DEFAULT_RATE,
    RK4_LIMIT,
    error_poles,
)
from nhm_sym.params import Parameters
from nhm_sym.sim.sampled.velocity import ModelObserver, default_bandwidth
from nhm_sym.testing.sampling import random_inputs

OBSERVERS = ("nhm_reduced_observer", "nhm_observer")
BODIES = {"nhm_reduced_observer": 1, "nhm_observer": 3}

POLE_TOL = 1e-6
"""Relative error of the error poles read from the emitted function: the eigenvalues of a
matrix differentiated by AD, a triple (per body) pole pair in the full observer, which
eigenvalue solvers resolve to about the cube root of the rounding (1e-16)^(1/3)."""
UPDATE_REL_TOL = 1e-11
"""Emitted update vs the numpy one, relative to the state's scale: the same RK4 of the same
linear map in two operation orders; the gains (w^3 m ~ 1e8) against states of 1e-3 make
the rounding scale the gain's, not the state's."""
ZOH_REL_TOL = 5e-4
"""RK4 vs the exact update of the error ``expm(A_e dt)``, scaled states: the truncation
``(w dt)^5 / 120`` (2.5e-5 at the default bandwidth and 1 ms) times the non-normality of
``A_e``, whose gains reach ``w^3 m`` (a factor of about 10 in the scaled entries)."""
SETTLE_TIME = 0.1
"""s after which an observer started wrong must have converged: over 20 time constants of
its slowest error mode at the default bandwidth."""
VELOCITY_TOL = 3e-3
"""m/s: the converged velocity error on a run of the LuGre plant, from the friction the
model leaves to its disturbance state, which tracks it at its bandwidth: the stiction
and bristle force change fastest where a piston reverses. A few percent of the step's
peak velocity (a 10 mm step through the filter reaches about 45 mm/s)."""
EXACT_VELOCITY_TOL = 2e-4
"""m/s: the same with the plant's friction exactly the model's (viscous, no Coulomb): only
the linear interpolation of the inputs over a sample remains, a tenth of the above."""

STATE_SCALE = np.array([1e-3, 0.1, 100.0])
"""m, m/s, N: the scale of an observer's position, velocity and force, which the update
matrices are compared in (its raw entries span 1e-21 to 1e5 between units)."""

HOLD_POSITION_TOL = 1e-15
"""m: positions at the hold after one update: a few ulp of the piston positions (0.1 m)."""
HOLD_RATE_TOL = 1e-9
"""m/s and N: velocities and disturbance forces after one update from the hold, where the
piston and spring forces (1e3 N, from pressures of 1e6 Pa) cancel: their rounding,
times the gains over a sample."""


def _p(name: str) -> np.ndarray:
    return np.array(generated.entry(name)["params"]["defaults"], dtype=float)


def _update_matrix(name: str, point: list[np.ndarray]) -> tuple[ca.Function, np.ndarray]:
    """``d xhat_next / d xhat`` as a function of ``dt``, from the emitted function by AD."""
    f = generated.load(name)
    n = f.size1_in(0)
    xs, dt = ca.MX.sym("xhat", n), ca.MX.sym("dt")
    out = f(xs, *point[1:5], dt, point[6])
    J = ca.jacobian(out, xs)
    A = ca.jacobian(ca.vec(J), dt)  # d/d dt of the update's Jacobian at dt = 0
    fn = ca.Function("J", [xs, dt], [J, A])
    x0 = point[0]
    return fn, np.asarray(fn(x0, 0.0)[1]).reshape(n, n, order="F")


@pytest.mark.parametrize("name", OBSERVERS)
def test_error_poles_from_the_emitted_update(name: str) -> None:
    """``d/d dt`` of the update's Jacobian at 0 is ``A_e``: its poles are the designed ones."""
    point = random_inputs(function_spec(name), np.random.default_rng(11))
    _, Ae = _update_matrix(name, point)
    p = dict(zip(generated.entry(name)["params"]["elements"], point[6], strict=True))
    want = sorted(error_poles(1 / p["t_obs"], p["zeta_obs"]) * BODIES[name], key=_order)
    got = sorted(np.linalg.eigvals(Ae), key=_order)
    scale = 1 / p["t_obs"]
    for g, w in zip(got, want, strict=True):
        assert abs(g - w) <= POLE_TOL * scale, f"{name}: pole {g} vs designed {w}"


def _order(z: complex) -> tuple[float, float]:
    return (round(z.real, 3), round(z.imag, 3))


@pytest.mark.parametrize("name", OBSERVERS)
def test_update_is_affine_rk4_of_the_error_dynamics(name: str) -> None:
    """The update's Jacobian is the same at any point (the error obeys a linear recursion,
    whatever the measurements), equals RK4's polynomial of ``A_e dt`` and is within the
    truncation of the exact update of the error ``expm(A_e dt)``."""
    rng = np.random.default_rng(12)
    spec = function_spec(name)
    a, b = random_inputs(spec, rng), random_inputs(spec, rng)
    fn, Ae = _update_matrix(name, a)
    n = Ae.shape[0]
    dt = 1.0 / DEFAULT_RATE
    Ja = np.asarray(fn(a[0], dt)[0])
    fb, _ = _update_matrix(name, b)
    Jb = np.asarray(fb(b[0], dt)[0])
    S = np.diag(np.repeat(STATE_SCALE, BODIES[name]))  # compared in scaled states
    Si = np.linalg.inv(S)

    def scaled(J: np.ndarray) -> np.ndarray:
        return np.asarray(Si @ J @ S)

    assert np.abs(scaled(Ja - Jb)).max() <= UPDATE_REL_TOL * np.abs(scaled(Ja)).max()
    Z = Ae * dt
    rk4 = np.eye(n) + Z + Z @ Z / 2 + Z @ Z @ Z / 6 + Z @ Z @ Z @ Z / 24
    assert np.abs(scaled(Ja - rk4)).max() <= UPDATE_REL_TOL * np.abs(scaled(rk4)).max()
    exact = scipy.linalg.expm(Z)
    assert np.abs(scaled(Ja - exact)).max() <= ZOH_REL_TOL * np.abs(scaled(exact)).max()
    assert max(abs(np.linalg.eigvals(Ja))) < 1


def _rk4_gain(z: complex) -> float:
    return abs(1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24)


def test_rk4_limit_inside_the_stability_region() -> None:
    """``|R(lambda dt)| < 1`` for ``|lambda dt| < RK4_LIMIT`` on every direction of damping
    in (0, 1]; and the region does end (the bound is not vacuous) below 3."""
    worst = math.inf
    for theta in np.linspace(math.pi / 2 + 1e-3, math.pi, 400):
        lo, hi = 0.1, 4.0  # |R| < 1 at lo, > 1 at hi
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if _rk4_gain(mid * np.exp(1j * theta)) < 1 else (lo, mid)
        worst = min(worst, lo)
    assert RK4_LIMIT < worst < 3.0


@pytest.mark.parametrize("name", OBSERVERS)
def test_dt_beyond_the_rk4_bound_is_refused(name: str) -> None:
    point = random_inputs(function_spec(name), np.random.default_rng(13))
    w = 1 / dict(zip(generated.entry(name)["params"]["elements"], point[6], strict=True))["t_obs"]
    point[5] = np.array([1.01 * RK4_LIMIT / w])
    with pytest.raises(DomainError, match=r"dt\[0\] \(dt\)"):
        checked.evaluate(name, *point)
    point[5] = np.array([0.5 / w])
    p = point[6].copy()
    p[list(generated.entry(name)["params"]["elements"]).index("zeta_obs")] = 1.5
    with pytest.raises(ParameterError, match="zeta_obs"):
        checked.evaluate(name, *point[:6], p)


def test_emitted_default_is_the_run_side_rule() -> None:
    """The emitted ``t_obs`` default is :func:`default_bandwidth` at the rig's rate."""
    for name in OBSERVERS:
        p = dict(zip(generated.entry(name)["params"]["elements"], _p(name), strict=True))
        assert default_bandwidth(DEFAULT_RATE) == DEFAULT_BANDWIDTH
        assert p["t_obs"] == pytest.approx(1 / (2 * math.pi * DEFAULT_BANDWIDTH), rel=1e-15)
        assert p["zeta_obs"] == DEFAULT_DAMPING


# ---------------------------------------------------------------- independent numpy observer


def _mechanics(name: str, q: Parameters) -> tuple[np.ndarray, np.ndarray, np.ndarray, object]:
    """``M``, ``D``, ``K`` and the pressure force ``B(p)`` typed from the physics."""
    if name == "nhm_reduced_observer":
        M = np.array([[q.m1]])
        D = np.array([[q.D1 + q.d1]])
        K = np.array([[q.k1]])

        def force(pr: np.ndarray) -> np.ndarray:  # pr = [p3, p1]: rod and piston side
            return np.array([q.A1 * pr[1] - q.phi1 * q.A1 * pr[0]])

        return M, D, K, force
    M = np.diag([q.m, q.m1, q.m2])  # bodies x, y1, y2; springs y1-x and x-y2
    D = np.array([[q.d1 + q.d2, -q.d1, -q.d2],
                  [-q.d1, q.d1 + q.D1, 0.0],
                  [-q.d2, 0.0, q.d2 + q.D2]])  # fmt: skip
    K = np.array([[q.k1 + q.k2, -q.k1, -q.k2], [-q.k1, q.k1, 0.0], [-q.k2, 0.0, q.k2]])

    def force_full(pr: np.ndarray) -> np.ndarray:  # pr = [p3, p4, p1, p2]; cylinder 2 reversed
        return np.array([0.0, q.A1 * pr[2] - q.phi1 * q.A1 * pr[0],
                         -(q.A2 * pr[3] - q.phi2 * q.A2 * pr[1])])  # fmt: skip

    return M, D, K, force_full


class NumpyObserver:
    """The observer of :mod:`nhm_sym.observer` from matrices: gains placed by matching
    ``det(sI - A_e)`` to ``((s + w)(s^2 + 2 zeta w s + w^2))^n``, RK4 per sample."""

    def __init__(self, name: str, w: float, zeta: float, q: Parameters) -> None:
        M, D, K, self.force = _mechanics(name, q)
        n = M.shape[0]
        Mi = np.linalg.inv(M)
        a2, a1, a0 = (1 + 2 * zeta) * w, (1 + 2 * zeta) * w**2, w**3
        L1 = a2 * np.eye(n) - Mi @ D
        L2 = a1 * np.eye(n) - Mi @ D @ L1 - Mi @ K
        L3 = a0 * M
        Z, E = np.zeros((n, n)), np.eye(n)
        self.A = np.block([[-L1, E, Z], [-Mi @ K - L2, -Mi @ D, Mi], [-L3, Z, Z]])
        self.L = np.vstack([L1, L2, L3])
        self.Bf = np.vstack([Z, Mi, Z])
        self.n = n

    def step(self, x: np.ndarray, y0: np.ndarray, pr0: np.ndarray, y1: np.ndarray,
             pr1: np.ndarray, dt: float) -> np.ndarray:  # fmt: skip
        """From ``x`` at the previous sample to this one, inputs linear in between."""

        def f(s: np.ndarray, y: np.ndarray, pr: np.ndarray) -> np.ndarray:
            return self.A @ s + self.L @ y + self.Bf @ self.force(pr)

        ym, prm = (y0 + y1) / 2, (pr0 + pr1) / 2
        k1 = f(x, y0, pr0)
        k2 = f(x + dt / 2 * k1, ym, prm)
        k3 = f(x + dt / 2 * k2, ym, prm)
        k4 = f(x + dt * k3, y1, pr1)
        return x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


@pytest.mark.parametrize("name", OBSERVERS)
def test_numpy_gains_place_the_designed_polynomial(name: str) -> None:
    """The reference's own gains give the designed characteristic polynomial (so the
    sample-by-sample agreement below checks the emitted gains, not a shared mistake)."""
    w, zeta = 2 * math.pi * 50.0, 0.7
    ref = NumpyObserver(name, w, zeta, Parameters())
    got = np.poly(np.linalg.eigvals(ref.A))
    want = np.poly(list(error_poles(w, zeta)) * ref.n)
    assert np.allclose(got.real, want.real, rtol=1e-6)


@pytest.mark.parametrize("name", OBSERVERS)
def test_update_sample_by_sample_against_numpy(name: str) -> None:
    """Emitted update == numpy's, every sample of a seeded run of in-domain measurements."""
    rng = np.random.default_rng(14)
    spec = function_spec(name)
    p = _p(name)
    pd = dict(zip(generated.entry(name)["params"]["elements"], p, strict=True))
    ref = NumpyObserver(name, 1 / pd["t_obs"], pd["zeta_obs"], Parameters())
    f = generated.load(name)
    first = random_inputs(spec, rng)
    x, y0, pr0 = first[0], first[3], first[4]
    for _ in range(300):
        _, _, _, y, pr, dt, _ = random_inputs(spec, rng)
        want = ref.step(x, y0, pr0, y, pr, float(dt[0]))
        got = np.asarray(f(x, y0, pr0, y, pr, dt, p), dtype=float).ravel()
        y0, pr0 = y, pr
        scale = np.abs(want).max() + np.abs(x).max()
        assert np.abs(got - want).max() <= UPDATE_REL_TOL * scale
        x = want


@pytest.mark.parametrize("name,plant", [("nhm_reduced_observer", "nhm_reduced_plant"),
                                        ("nhm_observer", "nhm_plant")])  # fmt: skip
def test_hold_is_a_fixed_point(name: str, plant: str) -> None:
    """At the plant's hold (at rest, forces balanced), the observer started on it stays."""
    hold = generated.manifest()["initial_states"][plant]["hold_state"]
    states = generated.entry(plant)["inputs"][0]["elements"]
    x = dict(zip(states, hold, strict=True))
    e = generated.entry(name)
    y = np.array([x[n] for n in e["inputs"][3]["elements"]])
    pr = np.array([x[n] for n in e["inputs"][4]["elements"]])
    xh = np.concatenate([y, np.zeros(2 * y.size)])
    nxt = np.asarray(generated.load(name)(xh, y, pr, y, pr, 1e-3, _p(name))).ravel()
    assert np.abs(nxt[: y.size] - y).max() <= HOLD_POSITION_TOL
    assert np.abs(nxt[y.size :]).max() <= HOLD_RATE_TOL


# ---------------------------------------------------------------- convergence on a run


def _run(plant: str, design: str, coulomb: bool) -> sim.SimulationResult:
    """1 s of the step; ``coulomb`` False: a plant without Coulomb friction (the model's)."""
    sc = sim.Scenario(t_end=1.0, spool_limit=Parameters().xv_max, progress=False)
    if coulomb:
        return sim.simulate(plant, design, STEP, sc, friction=0.2, leakage=0.1)
    return sim.simulate(plant, design, STEP, sc, params=Parameters(C1=0.0, C2=0.0), leakage=0.1)


@pytest.mark.parametrize(
    "plant,design,coulomb,tol",
    [("reduced_lugre", "ours_reduced", True, VELOCITY_TOL),
     ("reduced", "ours_reduced", False, EXACT_VELOCITY_TOL),
     ("full_lugre", "ours", True, VELOCITY_TOL)],
)  # fmt: skip
def test_converges_on_a_plant_run(plant: str, design: str, coulomb: bool, tol: float) -> None:
    """Started 50 mm/s and 100 N off, on the 1 kHz samples of a continuous run of the plant
    (a design's 10 mm step): converged within :data:`SETTLE_TIME`, then within ``tol``."""
    r = _run(plant, design, coulomb)
    assert r.completed, r.stop_reason
    names = list(r.names["states"])
    info = sim.function_info(sim.plants()[plant])
    positions = [n for n in ("x", "y1", "y2") if n in names]
    obs = ModelObserver(info, positions, 1e-3, default_bandwidth(1000.0), Parameters())
    vel = {"x": "v", "y1": "v1", "y2": "v2"}
    errors = []
    for k, row in enumerate(r.states):
        reading = dict(zip(names, row, strict=True))
        if k == 0:
            obs.step(reading)  # starts it on the measured positions
            assert obs.xhat is not None
            n = len(positions)
            obs.xhat[n : 2 * n] += 0.05
            obs.xhat[2 * n :] += 100.0
            continue
        v = obs.step(reading)
        errors.append([v[p] - reading[vel[p]] for p in positions])
    err = np.abs(np.array(errors))
    settled = err[int(SETTLE_TIME * 1000) :]
    assert settled.max() <= tol, f"{plant}: velocity error {settled.max(axis=0)} m/s"
    assert err[:5].max() > 10 * tol  # it did start off

"""The hold solve (:func:`nhm_sym.hold.solve_hold`): Newton on the exact Jacobian against
the finite-difference least squares it replaced, against the plant's own rows, its
Jacobian against central differences, the fallback, and its errors on toy plants with a
known answer, no root, or no finite rest."""

from __future__ import annotations

import gc
from collections.abc import Callable

import casadi as ca
import numpy as np
import pytest
import scipy.optimize

from nhm_sym import equilibrium, generated, hold
from nhm_sym.errors import DomainError
from nhm_sym.experiments.distributions import draw, plant_parameters
from nhm_sym.params import Parameters

HOLD_AGREEMENT = 1e-12
"""Newton and the least squares agree to this, in the solved unknowns' own scales
(pressures over ``ps``, spools over ``xv_max``): both run to the residual's rounding
floor, which off centre (the reduced plant's spring loaded against its fixed mass) leaves
the spool determined to ~1e-13 of its stroke; elsewhere they agree to the last ulp."""

FD_JACOBIAN_TOL = 1e-6
"""Central differences of step :data:`FD_STEP` against the exact Jacobian, relative to
the Jacobian's largest entry: truncation ~h^2 and rounding ~eps/h are both far below."""

FD_STEP = 1e-6
"""The central-difference step in the unknowns (of order 0.1..1)."""

PLANTS = tuple(f["name"] for f in generated.manifest()["functions"]
               if f["source"].startswith("plant"))  # fmt: skip

P = Parameters()


def _layout(plant: str) -> tuple[tuple[str, ...], int, tuple[str, ...]]:
    e = generated.entry(plant)
    names = tuple(e["inputs"][0]["elements"])
    return names, int(e["inputs"][1]["size"]), tuple(e["params"]["elements"])


def _cases(seed: int) -> list[tuple[str, Parameters, float, float]]:
    """Each plant at three drawn parameter sets, a drawn position and (full plants) preload
    inside the stroke; the nominal point too."""
    rng = np.random.default_rng(seed)
    out = []
    for plant in PLANTS:
        full = "y2" in _layout(plant)[0]
        out.append((plant, P, 0.0, 0.0))
        for d in draw(seed, 3):
            preload = float(rng.uniform(-20.0, 20.0)) if full else 0.0  # +-2 cm of spring
            out.append((plant, plant_parameters(d), float(rng.uniform(-0.05, 0.05)), preload))
    return out


def _residual(plant: str, params: Parameters, x: np.ndarray, u: np.ndarray) -> np.ndarray:
    """The rows a hold makes vanish, through the emitted function: the pressures' rates
    over ``beta`` and the pistons' accelerations."""
    names, _, pnames = _layout(plant)
    p = np.array([params.value(n) for n in pnames])
    xdot = np.asarray(generated.load(plant)(x, u, p)).ravel()
    rows = [i for i, n in enumerate(names) if n.startswith("p")]
    acc = [i for i, n in enumerate(names) if n in ("v1", "v2")]
    return np.concatenate([xdot[rows] / params.beta, xdot[acc]])


def _least_squares_hold(
    plant: str, params: Parameters, position: float, preload: float
) -> tuple[np.ndarray, np.ndarray]:
    """The hold as it was solved before Newton: trust-region least squares with a
    finite-difference Jacobian from the relaxed-spring guess, written out here."""
    names, n_u, _ = _layout(plant)
    x = np.zeros(len(names))
    for i, n in enumerate(names):
        x[i] = {"x": position, "y1": position + preload / params.k1,
                "y2": position - preload / params.k2}.get(n, 0.0)  # fmt: skip
    pi = [i for i, n in enumerate(names) if n.startswith("p")]
    si = [names.index(f"xv{k + 1}") for k in range(n_u) if f"xv{k + 1}" in names]
    guess = {
        "p3": 1 / (1 + params.phi1),
        "p4": 1 / (1 + params.phi1),
        "p1": params.phi1 / (1 + params.phi1),
        "p2": params.phi1 / (1 + params.phi1),
    }

    def state(w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        xx = x.copy()
        xx[pi] = w[: len(pi)] * params.ps
        u = w[len(pi) :] * params.xv_max
        xx[si] = u[: len(si)]
        return xx, u

    w0 = np.array([guess[names[i]] for i in pi] + [-0.1] * n_u)
    sol = scipy.optimize.least_squares(lambda w: _residual(plant, params, *state(w)), w0,
                                       xtol=1e-15, ftol=1e-15, gtol=1e-15)  # fmt: skip
    return state(sol.x)


@pytest.mark.parametrize("case", _cases(7), ids=lambda c: f"{c[0]}-{c[2]:+.4f}-{c[3]:+.1f}")
def test_newton_hold_is_the_least_squares_hold(
    case: tuple[str, Parameters, float, float], monkeypatch: pytest.MonkeyPatch
) -> None:
    """Newton alone (the fallback would fail the test) finds the least squares' hold, and
    the plant's own rows vanish there."""
    plant, params, position, preload = case

    def no_fallback(*_: object) -> np.ndarray:
        raise AssertionError("Newton did not converge; the least squares was called")

    monkeypatch.setattr(hold, "_least_squares", no_fallback)
    eq = equilibrium.hold_equilibrium(plant, params, position, preload)
    x_ref, u_ref = _least_squares_hold(plant, params, position, preload)
    names = _layout(plant)[0]
    pressures = [i for i, n in enumerate(names) if n.startswith("p")]
    x = np.array(eq.x)
    np.testing.assert_allclose(x[pressures] / params.ps, x_ref[pressures] / params.ps,
                               rtol=0, atol=HOLD_AGREEMENT)  # fmt: skip
    np.testing.assert_allclose(np.array(eq.u) / params.xv_max, u_ref / params.xv_max,
                               rtol=0, atol=HOLD_AGREEMENT)  # fmt: skip
    spools = [i for i, n in enumerate(names) if n.startswith("xv")]
    np.testing.assert_array_equal(x[spools], np.array(eq.u)[: len(spools)])  # at the command
    others = [i for i in range(len(names)) if i not in pressures + spools]
    np.testing.assert_array_equal(x[others], x_ref[others])  # positions, velocities at rest
    res = float(np.max(np.abs(_residual(plant, params, x, np.array(eq.u)))))
    assert res < hold.EQUILIBRIUM_TOL
    assert eq.residual < hold.EQUILIBRIUM_TOL


@pytest.mark.parametrize("plant", PLANTS)
def test_hold_jacobian_is_the_central_difference(plant: str) -> None:
    """The hold system's Jacobian (the chain rule through the plant, the spool states of a
    valve plant included) against central differences of its own residual."""
    names, n_u, pnames = _layout(plant)
    params = plant_parameters(draw(3, 1)[0])
    system = hold._system(generated.load(plant), names, n_u)
    x = np.zeros(len(names))
    x[[i for i, n in enumerate(names) if n in ("x", "y1", "y2")]] = 0.01
    n_p = sum(n.startswith("p") for n in names)
    rng = np.random.default_rng(11)
    w = np.concatenate([rng.uniform(0.3, 0.7, n_p), rng.uniform(-0.5, -0.05, n_u)])
    p = np.array([params.value(n) for n in pnames])
    ref, scale = np.array([params.ps, params.xv_max]), np.where(np.arange(n_p + n_u) < n_p,
                                                                params.beta, 1.0)  # fmt: skip

    def r(at: np.ndarray) -> np.ndarray:
        return np.asarray(system(at, x, p, ref, scale)[0]).ravel()

    jac = np.asarray(system(w, x, p, ref, scale)[1])
    fd = np.column_stack([(r(w + FD_STEP * e) - r(w - FD_STEP * e)) / (2 * FD_STEP)
                          for e in np.eye(len(w))])  # fmt: skip
    assert np.all(np.isfinite(jac))
    np.testing.assert_allclose(jac, fd, rtol=0, atol=FD_JACOBIAN_TOL * np.max(np.abs(jac)))
    evaluate = hold._Evaluator(system, [x, p, ref, scale])
    r_buf, jac_buf = evaluate(w)
    np.testing.assert_array_equal(r_buf, r(w))  # the buffer path is the same function
    np.testing.assert_array_equal(jac_buf, jac)


def test_least_squares_decides_when_newton_does_not_converge(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """With no Newton step allowed the least squares is called and gives the same hold."""
    params = plant_parameters(draw(5, 1)[0])
    fast = equilibrium.hold_equilibrium("nhm_plant_lugre", params, 0.01)
    calls = []
    least_squares = hold._least_squares

    def spy(residual: Callable[[np.ndarray], np.ndarray], w0: np.ndarray) -> np.ndarray:
        calls.append(w0)
        return least_squares(residual, w0)

    monkeypatch.setattr(hold, "_least_squares", spy)
    monkeypatch.setattr(hold, "NEWTON_MAX_STEPS", 0)
    slow = equilibrium.hold_equilibrium("nhm_plant_lugre", params, 0.01)
    assert len(calls) == 1
    np.testing.assert_allclose(
        np.array(slow.x[6:10]) / params.ps,
        np.array(fast.x[6:10]) / params.ps,
        rtol=0,
        atol=HOLD_AGREEMENT,
    )
    np.testing.assert_allclose(
        np.array(slow.u) / params.xv_max,
        np.array(fast.u) / params.xv_max,
        rtol=0,
        atol=HOLD_AGREEMENT,
    )
    assert slow.residual < hold.EQUILIBRIUM_TOL


# ------------------------------------------------------------------------ toy plants

TOY_NAMES = ("y1", "v1", "p3", "p1")
TOY_ROOT = (0.6, 0.25, -0.2)
"""The toy's hold: p3 = 0.6 ps, p1 = 0.25 ps, u = -0.2 xv_max."""


def _toy(sym: type, rows: Callable[[ca.SX, ca.SX, ca.SX], list[ca.SX]]) -> ca.Function:
    """A one-cylinder plant ``(x, u, p=[ps]) -> xdot`` whose hold rows (over ``w``, the
    unknowns in their scales) are ``rows(w_p3, w_p1, w_u)``; the other rows are zero."""
    x, u, p = sym.sym("x", 4), sym.sym("u", 1), sym.sym("p", 1)  # type: ignore[attr-defined]
    w3, w1, wu = x[2] / p[0], x[3] / p[0], u[0] / P.xv_max
    rv, r3, r1 = rows(w3, w1, wu)
    return ca.Function("toy", [x, u, p], [ca.vertcat(0, rv, P.beta * r3, P.beta * r1)])


def _nonlinear(w3: ca.SX, w1: ca.SX, wu: ca.SX) -> list[ca.SX]:
    a, b, c = TOY_ROOT
    return [(w1 - b) + (wu - c) ** 3, (w3 - a) * (w3 + a + 1), (w1 - b) * 2 + (wu - c)]


def _solve_toy(f: ca.Function) -> hold.Equilibrium:
    return hold.solve_hold(f, TOY_NAMES, 1, ("ps",), P, 0.0, 0.0, "toy")


@pytest.mark.parametrize("sym", [ca.SX, ca.MX], ids=["SX", "MX"])
def test_toy_hold_is_its_known_root(sym: type) -> None:
    eq = _solve_toy(_toy(sym, _nonlinear))
    a, b, c = TOY_ROOT
    np.testing.assert_allclose(eq.x, (0.0, 0.0, a * P.ps, b * P.ps), rtol=1e-14, atol=0)
    np.testing.assert_allclose(eq.u, (c * P.xv_max,), rtol=1e-14)


def test_a_plant_without_a_hold_is_refused() -> None:
    f = _toy(ca.SX, lambda w3, w1, wu: [w1 + wu, w3**2 + 1, w1 - wu])  # p3's row never 0
    with pytest.raises(DomainError, match=r"no hold equilibrium of toy at 0\.0 m \(residual "):
        _solve_toy(f)


def test_a_plant_not_finite_at_rest_is_refused() -> None:
    f = _toy(ca.SX, lambda w3, w1, wu: [w1 + wu, ca.sqrt(-w3), w1 - wu])
    with pytest.raises(DomainError, match="toy: the plant is not finite at rest"):
        _solve_toy(f)


def test_a_hold_system_is_built_once_and_dropped_with_its_function() -> None:
    f = _toy(ca.SX, _nonlinear)
    first = hold._system(f, TOY_NAMES, 1)
    assert hold._system(f, TOY_NAMES, 1) is first
    assert f in hold._SYSTEMS
    n = len(hold._SYSTEMS)
    del f, first
    gc.collect()
    assert len(hold._SYSTEMS) == n - 1

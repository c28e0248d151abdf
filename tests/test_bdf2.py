"""The BDF2 integrator (:mod:`nhm_sym.sim.bdf2`) against exact solutions and CVODES.

Its use on the closed loop is tested against today's simulator in tests/test_compiled.py;
here small ODEs with known solutions test the method itself: accuracy and its order,
steps not limited by stiff or lightly damped modes, stops and statuses.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import casadi as ca
import numpy as np
import pytest
import scipy.linalg

from nhm_sym.errors import ParameterError, ShapeError
from nhm_sym.sim.compiled.bdf2 import STATUS, Bdf2, build

A = np.array([[-50.0, 2000.0, 0, 0], [-2000.0, -50.0, 0, 0], [0, 0, -1.0, 0.5], [0, 0, 0, -0.1]])
"""A lightly damped fast mode (-50 +- 2000i, 88.6 degrees from the negative real axis, outside
BDF orders 3 to 5's stability wedges) beside two slow ones: the closed loop's hold in small."""

Z0 = np.array([1e3, 0.0, 2e3, 1e3])
"""In tolerance units: the integrator's absolute tolerance is 1 on the scaled state."""

GLOBAL_ERROR_BOUND = 500.0
"""Largest global error over 5 s of :data:`A`, in units of the absolute tolerance: the
local error of each of ~600 steps is held below one unit, and in the fast oscillation
those add up (measured ~110; CVODES gets ~60 with 15 times the steps)."""

ORDER_GAIN = 30.0
"""Least error ratio for a tolerance 1000 times tighter: a second-order method whose
local error is held to the tolerance has a global error ~ tol^(2/3), i.e. 100 (measured
~90); a first-order one would give 10 at most."""

STIFF_ERROR_BOUND = 3.0
"""Tolerance units, Prothero-Robinson over 10 s at every stiffness: the stiff mode damps
what earlier steps left, so the error is about the last steps' local error, held below one
unit (measured 0.6 to 1.3: the estimate is an estimate)."""


VDP_ERROR_BOUND = 0.2
"""Van der Pol's x (amplitude 2) against CVODES at 1e-12 over 2000 s, two relaxation
periods: a jump mistimed by a step's length gives up to 4 (measured 0.03)."""


SOLVE_RESIDUAL = 1e-12
"""Backward error of the integrator's LU solve, relative to |a| |x|: partial pivoting
keeps it at rounding (a few 1e-16 times a growth factor) on these well-posed matrices."""


def _loop(
    folder: Path, stem: str, n: int, n_par: int, rhs: Callable[[ca.SX, ca.SX, ca.SX], ca.SX]
) -> Bdf2:
    t, z, p = ca.SX.sym("t"), ca.SX.sym("z", n), ca.SX.sym("p", n_par)
    return Bdf2(build(ca.Function("ode", [t, z, p], [rhs(t, z, p)]), folder, stem), n, n_par)


@pytest.fixture(scope="module")
def folder(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("bdf2")


@pytest.fixture(scope="module")
def linear(folder: Path) -> Bdf2:
    return _loop(folder, "linear", 4, 1, lambda t, z, p: p[0] * ca.mtimes(ca.DM(A), z))


def _exact(grid: np.ndarray, z0: np.ndarray) -> np.ndarray:
    return np.array([scipy.linalg.expm(A * t) @ z0 for t in grid])


def test_a_linear_system_matches_its_exponential(linear: Bdf2) -> None:
    grid = np.linspace(0.0, 5.0, 501)
    coarse = linear.run(Z0, np.ones(1), grid, 1e-6, 10**6)
    fine = linear.run(Z0 * 1e3, np.ones(1), grid, 1e-6, 10**6)  # 1000 times tighter
    assert coarse.completed and fine.completed and STATUS[coarse.status] == "completed"
    assert coarse.n_done == len(grid) and coarse.z.shape == (len(grid), 4)
    e_coarse = float(np.max(np.abs(coarse.z - _exact(grid, Z0))))
    e_fine = float(np.max(np.abs(fine.z / 1e3 - _exact(grid, Z0))))
    assert e_coarse < GLOBAL_ERROR_BOUND
    assert e_coarse / e_fine > ORDER_GAIN


def test_a_lightly_damped_mode_does_not_hold_the_step_down(linear: Bdf2) -> None:
    # CVODES at its default orders is held to steps of the fast mode's period long after
    # the mode has decayed; BDF2, A-stable, lengthens its steps
    grid = np.linspace(0.0, 5.0, 501)
    x = ca.SX.sym("x", 4)
    cv = ca.integrator("cv", "cvodes", {"x": x, "ode": ca.mtimes(ca.DM(A), x)}, 0.0, grid[1:],
                       {"abstol": 1.0, "reltol": 1e-6})  # fmt: skip
    cv(x0=Z0)
    ours = linear.run(Z0, np.ones(1), grid, 1e-6, 10**6)
    assert ours.stats["steps"] < cv.stats()["nsteps"] / 10


@pytest.mark.parametrize("stiffness", [1e3, 1e6, 1e9])
def test_stiffness_costs_neither_accuracy_nor_steps(folder: Path, stiffness: float) -> None:
    # Prothero-Robinson: z' = -k (z - g) + g', g = 1000 cos t; z = g whatever k
    pr = _loop(folder, "prothero", 1, 1,
               lambda t, z, p: -p[0] * (z - 1e3 * ca.cos(t)) - 1e3 * ca.sin(t))  # fmt: skip
    grid = np.linspace(0.0, 10.0, 101)
    r = pr.run(np.array([1e3]), np.array([stiffness]), grid, 1e-6, 10**6)
    assert r.completed
    assert float(np.max(np.abs(r.z[:, 0] - 1e3 * np.cos(grid)))) < STIFF_ERROR_BOUND
    assert r.stats["steps"] < 200  # a stiff explicit method would need ~10 k steps


def test_a_stiff_nonlinear_oscillator_keeps_its_phase(folder: Path) -> None:
    # Van der Pol at mu = 1000: slow drifts and sudden jumps, Newton's work at each; a
    # Newton iterate taken before it converged mistimes the jumps
    scale, mu = 1e4, 1000.0
    t, z, p = ca.SX.sym("t"), ca.SX.sym("z", 2), ca.SX.sym("p", 1)
    x, v = z[0] / scale, z[1] / scale
    rhs = ca.vertcat(v, p[0] * (1 - x**2) * v - x) * scale
    vdp = Bdf2(build(ca.Function("ode", [t, z, p], [rhs]), folder, "vdp"), 2, 1)
    grid = np.linspace(0.0, 2000.0, 201)
    z0 = np.array([2.0 * scale, 0.0])
    cv = ca.integrator("vdp", "cvodes", {"x": z, "p": p, "ode": rhs}, 0.0, grid[1:],
                       {"abstol": 1e-4, "reltol": 1e-12, "max_num_steps": 10**6})  # fmt: skip
    ref = np.vstack([z0, np.array(cv(x0=z0, p=mu)["xf"]).T])
    r = vdp.run(z0, np.array([mu]), grid, 1e-6, 10**6)
    assert r.completed
    assert float(np.max(np.abs(r.z[:, 0] - ref[:, 0]))) / scale < VDP_ERROR_BOUND


def test_a_state_without_meaning_stops_the_run_with_the_rows_before(folder: Path) -> None:
    # z' = 1 until t = 5, where the right-hand side turns NaN
    nan = _loop(folder, "nan", 1, 1, lambda t, z, p: 1.0 + p[0] * ca.sqrt(5.0 - t))
    grid = np.linspace(0.0, 10.0, 11)
    r = nan.run(np.zeros(1), np.array([1e-12]), grid, 1e-6, 10**6)
    assert STATUS[r.status] == "step size below round-off"
    assert r.n_done == 5 and np.allclose(r.z[:, 0], grid[:5], rtol=0, atol=1e-9)


def test_the_step_budget_is_kept(linear: Bdf2) -> None:
    r = linear.run(Z0, np.ones(1), np.linspace(0.0, 5.0, 501), 1e-6, 3)
    assert STATUS[r.status] == "too many steps" and r.stats["steps"] == 3 and r.n_done == 1


def test_the_dense_solve_is_numpys(linear: Bdf2) -> None:
    # rows shuffled and scales spread: pivots off the diagonal at every column, so the row
    # swaps must reach the right-hand side in the order the factorization made them
    rng = np.random.default_rng(17)
    for n in (1, 4, 16):
        for _ in range(20):
            a = rng.normal(size=(n, n)) * 10.0 ** rng.uniform(-3, 3, size=(n, 1))
            a = a[rng.permutation(n)]
            b = rng.normal(size=n)
            want = np.linalg.solve(a, b)
            got = linear.solve(a, b)
            residual = np.max(np.abs(a @ got - b)) / (np.max(np.abs(a)) * np.max(np.abs(got)))
            assert residual < SOLVE_RESIDUAL, (n, residual)
            assert np.allclose(got, want, rtol=1e-6, atol=0), n
    with pytest.raises(ParameterError, match="singular"):
        linear.solve(np.array([[1.0, 2.0], [2.0, 4.0]]), np.ones(2))
    with pytest.raises(ShapeError, match="square"):
        linear.solve(np.ones((2, 3)), np.ones(2))


def test_bad_arguments_are_refused(linear: Bdf2) -> None:
    grid = np.linspace(0.0, 1.0, 11)
    with pytest.raises(ShapeError, match="z0"):
        linear.run(np.zeros(3), np.ones(1), grid, 1e-6, 10)
    with pytest.raises(ShapeError, match="par"):
        linear.run(Z0, np.ones(2), grid, 1e-6, 10)
    with pytest.raises(ShapeError, match="grid"):
        linear.run(Z0, np.ones(1), grid[::-1], 1e-6, 10)
    with pytest.raises(ParameterError, match="z0"):
        linear.run(np.full(4, np.nan), np.ones(1), grid, 1e-6, 10)
    with pytest.raises(ParameterError, match="rtol"):
        linear.run(Z0, np.ones(1), grid, 0.0, 10)
    with pytest.raises(ParameterError, match="max_steps"):
        linear.run(Z0, np.ones(1), grid, 1e-6, 0)

"""ROS2 (nhm_sym.sim.sampled.rosenbrock): its order and stability against exact solutions, and its
two implementations (CasADi expressions, numpy) against each other on the emitted plants."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest
from scipy.linalg import expm

from nhm_sym import equilibrium
from nhm_sym.manifest import FunctionInfo, function_info, param_vector
from nhm_sym.params import Parameters
from nhm_sym.sim.compiled.sampled_function import _plant_ros2
from nhm_sym.sim.events import absolute_tolerances
from nhm_sym.sim.sampled.rosenbrock import Ros2Plant, ros2_interval, substeps

TWIN_REL = 1e-12
"""The two implementations after one 1 ms interval, relative to the largest state of the
same unit: the same update, LU with pivoting against CasADi's sparse QR, which round
differently (~1e-16; the mass's velocity, zero by symmetry, is the pistons' rounding); a
wrong coefficient, a stale Jacobian or a missing projection is off by orders more."""

ORDER_RATIO = (3.5, 4.5)
"""Halving the step divides a second-order method's error at a fixed time by 4."""

A = np.array([[-1.0, 50.0], [0.0, -3000.0]])
"""A stiff linear test system: a slow mode and one 3000 times faster, coupled."""


def _linear(h: float, steps: int) -> ca.Function:
    """:func:`ros2_interval` on ``x' = A x`` (its Jacobian is A, exact)."""
    z = ca.SX.sym("z", 2)
    xf = ros2_interval(lambda x: ca.mtimes(ca.DM(A), x), z, h, steps, ca.DM.ones(2), (), 0)
    return ca.Function("lin", [z], [xf])


def _w_step(W: np.ndarray, x: np.ndarray, h: float) -> np.ndarray:
    """One ROS2 step of ``x' = A x`` with an arbitrary matrix ``W`` in numpy (the formula)."""
    g = 1 + 1 / np.sqrt(2)
    M = np.eye(2) - g * h * W
    k1 = np.linalg.solve(M, A @ x)
    k2 = np.linalg.solve(M, A @ (x + h * k1) - 2 * k1)
    out: np.ndarray = x + h * (1.5 * k1 + 0.5 * k2)
    return out


def test_second_order_with_the_exact_jacobian() -> None:
    x0, T = np.array([1.0, 1.0]), 0.2
    exact = expm(A * T) @ x0
    errors = []
    for n in (400, 800, 1600):
        F = _linear(T / n, n)
        errors.append(np.max(np.abs(np.asarray(F(x0)).ravel() - exact)))
    for coarse, fine in zip(errors, errors[1:], strict=False):
        assert ORDER_RATIO[0] < coarse / fine < ORDER_RATIO[1]


def test_second_order_for_any_matrix() -> None:
    """A W-method: the Jacobian reused over an interval (here a wrong one) keeps order 2."""
    x0, T = np.array([1.0, 1.0]), 0.2
    exact = expm(A * T) @ x0
    W = np.array([[-2.0, 0.0], [10.0, -2500.0]])
    errors = []
    for n in (8000, 16000, 32000):  # the asymptotic range: |lambda h| << 1
        x = x0.copy()
        for _ in range(n):
            x = _w_step(W, x, T / n)
        errors.append(np.max(np.abs(x - exact)))
    for coarse, fine in zip(errors, errors[1:], strict=False):
        assert ORDER_RATIO[0] < coarse / fine < ORDER_RATIO[1]


def test_l_stable() -> None:
    """A mode far stiffer than the step is damped to nothing in one step (R(-inf) = 0)."""
    z = ca.SX.sym("z")
    F = ca.Function("stiff", [z], [ros2_interval(lambda x: -1e9 * x, z, 1e-4, 1, ca.DM(1), (), 0)])
    assert abs(float(F(1.0))) < 1e-4


def test_substeps() -> None:
    assert substeps(1e-3, 1.25e-4) == 8
    assert substeps(1e-3, 1e-3) == 1
    assert substeps(1e-3, 3e-4) == 4
    assert substeps(2e-4, 1.25e-4) == 2


def _close(pinfo: FunctionInfo, a: np.ndarray, b: np.ndarray) -> bool:
    """``a`` and ``b`` within :data:`TWIN_REL` of the largest state of each one's unit."""
    units = np.array(pinfo.inputs[0].units)
    natural = np.array([np.max(np.abs(b[units == u])) for u in units])
    return bool(np.all(np.abs(a - b) <= TWIN_REL * natural))


def _point(plant: str, spool: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The hold state of a valve plant, its spools at ``spool``, a command, pp, scale."""
    pinfo = function_info(plant)
    params = Parameters()
    port = pinfo.inputs[0]
    base = plant.replace("_valve", "")
    hold = equilibrium.hold_equilibrium(base, params)
    x = np.zeros(port.size)
    names = list(port.elements)
    for n, v in zip(function_info(base).inputs[0].elements, hold.x, strict=True):
        x[names.index(n)] = v
    for i, r in enumerate(port.roles):
        if r == "spool":
            x[i] = spool
    u = np.full(pinfo.inputs[1].size, 2e-4)
    pp = param_vector(pinfo, params)
    scale = absolute_tolerances(names, list(port.units), list(port.roles), x, 1e-6)
    return x, u, pp, scale


@pytest.mark.parametrize("plant", ["nhm_plant_lugre_valve", "nhm_reduced_plant_lugre_valve"])
@pytest.mark.parametrize("spool", [0.0, 0.99e-3], ids=["open", "near-stop"])
def test_numpy_and_casadi_are_the_same_update(plant: str, spool: float) -> None:
    pinfo = function_info(plant)
    x, u, pp, scale = _point(plant, spool)
    mask = np.ones_like(x)
    F = _plant_ros2(pinfo, 1e-3, 1.25e-4, "twin", jit=False)
    a = np.asarray(F(x / scale, np.concatenate([u, pp, scale, mask]))).ravel() * scale
    b = Ros2Plant(pinfo, mask, scale, 1.25e-4).step(x, u, pp, 1e-3)
    assert np.all(np.isfinite(a))
    assert _close(pinfo, a, b)
    assert not np.allclose(a, x)  # it moved: the command differs from the spool


@pytest.mark.parametrize("plant", ["nhm_plant_lugre_valve", "nhm_reduced_plant_lugre_valve"])
def test_spool_stop_holds_in_both(plant: str) -> None:
    """A command beyond the stroke drives each spool onto its stop, where it stays."""
    pinfo = function_info(plant)
    x, _, pp, scale = _point(plant, 0.9e-3)
    u = np.full(pinfo.inputs[1].size, 5e-3)
    mask = np.ones_like(x)
    port = pinfo.inputs[0]
    F = _plant_ros2(pinfo, 1e-3, 1.25e-4, "stop", jit=False)
    twin = Ros2Plant(pinfo, mask, scale, 1.25e-4)
    a, b = x.copy(), x.copy()
    for _ in range(20):
        a = np.asarray(F(a / scale, np.concatenate([u, pp, scale, mask]))).ravel() * scale
        b = twin.step(b, u, pp, 1e-3)
    limit = Parameters().xv_max
    for i, r in enumerate(port.roles):
        if r == "spool":
            rate = list(port.elements).index("d" + port.elements[i])
            for y in (a, b):
                assert y[i] == limit  # exactly on the stop, never past it
                assert y[rate] <= 0.0  # no outward rate


def test_zero_pressure_difference_is_finite() -> None:
    """The bypass root's slope is unbounded at p1 = p3: the step bounds it and stays finite."""
    plant = "nhm_reduced_plant_lugre_valve"
    pinfo = function_info(plant)
    x, u, pp, scale = _point(plant, 0.0)
    names = list(pinfo.inputs[0].elements)
    x[names.index("p1")] = x[names.index("p3")]
    mask = np.ones_like(x)
    F = _plant_ros2(pinfo, 1e-3, 1.25e-4, "root", jit=False)
    a = np.asarray(F(x / scale, np.concatenate([u, pp, scale, mask]))).ravel() * scale
    b = Ros2Plant(pinfo, mask, scale, 1.25e-4).step(x, u, pp, 1e-3)
    assert np.all(np.isfinite(a)) and np.all(np.isfinite(b))
    assert _close(pinfo, a, b)

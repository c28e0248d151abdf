"""ROS2, the fixed-step integrator of the sampled loop's plant intervals
(``interval_integrator="ros2"``).

The two-stage Rosenbrock method of Verwer, Spee, Blom and Hundsdorfer (SIAM J. Sci.
Comput. 20(4), 1999), for ``x' = f(x)`` with the spool command held over the interval:

    W = I - gamma h J,  W k1 = f(x),  W k2 = f(x + h k1) - 2 k1,
    x+ = x + h (3/2 k1 + 1/2 k2),  gamma = 1 + 1/sqrt(2).

It is L-stable (the oil columns, the valve and LuGre's bristles are stiff next to a
control sample) and of order two for *any* matrix ``J`` (a W-method), so ``J`` is the
plant's exact Jacobian at the interval's start, factorized once per interval and reused
by its substeps. Any ``J`` keeps the order, so a square root's slope near a zero
pressure difference, unbounded there, is bounded to :data:`STIFF_CAP` ``/ h`` (a mode
that stiff is as damped by the step as an infinitely stiff one) and taken as zero where
not finite. A command step only happens at a sample, so within an interval the
right-hand side is smooth except at a spool's hard stop, which each substep applies by
projection (the spool onto its closed stroke, an outward rate zeroed: the sampled loop's
impact rule without locating the impact inside the substep).

Two implementations of the same update: :func:`ros2_interval` builds it as CasADi
expressions (the compiled sampled loop, :mod:`nhm_sym.sim.sampled_function`);
:class:`Ros2Plant` runs it in numpy with an LU factorization (the Python sampled loop,
:mod:`nhm_sym.sim.sampled.loop`). The tests hold them to rounding against each other.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import casadi as ca
import numpy as np
from scipy.linalg import lu_factor, lu_solve

from ...manifest import FunctionInfo, load_function
from ..spool_stop import project_spools, project_spools_sx, spool_indices

__all__ = ["GAMMA", "STIFF_CAP", "Ros2Plant", "ros2_interval", "substeps"]

GAMMA = 1.0 + 1.0 / math.sqrt(2.0)
"""ROS2's ``gamma``: the root of ``gamma^2 - 2 gamma + 1/2`` that makes it L-stable."""


STIFF_CAP = 1e12
"""Bound on ``h |J_ij|`` in the scaled state: far above the one that matters (a mode with
``h |lambda| >> 1`` is damped by the step alike), far below where the sparse QR of ``W``
overflows (it squares entries)."""


def substeps(interval: float, fixed_step: float) -> int:
    """ROS2 steps over ``interval`` s: the fewest with none longer than ``fixed_step``."""
    return max(1, math.ceil(interval / fixed_step * (1 - 1e-12)))


def ros2_interval(
    f: Callable[[ca.SX], ca.SX], z: ca.SX, h: float, steps: int, scale: ca.SX,
    spools: Sequence[tuple[int, int]], limit: ca.SX,
) -> ca.SX:  # fmt: skip
    """``z`` after ``steps`` ROS2 steps of ``h`` s of ``z' = f(z)``, ``z`` the state over
    ``scale`` (the Jacobian's conditioning), spools projected in physical units after each."""
    if not z.is_valid_input():
        raise ValueError("ros2_interval: z must be a purely symbolic state")
    J = ca.jacobian(f(z), z)
    J = ca.if_else(ca.fabs(J) < ca.inf, J, 0)  # see the module: a root's slope
    cap = STIFF_CAP / h
    W = ca.SX.eye(z.numel()) - GAMMA * h * ca.fmin(ca.fmax(J, -cap), cap)
    factors = ca.qr_sparse(W)

    def solve(b: ca.SX) -> ca.SX:
        return ca.qr_solve(b, *factors)

    for _ in range(steps):
        k1 = solve(f(z))
        k2 = solve(f(z + h * k1) - 2 * k1)
        z = z + h * (1.5 * k1 + 0.5 * k2)
        if spools:
            z = project_spools_sx(z * scale, spools, limit) / scale
    return z


class Ros2Plant:
    """The plant over one sample interval by ROS2 in numpy: ``x(t+h) = step(x(t), u, pp, h)``.

    The same update as :func:`ros2_interval` (Jacobian at the interval's start, the state
    scaled by ``scale``, the spools projected after each step), its linear systems solved
    by LU with partial pivoting instead of CasADi's sparse QR.
    """

    def __init__(self, pinfo: FunctionInfo, mask: np.ndarray, scale: np.ndarray,
                 fixed_step: float) -> None:  # fmt: skip
        fp = load_function(pinfo.name)
        port = pinfo.inputs[0]
        x, u = ca.SX.sym("x", port.size), ca.SX.sym("u", pinfo.inputs[1].size)
        pp = ca.SX.sym("pp", pinfo.params.size)
        xdot = fp(x, u, pp)
        self._f = ca.Function("f", [x, u, pp], [xdot])
        self._jac = ca.Function("J", [x, u, pp], [ca.jacobian(xdot, x)])
        self._mask, self._scale, self._fixed = mask, scale, fixed_step
        self._spools = spool_indices(port.elements, port.roles)
        self._limit = pinfo.params.elements.index("xv_max") if self._spools else -1
        self.calls = 0

    def _rhs(self, z: np.ndarray, u: np.ndarray, pp: np.ndarray) -> np.ndarray:
        xdot = np.asarray(self._f(z * self._scale, u, pp)).ravel()
        out: np.ndarray = self._mask * xdot / self._scale
        return out

    def step(self, x: np.ndarray, u: np.ndarray, pp: np.ndarray, h: float) -> np.ndarray:
        self.calls += 1
        k = substeps(h, self._fixed)
        dt = h / k
        z = x / self._scale
        J = np.asarray(self._jac(x, u, pp))
        J[~np.isfinite(J)] = 0.0  # see the module: a root's slope
        Js = self._mask[:, None] * J * self._scale[None, :] / self._scale[:, None]
        cap = STIFF_CAP / dt
        lu = lu_factor(np.eye(len(z)) - GAMMA * dt * np.clip(Js, -cap, cap))
        for _ in range(k):
            k1 = lu_solve(lu, self._rhs(z, u, pp))
            k2 = lu_solve(lu, self._rhs(z + dt * k1, u, pp) - 2 * k1)
            z = z + dt * (1.5 * k1 + 0.5 * k2)
            if self._spools:
                z = project_spools(z * self._scale, self._spools, pp[self._limit]) / self._scale
        out: np.ndarray = z * self._scale
        return out

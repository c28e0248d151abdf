"""The hold equilibrium as a pure function of a plant's ``casadi.Function``.

At rest the piston force balances the spring, ``A1 p1 - phi1 A1 p3 = k1 (y1 - x)``,
and the spool must feed the rod side (``x1 < 0``) so that the flow it lets out of
the piston chamber equals what the bypass brings in. With relaxed springs this
gives ``p3 = ps/(1 + phi1)``, ``p1 = phi1 p3`` (26.7 and 53.3 bar at Table II).

Neutral ground: generation calls :func:`solve_hold` on the function it has just built,
the run side (:mod:`nhm_sym.equilibrium`) on the emitted one; it imports neither side.

Every run of a campaign solves its own hold (its drawn parameters), so the solve is on
the run's path: a damped Newton iteration on the residual and its exact Jacobian, both
from one CasADi function built once per plant function (:func:`_system`) and evaluated
through its buffer, numpy in and out. Should Newton not get there, the finite-difference
least squares it replaced decides, and its failure is the error.
"""

from __future__ import annotations

import math
import weakref
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np
import scipy.optimize

from .errors import DomainError, ParameterError
from .params import Parameters

__all__ = ["EQUILIBRIUM_TOL", "Equilibrium", "solve_hold"]

EQUILIBRIUM_TOL = 1e-9
"""Relative residual of the pressure rows accepted at the hold point: well below the
integrator's 10 Pa per-state tolerance once scaled by the pressure rates (~1e9 Pa/s)."""

NEWTON_MAX_STEPS = 30
"""Newton steps before the least-squares fallback decides: from the relaxed-spring guess a
hold converges quadratically in a handful; thirty only bounds a guess far from any root."""

NEWTON_MAX_HALVINGS = 30
"""Step halvings per Newton step before the iteration counts as stuck: a step shortened
by 2**-30 that still does not lower the residual is at its rounding floor (or lost)."""

NEWTON_STEP_TOL = 1e-15
"""Converged once a step moves no unknown by more than this: the unknowns are pressures
over ``ps`` and spools over ``xv_max``, of order 0.1..1, so this is a few ulps, a step of
rounding noise; the hold is then as exact as the least squares (run to 1e-15) left it."""


@dataclass(frozen=True)
class Equilibrium:
    """A rest state ``x`` and the spool inputs ``u`` that hold it."""

    x: tuple[float, ...]
    u: tuple[float, ...]
    residual: float


def solve_hold(
    f: ca.Function,
    names: Sequence[str],
    n_u: int,
    param_names: Sequence[str],
    params: Parameters,
    position: float,
    preload: float,
    plant: str,
) -> Equilibrium:
    """Solve ``f(x, u, p) = 0`` with all velocities zero and the pistons at ``position``.

    ``names``: the state elements of ``f``'s first input; ``n_u``: its spool inputs;
    ``param_names``: its ``p`` elements, filled from ``params``; ``preload``: N carried by
    both springs (full plant only); ``plant``: the name errors give.
    """
    if not (isinstance(preload, (int, float)) and math.isfinite(preload)):
        raise ParameterError(f"preload = {preload!r} N must be a finite number")
    offsets = {"y1": preload / params.k1, "y2": -preload / params.k2}
    if preload and "y2" not in names:
        raise ParameterError(f"preload = {preload!r} N needs both cylinders; {plant} has one")
    for name in ("y1", "y2"):
        y = position + offsets[name]
        if name in names and not abs(y) < params.value("y0" + name[1]):
            raise DomainError(
                f"hold position {name} = {y!r} m (position {position!r} m, preload {preload!r} N)"
                f" is outside the stroke +-{params.value('y0' + name[1])} m"
            )
    p = np.array([params.value(n) for n in param_names])  # these parameters, not the defaults
    phi, ps = params.phi1, params.ps
    pressure_idx, spool_idx, rows = _layout(names, n_u)
    x = np.zeros(len(names))
    for i, n in enumerate(names):
        if n == "x":
            x[i] = position
        elif n in ("y1", "y2"):
            x[i] = position + offsets[n]
        elif n in ("p3", "p4"):
            x[i] = ps / (1 + phi)
        elif n in ("p1", "p2"):
            x[i] = phi * ps / (1 + phi)
    scale = np.array([params.beta if i in pressure_idx else 1.0 for i in rows])

    def residual(w: np.ndarray) -> np.ndarray:
        xx = x.copy()
        xx[pressure_idx] = w[: len(pressure_idx)] * ps
        u = w[len(pressure_idx) :] * params.xv_max
        xx[spool_idx] = u[: len(spool_idx)]
        return np.asarray(np.asarray(f(xx, u, p)).ravel()[rows] / scale)

    w0 = np.concatenate([x[pressure_idx] / ps, -0.1 * np.ones(n_u)])
    system = _system(f, tuple(names), n_u)
    evaluate = _Evaluator(system, [x, p, np.array([ps, params.xv_max]), scale])
    r0 = evaluate(w0)[0]
    if not np.all(np.isfinite(r0)):
        raise DomainError(f"{plant}: the plant is not finite at rest with these parameters")
    w, r = _newton(evaluate, w0)
    res = float(np.max(np.abs(r)))
    if not res < EQUILIBRIUM_TOL:  # also a NaN: the least squares decides, as it always did
        w = _least_squares(residual, w0)
        res = float(np.max(np.abs(residual(w))))
    x[pressure_idx] = w[: len(pressure_idx)] * ps
    u = w[len(pressure_idx) :] * params.xv_max
    x[spool_idx] = u[: len(spool_idx)]
    if not res < EQUILIBRIUM_TOL:  # also catches a NaN residual
        raise DomainError(f"no hold equilibrium of {plant} at {position} m (residual {res:.3g})")
    return Equilibrium(tuple(float(v) for v in x), tuple(float(v) for v in u), res)


def _layout(names: Sequence[str], n_u: int) -> tuple[list[int], list[int], list[int]]:
    """Where the unknowns and the equations sit in the state: the pressures, the spool
    states and the rows that must vanish (the pressures' and the pistons' accelerations).

    A servo-valve plant holds with each spool at rest at its command (``xv_i = uc_i``,
    ``dxv_i = 0``): its valve rows vanish there, the hydraulic rows are the plant's own.
    """
    pressure_idx = [i for i, n in enumerate(names) if n.startswith("p")]
    spool_idx = [list(names).index(f"xv{k + 1}") for k in range(n_u) if f"xv{k + 1}" in names]
    rows = pressure_idx + [i for i, n in enumerate(names) if n in ("v1", "v2")]
    return pressure_idx, spool_idx, rows


def _least_squares(residual: Callable[[np.ndarray], np.ndarray], w0: np.ndarray) -> np.ndarray:
    """The unknowns that minimise ``|residual|`` from ``w0``: trust-region least squares,
    finite-difference Jacobian, run to rounding."""
    sol = scipy.optimize.least_squares(residual, w0, xtol=1e-15, ftol=1e-15, gtol=1e-15)
    return np.asarray(sol.x)


_SYSTEMS: weakref.WeakKeyDictionary[ca.Function, dict[tuple[Any, ...], ca.Function]]
_SYSTEMS = weakref.WeakKeyDictionary()
"""The hold system of each plant function, by its state names and spool count: built once
(a few ms) and dropped with the function."""


def _system(f: ca.Function, names: tuple[str, ...], n_u: int) -> ca.Function:
    """``(w, x, p, [ps, xv_max], scale) -> (r, dr/dw)``, dense: the hold residual of
    :func:`solve_hold` (``x`` the rest state the unknowns ``w`` are written into) and its
    exact Jacobian, the chain rule through ``f`` done by CasADi."""
    key = (names, n_u)
    by_shape = _SYSTEMS.setdefault(f, {})
    if key in by_shape:
        return by_shape[key]
    sym: Any = ca.SX if f.is_a("SXFunction") else ca.MX
    pressure_idx, spool_idx, rows = _layout(names, n_u)
    w, xs = sym.sym("w", len(pressure_idx) + n_u), sym.sym("x", len(names))
    p, ref, scale = sym.sym("p", f.size1_in(2)), sym.sym("ref", 2), sym.sym("scale", len(rows))
    u = w[len(pressure_idx) :] * ref[1]
    entries = [xs[i] for i in range(len(names))]
    for k, i in enumerate(pressure_idx):
        entries[i] = w[k] * ref[0]
    for k, i in enumerate(spool_idx):
        entries[i] = u[k]
    xdot = f.call([ca.vertcat(*entries), u, p])[0]
    r = ca.vertcat(*[xdot[i] for i in rows]) / scale
    system = ca.Function(f"{f.name()}_hold", [w, xs, p, ref, scale],
                         [r, ca.densify(ca.jacobian(r, w))])  # fmt: skip
    by_shape[key] = system
    return system


class _Evaluator:
    """``w -> (r, dr/dw)`` of a hold system at fixed ``x, p, ref, scale``, through the
    system's own buffer: a microsecond a call, against ~0.1 ms through CasADi's DM
    conversions. The arrays returned are the buffer's, overwritten by the next call."""

    def __init__(self, system: ca.Function, fixed: Sequence[np.ndarray]) -> None:
        buf: Any  # casadi's stub wants a byte size the binding does not take
        buf, self._run = system.buffer()
        self._buf = buf  # the buffer and every array it points into live as long as this
        self._w = np.zeros(system.size1_in(0))
        self._fixed = [np.array(a, dtype=float) for a in fixed]
        self._r = np.zeros(system.size1_out(0))
        self._jac_t = np.zeros((len(self._w), len(self._r)))  # column-major: the transpose
        for i, arr in enumerate([self._w, *self._fixed]):
            buf.set_arg(i, arr.data)
        buf.set_res(0, self._r.data)
        buf.set_res(1, self._jac_t.data)

    def __call__(self, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        self._w[:] = w
        self._run()
        return self._r, self._jac_t.T


def _newton(evaluate: _Evaluator, w0: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Damped Newton from ``w0``: a step that does not lower ``|r|`` is halved, unless
    ``|r|`` is already below :data:`EQUILIBRIUM_TOL`, where it is rounding noise and the
    iteration has converged; it stops too on a step of rounding size
    (:data:`NEWTON_STEP_TOL`), a singular Jacobian or after :data:`NEWTON_MAX_STEPS`.
    Returns the last accepted ``w`` and its residual."""
    w = np.array(w0, dtype=float)
    r, jac = (np.array(a) for a in evaluate(w))
    norm = float(np.linalg.norm(r))
    for _ in range(NEWTON_MAX_STEPS):
        try:
            step = np.linalg.solve(jac, -r)
        except np.linalg.LinAlgError:
            break
        if not np.all(np.isfinite(step)):
            break
        for _ in range(NEWTON_MAX_HALVINGS):
            r_new, jac_new = evaluate(w + step)
            norm_new = float(np.linalg.norm(r_new))
            if norm_new < norm:  # False for a NaN too: a step off the domain is halved
                break
            if float(np.max(np.abs(r))) < EQUILIBRIUM_TOL:
                return w, r
            step = step / 2
        else:
            break
        w, r, jac, norm = w + step, np.array(r_new), np.array(jac_new), norm_new
        if float(np.max(np.abs(step))) <= NEWTON_STEP_TOL:
            break
    return w, r

"""Reference signals with analytic time derivatives, for the controllers' ``r`` input.

A backstepping chain of ``n`` steps differentiates the reference ``n`` times
(docs/design.md#the-reference): the reduced chain reads ``r, r', r'', r'''``, the full chain
``r .. r^(5)``. Each signal here gives ``r, r', ..., r^(n)`` in closed form, once
with numpy (for output arrays and checks) and once as a CasADi expression in ``t``
(so the closed loop, reference included, is one CasADi function).

- :class:`Step`: a step of ``amplitude`` at ``delay`` through the filter
  ``(a/(s + a))^(n+1)``. With ``tau = t - delay`` and ``x = a tau``,
  ``r = initial + amplitude (1 - exp(-x) sum_{k<N} x^k/k!)``, ``N = n + 1``; every
  derivative up to ``r^(n)`` is continuous, ``r^(n+1)`` jumps at ``delay``.
- :class:`RampHoldSignal`: a ramp of ``amplitude`` over ``duration`` then a hold, through the
  same filter (``C^(n+1)``).
- :class:`SineSignal`: ``offset + amplitude sin(2 pi f t + phase)``.

All formulas clamp ``tau`` at zero, which is exact (not an approximation) because
every derivative of order ``< N`` of the filtered step vanishes at ``tau = 0``.

Examples
--------
>>> r = StepSignal(amplitude=0.01, rate=20.0)
>>> r.derivatives(0.0, 3).tolist()
[0.0, 0.0, 0.0, 0.0]
>>> [round(float(v), 9) + 0.0 for v in r.derivatives(2.0, 3)]
[0.01, 0.0, 0.0, 0.0]
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np

from .errors import ParameterError

__all__ = ["RampHoldSignal", "ReferenceSignal", "SineSignal", "StepSequence", "StepSignal"]


@dataclass(frozen=True)
class _Ops:
    """The elementary functions a formula needs, from numpy or from CasADi."""

    exp: Callable[[Any], Any]
    sin: Callable[[Any], Any]
    cos: Callable[[Any], Any]
    clamp0: Callable[[Any], Any]


_NUMPY = _Ops(np.exp, np.sin, np.cos, lambda v: np.maximum(v, 0.0))
_CASADI = _Ops(ca.exp, ca.sin, ca.cos, lambda v: ca.fmax(v, 0.0))


def _finite(owner: str, name: str, value: float) -> None:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ParameterError(f"{owner}: {name} = {value!r} must be a real number")
    if not math.isfinite(value):
        raise ParameterError(f"{owner}: {name} = {value!r} must be finite")


def _positive(owner: str, name: str, value: float) -> None:
    _finite(owner, name, value)
    if not value > 0:
        raise ParameterError(f"{owner}: {name} = {value!r} must be > 0")


def _check_order(owner: str, n: int) -> None:
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 0:
        raise ParameterError(f"{owner}: derivative order n = {n!r} must be an integer >= 0")


def _filter_order(owner: str, order: int | None, n: int) -> int:
    """``N`` of ``(a/(s+a))^N``: ``n + 1`` unless set; fewer would make ``r^(n)`` jump."""
    if order is None:
        return n + 1
    if order < n + 1:
        raise ParameterError(
            f"{owner}: filter order {order} is too low for r^({n}): a step through "
            f"(a/(s+a))^{order} has a discontinuous derivative of order {order}; need >= {n + 1}"
        )
    return order


def _step_derivative(x: Any, a: float, N: int, j: int, ops: _Ops) -> Any:
    """``d^j/dtau^j`` of the unit step through ``(a/(s+a))^N`` at ``x = a tau >= 0``.

    ``S = 1 - exp(-x) sum_{k<N} x^k/k!``; for ``j >= 1`` it is the ``(j-1)``-th
    derivative of the impulse response ``a x^(N-1) exp(-x)/(N-1)!``:
    ``a^j exp(-x) sum_{i<j, i<N} C(j-1, i) (-1)^(j-1-i) x^(N-1-i)/(N-1-i)!``.
    """
    if j == 0:
        return 1 - ops.exp(-x) * sum(x**k / math.factorial(k) for k in range(N))
    poly = sum(
        math.comb(j - 1, i) * (-1) ** (j - 1 - i) * x ** (N - 1 - i) / math.factorial(N - 1 - i)
        for i in range(min(j, N))
    )
    return a**j * ops.exp(-x) * poly


def _ramp_integral(x: Any, a: float, N: int, ops: _Ops) -> Any:
    """``int_0^tau S`` of the filtered unit step: ``tau - (1/a) sum_{k<N} P(k+1, x)``.

    ``P(k+1, x) = 1 - exp(-x) sum_{i<=k} x^i/i!`` is the regularized lower incomplete
    gamma function, ``int_0^x exp(-u) u^k/k! du``.
    """
    total = 0
    for k in range(N):
        total = total + 1 - ops.exp(-x) * sum(x**i / math.factorial(i) for i in range(k + 1))
    return (x - total) / a


def _check_filtered(
    kind: str, amplitude: float, rate: float, delay: float, initial: float, order: int | None
) -> None:
    """The options every filtered reference shares: finite levels, a positive filter rate,
    a delay >= 0, a filter exponent >= 1."""
    _finite(kind, "amplitude", amplitude)
    _positive(kind, "rate", rate)
    _finite(kind, "delay", delay)
    if delay < 0:
        raise ParameterError(f"{kind}: delay = {delay!r} s must be >= 0")
    _finite(kind, "initial", initial)
    if order is not None and (isinstance(order, bool) or order < 1):
        raise ParameterError(f"{kind}: order = {order!r} must be an integer >= 1")


@dataclass(frozen=True)
class StepSignal:
    """A step of ``amplitude`` (m) at ``delay`` (s) from ``initial`` (m), filtered.

    Attributes
    ----------
    amplitude : float
        Height of the step, m (the paper's case: 0.01).
    rate : float
        ``a`` of ``(a/(s+a))^N``, rad/s (docs/design.md#the-reference: 20).
    delay : float
        Time of the step, s (>= 0).
    initial : float
        ``r`` before the step, m.
    order : int, optional
        Filter exponent ``N``; ``None`` uses ``n + 1`` for ``r .. r^(n)``.
    """

    amplitude: float = 0.01
    rate: float = 20.0
    delay: float = 0.0
    initial: float = 0.0
    order: int | None = None

    def __post_init__(self) -> None:
        _check_filtered(
            "StepSignal", self.amplitude, self.rate, self.delay, self.initial, self.order
        )

    @property
    def start(self) -> float:
        """``r(0)``, m: where the hold equilibrium puts the piston."""
        return float(self.initial)

    def _eval(self, t: Any, n: int, ops: _Ops) -> list[Any]:
        _check_order("StepSignal", n)
        N = _filter_order("StepSignal", self.order, n)
        x = self.rate * ops.clamp0(t - self.delay)
        out = [self.initial + self.amplitude * _step_derivative(x, self.rate, N, 0, ops)]
        out += [self.amplitude * _step_derivative(x, self.rate, N, j, ops) for j in range(1, n + 1)]
        return out

    def derivatives(self, t: float | np.ndarray, n: int) -> np.ndarray:
        """``[r, r', ..., r^(n)]`` at ``t``: shape ``(n+1,)``, or ``(n+1, len(t))`` for an array."""
        return _stack(self._eval(_time(t), n, _NUMPY), t)

    def casadi(self, t: Any, n: int) -> Any:
        """The same as a CasADi column ``(n+1, 1)`` in the symbol ``t``."""
        return ca.vertcat(*self._eval(t, n, _CASADI))


@dataclass(frozen=True)
class RampHoldSignal:
    """A ramp of ``amplitude`` (m) over ``duration`` (s) from ``delay``, then a hold; filtered.

    Unfiltered: ``r = initial + amplitude * clip((t - delay)/duration, 0, 1)``. Through
    ``(a/(s+a))^N`` the corners round off over about ``N/a`` seconds.
    """

    amplitude: float = 0.01
    duration: float = 0.5
    rate: float = 20.0
    delay: float = 0.0
    initial: float = 0.0
    order: int | None = None

    def __post_init__(self) -> None:
        _positive("RampHoldSignal", "duration", self.duration)
        _check_filtered(
            "RampHoldSignal", self.amplitude, self.rate, self.delay, self.initial, self.order
        )

    @property
    def start(self) -> float:
        """``r(0)``, m."""
        return float(self.initial)

    def _eval(self, t: Any, n: int, ops: _Ops) -> list[Any]:
        _check_order("RampHoldSignal", n)
        N = _filter_order("RampHoldSignal", self.order, n)
        a, slope = self.rate, self.amplitude / self.duration
        x0 = a * ops.clamp0(t - self.delay)
        x1 = a * ops.clamp0(t - self.delay - self.duration)
        out = [
            self.initial + slope * (_ramp_integral(x0, a, N, ops) - _ramp_integral(x1, a, N, ops))
        ]
        for j in range(1, n + 1):
            d0 = _step_derivative(x0, a, N, j - 1, ops)
            d1 = _step_derivative(x1, a, N, j - 1, ops)
            out.append(slope * (d0 - d1))
        return out

    def derivatives(self, t: float | np.ndarray, n: int) -> np.ndarray:
        """``[r, r', ..., r^(n)]`` at ``t``: shape ``(n+1,)``, or ``(n+1, len(t))`` for an array."""
        return _stack(self._eval(_time(t), n, _NUMPY), t)

    def casadi(self, t: Any, n: int) -> Any:
        """The same as a CasADi column ``(n+1, 1)`` in the symbol ``t``."""
        return ca.vertcat(*self._eval(t, n, _CASADI))


@dataclass(frozen=True)
class SineSignal:
    """``offset + amplitude sin(2 pi frequency t + phase)``, m; ``frequency`` in Hz.

    Smooth to every order. It starts moving at ``t = 0`` unless ``phase = -pi/2``
    (then ``r'(0) = 0`` and the piston starts at ``offset - amplitude``).
    """

    amplitude: float = 0.005
    frequency: float = 1.0
    phase: float = 0.0
    offset: float = 0.0

    def __post_init__(self) -> None:
        _finite("SineSignal", "amplitude", self.amplitude)
        _positive("SineSignal", "frequency", self.frequency)
        _finite("SineSignal", "phase", self.phase)
        _finite("SineSignal", "offset", self.offset)

    @property
    def start(self) -> float:
        """``r(0)``, m."""
        return float(self.offset + self.amplitude * math.sin(self.phase))

    def _eval(self, t: Any, n: int, ops: _Ops) -> list[Any]:
        _check_order("SineSignal", n)
        w = 2 * math.pi * self.frequency
        arg = w * t + self.phase
        out = [self.offset + self.amplitude * ops.sin(arg)]
        # d^j/dt^j sin(w t + phase) = w^j sin(w t + phase + j pi/2): sin, cos, -sin, -cos
        cycle = (ops.sin, ops.cos, ops.sin, ops.cos)
        signs = (1.0, 1.0, -1.0, -1.0)
        for j in range(1, n + 1):
            out.append(signs[j % 4] * self.amplitude * w**j * cycle[j % 4](arg))
        return out

    def derivatives(self, t: float | np.ndarray, n: int) -> np.ndarray:
        """``[r, r', ..., r^(n)]`` at ``t``: shape ``(n+1,)``, or ``(n+1, len(t))`` for an array."""
        return _stack(self._eval(_time(t), n, _NUMPY), t)

    def casadi(self, t: Any, n: int) -> Any:
        """The same as a CasADi column ``(n+1, 1)`` in the symbol ``t``."""
        return ca.vertcat(*self._eval(t, n, _CASADI))


@dataclass(frozen=True)
class StepSequence:
    """A sequence of filtered steps: ``r`` moves to ``levels[i]`` at ``times[i]`` (s), m.

    Each move is a :class:`StepSignal` of the difference to the level before, with the same
    filter ``(a/(s+a))^N`` of ``rate``, so every derivative up to ``r^(n)`` is continuous and
    ``r`` settles on each level after a few ``1/rate``. ``initial``: ``r`` before the first.
    An experiment that a rig's controller plays (``nhm-sym excite``).
    """

    times: tuple[float, ...]
    levels: tuple[float, ...]
    rate: float = 20.0
    initial: float = 0.0
    order: int | None = None

    def __post_init__(self) -> None:
        times = tuple(float(v) for v in self.times)
        levels = tuple(float(v) for v in self.levels)
        if len(times) != len(levels) or not times:
            raise ParameterError("StepSequence: times and levels must be non-empty and of one "
                                 f"length, got {len(times)} and {len(levels)}")  # fmt: skip
        if any(b <= a for a, b in zip(times, times[1:], strict=False)) or times[0] < 0:
            raise ParameterError(f"StepSequence: times = {times} must increase from >= 0")
        object.__setattr__(self, "times", times)
        object.__setattr__(self, "levels", levels)
        for level in levels:
            _finite("StepSequence", "level", level)
        _check_filtered("StepSequence", 0.0, self.rate, 0.0, self.initial, self.order)

    @property
    def start(self) -> float:
        """``r(0)``, m (a first step at ``t = 0`` has not moved yet)."""
        return float(self.initial)

    def steps(self) -> list[StepSignal]:
        """The moves as steps (the first carries ``initial``)."""
        out, before = [], self.initial
        for i, (t, level) in enumerate(zip(self.times, self.levels, strict=True)):
            out.append(StepSignal(level - before, self.rate, t, self.initial if i == 0 else 0.0,
                                  self.order))  # fmt: skip
            before = level
        return out

    def _eval(self, t: Any, n: int, ops: _Ops) -> list[Any]:
        _check_order("StepSequence", n)
        parts = [s._eval(t, n, ops) for s in self.steps()]
        return [sum(p[j] for p in parts) for j in range(n + 1)]

    def derivatives(self, t: float | np.ndarray, n: int) -> np.ndarray:
        """``[r, r', ..., r^(n)]`` at ``t``: shape ``(n+1,)``, or ``(n+1, len(t))`` for an array."""
        return _stack(self._eval(_time(t), n, _NUMPY), t)

    def casadi(self, t: Any, n: int) -> Any:
        """The same as a CasADi column ``(n+1, 1)`` in the symbol ``t``."""
        return ca.vertcat(*self._eval(t, n, _CASADI))


ReferenceSignal = StepSignal | RampHoldSignal | SineSignal | StepSequence
"""Any of the reference signals."""


def _time(t: float | np.ndarray) -> np.ndarray:
    arr = np.asarray(t, dtype=float)
    if arr.ndim > 1:
        raise ParameterError(f"reference: t must be a scalar or a 1-d array, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ParameterError("reference: t must be finite")
    return arr


def _stack(rows: list[Any], t: float | np.ndarray) -> np.ndarray:
    shape = np.shape(t)
    return np.array([np.broadcast_to(np.asarray(r, dtype=float), shape) for r in rows])

"""How a sampled controller obtains a velocity it does not measure (run side).

Three estimators, each fed the sensors' reading once per sample and returning, per
differenced position, the velocity the controller gets at that sample:

- ``"difference"``: the backward difference ``(y_k - y_{k-1}) / Ts`` of the measured
  position (0 at the first sample);
- ``"filtered"``: that difference through a first-order low-pass of corner ``f_c``,
  discretised exactly for a held input: ``v_k = a v_{k-1} + (1 - a) d_k``,
  ``a = exp(-2 pi f_c Ts)`` (0 at the first sample);
- ``"observer"``: the emitted model-based observer (``nhm_reduced_observer``,
  ``nhm_observer``, derived in :mod:`nhm_sym.observer`) on the measured positions and
  pressures: its estimate for ``t_k`` from the one for ``t_{k-1}`` and the readings of
  both samples.

Both filters default to one bandwidth, :func:`default_bandwidth`, so the comparison
is at equal bandwidths.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np

from ... import checked, generated
from ...errors import DesignError
from ...manifest import FunctionInfo, function_info, load_function, manifest_entry, param_vector
from ...params import Parameters

__all__ = [
    "DEFAULT_BANDWIDTH_RATIO",
    "BackwardDifference",
    "FilteredDifference",
    "ModelObserver",
    "default_bandwidth",
    "estimator",
    "observer_for",
]

DEFAULT_BANDWIDTH_RATIO = 0.05
"""Default bandwidth of the velocity filter and observer over the sample rate (50 Hz at
1 kHz): ``w Ts = 0.31``, so one sample of delay costs 18 deg at the corner and the
observer's RK4 update is within ``(w Ts)^5/120`` of the exact one; above the designs'
tracking loops (tens of Hz). The emitted observer's default ``t_obs = 1/(2 pi f)`` is this rule at
1 kHz (:data:`nhm_sym.observer.DEFAULT_BANDWIDTH`; tests/test_observer.py ties the two)."""


def default_bandwidth(rate: float) -> float:
    """Hz: the velocity estimators' default bandwidth at a sample rate of ``rate`` Hz."""
    return DEFAULT_BANDWIDTH_RATIO * rate


class BackwardDifference:
    """``(y_k - y_{k-1}) / Ts`` per position (0 at the first sample)."""

    def __init__(self, positions: Sequence[str], Ts: float) -> None:
        self.positions, self.Ts = tuple(positions), Ts
        self._prev: Mapping[str, float] | None = None

    def _difference(self, reading: Mapping[str, float]) -> dict[str, float]:
        prev = reading if self._prev is None else self._prev
        self._prev = dict(reading)
        return {y: (reading[y] - prev[y]) / self.Ts for y in self.positions}

    def step(self, reading: Mapping[str, float]) -> dict[str, float]:
        """The velocities for this sample from the sensors' ``reading`` (by channel name)."""
        return self._difference(reading)


class FilteredDifference(BackwardDifference):
    """The backward difference through ``1 / (1 + s / (2 pi corner))``, exact for a held input."""

    def __init__(self, positions: Sequence[str], Ts: float, corner: float) -> None:
        super().__init__(positions, Ts)
        self.a = math.exp(-2 * math.pi * corner * Ts)
        self._v = dict.fromkeys(self.positions, 0.0)

    def step(self, reading: Mapping[str, float]) -> dict[str, float]:
        d = self._difference(reading)
        self._v = {y: self.a * self._v[y] + (1 - self.a) * d[y] for y in self.positions}
        return dict(self._v)


def observer_for(plant: FunctionInfo) -> FunctionInfo:
    """The emitted observer whose measured positions are the plant's positions."""
    roles = dict(zip(plant.inputs[0].elements, plant.inputs[0].roles, strict=True))
    positions = tuple(n for n, r in roles.items() if r in ("position", "piston"))
    for name in generated.names():
        if manifest_entry(name)["source"].startswith("observer"):
            info = function_info(name)
            if info.input("y").elements == positions:
                return info
    raise DesignError(f"no emitted observer measures the positions {positions} of {plant.name}")


class ModelObserver:
    """The emitted observer run once per sample (module docstring); ``bandwidth`` in Hz.

    At the first sample it starts on the measured positions, at rest, with no disturbance
    (the hold's force balance) and returns 0, as the difference does; from then on each
    sample's estimate comes from the previous one and both samples' measurements.
    """

    def __init__(self, plant: FunctionInfo, positions: Sequence[str], Ts: float,
                 bandwidth: float, params: Parameters) -> None:  # fmt: skip
        self.info = observer_for(plant)
        self.positions, self.Ts = tuple(positions), Ts
        self._f = load_function(self.info.name)
        self._y = self.info.input("y").elements
        self._pr = self.info.input("pr").elements
        missing = set(self.positions) - set(self._y)
        if missing:
            raise DesignError(f"{self.info.name} does not observe {sorted(missing)}")
        self.p = param_vector(self.info, params, {"t_obs": 1 / (2 * math.pi * bandwidth)})
        n = len(self._y)
        self._vel = {y: n + i for i, y in enumerate(self._y)}
        self.xhat: np.ndarray | None = None
        self._prev: tuple[np.ndarray, np.ndarray] | None = None

    def step(self, reading: Mapping[str, float]) -> dict[str, float]:
        missing = [k for k in (*self._y, *self._pr) if k not in reading]
        if missing:
            raise DesignError(f"{self.info.name} needs the readings {missing}: not measured")
        y = np.array([reading[k] for k in self._y])
        pr = np.array([reading[k] for k in self._pr])
        if self.xhat is None or self._prev is None:
            self.xhat = np.concatenate([y, np.zeros(2 * len(y))])
            # the one validated call: names the element (dt beyond the RK4 bound, a pressure
            # outside [0, ps], a bad gain) that the per-sample calls would not
            checked.check_inputs(self.info.name, [self.xhat, y, pr, y, pr, [self.Ts], self.p])
        else:
            nxt = self._f(self.xhat, *self._prev, y, pr, self.Ts, self.p)
            nxt = np.asarray(nxt, dtype=float).ravel()
            if np.all(np.isfinite(nxt)):  # a bad sample leaves the observer's state as it was
                self.xhat = nxt
        self._prev = (y, pr)
        return {k: float(self.xhat[self._vel[k]]) for k in self.positions}


def estimator(method: str, plant: FunctionInfo, positions: Sequence[str], Ts: float,
              bandwidth: float | None, params: Parameters
              ) -> BackwardDifference | ModelObserver:  # fmt: skip
    """The velocity estimator ``method`` (``"difference"``, ``"filtered"``, ``"observer"``)
    for the differenced ``positions``; ``bandwidth`` Hz, None: :func:`default_bandwidth`."""
    bw = default_bandwidth(1.0 / Ts) if bandwidth is None else bandwidth
    if method == "difference":
        return BackwardDifference(positions, Ts)
    if method == "filtered":
        return FilteredDifference(positions, Ts, bw)
    if method == "observer":
        return ModelObserver(plant, positions, Ts, bw, params)
    raise DesignError(f"unknown velocity method {method!r}")

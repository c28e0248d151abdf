"""What a rig's controller sees of the plant: noisy, quantized, delayed, held samples.

Pure numpy pieces a sampled loop strings together, each usable and testable alone:

- :class:`Channel` and :class:`SensorSpec`: per signal, its RMS noise, its quantization
  step and whether it is measured at all (a rig rarely has velocity sensors);
- :class:`NoiseSource`: seeded white Gaussian noise, one independent stream per channel;
- :func:`quantize`: an ADC's or encoder's rounding to the nearest multiple of its step;
- :class:`DelayLine`: ``k`` samples of latency;
- :func:`zero_order_hold`: the controller's outputs held between samples.

A measurement is ``quantize(true value + noise, step)``: the converter quantizes the
noisy analog signal, so noise below the step dithers the reading instead of vanishing.
"""

from __future__ import annotations

import math
import zlib
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ...errors import DomainError, ParameterError, ShapeError
from ..scenario import RIG_POSITION_NOISE, RIG_POSITION_RESOLUTION, RIG_PRESSURE_NOISE

__all__ = [
    "Channel",
    "DelayLine",
    "NoiseSource",
    "SensorSpec",
    "quantize",
    "rig_sensors",
    "zero_order_hold",
]


def _nonnegative(what: str, value: float) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ParameterError(f"{what} = {value!r} must be a real number")
    if not (math.isfinite(value) and value >= 0):
        raise ParameterError(f"{what} = {value!r} must be finite and >= 0")
    return float(value)


@dataclass(frozen=True)
class Channel:
    """One sensed signal.

    Attributes
    ----------
    name : str
        The state it reads (``"y1"``, ``"p3"``, ...).
    unit : str
        Its SI unit, which ``noise_rms`` and ``step`` are in.
    noise_rms : float
        RMS of the additive zero-mean white Gaussian noise (its standard deviation), >= 0.
    step : float
        Quantization step, >= 0; 0 is an ideal converter.
    measured : bool
        False: the controller gets no reading of this signal.
    """

    name: str
    unit: str
    noise_rms: float = 0.0
    step: float = 0.0
    measured: bool = True

    def __post_init__(self) -> None:
        object.__setattr__(
            self, "noise_rms", _nonnegative(f"{self.name}.noise_rms", self.noise_rms)
        )
        object.__setattr__(self, "step", _nonnegative(f"{self.name}.step", self.step))


@dataclass(frozen=True)
class SensorSpec:
    """Every channel of a plant's state, in state order, and the seed of their noise."""

    channels: tuple[Channel, ...]
    seed: int = 0

    def __post_init__(self) -> None:
        names = [c.name for c in self.channels]
        if len(set(names)) != len(names):
            raise ParameterError(f"sensor channels must have distinct names, got {names}")
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or self.seed < 0:
            raise ParameterError(f"sensor seed = {self.seed!r} must be an integer >= 0")

    @property
    def measured(self) -> tuple[str, ...]:
        """Names of the measured channels, in order."""
        return tuple(c.name for c in self.channels if c.measured)

    def measure(self, state: Sequence[float] | np.ndarray, noise: NoiseSource) -> np.ndarray:
        """One sample of the measured channels: ``quantize(state + noise, step)``, in order."""
        x = np.asarray(state, dtype=float)
        if x.shape != (len(self.channels),):
            raise ShapeError(
                f"state must have shape ({len(self.channels)},) for channels "
                f"{[c.name for c in self.channels]}, got {x.shape}"
            )
        draws = noise.sample()
        out = [
            quantize(x[i] + draws[c.name], c.step)
            for i, c in enumerate(self.channels)
            if c.measured
        ]
        return np.array(out, dtype=float)


def rig_sensors(
    state_names: Sequence[str], state_units: Sequence[str], seed: int = 0
) -> SensorSpec:
    """Issue 11's rig sensors for a plant's states: positions and chamber pressures only.

    Positions (``x``, ``y1``, ``y2``) read 1 um RMS noise at 1 um resolution, chamber
    pressures (``p1`` .. ``p4``) 0.2 bar RMS (their converter's step is left ideal: a
    16-bit converter's is far below the noise); velocities, bristle and valve states are
    not measured.
    """
    channels = []
    for name, unit in zip(state_names, state_units, strict=True):
        if name in ("x", "y1", "y2"):
            channels.append(Channel(name, unit, RIG_POSITION_NOISE, RIG_POSITION_RESOLUTION))
        elif name in ("p1", "p2", "p3", "p4"):
            channels.append(Channel(name, unit, RIG_PRESSURE_NOISE))
        else:
            channels.append(Channel(name, unit, measured=False))
    return SensorSpec(tuple(channels), seed)


class NoiseSource:
    """Seeded white Gaussian noise, one independent ``numpy.random.Generator`` per channel.

    A channel's stream depends only on the seed and the channel's name (the name's CRC-32
    is the stream's spawn key), so adding, removing or reordering other channels leaves it
    as it was, and a run is reproduced exactly from its seed.
    """

    def __init__(self, spec: SensorSpec) -> None:
        self._rms = {c.name: c.noise_rms for c in spec.channels}
        self._rng = {
            c.name: np.random.default_rng(
                np.random.SeedSequence(spec.seed, spawn_key=(zlib.crc32(c.name.encode()),))
            )
            for c in spec.channels
        }

    def sample(self) -> dict[str, float]:
        """One draw per channel; a noiseless channel draws nothing and reads 0."""
        out: dict[str, float] = {}
        for name, rms in self._rms.items():
            out[name] = float(self._rng[name].normal(0.0, rms)) if rms > 0 else 0.0
        return out

    def draw(self, name: str, n: int) -> np.ndarray:
        """``n`` further draws of one channel (its stream continues where it was)."""
        if name not in self._rms:
            raise ParameterError(f"no sensor channel {name!r}; channels {list(self._rms)}")
        rms = self._rms[name]
        return self._rng[name].normal(0.0, rms, n) if rms > 0 else np.zeros(n)


def quantize(value: float | np.ndarray, step: float) -> np.ndarray | float:
    """``value`` rounded to the nearest multiple of ``step`` (ties to even); ``step`` 0: as is.

    The result is ``step * n`` with ``n`` the nearest integer to ``value / step``: exact
    whenever the step and the multiple are representable (a power-of-two step always).
    """
    step = _nonnegative("quantization step", step)
    x = np.asarray(value, dtype=float)
    q = x if step == 0 else step * np.rint(x / step)
    return float(q) if q.ndim == 0 else q


class DelayLine:
    """``k`` samples of latency: :meth:`push` returns what was pushed ``k`` pushes earlier.

    Until ``k`` samples are in, it returns ``initial`` (what the controller's input
    buffer holds at start); ``k = 0`` passes every sample straight through.
    """

    def __init__(self, k: int, initial: Sequence[float] | np.ndarray) -> None:
        if isinstance(k, bool) or not isinstance(k, int) or k < 0:
            raise ParameterError(f"delay k = {k!r} samples must be an integer >= 0")
        self.k = k
        self._initial = np.array(initial, dtype=float)
        self._buf: deque[np.ndarray] = deque([self._initial.copy() for _ in range(k)])

    def push(self, sample: Sequence[float] | np.ndarray) -> np.ndarray:
        """Enter one sample, get the one ``k`` samples old."""
        s = np.array(sample, dtype=float)
        if s.shape != self._initial.shape:
            raise ShapeError(
                f"delay line sample must have shape {self._initial.shape}, got {s.shape}"
            )
        self._buf.append(s)
        return self._buf.popleft()


def zero_order_hold(t: float | np.ndarray, times: np.ndarray, samples: np.ndarray) -> np.ndarray:
    """The held output at time(s) ``t``: ``samples[j]`` for ``times[j] <= t < times[j + 1]``.

    ``times`` strictly increasing, ``samples`` with one row per time; a time before the
    first sample has no held value and is an error.
    """
    ts, us = np.asarray(times, dtype=float), np.asarray(samples, dtype=float)
    if ts.ndim != 1 or us.shape[:1] != ts.shape or ts.size == 0:
        raise ShapeError(f"need one sample row per time, got times {ts.shape}, samples {us.shape}")
    if np.any(np.diff(ts) <= 0):
        raise DomainError("sample times must be strictly increasing")
    tq = np.asarray(t, dtype=float)
    if np.any(tq < ts[0]) or not np.all(np.isfinite(tq)):
        raise DomainError(f"hold asked at t = {tq.min()!r} s, before the first sample {ts[0]!r} s")
    j = np.searchsorted(ts, tq, side="right") - 1
    return np.asarray(us[j])

"""What a rig engineer reads off a run besides its errors: jitter, ripple, limit cycles, saturation.

Pure functions of one uniformly sampled signal (times ``t`` in s, values in SI units),
so a continuous run sampled on its output grid and a sampled loop's controller outputs
are read the same way. Everything but the saturation time looks at the **last window**
(1 s by default): the last ``round(window / dt)`` samples, the whole run if shorter.

Spectra are Hann-windowed periodograms of the linearly detrended window; the dominant
frequency is the highest bin above DC, refined by a parabola through the logarithm of
the peak bin and its neighbours (a fraction of a bin, ``1 / window`` Hz).

A limit cycle is told from a loop's filtered response to noise by the line's sharpness
(:func:`limit_cycle`): a self-sustained oscillation is a deterministic line, whose power a
periodogram concentrates into its main lobe however long the record, so that against the
continuum around it the line's contrast grows with the record's length; noise through the
loop is a band whose periodogram, bin by bin, is a random draw about a smooth spectrum, so
that the continuum next to the band's highest bin holds about as much power as the bin's
own lobe, whatever the record's length. A slow loop's noise band of a few hertz passes in a
one-second window for a line (its five-bin lobe holds most of the power); the line test
reads the longer :data:`LINE_WINDOW`, where the band spreads over its width and a line does
not.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import DomainError, ParameterError, ShapeError

__all__ = [
    "Jitter",
    "LimitCycle",
    "Ripple",
    "dominant_frequency",
    "LINE_CONTRAST",
    "LINE_RING",
    "LINE_WINDOW",
    "last_window",
    "limit_cycle",
    "line_contrast",
    "pressure_ripple",
    "spool_jitter",
    "time_in_saturation",
]

WINDOW = 1.0
"""s: the window the oscillation metrics look at, the end of the run."""
UNIFORM_REL = 1e-6
"""Sample spacings may differ by this fraction of the mean (grid rounding), no more: the
spectrum assumes uniform samples."""
PEAK_BINS = 2
"""Half-width, in bins, of the Hann window's main lobe: the power of a pure tone between
bins lies within +-2 bins of its peak."""
PEAK_FRACTION = 0.5
"""A limit cycle's fundamental holds at least this fraction of the detrended power (a
sine all of it, a square wave 8/pi^2 = 0.81; white noise about 5 bins' worth)."""
SUSTAIN_RATIO = 0.5
"""A limit cycle is sustained: the second half's standard deviation is at least this
fraction of the first half's (a decaying transient loses more)."""
MIN_PERIODS = 3
"""A limit cycle completes at least this many periods in the window (slower is drift)."""
LINE_WINDOW = 2.0
"""s: the record the line test reads (the end of the run, the whole run if shorter, never
less than the window the other tests read). Twice the window: a line's lobe is half as wide
in hertz, a noise band's continuum the same, and a 3 s run keeps its first second for the
step's or the sine's start."""
LINE_RING = (3, 10)
"""Bins, on either side of a line's peak bin, of the continuum it is compared with: from
just outside the Hann main lobe (+-2 bins, :data:`PEAK_BINS`; a tone's first sidelobe is
31 dB down) to 10 bins, 5 Hz at :data:`LINE_WINDOW`, local enough that a spectrum falling
with frequency (a loop's noise band) is compared with its own level there."""
LINE_CONTRAST = 30.0
"""A limit cycle's line holds at least this many times the power that the continuum around
it (the mean over :data:`LINE_RING`) puts into as many bins as the line's lobe. Noise has a
contrast about 1 at a bin drawn at random and a few at its highest; seeded noise through
second-order filters of a slow loop's bandwidth (10-25 rad/s, damping 0.5-1, also less
itself half a second earlier, as a sine's error is read) stays below half of it
(tests/test_oscillation.py), and the rig table's genuine cycles, the weakest a friction
cycle with harmonics and the rig's noise on it, stay above it
(tests/test_limit_cycle_truths.py). What it cannot tell: a cycle inside the noise's own band
whose power is less than this many times the noise's there."""
STILL_REL = 1e-12
"""A window whose detrended residual is within this fraction of its largest value is still:
what is left is the rounding of the line fit (thousands of ulp-sized terms), not motion."""
SATURATION_REL = 1e-9
"""Relative slack below the limit still counted as saturated: a law clipped to the limit
returns the limit up to rounding."""


def _signal(t: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
    ts, xs = np.asarray(t, dtype=float), np.asarray(x, dtype=float)
    if ts.ndim != 1 or xs.shape != ts.shape or ts.size < 4:
        raise ShapeError(f"need t and x of one equal length >= 4, got {ts.shape} and {xs.shape}")
    if not (np.all(np.isfinite(ts)) and np.all(np.isfinite(xs))):
        raise DomainError("t and x must be finite")
    dt = np.diff(ts)
    mean = float(np.mean(dt))
    if mean <= 0 or np.max(np.abs(dt - mean)) > UNIFORM_REL * mean:
        raise DomainError(
            f"samples must be uniform and increasing (spacings {dt.min()}..{dt.max()} s)"
        )
    return ts, xs, mean


def last_window(
    t: np.ndarray, x: np.ndarray, window: float = WINDOW
) -> tuple[np.ndarray, np.ndarray, float]:
    """``(t, x, dt)`` of the last ``round(window / dt)`` samples (all of them if fewer)."""
    if not (math.isfinite(window) and window > 0):
        raise ParameterError(f"window = {window!r} s must be > 0")
    ts, xs, dt = _signal(t, x)
    n = min(ts.size, max(4, round(window / dt)))
    return ts[-n:], xs[-n:], dt


def _detrend(x: np.ndarray) -> np.ndarray:
    """``x`` less its least-squares line; exactly zero if that leaves only rounding."""
    idx = np.arange(x.size, dtype=float) - 0.5 * (x.size - 1)
    resid = x - np.mean(x) - idx * (np.dot(idx, x) / np.dot(idx, idx))
    scale = float(np.max(np.abs(x)))
    if float(np.max(np.abs(resid))) <= STILL_REL * scale:
        return np.zeros_like(x)
    return np.asarray(resid)


def _periodogram(x: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    power = np.abs(np.fft.rfft(_detrend(x) * np.hanning(x.size))) ** 2
    return np.fft.rfftfreq(x.size, dt), power


def _peak(freqs: np.ndarray, power: np.ndarray) -> tuple[int, float] | None:
    """Index of the highest bin above DC and its interpolated frequency; None if flat."""
    if power.size < 3 or not np.any(power[1:] > 0):
        return None
    k = 1 + int(np.argmax(power[1:]))
    f = float(freqs[k])
    if 1 <= k < power.size - 1 and np.all(power[k - 1 : k + 2] > 0):
        a, b, c = np.log(power[k - 1 : k + 2])
        denom = a - 2 * b + c
        if denom < 0:
            f += 0.5 * (a - c) / denom * float(freqs[1])
    return k, f


def dominant_frequency(t: np.ndarray, x: np.ndarray, window: float = WINDOW) -> float | None:
    """Hz of the strongest spectral line of the last window; None for a constant (or linear) one."""
    _, xs, dt = last_window(t, x, window)
    peak = _peak(*_periodogram(xs, dt))
    return None if peak is None else peak[1]


@dataclass(frozen=True)
class Jitter:
    """A spool's jitter over the last window, m: sample-to-sample and about its mean.

    ``rms_step`` is the RMS of ``u[k+1] - u[k]``, ``std`` the standard deviation of ``u``,
    ``frequency`` the dominant frequency in Hz (None if the spool is still).
    """

    rms_step: float
    std: float
    frequency: float | None


def spool_jitter(t: np.ndarray, u: np.ndarray, window: float = WINDOW) -> Jitter:
    """:class:`Jitter` of a spool (command or position) signal.

    The steps are the window's ``n`` changes, the first from the sample before the window
    (``n - 1`` if the window is the whole run): one step per sample of the window.
    """
    _, us, _ = last_window(t, u, window)
    _, full, _ = _signal(t, u)
    steps = np.diff(full[-us.size - 1 :])
    return Jitter(
        rms_step=float(np.sqrt(np.mean(steps**2))),
        std=float(np.std(us)),
        frequency=dominant_frequency(t, u, window),
    )


@dataclass(frozen=True)
class Ripple:
    """A pressure's ripple over the last window, Pa: peak to peak and standard deviation."""

    peak_to_peak: float
    std: float


def pressure_ripple(t: np.ndarray, p: np.ndarray, window: float = WINDOW) -> Ripple:
    """:class:`Ripple` of a chamber pressure."""
    _, ps, _ = last_window(t, p, window)
    return Ripple(float(np.ptp(ps)), float(np.std(ps)))


def line_contrast(
    t: np.ndarray, x: np.ndarray, frequency: float, line_window: float = LINE_WINDOW
) -> float:
    """The sharpness of the line at ``frequency`` (Hz) over the last ``line_window``: the
    power within ``+-PEAK_BINS`` of its peak bin (the highest of the three bins nearest
    ``frequency``) over ``2 PEAK_BINS + 1`` times the mean power of the bins
    :data:`LINE_RING` away on either side (those above DC and below Nyquist). ``inf`` where
    that continuum is empty or holds no power (a pure tone's sidelobes rounded to zero)."""
    if not (math.isfinite(frequency) and frequency > 0):
        raise ParameterError(f"line frequency = {frequency!r} Hz must be > 0")
    _, xs, dt = last_window(t, x, line_window)
    freqs, power = _periodogram(xs, dt)
    centre = round(frequency / float(freqs[1]))
    lo, hi = max(1, centre - 1), min(power.size - 1, centre + 1)
    if lo > hi:
        return math.inf
    k = lo + int(np.argmax(power[lo : hi + 1]))
    lobe = float(np.sum(power[max(1, k - PEAK_BINS) : k + PEAK_BINS + 1]))
    near, far = LINE_RING
    ring = [j for j in (*range(k - far, k - near + 1), *range(k + near, k + far + 1))
            if 1 <= j < power.size]  # fmt: skip
    continuum = float(np.mean(power[ring])) * (2 * PEAK_BINS + 1) if ring else 0.0
    return lobe / continuum if continuum > 0 else math.inf


@dataclass(frozen=True)
class LimitCycle:
    """The verdict of :func:`limit_cycle` and what it rests on.

    ``amplitude`` is the detrended window's standard deviation (signal units),
    ``peak_fraction`` the fundamental's share of its power, ``sustain`` the second half's
    standard deviation over the first half's, ``frequency`` the dominant line in Hz,
    ``contrast`` its :func:`line_contrast` over the line window (NaN where there is no line).
    """

    present: bool
    frequency: float | None
    amplitude: float
    peak_fraction: float
    sustain: float
    contrast: float = math.nan


def limit_cycle(
    t: np.ndarray,
    x: np.ndarray,
    threshold: float,
    window: float = WINDOW,
    line_window: float = LINE_WINDOW,
) -> LimitCycle:
    """Whether the last window holds a sustained periodic oscillation above ``threshold``.

    The rule: all of (1) the detrended window's standard deviation exceeds ``threshold``;
    (2) a spectral line: the ``+-PEAK_BINS`` around the highest bin hold at least
    ``PEAK_FRACTION`` of the power; (3) at least ``MIN_PERIODS`` periods in the window;
    (4) sustained: the second half's standard deviation is at least ``SUSTAIN_RATIO`` of
    the first half's; (5) a line, not a band: over the last ``line_window`` (at least
    ``window``) its :func:`line_contrast` is at least :data:`LINE_CONTRAST`. White noise
    fails (2), a decaying transient (4), a drift (3), noise a loop filters into a narrow
    band (a slow loop's response to its sensors' noise) (5).
    """
    if not (math.isfinite(threshold) and threshold > 0):
        raise ParameterError(f"limit-cycle threshold = {threshold!r} must be > 0")
    if not (math.isfinite(line_window) and line_window > 0):
        raise ParameterError(f"limit-cycle line window = {line_window!r} s must be > 0")
    ts, xs, dt = last_window(t, x, window)
    freqs, power = _periodogram(xs, dt)
    resid = _detrend(xs)
    amplitude = float(np.std(resid))
    half = xs.size // 2
    first, second = float(np.std(resid[:half])), float(np.std(resid[half:]))
    sustain = second / first if first > 0 else 0.0
    peak = _peak(freqs, power)
    if peak is None:
        return LimitCycle(False, None, amplitude, 0.0, sustain)
    k, f = peak
    fraction = float(np.sum(power[max(0, k - PEAK_BINS) : k + PEAK_BINS + 1]) / np.sum(power))
    span = ts[-1] - ts[0] + dt
    present = (
        amplitude > threshold
        and fraction >= PEAK_FRACTION
        and f * span >= MIN_PERIODS
        and sustain >= SUSTAIN_RATIO
    )
    contrast = line_contrast(t, x, f, max(line_window, window)) if f > 0 else math.nan
    present = present and contrast >= LINE_CONTRAST
    return LimitCycle(bool(present), f, amplitude, fraction, sustain, contrast)


def time_in_saturation(t: np.ndarray, u: np.ndarray, limit: float) -> float:
    """s the held signal spends at ``|u| >= limit`` over the whole run.

    Each sample holds until the next (a zero-order hold), so the time is the sum of the
    intervals ``[t_k, t_k+1)`` whose start sample is at the limit (``SATURATION_REL``).
    """
    if not (math.isfinite(limit) and limit > 0):
        raise ParameterError(f"saturation limit = {limit!r} must be > 0")
    ts, us, _ = _signal(t, u)
    at = np.abs(us[:-1]) >= limit * (1 - SATURATION_REL)
    return float(np.sum(np.diff(ts)[at]))

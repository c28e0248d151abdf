"""Rig metrics on synthetic signals whose answers are known in closed form."""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.signal

from nhm_sym.errors import DomainError, ParameterError, ShapeError
from nhm_sym.experiments.oscillation import (
    LINE_CONTRAST,
    MIN_PERIODS,
    PEAK_FRACTION,
    SUSTAIN_RATIO,
    WINDOW,
    dominant_frequency,
    last_window,
    limit_cycle,
    line_contrast,
    pressure_ripple,
    spool_jitter,
    time_in_saturation,
)

FS = 1000.0
"""Hz: the rig's sample rate."""
T = np.arange(3000) / FS
"""A 3 s run; its last second is samples 2000..2999."""
EXACT = 1e-12
"""Relative tolerance of sums over whole periods of a sampled sine (closed forms exact in
exact arithmetic; a few thousand rounded terms)."""
FREQ_TOL = 0.05
"""Hz: the interpolated peak of a Hann periodogram of 1 s lies within 0.05 bin of a pure
tone between bins (bias of the parabola on the log lobe)."""
DETREND_TOL = 1e-5
"""Relative: a least-squares line removes a sine's small projection on a ramp (first order
in 1 / (2 pi f window) in the slope, second order in the standard deviation)."""
SIGMAS = 5.0
"""Statistical tests: this many standard errors (seeded)."""
NOISY_FREQ_TOL = 0.5
"""Hz: half a bin of the one-second window: noise inside a line's band moves its
interpolated peak by a fraction of a bin."""
NOISE_CONTRAST_MARGIN = 0.5
"""The largest line contrast of the seeded noise bands below is held to this fraction of
:data:`LINE_CONTRAST`: the threshold sits clear of the noise, not at its last draw."""
SLOW_LOOPS = (10.0, 17.5, 25.0)
"""rad/s: the slow corners' loop gains ``L`` (the gain rule's 4.5-25 1/s at the range's slow
valves and rates, where the noise-made cycles were flagged), the noise filters' poles."""
NOISE_SEEDS = range(60)
"""Seeds of each noise band: enough that the one-second rule alone flags dozens of them."""


def _sine(f: float, a: float) -> np.ndarray:
    return a * np.sin(2 * math.pi * f * T)


def test_last_window_is_the_last_second() -> None:
    t, x, dt = last_window(T, T)
    assert (t.size, t[0], t[-1], x[0]) == (1000, 2.0, 2.999, 2.0)
    assert dt == pytest.approx(1e-3)
    assert last_window(T[:500], T[:500])[0].size == 500  # shorter run: all of it


@pytest.mark.parametrize("f", [47.0, 120.0, 372.0])
def test_jitter_of_a_sine_over_whole_periods(f: float) -> None:
    a = 30e-6
    j = spool_jitter(T, _sine(f, a))
    # over whole periods, mean sin^2 = 1/2 and the step's RMS is 2 a sin(pi f / fs) / sqrt 2
    assert j.std == pytest.approx(a / math.sqrt(2), rel=EXACT)
    assert j.rms_step == pytest.approx(math.sqrt(2) * a * math.sin(math.pi * f / FS), rel=EXACT)
    assert j.frequency == pytest.approx(f, abs=1e-6)  # on a bin: the parabola adds rounding


def test_jitter_of_white_noise() -> None:
    sigma = 1e-6
    u = 5e-4 + np.random.default_rng(4).normal(0, sigma, T.size)
    j = spool_jitter(T, u)
    n = 1000
    assert abs(j.std / sigma - 1) < SIGMAS / math.sqrt(2 * n)
    # differences of white noise: variance 2 sigma^2, correlated neighbours (lag-1 -1/2)
    assert abs(j.rms_step / (math.sqrt(2) * sigma) - 1) < SIGMAS * math.sqrt(1.5 / n) / 2


@pytest.mark.parametrize("f", [20.3, 47.6, 259.25])
def test_dominant_frequency_between_bins(f: float) -> None:
    x = _sine(f, 1.0) + 0.3 * _sine(3.1 * f, 1.0) + 0.01 * T  # a harmonic and a drift
    got = dominant_frequency(T, x)
    assert got is not None and abs(got - f) < FREQ_TOL


def test_dominant_frequency_of_a_still_signal_is_none() -> None:
    assert dominant_frequency(T, np.full(T.size, 3.0)) is None
    assert dominant_frequency(T, 2.0 * T) is None  # a ramp detrends to nothing
    assert spool_jitter(T, np.full(T.size, 1e-4)).frequency is None


def test_pressure_ripple() -> None:
    p0, b = 40e5, 0.5e5
    r = pressure_ripple(T, p0 + _sine(50.0, b))  # samples fall on both peaks (every 5 ms)
    assert r.peak_to_peak == pytest.approx(2 * b, rel=EXACT)
    assert r.std == pytest.approx(b / math.sqrt(2), rel=EXACT)
    step = np.where(T < 2.5, p0, p0 + b)  # a step in the last second: ptp b, std b/2
    r = pressure_ripple(T, step)
    assert r.peak_to_peak == pytest.approx(b, rel=EXACT)
    assert r.std == pytest.approx(b / 2, rel=EXACT)


def test_limit_cycle_detected_on_a_sustained_oscillation() -> None:
    for x in (_sine(47.3, 20e-6), 20e-6 * np.sign(_sine(30.0, 1.0) + 1e-9)):  # sine, square
        lc = limit_cycle(T, 1e-3 + x, threshold=5e-6)
        assert lc.present, lc
        assert lc.peak_fraction > 0.8 and lc.sustain == pytest.approx(1.0, abs=0.05)
    lc = limit_cycle(T, _sine(372.0, 1.0), threshold=0.1)
    assert lc.present and lc.frequency == pytest.approx(372.0, abs=1e-6)
    assert lc.amplitude == pytest.approx(1 / math.sqrt(2), rel=DETREND_TOL)


def test_limit_cycle_rejects_what_is_not_one() -> None:
    rng = np.random.default_rng(5)
    cases = {
        "noise": rng.normal(0, 20e-6, T.size),  # no spectral line
        "decay": _sine(47.3, 1e-3) * np.exp(-3.0 * T),  # a transient dying out
        "small": _sine(47.3, 1e-6),  # below the threshold
        "drift": _sine(1.5, 1e-3),  # 1.5 periods in the window
    }
    for name, x in cases.items():
        lc = limit_cycle(T, x, threshold=5e-6)
        assert not lc.present, (name, lc)
    assert limit_cycle(T, rng.normal(0, 20e-6, T.size), 5e-6).peak_fraction < 0.1


def _band(seed: int, omega: float, damping: float | None, difference: bool) -> np.ndarray:
    """Seeded white noise through a slow second-order filter at 1 kHz, 3 um RMS over the
    last second: ``omega^2 / (s^2 + 2 damping omega s + omega^2)``, or with ``damping``
    None the rig rule's closed loop from sensor noise to output, ``(L s + g) / (s^2 + L s
    + g)``, ``g = L^2 / 4``; ``difference``: less itself half a second earlier over sqrt(2),
    as a 2 Hz sine's error is read (a comb with teeth at 1, 3, 5 ... Hz)."""
    if damping is None:
        num, den = [omega, omega**2 / 4], [1.0, omega, omega**2 / 4]
    else:
        num, den = [omega**2], [1.0, 2 * damping * omega, omega**2]
    b, a = scipy.signal.bilinear(num, den, FS)
    x = scipy.signal.lfilter(b, a, np.random.default_rng(seed).normal(0.0, 1.0, 4000))[1000:]
    if difference:
        lag = round(FS / 2)
        x = np.r_[np.zeros(lag), (x[lag:] - x[:-lag]) / math.sqrt(2)]
    return np.asarray(3e-6 * x / np.std(x[-1000:]))


def test_noise_a_slow_loop_filters_is_no_limit_cycle() -> None:
    """A slow loop's response to its sensors' noise, a band of a few hertz, passes in one
    second for a spectral line; the line test over the longer window tells it from one."""
    line_like = 0
    worst = 0.0
    for omega in SLOW_LOOPS:
        for damping in (0.5, 0.7, 1.0, None):
            for difference in (False, True):
                for seed in NOISE_SEEDS:
                    lc = limit_cycle(T, _band(seed, omega, damping, difference), 1e-6)
                    assert not lc.present, (omega, damping, difference, seed, lc)
                    assert lc.frequency is not None
                    if (lc.amplitude > 1e-6 and lc.peak_fraction >= PEAK_FRACTION
                            and lc.frequency * WINDOW >= MIN_PERIODS
                            and lc.sustain >= SUSTAIN_RATIO):  # fmt: skip
                        line_like += 1  # the one-second rule alone called it a cycle
                        worst = max(worst, lc.contrast)
    assert line_like >= 100  # the test has teeth: the line test is what rejects them
    assert worst < NOISE_CONTRAST_MARGIN * LINE_CONTRAST


@pytest.mark.parametrize(("f", "amplitude"), [(37.0, 20e-6), (4.0, 20e-6), (101.5, 5e-6)])
def test_a_sine_in_noise_is_still_a_limit_cycle(f: float, amplitude: float) -> None:
    """A sustained sine on top of a slow loop's noise band (3 um RMS): above the band
    (37, 101.5 Hz) and inside it (4 Hz, the band's own frequencies)."""
    for seed in range(10):
        noise = _band(seed, 20.0, None, False)
        lc = limit_cycle(T, amplitude * np.sin(2 * math.pi * f * T + 0.3) + noise, 1e-6)
        assert lc.present and lc.frequency == pytest.approx(f, abs=NOISY_FREQ_TOL), (seed, lc)
        assert lc.contrast >= LINE_CONTRAST


def test_line_contrast_of_a_tone_and_of_white_noise() -> None:
    """A tone's lobe against its sidelobes (the Hann window's, 31 dB down at the ring's
    near edge and falling): a hundred times the threshold and more; white noise against
    itself: about 1 at a bin drawn at random (the lobe's five bins against five of the
    same spectrum), averaged over seeds and bins."""
    assert line_contrast(T, _sine(47.3, 1e-6), 47.3) > 100 * LINE_CONTRAST
    rng = np.random.default_rng(7)
    draws = [line_contrast(T, rng.normal(0.0, 1e-6, T.size), f) for f in (50.0, 150.0, 300.0)
             for _ in range(100)]  # fmt: skip
    # the ring's mean over 16 bins against the lobe's 5: the ratio's mean is near 1, its
    # spread a few tenths; SIGMAS standard errors of 300 draws of a spread of 1
    assert abs(float(np.mean(draws)) - 1.0) < SIGMAS / math.sqrt(len(draws))
    with pytest.raises(ParameterError, match="line frequency"):
        line_contrast(T, T, 0.0)


def test_time_in_saturation() -> None:
    limit = 1e-3
    u = np.zeros(T.size)
    u[100:300] = limit
    u[2000:2050] = -limit
    assert time_in_saturation(T, u, limit) == pytest.approx(0.25, rel=EXACT)
    # a clipped 10 Hz sine of twice the limit: saturated where |sin| >= 1/2, i.e. at the
    # samples k * 3.6 deg with k = 9..41 of each half period, 33 of them, 60 half periods
    clipped = np.clip(_sine(10.0, 2 * limit), -limit, limit)
    assert time_in_saturation(T, clipped, limit) == pytest.approx(60 * 33 / FS, rel=EXACT)
    assert time_in_saturation(T, 0.999 * u, limit) == 0.0


def test_bad_input_is_named() -> None:
    with pytest.raises(ShapeError, match="equal length"):
        spool_jitter(T, T[:-1])
    with pytest.raises(DomainError, match="uniform"):
        pressure_ripple(T**2, T)
    with pytest.raises(DomainError, match="finite"):
        spool_jitter(T, np.full(T.size, math.nan))
    with pytest.raises(ParameterError, match="threshold"):
        limit_cycle(T, T, threshold=0.0)
    with pytest.raises(ParameterError, match="window"):
        last_window(T, T, window=-1.0)
    with pytest.raises(ParameterError, match="line window"):
        limit_cycle(T, T, threshold=1.0, line_window=math.nan)
    with pytest.raises(ParameterError, match="limit"):
        time_in_saturation(T, T, limit=math.inf)

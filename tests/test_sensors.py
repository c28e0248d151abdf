"""The rig's signal pieces: noise as configured, quantization and delay exact, the hold."""

from __future__ import annotations

import math

import numpy as np
import pytest

from nhm_sym.errors import DomainError, ParameterError, ShapeError
from nhm_sym.plant import nhm_plant
from nhm_sym.sim.sampled.sensors import (
    RIG_POSITION_NOISE,
    RIG_POSITION_RESOLUTION,
    RIG_PRESSURE_NOISE,
    Channel,
    DelayLine,
    NoiseSource,
    SensorSpec,
    quantize,
    rig_sensors,
    zero_order_hold,
)

N_DRAWS = 200_000
"""Draws per statistic. For Gaussian noise the sample RMS has relative standard error
1/sqrt(2 N) (0.16 %), the sample mean standard error sigma/sqrt(N)."""
SIGMAS = 5.0
"""Statistical tolerances are this many standard errors: a seeded test, and a wrong RMS
(a variance for a deviation, a factor 2) is off by hundreds of them."""


def _spec(seed: int = 7) -> SensorSpec:
    return SensorSpec(
        (
            Channel("y1", "m", 1e-6, 1e-6),
            Channel("p1", "Pa", 2e4),
            Channel("v1", "m/s", measured=False),
        ),
        seed,
    )


@pytest.mark.parametrize("name", ["y1", "p1"])
def test_noise_rms_and_mean_as_configured(name: str) -> None:
    spec = _spec()
    rms = {c.name: c.noise_rms for c in spec.channels}[name]
    e = NoiseSource(spec).draw(name, N_DRAWS)
    got = math.sqrt(float(np.mean(e**2)))
    assert abs(got / rms - 1) < SIGMAS / math.sqrt(2 * N_DRAWS), got
    assert abs(float(np.mean(e))) < SIGMAS * rms / math.sqrt(N_DRAWS)


def test_noise_is_reproducible_per_seed_and_channel() -> None:
    a, b = NoiseSource(_spec(7)), NoiseSource(_spec(7))
    np.testing.assert_array_equal(a.draw("y1", 1000), b.draw("y1", 1000))
    assert not np.array_equal(
        NoiseSource(_spec(8)).draw("y1", 1000), NoiseSource(_spec(7)).draw("y1", 1000)
    )
    # a channel's stream depends on its name only: another channel set leaves it as it was
    alone = NoiseSource(SensorSpec((Channel("y1", "m", 1e-6),), 7)).draw("y1", 1000)
    np.testing.assert_array_equal(alone, NoiseSource(_spec(7)).draw("y1", 1000))
    # channels are independent streams
    src = NoiseSource(SensorSpec((Channel("a", "1", 1.0), Channel("b", "1", 1.0)), 3))
    corr = np.corrcoef(src.draw("a", N_DRAWS), src.draw("b", N_DRAWS))[0, 1]
    assert abs(corr) < SIGMAS / math.sqrt(N_DRAWS)
    assert np.all(NoiseSource(_spec()).draw("v1", 10) == 0.0)  # a noiseless channel


def test_measure_is_quantized_noisy_state_of_measured_channels() -> None:
    spec = _spec()
    noise, replay = NoiseSource(spec), NoiseSource(spec)
    state = np.array([3.3e-3, 4.0e6, 0.2])
    for _ in range(100):
        got = spec.measure(state, noise)
        draws = replay.sample()
        assert got.shape == (2,)  # v1 is not measured
        assert got[0] == quantize(state[0] + draws["y1"], 1e-6)
        assert got[1] == state[1] + draws["p1"]
    with pytest.raises(ShapeError, match="shape"):
        spec.measure([1.0, 2.0], noise)


def test_quantization_is_exact() -> None:
    step = 2.0**-20  # a power-of-two step: every multiple and half-offset is exact in binary
    k = np.arange(-5000, 5000, dtype=float)
    offsets = np.array([-0.4999, -0.25, 0.0, 0.125, 0.4999])
    for f in offsets:
        np.testing.assert_array_equal(quantize((k + f) * step, step), k * step)
    # ties go to the even multiple (numpy's rint)
    np.testing.assert_array_equal(
        quantize(np.array([0.5, 1.5, -2.5]) * step, step), [0.0, 2 * step, -2 * step]
    )
    # a decimal step: the nearest multiple, within half a step
    rng = np.random.default_rng(0)
    x = rng.uniform(-0.1, 0.1, 10_000)
    q = quantize(x, 1e-6)
    n = q / 1e-6
    assert np.all(np.abs(n - np.rint(n)) < 1e-6) and np.all(np.abs(q - x) <= 0.5e-6 * (1 + 1e-9))
    assert quantize(0.123, 0.0) == 0.123
    with pytest.raises(ParameterError, match="quantization step"):
        quantize(1.0, -1e-6)


@pytest.mark.parametrize("k", [0, 1, 3])
def test_delay_line_shifts_by_exactly_k_samples(k: int) -> None:
    line = DelayLine(k, initial=[-1.0, -2.0])
    inputs = np.arange(40.0).reshape(20, 2)
    out = np.array([line.push(s) for s in inputs])
    np.testing.assert_array_equal(out[k:], inputs[: len(inputs) - k])
    np.testing.assert_array_equal(out[:k], np.tile([-1.0, -2.0], (k, 1)))
    with pytest.raises(ShapeError):
        line.push([1.0])
    with pytest.raises(ParameterError, match="delay"):
        DelayLine(-1, [0.0])


def test_zero_order_hold() -> None:
    ts = np.arange(5) * 1e-3
    us = np.column_stack([np.arange(5.0), -np.arange(5.0)])
    t = np.array([0.0, 0.4e-3, 0.999e-3, 1e-3, 3.5e-3, 10e-3])
    np.testing.assert_array_equal(zero_order_hold(t, ts, us)[:, 0], [0, 0, 0, 1, 3, 4])
    with pytest.raises(DomainError, match="before the first sample"):
        zero_order_hold(-1e-4, ts, us)
    with pytest.raises(DomainError, match="increasing"):
        zero_order_hold(0.0, ts[::-1], us)
    with pytest.raises(ShapeError):
        zero_order_hold(0.0, ts, us[:3])


def test_rig_sensors_measure_positions_and_pressures_only() -> None:
    plant = nhm_plant("lugre", valve=True)
    spec = rig_sensors(plant.state_names, plant.state_units, seed=1)
    assert spec.measured == ("x", "y1", "y2", "p3", "p4", "p1", "p2")
    ch = {c.name: c for c in spec.channels}
    assert (ch["y1"].noise_rms, ch["y1"].step) == (RIG_POSITION_NOISE, RIG_POSITION_RESOLUTION)
    assert ch["p1"].noise_rms == RIG_PRESSURE_NOISE and ch["p1"].unit == "Pa"
    assert not ch["v1"].measured and not ch["xv1"].measured


def test_bad_specs_name_the_element() -> None:
    with pytest.raises(ParameterError, match="y1.noise_rms"):
        Channel("y1", "m", noise_rms=-1.0)
    with pytest.raises(ParameterError, match="y1.step"):
        Channel("y1", "m", step=math.nan)
    with pytest.raises(ParameterError, match="distinct"):
        SensorSpec((Channel("y1", "m"), Channel("y1", "m")))
    with pytest.raises(ParameterError, match="seed"):
        SensorSpec((), seed=-1)
    with pytest.raises(ParameterError, match="no sensor channel"):
        NoiseSource(_spec()).draw("q", 1)

"""The rig scenario: its checks, its presets, the sensors it puts on a plant's states.

References: the issue's numbers for the ``rig`` preset, and numpy's own statistics of
the readings (seeded) for the noise and the quantization.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from nhm_sym import sim
from nhm_sym.errors import ParameterError
from nhm_sym.sim.sampled.loop import sensors_for
from nhm_sym.sim.sampled.sensors import NoiseSource, SensorSpec
from nhm_sym.sim.scenario import SCENARIOS, Scenario
from nhm_sym.units import BAR

DRAWS = 20000
"""Readings per statistic: the sample standard deviation's own relative spread is
``1 / sqrt(2 N)`` = 0.5 %."""
STD_REL_TOL = 0.03
"""Sample standard deviation against the configured RMS: six times its spread."""
MEAN_TOL_SIGMAS = 5.0
"""Sample mean within this many standard errors of the true value (noise is zero-mean)."""


def test_ideal_is_the_continuous_loop() -> None:
    s = SCENARIOS["ideal"]
    assert not s.sampled and not s.valve and s.delay_samples == 0
    assert s == Scenario()


def test_rig_preset_is_the_issue_rig() -> None:
    s = SCENARIOS["rig"]
    assert s.control_rate == 1000.0 and s.delay_samples == 1
    assert (s.valve, s.valve_bandwidth, s.valve_damping) == (True, 80.0, 0.7)
    assert (s.position_noise, s.position_resolution) == (1e-6, 1e-6)
    assert s.pressure_noise == pytest.approx(0.2 * BAR) and not s.velocity_sensors


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"control_rate": -1.0}, "control_rate"),
        ({"control_rate": 1.0}, "fewer than 4 samples"),
        ({"delay_samples": 1}, "need a sampled controller"),
        ({"control_rate": 1e3, "delay_samples": -1}, "delay_samples"),
        ({"control_rate": 1e3, "delay_samples": 1.5}, "delay_samples"),
        ({"control_rate": 1e3, "position_noise": -1e-6}, "position_noise"),
        ({"control_rate": 1e3, "pressure_resolution": math.nan}, "pressure_resolution"),
        ({"velocity_sensors": False}, "need a sampled controller"),
        ({"control_rate": 1e3, "seed": -2}, "seed"),
        ({"valve_bandwidth": 80.0}, "need valve=True"),
        ({"valve": True, "valve_bandwidth": 0.0}, "valve_bandwidth"),
        ({"control_rate": 1e3, "interval_integrator": "rk4"}, "interval_integrator"),
        ({"interval_integrator": "ros2"}, "set control_rate"),
        ({"control_rate": 1e3, "interval_integrator": "ros2", "fixed_step": 0.0}, "fixed_step"),
        ({"control_rate": 1e3, "fixed_step": math.inf}, "fixed_step"),
    ],
)
def test_bad_scenarios_are_refused(kwargs: dict[str, object], match: str) -> None:
    with pytest.raises(ParameterError, match=match):
        Scenario(**kwargs)  # type: ignore[arg-type]


def _rig_sensors(plant: str) -> tuple[tuple[str, ...], SensorSpec]:
    port = sim.function_info(plant).inputs[0]
    return port.elements, sensors_for(port.elements, port.units, port.roles, SCENARIOS["rig"])


def test_rig_measures_positions_and_pressures_only() -> None:
    names, spec = _rig_sensors("nhm_plant_lugre_valve")
    assert spec.measured == ("x", "y1", "y2", "p3", "p4", "p1", "p2")
    assert len(names) == 16


def test_noise_statistics_as_configured() -> None:
    """Readings of a still state: zero-mean, the configured RMS, the same again from the seed."""
    names, spec = _rig_sensors("nhm_reduced_plant_lugre_valve")
    state = np.array([2.5e-3, 0.0, 3.1e6, 4.7e6, 0.0, 0.0, 0.0])
    assert names == ("y1", "v1", "p3", "p1", "s1", "xv1", "dxv1")
    noise = NoiseSource(spec)
    reads = np.array([spec.measure(state, noise) for _ in range(DRAWS)])
    again = NoiseSource(spec)
    assert np.array_equal(reads[:50], [spec.measure(state, again) for _ in range(50)])
    # y1 = quantize(y + n, 1 um): the noise's variance plus the rounding's step^2 / 12
    rms = {"y1": math.sqrt(1e-12 + 1e-12 / 12), "p3": 0.2 * BAR, "p1": 0.2 * BAR}
    for j, (name, value) in enumerate((("y1", state[0]), ("p3", state[2]), ("p1", state[3]))):
        col = reads[:, j]
        assert np.std(col) == pytest.approx(rms[name], rel=STD_REL_TOL)
        assert abs(np.mean(col) - value) < MEAN_TOL_SIGMAS * rms[name] / math.sqrt(DRAWS)
    # the channels' streams are independent: the pressures' correlation is noise-sized
    assert abs(np.corrcoef(reads[:, 1], reads[:, 2])[0, 1]) < MEAN_TOL_SIGMAS / math.sqrt(DRAWS)


def test_quantization_is_exact() -> None:
    """Every position reading is an exact multiple of a power-of-two step."""
    step = 2.0**-20  # about 1 um, exactly representable, so are its multiples here
    s = Scenario(control_rate=1e3, position_noise=1e-6, position_resolution=step)
    port = sim.function_info("nhm_reduced_plant").inputs[0]
    spec = sensors_for(port.elements, port.units, port.roles, s)
    noise = NoiseSource(spec)
    state = np.array([1.234567e-3, 0.01, 3e6, 4e6])
    y = np.array([spec.measure(state, noise)[0] for _ in range(2000)])
    n = y / step
    assert np.array_equal(n, np.round(n))
    assert np.max(np.abs(y - state[0])) < 6e-6 + step  # noise within 6 sigma, plus the rounding
    assert len(np.unique(y)) > 5  # the noise dithers the reading over several steps


def test_cli_scenario_names_are_the_presets() -> None:
    from nhm_sym.reporting.scenario_args import INTERVAL_NAMES, SCENARIO_NAMES
    from nhm_sym.sim.scenario import INTERVAL_INTEGRATORS

    assert set(SCENARIO_NAMES) == set(SCENARIOS)
    assert INTERVAL_NAMES == INTERVAL_INTEGRATORS


def test_cli_simulate_rig_with_ros2(capsys: pytest.CaptureFixture[str]) -> None:
    from nhm_sym.cli import main

    argv = ["simulate", "--scenario", "rig", "--plant", "reduced_lugre", "--design",
            "ours_rig_reduced", "--leakage", "0", "--t-end", "0.05", "--interval", "ros2",
            "--fixed-step", "2.5e-4"]  # fmt: skip
    assert main(argv) == 0
    assert "sampled ros2" in capsys.readouterr().out


def test_cli_simulate_rig(capsys: pytest.CaptureFixture[str]) -> None:
    from nhm_sym.cli import main

    argv = ["simulate", "--scenario", "rig", "--plant", "reduced_lugre", "--design",
            "ours_reduced", "--leakage", "0", "--t-end", "0.05", "--delay-samples", "2",
            "--valve-bandwidth", "150", "--seed", "3"]  # fmt: skip
    assert main(argv) == 0
    out = capsys.readouterr().out
    assert "nhm_reduced_plant_lugre_valve" in out and "sampled" in out


def test_cli_options_override_the_preset() -> None:
    import argparse

    from nhm_sym.reporting.scenario_args import add_scenario_arguments, scenario_options

    p = argparse.ArgumentParser()
    add_scenario_arguments(p)
    opts = scenario_options(p.parse_args(["--scenario", "rig", "--no-noise", "--no-valve",
                                          "--sample-rate", "2000"]))  # fmt: skip
    s = replace(SCENARIOS[opts.pop("preset")], **opts)
    assert s.control_rate == 2000.0 and s.delay_samples == 1 and not s.valve
    assert (s.position_noise, s.position_resolution, s.pressure_noise) == (0.0, 0.0, 0.0)
    assert not s.velocity_sensors

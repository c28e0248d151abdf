"""The valve range's measurements (nhm_sym.experiments.valve_range) against signals built to
known values, its bad input, and the margins at one corner against the analysis' own."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from nhm_sym.errors import ParameterError
from nhm_sym.experiments import valve_range as vr
from nhm_sym.sim.result import SimulationResult, SolverStats

RATE = 1000.0
"""Hz: the synthetic runs' sample rate (a 2 Hz sine is 500 samples)."""
NOISE = 1e-6
"""m RMS: the synthetic spool's white noise."""
NOISE_REL = 0.1
"""Relative: a standard deviation estimated from 1000 draws is within 3 of its own relative
spread (1/sqrt(2000) = 2.2 %) of the truth."""
WINDOW_REL = 1e-3
"""Relative: an RMS over 2 s + one sample of a 2 Hz sine against amplitude/sqrt(2)."""


def _run(
    y_minus_r: np.ndarray, r: np.ndarray, spool: np.ndarray, t: np.ndarray
) -> SimulationResult:
    z = np.zeros_like(t)
    states = np.column_stack([r + y_minus_r, z, np.full_like(t, 3e6), np.full_like(t, 4e6), z,
                              spool, z])  # fmt: skip
    names = {"states": ("y1", "v1", "p3", "p1", "s1", "xv1", "dxv1"), "estimates": ("Qhat1",),
             "inputs": ("u1",), "errors": (), "virtual": (), "reference": ("r_d0",)}  # fmt: skip
    units = {"states": ("m", "m/s", "Pa", "Pa", "m", "m", "m/s"), "estimates": ("m/s",),
             "inputs": ("m",), "errors": (), "virtual": (), "reference": ("m",)}  # fmt: skip
    return SimulationResult(
        t=t, states=states, estimates=z[:, None], inputs=spool[:, None],
        errors=np.zeros((len(t), 0)), virtual=np.zeros((len(t), 0)), reference=r[:, None],
        names=names, units=units, stop_reason=None, stop_time=None,
        stats=SolverStats(0, 0, 0, 0.0),
    )  # fmt: skip


def _sine_run(cycle: float = 0.0, rate: float = RATE) -> tuple[SimulationResult, float]:
    """A 2 Hz sine tracked with a locked error of 40 um amplitude, the spool its periodic
    motion plus white noise; ``cycle``: a 37 Hz oscillation (m) on the error, not locked."""
    t = np.arange(round(vr.T_END * rate) + 1) / rate
    w = 2 * math.pi * 2.0
    r = 0.005 * np.sin(w * t)
    err = 40e-6 * np.sin(w * t + 0.3) + cycle * np.sin(2 * math.pi * 37.0 * t)
    noise = np.random.default_rng(4).normal(0.0, NOISE, t.size)
    spool = 3e-4 * np.cos(w * t) + 5e-5 * np.cos(3 * w * t) + noise
    return _run(err, r, spool, t), 40e-6 / math.sqrt(2)


def test_a_sine_is_measured_as_constructed() -> None:
    corner = vr.Corner(80.0, RATE, 1, "sine 5 mm 2 Hz")
    run, rms = _sine_run()
    m = vr.corner_metrics("ours_rig_reduced", corner, run)
    assert m.rms_error == pytest.approx(rms, rel=WINDOW_REL)
    # what does not repeat period to period is the noise alone: its std, and sqrt(2) of it
    # per step (white), though the spool itself swings by 0.3 mm
    assert m.jitter_std == pytest.approx(NOISE, rel=NOISE_REL)
    assert m.jitter_step == pytest.approx(math.sqrt(2) * NOISE, rel=NOISE_REL)
    assert not m.limit_cycle
    assert math.isnan(m.peak_error) and math.isnan(m.settling)
    assert vr.checks(m) == {"jitter": True, "pressures": True, "no limit cycle": True,
                            "rms error": True}  # fmt: skip
    cycling = vr.corner_metrics("ours_rig_reduced", corner, _sine_run(cycle=20e-6)[0])
    assert cycling.limit_cycle and not vr.checks(cycling)["no limit cycle"]


def test_a_step_tracked_exactly_settles_with_its_reference() -> None:
    """``y = r``: no error, and the 2 % band entered when the filtered reference enters it,
    ``1 - e^-x sum_{k<4} x^k/k! = 0.98`` at ``x = a t`` (the reduced design's filter)."""
    ref = vr.REFERENCES["step 10 mm"]
    t = np.arange(round(vr.T_END * RATE) + 1) / RATE
    r = ref.derivatives(t, 3)[0]
    run = _run(np.zeros_like(t), r, np.zeros_like(t), t)
    m = vr.corner_metrics("ours_rig_reduced", vr.Corner(80.0, RATE, 1, "step 10 mm"), run)
    x = brentq(lambda x: 1 - math.exp(-x) * sum(x**k / math.factorial(k) for k in range(4))
               - 0.98, 1.0, 20.0)  # fmt: skip
    assert m.settling == pytest.approx(x / 20.0, abs=1.5 / RATE)
    assert m.peak_error == 0.0 and m.final_error == 0.0
    assert vr.checks(m)["settling"] and vr.checks(m)["peak error"]


@pytest.mark.parametrize(
    ("kw", "match"),
    [({"valve": 0.0}, "valve = 0.0"), ({"rate": float("nan")}, "rate = nan"),
     ({"delay": -1}, "delay = -1"), ({"reference": "ramp"}, "reference = 'ramp'"),
     ({"case": "hot"}, "case = 'hot'")],
)  # fmt: skip
def test_bad_corners_are_named(kw: dict, match: str) -> None:
    args = {"valve": 10.0, "rate": 250.0, "delay": 1, "reference": "step 10 mm"} | kw
    with pytest.raises(ParameterError, match=match):
        vr.Corner(**args)


def test_a_sine_off_the_sample_grid_is_refused() -> None:
    """Its period difference needs a whole number of samples a period (333 Hz: 166.5)."""
    odd = vr.Corner(80.0, 333.0, 1, "sine 5 mm 2 Hz")
    with pytest.raises(ParameterError, match="whole number of samples"):
        vr.corner_metrics("ours_rig_reduced", odd, _sine_run(rate=333.0)[0])


def test_margins_at_the_rig_preset_are_the_analysis_of_the_emitted_law() -> None:
    """At the preset's rig the rule's gains are the emitted defaults: the corner's margins
    are those ``nhm-sym analyze`` reports for the emitted law there."""
    from nhm_sym.analysis.linear import margins
    from nhm_sym.analysis.loopmap import Sampling
    from nhm_sym.reporting.analysis import analyze_hold

    got = vr.corner_margins("ours_rig_reduced", 80.0, 0.7, 1000.0, 1)
    lin = analyze_hold("ours_rig_reduced", Sampling(1000.0, 1, 80.0, 0.7, velocity_sensors=False))
    ms = margins(lin)
    assert got.gain_margin == pytest.approx(min(m.gain for m in ms), rel=1e-9)
    assert got.phase_margin == pytest.approx(min(m.phase for m in ms), rel=1e-9)
    assert got.met


@pytest.mark.parametrize("design", ["ours_rig_reduced", "ours_rig"])
@pytest.mark.parametrize(
    ("valve", "damping", "rate", "delay"),
    [(10.0, 0.9, 250.0, 5), (10.0, 0.5, 5000.0, 1), (20.0, 0.5, 5000.0, 1),
     (150.0, 0.5, 5000.0, 3), (150.0, 0.5, 500.0, 1)],
)  # fmt: skip
def test_the_rule_keeps_the_margins_at_the_ends_of_the_range(
    design: str, valve: float, damping: float, rate: float, delay: int
) -> None:
    """The slowest point, and where docs/valve_range.md found the least margins."""
    m = vr.corner_margins(design, valve, damping, rate, delay)
    assert m.radius <= 1.0 + m.radius_tol
    assert m.gain_margin >= vr.GAIN_MARGIN and m.phase_margin >= vr.PHASE_MARGIN


@pytest.mark.parametrize("design", ["ours_rig_reduced", "ours_rig"])
def test_a_bristle_on_the_circle_does_not_fail_the_margins(design: str) -> None:
    """At 2 kHz the loops' outermost pole is the LuGre bristle at rest, on the unit circle,
    which the eigenvalue solver puts a few ulps either side of 1 (docs/valve_range.md): the
    point meets its margins within the radius' rounding tolerance."""
    m = vr.corner_margins(design, 60.0, 0.5, 2000.0, 3)
    assert abs(m.radius - 1.0) <= m.radius_tol
    assert m.met

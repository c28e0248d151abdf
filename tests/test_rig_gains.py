"""The rig gain rule (nhm_sym.rig_gains) and its application to a run (nhm_sym.sim.gain_rules)."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from nhm_sym import generated, sim
from nhm_sym.errors import ParameterError
from nhm_sym.params import Parameters
from nhm_sym.rig_gains import (
    GUARD_SPEED,
    HYDRAULIC_SEPARATION,
    LEAKAGE_FULL_BELOW,
    LEAKAGE_OFF_ABOVE,
    MASS_SEPARATION,
    PHASE_BUDGET,
    RigLimits,
    hydraulic_frequency,
    loop_bandwidth,
    rig_gains,
)
from nhm_sym.sim.gain_rules import rig_limits, ruled_gains

REL = 1e-12
"""Relative: the rule is a handful of closed-form operations."""


def test_dead_time_of_the_rig_preset() -> None:
    """1 kHz, one sample of delay, 80 Hz valve of damping 0.7: 1.5 ms + 2*0.7/(2 pi 80)."""
    want = 1.5e-3 + 2 * 0.7 / (2 * math.pi * 80.0)
    assert RigLimits().dead_time() == pytest.approx(want, rel=REL)
    assert RigLimits(sample_rate=None, delay=0, valve_bandwidth=None).dead_time() == 0.0


def test_the_binding_limit_sets_the_bandwidth() -> None:
    par = Parameters()
    rig = RigLimits()
    assert loop_bandwidth(rig, par, mass=False) == pytest.approx(
        PHASE_BUDGET / rig.dead_time(), rel=REL
    )
    ideal = RigLimits(sample_rate=None, delay=0, valve_bandwidth=None)
    assert loop_bandwidth(ideal, par, mass=False) == pytest.approx(
        hydraulic_frequency(par) / HYDRAULIC_SEPARATION, rel=REL
    )
    damper = (par.value("d1") + par.value("d2")) / par.value("m")
    assert loop_bandwidth(ideal, par, mass=True) == pytest.approx(damper / MASS_SEPARATION, rel=REL)


def test_faster_rig_faster_loop() -> None:
    slow = rig_gains(RigLimits(sample_rate=1000.0, valve_bandwidth=60.0))["L"]
    fast = rig_gains(RigLimits(sample_rate=5000.0, valve_bandwidth=150.0))["L"]
    assert fast > slow


def test_adaptation_pair_is_critically_damped_at_half_the_loop() -> None:
    """``s^2 + L s + g``: a double root at ``-L/2``, no estimate mode faster or less damped."""
    g = rig_gains(RigLimits())
    roots = np.roots([1.0, g["L"], g["g"]])
    np.testing.assert_allclose(roots.real, [-g["L"] / 2] * 2, rtol=1e-6)
    assert np.max(np.abs(roots.imag)) < 1e-6 * g["L"]


def test_emitted_defaults_are_the_rule_at_the_rig_preset() -> None:
    designs = generated.manifest()["designs"]
    for name, mass in (("ours_rig_reduced", False), ("ours_rig", True)):
        entry = designs[name]
        rule = rig_gains(RigLimits(), Parameters(), mass=mass)
        for gain, out in entry["gain_rule"].items():
            if gain != "mass":
                assert entry["gains"][gain]["value"] == pytest.approx(rule[out], rel=REL), gain


@pytest.mark.parametrize(
    ("kw", "pattern"),
    [({"sample_rate": -1.0}, "sample_rate = -1.0"), ({"delay": 1.5}, "delay = 1.5"),
     ({"valve_bandwidth": float("nan")}, "valve_bandwidth = nan"),
     ({"valve_damping": 0.0}, "valve_damping = 0.0"),
     ({"sample_rate": None, "delay": 2}, "a delay in samples needs a sample_rate")],
)  # fmt: skip
def test_bad_limits_are_named(kw: dict, pattern: str) -> None:
    with pytest.raises(ParameterError, match=pattern):
        RigLimits(**kw)


def test_a_run_takes_the_rule_for_its_scenario() -> None:
    par = Parameters()
    info = sim.designs()["ours_rig_reduced"]
    five = replace(sim.SCENARIOS["rig"], control_rate=5000.0, valve_bandwidth=150.0)
    assert rig_limits(five, par) == RigLimits(5000.0, 1, 150.0, 0.7)
    got = ruled_gains(info, five, par, None)
    assert got is not None
    assert got["L1"] == pytest.approx(rig_gains(RigLimits(5000.0, 1, 150.0, 0.7))["L"], rel=REL)
    mine = ruled_gains(info, five, par, {"L1": 10.0})
    assert mine is not None and mine["L1"] == 10.0, "the caller's gain wins"
    assert ruled_gains(sim.designs()["ours"], five, par, None) is None, "no rule, no change"


def test_the_run_records_the_ruled_gains() -> None:
    sc = replace(sim.SCENARIOS["ideal"], t_end=0.05, progress=False)
    res = sim.simulate("reduced_lugre", "ours_rig_reduced", scenario=sc)
    ideal = rig_gains(RigLimits(sample_rate=None, delay=0, valve_bandwidth=None))
    assert res.meta["gains"]["L1"] == pytest.approx(ideal["L"], rel=REL)


def test_the_rule_defaults_are_the_rig_preset() -> None:
    """The build side's RigLimits() (the emitted defaults' rig) is the simulator's rig preset."""
    assert rig_limits(sim.SCENARIOS["rig"], Parameters()) == RigLimits()


# ------------------------------------------- the leakage estimates' gain (issue 26, item 4)


def _leakage_gain(L: float) -> float:
    """1/s^2: the documented rule typed apart: ``L^2/4`` times a smoothstep in ``1/L``, 1 at
    and below ``L_full``, 0 at and above ``L_off``."""
    lo, hi = 1 / LEAKAGE_OFF_ABOVE, 1 / LEAKAGE_FULL_BELOW
    s = min(1.0, max(0.0, (1 / L - lo) / (hi - lo)))
    return (3 * s**2 - 2 * s**3) * L**2 / 4


def _dead_time(rate: float | None, delay: int, valve: float | None, zeta: float) -> float:
    """s: ``(delay + 1/2)/rate + 2 zeta/omega_v``, typed apart; a continuous controller and an
    instantaneous spool drop their terms."""
    t = 0.0 if rate is None else (delay + 0.5) / rate
    return t if valve is None else t + 2 * zeta / (2 * math.pi * valve)


def _dead_time_loop(rate: float, delay: int, valve: float) -> float:
    """1/s: the phase budget over the dead time at damping 0.7 (the dead time binds at every
    point used below, below the oil column and the mass)."""
    return PHASE_BUDGET / _dead_time(rate, delay, valve, 0.7)


@pytest.mark.parametrize(
    ("rate", "delay", "valve", "weight"),
    [(1000.0, 1, 80.0, 0.0),  # the rig preset: L = 46.7 1/s, the loop rejects the leakage
     (1000.0, 1, 60.0, 0.0),  # the robust grid's slowest loop, 38.4 1/s
     (1000.0, 1, 30.0, 1.0),  # a proportional valve: 22.4 1/s, the full gain
     (250.0, 5, 10.0, 1.0),  # the range's slowest corner, 4.5 1/s
     (5000.0, 1, 30.0, None)],  # 25.9 1/s: inside the transition
)  # fmt: skip
def test_the_leakage_gain_follows_its_rule(rate: float, delay: int, valve: float,
                                           weight: float | None) -> None:  # fmt: skip
    """``gC`` at a point against the rule written out (:func:`_leakage_gain`), through the
    gains a run takes (``ruled_gains``) for both designs; at the ends, the weight itself."""
    L = _dead_time_loop(rate, delay, valve)
    assert L < min(hydraulic_frequency(Parameters(), i) for i in (1, 2)) / HYDRAULIC_SEPARATION
    want = _leakage_gain(L)
    if weight is not None:
        assert want == pytest.approx(weight * L**2 / 4, rel=REL, abs=0.0)
    else:
        assert 0.05 * L**2 / 4 < want < 0.95 * L**2 / 4, "a point inside the transition"
    sc = replace(sim.SCENARIOS["rig"], control_rate=rate, delay_samples=delay,
                 valve_bandwidth=valve)  # fmt: skip
    for design, names in (("ours_rig_reduced", ("gC1",)), ("ours_rig", ("gCM", "gCS"))):
        got = ruled_gains(sim.designs()[design], sc, Parameters(), None)
        assert got is not None
        for n in names:
            assert got[n] == pytest.approx(want, rel=REL, abs=1e-12), (design, n)
    assert rig_gains(RigLimits(rate, delay, valve))["gC"] == pytest.approx(want, rel=REL, abs=0)


def test_the_leakage_gain_is_zero_in_the_ideal_loop() -> None:
    """No valve, a continuous controller: the oil column (107 1/s) or the mass (50 1/s) binds,
    both above ``L_off``: the ideal loop runs without the leakage estimate, as before it."""
    ideal = RigLimits(sample_rate=None, delay=0, valve_bandwidth=None)
    for mass in (False, True):
        assert rig_gains(ideal, Parameters(), mass=mass)["gC"] == 0.0


def test_with_the_leakage_gain_zero_the_estimate_does_not_move() -> None:
    """The rig preset (where the rule sets ``gC`` to zero), the 10 mm step: every leakage
    estimate stays at its initial value, zero, on every sample, while the flow biases move;
    the same run with ``gC`` at the full ``g`` moves them (so the check can fail)."""
    sc = replace(sim.SCENARIOS["rig"], t_end=0.3, progress=False)
    for design, plant in (("ours_rig_reduced", "reduced_lugre"), ("ours_rig", "full_lugre")):
        rule = ruled_gains(sim.designs()[design], sc, Parameters(), None)
        assert rule is not None
        res = sim.simulate(plant, design, scenario=sc)
        names = res.names["estimates"]
        leak = [n for n in names if n.startswith("C")]
        assert leak and all(rule["gC" + n[-1]] == 0.0 for n in leak)
        for n in leak:
            assert np.all(res[n] == 0.0), n
        assert all(np.ptp(res[n]) > 0 for n in names if n.startswith("Q"))
        g = {"gC" + n[-1]: rule["gQ" + n[-1]] for n in leak}
        moved = sim.simulate(plant, design, scenario=sc, gains=g)
        for n in leak:
            assert np.ptp(moved[n]) > 0, n


# ------------------------------------ the pressure guard's creep threshold (issue 26, item 2)


@pytest.mark.parametrize(
    ("rate", "delay", "valve", "zeta"),
    [(1000.0, 1, 80.0, 0.7),  # the rig preset: GUARD_SPEED itself
     (1000.0, 1, 10.0, 0.9),  # a proportional valve: the cube root of 7.0 of dead time
     (250.0, 5, 10.0, 0.9),  # the range's slowest corner
     (1000.0, 1, 30.0, 0.5),
     (5000.0, 1, 150.0, 0.5),  # faster than the preset: never below its threshold
     (None, 0, None, 0.7)],  # the ideal loop
)  # fmt: skip
def test_the_guard_speed_follows_its_rule(rate: float | None, delay: int, valve: float | None,
                                         zeta: float) -> None:  # fmt: skip
    """``v_guard = GUARD_SPEED max(1, (T_d/T_d,preset)^(1/3))``, and the reduced design's run
    takes it for its scenario (the complete design has no guard)."""
    limits = RigLimits(rate, delay, valve, zeta)
    ratio = _dead_time(rate, delay, valve, zeta) / _dead_time(1000.0, 1, 80.0, 0.7)
    want = GUARD_SPEED * max(1.0, ratio ** (1 / 3))
    assert rig_gains(limits)["v_guard"] == pytest.approx(want, rel=REL)
    sc = (sim.SCENARIOS["ideal"] if rate is None
          else replace(sim.SCENARIOS["rig"], control_rate=rate, delay_samples=delay,
                       valve_bandwidth=valve, valve_damping=zeta))  # fmt: skip
    got = ruled_gains(sim.designs()["ours_rig_reduced"], sc, Parameters(), None)
    assert got is not None and got["v_guard"] == pytest.approx(want, rel=REL)
    full = ruled_gains(sim.designs()["ours_rig"], sc, Parameters(), None)
    assert full is not None and "v_guard" not in full

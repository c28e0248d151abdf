"""Simulation faults in closed loop, and a 60 s run that does not drift (issue 7, item 4).

A run that reaches an end stop, cavitates (a pressure at or below zero) or produces a
non-finite value must stop, say what and when, and keep every signal up to that
point. The open-loop versions of these events are in ``test_simulate.py``; here the
controllers are in the loop, where a saturated law or an adaptive estimate could hide
the fault. Over 60 s of a periodic reference our designs must reach a periodic steady
state: estimates inside their projection bounds and not creeping, errors and the
stored energy no larger at the end than after the transient.
"""

from __future__ import annotations

import numpy as np
import pytest

from nhm_sym import generated, sim
from nhm_sym.params import Parameters
from nhm_sym.signals import SineSignal, StepSignal

SPOOL_LIMIT = 1e-3
"""m: the valve stroke (Parameters.xv_max), as the targets of issue 5 run."""
PERIODIC = SineSignal(amplitude=0.01, frequency=0.5)
"""The 60 s reference: +-10 mm at 0.5 Hz, 30 periods; its steady state repeats every 2 s."""
LONG = 60.0
"""s, issue 7's run length."""
EARLY, LATE = (20.0, 30.0), (50.0, 60.0)
"""Windows compared for drift: after the transient (measured over in 2 s), and the end."""
DRIFT_FRACTION = 1e-3
"""An estimate's mean may move between EARLY and LATE by this fraction of its projection
bound: measured at most 2e-6 (Dhat1, DhatM, which wander by a few hundred Pa/s and
m/s^4 in a steady state that barely excites them); a creeping estimate (the paper's
``|e|/q`` law) moves by its whole range."""
GROWTH = 1.01
"""Peaks of the errors and of the stored energy in LATE over those in EARLY: measured at
most 1.0022 (e3 of the full design), the energy 1.0000; a drifting loop grows."""
BOUND_MARGIN = 1e-4
"""Estimates may overshoot their projection bound by this fraction: the projection makes
the rate zero at the bound, the integrator's tolerance lets it step past. Measured 7e-6:
FhatM and DhatM sit at their bounds during the first seconds of the full design."""
PROJECTION_BOUNDS = {
    "Fhat1": "Fmax1", "Dhat1": "Dmax1", "FhatM": "Fmax", "FhatS": "Fmax",
    "DhatM": "DmaxM", "DhatS": "DmaxS",
}  # fmt: skip
"""Each estimate of our designs and the parameter that bounds it ([-bound, bound])."""


def _assert_stopped(r: sim.SimulationResult, *words: str) -> None:
    """Stopped early, the reason names the cause and the time, the data run up to it."""
    assert not r.completed and r.stop_reason is not None and r.stop_time is not None
    for w in words:
        assert w in r.stop_reason, r.stop_reason
    assert f"t = {r.stop_time:.4f} s" in r.stop_reason, r.stop_reason
    assert 0 < r.t[-1] <= r.stop_time + 1e-12
    assert np.all(np.diff(r.t) > 0)
    for group in ("states", "estimates", "inputs", "errors", "virtual", "reference"):
        block = getattr(r, group)
        assert len(block) == len(r.t), group
        assert np.all(np.isfinite(block)), f"{group}: the kept data must be finite"
    # the grid before the last sample is the regular output grid: nothing was dropped
    assert np.allclose(np.diff(r.t[:-1]), sim.DEFAULT_OUTPUT_STEP)


@pytest.mark.parametrize(("plant", "design"), [("reduced_lugre", "ours_reduced"),
                                               ("full_lugre", "ours")])  # fmt: skip
def test_closed_loop_end_stop(plant: str, design: str) -> None:
    """A 200 mm step on a 100 mm half stroke: the controller drives the piston into the stop."""
    r = sim.simulate(plant, design, StepSignal(0.2), sim.Scenario(2.0, spool_limit=SPOOL_LIMIT))
    _assert_stopped(r, "piston y1", "end stop")
    limit = Parameters().y01 - sim.END_STOP_CLEARANCE
    assert r["y1"][-1] == pytest.approx(limit, abs=1e-6)
    assert np.all(np.abs(r["y1"][:-1]) < limit)
    assert r.t[-1] == pytest.approx(r.stop_time, abs=1e-12)  # located at the crossing
    assert r["u1"][-2] > 0  # it got there pushing, the law was still running


@pytest.mark.parametrize(
    ("plant", "design", "reference", "pressure"),
    [
        # +-50 mm at 20 Hz asks 6 m/s of a valve that feeds 0.4: the piston side cavitates
        ("reduced_lugre", "ours_reduced", SineSignal(amplitude=0.05, frequency=20.0), "p1"),
        # the preloaded full plant: +-30 mm at 30 Hz (5.7 m/s) empties cylinder 2's piston side
        ("full_lugre", "ours", SineSignal(amplitude=0.03, frequency=30.0), "p2"),
    ],
)
def test_closed_loop_cavitation(
    plant: str, design: str, reference: SineSignal, pressure: str
) -> None:
    """A reference faster than the valve can feed: a piston side cavitates mid-run."""
    r = sim.simulate(plant, design, reference, sim.Scenario(0.5, spool_limit=SPOOL_LIMIT))
    _assert_stopped(r, f"pressure {pressure}", "below zero")
    assert r[pressure][-1] == pytest.approx(sim.PRESSURE_MARGIN, abs=1.0)
    assert np.all(r[pressure][:-1] > sim.PRESSURE_MARGIN)
    assert r.stop_time is not None and r.stop_time > 0.005  # mid-run, after tracking a while
    assert r.t[-1] == pytest.approx(r.stop_time, abs=1e-12)


@pytest.mark.parametrize(
    ("plant", "design", "method", "words"),
    [
        ("reduced_lugre", "paper_reduced", "LSODA", ("non-finite value",)),
        ("full_lugre", "paper", "Radau", ("non-finite value", "right-hand side")),
    ],
)
def test_closed_loop_non_finite_value(
    plant: str, design: str, method: str, words: tuple[str, ...]
) -> None:
    """A reference of 1e300 m from t = 5 ms overflows the law: the run stops there."""
    r = sim.simulate(
        plant, design, StepSignal(1e300, delay=0.005), sim.Scenario(0.05, method=method)
    )
    _assert_stopped(r, *words)
    assert r.stop_time is not None and 0.004 <= r.stop_time <= 0.006


def _energy(r: sim.SimulationResult, p: Parameters) -> np.ndarray:
    """Kinetic, spring and oil-compression energy (J): finite while the model is."""
    s = {n: r[n] for n in r.names["states"]}
    e = 0.5 * p.m1 * s["v1"] ** 2
    chambers = [("p1", p.A1 * (p.y01 + s["y1"])), ("p3", p.phi1 * p.A1 * (p.y01 - s["y1"]))]
    if "x" in s:
        e += 0.5 * p.m * s["v"] ** 2 + 0.5 * p.m2 * s["v2"] ** 2
        e += 0.5 * p.k1 * (s["y1"] - s["x"]) ** 2 + 0.5 * p.k2 * (s["x"] - s["y2"]) ** 2
        chambers += [("p2", p.A2 * (p.y02 - s["y2"])), ("p4", p.phi2 * p.A2 * (p.y02 + s["y2"]))]
    else:
        e += 0.5 * p.k1 * s["y1"] ** 2
    for name, volume in chambers:
        e += s[name] ** 2 * volume / (2 * p.beta)
    out: np.ndarray = e
    return out


def _window(r: sim.SimulationResult, w: tuple[float, float]) -> np.ndarray:
    mask: np.ndarray = (r.t >= w[0]) & (r.t <= w[1])
    return mask


@pytest.mark.parametrize(
    ("plant", "design"),
    [
        ("reduced_lugre", "ours_reduced"),
        pytest.param("full_lugre", "ours", marks=pytest.mark.slow),  # 17 s of CVODES
    ],
)
def test_sixty_seconds_do_not_drift(plant: str, design: str) -> None:
    """+10 % leakage, +20 % friction, 1 mm spool, 60 s of a sine: a periodic steady state."""
    p = Parameters()
    r = sim.simulate(plant, design, PERIODIC,
                     sim.Scenario(LONG, spool_limit=SPOOL_LIMIT, method="cvodes"),
                     leakage=0.1, friction=0.2)  # fmt: skip
    assert r.completed, r.stop_reason
    assert r.t[-1] == pytest.approx(LONG)
    for group in ("states", "estimates", "inputs", "errors"):
        assert np.all(np.isfinite(getattr(r, group))), group
    ctrl = sim.designs()[design].controller
    entry = generated.entry(ctrl)
    gains = dict(zip(entry["params"]["elements"], entry["params"]["defaults"], strict=True))
    early, late = _window(r, EARLY), _window(r, LATE)
    for name in r.names["estimates"]:
        bound = gains[PROJECTION_BOUNDS[name]]
        est = r[name]
        assert np.max(np.abs(est)) <= bound * (1 + BOUND_MARGIN), (name, np.max(np.abs(est)))
        moved = abs(np.mean(est[late]) - np.mean(est[early]))
        assert moved <= DRIFT_FRACTION * bound, f"{name} moved {moved:.3g} of bound {bound:g}"
    energy = _energy(r, p.perturbed(friction=0.2, leakage=0.1))
    assert np.all(np.isfinite(energy)) and np.all(energy >= 0)
    assert np.max(energy[late]) <= GROWTH * np.max(energy[early])
    for k, name in enumerate(r.names["errors"]):
        err = np.abs(r.errors[:, k])
        floor = 1e-12 * np.max(err)  # an error that is zero in both windows is not growth
        assert np.max(err[late]) <= GROWTH * np.max(err[early]) + floor, name
    # the tracking error at the end is that of a converged loop: a small fraction of 10 mm
    assert np.max(np.abs(r["e1"][late])) < 0.01 * PERIODIC.amplitude

"""Stick-slip of the Coulomb plants (``nhm_sym.sim.continuous.stickslip``) and the stall rule.

Three independent checks of the sliding-mode treatment: a block under a sinusoidal force
against its closed-form stick, breakaway and stop times; the Coulomb plant under our
design against its LuGre twin in the limit where LuGre is Coulomb friction (stiff
bristles, no Stribeck peak); and every registered design on every plant it runs on, over
the full 3 s, reaching the end or a physical limit, never failing.
"""

from __future__ import annotations

import math

import casadi as ca
import numpy as np
import pytest
import scipy.optimize

from nhm_sym import sim
from nhm_sym.errors import DesignError, ParameterError
from nhm_sym.params import Parameters
from nhm_sym.signals import StepSignal
from nhm_sym.sim.continuous.assembly import Loop
from nhm_sym.sim.continuous.scipy_stepper import integrate_scipy
from nhm_sym.sim.continuous.stickslip import SWITCH_XTOL, bisect_right
from nhm_sym.sim.stall import STALL_HORIZON, STALL_WINDOW, StallWatch

# ------------------------------------------------------------------ a block, in closed form

MASS, COULOMB, FORCE, OMEGA = 1.0, 1.0, 1.2, 1.0
"""kg, N, N, rad/s: a block at rest under ``F = FORCE sin(OMEGA t)`` against Coulomb
friction ``COULOMB sgn(v)``; it sticks until ``|F| = COULOMB``, slips forward, sticks
where its velocity returns to 0 (there ``|F| < COULOMB``), and by symmetry does the same
backwards half a period later."""

SPEED_TOL = 1e-6
"""m/s. The stepper's velocity against the closed form at every sample (peak speed about
0.5 m/s, rtol 1e-8; the switches bisected to 1e-13 s add nothing visible)."""


def _block_loop() -> Loop:
    t, X = ca.MX.sym("t"), ca.MX.sym("X", 2)
    pp, pc, mask = ca.MX.sym("pp", 0), ca.MX.sym("pc", 0), ca.MX.sym("mask", 2)
    force = FORCE * ca.sin(OMEGA * t) - COULOMB * ca.sign(X[1])
    F = mask * ca.vertcat(X[1], force / MASS)
    args = [t, X, pp, pc, mask]
    rhs = ca.Function("block", args, [F])
    jac = ca.Function("block_jac", args, [ca.densify(ca.jacobian(F, X))])
    out = ca.Function("block_out", [t, X, pp, pc], [ca.MX(0, 1)] * 4)
    names = {g: () for g in ("reference", "inputs", "errors", "virtual")}
    return Loop(("x", "v"), ("m", "m/s"), 2, rhs, jac, out, names, names)


def _slip_speed(tt: float, t1: float) -> float:
    """``m v' = FORCE sin(w t) - COULOMB`` from ``v(t1) = 0``, integrated by hand."""
    return (FORCE / OMEGA * (math.cos(OMEGA * t1) - math.cos(OMEGA * tt))
            - COULOMB * (tt - t1)) / MASS  # fmt: skip


def _block_times() -> tuple[float, float]:
    """Breakaway at ``FORCE sin(w t1) = COULOMB``; stop where the slip velocity returns to 0."""
    t1 = math.asin(COULOMB / FORCE) / OMEGA
    t2 = scipy.optimize.brentq(lambda tt: _slip_speed(tt, t1), t1 + 0.1, 2 * math.pi / OMEGA,
                               xtol=1e-14)  # fmt: skip
    return t1, float(t2)


def test_block_sticks_breaks_away_and_stops_when_the_closed_form_says() -> None:
    t1, t2 = _block_times()
    assert abs(FORCE * math.sin(OMEGA * t2)) < COULOMB  # it sticks at t2
    half = math.pi / OMEGA  # the same, backwards, half a period later

    def exact(tt: float) -> float:
        if t1 < tt < t2:
            return _slip_speed(tt, t1)
        if t1 + half < tt < t2 + half:
            return -_slip_speed(tt - half, t1)
        return 0.0

    loop = _block_loop()
    grid = np.linspace(0.0, 6.0, 60001)
    sc = sim.Scenario(6.0, output_step=1e-4, rtol=1e-8, progress=False)
    run = integrate_scipy(loop, [np.zeros(0), np.zeros(0), np.ones(2)], np.zeros(2), grid,
                          [], np.full(2, 1e-12), sc, velocities=[1])  # fmt: skip
    assert run.stop_reason is None and not run.failed
    assert np.array_equal(run.t, grid)
    v = run.X[:, 1]
    assert np.max(np.abs(v - [exact(tt) for tt in grid])) < SPEED_TOL
    # stuck means exactly at rest, not creeping: every sample outside the slip windows
    slipping = ((grid > t1) & (grid < t2)) | ((grid > t1 + half) & (grid < t2 + half))
    assert np.all(v[~slipping] == 0.0) and np.all(v[slipping] != 0.0)
    assert run.stats.switches == 4


def test_bisect_right_lands_past_the_switch() -> None:
    b = bisect_right(lambda tt: 0.3 - tt, 0.0, 1.0)
    assert 0.3 - b <= 0 and b - 0.3 <= SWITCH_XTOL


# ------------------------------------------------------------------ the LuGre limit

LIMIT_RUN = 1.0
"""s of a 10 mm step under ``ours_reduced``: the approach and the stick at the target."""

STIFF, SOFT = 1e8, 1e6
"""N/m: bristle stiffnesses of LuGre's Coulomb limit and of a run far from it."""

BRISTLES_OF_DIFFERENCE = 10.0
"""The Coulomb and stiff-LuGre trajectories may differ by this many bristle deflections
``C1/sigma0`` (LuGre's pre-sliding travel, which Coulomb friction does not have)."""


def _lugre(sigma0: float) -> Parameters:
    """LuGre as Coulomb friction: no Stribeck peak, stiff bristles, damping ratio 0.5."""
    return Parameters(sigma0=sigma0, sigma1=math.sqrt(sigma0 * Parameters().m1),
                      Fs_ratio=1.0)  # fmt: skip


def test_coulomb_plant_agrees_with_lugre_in_its_coulomb_limit() -> None:
    sc = sim.Scenario(LIMIT_RUN, progress=False)
    ref = StepSignal(0.01)
    coulomb = sim.simulate("reduced", "ours_reduced", ref, sc)
    # held by friction at the start, it breaks away once the law's force exceeds it
    assert coulomb.completed and coulomb.stats.switches >= 1 and coulomb["v1"][0] == 0.0

    def gap(sigma0: float) -> float:
        lugre = sim.simulate("reduced_lugre", "ours_reduced", ref, sc, params=_lugre(sigma0))
        assert lugre.completed and np.array_equal(lugre.t, coulomb.t)
        return float(np.max(np.abs(lugre["y1"] - coulomb["y1"])))

    stiff, soft = gap(STIFF), gap(SOFT)
    assert stiff < BRISTLES_OF_DIFFERENCE * Parameters().C1 / STIFF
    assert stiff < soft / 5, "the gap shrinks as LuGre approaches Coulomb friction"


# ------------------------------------------------------------------ every plant, every design


def _carried() -> list[tuple[str, str]]:
    return [(p, d) for d, info in sim.designs().items() for p in info.plants]


@pytest.mark.parametrize(("plant", "design"), _carried())
def test_every_design_runs_3_s_on_every_plant_it_runs_on(plant: str, design: str) -> None:
    r = sim.simulate(plant, design, StepSignal(0.01), sim.Scenario(3.0, progress=False))
    assert not r.failed, r.stop_reason
    if r.stop_reason is not None:  # a physical limit, as on the design's first plant
        first = sim.simulate(sim.designs()[design].plants[0], design, StepSignal(0.01),
                             sim.Scenario(3.0, progress=False))  # fmt: skip
        assert first.stop_reason is not None
        assert first.stop_reason.split(" (")[0] == r.stop_reason.split(" (")[0]


def test_a_design_on_a_plant_it_does_not_run_on_names_the_plant_that_fits() -> None:
    with pytest.raises(DesignError, match=r"does not run on plant 'reduced_lugre'.*'full_lugre'"):
        sim.simulate("reduced_lugre", "ours")


def test_cvodes_refuses_a_coulomb_plant() -> None:
    with pytest.raises(ParameterError, match="cvodes.*stick-slip"):
        sim.simulate("reduced", "ours_reduced", scenario=sim.Scenario(0.01, method="cvodes"))


# ------------------------------------------------------------------ the stall rule


class FakeClock:
    def __init__(self) -> None:
        self.now = 0.0

    def __call__(self) -> float:
        return self.now


def test_stall_watch_passes_a_run_at_pace_and_stops_one_that_creeps() -> None:
    clock = FakeClock()
    watch = StallWatch(3.0, clock)
    pace = 3.0 / STALL_HORIZON  # simulated seconds per wall second, just enough
    clock.now = STALL_WINDOW
    assert watch.check(1.01 * pace * STALL_WINDOW) is None
    clock.now = 2 * STALL_WINDOW
    why = watch.check(1.01 * pace * STALL_WINDOW + 0.99 * pace * STALL_WINDOW)
    assert why is not None and why.startswith("stalled") and "t_end = 3 s" in why


def test_stall_watch_waits_a_window_before_judging() -> None:
    clock = FakeClock()
    watch = StallWatch(3.0, clock)
    clock.now = 0.99 * STALL_WINDOW
    assert watch.check(0.0) is None

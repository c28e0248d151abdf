"""The compiled continuous loop (:mod:`nhm_sym.sim.compiled.continuous`) against the Python one.

The reference is today's simulator (``solve_ivp``'s LSODA over the CasADi loop), an
independent integrator over an independent evaluation of the same emitted functions.
"""

from __future__ import annotations

from functools import partial

import numpy as np
import pytest

from nhm_sym import sim
from nhm_sym.errors import ParameterError
from nhm_sym.experiments.paper_cases import PAPER_CASES, Case
from nhm_sym.experiments.runs import STEP
from nhm_sym.params import Parameters
from nhm_sym.sim.compiled import cache, continuous
from nhm_sym.sim.compiled.bdf2 import Bdf2
from nhm_sym.sim.result import GROUPS

COMPILED = partial(sim.simulate, backend="compiled")
"""The compiled continuous loop (backend ``continuous-compiled``)."""

AGREEMENT = 1e-2
"""Largest deviation of any signal from the reference, relative to that signal's range over
the run: two integrators at rtol 1e-6 with different step sequences (LSODA, CVODES) differ
by a few 1e-3 of the range in the paper's cases, where the pistons run into their stops."""

TIGHT_RTOL = 1e-8
"""Both simulators at this tolerance for our designs: see :data:`OURS_HORIZON`."""

OURS_HORIZON = 0.75
"""s. Our designs' loops hold the chamber pressures' common level only marginally at the
target case: after about 0.8 s both chambers of a cylinder sit near 1 to 1.6 bar, and from
there the level leaves for a higher one (tens of bar, the same force) at a moment that
depends on the integrator's round-off (0.9 s or 1.0 s for the reduced design, 1.9 s or
2.1 s for the full one, compiled or not, at rtol 1e-8). So every signal is compared up to
0.75 s and the tracked position over the whole 3 s run."""

POSITION_ATOL = 5e-6
"""m, tracked position over the whole 3 s run: half the 10 um final-error target (the
pressure level's late move, :data:`OURS_HORIZON`, shifts the position by about 1 um)."""


def _deviation(a: sim.SimulationResult, b: sim.SimulationResult) -> dict[str, float]:
    out = {}
    for g in GROUPS:
        A, B = getattr(a, g), getattr(b, g)
        for k, n in enumerate(b.names[g]):
            # a signal that does not move (estimates frozen) is compared to its size
            span = max(float(np.ptp(B[:, k])), float(np.max(np.abs(B[:, k]))))
            diff = float(np.max(np.abs(A[:, k] - B[:, k])))
            out[n] = diff / span if span > 0 else diff
    return out


def _same_end(a: sim.SimulationResult, b: sim.SimulationResult) -> None:
    """Same cause; the stop between the same two samples (interpolated there, not rooted)."""
    assert (a.stop_reason is None) == (b.stop_reason is None)
    if a.stop_reason is not None:
        assert a.stop_reason.split(" at t =")[0] == b.stop_reason.split(" at t =")[0]
        assert abs(a.t[-1] - b.t[-1]) < sim.DEFAULT_OUTPUT_STEP
    assert a.t.shape == b.t.shape and np.array_equal(a.t[:-1], b.t[:-1])


@pytest.mark.parametrize("integrator", continuous.INTEGRATORS)
@pytest.mark.parametrize("case", PAPER_CASES, ids=lambda c: c.label)
def test_paper_cases_agree(case: Case, integrator: str) -> None:
    kw = {"leakage": case.leakage, "friction": case.friction, "adaptive": case.adaptive}
    a = COMPILED("reduced_lugre", "paper_reduced", integrator=integrator, **kw)
    b = sim.simulate("reduced_lugre", "paper_reduced", **kw)
    _same_end(a, b)
    dev = _deviation(a, b)
    assert max(dev.values()) < AGREEMENT, dev
    assert a.meta["backend"] == "compiled" and a.meta["method"] == integrator


@pytest.mark.parametrize("integrator", continuous.INTEGRATORS)
@pytest.mark.parametrize("design", ["ours", "ours_reduced"])
def test_our_designs_agree(design: str, integrator: str) -> None:
    plant = sim.designs()[design].plants[0]
    kw = {"friction": 0.2, "leakage": 0.1, "integrator": integrator}
    short = sim.Scenario(t_end=OURS_HORIZON, spool_limit=1e-3, rtol=TIGHT_RTOL, progress=False)
    a = COMPILED(plant, design, STEP, short, **kw)
    kw.pop("integrator")
    b = sim.simulate(plant, design, STEP, short, **kw)
    assert a.completed and b.completed
    dev = _deviation(a, b)
    assert max(dev.values()) < AGREEMENT, dev
    full = sim.Scenario(t_end=3.0, spool_limit=1e-3, rtol=TIGHT_RTOL, progress=False)
    a = COMPILED(plant, design, STEP, full, integrator=integrator, **kw)
    b = sim.simulate(plant, design, STEP, full, **kw)
    out = sim.designs()[design].output
    assert a.completed and b.completed
    assert float(np.max(np.abs(a[out] - b[out]))) < POSITION_ATOL


@pytest.mark.parametrize("integrator", continuous.INTEGRATORS)
def test_an_early_stop_is_located_like_the_reference(integrator: str) -> None:
    # +300 % leakage: the paper's law runs piston 1 into its stop at once
    a = COMPILED("reduced_lugre", "paper_reduced", leakage=3.0, integrator=integrator)
    b = sim.simulate("reduced_lugre", "paper_reduced", leakage=3.0)
    assert a.stop_reason is not None and "end stop" in a.stop_reason
    assert a.stop_time == pytest.approx(b.stop_time, abs=sim.DEFAULT_OUTPUT_STEP)


def test_sampled_plant_parameters_reach_the_plant_only() -> None:
    # a different bulk modulus changes the run; giving it through `actual` equals the
    # default route for the nominal values
    scenario = sim.Scenario(t_end=0.05, progress=False)
    base = COMPILED("reduced_lugre", "paper_reduced", STEP, scenario)
    same = COMPILED("reduced_lugre", "paper_reduced", STEP, scenario,
                             actual=Parameters())  # fmt: skip
    soft = COMPILED("reduced_lugre", "paper_reduced", STEP, scenario,
                             actual=Parameters(beta=0.5 * Parameters().beta))  # fmt: skip
    assert np.array_equal(base.states, same.states)
    assert not np.allclose(base.states, soft.states)


def test_bad_arguments_are_refused() -> None:
    with pytest.raises(ParameterError, match="actual"):
        COMPILED(friction=0.1, actual=Parameters())
    with pytest.raises(ParameterError, match="leakage"):
        COMPILED(leakage=float("nan"))
    with pytest.raises(ParameterError, match="needs a design"):
        COMPILED("reduced_lugre", None)
    with pytest.raises(ParameterError, match="integrator = 'rk4'"):
        COMPILED(integrator="rk4")


def test_the_cache_is_reused(tmp_path: pytest.TempPathFactory) -> None:
    # the loop's outputs are shared; each integrator keeps its own file beside them
    for integrator, pattern in (("bdf2", "_bdf2_*.so"), ("cvodes", "_cvodes_*.casadi")):
        cl = continuous.compiled_loop(
            "nhm_reduced_plant_lugre", "paper_reduced", integrator=integrator
        )
        stem = f"nhm_cl_{cl.key}"
        assert (cache.cache_dir() / f"{stem}_out.casadi").exists()
        kept = list(cache.cache_dir().glob(stem + pattern))
        assert kept
        if isinstance(cl.integrator, Bdf2):
            assert cl.integrator.lib in kept


def test_gains_reach_the_compiled_loop() -> None:
    # a design constant given by name changes the compiled run as it changes the Python one
    short = sim.Scenario(t_end=0.3, spool_limit=1e-3, progress=False)
    kw = {"friction": 0.2, "leakage": 0.1}
    plant = sim.designs()["ours_reduced"].plants[0]
    base = COMPILED(plant, "ours_reduced", STEP, short, **kw)
    a = COMPILED(plant, "ours_reduced", STEP, short, gains={"L1": 30.0}, **kw)
    b = sim.simulate(plant, "ours_reduced", STEP, short, gains={"L1": 30.0}, **kw)
    assert a.meta["gains"] == {"L1": 30.0} == b.meta["gains"]
    assert max(_deviation(a, b).values()) < AGREEMENT
    assert max(_deviation(base, b).values()) > AGREEMENT  # the gain made a difference

"""Closed-loop simulation: equilibria, an analytic sub-case, solver agreement, stopping
events, the assembled right-hand side against the symbolic reference, the CSV round trip.

Horizons are short (0.1-1 s of simulated time) so the file runs in seconds.
"""

from __future__ import annotations

import dataclasses
import math
import re
from pathlib import Path

import numpy as np
import pytest

from nhm_sym import catalog, equilibrium, generated, sim
from nhm_sym.errors import DesignError, DomainError, ParameterError, ShapeError
from nhm_sym.experiments.paper_cases import PAPER_CASES, run_paper_cases
from nhm_sym.params import Parameters
from nhm_sym.plots import plot_result
from nhm_sym.reporting.simulate import simulate_report
from nhm_sym.signals import RampHoldSignal, SineSignal, StepSignal
from nhm_sym.sim.continuous import assembly as loop_module
from nhm_sym.sim.continuous import scipy_stepper
from nhm_sym.testing.lambdified import lambdify_spec
from nhm_sym.testing.sampling import random_inputs

REST_DRIFT = {"m": 1e-9, "m/s": 1e-8, "Pa": 10.0}
"""How far a state may move from the hold equilibrium in 1 s: its absolute integration
tolerance (the hold residual, 1e-9 relative, moves nothing measurably)."""

AGREEMENT_FACTOR = 50.0
"""LSODA and Radau at the same tolerances differ by at most this many local tolerances
(``atol + rtol |x|``): global errors accumulate over the ~100 steps of the stiff loop.
Measured over the paper's first 0.1 s (+10 % leakage): 9."""

REFERENCE_FACTOR = 100.0
"""Each solver against Radau at rtol 1e-10, in local tolerances at the default rtol 1e-6.
Measured over the same 0.1 s: LSODA 6, Radau 7, BDF 81. CVODES reaches this only at rtol
1e-8 (15); at 1e-6 its global error is 99-270 local tolerances, so it runs at 1e-8 here."""

LINEAR_TOL = 20.0
"""The frozen-pressure mass-spring-damper against its closed form, in local tolerances."""

RHS_RTOL = 1e-9
"""The assembled closed loop (composed CasADi functions) against the sympy lambdify
reference of plant and controller: the same expressions, rounding only; the controller's
cancellations of ~1e9 Pa/s terms leave ~1e-12 relative, 1e-9 is the margin."""

JAC_RTOL = 1e-5
"""The CasADi Jacobian against central differences with steps of 1e-4 of each state's scale:
rates of ~1e9 Pa/s cancel in the law, so smaller steps drown in roundoff (measured 5e-7 at
1e-4, 4e-5 at 1e-6); the tanh and LuGre kinks are far wider than these steps."""

SHORT = 0.1
"""s: the paper's case runs 0.12-0.26 s before it reaches the end stop; 0.1 s is all tracking."""


def _tol(x: np.ndarray, units: tuple[str, ...], names: tuple[str, ...], rtol: float) -> np.ndarray:
    atol = np.array(
        [
            sim.BRISTLE_ATOL if n.startswith("s") else sim.ATOL_BY_UNIT[u]
            for n, u in zip(names, units, strict=True)
        ]
    )
    return atol + rtol * np.abs(x)


# --------------------------------------------------------------------------- equilibrium


@pytest.mark.parametrize("plant", ["reduced", "reduced_lugre", "full", "full_lugre"])
def test_hold_equilibrium_stays_at_rest(plant: str) -> None:
    """Open loop with the spool held at the hold value: nothing moves for 1 s."""
    r = sim.simulate(plant, None, StepSignal(0.0), sim.Scenario(1.0))
    assert r.completed, r.stop_reason
    drift = np.max(np.abs(r.states - r.states[0]), axis=0)
    for n, u, d in zip(r.names["states"], r.units["states"], drift, strict=True):
        limit = sim.BRISTLE_ATOL if n.startswith("s") else REST_DRIFT[u]
        assert d <= limit, f"{plant}: {n} moved {d:.3g} {u}"
    assert np.all(r.inputs == r.inputs[0])


@pytest.mark.parametrize("position", [0.0, 0.03, -0.05])
def test_hold_equilibrium_solves_the_rest_conditions(position: float) -> None:
    """Velocities zero, force balance and pressure rates zero; x1 < 0; p1 = phi p3 + k1 y1/A1."""
    P = Parameters()
    eq = equilibrium.hold_equilibrium("nhm_reduced_plant_lugre", P, position)
    y1, v1, p3, p1, s1 = eq.x
    assert (y1, v1, s1) == (position, 0.0, 0.0)
    assert eq.u[0] < 0, "holding needs the rod side fed (docs/model.md#the-hold-equilibrium)"
    # force balance at rest, LuGre bristles relaxed: A1 p1 - phi A1 p3 = k1 y1
    assert P.A1 * (p1 - P.phi1 * p3) == pytest.approx(P.k1 * position, abs=1e-6)
    spec = catalog.function_spec("nhm_reduced_plant_lugre")
    f = lambdify_spec(spec)
    (xdot,) = f(eq.x, eq.u, sim.param_vector(sim.function_info(spec.name), P))
    assert abs(xdot[1]) < 1e-9 and abs(xdot[2]) < 1e-9 * P.beta and abs(xdot[3]) < 1e-9 * P.beta
    if position == 0.0:  # relaxed spring: valve drops equal, p3 = ps/(1 + phi)
        assert p3 == pytest.approx(P.ps / (1 + P.phi1), rel=1e-9)


# --------------------------------------------------------------------------- linear sub-case


def test_frozen_pressures_give_the_mass_spring_damper_solution() -> None:
    """Pressures held: m1 y'' + (d1 + D1) y' + k1 y = A1 (p1 - phi1 p3), no Coulomb friction."""
    P = Parameters().replace(C1=0.0)
    p3, p1 = 20e5, 10.1e5
    y0, v0 = 0.002, 0.05
    r = sim.simulate("reduced", None, StepSignal(0.0), sim.Scenario(3.0, rtol=1e-9), params=P,
                     x0=[y0, v0, p3, p1], spool=[0.0], frozen=("p3", "p1"))  # fmt: skip
    assert r.completed, r.stop_reason
    c, k, m = P.d1 + P.D1, P.k1, P.m1
    y_ss = P.A1 * (p1 - P.phi1 * p3) / k
    disc = math.sqrt(c * c - 4 * m * k)  # overdamped at Table II: two real roots
    s1, s2 = (-c + disc) / (2 * m), (-c - disc) / (2 * m)
    # y = y_ss + A e^(s1 t) + B e^(s2 t), A + B = y0 - y_ss, s1 A + s2 B = v0
    A = (v0 - s2 * (y0 - y_ss)) / (s1 - s2)
    B = y0 - y_ss - A
    t = r.t
    y = y_ss + A * np.exp(s1 * t) + B * np.exp(s2 * t)
    v = s1 * A * np.exp(s1 * t) + s2 * B * np.exp(s2 * t)
    assert np.max(np.abs(r["y1"] - y)) <= LINEAR_TOL * (1e-9 + 1e-9 * abs(y_ss))
    assert np.max(np.abs(r["v1"] - v)) <= LINEAR_TOL * (1e-8 + 1e-9 * np.max(np.abs(v)))
    assert np.all(r["p3"] == p3) and np.all(r["p1"] == p1)


# --------------------------------------------------------------------------- solvers


@pytest.fixture(scope="module")
def lsoda_short() -> sim.SimulationResult:
    return sim.simulate(scenario=sim.Scenario(SHORT), leakage=0.1)


@pytest.fixture(scope="module")
def tight_short() -> sim.SimulationResult:
    return sim.simulate(scenario=sim.Scenario(SHORT, method="Radau", rtol=1e-10), leakage=0.1)


def _max_err(a: sim.SimulationResult, b: sim.SimulationResult, rtol: float) -> float:
    tol = _tol(a.states, a.units["states"], a.names["states"], rtol)
    err = float(np.max(np.abs(a.states - b.states) / tol))
    est_tol = rtol * np.maximum(np.abs(a.estimates), sim.ESTIMATE_ATOL_FLOOR)
    return max(err, float(np.max(np.abs(a.estimates - b.estimates) / est_tol)))


def test_lsoda_and_radau_agree(lsoda_short: sim.SimulationResult) -> None:
    b = sim.simulate(scenario=sim.Scenario(SHORT, method="Radau"), leakage=0.1)
    assert lsoda_short.completed and b.completed
    assert np.array_equal(lsoda_short.t, b.t)
    assert _max_err(lsoda_short, b, sim.DEFAULT_RTOL) <= AGREEMENT_FACTOR


@pytest.mark.parametrize(
    ("method", "rtol"), [("LSODA", 1e-6), ("Radau", 1e-6), ("BDF", 1e-6), ("cvodes", 1e-8)]
)
def test_each_integrator_against_a_tight_reference(
    tight_short: sim.SimulationResult, method: str, rtol: float
) -> None:
    b = sim.simulate(scenario=sim.Scenario(SHORT, method=method, rtol=rtol), leakage=0.1)
    assert b.completed and np.array_equal(tight_short.t, b.t)
    assert _max_err(tight_short, b, sim.DEFAULT_RTOL) <= REFERENCE_FACTOR


def test_finite_difference_jacobian_agrees(lsoda_short: sim.SimulationResult) -> None:
    b = sim.simulate(scenario=sim.Scenario(SHORT, method="Radau", jacobian=False), leakage=0.1)
    tol = _tol(lsoda_short.states, b.units["states"], b.names["states"], sim.DEFAULT_RTOL)
    assert np.max(np.abs(lsoda_short.states - b.states) / tol) <= AGREEMENT_FACTOR


# --------------------------------------------------------------------------- events


def _assert_stopped(r: sim.SimulationResult, *words: str, located: bool = True) -> None:
    """Stopped, the message names the cause and the time, the data run up to it."""
    assert not r.completed
    assert r.stop_reason is not None and r.stop_time is not None
    for w in words:
        assert w in r.stop_reason, r.stop_reason
    assert f"t = {r.stop_time:.4f} s" in r.stop_reason
    if located:  # a crossing: the last sample is the event itself
        assert r.t[-1] == pytest.approx(r.stop_time, abs=1e-12)
    else:  # a non-finite state: the last sample is the last finite one
        assert r.t[-1] <= r.stop_time
    assert np.all(np.diff(r.t) > 0)
    assert all(len(getattr(r, g)) == len(r.t) for g in ("states", "inputs", "errors"))


@pytest.mark.parametrize("method", ["LSODA", "Radau", "cvodes"])
@pytest.mark.parametrize(("spool", "side"), [(1e-3, 1.0), (-1e-3, -1.0)])
def test_end_stop_event(method: str, spool: float, side: float) -> None:
    """The spool held fully open drives the piston into an end stop."""
    r = sim.simulate(
        "reduced_lugre", None, StepSignal(0.0), sim.Scenario(1.0, method=method), spool=[spool]
    )
    _assert_stopped(r, "end stop", "piston y1")
    limit = Parameters().y01 - sim.END_STOP_CLEARANCE
    assert side * r["y1"][-1] == pytest.approx(limit, abs=1e-6)
    assert np.all(np.abs(r["y1"][:-1]) < limit)


@pytest.mark.parametrize("method", ["LSODA", "Radau", "BDF", "cvodes"])
@pytest.mark.parametrize(
    ("x0", "words", "bound"),
    [
        # piston side expanding at 1 m/s with the valve closed: p1 falls through zero
        ([0.0, 1.0, 30e5, 20e5], ("pressure p1", "below zero"), sim.PRESSURE_MARGIN),
        # piston side compressed at 1 m/s: p1 rises past supply
        ([0.0, -1.0, 40e5, 60e5], ("pressure p1", "above supply"), 80e5 - sim.PRESSURE_MARGIN),
    ],
)
def test_pressure_events(
    method: str, x0: list[float], words: tuple[str, ...], bound: float
) -> None:
    # cvodes cannot restart at the Coulomb plant's stick-slip switches: its LuGre twin,
    # bristle at rest (the pressures fall or rise within microseconds, long before it matters)
    plant, start = ("reduced_lugre", [*x0, 0.0]) if method == "cvodes" else ("reduced", x0)
    r = sim.simulate(
        plant, None, StepSignal(0.0), sim.Scenario(0.01, method=method), x0=start, spool=[0.0]
    )
    _assert_stopped(r, *words)
    assert r["p1"][-1] == pytest.approx(bound, abs=1.0)


def test_non_finite_event_mid_run() -> None:
    """A reference of 1e300 m from t = 10 ms overflows the law: the run stops there."""
    r = sim.simulate(reference=StepSignal(1e300, delay=0.01), scenario=sim.Scenario(0.1))
    _assert_stopped(r, "non-finite value", located=False)
    assert 0.009 <= r.stop_time <= 0.0101  # type: ignore[operator]
    assert np.all(np.isfinite(r.states[:-1]))


@pytest.mark.parametrize("method", ["LSODA", "cvodes"])
def test_a_plant_that_is_not_finite_at_rest_is_refused(method: str) -> None:
    """LuGre with zero Coulomb level divides 0 by 0 at rest: refused before the run,
    naming the parameter and why (the emitted C's rule)."""
    P = Parameters().replace(C1=0.0)
    with pytest.raises(ParameterError, match=r"\(C1\) = 0\.0 N must be > 0 \(LuGre"):
        sim.simulate(
            scenario=sim.Scenario(0.1, method=method), params=P, x0=[0.0, 0.0, 53.3e5, 26.7e5, 0.0]
        )


# --------------------------------------------------------------------------- closed loop


def test_assembled_rhs_matches_the_symbolic_reference() -> None:
    """loop.rhs = [plant(x, ctrl(x_meas, r, dhat)), ctrl's dhat_dot] at random in-domain points."""
    rng = np.random.default_rng(5)
    ref = StepSignal(0.01)
    P = Parameters()
    plant = catalog.function_spec("nhm_reduced_plant_lugre")
    ctrl = catalog.function_spec("nhm_paper_reduced_ctrl")
    pinfo, cinfo = sim.function_info(plant.name), sim.function_info(ctrl.name)
    loop = loop_module.assemble(pinfo, cinfo, None, ref, np.zeros(0))
    f_plant, f_ctrl = lambdify_spec(plant), lambdify_spec(ctrl)
    pp = sim.param_vector(pinfo, P.perturbed(leakage=0.1))
    pc = sim.param_vector(cinfo, P)
    mask = np.ones(7)
    rhs = loop_module.Evaluator(loop.rhs, [pp, pc, mask])
    for _ in range(20):
        x = random_inputs(plant, rng)[0]
        _, _, dhat, _ = random_inputs(ctrl, rng)
        t = float(rng.uniform(0, 1))
        u, dd, _ = f_ctrl(x[:4], ref.derivatives(t, 3), dhat, pc)
        (xdot,) = f_plant(x, u, pp)
        want = np.concatenate([xdot, dd])
        got = rhs(t, np.concatenate([x, dhat]))
        assert np.allclose(got, want, rtol=RHS_RTOL, atol=0.0), (got, want)


def test_assembled_jacobian_matches_finite_differences() -> None:
    rng = np.random.default_rng(9)
    P = Parameters()
    pinfo = sim.function_info("nhm_reduced_plant_lugre")
    cinfo = sim.function_info("nhm_paper_reduced_ctrl")
    loop = loop_module.assemble(pinfo, cinfo, None, StepSignal(0.01), np.zeros(0))
    fixed = [sim.param_vector(pinfo, P), sim.param_vector(cinfo, P), np.ones(7)]
    rhs = scipy_stepper.Rhs(loop, fixed)
    spec = catalog.function_spec("nhm_reduced_plant_lugre")
    # the law is linear in the estimates: large steps there cost no truncation error
    scale = np.array([0.01, 0.1, 1e5, 1e5, 1e-4, 1e2, 1e6])
    for _ in range(5):
        x = np.concatenate([random_inputs(spec, rng)[0], [0.1, 1e3]])
        # keep |v1| well outside the tanh and LuGre kinks (1 mm/s, vs = 10 mm/s)
        x[1] = 0.1 + 0.1 * rng.uniform()
        J = rhs.jac(0.3, x)
        for i in range(7):
            h = 1e-6 * scale[i]
            d = np.zeros(7)
            d[i] = h
            fd = (rhs(0.3, x + d) - rhs(0.3, x - d)) / (2 * h)
            col = J[:, i]
            assert np.allclose(col, fd, rtol=JAC_RTOL, atol=JAC_RTOL * np.max(np.abs(col)) + 1e-12)


def test_errors_and_virtual_controls_are_consistent(lsoda_short: sim.SimulationResult) -> None:
    """e1 = y1 - r, e2 = v1 - v1d, e3 = p1 - p1d at every sample (physical identities)."""
    r = lsoda_short
    assert np.allclose(r["e1"], r["y1"] - r["r_d0"], rtol=0, atol=1e-15)
    assert np.allclose(r["e2"], r["v1"] - r["v1d"], rtol=0, atol=1e-12)
    assert np.allclose(r["e3"], r["p1"] - r["p1d"], rtol=0, atol=1e-6)
    assert np.allclose(r["r_d0"], StepSignal(0.01).derivatives(r.t, 3)[0], rtol=0, atol=1e-15)


def test_non_adaptive_freezes_the_estimates() -> None:
    r = sim.simulate(scenario=sim.Scenario(SHORT), adaptive=False, dhat0=[0.2, 50.0])
    assert np.all(r.estimates == [0.2, 50.0])
    a = sim.simulate(scenario=sim.Scenario(SHORT), dhat0=[0.2, 50.0])
    assert np.all(np.diff(a.estimates, axis=0) >= 0), "|e|/q only grows"
    assert a.estimates[-1, 1] > 50.0


def test_uncertainty_moves_only_the_plant() -> None:
    """leakage=+10 %: the plant's c1 is 1.1 c1, the controller's c01 stays nominal."""
    P = Parameters()
    pinfo = sim.function_info("nhm_reduced_plant_lugre")
    cinfo = sim.function_info("nhm_paper_reduced_ctrl")
    pp = dict(
        zip(pinfo.params.elements, sim.param_vector(pinfo, P.perturbed(0.2, 0.1)), strict=True)
    )
    pc = dict(zip(cinfo.params.elements, sim.param_vector(cinfo, P), strict=True))
    assert pp["c1"] == pytest.approx(1.1 * P.c1) and pp["C1"] == pytest.approx(1.2 * P.C1)
    assert pc["c01"] == P.c01 and pc["C01"] == P.C01
    assert pc["L1"] == 10.0  # the paper's gains are the emitted defaults


@pytest.mark.parametrize(
    "reference", [RampHoldSignal(0.005, 0.3), SineSignal(0.002, 2.0, -math.pi / 2)]
)
def test_other_references_run(reference: RampHoldSignal | SineSignal) -> None:
    r = sim.simulate("reduced_lugre", "paper_reduced", reference, sim.Scenario(0.02))
    assert r.completed and r.reference.shape == (len(r.t), 4)
    assert r["r_d0"][0] == pytest.approx(reference.start)


def test_paper_case_runs_to_the_end_stop() -> None:
    """docs/paper-case.md's finding: the paper's design, taken literally, loses the piston."""
    runs = run_paper_cases(sim.Scenario(1.0))
    for r in runs:
        _assert_stopped(r, "end stop", "piston y1")
        # the piston is ~1 mm from its stop at +99 mm while the reference is still low
        assert r["y1"][-1] == pytest.approx(0.099, abs=1e-6)
        assert 0.002 < r["r_d0"][-1] < 0.008
    # the order docs/paper-case.md explains: +10 % leakage first, known, +1 % frozen last
    known, leaky, frozen = (r.stop_time for r in runs)
    assert leaky < known < frozen  # type: ignore[operator]


# --------------------------------------------------------------------------- CSV


def test_csv_round_trip(tmp_path: Path, lsoda_short: sim.SimulationResult) -> None:
    stopped = sim.simulate(scenario=sim.Scenario(1.0), adaptive=False, leakage=0.01)
    for r in (lsoda_short, stopped):
        path, side = r.to_csv(tmp_path / "run.csv")
        assert side == tmp_path / "run.json" and side.is_file()
        lines = path.read_text().splitlines()
        assert lines[0].split(",") == [
            "t [s]", "y1 [m]", "v1 [m/s]", "p3 [Pa]", "p1 [Pa]", "s1 [m]", "Dhat1",
            "Dhat2", "u1 [m]", "e1 [m]", "e2 [m/s]", "e3 [Pa]", "v1d [m/s]",
            "v1d_dot [m/s/s]", "p1d [Pa]", "p1d_dot [Pa/s]", "r_d0 [m]", "r_d1 [m/s^1]",
            "r_d2 [m/s^2]", "r_d3 [m/s^3]"]  # fmt: skip
        assert len(lines) == len(r.t) + 1, "one header line, then the samples"
        back = sim.read_csv(path)
        assert np.array_equal(back.t, r.t)
        for g in ("states", "estimates", "inputs", "errors", "virtual", "reference"):
            assert np.array_equal(getattr(back, g), getattr(r, g)), g
            assert back.names[g] == r.names[g] and back.units[g] == r.units[g]
        assert (back.stop_reason, back.stop_time, back.stats, back.failed) == (
            r.stop_reason,
            r.stop_time,
            r.stats,
            r.failed,
        )
        assert dict(back.meta) == dict(r.meta)


def test_csv_reads_in_one_call_with_numpy_and_pandas(
    tmp_path: Path, lsoda_short: sim.SimulationResult
) -> None:
    import pandas as pd

    path, _ = lsoda_short.to_csv(tmp_path / "run.csv")
    arr = np.genfromtxt(path, delimiter=",", names=True)
    assert arr.dtype.names is not None and len(arr.dtype.names) == len(lsoda_short.columns())
    assert np.array_equal(np.column_stack([arr[n] for n in arr.dtype.names]),
                          lsoda_short.table())  # fmt: skip
    frame = pd.read_csv(path)
    assert list(frame.columns)[:3] == ["t [s]", "y1 [m]", "v1 [m/s]"]
    assert np.array_equal(frame.to_numpy(), lsoda_short.table())
    assert np.array_equal(frame["y1 [m]"].to_numpy(), lsoda_short["y1"])


def test_read_csv_rejects_other_files(tmp_path: Path) -> None:
    p = tmp_path / "x.csv"
    p.write_text("a,b\n1,2\n")
    with pytest.raises(ShapeError, match="no metadata x.json beside it"):
        sim.read_csv(p)
    (tmp_path / "x.json").write_text('{"format": "something else"}')
    with pytest.raises(ShapeError, match="not an nhm-sym simulation record"):
        sim.read_csv(p)


def test_a_run_records_how_it_was_made() -> None:
    """Two tuned runs can be told apart: gains, parameters, start, limit, solver, versions."""
    params = Parameters().replace(m1=7.0)
    sc = sim.Scenario(0.01, spool_limit=1e-3, method="Radau", progress=False)
    ctrl = sim.function_info("nhm_reduced_ctrl")
    l2 = ctrl.defaults[ctrl.params.elements.index("L2")]
    r = sim.simulate("reduced_lugre", "ours_reduced", StepSignal(0.005), sc, params=params,
                     gains={"L1": 60.0, "L2": l2})  # fmt: skip
    m = r.meta
    assert m["gains"] == {"L1": 60.0}, "L2 was given at its default: not a change"
    assert m["params"] == {"m1": 7.0}
    assert m["spool_limit"] == 1e-3 and m["method"] == "Radau" and m["output_step"] == 1e-3
    assert "amplitude=0.005" in m["reference"]
    assert m["x0"] == [float(v) for v in r.states[0]] and m["dhat0"] == [0.0, 0.0]
    assert {"nhm_sym", "numpy", "scipy", "casadi", "generated sympy"} <= set(m["versions"])
    assert m["seed"] is None  # simulate draws nothing at random


def test_repr_is_short_and_plot_draws(tmp_path: Path, lsoda_short: sim.SimulationResult) -> None:
    from matplotlib.image import imread

    text = repr(lsoda_short)
    assert len(text) < 200 and "nhm_reduced_plant_lugre" in text and "completed" in text

    fig = plot_result(lsoda_short, tmp_path / "r.png")
    assert len(fig.axes) == 3 + len(set(lsoda_short.units["errors"]))  # with pressures
    assert np.std(imread(tmp_path / "r.png")[..., :3]) > 0.05


# --------------------------------------------------------------------------- figures


def test_write_figures(tmp_path: Path) -> None:
    """Figs. 4-7 as PNGs with content, and one CSV per case that reads back."""
    from matplotlib.image import imread

    from nhm_sym.plots.paper import FIGURE_NAMES, write_figures

    results = run_paper_cases(sim.Scenario(0.05))
    paths = write_figures(tmp_path / "figs", results)
    assert [p.name for p in paths[:4]] == list(FIGURE_NAMES)
    for p in paths[:4]:
        img = imread(p)
        assert img.shape[0] > 300 and img.shape[1] > 500
        assert np.std(img[..., :3]) > 0.05, f"{p.name} is blank"
    assert len(paths) == 10
    for p, s, r in zip(paths[4::2], paths[5::2], results, strict=True):
        assert p.suffix == ".csv" and s == p.with_suffix(".json")
        assert np.array_equal(sim.read_csv(p).states, r.states)


# --------------------------------------------------------------------------- validation


@pytest.mark.parametrize(
    ("kwargs", "error", "words"),
    [
        ({"plant": "nope"}, ParameterError, "unknown plant 'nope'"),
        ({"design": "nope"}, DesignError, "unknown design 'nope'"),
        ({"plant": "full"}, DesignError, "not run on plant 'full'; it runs on 'reduced_lugre'"),
        ({"method": "RK45"}, ParameterError, "unknown method 'RK45'"),
        ({"t_end": -1.0}, ParameterError, "t_end"),
        ({"t_end": math.inf}, ParameterError, "t_end"),
        ({"leakage": -1.0}, ParameterError, "leakage"),
        ({"x0": [0.0, 0.0]}, ShapeError, "x0 must have 5 entries (y1, v1, p3, p1, s1)"),
        ({"x0": [0.0, math.nan, 5e6, 2e6, 0.0]}, DomainError, "x0[1] (v1) = nan"),
        ({"x0": [0.0995, 0.0, 5e6, 2e6, 0.0]}, DomainError, "end stop"),
        ({"x0": [0.0, 0.0, 5e6, -1.0, 0.0]}, DomainError, "pressure p1 below zero"),
        ({"dhat0": [-1.0, 0.0]}, DomainError, "dhat0[0] (Dhat1)"),
        ({"gains": {"L9": 1.0}}, ParameterError, "unknown design constant(s) ['L9']"),
        ({"frozen": ("p9",)}, ParameterError, "frozen state 'p9'"),
        ({"spool": [0.0]}, ParameterError, "open loop"),
        ({"design": None, "spool": [2e-3]}, DomainError, "spool[0] (u1)"),
        ({"design": None, "dhat0": [0.0]}, ParameterError, "no design"),
        ({"output_step": 10.0}, ParameterError, "output_step"),
    ],
)
def test_bad_input_raises_naming_it(kwargs: dict[str, object], error: type, words: str) -> None:
    with pytest.raises(error) as exc:
        scenario_keys = {f.name for f in dataclasses.fields(sim.Scenario)}
        how = {k: v for k, v in kwargs.items() if k in scenario_keys}
        what = {k: v for k, v in kwargs.items() if k not in scenario_keys}
        sim.simulate(scenario=sim.Scenario(**{"t_end": 0.01, **how}), **what)  # type: ignore[arg-type]
    assert words in str(exc.value)


def test_report_describes_each_case() -> None:
    report = simulate_report(scenario=sim.Scenario(0.3, progress=False))
    assert report.failures == () and report.written == ()
    text = report.text
    for c in PAPER_CASES:
        assert c.label in text
    assert text.count("end stop") == 3


def test_spool_limit_saturates_what_the_plant_sees() -> None:
    """The paper's law commands up to 6 mm; through a 1 mm stroke the plant sees at most 1 mm."""
    free = sim.simulate(
        "reduced_lugre", "paper_reduced", StepSignal(0.01), sim.Scenario(0.05, progress=False)
    )
    limited = sim.simulate(
        "reduced_lugre",
        "paper_reduced",
        StepSignal(0.01),
        sim.Scenario(0.05, spool_limit=1e-3, progress=False),
    )
    assert np.max(np.abs(free["u1"])) > 1.5e-3
    assert np.max(np.abs(limited["u1"])) == pytest.approx(1e-3, rel=1e-12)
    assert not np.allclose(free["y1"], limited["y1"])
    with pytest.raises(ParameterError, match="spool_limit"):
        sim.Scenario(0.02, spool_limit=-1.0)


def test_preloaded_hold_is_at_rest_and_the_default_start_of_a_preloading_law() -> None:
    """Both springs carry Fpre at the hold; a law with an Fpre parameter starts there."""
    p = Parameters()
    fpre = 47.0
    hold = equilibrium.hold_equilibrium("nhm_plant_lugre", p, 0.0, preload=fpre)
    names = sim.function_info("nhm_plant_lugre").inputs[0].elements
    x = dict(zip(names, hold.x, strict=True))
    assert x["y1"] == pytest.approx(fpre / p.k1) and x["y2"] == pytest.approx(-fpre / p.k2)
    pp = sim.param_vector(sim.function_info("nhm_plant_lugre"), p)
    xdot = np.asarray(generated.load("nhm_plant_lugre")(hold.x, hold.u, pp)).ravel()
    assert np.max(np.abs(xdot)) < 1e-3  # Pa/s and m/s^2: rest
    with pytest.raises(ParameterError, match="both cylinders"):
        equilibrium.hold_equilibrium("nhm_reduced_plant", p, 0.0, preload=fpre)
    with pytest.raises(DomainError, match="outside the stroke"):
        equilibrium.hold_equilibrium("nhm_plant", p, 0.0, preload=p.k1 * p.y01)
    r = sim.simulate("full_lugre", "ours", StepSignal(0.01), sim.Scenario(0.002, progress=False))
    info = sim.function_info("nhm_ctrl")
    preload = dict(zip(info.params.elements, info.defaults, strict=True))["Fpre"]
    assert r["y1"][0] == pytest.approx(preload / p.k1, rel=1e-9)


@pytest.mark.parametrize(
    ("gains", "words"),
    [({"L1": -1.0}, "(L1) = -1.0 must be > 0"), ({"L2": math.nan}, "(L2) = nan is not finite"),
     ({"q1": 0.0}, "(q1) = 0.0 must be > 0")],
)  # fmt: skip
def test_gains_are_checked_before_the_run(gains: dict[str, float], words: str) -> None:
    """The controller's parameter vector obeys the rules the emitted C applies."""
    with pytest.raises(ParameterError, match=re.escape(words)):
        sim.simulate(
            "reduced_lugre", "paper_reduced", StepSignal(0.01), sim.Scenario(0.01), gains=gains
        )


def test_a_rate_that_cannot_be_integrated_stops_the_run() -> None:
    """A 1e300 m reference saturates our law's spool but drives dDhat1 to -inf: the solver
    would shrink its step forever; the run stops, names the rate, keeps its data."""
    r = sim.simulate("reduced_lugre", "ours_reduced", StepSignal(1e300, delay=0.01),
                     sim.Scenario(0.02, progress=False))  # fmt: skip
    assert not r.completed and r.stop_reason is not None
    assert "non-finite value in dDhat1" in r.stop_reason
    assert 0.009 <= r.t[-1] <= 0.0101 and np.all(np.isfinite(r.states))

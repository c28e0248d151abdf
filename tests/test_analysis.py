"""The sampled-loop analysis: its linearisation, its stability verdicts, its margins."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import casadi as ca
import control
import numpy as np
import pytest
import scipy.integrate
import scipy.linalg

from nhm_sym import sim
from nhm_sym.analysis import jacobian, limits
from nhm_sym.analysis import linear as la
from nhm_sym.analysis.loopmap import Sampling, build, sampling_of
from nhm_sym.cli import main
from nhm_sym.errors import DomainError, ParameterError
from nhm_sym.manifest import function_info, load_function, param_vector
from nhm_sym.params import Parameters
from nhm_sym.reporting.analysis import resolve_sampling
from nhm_sym.signals import StepSignal

FD_REL_STEP = 1e-5
"""Central-difference step per state, as a fraction of its scale (the map works near
one per scaled state): truncation ~1e-10, CVODES' error ~1e-12/1e-5 = 1e-7 relative."""

FD_TOL = 1e-5
"""Allowed |AD - FD| on the scaled Jacobian (entries of order one): above the 1e-7 the
integrator's tolerance gives through the difference, below any modelling error."""

EXPM_TOL = 1e-8
"""Allowed |integrator Jacobian - ZOH expm| on the scaled plant block at the hold (an
equilibrium, where the ZOH expm is the exact linear discretisation): CVODES at 1e-12."""

GROWTH_REL_TOL = 0.05
"""The growth per sample of a deviation, fitted to window maxima of an oscillating
modulus, against the spectral radius: the windows' phase and the slower unstable
pair's share cost a few percent."""

LINEAR_AGREE_TOL = 1e-4
"""Nonlinear against linear propagation of a 1 nm kick, relative to its peak: the
neglected second-order terms are some 1e-6 of it."""

ODE_AGREE_TOL = 1e-7
"""One sample of the map's CVODES (1e-12 on scaled states) against scipy's Radau at
1e-11 of the same emitted right-hand side, on scaled states: both far below it."""

RIG = Sampling(1000.0, 1, 80.0, 0.7, velocity_sensors=False)


def _scaled_fd(loop, point) -> tuple[np.ndarray, np.ndarray]:  # type: ignore[no-untyped-def]
    """Central differences of the one-step map in scaled states and stroke-scaled commands."""
    d, c = loop.scale, Parameters().xv_max
    w0 = np.zeros(len(loop.commands))

    def f(s: np.ndarray, w: np.ndarray) -> np.ndarray:
        return np.array(loop.step(s, w, point.r)).ravel() / d

    A = np.zeros((len(d), len(d)))
    for j in range(len(d)):
        e = np.zeros(len(d))
        e[j] = FD_REL_STEP * d[j]
        A[:, j] = (f(point.s + e, w0) - f(point.s - e, w0)) / (2 * FD_REL_STEP)
    B = np.zeros((len(d), len(w0)))
    for j in range(len(w0)):
        e = np.zeros(len(w0))
        e[j] = FD_REL_STEP * c
        B[:, j] = (f(point.s, w0 + e) - f(point.s, w0 - e)) / (2 * FD_REL_STEP)
    return A, B


@pytest.mark.parametrize("design", ["ours_reduced", "ours"])
def test_linearisation_matches_central_differences_of_the_one_step_map(design: str) -> None:
    """Every piece at once (valve, delay, backward difference, law, adaptation), away from
    the hold so that the law's and plant's nonlinear terms count."""
    loop = build(design, RIG)
    hold = la.hold_point(loop, position=0.002)
    rng = np.random.default_rng(12)
    s = hold.s + 0.01 * loop.scale * rng.standard_normal(len(loop.scale))
    point = la.Point(s, hold.r + np.r_[0.0005, 0.01, np.zeros(len(hold.r) - 2)], "off hold")
    lin = la.linearise(loop, point)
    A_s, B_s, _ = jacobian._scaled(lin)
    A_fd, B_fd = _scaled_fd(loop, point)
    assert np.max(np.abs(A_s - A_fd)) < FD_TOL * max(1.0, np.max(np.abs(A_s)))
    assert np.max(np.abs(B_s - B_fd)) < FD_TOL * max(1.0, np.max(np.abs(B_s)))


def test_plant_block_is_the_zero_order_hold_discretisation() -> None:
    """At the hold, the open-loop plant+valve block of the map equals expm of the emitted
    plant's continuous Jacobian (valve rows written out here) with the command held."""
    s = dataclasses.replace(RIG, delay=0, velocity_sensors=True)
    loop = build("ours_reduced", s)
    point = la.hold_point(loop)
    lin = la.linearise(loop, point)
    n_a = loop.n_plant + 2
    phi = (lin.A - lin.B @ lin.K)[:n_a, :n_a]
    gamma = lin.B[:n_a, :]
    info = function_info("nhm_reduced_plant_lugre")
    x, u = ca.SX.sym("x", info.inputs[0].size), ca.SX.sym("u", 1)
    f = load_function(info.name)(x, u, ca.DM(param_vector(info, Parameters())))
    jf = ca.Function("nhm_test_jac", [x, u], [ca.jacobian(f, x), ca.jacobian(f, u)])
    Jx, Ju = (np.array(m) for m in jf(point.s[: loop.n_plant], point.s[loop.n_plant]))
    wv, z = 2 * math.pi * 80.0, 0.7
    Ac = np.zeros((n_a, n_a))
    Ac[: loop.n_plant, : loop.n_plant] = Jx
    Ac[: loop.n_plant, loop.n_plant] = Ju[:, 0]
    Ac[n_a - 2, n_a - 1] = 1.0
    Ac[n_a - 1, n_a - 2 :] = [-(wv**2), -2 * z * wv]
    Bc = np.zeros((n_a, 1))
    Bc[n_a - 1, 0] = wv**2
    M = scipy.linalg.expm(np.block([[Ac, Bc], [np.zeros((1, n_a + 1))]]) * s.period)
    d = loop.scale[:n_a]
    c = Parameters().xv_max
    assert np.max(np.abs((phi - M[:n_a, :n_a]) * d[None, :] / d[:, None])) < EXPM_TOL
    assert np.max(np.abs((gamma - M[:n_a, n_a:]) * c / d[:, None])) < EXPM_TOL


def _iterate(loop, point, kick: float, steps: int) -> np.ndarray:  # type: ignore[no-untyped-def]
    """Scaled deviation from ``point`` per sample of the nonlinear map, the position kicked."""
    s = point.s.copy()
    s[0] += kick * loop.scale[0]
    w0 = np.zeros(len(loop.commands))
    out = []
    for _ in range(steps):
        s = np.array(loop.step(s, w0, point.r)).ravel()
        out.append(np.max(np.abs((s - point.s) / loop.scale)))
    return np.array(out)


def test_full_design_at_1khz_with_a_delay_is_unstable_and_the_map_diverges() -> None:
    loop = build("ours", Sampling(1000.0, 1))
    point = la.hold_point(loop)
    lin = la.linearise(loop, point)
    assert not lin.stable
    rho = la.spectral_radius(lin)
    dev = _iterate(loop, point, 1e-10, 45)
    # while small (scaled deviation < 0.1), the deviation grows at the dominant pole's
    # rate, as the linearisation says: the fitted slope of the log of its maxima over
    # windows of about one period of the oscillation
    peaks = np.array([np.max(dev[k : k + 8]) for k in range(8, 38)])
    growth = math.exp(np.polyfit(np.arange(len(peaks)), np.log(peaks), 1)[0])
    assert np.max(dev) > 1e6 * dev[0]
    assert growth == pytest.approx(rho, rel=GROWTH_REL_TOL)


def test_full_design_at_5khz_no_delay_is_stable_and_the_map_settles() -> None:
    """Reported stable; the nonlinear map, kicked by 1 nm, follows the linear model and its
    deviation decays over the last 0.1 s (the slowest estimate modes take seconds)."""
    loop = build("ours", Sampling(5000.0))
    point = la.hold_point(loop)
    lin = la.linearise(loop, point)
    assert lin.stable
    A_s = jacobian._scaled(lin)[0]
    s = point.s.copy()
    s[0] += 1e-9
    dl = (s - point.s) / loop.scale
    w0 = np.zeros(len(loop.commands))
    nl, li = [], []
    for _ in range(1500):
        s = np.array(loop.step(s, w0, point.r)).ravel()
        dl = A_s @ dl
        nl.append((s - point.s) / loop.scale)
        li.append(dl)
    nl_a, li_a = np.array(nl), np.array(li)
    assert np.max(np.abs(nl_a - li_a)) < LINEAR_AGREE_TOL * np.max(np.abs(li_a))
    dev = np.max(np.abs(nl_a), axis=1)
    assert np.polyfit(np.arange(500), np.log(dev[-500:]), 1)[0] < 0


# python-control's polynomial method evaluates k P at z = 1, P's integrator pole
@pytest.mark.filterwarnings("ignore:divide by zero:RuntimeWarning")
@pytest.mark.filterwarnings("ignore:invalid value:RuntimeWarning")
def test_loop_margins_of_a_textbook_loop() -> None:
    """``1/(s (s+1))`` sampled at 10 Hz under gain ``k``: our broken loop gives
    python-control's margins of ``k P(z)``; a first-order loop its closed-form margin."""
    dt, k = 0.1, 2.0
    P = control.ss(control.c2d(control.tf([1.0], [1.0, 1.0, 0.0]), dt, "zoh"))
    A_cl = P.A - k * P.B @ P.C
    ours = la.loop_margins(A_cl, P.B, -k * P.C, dt, ("u",))[0]
    gm, pm, _, wpc, wgc, _ = control.stability_margins(k * P, method="poly")
    assert ours.gain == pytest.approx(gm, rel=1e-4)
    assert ours.phase == pytest.approx(pm, abs=0.05)
    assert ours.f_phase_crossover == pytest.approx(wpc / (2 * math.pi), rel=1e-3)
    assert ours.f_gain_crossover == pytest.approx(wgc / (2 * math.pi), rel=1e-3)
    # y+ = a y + b u read one sample late: L(z) = k b / (z (z - a)); its phase is -180 deg
    # where 2 cos(w dt) = a, and there |z - a| = 1, so the gain margin is 1 / (k b)
    a, b = 0.5, 0.3
    A2, B2, K2 = np.array([[a, -k * b], [1.0, 0.0]]), np.array([[b], [0.0]]), np.array([[0.0, -k]])
    late = la.loop_margins(A2, B2, K2, dt, ("u",))[0]
    assert late.gain == pytest.approx(1 / (k * b), rel=1e-6)
    assert late.f_phase_crossover == pytest.approx(math.acos(a / 2) / (2 * math.pi * dt), rel=1e-6)


def test_gain_margin_is_where_the_closed_loop_goes_unstable() -> None:
    lin = la.linearise(*(lambda lp: (lp, la.hold_point(lp)))(build("ours_reduced", Sampling(1e4))))
    gm = la.margins(lin)[0].gain
    A, B, K = jacobian._scaled(lin)

    def rho(g: float) -> float:
        return float(np.max(np.abs(np.linalg.eigvals(A + (g - 1) * B[:, [0]] @ K[[0], :]))))

    assert 1.0 < gm < 10.0
    assert rho(0.97 * gm) <= 1 + la.matrix_radius_tolerance(A) < rho(1.03 * gm)


def _similar(seed: int, top: float) -> np.ndarray:
    """A seeded 40-state matrix with the known eigenvalue ``top`` and 39 inside |z| < 0.9,
    ``S diag S^-1`` with a non-orthogonal ``S`` (the modes' condition numbers above 1, as a
    loop's are): its computed eigenvalues carry the rounding of forming and reducing it."""
    rng = np.random.default_rng(seed)
    n = 40
    s = np.eye(n) + 0.3 * rng.normal(size=(n, n))
    return s @ np.diag(np.r_[top, rng.uniform(-0.9, 0.9, n - 1)]) @ np.linalg.inv(s)


def test_a_pole_on_the_circle_is_rounding_and_one_just_outside_is_unstable() -> None:
    """A mode exactly on the unit circle (a LuGre bristle at rest) computes a few ulps either
    side of 1; a strict ``radius < 1`` called it unstable (the range's 2 kHz points). The
    tolerance (``n eps ||A||`` for an exact matrix) takes it, and a mode just inside
    (1 - 1e-9), and still reports a mode that grows by 1e-9 a sample unstable."""
    above = 0
    for seed in range(20):
        on = float(np.max(np.abs(np.linalg.eigvals(_similar(seed, 1.0)))))
        above += on > 1.0
        assert on <= 1.0 + la.matrix_radius_tolerance(_similar(seed, 1.0))
        inside = _similar(seed, 1.0 - 1e-9)
        assert float(np.max(np.abs(np.linalg.eigvals(inside)))) <= (
            1.0 + la.matrix_radius_tolerance(inside)
        )
        outside = _similar(seed, 1.0 + 1e-9)
        assert float(np.max(np.abs(np.linalg.eigvals(outside)))) > (
            1.0 + la.matrix_radius_tolerance(outside)
        )
    assert above >= 1  # the strict check's failure, reproduced
    with pytest.raises(DomainError, match="square"):
        la.matrix_radius_tolerance(np.zeros((2, 3)))
    with pytest.raises(DomainError, match="accuracy"):
        la.matrix_radius_tolerance(np.eye(2), -1.0)


def test_a_loop_is_stable_up_to_the_rounding_of_its_own_matrix() -> None:
    """``Linear.stable`` on a real loop: its ``A`` scaled to put its outermost pole on the
    circle is stable, scaled to put it 1e-9 outside is not (scaling ``A`` scales every
    pole)."""
    lin = la.linearise(*(lambda lp: (lp, la.hold_point(lp)))(build("ours_reduced", Sampling(1e4))))
    rho = la.spectral_radius(lin)
    assert lin.stable
    assert 0.0 < la.radius_tolerance(lin) < 1e-10
    assert abs(rho - 1.0) <= la.radius_tolerance(lin)  # its bristle at rest, on the circle
    assert dataclasses.replace(lin, A=lin.A / rho).stable
    assert not dataclasses.replace(lin, A=lin.A * (1.0 + 1e-9) / rho).stable


def test_poles_continuous_equivalent() -> None:
    lin = la.linearise(*(lambda lp: (lp, la.hold_point(lp)))(build("ours_reduced", Sampling(1e4))))
    for p in la.poles(lin):
        if p.magnitude > 0:
            lam = (
                2
                * math.pi
                * p.frequency
                * complex(-p.damping, math.sqrt(max(0.0, 1 - p.damping**2)))
            )
            assert abs(abs(np.exp(lam * 1e-4)) - p.magnitude) < 1e-9


def test_bisection_brackets_a_threshold() -> None:
    ok, bad = limits._lowest_stable(lambda f: f >= 1234.0, 100.0, 50000.0)
    assert ok is not None and bad is not None
    assert bad < 1234.0 <= ok <= bad * (1 + limits.LIMIT_REL_TOL)
    assert limits._lowest_stable(lambda f: True, 100.0, 200.0) == (100.0, None)
    assert limits._lowest_stable(lambda f: False, 100.0, 200.0) == (None, 200.0)


def test_rate_limit_of_the_reduced_design_is_a_real_crossing() -> None:
    lim = limits.rate_limit("ours_reduced", Sampling(1000.0), lo=500.0, hi=5000.0)
    assert lim.value is not None and lim.bracket[1] is not None
    assert limits.is_stable("ours_reduced", Sampling(lim.value))
    assert not limits.is_stable("ours_reduced", Sampling(lim.bracket[1]))


def test_run_point_reads_the_run() -> None:
    run = sim.simulate("reduced_lugre", "ours_reduced", StepSignal(0.002), sim.Scenario(0.05))
    loop = build("ours_reduced", dataclasses.replace(RIG, delay=0))
    point = la.run_point(loop, run, 0.04)
    j = int(np.argmin(np.abs(run.t - 0.04)))
    assert run.t[j] == pytest.approx(0.04)
    assert np.allclose(point.s[: loop.n_plant], run.states[j], rtol=1e-12, atol=0.0)
    assert point.s[loop.n_plant] == pytest.approx(run.inputs[j, 0])
    assert la.linearise(loop, point).A.shape == (len(loop.names),) * 2
    with pytest.raises(DomainError, match="outside"):
        la.run_point(loop, run, 0.0)


def test_a_point_outside_the_plant_domain_is_refused_by_name() -> None:
    loop = build("ours_reduced", Sampling(1000.0))
    hold = la.hold_point(loop)
    s = hold.s.copy()
    s[loop.names.index("p1")] = -1e5
    with pytest.raises(DomainError, match=r"\(p1\) = -100000.0 is outside"):
        la.linearise(loop, la.Point(s, hold.r, "bad"))
    s[loop.names.index("p1")] = math.nan
    with pytest.raises(DomainError, match=r"s\[3\] \(p1\) = nan is not finite"):
        la.residual(loop, la.Point(s, hold.r, "bad"))


@pytest.mark.parametrize(
    "kw",
    [
        {"rate": 0.0},
        {"rate": 1e3, "delay": -1},
        {"rate": 1e3, "valve_bandwidth": -5.0},
        {"rate": 1e3, "valve_damping": 0.0},
    ],
)
def test_bad_sampling_is_refused(kw: dict) -> None:  # type: ignore[type-arg]
    with pytest.raises(DomainError):
        Sampling(**kw)


def test_cli_analyze_prints_the_verdict_and_writes_the_bode(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    png = tmp_path / "bode.png"
    argv = [
        "analyze",
        "--design",
        "ours_reduced",
        "--rate",
        "1000",
        "--delay",
        "1",
        "--valve-bandwidth",
        "80",
        "--differenced-velocity",
        "--bode",
        str(png),
    ]
    assert main(argv) == 0
    out = capsys.readouterr().out
    assert "UNSTABLE" in out and "u1" in out
    assert png.stat().st_size > 10_000


def test_a_scenario_maps_onto_the_sampling_the_analysis_runs() -> None:
    """The adapter: rate, delay, valve and velocity source from the scenario; the valve's
    unset bandwidth and damping from the parameters; a continuous scenario refused."""
    assert sampling_of(sim.SCENARIOS["rig"]) == RIG
    p = Parameters()
    bare = dataclasses.replace(sim.SCENARIOS["rig"], valve_bandwidth=None, valve_damping=None)
    assert sampling_of(bare) == Sampling(1000.0, 1, p.f_v, p.zeta_v, velocity_sensors=False)
    no_valve = dataclasses.replace(bare, valve=False, control_rate=2000.0, delay_samples=0)
    assert sampling_of(no_valve) == Sampling(2000.0, 0, None, velocity_sensors=False)
    with pytest.raises(ParameterError, match="control_rate"):
        sampling_of(sim.SCENARIOS["ideal"])
    assert resolve_sampling("rig", delay=0) == dataclasses.replace(RIG, delay=0)
    assert resolve_sampling("ideal", rate=5000.0) == Sampling(5000.0)
    with pytest.raises(ParameterError, match="unknown scenario"):
        resolve_sampling("lab")


def test_the_valve_is_the_emitted_valve_plant_at_the_samplings_bandwidth() -> None:
    """With a valve the map integrates the emitted ``*_valve`` twin of the plant (its
    state, its parameters at the sampling's bandwidth and damping): one sample of the map
    from a state off the hold is one sample of that function, integrated here by scipy."""
    s = Sampling(1000.0, 0, 120.0, 0.5)
    loop = build("ours_reduced", s)
    assert loop.plant_function == "nhm_reduced_plant_lugre_valve"
    info = function_info(loop.plant_function)
    assert loop.names[: info.inputs[0].size] == info.inputs[0].elements
    pv = dict(zip(info.params.elements, loop.plant_params, strict=True))
    assert (pv["f_v"], pv["zeta_v"]) == (120.0, 0.5)
    hold = la.hold_point(loop, 0.001)
    x0 = hold.s[: info.inputs[0].size].copy()
    x0[loop.names.index("dxv1")] = 0.05  # the spool moving: its lag's rows count
    point = la.Point(np.r_[x0, hold.s[len(x0) :]], hold.r, "spool moving")
    u = np.array(loop.law(point.s, point.r)).ravel()
    f = load_function(info.name)
    sol = scipy.integrate.solve_ivp(
        lambda _t, x: np.array(f(x, u, loop.plant_params)).ravel(), (0.0, s.period), x0,
        method="Radau", rtol=1e-11, atol=1e-12 * loop.scale[: len(x0)],
    )  # fmt: skip
    nxt = np.array(loop.step(point.s, np.zeros(1), point.r)).ravel()[: len(x0)]
    assert np.max(np.abs((nxt - sol.y[:, -1]) / loop.scale[: len(x0)])) < ODE_AGREE_TOL


def test_cli_analyze_takes_the_rig_scenario(capsys) -> None:  # type: ignore[no-untyped-def]
    """``--scenario rig`` is the rig's explicit settings, and the reduced design's rig loop
    (whose runs ring in a limit cycle, docs/rig.md's rig table) is reported unstable."""
    assert main(["analyze", "--design", "ours_reduced", "--scenario", "rig"]) == 0
    by_scenario = capsys.readouterr().out
    argv = ["analyze", "--design", "ours_reduced", "--rate", "1000", "--delay", "1",
            "--valve-bandwidth", "80", "--valve-damping", "0.7",
            "--differenced-velocity"]  # fmt: skip
    assert main(argv) == 0
    explicit = capsys.readouterr().out
    assert "(scenario rig)" in by_scenario and "nhm_reduced_plant_lugre_valve" in by_scenario
    assert by_scenario.replace(" (scenario rig)", "") == explicit
    assert "UNSTABLE" in by_scenario
    assert main(["analyze", "--design", "ours_reduced", "--scenario", "ideal"]) == 2
    err = capsys.readouterr().err
    assert "--scenario ideal is continuous: give --rate" in err and "control_rate" not in err


def test_run_point_of_a_valve_run_reads_its_spools() -> None:
    """A run of the valve plant carries the spools' states: the point takes them, not the
    command at rest."""
    sc = dataclasses.replace(sim.SCENARIOS["rig"], t_end=0.05, progress=False)
    run = sim.simulate("reduced_lugre", "ours_reduced", StepSignal(0.002), sc)
    loop = build("ours_reduced", RIG)
    point = la.run_point(loop, run, 0.04)
    j = int(np.argmin(np.abs(run.t - 0.04)))
    for n in ("xv1", "dxv1"):
        assert point.s[loop.names.index(n)] == pytest.approx(run[n][j], rel=1e-12, abs=0.0)
    assert run["dxv1"][j] != 0.0


def test_newton_rest_holds_what_it_is_told_and_lands_on_a_fixed_point() -> None:
    """The one Newton both rests use: off the nominal plant the hold drifts (the estimates
    take up the leakage); with the rates held at zero, Newton lands where the map's own
    residual is below the tolerance, the held states exactly where they were; no step
    allowed leaves the start as it is."""
    from nhm_sym.experiments.valve_range import PlantCase

    actual = PlantCase(0.2, 0.5, 0.2, -0.1).actual()  # friction, leakage, beta, mass off
    loop = build("ours_rig_reduced", Sampling(1000.0, 1, 80.0, 0.7, velocity_sensors=False),
                 actual=actual)  # fmt: skip
    start = la.hold_point(loop, actual=actual)
    rates = [loop.names.index(n) for n in ("v1", "dxv1")]
    s = start.s.copy()
    s[rates] = 0.0
    moved = la.Point(s + 1e-3 * loop.scale * (np.arange(len(s)) % 3 == 0), start.r, "moved")
    moved.s[rates] = 0.0
    before = float(np.max(np.abs(la.residual(loop, moved))))
    rest = la.newton_rest(loop, moved, rates, tol=1e-10, max_steps=30, rcond=None, descent=False)
    assert before > 1e-6 and rest.failure is None and rest.steps >= 1
    assert float(np.max(np.abs(la.residual(loop, rest.point)))) == rest.drift <= 1e-10
    assert all(rest.point.s[i] == 0.0 for i in rates)
    idle = la.newton_rest(loop, moved, rates, max_steps=0)
    assert idle.steps == 0 and np.array_equal(idle.point.s, moved.s) and idle.drift == before
    with pytest.raises(DomainError, match="max_steps"):
        la.newton_rest(loop, moved, max_steps=-1)

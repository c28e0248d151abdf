"""The stateful controller against independent references: the analytic filtered step, a
CasADi/numpy implementation of the same update sample by sample over a 3 s closed loop,
the projection, the anti-windup rule, and the Python object's errors."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from nhm_sym import equilibrium, experiments, sim
from nhm_sym.controller import Controller, MeasurementError, controllers, default_start
from nhm_sym.controller_ref import HeldPlant, ReferenceController, companion
from nhm_sym.errors import ParameterError, ShapeError
from nhm_sym.params import Parameters
from nhm_sym.signals import StepSignal

DOUBLE_RTOL = 1e-12
"""C step against the reference step from the same state, relative to each element's
largest magnitude over the run (issue 13's bound; measured: below 2e-14)."""
FLOAT_RTOL = 1e-4
"""The float build against the double reference: the law in float is held to 1e-4 by
test_c (its cancellations), and the update adds a few float roundings."""
FILTER_RTOL = 1e-12
"""The discrete reference against the analytic filtered step, relative to each
derivative's largest magnitude over 3 s (rounding accumulates over 3000 contractions)."""
LOOP_DT = {"ours_reduced": 1e-3, "ours": 1e-3}
"""s, the 1 kHz of issue 13. The comparison does not need the loop to meet the targets
(both implementations read the same measurements); at 1 kHz our reduced design settles
slower than at 2 kHz and our full design's friction estimate rides its projection bound,
so the targets are checked at 2 kHz, in test_controller_faults."""
PARTNER = {"ours_reduced": "paper_reduced", "ours": "paper"}
"""The paper's design on the same state vector, fed the measurements of our loop."""
T_END = 3.0
SETPOINT = experiments.STEP.initial + experiments.STEP.amplitude


@pytest.fixture(scope="module")
def build_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The controllers' build cache for this module (the user's cache stays untouched)."""
    return tmp_path_factory.mktemp("controllers")


def test_registry_covers_every_design() -> None:
    assert set(controllers()) == set(sim.designs())


@pytest.mark.parametrize("design", list(controllers()))
def test_reference_is_the_analytic_filtered_step(design: str, build_dir) -> None:
    dt = 1e-3
    ctl = Controller(design, dt, rate=experiments.STEP.rate, build_dir=build_dir)
    y = default_start(design)
    n = ctl.info.input("r").size
    ref = StepSignal(amplitude=SETPOINT - y[0], rate=experiments.STEP.rate, initial=y[0])
    got = []
    for _ in range(int(T_END / dt)):
        got.append(np.array(ctl.state.reference))
        ctl.step(y, SETPOINT)
    want = ref.derivatives(np.arange(len(got)) * dt, n - 1).T
    scale = np.abs(want).max(axis=0)
    err = (np.abs(np.array(got) - want) / scale).max()
    assert err <= FILTER_RTOL, f"{design}: reference off the analytic step by {err:.3g}"


def test_transition_is_expm_of_the_companion(build_dir) -> None:
    import scipy.linalg

    ctl = Controller("paper", 2e-3, rate=35.0, build_dir=build_dir)
    want = scipy.linalg.expm(companion(6, 35.0) * 2e-3)
    np.testing.assert_allclose(ctl.state.transition, want, rtol=1e-12, atol=1e-14 * abs(want).max())


@dataclass
class Run:
    """One closed loop of our design, and every controller on that state vector fed it."""

    design: str
    errors: dict[str, dict[str, float]]
    outputs: np.ndarray
    estimates: np.ndarray
    commands: np.ndarray
    lower: np.ndarray
    upper: np.ndarray


def target_plant(design: str, dt: float) -> HeldPlant:
    """The LuGre plant of the targets (friction +20 %, leakage +10 %) at its start."""
    actual = Parameters().perturbed(**experiments.TARGET_CASE)
    plant = sim.plants()[sim.designs()[design].plants[0]]
    x0 = experiments.initial_state(design, **experiments.TARGET_CASE)
    if x0 is None:
        x0 = equilibrium.hold_equilibrium(plant, actual, experiments.STEP.initial).x
    return HeldPlant(plant, actual, dt, x0, Parameters().xv_max)


def _relative(got: list[np.ndarray], want: list[np.ndarray]) -> float:
    g, w = np.array(got, dtype=float), np.array(want, dtype=float)
    return float((np.abs(g - w).max(axis=0) / np.abs(w).max(axis=0)).max())


def closed_loop(design: str, precision: str, build_dir) -> Run:
    """Our ``design`` closes the loop; it and the paper's partner are each compared, at every
    sample, with the reference update started from the C's own state."""
    dt = LOOP_DT[design]
    plant = target_plant(design, dt)
    names = sim.function_info(sim.designs()[design].controller).inputs[0].elements
    y0 = plant.measure(names)
    pair = {}
    for d in (design, PARTNER[design]):
        c = Controller(d, dt, y0=y0, precision=precision, build_dir=build_dir)
        pair[d] = (c, ReferenceController(d, dt, c.p, experiments.STEP.rate, y0))
    rows: dict[str, dict[str, list[list[np.ndarray]]]] = {
        d: {k: [[], []] for k in ("u", "dhat", "ref")} for d in pair
    }
    outputs, estimates, commands = [], [], []
    for _ in range(int(round(T_END / dt))):
        y = plant.measure(names)
        for d, (c, r) in pair.items():
            r.ref, r.dhat = np.array(c.state.reference, float), np.array(c.estimates, float)
            u, ur = c.step(y, SETPOINT), r.step(y, SETPOINT)
            for key, a, b in (("u", u, ur), ("dhat", c.estimates, r.dhat),
                              ("ref", c.state.reference, r.ref)):  # fmt: skip
                rows[d][key][0].append(np.array(a, dtype=float))
                rows[d][key][1].append(np.array(b, dtype=float))
            if d == design:
                command = u
        outputs.append(y[0])
        estimates.append(np.array(pair[design][0].estimates, dtype=float))
        commands.append(command)
        plant.advance(command)
    errors = {d: {k: _relative(*v) for k, v in rows[d].items()} for d in rows}
    c = pair[design][0]
    return Run(design, errors, np.array(outputs), np.array(estimates), np.array(commands),
               np.array(c.state.lower), np.array(c.state.upper))  # fmt: skip


@pytest.fixture(scope="module", params=[(d, p) for d in LOOP_DT for p in ("double", "float")])
def run(request: pytest.FixtureRequest, build_dir) -> Iterator[Run]:
    design, precision = request.param
    yield closed_loop(design, precision, build_dir)


def test_c_step_matches_the_reference_step(run: Run, request: pytest.FixtureRequest) -> None:
    precision = request.node.callspec.params["run"][1]
    bound = DOUBLE_RTOL if precision == "double" else FLOAT_RTOL
    for design, errs in run.errors.items():
        for key, err in errs.items():
            assert err <= bound, f"{design} ({precision}) {key}: {err:.3g} > {bound:g}"


def test_closed_loop_completes_with_estimates_in_bounds(run: Run) -> None:
    assert np.all(run.estimates >= run.lower) and np.all(run.estimates <= run.upper)
    assert np.all(np.isfinite(run.outputs)) and np.all(np.isfinite(run.commands))
    # it moved to the set point: within a tenth of the step at the end (the targets are
    # checked at 2 kHz in test_controller_faults)
    assert abs(run.outputs[-1] - SETPOINT) <= 0.1 * experiments.STEP.amplitude


def test_projection_holds_the_bound(build_dir) -> None:
    """A bound small enough to bind: the estimate reaches it and never passes it."""
    dt = LOOP_DT["ours_reduced"]
    plant = target_plant("ours_reduced", dt)
    names = sim.function_info("nhm_reduced_ctrl").inputs[0].elements
    ctl = Controller("ours_reduced", dt, gains={"Fmax1": 2.0, "Flay1": 0.2},
                     y0=plant.measure(names), build_dir=build_dir)  # fmt: skip
    seen = []
    for _ in range(400):
        plant.advance(ctl.step(plant.measure(names), SETPOINT))
        seen.append(float(ctl.estimates[0]))
    assert max(abs(v) for v in seen) == 2.0
    assert all(-2.0 <= v <= 2.0 for v in seen)


def test_anti_windup_holds_estimates_while_a_spool_is_at_its_stroke(build_dir) -> None:
    """Started from relaxed springs, our full design's squeeze set point is a step that drives
    both spools to the stroke: there the estimates must not move; elsewhere they follow
    the reference update."""
    dt = LOOP_DT["ours"]
    actual = Parameters().perturbed(**experiments.TARGET_CASE)
    x0 = equilibrium.hold_equilibrium("nhm_plant_lugre", actual, 0.0).x
    plant = HeldPlant("nhm_plant_lugre", actual, dt, x0, Parameters().xv_max)
    names = sim.function_info("nhm_ctrl").inputs[0].elements
    y0 = plant.measure(names)
    ctl = Controller("ours", dt, y0=y0, build_dir=build_dir)
    ref = ReferenceController("ours", dt, ctl.p, experiments.STEP.rate, y0)
    held = moved = 0
    for _ in range(200):
        y = plant.measure(names)
        before = np.array(ctl.estimates)
        ref.ref, ref.dhat = np.array(ctl.state.reference), before.copy()
        u = ctl.step(y, 0.0)
        ref.step(y, 0.0)
        if np.any(np.abs(u) >= ctl.p[ctl.info.params.elements.index("xv_max")]):
            assert np.array_equal(ctl.estimates, before)
            held += 1
        else:
            # on the scale an estimate lives on, its bound (a value near 0 is a cancellation)
            scale = DOUBLE_RTOL * np.array(ctl.state.upper)
            err = np.abs(np.array(ctl.estimates) - ref.dhat)
            assert np.all(err <= scale), (err / np.array(ctl.state.upper), ctl.estimates)
            moved += int(not np.array_equal(ctl.estimates, before))
        plant.advance(u)
    assert held > 0 and moved > 0, (held, moved)


def test_reset_returns_to_rest(build_dir) -> None:
    ctl = Controller("ours_reduced", 1e-3, build_dir=build_dir)
    y = default_start("ours_reduced")
    fresh = ctl.raw()
    for _ in range(50):
        ctl.step(y, SETPOINT)
    assert ctl.raw() != fresh
    ctl.reset(y)
    assert ctl.raw() == fresh


def test_state_views_are_read_only_and_follow_the_c(build_dir) -> None:
    ctl = Controller("ours_reduced", 1e-3, build_dir=build_dir)
    view = ctl.state.reference
    with pytest.raises(ValueError):
        view[0] = 1.0
    ctl.step(default_start("ours_reduced"), SETPOINT)
    assert view[1] > 0  # the same memory, moved by the step


@pytest.mark.parametrize(
    ("kwargs", "error", "match"),
    [
        ({"dt": 0.0}, ParameterError, r"dt = 0.0 must be finite and > 0"),
        ({"dt": float("nan")}, ParameterError, r"dt = nan"),
        ({"rate": -1.0}, ParameterError, r"rate = -1.0"),
        ({"gains": {"L1": -1.0}}, ParameterError, r"p\[\d+\] \(L1\) = -1.0"),
        ({"gains": {"nope": 1.0}}, ParameterError, r"unknown design constant"),
        ({"y0": [0.0] * 3}, ShapeError, r"y0 must have 4 elements \(y1, v1, p3, p1\)"),
        ({"y0": [0.0, 0.0, 1e9, 1e6]}, Exception, r"x\[2\] \(p3\) = 1000000000.0 is outside"),
        ({"precision": "half"}, ParameterError, r"precision = 'half'"),
    ],
)
def test_bad_arguments_name_the_element(kwargs, error, match, build_dir) -> None:
    args = {"dt": 1e-3, **kwargs}
    dt = args.pop("dt")
    with pytest.raises(error, match=match):
        Controller("ours_reduced", dt, build_dir=build_dir, **args)


def test_unknown_design(build_dir) -> None:
    with pytest.raises(ParameterError, match="design = 'nope' has no controller"):
        Controller("nope", 1e-3, build_dir=build_dir)


def test_bad_step_arguments(build_dir) -> None:
    ctl = Controller("ours_reduced", 1e-3, build_dir=build_dir)
    y = default_start("ours_reduced")
    with pytest.raises(ShapeError, match="y must have 4 elements"):
        ctl.step(y[:3], SETPOINT)
    with pytest.raises(ShapeError, match="setpoint = 'a'"):
        ctl.step(y, "a")  # type: ignore[arg-type]
    with pytest.raises(MeasurementError, match="setpoint = inf is not finite"):
        ctl.step(y, float("inf"))


def test_a_ruled_design_takes_the_rule_at_its_own_rate(build_dir) -> None:
    """Our rig designs' gains follow the rig: the rule at the controller's dt (and its
    rig), the emitted defaults only where that is the preset's rig; given gains win."""
    from nhm_sym.rig_gains import RigLimits, rig_gains

    params = Parameters()
    info = sim.function_info(sim.designs()["ours_rig_reduced"].controller)
    names = list(info.params.elements)
    at_1k = Controller("ours_rig_reduced", 1e-3, build_dir=build_dir)
    np.testing.assert_allclose(at_1k.p, sim.param_vector(info, params), rtol=1e-12)
    fast = Controller("ours_rig_reduced", 2.5e-4, build_dir=build_dir)
    want = rig_gains(RigLimits(sample_rate=4000.0, delay=1), params, mass=False)
    assert fast.p[names.index("L1")] == pytest.approx(want["L"], rel=1e-12)
    assert fast.p[names.index("gQ1")] == pytest.approx(want["g"], rel=1e-12)
    assert fast.p[names.index("L1")] > at_1k.p[names.index("L1")]
    slow_valve = RigLimits(sample_rate=4000.0, delay=2, valve_bandwidth=40.0)
    c = Controller("ours_rig_reduced", 2.5e-4, rig=slow_valve, gains={"gQ1": 7.0},
                   build_dir=build_dir)  # fmt: skip
    assert c.p[names.index("L1")] == pytest.approx(rig_gains(slow_valve, params)["L"])
    assert c.p[names.index("gQ1")] == 7.0

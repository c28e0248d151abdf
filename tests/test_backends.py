"""The entry point's choice of backend and integrator, and the prepared run it reads.

Which backend runs is decided from the prepared run before anything is integrated, so
these checks build prepared runs only; tests/test_compiled.py and
tests/test_compiled_sampled.py hold the backends' answers to each other.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from nhm_sym import sim
from nhm_sym.errors import ParameterError
from nhm_sym.params import Parameters

RIG = replace(sim.SCENARIOS["rig"], t_end=0.05, progress=False)
IDEAL = sim.Scenario(t_end=0.05, progress=False)
PLANT = "full_lugre"


def _rig(**options: object) -> sim.PreparedRun:
    return sim.prepare(PLANT, "ours_rig", sim.PAPER_STEP, RIG, **options)  # type: ignore[arg-type]


def _ideal(**options: object) -> sim.PreparedRun:
    return sim.prepare(PLANT, "ours", sim.PAPER_STEP, IDEAL, **options)  # type: ignore[arg-type]


def test_auto_picks_by_the_scenario() -> None:
    assert sim.choose_backend(_ideal()) == ("continuous-python", "LSODA")
    assert sim.choose_backend(_rig()) == ("sampled-compiled", "cvodes")
    assert sim.choose_backend(_ideal(), integrator="bdf2") == ("continuous-compiled", "bdf2")
    assert sim.choose_backend(_ideal(), integrator="cvodes") == ("continuous-python", "cvodes")
    assert sim.choose_backend(_rig(), integrator="ros2") == ("sampled-compiled", "ros2")


def test_auto_keeps_the_python_loop_for_what_only_it_runs() -> None:
    assert sim.choose_backend(_rig(dhat0=(0.0,) * 4))[0] == "sampled-python"
    assert sim.choose_backend(_rig(frozen=("y1",)))[0] == "sampled-python"
    filtered = sim.prepare(PLANT, "ours_rig", sim.PAPER_STEP, replace(RIG, velocity="filtered"))
    assert sim.choose_backend(filtered)[0] == "sampled-python"
    with pytest.raises(ParameterError, match="velocity"):
        sim.choose_backend(filtered, "compiled")


def test_short_and_full_names() -> None:
    assert sim.choose_backend(_ideal(), "compiled") == ("continuous-compiled", "bdf2")
    assert sim.choose_backend(_ideal(), "python") == ("continuous-python", "LSODA")
    assert sim.choose_backend(_rig(), "python") == ("sampled-python", "cvodes")
    assert sim.choose_backend(_rig(), "sampled-compiled", "ros2") == ("sampled-compiled", "ros2")


@pytest.mark.parametrize(
    ("prepared", "backend", "integrator", "match"),
    [
        ("ideal", "sampled-python", None, "runs a sampled loop"),
        ("rig", "continuous-compiled", None, "runs a continuous loop"),
        ("ideal", "gpu", None, "backend = 'gpu'"),
        ("ideal", "python", "bdf2", "integrator = 'bdf2'"),
        ("ideal", "compiled", "LSODA", "integrator = 'LSODA'"),
        ("rig", "auto", "LSODA", "integrator = 'LSODA'"),
    ],
)
def test_a_backend_or_integrator_that_does_not_fit_is_refused(
    prepared: str, backend: str, integrator: str | None, match: str
) -> None:
    run = _ideal() if prepared == "ideal" else _rig()
    with pytest.raises(ParameterError, match=match):
        sim.choose_backend(run, backend, integrator)


def test_open_loop_runs_only_in_python() -> None:
    open_loop = sim.prepare("reduced_lugre", None, sim.PAPER_STEP, IDEAL)
    assert sim.choose_backend(open_loop)[0] == "continuous-python"
    with pytest.raises(ParameterError, match="needs a design"):
        sim.choose_backend(open_loop, "compiled")


def test_a_preset_by_name_is_the_preset() -> None:
    by_name = sim.prepare(PLANT, "ours_rig", sim.PAPER_STEP, "rig")
    assert by_name.scenario == sim.SCENARIOS["rig"]
    assert by_name.plant == "nhm_plant_lugre_valve"  # the rig's valve twin of the plant
    with pytest.raises(ParameterError, match="unknown scenario 'lab'"):
        sim.prepare(PLANT, "ours_rig", sim.PAPER_STEP, "lab")


def test_the_prepared_run_is_frozen_and_says_what_it_is() -> None:
    p = _ideal(friction=0.2, leakage=0.1)
    assert p.actual == p.nominal.perturbed(friction=0.2, leakage=0.1)
    assert p.names[: len(p.x0)] == p.pinfo.inputs[0].elements
    assert len(p.names) == len(p.units) == len(p.mask) == len(p.atol) == len(p.X0)
    with pytest.raises(ValueError, match="read-only"):
        p.x0[0] = 1.0
    with pytest.raises(AttributeError):
        p.design = "paper"  # type: ignore[misc]
    given = sim.prepare(PLANT, "ours", sim.PAPER_STEP, IDEAL, actual=p.actual)
    np.testing.assert_array_equal(given.pp, p.pp)  # the same plant, given whole
    with pytest.raises(ParameterError, match="not both"):
        sim.prepare(PLANT, "ours", sim.PAPER_STEP, IDEAL, friction=0.1, actual=Parameters())


def test_run_takes_a_prepared_run_only() -> None:
    with pytest.raises(ParameterError, match="PreparedRun"):
        sim.run("full_lugre")  # type: ignore[arg-type]


def test_simulate_is_prepare_then_run() -> None:
    a = sim.simulate("reduced_lugre", "paper_reduced", sim.PAPER_STEP, IDEAL, leakage=0.1)
    b = sim.run(sim.prepare("reduced_lugre", "paper_reduced", sim.PAPER_STEP, IDEAL, leakage=0.1))
    np.testing.assert_array_equal(a.table(), b.table())
    assert a.meta["backend"] == "casadi" and a.meta["method"] == "LSODA"
    c = sim.simulate("reduced_lugre", "paper_reduced", sim.PAPER_STEP, IDEAL, leakage=0.1,
                     integrator="Radau")  # fmt: skip
    assert c.meta["method"] == "Radau" and not np.array_equal(a.table(), c.table())

"""The design registry: adding a design is one builder plus one entry.

A small design (the paper's reduced chain with its velocity step's robust term only, one
estimate) is registered here, derived, emitted into a temporary folder, checked there
against the lambdified spec (CasADi) and the strict C build (C against CasADi), and
simulated from that folder, with no other file touched; the committed ``generated/``
stays as it was.
"""

from __future__ import annotations

from collections.abc import Iterator
from importlib import resources
from pathlib import Path

import numpy as np
import pytest

from nhm_sym import catalog, generated, sim
from nhm_sym.backstep import ChainSpec, Design, Step, derive
from nhm_sym.designs import DESIGNS, DesignEntry, paper, paper_specs, register
from nhm_sym.designs.registry import design_entry, families
from nhm_sym.emit.casadi import casadi_function
from nhm_sym.emit.generate import generate_all
from nhm_sym.emit.spec import FunctionSpec
from nhm_sym.errors import DesignError
from nhm_sym.params import Parameters
from nhm_sym.plant import reduced_plant
from nhm_sym.robust import Robust
from nhm_sym.signals import StepSignal
from nhm_sym.symbols import U, Z, sym
from nhm_sym.testing.cbuild import build_library
from nhm_sym.testing.lambdified import lambdify_spec
from nhm_sym.testing.sampling import random_inputs

NAME = "small"
CONTROLLER = "nhm_small_ctrl"
PLANT = "nhm_reduced_plant_lugre"

CASADI_RTOL = 1e-9
"""CasADi's SX evaluation and numpy's of the same expressions differ by rounding only;
the law's terms reach 1e5 of its result, so 1e-9 relative leaves room for that."""

C_RTOL = 1e-12
"""Generated C against CasADi, double: the same operations up to reassociation."""

SAMPLE_RTOL = 1e-9
"""The simulator's recorded spool against the lambdified law at the recorded sample:
both evaluate the same law at the same double inputs."""


def small_design() -> Design:
    """``y1 -> v1 -> p1 -> u1`` on the paper's field, one robust term (``Dhat1``)."""
    _, _, y1, v1, _, _, _, _, p1, _ = Z
    G = paper.G
    chain = ChainSpec(
        name="u1",
        steps=(
            Step(y1, G["L1"], "e1", "y1d"),
            Step(v1, G["L2"], "e2", "v1d",
                 robust=Robust(paper.estimate(1), G["q1"], G["eps_vel"], sym("Dbar1"), "Delta2")),
            Step(p1, G["L3"], "e3", "p1d"),
        ),
        field=paper.paper_field(reduced_plant(), "smooth"),
        reference=paper.reference_symbols(3),
    )  # fmt: skip
    return derive(NAME, [chain], (U[0],))


def _controller(name: str, d: Design, params: Parameters) -> FunctionSpec:
    return paper_specs.ctrl_spec(name, d, reduced_plant(), params,
                                 paper_specs.ERROR_UNITS_REDUCED)  # fmt: skip


ENTRY = DesignEntry(
    NAME, NAME, small_design, ("reduced_lugre",), "y1", CONTROLLER, None, _controller, None,
    paper.GAINS, paper_specs.ERROR_UNITS_REDUCED,
)  # fmt: skip


def _clear_run_side_caches() -> None:
    generated.manifest.cache_clear()
    generated.load.cache_clear()
    sim.function_info.cache_clear()


@pytest.fixture
def registered() -> Iterator[DesignEntry]:
    """The small design registered for one test, then removed again."""
    register(ENTRY)
    try:
        yield ENTRY
    finally:
        DESIGNS.pop(NAME, None)
        _clear_run_side_caches()


def test_registered_design_is_derived_emitted_verified_and_simulated(
    registered: DesignEntry, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    committed = (resources.files("nhm_sym._generated") / "manifest.json").read_bytes()
    assert design_entry(NAME) is registered and families()[NAME] == (NAME,)
    assert CONTROLLER in catalog.function_names() and CONTROLLER not in catalog.FUNCTION_NAMES

    generate_all(tmp_path, names=[PLANT, CONTROLLER])
    spec = catalog.function_spec(CONTROLLER)
    ca_fn = casadi_function(spec)
    reference = lambdify_spec(spec)
    rng = np.random.default_rng(11)
    points = [random_inputs(spec, rng) for _ in range(20)]
    for point in points:
        want = reference(*point)
        got = [np.asarray(v).ravel() for v in ca_fn(*point)]
        for w, g in zip(want, got, strict=True):
            assert np.allclose(g, w, rtol=CASADI_RTOL, atol=0.0), (g, w)
    files = {p.name: p.read_text() for p in (tmp_path / "c").iterdir()}
    lib = build_library([spec], tmp_path / "build", files=files)
    for point in points:
        status, outs = lib[CONTROLLER](*point)
        assert status == 0
        for c_out, g in zip(outs, ca_fn(*point), strict=True):
            assert np.allclose(c_out, np.asarray(g).ravel(), rtol=C_RTOL, atol=0.0)

    # the run side reads the temporary folder's manifest and functions only
    monkeypatch.setattr(generated, "_root", lambda: tmp_path)
    _clear_run_side_caches()
    info = sim.designs()[NAME]
    assert (info.controller, info.virtual, info.plants, info.output) == (
        CONTROLLER, None, ("reduced_lugre",), "y1"
    )  # fmt: skip
    assert set(sim.designs()) == {NAME} and set(sim.plants()) == {"reduced_lugre"}
    # 0.1 s: like the paper's law, taken literally, this one drives the piston into its
    # end stop later on (docs/paper-case.md's finding); what is checked here is the loop itself
    run = sim.simulate("reduced_lugre", NAME, StepSignal(0.01), sim.Scenario(0.1, progress=False))
    assert run.completed, run.stop_reason
    assert run.estimates.shape[1] == 1
    pc = sim.param_vector(sim.function_info(CONTROLLER), Parameters())
    for k in range(0, len(run.t), 10):
        x = run.states[k, :4]
        (u, _, e) = reference(x, run.reference[k], run.estimates[k], pc)
        assert np.allclose(run.inputs[k], u, rtol=SAMPLE_RTOL, atol=0.0), k
        assert np.allclose(run.errors[k], e, rtol=SAMPLE_RTOL, atol=1e-15), k

    monkeypatch.undo()
    _clear_run_side_caches()
    assert (resources.files("nhm_sym._generated") / "manifest.json").read_bytes() == committed
    assert NAME not in generated.manifest()["designs"]


def test_register_refuses_a_taken_name_and_unknown_plants() -> None:
    with pytest.raises(DesignError, match="registered already"):
        register(DESIGNS["paper"])
    bad = DesignEntry(
        "other", "other", small_design, ("no_such_plant",), "y1", "nhm_other_ctrl", None,
        _controller, None, paper.GAINS, {},
    )  # fmt: skip
    with pytest.raises(DesignError, match="no_such_plant"):
        register(bad)
    assert "other" not in DESIGNS

"""Every public entry point of ``nhm_sym`` refuses bad input with the project's own errors.

Each entry point exported from ``nhm_sym/__init__.py`` is called with wrong shapes,
non-numeric or non-finite values, states outside the physical domain and
non-physical parameters; each must raise an :class:`~nhm_sym.errors.NhmError`
subclass whose message names the offending element and its value. The parameter
rules are also checked against :class:`Parameters`' own validation, so the checked
calls, the C (generated from the same rules) and ``Parameters`` refuse the same values.
"""

from __future__ import annotations

import math
import re
from typing import Any

import numpy as np
import pytest
import sympy as sp

import nhm_sym
from nhm_sym import catalog, checked, generated
from nhm_sym.backstep import ChainSpec, Step, derive
from nhm_sym.errors import (
    DesignError,
    DomainError,
    GenerationError,
    NhmError,
    ParameterError,
    ShapeError,
)
from nhm_sym.params import SCALAR_NAMES, Parameters

PLANT = "nhm_reduced_plant"
CTRL = "nhm_paper_reduced_ctrl"
PROBES = (-1e300, -1.0, -5e-324, -0.0, 0.0, 5e-324, 0.5, 1.0, 1.0 + 2**-52, 1.5, 2.0, 1e300)
"""Values around every rule's edges (0, 1, the ratio bound 1) and far from them."""


def _entry(name: str) -> dict[str, Any]:
    return generated.entry(name)


def _hold_args(name: str = PLANT) -> list[np.ndarray]:
    """The plant's committed hold state and input, and its default parameters."""
    init = generated.manifest()["initial_states"][name]
    p = _entry(name)["params"]["defaults"]
    return [np.array(init["hold_state"]), np.array(init["hold_input"]), np.array(p)]


def _ctrl_args() -> list[np.ndarray]:
    x = _hold_args()[0]
    e = _entry(CTRL)
    sizes = [port["size"] for port in e["inputs"]]
    return [x, np.zeros(sizes[1]), np.zeros(sizes[2]), np.array(e["params"]["defaults"])]


def _index(name: str, port: str, element: str) -> int:
    e = _entry(name)
    ports = {p["name"]: p for p in [*e["inputs"], e["params"]]}
    return int(ports[port]["elements"].index(element))


# --- evaluate: the checked call of an emitted function --------------------------------------


def test_evaluate_returns_the_casadi_outputs_by_name() -> None:
    args = _ctrl_args()
    out = checked.evaluate(CTRL, *args)
    ref = generated.load(CTRL)(*args)
    assert list(out) == [p["name"] for p in _entry(CTRL)["outputs"]]
    for got, want in zip(out.values(), ref, strict=True):
        assert np.array_equal(got, np.asarray(want).ravel())
    assert nhm_sym.evaluate is checked.evaluate


def test_evaluate_unknown_function() -> None:
    with pytest.raises(GenerationError, match="no generated function 'nhm_nope'"):
        checked.evaluate("nhm_nope", [0.0])


def test_evaluate_argument_count() -> None:
    with pytest.raises(ShapeError, match=r"takes 3 arguments \(x, u, p\), got 2"):
        checked.evaluate(PLANT, *_hold_args()[:2])


@pytest.mark.parametrize(
    ("k", "value", "pattern"),
    [
        (0, np.zeros(3), r"argument 'x' must have shape \(4,\), got \(3,\)"),
        (0, np.zeros((2, 4)), r"argument 'x' must have shape \(4,\), got \(2, 4\)"),
        (1, 0.0, r"argument 'u' must have shape \(1,\), got \(\)"),
        (2, np.zeros(3), r"argument 'p' must have shape \(16,\), got \(3,\)"),
        (0, ["0", "0", "5e6", "2e6"], r"argument 'x' must hold real numbers, got dtype <U3"),
        (0, [0, 0, 5e6 + 1j, 2e6], r"argument 'x' must hold real numbers, got dtype complex128"),
        (1, [True], r"argument 'u' must hold real numbers, got dtype bool"),
        (0, [0, None, 5e6, 2e6], r"argument 'x' must hold real numbers, got dtype object"),
    ],
)
def test_evaluate_refuses_bad_shapes_and_types(k: int, value: Any, pattern: str) -> None:
    args: list[Any] = _hold_args()
    args[k] = value
    with pytest.raises(ShapeError, match=pattern):
        checked.evaluate(PLANT, *args)


def test_evaluate_accepts_row_and_column_vectors() -> None:
    args = _hold_args()
    flat = checked.evaluate(PLANT, *args)["xdot"]
    row = checked.evaluate(PLANT, args[0].reshape(1, -1), args[1], args[2])["xdot"]
    col = checked.evaluate(PLANT, args[0].reshape(-1, 1), args[1], args[2])["xdot"]
    assert np.array_equal(flat, row) and np.array_equal(flat, col)


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
@pytest.mark.parametrize(("k", "element"), [(0, "y1"), (0, "p1"), (1, "u1")])
def test_evaluate_refuses_nonfinite_inputs(bad: float, k: int, element: str) -> None:
    args = _hold_args()
    port = ["x", "u"][k]
    i = _index(PLANT, port, element)
    args[k][i] = bad
    with pytest.raises(DomainError, match=rf"{port}\[{i}\] \({element}\) = {bad} is not finite"):
        checked.evaluate(PLANT, *args)


@pytest.mark.parametrize("bad", [math.nan, math.inf])
def test_evaluate_refuses_nonfinite_parameters(bad: float) -> None:
    args = _hold_args()
    i = _index(PLANT, "p", "beta")
    args[2][i] = bad
    with pytest.raises(ParameterError, match=rf"p\[{i}\] \(beta\) = {bad} is not finite"):
        checked.evaluate(PLANT, *args)


@pytest.mark.parametrize(
    ("element", "value", "interval"),
    [
        ("y1", 0.1, r"\(-0.1, 0.1\): piston 1 inside its stroke"),  # at the end stop
        ("y1", -0.1, r"\(-0.1, 0.1\)"),
        ("y1", 0.25, r"\(-0.1, 0.1\)"),
        ("p1", -1.0, r"\[0, 8e\+06\]: pressure p1 in \[0, ps\]"),  # cavitation
        ("p3", 8.0e6 * (1 + 1e-12), r"\[0, 8e\+06\]"),  # above supply
    ],
)
def test_evaluate_refuses_states_outside_the_domain(
    element: str, value: float, interval: str
) -> None:
    args = _hold_args()
    i = _index(PLANT, "x", element)
    args[0][i] = value
    pattern = rf"x\[{i}\] \({element}\) = {re.escape(repr(value))} is outside {interval}"
    with pytest.raises(DomainError, match=pattern):
        checked.evaluate(PLANT, *args)


def test_evaluate_accepts_the_closed_pressure_bounds() -> None:
    for value in (0.0, 8.0e6):
        args = _hold_args()
        args[0][_index(PLANT, "x", "p1")] = value
        out = checked.evaluate(PLANT, *args)["xdot"]
        assert np.isfinite(out).all()


@pytest.mark.parametrize(
    ("name", "element", "value", "rule"),
    [
        (PLANT, "m1", 0.0, "> 0"),
        (PLANT, "m1", -6.0, "> 0"),
        (PLANT, "phi1", 1.5, r"in \(0, 1\]"),
        (PLANT, "phi1", 0.0, r"in \(0, 1\]"),
        (PLANT, "c1", -1e-12, ">= 0"),
        (PLANT, "ps", -8e6, "> 0"),
        ("nhm_reduced_plant_lugre", "Fs_ratio", 0.9, ">= 1"),
        ("nhm_reduced_plant_lugre", "C1", 0.0, r"> 0 \(LuGre's bristle rate divides"),
        (CTRL, "L2", 0.0, "> 0"),
        (CTRL, "q1", -0.5, "> 0"),
        (CTRL, "eps_p", 0.0, "> 0"),
        (CTRL, "C01", -1.0, ">= 0"),
        ("nhm_ctrl", "d1", 0.0, r"> 0 \(the law drives the mass through the dampers"),
        ("nhm_ctrl", "W3", -1.0, "> 0"),
        ("nhm_reduced_ctrl", "Flay1", 0.0, "> 0"),
        ("nhm_reduced_ctrl", "gF1", -1.0, ">= 0"),
    ],
)
def test_evaluate_refuses_nonphysical_parameters(
    name: str, element: str, value: float, rule: str
) -> None:
    e = _entry(name)
    p = np.array(e["params"]["defaults"])
    i = _index(name, "p", element)
    p[i] = value
    args = [np.zeros(port["size"]) for port in e["inputs"]] + [p]
    pattern = rf"{name}: p\[{i}\] \({element}\) = {re.escape(repr(value))}\b.* must be {rule}"
    with pytest.raises(ParameterError, match=pattern):
        checked.evaluate(name, *args)


def test_parameters_are_checked_before_the_domain() -> None:
    """As in the C: a zero mass is the error reported, not the piston at its end stop."""
    args = _hold_args()
    args[0][_index(PLANT, "x", "y1")] = 0.1
    args[2][_index(PLANT, "p", "m1")] = 0.0
    with pytest.raises(ParameterError, match=r"\(m1\) = 0.0"):
        checked.evaluate(PLANT, *args)


def test_evaluate_refuses_an_overflowing_output() -> None:
    """Finite, in the domain, physical, but 1e300 m/s: the rates overflow, it says which."""
    args = _hold_args()
    args[0][_index(PLANT, "x", "v1")] = 1e300
    with pytest.raises(DomainError, match=r"output xdot\[\d\] \(d\w+\) = -?inf is not finite"):
        checked.evaluate(PLANT, *args)


# --- the rules: one table for Parameters, the checked calls and the C -----------------------


@pytest.mark.parametrize("name", SCALAR_NAMES)
def test_rules_match_parameters_validation(name: str) -> None:
    """Parameters(name=v) raises exactly where param_rule(name) does not hold."""
    rule = checked.param_rule(name)
    assert rule is not None, f"plant parameter {name} has no rule"
    for v in PROBES:
        try:
            Parameters(**{name: v})  # type: ignore[arg-type]
            accepted = True
        except ParameterError as err:
            accepted = False
            assert repr(v) in str(err) and name in str(err), str(err)
        assert accepted == rule.holds(v), f"{name} = {v!r}: Parameters {accepted}, rule {rule}"


def test_every_emitted_parameter_has_a_rule_or_is_a_set_point() -> None:
    """Only set points (any sign) go unchecked; anything else is a gap in the rules."""
    free = set()
    for name in generated.names():
        e = _entry(name)
        names = e["params"]["elements"]
        rules = checked.param_rules(names, e["source"])
        free |= {n for n, rule in zip(names, rules, strict=True) if rule is None}
    assert free == {"Fpre"}, free


def test_check_params_names_the_first_bad_element() -> None:
    names = ["m1", "phi1", "L1"]
    with pytest.raises(ParameterError, match=r"f: p\[1\] \(phi1\) = 2.0 1 must be in \(0, 1\]"):
        checked.check_params("f", names, np.array([6.0, 2.0, -1.0]))


# --- Parameters -----------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("kwargs", "pattern"),
    [
        ({"m": -1.0}, r"parameter 'm' = -1.0 kg must be > 0"),
        ({"m": math.nan}, r"parameter 'm' = nan kg must be > 0"),
        ({"beta": math.inf}, r"parameter 'beta' = inf Pa must be > 0"),
        ({"m": "10"}, r"parameter 'm' = '10' must be a real number"),
        ({"m": True}, r"parameter 'm' = True must be a real number"),
        ({"phi2": 1.5}, r"parameter 'phi2' = 1.5 1 must be in \(0, 1\]"),
        ({"Fs_ratio": 0.5}, r"parameter 'Fs_ratio' = 0.5 1 must be >= 1"),
        ({"C1_range": (60.0, 40.0)}, r"'C1_range' = \(60.0, 40.0\) must satisfy 0 <= lower"),
        ({"c2_range": (-1.0, 1.0)}, r"'c2_range' = \(-1.0, 1.0\) must satisfy 0 <= lower"),
        ({"C2_range": (math.nan, 1.0)}, r"'C2_range' = \(nan, 1.0\) must be finite"),
        ({"C1_range": "ab"}, r"'C1_range' = 'ab' must be a \(lower, upper\) pair"),
        ({"C1_range": (1, 2, 3)}, r"'C1_range' = \(1, 2, 3\) must be a \(lower, upper\) pair"),
    ],
)
def test_parameters_refuse_nonphysical_values(kwargs: dict[str, Any], pattern: str) -> None:
    with pytest.raises(ParameterError, match=pattern):
        Parameters(**kwargs)


def test_parameters_replace_value_and_perturbed() -> None:
    p = Parameters()
    with pytest.raises(ParameterError, match=r"unknown parameter\(s\) \['mass'\]"):
        p.replace(mass=1.0)
    with pytest.raises(ParameterError, match="unknown parameter 'mass'"):
        p.value("mass")
    with pytest.raises(ParameterError, match=r"parameter 'c1' = -5e-12 .* must be >= 0"):
        p.perturbed(leakage=-1.5)  # a leakage 150 % below nominal is negative


# --- plants, state space, designs, catalogue, loader, equilibrium ---------------------------


@pytest.mark.parametrize("builder", [nhm_sym.nhm_plant, nhm_sym.reduced_plant])
def test_plants_refuse_unknown_friction(builder: Any) -> None:
    with pytest.raises(ParameterError, match="friction must be 'coulomb' or 'lugre', got 'dry'"):
        builder("dry")


@pytest.mark.parametrize(
    "plant", [lambda: nhm_sym.reduced_plant(), lambda: nhm_sym.nhm_plant("lugre")]
)
def test_state_space_refuses_other_plants(plant: Any) -> None:
    p = plant()
    with pytest.raises(ShapeError, match=rf"needs the 10-state Coulomb plant .* got plant "
                                         rf"'{p.name}' with states"):  # fmt: skip
        nhm_sym.state_space(p)


x1, x2, u, w = sp.symbols("x1 x2 u w", real=True)
r = sp.symbols("r0:3", real=True)
L1, L2 = sp.symbols("L1 L2", positive=True)


def _chain(**kw: Any) -> ChainSpec:
    args: dict[str, Any] = {
        "name": "toy",
        "steps": (Step(x1, L1, "e1", "x1d"), Step(x2, L2, "e2", "x2d")),
        "field": {x1: x2, x2: u},
        "reference": r,
    }
    args.update(kw)
    return ChainSpec(**args)


@pytest.mark.parametrize(
    ("kw", "pattern"),
    [
        ({"form": "smoth"}, r"chain 'toy': form 'smoth' is not 'smooth' or 'exact'"),
        ({"adaptation": "fast"}, r"chain 'toy': adaptation 'fast' is not 'smooth' or 'paper'"),
        ({"steps": ()}, r"chain 'toy': needs at least one step"),
        ({"reference": r[:2]}, r"2 steps need r .. r\^\(2\), got 2 reference signals"),
        ({"field": {x1: x2}}, r"chain 'toy': no field entry for state x2"),
    ],
)
def test_chain_specs_refuse_ill_posed_chains(kw: dict[str, Any], pattern: str) -> None:
    with pytest.raises(DesignError, match=pattern):
        _chain(**kw)


def test_derive_refuses_ill_posed_designs() -> None:
    with pytest.raises(DesignError, match=r"design 'toy': 1 chains for 2 inputs"):
        derive("toy", [_chain()], [u, w])
    with pytest.raises(DesignError, match=r"design 'toy': an input does not reach its chain"):
        derive("toy", [_chain(field={x1: x2, x2: w})], [u])
    with pytest.raises(DesignError, match=r"step 1: x2 does not enter; the chain is broken"):
        derive("toy", [_chain(field={x1: 3 * x1, x2: u})], [u])


def test_paper_designs_refuse_unknown_forms() -> None:
    with pytest.raises(DesignError, match="form 'smoth'"):
        nhm_sym.paper_reduced_design(form="smoth")  # type: ignore[arg-type]
    with pytest.raises(DesignError, match="adaptation 'fast'"):
        nhm_sym.paper_reduced_design(adaptation="fast")  # type: ignore[arg-type]


def test_catalogue_and_loader_refuse_unknown_names() -> None:
    with pytest.raises(GenerationError, match="unknown function 'nhm_nope'; known: "):
        nhm_sym.function_spec("nhm_nope")
    with pytest.raises(DesignError, match="unknown design 'nope'; known: "):
        catalog.design("nope")
    with pytest.raises(GenerationError, match="no generated function 'nhm_nope'; known: "):
        nhm_sym.load("nhm_nope")
    assert list(nhm_sym.FUNCTION_NAMES) == generated.names()


@pytest.mark.parametrize(
    ("kwargs", "error", "pattern"),
    [
        ({"plant": "nhm_nope"}, GenerationError, "no generated function 'nhm_nope'"),
        ({"plant": CTRL}, GenerationError, rf"'{CTRL}' is not a plant \(its source: design"),
        ({"position": math.nan}, DomainError, r"hold position y1 = nan m \(position nan m"),
        (
            {"position": 0.1},
            DomainError,
            r"hold position y1 = 0.1 m \(position 0.1 m, preload 0.0 N\) is outside the stroke",
        ),
        ({"position": "0"}, DomainError, r"hold position '0' must be a real number"),
        ({"params": {"m": 1.0}}, ParameterError, r"params must be a Parameters object, got \{"),
    ],
)
def test_hold_equilibrium_refuses_bad_arguments(
    kwargs: dict[str, Any], error: type[NhmError], pattern: str
) -> None:
    with pytest.raises(error, match=pattern):
        nhm_sym.hold_equilibrium(**kwargs)


def test_every_error_is_an_nhm_error() -> None:
    for cls in (DesignError, DomainError, GenerationError, ParameterError, ShapeError,
                nhm_sym.SimulationError):  # fmt: skip
        assert issubclass(cls, NhmError)
    # the value errors are ValueErrors too, so generic callers can catch them as such
    for cls in (DomainError, ParameterError, ShapeError):
        assert issubclass(cls, ValueError)

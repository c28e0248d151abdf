"""Property tests (hypothesis) of the committed C against the committed CasADi and checked calls.

For every function of ``generated/manifest.json``:

- any finite in-domain input (pistons up to 99 % of their stroke, pressures anywhere
  in the closed [0, ps], the reference and estimates over the sampling ranges): the
  C returns status 0 and agrees with the CasADi function;
- any input at all (any double, NaN, +-Inf and subnormals included, in any elements):
  the C returns a documented status, writes every output (finite) on 0 and none
  otherwise, and ``nhm_sym.checked`` gives the same verdict (status 1, 4, 2 are its
  non-finite, parameter and domain errors; 0 and 3 pass its checks);
- bad parameter vectors (zeros, signs flipped, ratios above 1, subnormals, huge
  values in any parameters): the same agreement, so Python and C refuse the same ones.

Runs are deterministic (``derandomize=True``, no example database): CI sees the same
examples every time. The C is built once per module, without sanitizers (the
sanitized and valgrind runs are in ``test_c_hardening.py``).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pytest
from hardening_cases import DOMAIN, NONFINITE, OK, OVERFLOW, PARAM, manifest_spec
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from nhm_sym import checked, generated
from nhm_sym.emit.spec import FunctionSpec
from nhm_sym.errors import DomainError, ParameterError
from nhm_sym.params import Parameters
from nhm_sym.testing import sampling
from nhm_sym.testing.cbuild import CLibrary, build_library

ROOT = Path(__file__).resolve().parents[1]
NAMES = generated.names()
MAX_EXAMPLES = 40
"""Examples per function and property: 12 functions x 3 properties x 40 take about 10 s."""
FUZZ = settings(
    max_examples=MAX_EXAMPLES,
    derandomize=True,
    database=None,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow],
)
STROKE = 0.99
"""Pistons drawn in |y| <= 0.99 y0: closer to the end stops than sampling's 0.9."""
RTOL = 5e-11
"""C against CasADi, relative to max(|CasADi|, ZERO_FLOOR * the element's scale). Both
evaluate the same expressions in different forms (cse, cosh(a)**-2 for 1 - tanh(a)**2,
which CasADi evaluates cancelling), so CasADi's rounding sets the difference; the bound is
a margin of about 3 over the worst example met so far: the paper's complete law with every
chamber at mid-supply and the mass moving, where the two forms differ by 1.7e-11 (met when
the suite's files ran in another order on two workers). The C's accuracy in rounding
scales is test_c's check."""
ZERO_FLOOR = 0.1
"""The scale of an output element is its largest magnitude over N_SCALE sampling points."""
N_SCALE = 200
SENTINEL = -777.25
"""Prefilled into the outputs to see which the C wrote (exact in double)."""
SUSPICIOUS = (0.0, -0.0, -1.0, 0.5, 1.0, 1.5, 5e-324, -5e-324, 1e300, -1e300)
"""Values a parameter vector might wrongly hold: zero, signs, ratios about 1, extremes."""

SPECS = {name: manifest_spec(name) for name in NAMES}


@pytest.fixture(scope="module")
def lib(tmp_path_factory: pytest.TempPathFactory) -> CLibrary:
    files = {p.name: p.read_text() for p in sorted((ROOT / "generated" / "c").glob("*.[ch]"))}
    return build_library(list(SPECS.values()), tmp_path_factory.mktemp("fuzz"), files=files)


class Ranges:
    """Where each non-state input element of a function lives, from sampling's points."""

    def __init__(self, spec: FunctionSpec) -> None:
        rng = np.random.default_rng(0)
        pts = [sampling.random_inputs(spec, rng) for _ in range(N_SCALE)]
        self.scale = [np.max(np.abs([p[k] for p in pts]), axis=0) for k in range(len(pts[0]))]
        self.signed = [np.min([p[k] for p in pts], axis=0) < 0 for k in range(len(pts[0]))]
        f = generated.load(spec.name)
        outs = [np.concatenate([np.asarray(o).ravel() for o in _outputs(f(*p))]) for p in pts]
        self.out_scale = np.max(np.abs(outs), axis=0)


def _outputs(result: object) -> list[object]:
    return list(result) if isinstance(result, (list, tuple)) else [result]


RANGES: dict[str, Ranges] = {}


def ranges(name: str) -> Ranges:
    if name not in RANGES:
        RANGES[name] = Ranges(SPECS[name])
    return RANGES[name]


def _state_value(name: str, unit: str, frac: float, params: Parameters) -> float | None:
    """An in-domain state element from ``frac`` in [-1, 1], edges included (None: not a state
    this knows; the sampling range is used)."""
    if name in ("y1", "y2"):
        return frac * STROKE * params.value("y0" + name[1])
    if unit == "Pa":
        return (frac + 1) / 2 * params.ps  # frac = -1, 1 give exactly 0 and ps
    return None


@st.composite
def in_domain(draw: st.DrawFn, name: str) -> list[np.ndarray]:
    """Inputs of ``name``: states over their whole domain, the rest over sampling's ranges."""
    spec, r = SPECS[name], ranges(name)
    params = Parameters()
    fracs = st.floats(-1.0, 1.0, allow_nan=False)
    args = []
    for k, port in enumerate(spec.inputs):
        values = []
        for i, (el, unit) in enumerate(zip(port.elements, port.units, strict=True)):
            frac = draw(fracs)
            v = _state_value(el, unit, frac, params) if k == 0 else None
            if el == "dt":  # an observer's sample time: > 0, over the upper half of sampling's
                v = (3 + frac) / 4 * float(r.scale[k][i])
            if v is None:
                lo = -1.0 if r.signed[k][i] else 0.0
                v = (lo + (frac + 1) / 2 * (1 - lo)) * float(r.scale[k][i])
            values.append(v)
        args.append(np.array(values))
    args.append(np.array(spec.param_defaults, dtype=float))
    return args


@st.composite
def with_any_values(draw: st.DrawFn, name: str, params_only: bool) -> list[np.ndarray]:
    """An in-domain point with some elements replaced by arbitrary doubles (or, with
    ``params_only``, some parameters by :data:`SUSPICIOUS` values or any doubles)."""
    args = draw(in_domain(name))
    spec = SPECS[name]
    ports = [len(spec.inputs)] if params_only else list(range(len(args)))
    slots = [(k, i) for k in ports for i in range(args[k].size)]
    chosen = draw(st.lists(st.sampled_from(slots), min_size=1, max_size=4, unique=True))
    values = st.sampled_from(SUSPICIOUS) | st.floats() if params_only else st.floats()
    for k, i in chosen:
        args[k][i] = draw(values)
    return args


def python_verdict(name: str, args: Sequence[np.ndarray]) -> int | None:
    """The status of the checked Python call's exception, or None if its checks pass."""
    try:
        checked.check_inputs(name, list(args))
    except ParameterError as err:
        return NONFINITE if "is not finite" in str(err) else PARAM
    except DomainError as err:
        return NONFINITE if "is not finite" in str(err) else DOMAIN
    return None


def _check_any(lib: CLibrary, name: str, args: list[np.ndarray]) -> None:
    status, outs = lib[name](*args, fill=SENTINEL)
    assert status in (OK, NONFINITE, DOMAIN, OVERFLOW, PARAM), status
    flat = np.concatenate(outs)
    if status == OK:
        assert np.isfinite(flat).all() and (flat != SENTINEL).all(), flat
    else:
        assert (flat == SENTINEL).all(), f"status {status} but outputs written: {flat}"
    py = python_verdict(name, args)
    if py is None:
        assert status in (OK, OVERFLOW), f"Python accepts, C says {status}: {args}"
    else:
        assert status == py, f"Python says {py}, C says {status}: {args}"
    # what the C says about the inputs, a second call says again
    again, _ = lib[name](*args, fill=SENTINEL)
    assert again == status


@pytest.mark.parametrize("name", NAMES)
def test_in_domain_c_matches_casadi(lib: CLibrary, name: str) -> None:
    f = generated.load(name)
    scale = ZERO_FLOOR * ranges(name).out_scale

    @FUZZ
    @given(in_domain(name))
    def prop(args: list[np.ndarray]) -> None:
        status, outs = lib[name](*args, fill=SENTINEL)
        assert status == OK, f"status {status} at {args}"
        got = np.concatenate(outs)
        want = np.concatenate([np.asarray(o).ravel() for o in _outputs(f(*args))])
        den = np.maximum(np.abs(want), scale)
        err = np.abs(got - want) / np.where(den > 0, den, 1.0)
        k = int(np.argmax(err))
        assert err[k] <= RTOL, f"element {k}: C {got[k]!r}, CasADi {want[k]!r} at {args}"
        assert python_verdict(name, args) is None

    prop()


@pytest.mark.parametrize("name", NAMES)
def test_any_input_gets_a_documented_status(lib: CLibrary, name: str) -> None:
    @FUZZ
    @given(with_any_values(name, params_only=False))
    def prop(args: list[np.ndarray]) -> None:
        _check_any(lib, name, args)

    prop()


@pytest.mark.parametrize("name", NAMES)
def test_bad_parameter_vectors_refused_alike(lib: CLibrary, name: str) -> None:
    @FUZZ
    @given(with_any_values(name, params_only=True))
    def prop(args: list[np.ndarray]) -> None:
        _check_any(lib, name, args)

    prop()


def test_fixed_bad_parameter_vectors(lib: CLibrary) -> None:
    """Named vectors the C and Python both refuse as parameters; Python names the element."""
    name = "nhm_paper_reduced_ctrl"
    spec = SPECS[name]
    base = sampling.random_inputs(spec, np.random.default_rng(1))
    el = list(spec.params.elements)
    bad = {"m1": 0.0, "phi1": 1.5, "c01": -1e-12, "L2": 0.0, "q1": -0.5, "eps_p": -0.0,
           "beta": -1.0, "ps": 0.0, "y01": -0.1}  # fmt: skip
    for param, value in bad.items():
        args = [a.copy() for a in base]
        args[-1][el.index(param)] = value
        status, _ = lib[name](*args, fill=SENTINEL)
        assert status == PARAM, f"{param} = {value}: C status {status}"
        with pytest.raises(ParameterError, match=rf"p\[{el.index(param)}\] \({param}\) = "):
            checked.check_inputs(name, args)

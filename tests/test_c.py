"""The generated C99 against the symbolic reference, compiled strict and loaded with ctypes.

C is rendered here from the catalogue's specs (not read from ``generated/``; the
golden-file test covers staleness), compiled once per precision into one shared
library, and called at seeded in-domain points. Float results are compared with
the reference evaluated at the same float-rounded inputs, so the check measures
the C's arithmetic, not the rounding of its inputs.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import re
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path

import mpmath  # type: ignore[import-untyped]
import numpy as np
import pytest
import sympy as sp

from nhm_sym import catalog
from nhm_sym.emit.c import COMMON_HEADER, STATUS, STATUS_CODES, render_c, stable_forms
from nhm_sym.emit.c.lower import c_forms
from nhm_sym.emit.spec import FunctionSpec, Port
from nhm_sym.errors import GenerationError
from nhm_sym.testing import sampling
from nhm_sym.testing.cbuild import (
    PRECISIONS,
    STRICT_FLAGS,
    TEST_BANNER,
    CLibrary,
    build_library,
    have_compiler,
    run_compiler,
    write_sources,
)
from nhm_sym.testing.lambdified import lambdify_spec

N_POINTS = 200
"""Random in-domain points per function (issue 3 asks for at least 200)."""
SEED = 3
"""Base seed; each function draws from ``default_rng([SEED, its catalogue index])``."""

ROUNDING_FACTOR = {"double": 16.0, "float": 16.0}
"""C against the reference, in units of the element's rounding scale at that point: the
largest change a relative unit roundoff of ``real`` in every input (parameters included)
causes in the reference, i.e. the element's condition times eps. A correct evaluation in
another order of operations lands within a few of those; 16 leaves room for roundings the
input perturbation does not see: the servo valve's ``wv^2 uc - wv^2 xv`` multiplies a
rounded intermediate ``wv^2`` into two nearly equal terms (a perturbation of ``f_v`` moves
both alike), measured at 13 scales; a wrong term lands far outside."""
N_PERTURB = 6
"""Perturbed copies of each point that estimate its rounding scale (the largest change)."""
ABS_FLOOR_ULPS = 8.0
"""Each element's rounding scale is at least this many units of roundoff of its own value
(for an element the inputs happen not to move, e.g. a constant output)."""
EXACT_FACTOR = 4.0
"""The C against 40-digit values, in rounding scales: no reference rounding on top, so the
C's own error alone, within a few rounding scales."""
EXACT_DIGITS = 40
"""mpmath precision (decimal digits) of the exact values: far beyond double's 16."""
STABLE_RTOL = 1e-30
"""The stable forms are exact identities: at 40 digits only the last digits may differ."""
SENTINEL = -777.25
"""Prefilled into outputs to see whether the C wrote them (exact in float and double)."""

SPECS: dict[str, FunctionSpec] = {}


def spec_of(name: str) -> FunctionSpec:
    if name not in SPECS:
        SPECS[name] = catalog.function_spec(name)
    return SPECS[name]


def inputs_at(name: str, n: int = N_POINTS) -> list[list[np.ndarray]]:
    """``n`` seeded in-domain input tuples of function ``name`` (``p`` at its defaults)."""
    rng = np.random.default_rng([SEED, catalog.FUNCTION_NAMES.index(name)])
    return [sampling.random_inputs(spec_of(name), rng) for _ in range(n)]


@pytest.fixture(scope="module")
def files() -> dict[str, str]:
    return render_c(catalog.function_specs(), TEST_BANNER)


@pytest.fixture(scope="module")
def libs(files: dict[str, str], tmp_path_factory: pytest.TempPathFactory) -> dict[str, CLibrary]:
    specs = catalog.function_specs()
    out = {}
    for precision in PRECISIONS:
        # float: no double arithmetic may sneak in (a bare literal, a double libm call)
        extra = ("-Wdouble-promotion", "-Wfloat-conversion") if precision == "float" else ()
        directory = tmp_path_factory.mktemp(f"c_{precision}")
        out[precision] = build_library(
            specs, directory, precision=precision, files=files, extra_flags=extra
        )
    return out


def stable_reference(spec: FunctionSpec) -> Callable[..., list[np.ndarray]]:
    """``lambdify`` of the spec with ``1 - tanh(a)**2`` as ``cosh(a)**-2`` (an exact identity,
    checked at 40 digits by :func:`test_stable_forms_preserve_values`): numpy's own rounding
    of the cancelling form would otherwise be the error measured, not the C's."""
    outputs = tuple(dataclasses.replace(p, entries=tuple(stable_forms(list(p.entries))))
                    for p in spec.outputs)  # fmt: skip
    ref = lambdify_spec(dataclasses.replace(spec, outputs=outputs))

    def f(*values: np.ndarray) -> list[np.ndarray]:
        with np.errstate(over="ignore"):  # cosh(a) -> inf gives sech2 -> 0, its value
            return ref(*values)

    return f


def rounding_errors(got: np.ndarray, want: np.ndarray, scale: np.ndarray) -> np.ndarray:
    """``|got - want| / scale``, points x elements; an exact zero must come out exactly."""
    diff = np.abs(got - want)
    out: np.ndarray = np.divide(diff, scale, out=np.where(diff == 0, 0.0, np.inf),
                                where=scale > 0)  # fmt: skip
    return out


def rounding_scale(
    ref: Callable[..., list[np.ndarray]],
    point: list[np.ndarray],
    eps: float,
    rng: np.random.Generator,
) -> tuple[np.ndarray, np.ndarray]:
    """The reference at ``point`` and its rounding scale there (see ROUNDING_FACTOR)."""
    base = np.concatenate(ref(*point))
    spread = np.zeros_like(base)
    for _ in range(N_PERTURB):
        moved = [v * (1 + eps * rng.uniform(-1, 1, v.shape)) for v in point]
        spread = np.maximum(spread, np.abs(np.concatenate(ref(*moved)) - base))
    return base, np.maximum(spread, ABS_FLOOR_ULPS * eps * np.abs(base))


def compare(lib: CLibrary, name: str) -> tuple[float, str, np.ndarray]:
    """Worst error of the C in rounding scales of the reference, where, and the C's outputs."""
    spec = spec_of(name)
    ref = stable_reference(spec)
    dtype = PRECISIONS[lib.precision][0]
    eps = float(np.finfo(dtype).eps)
    rng = np.random.default_rng([SEED, catalog.FUNCTION_NAMES.index(name), 1])
    got, want, scales = [], [], []
    for point in inputs_at(name):
        rounded = [np.asarray(v, dtype=dtype).astype(float) for v in point]
        status, outs = lib[name](*rounded)
        assert status == STATUS_CODES["NHM_OK"], f"{name} status {status} at {rounded}"
        got.append(np.concatenate(outs).astype(float))
        value, scale = rounding_scale(ref, rounded, eps, rng)
        want.append(value)
        scales.append(scale)
    err = rounding_errors(np.array(got), np.array(want), np.array(scales))
    i, k = np.unravel_index(np.argmax(err), err.shape)
    elements = [f"{p.name}.{el}" for p in spec.outputs for el in p.elements]
    where = f"{elements[k]} at point {i}: C {got[i][k]!r}, reference {want[i][k]!r}"
    return float(err.max()), where, np.array(got)


@pytest.mark.parametrize("name", catalog.FUNCTION_NAMES)
def test_double_matches_reference(libs: dict[str, CLibrary], name: str) -> None:
    worst, where, _ = compare(libs["double"], name)
    print(f"\n{name} double: {worst:.3g} rounding scales")
    assert worst <= ROUNDING_FACTOR["double"], f"{name}: {worst:.3g} rounding scales ({where})"


@pytest.mark.parametrize("name", catalog.FUNCTION_NAMES)
def test_float_matches_reference(libs: dict[str, CLibrary], name: str) -> None:
    worst, where, _ = compare(libs["float"], name)
    print(f"\n{name} float: {worst:.3g} rounding scales")
    assert worst <= ROUNDING_FACTOR["float"], f"{name}: {worst:.3g} rounding scales ({where})"


VALVE_FUNCTIONS = [n for n in catalog.FUNCTION_NAMES if "virtual" not in n and "observer" not in n]
"""Functions with a spool: the plants (input u) and the laws (output u), not the observers."""


@pytest.mark.parametrize("name", VALVE_FUNCTIONS)
def test_both_valve_modes_sampled(libs: dict[str, CLibrary], name: str) -> None:
    """Each spool runs both ways at the points above: as a plant input or a controller output."""
    spec = spec_of(name)
    names = [p.name for p in spec.inputs]
    if "u" in names:
        u = np.array([point[names.index("u")] for point in inputs_at(name)])
    else:
        _, _, got = compare(libs["double"], name)
        u = got[:, : spec.outputs[0].size]
        assert spec.outputs[0].name == "u"
    assert (u > 0).any(axis=0).all() and (u < 0).any(axis=0).all(), f"{name}: u signs {u}"


def _mp_values(spec: FunctionSpec, exprs: list[sp.Expr]) -> Callable[..., list[mpmath.mpf]]:
    """``f(point)``: ``exprs`` at ``point`` in EXACT_DIGITS-digit arithmetic."""
    args = [list(p.entries) for p in spec.all_inputs]
    ssqrt = {"SignedSqrt": lambda d: mpmath.sign(d) * mpmath.sqrt(abs(d))}
    fn = sp.lambdify(args, exprs, modules=[ssqrt, "mpmath"], cse=True)

    def f(point: list[np.ndarray]) -> list[mpmath.mpf]:
        with mpmath.workdps(EXACT_DIGITS):
            return list(fn(*[[mpmath.mpf(float(v)) for v in a] for a in point]))

    return f


def test_double_matches_exact_values(libs: dict[str, CLibrary]) -> None:
    """The full controller against 40-digit values of the original (unrewritten) expressions.

    Tighter than the numpy reference can check: it shows the C's own error, and that
    printing ``1 - tanh(a)**2`` as ``cosh(a)**-2`` is what keeps it small.
    """
    name = "nhm_paper_ctrl"
    spec = spec_of(name)
    exact = _mp_values(spec, [e for p in spec.outputs for e in p.entries])
    ref = stable_reference(spec)
    rng = np.random.default_rng([SEED, 99])
    got, want, scales = [], [], []
    for point in inputs_at(name, 50):
        got.append(np.concatenate(libs["double"][name](*point)[1]))
        want.append([float(v) for v in exact(point)])
        scales.append(rounding_scale(ref, point, float(np.finfo(float).eps), rng)[1])
    worst = rounding_errors(np.array(got), np.array(want), np.array(scales)).max()
    assert worst <= EXACT_FACTOR, f"{name}: {worst:.3g} rounding scales from the exact values"


def test_stable_forms_preserve_values() -> None:
    """The rewrite changes forms, not values: 40-digit evaluations agree, and it did rewrite."""
    spec = spec_of("nhm_paper_reduced_ctrl")
    exprs = [e for p in spec.outputs for e in p.entries]
    stable = stable_forms(exprs)
    assert any(e.atoms(sp.cosh) for e in stable), "nothing was rewritten"
    left = {1 - t**2 for e in stable for t in e.atoms(sp.tanh)}
    assert not any(left & e.atoms(sp.Add) for e in stable), "a 1 - tanh(a)**2 is left"
    before, after = _mp_values(spec, exprs), _mp_values(spec, stable)
    for point in inputs_at(spec.name, 20):
        for u, v in zip(before(point), after(point), strict=True):
            assert abs(u - v) <= STABLE_RTOL * max(abs(u), mpmath.mpf(1e-300)), (u, v)


ROOT_SELECTS = {"nhm_plant": 4, "nhm_reduced_plant_lugre_valve": 2}
"""Functions of both valve kinds and the valve sums :func:`select_roots` turns into one root
each: two orifices per spool and cylinder side of each cylinder (2 cylinders, 1 cylinder)."""


def _edge_points(spec: FunctionSpec, base: list[np.ndarray]) -> list[list[np.ndarray]]:
    """``base`` with each spool opening a select gates on at 0, and each pressure at 0 and
    at its upper bound (the roots' arguments at their ends)."""
    from nhm_sym.emit.c.rewrites import RootSelect

    ports = enumerate(spec.all_inputs)
    where = {e: (j, i) for j, port in ports for i, e in enumerate(port.entries)}
    values = {e: float(base[j][i]) for e, (j, i) in where.items()}
    selects = {r for e in c_forms(spec) for r in e.atoms(RootSelect)}
    gates = {a for r in selects for a in r.args[0].atoms(sp.Symbol)}
    edits: list[tuple[sp.Basic, float]] = [(a, 0.0) for a in sorted(gates, key=str)]
    for port_name, index, bound in spec.domain:
        if bound.lower == 0:
            entry = next(p for p in spec.inputs if p.name == port_name).entries[index]
            edits += [(entry, 0.0), (entry, float(bound.upper.subs(values)))]
    out = []
    for entry, value in edits:
        point = [a.copy() for a in base]
        j, i = where[entry]
        point[j][i] = value
        out.append(point)
    return out


@pytest.mark.parametrize("name", sorted(ROOT_SELECTS))
def test_root_select_preserves_values(name: str) -> None:
    """One root per valve orifice pair: the forms the C is printed from agree with the
    original sums at 40 digits, in the domain and at its closed ends (spool at 0, pressure
    at 0 and at the supply), and every valve sum was rewritten."""
    from nhm_sym.emit.c.rewrites import RootSelect

    spec = spec_of(name)
    exprs = [e for p in spec.outputs for e in p.entries]
    forms = c_forms(spec)
    selects = set().union(*(e.atoms(RootSelect) for e in forms))
    assert len(selects) == ROOT_SELECTS[name], selects
    plain = [e.rewrite(sp.Piecewise) for e in forms]
    before, after = _mp_values(spec, exprs), _mp_values(spec, plain)
    points = inputs_at(name, 20)
    for point in points + _edge_points(spec, points[0]):
        for u, v in zip(before(point), after(point), strict=True):
            assert abs(u - v) <= STABLE_RTOL * max(abs(u), mpmath.mpf(1e-300)), (u, v)


def test_root_select_needs_both_roots_nonnegative() -> None:
    """The sum becomes one root only where both roots' arguments are known >= 0 and both
    gates open on the same opening: otherwise the root not taken could be NaN, which the
    sum would pass on (status 3) and the select would drop."""
    from nhm_sym.emit.c.rewrites import RootSelect, select_roots

    a, b, x, ps = sp.symbols("a b x ps", real=True)
    valve = sp.Max(0, a) * sp.sqrt(x) + sp.Min(0, a) * sp.sqrt(ps - x)
    known = frozenset({x, ps - x})
    assert select_roots([valve], known) == [a * RootSelect(a, x, ps - x)]
    assert select_roots([valve], frozenset({x})) == [valve]
    other = sp.Max(0, a) * sp.sqrt(x) + sp.Min(0, b) * sp.sqrt(ps - x)
    assert select_roots([other], known) == [other]


# --- status codes ---------------------------------------------------------------------------


def _fresh(name: str) -> list[np.ndarray]:
    return [np.array(v, dtype=float) for v in inputs_at(name, 1)[0]]


def _call_expect(lib: CLibrary, name: str, args: list[np.ndarray], code: str) -> None:
    status, outs = lib[name](*args, fill=SENTINEL)
    assert status == STATUS_CODES[code], f"{name}: status {status}, expected {code}"
    for port, out in zip(spec_of(name).outputs, outs, strict=True):
        assert (out == SENTINEL).all(), f"{name}: output {port.name} written on error: {out}"


@pytest.mark.parametrize("precision", list(PRECISIONS))
@pytest.mark.parametrize("name", catalog.FUNCTION_NAMES)
def test_nonfinite_inputs_rejected(libs: dict[str, CLibrary], name: str, precision: str) -> None:
    spec = spec_of(name)
    for j, port in enumerate(spec.all_inputs):
        for index in sorted({0, port.size - 1}):
            for bad in (np.nan, np.inf, -np.inf):
                args = _fresh(name)
                args[j][index] = bad
                _call_expect(libs[precision], name, args, "NHM_ERR_NONFINITE_INPUT")


def _bounds(spec: FunctionSpec) -> list[tuple[int, int, float, float, bool, str]]:
    """(input index, element, lower, upper, strict, what) at the default parameters."""
    p = dict(zip(spec.params.entries, spec.param_defaults, strict=True))
    names = [port.name for port in spec.inputs]
    return [
        (names.index(port), i, float(b.lower.xreplace(p)), float(b.upper.xreplace(p)), b.strict,
         b.what)
        for port, i, b in spec.domain
    ]  # fmt: skip


@pytest.mark.parametrize("precision", list(PRECISIONS))
@pytest.mark.parametrize("name", catalog.FUNCTION_NAMES)
def test_outside_domain_rejected(libs: dict[str, CLibrary], name: str, precision: str) -> None:
    bounds = _bounds(spec_of(name))
    assert any("piston" in b[5] for b in bounds) and any("pressure" in b[5] for b in bounds)
    for j, i, lo, hi, strict, what in bounds:
        span = hi - lo
        bad = [lo - 0.01 * span, hi + 0.01 * span] + ([lo, hi] if strict else [])
        if "pressure" in what:
            bad.append(-1.0)  # a negative pressure: cavitation, the model does not hold
        for value in bad:
            args = _fresh(name)
            args[j][i] = value
            _call_expect(libs[precision], name, args, "NHM_ERR_DOMAIN")


@pytest.mark.parametrize("name", catalog.FUNCTION_NAMES)
def test_closed_bounds_accepted(libs: dict[str, CLibrary], name: str) -> None:
    """Pressures may sit exactly at 0 or ps: the domain is closed there."""
    for j, i, lo, hi, strict, _ in _bounds(spec_of(name)):
        if strict:
            continue
        for value in (lo, hi):
            args = _fresh(name)
            args[j][i] = value
            status, outs = libs["double"][name](*args, fill=SENTINEL)
            assert status == STATUS_CODES["NHM_OK"], f"{name}: status {status} at {value}"
            assert all(np.isfinite(o).all() and (o != SENTINEL).all() for o in outs)


@pytest.mark.parametrize("precision", list(PRECISIONS))
@pytest.mark.parametrize("name", catalog.FUNCTION_NAMES)
def test_nonfinite_output_rejected(libs: dict[str, CLibrary], name: str, precision: str) -> None:
    """Velocities (and a law's reference) near the type's largest value overflow the
    pressure rates (the adaptation rates): finite inputs in the domain, non-finite results,
    nothing written."""
    spec = spec_of(name)
    args = _fresh(name)
    state = spec.inputs[0]
    big = float(np.finfo(PRECISIONS[precision][0]).max) / 16
    for i, unit in enumerate(state.units):
        if unit == "m/s":
            args[0][i] = big
    if spec.inputs[1].name == "r":  # a law may read no velocity (the rig laws): its error's
        args[1][0] = big  # rate overflows on the reference instead
    _call_expect(libs[precision], name, args, "NHM_ERR_NONFINITE_OUTPUT")


@pytest.mark.parametrize("name", catalog.FUNCTION_NAMES)
def test_nonphysical_parameter_rejected(libs: dict[str, CLibrary], name: str) -> None:
    """A zero piston mass (or, where no mass enters, piston area) would divide by zero:
    refused as a parameter, nothing written."""
    spec = spec_of(name)
    args = _fresh(name)
    which = "m1" if "m1" in spec.params.elements else "A1"
    args[-1][spec.params.elements.index(which)] = 0.0
    _call_expect(libs["double"], name, args, "NHM_ERR_PARAM")


# --- the text of the C ----------------------------------------------------------------------


def _defines(text: str) -> dict[str, str]:
    return dict(re.findall(r"^#define (\w+) +(.*?)\s*(?:/\*.*)?$", text, flags=re.M))


def test_status_codes_in_common_header(files: dict[str, str]) -> None:
    defines = _defines(files[COMMON_HEADER])
    assert {n: int(defines[n]) for n, _, _ in STATUS} == dict(STATUS_CODES)
    assert len(set(STATUS_CODES.values())) == len(STATUS_CODES)
    assert STATUS_CODES["NHM_OK"] == 0


@pytest.mark.parametrize("name", catalog.FUNCTION_NAMES)
def test_header_documents_layout(files: dict[str, str], name: str) -> None:
    spec = spec_of(name)
    header = files[f"{name}.h"]
    for port in spec.all_inputs + spec.outputs:
        prefix = f"{name.upper()}_{port.name.upper()}"
        assert f"#define {prefix}_SIZE {port.size}\n" in header
        for i, (el, unit) in enumerate(zip(port.elements, port.units, strict=True)):
            line = rf"^#define {prefix}_{el} +{i} /\* \[{re.escape(unit)}\] \*/$"
            assert re.search(line, header, flags=re.M), f"{name}: {port.name}[{i}] {el} [{unit}]"
    block = header.split(f"#define {name.upper()}_P_DEFAULT")[1].split("\n    }")[0]
    rows = re.findall(r"^ +(\S+), /\* (\d+) (\w+) \[(.*)\] \*/ \\$", block, flags=re.M)
    assert [float(v) for v, _, _, _ in rows] == list(spec.param_defaults)
    assert [(int(i), el) for _, i, el, _ in rows] == list(enumerate(spec.params.elements))
    signature = ", ".join(
        [f"const real {p.name}[{p.size}]" for p in spec.all_inputs]
        + [f"real {p.name}[{p.size}]" for p in spec.outputs]
    )
    assert f"int {name}({signature});" in re.sub(r"\(\s+", "(", re.sub(r",\s+", ", ", header))


@pytest.mark.parametrize("name", catalog.FUNCTION_NAMES)
def test_banner(files: dict[str, str], name: str) -> None:
    for suffix in ("h", "c"):
        text = files[f"{name}.{suffix}"]
        head = text.split("*/")[0]
        assert "DO NOT EDIT" in head
        assert f"templates/c/function.{suffix}.jinja" in head
        assert spec_of(name).source in head
        for key in ("generator", "sympy", "casadi", "jinja2"):
            assert TEST_BANNER[key] in head, key


def test_no_state_heap_or_foreign_headers(files: dict[str, str]) -> None:
    local = set(files)
    for fname, text in files.items():
        code = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
        includes = re.findall(r'^#include ([<"].*[>"])', code, flags=re.M)
        for inc in includes:
            assert inc == "<math.h>" or inc.strip('"') in local, f"{fname} includes {inc}"
        statics = re.findall(r"\bstatic\b(?! inline)", code)
        assert not statics, f"{fname}: static storage"
        assert not re.search(r"\b(malloc|calloc|realloc|free|alloca)\b", code), fname
        if fname.endswith(".h"):
            assert '#ifdef __cplusplus\nextern "C" {' in code, f"{fname}: no extern C guard"
        else:
            assert "NHM_POW" not in code, f"{fname}: pow() where products were expected"
            # every file-scope name is a function: no globals at all
            assert not re.search(r"^(?!int |\{|\}|#| |$).+", code, flags=re.M), fname


def test_render_of_a_function_depends_only_on_its_spec(files: dict[str, str]) -> None:
    """Rendered alone, a function's files are those of the whole render; a changed default
    changes exactly its initializer line in the header and nothing in the source."""
    for name in ("nhm_reduced_plant", "nhm_paper_reduced_ctrl"):
        alone = render_c([spec_of(name)], TEST_BANNER)
        assert alone[f"{name}.h"] == files[f"{name}.h"] and alone[f"{name}.c"] == files[f"{name}.c"]
        spec = spec_of(name)
        k = spec.params.elements.index("m1")
        defaults = list(spec.param_defaults)
        defaults[k] = 7.25
        moved = dataclasses.replace(spec, param_defaults=tuple(defaults))
        other = render_c([moved], TEST_BANNER)
        assert other[f"{name}.c"] == files[f"{name}.c"]
        old_h, new_h = files[f"{name}.h"].splitlines(), other[f"{name}.h"].splitlines()
        changed = [(a, b) for a, b in zip(old_h, new_h, strict=True) if a != b]
        tail = f", /* {k} m1 [kg] */ \\"
        assert changed == [("        6.0" + tail, "        7.25" + tail)]


def test_render_independent_of_hash_seed() -> None:
    """Another interpreter, another PYTHONHASHSEED, the same bytes (two small functions)."""
    names = ["nhm_reduced_plant_lugre", "nhm_paper_reduced_ctrl"]
    script = (
        "import hashlib, json\n"
        "from nhm_sym.testing.cbuild import TEST_BANNER\nfrom nhm_sym import catalog\n"
        "from nhm_sym.emit.c import render_c\n"
        f"files = render_c([catalog.function_spec(n) for n in {names!r}], TEST_BANNER)\n"
        "print(json.dumps({k: hashlib.sha256(v.encode()).hexdigest() for k, v in files.items()}))"
    )
    here = render_c([spec_of(n) for n in names], TEST_BANNER)
    want = {k: hashlib.sha256(v.encode()).hexdigest() for k, v in here.items()}
    root = Path(__file__).resolve().parents[1]
    for seed in ("1", "4242"):
        env = dict(os.environ, PYTHONHASHSEED=seed)
        proc = subprocess.run([sys.executable, "-c", script], cwd=root, env=env,
                              capture_output=True, text=True, check=True)  # fmt: skip
        assert json.loads(proc.stdout) == want, f"PYTHONHASHSEED={seed}"


# --- other compilers ------------------------------------------------------------------------


def _compile_each(files: dict[str, str], directory: Path, cmd: list[str]) -> None:
    for src in write_sources(files, directory):
        for defines in ([], ["-DNHM_REAL_FLOAT"]):
            run_compiler([*cmd, *defines, "-c", str(src), "-o", str(src.with_suffix(".o"))],
                         directory)  # fmt: skip


@pytest.mark.skipif(not have_compiler("c++"), reason="no c++ on PATH")
def test_compiles_as_cxx(files: dict[str, str], tmp_path: Path) -> None:
    _compile_each(files, tmp_path, ["c++", "-x", "c++", "-Wall", "-Wextra", "-Werror"])


@pytest.mark.skipif(not have_compiler("clang"), reason="clang is not installed on this machine")
def test_compiles_with_clang(files: dict[str, str], tmp_path: Path) -> None:
    _compile_each(files, tmp_path, ["clang", *STRICT_FLAGS])


# --- refusals -------------------------------------------------------------------------------


def _toy_spec(element: str, output: sp.Expr) -> FunctionSpec:
    a, k = sp.Symbol("a", real=True), sp.Symbol("k", real=True)
    x = Port("x", (a,), (element,), ("m",), "state")
    p = Port("p", (k,), ("k",), ("1",), "parameters")
    y = Port("y", (output.subs(sp.Symbol("A"), a),), ("y",), ("m",), "result")
    return FunctionSpec("toy", "test", "a toy", (x,), (y,), p, (1.0,), ())


def test_refuses_what_c_cannot_say() -> None:
    a = sp.Symbol("a", real=True)
    render_c([_toy_spec("a", a**3 + sp.sqrt(a))], TEST_BANNER)  # the toy itself is fine
    with pytest.raises(GenerationError, match="gamma"):
        render_c([_toy_spec("a", sp.gamma(a))], TEST_BANNER)
    with pytest.raises(GenerationError, match="'1a'"):
        render_c([_toy_spec("1a", a)], TEST_BANNER)
    with pytest.raises(GenerationError, match="'t3'"):
        render_c([_toy_spec("t3", a)], TEST_BANNER)
    with pytest.raises(GenerationError, match="jinja2"):
        render_c([_toy_spec("a", a)], {k: v for k, v in TEST_BANNER.items() if k != "jinja2"})

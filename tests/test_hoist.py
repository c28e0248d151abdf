"""Hoisting: ``<name>_eval(<name>_hoist(p), ...)`` against the one-call ``<name>(..., p)``
of every generated function, bit for bit at seeded in-domain points (double and float),
the same statuses in the same precedence for bad inputs, and ``_hoist`` refusing bad
parameters with the one-call function's statuses, writing nothing; and the grouping pass
and the split on their own."""

from __future__ import annotations

import ctypes
import math
import re
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import sympy as sp

from nhm_sym import generated
from nhm_sym.catalog import function_spec
from nhm_sym.emit.c.hoist import hoist
from nhm_sym.emit.c.rewrites import ParamGroup, group_parameters
from nhm_sym.emit.spec import FunctionSpec
from nhm_sym.rules import param_rules
from nhm_sym.symbols import SignedSqrt
from nhm_sym.testing import cbuild
from nhm_sym.testing.sampling import random_inputs

GEN = Path(__file__).resolve().parents[1] / "generated" / "c"
NAMES = [f["name"] for f in generated.manifest()["functions"]]
POINTS = 60
"""Seeded points per function and precision (each with its own perturbed parameters)."""
PARAM_SPREAD = (1.0, 1.1)
"""Each parameter scaled by a factor drawn from this range, then clipped to its rule's
upper bound: signs and zeros stay, every rule still holds, and the strokes and the supply
pressure only grow, so the points drawn at the defaults stay in the domain."""
SEED = 20261215


def _spec(name: str) -> FunctionSpec:
    return function_spec(name)


def _hoisted_size(name: str) -> int:
    text = (GEN / f"{name}.h").read_text()
    match = re.search(rf"#define {name.upper()}_HOISTED_SIZE +(\d+)", text)
    assert match, f"{name}.h has no {name.upper()}_HOISTED_SIZE"
    return int(match.group(1))


class Hoisted:
    """One function's three entry points, bound through ctypes."""

    def __init__(self, lib: Any, spec: FunctionSpec, dtype: Any) -> None:
        self.spec, self.dtype = spec, dtype
        self.n = spec.params.size + max(_hoisted_size(spec.name), 1)
        ptr = np.ctypeslib.ndpointer(dtype=dtype, ndim=1, flags="C_CONTIGUOUS")
        self.one = getattr(lib, spec.name)
        self.one.argtypes = [ptr] * (len(spec.all_inputs) + len(spec.outputs))
        self.hoist_fn = getattr(lib, f"{spec.name}_hoist")
        self.hoist_fn.argtypes = [ptr, ptr]
        self.eval_fn = getattr(lib, f"{spec.name}_eval")
        self.eval_fn.argtypes = [ptr] * (1 + len(spec.inputs) + len(spec.outputs))
        for f in (self.one, self.hoist_fn, self.eval_fn):
            f.restype = ctypes.c_int

    def _arr(self, v: Any) -> np.ndarray:
        return np.ascontiguousarray(np.asarray(v, dtype=self.dtype).reshape(-1))

    def _outs(self) -> list[np.ndarray]:
        return [np.full(p.size, np.nan, dtype=self.dtype) for p in self.spec.outputs]

    def one_call(self, inputs: list[Any]) -> tuple[int, list[np.ndarray]]:
        outs = self._outs()
        return int(self.one(*[self._arr(v) for v in inputs], *outs)), outs

    def hoist(self, p: Any, h: np.ndarray | None = None) -> tuple[int, np.ndarray]:
        h = np.full(self.n, -7.0, dtype=self.dtype) if h is None else h
        return int(self.hoist_fn(h, self._arr(p))), h

    def eval(self, h: np.ndarray, inputs: list[Any]) -> tuple[int, list[np.ndarray]]:
        outs = self._outs()
        return int(self.eval_fn(h, *[self._arr(v) for v in inputs], *outs)), outs


@pytest.fixture(scope="module", params=["double", "float"])
def libs(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> dict:
    """The committed generated C, compiled with the strict flags, bound per function."""
    files = {p.name: p.read_text() for p in GEN.glob("*.[ch]")}
    files = {k: v for k, v in files.items() if not k.endswith(("_controller.c", "_controller.h"))}
    specs = [_spec(n) for n in NAMES]
    lib = cbuild.build_library(
        specs, tmp_path_factory.mktemp(f"hoist_{request.param}"), precision=request.param,
        files=files,
    )  # fmt: skip
    raw = ctypes.CDLL(str(lib.path))
    dtype = cbuild.PRECISIONS[request.param][0]
    return {s.name: Hoisted(raw, s, dtype) for s in specs}


def _points(spec: FunctionSpec, rng: np.random.Generator) -> list[list[np.ndarray]]:
    rules = param_rules(spec.params.elements, spec.source)
    upper = np.array([np.inf if r is None or r.upper is None else r.upper for r in rules])
    out = []
    for _ in range(POINTS):
        inputs = random_inputs(spec, rng)
        p = inputs[-1] * rng.uniform(*PARAM_SPREAD, size=inputs[-1].size)
        inputs[-1] = np.minimum(p, upper)
        out.append(inputs)
    return out


def test_every_function_has_constants_to_hoist(libs) -> None:
    """Each plant and law takes parameter-only work out of the per-call path."""
    for name in NAMES:
        assert _hoisted_size(name) > 0, name


@pytest.mark.parametrize("name", NAMES)
def test_eval_of_hoist_is_the_one_call_bit_for_bit(libs, name: str) -> None:
    f = libs[name]
    rng = np.random.default_rng([SEED, NAMES.index(name)])
    for inputs in _points(f.spec, rng):
        status, want = f.one_call(inputs)
        assert status == 0, (name, inputs)
        hs, h = f.hoist(inputs[-1])
        assert hs == 0
        es, got = f.eval(h, inputs[:-1])
        assert es == 0
        for g, w in zip(got, want, strict=True):
            assert g.tobytes() == w.tobytes(), (name, g, w)


def _bad_inputs(spec: FunctionSpec, good: list[np.ndarray]) -> list[tuple[str, list[Any]]]:
    """NaN and Inf in each non-parameter input, each domain bound crossed."""
    cases = []
    for k, port in enumerate(spec.inputs):
        for i in range(port.size):
            for bad in (math.nan, math.inf):
                x = [v.copy() for v in good]
                x[k][i] = bad
                cases.append((f"{port.name}[{i}] = {bad}", x))
    values = {}
    for k, port in enumerate(spec.inputs):
        for entry, v in zip(port.entries, good[k], strict=True):
            values[entry] = float(v)
    for entry, v in zip(spec.params.entries, good[-1], strict=True):
        values[entry] = float(v)
    for port_name, index, bound in spec.domain:
        k = [p.name for p in spec.inputs].index(port_name)
        for side in (bound.lower, bound.upper):
            edge = float(side.subs(values))
            if math.isfinite(edge):
                for step in (-1e-3, 1e-3):
                    x = [v.copy() for v in good]
                    x[k][index] = edge + step * max(abs(edge), 1.0)
                    cases.append((f"{port_name}[{index}] = {x[k][index]}", x))
    return cases


@pytest.mark.parametrize("name", NAMES)
def test_eval_statuses_are_the_one_calls(libs, name: str) -> None:
    """A bad input gives eval the one-call status (the same precedence) and writes nothing."""
    f = libs[name]
    rng = np.random.default_rng([SEED, 1, NAMES.index(name)])
    good = random_inputs(f.spec, rng)
    _, h = f.hoist(good[-1])
    statuses = set()
    for what, x in _bad_inputs(f.spec, good):
        want, _ = f.one_call(x)
        got, outs = f.eval(h, x[:-1])
        assert got == want, (name, what, got, want)
        if got != 0:
            assert all(np.isnan(o).all() for o in outs), (name, what, "wrote outputs")
        statuses.add(got)
    assert 1 in statuses and (2 in statuses or not f.spec.domain), statuses


def _bad_params(spec: FunctionSpec) -> list[tuple[str, int, float]]:
    rules = param_rules(spec.params.elements, spec.source)
    out = []
    for i, (el, rule) in enumerate(zip(spec.params.elements, rules, strict=True)):
        out += [(el, i, math.nan), (el, i, -math.inf)]
        if rule is not None:
            out.append((el, i, rule.lower if rule.strict else rule.lower - 1.0))
            if rule.upper is not None:
                out.append((el, i, rule.upper + 1.0))
    return out


@pytest.mark.parametrize("name", NAMES)
def test_hoist_refuses_bad_parameters_as_the_one_call_does(libs, name: str) -> None:
    """NaN, -Inf and each rule broken: hoist returns the one-call status, h untouched."""
    f = libs[name]
    rng = np.random.default_rng([SEED, 2, NAMES.index(name)])
    good = random_inputs(f.spec, rng)
    _, h = f.hoist(good[-1])
    before = h.tobytes()
    for el, i, value in _bad_params(f.spec):
        p = good[-1].copy()
        p[i] = value
        want, _ = f.one_call([*good[:-1], p])
        got, _ = f.hoist(p, h)
        assert got == want != 0, (name, el, value, got, want)
        assert h.tobytes() == before, (name, el, "hoist wrote h")


def test_grouping_gathers_parameter_factors() -> None:
    k, a, m = sp.symbols("k a m", positive=True)
    x, y = sp.symbols("x y", real=True)
    params = frozenset({k, a, m})
    e = 2 * k * a * x / m + k + a + y
    (got,) = group_parameters([e], params)
    assert got.has(ParamGroup(2 * k * a / m)) and got.has(ParamGroup(k + a))
    assert sp.simplify(got.replace(ParamGroup, lambda v: v) - e) == 0
    # one parameter factor alone: nothing to group
    assert group_parameters([k * x], params) == [k * x]


@pytest.mark.parametrize("name", ["nhm_reduced_plant", "nhm_reduced_ctrl"])
def test_split_leaves_no_parameter_only_work_per_call(name: str) -> None:
    """After hoist, no state-dependent expression holds a non-atomic subexpression of
    parameters and constants only; every constant is one."""
    spec = _spec(name)
    params = frozenset(spec.params.entries)
    exprs = [e for port in spec.outputs for e in port.entries]
    grouped = group_parameters(exprs, params)
    replacements, reduced = sp.cse(grouped, symbols=sp.numbered_symbols("t", real=True))
    h = hoist(replacements, reduced, params, "t")
    fixed = set(params) | {s for s, _ in h.constants}
    for sym, sub in h.constants:
        assert sub.free_symbols <= fixed, sym
    for e in [sub for _, sub in h.temporaries] + list(h.outputs):
        for node in sp.preorder_traversal(e):
            if node.args:
                assert not node.free_symbols <= fixed, (name, node)
    # the split computes the same values, in 50-digit arithmetic
    rng = np.random.default_rng(SEED)
    subs = {e: sp.Float(repr(rng.uniform(1, 2)), DIGITS) for e in params}
    for port in spec.inputs:
        subs.update({e: sp.Float(repr(rng.uniform(0.1, 0.2)), DIGITS) for e in port.entries})
    values = dict(subs)
    for sym, sub in (*h.constants, *h.temporaries):
        values[sym] = _plain(sub).xreplace(values)
    for got, want in zip(h.outputs, exprs, strict=True):
        g = complex(sp.N(_plain(got).xreplace(values), DIGITS))
        w = complex(sp.N(_plain(want).xreplace(subs), DIGITS))
        assert abs(g - w) <= SPLIT_RTOL * max(abs(w), 1.0), (name, g, w)


DIGITS = 50
"""Digits of the arithmetic the split is checked in."""
SPLIT_RTOL = 1e-40
"""The split against the unsplit outputs at DIGITS digits: only the last digits of the
50-digit arithmetic may differ (the same operations in another grouping)."""


def _plain(e: sp.Expr) -> sp.Expr:
    """``e`` with the inert grouping removed and the signed root written out."""
    e = e.replace(ParamGroup, lambda v: v)
    return e.replace(SignedSqrt, lambda a: sp.sign(a) * sp.sqrt(sp.Abs(a)))


def _per_call_count(exprs: list[sp.Expr], params: frozenset[sp.Symbol]) -> int:
    """count_ops of the state-dependent temporaries and outputs after cse and the split,
    computed here from sympy's cse and the split, not through lower."""
    replacements, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("t", real=True),
                                   order="canonical")  # fmt: skip
    h = hoist(replacements, reduced, params, "t")
    return int(sp.count_ops([sub for _, sub in h.temporaries] + list(h.outputs)))


GROUPING_RECORD = re.compile(
    r"grouped before cse: (yes|no) \((\d+) operations per call\s+\*\s+grouped, (\d+) not"
)


@pytest.mark.parametrize("name", ["nhm_reduced_plant", "nhm_virtual", "nhm_ctrl"])
def test_grouping_is_chosen_by_the_per_call_count(name: str) -> None:
    """The emitted C is grouped exactly where grouping leaves fewer operations per call
    (nhm_ctrl gains; nhm_reduced_plant and nhm_virtual would lose, now that the split groups
    parameter factors after cse too), and its recorded per-call count is the chosen form's."""
    from nhm_sym.emit.c.lower import c_forms

    spec = _spec(name)
    params = frozenset(e for e in spec.params.entries if isinstance(e, sp.Symbol))
    exprs = c_forms(spec)
    plain = _per_call_count(exprs, params)
    grouped = _per_call_count(group_parameters(exprs, params), params)
    text = (GEN / f"{name}.c").read_text()
    match = GROUPING_RECORD.search(text)
    assert match, f"{name}.c does not record its grouping"
    assert match.groups() == ("yes" if grouped < plain else "no", str(grouped), str(plain))
    ops_eval = re.search(r"after, (\d+) of them\s+\* per call", text)
    assert ops_eval and int(ops_eval.group(1)) == min(grouped, plain)
    assert grouped != plain  # each case decides one way, none by the tie rule


def test_every_function_records_its_choice() -> None:
    for name in NAMES:
        match = GROUPING_RECORD.search((GEN / f"{name}.c").read_text())
        assert match, f"{name}.c does not record its grouping"
        chosen, grouped, plain = match.group(1), int(match.group(2)), int(match.group(3))
        assert chosen == ("yes" if grouped < plain else "no"), (name, match.groups())
    # the paper's full law is the one the grouping made slower: it stays ungrouped
    match = GROUPING_RECORD.search((GEN / "nhm_paper_ctrl.c").read_text())
    assert match and match.group(1) == "no"


def test_choose_grouping_decides_by_count_and_keeps_ties_plain() -> None:
    from nhm_sym.emit.c.hoist import choose_grouping

    k, a = sp.symbols("k a", positive=True)
    x = sp.Symbol("x", real=True)
    params = frozenset({k, a})
    # k*a*x: k*a is hoisted either way (grouped before cse, or by the split after it), one
    # product is left per call: a tie, so the plain form
    h, g = choose_grouping([k * a * x], params, "t")
    assert (g.grouped, g.ops_grouped, g.ops_plain) == (False, 1, 1)
    assert [str(e) for e in h.outputs] == [f"{h.constants[0][0]}*x"]
    assert h.constants[0][1] == k * a
    # k*x: nothing to group, the same count both ways: the plain form
    h, g = choose_grouping([k * x], params, "t")
    assert (g.grouped, g.ops_grouped, g.ops_plain) == (False, 1, 1)
    assert h.outputs == (k * x,)

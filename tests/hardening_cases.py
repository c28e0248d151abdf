"""Inputs for the hardening checks, built from the committed ``generated/`` alone.

A test helper, not part of the package. :func:`manifest_spec` turns a manifest entry
into a :class:`FunctionSpec` whose entries are plain symbols (enough for sampling and
for binding the C through ctypes), so the C under test is the committed C and
nothing is derived. :func:`adversarial_cases` lists the bad and extreme inputs of
issue 7 with the status each must get, decided here from the kind of breakage (not
from the code under test): a NaN is status 1 wherever it is, a zero mass status 4,
a piston at its end stop status 2, and so on.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy as sp

from nhm_sym import generated
from nhm_sym.emit.c import STATUS_CODES
from nhm_sym.emit.spec import FunctionSpec, Port
from nhm_sym.params import MIN_RATIO, NONNEGATIVE, POSITIVE, UNIT_INTERVAL
from nhm_sym.plant import Bound
from nhm_sym.testing import sampling

OK = STATUS_CODES["NHM_OK"]
NONFINITE = STATUS_CODES["NHM_ERR_NONFINITE_INPUT"]
DOMAIN = STATUS_CODES["NHM_ERR_DOMAIN"]
OVERFLOW = STATUS_CODES["NHM_ERR_NONFINITE_OUTPUT"]
PARAM = STATUS_CODES["NHM_ERR_PARAM"]
OK_OR_OVERFLOW = frozenset({OK, OVERFLOW})
"""Finite, physical and in the domain, but extreme: a result, or an overflow reported."""

DENORMALS = (5e-324, -5e-324, 2.2250738585072014e-308, -2.2250738585072014e-308)
"""The smallest subnormal and the smallest normal double, both signs."""
HUGE = (1e300, -1e300, float(np.finfo(float).max), -float(np.finfo(float).max))
NONFINITE_VALUES = (math.nan, math.inf, -math.inf)

# The brief's rules for the design constants, written out here independently of
# nhm_sym.checked.param_rule (which the C is generated from): gains, adaptation gains,
# smoothing widths, weights, projection bounds and layers > 0; nominal friction and
# leakage, adaptation and leak rates, the reference's lead >= 0; the pressure guard's
# thresholds and opening > 0. A test checks the two
# agree on every name.
_DESIGN_POSITIVE_PREFIXES = ("L", "q", "eps", "W", "w_", "k_", "Fmax", "Flay", "Dmax", "Dlay",
                             "Qmax", "Qlay", "dp_")  # fmt: skip
_DESIGN_NONNEGATIVE_PREFIXES = ("C0", "c0", "dC", "dc", "gF", "gD", "gQ", "gC", "sF", "sD", "sQ")
_DESIGN_NONNEGATIVE_NAMES = ("Tm", "Tv", "Tv2")  # the rig laws' reference lead (s, s^2)
# the reduced rig law's pressure guard: its thresholds divide, its opening is a size
_DESIGN_POSITIVE_NAMES = ("p_guard", "v_guard", "u_guard")


def expected_rule(name: str, lugre: bool, source: str) -> tuple[float, bool, float | None] | None:
    """``(lower, strict, upper)`` the parameter must satisfy, or None (any finite value).

    ``lugre``: the function has LuGre friction, whose Stribeck curve divides by ``C_i``;
    ``source`` ``"design ours"``, ``"design ours_rig"``: the full laws drive the mass through
    the dampers ``d_i``.
    """
    if lugre and name in ("C1", "C2"):
        return (0.0, True, None)
    if source.startswith("observer") and name == "t_obs":  # its gains divide by it
        return (0.0, True, None)
    if source.startswith("observer") and name == "zeta_obs":  # poles of modulus 1/t_obs
        return (0.0, True, 1.0)
    if source in ("design ours", "design ours_rig") and name in ("d1", "d2"):
        return (0.0, True, None)
    if name in POSITIVE:
        return (0.0, True, None)
    if name in NONNEGATIVE:
        return (0.0, False, None)
    if name in UNIT_INTERVAL:
        return (0.0, True, 1.0)
    if name in MIN_RATIO:
        return (MIN_RATIO[name], False, None)
    if name in _DESIGN_NONNEGATIVE_NAMES or name.startswith(_DESIGN_NONNEGATIVE_PREFIXES):
        return (0.0, False, None)
    if name in _DESIGN_POSITIVE_NAMES or name.startswith(_DESIGN_POSITIVE_PREFIXES):
        return (0.0, True, None)
    return None


def _port(d: dict[str, Any], tag: str) -> Port:
    entries = tuple(sp.Symbol(f"{tag}_{el}", real=True) for el in d["elements"])
    return Port(d["name"], entries, tuple(d["elements"]), tuple(d["units"]), d["doc"])


def manifest_spec(name: str) -> FunctionSpec:
    """The committed function ``name`` as a spec of plain symbols (no expressions)."""
    e = generated.entry(name)
    inputs = tuple(_port(p, p["name"]) for p in e["inputs"])
    params = _port(e["params"], "p")
    outputs = tuple(_port(p, "out_" + p["name"]) for p in e["outputs"])
    by_name = {el: s for el, s in zip(params.elements, params.entries, strict=True)}
    domain = []
    for d in e["domain"]:
        lo = sp.sympify(d["lower"], locals={k: v for k, v in by_name.items()})
        hi = sp.sympify(d["upper"], locals={k: v for k, v in by_name.items()})
        domain.append((d["input"], d["index"], Bound(lo, hi, d["strict"], d["what"])))
    return FunctionSpec(
        name=name, source=e["source"], doc=e["doc"], inputs=inputs, outputs=outputs,
        params=params, param_defaults=tuple(e["params"]["defaults"]), domain=tuple(domain),
    )  # fmt: skip


@dataclass(frozen=True)
class Limit:
    """A domain bound at given parameters: which input element, its interval."""

    port: int
    index: int
    element: str
    lower: float
    upper: float
    strict: bool
    what: str

    def inside(self, v: float) -> bool:
        return self.lower < v < self.upper if self.strict else self.lower <= v <= self.upper


def limits(spec: FunctionSpec, p: np.ndarray) -> list[Limit]:
    """The domain of ``spec`` at parameter vector ``p``."""
    env = dict(zip(spec.params.entries, (float(v) for v in p), strict=True))
    names = [port.name for port in spec.inputs]
    out = []
    for port, i, b in spec.domain:
        k = names.index(port)
        lo, hi = float(b.lower.xreplace(env)), float(b.upper.xreplace(env))
        out.append(Limit(k, i, spec.inputs[k].elements[i], lo, hi, b.strict, b.what))
    return out


@dataclass(frozen=True)
class Case:
    """One call: a category for the report, where the bad value sits, inputs, allowed statuses."""

    category: str
    where: str
    args: tuple[np.ndarray, ...]
    expected: frozenset[int]


def random_cases(spec: FunctionSpec, n: int, rng: np.random.Generator) -> list[Case]:
    """``n`` in-domain points at the default parameters: status 0 required."""
    return [
        Case("random in-domain point", "-", tuple(sampling.random_inputs(spec, rng)),
             frozenset({OK}))
        for _ in range(n)
    ]  # fmt: skip


def _with(base: tuple[np.ndarray, ...], k: int, i: int, value: float) -> tuple[np.ndarray, ...]:
    args = tuple(np.array(a, dtype=float, copy=True) for a in base)
    args[k][i] = value
    return args


def _nudge(v: float, outward: float) -> float:
    return float(np.nextafter(v, outward))


def adversarial_cases(spec: FunctionSpec, rng: np.random.Generator) -> Iterator[Case]:
    """Every bad or extreme input of issue 7 for ``spec``, each with its required status,
    around one in-domain point drawn from ``rng``."""
    base = tuple(sampling.random_inputs(spec, rng))
    ports = spec.all_inputs
    n_in = len(spec.inputs)
    p_index = len(ports) - 1
    lims = limits(spec, base[-1])
    bounded = {(lim.port, lim.index): lim for lim in lims}

    def label(k: int, i: int) -> str:
        return f"{ports[k].name}[{i}] ({ports[k].elements[i]})"

    # NaN and +-Inf, everywhere (parameters too)
    for k, port in enumerate(ports):
        for i in range(port.size):
            for bad in NONFINITE_VALUES:
                cat = f"{bad} in {'a parameter' if k == p_index else 'an input'}"
                yield Case(cat, label(k, i), _with(base, k, i, bad), frozenset({NONFINITE}))

    # denormals and huge values in the inputs: a bound decides where there is one
    for k in range(n_in):
        for i in range(ports[k].size):
            lim = bounded.get((k, i))
            for v in DENORMALS + HUGE:
                kind = "subnormal/tiny" if abs(v) < 1 else "huge"
                if lim is None:
                    # a tiny value is a zero to the model: a result is required
                    want = frozenset({OK}) if abs(v) < 1 else OK_OR_OVERFLOW
                    yield Case(f"{kind} unbounded input", label(k, i), _with(base, k, i, v), want)
                else:
                    if lim.inside(v):
                        want, cat = frozenset({OK}), f"{kind} bounded input, inside"
                    else:
                        want, cat = frozenset({DOMAIN}), f"{kind} bounded input, outside"
                    yield Case(cat, label(k, i), _with(base, k, i, v), want)

    # pistons at and past the end stops; pressures negative, at the limits, above supply
    for lim in lims:
        at = (lim.port, lim.index)
        if lim.element == "dt":  # an observer's sample time: (0, its stability bound)
            for v, cat, want in (
                (0.0, "sample time 0", DOMAIN), (-0.0, "sample time -0.0", DOMAIN),
                (-1e-3, "negative sample time", DOMAIN),
                (lim.upper, "sample time at its stability bound", DOMAIN),
                (_nudge(lim.upper, math.inf), "sample time one ulp past its bound", DOMAIN),
                (_nudge(lim.upper, 0.0), "sample time one ulp inside its bound", OK),
                (5e-324, "subnormal sample time", OK),
            ):  # fmt: skip
                yield Case(cat, label(*at), _with(base, *at, v), frozenset({want}))
        elif lim.strict:  # a piston: the open interval (-y0, y0)
            for v in (lim.lower, lim.upper):
                yield Case("piston at an end stop", label(*at), _with(base, *at, v),
                           frozenset({DOMAIN}))  # fmt: skip
                out = _nudge(v, math.copysign(math.inf, v))
                yield Case("piston one ulp past an end stop", label(*at), _with(base, *at, out),
                           frozenset({DOMAIN}))  # fmt: skip
                yield Case("piston at twice its stroke", label(*at), _with(base, *at, 2 * v),
                           frozenset({DOMAIN}))  # fmt: skip
                inside = _nudge(v, 0.0)
                # a chamber one ulp from zero volume: finite but enormous rates
                yield Case("piston one ulp inside an end stop", label(*at),
                           _with(base, *at, inside), OK_OR_OVERFLOW)  # fmt: skip
        elif lim.lower < 0:  # a valve plant's spool: the closed stroke [-xv_max, xv_max]
            for v in (lim.lower, lim.upper):
                yield Case("spool on its stop", label(*at), _with(base, *at, v),
                           frozenset({OK}))  # fmt: skip
                out = _nudge(v, math.copysign(math.inf, v))
                yield Case("spool one ulp past its stop", label(*at), _with(base, *at, out),
                           frozenset({DOMAIN}))  # fmt: skip
                yield Case("spool at twice its stroke", label(*at), _with(base, *at, 2 * v),
                           frozenset({DOMAIN}))  # fmt: skip
        else:  # a pressure: the closed interval [0, ps]
            for v, cat in ((-1.0, "negative pressure (-1 Pa)"),
                           (-lim.upper, "negative pressure (-ps)"),
                           (_nudge(lim.upper, math.inf), "pressure one ulp above supply"),
                           (2 * lim.upper, "pressure at twice supply")):  # fmt: skip
                yield Case(cat, label(*at), _with(base, *at, v), frozenset({DOMAIN}))
            for v, cat in ((0.0, "pressure exactly 0"), (-0.0, "pressure -0.0"),
                           (lim.upper, "pressure exactly at supply")):  # fmt: skip
                yield Case(cat, label(*at), _with(base, *at, v), frozenset({OK}))
    pressures = [lim for lim in lims if not lim.strict and lim.lower == 0]
    for at_supply, cat in ((False, "every pressure 0"), (True, "every pressure at supply")):
        args = tuple(np.array(a, copy=True) for a in base)
        for lim in pressures:
            args[lim.port][lim.index] = lim.upper if at_supply else 0.0
        yield Case(cat, "all pressures", args, frozenset({OK}))

    # zero spool (a plant input), and a controller at zero error
    names = [port.name for port in spec.inputs]
    if "u" in names:
        k = names.index("u")
        for i in range(ports[k].size):
            for v in (0.0, -0.0):
                yield Case("zero spool", label(k, i), _with(base, k, i, v), frozenset({OK}))
        args = tuple(np.array(a, copy=True) for a in base)
        args[k][:] = 0.0
        yield Case("every spool zero", "u", args, frozenset({OK}))
    if "r" in names:
        k = names.index("r")
        args = tuple(np.array(a, copy=True) for a in base)
        args[k][:] = 0.0
        state = args[0]
        for i, unit in enumerate(ports[0].units):
            if unit in ("m", "m/s"):
                state[i] = 0.0  # at rest on a zero reference: every tracking error is zero
        if "dhat" in names:
            args[names.index("dhat")][:] = 0.0
        yield Case("zero error, zero estimates", "x, r, dhat", args, frozenset({OK}))

    # parameters: each rule's violations, its edges, and huge values
    lugre = "sigma0" in spec.params.elements
    for i, el in enumerate(spec.params.elements):
        rule = expected_rule(el, lugre, spec.source)
        good = float(base[-1][i])
        cases: list[tuple[float, str, frozenset[int]]] = []
        for v in HUGE[:2]:
            ok = rule is None or (v > rule[0] and (rule[2] is None or v <= rule[2]))
            cases.append((v, "huge parameter", OK_OR_OVERFLOW if ok else frozenset({PARAM})))
        if rule is not None:
            lo, strict, hi = rule
            cases.append((lo, "parameter at its open lower bound" if strict
                          else "parameter at its closed lower bound",
                          frozenset({PARAM}) if strict else OK_OR_OVERFLOW))  # fmt: skip
            cases.append((_nudge(lo, -math.inf), "parameter one ulp below its lower bound",
                          frozenset({PARAM})))  # fmt: skip
            if strict:  # physical by the rule, absurd in fact: a 5e-324 kg mass
                cases.append((_nudge(lo, math.inf), "parameter one ulp above its open bound",
                              OK_OR_OVERFLOW))  # fmt: skip
            cases.append((lo - 1.0, "parameter 1 below its lower bound", frozenset({PARAM})))
            cases.append((-abs(good) if good else -1.0, "parameter with its sign flipped",
                          frozenset({PARAM})))  # fmt: skip
            if hi is not None:
                cases.append((hi, "parameter at its closed upper bound", OK_OR_OVERFLOW))
                cases.append((_nudge(hi, math.inf), "parameter one ulp above its upper bound",
                              frozenset({PARAM})))  # fmt: skip
        for v, cat, want in cases:
            args = _with(base, p_index, i, v)
            if want == OK_OR_OVERFLOW and not all(
                lim.inside(args[lim.port][lim.index]) for lim in limits(spec, args[-1])
            ):
                want = frozenset({DOMAIN})  # y0 or ps moved past the state: a domain error
            yield Case(cat, label(p_index, i), args, want)

    # the order of the checks: non-finite, then parameters, then the domain; a zero piston
    # mass, or piston area where no mass enters (the rig laws)
    mass = "m1" if "m1" in spec.params.elements else "A1"
    m1 = spec.params.elements.index(mass)
    piston = next(lim for lim in lims if lim.strict)
    bad_p = _with(base, p_index, m1, 0.0)
    both = _with(bad_p, piston.port, piston.index, piston.upper)
    yield Case(f"zero {mass} and piston at end stop",
               f"p[{mass}], " + label(piston.port, piston.index), both,
               frozenset({PARAM}))  # fmt: skip
    nan_too = _with(both, 0, 0, math.nan)
    yield Case(f"NaN, zero {mass} and piston at end stop", f"x[0], p[{mass}], ...", nan_too,
               frozenset({NONFINITE}))  # fmt: skip
    fast = tuple(np.array(a, copy=True) for a in base)
    for i, unit in enumerate(ports[0].units):
        if unit == "m/s":
            fast[0][i] = 1e300
    what = "every velocity"
    if len(ports) > 1 and ports[1].name == "r":  # a law may read no velocity (the rig laws):
        fast[1][0] = 1e307  # its error's rate (gain ~5e2 1/s^2) overflows on the reference
        what = "every velocity at 1e300, the reference"
    # a plant's or a law's rates overflow; an observer's update is linear in its state, with
    # gains of order 1/t_obs^3 m dt^2, so a velocity of 1e300 m/s may stay finite
    linear = spec.source.startswith("observer")
    yield Case(f"{what} huge", what, fast, OK_OR_OVERFLOW if linear else frozenset({OVERFLOW}))
    fast_at_stop = _with(fast, piston.port, piston.index, piston.upper)
    yield Case(f"{what} huge and piston at end stop", f"{what}, piston",
               fast_at_stop, frozenset({DOMAIN}))  # fmt: skip

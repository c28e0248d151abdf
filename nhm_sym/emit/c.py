"""Function specs to standalone C99: ``<name>.h``, ``<name>.c`` and ``nhm_common.h``.

The expression code is sympy's C99 printer after ``sympy.cse`` (canonical order),
with named temporaries ``t0, t1, ...`` and every parameter and input element read
into a ``const`` local of its own name, so the C reads like the math. This path
was chosen over wrapping CasADi's CodeGenerator by measurement: ``nhm_paper_ctrl``
called in a C loop over 64 in-domain points, gcc 12 -O2, best of 11 runs, took
239 ns/call as CasADi's C and 169 ns/call as this printer's C of the same
expressions (both without checks). The checks cost little on the common path: one
balanced sum over every input element (finite unless one is NaN or Inf), the minimum of
the parameter rules and domain bounds written as differences, one branch; only when that
fails do the per-element checks run, to return the status of the first that fails.
``1 - tanh(a)**2`` prints as ``nhm_sech2(a)`` (one ``exp``, see :class:`Sech2`), and where
the same ``a`` also needs ``tanh(a)`` both come from one ``nhm_tanh_sech2(a)`` temporary
(one libm call for the pair, see :class:`TanhSech2`); see ``BENCHMARKS.md`` for the
measured ratios to CasADi's C.

The printer maps every function to a macro of ``nhm_common.h`` (``NHM_SQRT``,
``NHM_TANH``, ...) that selects the float or double libm call, prints numeric
literals as ``NHM_R(...)`` (a ``f`` suffix in float mode, so no double arithmetic
sneaks into a float build), writes small integer powers as multiplications, and
refuses any node it does not know rather than guessing. ``Max`` and ``Min`` print as
``nhm_fmax``/``nhm_fmin``, which propagate NaN where C's ``fmax``/``fmin`` drop it (a 0/0
under a saturation would otherwise come out as a plausible bound). Every function checks
its parameters against :func:`nhm_sym.checked.param_rules` before anything else. Output
is deterministic: everything iterated is in spec order or sorted.
"""

from __future__ import annotations

import hashlib
import importlib.resources
import re
import textwrap
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import jinja2
import sympy as sp
from sympy.printing.c import C99CodePrinter
from sympy.printing.precedence import PRECEDENCE

from ..checked import param_rules
from ..errors import GenerationError, NhmError
from ..symbols import SignedSqrt
from .spec import FunctionSpec, Port

STATUS: tuple[tuple[str, int, str], ...] = (
    ("NHM_OK", 0, "success: every output written"),
    ("NHM_ERR_NONFINITE_INPUT", 1, "an input or parameter element is NaN or +-Inf"),
    (
        "NHM_ERR_DOMAIN",
        2,
        "a state is outside the physical domain: a piston at or past an end stop "
        "(|y_i| >= y0i) or a pressure outside [0, ps]",
    ),
    (
        "NHM_ERR_NONFINITE_OUTPUT",
        3,
        "an output came out NaN or +-Inf although the inputs were finite, in the domain and "
        "the parameters physical: an overflow, e.g. a velocity of 1e300 m/s",
    ),
    (
        "NHM_ERR_PARAM",
        4,
        "a parameter is non-physical (a mass, area, length, supply pressure, gain, weight or "
        "smoothing width <= 0, a negative damping, friction or leakage coefficient, an area "
        "ratio outside (0, 1]); checked before anything is computed",
    ),
)
"""The status codes every generated function returns: (macro, value, meaning).

On any nonzero status the function has written none of its outputs. The checks run
in the order non-finite input (1), parameters (4), domain (2), non-finite output (3):
the first that fails sets the status. :mod:`nhm_sym.checked` raises in the same order."""

STATUS_CODES: Mapping[str, int] = {name: code for name, code, _ in STATUS}

MAX_MUL_POWER = 4
"""Integer powers up to this order print as repeated multiplication: faster than pow(),
and within a few rounding errors of it."""

TEMP_PREFIX = "t"
"""Common-subexpression temporaries are ``t0, t1, ...``; no element may be named so."""

BANNER_KEYS = ("generator", "sympy", "casadi", "jinja2")
"""Banner entries the caller must supply; ``source`` and ``template`` are filled here."""

COMMON_HEADER = "nhm_common.h"

_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")
_TEMP = re.compile(re.escape(TEMP_PREFIX) + r"[0-9]+\Z")

# C99 and C++ keywords (the C must also compile as C++), and names the C itself uses.
_RESERVED = frozenset(
    """auto break case char const continue default do double else enum extern float for goto if
    inline int long register restrict return short signed sizeof static struct switch typedef
    union unsigned void volatile while _Bool _Complex _Imaginary
    alignas alignof and and_eq asm bitand bitor bool catch char16_t char32_t class compl
    constexpr const_cast decltype delete dynamic_cast explicit export false friend mutable
    namespace new noexcept not not_eq nullptr operator or or_eq private protected public
    reinterpret_cast static_assert static_cast template this thread_local throw true try
    typeid typename using virtual wchar_t xor xor_eq
    real main isfinite isnan isinf""".split()
    + [
        f + suffix
        for f in "sqrt exp log tanh cosh sin cos fabs fmax fmin pow".split()
        for suffix in ("", "f")
    ]
)


class Sech2(sp.Function):
    """``sech(a)**2 = 1 - tanh(a)**2``, inert: what :func:`stable_forms` writes for the
    emitter, so that ``cse`` sees one subexpression per argument and the C makes one
    call, ``nhm_sech2`` of ``nhm_common.h`` (one ``exp``, no overflow, no cancellation)."""

    nargs = 1

    def _eval_rewrite_as_cosh(self, a: sp.Expr, **kwargs: Any) -> sp.Expr:
        return sp.cosh(a) ** -2


class TanhSech2(sp.Function):
    """The pair ``(tanh(a), sech(a)**2)``, inert: written by :func:`pair_tanh_sech2` where
    one ``a`` needs both, so that ``cse`` makes it one temporary of C type
    :data:`PAIR_CTYPE` and the C makes one libm call for both (``nhm_tanh_sech2``)."""

    nargs = 1


class PairTanh(sp.Function):
    """``tanh(a)`` read from a :class:`TanhSech2` ``(a)`` (C: ``pair.t``)."""

    nargs = 1

    def _eval_rewrite_as_tanh(self, pair: sp.Expr, **kwargs: Any) -> sp.Expr:
        return sp.tanh(pair.args[0])


class PairSech2(sp.Function):
    """``sech(a)**2`` read from a :class:`TanhSech2` ``(a)`` (C: ``pair.s``)."""

    nargs = 1

    def _eval_rewrite_as_cosh(self, pair: sp.Expr, **kwargs: Any) -> sp.Expr:
        return sp.cosh(pair.args[0]) ** -2


PAIR_CTYPE = "nhm_tanh_sech2_pair"
"""C type of a :class:`TanhSech2` temporary (``nhm_common.h``)."""


class _Printer(C99CodePrinter):
    """sympy's C99 printer bound to our names and our float/double macros."""

    def __init__(self, names: Mapping[sp.Symbol, str]) -> None:
        super().__init__({"strict": True})
        self._names: dict[sp.Symbol, str] = dict(names)

    # --- leaves
    def _print_Symbol(self, expr: sp.Symbol) -> str:
        if expr not in self._names:
            raise GenerationError(f"symbol {expr} has no C name (not an input or temporary)")
        name: str = self._names[expr]
        return name

    def _print_Integer(self, expr: sp.Integer) -> str:
        n = int(expr)
        # int literals mix exactly with real operands; beyond 2^31 they would change type
        return str(n) if abs(n) < 2**31 else _literal(float(n))

    def _print_Rational(self, expr: sp.Rational) -> str:
        if expr.q == 1:
            return self._print_Integer(expr)
        # one rounded literal rather than 1.0/3.0: no division at run time, none in int
        return _literal(float(expr))

    def _print_Float(self, expr: sp.Float) -> str:
        return _literal(float(expr))

    def _print_NumberSymbol(self, expr: sp.Expr) -> str:
        return _literal(float(expr.evalf(17)))

    _print_Pi = _print_NumberSymbol
    _print_Exp1 = _print_NumberSymbol

    def _print_Zero(self, expr: sp.Expr) -> str:
        return "0"

    def _print_One(self, expr: sp.Expr) -> str:
        return "1"

    def _print_NegativeOne(self, expr: sp.Expr) -> str:
        return "-1"

    def _print_Half(self, expr: sp.Expr) -> str:
        return _literal(0.5)

    # --- powers: small integers as products, halves as square roots
    def _print_Pow(self, expr: sp.Pow) -> str:
        if expr.is_number:
            return _literal(_real_number(expr))
        base, ex = expr.base, expr.exp
        b = self.parenthesize(base, PRECEDENCE["Mul"], strict=True)
        if ex.is_Integer and 1 <= abs(int(ex)) <= MAX_MUL_POWER:
            n = abs(int(ex))
            prod = "*".join([b] * n)
            if int(ex) > 0:
                return prod if n == 1 else f"({prod})"
            return f"1/{b}" if n == 1 else f"1/({prod})"
        if ex.is_Rational and ex.q == 2 and abs(int(ex.p)) <= 2 * MAX_MUL_POWER + 1:
            k = (abs(int(ex.p)) - 1) // 2
            root = f"NHM_SQRT({self._print(base)})"
            term = root if k == 0 else f"({'*'.join([b] * k)}*{root})"
            return term if ex > 0 else f"1/{term}"
        return f"NHM_POW({self._print(base)}, {self._print(ex)})"

    # --- functions: each to a macro or helper of nhm_common.h
    def _unary(self, macro: str, expr: sp.Expr) -> str:
        if len(expr.args) != 1:
            raise GenerationError(f"{type(expr).__name__} with {len(expr.args)} arguments: {expr}")
        return f"{macro}({self._print(expr.args[0])})"

    def _print_exp(self, expr: sp.Expr) -> str:
        return self._unary("NHM_EXP", expr)

    def _print_log(self, expr: sp.Expr) -> str:
        return self._unary("NHM_LOG", expr)

    def _print_tanh(self, expr: sp.Expr) -> str:
        return self._unary("NHM_TANH", expr)

    def _print_cosh(self, expr: sp.Expr) -> str:
        return self._unary("NHM_COSH", expr)

    def _print_Sech2(self, expr: Sech2) -> str:
        return self._unary("nhm_sech2", expr)

    def _print_TanhSech2(self, expr: TanhSech2) -> str:
        return self._unary("nhm_tanh_sech2", expr)

    def _member(self, field: str, expr: sp.Expr) -> str:
        if len(expr.args) != 1 or not isinstance(expr.args[0], (TanhSech2, sp.Symbol)):
            raise GenerationError(f"{type(expr).__name__} of no tanh/sech2 pair: {expr}")
        return f"{self._print(expr.args[0])}.{field}"

    def _print_PairTanh(self, expr: PairTanh) -> str:
        return self._member("t", expr)

    def _print_PairSech2(self, expr: PairSech2) -> str:
        return self._member("s", expr)

    def _print_sin(self, expr: sp.Expr) -> str:
        return self._unary("NHM_SIN", expr)

    def _print_cos(self, expr: sp.Expr) -> str:
        return self._unary("NHM_COS", expr)

    def _print_Abs(self, expr: sp.Expr) -> str:
        return self._unary("NHM_FABS", expr)

    def _print_sign(self, expr: sp.Expr) -> str:
        return self._unary("nhm_sign", expr)

    def _print_SignedSqrt(self, expr: SignedSqrt) -> str:
        return self._unary("nhm_ssqrt", expr)

    def _lattice(self, macro: str, expr: sp.Expr) -> str:
        args = sorted(expr.args, key=sp.default_sort_key)
        out = str(self._print(args[-1]))
        for a in reversed(args[:-1]):
            out = f"{macro}({self._print(a)}, {out})"
        return out

    def _print_Max(self, expr: sp.Expr) -> str:
        return self._lattice("nhm_fmax", expr)

    def _print_Min(self, expr: sp.Expr) -> str:
        return self._lattice("nhm_fmin", expr)

    def _print_Function(self, expr: sp.Expr) -> str:
        raise GenerationError(f"no C counterpart for function {type(expr).__name__}: {expr}")

    def _print_not_supported(self, expr: sp.Basic) -> str:
        raise GenerationError(f"no C counterpart for sympy node {type(expr).__name__}: {expr}")

    def _print_Basic(self, expr: sp.Basic) -> str:
        return self._print_not_supported(expr)

    def emptyPrinter(self, expr: Any) -> str:
        return self._print_not_supported(expr)


_FUNCTIONS = (sp.exp, sp.log, sp.tanh, sp.cosh, Sech2, TanhSech2, PairTanh, PairSech2,
              sp.sin, sp.cos, sp.Abs, sp.sign, SignedSqrt, sp.Max, sp.Min)  # fmt: skip
_ARITHMETIC = (sp.Add, sp.Mul, sp.Pow, sp.Symbol, sp.Number, sp.NumberSymbol)


def _check_nodes(exprs: Iterable[sp.Basic], where: str) -> None:
    """Refuse any node the printer has no C for (sympy's own printer would print more,
    e.g. ``tgamma``, which our float/double macros do not cover)."""
    seen: set[sp.Basic] = set()
    stack = list(exprs)
    while stack:
        node = stack.pop()
        if node in seen:
            continue
        seen.add(node)
        if not isinstance(node, _FUNCTIONS + _ARITHMETIC):
            raise GenerationError(
                f"{where}: no C counterpart for sympy node {type(node).__name__}: {node}"
            )
        stack.extend(node.args)


def _real_number(expr: sp.Expr) -> float:
    value = complex(expr.evalf(17))
    if value.imag != 0 or value.real != value.real or abs(value.real) == float("inf"):
        raise GenerationError(f"constant {expr} is not a finite real number")
    return value.real


def _literal(value: float) -> str:
    """A real literal: shortest round-trip digits, always with a '.' or an exponent."""
    if value != value or abs(value) == float("inf"):
        raise GenerationError(f"non-finite constant {value!r} in an expression")
    text = repr(abs(value))
    if "." not in text and "e" not in text:
        text += ".0"
    return f"-NHM_R({text})" if value < 0 else f"NHM_R({text})"


def _c_literal(value: float, what: str) -> str:
    """A plain double literal for an initializer (the compiler rounds it to ``real``)."""
    if value != value or abs(value) == float("inf"):
        raise GenerationError(f"{what} = {value!r} is not finite")
    return repr(float(value))


def _comment(text: str) -> str:
    """Text safe inside a C comment."""
    return " ".join(text.replace("*/", "* /").replace("/*", "/ *").split())


@dataclass(frozen=True)
class Element:
    """One entry of a port as the C sees it: index, documented name, unit, C local name."""

    index: int
    name: str
    unit: str
    local: str
    used: bool


@dataclass(frozen=True)
class CPort:
    """A port's C view: argument name, size, macro prefix, doc, elements."""

    name: str
    size: int
    macro: str
    doc: str
    elements: tuple[Element, ...]


@dataclass(frozen=True)
class Margin:
    """``0 < value`` (strict) or ``0 <= value``: one comparison of a check as a difference,
    ``v - lo`` or ``hi - v``. For finite reals its sign is exact (gradual underflow: a
    difference is 0 only between equal numbers), so it decides exactly what ``lo < v``
    decides, and the fast path takes the minimum of many with one ``minsd`` each."""

    value: str
    strict: bool


@dataclass(frozen=True)
class DomainCheck:
    """``if (!(condition)) return NHM_ERR_DOMAIN;`` with what it checks."""

    condition: str
    what: str
    margins: tuple[Margin, ...] = ()


@dataclass(frozen=True)
class ParamCheck:
    """One term of ``if (!(condition) || ...) return NHM_ERR_PARAM;`` with its rule as text."""

    condition: str
    what: str
    why: str
    margins: tuple[Margin, ...] = ()


@dataclass(frozen=True)
class Assignment:
    """``const ctype name = expression;``"""

    name: str
    expression: str
    ctype: str = "real"


@dataclass(frozen=True)
class LoweredFunction:
    """Everything the templates need for one function, already printed.

    ``ops_before`` and ``ops_after`` are sympy ``count_ops`` of the outputs before
    ``cse`` and of the temporaries plus reduced outputs after it.
    """

    name: str
    macro: str
    source: str
    doc: str
    inputs: tuple[CPort, ...]
    params: CPort
    outputs: tuple[CPort, ...]
    param_defaults: tuple[str, ...]
    param_checks: tuple[ParamCheck, ...]
    param_rules: tuple[str, ...]
    domain: tuple[DomainCheck, ...]
    temporaries: tuple[Assignment, ...]
    results: tuple[tuple[Assignment, ...], ...]
    ops_before: int
    ops_after: int
    fast_inputs: str = ""
    fast_strict: str = ""
    fast_loose: str = ""
    fast_outputs: str = ""
    fast_domain: tuple[str, ...] = ()

    @property
    def all_inputs(self) -> tuple[CPort, ...]:
        return self.inputs + (self.params,)


class _Namer:
    """Hands out C identifiers, unique within one function, deterministically."""

    def __init__(self, taken: Iterable[str]) -> None:
        self._taken = set(taken) | _RESERVED

    def take(self, wanted: str, what: str) -> str:
        if not _IDENT.match(wanted):
            raise GenerationError(f"{what} {wanted!r} is not a valid C identifier")
        if _TEMP.match(wanted):
            raise GenerationError(f"{what} {wanted!r} clashes with the temporaries {TEMP_PREFIX}N")
        if wanted.lower().startswith("nhm_"):
            raise GenerationError(f"{what} {wanted!r} uses the reserved prefix nhm_")
        name = wanted
        while name in self._taken:
            name += "_"  # e.g. element x of port x: the local becomes x_
        self._taken.add(name)
        return name


def _macro_prefix(name: str) -> str:
    if not _IDENT.match(name):
        raise GenerationError(f"function name {name!r} is not a valid C identifier")
    return name.upper()


def _is_tanh_square_complement(node: sp.Basic) -> sp.Expr | None:
    """``a`` if ``node`` is ``1 - tanh(a)**2``, else None."""
    if not (isinstance(node, sp.Add) and len(node.args) == 2 and sp.S.One in node.args):
        return None
    other = node.args[1] if node.args[0] == sp.S.One else node.args[0]
    if not (isinstance(other, sp.Mul) and len(other.args) == 2 and sp.S.NegativeOne in other.args):
        return None
    square = other.args[1] if other.args[0] == sp.S.NegativeOne else other.args[0]
    if isinstance(square, sp.Pow) and square.exp == 2 and isinstance(square.base, sp.tanh):
        return square.base.args[0]
    return None


def stable_forms(exprs: Sequence[sp.Expr], *, inert: bool = False) -> list[sp.Expr]:
    """The same values in forms that do not cancel: ``1 - tanh(a)**2`` becomes ``cosh(a)**-2``
    (or, with ``inert``, :class:`Sech2` ``(a)``, the emitter's form).

    ``1 - tanh(a)**2`` (the derivative of the smoothed sign) loses every digit once
    ``tanh(a)**2`` rounds to 1: at ``|a|`` of about 9 in float, 19 in double. The
    identity is exact. Rebuilt bottom-up, each distinct subexpression once; ``Max`` and
    ``Min`` are rebuilt unevaluated: their arguments changed form, not value, and sympy's
    evaluation of them (``factor_terms`` over every pair) took most of ``make generate``.
    """

    def transform(new: sp.Basic) -> sp.Basic:
        a = _is_tanh_square_complement(new)
        if a is None:
            return new
        return Sech2(a) if inert else sp.cosh(a) ** -2

    return _rebuild(exprs, transform)


def _rebuild(exprs: Sequence[sp.Expr], transform: Callable[[sp.Basic], sp.Basic]) -> list[sp.Expr]:
    """``exprs`` rebuilt bottom-up with ``transform`` applied to every node after its
    arguments, each distinct subexpression once (the laws are DAGs far larger as trees)."""
    memo: dict[sp.Basic, sp.Basic] = {}
    stack: list[tuple[sp.Basic, bool]] = [(e, False) for e in exprs]
    while stack:
        node, ready = stack.pop()
        if node in memo:
            continue
        if not node.args:
            memo[node] = transform(node)
            continue
        if not ready:
            stack.append((node, True))
            stack.extend((a, False) for a in node.args if a not in memo)
            continue
        args = tuple(memo[a] for a in node.args)
        if all(x is y for x, y in zip(args, node.args, strict=True)):
            new = node
        elif isinstance(node, (sp.Max, sp.Min)):
            new = node.func(*args, evaluate=False)
        else:
            new = node.func(*args)
        memo[node] = transform(new)
    return [memo[e] for e in exprs]


def _ctype(value: sp.Basic) -> str:
    """C type of a temporary holding ``value``."""
    return PAIR_CTYPE if isinstance(value, TanhSech2) else "real"


def pair_tanh_sech2(exprs: Sequence[sp.Expr]) -> list[sp.Expr]:
    """``tanh(a)`` and :class:`Sech2` ``(a)`` of one ``a`` read from one :class:`TanhSech2`
    ``(a)`` (the same values): the C then calls one ``exp`` for both, where libm's
    ``tanh`` beside ``nhm_sech2`` cost two. A ``tanh`` or ``Sech2`` alone is left as is."""
    tanh_args: set[sp.Basic] = set()
    sech2_args: set[sp.Basic] = set()
    for e in exprs:
        for node in sp.preorder_traversal(e):
            if isinstance(node, sp.tanh):
                tanh_args.add(node.args[0])
            elif isinstance(node, Sech2):
                sech2_args.add(node.args[0])
    both = tanh_args & sech2_args
    if not both:
        return list(exprs)

    def transform(node: sp.Basic) -> sp.Basic:
        if isinstance(node, sp.tanh) and node.args[0] in both:
            return PairTanh(TanhSech2(node.args[0]))
        if isinstance(node, Sech2) and node.args[0] in both:
            return PairSech2(TanhSech2(node.args[0]))
        return node

    return _rebuild(exprs, transform)


def _check_ports(spec: FunctionSpec) -> None:
    seen: set[str] = set()
    for port in spec.all_inputs + spec.outputs:
        if not _IDENT.match(port.name) or port.name in _RESERVED:
            raise GenerationError(f"{spec.name}: port name {port.name!r} is not usable in C")
        if port.name in seen:
            raise GenerationError(f"{spec.name}: port name {port.name!r} used twice")
        if port.size == 0:
            raise GenerationError(f"{spec.name}: port {port.name!r} is empty (no C99 array)")
        if len(port.elements) != port.size or len(port.units) != port.size:
            raise GenerationError(f"{spec.name}: port {port.name!r} names or units miss entries")
        seen.add(port.name)
        macros = set()
        for el in port.elements:
            if el in macros:
                raise GenerationError(f"{spec.name}: element {el!r} twice in port {port.name!r}")
            macros.add(el)
        if "SIZE" in macros:
            raise GenerationError(f"{spec.name}: element 'SIZE' of {port.name!r} clashes")


def _bound_literal(value: float) -> str:
    # integral bounds as int literals: they compare exactly with float and double alike
    if value.is_integer() and abs(value) < 2**31:
        return str(int(value))
    return _literal(value)


def _param_checks(params: CPort, source: str) -> tuple[ParamCheck, ...]:
    """The rule of each parameter, from :func:`nhm_sym.checked.param_rules` (what the Python
    side enforces), printed against its local (or its array element, if no output reads it)."""
    out = []
    try:
        rules = param_rules([el.name for el in params.elements], source)
    except NhmError as err:
        raise GenerationError(f"parameters: {err}") from None
    for el, rule in zip(params.elements, rules, strict=True):
        if rule is None:
            continue
        v = el.local if el.used else f"{params.name}[{el.index}]"
        op = "<" if rule.strict else "<="
        cond = f"{_bound_literal(rule.lower)} {op} {v}"
        margins = [Margin(_difference(v, _bound_literal(rule.lower)), rule.strict)]
        if rule.upper is not None:
            cond += f" && {v} <= {_bound_literal(rule.upper)}"
            margins.append(Margin(_difference(_bound_literal(rule.upper), v), False))
        out.append(ParamCheck(cond, f"{el.name} {rule.what}", rule.why, tuple(margins)))
    return tuple(out)


def _difference(a: str, b: str) -> str:
    """``a - b`` as C; ``a`` alone when ``b`` is the literal 0."""
    if b == "0":
        return a
    return f"{a} - {b}" if _IDENT.match(b) or b.startswith("NHM_R(") else f"{a} - ({b})"


def _finite_if_inputs_are(bound: sp.Expr) -> bool:
    """Whether ``bound`` is a number, a symbol or a negated symbol: finite for finite inputs."""
    if isinstance(bound, sp.Mul) and len(bound.args) == 2 and sp.S.NegativeOne in bound.args:
        return all(isinstance(a, (sp.Symbol, sp.Number)) for a in bound.args)
    return isinstance(bound, (sp.Symbol, sp.Number))


def _tree(items: Sequence[str], combine: str) -> str:
    """A balanced tree of ``combine`` (``+`` or a two-argument function) over ``items``:
    depth log2(n), so the operations run in parallel rather than in one chain of n."""
    if len(items) == 1:
        return items[0]
    half = (len(items) + 1) // 2
    left, right = _tree(items[:half], combine), _tree(items[half:], combine)
    return f"({left} + {right})" if combine == "+" else f"{combine}({left}, {right})"


FAST_WRAP = 92
"""Line width the fast-path expressions are wrapped to (8 columns of indent before them)."""


def _wrapped(text: str) -> str:
    return "\n        ".join(textwrap.wrap(text, FAST_WRAP, break_on_hyphens=False))


def lower(spec: FunctionSpec) -> LoweredFunction:
    """Print one spec's expressions and declarations for the templates.

    Raises
    ------
    GenerationError
        If an element or port name is not a C identifier, an input entry is not a
        symbol, or an expression holds a node the printer does not know.
    """
    _check_ports(spec)
    macro = _macro_prefix(spec.name)
    namer = _Namer(p.name for p in spec.all_inputs + spec.outputs)
    exprs = [e for port in spec.outputs for e in port.entries]
    replacements, reduced = sp.cse(
        pair_tanh_sech2(stable_forms(exprs, inert=True)),
        symbols=sp.numbered_symbols(TEMP_PREFIX, real=True),
        order="canonical",
    )
    _check_nodes([sub for _, sub in replacements] + list(reduced), spec.name)
    used: set[sp.Basic] = set()
    for e in [sub for _, sub in replacements] + list(reduced):
        used |= e.free_symbols
    for port_name, index, bound in spec.domain:
        port = next(p for p in spec.all_inputs if p.name == port_name)
        used.add(port.entries[index])
        used |= bound.lower.free_symbols | bound.upper.free_symbols

    names: dict[sp.Symbol, str] = {}

    def c_port(port: Port, inputs: bool) -> CPort:
        elements = []
        for i, (entry, el, unit) in enumerate(
            zip(port.entries, port.elements, port.units, strict=True)
        ):
            what = f"{spec.name}: element {i} of {port.name!r}"
            if inputs and not isinstance(entry, sp.Symbol):
                raise GenerationError(f"{what} is {entry}, not a symbol")
            if inputs and entry in names:
                raise GenerationError(f"{what}: symbol {entry} appears twice among the inputs")
            is_used = not inputs or entry in used
            local = namer.take(el, what) if is_used else el
            if inputs and is_used:
                names[entry] = local
            elements.append(Element(i, el, _comment(unit), local, is_used))
        return CPort(
            port.name, port.size, f"{macro}_{port.name.upper()}", _comment(port.doc),
            tuple(elements),
        )  # fmt: skip

    inputs = tuple(c_port(p, True) for p in spec.inputs)
    params = c_port(spec.params, True)
    outputs = tuple(c_port(p, False) for p in spec.outputs)
    for s, _ in replacements:
        names[s] = str(s)
    printer = _Printer(names)

    domain = []
    fast_domain: list[str] = []
    for port_name, index, bound in spec.domain:
        port = next(p for p in spec.all_inputs if p.name == port_name)
        _check_nodes([bound.lower, bound.upper], f"{spec.name}: bound of {port_name}[{index}]")
        v = printer.doprint(port.entries[index])
        lo, hi = printer.doprint(bound.lower), printer.doprint(bound.upper)
        op = "<" if bound.strict else "<="
        margins: tuple[Margin, ...] = ()
        if _finite_if_inputs_are(bound.lower) and _finite_if_inputs_are(bound.upper):
            margins = (Margin(_difference(v, lo), bound.strict),
                       Margin(_difference(hi, v), bound.strict))  # fmt: skip
        else:
            # a bound that finite inputs could make NaN (0*inf after an overflow): its margin
            # could be dropped by nhm_min2, so the fast path compares it as the slow one does
            fast_domain.append(f"(int)({lo} {op} {v}) & (int)({v} {op} {hi})")
        domain.append(DomainCheck(f"{lo} {op} {v} && {v} {op} {hi}", _comment(bound.what), margins))
    temps = tuple(Assignment(str(s), printer.doprint(sub), _ctype(sub)) for s, sub in replacements)
    results = []
    k = 0
    for cport in outputs:
        row = []
        for el in cport.elements:
            row.append(Assignment(el.local, printer.doprint(reduced[k])))
            k += 1
        results.append(tuple(row))
    defaults = tuple(
        _c_literal(v, f"{spec.name}: default of {el}")
        for v, el in zip(spec.param_defaults, spec.params.elements, strict=True)
    )
    checks = _param_checks(params, spec.source)
    every = [m for c in checks for m in c.margins] + [m for d in domain for m in d.margins]
    strict = [m.value for m in every if m.strict]
    loose = [m.value for m in every if not m.strict]
    every_input = [
        el.local if el.used else f"{port.name}[{el.index}]"
        for port in inputs + (params,)
        for el in port.elements
    ]
    every_output = [el.local for port in outputs for el in port.elements]
    # wrapped between rules, never inside one ("Cd" / "> 0"); reasons after the list
    words = ", ".join(c.what.replace(" ", "\0") for c in checks)
    rules = [line.replace("\0", " ") for line in textwrap.wrap(words, 80)]
    for why in dict.fromkeys(c.why for c in checks if c.why):
        which = ", ".join(c.what for c in checks if c.why == why)
        rules += textwrap.wrap(f"({which}: {why})", 80)
    return LoweredFunction(
        name=spec.name, macro=macro, source=_comment(spec.source), doc=_comment(spec.doc),
        inputs=inputs, params=params, outputs=outputs, param_defaults=defaults,
        param_checks=checks, param_rules=tuple(rules), domain=tuple(domain),
        temporaries=temps, results=tuple(results),
        fast_inputs=_wrapped(_tree(every_input, "+")),
        fast_strict=_wrapped(_tree(strict, "nhm_min2")) if strict else "",
        fast_loose=_wrapped(_tree(loose, "nhm_min2")) if loose else "",
        fast_outputs=_wrapped(_tree(every_output, "+")),
        fast_domain=tuple(fast_domain),
        ops_before=int(sp.count_ops(exprs)),
        ops_after=int(sp.count_ops([sub for _, sub in replacements]) + sp.count_ops(list(reduced))),
    )  # fmt: skip


def _environment() -> jinja2.Environment:
    root = importlib.resources.files("nhm_sym.templates") / "c"

    def load(name: str) -> str:
        return (root / name).read_text(encoding="utf-8")

    return jinja2.Environment(
        loader=jinja2.FunctionLoader(load),
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
        trim_blocks=True,
        lstrip_blocks=True,
        autoescape=False,
    )


DIGEST_CHARS = 16
"""Hex digits of the sha256 digests in the banner: 64 bits, enough to tell versions apart."""

REGENERATE = "make generate (python -m nhm_sym.cli generate --out generated)"


def _digest(parts: Iterable[tuple[str, bytes]]) -> str:
    h = hashlib.sha256()
    for name, content in parts:
        h.update(name.encode() + b"\0" + content + b"\0")
    return "sha256:" + h.hexdigest()[:DIGEST_CHARS]


def source_digests() -> dict[str, str]:
    """Digests of what turns a spec into text beyond the tool versions: every C template
    (``templates/c/*.jinja``, the banner and common header included) and this emitter.
    The package version does not change from commit to commit; these do."""
    root = importlib.resources.files("nhm_sym.templates") / "c"
    names = sorted(t.name for t in root.iterdir() if t.name.endswith(".jinja"))
    templates = _digest((n, (root / n).read_bytes()) for n in names)
    emitter = _digest([("c.py", Path(__file__).read_bytes())])
    return {"templates": templates, "emitter": emitter}


def _banner(
    banner: Mapping[str, str], template: str, source: str, digests: Mapping[str, str]
) -> list[tuple[str, str]]:
    missing = [k for k in BANNER_KEYS if k not in banner]
    if missing:
        raise GenerationError(f"banner lacks {missing}; it needs {list(BANNER_KEYS)}")
    own = ("source", "template", "templates", "emitter", "command")
    extra = sorted(k for k in banner if k not in BANNER_KEYS and k not in own)
    rows = [("generator", banner["generator"]), ("template", f"templates/c/{template}")]
    rows.append(("source", source))
    rows += [(k, banner[k]) for k in BANNER_KEYS[1:]] + [(k, banner[k]) for k in extra]
    rows += [("templates", digests["templates"]), ("emitter", f"nhm_sym/emit/c.py "
             f"{digests['emitter']}"), ("command", REGENERATE)]  # fmt: skip
    return [(k, _comment(str(v))) for k, v in rows]


def render_c(specs: Sequence[FunctionSpec], banner: Mapping[str, str]) -> dict[str, str]:
    """Render the C files for ``specs``: ``{file name: text}``, all for ``generated/c/``.

    Parameters
    ----------
    specs : sequence of FunctionSpec
        The functions; each gives ``<name>.h`` and ``<name>.c``.
    banner : mapping
        ``generator``, ``sympy``, ``casadi``, ``jinja2``: tool versions printed in
        each file's banner (``source`` and ``template`` are filled per file, then the
        digests of :func:`source_digests` and the command that regenerates the file).

    Returns
    -------
    dict
        ``nhm_common.h`` and the per-function files, deterministic to the byte.
    """
    env = _environment()
    names = [s.name for s in specs]
    if len(set(names)) != len(names):
        raise GenerationError(f"function names repeat: {names}")
    status = [(n, c, _comment(d)) for n, c, d in STATUS]
    digests = source_digests()
    out = {
        COMMON_HEADER: env.get_template("nhm_common.h.jinja").render(
            banner=_banner(
                banner, "nhm_common.h.jinja", "shared by every generated function", digests
            ),
            status=status,
        )  # fmt: skip
    }
    for spec in specs:
        fn = lower(spec)
        for suffix in ("h", "c"):
            template = f"function.{suffix}.jinja"
            out[f"{spec.name}.{suffix}"] = env.get_template(template).render(
                banner=_banner(banner, template, fn.source, digests), f=fn, status=status,
                common=COMMON_HEADER,
            )  # fmt: skip
    return out

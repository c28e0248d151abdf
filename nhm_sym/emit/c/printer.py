"""The C99 printer of the emitter: sympy's, bound to our names and float/double macros.

It refuses any node it does not know rather than guessing (:func:`check_nodes`).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any

import sympy as sp
from sympy.printing.c import C99CodePrinter
from sympy.printing.precedence import PRECEDENCE

from ...errors import GenerationError
from ...symbols import SignedSqrt
from .rewrites import PairSech2, PairTanh, ParamGroup, RootSelect, Sech2, TanhSech2

__all__ = ["MAX_MUL_POWER", "CPrinter", "c_literal", "check_nodes", "comment", "literal"]

MAX_MUL_POWER = 4
"""Integer powers up to this order print as repeated multiplication: faster than pow(),
and within a few rounding errors of it."""


class CPrinter(C99CodePrinter):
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
        return str(n) if abs(n) < 2**31 else literal(float(n))

    def _print_Rational(self, expr: sp.Rational) -> str:
        if expr.q == 1:
            return self._print_Integer(expr)
        # one rounded literal rather than 1.0/3.0: no division at run time, none in int
        return literal(float(expr))

    def _print_Float(self, expr: sp.Float) -> str:
        return literal(float(expr))

    def _print_NumberSymbol(self, expr: sp.Expr) -> str:
        return literal(float(expr.evalf(17)))

    _print_Pi = _print_NumberSymbol
    _print_Exp1 = _print_NumberSymbol

    def _print_Zero(self, expr: sp.Expr) -> str:
        return "0"

    def _print_One(self, expr: sp.Expr) -> str:
        return "1"

    def _print_NegativeOne(self, expr: sp.Expr) -> str:
        return "-1"

    def _print_Half(self, expr: sp.Expr) -> str:
        return literal(0.5)

    # --- powers: small integers as products, halves and quarters as square roots
    def _print_Pow(self, expr: sp.Pow) -> str:
        if expr.is_number:
            return literal(_real_number(expr))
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
        if ex.is_Rational and ex.q == 4 and abs(int(ex.p)) == 1:  # quarter powers: two roots
            root = f"NHM_SQRT(NHM_SQRT({self._print(base)}))"
            return root if ex > 0 else f"1/{root}"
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

    def _print_RootSelect(self, expr: RootSelect) -> str:
        a, x, y = (self._print(arg) for arg in expr.args)
        # one root of the selected argument: the comparison and the select are branch-free
        return f"NHM_SQRT({a} > 0 ? {x} : {y})"

    def _print_ParamGroup(self, expr: ParamGroup) -> str:
        return f"({self._print(expr.args[0])})"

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
              ParamGroup, RootSelect, sp.sin, sp.cos, sp.Abs, sp.sign, SignedSqrt, sp.Max,
              sp.Min)  # fmt: skip
_ARITHMETIC = (sp.Add, sp.Mul, sp.Pow, sp.Symbol, sp.Number, sp.NumberSymbol)


def check_nodes(exprs: Iterable[sp.Basic], where: str) -> None:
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


def literal(value: float) -> str:
    """A real literal: shortest round-trip digits, always with a '.' or an exponent."""
    if value != value or abs(value) == float("inf"):
        raise GenerationError(f"non-finite constant {value!r} in an expression")
    text = repr(abs(value))
    if "." not in text and "e" not in text:
        text += ".0"
    return f"-NHM_R({text})" if value < 0 else f"NHM_R({text})"


def c_literal(value: float, what: str) -> str:
    """A plain double literal for an initializer (the compiler rounds it to ``real``)."""
    if value != value or abs(value) == float("inf"):
        raise GenerationError(f"{what} = {value!r} is not finite")
    return repr(float(value))


def comment(text: str) -> str:
    """Text safe inside a C comment."""
    return " ".join(text.replace("*/", "* /").replace("/*", "/ *").split())

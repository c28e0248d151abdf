"""Sympy rewrite passes the C emitter applies before printing, as data, in order.

In the spirit of ``sympy.codegen.rewriting``: each :class:`Rewrite` is a named pure
function of a list of expressions to a list of the same values in another form;
:data:`C_REWRITES` is the sequence :func:`nhm_sym.emit.c.lower.lower` applies, through
:func:`apply_rewrites`, before common subexpressions are taken. The functions the
passes introduce (:class:`Sech2`, :class:`TanhSech2`, :class:`PairTanh`,
:class:`PairSech2`, :class:`ParamGroup`) are inert: only the printer gives them meaning.
:data:`PARAM_REWRITES` are the passes that also need to know which symbols are
parameters (:func:`group_parameters`), applied after :data:`C_REWRITES`.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import sympy as sp

__all__ = [
    "C_REWRITES",
    "PAIR_CTYPE",
    "PARAM_REWRITES",
    "ParamGroup",
    "ParamRewrite",
    "RootSelect",
    "PairSech2",
    "PairTanh",
    "Rewrite",
    "Sech2",
    "TanhSech2",
    "apply_param_rewrites",
    "apply_rewrites",
    "group_parameters",
    "pair_tanh_sech2",
    "select_roots",
    "stable_forms",
]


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


class ParamGroup(sp.Function):
    """The parameter-only part of a product or sum, kept as one node: sympy flattens
    ``Mul(Mul(a, b), x)`` into ``a*b*x``, which leaves no ``a*b`` for ``cse`` or the
    hoisting to take. Prints as its argument in parentheses (so C computes it first)."""

    nargs = 1


class RootSelect(sp.Function):
    """``sqrt(X)`` if ``a > 0`` else ``sqrt(Y)``, inert: written by :func:`select_roots`
    for a valve's two orifices (C: ``NHM_SQRT(a > 0 ? X : Y)``, one root where the sum
    ``Max(0, a)*sqrt(X) + Min(0, a)*sqrt(Y)`` took two)."""

    nargs = 3

    def _eval_rewrite_as_Piecewise(
        self, a: sp.Expr, x: sp.Expr, y: sp.Expr, **kwargs: Any
    ) -> sp.Expr:
        return sp.Piecewise((sp.sqrt(x), a > 0), (sp.sqrt(y), True))


PAIR_CTYPE = "nhm_tanh_sech2_pair"
"""C type of a :class:`TanhSech2` temporary (``nhm_common.h``)."""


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
        elif isinstance(node, (sp.Max, sp.Min, sp.Function)):
            new = node.func(*args, evaluate=False)
        else:
            new = node.func(*args)
        memo[node] = transform(new)
    return [memo[e] for e in exprs]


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


def _gated_root(term: sp.Basic) -> tuple[type, sp.Expr, sp.Expr] | None:
    """``(Max or Min, a, X)`` if ``term`` is ``Max(0, a)*sqrt(X)`` or ``Min(0, a)*sqrt(X)``."""
    if not (isinstance(term, sp.Mul) and len(term.args) == 2):
        return None
    gate = next((f for f in term.args if isinstance(f, (sp.Max, sp.Min))), None)
    root = next((f for f in term.args if isinstance(f, sp.Pow) and f.exp == sp.S.Half), None)
    if gate is None or root is None or len(gate.args) != 2 or sp.S.Zero not in gate.args:
        return None
    a = gate.args[1] if gate.args[0] == sp.S.Zero else gate.args[0]
    return type(gate), a, root.base


def select_roots(exprs: Sequence[sp.Expr], nonnegative: frozenset[sp.Expr]) -> list[sp.Expr]:
    """Every sum ``Max(0, a)*sqrt(X) + Min(0, a)*sqrt(Y)`` (a valve's flow: the spool
    opening ``a`` feeds one orifice or the other) written as ``a*RootSelect(a, X, Y)``, one
    square root for two, where ``X`` and ``Y`` are both in ``nonnegative``: expressions the
    function's domain checks keep finite and >= 0 (a pressure in ``[0, ps]``, ``ps`` minus
    it), so that the root not taken is finite and its product with the zero gate is 0.

    The same value for every input that passes the checks: for ``a > 0`` the sum is
    ``a*sqrt(X) + 0*sqrt(Y) = a*sqrt(X)`` exactly, for ``a < 0`` ``a*sqrt(Y)``, for
    ``a = 0`` zero (its sign may differ), for NaN ``a`` NaN. Without that guarantee a root
    of a negative number in the branch not taken would make the sum NaN (status 3) and the
    select a number, so other sums are left as they are."""

    def transform(node: sp.Basic) -> sp.Basic:
        if not (isinstance(node, sp.Add) and len(node.args) == 2):
            return node
        parts = [_gated_root(t) for t in node.args]
        if parts[0] is None or parts[1] is None:
            return node
        gates = {kind: (a, x) for kind, a, x in parts}  # type: ignore[misc]
        if set(gates) != {sp.Max, sp.Min} or gates[sp.Max][0] != gates[sp.Min][0]:
            return node
        (a, x), (_, y) = gates[sp.Max], gates[sp.Min]
        if x not in nonnegative or y not in nonnegative:
            return node
        return a * RootSelect(a, x, y)

    return _rebuild(exprs, transform)


@dataclass(frozen=True)
class Rewrite:
    """One pass: its name, why it exists, and the function that applies it."""

    name: str
    why: str
    apply: Callable[[Sequence[sp.Expr]], list[sp.Expr]]


def _inert_stable_forms(exprs: Sequence[sp.Expr]) -> list[sp.Expr]:
    return stable_forms(exprs, inert=True)


C_REWRITES: tuple[Rewrite, ...] = (
    Rewrite("sech2", "1 - tanh(a)**2 cancels once tanh(a)**2 rounds to 1", _inert_stable_forms),
    Rewrite("tanh_sech2_pair", "tanh(a) beside sech2(a): one exp for both", pair_tanh_sech2),
)
"""The passes of the C emitter, applied in this order."""


@dataclass(frozen=True)
class ParamRewrite:
    """A pass that needs the parameter symbols: ``apply(exprs, params)``."""

    name: str
    why: str
    apply: Callable[[Sequence[sp.Expr], frozenset[sp.Symbol]], list[sp.Expr]]


def group_parameters(exprs: Sequence[sp.Expr], params: frozenset[sp.Symbol]) -> list[sp.Expr]:
    """Every product and sum with two or more parameter-only factors (terms) beside others
    written as ``ParamGroup(the parameter-only part) * the others`` (``+`` for sums): the
    same value, grouped so that ``cse`` sees ``k1*A1/m`` as one subexpression wherever it
    appears and the hoisting computes it once per parameter vector, where sympy's flat
    ``k1*A1*x/m`` left it inside every call. Numbers count as parameter-only."""

    def constant(arg: sp.Basic) -> bool:
        return bool(arg.free_symbols <= params)

    def transform(node: sp.Basic) -> sp.Basic:
        if not isinstance(node, (sp.Mul, sp.Add)):
            return node
        fixed = [a for a in node.args if constant(a)]
        rest = [a for a in node.args if not constant(a)]
        if len(fixed) < 2 or not rest:
            return node
        return node.func(ParamGroup(node.func(*fixed)), *rest)

    return _rebuild(exprs, transform)


PARAM_REWRITES: tuple[ParamRewrite, ...] = (
    ParamRewrite("param_groups", "parameter-only factors grouped before cse, to be hoisted",
                 group_parameters),
)  # fmt: skip
"""The passes that need the parameter symbols, applied after :data:`C_REWRITES`."""


def apply_param_rewrites(
    exprs: Sequence[sp.Expr],
    params: frozenset[sp.Symbol],
    rewrites: Sequence[ParamRewrite] = PARAM_REWRITES,
) -> list[sp.Expr]:
    """``exprs`` after every pass of ``rewrites``, in order, with ``params`` the parameters."""
    out = list(exprs)
    for rewrite in rewrites:
        out = rewrite.apply(out, params)
    return out


def apply_rewrites(
    exprs: Sequence[sp.Expr], rewrites: Sequence[Rewrite] = C_REWRITES
) -> list[sp.Expr]:
    """``exprs`` after every pass of ``rewrites``, in order."""
    out = list(exprs)
    for rewrite in rewrites:
        out = rewrite.apply(out)
    return out

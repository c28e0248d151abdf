"""Hoisting: the part of a function that depends on the parameters only, split off.

After ``cse`` a function is a list of temporaries and its outputs. :func:`hoist` splits
it into the constants (every temporary of parameters only, and every maximal
parameter-only subexpression left inside the state-dependent code, each taken once),
computed by ``<name>_hoist`` once per parameter vector, and the state-dependent rest,
computed by ``<name>_eval`` per call. The one-call ``<name>`` computes both, the constants
as locals, from the same expressions: the three give bit-identical outputs.

:func:`choose_grouping` decides, per function, whether the expressions enter ``cse``
grouped (``PARAM_REWRITES``) or as they are: by the operation count of the per-call path.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import sympy as sp

from ...errors import GenerationError
from .rewrites import PARAM_REWRITES, ParamGroup, TanhSech2, apply_param_rewrites

__all__ = ["Grouping", "Hoisted", "choose_grouping", "hoist", "per_call_ops"]


@dataclass(frozen=True)
class Hoisted:
    """A function after ``cse``, split.

    ``constants``: ``(symbol, expression)`` of parameters and earlier constants only, in
    order. ``stored``: the constants the state-dependent code reads (what the hoisted
    struct holds), in order. ``temporaries``: the state-dependent temporaries, in order.
    ``outputs``: the outputs, reading constants, temporaries, inputs and parameters.
    """

    constants: tuple[tuple[sp.Symbol, sp.Expr], ...]
    stored: tuple[sp.Symbol, ...]
    temporaries: tuple[tuple[sp.Symbol, sp.Expr], ...]
    outputs: tuple[sp.Expr, ...]


def _maximal(
    expr: sp.Basic, fixed: set[sp.Basic], taken: dict[sp.Basic, sp.Symbol], name: str, start: int
) -> sp.Basic:
    """``expr`` with every maximal non-atomic subexpression of ``fixed`` symbols only
    replaced by a constant symbol (new ones added to ``taken``, named ``<name><k>``), and
    the ``fixed`` terms of every sum and factors of every product, where two or more,
    by one."""
    memo: dict[sp.Basic, sp.Basic] = {}

    def walk(node: sp.Basic) -> sp.Basic:
        if node in memo:
            return memo[node]
        if isinstance(node, ParamGroup) and not node.args[0].args:
            return node.args[0]  # cse took the group's inside: a symbol is no constant
        if node.args and node.free_symbols <= fixed and not isinstance(node, TanhSech2):
            if node not in taken:
                taken[node] = sp.Symbol(f"{name}{start + len(taken)}", real=True)
            out: sp.Basic = taken[node]
        elif not node.args:
            out = node
        elif isinstance(node, (sp.Mul, sp.Add)) and len(_fixed_args(node, fixed)) >= 2:
            # k1*A1*x/m after cse: its parameter-only factors are no node of their own, so
            # they are taken together as one constant (what ParamGroup does before cse,
            # here without hiding anything from cse); they are not walked, so no constant
            # is made for a part of them that nothing would read
            const = _fixed_args(node, fixed)
            group = node.func(*const)
            if group not in taken:
                taken[group] = sp.Symbol(f"{name}{start + len(taken)}", real=True)
            out = node.func(taken[group], *(walk(a) for a in node.args if a not in const))
        else:
            args = tuple(walk(a) for a in node.args)
            if all(x is y for x, y in zip(args, node.args, strict=True)):
                out = node
            elif isinstance(node, (sp.Max, sp.Min)):
                out = node.func(*args, evaluate=False)
            else:
                out = node.func(*args)
        memo[node] = out
        return out

    return walk(expr)


def _fixed_args(node: sp.Basic, fixed: set[sp.Basic]) -> list[sp.Basic]:
    """The arguments of ``node`` of ``fixed`` symbols only (numbers included)."""
    return [a for a in node.args if a.free_symbols <= fixed]


def _unwrap(expr: sp.Basic) -> sp.Basic:
    return expr.args[0] if isinstance(expr, ParamGroup) else expr


def hoist(
    replacements: Sequence[tuple[sp.Symbol, sp.Expr]],
    reduced: Sequence[sp.Expr],
    params: frozenset[sp.Symbol],
    prefix: str,
) -> Hoisted:
    """Split ``cse``'s ``replacements`` and ``reduced`` outputs; new constants are named
    ``<prefix><k>``, numbered after the temporaries (``prefix`` is theirs).

    A temporary of parameters only is a constant unless its C type is not ``real`` (a
    :class:`TanhSech2` pair), which stays in the per-call code with all that reads it.
    """
    fixed: set[sp.Basic] = set(params)
    constants: list[tuple[sp.Symbol, sp.Expr]] = []
    state: list[tuple[sp.Symbol, sp.Expr]] = []
    for sym, sub in replacements:
        if sub.free_symbols <= fixed and not isinstance(sub, TanhSech2):
            constants.append((sym, _unwrap(sub)))
            fixed.add(sym)
        else:
            state.append((sym, sub))
    taken: dict[sp.Basic, sp.Symbol] = {}
    start = len(replacements)
    temporaries = [(sym, _maximal(sub, fixed, taken, prefix, start)) for sym, sub in state]
    outputs = [_maximal(e, fixed, taken, prefix, start) for e in reduced]
    names = {str(s) for s, _ in replacements}
    clash = [str(s) for s in taken.values() if str(s) in names]
    if clash:
        raise GenerationError(f"hoisted constants {clash} clash with the temporaries")
    constants += [(sym, _unwrap(sub)) for sub, sym in taken.items()]
    read: set[sp.Basic] = set()
    for e in [sub for _, sub in temporaries] + outputs:
        read |= e.free_symbols
    stored = tuple(sym for sym, _ in constants if sym in read)
    return Hoisted(tuple(constants), stored, tuple(temporaries), tuple(outputs))


def _split(exprs: Sequence[sp.Expr], params: frozenset[sp.Symbol], prefix: str) -> Hoisted:
    """``exprs`` after ``cse`` (canonical order) and :func:`hoist`."""
    replacements, reduced = sp.cse(
        exprs, symbols=sp.numbered_symbols(prefix, real=True), order="canonical"
    )
    return hoist(replacements, reduced, params, prefix)


def per_call_ops(h: Hoisted) -> int:
    """sympy ``count_ops`` of what ``<name>_eval`` computes: the state-dependent
    temporaries and the outputs (the criterion of :func:`choose_grouping`)."""
    return int(sp.count_ops([sub for _, sub in h.temporaries] + list(h.outputs)))


@dataclass(frozen=True)
class Grouping:
    """Which form a function is emitted in: ``grouped`` (after :data:`PARAM_REWRITES`) or
    not, with the per-call operation count of each (:func:`per_call_ops`)."""

    grouped: bool
    ops_grouped: int
    ops_plain: int


def choose_grouping(
    exprs: Sequence[sp.Expr], params: frozenset[sp.Symbol], prefix: str
) -> tuple[Hoisted, Grouping]:
    """The split of ``exprs`` (after ``C_REWRITES``; temporaries ``<prefix><k>``) with the
    parameter grouping of :data:`PARAM_REWRITES` or without it, whichever leaves fewer
    operations per call.

    The grouping lets the hoisting take ``k1*A1/m`` out of ``k1*A1*x/m``, but it also
    hides the grouped factors from ``cse``, which then cannot share them with products
    grouped differently: on the paper's full law it adds work per call. So it is decided
    per function, here, by a count of the per-call path after ``cse`` (``count_ops``,
    every operation 1; a tie keeps the ungrouped form, the plainer C): deterministic, a
    pure function of the expressions, never a timing, so ``generated/`` stays
    byte-reproducible."""
    plain = _split(exprs, params, prefix)
    grouped = _split(apply_param_rewrites(exprs, params, PARAM_REWRITES), params, prefix)
    choice = Grouping(False, per_call_ops(grouped), per_call_ops(plain))
    if choice.ops_grouped < choice.ops_plain:
        return grouped, Grouping(True, choice.ops_grouped, choice.ops_plain)
    return plain, choice

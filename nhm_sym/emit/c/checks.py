"""The checks of a lowered function as C: each parameter's rule, the domain's margins and
the fast path's sums and minima (:func:`~nhm_sym.emit.c.lower.lower` puts them together).

The rules come from :func:`nhm_sym.rules.param_rules`, what the Python side enforces; the
fast path decides with one sign what the slow path's comparisons decide one by one (see
:func:`domain_margins`).
"""

from __future__ import annotations

import re
import textwrap
from collections.abc import Sequence

import sympy as sp

from ...errors import GenerationError, NhmError
from ...rules import param_rules
from .lowered import Bounded, CPort, Margin, ParamCheck
from .printer import literal

__all__ = [
    "C_IDENTIFIER",
    "FAST_WRAP",
    "domain_margins",
    "fast",
    "finite_if_inputs_are",
    "has_rule",
    "param_checks",
    "rule_lines",
]

C_IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")
"""A C identifier, the whole string."""


def _bound_literal(value: float) -> str:
    # integral bounds as int literals: they compare exactly with float and double alike
    if value.is_integer() and abs(value) < 2**31:
        return str(int(value))
    return literal(value)


def param_checks(params: CPort, source: str) -> tuple[ParamCheck, ...]:
    """The rule of each parameter, from :func:`nhm_sym.rules.param_rules` (what the Python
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
    return f"{a} - {b}" if C_IDENTIFIER.match(b) or b.startswith("NHM_R(") else f"{a} - ({b})"


def domain_margins(bounded: Sequence[Bounded]) -> list[Margin]:
    """The fast path's margins of the domain checks, as few as decide them exactly: ``hi -
    |v|`` for ``-hi < v < hi`` (one where ``v - lo`` and ``hi - v`` took two and a
    minimum); and for the others, grouped by bound, ``min(v...) - lo`` and ``hi -
    max(v...)`` (four pressures in ``[0, ps]``: eight differences and seven minima became
    one difference, three minima and three maxima). ``|v|``, minima and maxima of finite
    numbers are exact, so each sign decides what its comparisons decide; a NaN they drop
    is caught by the fast path's sum of the inputs."""
    out = []
    lows: dict[tuple[str, bool], list[str]] = {}
    highs: dict[tuple[str, bool], list[str]] = {}
    for b in bounded:
        if b.symmetric:
            out.append(Margin(f"{b.hi} - NHM_FABS({b.v})", b.strict))
        else:
            lows.setdefault((b.lo, b.strict), []).append(b.v)
            highs.setdefault((b.hi, b.strict), []).append(b.v)
    out += [Margin(_difference(_tree(vs, "nhm_min2"), lo), strict)
            for (lo, strict), vs in lows.items()]  # fmt: skip
    # a call binds tighter than the minus: no parentheses around the maximum
    out += [Margin(f"{hi} - {_tree(vs, 'nhm_max2')}", strict)
            for (hi, strict), vs in highs.items()]  # fmt: skip
    return out


def finite_if_inputs_are(bound: sp.Expr) -> bool:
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


def fast(items: Sequence[str], combine: str) -> str:
    """The fast path's expression: a balanced tree of ``combine`` over ``items``, wrapped to
    :data:`FAST_WRAP`; empty for no items."""
    return _wrapped(_tree(list(items), combine)) if items else ""


def has_rule(params: CPort, source: str) -> list[bool]:
    """Whether each parameter has a rule (its check reads its local in ``_hoist``)."""
    return [r is not None for r in param_rules([el.name for el in params.elements], source)]


def rule_lines(checks: Sequence[ParamCheck]) -> tuple[str, ...]:
    """The header's list of rules: wrapped between rules, never inside one ("Cd" / "> 0");
    reasons after the list."""
    words = ", ".join(c.what.replace(" ", "\0") for c in checks)
    rules = [line.replace("\0", " ") for line in textwrap.wrap(words, 80)]
    for why in dict.fromkeys(c.why for c in checks if c.why):
        which = ", ".join(c.what for c in checks if c.why == why)
        rules += textwrap.wrap(f"({which}: {why})", 80)
    return tuple(rules)

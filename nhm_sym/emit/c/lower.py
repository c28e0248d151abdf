"""Lowering: one :class:`~nhm_sym.emit.spec.FunctionSpec` to what the C templates print.

The rewrite passes (:data:`~nhm_sym.emit.c.rewrites.C_REWRITES`, then, per function where
they lower the per-call work, :data:`~nhm_sym.emit.c.rewrites.PARAM_REWRITES`:
:func:`~nhm_sym.emit.c.hoist.choose_grouping`), then ``sympy.cse`` in canonical order,
then the split into the parameter-only part (:func:`~nhm_sym.emit.c.hoist.hoist`), then
the printer; checks of parameters and domain as data.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence

import sympy as sp

from ...errors import GenerationError
from ..spec import FunctionSpec, Port
from .checks import (
    C_IDENTIFIER,
    domain_margins,
    fast,
    finite_if_inputs_are,
    has_rule,
    param_checks,
    rule_lines,
)
from .hoist import Grouping, Hoisted, choose_grouping
from .lowered import (
    Assignment,
    Bounded,
    CPort,
    DomainCheck,
    Element,
    Load,
    LoweredFunction,
)
from .printer import CPrinter, c_literal, check_nodes, comment
from .rewrites import (
    C_REWRITES,
    PAIR_CTYPE,
    TanhSech2,
    apply_rewrites,
    select_roots,
)

__all__ = ["TEMP_PREFIX", "LoweredFunction", "c_forms", "lower"]

TEMP_PREFIX = "t"
"""Common-subexpression temporaries are ``t0, t1, ...``; no element may be named so."""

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


class _Namer:
    """Hands out C identifiers, unique within one function, deterministically."""

    def __init__(self, taken: Iterable[str]) -> None:
        self._taken = set(taken) | _RESERVED

    def take(self, wanted: str, what: str) -> str:
        if not C_IDENTIFIER.match(wanted):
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
    if not C_IDENTIFIER.match(name):
        raise GenerationError(f"function name {name!r} is not a valid C identifier")
    return name.upper()


def _ctype(value: sp.Basic) -> str:
    """C type of a temporary holding ``value``."""
    return PAIR_CTYPE if isinstance(value, TanhSech2) else "real"


def _check_ports(spec: FunctionSpec) -> None:
    seen: set[str] = set()
    for port in spec.all_inputs + spec.outputs:
        if not C_IDENTIFIER.match(port.name) or port.name in _RESERVED:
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


def _cse(spec: FunctionSpec) -> tuple[list[sp.Expr], Hoisted, Grouping]:
    """The outputs' entries, and them after the rewrites, ``cse`` and :func:`hoist` (in the
    form :func:`~nhm_sym.emit.c.hoist.choose_grouping` picks)."""
    exprs = [e for port in spec.outputs for e in port.entries]
    params = frozenset(e for e in spec.params.entries if isinstance(e, sp.Symbol))
    h, grouping = choose_grouping(c_forms(spec), params, TEMP_PREFIX)
    return exprs, h, grouping


def c_forms(spec: FunctionSpec) -> list[sp.Expr]:
    """The outputs' entries after the rewrite passes, before ``cse``: :data:`C_REWRITES`,
    then :func:`~nhm_sym.emit.c.rewrites.select_roots` with what the domain keeps
    nonnegative."""
    exprs = [e for port in spec.outputs for e in port.entries]
    return select_roots(apply_rewrites(exprs, C_REWRITES), _nonnegative(spec))


def _nonnegative(spec: FunctionSpec) -> frozenset[sp.Expr]:
    """Expressions finite and >= 0 for every input the domain checks pass: each input
    ``s`` checked to lie in ``[0, hi]``, and ``hi - s`` (``s <= hi`` makes the rounded
    difference >= 0, and both in ``[0, hi]`` keeps it finite)."""
    out: set[sp.Expr] = set()
    for port_name, index, bound in spec.domain:
        if bound.lower != 0:
            continue
        port = next(p for p in spec.all_inputs if p.name == port_name)
        s = port.entries[index]
        out |= {s, bound.upper - s}
    return frozenset(out)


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
    exprs, h, grouping = _cse(spec)
    constant_exprs = [sub for _, sub in h.constants]
    state_exprs = [sub for _, sub in h.temporaries] + list(h.outputs)
    check_nodes(constant_exprs + state_exprs, spec.name)
    used: set[sp.Basic] = set()
    for e in constant_exprs + state_exprs:
        used |= e.free_symbols
    state_used: set[sp.Basic] = set()
    for e in state_exprs:
        state_used |= e.free_symbols
    for port_name, index, bound in spec.domain:
        port = next(p for p in spec.all_inputs if p.name == port_name)
        for group in (used, state_used):
            group.add(port.entries[index])
            group |= bound.lower.free_symbols | bound.upper.free_symbols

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
            elements.append(Element(i, el, comment(unit), local, is_used))
        return CPort(
            port.name, port.size, f"{macro}_{port.name.upper()}", comment(port.doc),
            tuple(elements),
        )  # fmt: skip

    inputs = tuple(c_port(p, True) for p in spec.inputs)
    params = c_port(spec.params, True)
    outputs = tuple(c_port(p, False) for p in spec.outputs)
    for sym, _ in (*h.constants, *h.temporaries):
        names[sym] = str(sym)
    printer = CPrinter(names)

    domain = []
    bounded: list[Bounded] = []
    fast_domain: list[str] = []
    for port_name, index, bound in spec.domain:
        port = next(p for p in spec.all_inputs if p.name == port_name)
        check_nodes([bound.lower, bound.upper], f"{spec.name}: bound of {port_name}[{index}]")
        v = printer.doprint(port.entries[index])
        lo, hi = printer.doprint(bound.lower), printer.doprint(bound.upper)
        op = "<" if bound.strict else "<="
        if finite_if_inputs_are(bound.lower) and finite_if_inputs_are(bound.upper):
            symmetric = bool(bound.lower == -bound.upper)
            bounded.append(Bounded(v, lo, hi, bound.strict, symmetric))
        else:
            # a bound that finite inputs could make NaN (0*inf after an overflow): its margin
            # could be dropped by nhm_min2, so the fast path compares it as the slow one does
            fast_domain.append(f"(int)({lo} {op} {v}) & (int)({v} {op} {hi})")
        domain.append(DomainCheck(f"{lo} {op} {v} && {v} {op} {hi}", comment(bound.what)))
    constants = tuple(Assignment(str(sym), printer.doprint(sub)) for sym, sub in h.constants)
    checked: set[sp.Basic] = set()
    for _, _, bound in spec.domain:
        checked |= bound.lower.free_symbols | bound.upper.free_symbols
    by_symbol = dict(zip(spec.params.entries, params.elements, strict=True))
    pending: dict[sp.Basic, Load] = {
        sym: Load(el.local, f"h->p[{el.index}]", f"[{el.unit}]")
        for sym, el in by_symbol.items() if sym in state_used and sym not in checked
    }  # fmt: skip
    pending.update({sym: Load(str(sym), f"h->c[{i}]") for i, sym in enumerate(h.stored)})

    def loads(expr: sp.Basic) -> tuple[Load, ...]:
        first = sorted((s for s in expr.free_symbols if s in pending), key=sp.default_sort_key)
        return tuple(pending.pop(s) for s in first)

    temps = tuple(
        Assignment(str(sym), printer.doprint(sub), _ctype(sub), loads(sub))
        for sym, sub in h.temporaries
    )
    results = []
    k = 0
    for cport in outputs:
        row = []
        for el in cport.elements:
            row.append(Assignment(el.local, printer.doprint(h.outputs[k]), "real",
                                  loads(h.outputs[k])))  # fmt: skip
            k += 1
        results.append(tuple(row))
    if pending:
        raise GenerationError(f"{spec.name}: hoisted values read by nothing: {list(pending)}")
    # an output that is an input element (a position's derivative, the velocity) passed the
    # input check: finite, so the output check's sum leaves it out
    given = set(names) - {sym for sym, _ in (*h.constants, *h.temporaries)}
    locals_out = [el.local for port in outputs for el in port.elements]
    unchecked = [el for el, e in zip(locals_out, h.outputs, strict=True) if e not in given]
    defaults = tuple(
        c_literal(v, f"{spec.name}: default of {el}")
        for v, el in zip(spec.param_defaults, spec.params.elements, strict=True)
    )
    checks = param_checks(params, spec.source)
    param_margins = [m for c in checks for m in c.margins]
    state_margins = domain_margins(bounded)
    every = param_margins + state_margins

    def values(ports: Sequence[CPort]) -> list[str]:
        return [el.local if el.used else f"{port.name}[{el.index}]"
                for port in ports for el in port.elements]  # fmt: skip

    entries = dict(zip(spec.params.elements, spec.params.entries, strict=True))
    constant_used: set[sp.Basic] = set()
    for e in constant_exprs:
        constant_used |= e.free_symbols
    hoist_params = tuple(el for el, c in zip(params.elements, has_rule(params, spec.source),
                                             strict=True)
                         if el.used and (c or entries[el.name] in constant_used))  # fmt: skip
    hoist_names = {el.name for el in hoist_params}
    hoist_values = [el.local if el.name in hoist_names else f"p[{el.index}]"
                    for el in params.elements]  # fmt: skip
    eval_params = tuple(el for el in params.elements
                        if entries[el.name] in state_used & checked)  # fmt: skip
    stored = tuple(enumerate(str(sym) for sym in h.stored))
    ops_eval = int(sp.count_ops(state_exprs))
    return LoweredFunction(
        name=spec.name, macro=macro, source=comment(spec.source), doc=comment(spec.doc),
        inputs=inputs, params=params, outputs=outputs, param_defaults=defaults,
        param_checks=checks, param_rules=rule_lines(checks), domain=tuple(domain),
        temporaries=temps, results=tuple(results),
        fast_inputs=fast(values(inputs + (params,)), "+"),
        fast_strict=fast([m.value for m in every if m.strict], "nhm_min2"),
        fast_loose=fast([m.value for m in every if not m.strict], "nhm_min2"),
        fast_outputs=fast(unchecked, "+"),
        fast_domain=tuple(fast_domain),
        constants=constants, stored=stored, hoist_params=hoist_params, eval_params=eval_params,
        fast_state=fast(values(inputs), "+"),
        fast_state_strict=fast([m.value for m in state_margins if m.strict], "nhm_min2"),
        fast_state_loose=fast([m.value for m in state_margins if not m.strict], "nhm_min2"),
        fast_params=fast(hoist_values, "+"),
        fast_param_strict=fast([m.value for m in param_margins if m.strict], "nhm_min2"),
        fast_param_loose=fast([m.value for m in param_margins if not m.strict], "nhm_min2"),
        ops_before=int(sp.count_ops(exprs)),
        ops_after=int(sp.count_ops(constant_exprs) + sp.count_ops(state_exprs)),
        ops_eval=ops_eval, grouping=grouping,
    )  # fmt: skip

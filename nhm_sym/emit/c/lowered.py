"""The lowered function: what :func:`~nhm_sym.emit.c.lower.lower` hands the C templates.

Frozen dataclasses only: a function's C ports and elements, its parameter and domain
checks, the hoisted loads and the assignments, as the templates print them.
"""

from __future__ import annotations

from dataclasses import dataclass

from .hoist import Grouping

__all__ = [
    "Assignment",
    "Bounded",
    "CPort",
    "DomainCheck",
    "Element",
    "Load",
    "LoweredFunction",
    "Margin",
    "ParamCheck",
]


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


@dataclass(frozen=True)
class Bounded:
    """One domain check with bounds finite for finite inputs, as C: ``lo < v < hi`` (or
    ``<=``); ``symmetric`` if ``lo`` is ``-hi``."""

    v: str
    lo: str
    hi: str
    strict: bool
    symmetric: bool


@dataclass(frozen=True)
class ParamCheck:
    """One term of ``if (!(condition) || ...) return NHM_ERR_PARAM;`` with its rule as text."""

    condition: str
    what: str
    why: str
    margins: tuple[Margin, ...] = ()


@dataclass(frozen=True)
class Load:
    """``const real name = source; /* comment */``: a value ``<name>_eval`` reads from the
    hoisted struct (``h->c[i]``, ``h->p[i]``)."""

    name: str
    source: str
    comment: str = ""


@dataclass(frozen=True)
class Assignment:
    """``const ctype name = expression;``; in ``<name>_eval`` preceded by ``loads``: the
    hoisted values it is the first to read. Read there, not at the top, because the C
    compiler keeps each local where it is declared: read at the top and used at the end,
    every one of them was held in a register or spilled to the stack across the checks
    and the code before its use (gcc -O2 on nhm_plant: one store and one reload each)."""

    name: str
    expression: str
    ctype: str = "real"
    loads: tuple[Load, ...] = ()


@dataclass(frozen=True)
class LoweredFunction:
    """Everything the templates need for one function, already printed.

    ``ops_before`` and ``ops_after`` are sympy ``count_ops`` of the outputs before
    ``cse`` and of the temporaries plus reduced outputs after it; ``ops_eval`` of what
    ``<name>_eval`` computes per call (the constants hoisted out); ``grouping`` whether
    the parameter grouping was applied, and why
    (:func:`~nhm_sym.emit.c.hoist.choose_grouping`).

    Hoisting: ``constants`` are computed from the parameters only (by ``<name>_hoist``
    once, by ``<name>`` as locals), ``stored`` the ones the per-call code reads, as
    ``(index in the hoisted struct's c, name)``; ``temporaries`` and ``results`` are the
    per-call code. ``hoist_params``/``eval_params`` are the parameter elements each of
    ``<name>_hoist``/``<name>_eval`` reads into locals before the checks (for the
    latter, the ones the domain bounds read; the others it reads where first used, as
    the stored constants: :attr:`Assignment.loads`). ``fast_state``,
    ``fast_state_strict``/``_loose`` and ``fast_params``, ``fast_param_strict``/``_loose``
    split the fast-path checks between them.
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
    constants: tuple[Assignment, ...] = ()
    stored: tuple[tuple[int, str], ...] = ()
    hoist_params: tuple[Element, ...] = ()
    eval_params: tuple[Element, ...] = ()
    fast_state: str = ""
    fast_state_strict: str = ""
    fast_state_loose: str = ""
    fast_params: str = ""
    fast_param_strict: str = ""
    fast_param_loose: str = ""
    ops_eval: int = 0
    grouping: Grouping | None = None

    @property
    def all_inputs(self) -> tuple[CPort, ...]:
        return self.inputs + (self.params,)

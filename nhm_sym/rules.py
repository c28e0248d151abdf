"""The rule every parameter of an emitted function must satisfy: one table, build side.

Plant parameters follow :mod:`nhm_sym.params` (what :class:`~nhm_sym.params.Parameters`
enforces); design constants follow :data:`DESIGN_RULES` by name pattern; a function's
source can sharpen them (:data:`SOURCE_RULES`). The C emitter prints these rules into
every function (status ``NHM_ERR_PARAM``) and :mod:`nhm_sym.checked` applies them to a
vector before a call, so a vector the Python refuses, the C refuses.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cache
from typing import Any

from .errors import ParameterError
from .params import MIN_RATIO, NONNEGATIVE, POSITIVE, SCALAR_NAMES, UNIT_INTERVAL

__all__ = [
    "DESIGN_RULES",
    "NOMINAL_NAMES",
    "SOURCE_RULES",
    "Rule",
    "param_rule",
    "param_rules",
    "rule_from_manifest",
]


@dataclass(frozen=True)
class Rule:
    """A physical bound on one parameter: ``lower < v`` (``strict``) or ``lower <= v``,
    and ``v <= upper`` when ``upper`` is given."""

    lower: float
    strict: bool
    upper: float | None = None
    why: str = ""

    def holds(self, value: float) -> bool:
        """Whether a finite ``value`` satisfies the rule."""
        above = self.lower < value if self.strict else self.lower <= value
        return above and (self.upper is None or value <= self.upper)

    @property
    def what(self) -> str:
        """The rule as text, e.g. ``> 0`` or ``in (0, 1]``."""
        if self.upper is None:
            return f"{'>' if self.strict else '>='} {self.lower:g}"
        return f"in {'(' if self.strict else '['}{self.lower:g}, {self.upper:g}]"


_POSITIVE = Rule(0.0, strict=True)
_NONNEGATIVE = Rule(0.0, strict=False)

NOMINAL_NAMES: tuple[str, ...] = ("C01", "C02", "c01", "c02", "dC1", "dC2", "dc1", "dc2")
"""Assumption 1's midpoints and half-widths: a friction or leakage level, >= 0."""

DESIGN_RULES: tuple[tuple[str, Rule], ...] = (
    (r"L(\d+|[A-Z])", _POSITIVE),  # error gains: L <= 0 removes the damping the proof relies on
    (r"q\d+", _POSITIVE),  # adaptation gains q_j enter as 1/q_j
    (r"eps\w*", _POSITIVE),  # smoothing widths divide: tanh(e/eps)
    (r"W\d+|w_\w+|k_\w+", _POSITIVE),  # Lyapunov weights and coupling frequencies
    (r"g[A-Z]\w*", _NONNEGATIVE),  # adaptation rates: 0 switches adaptation off
    (r"s[A-Z]\w*", _NONNEGATIVE),  # sigma-modification leak rates
    (r"[A-Z](max|lay)\w*", _POSITIVE),  # projection bounds and layers (layers divide)
    (r"dp_\w+", _POSITIVE),  # pressure regularisations: their square is what keeps a root finite
    (r"Tm|Tv2?", _NONNEGATIVE),  # the reference's lead (s, s^2): a negative one lags it more
    (r"[pvu]_guard", _POSITIVE),  # the pressure guard: thresholds divide, the opening is a size
)
"""Rules of the design constants, by full-match pattern of the name. A constant matching
none (a set point or a preload, of either sign) may take any finite value."""


@cache
def param_rule(name: str) -> Rule | None:
    """The physical rule parameter ``name`` must satisfy, or ``None`` (any finite value).

    Plant parameters follow :mod:`nhm_sym.params` (``POSITIVE``, ``NONNEGATIVE``,
    ``UNIT_INTERVAL``, ``MIN_RATIO``), which is what :class:`Parameters` enforces;
    the nominal values of Assumption 1 are >= 0; design constants follow
    :data:`DESIGN_RULES`.

    Examples
    --------
    >>> param_rule("phi1").what
    'in (0, 1]'
    >>> param_rule("L3").what
    '> 0'
    """
    if name in POSITIVE:
        return _POSITIVE
    if name in NONNEGATIVE:
        return _NONNEGATIVE
    if name in UNIT_INTERVAL:
        return Rule(0.0, strict=True, upper=1.0)
    if name in MIN_RATIO:
        return Rule(MIN_RATIO[name], strict=False)
    if name in SCALAR_NAMES:
        raise ParameterError(f"plant parameter {name!r} has no rule in nhm_sym.params")
    if name in NOMINAL_NAMES:
        return _NONNEGATIVE
    for pattern, rule in DESIGN_RULES:
        if re.fullmatch(pattern, name):
            return rule
    return None


_LUGRE_COULOMB = Rule(
    0.0, strict=True, why="LuGre's bristle rate divides by g(v), which vanishes with C_i"
)


_DAMPER_DRIVE = Rule(
    0.0,
    strict=True,
    why="the law drives the mass through the dampers: F_D = (d1 f1/m1 - d2 f2/m2)/m",
)

_DAMPER_MASS = Rule(
    0.0,
    strict=True,
    why="the rig law moves the mass through the dampers: x' = (... + d1 y1' + d2 y2')/(d1 + d2)",
)

_OBSERVER_DAMPING = Rule(
    0.0, strict=True, upper=1.0,
    why="the observer's error poles all have modulus 1/t_obs only for damping in (0, 1], "
    "which its dt bound relies on",
)  # fmt: skip
_OBSERVER_TIME = Rule(0.0, strict=True, why="the observer's gains divide by its time constant")

SOURCE_RULES: dict[str, dict[str, Rule]] = {
    "design ours": {"d1": _DAMPER_DRIVE, "d2": _DAMPER_DRIVE},
    "design ours_rig": {"d1": _DAMPER_MASS, "d2": _DAMPER_MASS},
    "observer reduced": {"zeta_obs": _OBSERVER_DAMPING, "t_obs": _OBSERVER_TIME},
    "observer nhm": {"zeta_obs": _OBSERVER_DAMPING, "t_obs": _OBSERVER_TIME},
}
"""Rules a function's source adds to :func:`param_rule`'s: parameters its law divides by.
With ``d1 = 0`` our full design's input gain vanishes and its law computes 0/0, which the
spool saturation (a min/max) then turned into a full opening (found by the harness); our
rig design's mixing of the two valves divides by each damper (found the same way)."""


def param_rules(names: Sequence[str], source: str = "") -> tuple[Rule | None, ...]:
    """The rule of each parameter of one function's vector, in order.

    :func:`param_rule`, sharpened where the vector shows which model reads it, or where
    the function's ``source`` (its manifest entry's, e.g. ``"design ours"``) divides by it:

    - with LuGre friction (``sigma0`` in the vector) the Coulomb levels ``C1``, ``C2``
      must be > 0, not only >= 0, since ``s' = v - sigma0 |v| s / g(v)`` and
      ``g(v) = C_i + (Fs_ratio - 1) C_i exp(-(v/vs)^2)`` vanishes with ``C_i``;
    - :data:`SOURCE_RULES`.
    """
    lugre = "sigma0" in names
    extra = SOURCE_RULES.get(source, {})
    out: list[Rule | None] = []
    for n in names:
        if n in extra:
            out.append(extra[n])
        elif lugre and n in ("C1", "C2"):
            out.append(_LUGRE_COULOMB)
        else:
            out.append(param_rule(n))
    return tuple(out)


def rule_from_manifest(entry: Mapping[str, Any] | None) -> Rule | None:
    """A rule as the manifest writes it (``lower``, ``strict``, ``upper``, ``why``)."""
    if entry is None:
        return None
    upper = entry["upper"]
    return Rule(float(entry["lower"]), bool(entry["strict"]),
                None if upper is None else float(upper), str(entry["why"]))  # fmt: skip

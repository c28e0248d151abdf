"""Named design constants (gains, weights, smoothing widths) with units and reasons."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import sympy as sp

from ..symbols import sym


@dataclass(frozen=True)
class Gain:
    """A design constant: default value, unit, and why the default is what it is."""

    value: float
    unit: str
    reason: str


def gain_symbols(gains: Mapping[str, Gain]) -> dict[str, sp.Symbol]:
    """The symbol of each named constant; numbers enter only at the edges."""
    return {name: sym(name) for name in gains}

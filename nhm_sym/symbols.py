"""Sympy symbols shared by every stage: states, inputs and parameters by name.

Symbols are created once, here, so that every stage speaks of the same ``p1``.
They are all real; positivity is not assumed, because the physical domain is
checked numerically at the edges, not by sympy.
"""

from __future__ import annotations

import sympy as sp

from .params import SCALAR_NAMES


def sym(name: str) -> sp.Symbol:
    """The project's real symbol of that name (sympy caches symbols by name and assumptions)."""
    return sp.Symbol(name, real=True)


class SignedSqrt(sp.Function):
    """``ssqrt(d) = sign(d)*sqrt(|d|)``: the flow law through an orifice in either direction."""

    nargs = 1

    def fdiff(self, argindex: int = 1) -> sp.Expr:
        # d/dd sign(d) sqrt|d| = 1/(2 sqrt|d|) on both sides; unbounded at d = 0, as the orifice is.
        return 1 / (2 * sp.sqrt(sp.Abs(self.args[0])))

    @classmethod
    def eval(cls, arg: sp.Expr) -> sp.Expr | None:
        if arg.is_zero:
            return sp.S.Zero
        return None


ssqrt = SignedSqrt

PARAM = {name: sym(name) for name in SCALAR_NAMES}
"""Plant parameter symbols, named as the fields of :class:`~nhm_sym.params.Parameters`."""

NOMINAL = {name: sym(name) for name in ("C01", "C02", "c01", "c02", "dC1", "dC2", "dc1", "dc2")}
"""The controller's nominal values and half-widths of Assumption 1."""

# z = [x, x', y1, y1', y2, y2', p3, p4, p1, p2] = [z1 .. z10], the paper's order.
STATE_NAMES = ("x", "v", "y1", "v1", "y2", "v2", "p3", "p4", "p1", "p2")
STATE_UNITS = ("m", "m/s", "m", "m/s", "m", "m/s", "Pa", "Pa", "Pa", "Pa")
Z = tuple(sym(n) for n in STATE_NAMES)
U = (sym("u1"), sym("u2"))
"""Spool positions x1, x2 of the paper, in m."""

"""The paper's two designs as instances of the engine, errata fixed (docs/errata.md).

Nothing else is changed: the paper's steps, gains, uncertainty split (``Delta1``
and ``Delta4`` treated as unknown although measured), unit weights, positive valve
mode only (the mode the paper writes), and adaptation ``Dhat' = |e|/q``
(``form="exact"``) or its smooth version that code is generated from.

Fixed errata: leading minus signs of (20), (28), (33), (37), (44), (48); ``Dhat``
in (33) and (48) where the paper prints ``Dtilde``; the last step's true input
gain (the engine collects ``e9' = A + B u1``, so ``z9d'``'s dependence on ``u1``
through ``z7'`` is kept instead of dividing by ``g93``).
"""

from __future__ import annotations

from collections.abc import Mapping

import sympy as sp

from ..backstep import ChainSpec, Design, Step, derive
from ..plant import P, Plant, nhm_plant, reduced_plant
from ..robust import AdaptationLaw, Form, Robust, smooth_signs
from ..symbols import NOMINAL, U, Z, sym
from .gains import Gain, gain_symbols

GAINS: dict[str, Gain] = {
    "L1": Gain(10.0, "1/s", "Table II"),
    "L2": Gain(20.0, "1/s", "Table II (L2 = L3)"),
    "L3": Gain(20.0, "1/s", "Table II (L2 = L3)"),
    "L4": Gain(20.0, "1/s", "not given; = L3, the paper's last stated gain"),
    "L5": Gain(20.0, "1/s", "not given; = L3"),
    "L6": Gain(20.0, "1/s", "not given; u2 chain mirrors u1: = L2"),
    "L7": Gain(20.0, "1/s", "not given; = L3"),
    "L8": Gain(20.0, "1/s", "not given; = L4"),
    "L9": Gain(20.0, "1/s", "not given; = L5"),
    **{f"q{j}": Gain(0.5, "see Dhat", "Table II gives one q for all") for j in range(1, 7)},
    "eps_v": Gain(
        1e-3, "m/s", "tanh width replacing sgn(y') in f_i: 1 mm/s, below any tracked speed"
    ),
    "eps_vel": Gain(1e-3, "m/s", "tanh width of the robust terms on velocity errors"),
    "eps_p": Gain(1e3, "Pa", "tanh width of the robust terms on pressure errors: 0.01 bar"),
}
"""Default constants of the paper's designs."""

G = gain_symbols(GAINS)


def reference_symbols(n: int, name: str = "r") -> tuple[sp.Symbol, ...]:
    """``r, r', ..., r^(n)`` as symbols ``r0 .. rn``."""
    return tuple(sym(f"{name}{i}") for i in range(n + 1))


def estimate(j: int) -> sp.Symbol:
    """The paper's ``Dhat_j``."""
    return sym(f"Dhat{j}")


def _robust(j: int, eps: sp.Symbol, label: str) -> Robust:
    return Robust(estimate(j), G[f"q{j}"], eps, sym(f"Dbar{j}"), label)


def paper_field(plant: Plant, form: Form) -> dict[sp.Symbol, sp.Expr]:
    """The controller's model: nominal ``C0i, c0i``, positive valve mode, ``sgn`` smoothed if asked.

    The signed root of the bypass flow is kept: it is eq. (3), and Table III's
    ``sqrt(p1 - p3)`` is its branch ``p1 > p3``, undefined at the hold point.
    """
    nominal = {P["C1"]: NOMINAL["C01"], P["C2"]: NOMINAL["C02"]}
    nominal |= {P["c1"]: NOMINAL["c01"], P["c2"]: NOMINAL["c02"]}
    mode = {sp.Max(u, 0): u for u in U} | {sp.Min(u, 0): sp.S.Zero for u in U}
    out = {}
    for s, f in plant.field().items():
        f = f.xreplace(nominal).xreplace(mode)
        if form == "smooth":
            f = smooth_signs(f, {v: G["eps_v"] for v in (Z[3], Z[5])})
        out[s] = f
    return out


def _mass_terms(field: Mapping[sp.Symbol, sp.Expr], keep: tuple[sp.Symbol, ...]) -> sp.Expr:
    """The part of ``x''`` (8) in the states other than ``keep``: ``Delta1`` or ``Delta4``."""
    xdd = sp.expand(field[Z[1]])
    return sp.Add(*(sp.diff(xdd, s) * s for s in Z[2:6] if s not in keep))


def paper_design(form: Form = "smooth", adaptation: AdaptationLaw = "smooth") -> Design:
    """Steps 1-9 of section III: the u1 chain ``x -> x' -> y1 -> y1' -> p1`` and the u2 chain.

    ``e = [e1, e2, e3, e4, e9, e5, e6, e10]``, estimates ``Dhat1 .. Dhat6``,
    reference ``r0 .. r5``.
    """
    x, v, y1, v1, y2, v2, p3, p4, p1, p2 = Z
    f = paper_field(nhm_plant(), form)
    r = reference_symbols(5)
    eps_v, eps_p = G["eps_vel"], G["eps_p"]
    u1_chain = ChainSpec(
        name="u1",
        steps=(
            Step(x, G["L1"], "e1", "z1d"),
            Step(v, G["L2"], "e2", "z2d", robust=_robust(1, eps_v, "Delta1")),
            Step(y1, G["L3"], "e3", "z3d"),
            Step(v1, G["L4"], "e4", "z4d", robust=_robust(2, eps_v, "Delta2")),
            Step(p1, G["L5"], "e9", "z9d", robust=_robust(3, eps_p, "Delta3")),
        ),
        field=f,
        uncertain={v: _mass_terms(f, keep=(y1,))},  # Delta1 = a14 z4 + a15 z5 + a16 z6
        reference=r,
        form=form,
        adaptation=adaptation,
    )
    u2_chain = ChainSpec(
        name="u2",
        steps=(
            Step(x, G["L1"], "e1", "z1d"),
            Step(v, G["L6"], "e2", "z2d", robust=_robust(4, eps_v, "Delta4")),
            Step(y2, G["L7"], "e5", "z5d"),
            Step(v2, G["L8"], "e6", "z6d", robust=_robust(5, eps_v, "Delta5")),
            Step(p2, G["L9"], "e10", "z10d", robust=_robust(6, eps_p, "Delta6")),
        ),
        field=f,
        uncertain={v: _mass_terms(f, keep=(y2,))},  # Delta4 = a13 z3 + a14 z4 + a16 z6
        reference=r,
        form=form,
        adaptation=adaptation,
    )
    return derive("paper", [u1_chain, u2_chain], U)


def paper_reduced_design(form: Form = "smooth", adaptation: AdaptationLaw = "smooth") -> Design:
    """The reduced-order chain the paper simulated: ``y1 -> y1' -> p1 -> u1`` (Fig. 3).

    Gains ``L1``, ``L2 = L3`` and ``q`` of Table II; ``e = [e1, e2, e3]`` (the paper's
    Fig. 7 calls the pressure error ``e4``), estimates ``Dhat1`` (friction),
    ``Dhat2`` (leakage), reference ``r0 .. r3``.
    """
    _, _, y1, v1, _, _, _, _, p1, _ = Z
    f = paper_field(reduced_plant(), form)
    chain = ChainSpec(
        name="u1",
        steps=(
            Step(y1, G["L1"], "e1", "y1d"),
            Step(v1, G["L2"], "e2", "v1d", robust=_robust(1, G["eps_vel"], "Delta2")),
            Step(p1, G["L3"], "e3", "p1d", robust=_robust(2, G["eps_p"], "Delta3")),
        ),
        field=f,
        reference=reference_symbols(3),
        form=form,
        adaptation=adaptation,
    )
    return derive("paper_reduced", [chain], (U[0],))

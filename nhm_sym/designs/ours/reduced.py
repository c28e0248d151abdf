"""Our design for the reduced case (the paper's Fig. 3): piston 1 against the fixed mass.

Chain ``y1 -> y1' -> p1 -> u1``, errors ``e1`` (m), ``e2`` (m/s), ``e3`` (Pa), derived by
the engine along the design model of :mod:`.common`. The closed-loop errors obey, on
the design model (both valve modes, Coulomb friction on the desired velocity),

    e1' = -L1 e1 + e2
    e2' = -W2^2 e1 - L2 e2 + b e3 - Fhat1/m1
    e3' = -(W3^2/b) e2 - L3 e3 - Dhat1

with ``b = A1/m1``. The Lyapunov weights ``w = (1, 1/W2^2, b^2/(W2^2 W3^2))`` are what
make the pressure loop couple to the motion: with unit weights the pressure error
feeds back on velocity through ``b = 2.4e-4`` only
(docs/errata.md#units-in-the-lyapunov-function); with these,
``W3`` is the coupling frequency, and ``w2/w3 = W3^2/b^2 = 1.7e13`` at the defaults,
the weight the prototype found.

Estimates (both signed, projected onto ``[-max, max]`` and sigma-modified):

- ``Fhat1`` (N), a force on the piston: constant regressor ``1/m1`` in the velocity row,
  i.e. integral action on the velocity error, which at standstill is ``L1 e1``. The
  piston is pushed until the position error is gone, whatever holds it: stiction, the
  bristles' preload, a force error of the pressure loop. A bound estimate
  ``Dhat tanh(e/eps)`` cannot do this: its force vanishes with the error, so it leaves a
  steady error exactly where the bristles hold the piston.
- ``Dhat1`` (Pa/s), the leakage deviation's rate in the pressure row: the deviation
  ``fc1`` of Assumption 1 is signed, and a signed estimate converges to it (4.8e7 Pa/s
  at +10 %) and stays there; the paper's bound estimate with ``tanh`` needs a residual
  error to act, so at rest it keeps growing (+31 % over a 30 s hold, measured).

The estimates sit in steps 2 and 3; only ``Fhat1'`` is needed by a derivative (that
of ``p1d``, in the last step), and it is used there as the law it is, so a projection
that is only Lipschitz (not smooth) is enough.
"""

from __future__ import annotations

import sympy as sp

from ...backstep import ChainSpec, Design, Step, derive
from ...plant import P, reduced_plant
from ...symbols import U, Z, sym
from ..gains import Gain, gain_symbols
from .common import VALVE_MODES, bias, design_field, saturate

GAINS: dict[str, Gain] = {
    "L1": Gain(40.0, "1/s", "position loop: twice the reference filter's a = 20 rad/s"),
    "L2": Gain(100.0, "1/s", "velocity loop: 2.5 L1, so the (e1, e2) block is well damped"),
    "L3": Gain(1000.0, "1/s", "pressure loop: half the hydraulic natural frequency, 2143 rad/s"),
    "W2": Gain(40.0, "rad/s", "e1-e2 coupling frequency = L1: (e1, e2) poles -70 +- 26j"),
    "W3": Gain(1000.0, "rad/s", "e2-e3 coupling = L3: w2/w3 = W3^2/b^2 = 1.7e13 Pa^2 s^2/m^2"),
    "eps_f": Gain(2e-3, "m/s", "friction compensation full above 4 mm/s (|e1| > 0.1 mm at rest)"),
    "gF1": Gain(5.5e5, "N/m", "Fhat1' = gF1 e2: integral corner gF1 L1/K = 2 L1, K = 2.7e5 N/m"),
    "sF1": Gain(0.01, "1/s", "forgets in 100 s; leaves sF1 Fmax1/(gF1 L1) < 0.2 um"),
    "Fmax1": Gain(300.0, "N", "projection bound of Fhat1: 5 C01, covers stiction (72 N) + margin"),
    "Flay1": Gain(30.0, "N", "projection layer of Fhat1: 10 % of the bound"),
    "gD1": Gain(1e6, "1/s^2", "Dhat1' = gD1 e3; gD1 = L3^2: PI pressure loop at L3, damping 0.5"),
    "sD1": Gain(0.1, "1/s", "forgets in 10 s; leaves sD1 Dhat1/gD1 ~ 5 Pa"),
    "Dmax1": Gain(1e9, "Pa/s", "projection bound of Dhat1: +-50 % leakage at 80 bar is 7e8 Pa/s"),
    "Dlay1": Gain(1e8, "Pa/s", "projection layer of Dhat1: 10 % of the bound"),
}
"""Default constants of our reduced design, each with its reason
(docs/ideal-designs.md#gains-and-their-reasons).

``K = m1 (W2^2 + L1 L2 + W3^2 L1/L3)`` is the loop's static stiffness against a force on
the piston (the steady state of the error system with a constant disturbance in the
``e2`` row).
"""

G = gain_symbols(GAINS)


def reduced_field() -> dict[sp.Symbol, sp.Expr]:
    """The design model of the reduced plant: friction compensated on ``psi = r' - L1 e1``."""
    _, _, y1, v1, _, _, _, _, _, _ = Z
    r0, r1 = sym("r0"), sym("r1")
    psi = r1 - G["L1"] * (y1 - r0)
    return design_field(reduced_plant(), {v1: psi}, G["eps_f"])


def ours_reduced_design(saturated: bool = True) -> Design:
    """Our reduced design ``nhm_reduced_ctrl``: errors ``e1, e2, e3``, estimates ``Fhat1, Dhat1``.

    Parameters
    ----------
    saturated : bool
        Clip the spool to ``+-xv_max`` (what is emitted); ``False`` gives the raw law, on
        which the Lyapunov identity holds exactly.
    """
    _, _, y1, v1, _, _, _, _, p1, _ = Z
    b = P["A1"] / P["m1"]
    w2 = 1 / G["W2"] ** 2
    w3 = b**2 / (G["W2"] ** 2 * G["W3"] ** 2)
    friction = bias(
        "Fhat1",
        gain=w2 / (P["m1"] * G["gF1"]),  # w2 e2 (1/m1) / q = gF1 e2
        regressor=1 / P["m1"],
        bound=G["Fmax1"],
        layer=G["Flay1"],
        sigma=G["sF1"],
    )
    leakage = bias(
        "Dhat1",
        gain=w3 / G["gD1"],  # w3 e3 (1) / q = gD1 e3
        regressor=sp.S.One,
        bound=G["Dmax1"],
        layer=G["Dlay1"],
        sigma=G["sD1"],
    )
    chain = ChainSpec(
        name="u1",
        steps=(
            Step(y1, G["L1"], "e1", "y1d"),
            Step(v1, G["L2"], "e2", "v1d", weight=w2, robust=friction),
            Step(p1, G["L3"], "e3", "p1d", weight=w3, robust=leakage),
        ),
        field=reduced_field(),
        reference=tuple(sym(f"r{i}") for i in range(4)),
    )
    d = derive("ours_reduced", [chain], (U[0],), modes=VALVE_MODES[:1])
    return saturate(d, P["xv_max"]) if saturated else d

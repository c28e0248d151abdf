"""The reduced rig design with the spool as a second step, for a comparison (not emitted).

docs/rig-designs.md measures it against the one-step design, which is what ships: the
chain ``y1 -> xv1 -> uc1`` with the valve as a first-order lag run by the controller on
its own commands. :mod:`nhm_sym.experiments.valve_step` runs it.
"""

from __future__ import annotations

import sympy as sp

from ...backstep import ChainSpec, Design, Step, derive
from ...plant import P
from ...symbols import U, Z, sym
from ..gains import Gain, gain_symbols
from .rig import GR, flow_bias, reduced_rig_field

__all__ = ["VALVE_STEP_GAINS", "ours_rig_valve_step_design"]

VALVE_STEP_GAINS: dict[str, Gain] = {
    "L2": Gain(600.0, "1/s", "spool step: the fastest the 1 kHz loop held in the comparison"),
    "wm": Gain(359.0, "rad/s", "first-order valve model: omega_v/(2 zeta_v) of the 80 Hz valve"),
    "eps_q": Gain(2e-3, "m/s", "valve mode blended on the desired velocity's sign, 2 mm/s wide"),
}
"""Constants of the comparison design :func:`ours_rig_valve_step_design` (not emitted)."""


def ours_rig_valve_step_design() -> Design:
    """The reduced rig design with the spool as a second step: ``y1 -> xv1 -> uc1``.

    The valve as a first-order lag ``xv1' = wm (uc1 - xv1)``; its state is the
    controller's own (a model run on the commands). For the first step to be affine in the
    spool, the valve's mode is blended on the sign of the desired velocity
    ``psi = r' - L1 e1`` (``tanh(psi/eps_q)``), as :mod:`.common` does for friction; the
    pressures are frozen in the design model (no rate), as in the one-step design. Derived
    for the comparison in docs/rig-designs.md; the one-step design is what ships.
    """
    _, _, y1, *_ = Z
    *_, p1, _ = Z
    xv, uc = sym("xv1"), sym("uc1")
    K = sym("wm")
    G = GR | gain_symbols(VALVE_STEP_GAINS)
    r = tuple(sym(f"r{i}") for i in range(4))
    flow = reduced_rig_field()[y1]
    rest = flow.xreplace({sp.Max(U[0], 0): sp.S.Zero, sp.Min(U[0], 0): sp.S.Zero})
    s = sp.tanh((r[1] - G["L1"] * (y1 - r[0])) / G["eps_q"])
    k = P["Cd"] * P["w"] * sp.sqrt(2 / P["rho"])
    gain = k * ((1 + s) / 2 * sp.sqrt(P["ps"] - p1) + (1 - s) / 2 * sp.sqrt(p1)) / P["A1"]
    chain = ChainSpec(
        name="u1",
        steps=(
            Step(y1, G["L1"], "e1", "y1d", robust=flow_bias("Qhat1", "1", GR)),
            Step(xv, G["L2"], "e2", "xv1d"),
        ),  # fmt: skip
        field={y1: rest + gain * xv, xv: K * (uc - xv)},
        reference=r,
    )
    return derive("ours_rig_valve_step", [chain], (uc,))

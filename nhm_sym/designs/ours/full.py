"""Our design for the complete 10-state system: both cylinders, coordinated (``nhm_ctrl``).

Outputs (after Prabel and Aschemann 2014, who control the position and the force two
coupled cylinders exert on each other):

- the **mass position** ``x``, which tracks ``r``;
- the **squeeze** ``sigma = y1 - y2``, held at ``sigma_r = Fpre (1/k1 + 1/k2)``: the
  target is a force, the internal preload ``Fpre`` with which the two cylinders press
  the mass between them. At rest ``m x'' = F1 - F2 = 0``, so both springs carry the same
  force ``F``, ``y1 - x = F/k1``, ``x - y2 = F/k2`` and ``sigma = F (1/k1 + 1/k2)``: the
  set point gives ``F = Fpre`` exactly, whatever the mass position. Why a preload, and
  how large: :func:`preload_force`. (The paper's two chains, fighting over ``x``, drove
  the squeeze to +9.8/-9.0 mm, see
  docs/errata.md#what-deriving-and-simulating-the-papers-design-showed.)

Each output has its own chain and each error is compensated by one chain only. The
motion chain works in auxiliary coordinates chosen so that it is in strict feedback
form although ``d1 != 0`` (the mass position has relative degree 1 in ``y1'``, not 2
in ``y1``, docs/errata.md#relative-degree-with-a-damper):

    x' = v,   v' = zeta - ((k1 + k2) x + (d1 + d2) v)/m,
    zeta = (k1 y1 + k2 y2 + d1 y1' + d2 y2')/m       (the springs' and dampers' drive),
    zeta' = F_D + (terms in measured states),    F_D = (d1 f1/m1 - d2 f2/m2)/m,

and the squeeze chain in

    sigma' = sigma_dot,   sigma_dot' = F_S + (terms),   F_S = f1/m1 + f2/m2,

with ``f_i = A_i (p_i - phi_i p_rod,i)`` the piston forces (``p1 - phi1 p3``,
``p2 - phi2 p4``). ``F_D`` and ``F_S`` are two independent combinations of the two
piston forces: the two last steps are fast loops on the cylinders' pressure
differences, and ``B = d(e4', e7')/d(u1, u2)`` is a constant mixing matrix times each
valve's gain, so each valve's mode follows from the sign of its own solution.

Errors ``e1`` (m), ``e2`` (m/s), ``e3`` (m/s^2), ``e4`` (m/s^3) for the motion chain,
``e5`` (m), ``e6`` (m/s), ``e7`` (m/s^2) for the squeeze. With the weights
``w = (1, 1/W2^2, 1/(W2 W3)^2, 1/(W2 W3 W4)^2)`` and ``(1, 1/W6^2, 1/(W6 W7)^2)``
(all couplings ``b_k = 1`` in these coordinates), ``W_k`` is the coupling frequency
between errors ``k - 1`` and ``k``.

The zero dynamics are the mean piston position relative to the mass, a stable pole at
``-(k1 + k2)/(d1 + d2) = -1 rad/s`` (the zero of ``x`` behind the dampers), and each
cylinder's pressure level at its load pressure (set by the valve and the bypass).
"""

from __future__ import annotations

import sympy as sp

from ...backstep import ChainSpec, Design, Step, derive, total_derivative
from ...errors import DesignError
from ...params import Parameters
from ...plant import P, nhm_plant
from ...symbols import U, Z, sym
from ..gains import Gain, gain_symbols
from .common import VALVE_MODES, bias, design_field, saturate

CREEP_PRESSURE = 1.2e5
"""Pa, the pressure floor the preload keeps a creeping, pushing cylinder at, over the
whole friction interval: issue 5's 1 bar with 20 % margin. A higher floor costs stroke
(2 mm of squeeze per newton, :func:`preload_force`): at 1.5 bar the pistons would sit
69 mm off the mass, and near the end stops with leakage -50 % the motion chain hunts."""


def preload_force(params: Parameters, creep_pressure: float = CREEP_PRESSURE) -> float:
    """N, the internal preload that keeps a pushing cylinder's pressures above ``creep_pressure``.

    At the end of a move the pushing cylinder creeps with its spool just open: the
    bypass short-circuits its chambers (``p_pis = p_rod = p``) and its piston force is
    ``(1 - phi_i) A_i p``. At a creep that force is what the spring and the friction ask,
    ``Fpre + F_fric`` (the mass is at rest, so the spring carries the preload), and
    LuGre's creep friction is at least its Coulomb level, at least the interval's lower
    end ``C_i,lo = C0i - dCi``. So ``p >= (Fpre + C_i,lo)/((1 - phi_i) A_i)``, and

        Fpre = max(0, max_i ((1 - phi_i) A_i creep_pressure - C_i,lo)).

    Either cylinder pushes, by the direction of the move. At Table II and 1.2 bar:
    ``0.5 * 1450 mm^2 * 1.2 bar - 40 N = 87 - 40 = 47 N``. Its price is stroke: the
    springs are soft (``k_i = 1000 N/m``), so the squeeze is ``Fpre (1/k1 + 1/k2) = 94 mm``
    and each piston sits ``Fpre/k_i = 47 mm`` off the mass.
    """
    need = [
        (1 - params.value(f"phi{i}")) * params.value(f"A{i}") * creep_pressure
        - (params.value(f"C0{i}") - params.value(f"dC{i}"))
        for i in (1, 2)
    ]
    return max(0.0, *need)


GAINS: dict[str, Gain] = {
    "L1": Gain(40.0, "1/s", "position loop: twice the reference filter's a = 20 rad/s"),
    "L2": Gain(80.0, "1/s", "velocity loop: 2 L1"),
    "L3": Gain(
        400.0,
        "1/s",
        "drive loop (zeta, the springs' and dampers' pull): 5 L2; it damps the friction "
        "PI pair (real part -L3/2): at 2.5 L2 that pair, -102 +- 2811j, hunted at ~400 Hz "
        "in the Monte Carlo draws of soft oil with leakage and supply off nominal",
    ),
    "L4": Gain(1000.0, "1/s", "force loop: half the hydraulic natural frequency, 2143 rad/s"),
    "W2": Gain(40.0, "rad/s", "e1-e2 coupling frequency: = L1"),
    "W3": Gain(80.0, "rad/s", "e2-e3 coupling frequency: = L2"),
    "W4": Gain(400.0, "rad/s", "e3-e4 coupling frequency: = L3"),
    "L5": Gain(40.0, "1/s", "squeeze loop: = L1, the cylinders move together as fast as x"),
    "L6": Gain(100.0, "1/s", "squeeze velocity loop: 2.5 L5, as the reduced design's L2"),
    "L7": Gain(1000.0, "1/s", "squeeze force loop: = L4"),
    "W6": Gain(40.0, "rad/s", "e5-e6 coupling frequency: = L5"),
    "W7": Gain(1000.0, "rad/s", "e6-e7 coupling frequency: = L7"),
    "Fpre": Gain(
        preload_force(Parameters()),
        "N",
        "internal preload: (1 - phi1) A1 1.2 bar - C1,lo = 87 - 40 N, so a creeping "
        "pushing cylinder stays above 1.2 bar; squeeze set point 94 mm",
    ),
    "eps_f": Gain(2e-3, "m/s", "friction compensation full above 4 mm/s of desired speed"),
    "gFM": Gain(
        4.72e5,
        "N s/m",
        "FhatM' = gFM e3; PI pair with the drive row at sqrt(gFM phi_M) = 2.8e3 rad/s, "
        "error-system poles -209 +- 2827j: stiff against piston friction (tuned on "
        "LuGre; the integral corner 2.4 L1, gFM = 1.7e3, left 0.11 mm of peak error)",
    ),
    "gFS": Gain(
        1.53e4,
        "N/m",
        "FhatS' = gFS e6; PI pair with the squeeze-velocity row at sqrt(gFS phi_S) = "
        "50 rad/s, about L5; the squeeze has no settling target",
    ),
    "sF": Gain(0.01, "1/s", "forgetting of the friction estimates: 100 s"),
    "Fmax": Gain(300.0, "N", "projection bound of the friction estimates: 5 C01"),
    "Flay": Gain(30.0, "N", "projection layer of the friction estimates: 10 %"),
    "gDM": Gain(1e6, "1/s^2", "DhatM' = gDM e4; = L4^2: PI force loop at L4, damping 0.5"),
    "gDS": Gain(1e6, "1/s^2", "DhatS' = gDS e7; = L7^2"),
    "sD": Gain(0.1, "1/s", "forgetting of the leakage estimates: 10 s"),
    "DmaxM": Gain(5e7, "m/s^4", "bound of DhatM: +-50 % leakage at 80 bar in both cylinders"),
    "DmaxS": Gain(5e5, "m/s^3", "bound of DhatS: +-50 % leakage at 80 bar in both cylinders"),
}
"""Default constants of our full design, each with its reason
(docs/ideal-designs.md#gains-and-their-reasons)."""

G = gain_symbols(GAINS)

AUX_NAMES = ("zeta", "F_D", "sigma", "sigma_dot", "F_S")
AUX_UNITS = {"zeta": "m/s^2", "F_D": "m/s^3", "sigma": "m", "sigma_dot": "m/s", "F_S": "m/s^2"}
AUX = {n: sym(n) for n in AUX_NAMES}


def aux_definitions() -> dict[sp.Symbol, sp.Expr]:
    """The auxiliary coordinates in the states ``z``."""
    x, v, y1, v1, y2, v2, p3, p4, p1, p2 = Z
    f1 = P["A1"] * (p1 - P["phi1"] * p3)
    f2 = P["A2"] * (p2 - P["phi2"] * p4)
    return {
        AUX["zeta"]: (P["k1"] * y1 + P["k2"] * y2 + P["d1"] * v1 + P["d2"] * v2) / P["m"],
        AUX["F_D"]: (P["d1"] * f1 / P["m1"] - P["d2"] * f2 / P["m2"]) / P["m"],
        AUX["sigma"]: y1 - y2,
        AUX["sigma_dot"]: v1 - v2,
        AUX["F_S"]: f1 / P["m1"] + f2 / P["m2"],
    }


def squeeze_setpoint() -> sp.Expr:
    """``sigma_r = Fpre (1/k1 + 1/k2)``, m: the squeeze at which both springs carry ``Fpre``."""
    return G["Fpre"] * (1 / P["k1"] + 1 / P["k2"])


def desired_piston_velocities() -> dict[sp.Symbol, sp.Expr]:
    """``psi_i``: the mass's desired velocity plus or minus half the squeeze's."""
    x, _, y1, v1, y2, v2, *_ = Z
    r0, r1 = sym("r0"), sym("r1")
    vd = r1 - G["L1"] * (x - r0)
    sd = -G["L5"] * (y1 - y2 - squeeze_setpoint())
    return {v1: vd + sd / 2, v2: vd - sd / 2}


def full_field() -> dict[sp.Symbol, sp.Expr]:
    """The design model in the states and the auxiliary coordinates.

    Each auxiliary rate is the total derivative of its definition along the design
    model, written as ``next + rest`` where ``next`` is the auxiliary coordinate the
    chain steps to; ``rest`` is checked to hold no pressure (it is in measured states).
    """
    f = design_field(nhm_plant(), desired_piston_velocities(), G["eps_f"])
    defs = aux_definitions()
    x, v, *_ = Z
    pressures = set(Z[6:])

    def rate(name: str) -> sp.Expr:
        return total_derivative(defs[AUX[name]], f, (), {})

    def stepping(name: str, nxt: str) -> sp.Expr:
        rest = sp.expand(rate(name) - defs[AUX[nxt]])
        if rest.free_symbols & pressures:
            raise DesignError(f"{name}' - {nxt} still holds pressures: not a chain step")
        return AUX[nxt] + rest

    out = dict(f)
    out[v] = AUX["zeta"] - ((P["k1"] + P["k2"]) * x + (P["d1"] + P["d2"]) * v) / P["m"]
    out[AUX["zeta"]] = stepping("zeta", "F_D")
    out[AUX["sigma"]] = AUX["sigma_dot"]
    out[AUX["sigma_dot"]] = stepping("sigma_dot", "F_S")
    out[AUX["F_D"]] = rate("F_D")
    out[AUX["F_S"]] = rate("F_S")
    return out


def ours_design(saturated: bool = True) -> Design:
    """Our full design ``nhm_ctrl``: errors ``e1 .. e7``, estimates ``FhatM, DhatM, FhatS, DhatS``.

    ``FhatM``, ``FhatS`` (N) are friction forces on the pistons, common and differential
    mode, entering the drive and squeeze-velocity rows with constant regressors
    (integral action, as ``Fhat1`` of the reduced design); ``DhatM`` (m/s^4), ``DhatS``
    (m/s^3) are the leakage deviations' rates in the two force rows. All are signed,
    projected onto ``[-max, max]`` and sigma-modified. Only the friction estimates'
    laws are needed by a derivative (that of the last virtual controls), once.

    Parameters
    ----------
    saturated : bool
        Clip both spools to ``+-xv_max`` (what is emitted); ``False`` gives the raw law.
    """
    x, v, *_ = Z
    zeta, F_D, sigma, sigma_dot, F_S = (AUX[n] for n in AUX_NAMES)
    m, m1, m2, d1, d2 = P["m"], P["m1"], P["m2"], P["d1"], P["d2"]
    wM = [sp.S.One]
    for k in ("W2", "W3", "W4"):
        wM.append(wM[-1] / G[k] ** 2)
    wS = [sp.S.One, 1 / G["W6"] ** 2, 1 / (G["W6"] ** 2 * G["W7"] ** 2)]
    # A friction-force deviation dF_i on piston i enters zeta' as -d_i dF_i/(m m_i) and
    # sigma_dot' as -(+-dF_i/m_i); the estimates are forces (N) on these regressors.
    phi_M = (d1 / m1 + d2 / m2) / (2 * m)
    phi_S = (1 / m1 + 1 / m2) / 2
    # the gradient law is w e phi/q: q = w phi/g makes it FhatM' = gFM e3, FhatS' = gFS e6
    fric_M = bias("FhatM", wM[2] * phi_M / G["gFM"], phi_M, G["Fmax"], G["Flay"], G["sF"])
    fric_S = bias("FhatS", wS[1] * phi_S / G["gFS"], phi_S, G["Fmax"], G["Flay"], G["sF"])
    leak_M = bias("DhatM", wM[3] / G["gDM"], sp.S.One, G["DmaxM"], G["DmaxM"] / 10, G["sD"])
    leak_S = bias("DhatS", wS[2] / G["gDS"], sp.S.One, G["DmaxS"], G["DmaxS"] / 10, G["sD"])
    field = full_field()
    ref = tuple(sym(f"r{i}") for i in range(5))
    motion = ChainSpec(
        name="motion",
        steps=(
            Step(x, G["L1"], "e1", "xd"),
            Step(v, G["L2"], "e2", "vd", weight=wM[1]),
            Step(zeta, G["L3"], "e3", "zetad", weight=wM[2], robust=fric_M),
            Step(F_D, G["L4"], "e4", "F_Dd", weight=wM[3], robust=leak_M),
        ),
        field=field,
        reference=ref,
    )
    sq_ref = tuple(sym(f"sr{i}") for i in range(4))
    squeeze = ChainSpec(
        name="squeeze",
        steps=(
            Step(sigma, G["L5"], "e5", "sigmad"),
            Step(sigma_dot, G["L6"], "e6", "sigma_dotd", weight=wS[1], robust=fric_S),
            Step(F_S, G["L7"], "e7", "F_Sd", weight=wS[2], robust=leak_S),
        ),
        # the friction model reads the motion reference (psi_i holds r0, r1), so the squeeze
        # chain differentiates it too: its field carries r_i' = r_(i+1)
        field=field | {ref[i]: ref[i + 1] for i in range(len(ref) - 1)},
        reference=sq_ref,
    )
    d = derive("ours", [motion, squeeze], U, modes=VALVE_MODES)
    rep: dict[sp.Basic, sp.Basic] = dict(aux_definitions())
    # a constant set point: the run starts at the preloaded hold (sweep.initial_state)
    rep |= {sq_ref[0]: squeeze_setpoint()} | {s: sp.S.Zero for s in sq_ref[1:]}
    d = d.substitute(rep)
    return saturate(d, P["xv_max"]) if saturated else d

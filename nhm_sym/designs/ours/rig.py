"""Our rig designs: the valve's flow inverted on quasi-static chambers, gains from the rig.

Why not the pressure chain. Our ideal designs step ``position -> velocity -> pressure ->
spool``: the pressure step cancels the oil column's stiffness term ``beta A v / V`` in
``p'``, a feedback of the piston velocity that acts at the hydraulic natural frequency
(2143 rad/s). Sampled at 1 kHz (Nyquist 3142 rad/s), held, delayed and passed through an
80 Hz valve, that cancellation arrives with more than half a turn of phase and feeds the
hydraulic mode instead of cancelling it: no choice of the chain's gains fixes it
(docs/rig-designs.md).

What the rig designs do instead. Below the hydraulic frequency a chamber is rigid: setting
``p_pis' = 0`` in its flow continuity (eq. 1) gives the piston velocity the valve's flow
makes, ``y_i' = (Q_pis(u_i, p_pis) - q_bypass - c0i (p_pis - p_rod)) / A_i``, solved
from the plant's own row (:func:`quasi_static_velocity`). The tracked output's rate is
then a function of the spools and the measured pressures, and each chain is one step:
the output's error ``e' = -L e`` through the valve's inverse, with the valve's two modes
(:data:`~.common.VALVE_MODES`, the engine picks the mode by the sign of the solution).
The oil column, the valve and the mass behind its dampers are left to their own
(stable) dynamics; the gain rule (:mod:`nhm_sym.rig_gains`) keeps every loop below all
three. Nothing differentiates a measurement: the law needs positions and pressures
only, no velocity.

Each chain carries a signed flow-bias estimate ``Qhat`` (m/s, a velocity), integral
action: leakage and bypass deviations, the valve's flow-gain error, a piston held by
stiction while the pressure builds: whatever keeps the output from following the flow
the law asks, the estimate takes up. Friction enters only through the pressure it needs,
which the flow gain reads from the sensors.

Beside it, a leakage estimate ``Chat`` (m/s) on the leakage's own shape
(:func:`leakage_shape`): a deviation of the leakage coefficient moves a piston by
``dc (p_rod - p_pis)/A``, and the chambers' pressure difference swings between a few bar
(extending) and twice its rest value (retracting) on every move, so a constant ``Qhat``
cannot hold it: at a slow loop's pace it is a flow bias that changes sign with the
direction of travel. The regressor is that difference less the rest's
(:func:`hold_pressure_drop`), in thirds of the supply: it vanishes at rest, where ``Qhat``
alone acts, so the loop at the hold (its linearisation and margins) is the single-estimate
loop's, and ``Chat`` learns only from what the pressures do in a move. Its law is
``Qhat``'s gradient on that regressor at its own gain, ``Chat' = gC e phi``, projected and
sigma-modified as ``Qhat``; the gain rule sets ``gC`` (:func:`nhm_sym.rig_gains.leakage_weight`):
``gQ`` where the loop is too slow to reject a leakage bias, zero where it rejects it alone
(the rig preset), so there ``Chat`` stays at its initial value.

- reduced (``ours_rig_reduced``): ``y1`` through valve 1;
- complete (``ours_rig``): the mass position ``x`` and the squeeze ``sigma = y1 - y2``
  (set to the preload's, as :mod:`.full`), with the mass quasi-static behind its dampers
  too: ``x' = (k1 (y1 - x) + k2 (y2 - x) + d1 y1' + d2 y2') / (d1 + d2)``, solved from the
  plant's mass row with ``x'' = 0``.

The lags the loop is kept below are known, so the reference is led past them
(:func:`lead_reference`, the coefficients from :func:`nhm_sym.rig_gains.reference_lead`):
the error is taken against the reference as old as the measurement, and the velocity the
law asks is the reference's velocity led through the inverse of what lies between the
command and the output: the hold and the valve (``Tv``, ``Tv2``) and, for the complete
system, the mass behind its dampers (the ``x''`` the quasi-static mass leaves out,
``1 + s m/(d1 + d2)``). Within a valve mode the law is affine in that velocity, so leading
it leads the spool command by the same operator: the command is the valve's inverse of the
spool the reference asks.
"""

from __future__ import annotations

import dataclasses

import sympy as sp

from ...backstep import ChainSpec, Design, Step, derive
from ...errors import DesignError
from ...params import Parameters
from ...plant import P, nhm_plant, reduced_plant
from ...rig_gains import RigLimits, rig_gains
from ...robust import Robust, adaptation_law
from ...symbols import NOMINAL, SignedSqrt, U, Z, sym
from ..gains import Gain, gain_symbols
from .common import VALVE_MODES, bias, chambers, saturate
from .full import preload_force
from .pressure_guard import GUARD_GAINS, with_pressure_guard

__all__ = [
    "GAINS_FULL",
    "GAINS_REDUCED",
    "GF",
    "GR",
    "LEAKAGE_SCALE",
    "flow_bias",
    "full_rig_field",
    "hold_pressure_drop",
    "lead_reference",
    "led_velocity",
    "leakage_estimates",
    "leakage_shape",
    "mass_lag",
    "ours_rig_design",
    "ours_rig_reduced_design",
    "quasi_static_velocity",
    "reduced_rig_field",
    "with_leakage_estimate",
]

RIG = RigLimits()
"""The ``rig`` preset's limits (1 kHz, one sample of delay, 80 Hz valve of damping 0.7): the
defaults are the gain rule's values there; a run on another rig applies the rule to it."""


def _rule(mass: bool) -> dict[str, float]:
    return rig_gains(RIG, Parameters(), mass=mass)


def _lead() -> dict[str, Gain]:
    g = _rule(False)
    return {
        "Tm": Gain(g["Tm"], "s", "gain rule: the measurement's age, delay / rate"),
        "Tv": Gain(g["Tv"], "s", "gain rule: lead past the valve and the hold, first order"),
        "Tv2": Gain(g["Tv2"], "s^2", "gain rule: lead past the valve and the hold, second order"),
    }


def _common(prefix: str, mass: bool) -> dict[str, Gain]:
    g = _rule(mass)
    return {
        f"L{prefix}": Gain(g["L"], "1/s", "gain rule (nhm_sym.rig_gains) at the rig preset"),
        f"gQ{prefix}": Gain(g["g"], "1/s^2", "gain rule: L^2/4, loop and estimate at L/2"),
        f"gC{prefix}": Gain(
            g["gC"], "1/s^2", "gain rule: w(L) L^2/4, zero where the loop rejects the leakage"
        ),
        f"sQ{prefix}": Gain(0.01, "1/s", "forgets in 100 s; leaves sQ Qmax/g < 0.3 um of error"),
        f"Qmax{prefix}": Gain(0.05, "m/s", "bound of Qhat: +-50 % leakage at 80 bar is 0.028 m/s"),
        f"Qlay{prefix}": Gain(0.005, "m/s", "projection layer of Qhat: 10 % of the bound"),
    }


DP_REG = Gain(1e5, "Pa", "pressure roots' slopes bounded below 1 bar: 5x the rig's pressure noise")


GAINS_REDUCED: dict[str, Gain] = (
    _common("1", mass=False) | {"dp_reg": DP_REG} | _lead() | GUARD_GAINS
)
"""Constants of ``ours_rig_reduced``, each with its reason (docs/rig-designs.md)."""

GAINS_FULL: dict[str, Gain] = _common("M", mass=True) | _common("S", mass=True) | {
    "dp_reg": DP_REG,
    "Fpre": Gain(preload_force(Parameters()), "N",
                 "internal preload, as the full design's: squeeze set point 94 mm"),
} | _lead()  # fmt: skip
"""Constants of ``ours_rig``: motion (``M``) and squeeze (``S``) loops, the preload."""

GR = gain_symbols(GAINS_REDUCED)
GF = gain_symbols(GAINS_FULL)


def quasi_static_velocity(pressure_rate: sp.Expr, velocity: sp.Symbol) -> sp.Expr:
    """The velocity at which ``pressure_rate`` (a plant row, affine in it) vanishes."""
    b = sp.diff(pressure_rate, velocity)
    if b == 0 or velocity in b.free_symbols:
        raise DesignError(f"the pressure row is not affine in {velocity}")
    return sp.simplify(-(pressure_rate - b * velocity) / b)


def _nominal(e: sp.Expr, G: dict[str, sp.Symbol]) -> sp.Expr:
    """Nominal leakage, and every root of a pressure with its slope bounded at zero.

    ``ssqrt(dp)`` of the bypass has an unbounded slope at ``dp = 0``, where a creeping
    cylinder's bypass holds its chambers: the law would pass the pressure sensors' noise
    (and the oil column's ripple) to the spool with an unbounded gain; it becomes
    ``dp (dp^2 + dp_reg^2)^(-1/4)``. The valve's ``sqrt(ps - p)`` and ``sqrt(p)`` vanish
    at the closed ends of the pressure domain, where the valve's inverse would divide by
    zero; they become ``(d^2 + dp_reg^2)^(1/4)``. Each is its root to 1 % for
    ``|d| > 7 dp_reg`` and smooth through zero; the flow the change leaves out near zero is
    a bias ``Qhat`` takes up.
    """
    e = e.xreplace({P["c1"]: NOMINAL["c01"], P["c2"]: NOMINAL["c02"]})
    reg = G["dp_reg"]
    pressures = set(Z[6:])
    e = e.replace(SignedSqrt, lambda d: d * (d**2 + reg**2) ** sp.Rational(-1, 4))
    return e.replace(
        lambda a: a.is_Pow and a.exp == sp.S.Half and bool(a.base.free_symbols & pressures),
        lambda a: (a.base**2 + reg**2) ** sp.Rational(1, 4),
    )


def _rows(
    plant_rhs: tuple[sp.Expr, ...], states: tuple[sp.Symbol, ...]
) -> dict[sp.Symbol, sp.Expr]:
    return dict(zip(states, plant_rhs, strict=True))


def reduced_rig_field() -> dict[sp.Symbol, sp.Expr]:
    """``{y1: y1'}`` of the quasi-static chamber 1, nominal leakage, both valve modes."""
    plant = reduced_plant()
    rows = _rows(plant.rhs, plant.states)
    _, _, y1, v1, _, _, _, _, p1, _ = Z
    return {y1: _nominal(quasi_static_velocity(rows[p1], v1), GR)}


def full_rig_field() -> dict[sp.Symbol, sp.Expr]:
    """``{x: x', sigma: sigma'}``: quasi-static piston chambers and the mass behind its dampers."""
    plant = nhm_plant()
    rows = _rows(plant.rhs, plant.states)
    x, v, y1, v1, y2, v2, _, _, p1, p2 = Z
    piston = {v1: _nominal(quasi_static_velocity(rows[p1], v1), GF),
              v2: _nominal(quasi_static_velocity(rows[p2], v2), GF)}  # fmt: skip
    mass = quasi_static_velocity(rows[v], v).xreplace(piston)
    return {x: mass, sym("sigma"): piston[v1] - piston[v2]}


def led_velocity(ref: tuple[sp.Symbol, ...], G: dict[str, sp.Symbol],
                 lag: sp.Expr = sp.S.Zero) -> sp.Expr:  # fmt: skip
    """m/s: the velocity the law asks, ``P(d/dt) r1`` with ``P(s) = (1 + Tv s + Tv2 s^2)
    (1 + lag s)`` truncated at the last derivative in ``ref`` (:func:`lead_reference`)."""
    s = sp.Symbol("s")
    poly = sp.Poly(sp.expand((1 + G["Tv"] * s + G["Tv2"] * s**2) * (1 + lag * s)), s)
    return sum((poly.coeff_monomial(s**k) * ref[1 + k] for k in range(len(ref) - 1)), sp.S.Zero)


def lead_reference(d: Design, ref: tuple[sp.Symbol, ...], G: dict[str, sp.Symbol],
                   lag: sp.Expr = sp.S.Zero) -> Design:  # fmt: skip
    """``d`` with the reference shifted to where the rig's signals are (see the module).

    In everything: ``r0 -> r(t - Tm)``, the reference as old as the measurement, by its
    Taylor series through the last derivative in ``ref``. In the law alone, the velocity
    it asks: ``r1 -> P(d/dt) r1`` with ``P(s) = (1 + Tv s + Tv2 s^2)(1 + lag s)`` (``lag``
    the output's own first-order lag behind the pistons, s), truncated at the last
    derivative in ``ref``. With ``Tm = Tv = Tv2 = lag = 0`` it is ``d``.
    """
    n = len(ref) - 1
    age = G["Tm"]
    old = sum((-age) ** k / sp.factorial(k) * ref[k] for k in range(n + 1))
    law = tuple(u.xreplace({ref[0]: old, ref[1]: led_velocity(ref, G, lag)}) for u in d.law)
    shifted = d.substitute({ref[0]: old})
    return dataclasses.replace(shifted, law=law)


def flow_bias(name: str, suffix: str, G: dict[str, sp.Symbol]) -> Robust:
    """Chain ``suffix``'s flow-bias estimate ``name`` (m/s): ``Qhat' = gQ e``, projected on
    ``Qmax``, ``Qlay`` and sigma-modified by ``sQ`` (the gains of ``G`` with the suffix)."""
    # the gradient law is w e phi / q with w = 1, phi = 1: q = 1/gQ makes it Qhat' = gQ e
    return bias(name, 1 / G[f"gQ{suffix}"], sp.S.One, G[f"Qmax{suffix}"], G[f"Qlay{suffix}"],
                G[f"sQ{suffix}"])  # fmt: skip


def hold_pressure_drop(i: int, force: sp.Expr = sp.S.Zero) -> sp.Expr:
    """Pa: ``p_rod - p_pis`` of cylinder ``i`` at rest, its piston pushing ``force`` (N).

    At rest the valve feeds only what crosses the piston (bypass and leakage, from the rod
    side to the piston side, out to tank), the same flow through both metering edges:
    ``p_pis = ps - p_rod``; with ``A (p_pis - phi p_rod) = force``,
    ``p_rod - p_pis = (ps (1 - phi) - 2 force/A)/(1 + phi)``.
    """
    A, phi = P[f"A{i}"], P[f"phi{i}"]
    return (P["ps"] * (1 - phi) - 2 * force / A) / (1 + phi)


LEAKAGE_SCALE = sp.Rational(1, 3)
"""Of the supply pressure: the unit of the leakage estimates' regressor, the rest's pressure
difference at Table II's area ratio (``ps (1 - phi)/(1 + phi)`` at ``phi = 1/2``). A
multiple of ``ps`` (positive by the law's parameter checks), not the rest's own difference,
which vanishes for ``phi = 1`` and a preload's ``2 F/A = ps (1 - phi)``."""


def leakage_shape(i: int, force: sp.Expr = sp.S.Zero) -> sp.Expr:
    """1: how a leakage deviation moves piston ``i`` beyond what it does at rest:
    ``(p_rod - p_pis - dp_hold)/(ps/3)`` (:func:`hold_pressure_drop`, :data:`LEAKAGE_SCALE`),
    signed as the piston moves (cylinder 2 is mounted the other way)."""
    p_rod, p_pis = chambers(i)
    s = 1 if i == 1 else -1
    return s * (p_rod - p_pis - hold_pressure_drop(i, force)) / (LEAKAGE_SCALE * P["ps"])


def leakage_estimates(design: str) -> tuple[Robust, ...]:
    """The leakage estimates of a rig design (``"ours_rig_reduced"``: ``Chat1`` on piston 1;
    ``"ours_rig"``: ``ChatM`` on the pistons' shapes as the mass reads them,
    ``(d1 phi1 + d2 phi2)/(d1 + d2)``, and ``ChatS`` as the squeeze does, ``phi1 - phi2``, at
    the preload's rest); none for another design."""
    if design == "ours_rig_reduced":
        return (_leakage("Chat1", "1", GR, leakage_shape(1)),)
    if design == "ours_rig":
        shape1, shape2 = leakage_shape(1, GF["Fpre"]), leakage_shape(2, GF["Fpre"])
        d1, d2 = P["d1"], P["d2"]
        return (_leakage("ChatM", "M", GF, (d1 * shape1 + d2 * shape2) / (d1 + d2)),
                _leakage("ChatS", "S", GF, shape1 - shape2))  # fmt: skip
    return ()


def _leakage(name: str, suffix: str, G: dict[str, sp.Symbol], phi: sp.Expr) -> Robust:
    # the bias's gradient law on the leakage's shape, at its own gain: Chat' = gC e phi
    return bias(name, 1 / G[f"gC{suffix}"], phi, G[f"Qmax{suffix}"], G[f"Qlay{suffix}"],
                G[f"sQ{suffix}"])  # fmt: skip


def with_leakage_estimate(d: Design, qhat: sp.Symbol, leak: Robust) -> Design:
    """``d`` with a second flow estimate beside ``qhat`` (see the module): where ``qhat`` enters
    the law, ``qhat + Chat phi``; ``Chat``'s law the gradient ``e phi`` of ``qhat``'s chain."""
    k = next(i for i, c in enumerate(d.chains) if qhat in c.adaptation)
    chain = d.chains[k]
    step = next(i for i, s in enumerate(chain.spec.steps)
                if s.robust is not None and s.robust.estimate == qhat)  # fmt: skip
    e = chain.errors[step]
    term = {qhat: qhat + leak.estimate * leak.regressor}
    adaptation = dict(chain.adaptation) | {
        leak.estimate: adaptation_law(leak, e, sp.S.One, "smooth")
    }
    lyapunov = chain.lyapunov + leak.adaptation_gain * (leak.estimate - leak.bound) ** 2 / 2
    new = dataclasses.replace(chain, adaptation=adaptation, lyapunov=lyapunov,
                              last_target=chain.last_target.xreplace(term))  # fmt: skip
    chains = d.chains[:k] + (new,) + d.chains[k + 1 :]
    law = tuple(u.xreplace(term) for u in d.law)
    return dataclasses.replace(d, chains=chains, law=law)


def ours_rig_reduced_design(saturated: bool = True, guarded: bool = True) -> Design:
    """``nhm_rig_reduced_ctrl``: one step ``y1 -> u1``, error ``e1`` (m), estimates ``Qhat1``
    and ``Chat1`` (m/s).

    Closed loop on the design model: ``e1' = -L1 e1 - Qhat1 - Chat1 phi1 + Q1`` with
    ``Qhat1' = gQ1 e1``, ``Chat1' = gC1 e1 phi1`` (projected, sigma-modified), ``Q1`` the flow
    error as a velocity, ``phi1`` :func:`leakage_shape`. The spool command carries the
    pressure guard (:mod:`.pressure_guard`): the rod side's mode before both chambers empty
    (``guarded=False``: the law without it, whose error system the lines above are).
    """
    _, _, y1, *_ = Z
    chain = ChainSpec(
        name="u1",
        steps=(Step(y1, GR["L1"], "e1", "y1d", robust=flow_bias("Qhat1", "1", GR)),),
        field=reduced_rig_field(),
        # the reference filter of the other designs, (a/(s+a))^4: the step needs only r, r'
        reference=tuple(sym(f"r{i}") for i in range(4)),
    )
    d = derive("ours_rig_reduced", [chain], (U[0],), modes=VALVE_MODES[:1])
    (leak,) = leakage_estimates("ours_rig_reduced")
    d = with_leakage_estimate(d, sym("Qhat1"), leak)
    d = lead_reference(d, chain.reference, GR)
    if guarded:
        d = with_pressure_guard(d, led_velocity(chain.reference, GR))
    return saturate(d, P["xv_max"]) if saturated else d


def squeeze_setpoint() -> sp.Expr:
    """``sigma_r = Fpre (1/k1 + 1/k2)``, m."""
    return GF["Fpre"] * (1 / P["k1"] + 1 / P["k2"])


def ours_rig_design(saturated: bool = True) -> Design:
    """``nhm_rig_ctrl``: motion ``x -> (u1, u2)`` and squeeze ``sigma -> (u1, u2)``, one step each.

    Errors ``e1`` (m, the mass) and ``e5`` (m, the squeeze, named as in :mod:`.full`),
    estimates ``QhatM``, ``QhatS`` (m/s) and the leakage estimates ``ChatM``, ``ChatS`` on the
    pistons' leakage shapes as each output reads them (the mass ``(d1 phi1 + d2 phi2)/(d1 +
    d2)``, the squeeze ``phi1 - phi2``), at the preload's rest. ``B`` mixes the two valves'
    flows: the motion row reads ``d_i/(d1 + d2)`` of each piston's velocity, the squeeze row
    their difference.
    """
    x, *_ = Z
    sigma = sym("sigma")
    field = full_rig_field()
    ref = tuple(sym(f"r{i}") for i in range(5))
    sq_ref = tuple(sym(f"sr{i}") for i in range(2))
    motion = ChainSpec(
        name="motion",
        steps=(Step(x, GF["LM"], "e1", "xd", robust=flow_bias("QhatM", "M", GF)),),
        field=field, reference=ref,
    )  # fmt: skip
    squeeze = ChainSpec(
        name="squeeze",
        steps=(Step(sigma, GF["LS"], "e5", "sigmad", robust=flow_bias("QhatS", "S", GF)),),
        field=field, reference=sq_ref,
    )  # fmt: skip
    d = derive("ours_rig", [motion, squeeze], U, modes=VALVE_MODES)
    _, _, y1, _, y2, *_ = Z
    rep: dict[sp.Basic, sp.Basic] = {sigma: y1 - y2, sq_ref[0]: squeeze_setpoint(),
                                     sq_ref[1]: sp.S.Zero}  # fmt: skip
    d = d.substitute(rep)
    leak_mass, leak_squeeze = leakage_estimates("ours_rig")
    d = with_leakage_estimate(d, sym("QhatM"), leak_mass)
    d = with_leakage_estimate(d, sym("QhatS"), leak_squeeze)
    d = lead_reference(d, ref, GF, mass_lag())
    return saturate(d, P["xv_max"]) if saturated else d


def mass_lag() -> sp.Expr:
    """s, ``m/(d1 + d2)``: the mass behind its dampers, the lag the quasi-static mass drops."""
    return P["m"] / (P["d1"] + P["d2"])

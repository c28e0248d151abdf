"""The reduced rig design's pressure guard: the rod side's mode before both chambers empty.

One critically-centred spool cannot keep both chambers of a single-rod cylinder pressurised
while the piston creeps forward between ``|q_x|/A`` and ``|q_x|/(phi A)`` (``q_x`` the bypass
and leakage flow from the rod side into the piston side): in the piston side's mode the rod
side drains faster than it shrinks. At the end of a move the reference's tail crosses that
band; the valve's inverse (the law) stays in the piston side's mode while the band sinks with
the pressures, and both chambers collapse together until the law's own solution turns to the
rod side's mode, where they jump back to their rest levels and kick the piston forward.

The guard turns to the rod side's mode early instead: while the law asks the piston side's
mode (``u > 0``), the velocity it asks creeps (``|r_led| < v_guard``) and a chamber has sunk below
``p_guard``, the command is the rod side's opening ``-u_guard`` (blended over the last 5 % of
either threshold, :data:`GUARD_BLEND`, and over the first quarter of ``u_guard`` of the
law's own command, :data:`GUARD_RAMP`, so that the command stays continuous). The rod side
then fills, its pressure raises the cross flow ``q_x`` that carries the piston forward, and
once ``q_x`` exceeds what the asked velocity needs the law's own solution is the rod side's
mode and the guard lets go. It needs no state of its own: on a step's tail the asked velocity
only slows, so its velocity condition holds from where it first does, and the law's own sign
ends it.

The creep is read on the velocity the law asks (``r_led``, the reference's velocity led
through the hold and the valve, :func:`~nhm_sym.designs.ours.rig.led_velocity`), not on the
reference's own: the guard's opening reaches the chambers a valve's lag after the command,
so it must start when the velocity the valve will then be delivering creeps. At a sine's
reversal at a low sample rate the reference's own velocity crosses the creep band within a
few samples, too late for the opening to arrive before the chambers sink.

The guard acts only in the piston side's mode, below ``p_guard`` and in the creep: at the hold
(the rod side's mode, both chambers at their rest levels) and in every move it leaves the law
as it is, so the linearisation at the hold and the margins are the unguarded law's.
"""

from __future__ import annotations

import dataclasses

import sympy as sp

from ...backstep import Design
from ...rig_gains import RigLimits, guard_speed
from ..gains import Gain, gain_symbols
from .common import chambers

__all__ = ["GUARD_BLEND", "GUARD_GAINS", "GUARD_RAMP", "guard_ceiling", "with_pressure_guard"]

GUARD_GAINS: dict[str, Gain] = {
    "p_guard": Gain(5e5, "Pa", "pressure guard: a chamber below 5 bar in the creep (rest 26/53)"),
    "v_guard": Gain(
        guard_speed(RigLimits()), "m/s", "gain rule: the guard's creep, sooner on slower rigs"
    ),
    "u_guard": Gain(45e-6, "m", "pressure guard: rod-side opening, a quarter of the rest's spool"),
}
"""Constants of the pressure guard (docs/valve_range.md#the-reduced-designs-pressure-guard),
each with its reason; chosen on the valve range's steps and the rig preset. ``v_guard`` is the
gain rule's (:func:`nhm_sym.rig_gains.guard_speed`) at the rig preset, and every run on
another rig takes the rule's value there."""

GUARD_BLEND = sp.Rational(1, 20)
"""Of the thresholds: the guard's ceiling on the command rises from ``-u_guard`` to
``+u_guard`` while the nearer of the two conditions (the chamber's pressure, the creep's
speed) crosses its last and first 5 %, so that a pressure at ``p_guard`` does not switch a
whole opening of the spool on one sample's noise, and the continuous loop's integrator
meets no jump in the conditions' own variables."""

GUARD_RAMP = sp.Rational(1, 4)
"""Of ``u_guard``: the command to the piston side over which the guard's share rises from
none (a command to the rod side, the law's own) to all of it. A step there (the guard taking
a command of ``0+`` to ``-u_guard`` at once) made the continuous loop on the Coulomb plant
slide along ``u = 0``, switching at every integrator step, until the run stalled; the ramp
keeps the command continuous in the law's own."""

_G = gain_symbols(GUARD_GAINS)


def guard_ceiling(p_pis: sp.Expr, p_rod: sp.Expr, asked_velocity: sp.Expr) -> sp.Expr:
    """m: the most the guard lets the command open to the piston side, ``-u_guard`` where a
    chamber is below ``p_guard`` in the creep, growing without bound with the nearer
    condition's margin (each in its own threshold's unit) past :data:`GUARD_BLEND`."""
    margin = sp.Max((sp.Min(p_pis, p_rod) - _G["p_guard"]) / _G["p_guard"],
                    (sp.Abs(asked_velocity) - _G["v_guard"]) / _G["v_guard"])  # fmt: skip
    return sp.Max(_G["u_guard"] / GUARD_BLEND * margin, -_G["u_guard"])


def with_pressure_guard(d: Design, asked_velocity: sp.Expr) -> Design:
    """``d`` (one input, valve 1, the reduced plant) with the guard of the module on its
    spool, its creep read on ``asked_velocity`` (m/s, the velocity the law asks): a command
    to the piston side (``u > 0``) is held below :func:`guard_ceiling` (so ``-u_guard``
    where the guard is on), a command to the rod side is the law's own:
    ``u - s max(0, u - ceiling)``, ``s = min(max(u/(GUARD_RAMP u_guard), 0), 1)`` the
    guard's share (:data:`GUARD_RAMP`)."""
    (u,) = d.law
    p_rod, p_pis = chambers(1)
    ceiling = guard_ceiling(p_pis, p_rod, asked_velocity)
    share = sp.Min(sp.Max(u / (GUARD_RAMP * _G["u_guard"]), 0), 1)
    guarded = u - share * sp.Max(0, u - ceiling)
    return dataclasses.replace(d, law=(guarded,))

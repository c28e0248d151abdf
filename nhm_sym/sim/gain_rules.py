"""The gains a run uses: the rig gain rule applied to the scenario, under the caller's own.

A design whose manifest entry names a ``gain_rule`` (our rig designs) has emitted defaults
for the ``rig`` preset only; a run on any other scenario (another sample rate, delay or
valve, or the ideal loop) takes the gains :func:`nhm_sym.rig_gains.rig_gains` gives for
that scenario, so that changing the rig changes the gains with it. Gains the caller
passes win.
"""

from __future__ import annotations

from collections.abc import Mapping

from ..manifest import DesignInfo
from ..params import Parameters
from ..rig_gains import RigLimits, rig_gains
from .scenario import Scenario

__all__ = ["limited_gains", "rig_limits", "ruled_gains"]


def rig_limits(scenario: Scenario, params: Parameters) -> RigLimits:
    """What limits a loop in ``scenario``: its sample rate, delay and valve (if any)."""
    valve = scenario.valve
    return RigLimits(
        sample_rate=scenario.control_rate,
        delay=scenario.delay_samples,
        valve_bandwidth=(scenario.valve_bandwidth or params.f_v) if valve else None,
        valve_damping=(scenario.valve_damping or params.zeta_v) if valve else params.zeta_v,
    )


def ruled_gains(info: DesignInfo, scenario: Scenario, params: Parameters,
                gains: Mapping[str, float] | None) -> Mapping[str, float] | None:  # fmt: skip
    """``gains`` over the rule's for ``scenario`` (``gains`` alone for a design without a rule)."""
    return limited_gains(info, rig_limits(scenario, params), params, gains)


def limited_gains(info: DesignInfo, limits: RigLimits, params: Parameters,
                  gains: Mapping[str, float] | None) -> Mapping[str, float] | None:  # fmt: skip
    """``gains`` over the rule's for a rig of ``limits`` (``gains`` alone without a rule)."""
    if not info.gain_rule:
        return gains
    mass = info.gain_rule.get("mass") == "yes"
    rule = rig_gains(limits, params, mass=mass)
    out = {k: rule[v] for k, v in info.gain_rule.items() if k != "mass"}
    return out | dict(gains or {})

"""A valve plant's spool hard stops as the sampled loop applies them: the projection.

The plant's right-hand side clamps a spool's rates at its stop (:class:`nhm_sym.plant.ValveStop`);
that holds it there only to the integrator's local error, so after an interval (CVODES) or
each step (ROS2) the sampled loop projects: a spool onto its closed stroke, one on its stop
moving outward stopped (an inelastic impact, no rebound). One rule, in numpy and in CasADi.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import casadi as ca
import numpy as np

__all__ = ["STOP_REACHED_REL", "project_spools", "project_spools_sx", "reached", "spool_indices"]

STOP_REACHED_REL = 1e-9
"""A spool within this fraction of the stroke of its stop has reached it: the rhs clamp
holds it there to the integrator's local error (atol 1 nm against 1 mm is 1e-6), so the
predicate must not wait for the exact value."""


def spool_indices(elements: Sequence[str], roles: Sequence[str]) -> list[tuple[int, int]]:
    """``(spool, its rate)`` state indices of a valve plant (none for a plant without)."""
    names = list(elements)
    return [(i, names.index("d" + names[i])) for i, r in enumerate(roles) if r == "spool"]


def reached(x: np.ndarray, spools: Sequence[tuple[int, int]], limit: float) -> bool:
    """Whether some spool of ``x`` is at its stop."""
    return any(abs(x[i]) >= limit * (1 - STOP_REACHED_REL) for i, _ in spools)


def project_spools(x: np.ndarray, spools: Sequence[tuple[int, int]], limit: float) -> np.ndarray:
    """Spools onto the closed stroke ``[-limit, limit]``; one on its stop moving outward stops."""
    x = x.copy()
    for i, j in spools:
        if abs(x[i]) >= limit * (1 - STOP_REACHED_REL):
            side = math.copysign(1.0, x[i])
            x[i] = side * limit
            if x[j] * side > 0:
                x[j] = 0.0
    return x


def project_spools_sx(x: ca.SX, spools: Sequence[tuple[int, int]], limit: ca.SX) -> ca.SX:
    """:func:`project_spools` as CasADi expressions (the same comparisons and values)."""
    out = [x[k] for k in range(x.numel())]
    for i, j in spools:
        side = ca.sign(x[i])
        hit = ca.fabs(x[i]) >= limit * (1 - STOP_REACHED_REL)
        out[i] = ca.if_else(hit, side * limit, x[i])
        out[j] = ca.if_else(ca.logic_and(hit, x[j] * side > 0), 0, x[j])
    return ca.vertcat(*out)

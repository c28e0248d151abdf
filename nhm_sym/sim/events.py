"""When a run stops (pistons at their end stops, pressures at 0 or supply, non-finite
values) and the absolute tolerance of every integrated state."""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from ..errors import DomainError, ParameterError
from ..params import Parameters

__all__ = [
    "crossing",
    "ATOL_BY_UNIT",
    "BRISTLE_ATOL",
    "DEFAULT_RTOL",
    "END_STOP_CLEARANCE",
    "ESTIMATE_ATOL_FLOOR",
    "PRESSURE_MARGIN",
    "Event",
    "absolute_tolerances",
    "check_inside",
    "stop_events",
]

DEFAULT_RTOL = 1e-6
"""Relative tolerance: pressures of ~50 bar to 5 Pa, far below the 10 Pa absolute floor's
effect on the force (A1 * 10 Pa = 0.015 N against 50 N of friction)."""

ATOL_BY_UNIT: dict[str, float] = {"m": 1e-9, "m/s": 1e-8, "Pa": 10.0}
"""Absolute tolerances per state unit (coarser ones let the pressures drift): 1 nm is
1e-7 of the 10 mm step, 10 nm/s is 1e-7 of its peak speed, 10 Pa is 1e-6 of supply."""

BRISTLE_ATOL = 1e-10
"""LuGre bristle deflection, m: the Coulomb level is C1/sigma0 = 0.5 mm; 1e-10 m resolves
the bristle force sigma0*s to 1e-5 N, well under the 50 N friction."""

ESTIMATE_ATOL_FLOOR = 1.0
"""Adaptive estimates get ``atol = rtol * max(|Dhat0|, 1)`` in their own unit (m/s^2,
Pa/s, ...): their scale is not known up front, so the relative tolerance governs."""

END_STOP_CLEARANCE = 1e-3
"""m. A piston within 1 mm of its end stop stops the run: the chamber there is 1 % of its
mid-stroke volume, the pressure dynamics stiffen as 1/V, and the model has no end-stop
contact force, so what it predicts beyond is not the machine."""

PRESSURE_MARGIN = 1e3
"""Pa (0.01 bar). A pressure within this of 0 or of supply stops the run: outside
``[0, ps]`` the valve flows take square roots of negative numbers, so the solvers cannot
step across the bound, they can only approach it; the margin lets the event fire."""


@dataclass(frozen=True)
class Event:
    """A terminal event: ``g(y) > 0`` inside, ``<= 0`` stops; ``describe`` words the cause.

    ``failure``: the stop is a failure of the run (a non-finite value), not a physical
    limit the model reached (an end stop, a pressure bound).
    """

    g: Callable[[np.ndarray], float]
    describe: Callable[[np.ndarray], str]
    failure: bool = False


def stop_events(
    names: Sequence[str],
    roles: Sequence[str],
    limits: Mapping[str, str],
    params: Parameters,
    all_names: Sequence[str],
) -> list[Event]:
    """End stops of the pistons, pressures near 0 or supply, non-finite values (last).

    ``names``, ``roles``: the plant's states and their roles (the manifest's);
    ``limits``: piston -> its half-stroke parameter; ``all_names``: every integrated state.
    """
    out: list[Event] = []
    ps = params.ps
    for i, (n, role) in enumerate(zip(names, roles, strict=True)):
        if role == "piston":
            limit = params.value(limits[n]) - END_STOP_CLEARANCE

            def g_end(y: np.ndarray, i: int = i, limit: float = limit) -> float:
                return float(limit - abs(y[i]))

            def d_end(y: np.ndarray, i: int = i, n: str = n, limit: float = limit) -> str:
                side = "+" if y[i] > 0 else "-"
                return (
                    f"piston {n} at its end stop ({n} = {y[i] * 1e3:.2f} mm, "
                    f"{side}{limit * 1e3:.0f} mm is {END_STOP_CLEARANCE * 1e3:g} mm from the stop)"
                )

            out.append(Event(g_end, d_end))
        elif role == "pressure":

            def g_low(y: np.ndarray, i: int = i) -> float:
                return float(y[i] - PRESSURE_MARGIN)

            def d_low(y: np.ndarray, i: int = i, n: str = n) -> str:
                return f"pressure {n} below zero ({n} = {y[i] / 1e5:.4f} bar)"

            def g_high(y: np.ndarray, i: int = i) -> float:
                return float(ps - PRESSURE_MARGIN - y[i])

            def d_high(y: np.ndarray, i: int = i, n: str = n) -> str:
                return f"pressure {n} above supply ({n} = {y[i] / 1e5:.4f} bar > {ps / 1e5:g} bar)"

            out += [Event(g_low, d_low), Event(g_high, d_high)]

    def g_finite(y: np.ndarray) -> float:
        return 1.0 if bool(np.all(np.isfinite(y))) else -1.0

    def d_finite(y: np.ndarray) -> str:
        bad = [n for n, v in zip(all_names, y, strict=True) if not math.isfinite(v)]
        return f"non-finite value in {', '.join(bad) or 'the state'}"

    out.append(Event(g_finite, d_finite, failure=True))
    return out


def check_inside(events: Sequence[Event], x0: np.ndarray) -> None:
    """The initial state must be strictly inside every event's region, or no event could fire."""
    for ev in events:
        if not ev.g(x0) > 0:
            raise DomainError(f"initial state outside the simulation domain: {ev.describe(x0)}")


def absolute_tolerances(
    names: Sequence[str], units: Sequence[str], roles: Sequence[str], x0: np.ndarray, rtol: float
) -> np.ndarray:
    """Per integrated state: by unit, the bristles their own, the estimates relative.

    ``roles``: the plant's states' roles; the states after them are estimates.
    """
    out = np.empty(len(names))
    n_plant = len(roles)
    for i, (n, un) in enumerate(zip(names, units, strict=True)):
        if i >= n_plant:
            out[i] = rtol * max(abs(x0[i]), ESTIMATE_ATOL_FLOOR)
        elif roles[i] == "bristle":
            out[i] = BRISTLE_ATOL
        elif un in ATOL_BY_UNIT:
            out[i] = ATOL_BY_UNIT[un]
        else:
            raise ParameterError(f"no absolute tolerance for state {n!r} [{un}]")
    return out


def crossing(
    events: Sequence[Event], t_a: float, x_a: np.ndarray, t_b: float, x_b: np.ndarray
) -> tuple[float, np.ndarray, str, bool] | None:
    """The first event whose ``g`` turns ``<= 0`` at ``x_b``, located by linear interpolation.

    The last element: whether the stop is a failure (a non-finite value)."""
    for ev in events:
        gb = ev.g(x_b)
        if gb > 0:
            continue
        if not math.isfinite(gb) or not np.all(np.isfinite(x_b)):
            return t_b, x_b, ev.describe(x_b), True
        ga = ev.g(x_a)
        w = ga / (ga - gb) if ga != gb else 1.0
        xe = x_a + w * (x_b - x_a)
        return t_a + w * (t_b - t_a), xe, ev.describe(xe), ev.failure
    return None

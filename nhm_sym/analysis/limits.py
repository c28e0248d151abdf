"""Stability limits of a design's sampled loop at the hold point, one setting varied at a time.

The lowest sample rate and the lowest valve bandwidth at which the linearised loop is
stable are found by bisection on a log scale (assuming, as the measurements do, one
crossing: faster is better); the longest delay by counting samples up. The other
settings stay those of the base :class:`~.loopmap.Sampling`.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass

from ..errors import DomainError
from ..params import Parameters
from .linear import hold_point, linearise
from .loopmap import Sampling, build

__all__ = ["LIMIT_REL_TOL", "Limit", "delay_limit", "is_stable", "rate_limit", "valve_limit"]

LIMIT_REL_TOL = 0.02
"""Bisection stops when the bracket's ends are within 2 %: finer than the spread of the
parameters the limit depends on (leakage, friction) would justify."""


@dataclass(frozen=True)
class Limit:
    """A stability limit: ``value`` (the last stable setting, None if none in range) and
    the bracket ``(stable, unstable)`` it was found in; ``note`` says what it means."""

    quantity: str
    unit: str
    value: float | None
    bracket: tuple[float | None, float | None]
    note: str


Gains = Mapping[str, float] | None


def is_stable(design: str, sampling: Sampling, gains: Gains = None,
              nominal: Parameters | None = None) -> bool:  # fmt: skip
    """Whether the linearised sampled loop of ``design`` at its hold point is stable;
    ``gains``, ``nominal``: the law's constants and parameters (default the emitted and
    Table II), for the plant too."""
    loop = build(design, sampling, nominal=nominal, gains=gains)
    return linearise(loop, hold_point(loop, nominal=nominal, gains=gains)).stable


def _lowest_stable(
    stable: Callable[[float], bool], lo: float, hi: float
) -> tuple[float | None, float | None]:
    """``(lowest stable, highest unstable)`` in ``[lo, hi]``, bracketed to ``LIMIT_REL_TOL``."""
    if not 0 < lo < hi:
        raise DomainError(f"search range ({lo!r}, {hi!r}) must satisfy 0 < lo < hi")
    if stable(lo):
        return lo, None
    if not stable(hi):
        return None, hi
    while hi / lo > 1 + LIMIT_REL_TOL:
        mid = math.sqrt(lo * hi)
        if stable(mid):
            hi = mid
        else:
            lo = mid
    return hi, lo


def rate_limit(design: str, base: Sampling, lo: float = 100.0, hi: float = 50000.0,
               gains: Gains = None, nominal: Parameters | None = None) -> Limit:  # fmt: skip
    """The lowest sample rate (Hz) in ``[lo, hi]`` at which the loop is stable (the law's
    ``gains`` and ``nominal`` kept, :func:`is_stable`)."""

    def stable(f: float) -> bool:
        return is_stable(design, dataclasses.replace(base, rate=f), gains, nominal)

    ok, bad = _lowest_stable(stable, lo, hi)
    return Limit("sample rate", "Hz", ok, (ok, bad), "lowest stable rate")


def valve_limit(design: str, base: Sampling, lo: float = 5.0, hi: float = 5000.0,
                gains: Gains = None, nominal: Parameters | None = None) -> Limit:  # fmt: skip
    """The lowest valve bandwidth (Hz) in ``[lo, hi]`` at which the loop is stable (the
    law's ``gains`` and ``nominal`` kept)."""

    def stable(fv: float) -> bool:
        return is_stable(design, dataclasses.replace(base, valve_bandwidth=fv), gains, nominal)

    ok, bad = _lowest_stable(stable, lo, hi)
    return Limit("valve bandwidth", "Hz", ok, (ok, bad), "lowest stable valve bandwidth")


def delay_limit(design: str, base: Sampling, most: int = 8, gains: Gains = None,
                nominal: Parameters | None = None) -> Limit:  # fmt: skip
    """The longest delay (samples, at most ``most``) with every shorter one stable (the
    law's ``gains`` and ``nominal`` kept)."""
    last: int | None = None
    for d in range(most + 1):
        if not is_stable(design, dataclasses.replace(base, delay=d), gains, nominal):
            return Limit("delay", "samples", last, (last, d), "longest stable delay")
        last = d
    return Limit("delay", "samples", last, (last, None), f"stable up to the {most} tried")

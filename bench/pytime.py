"""Per-call timing of a Python callable: calibrated blocks, repeated, median reported.

Like ``timeit``: the garbage collector is off inside a block, the block length is
calibrated once so that a block takes about ``block_seconds``, and the per-call
time of each block is kept so the report can give the median and the spread.
"""

from __future__ import annotations

import gc
import statistics
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

MAX_CALIBRATION_CALLS = 1 << 24
"""Upper bound on calls per block: a guard against a callable that takes no measurable time."""


@dataclass(frozen=True)
class PyResult:
    """ns per call of each block, and the calls per block."""

    blocks_ns: tuple[float, ...]
    iterations: int

    @property
    def median_ns(self) -> float:
        return float(statistics.median(self.blocks_ns))


def _block(fn: Callable[..., Any], args: tuple[Any, ...], n: int) -> float:
    enabled = gc.isenabled()
    gc.disable()
    try:
        t0 = time.perf_counter_ns()
        for _ in range(n):
            fn(*args)
        return float(time.perf_counter_ns() - t0)
    finally:
        if enabled:
            gc.enable()


def time_call(
    fn: Callable[..., Any], args: tuple[Any, ...], block_seconds: float, repeats: int
) -> PyResult:
    """Time ``fn(*args)``: ``repeats`` blocks of about ``block_seconds`` each."""
    fn(*args)  # first call outside the timing: caches, lazy imports
    n = 1
    t = _block(fn, args, n)
    while t < 0.25e9 * block_seconds and n < MAX_CALIBRATION_CALLS:
        n *= 2
        t = _block(fn, args, n)
    n = max(1, int(n * block_seconds * 1e9 / max(t, 1.0)))
    blocks = tuple(_block(fn, args, n) / n for _ in range(repeats))
    return PyResult(blocks, n)

"""A rig's log: one CSV layout, a column map for a user's own logger, and the gross-fault checks.

The layout (docs/your_rig.md#the-log): one header line, then one row per controller
sample. Columns, each name ending in its SI unit:

- ``time_s``: the sample's time, s, one sample period apart;
- ``uc1_m`` (``uc2_m``): the spool command the controller wrote at that sample, m, held
  until the next;
- ``x_m``, ``y1_m``, ``y2_m`` (the reduced plant: ``y1_m``): the position readings, m;
- ``p3_Pa``, ``p4_Pa``, ``p1_Pa``, ``p2_Pa`` (reduced: ``p3_Pa``, ``p1_Pa``): the chamber
  pressure readings, Pa;

the readings being those the controller computed that sample's command from. Other columns
are ignored. A column map (``{"p1_Pa": "P_A"}``) names the user's column for a layout
column. A log with a gross fault is refused with a :class:`LogError` that names it: a
missing or non-finite value, time not advancing by the rig's sample period (a dropped
stretch of samples), a reading outside its physical range (a column in another unit), a
sensor stuck at one value.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import ParameterError
from ..rig import Rig

__all__ = [
    "MIN_SAMPLES",
    "PERIOD_TOLERANCE",
    "STUCK_SAMPLES",
    "Log",
    "LogError",
    "check_log",
    "column_name",
    "read_log",
    "write_log",
]

MIN_SAMPLES = 100
"""Fewer rows than this are not a log to identify from."""

PERIOD_TOLERANCE = 0.01
"""The spacing of two rows may differ from the rig's sample period by this fraction (a
logger's time stamps are the controller's clock; a missed sample is a whole period)."""

STUCK_SAMPLES = 50
"""Identical readings in a row that mark a stuck sensor, on a channel whose noise dithers
its converter (noise at least half its step): a sensor holding still repeats a reading
with probability below 0.4 a sample, 50 in a row below 1e-20."""

PRESSURE_FLOOR = 0.01
"""A pressure column whose every reading lies below this fraction of the supply is not in Pa
(a column in bar reads 80, not 8e6)."""

RANGE_MARGIN = 0.1
"""Readings may leave their physical range by this fraction of it (noise, offsets)."""


class LogError(ParameterError):
    """A log that cannot be identified from; the message names the column, row and value."""


def column_name(name: str, unit: str) -> str:
    """The layout's column of a signal: its name and SI unit (``p1_Pa``, ``uc1_m``)."""
    return f"{name}_{unit}"


@dataclass(frozen=True)
class Log:
    """A checked log: ``t`` (s), ``commands`` (one column per spool, m), ``readings`` (one
    column per channel of ``channels``, SI); ``source`` names the file."""

    t: np.ndarray
    commands: np.ndarray
    readings: np.ndarray
    inputs: tuple[str, ...]
    channels: tuple[str, ...]
    source: str = "<log>"


def read_log(path: str | Path, inputs: Sequence[str], channels: Sequence[tuple[str, str]],
             column_map: Mapping[str, str] | None = None) -> tuple[np.ndarray, dict[str, np.ndarray]]:  # fmt: skip  # noqa: E501
    """Read the layout's columns of ``path``: ``time_s``, the commands, the readings.

    ``inputs``: command names (``uc1``); ``channels``: ``(name, unit)`` of each reading.
    Returns the time column and the columns by layout name. A missing column, a missing or
    non-number value is a :class:`LogError` naming it.
    """
    p = Path(path)
    mapping = dict(column_map or {})
    wanted = ["time_s", *(column_name(u, "m") for u in inputs),
              *(column_name(n, u) for n, u in channels)]  # fmt: skip
    unknown = sorted(set(mapping) - set(wanted))
    if unknown:
        raise LogError(f"column map names {unknown}, not columns of the layout {wanted}")
    try:
        with p.open(newline="") as fh:
            rows = list(csv.reader(fh))
    except OSError as err:
        raise LogError(f"{p}: cannot read the log: {err.strerror}") from None
    if not rows:
        raise LogError(f"{p}: empty log")
    header = [h.strip() for h in rows[0]]
    out: dict[str, np.ndarray] = {}
    for name in wanted:
        col = mapping.get(name, name)
        if col not in header:
            mapped = f" (mapped from {name!r})" if col != name else ""
            raise LogError(f"{p}: no column {col!r}{mapped}; the log has {header}")
        j = header.index(col)
        values = np.empty(len(rows) - 1)
        for i, row in enumerate(rows[1:]):
            try:
                values[i] = float(row[j])
            except (IndexError, ValueError):
                cell = row[j] if j < len(row) else ""
                raise LogError(f"{p}: row {i + 2}, column {col!r}: {cell!r} is not a number"
                               ) from None  # fmt: skip
        out[name] = values
    return out.pop("time_s"), out


def check_log(t: np.ndarray, columns: Mapping[str, np.ndarray], rig: Rig,
              inputs: Sequence[str], channels: Sequence[tuple[str, str, str]],
              source: str = "<log>") -> Log:  # fmt: skip
    """The gross-fault checks of the module docstring; a :class:`Log` if the log passes.

    ``channels``: ``(name, unit, role)`` of each reading, role ``position``, ``piston`` or
    ``pressure``.
    """
    t = np.asarray(t, dtype=float)
    if t.size < MIN_SAMPLES:
        raise LogError(f"{source}: {t.size} rows; identify needs at least {MIN_SAMPLES}")
    _check_finite(source, "time_s", t)
    period = 1.0 / rig.rate_Hz
    dt = np.diff(t)
    bad = np.flatnonzero(np.abs(dt - period) > PERIOD_TOLERANCE * period)
    if bad.size:
        k = int(bad[0])
        missing = round(dt[k] / period) - 1
        what = (f"{missing} samples missing" if missing >= 1
                else f"a step of {dt[k]:.6g} s")  # fmt: skip
        raise LogError(
            f"{source}: time_s advances by {dt[k]:.6g} s from row {k + 2} (t = {t[k]:.6g} s) to "
            f"row {k + 3}, not by the rig's sample period {period:.6g} s ({what}); "
            f"{bad.size} such step(s) in the log. Identify a stretch without a gap"
        )
    commands = np.column_stack([columns[column_name(u, "m")] for u in inputs])
    for j, u in enumerate(inputs):
        name = column_name(u, "m")
        _check_finite(source, name, commands[:, j])
        limit = rig.params.xv_max * (1 + RANGE_MARGIN)
        _check_range(source, name, commands[:, j], -limit, limit, "the spool stroke [valve] "
                     f"stroke_m = {rig.params.xv_max:g} m")  # fmt: skip
    readings = np.column_stack([columns[column_name(n, u)] for n, u, _ in channels])
    for j, (n, u, role) in enumerate(channels):
        name = column_name(n, u)
        y = readings[:, j]
        _check_finite(source, name, y)
        if role == "pressure":
            ps = rig.params.ps
            _check_range(source, name, y, -RANGE_MARGIN * ps, (1 + RANGE_MARGIN) * ps,
                         f"[0, ps] with ps = {ps:g} Pa")  # fmt: skip
            if np.max(np.abs(y)) < PRESSURE_FLOOR * ps:
                raise LogError(
                    f"{source}: column {name!r} reads at most {np.max(np.abs(y)):.6g}, below "
                    f"{PRESSURE_FLOOR:.0%} of the supply {ps:g} Pa: is it in bar, not Pa?"
                )
            noise, step = rig.pressure_noise_Pa, rig.pressure_resolution_Pa
        else:
            stroke = max(rig.params.y01, rig.params.y02)
            _check_range(source, name, y, -stroke * (1 + RANGE_MARGIN),
                         stroke * (1 + RANGE_MARGIN), f"the stroke +-{stroke:g} m")  # fmt: skip
            noise, step = rig.position_noise_m, rig.position_resolution_m
        if noise > 0 and noise >= 0.5 * step:
            _check_stuck(source, name, y, t)
    return Log(t, commands, readings, tuple(inputs), tuple(n for n, _, _ in channels), source)


def _check_finite(source: str, name: str, values: np.ndarray) -> None:
    bad = np.flatnonzero(~np.isfinite(values))
    if bad.size:
        raise LogError(f"{source}: row {int(bad[0]) + 2}, column {name!r} = {values[bad[0]]!r}: "
                       f"not a finite number ({bad.size} such rows)")  # fmt: skip


def _check_range(source: str, name: str, values: np.ndarray, lo: float, hi: float,
                 what: str) -> None:  # fmt: skip
    bad = np.flatnonzero((values < lo) | (values > hi))
    if bad.size:
        k = int(bad[0])
        raise LogError(
            f"{source}: row {k + 2}, column {name!r} = {values[k]!r} is outside {what} "
            f"({bad.size} rows): is the column in another unit than its name says?"
        )


def _check_stuck(source: str, name: str, values: np.ndarray, t: np.ndarray) -> None:
    same = np.concatenate([[False], values[1:] == values[:-1]])
    run = 0
    for i, s in enumerate(same):
        run = run + 1 if s else 0
        if run + 1 >= STUCK_SAMPLES:
            start = i - run
            raise LogError(
                f"{source}: column {name!r} holds {values[i]!r} for {STUCK_SAMPLES} rows from "
                f"row {start + 2} (t = {t[start]:.6g} s) although its noise moves every "
                "reading: a stuck sensor. Identify a stretch where it reads"
            )


def write_log(path: str | Path, t: np.ndarray, commands: np.ndarray, readings: np.ndarray,
              inputs: Sequence[str], channels: Sequence[tuple[str, str]]) -> None:  # fmt: skip
    """Write a log in the layout (``repr`` floats: it reads back exactly)."""
    header = ["time_s", *(column_name(u, "m") for u in inputs),
              *(column_name(n, u) for n, u in channels)]  # fmt: skip
    with Path(path).open("w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(header)
        for row in np.column_stack([t, commands, readings]):
            w.writerow([repr(float(v)) if math.isfinite(v) else "nan" for v in row])

"""A campaign's table on disk (Parquet if pyarrow is installed, else CSV), its worst cases
and the inputs that drive them (rank correlation)."""

from __future__ import annotations

import importlib.util
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from scipy.stats import spearmanr

from .campaign import Campaign
from .csv_table import cell, read_rows, write_rows

__all__ = [
    "DISPLAY",
    "WORST",
    "rank_correlations",
    "read_table",
    "worst_cases",
    "write_table",
]

WORST: dict[str, str] = {
    "final_error": "max",
    "settling": "max",
    "overshoot": "max",
    "peak_error": "max",
    "peak_pressure": "max",
    "min_pressure": "min",
    "max_spool": "max",
    "jitter_std": "max",
    "ripple": "max",
}
"""Which end of each metric is the worst (the step metrics, then the spool's and the
pressures' oscillation over the last second)."""

_TEXT = ("design", "stop_reason", "error")
_BOOL = ("completed", "meets_targets", "limit_cycle")


def write_table(c: Campaign, path: Path) -> Path:
    """The table at ``path`` with suffix ``.parquet`` (pyarrow installed) or ``.csv``."""
    path.parent.mkdir(parents=True, exist_ok=True)
    cols = c.columns
    if importlib.util.find_spec("pyarrow") is not None:
        import pyarrow as pa
        import pyarrow.parquet as pq

        out = path.with_suffix(".parquet")
        pq.write_table(pa.Table.from_pylist([{k: r[k] for k in cols} for r in c.rows]), out)
        return out
    return write_rows(path.with_suffix(".csv"), cols, ([cell(r[k]) for k in cols] for r in c.rows))


def read_table(path: Path) -> list[dict[str, Any]]:
    """The rows of a table written by :func:`write_table`."""
    if path.suffix == ".parquet":
        import pyarrow.parquet as pq

        return list(pq.read_table(path).to_pylist())
    rows = []
    for _, raw in read_rows(path):
        row: dict[str, Any] = {}
        for k, v in raw.items():
            if k in _TEXT:
                row[k] = v
            elif k in _BOOL:
                row[k] = v == "True"
            elif k in ("run", "seed"):
                row[k] = int(v)
            else:
                row[k] = float(v)
        rows.append(row)
    return rows


def worst_cases(rows: Sequence[Mapping[str, Any]]) -> dict[str, Mapping[str, Any]]:
    """Metric -> the row where it was worst (NaN rows, failed runs, left out)."""
    ok = [r for r in rows if not r["error"]]
    out = {}
    for m, end in WORST.items():
        vals = sorted((float(r[m]), int(r["run"]), r) for r in ok if not math.isnan(r[m]))
        if vals:
            out[m] = vals[-1 if end == "max" else 0][2]
    return out


def rank_correlations(
    rows: Sequence[Mapping[str, Any]], inputs: Sequence[str]
) -> dict[str, dict[str, float]]:
    """Metric -> input -> Spearman's rank correlation over the finite rows (nan if constant)."""
    out: dict[str, dict[str, float]] = {}
    for m in WORST:
        y = np.array([r[m] for r in rows], dtype=float)
        keep = np.isfinite(y)
        out[m] = {}
        for name in inputs:
            x = np.array([r[name] for r in rows], dtype=float)[keep]
            if keep.sum() < 3 or np.ptp(x) == 0 or np.ptp(y[keep]) == 0:
                out[m][name] = math.nan
            else:
                out[m][name] = float(spearmanr(x, y[keep]).statistic)
    return out


DISPLAY: dict[str, tuple[float, str]] = {
    "final_error": (1e6, "um"), "settling": (1.0, "s"), "overshoot": (100.0, "%"),
    "peak_error": (1e3, "mm"), "peak_pressure": (1e-5, "bar"), "min_pressure": (1e-5, "bar"),
    "max_spool": (1e3, "mm"), "jitter_std": (1e3, "mm"), "ripple": (1e-5, "bar"),
}  # fmt: skip
"""Metric -> (factor, unit) it is printed and plotted in."""

"""The experiments' CSV tables: a header and rows written one way, floats as ``repr``.

Every experiment that keeps its results on disk (the grids, the valve range, the campaign,
the rig table) writes them through :func:`write_rows` in the csv module's default dialect,
with :func:`cell` for a value that must read back exactly.
"""

from __future__ import annotations

import csv
from collections.abc import Iterable, Sequence
from pathlib import Path

__all__ = ["cell", "write_rows"]


def cell(value: object) -> object:
    """A float as its ``repr`` (read back exactly by ``float``); anything else as it is."""
    return repr(value) if isinstance(value, float) else value


def write_rows(path: Path, header: Sequence[str], rows: Iterable[Sequence[object]]) -> Path:
    """``header`` and then ``rows`` as a CSV at ``path`` (its folder made if missing)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(header)
        w.writerows(rows)
    return path

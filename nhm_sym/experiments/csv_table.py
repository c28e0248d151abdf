"""The experiments' CSV tables: a header and rows written one way, floats as ``repr``.

Every experiment that keeps its results on disk (the grids, the valve range, the campaign,
the rig table) writes them through :func:`write_rows` in the csv module's default dialect,
with :func:`cell` for a value that must read back exactly, and reads them back through
:func:`read_rows`.
"""

from __future__ import annotations

import csv
from collections.abc import Iterable, Sequence
from pathlib import Path

from ..errors import ParameterError

__all__ = ["cell", "read_rows", "write_rows"]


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


def read_rows(path: Path, header: Sequence[str] | None = None) -> list[tuple[int, dict[str, str]]]:
    """The rows of a table :func:`write_rows` wrote, each with its line number in the file
    (the header is line 1); with ``header``, a file whose columns are not those is refused,
    naming the file, its columns and the expected ones."""
    with path.open(newline="") as fh:
        reader = csv.DictReader(fh)
        if header is not None and tuple(reader.fieldnames or ()) != tuple(header):
            raise ParameterError(f"{path}: columns {reader.fieldnames}, expected {header}")
        return list(enumerate(reader, start=2))

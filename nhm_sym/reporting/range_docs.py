"""The tables the docs paste from a ``nhm-sym range`` run's files (``make range-docs``).

A ``range`` run writes its CSVs and ``range.json`` (:mod:`nhm_sym.reporting.valve_range`);
:func:`blocks` reads them back and makes each block of :data:`BLOCKS`, and
:func:`paste_docs` replaces each page's blocks between their marker lines
(:func:`block_begin`, :func:`block_end`), so the pages' tables follow from the committed
CSVs alone (tests/test_range_docs.py holds them to it).
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from .commands import UsageError

__all__ = [
    "BLOCKS",
    "block_begin",
    "block_end",
    "blocks",
    "blocks_of",
    "paste_docs",
    "pasted",
    "range_markdown",
]

BLOCKS: tuple[str, ...] = ("summary", "readme")
"""The tables the docs paste from a ``range`` run's files: ``summary`` (docs/valve_range.md:
every target's worst point, the margins) and ``readme`` (the README's rig section)."""


def block_begin(name: str) -> str:
    """The line before a pasted block (:func:`paste_docs` finds it)."""
    return f"<!-- range {name}: from the files of `make range` (make range-docs pastes it) -->"


def block_end(name: str) -> str:
    """The line after a pasted block."""
    return f"<!-- range {name} end -->"


def blocks_of(
    rows: Sequence[Any], margins: Sequence[Any], designs: Sequence[str], line: str
) -> dict[str, str]:
    """Each block of :data:`BLOCKS` for these runs and margins; the summary headed by the
    command line that made them."""
    from ..experiments import valve_range_table as vt

    # the README's is its table alone (the README is kept short); the page names the line
    return {
        "summary": f"Written by `{line}`.\n\n" + vt.summary_markdown(rows, margins, designs),
        "readme": vt.readme_markdown(rows, margins, designs),
    }


def range_markdown(parts: dict[str, str], rows: Sequence[Any]) -> str:
    """``range.md``: the blocks of :func:`blocks_of`, then one line per point."""
    from ..experiments import valve_range_table as vt

    return (
        f"{parts['summary']}\n## The README's table\n\n{parts['readme']}\n"
        f"## Every point\n\n{vt.points_markdown(rows)}"
    )


def blocks(out_dir: Path) -> dict[str, str]:
    """The blocks of the ``range`` run whose files are in ``out_dir``, from its CSVs alone."""
    from ..experiments import valve_range_runs as vr_runs

    meta = json.loads((out_dir / "range.json").read_text())
    rows = vr_runs.read_runs_csv(out_dir / "range.csv")
    path = out_dir / "range_margins.csv"
    margins = vr_runs.read_margins_csv(path) if meta["margin_points"] else []
    if meta["margin_points"] and len(margins) != meta["margin_points"]:
        raise UsageError(f"{path}: {len(margins)} points, range.json says {meta['margin_points']}")
    return blocks_of(rows, margins, meta["designs"], meta["command"])


def _span(text: str, name: str, where: str) -> tuple[int, int]:
    """Where the block ``name`` of a page's ``text`` starts and ends (its marker lines
    around it, each once, the end's at the start of a line after the begin's)."""
    begin, end = block_begin(name) + "\n", block_end(name)
    if text.count(begin) != 1 or text.count(end) != 1:
        raise UsageError(f"{where}: needs one {begin.strip()!r} and one {end!r} line")
    start, stop = text.index(begin) + len(begin), text.index(end)
    if stop < start or (stop > start and text[stop - 1] != "\n"):
        raise UsageError(f"{where}: the {end!r} line must follow its block, on a line of its own")
    return start, stop


def pasted(text: str, name: str, where: str) -> str:
    """The block ``name`` of a page's ``text`` (between its marker lines)."""
    start, stop = _span(text, name, where)
    return text[start:stop]


def paste_docs(out_dir: Path, pages: Sequence[Path]) -> list[Path]:
    """Replace each page's blocks (those it has markers for) with :func:`blocks` of
    ``out_dir``; a page with none is an error (nothing is written then)."""
    fresh = blocks(out_dir)
    new = {}
    for page in pages:
        text = page.read_text()
        names = [n for n in BLOCKS if block_begin(n) in text]
        if not names:
            raise UsageError(f"{page}: no range block ({', '.join(BLOCKS)})")
        for n in names:
            start, stop = _span(text, n, str(page))
            text = text[:start] + fresh[n] + text[stop:]
        new[page] = text
    for page, text in new.items():
        page.write_text(text)
    return list(new)

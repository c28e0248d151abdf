"""The rig table of ``docs/rig.md`` is what ``nhm-sym rig-table`` computes (a few cheap rows).

The continuous rows (ideal, the valves) are rerun here and compared with the page's
cells and the committed ``figures/rig_table.csv``; the sampled rows cost minutes and are
left to ``nhm-sym rig-table`` (the test of the sampled loop is ``tests/test_sampled.py``).
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import pytest

from nhm_sym.experiments import rig_effects

ROOT = Path(__file__).resolve().parents[1]
PAGE = ROOT / "docs" / "rig.md"
"""The page that shows the rig table."""
CHECKED = (("ours_reduced", "ideal"), ("ours_reduced", "valve 150 Hz"), ("ours", "valve 80 Hz"))
"""Rows rerun: cheap (continuous) and each showing a different verdict."""
REL_TOL = 0.02
"""Relative, on the printed numbers: three significant digits round by at most 0.5 %, the
rest is room for LSODA's path on another machine (rtol 1e-6)."""
ABS_TOL = {"final error mm": 1e-3, "settling s": 0.01, "overshoot %": 0.01,
           "peak error mm": 1e-3, "spool jitter um/sample": 0.01, "spool std um": 0.01,
           "jitter Hz": 1.0, "pressure ripple bar": 1e-3, "cycle Hz": 1.0,
           "saturated s": 0.002}  # fmt: skip
"""Absolute floors per column, in the column's unit: 1 um of error, one output sample of
settling or saturation time (1 ms, doubled), 1 Hz of a spectral line (its bin), a
thousandth of a bar, 10 nm of spool motion: what the printed rounding can hide near 0."""


def _page_rows() -> dict[tuple[str, str], dict[str, str]]:
    text = PAGE.read_text()
    header = "| " + " | ".join(rig_effects.COLUMNS) + " |"
    assert header in text, "docs/rig.md's rig table is missing or has other columns"
    lines = text[text.index(header) :].splitlines()[2:]
    out = {}
    for line in lines:
        if not line.startswith("|"):
            break
        cells = [c.strip() for c in line.strip("|").split("|")]
        row = dict(zip(rig_effects.COLUMNS, cells, strict=True))
        out[(row["design"], row["scenario"])] = row
    return out


def _close(column: str, a: str, b: str) -> bool:
    if column not in ABS_TOL or "-" in (a, b):
        return a == b
    x, y = float(a), float(b)
    return math.isclose(x, y, rel_tol=REL_TOL, abs_tol=ABS_TOL[column])


def test_page_table_is_the_committed_csv() -> None:
    with (ROOT / "figures" / "rig_table.csv").open() as fh:
        rows = list(csv.reader(fh))
    assert tuple(rows[0]) == rig_effects.COLUMNS
    page = _page_rows()
    assert {(r[0], r[1]) for r in rows[1:]} == set(page)
    for r in rows[1:]:
        assert page[(r[0], r[1])] == dict(zip(rig_effects.COLUMNS, r, strict=True))
    assert len(page) == len(rig_effects.RIG_DESIGNS) * len(rig_effects.rig_rows())


@pytest.mark.parametrize(("design", "row"), CHECKED)
def test_page_rows_recompute(design: str, row: str) -> None:
    fresh = dict(zip(rig_effects.COLUMNS, rig_effects.row_cells(rig_effects.run_row(design, row)),
                     strict=True))  # fmt: skip
    printed = _page_rows()[(design, row)]
    bad = {
        c: (printed[c], fresh[c])
        for c in rig_effects.COLUMNS
        if not _close(c, printed[c], fresh[c])
    }
    assert not bad, f"docs/rig.md row ({design}, {row}) drifted: {bad}"


def test_write_table_writes_the_page_cells(tmp_path: Path) -> None:
    rows = rig_effects.rig_table(designs=("ours_reduced",), rows=("ideal",))
    csv_path, md_path = rig_effects.write_table(rows, tmp_path)
    with csv_path.open() as fh:
        written = list(csv.reader(fh))
    assert tuple(written[0]) == rig_effects.COLUMNS and len(written) == 2
    assert md_path.read_text() == rig_effects.table_markdown(rows)
    printed = _page_rows()[("ours_reduced", "ideal")]
    assert all(
        _close(c, printed[c], v) for c, v in zip(rig_effects.COLUMNS, written[1], strict=True)
    )


def test_demo_summary_says_what_works() -> None:
    text = rig_effects.demo_summary()
    lines = [ln for ln in text.splitlines() if ln.startswith("  ")]
    assert len(lines) == len(rig_effects.DEMO_RUNS)
    assert "FAILS: piston y1 at its end stop" in lines[0]
    assert "works: settles in 0.53 s" in lines[1]
    assert "oscillates" in lines[2] or "does not settle" in lines[2]
    assert "works: settles" in lines[3] and "works: settles" in lines[4], "our rig design"

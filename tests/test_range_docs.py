"""The range's tables in the docs are what ``nhm-sym range`` wrote (``make range``).

``make range`` runs the command into ``figures/`` (``range.csv``, ``range_margins.csv``,
``range.json``, ``range.md``) and ``make range-docs`` pastes its tables into
docs/valve_range.md and the README between marker lines. Here: each pasted block is what
the committed CSVs give (:func:`nhm_sym.reporting.valve_range.blocks`), the command line
they record reproduces them, and a few of the CSV's cheapest rows, the worst points of
some target, recompute (a change of the designs or the simulator that moves them fails
here until the recorded line is rerun).
"""

from __future__ import annotations

import csv
import math
import re
import shlex
from pathlib import Path

import pytest

from nhm_sym import cli
from nhm_sym.experiments import valve_range as vr
from nhm_sym.experiments import valve_range_runs as vr_runs
from nhm_sym.experiments import valve_range_table as vt
from nhm_sym.reporting import range_docs
from nhm_sym.reporting import valve_range as rv

ROOT = Path(__file__).resolve().parents[1]
FIGURES = ROOT / "figures"
PAGES = {ROOT / "docs" / "valve_range.md": ("summary",), ROOT / "README.md": ("readme",)}
"""Each page and the blocks it shows."""
RERUN_RATE = 250.0
"""Hz: the rows rerun are at the range's lowest rate (a tenth of a second a run)."""
RERUN_MOST = 4
"""Rows rerun at most: the worst points at that rate, each a few tenths of a second."""
RERUN_REL = 1e-3
"""Relative, a figure rerun against the CSV's: the same compiled loop and noise seed give
the same run; this leaves room for another machine's compiler and libm (a thousandth of a
figure the docs print to three digits)."""
RERUN_ABS = {"settling": 2.5e-3}
"""Absolute floors: the settling time is a sample time (4 ms at 250 Hz); a last crossing of
the band's edge that moves by a rounding moves it by a sample."""


def test_the_committed_csvs_are_what_the_command_writes(tmp_path: Path) -> None:
    """figures/range.csv and range_margins.csv, read and written again, are the same bytes:
    the files a run of the command writes, not an edit of them (a column added by hand, line
    endings changed)."""
    runs = tmp_path / "range.csv"
    vr_runs.write_runs_csv(vr_runs.read_runs_csv(FIGURES / "range.csv"), runs)
    assert runs.read_bytes() == (FIGURES / "range.csv").read_bytes()
    margins = tmp_path / "range_margins.csv"
    vr_runs.write_margins_csv(vr_runs.read_margins_csv(FIGURES / "range_margins.csv"), margins)
    assert margins.read_bytes() == (FIGURES / "range_margins.csv").read_bytes()


def test_the_pasted_blocks_are_the_committed_csvs() -> None:
    fresh = range_docs.blocks(FIGURES)
    rows = vr_runs.read_runs_csv(FIGURES / "range.csv")
    assert (FIGURES / "range.md").read_text() == range_docs.range_markdown(fresh, rows)
    for page, names in PAGES.items():
        text = page.read_text()
        for name in names:
            assert range_docs.pasted(text, name, str(page)) == fresh[name], (
                f"{page.name}: the range {name} block is not figures/'s: run make range-docs"
            )


def test_the_recorded_command_line_reruns_itself() -> None:
    """The line the tables say wrote them (``Written by``, range.json) is a ``range`` line
    into ``figures/`` that, parsed, spells itself out again: one command reproduces them.
    ``make range`` runs the default range (``--out figures --margins``)."""
    import json

    meta = json.loads((FIGURES / "range.json").read_text())
    words = shlex.split(meta["command"])
    assert words[:4] == ["nhm-sym", "range", "--out", "figures"]
    args = cli.build_parser().parse_args(words[1:])
    assert " ".join(["nhm-sym", *rv.command_line(args)]) == meta["command"]
    make = (ROOT / "Makefile").read_text()
    assert re.search(
        r"^range: setup\n\t\$\(PY\) -m nhm_sym\.cli range --out figures --margins$", make, re.M
    ), "Makefile: make range is not the default range into figures/"


def _rows() -> list[dict[str, str]]:
    with (FIGURES / "range.csv").open(newline="") as fh:
        return list(csv.DictReader(fh))


def _rerun_rows() -> list[dict[str, str]]:
    """The CSV's rows at :data:`RERUN_RATE` where a printed worst case sits (one seed
    each), named cases only (an interior point's rate is drawn)."""
    runs = vr_runs.read_runs_csv(FIGURES / "range.csv")
    points = vt.by_point(runs)
    picked: list[tuple[str, vr.Corner]] = []
    for design in dict.fromkeys(p.design for p in points):
        for w in vt.worst_cases(points, design):
            c = w.point.corner
            if c.rate == RERUN_RATE and c.plant is None and (design, c) not in picked:
                picked.append((design, c))
    rows = _rows()
    out = []
    for design, c in picked[:RERUN_MOST]:
        out.append(next(r for r in rows if r["design"] == design and float(r["valve"]) == c.valve
                        and float(r["damping"]) == c.damping and float(r["rate"]) == c.rate
                        and int(r["delay"]) == c.delay and r["reference"] == c.reference
                        and r["case"] == c.case))  # fmt: skip
    return out


def test_worst_rows_at_the_lowest_rate_recompute() -> None:
    rows = _rerun_rows()
    assert rows, "figures/range.csv: no worst case at the lowest rate to rerun"
    for r in rows:
        corner = vr.Corner(float(r["valve"]), float(r["rate"]), int(r["delay"]), r["reference"],
                           r["case"], float(r["damping"]))  # fmt: skip
        fresh = vr.measure_one(r["design"], corner, int(r["seed"]))
        for column in ("peak_error", "settling", "final_error", "rms_error", "jitter_step",
                       "jitter_std", "min_pressure", "peak_pressure"):  # fmt: skip
            want, got = float(r[column]), getattr(fresh, column)
            if math.isnan(want):
                assert math.isnan(got), (r["design"], corner, column)
                continue
            assert got == pytest.approx(want, rel=RERUN_REL, abs=RERUN_ABS.get(column, 0.0)), (
                f"figures/range.csv drifted: {r['design']} at {vt.describe(corner)}, seed "
                f"{r['seed']}: {column} {want!r} -> {got!r}; rerun make range"
            )
        assert str(fresh.limit_cycle) == r["limit_cycle"]

"""A ``range`` run's report: the corners and the margins run, the files written, the text printed.

:func:`range_report` is what :func:`nhm_sym.reporting.valve_range.cmd_range` runs once the
command line is read: the corners (every noise seed) and the linearised points through
:mod:`nhm_sym.experiments.valve_range_runs`, their CSVs, ``range.md`` (the tables of
:mod:`nhm_sym.reporting.range_docs`) and ``range.json`` into the output folder, and the
worst case per design and target, the least margins and the misses as text.
"""

from __future__ import annotations

import json
import math
import time
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from .commands import PROG
from .range_docs import blocks_of, range_markdown

if TYPE_CHECKING:
    from ..rig import Rig

__all__ = ["range_report"]


def range_report(
    out_dir: Path,
    designs: Sequence[str],
    corners: Sequence[Any],
    seeds: Sequence[int],
    margin_points: Sequence[Any],
    workers: int | None,
    command: Sequence[str],
    rig: Rig | None = None,
) -> tuple[str, list[str], list[Path]]:
    """Run the corners (every seed) and the margins, write the files; the printed text,
    the misses (one line each) and the paths written. ``command``: the arguments that
    reproduce the run (recorded in ``range.md`` and ``range.json``); ``rig``: a rig file's
    :class:`~nhm_sym.rig.Rig` the runs are on (recorded in ``range.json``)."""
    from ..experiments import valve_range_runs as vr_runs
    from ..experiments import valve_range_table as vt

    started = time.perf_counter()
    rows = vr_runs.run_corners(designs, corners, seeds, workers, rig)
    runs_s = time.perf_counter() - started
    margins = vr_runs.run_margins(designs, margin_points, workers, rig) if margin_points else []
    margins_s = time.perf_counter() - started - runs_s
    out_dir.mkdir(parents=True, exist_ok=True)
    written = [vr_runs.write_runs_csv(rows, out_dir / "range.csv")]
    if margins:
        written.append(vr_runs.write_margins_csv(margins, out_dir / "range_margins.csv"))
    line = " ".join([PROG, *command])
    parts = blocks_of(rows, margins, designs, line)
    md = range_markdown(parts, rows)
    (out_dir / "range.md").write_text(md)
    written.append(out_dir / "range.md")
    points = vt.by_point(rows)
    meta = {
        "command": line,
        "designs": list(designs),
        "seeds": list(seeds),
        "runs": len(rows),
        "points": len(points),
        "margin_points": len(margins),
        "rig": None if rig is None else rig.record(),
    }
    (out_dir / "range.json").write_text(json.dumps(meta, indent=2) + "\n")
    written.append(out_dir / "range.json")

    lines = [
        f"range: {len(points)} points x {len(seeds)} seeds ({', '.join(map(str, seeds))}) "
        f"= {len(rows)} runs in {runs_s:.0f} s, {len(margins)} linearised points in "
        f"{margins_s:.0f} s (wall clock)"
    ]
    missed: list[str] = []
    for d in designs:
        mine = [p for p in points if p.design == d]
        lines.append(
            f"{d}: {sum(p.met for p in mine)} of {len(mine)} points meet every target "
            "with every seed"
        )
        for w in vt.worst_cases(points, d):
            lines.append(
                f"  worst {w.target.name}: {_fmt(w.worst, w.target)} (median over "
                f"{len(w.point.runs)} seeds {_fmt(w.median, w.target)}; "
                f"{w.target.signal}) at {vt.describe(w.point.corner)}"
            )
        cycles = [p for p in mine if any(m.limit_cycle for m in p.runs)]
        lines.append(f"  limit cycles: {len(cycles)} points")
        least = vt.least_margins(margins, d)
        if least:
            g, ph = least["gain margin"], least["phase margin"]
            mm = [m for m in margins if m.design == d]
            lines.append(
                f"  margins: {sum(m.met for m in mm)} of {len(mm)} points stable with both margins"
            )
            lines.append(f"  least gain margin: {g.gain_margin:.3g} at {vt.describe_box(g.point)}")
            lines.append(
                f"  least phase margin: {ph.phase_margin:.3g} deg at {vt.describe_box(ph.point)}"
            )
        missed += [
            f"{d} at {vt.describe(p.corner)}: {', '.join(p.missed)}" for p in mine if not p.met
        ]
        missed += [
            f"{d} at {vt.describe_box(m.point)}: margins (gain {m.gain_margin:.3g}, "
            f"phase {m.phase_margin:.3g} deg, radius {m.radius:.9f})"
            for m in margins
            if m.design == d and not m.met
        ]
    lines += [f"wrote {p}" for p in written]
    return "\n".join(lines), missed, written


def _fmt(v: float, t: Any) -> str:
    return f"{v * t.scale:.3g} {t.unit}" if math.isfinite(v) else "never (inf)"

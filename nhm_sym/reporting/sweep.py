"""The CLI's ``sweep``: the robustness grids run, written to CSV, Markdown and figures."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from ..errors import ParameterError
from ..experiments.rig_sweep import (
    CONTROL_RATES,
    RIG_DEFAULT_POINTS,
    RIG_FILE_GRID,
    VALVE_BANDWIDTHS,
    rig_file_markdown,
    rig_file_points,
    rig_file_sweep,
    rig_sweep,
    rig_sweep_markdown,
    write_rig_csv,
    write_rig_file_csv,
)
from ..experiments.rig_targets import GRID_DESIGNS
from ..experiments.runs import OURS, T_END
from ..experiments.sweep import (
    DEFAULT_POINTS,
    FRICTION_SPAN,
    LEAKAGE_SPAN,
    SweepPoint,
    sweep,
    worst,
    write_csv,
)
from ..experiments.targets import measure_targets
from ..plots.comparison import comparison_figures
from ..plots.sweep import plot_sweep
from ..rig import Rig
from ..sim.scenario import SCENARIOS, Scenario

__all__ = ["rig_file_sweep_report", "rig_sweep_report", "sweep_report"]


def _fmt_point(p: SweepPoint) -> str:
    return f"friction {p.friction:+.0%}, leakage {p.leakage:+.0%}"


def sweep_report(
    out_dir: Path = Path("figures"),
    points: int | None = None,
    workers: int | None = None,
    figures: bool = True,
    designs: Sequence[str] | None = None,
    scenario: str = "ideal",
    t_end: float = T_END,
    rig: Rig | None = None,
) -> str:
    """The CLI's ``sweep``: the grid to CSV and a figure, the comparison figures, the targets.

    ``designs``: registry names (default our two); files are named ``sweep_ours.*`` for
    the default, else ``sweep_<design>_<design>.*``. The comparison figures and the
    targets are our designs', written only for the default. ``points``: per interval
    (default :data:`DEFAULT_POINTS`). ``scenario``: ``ideal`` (this grid, ``t_end`` is
    fixed at 3 s) or a sampled preset (``rig``): the rig grid of
    :func:`rig_sweep_report` over friction, leakage, valve and sample rate
    (default: the rig targets' designs, its own default points per axis), runs of
    ``t_end`` s, into ``rig_sweep.{csv,md}``. ``rig``: the grid of that rig file
    (:func:`rig_file_sweep_report`; ``scenario`` must then be ``rig``).
    """
    if rig is not None:
        if scenario != "rig":
            raise ParameterError(f"sweep: a rig file is a sampled rig; scenario = {scenario!r} "
                                 "must be 'rig' with it")  # fmt: skip
        return rig_file_sweep_report(
            rig, out_dir, RIG_DEFAULT_POINTS if points is None else points, workers,
            GRID_DESIGNS if designs is None else designs, t_end,
        )  # fmt: skip
    if scenario != "ideal":
        if scenario not in SCENARIOS:
            raise ParameterError(f"sweep: unknown scenario {scenario!r}; known: {list(SCENARIOS)}")
        return rig_sweep_report(
            out_dir, RIG_DEFAULT_POINTS if points is None else points, workers,
            GRID_DESIGNS if designs is None else designs, SCENARIOS[scenario], t_end,
        )  # fmt: skip
    designs = tuple(OURS) if designs is None else tuple(designs)
    points = DEFAULT_POINTS if points is None else points
    results = sweep(designs=designs, points=points, workers=workers)
    stem = "sweep_ours" if designs == tuple(OURS) else "sweep_" + "_".join(designs)
    written = [write_csv(results, out_dir / f"{stem}.csv"),
               plot_sweep(results, out_dir / f"{stem}.png")]  # fmt: skip
    lines = [f"sweep: {len(results)} runs, friction +-{FRICTION_SPAN:.0%} x leakage "
             f"+-{LEAKAGE_SPAN:.0%}, {points} points each, {T_END} s"]  # fmt: skip
    for d in designs:
        w = worst(results, d)
        lines += [
            f"{d} worst case:",
            f"  final error   {w.final_error.final_error * 1e6:.3g} um "
            f"({_fmt_point(w.final_error)})",
            f"  settling      {w.settling.settling:.3f} s ({_fmt_point(w.settling)})",
            f"  overshoot     {w.overshoot.overshoot * 100:.3g} % ({_fmt_point(w.overshoot)})",
            f"  peak pressure {w.peak_pressure.peak_pressure / 1e5:.2f} bar "
            f"({_fmt_point(w.peak_pressure)})",
            f"  min pressure  {w.min_pressure.min_pressure / 1e5:.3f} bar "
            f"({_fmt_point(w.min_pressure)})",
        ]
    if figures and designs == tuple(OURS):
        written += comparison_figures(out_dir)
        for d in OURS:
            lines.append(f"{d} targets (LuGre, Coulomb +20 %, leakage +10 %):")
            for name, req, got, ok in measure_targets(d).rows():
                lines.append(f"  {'met ' if ok else 'MISS'} {name}: {got} (target {req})")
    lines += [f"wrote {p}" for p in written]
    return "\n".join(lines)


def rig_sweep_report(
    out_dir: Path = Path("figures"),
    points: int = RIG_DEFAULT_POINTS,
    workers: int | None = None,
    designs: Sequence[str] = GRID_DESIGNS,
    scenario: Scenario = SCENARIOS["rig"],
    t_end: float = T_END,
    stem: str = "rig_sweep",
) -> str:
    """The CLI's ``sweep --scenario rig``: the grid, ``<stem>.csv`` and ``<stem>.md``."""
    designs = tuple(designs)
    results = rig_sweep(designs, points, scenario, t_end, workers)
    md = rig_sweep_markdown(results, designs)
    csv_path = write_rig_csv(results, out_dir / f"{stem}.csv")
    md_path = out_dir / f"{stem}.md"
    md_path.write_text(md)
    head = (f"rig sweep: {len(results)} runs, friction +-{FRICTION_SPAN:.0%} x leakage "
            f"+-{LEAKAGE_SPAN:.0%} x valve {VALVE_BANDWIDTHS[0]:g}-{VALVE_BANDWIDTHS[1]:g} Hz x "
            f"{CONTROL_RATES[0] / 1e3:g}-{CONTROL_RATES[1] / 1e3:g} kHz, {points} points each, "
            f"{t_end:g} s; step targets per point (the 30 s hold: nhm-sym targets)")  # fmt: skip
    return f"{head}\n{md}\nwrote {csv_path}\nwrote {md_path}"


def rig_file_sweep_report(
    rig: Rig,
    out_dir: Path = Path("figures"),
    points: int = RIG_DEFAULT_POINTS,
    workers: int | None = None,
    designs: Sequence[str] = GRID_DESIGNS,
    t_end: float = T_END,
) -> str:
    """The CLI's ``sweep --rig FILE``: the rig file's grid
    (:func:`~nhm_sym.experiments.rig_sweep.rig_file_sweep`) into
    ``rig_sweep_<rig name>.csv`` and ``.md``."""
    designs = tuple(designs)
    results = rig_file_sweep(rig, designs, points, t_end, workers)
    md = rig_file_markdown(results, designs, rig.params.ps)
    stem = f"rig_sweep_{rig.name}"
    csv_path = write_rig_file_csv(results, out_dir / f"{stem}.csv")
    md_path = out_dir / f"{stem}.md"
    md_path.write_text(md)
    grid = {n for _, names in RIG_FILE_GRID for n in names}
    swept = dict.fromkeys(k for _, x in rig_file_points(rig, points) for k in x)
    moved = {axis: ", ".join(n for n in names if n in swept) for axis, names in RIG_FILE_GRID}
    axes = " x ".join(f"{axis} ({names or 'certain: the file value'})"
                      for axis, names in moved.items())  # fmt: skip
    others = [n for n in swept if n not in grid]
    head = (
        f"rig sweep on the rig file {rig.source} ({rig.name}, sha256 {rig.digest[:16]}): "
        f"{len(results)} runs, {axes} over its [uncertainty], {points} points each"
        + (f"; {', '.join(others)} one at a time at each end" if others else "")
        + f"; at its {rig.rate_Hz:g} Hz, {rig.delay_samples} sample(s) of delay, "
        f"{rig.params.f_v:g} Hz valve; {t_end:g} s; step targets at its supply "
        f"{rig.params.ps / 1e5:g} bar"
    )
    return f"{head}\n{md}\nwrote {csv_path}\nwrote {md_path}"

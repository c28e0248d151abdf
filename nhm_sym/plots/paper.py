"""The paper's Figs. 4-7 from simulation results, as PNG (matplotlib, Agg, no pyplot).

- Fig. 4: piston position ``y1`` in the three cases (the paper's thick, thin and dashed
  lines: +10 % leakage adaptive, leakage known, +1 % non-adaptive), with the reference.
- Fig. 5: pressures ``p1`` (thick) and ``p3`` (thin), +10 % adaptive case.
- Fig. 6: spool position ``x1``, +10 % adaptive case, with the 1 mm stroke the model does
  not enforce.
- Fig. 7: errors ``e1 = y1 - yref``, ``e2 = y1' - y1d'`` and the pressure error
  ``e3 = p1 - p1d`` (the reduced chain's name, as in the data; the paper calls it ``e4``),
  one panel each: their units (m, m/s, Pa) do not share an axis.

Where a run stopped early, a dotted vertical line marks where and the legend says why.
Units in square brackets throughout.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Literal

from matplotlib.axes import Axes
from matplotlib.figure import Figure

from ..experiments.paper_cases import PAPER_CASES, run_paper_cases
from ..params import Parameters
from ..sim import PAPER_STEP, Scenario, SimulationResult

__all__ = ["FIGURE_NAMES", "paper_figures", "write_figures"]

FIGURE_NAMES: tuple[str, ...] = (
    "fig4_position.png",
    "fig5_pressures.png",
    "fig6_spool.png",
    "fig7_errors.png",
)
"""File names of Figs. 4-7, in order."""

REFERENCE_WIDTH = 2.0
"""Line width of Fig. 4's reference: wider than every run's but the thick case's."""

REFERENCE_ZORDER = 5
"""Fig. 4's reference is drawn over the runs (lines are at matplotlib's 2)."""

DPI = 120
"""Resolution of the PNGs: 6.4 x 4 in at 120 dpi, readable in a README."""

PAPER_T_END = 3.0
"""s of simulated time asked for (the runs stop earlier if the piston reaches a stop)."""

# The paper's line styles: thick = +10 % adaptive, thin = known, dashed = +1 % non-adaptive.
# (line width, line style, colour)
_STYLES: dict[str, tuple[float, str, str]] = {
    PAPER_CASES[1].label: (2.4, "-", "C0"),
    PAPER_CASES[0].label: (1.0, "-", "C1"),
    PAPER_CASES[2].label: (1.4, "--", "C2"),
}
_MAIN = PAPER_CASES[1].label  # the case of Figs. 5-7


def _label(r: SimulationResult) -> str:
    return str(r.meta.get("label") or r.meta.get("design"))


def _mark_stop(ax: Axes, r: SimulationResult, color: str, label: str | None = None) -> None:
    """A dotted vertical line where ``r`` stopped; ``label`` (default: why) goes in the legend."""
    if r.stop_time is not None:
        why = (r.stop_reason or "").split(" (")[0]
        text = label if label is not None else f"run stopped: {why}"
        ax.axvline(r.stop_time, color=color, lw=0.8, ls=":", label=text or None)


def _stop_note(r: SimulationResult) -> str:
    if r.stop_time is None:
        return ""
    return f" (stopped {r.stop_time:.3f} s)"


def _figure(title: str, rows: int = 1) -> tuple[Figure, list[Axes]]:
    fig = Figure(figsize=(6.4, 4.0 if rows == 1 else 6.0), dpi=DPI, layout="constrained")
    axes = [fig.add_subplot(rows, 1, i + 1) for i in range(rows)]
    fig.suptitle(title, fontsize=10)
    for ax in axes:
        ax.grid(True, lw=0.3)
    axes[-1].set_xlabel("t [s]")
    return fig, axes


def fig_position(results: Sequence[SimulationResult]) -> Figure:
    """Fig. 4: ``y1`` in each case, with the reference."""
    fig, (ax,) = _figure("Fig. 4: piston position y1, paper's design, reduced LuGre plant")
    longest = max(results, key=lambda r: r.t[-1])
    # drawn over the runs, bold: beside runs that leave for the end stop it is the line a
    # reader looks for first, and a thin dotted one under them was lost
    ax.plot(longest.t, longest["r_d0"] * 1e3, color="k", lw=REFERENCE_WIDTH, ls="--",
            zorder=REFERENCE_ZORDER, label="reference")  # fmt: skip
    for r in results:
        lw, ls, color = _STYLES.get(_label(r), (1.0, "-", "C3"))
        ax.plot(r.t, r["y1"] * 1e3, lw=lw, ls=ls, color=color, label=_label(r) + _stop_note(r))
        first = r is next((q for q in results if q.stop_time is not None), None)
        _mark_stop(ax, r, color, "dotted: where a run stopped" if first else "")
    y0 = Parameters().y01 * 1e3
    ax.axhline(y0, color="0.4", lw=0.8)
    ax.text(longest.t[-1], y0, "end stop ", ha="right", va="bottom", fontsize=8, color="0.3")
    ax.set_ylabel("y1 [mm]")
    ax.legend(fontsize=8, loc="lower right", bbox_to_anchor=(1.0, 0.1))  # below the runs
    return fig


def fig_pressures(r: SimulationResult) -> Figure:
    """Fig. 5: ``p1`` (thick) and ``p3`` (thin)."""
    fig, (ax,) = _figure(f"Fig. 5: pressures, {_label(r)}")
    ax.plot(r.t, r["p1"] / 1e5, lw=2.4, color="C0", label="p1 (piston side)")
    ax.plot(r.t, r["p3"] / 1e5, lw=1.0, color="C3", label="p3 (rod side)")
    ax.axhline(Parameters().ps / 1e5, color="0.4", lw=0.8, ls="--", label="supply")
    _mark_stop(ax, r, "k")
    ax.set_ylabel("pressure [bar]")
    ax.set_ylim(bottom=0)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))  # off the data
    return fig


def fig_spool(r: SimulationResult) -> Figure:
    """Fig. 6: the spool position ``x1`` (the law's ``u1``)."""
    fig, (ax,) = _figure(f"Fig. 6: spool position, {_label(r)}")
    ax.plot(r.t, r["u1"] * 1e3, lw=1.4, color="C0", label="x1 = u1")
    stroke = Parameters().xv_max * 1e3
    for s in (stroke, -stroke):
        ax.axhline(s, color="0.4", lw=0.8, ls="--")
    ax.text(
        r.t[0], stroke, " \u00b11 mm stroke (not enforced by the model)", va="bottom", fontsize=8
    )
    _mark_stop(ax, r, "k")
    ax.set_ylabel("x1 [mm]")
    ax.legend(fontsize=8)
    return fig


def fig_errors(r: SimulationResult) -> Figure:
    """Fig. 7: ``e1``, ``e2`` and the pressure error (the paper's ``e4``, our ``e3``)."""
    fig, axes = _figure(f"Fig. 7: errors, {_label(r)}", rows=3)
    panels: list[tuple[str, float, str, float, Literal["lower right", "upper right"]]] = [
        ("e1", 1e3, "e1 = y1 - yref [mm]", 2.4, "lower right"),
        ("e2", 1.0, "e2 = y1' - v1d [m/s]", 1.0, "lower right"),
        ("e3", 1e-5, "e3 = p1 - p1d [bar]", 1.4, "upper right"),
    ]  # legends where the paper's runs leave room
    for ax, (name, scale, label, lw, where) in zip(axes, panels, strict=True):
        ax.plot(r.t, r[name] * scale, lw=lw, color="C0", label=label.split(" [")[0])
        ax.set_ylabel(label, fontsize=8)
        _mark_stop(ax, r, "k")
        ax.legend(fontsize=7, loc=where)
    axes[2].text(
        0.99, 0.05, "the paper calls this error e4", transform=axes[2].transAxes,
        ha="right", va="bottom", fontsize=7, color="0.3",
    )  # fmt: skip
    for ax in axes[:-1]:
        ax.tick_params(labelbottom=False)
    return fig


def paper_figures(results: Sequence[SimulationResult]) -> dict[str, Figure]:
    """Figs. 4-7 from the three cases (in :data:`PAPER_CASES` order), by file name."""
    by_label = {_label(r): r for r in results}
    main = by_label.get(_MAIN, results[0])
    figs = (fig_position(results), fig_pressures(main), fig_spool(main), fig_errors(main))
    return dict(zip(FIGURE_NAMES, figs, strict=True))


def _csv_name(i: int, label: str) -> str:
    slug = "".join(c if c.isalnum() else "_" for c in label.lower()).strip("_")
    while "__" in slug:
        slug = slug.replace("__", "_")
    return f"case{i + 1}_{slug}.csv"


def write_figures(out_dir: Path, results: Sequence[SimulationResult] | None = None) -> list[Path]:
    """Run the paper's case (unless ``results`` are given) and write Figs. 4-7 and CSVs.

    Parameters
    ----------
    out_dir : Path
        Created if missing.
    results : sequence of SimulationResult, optional
        The three cases; default :func:`~nhm_sym.experiments.paper_cases.run_paper_cases` over 3 s.

    Returns
    -------
    list of Path
        The PNGs, then one CSV and its JSON record per case.
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    if results is None:
        results = run_paper_cases(Scenario(t_end=PAPER_T_END), reference=PAPER_STEP)
    written = []
    for name, fig in paper_figures(results).items():
        path = out_dir / name
        # no timestamp or version in the file: the PNG changes only when the figure does
        fig.savefig(path, format="png", metadata={"Software": None})
        written.append(path)
    for i, r in enumerate(results):
        written.extend(r.to_csv(out_dir / _csv_name(i, _label(r)), timings=False))
    return written

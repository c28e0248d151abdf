"""A campaign's figures: the distribution of each metric (the targets the campaign judges
marked), the worst runs' inputs, and the rank correlation of every input with every metric."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from ..experiments.campaign import RIG_FINAL_ERROR, RIG_JITTER, RIG_PEAK_ERROR
from ..experiments.campaign_table import DISPLAY, WORST, rank_correlations, worst_cases
from ..experiments.targets import (
    PRESSURE_CLEARANCE,
    TARGET_FINAL_ERROR,
    TARGET_OVERSHOOT,
    TARGET_SETTLING,
)
from ..params import Parameters

__all__ = ["PLOT_DISPLAY", "TICKS", "judged_limits", "metrics_figure", "plot_campaign"]

PLOT_DISPLAY: dict[str, tuple[float, str]] = {**DISPLAY, "jitter_std": (1e6, "um")}
"""Metric -> (factor, unit) of its histogram: the tables' units, but the command's jitter in
micrometres (in mm its tick labels are long decimals that overlap)."""

TICKS = 4
"""Most major ticks on a histogram's axis: labels of a 12 in wide, 3-column figure then
never overlap."""


def judged_limits(scenario: str, ps: float | None) -> dict[str, float]:
    """The bound each metric is judged against by the campaign's ``target_checks`` for
    ``scenario``, in SI units; ``ps`` None where the supply pressure differs per run (then
    the peak pressure's bound is per run and not drawn). Only these are drawn."""
    pressures = {"min_pressure": PRESSURE_CLEARANCE}
    if ps is not None:
        pressures["peak_pressure"] = ps - PRESSURE_CLEARANCE
    if scenario == "rig":
        # the rig's jitter target bounds max(jitter_step, jitter_std): drawn on jitter_std
        return {"final_error": RIG_FINAL_ERROR, "peak_error": RIG_PEAK_ERROR,
                "jitter_std": RIG_JITTER, **pressures}  # fmt: skip
    return {"final_error": TARGET_FINAL_ERROR, "settling": TARGET_SETTLING,
            "overshoot": TARGET_OVERSHOOT, "max_spool": Parameters().xv_max,
            **pressures}  # fmt: skip


def metrics_figure(
    rows: Sequence[Mapping[str, Any]], inputs: Sequence[str], scenario: str = "ideal"
) -> Any:
    """The histogram of each metric (a matplotlib Figure), a dashed line at the bound of each
    target ``scenario``'s campaign judges, and no line on a metric it does not judge."""
    from matplotlib.figure import Figure
    from matplotlib.ticker import MaxNLocator

    n_rows = -(-len(WORST) // 3)
    fig = Figure(figsize=(12, 3 * n_rows))
    axes = fig.subplots(n_rows, 3)
    limits = judged_limits(scenario, None if "ps" in inputs else Parameters().ps)
    for ax, m in zip(axes.flat, WORST, strict=False):
        scale, unit = PLOT_DISPLAY[m]
        v = np.array([r[m] for r in rows], dtype=float) * scale
        v = v[np.isfinite(v)]
        ax.hist(v, bins=min(40, max(5, len(v) // 5)) if len(v) else 1, color="C0")
        if m in limits:
            ax.axvline(limits[m] * scale, color="C3", ls="--", label="target")
            ax.legend(fontsize=7)
        ax.xaxis.set_major_locator(MaxNLocator(TICKS))
        ax.set_xlabel(f"{m} ({unit})" + ("" if m in limits else ", not judged"))
    for ax in axes.flat[len(WORST) :]:
        ax.axis("off")
    met = sum(bool(r["meets_targets"]) for r in rows)
    fig.suptitle(f"{scenario} campaign: {len(rows)} runs; {met} "
                 f"({met / max(len(rows), 1):.1%}) meet every target (dashed)")  # fmt: skip
    fig.tight_layout()
    return fig


def plot_campaign(
    rows: Sequence[Mapping[str, Any]],
    inputs: Sequence[str],
    out_dir: Path,
    stem: str,
    scenario: str = "ideal",
) -> list[Path]:
    """``<stem>_metrics.png`` (:func:`metrics_figure`), ``<stem>_drivers.png`` (rank
    correlations and the worst runs' inputs, relative to the campaign's input range)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir.mkdir(parents=True, exist_ok=True)
    p1 = out_dir / f"{stem}_metrics.png"
    metrics_figure(rows, inputs, scenario).savefig(p1, dpi=110)

    corr = rank_correlations(rows, inputs)
    worst = worst_cases(rows)
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(14, 5))
    C = np.array([[corr[m][i] for i in inputs] for m in WORST], dtype=float)
    im = a1.imshow(np.nan_to_num(C), cmap="RdBu_r", vmin=-1, vmax=1, aspect="auto")
    a1.set_xticks(range(len(inputs)), inputs, rotation=45)
    a1.set_yticks(range(len(WORST)), list(WORST))
    a1.set_title("Spearman rank correlation, input vs metric")
    fig.colorbar(im, ax=a1)
    lo = {i: min(float(r[i]) for r in rows) for i in inputs}
    hi = {i: max(float(r[i]) for r in rows) for i in inputs}
    for k, (m, r) in enumerate(worst.items()):
        rel = [(float(r[i]) - lo[i]) / (hi[i] - lo[i]) if hi[i] > lo[i] else math.nan
               for i in inputs]  # fmt: skip
        a2.plot(range(len(inputs)), rel, "o-", color=f"C{k}", label=f"worst {m} (run {r['run']})")
    a2.set_xticks(range(len(inputs)), inputs, rotation=45)
    a2.set_ylabel("input, 0 = lowest drawn, 1 = highest")
    a2.set_title("the worst runs' inputs")
    a2.legend(fontsize=7)
    fig.tight_layout()
    p2 = out_dir / f"{stem}_drivers.png"
    fig.savefig(p2, dpi=110)
    plt.close(fig)
    return [p1, p2]

"""A campaign's figures: the distribution of each metric (targets marked), the worst
runs' inputs, and the rank correlation of every input with every metric."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from ..experiments.campaign_table import DISPLAY, WORST, rank_correlations, worst_cases
from ..experiments.targets import TARGET_FINAL_ERROR, TARGET_OVERSHOOT, TARGET_SETTLING

__all__ = ["plot_campaign"]

_TARGETS = {"final_error": TARGET_FINAL_ERROR, "settling": TARGET_SETTLING,
            "overshoot": TARGET_OVERSHOOT}  # fmt: skip


def plot_campaign(
    rows: Sequence[Mapping[str, Any]], inputs: Sequence[str], out_dir: Path, stem: str
) -> list[Path]:
    """``<stem>_metrics.png`` (histograms), ``<stem>_drivers.png`` (rank correlations and
    the worst runs' inputs, relative to the campaign's input range)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir.mkdir(parents=True, exist_ok=True)
    n_rows = -(-len(WORST) // 3)
    fig, axes = plt.subplots(n_rows, 3, figsize=(12, 3 * n_rows))
    for ax, m in zip(axes.flat, WORST, strict=False):
        scale, unit = DISPLAY[m]
        v = np.array([r[m] for r in rows], dtype=float) * scale
        v = v[np.isfinite(v)]
        ax.hist(v, bins=min(40, max(5, len(v) // 5)) if len(v) else 1, color="C0")
        if m in _TARGETS:
            ax.axvline(_TARGETS[m] * scale, color="C3", ls="--", label="target")
            ax.legend(fontsize=7)
        ax.set_xlabel(f"{m} ({unit})")
    for ax in axes.flat[len(WORST) :]:
        ax.axis("off")
    met = sum(bool(r["meets_targets"]) for r in rows)
    fig.suptitle(f"{len(rows)} runs; {met} ({met / max(len(rows), 1):.1%}) meet every target")
    fig.tight_layout()
    p1 = out_dir / f"{stem}_metrics.png"
    fig.savefig(p1, dpi=110)
    plt.close(fig)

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

"""One run at a glance: the tracked position against its reference, the errors, the inputs.

Any run of :func:`nhm_sym.sim.simulate`. Units in square brackets, lengths
in mm, spools in mm; an error panel per unit, since errors of one design mix m, m/s and Pa.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from ..sim.result import SimulationResult

__all__ = ["plot_result"]

SCALE: dict[str, tuple[float, str]] = {"m": (1e3, "mm"), "Pa": (1e-5, "bar")}
"""Display scale and unit for SI units read more easily scaled."""


def _scaled(unit: str) -> tuple[float, str]:
    return SCALE.get(unit, (1.0, unit))


def plot_result(result: SimulationResult, path: str | Path | None = None) -> Any:
    """Draw ``result`` (position and reference, each error unit, inputs); write PNG to ``path``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    err_units = list(dict.fromkeys(result.units["errors"]))
    rows = 2 + len(err_units)
    fig, axes = plt.subplots(rows, 1, figsize=(8, 2.2 * rows), sharex=True,
                             constrained_layout=True)  # fmt: skip
    t = result.t
    ax = axes[0]
    positions = [n for n, u in zip(result.names["states"], result.units["states"], strict=True)
                 if u == "m"]  # fmt: skip
    for n in positions:
        ax.plot(t, result[n] * 1e3, label=n)
    if "r_d0" in result.names["reference"]:
        ax.plot(t, result["r_d0"] * 1e3, "k--", label="reference r")
    ax.set_ylabel("position [mm]")
    for ax, unit in zip(axes[1:-1], err_units, strict=True):
        k, shown = _scaled(unit)
        for n, u in zip(result.names["errors"], result.units["errors"], strict=True):
            if u == unit:
                ax.plot(t, result[n] * k, label=n)
        ax.set_ylabel(f"errors [{shown}]")
    ax = axes[-1]
    for n, u in zip(result.names["inputs"], result.units["inputs"], strict=True):
        k, shown = _scaled(u)
        ax.plot(t, result[n] * k, label=f"{n} [{shown}]")
    ax.set_ylabel("inputs")
    ax.set_xlabel("t [s]")
    m = result.meta
    end = "" if result.completed else f"; {(result.stop_reason or '').split(';')[0]}"
    fig.suptitle(f"{m.get('design')} on {m.get('plant')}{end}", fontsize=9)
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    if path is not None:
        fig.savefig(Path(path), format="png", metadata={"Software": None})
    return fig

"""One run at a glance: positions against the reference, pressures, errors, inputs.

What :func:`nhm_sym.plots.plot_result` draws for any run of
:func:`nhm_sym.sim.simulate`. Units in square brackets: lengths and spools in mm,
pressures in bar; an error panel per unit, since errors of one design mix m, m/s and Pa.
The position panel holds the states whose role is a position (the mass,
the pistons) and the reference, nothing else of unit m: a valve's spool states go with the
spool commands, bristle deflections are not drawn. The title names the design, the plant,
the scenario and every deviation from the nominal plant the run records, wrapped to the
figure's width.
"""

from __future__ import annotations

import dataclasses
import textwrap
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from .. import sim
from ..sim.result import SimulationResult

__all__ = ["POSITION_ROLES", "plot_result", "scenario_text"]

SCALE: dict[str, tuple[float, str]] = {"m": (1e3, "mm"), "Pa": (1e-5, "bar")}
"""Display scale and unit for SI units read more easily scaled."""

POSITION_ROLES = ("position", "piston")
"""State roles drawn on the position panel."""

SPOOL_ROLES = ("spool",)
"""State roles drawn with the spool commands on the inputs panel."""

TITLE_WIDTH = 90
"""Characters a title line may hold at its font size across the 8 in figure."""

_RUN_LENGTH = ("t_end", "output_step", "seed")
"""Scenario fields that set how long, how densely or which noise draw, not what is run."""


def _scaled(unit: str) -> tuple[float, str]:
    return SCALE.get(unit, (1.0, unit))


def _roles(result: SimulationResult) -> dict[str, str]:
    """Each state's role by name, from the plant's manifest entry."""
    port = sim.function_info(str(result.meta.get("plant"))).inputs[0]
    return dict(zip(port.elements, port.roles, strict=True))


def scenario_text(meta: Mapping[str, Any]) -> str:
    """The scenario a run's ``meta`` records, by preset name where it is one, with the
    seed and every deviation from the nominal plant (friction, leakage, parameters)."""
    sampled = "control_rate" in meta
    name = "custom"
    for preset, sc in sim.SCENARIOS.items():
        fields = [f.name for f in dataclasses.fields(sc) if f.name not in _RUN_LENGTH]
        recorded = [f for f in fields if f in meta and not (sampled and f == "method")]
        if sc.sampled == sampled and all(meta[f] == getattr(sc, f) for f in recorded):
            name = preset
            break
    parts = [f"scenario {name}"]
    if sampled:
        parts[0] += f" ({meta['control_rate']:g} Hz)"
        if meta.get("seed") is not None:
            parts.append(f"seed {meta['seed']}")
    for key in ("friction", "leakage"):
        if meta.get(key):
            parts.append(f"{key} {float(meta[key]) * 100:+.3g} %")
    if meta.get("params"):
        parts.append("parameters " + ", ".join(f"{k} = {v}" for k, v in meta["params"].items()))
    return ", ".join(parts)


def plot_result(result: SimulationResult, path: str | Path | None = None) -> Any:
    """Draw ``result`` (positions and reference, pressures, each error unit, inputs);
    write PNG to ``path``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    roles = _roles(result)
    states = list(zip(result.names["states"], result.units["states"], strict=True))
    positions = [n for n, _ in states if roles.get(n) in POSITION_ROLES]
    pressures = [n for n, u in states if u == "Pa"]
    spools = [n for n, _ in states if roles.get(n) in SPOOL_ROLES]
    err_units = list(dict.fromkeys(result.units["errors"]))
    rows = 2 + bool(pressures) + len(err_units)
    fig, axes = plt.subplots(rows, 1, figsize=(8, 2.2 * rows), sharex=True,
                             constrained_layout=True)  # fmt: skip
    t = result.t
    ax = axes[0]
    for n in positions:
        ax.plot(t, result[n] * 1e3, label=n)
    if "r_d0" in result.names["reference"]:
        ax.plot(t, result["r_d0"] * 1e3, "k--", label="reference r")
    ax.set_ylabel("position [mm]")
    panels = list(axes[1:-1])
    if pressures:
        ax = panels.pop(0)
        for n in pressures:
            ax.plot(t, result[n] * 1e-5, label=n)
        ax.set_ylabel("pressure [bar]")
    for ax, unit in zip(panels, err_units, strict=True):
        k, shown = _scaled(unit)
        for n, u in zip(result.names["errors"], result.units["errors"], strict=True):
            if u == unit:
                ax.plot(t, result[n] * k, label=n)
        ax.set_ylabel(f"errors [{shown}]")
    ax = axes[-1]
    for n, u in zip(result.names["inputs"], result.units["inputs"], strict=True):
        k, shown = _scaled(u)
        ax.plot(t, result[n] * k, label=f"{n} [{shown}]")
    for n in spools:
        ax.plot(t, result[n] * 1e3, ls="--", label=f"{n} [mm] (spool)")
    input_units = {_scaled(u)[1] for u in result.units["inputs"]} | ({"mm"} if spools else set())
    ax.set_ylabel(f"inputs [{input_units.pop()}]" if len(input_units) == 1 else "inputs")
    ax.set_xlabel("t [s]")
    m = result.meta
    end = "" if result.completed else f"; {(result.stop_reason or '').split(';')[0]}"
    title = f"{m.get('design')} on {m.get('plant')}, {scenario_text(m)}{end}"
    fig.suptitle(textwrap.fill(title, TITLE_WIDTH), fontsize=9)
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    if path is not None:
        fig.savefig(Path(path), format="png", metadata={"Software": None})
    return fig

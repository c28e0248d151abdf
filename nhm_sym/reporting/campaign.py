"""The CLI's ``campaign``: run a Monte Carlo campaign, write its table and figures, say what
happened."""

from __future__ import annotations

import math
from pathlib import Path

from ..experiments.campaign import RIG_INTERVAL, campaign, target_checks
from ..experiments.campaign_table import DISPLAY, rank_correlations, worst_cases, write_table
from ..params import Parameters
from ..plots.campaign import plot_campaign
from ..sim.compiled.continuous import DEFAULT_INTEGRATOR

__all__ = ["campaign_report"]


def campaign_report(
    out_dir: Path = Path("figures"),
    design: str = "ours",
    runs: int = 100,
    seed: int = 0,
    workers: int | None = None,
    scheduler: str | None = None,
    t_end: float = 3.0,
    figures: bool = True,
    scenario: str = "ideal",
    interval: str = RIG_INTERVAL,
    integrator: str = DEFAULT_INTEGRATOR,
) -> str:
    """The CLI's ``campaign``: run it, write the table and figures, say what happened."""
    c = campaign(design, runs, seed, scenario=scenario, t_end=t_end, workers=workers,
                 scheduler=scheduler, interval=interval, integrator=integrator)  # fmt: skip
    stem = out_dir / (f"campaign_{design}_{seed}" if scenario == "ideal"
                      else f"campaign_{design}_{scenario}_{seed}")  # fmt: skip
    written = [write_table(c, stem)]
    rows = c.rows
    if figures:
        written += plot_campaign(rows, c.inputs, out_dir, stem.name, c.scenario)
    met = sum(bool(r["meets_targets"]) for r in rows)
    checks = [target_checks(r, r.get("ps", Parameters().ps), scenario) for r in rows]
    each = ", ".join(f"{k} {sum(c[k] for c in checks) / len(rows):.1%}" for k in checks[0])
    failed = [r for r in rows if r["error"]]
    stopped = [r for r in rows if not r["error"] and r["stop_reason"]]
    lines = [
        f"campaign: {design}, {scenario} ({interval if scenario == 'rig' else integrator}), "
        f"{len(rows)} runs of {t_end} s, seed {seed}, "
        f"{c.wall_time:.1f} s wall ({len(rows) / c.wall_time:.1f} runs/s)",
        f"  meets every target: {met} of {len(rows)} ({met / len(rows):.1%}; each: {each})",
        f"  stopped early: {len(stopped)}; failed: {len(failed)}",
    ]
    corr = rank_correlations(rows, c.inputs)
    for m, r in worst_cases(rows).items():
        scale, unit = DISPLAY[m]
        drivers = sorted(((abs(v), k, v) for k, v in corr[m].items() if not math.isnan(v)),
                         reverse=True)[:2]  # fmt: skip
        why = ", ".join(f"{k} {v:+.2f}" for _, k, v in drivers)
        lines.append(f"  worst {m:<13} {r[m] * scale:.4g} {unit} (run {r['run']}; "
                     f"rank correlation: {why or 'none'})")  # fmt: skip
    for r in failed[:3]:
        lines.append(f"  run {r['run']} failed: {r['error']}")
    lines += [f"wrote {p}" for p in written]
    return "\n".join(lines)

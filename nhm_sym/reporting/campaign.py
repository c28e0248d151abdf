"""The CLI's ``campaign``: run a Monte Carlo campaign, write its table and figures, say what
happened."""

from __future__ import annotations

import json
import math
from pathlib import Path

from ..experiments.campaign import RIG_INTERVAL, campaign, target_checks
from ..experiments.campaign_table import DISPLAY, rank_correlations, worst_cases, write_table
from ..params import Parameters
from ..plots.campaign import plot_campaign
from ..rig import Rig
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
    rig: Rig | None = None,
) -> str:
    """The CLI's ``campaign``: run it, write the table and figures, say what happened.

    ``rig``: the campaign on that rig file's rig over its ``[uncertainty]``
    (:func:`nhm_sym.experiments.campaign.campaign`); the rig's record (file, SHA-256, every
    parameter) is written beside the table as ``<stem>_rig.json``."""
    c = campaign(design, runs, seed, scenario=scenario, t_end=t_end, workers=workers,
                 scheduler=scheduler, interval=interval, integrator=integrator,
                 rig=rig)  # fmt: skip
    name = f"campaign_{design}_{seed}" if scenario == "ideal" else (
        f"campaign_{design}_{scenario}_{seed}")  # fmt: skip
    if rig is not None:
        name = f"campaign_{design}_{rig.name}_{seed}"
    stem = out_dir / name
    written = [write_table(c, stem)]
    if c.rig is not None:
        record = stem.with_name(f"{stem.name}_rig.json")
        record.write_text(json.dumps(c.rig, indent=2) + "\n")
        written.append(record)
    rows = c.rows
    if figures:
        written += plot_campaign(rows, c.inputs, out_dir, stem.name, c.scenario)
    met = sum(bool(r["meets_targets"]) for r in rows)
    nominal_ps = Parameters().ps if rig is None else rig.params.ps
    checks = [target_checks(r, r.get("ps", nominal_ps), scenario) for r in rows]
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
    if c.rig is not None:
        lines.insert(1, f"  rig {c.rig['name']} ({c.rig['source']}, sha256 "
                        f"{c.rig['sha256'][:16]}): its [uncertainty] drawn")  # fmt: skip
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

"""The compiled ideal loop and the Monte Carlo campaign: wall time of one run, throughput
over 1 and 2 workers (campaign overhead included: cluster start, chunking, collection),
and a large ideal campaign of the complete system (``ours`` on its LuGre plant); the same
under the ``rig`` preset: one run of the compiled sampled loop against the Python sampled
loop (the ratio measured in the same process, back to back), the rig campaign's
throughput on 1 and 2 workers and a larger rig campaign.

Measured, never asserted. The machine is shared: its load average is recorded with the
numbers (a load above the core count slows every row).
"""

from __future__ import annotations

import os
import statistics
import time
from dataclasses import replace
from typing import Any

import numpy as np

from nhm_sym import sim
from nhm_sym.experiments import campaign as cp
from nhm_sym.experiments import campaign_table as ct
from nhm_sym.experiments.runs import STEP, TARGET_CASE
from nhm_sym.params import Parameters
from nhm_sym.sim import compiled, compiled_sampled

__all__ = ["DESIGN", "measure", "markdown"]

DESIGN = "ours"
"""The complete system: our full design on the full LuGre plant."""

RUN_TARGET = 0.020
"""s, issue 17: a 3 s run of the complete system in the ideal loop."""
RATE_TARGET = 50.0
"""runs per second per core, issue 17 (ideal loop, campaign overhead included)."""
BIG_TARGET = 300.0
"""s, issue 17: 10,000 ideal runs on this machine's two cores."""
RIG_RUN_TARGET = 0.100
"""s, issue 17: a 3 s run of the complete system under the rig preset (1 kHz)."""
RIG_RATE_TARGET = 10.0
"""runs per second per core under the rig preset, issue 17 (campaign overhead included)."""
RIG_BIG_TARGET = 600.0
"""s, issue 17: 10,000 rig runs on this machine's two cores."""


def _rig_single(t_end: float, reps: int) -> dict[str, Any]:
    """One rig run of the complete system: compiled and Python loops, alternated per rep."""
    plant = sim.designs()[DESIGN].plants[0]
    scenario = replace(sim.SCENARIOS["rig"], t_end=t_end, spool_limit=Parameters().xv_max,
                       progress=False)  # fmt: skip
    t0 = time.perf_counter()
    compiled_sampled.prepare(plant, DESIGN, STEP, scenario)
    first = time.perf_counter() - t0
    comp, comp_cpu, py, py_cpu = [], [], [], []
    for _ in range(reps):
        t0, c0 = time.perf_counter(), time.process_time()
        b = compiled_sampled.simulate_sampled(plant, DESIGN, STEP, scenario, **TARGET_CASE)
        comp.append(time.perf_counter() - t0)
        comp_cpu.append(time.process_time() - c0)
        t0, c0 = time.perf_counter(), time.process_time()
        a = sim.simulate_sampled(plant, DESIGN, STEP, scenario, **TARGET_CASE)
        py.append(time.perf_counter() - t0)
        py_cpu.append(time.process_time() - c0)
    same = all(np.array_equal(getattr(a.result, k), getattr(b.result, k))
               for k in ("t", "states", "estimates", "inputs"))  # fmt: skip
    return {
        "t_end": t_end, "reps": reps, "build_or_load_s": first,
        "compiled_s": statistics.median(comp), "compiled_cpu_s": statistics.median(comp_cpu),
        "python_s": statistics.median(py), "python_cpu_s": statistics.median(py_cpu),
        "ratio": statistics.median(p / c for p, c in zip(py, comp, strict=True)),
        "backend": b.result.meta.get("backend"), "identical": same,
        "samples": len(b.result.t),
    }  # fmt: skip


def _single(t_end: float, reps: int) -> dict[str, Any]:
    plant = sim.designs()[DESIGN].plants[0]
    scenario = sim.Scenario(t_end=t_end, spool_limit=Parameters().xv_max, progress=False)
    t0 = time.perf_counter()
    compiled.compiled_loop(plant, DESIGN, STEP, scenario)
    first = time.perf_counter() - t0  # compile (cache miss) or load (cache hit)
    total, cpu, integ, setup = [], [], [], []
    for _ in range(reps):
        t0, c0 = time.perf_counter(), time.process_time()
        r = compiled.simulate(plant, DESIGN, STEP, scenario, **TARGET_CASE)
        total.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
        integ.append(r.stats.wall_time)
        setup.append(r.stats.setup_time)
    t0 = time.perf_counter()
    ref = sim.simulate(plant, DESIGN, STEP, scenario, **TARGET_CASE)
    ref_wall = time.perf_counter() - t0
    return {
        "t_end": t_end, "reps": reps, "build_or_load_s": first,
        "total_s": statistics.median(total), "cpu_s": statistics.median(cpu),
        "integration_s": statistics.median(integ),
        "setup_s": statistics.median(setup), "rhs_evaluations": r.stats.rhs_evaluations,
        "jacobian_evaluations": r.stats.jacobian_evaluations,
        "reference_lsoda_s": ref_wall, "reference_rhs_evaluations": ref.stats.rhs_evaluations,
    }  # fmt: skip


def _campaign(runs: int, workers: int, t_end: float, scenario: str = "ideal") -> dict[str, Any]:
    c = cp.campaign(DESIGN, runs, seed=0, scenario=scenario, t_end=t_end, workers=workers,
                    progress=False)  # fmt: skip
    rows = c.rows
    worst = ct.worst_cases(rows)
    checks = [cp.target_checks(r, r.get("ps", Parameters().ps)) for r in rows]
    return {
        "runs": runs, "workers": workers, "t_end": t_end, "wall_s": c.wall_time,
        "runs_per_s": runs / c.wall_time, "runs_per_s_per_core": runs / c.wall_time / workers,
        "meets_every_target": sum(bool(r["meets_targets"]) for r in rows) / runs,
        "meets_each_target": {k: sum(ch[k] for ch in checks) / runs for k in checks[0]},
        "completed": sum(bool(r["completed"]) for r in rows),
        "failed": sum(bool(r["error"]) for r in rows),
        "worst": {m: {"value": float(r[m]), "run": int(r["run"])} for m, r in worst.items()},
    }  # fmt: skip


def measure(quick: bool) -> dict[str, Any]:
    """Every row; ``quick``: short runs, few of them (the smoke run)."""
    t_end = 0.3 if quick else 3.0
    load0 = os.getloadavg()[0]
    out: dict[str, Any] = {"single": _single(t_end, 3 if quick else 10)}
    n = 8 if quick else 200
    out["scaling"] = [_campaign(n, w, t_end) for w in (1, 2)]
    big = 16 if quick else 1000
    out["big"] = _campaign(big, 2, t_end)
    out["big"]["extrapolated_10000_s"] = out["big"]["wall_s"] * 10000 / big
    out["rig_single"] = _rig_single(t_end, 2 if quick else 5)
    if quick:  # one small rig campaign stands for every row: the smoke run stays short
        out["rig_scaling"] = [_campaign(4, 2, t_end, "rig")]
        out["rig_big"] = dict(out["rig_scaling"][0])
    else:
        out["rig_scaling"] = [_campaign(40, w, t_end, "rig") for w in (1, 2)]
        out["rig_big"] = _campaign(200, 2, t_end, "rig")
    rbig = out["rig_big"]["runs"]
    out["rig_big"]["extrapolated_10000_s"] = out["rig_big"]["wall_s"] * 10000 / rbig
    out["load_average"] = [load0, os.getloadavg()[0]]
    out["quick"] = quick
    return out


def markdown(data: dict[str, Any]) -> list[str]:
    """The section of ``BENCHMARKS.md``."""
    s, big = data["single"], data["big"]
    la = data["load_average"]
    lines = [
        f"Machine load average {la[0]:.1f} at the start, {la[1]:.1f} at the end (2 cores "
        "shared with other work: every number here is slower than on an idle machine).",
        "",
        f"One {s['t_end']:g} s run of `{DESIGN}` on its LuGre plant (target case), compiled "
        f"loop: **{s['total_s'] * 1e3:.0f} ms** wall (integration {s['integration_s'] * 1e3:.0f}"
        f" ms, {s['rhs_evaluations']} RHS and {s['jacobian_evaluations']} Jacobian "
        f"evaluations; start {s['setup_s'] * 1e3:.0f} ms), median of {s['reps']}; its CPU "
        f"time (what an idle core would take, the load's share aside): "
        f"**{s['cpu_s'] * 1e3:.0f} ms**; target <= {RUN_TARGET * 1e3:.0f} ms: "
        f"{'met' if min(s['total_s'], s['cpu_s']) <= RUN_TARGET else 'missed'}. "
        f"`nhm_sym.simulate` (LSODA) of the same run: {s['reference_lsoda_s'] * 1e3:.0f} ms "
        f"({s['reference_rhs_evaluations']} RHS evaluations). Compiling the loop once: "
        f"{s['build_or_load_s']:.1f} s (or loading it from the cache).",
        "",
        "| workers | runs | wall (s) | runs/s | runs/s/core | target >= 50/s/core |",
        "|---:|---:|---:|---:|---:|---|",
    ]
    for r in data["scaling"] + [big]:
        ok = "met" if r["runs_per_s_per_core"] >= RATE_TARGET else "missed"
        rate, per_core = r["runs_per_s"], r["runs_per_s_per_core"]
        lines.append(
            f"| {r['workers']} | {r['runs']} | {r['wall_s']:.1f} | {rate:.1f} "
            f"| {per_core:.1f} | {ok} |"
        )
    ext = big["extrapolated_10000_s"]
    w = big["worst"]
    lines += [
        "",
        f"Campaign walls include starting the local cluster. 10,000 ideal runs on 2 workers, "
        f"extrapolated from the {big['runs']}-run campaign: **{ext:.0f} s** (target < "
        f"{BIG_TARGET:.0f} s: {'met' if ext < BIG_TARGET else 'missed'}).",
        "",
        f"The {big['runs']}-run campaign (seed 0, every uncertain input drawn): "
        f"{big['meets_every_target']:.1%} of runs meet every step target ("
        + ", ".join(f"{k} {v:.1%}" for k, v in big["meets_each_target"].items())
        + "); "
        f"{big['completed']} completed, {big['failed']} failed. Worst: final error "
        f"{w['final_error']['value'] * 1e6:.3g} um (run {w['final_error']['run']}), settling "
        f"{w['settling']['value']:.3f} s, overshoot {w['overshoot']['value'] * 100:.3g} %, "
        f"min pressure {w['min_pressure']['value'] / 1e5:.3g} bar (run "
        f"{w['min_pressure']['run']}), peak pressure {w['peak_pressure']['value'] / 1e5:.3g} bar.",
        "",
    ]
    if "rig_single" in data:
        lines += _rig_markdown(data)
    return lines


def _rig_markdown(data: dict[str, Any]) -> list[str]:
    s, big = data["rig_single"], data["rig_big"]
    ok = "met" if min(s["compiled_s"], s["compiled_cpu_s"]) <= RIG_RUN_TARGET else "missed"
    lines = [
        f"Under the `rig` preset (1 kHz, {s['samples']} samples): one {s['t_end']:g} s run of "
        f"`{DESIGN}`, compiled sampled loop (`nhm_sym.sim.compiled_sampled`): "
        f"**{s['compiled_s'] * 1e3:.0f} ms** wall, {s['compiled_cpu_s'] * 1e3:.0f} ms CPU "
        f"(median of {s['reps']}; target <= {RIG_RUN_TARGET * 1e3:.0f} ms: {ok}); the Python "
        f"sampled loop of the same run: {s['python_s'] * 1e3:.0f} ms wall, "
        f"{s['python_cpu_s'] * 1e3:.0f} ms CPU; ratio (same process, back to back) "
        f"**{s['ratio']:.1f}x**; backend `{s['backend']}`, trajectories identical: "
        f"{'yes' if s['identical'] else 'no'}. Compiling the loop once: "
        f"{s['build_or_load_s']:.1f} s (or loading it from the cache).",
        "",
        "| scenario | workers | runs | wall (s) | runs/s | runs/s/core | target >= 10/s/core |",
        "|---|---:|---:|---:|---:|---:|---|",
    ]
    for r in data["rig_scaling"] + [big]:
        met = "met" if r["runs_per_s_per_core"] >= RIG_RATE_TARGET else "missed"
        rate, per_core = r["runs_per_s"], r["runs_per_s_per_core"]
        lines.append(f"| rig | {r['workers']} | {r['runs']} | {r['wall_s']:.1f} | "
                     f"{rate:.2f} | {per_core:.2f} | {met} |")  # fmt: skip
    ext = big["extrapolated_10000_s"]
    lines += [
        "",
        f"10,000 rig runs on 2 workers, extrapolated from the {big['runs']}-run campaign: "
        f"**{ext:.0f} s** (target < {RIG_BIG_TARGET:.0f} s: "
        f"{'met' if ext < RIG_BIG_TARGET else 'missed'}). The {big['runs']}-run rig campaign: "
        f"{big['meets_every_target']:.1%} of runs meet every step target ("
        + ", ".join(f"{k} {v:.1%}" for k, v in big["meets_each_target"].items())
        + f"); {big['completed']} completed, {big['failed']} failed.",
        "",
    ]
    return lines

"""The compiled ideal loop and the Monte Carlo campaign: wall time of one run, throughput
over 1 and 2 workers (campaign overhead included: cluster start, chunking, collection),
and a 10,000-run ideal campaign of the complete system (``ours`` on its LuGre plant); the
same under the ``rig`` preset for the rig design of the complete system (``ours_rig``):
one run of the compiled sampled loop with its ROS2 interval (what the campaigns run) and
with its CVODES interval, against the Python sampled loop (ratios measured in the same
process, back to back), the rig campaign's throughput on 1 and 2 workers and a
10,000-run rig campaign.

Measured, never asserted. The machine is shared: its load average is recorded with the
numbers (a load above the core count slows every row).
"""

from __future__ import annotations

import os
import statistics
import time
from dataclasses import replace
from typing import Any
from unittest import mock

import numpy as np

from nhm_sym import sim
from nhm_sym.experiments import campaign as cp
from nhm_sym.experiments import campaign_table as ct
from nhm_sym.experiments.runs import STEP, TARGET_CASE
from nhm_sym.params import Parameters
from nhm_sym.sim.compiled.continuous import compile_continuous
from nhm_sym.sim.compiled.sampled import compile_sampled

__all__ = ["DESIGN", "measure", "markdown"]

DESIGN = "ours"
"""The complete system: our full design on the full LuGre plant."""
RIG_DESIGN = "ours_rig"
"""The complete system on the rig: our rig design of it, on the full LuGre plant."""
BIG_RUNS = 10_000
"""The large campaigns' runs (issue 17), run in full, not extrapolated."""
SCALING_RUNS = 2000
"""Ideal runs of the 1- and 2-worker rows: a cluster's start (a few seconds) is then a
small part of each row, as in any campaign worth a cluster."""
RIG_SCALING_RUNS = 400
"""Rig runs of the 1- and 2-worker rows (a rig run costs several ideal ones)."""
HEAP_RUNS = 400
"""Ideal runs of each side of the worker-environment A/B (one worker)."""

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


def _timed(fn: Any, reps: int) -> tuple[float, float, Any]:
    """Median wall and CPU seconds of ``reps`` calls of ``fn``, and its last result."""
    wall, cpu = [], []
    out = None
    for _ in range(reps):
        t0, c0 = time.perf_counter(), time.process_time()
        out = fn()
        wall.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    return statistics.median(wall), statistics.median(cpu), out


def _rig_single(t_end: float, reps: int) -> dict[str, Any]:
    """One rig run of the complete system: the compiled loop (ROS2, CVODES), the Python one."""
    plant = sim.designs()[RIG_DESIGN].plants[0]
    base = replace(sim.SCENARIOS["rig"], t_end=t_end, spool_limit=Parameters().xv_max,
                   progress=False)  # fmt: skip
    ros2 = replace(base, interval_integrator="ros2")
    t0 = time.perf_counter()
    compile_sampled(sim.prepare(plant, RIG_DESIGN, STEP, ros2))
    first = time.perf_counter() - t0
    compile_sampled(sim.prepare(plant, RIG_DESIGN, STEP, base))

    def run(sc: sim.Scenario) -> Any:
        return sim.simulate(plant, RIG_DESIGN, STEP, sc, backend="compiled", **TARGET_CASE)

    r_wall, r_cpu, r = _timed(lambda: run(ros2), reps)
    c_wall, c_cpu, c = _timed(lambda: run(base), reps)
    p_wall, p_cpu, p = _timed(
        lambda: sim.simulate(plant, RIG_DESIGN, STEP, base, backend="python", **TARGET_CASE), 1
    )
    same = all(np.array_equal(getattr(p, k), getattr(c, k))
               for k in ("t", "states", "estimates", "inputs"))  # fmt: skip
    return {
        "design": RIG_DESIGN, "t_end": t_end, "reps": reps, "build_or_load_s": first,
        "ros2_s": r_wall, "ros2_cpu_s": r_cpu, "compiled_s": c_wall, "compiled_cpu_s": c_cpu,
        "python_s": p_wall, "python_cpu_s": p_cpu, "ratio": p_cpu / c_cpu,
        "ros2_ratio": c_cpu / r_cpu, "backend": r.meta.get("backend"),
        "identical": same, "samples": len(r.t),
    }  # fmt: skip


def _single(t_end: float, reps: int) -> dict[str, Any]:
    plant = sim.designs()[DESIGN].plants[0]
    scenario = sim.Scenario(t_end=t_end, spool_limit=Parameters().xv_max, progress=False)
    t0 = time.perf_counter()
    compile_continuous(sim.prepare(plant, DESIGN, STEP, scenario))
    first = time.perf_counter() - t0  # compile (cache miss) or load (cache hit)
    total, cpu, integ, setup = [], [], [], []
    for _ in range(reps):
        t0, c0 = time.perf_counter(), time.process_time()
        r = sim.simulate(plant, DESIGN, STEP, scenario, backend="compiled", **TARGET_CASE)
        total.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
        integ.append(r.stats.wall_time)
        setup.append(r.stats.setup_time)
    compile_continuous(sim.prepare(plant, DESIGN, STEP, scenario), "cvodes")
    cv_wall, cv_cpu, cv = _timed(
        lambda: sim.simulate(
            plant, DESIGN, STEP, scenario, backend="compiled", integrator="cvodes", **TARGET_CASE
        ),
        max(3, reps // 3),
    )
    t0 = time.perf_counter()
    ref = sim.simulate(plant, DESIGN, STEP, scenario, **TARGET_CASE)
    ref_wall = time.perf_counter() - t0
    return {
        "t_end": t_end, "reps": reps, "build_or_load_s": first, "integrator": r.meta["method"],
        "cvodes_s": cv_wall, "cvodes_cpu_s": cv_cpu,
        "cvodes_integration_s": cv.stats.wall_time, "cvodes_rhs": cv.stats.rhs_evaluations,
        "total_s": statistics.median(total), "cpu_s": statistics.median(cpu),
        "integration_s": statistics.median(integ),
        "setup_s": statistics.median(setup), "rhs_evaluations": r.stats.rhs_evaluations,
        "jacobian_evaluations": r.stats.jacobian_evaluations,
        "reference_lsoda_s": ref_wall, "reference_rhs_evaluations": ref.stats.rhs_evaluations,
    }  # fmt: skip


def _campaign(runs: int, workers: int, t_end: float, scenario: str = "ideal") -> dict[str, Any]:
    design = RIG_DESIGN if scenario == "rig" else DESIGN
    c = cp.campaign(design, runs, seed=0, scenario=scenario, t_end=t_end, workers=workers,
                    progress=False)  # fmt: skip
    rows = c.rows
    worst = ct.worst_cases(rows)
    checks = [cp.target_checks(r, r.get("ps", Parameters().ps), scenario) for r in rows]
    return {
        "design": design, "runs": runs, "workers": workers, "t_end": t_end, "wall_s": c.wall_time,
        "runs_per_s": runs / c.wall_time, "runs_per_s_per_core": runs / c.wall_time / workers,
        "meets_every_target": sum(bool(r["meets_targets"]) for r in rows) / runs,
        "meets_each_target": {k: sum(ch[k] for ch in checks) / runs for k in checks[0]},
        "completed": sum(bool(r["completed"]) for r in rows),
        "failed": sum(bool(r["error"]) for r in rows),
        "worst": {m: {"value": float(r[m]), "run": int(r["run"])} for m, r in worst.items()},
    }  # fmt: skip


def _heap_ab(runs: int, t_end: float, rounds: int) -> dict[str, Any]:
    """One worker's campaign with :data:`~nhm_sym.experiments.campaign.WORKER_ENVIRON` and
    without it (Dask's own worker environment), alternated ``rounds`` times; the best wall
    of each."""
    saved = dict(cp.WORKER_ENVIRON)
    walls: dict[str, list[float]] = {"with": [], "without": []}
    for _ in range(rounds):
        for side in ("without", "with"):
            for k in saved:  # Dask's nanny copies them into this process: not inherited
                os.environ.pop(k, None)
            with mock.patch.dict(cp.WORKER_ENVIRON, {} if side == "without" else saved,
                                 clear=True):  # fmt: skip
                c = cp.campaign(DESIGN, runs, seed=0, t_end=t_end, workers=1, progress=False)
            walls[side].append(c.wall_time)
    best = {k: min(v) for k, v in walls.items()}
    return {"runs": runs, "rounds": rounds, "environ": saved, "with_s": best["with"],
            "without_s": best["without"], "ratio": best["without"] / best["with"]}  # fmt: skip


def measure(quick: bool) -> dict[str, Any]:
    """Every row; ``quick``: short runs, few of them (the smoke run)."""
    t_end = 0.3 if quick else 3.0
    load0 = os.getloadavg()[0]
    out: dict[str, Any] = {"single": _single(t_end, 3 if quick else 10)}
    n = 8 if quick else SCALING_RUNS
    out["scaling"] = [_campaign(n, w, t_end) for w in (1, 2)]
    out["heap"] = _heap_ab(4 if quick else HEAP_RUNS, t_end, 1 if quick else 2)
    # the smoke run's big row would run the two-worker scaling row's code again (only more
    # runs): that row stands for it, as the rig's one campaign stands for its rows below
    out["big"] = dict(out["scaling"][1]) if quick else _campaign(BIG_RUNS, 2, t_end)
    out["rig_single"] = _rig_single(t_end, 2 if quick else 5)
    if quick:  # one small rig campaign stands for every row: the smoke run stays short
        out["rig_scaling"] = [_campaign(4, 2, t_end, "rig")]
        out["rig_big"] = dict(out["rig_scaling"][0])
    else:
        out["rig_scaling"] = [_campaign(RIG_SCALING_RUNS, w, t_end, "rig") for w in (1, 2)]
        out["rig_big"] = _campaign(BIG_RUNS, 2, t_end, "rig")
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
        f"loop ({s.get('integrator', 'cvodes').upper()}): **{s['total_s'] * 1e3:.1f} ms** wall "
        f"(integration {s['integration_s'] * 1e3:.1f}"
        f" ms, {s['rhs_evaluations']} RHS and {s['jacobian_evaluations']} Jacobian "
        f"evaluations; start {s['setup_s'] * 1e3:.0f} ms), median of {s['reps']}; its CPU "
        f"time (what an idle core would take, the load's share aside): "
        f"**{s['cpu_s'] * 1e3:.0f} ms**; target <= {RUN_TARGET * 1e3:.0f} ms: "
        f"{'met' if min(s['total_s'], s['cpu_s']) <= RUN_TARGET else 'missed'}. "
        f"`nhm_sym.simulate` (LSODA) of the same run: {s['reference_lsoda_s'] * 1e3:.0f} ms "
        f"({s['reference_rhs_evaluations']} RHS evaluations). "
        + (
            f"The same loop under CVODES (`integrator='cvodes'`): {s['cvodes_s'] * 1e3:.0f} ms "
            f"(integration {s['cvodes_integration_s'] * 1e3:.0f} ms, {s['cvodes_rhs']} RHS "
            f"evaluations; CPU ratio {s['cvodes_cpu_s'] / s['cpu_s']:.1f}). "
            if "cvodes_s" in s
            else ""
        )
        + "Compiling the loop once: "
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
    wall = big["wall_s"]
    w = big["worst"]
    lines += [
        "",
        f"Campaign walls include starting the local cluster. {big['runs']:,} ideal runs on "
        f"{big['workers']} workers: **{wall:.0f} s** (target for 10,000 < {BIG_TARGET:.0f} "
        f"s: {'met' if wall * 10000 / big['runs'] < BIG_TARGET else 'missed'}).",
        "",
        *_heap_markdown(data),
        f"The {big['runs']}-run campaign (seed 0, every uncertain input drawn): "
        f"{big['meets_every_target']:.1%} of runs meet every step target ("
        + ", ".join(f"{k} {v:.1%}" for k, v in big["meets_each_target"].items())
        + "); "
        f"{big['completed']} completed, {big['failed']} failed. Worst: final error "
        f"{w['final_error']['value'] * 1e6:.3g} um (run {w['final_error']['run']}), settling "
        f"{w['settling']['value']:.3f} s, overshoot {w['overshoot']['value'] * 100:.3g} %, "
        f"min pressure {w['min_pressure']['value'] / 1e5:.3g} bar (run "
        f"{w['min_pressure']['run']}), peak pressure {w['peak_pressure']['value'] / 1e5:.3g} bar"
        + (
            f"; over the last second, pressure ripple {w['ripple']['value'] / 1e5:.3g} bar (run "
            f"{w['ripple']['run']}), spool jitter {w['jitter_std']['value'] * 1e6:.3g} um (run "
            f"{w['jitter_std']['run']})."
            if "ripple" in w
            else "."
        ),
        "",
    ]
    if "rig_single" in data:
        lines += _rig_markdown(data)
    return lines


def _heap_markdown(data: dict[str, Any]) -> list[str]:
    if "heap" not in data:
        return []
    h = data["heap"]
    env = ", ".join(f"`{k}={v}`" for k, v in h["environ"].items())
    return [
        f"The local workers' environment ({env}, `campaign.WORKER_ENVIRON`): {h['runs']} "
        f"ideal runs on one worker took {h['with_s']:.2f} s with it and {h['without_s']:.2f} s "
        f"in Dask's own worker environment (best of {h['rounds']} each, alternated): "
        f"{h['ratio']:.2f}x.",
        "",
    ]


def _rig_markdown(data: dict[str, Any]) -> list[str]:
    s, big = data["rig_single"], data["rig_big"]
    best = min(s["ros2_s"], s["ros2_cpu_s"])
    ok = "met" if best <= RIG_RUN_TARGET else "missed"
    lines = [
        f"Under the `rig` preset (1 kHz, {s['samples']} samples): one {s['t_end']:g} s run of "
        f"`{s['design']}` (target case), compiled sampled loop with the ROS2 interval (what "
        f"the campaigns run): **{s['ros2_s'] * 1e3:.0f} ms** wall, "
        f"{s['ros2_cpu_s'] * 1e3:.0f} ms CPU (median of {s['reps']}; target <= "
        f"{RIG_RUN_TARGET * 1e3:.0f} ms: {ok}; backend `{s['backend']}`). With the CVODES "
        f"interval: {s['compiled_s'] * 1e3:.0f} ms wall, {s['compiled_cpu_s'] * 1e3:.0f} ms "
        f"CPU ({s['ros2_ratio']:.1f}x ROS2's CPU); the Python sampled loop: "
        f"{s['python_s'] * 1e3:.0f} ms wall, {s['python_cpu_s'] * 1e3:.0f} ms CPU "
        f"({s['ratio']:.1f}x the compiled CVODES loop's; trajectories identical: "
        f"{'yes' if s['identical'] else 'no'}). Compiling the ROS2 loop once: "
        f"{s['build_or_load_s']:.1f} s (or loading it from the cache).",
        "",
        "| scenario | design | workers | runs | wall (s) | runs/s | runs/s/core "
        "| target >= 10/s/core |",
        "|---|---|---:|---:|---:|---:|---:|---|",
    ]
    for r in data["rig_scaling"] + [big]:
        met = "met" if r["runs_per_s_per_core"] >= RIG_RATE_TARGET else "missed"
        rate, per_core = r["runs_per_s"], r["runs_per_s_per_core"]
        lines.append(f"| rig | {r.get('design', DESIGN)} | {r['workers']} | {r['runs']} | "
                     f"{r['wall_s']:.1f} | {rate:.2f} | {per_core:.2f} | {met} |")  # fmt: skip
    wall = big["wall_s"]
    w = big["worst"]
    lines += [
        "",
        f"{big['runs']:,} rig runs on {big['workers']} workers: **{wall:.0f} s** (target for "
        f"10,000 < {RIG_BIG_TARGET:.0f} s: "
        f"{'met' if wall * 10000 / big['runs'] < RIG_BIG_TARGET else 'missed'}). The "
        f"{big['runs']}-run rig campaign: {big['meets_every_target']:.1%} of runs meet every "
        "rig target ("
        + ", ".join(f"{k} {v:.1%}" for k, v in big["meets_each_target"].items())
        + f"); {big['completed']} completed, {big['failed']} failed. Worst: final error "
        f"{w['final_error']['value'] * 1e6:.3g} um (run {w['final_error']['run']}), peak "
        f"error {w['peak_error']['value'] * 1e3:.3g} mm (run {w['peak_error']['run']}), min "
        f"pressure {w['min_pressure']['value'] / 1e5:.3g} bar (run "
        f"{w['min_pressure']['run']}).",
        "",
    ]
    return lines

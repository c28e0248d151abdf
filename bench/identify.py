"""Identification on the complete system: speed, recovery of a known truth, designed experiment.

Run as ``.venv/bin/python bench/identify.py`` (minutes; ``--quick`` for a smoke run). Writes
``bench/identify_results.json`` and ``bench/IDENTIFY.md``. Nothing is asserted here: the
tests (``tests/test_identify.py``, ``tests/test_experiment.py``) check correctness on short
logs; this measures what a user's 10 s log costs and gives.

- **speed**: a 10 s log at 1 kHz of the complete system (``full_lugre``: 16 states, 13
  unknowns) identified, wall and CPU seconds of the process (the machine is shared: CPU time
  is what one core spends);
- **recovery**: for the two example rigs, a truth off nominal (bulk modulus -25 %, Coulomb
  friction +30 %, leakage +40 %, the valve's bandwidth -12.5 %, i.e. 70 Hz on the paper's
  80 Hz valve, and a 0.3 bar offset on the p1 sensor), logged by the product's sampled rig
  loop playing the rig's designed experiment, over several noise seeds: the estimate and
  standard error of the first seed, and over the seeds the median and worst of
  ``|estimate - truth| / std error``;
- **experiment**: expected standard errors (before the experiment, rig file's model) of the
  designed experiment and of the plain step sequence, and those identify achieves on the
  truth's logs of each.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:  # run as a script
    sys.path.insert(0, str(ROOT))

from nhm_sym.identify.estimate import IdentifyError  # noqa: E402
from nhm_sym.identify.experiment import design_experiment, step_sequence  # noqa: E402
from nhm_sym.identify.model import rig_model  # noqa: E402
from nhm_sym.identify.run import identify  # noqa: E402
from nhm_sym.identify.synthetic import rig_log  # noqa: E402
from nhm_sym.rig import Rig, load_rig  # noqa: E402

RESULTS = ROOT / "bench" / "identify_results.json"
MARKDOWN = ROOT / "bench" / "IDENTIFY.md"
RIGS = ("paper_rig.toml", "compact_rig.toml")
SEEDS = (1,)
INTERVAL = "ros2"
"""The truth loop's plant between samples: the fixed-step ROS2 the campaigns run (its error
is far below the sensors' noise, scenario.FIXED_STEP); the tests use CVODES on short logs."""
LENGTH_S = 10.0
TOLERANCE = {
    "beta_Pa": 0.05,
    "C1_N": 0.05,
    "C2_N": 0.05,
    "c1_m3_per_s_Pa": 0.05,
    "c2_m3_per_s_Pa": 0.05,
    "bandwidth_Hz": 0.05,
    "damping": 0.05,
    "D1_N_s_per_m": 0.15,
    "D2_N_s_per_m": 0.15,
}
"""The tests' tolerances (tests/test_identify.py says why): a fraction of the truth; an
offset within 5e3 Pa (0.05 bar)."""
OFFSET_TOLERANCE = 5.0e3

SPEED_LIMIT_S = 60.0
"""The issue's limit: a 10 s log of the complete system in at most 60 s on one core."""


def truth_of(rig: Rig) -> Rig:
    """The bench's truth: the rig off nominal as the module docstring says."""
    p = rig.params
    return rig.with_values({
        "beta_Pa": 0.75 * p.beta, "C1_N": 1.3 * p.C1, "C2_N": 1.3 * p.C2,
        "c1_m3_per_s_Pa": 1.4 * p.c1, "c2_m3_per_s_Pa": 1.4 * p.c2,
        "bandwidth_Hz": 0.875 * p.f_v, "p1_offset_Pa": 0.3e5,
    })  # fmt: skip


def timed_identify(rig: Rig, truth: Rig, reference: Any, seed: int) -> tuple[Any, float, float]:
    log = rig_log(truth, reference, LENGTH_S, seed=seed, interval=INTERVAL)
    wall, cpu = time.perf_counter(), time.process_time()
    ident = identify(rig_model(rig), log)
    return ident, time.perf_counter() - wall, time.process_time() - cpu


def _run(rig: Rig, truth: Rig, reference: Any, seed: int) -> dict[str, Any]:
    """One identification, or the error it ended with (recorded, not hidden)."""
    try:
        ident, wall, cpu = timed_identify(rig, truth, reference, seed)
    except IdentifyError as err:
        return {"seed": seed, "error": str(err)}
    est = ident.estimate
    return {"seed": seed, "wall_s": wall, "cpu_s": cpu, "iterations": est.iterations,
            "theta": est.theta.tolist(), "se": est.std_error.tolist(),
            "identified": list(est.identified), "why": est.why, "nrmse": est.nrmse,
            "variance_factor": est.variance_factor}  # fmt: skip


def bench_rig(name: str, seeds: tuple[int, ...], candidates: int) -> dict[str, Any]:
    rig = load_rig(ROOT / "examples" / name)
    truth = truth_of(rig)
    plan = design_experiment(rig, LENGTH_S, candidates=candidates, seed=0)
    steps = [_run(rig, truth, step_sequence(LENGTH_S), seed) for seed in seeds]
    designed = _run(rig, truth, plan.designed.reference, seeds[0])
    keys = list(plan.unknown)
    return {
        "rig": name, "unknown": keys, "units": list(plan.units),
        "truth": [truth.value(k) for k in keys], "nominal": [rig.value(k) for k in keys],
        "runs": steps, "designed_run": designed,
        "expected_designed": plan.designed.std_error.tolist(),
        "expected_steps": plan.steps.std_error.tolist(),
        "expected_identified_designed": list(plan.designed.identified),
        "expected_identified_steps": list(plan.steps.identified),
        "reference": {"times": list(plan.designed.reference.times),
                      "levels": list(plan.designed.reference.levels)},
    }  # fmt: skip


def _g(v: float) -> str:
    return "inf" if not np.isfinite(v) else f"{v:.4g}"


def markdown(results: list[dict[str, Any]]) -> str:
    out = ["# Identification benchmark", "",
           "Written by `bench/identify.py`; do not edit, rerun. Complete system "
           f"(`full_lugre`, 13 unknowns), {LENGTH_S:g} s logs at the rig's 1 kHz from the "
           f"product's sampled rig loop ({INTERVAL} between samples), the truth off nominal "
           "(bench/identify.py says how). Recovery on the plain step sequence's log; the "
           "designed experiment's log identified once more for its achieved standard errors.",
           ""]  # fmt: skip
    for r in results:
        ok_runs = [run for run in r["runs"] if "error" not in run]
        out += [f"## {r['rig']}", ""]
        for run in r["runs"] + [r["designed_run"]]:
            if "error" in run:
                out.append(f"- seed {run['seed']}: **{run['error']}**")
        if not ok_runs:
            out.append("")
            continue
        first = ok_runs[0]
        cpus = [run["cpu_s"] for run in ok_runs]
        walls = [run["wall_s"] for run in ok_runs]
        verdict = "met" if max(cpus) <= SPEED_LIMIT_S else "**missed**"
        out += [f"Speed (steps log): CPU {max(cpus):.1f} s (limit {SPEED_LIMIT_S:g} s: "
                f"{verdict}), wall {max(walls):.1f} s on the shared machine, IPOPT iterations "
                f"{[run['iterations'] for run in ok_runs]}.", "",
                "| unknown | truth | estimate | std error | tolerance | |est - truth|/se | "
                "within 3 se and tolerance | identified |",
                "| :--- | ---: | ---: | ---: | ---: | ---: | :--- | :--- |"]  # fmt: skip
        for i, k in enumerate(r["unknown"]):
            err = abs(first["theta"][i] - r["truth"][i])
            se = first["se"][i]
            tol = OFFSET_TOLERANCE if k.endswith("_offset_Pa") else TOLERANCE.get(k, 0.05) * abs(
                r["truth"][i])
            ok = first["identified"][i]
            est = _g(first["theta"][i]) if ok else "(not identified)"
            within = ("yes" if err <= tol and err <= 3 * se else "**no**") if ok else "-"
            z = f"{err / se:.2f}" if ok else "-"
            why = "yes" if ok else first["why"].get(k, "no")
            out.append(f"| {k} | {_g(r['truth'][i])} | {est} | {_g(se)} | {_g(tol)} | {z} | "
                       f"{within} | {why} |")  # fmt: skip
        d = r["designed_run"]
        out += ["", "Standard errors expected (rig file's model, before the experiment) and "
                    "achieved (identify on the truth's log):", "",
                "| unknown | expected, designed | achieved, designed | expected, steps | "
                "achieved, steps |", "| :--- | ---: | ---: | ---: | ---: |"]  # fmt: skip

        def cell(v: float, ok: bool) -> str:
            return _g(v) + ("" if ok else " *")

        for i, k in enumerate(r["unknown"]):
            ach_d = cell(d["se"][i], d["identified"][i]) if "error" not in d else "no estimate"
            out.append(f"| {k} | {cell(r['expected_designed'][i], r['expected_identified_designed'][i])} | "  # noqa: E501
                       f"{ach_d} | "
                       f"{cell(r['expected_steps'][i], r['expected_identified_steps'][i])} | "
                       f"{cell(first['se'][i], first['identified'][i])} |")
        out += ["", "`*`: not identified (standard error above half the prior's, or a "
                    "correlation above 0.95).", ""]  # fmt: skip
    return "\n".join(out)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="one rig, one seed, one candidate")
    parser.add_argument("rigs", nargs="*", help="example rig files (default both), each then "
                        "into bench/identify_<rig>.json and bench/IDENTIFY_<rig>.md")
    args = parser.parse_args()
    rigs = tuple(args.rigs) or (RIGS[:1] if args.quick else RIGS)
    global RESULTS, MARKDOWN
    if args.rigs:
        stem = "_".join(Path(r).stem for r in rigs)
        RESULTS = ROOT / "bench" / f"identify_{stem}.json"
        MARKDOWN = ROOT / "bench" / f"IDENTIFY_{stem}.md"
    seeds = SEEDS[:1] if args.quick else SEEDS
    results = []
    for name in rigs:  # written after each rig: a long run keeps what it has
        results.append(bench_rig(name, seeds, 1 if args.quick else 2))
        if not args.quick:
            RESULTS.write_text(json.dumps(results, indent=2) + "\n")
            MARKDOWN.write_text(markdown(results))
        print(markdown(results[-1:]), flush=True)


if __name__ == "__main__":
    main()

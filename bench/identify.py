"""Identification on the complete system: speed, recovery of a known truth, designed experiment.

Run as ``.venv/bin/python bench/identify.py`` (tens of minutes; ``--quick`` for a smoke run
on one rig and one seed, nothing written). ``bench/identify.py RIG`` runs one example rig
into ``bench/identify_<rig>.json`` (two rigs can run in two processes);
``bench/identify.py --markdown`` writes ``bench/IDENTIFY.md`` from the JSON files of both.
Nothing is asserted here: the tests (``tests/test_identify.py``, ``tests/test_experiment.py``)
check correctness on short logs; this measures what a user's 10 s log costs and gives.

- **recovery**: for the two example rigs, a truth off nominal (bulk modulus -25 %, Coulomb
  friction +30 %, leakage +40 %, the valve's bandwidth -12.5 %, i.e. 70 Hz on the paper's
  80 Hz valve and 26.25 Hz on the compact rig's 30 Hz one, and a 0.3 bar offset on the p1
  sensor), logged by the product's sampled rig loop playing the rig's designed experiment
  (``excite``), over :data:`SEEDS` noise seeds: the estimate and standard error of the first
  seed, and over the seeds the median and worst of ``|estimate - truth| / std error``;
- **speed**: CPU seconds (``time.process_time``: the machine is shared, wall time is not
  one core's) of each of those identifications, median and worst, and where they go
  (IPOPT's evaluations of the model and its derivatives, its own linear algebra, the
  statistics afterwards);
- **experiment**: expected standard errors (before the experiment, rig file's model) of the
  designed experiment and of the plain step sequence, and those identify achieves on the
  truth's logs of each (first seed).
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

from nhm_sym.errors import IdentifyError  # noqa: E402
from nhm_sym.identify.experiment import design_experiment, step_sequence  # noqa: E402
from nhm_sym.identify.model import rig_model  # noqa: E402
from nhm_sym.identify.run import identify  # noqa: E402
from nhm_sym.identify.synthetic import rig_log  # noqa: E402
from nhm_sym.rig import Rig, load_rig  # noqa: E402

MARKDOWN = ROOT / "bench" / "IDENTIFY.md"
RIGS = ("paper_rig.toml", "compact_rig.toml")
SEEDS = (1, 2, 3)
INTERVAL = "cvodes"
"""The truth loop's plant between samples: CVODES at its tight tolerances. Not the campaigns'
fixed-step ROS2: its error is far below the sensors' noise but not below the standard errors
of a 10 s log (a few thousandths of the noise), so against it a correct estimator would
look biased."""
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
            "whiteness": est.whiteness, "variance_factor": est.variance_factor,
            "timings": est.timings}  # fmt: skip


def bench_rig(name: str, seeds: tuple[int, ...], candidates: int) -> dict[str, Any]:
    rig = load_rig(ROOT / "examples" / name)
    truth = truth_of(rig)
    plan = design_experiment(rig, LENGTH_S, candidates=candidates, seed=0)
    designed = [_run(rig, truth, plan.designed.reference, seed) for seed in seeds]
    steps = _run(rig, truth, step_sequence(LENGTH_S), seeds[0])
    keys = list(plan.unknown)
    return {
        "rig": name, "unknown": keys, "units": list(plan.units),
        "truth": [truth.value(k) for k in keys], "nominal": [rig.value(k) for k in keys],
        "runs": designed, "steps_run": steps,
        "expected_designed": plan.designed.std_error.tolist(),
        "expected_steps": plan.steps.std_error.tolist(),
        "expected_identified_designed": list(plan.designed.identified),
        "expected_identified_steps": list(plan.steps.identified),
        "reference": {"times": list(plan.designed.reference.times),
                      "levels": list(plan.designed.reference.levels)},
    }  # fmt: skip


def tolerance_of(key: str, truth: float) -> float:
    """The tests' tolerance of an identified estimate (tests/test_identify.py says why)."""
    return OFFSET_TOLERANCE if key.endswith("_offset_Pa") else TOLERANCE[key] * abs(truth)


def _g(v: float) -> str:
    return "inf" if not np.isfinite(v) else f"{v:.4g}"


def markdown(results: list[dict[str, Any]]) -> str:
    out = ["# Identification benchmark", "",
           "Written by `bench/identify.py`; do not edit, rerun. Complete system "
           f"(`full_lugre`, 13 unknowns), {LENGTH_S:g} s logs at the rig's 1 kHz from the "
           f"product's sampled rig loop ({INTERVAL} between samples), the truth off nominal "
           "(bench/identify.py says how). Recovery on the designed experiment's log over "
           f"{len(SEEDS)} noise seeds; the plain step sequence's log identified once more "
           "for its achieved standard errors. CPU time by `time.process_time` (the machine "
           "is shared with other work: wall time is not one core's).", ""]  # fmt: skip
    for r in results:
        ok_runs = [run for run in r["runs"] if "error" not in run]
        out += [f"## {r['rig']}", ""]
        for run in r["runs"] + [r["steps_run"]]:
            if "error" in run:
                out.append(f"- seed {run['seed']}: **{run['error']}**")
        if len(ok_runs) < len(r["runs"]) or "error" in r["steps_run"]:
            out.append("")
        if not ok_runs:
            out.append("")
            continue
        first = ok_runs[0]
        cpus = [run["cpu_s"] for run in ok_runs]
        verdict = "met" if max(cpus) <= SPEED_LIMIT_S else "**missed**"
        stages: dict[str, list[float]] = {}
        for run in ok_runs:
            for k, v in run["timings"].items():
                stages.setdefault(k, []).append(v)
        where = ", ".join(f"{k} {np.median(v):.1f} s" for k, v in sorted(
            stages.items(), key=lambda kv: -float(np.median(kv[1]))))  # fmt: skip
        out += [f"Speed over {len(ok_runs)} seeds: CPU {np.median(cpus):.1f} s median, "
                f"{max(cpus):.1f} s worst (limit {SPEED_LIMIT_S:g} s: {verdict}); IPOPT "
                f"iterations {[run['iterations'] for run in ok_runs]}; where the CPU goes "
                f"(median): {where}.", "",
                "| unknown | truth | estimate (seed 1) | std error | tolerance | "
                "\\|est - truth\\|/se median, worst | within 3 se and tolerance, all seeds | "
                "identified |",
                "| :--- | ---: | ---: | ---: | ---: | ---: | :--- | :--- |"]  # fmt: skip
        for i, k in enumerate(r["unknown"]):
            truth = r["truth"][i]
            tol = tolerance_of(k, truth)
            ok = all(run["identified"][i] for run in ok_runs)
            zs = [abs(run["theta"][i] - truth) / run["se"][i] for run in ok_runs]
            errs = [abs(run["theta"][i] - truth) for run in ok_runs]
            est = _g(first["theta"][i]) if first["identified"][i] else "(not identified)"
            if ok:
                z = f"{np.median(zs):.2f}, {max(zs):.2f}"
                within = "yes" if max(zs) <= 3 and max(errs) <= tol else "**no**"
                why = "yes"
            else:
                z, within = "-", "-"
                why = next((run["why"][k] for run in ok_runs if k in run["why"]), "no")
            out.append(f"| {k} | {_g(truth)} | {est} | {_g(first['se'][i])} | {_g(tol)} | "
                       f"{z} | {within} | {why} |")  # fmt: skip
        s_run = r["steps_run"]
        out += ["", "Designed experiment vs plain step sequence: standard errors expected "
                    "(rig file's model, before the experiment) and achieved (identify on the "
                    "truth's log, seed 1).", "",
                "| unknown | expected, designed | achieved, designed | expected, steps | "
                "achieved, steps |", "| :--- | ---: | ---: | ---: | ---: |"]  # fmt: skip

        def cell(v: float, ok: bool) -> str:
            return _g(v) + ("" if ok else " *")

        for i, k in enumerate(r["unknown"]):
            ach_s = (cell(s_run["se"][i], s_run["identified"][i]) if "error" not in s_run
                     else "no estimate")  # fmt: skip
            exp_d = cell(r["expected_designed"][i], r["expected_identified_designed"][i])
            exp_s = cell(r["expected_steps"][i], r["expected_identified_steps"][i])
            out.append(f"| {k} | {exp_d} | {cell(first['se'][i], first['identified'][i])} | "
                       f"{exp_s} | {ach_s} |")  # fmt: skip
        out += ["", "`*`: not identified (standard error above half the prior's, or a "
                    "correlation above 0.95).", ""]  # fmt: skip
    return "\n".join(out)


def _json(name: str) -> Path:
    return ROOT / "bench" / f"identify_{Path(name).stem}.json"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true",
                        help="one rig, one seed, one candidate; nothing written")  # fmt: skip
    parser.add_argument("--markdown", action="store_true",
                        help="only write bench/IDENTIFY.md from the rigs' JSON files")  # fmt: skip
    parser.add_argument("rigs", nargs="*", help="example rig files (default both), each "
                        "into bench/identify_<rig>.json")  # fmt: skip
    args = parser.parse_args()
    if not args.markdown:
        rigs = tuple(args.rigs) or (RIGS[:1] if args.quick else RIGS)
        for name in rigs:  # written after each rig: a long run keeps what it has
            result = bench_rig(name, SEEDS[:1] if args.quick else SEEDS, 1 if args.quick else 2)
            if not args.quick:
                _json(name).write_text(json.dumps(result, indent=2) + "\n")
            print(markdown([result]), flush=True)
        if args.quick or args.rigs:
            return
    results = [json.loads(_json(n).read_text()) for n in RIGS if _json(n).exists()]
    MARKDOWN.write_text(markdown(results))


if __name__ == "__main__":
    main()

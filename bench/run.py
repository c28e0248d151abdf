"""``make bench``: how fast the generated code runs and how fast it is generated, in one run.

A plain timing harness rather than pytest-benchmark: the numbers that matter are
timed inside C (``bench/loop.c``, where no Python timer can reach), the rows must
compare ways side by side as ratios measured in the same run, and the output is
one JSON and one Markdown table of our own layout. Every timing is the median of
repeated, calibrated blocks; the blocks themselves are kept in the JSON.

Writes ``bench/results.json`` and ``BENCHMARKS.md`` (or, with ``--quick``, a short
smoke run into ``bench/_build/quick/``). Timings are never asserted: the benchmark
reports targets as met or missed, it does not fail on them.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from dataclasses import asdict
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:  # run as a script: make `bench` importable
    sys.path.insert(0, str(ROOT))

from bench import (  # noqa: E402
    available,
    campaign,
    cloop,
    generation,
    hoisting,
    machine,
    percall,
    profile,
    report,
    simulation,
)
from nhm_sym.catalog import FUNCTION_NAMES, function_spec  # noqa: E402

RESULTS = ROOT / "bench" / "results.json"
MARKDOWN = ROOT / "BENCHMARKS.md"
QUICK_DIR = cloop.BUILD_DIR / "quick"

FULL = percall.Settings(c_block=0.05, c_repeats=15, py_block=0.05, py_repeats=9)
"""The committed run: 15 C blocks of 50 ms and 9 Python blocks of 50 ms per way."""
QUICK = percall.Settings(c_block=0.002, c_repeats=3, py_block=0.002, py_repeats=3, flags=("O2",))
"""The smoke run: every code path, timings too short to mean anything."""

QUICK_FUNCTIONS = ("nhm_paper_reduced_ctrl", "nhm_reduced_plant")
"""The smoke run's functions: the cheapest controller and plant to derive."""


def kind_of(name: str) -> str:
    """``controller`` for the control laws, ``plant`` for right-hand sides."""
    if name.endswith("_ctrl"):
        return "controller"
    if "_plant" in name:
        return "plant"
    raise KeyError(f"{name} is neither a control law nor a plant")


def benchmarked_functions() -> list[str]:
    """Every control law and plant of the catalogue (designs added later join by name)."""
    return [n for n in FUNCTION_NAMES if n.endswith("_ctrl") or "_plant" in n]


def build_our_c(specs: list[Any]) -> tuple[Path | None, Any, str | None]:
    """Our C of ``specs`` rendered under ``bench/_build/our_c`` and loaded through ctypes:
    ``(C directory, library, None)``, or ``(None, None, why not)``."""
    missing = available.our_c_missing()
    if missing is not None:
        return None, None, missing
    from nhm_sym.emit.c import render_c
    from nhm_sym.emit.generate import versions
    from nhm_sym.testing import cbuild

    c_dir = cloop.BUILD_DIR / "our_c"
    files = render_c(specs, versions())  # what `make generate` writes to generated/c
    # one library, -O2 -std=c99: the flags of the loop's reference column
    lib = cbuild.build_library(specs, c_dir, flags=cloop.FLAGS["O2"], files=files)
    return c_dir, lib, None


def per_call(
    specs: list[Any], settings: percall.Settings, c_dir: Path | None, lib: Any, missing: str | None
) -> dict[str, Any]:
    """Section 1 and 2: every law and plant, every way."""
    rows = []
    for spec in specs:
        t0 = time.perf_counter()
        r = percall.benchmark_function(spec, kind_of(spec.name), settings, c_dir, lib)
        print(f"  {spec.name}: {time.perf_counter() - t0:.1f} s", file=sys.stderr)
        rows.append(asdict(r))
    return {"functions": rows, "our_c_missing": missing}


class _Clock:
    """Progress on stderr: each section's wall time."""

    def __init__(self) -> None:
        self._t = time.perf_counter()

    def lap(self, what: str) -> None:
        now = time.perf_counter()
        print(f"{what}: {now - self._t:.1f} s", file=sys.stderr)
        self._t = now


def _generation(quick: bool, names: list[str]) -> dict[str, Any]:
    with tempfile.TemporaryDirectory(dir=cloop.BUILD_DIR) as tmp:
        gen_dir = Path(tmp) / "generated"
        gen = generation.time_generate(gen_dir, names if quick else None)
        gen["c_files"] = generation.c_files(gen_dir / "c")
        # the functions, not the stateful controllers around them (CasADi has no such C)
        listed = {
            f["name"] for f in json.loads((gen_dir / "manifest.json").read_text())["functions"]
        }
        emitted = sorted(p.stem for p in (gen_dir / "c").glob("*.c") if p.stem in listed)
    gen["casadi_c_files"] = generation.casadi_c_files(emitted)
    gen["derivation"] = None if quick else generation.derivation()
    return gen


SECTIONS: tuple[str, ...] = ("per_call", "hoisting", "simulation", "batch", "campaign",
                             "generation")  # fmt: skip
"""The sections of a run, in order (``per_call`` includes the profile)."""


def run(quick: bool, only: tuple[str, ...] = SECTIONS,
        previous: dict[str, Any] | None = None) -> dict[str, Any]:  # fmt: skip
    """The sections ``only`` (default every one) over ``previous`` results; ``quick`` for
    the smoke run. The machine line is this run's."""
    settings = QUICK if quick else FULL
    names = list(QUICK_FUNCTIONS) if quick else benchmarked_functions()
    out: dict[str, Any] = dict(previous or {})
    out["machine"] = machine.describe()
    out["settings"] = {**asdict(settings), "quick": quick}
    clock = _Clock()
    if "per_call" in only:
        specs = [function_spec(n) for n in names]
        c_dir, lib, missing = build_our_c(specs)
        clock.lap("derive and build")
        out["per_call"] = per_call(specs, settings, c_dir, lib, missing)
        clock.lap("per call")
        out["profile"] = profile.profile_all(specs[:1] if quick else specs, c_dir)
        clock.lap("profile")
    if "hoisting" in only:
        out["hoisting"] = hoisting.run(
            settings, names, QUICK_DIR / "hoisting" if quick else hoisting.BUILD
        )
        clock.lap("hoisting")
    if "simulation" in only:
        out["simulation"] = simulation.closed_loop(quick)
        clock.lap("simulation")
    if "batch" in only:
        out["batch"] = simulation.batch(quick)
        clock.lap("batch")
    if "campaign" in only:
        out["campaign"] = campaign.measure(quick)
        clock.lap("campaign")
    if "generation" in only:
        out["generation"] = _generation(quick, names)
        clock.lap("generation")
    out["targets"] = report.targets(out)
    out["missing"] = available.everything_missing()
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="smoke run: few, short repetitions")
    ap.add_argument("--results", type=Path, help="JSON output (default bench/results.json)")
    ap.add_argument("--markdown", type=Path, help="Markdown output (default BENCHMARKS.md)")
    ap.add_argument(
        "--render", action="store_true", help="only re-render the Markdown from the JSON"
    )
    ap.add_argument(
        "--only", metavar="SECTIONS", default=None,
        help="rerun only these comma-separated sections into the existing JSON, then "
             f"re-render ({', '.join(SECTIONS)})",
    )  # fmt: skip
    args = ap.parse_args(argv)
    default_dir = QUICK_DIR if args.quick else None
    results = args.results or (default_dir / "results.json" if default_dir else RESULTS)
    markdown = args.markdown or (default_dir / "BENCHMARKS.md" if default_dir else MARKDOWN)
    cloop.BUILD_DIR.mkdir(parents=True, exist_ok=True)
    if args.render:
        data = json.loads(results.read_text())
    else:
        only = SECTIONS if args.only is None else tuple(args.only.split(","))
        unknown = sorted(set(only) - set(SECTIONS))
        if unknown:
            ap.error(f"--only: unknown sections {unknown}; known: {list(SECTIONS)}")
        previous = None if args.only is None else json.loads(results.read_text())
        text = json.dumps(run(args.quick, only, previous), indent=1) + "\n"
        results.parent.mkdir(parents=True, exist_ok=True)
        results.write_text(text)
        data = json.loads(text)  # render what was written, so --render gives the same
    markdown.parent.mkdir(parents=True, exist_ok=True)
    markdown.write_text(report.markdown(data))
    print(f"wrote {markdown}" if args.render else f"wrote {results} and {markdown}",
          file=sys.stderr)  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())

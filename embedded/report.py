"""The size, instruction and PIL table of every controller on every target, as Markdown.

``python -m embedded.report --build build/embedded`` (``make embedded-report``) builds the
images, runs each in QEMU and on the host over its trace (:mod:`embedded.trace`), and
prints the tables docs/embedded.md and BENCHMARKS.md quote.
"""

from __future__ import annotations

import argparse
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from nhm_sym import sim
from nhm_sym.controller import controllers

from . import measure, pil, trace

__all__ = ["CPI", "Row", "main", "measure_all", "rounding_units", "tables"]

CPI: dict[str, tuple[float, float]] = {"m4f": (1.0, 2.0), "m7": (0.5, 2.0)}
"""Cycles per instruction a load is quoted with: the M4 issues one instruction a cycle at
best (two-cycle loads, taken branches refilling the pipeline, a 14-cycle divide or square
root push it up); the M7 issues two at best. Zero-wait memory (code in TCM, or flash behind
a cache that hits) is assumed; flash wait states on a miss come on top."""
LOOP_RATE_HZ = 1000.0


@dataclass(frozen=True)
class Row:
    design: str
    prefix: str
    target: str
    code: int
    libm: int
    state: int
    stack_bound: int
    stack_painted: int
    init_stack: int
    insn_min: int
    insn_median: int
    insn_max: int
    insn_refused: int
    divsqrt: int
    statuses_equal: bool
    units: dict[str, float]


def rounding_units(got: np.ndarray, want: np.ndarray) -> float:
    """The largest |got - want| over eps of the real type times the element's largest
    magnitude over the run."""
    eps = float(np.finfo(want.dtype).eps)
    scale = np.abs(want.astype(float)).max(axis=0)
    scale = np.where(scale > 0, scale, 1.0)
    return float((np.abs(got.astype(float) - want.astype(float)) / (eps * scale)).max())


def measure_all(build: Path, work: Path) -> list[Row]:
    pil.build(build)
    families = {n: trace.family_rows(n) for n in trace.FAMILY_DESIGN}
    rows = []
    for design, prefix in controllers().items():
        law = sim.designs()[design].controller
        tr = trace.trace_for(design, families[sim.function_info(law).inputs[0].size])
        valid = tr.valid
        for name, target in pil.TARGETS.items():
            got = pil.run_target(name, prefix, tr, build, work / f"{design}-{name}")
            want = pil.run_host(target.real, prefix, tr, build, work / f"{design}-{name}-host")
            graph = measure.call_graph(build / name / f"{prefix}.elf")
            bound, _ = measure.stack_bound(graph, f"{prefix}_step")
            kept = measure.flash(build / name / f"{prefix}.map", (prefix, law))
            insn = got.instructions()
            units = {
                k: rounding_units(getattr(got, k), getattr(want, k)) for k in ("u", "dhat", "ref")
            }
            rows.append(Row(
                design, prefix, name, kept["code"], kept["libm"], got.state_bytes, bound,
                int(got.stack.max()), got.init_stack, int(insn[valid].min()),
                int(np.median(insn[valid])), int(insn[valid].max()), int(insn[~valid].max()),
                measure.divsqrt_on(graph, f"{prefix}_step"),
                bool(np.array_equal(got.status, want.status)),
                units,
            ))  # fmt: skip
    return rows


def _load(row: Row) -> str:
    clock = pil.TARGETS[row.target].clock_hz
    lo, hi = CPI[row.target]
    per = LOOP_RATE_HZ / clock * 100
    return f"{row.insn_max * lo * per:.2g}-{row.insn_max * hi * per:.2g} %"


def _version(cmd: list[str]) -> str:
    out = subprocess.run(cmd, capture_output=True, text=True, check=False).stdout
    return out.splitlines()[0] if out else "?"


def tables(rows: list[Row]) -> str:
    lines = [
        f"Toolchain: {_version(['arm-none-eabi-gcc', '--version'])}; "
        f"{_version(['qemu-system-arm', '--version'])}.",
        "",
        "| controller | target | flash: code + libm (B) | RAM: state (B) | stack of a step: "
        "bound / measured (B) | instructions per step: min / median / max (refused) | "
        "div + sqrt | CPU at 1 kHz |",
        "| --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for r in rows:
        t = pil.TARGETS[r.target]
        lines.append(
            f"| `{r.prefix}` | {t.cpu} {t.real}, {t.clock_hz / 1e6:g} MHz | "
            f"{r.code:,} + {r.libm:,} = {r.code + r.libm:,} | {r.state:,} | "
            f"{r.stack_bound:,} / {r.stack_painted:,} | "
            f"{r.insn_min:,} / {r.insn_median:,} / {r.insn_max:,} ({r.insn_refused:,}) | "
            f"{r.divsqrt} | {_load(r)} |"
        )
    lines += [
        "",
        "| controller | target | statuses identical | u | dhat | ref (rounding units) |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for r in rows:
        lines.append(
            f"| `{r.prefix}` | {r.target} | {'yes' if r.statuses_equal else '**no**'} | "
            f"{r.units['u']:.3g} | {r.units['dhat']:.3g} | {r.units['ref']:.3g} |"
        )
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", type=Path, default=Path("build/embedded"))
    ap.add_argument("--out", type=Path, default=None, help="also write the tables here")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        text = tables(measure_all(args.build.resolve(), Path(tmp)))
    print(text, end="")
    if args.out is not None:
        args.out.write_text(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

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

__all__ = [
    "CPI",
    "Row",
    "BENCHMARKS_HEADING",
    "benchmarks_section",
    "block",
    "main",
    "measure_all",
    "pil_table",
    "rounding_units",
    "row_of",
    "sizes_table",
    "tables",
    "toolchain",
    "write_pages",
]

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


def row_of(design: str, target: str, got: pil.Result, want: pil.Result, tr: trace.Trace,
           build: Path) -> Row:  # fmt: skip
    """One controller's row on one target, from its runs in QEMU (``got``) and on the host."""
    prefix = controllers()[design]
    law = sim.designs()[design].controller
    graph = measure.call_graph(build / target / f"{prefix}.elf")
    bound, _ = measure.stack_bound(graph, f"{prefix}_step")
    kept = measure.flash(build / target / f"{prefix}.map", (prefix, law))
    insn = got.instructions()
    valid = tr.valid
    units = {k: rounding_units(getattr(got, k), getattr(want, k)) for k in ("u", "dhat", "ref")}
    return Row(
        design, prefix, target, kept["code"], kept["libm"], got.state_bytes, bound,
        int(got.stack.max()), got.init_stack, int(insn[valid].min()),
        int(np.median(insn[valid])), int(insn[valid].max()), int(insn[~valid].max()),
        measure.divsqrt_on(graph, f"{prefix}_step"),
        bool(np.array_equal(got.status, want.status)), units,
    )  # fmt: skip


def measure_all(build: Path, work: Path) -> list[Row]:
    """Build, run every controller on every target and on the host, and size it."""
    pil.build(build)
    families = {n: trace.family_rows(n) for n in trace.FAMILY_DESIGN}
    rows = []
    for design, prefix in controllers().items():
        law = sim.designs()[design].controller
        tr = trace.trace_for(design, families[sim.function_info(law).inputs[0].size])
        for name, target in pil.TARGETS.items():
            got = pil.run_target(name, prefix, tr, build, work / f"{design}-{name}")
            want = pil.run_host(target.real, prefix, tr, build, work / f"{design}-{name}-host")
            rows.append(row_of(design, name, got, want, tr, build))
    return rows


def _load(row: Row) -> str:
    clock = pil.TARGETS[row.target].clock_hz
    lo, hi = CPI[row.target]
    per = LOOP_RATE_HZ / clock * 100
    return f"{row.insn_max * lo * per:.2g}-{row.insn_max * hi * per:.2g} %"


def _version(cmd: list[str]) -> str:
    out = subprocess.run(cmd, capture_output=True, text=True, check=False).stdout
    return out.splitlines()[0] if out else "?"


def toolchain() -> str:
    """The line naming the cross compiler and the emulator the table was measured with."""
    gcc = _version(["arm-none-eabi-gcc", "--version"])
    qemu = _version(["qemu-system-arm", "--version"])
    return f"Toolchain: {gcc}; {qemu}."


def sizes_table(rows: list[Row]) -> str:
    """The toolchain line and the size and instruction table, in Markdown."""
    lines = [
        toolchain(),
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
    return "\n".join(lines) + "\n"


def pil_table(rows: list[Row]) -> str:
    """The PIL comparison's worst differences per controller and target, in Markdown."""
    lines = [
        "| controller | target | statuses identical | u | dhat | ref (rounding units) |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for r in rows:
        lines.append(
            f"| `{r.prefix}` | {r.target} | {'yes' if r.statuses_equal else '**no**'} | "
            f"{r.units['u']:.3g} | {r.units['dhat']:.3g} | {r.units['ref']:.3g} |"
        )
    return "\n".join(lines) + "\n"


def tables(rows: list[Row]) -> str:
    """Both tables, as docs/embedded.md and BENCHMARKS.md quote them."""
    return sizes_table(rows) + "\n" + pil_table(rows)


def block(text: str, name: str) -> str:
    """What a page holds between ``<!-- embedded-NAME -->`` and ``<!-- /embedded-NAME -->``."""
    head, tail = f"<!-- embedded-{name} -->\n", f"<!-- /embedded-{name} -->"
    if head not in text or tail not in text:
        raise ValueError(f"no {head.strip()} ... {tail} block")
    return text.split(head, 1)[1].split(tail, 1)[0]


BENCHMARKS_HEADING = "## On a microcontroller: Cortex-M4F and M7 in QEMU (issue 29)"


def benchmarks_section(doc: str) -> list[str]:
    """The section of BENCHMARKS.md: the tables docs/embedded.md quotes (``doc``, its text),
    which tests/test_embedded.py holds to a fresh run; ``make bench`` writes it from there."""
    return [
        BENCHMARKS_HEADING,
        "",
        "Measured by `make embedded-report` (`embedded/report.py`), not by `make bench`: "
        "instructions counted in the emulator (QEMU `-icount`), sizes from the linked images; "
        "the method and the goals are in docs/embedded.md.",
        "",
        "<!-- embedded-sizes -->",
        *block(doc, "sizes").rstrip("\n").split("\n"),
        "<!-- /embedded-sizes -->",
        "",
        "Processor in the loop, the worst difference from the host build of the same real "
        "type over the rig trace (rounding units: eps times the element's largest magnitude):",
        "",
        "<!-- embedded-pil -->",
        *block(doc, "pil").rstrip("\n").split("\n"),
        "<!-- /embedded-pil -->",
        "",
    ]


def write_pages(rows: list[Row], doc: Path, benchmarks: Path) -> None:
    """Put this run's tables into ``doc`` (its blocks) and ``benchmarks`` (its section)."""
    text = doc.read_text()
    for name, table in (("sizes", sizes_table(rows)), ("pil", pil_table(rows))):
        text = text.replace(block(text, name), table)
    doc.write_text(text)
    bench = benchmarks.read_text()
    section = "\n".join(benchmarks_section(text))
    if BENCHMARKS_HEADING in bench:
        head, rest = bench.split(BENCHMARKS_HEADING, 1)
        tail = rest.split("\n## ", 1)[1] if "\n## " in rest else ""
        bench = head + section + ("\n## " + tail if tail else "")
    else:
        bench = bench.rstrip("\n") + "\n\n" + section
    benchmarks.write_text(bench.rstrip("\n") + "\n")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", type=Path, default=Path("build/embedded"))
    ap.add_argument("--out", type=Path, default=None, help="also write the tables here")
    ap.add_argument("--pages", action="store_true",
                    help="put the tables into docs/embedded.md and BENCHMARKS.md")  # fmt: skip
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        rows = measure_all(args.build.resolve(), Path(tmp))
    text = tables(rows)
    print(text, end="")
    if args.out is not None:
        args.out.write_text(text)
    if args.pages:
        root = Path(__file__).resolve().parent.parent
        write_pages(rows, root / "docs" / "embedded.md", root / "BENCHMARKS.md")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

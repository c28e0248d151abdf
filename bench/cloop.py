"""Build and run the C-loop benchmark (``bench/loop.c``) for one implementation of a function.

An implementation is a set of C sources plus the text of ``bench_case.h``: the
include of its header, the input values, the port sizes and the ``BENCH_CALL``
that reaches it. Every implementation is compiled with the same compiler and the
same flags, the function in its own translation unit (no cross-unit inlining),
so the loop measures what a user linking the file would get.
"""

from __future__ import annotations

import shutil
import statistics
import subprocess
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import casadi as ca
import numpy as np

from nhm_sym.emit.spec import FunctionSpec
from nhm_sym.errors import ShapeError

BENCH_DIR = Path(__file__).resolve().parent
BUILD_DIR = BENCH_DIR / "_build"
LOOP_C = BENCH_DIR / "loop.c"
CC = shutil.which("cc") or shutil.which("gcc") or "cc"

FLAGS: dict[str, tuple[str, ...]] = {
    "O2": ("-O2", "-std=c99"),
    "O3native": ("-O3", "-march=native", "-std=c99"),
}
"""Compiler flag sets: ``O2`` is the reference column; ``O3native`` the tuned one."""

PROFILE_FLAGS: dict[str, tuple[str, ...]] = {"O2g": ("-O2", "-g", "-std=c99")}
"""For callgrind: the ``O2`` code (``-g`` does not change it) with line information."""

VARY_PORTS = ("x", "z", "u", "r", "dhat")
"""Input ports the loop perturbs per call; the parameter vector ``p`` stays fixed, as in use."""


@dataclass(frozen=True)
class Implementation:
    """One way of computing a function in C: its sources and how ``BENCH_CALL`` reaches it."""

    label: str
    sources: tuple[Path, ...]
    include_dirs: tuple[Path, ...]
    prelude: str
    call: str


@dataclass(frozen=True)
class LoopResult:
    """What one implementation measured in a C-loop run: ns per call of each round's block,
    and its outputs at variant 0."""

    label: str
    flags: str
    blocks_ns: tuple[float, ...]
    iterations: int
    outputs: tuple[tuple[float, ...], ...]
    failed: int
    compile_seconds: float

    @property
    def median_ns(self) -> float:
        return float(statistics.median(self.blocks_ns))


def _c_array(ctype: str, name: str, values: Sequence[float] | Sequence[int]) -> str:
    body = ", ".join(repr(float(v)) if ctype == "double" else str(int(v)) for v in values)
    return f"static const {ctype} {name}[] = {{{body}}};"


def case_header(
    spec: FunctionSpec, inputs: Sequence[np.ndarray], impls: Sequence[Implementation]
) -> str:
    """The text of ``bench_case.h`` for ``spec`` at ``inputs``, one call macro per ``impls``."""
    in_sizes = [p.size for p in spec.all_inputs]
    out_sizes = [p.size for p in spec.outputs]
    in0 = np.concatenate([np.asarray(v, dtype=float).reshape(-1) for v in inputs])
    if len(in0) != sum(in_sizes):
        raise ShapeError(f"{spec.name}: {len(in0)} input values for ports of sizes {in_sizes}")
    vary = [int(p.name in VARY_PORTS) for p in spec.all_inputs]
    labels = ", ".join(i.label for i in impls)
    lines = [
        f"/* bench case: {spec.name} through {labels}; written by bench/cloop.py */",
        *(impl.prelude for impl in impls),
        f"#define BENCH_NIN {len(in_sizes)}",
        f"#define BENCH_NOUT {len(out_sizes)}",
        f"#define BENCH_IN_TOTAL {sum(in_sizes)}",
        f"#define BENCH_OUT_TOTAL {sum(out_sizes)}",
        _c_array("int", "bench_in_size", in_sizes),
        _c_array("int", "bench_in_offset", np.cumsum([0, *in_sizes[:-1]]).tolist()),
        _c_array("int", "bench_in_vary", vary),
        _c_array("int", "bench_out_size", out_sizes),
        _c_array("int", "bench_out_offset", np.cumsum([0, *out_sizes[:-1]]).tolist()),
        _c_array("double", "bench_in0", in0.tolist()),
        *(f"#define BENCH_CALL_{k}(arg, res) ({impl.call})" for k, impl in enumerate(impls)),
        "#define BENCH_IMPLEMENTATIONS(X) "
        + " ".join(f"X({k}, BENCH_CALL_{k})" for k in range(len(impls))),
        "",
    ]
    return "\n".join(lines)


def _compile(cmd: list[str]) -> float:
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True)
    seconds = time.perf_counter() - t0
    if proc.returncode != 0:
        raise RuntimeError(f"compile failed: {' '.join(cmd)}\n{proc.stderr}")
    return seconds


def build_loop(
    spec: FunctionSpec,
    inputs: Sequence[np.ndarray],
    impls: Sequence[Implementation],
    flags: str,
    build_root: Path = BUILD_DIR,
) -> tuple[Path, list[float]]:
    """Compile the loop over ``impls`` under ``build_root``; returns the binary and the
    seconds spent compiling each implementation's own sources.

    ``flags`` names a set of :data:`FLAGS` or :data:`PROFILE_FLAGS`."""
    out = build_root / flags / spec.name
    out.mkdir(parents=True, exist_ok=True)
    (out / "bench_case.h").write_text(case_header(spec, inputs, impls))
    cflags = list({**FLAGS, **PROFILE_FLAGS}[flags])
    dirs = [out, *(d for impl in impls for d in impl.include_dirs)]
    includes = [f"-I{d}" for d in dict.fromkeys(dirs)]
    objects = []
    seconds = []
    for impl in impls:
        impl_seconds = 0.0
        for src in impl.sources:
            obj = out / f"{impl.label}-{src.stem}.o"
            impl_seconds += _compile([CC, *cflags, *includes, "-c", str(src), "-o", str(obj)])
            objects.append(str(obj))
        seconds.append(impl_seconds)
    loop_obj = out / "loop.o"
    _compile([CC, *cflags, *includes, "-c", str(LOOP_C), "-o", str(loop_obj)])
    binary = out / "loop"
    _compile([CC, *cflags, str(loop_obj), *objects, "-o", str(binary), "-lm"])
    return binary, seconds


def run_loop(
    spec: FunctionSpec,
    inputs: Sequence[np.ndarray],
    impls: Sequence[Implementation],
    flags: str,
    block_seconds: float,
    rounds: int,
    build_root: Path = BUILD_DIR,
) -> dict[str, LoopResult]:
    """Build and run the loop: ``rounds`` interleaved blocks of about ``block_seconds`` per
    implementation; results by implementation label."""
    binary, compile_seconds = build_loop(spec, inputs, impls, flags, build_root)
    proc = subprocess.run(
        [str(binary), repr(block_seconds), str(rounds)], capture_output=True, text=True
    )
    if proc.returncode != 0:
        raise RuntimeError(f"{binary} failed ({proc.returncode}): {proc.stderr}")
    n = len(impls)
    outputs = [[[0.0] * p.size for p in spec.outputs] for _ in range(n)]
    blocks: list[list[float]] = [[] for _ in range(n)]
    iterations = [-1] * n
    failed = [-1] * n
    for line in proc.stdout.splitlines():
        key, *rest = line.split()
        if key == "out":
            outputs[int(rest[0])][int(rest[1])][int(rest[2])] = float(rest[3])
        elif key == "block":
            blocks[int(rest[1])].append(float(rest[2]))
        elif key == "iterations":
            iterations[int(rest[0])] = int(rest[1])
        elif key == "failed":
            failed[int(rest[0])] = int(rest[1])
    if any(len(b) != rounds for b in blocks) or min(iterations) < 1 or min(failed) < 0:
        raise RuntimeError(f"{binary}: unexpected output\n{proc.stdout}")
    return {
        impl.label: LoopResult(
            impl.label,
            flags,
            tuple(blocks[k]),
            iterations[k],
            tuple(tuple(o) for o in outputs[k]),
            failed[k],
            compile_seconds[k],
        )  # fmt: skip
        for k, impl in enumerate(impls)
    }


# --- implementations ---------------------------------------------------------------------


CASADI_SUFFIX = "_casadi"
"""CasADi's copy of a function is renamed ``<name>_casadi``: it links next to ours."""


def casadi_codegen(f: ca.Function, out_dir: Path) -> tuple[Path, Path]:
    """CasADi's own generated C of ``f`` (CodeGenerator, default options) as
    ``<name>_casadi``; returns ``(.c, .h)``."""
    out_dir.mkdir(parents=True, exist_ok=True)
    stem = f.name() + CASADI_SUFFIX
    args = [ca.SX.sym(f.name_in(i), f.sparsity_in(i)) for i in range(f.n_in())]
    renamed = ca.Function(stem, args, f.call(args), f.name_in(), f.name_out())
    cg = ca.CodeGenerator(f"{stem}.c", {"with_header": True})
    cg.add(renamed)
    cg.generate(str(out_dir) + "/")
    return out_dir / f"{stem}.c", out_dir / f"{stem}.h"


def casadi_implementation(f: ca.Function, out_dir: Path) -> Implementation:
    """``BENCH_CALL`` through CasADi's calling convention: pointer arrays and work vectors."""
    c_file, h_file = casadi_codegen(f, out_dir)
    name = f.name() + CASADI_SUFFIX
    prelude = "\n".join(
        [
            f'#include "{h_file.name}"',
            f"static casadi_int bench_iw[{max(int(f.sz_iw()), 1)}];",
            f"static casadi_real bench_w[{max(int(f.sz_w()), 1)}];",
        ]
    )
    return Implementation(
        "casadi_c", (c_file,), (out_dir,), prelude, f"{name}(arg, res, bench_iw, bench_w, 0)"
    )


def noop_implementation(out_dir: Path) -> Implementation:
    """An empty function of CasADi's signature: the cost of the loop and of one call."""
    out_dir.mkdir(parents=True, exist_ok=True)
    src = out_dir / "bench_noop.c"
    src.write_text(
        "/* an empty callee: the loop's own cost per iteration */\n"
        "int bench_noop(const double **arg, double **res) {\n"
        "    (void)arg;\n    res[0][0] = 0.0;\n    return 0;\n}\n"
    )
    prelude = "int bench_noop(const double **arg, double **res);"
    return Implementation("noop", (src,), (), prelude, "bench_noop(arg, res)")

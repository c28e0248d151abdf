"""Where each C implementation spends its instructions: callgrind on the C loop.

The loop binary is rebuilt with ``-O2 -g`` (the same code, plus line information)
and run under ``valgrind --tool=callgrind`` for a fixed number of calls, one
implementation at a time. Instructions are attributed, per call, to the function's
own code, to the helpers of ``nhm_common.h`` inlined into it (input checks, signed
root), to each libm routine, and to the loop. Instructions are not time (a libm
call is a long dependency chain, a finiteness test is not), but they show what
each implementation does that the other does not.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import tempfile
from collections import defaultdict
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from nhm_sym.emit.spec import FunctionSpec

from . import cloop

CALLS = 20000
"""Calls per profiled run: enough that start-up (the dynamic loader, ~1e5 instructions)
is under 1 % of the total for the smallest function (~50 instructions a call)."""

_LINE = re.compile(r"^\s*([\d,]+)\s+\([\s\d.]+%\)\s+(.*?):(\S+)(?:\s+\[(.*)\])?\s*$")


def available() -> str | None:
    """Why callgrind cannot run here, or None."""
    if shutil.which("valgrind") is None or shutil.which("callgrind_annotate") is None:
        return "valgrind (callgrind) is not installed"
    return None


def _classify(file: str, function: str, obj: str, own: Sequence[str]) -> str | None:
    if function in own:
        return "inlined nhm_common.h" if file.endswith("nhm_common.h") else "own code"
    # callgrind_annotate names the object only where it changes: glibc's math sources
    # (./math/..., sysdeps/ieee754) identify libm as well
    in_libm = "libm" in obj or file.startswith("./math/") or "sysdeps/ieee754" in file
    if in_libm and not function.startswith("0x"):  # 0x...: PLT stubs, resolved once
        name = function.split("@")[0].removeprefix("__").removesuffix("_finite")
        return "libm " + name.removeprefix("ieee754_").removesuffix("_fma")
    if function.startswith("bench_block"):
        return "loop"
    return None  # start-up, printing: not per call


def parse(annotate: str, own: Sequence[str]) -> dict[str, int]:
    """Exclusive instructions by category from ``callgrind_annotate`` output."""
    out: dict[str, int] = defaultdict(int)
    for line in annotate.splitlines():
        m = _LINE.match(line)
        if m is None or m.group(2) == "PROGRAM TOTALS":
            continue
        what = _classify(m.group(2), m.group(3), m.group(4) or "", own)
        if what is not None:
            out[what] += int(m.group(1).replace(",", ""))
    return dict(out)


def profile_function(
    spec: FunctionSpec, inputs: Sequence[np.ndarray], impls: Sequence[cloop.Implementation]
) -> dict[str, dict[str, float]]:
    """Instructions per call by category, for each implementation (by label)."""
    binary, _ = cloop.build_loop(spec, inputs, impls, "O2g")
    out = {}
    with tempfile.TemporaryDirectory(dir=cloop.BUILD_DIR) as tmp:
        for k, impl in enumerate(impls):
            cg = Path(tmp) / f"callgrind.{k}"
            cmd = ["valgrind", "--tool=callgrind", f"--callgrind-out-file={cg}",
                   str(binary), "0", "1", str(CALLS), str(k)]  # fmt: skip
            subprocess.run(cmd, capture_output=True, check=True)
            ann = subprocess.run(["callgrind_annotate", "--threshold=100", str(cg)],
                                 capture_output=True, text=True, check=True)  # fmt: skip
            # one warm-up call, the timed block, no calibration: CALLS + 1 calls
            own = [impl.call.split("(", 1)[0]]
            counts = parse(ann.stdout, own)
            per_call = {
                key: v / (CALLS + 1) for key, v in sorted(counts.items()) if v >= CALLS // 2
            }  # under half an instruction a call: symbol resolution, not per-call work
            per_call["total"] = sum(v for key, v in per_call.items())
            out[impl.label] = per_call
    return out


def profile_all(specs: Sequence[FunctionSpec], c_dir: Path | None) -> dict[str, Any]:
    """Callgrind profiles of our C and CasADi's C of every spec (our C only if ``c_dir``)."""
    missing = available()
    if missing is not None:
        return {"missing": missing, "functions": {}}
    from nhm_sym.emit.casadi import casadi_function

    from .percall import benchmark_point, ours_implementation

    out = {}
    for spec in specs:
        impls = [cloop.casadi_implementation(casadi_function(spec),
                                             cloop.BUILD_DIR / "casadi_c" / spec.name)]  # fmt: skip
        if c_dir is not None:
            impls.insert(0, ours_implementation(spec, c_dir))
        out[spec.name] = profile_function(spec, benchmark_point(spec), impls)
    return {"missing": None, "calls": CALLS, "functions": out}

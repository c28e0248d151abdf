"""How fast the toolchain gets to its output: generation, derivation, C sizes, compile time.

Generation and derivation run in fresh subprocesses, so neither sympy's cache nor
the catalogue's design cache of this process makes them look faster than they are
for a user who types ``make generate``.
"""

from __future__ import annotations

import json
import subprocess
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from . import cloop

ROOT = Path(__file__).resolve().parents[1]

_DERIVE = """
import json, sys
from dataclasses import asdict
from nhm_sym.derivation_report import derive_rows
rows = derive_rows(sys.argv[1])
json.dump({k: [asdict(r) for r in section] for k, section in rows.items()}, sys.stdout)
"""

_GENERATE_SUBSET = """
import sys
from pathlib import Path
from nhm_sym.emit.generate import render_all
out = Path(sys.argv[1])
for rel, content in render_all(sys.argv[2].split(",")).items():
    path = out / rel
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(content)
"""


def _run(cmd: Sequence[str]) -> tuple[float, str]:
    t0 = time.perf_counter()
    proc = subprocess.run(list(cmd), cwd=ROOT, capture_output=True, text=True)
    seconds = time.perf_counter() - t0
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({proc.returncode}):\n{proc.stderr}")
    return seconds, proc.stdout


def time_generate(out_dir: Path, names: Sequence[str] | None = None) -> dict[str, Any]:
    """Wall time of ``make generate``'s command into an empty ``out_dir``.

    With ``names`` (the quick run), only those functions are rendered, through
    ``render_all``; without, the exact command of ``make generate`` runs with
    ``--out`` pointed at ``out_dir``.
    """
    if out_dir.exists() and any(out_dir.iterdir()):
        raise RuntimeError(f"{out_dir} is not empty: generation must start from clean")
    if names is None:
        cmd = [sys.executable, "-m", "nhm_sym.cli", "generate", "--out", str(out_dir)]
    else:
        cmd = [sys.executable, "-c", _GENERATE_SUBSET, str(out_dir), ",".join(names)]
    seconds, _ = _run(cmd)
    files = sorted(p for p in out_dir.rglob("*") if p.is_file())
    return {
        "command": (
            "python -m nhm_sym.cli generate --out <empty dir>"  # make generate's recipe
            if names is None
            else "render_all(<names>) written to <empty dir>"
        ),
        "functions": "all" if names is None else list(names),
        "seconds": seconds,
        "files": len(files),
        "bytes": sum(p.stat().st_size for p in files),
    }


def derivation() -> dict[str, Any]:
    """``nhm_sym.derivation_report.derive_rows(family)`` of every design family, each in a fresh
    process, plus its wall time (imports included)."""
    from nhm_sym.designs.registry import families

    out = {}
    for family in families():
        seconds, text = _run([sys.executable, "-c", _DERIVE, family])
        out[family] = {"wall_seconds": seconds, "sections": json.loads(text)}
    return out


def c_files(c_dir: Path, flags: str = "O2") -> list[dict[str, Any]]:
    """Size of every generated C file, and the compile time and object size of each ``.c``."""
    rows = []
    for path in sorted(c_dir.glob("*.[ch]")):
        text = path.read_text()
        row: dict[str, Any] = {
            "file": path.name, "bytes": len(text.encode()), "lines": text.count("\n"),
        }  # fmt: skip
        if path.suffix == ".c":
            obj = cloop.BUILD_DIR / "objects" / flags / (path.stem + ".o")
            obj.parent.mkdir(parents=True, exist_ok=True)
            cmd = [cloop.CC, *cloop.FLAGS[flags], f"-I{c_dir}", "-c", str(path), "-o", str(obj)]
            row["compile_seconds"] = min(_run(cmd)[0] for _ in range(COMPILE_REPEATS))
            row["object_bytes"] = obj.stat().st_size
        rows.append(row)
    return rows


COMPILE_REPEATS = 3
"""Compiles per file; the minimum is reported (the machine is shared, noise only adds)."""


def casadi_c_files(names: Sequence[str], flags: str = "O2") -> list[dict[str, Any]]:
    """The same numbers for CasADi's CodeGenerator C of ``names``, written afresh under
    ``bench/_build/casadi_c`` (a file left from an earlier run could be stale)."""
    from nhm_sym.catalog import function_spec
    from nhm_sym.emit.casadi import casadi_function

    rows = []
    for name in names:
        c_dir = cloop.BUILD_DIR / "casadi_c" / name
        cloop.casadi_codegen(casadi_function(function_spec(name)), c_dir)
        rows += [r for r in c_files(c_dir, flags) if r["file"].endswith(".c")]
    return rows

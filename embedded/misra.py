"""cppcheck's MISRA C:2012 addon over the generated C that runs on the target, per rule.

Scope (:func:`scope`): every stateful controller and the law it calls (with
``nhm_common.h`` and their headers, which they include), except the laws of the complete
machine's ``ours`` and ``paper`` designs (``nhm_ctrl.c``, ``nhm_paper_ctrl.c``): cppcheck
takes minutes of CPU on each of those two long files, too long for ``make test``; their
controllers are in, and ``python -m embedded.misra --all`` checks all twelve files. In the
float configuration the M4F runs (``-DNHM_REAL_FLOAT``;
the double one differs only in the literals' suffix and the libm names), with the GNU
compiler's macros (``-D__GNUC__``: the branch-hint macro's definition), and without
cppcheck's value-flow passes (``--performance-valueflow-max-time=0``: they take most of its
time on the laws' long expressions and none of the addon's findings here depends on them;
a limit of 0 also keeps the result independent of the machine's speed). Debian's cppcheck
ships the addon without the rule texts (MISRA's copyright), so a finding is its rule
number; docs/embedded.md holds the deviation table, rule by rule, that
tests/test_embedded_misra.py holds the counts to.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from collections import Counter
from pathlib import Path

from nhm_sym import sim
from nhm_sym.controller import controllers

__all__ = ["CPPCHECK_TIMEOUT", "LONG_LAWS", "Finding", "deviation_table", "findings", "main",
           "per_rule", "scope"]  # fmt: skip

ROOT = Path(__file__).resolve().parent.parent
GEN = ROOT / "generated" / "c"
CPPCHECK_TIMEOUT = 1800.0
"""s: the twelve files take a minute or two of CPU; the bound only stops a hung checker."""
_LINE = re.compile(r"^(?P<file>[^:]+):(?P<line>\d+):misra-c2012-(?P<rule>\d+\.\d+)$")
_TABLE_ROW = re.compile(r"^\| (?P<rule>\d+\.\d+) \| (?P<kind>\w+) \| (?P<count>\d+) \|")

Finding = tuple[str, int, str]
"""(file name, line, rule)."""


LONG_LAWS: tuple[str, ...] = ("nhm_ctrl", "nhm_paper_ctrl")
"""Laws left out of the default scope for cppcheck's time on them."""


def scope(every: bool = False) -> list[Path]:
    """The controllers' and their laws' .c files; without ``every``, less :data:`LONG_LAWS`."""
    files = []
    for design, prefix in controllers().items():
        files += [GEN / f"{prefix}.c", GEN / f"{sim.designs()[design].controller}.c"]
    return sorted({f for f in files if every or f.stem not in LONG_LAWS})


def findings(build_dir: Path, files: list[Path] | None = None) -> list[Finding]:
    """The addon's findings over ``files`` (default :func:`scope`); ``build_dir`` caches
    cppcheck's analysis between runs."""
    exe = shutil.which("cppcheck")
    if exe is None:
        raise RuntimeError("cppcheck is not on PATH")
    build_dir.mkdir(parents=True, exist_ok=True)
    cmd = [exe, "--addon=misra", "--std=c99", "--language=c", "-D__GNUC__", "-DNHM_REAL_FLOAT",
           "--max-configs=1", "--performance-valueflow-max-time=0", "--error-exitcode=0",
           "-q", f"--cppcheck-build-dir={build_dir}", "--template={file}:{line}:{id}", f"-I{GEN}",
           *map(str, files or scope())]  # fmt: skip
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=CPPCHECK_TIMEOUT,
                          check=False)  # fmt: skip
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} exited {proc.returncode}:\n{proc.stderr[-3000:]}")
    out: list[Finding] = []
    for line in (proc.stdout + proc.stderr).splitlines():
        m = _LINE.match(line.strip())
        if m:
            out.append((Path(m["file"]).name, int(m["line"]), m["rule"]))
        elif line.strip() and "misra" in line:
            raise RuntimeError(f"cppcheck said something this reader does not know: {line}")
    return sorted(set(out))


def per_rule(found: list[Finding]) -> Counter[str]:
    return Counter(rule for _, _, rule in found)


def deviation_table(doc: Path) -> dict[str, int]:
    """Rule -> count of the deviation table in ``doc`` (rows ``| rule | kind | count |``)."""
    table = {}
    for line in doc.read_text().splitlines():
        m = _TABLE_ROW.match(line)
        if m:
            table[m["rule"]] = int(m["count"])
    return table


def main(argv: list[str] | None = None) -> int:
    """Print the findings per rule (``--all``: the twelve files, the long laws too)."""
    import argparse
    import tempfile

    ap = argparse.ArgumentParser(description="cppcheck's MISRA addon over the target's C")
    ap.add_argument("--all", action="store_true", help="the long laws too (minutes of CPU)")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        found = findings(Path(tmp), scope(every=args.all))
    for rule, count in sorted(
        per_rule(found).items(), key=lambda rc: [int(x) for x in rc[0].split(".")]
    ):
        print(f"{rule}\t{count}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

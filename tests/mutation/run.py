"""Plant each mutation of ``mutants.toml`` in a copy of the repository; fail if one survives.

``make mutants`` runs every mutant and rewrites ``REPORT.md``; ``--ci`` runs the subset
marked ``ci = true`` without regenerating (their killers read freshly derived specs or
freshly rendered C) and writes no report; ``--only ID`` runs chosen mutants.

For each mutant, in one temporary copy of the repository (the working tree, without
``.venv``, ``.git`` and caches): the exact ``old`` text must occur once in its file (else
the run fails: a moved or rewritten file is caught, never skipped), it is replaced by
``new``, ``generated/`` is regenerated when the file is on the build side
(``python -m nhm_sym.cli generate --out generated``; a generation that fails kills the
mutant), then the mutant's killer tests run with golden and digest tests deselected
(``-m "not golden"``). The first failing test is the one that killed it; if they all
pass the mutant survived. The file and ``generated/`` are restored before the next one.
Before any mutant, the killers run once on the unmutated copy and must pass, so a kill
means the mutation, not a test that fails anyway (with ``--ci`` that baseline is the test
session that runs the subset: the same killers run there unmutated).
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import tomllib
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
MUTANTS = Path(__file__).with_name("mutants.toml")
REPORT = Path(__file__).with_name("REPORT.md")
IGNORE = shutil.ignore_patterns(
    ".venv", ".git", "__pycache__", ".pytest_cache", ".mypy_cache", ".ruff_cache", "*.egg-info",
    "_build", "*.so", "*.o",
)  # fmt: skip
RUN_SIDE = (
    "nhm_sym/generated.py", "nhm_sym/checked.py", "nhm_sym/simulation.py", "nhm_sym/sim/",
    "nhm_sym/sweep.py", "nhm_sym/experiments/", "nhm_sym/plots/", "nhm_sym/figures.py",
    "nhm_sym/derivation_report.py", "nhm_sym/cli.py", "nhm_sym/reporting/",
    "nhm_sym/reference_signals.py", "nhm_sym/reference.py", "nhm_sym/sampling.py",
    "nhm_sym/testing/", "nhm_sym/manifest.py", "nhm_sym/sil.py",
)  # fmt: skip
"""Files whose change cannot change ``generated/``: no regeneration after mutating them."""
PACKAGE_LINKS = {"nhm_sym/_generated": "../generated", "nhm_sym/templates": "../templates"}
"""The installed package maps these subpackages to top-level folders; in the copy they are
symlinks, so the copy imports its own generated code and templates, not the worktree's."""


@dataclass(frozen=True)
class Mutant:
    id: str
    file: str
    old: str
    new: str
    why: str
    killers: tuple[str, ...]
    ci: bool

    @property
    def build_side(self) -> bool:
        return self.file.startswith(("nhm_sym/", "templates/")) and not self.file.startswith(
            RUN_SIDE
        )


@dataclass(frozen=True)
class Outcome:
    mutant: Mutant
    status: str  # "killed", "survived", "not found", "error"
    by: str
    seconds: float
    """The mutant's whole check: planting, regenerating, its killers."""
    generate_seconds: float = 0.0
    """Of that, regenerating ``generated/`` (0 for a run-side file)."""

    @property
    def kill_seconds(self) -> float:
        """How long its killers ran until the first failure (or all passed): the kill time."""
        return self.seconds - self.generate_seconds


def load_mutants(path: Path = MUTANTS) -> list[Mutant]:
    """The mutants of ``path``, each field checked; ids unique."""
    data = tomllib.loads(path.read_text())
    out = []
    for i, m in enumerate(data.get("mutant", [])):
        missing = {"id", "file", "old", "new", "why", "killers"} - set(m)
        if missing:
            raise SystemExit(f"{path.name}: mutant {i} lacks {sorted(missing)}")
        if not m["killers"] or m["old"] == m["new"]:
            raise SystemExit(f"{path.name}: mutant {m['id']!r} has no killers or changes nothing")
        out.append(Mutant(m["id"], m["file"], m["old"], m["new"], m["why"],
                          tuple(m["killers"]), bool(m.get("ci", False))))  # fmt: skip
    ids = [m.id for m in out]
    if len(set(ids)) != len(ids):
        raise SystemExit(f"{path.name}: duplicate mutant ids")
    return out


def occurrences(root: Path, m: Mutant) -> int:
    """How often ``m.old`` occurs in its file under ``root`` (0 if the file is gone)."""
    path = root / m.file
    return path.read_text().count(m.old) if path.is_file() else 0


def _env(copy: Path) -> dict[str, str]:
    env = dict(os.environ, PYTHONPATH=str(copy), PYTHONDONTWRITEBYTECODE="1", PYTHONHASHSEED="0")
    env.pop("NHM_UPDATE_GENERATED", None)
    return env


def make_copy(tmp: Path) -> Path:
    """A copy of the working tree that imports itself; checked by importing from it."""
    copy = tmp / "repo"
    shutil.copytree(ROOT, copy, ignore=IGNORE, symlinks=True)
    for link, target in PACKAGE_LINKS.items():
        (copy / link).symlink_to(target, target_is_directory=True)
    probe = (
        "import nhm_sym, nhm_sym._generated as g, nhm_sym.templates as t;"
        "print(nhm_sym.__file__); print(list(g.__path__)[0]); print(list(t.__path__)[0])"
    )
    out = subprocess.run([sys.executable, "-c", probe], cwd=copy, env=_env(copy),
                         capture_output=True, text=True, check=True).stdout.split()  # fmt: skip
    for path in out:
        if not Path(path).resolve().is_relative_to(copy.resolve()):
            raise SystemExit(f"the copy imports {path}, outside the copy {copy}")
    return copy


def _pytest(copy: Path, nodes: tuple[str, ...]) -> tuple[int, str]:
    cmd = [sys.executable, "-m", "pytest", "-q", "-x", "-rfE", "-p", "no:cacheprovider",
           "-m", "not golden", *nodes]  # fmt: skip
    proc = subprocess.run(cmd, cwd=copy, env=_env(copy), capture_output=True, text=True)
    return proc.returncode, proc.stdout + proc.stderr


def _first_failure(output: str) -> str:
    m = re.search(r"^(?:FAILED|ERROR) (\S+)", output, re.M)
    return m.group(1) if m else "(no test named in the output)"


def run_one(copy: Path, pristine_generated: Path, m: Mutant, regenerate: bool) -> Outcome:
    start = time.perf_counter()
    n = occurrences(copy, m)
    if n != 1:
        return Outcome(m, "not found", f"old text found {n} times in {m.file}", 0.0)
    path = copy / m.file
    original = path.read_text()
    path.write_text(original.replace(m.old, m.new))
    generated_in = 0.0
    try:
        if regenerate and m.build_side:
            gen = subprocess.run(
                [sys.executable, "-m", "nhm_sym.cli", "generate", "--out", "generated"],
                cwd=copy, env=_env(copy), capture_output=True, text=True,
            )  # fmt: skip
            generated_in = time.perf_counter() - start
            if gen.returncode != 0:
                last = (gen.stderr.strip().splitlines() or ["?"])[-1]
                return Outcome(m, "killed", f"make generate: {last[:120]}",
                               time.perf_counter() - start, generated_in)  # fmt: skip
        code, output = _pytest(copy, m.killers)
        seconds = time.perf_counter() - start
        if code == 0:
            return Outcome(m, "survived", "-", seconds, generated_in)
        if code == 1:
            return Outcome(m, "killed", _first_failure(output), seconds, generated_in)
        return Outcome(m, "error", f"pytest exit {code}: {output.strip()[-300:]}", seconds,
                       generated_in)  # fmt: skip
    finally:
        path.write_text(original)
        if regenerate and m.build_side:
            shutil.rmtree(copy / "generated")
            shutil.copytree(pristine_generated, copy / "generated")


def write_report(outcomes: list[Outcome], total: float, path: Path = REPORT) -> None:
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT,
                            capture_output=True, text=True).stdout.strip()  # fmt: skip
    lines = [
        "# Mutation check: last full run",
        "",
        "Written by `make mutants` (tests/mutation/run.py) from tests/mutation/mutants.toml; "
        "do not edit.",
        "Each mutation was planted alone in a copy of the repository, `generated/` regenerated "
        "when the build side changed, and its killer tests run with golden and digest tests "
        "deselected.",
        "",
        f"Source commit {commit or '?'} (plus uncommitted changes, if any); "
        f"{len(outcomes)} mutants, {sum(o.status == 'killed' for o in outcomes)} killed; "
        f"run time {total:.0f} s.",
        "",
        "Times in seconds: `generate`, regenerating `generated/` after a build-side mutation; "
        "`kill`, its killer tests until the first failure (the kill time).",
        "",
        "| mutant | file | what it breaks | result | killed by | generate | kill |",
        "|---|---|---|---|---|---|---|",
    ]
    for o in outcomes:
        by, why = o.by.replace("|", "\\|"), o.mutant.why.replace("|", "\\|")
        lines.append(f"| `{o.mutant.id}` | `{o.mutant.file}` | {why} | {o.status} | "
                     f"`{by}` | {o.generate_seconds:.0f} | {o.kill_seconds:.0f} |")  # fmt: skip
    path.write_text("\n".join(lines) + "\n")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ci", action="store_true", help="the ci subset, no regeneration, no report")
    ap.add_argument("--only", nargs="+", metavar="ID", help="run these mutants only, no report")
    args = ap.parse_args(argv)
    mutants = load_mutants()
    if args.ci:
        mutants = [m for m in mutants if m.ci]
    if args.only:
        unknown = set(args.only) - {m.id for m in mutants}
        if unknown:
            raise SystemExit(f"unknown mutant ids {sorted(unknown)}")
        mutants = [m for m in mutants if m.id in args.only]
    missing = [m for m in mutants if occurrences(ROOT, m) != 1]
    for m in missing:
        print(f"NOT FOUND {m.id}: old text occurs {occurrences(ROOT, m)} times in {m.file}")
    if missing:
        return 1
    start = time.perf_counter()
    outcomes = []
    with tempfile.TemporaryDirectory(prefix="nhm_mutants_") as tmp:
        copy = make_copy(Path(tmp))
        pristine = Path(tmp) / "generated_pristine"
        shutil.copytree(copy / "generated", pristine)
        if not args.ci:
            baseline = tuple(dict.fromkeys(k for m in mutants for k in m.killers))
            code, output = _pytest(copy, baseline)
            if code != 0:
                print(output[-3000:])
                print(f"baseline: the killers fail on the unmutated copy (pytest exit {code})")
                return 1
            print(f"baseline: {len(baseline)} killer selections pass unmutated "
                  f"({time.perf_counter() - start:.0f} s)", flush=True)  # fmt: skip
        for m in mutants:
            o = run_one(copy, pristine, m, regenerate=not args.ci)
            outcomes.append(o)
            print(f"{o.status.upper():9} {m.id:32} {o.by} (generate {o.generate_seconds:.0f} s, "
                  f"kill {o.kill_seconds:.0f} s)", flush=True)  # fmt: skip
    total = time.perf_counter() - start
    if not args.ci and not args.only:
        write_report(outcomes, total)
    bad = [o for o in outcomes if o.status != "killed"]
    print(f"{len(outcomes) - len(bad)} of {len(outcomes)} mutants killed in {total:.0f} s")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())

"""cppcheck's MISRA C:2012 addon over the generated C that runs on the target (issue 29):
every finding is a rule of the deviation table in docs/embedded.md#misra-c2012, with that
table's count, so a new finding fails here."""

from __future__ import annotations

import fcntl
import glob
import hashlib
import shutil
import subprocess
from pathlib import Path

import pytest

from embedded import misra

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "embedded.md"
ADDON_GLOBS = ("/usr/lib/*/cppcheck/addons/misra.py", "/usr/share/cppcheck/addons/misra.py",
               "/usr/lib/cppcheck/addons/misra.py")  # fmt: skip
"""Where Debian's (and other distributions') cppcheck puts its MISRA addon."""


def _addon_missing() -> str | None:
    if shutil.which("cppcheck") is None:
        return "needs cppcheck (Debian: cppcheck; .ci/run installs it)"
    if not any(glob.glob(g) for g in ADDON_GLOBS):
        return "this cppcheck ships no MISRA addon (misra.py)"
    return None


pytestmark = pytest.mark.skipif(_addon_missing() is not None, reason=_addon_missing() or "")


def cppcheck_folder() -> Path:
    """cppcheck's build folder, kept between runs under build/ as the target images are
    (build/embedded): cppcheck analyses again every file whose preprocessed code (its
    headers included) changed and reads the others' findings back, so the findings are a
    fresh run's. One folder per cppcheck version, addon source and checker module (its
    options), so that no other cppcheck's, addon's or option set's analysis is read back."""
    exe = shutil.which("cppcheck")
    assert exe is not None
    version = subprocess.run([exe, "--version"], capture_output=True, text=True, check=True)
    addon = Path(next(p for g in ADDON_GLOBS for p in sorted(glob.glob(g)))).parent
    key = hashlib.sha256(version.stdout.encode())
    for source in [*sorted(addon.glob("*.py")), Path(misra.__file__)]:
        key.update(source.name.encode() + b"\0" + source.read_bytes())
    return ROOT / "build" / "cppcheck" / key.hexdigest()[:16]


@pytest.fixture(scope="module")
def findings() -> list[misra.Finding]:
    folder = cppcheck_folder()
    folder.mkdir(parents=True, exist_ok=True)
    with (folder / "lock").open("w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)  # another run on this folder finishes first
        return misra.findings(folder / "build")


def test_findings_are_the_deviation_table(findings: list[misra.Finding]) -> None:
    table = misra.deviation_table(DOC)
    assert table, "docs/embedded.md has no deviation table"
    counts = misra.per_rule(findings)
    new = {r: n for r, n in counts.items() if r not in table}
    assert not new, f"findings of rules not in the deviation table: {new}"
    changed = {r: (counts.get(r, 0), n) for r, n in table.items() if counts.get(r, 0) != n}
    assert not changed, f"rule: (found, table) differ: {changed}; update docs/embedded.md"


def test_scope_is_what_runs_on_the_target() -> None:
    names = {p.name for p in misra.scope()}
    every = {p.name for p in misra.scope(every=True)}
    assert len(every) == 12 and all(p.is_file() for p in misra.scope(every=True))
    assert every - names == {f"{law}.c" for law in misra.LONG_LAWS}
    assert "nhm_ours_rig_controller.c" in names and "nhm_rig_ctrl.c" in names


def test_checker_reports_a_planted_violation(tmp_path: Path) -> None:
    """The run finds what it should: a goto (rule 15.1) and an unused macro (2.5)."""
    src = tmp_path / "planted.c"
    src.write_text("#define UNUSED_MACRO 1\nint f(int a)\n{\n    if (a) {\n        goto out;\n"
                   "    }\n    a = 2;\nout:\n    return a;\n}\n")  # fmt: skip
    rules = {rule for _, _, rule in misra.findings(tmp_path / "cache", [src])}
    assert {"15.1", "2.5"} <= rules, rules

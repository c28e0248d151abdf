"""cppcheck's MISRA C:2012 addon over the generated C that runs on the target (issue 29):
every finding is a rule of the deviation table in docs/embedded.md#misra-c2012, with that
table's count, so a new finding fails here."""

from __future__ import annotations

import glob
import shutil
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


@pytest.fixture(scope="module")
def findings(tmp_path_factory: pytest.TempPathFactory) -> list[misra.Finding]:
    return misra.findings(tmp_path_factory.mktemp("cppcheck"))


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

"""``make docs`` builds: Sphinx with warnings as errors, into a temporary folder.

The build is the Makefile's (``-W``, ``docs/conf.py``, the repository root as the source
folder), written to ``tmp_path``; afterwards the work tree holds no file it did not hold
before, so the test leaves nothing behind (its environment cache is in ``tmp_path`` too).
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

BUILD_TIMEOUT_S = 300
"""s: a bound on the build, far above its usual time (autodoc imports every module once),
so that a hung build fails instead of stalling the suite."""


def untracked_and_ignored() -> set[str]:
    """Every file git does not track, ignored ones included (a cache, a stub page)."""
    out = subprocess.run(
        ["git", "status", "--porcelain", "--ignored", "--untracked-files=all"],
        cwd=ROOT, capture_output=True, text=True, check=True,
    ).stdout  # fmt: skip
    return {
        line[3:]
        for line in out.splitlines()
        if not line[3:].startswith((".venv/", ".pytest_cache/", ".mypy_cache/", ".ruff_cache/"))
        and "__pycache__" not in line
    }


def test_sphinx_builds_without_a_warning(tmp_path: Path) -> None:
    before = untracked_and_ignored()
    out = tmp_path / "html"
    proc = subprocess.run(
        [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b", "html",
         "-d", str(tmp_path / "doctrees"), "-c", "docs", ".", str(out)],
        cwd=ROOT, capture_output=True, text=True, timeout=BUILD_TIMEOUT_S, check=False,
    )  # fmt: skip
    assert proc.returncode == 0, f"sphinx-build -W failed:\n{proc.stderr}{proc.stdout}"
    # the API reference names a module of every layer, generated from the docstrings
    api = (out / "docs" / "api.html").read_text("utf-8")
    for module in ("nhm_sym.backstep", "nhm_sym.emit", "nhm_sym.sim", "nhm_sym.plots"):
        assert f'id="module-{module}"' in api, f"{module} missing from the API reference"
    assert (out / "README.html").is_file() and (out / "BENCHMARKS.html").is_file()
    assert untracked_and_ignored() == before, "the build wrote into the work tree"

"""``make docs`` builds: Sphinx with warnings as errors, into a temporary folder.

The build is the Makefile's (``-W``, ``docs/conf.py``, the repository root as the source
folder), written to ``tmp_path`` with its environment cache; afterwards ``docs/`` holds no
file it did not hold before, so the build leaves nothing behind.
"""

from __future__ import annotations

import pkgutil
import subprocess
import sys
from pathlib import Path

import nhm_sym

ROOT = Path(__file__).resolve().parents[1]

BUILD_TIMEOUT_S = 300
"""s: a bound on the build, far above its usual time (autodoc imports every module once),
so that a hung build fails instead of stalling the suite."""


def docs_folder() -> set[str]:
    """Every file under ``docs/``, where Sphinx would write what it generates beside the
    pages (autosummary's stubs); the rest of the tree is left out, since tests running in
    parallel write their own ignored files there (``.hypothesis/``, ``build/``)."""
    return {
        str(p.relative_to(ROOT)) for p in (ROOT / "docs").rglob("*") if "__pycache__" not in p.parts
    }


def test_sphinx_builds_without_a_warning(tmp_path: Path) -> None:
    before = docs_folder()
    out = tmp_path / "html"
    proc = subprocess.run(
        [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b", "html",
         "-d", str(tmp_path / "doctrees"), "-c", "docs", ".", str(out)],
        cwd=ROOT, capture_output=True, text=True, timeout=BUILD_TIMEOUT_S, check=False,
    )  # fmt: skip
    assert proc.returncode == 0, f"sphinx-build -W failed:\n{proc.stderr}{proc.stdout}"
    # the API reference documents every module of the package, found here independently
    api = (out / "docs" / "api.html").read_text("utf-8")
    modules = [m.name for m in pkgutil.walk_packages(nhm_sym.__path__, prefix="nhm_sym.")
               if not m.name.startswith("nhm_sym._generated")]  # fmt: skip
    assert len(modules) > 50, "the package walk found too few modules"
    missing = [m for m in ["nhm_sym", *modules] if f'id="module-{m}"' not in api]
    assert not missing, f"modules missing from the API reference: {missing}"
    assert (out / "README.html").is_file() and (out / "BENCHMARKS.html").is_file()
    assert docs_folder() == before, "the build wrote into docs/"

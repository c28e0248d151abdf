"""A fresh clone stays clean (issue 28): ``make demo`` and the C library's own Makefile
write nothing git tracks or would show as untracked."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

DEMO_WALL_LIMIT = 900.0
"""s the demo may take in the copy: it regenerates generated/ and runs the paper's three
cases and the ideal-vs-rig summary (under a minute here), on a machine the suite shares."""


def _git(cwd: Path, *args: str) -> str:
    proc = subprocess.run(["git", *args], cwd=cwd, capture_output=True, text=True, check=True)
    return proc.stdout


@pytest.fixture(scope="module")
def copy(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The repository's tracked files as they are in the working tree, committed in a new
    repository (the working tree's .gitignore included): what a fresh clone holds."""
    if shutil.which("git") is None:
        pytest.skip("git is not installed")
    dest = tmp_path_factory.mktemp("clone")
    for rel in _git(ROOT, "ls-files", "-z").split("\0"):
        if rel and (ROOT / rel).is_file():
            (dest / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / rel, dest / rel)
    _git(dest, "init", "-q")
    _git(dest, "add", "-A")
    _git(dest, "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "clone")
    assert _git(dest, "status", "--porcelain") == ""
    return dest


def _mtimes(copy: Path) -> dict[str, int]:
    return {rel: (copy / rel).stat().st_mtime_ns
            for rel in _git(copy, "ls-files", "-z").split("\0") if rel}  # fmt: skip


def test_the_demo_leaves_a_fresh_clone_clean(copy: Path) -> None:
    """Clean by git, and no tracked file rewritten: on this machine a rewritten figure's
    bytes may come out the same, on another CPU its CSV's last digits do not."""
    before = _mtimes(copy)
    # run from the copy as make demo runs it: `python -m` puts the copy first on sys.path
    argv = [sys.executable, "-m", "nhm_sym.cli", "demo", "--out", "build/demo"]
    proc = subprocess.run(argv, cwd=copy, capture_output=True, text=True, timeout=DEMO_WALL_LIMIT,
                          check=False)  # fmt: skip
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "build/demo/figures/fig4_position.png" in proc.stdout
    assert (copy / "build" / "demo" / "figures" / "fig4_position.png").is_file()
    assert _git(copy, "status", "--porcelain", "--untracked-files=all") == ""
    after = _mtimes(copy)
    assert [rel for rel in before if after[rel] != before[rel]] == []


def test_the_c_librarys_build_products_are_ignored(copy: Path) -> None:
    """Every product `make -C generated/c` names (its `all` targets and its object folder)
    is ignored by git, read from the generated Makefile itself."""
    makefile = (copy / "generated" / "c" / "Makefile").read_text()
    targets = re.search(r"^all:(.*)$", makefile, re.M)
    objdir = re.search(r"^OBJDIR = (\S+)$", makefile, re.M)
    assert targets and objdir
    products = [f"generated/c/{t}" for t in targets.group(1).split()]
    products += [f"generated/c/{objdir.group(1)}/static/nhm_plant.o",
                 f"generated/c/{objdir.group(1)}/shared/nhm_plant.o"]  # fmt: skip
    assert len(products) >= 4
    argv = ["git", "check-ignore", "--no-index", *products]
    ignored = subprocess.run(argv, cwd=copy, capture_output=True, text=True, check=False)
    assert sorted(ignored.stdout.split()) == sorted(products)

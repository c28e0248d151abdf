"""docs/ARCHITECTURE.md names every module of the package.

A module is named by its path under ``nhm_sym/`` in backticks (```sim/sampled/loop.py```),
a package by its folder (```sim/sampled/```); the package's own ``__init__.py`` is the
package itself.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "nhm_sym"
ARCHITECTURE = ROOT / "docs" / "ARCHITECTURE.md"


def module_names(package: Path) -> list[str]:
    """Every module of ``package`` as the doc names it: ``a/b.py``, or ``a/`` for a package."""
    out = []
    for p in sorted(package.rglob("*.py")):
        rel = p.relative_to(package).as_posix()
        if rel != "__init__.py":
            out.append(rel.removesuffix("__init__.py"))
    return out


def missing_from(text: str, names: Iterable[str]) -> list[str]:
    """The names ``text`` does not mention in backticks."""
    return [n for n in names if f"`{n}`" not in text]


def test_every_module_is_in_the_architecture() -> None:
    missing = missing_from(ARCHITECTURE.read_text(), module_names(PACKAGE))
    assert not missing, f"docs/ARCHITECTURE.md does not name: {missing}"


def test_a_missing_module_is_found(tmp_path: Path) -> None:
    (tmp_path / "sub").mkdir()
    for rel in ("__init__.py", "a.py", "sub/__init__.py", "sub/b.py"):
        (tmp_path / rel).write_text('"""x."""\n')
    names = module_names(tmp_path)
    assert names == ["a.py", "sub/", "sub/b.py"]
    assert missing_from("| `a.py` | x |\n| `sub/` | y |", names) == ["sub/b.py"]
    assert missing_from("`a.py`, `sub/`, `sub/b.py`", names) == []

"""The documentation's pages and their fenced code blocks, for the tests that check them.

The pages are the README, ``BENCHMARKS.md`` and every ``docs/*.md``. A fenced block is
*run* by ``tests/test_doc_blocks.py`` when its language is one of :data:`RUN_LANGUAGES`:

- ``python``: executed as a script; ``pycon``: a doctest (``>>>`` lines, the expected
  output below each, ``...`` matching anything);
- ``console``: ``$ command`` lines, each followed by the output it is expected to print
  (matched like a doctest's; no lines means the output is not checked);
- ``sh``, ``shell``, ``bash``: every line a command (``\\`` continues a line), output
  not checked.

Every command must exit 0. ``nhm-sym ...`` runs in-process (``nhm_sym.cli.main``), other
commands through ``bash``; each page's blocks run in order, in one temporary folder (with
``generated`` linked to the repository's), and share one Python namespace.

A block that must not run (it takes minutes, it rewrites committed files, it needs a tool
this machine lacks) is marked on the line just above its fence with the reason::

    <!-- not-run: rewrites the committed generated/ -->

which neither GitHub nor Sphinx shows. Blocks in other languages (``c``, ``cmake``,
``text``, none) are not run here; the C controller loop is compiled and run by
``tests/test_controller_c.py``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

RUN_LANGUAGES: tuple[str, ...] = ("python", "pycon", "console", "sh", "shell", "bash")
"""The fenced languages that are run."""

NOT_RUN = re.compile(r"^<!--\s*not-run:(.*?)-->\s*$")
"""The marker of a block that is not run, with its reason."""

FENCE = re.compile(r"^(`{3,}|~{3,})\s*([^`\s]*)")


def pages() -> list[Path]:
    """Every page whose blocks are run and whose citations are checked."""
    return [ROOT / "README.md", ROOT / "BENCHMARKS.md", *sorted((ROOT / "docs").glob("*.md"))]


def relative(path: Path) -> str:
    return str(path.relative_to(ROOT))


@dataclass(frozen=True)
class Block:
    """One fenced block: its page, the line of its opening fence (1-based), its language,
    its text, and the reason it is not run (``None`` if it is run)."""

    page: Path
    line: int
    language: str
    text: str
    not_run: str | None

    @property
    def where(self) -> str:
        return f"{relative(self.page)}:{self.line}"

    @property
    def runs(self) -> bool:
        return self.language in RUN_LANGUAGES and self.not_run is None


def blocks(page: Path) -> list[Block]:
    """The fenced blocks of a page, in order."""
    lines = page.read_text("utf-8").splitlines()
    out = []
    i = 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if m is None:
            i += 1
            continue
        fence, language = m.group(1), m.group(2).lower()
        start = i
        i += 1
        body = []
        while i < len(lines) and not (
            lines[i].startswith(fence[0] * len(fence)) and not lines[i].strip(fence[0])
        ):
            body.append(lines[i])
            i += 1
        marker = NOT_RUN.match(lines[start - 1]) if start > 0 else None
        reason = marker.group(1).strip() if marker else None
        out.append(Block(page, start + 1, language, "\n".join(body) + "\n", reason))
        i += 1
    return out


def markers(page: Path) -> list[tuple[int, str]]:
    """``(line, reason)`` of every not-run marker of a page."""
    return [
        (i, m.group(1).strip())
        for i, line in enumerate(page.read_text("utf-8").splitlines(), 1)
        if (m := NOT_RUN.match(line))
    ]

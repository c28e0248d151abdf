"""The documentation in ``docs/``: every reference to it resolves, and it cites only the repo.

A reference is a repository path to a page of ``docs/``, optionally with a section anchor,
as written in the README and the sources (``nhm_sym/``, ``tests/``, ``bench/``,
``templates/``), or a relative Markdown link between the pages themselves. A page must
exist; an anchor must be the GitHub anchor of one of the page's headings. Anchors are
computed here as GitHub computes them (``github-slugger``): the heading's text with inline
markup removed, lower case, every character that is not a letter, digit, space, hyphen or
underscore dropped, spaces turned into hyphens, and ``-1``, ``-2`` ... appended to repeats.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"

SOURCE_ROOTS: tuple[str, ...] = ("README.md", "nhm_sym", "tests", "bench", "templates")
"""Where citations of ``docs/`` are looked for (the places the code and README cite from)."""

PAGES: tuple[str, ...] = ("README.md", "model.md", "design.md", "errata.md", "ours.md",
                          "verification.md", "ARCHITECTURE.md", "paper-case.md",
                          "ideal-designs.md", "rig-designs.md", "valve_range.md", "rig.md",
                          "generated-code.md", "fmu.md", "embedded.md", "your_rig.md")  # fmt: skip
"""The pages this test owns: each must exist, and their headings must be unique, so that
no anchor of theirs depends on the order of repeated headings."""

OUTSIDE_CITATIONS: tuple[str, ...] = ("MATH" ".md", "../" "shared", "shared" "/docs",
                                      "shared" "/paper")  # fmt: skip
"""Files that exist only outside the repository: a clone cannot follow a citation of them.
(Split literals, so this file does not itself hold what it looks for.)"""

REFERENCE = re.compile(r"(?<![\w/.-])docs/([\w.-]+\.md)(?:#([\w-]+))?")
"""A repository path to a page of ``docs/`` (not ``other/docs/...``), with its anchor."""

LINK = re.compile(r"\]\(([^)\s#]*)(?:#([^)\s]*))?\)")
"""A Markdown link target ``](page.md#anchor)``, ``](#anchor)`` or ``](page.md)``."""

HEADING = re.compile(r"^(#{1,6})\s+(.+?)\s*#*\s*$")
FENCE = re.compile(r"^\s*(```|~~~)")


def slug(text: str) -> str:
    """The GitHub anchor of a heading's text, before de-duplication."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", text)  # links and images: their text
    text = re.sub(r"<[^>]+>", "", text)  # inline HTML tags
    text = text.strip().lower()
    text = re.sub(r"[^\w\- ]", "", text)  # \w keeps letters, digits and underscores
    return text.replace(" ", "-")


def anchors(markdown: str) -> list[str]:
    """The anchors of every heading of a page, in order, repeats numbered as GitHub does."""
    seen: dict[str, int] = {}
    out = []
    fenced = False
    for line in markdown.splitlines():
        if FENCE.match(line):
            fenced = not fenced
            continue
        m = HEADING.match(line)
        if fenced or m is None:
            continue
        base = slug(m.group(2))
        n = seen.get(base, 0)
        seen[base] = n + 1
        out.append(base if n == 0 else f"{base}-{n}")
    return out


@dataclass(frozen=True)
class Reference:
    """One citation: where it is, the page it names (a path) and its anchor (or None)."""

    where: str
    page: Path
    anchor: str | None


def broken(refs: list[Reference]) -> list[str]:
    """Every reference whose page is missing or whose anchor is no heading of the page."""
    out = []
    for r in refs:
        if not r.page.is_file():
            out.append(f"{r.where}: no page {r.page.relative_to(ROOT)}")
        elif r.anchor is not None and r.anchor not in anchors(r.page.read_text("utf-8")):
            out.append(f"{r.where}: no heading #{r.anchor} in {r.page.relative_to(ROOT)}")
    return out


def source_references(text: str, where: str) -> list[Reference]:
    """References to ``docs/`` pages in one source file's text."""
    out = []
    for i, line in enumerate(text.splitlines(), 1):
        for m in REFERENCE.finditer(line):
            out.append(Reference(f"{where}:{i}", DOCS / m.group(1), m.group(2)))
    return out


def page_links(text: str, page: Path) -> list[Reference]:
    """Relative links of one page to itself or to another Markdown file."""
    out = []
    for i, line in enumerate(text.splitlines(), 1):
        for m in LINK.finditer(line):
            target, anchor = m.group(1), m.group(2)
            if "://" in target or (target and not target.endswith(".md")):
                continue  # web addresses, source files and images: not pages
            dest = (page.parent / target).resolve() if target else page
            out.append(Reference(f"{page.relative_to(ROOT)}:{i}", dest, anchor or None))
    return out


def source_files() -> Iterator[tuple[Path, str]]:
    """Every text file under :data:`SOURCE_ROOTS`, with its text."""
    for name in SOURCE_ROOTS:
        root = ROOT / name
        files = [root] if root.is_file() else sorted(p for p in root.rglob("*") if p.is_file())
        for path in files:
            if "__pycache__" in path.parts:
                continue
            try:
                yield path, path.read_text("utf-8")
            except UnicodeDecodeError:
                continue  # a binary file cites nothing


def doc_pages() -> list[Path]:
    return sorted(DOCS.glob("*.md"))


# ---------------------------------------------------------------- the anchor rules


@pytest.mark.parametrize(
    ("heading", "anchor"),
    [
        ("State space and Table III", "state-space-and-table-iii"),
        ("Mechanics: eqs. (4) and (5)", "mechanics-eqs-4-and-5"),
        ("The `Dhat` laws", "the-dhat-laws"),
        ("B u = A", "b-u--a"),
        ("x_k and y-k", "x_k-and-y-k"),
        ("See [the model](model.md)", "see-the-model"),
    ],
)
def test_slug_follows_githubs_rules(heading: str, anchor: str) -> None:
    assert slug(heading) == anchor


def test_repeated_headings_are_numbered_and_fenced_lines_are_not_headings() -> None:
    page = "# Top\n## Part\n```\n# not a heading\n```\n## Part\n### Part\n"
    assert anchors(page) == ["top", "part", "part-1", "part-2"]


def test_checker_reports_a_missing_page_and_a_missing_heading() -> None:
    # built at run time, so this file itself holds no reference to a missing page
    prefix = "doc" + "s/"
    text = f"see {prefix}model.md#no-such-heading and {prefix}no-such-page.md, {prefix}model.md"
    refs = source_references(text, "example")
    assert len(refs) == 3
    problems = broken(refs)
    assert len(problems) == 2
    assert "no heading #no-such-heading" in problems[0] and "no page" in problems[1]
    assert source_references("shared/" + prefix + "X.md", "example") == []


# ---------------------------------------------------------------- the pages


@pytest.mark.parametrize("name", PAGES)
def test_page_exists_with_one_title_and_unique_headings(name: str) -> None:
    text = (DOCS / name).read_text("utf-8")
    titles = [line for line in text.splitlines() if line.startswith("# ")]
    assert len(titles) == 1, f"docs/{name}: {len(titles)} top-level titles"
    bases = [slug(m.group(2)) for line in text.splitlines() if (m := HEADING.match(line))]
    assert len(bases) > 1, f"docs/{name} has no sections"
    repeated = sorted({b for b in bases if bases.count(b) > 1})
    assert not repeated, f"docs/{name}: repeated headings {repeated} make anchors order-dependent"


def test_every_docs_reference_in_the_sources_resolves() -> None:
    refs = [
        r
        for path, text in source_files()
        for r in source_references(text, str(path.relative_to(ROOT)))
    ]
    problems = broken(refs)
    assert not problems, "\n".join(problems)


def test_links_between_pages_resolve() -> None:
    refs = [r for page in doc_pages() for r in page_links(page.read_text("utf-8"), page)]
    assert refs, "the pages link to each other; none found means the link pattern broke"
    problems = broken(refs)
    assert not problems, "\n".join(problems)


def test_pages_cite_nothing_outside_the_repository() -> None:
    found = [
        f"{page.relative_to(ROOT)}:{i}: {what}"
        for page in doc_pages()
        for i, line in enumerate(page.read_text("utf-8").splitlines(), 1)
        for what in OUTSIDE_CITATIONS
        if what in line
    ]
    assert not found, "\n".join(found)


def test_sources_cite_nothing_outside_the_repository() -> None:
    found = [
        f"{path.relative_to(ROOT)}:{i}: {what}"
        for path, text in source_files()
        for i, line in enumerate(text.splitlines(), 1)
        for what in OUTSIDE_CITATIONS
        if what in line
    ]
    assert not found, "\n".join(found)

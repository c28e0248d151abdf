"""Every repository file and module the docs cite exists.

The pages (README, ``BENCHMARKS.md``, ``docs/*.md``; :func:`doc_pages.pages`) cite files by
their repository path (``nhm_sym/sim/api.py``, ``tests/test_fmu.py::test_x``,
``generated/c/nhm_<design>_controller.{h,c}``) and Python objects by their dotted name
(``nhm_sym.sim.stall``, ``nhm_sym.experiments.metrics.rig_metrics``). A path must exist
(``<placeholder>`` and ``*`` match any name, ``{a,b}`` each of its alternatives); a dotted
name must import and resolve. A failure lists every bad citation as ``page:line``, so a
module moved or renamed shows every page to update at once.
"""

from __future__ import annotations

import importlib
import re
from itertools import product
from pathlib import Path

from doc_pages import ROOT, pages, relative

CITED_ROOTS: tuple[str, ...] = ("nhm_sym", "tests", "generated", "bench", "templates",
                                "figures", "docs", ".ci")  # fmt: skip
"""The repository's top-level folders a page may cite a path under."""

PATH = re.compile(
    r"(?<![\w/.~-])((?:" + "|".join(re.escape(r) for r in CITED_ROOTS) + r")/[\w./<>*{},-]*)"
)
"""A repository path: one of :data:`CITED_ROOTS`, a slash, then path characters."""

DOTTED = re.compile(r"(?<![\w.])nhm_sym(?:\.\w+)+")
"""A dotted Python name under the package."""

BUILD_OUTPUTS: tuple[str, ...] = ("bench/_build",)
"""Paths that a command creates (ignored by git), cited as where output goes."""


def expansions(path: str) -> list[str]:
    """The globs a cited path stands for: ``{a,b}`` expanded, ``<name>`` as ``*``."""
    path = re.sub(r"<[^<>/]*>", "*", path)
    parts = re.split(r"(\{[^{}]*\})", path)
    choices = [p[1:-1].split(",") if p.startswith("{") else [p] for p in parts]
    return ["".join(c) for c in product(*choices)]


def clean(path: str) -> str:
    """A cited path without what follows it in prose: ``::test``, ``#anchor``, punctuation."""
    path = path.split("::")[0].split("#")[0]
    return path.rstrip(".,;:)")


def exists(path: str) -> bool:
    if path.startswith(BUILD_OUTPUTS):
        return True
    for pattern in expansions(path):
        if "*" in pattern:
            if not any(ROOT.glob(pattern)):
                return False
        elif not (ROOT / pattern).exists():
            return False
    return True


def resolves(name: str) -> bool:
    """``name`` is a module, or an attribute chain of the longest module prefix of it."""
    parts = name.split(".")
    for k in range(len(parts), 0, -1):
        try:
            obj: object = importlib.import_module(".".join(parts[:k]))
        except ImportError:
            continue
        try:
            for attr in parts[k:]:
                obj = getattr(obj, attr)
        except AttributeError:
            return False
        return True
    return False


def bad_paths(text: str, where: str) -> list[str]:
    out = []
    for i, line in enumerate(text.splitlines(), 1):
        for m in PATH.finditer(line):
            path = clean(m.group(1))
            if path and not exists(path):
                out.append(f"{where}:{i}: {path}")
    return out


def bad_names(text: str, where: str) -> list[str]:
    return [
        f"{where}:{i}: {m.group(0)}"
        for i, line in enumerate(text.splitlines(), 1)
        for m in DOTTED.finditer(line)
        if not resolves(m.group(0))
    ]


def test_every_cited_file_exists() -> None:
    bad = [b for page in pages() for b in bad_paths(page.read_text("utf-8"), relative(page))]
    assert not bad, "cited files that do not exist:\n" + "\n".join(bad)


def test_every_cited_module_and_name_resolves() -> None:
    bad = [b for page in pages() for b in bad_names(page.read_text("utf-8"), relative(page))]
    assert not bad, "cited modules or names that do not resolve:\n" + "\n".join(bad)


def test_the_checker_finds_a_missing_file_and_a_missing_name() -> None:
    text = (
        "see `nhm_sym/plant.py` and nhm_sym/no_such_module.py, tests/test_fmu.py::test_x,\n"
        "`generated/c/nhm_<design>_controller.{h,c}` and `generated/c/nhm_x.{h,zz}`.\n"
    )
    assert bad_paths(text, "page") == [
        "page:1: nhm_sym/no_such_module.py",
        "page:2: generated/c/nhm_x.{h,zz}",
    ]
    names = "nhm_sym.sim.stall, nhm_sym.plant.no_such_thing and nhm_sym.nothing_here.x"
    assert bad_names(names, "p") == ["p:1: nhm_sym.plant.no_such_thing",
                                     "p:1: nhm_sym.nothing_here.x"]  # fmt: skip
    assert expansions("a/<x>.{h,c}") == ["a/*.h", "a/*.c"]
    assert Path(ROOT / "nhm_sym").is_dir()

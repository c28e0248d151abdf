"""Sphinx configuration of nhm-sym's documentation (``make docs``).

The source directory is the repository's root, so that the pages' relative links (the
README's ``docs/model.md``, a page's ``../BENCHMARKS.md`` and ``../figures/...``) are the
same paths for Sphinx as on GitHub; :data:`include_patterns` picks the pages. Run as::

    sphinx-build -W -c docs . build/docs

The API reference (``docs/api.rst``, reStructuredText so that the directive's autodoc
content is parsed as such) is generated from the docstrings at build time by the
``nhm-api-modules`` directive below: it walks the ``nhm_sym`` package, so a module added,
moved or renamed appears without an edit here, and it writes no stub file into the tree
(autosummary's ``:toctree:`` stubs would be written next to the pages).
"""

from __future__ import annotations

import importlib
import pkgutil
import re
from typing import Any

from docutils import nodes
from docutils.statemachine import StringList
from sphinx.application import Sphinx
from sphinx.util.docutils import SphinxDirective

project = "nhm-sym"
author = "nhm-sym contributors"
copyright = "nhm-sym contributors"  # noqa: A001 (Sphinx's name)

extensions = [
    "myst_parser",
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.napoleon",
]

root_doc = "docs/index"
source_suffix = {".md": "markdown", ".rst": "restructuredtext"}
include_patterns = ["README.md", "BENCHMARKS.md", "docs/*.md", "docs/*.rst"]
exclude_patterns = [".venv", "build", "dist", "generated", "tests", "bench", "figures",
                    "templates", "nhm_sym", ".git", ".mypy_cache", ".pytest_cache",
                    ".ruff_cache", "*.egg-info"]  # fmt: skip
"""Folders Sphinx need not walk: nothing in them is a page (images are found by path)."""

myst_heading_anchors = 6
"""Every heading gets GitHub's anchor, so ``page.md#section`` links resolve as on GitHub
(``tests/test_docs.py`` checks them with GitHub's rules)."""

autodoc_default_options = {"members": True, "show-inheritance": True, "ignore-module-all": True}
"""Each object once, under the module that defines it: ``ignore-module-all`` leaves out the
names a package re-exports through ``__all__`` (``nhm_sym.simulate`` is
``nhm_sym.sim.api.simulate``), which would otherwise be described twice."""
napoleon_google_docstring = False
napoleon_numpy_docstring = True
"""The docstrings' ``Attributes`` / ``Parameters`` sections are NumPy style."""
autodoc_member_order = "bysource"
autodoc_typehints = "description"
autosummary_generate = False

html_theme = "alabaster"
html_title = "nhm-sym"

PACKAGE = "nhm_sym"
SKIPPED_MODULES: tuple[str, ...] = ("nhm_sym._generated",)
"""Modules that are not documented: the packaged copy of ``generated/`` (data, no API)."""


def package_modules(package: str = PACKAGE) -> list[str]:
    """Every importable module of ``package``, sorted, the package itself first."""
    root = importlib.import_module(package)
    names = [package]
    for info in pkgutil.walk_packages(root.__path__, prefix=f"{package}."):
        if any(info.name == s or info.name.startswith(f"{s}.") for s in SKIPPED_MODULES):
            continue
        names.append(info.name)
    return sorted(names)


class ApiModules(SphinxDirective):
    """A summary table of every module of the package, then each module's autodoc."""

    has_content = False

    def run(self) -> list[nodes.Node]:
        modules = package_modules()
        lines = [".. autosummary::", ""] + [f"   {m}" for m in modules] + [""]
        for m in modules:
            lines += [f".. automodule:: {m}", ""]
        content = StringList(lines, source="nhm-api-modules")
        holder = nodes.section()
        holder.document = self.state.document
        self.state.nested_parse(content, 0, holder, match_titles=True)
        return list(holder.children)


RELATIVE_ROLE = re.compile(r"(:(?:py:)?(?:mod|func|class|data|obj|meth|attr):`~?)\.(?=\w)")
"""A cross-reference relative to the current module, ``:mod:`.paper```."""

PIPE = re.compile(r"(?<![\\|])\|(?!\|)")
"""A single ``|`` (an absolute value, ``|e|``): reStructuredText reads ``|x|`` as a
substitution, which the docstrings never mean."""


def absolute_package_references(lines: list[str], package: str) -> None:
    """``:mod:`.x``` in a package's docstring as ``:mod:`package.x```: the package's row of
    the autosummary table is rendered outside the package, where ``.x`` would be searched
    for across the whole package tree (and found twice for ``report``, ``paper``)."""
    for i, line in enumerate(lines):
        lines[i] = RELATIVE_ROLE.sub(lambda m: f"{m.group(1)}{package}.", line)


def escape_pipes(lines: list[str]) -> None:
    """Escape a lone ``|`` outside inline literals (``...``), so ``|e|`` stays text."""
    for i, line in enumerate(lines):
        if line.lstrip().startswith(("|", "+-", "+=")):
            continue  # a table's rows
        parts = line.split("``")
        for k in range(0, len(parts), 2):
            parts[k] = PIPE.sub(r"\\|", parts[k])
        lines[i] = "``".join(parts)


def process_docstring(app: Sphinx, what: str, name: str, obj: object, options: object,
                      lines: list[str]) -> None:  # fmt: skip
    """The two rewrites above, applied to every docstring autodoc reads."""
    if what == "module" and hasattr(obj, "__path__"):
        absolute_package_references(lines, name)
    escape_pipes(lines)


def setup(app: Sphinx) -> dict[str, Any]:
    app.add_directive("nhm-api-modules", ApiModules)
    app.connect("autodoc-process-docstring", process_docstring)
    return {"parallel_read_safe": True}

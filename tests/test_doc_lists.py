"""The docs' lists of what is built are the manifest's: every plant FMU, every controller,
every emitted function, named once each, none missing.

A list is the backticked names between a page's marker text and the list's end (``)`` or
the paragraph's end); :data:`LISTS` says where each is and what it must equal, read from
``generated/manifest.json`` the way the builders read it.
"""

from __future__ import annotations

import re
from collections.abc import Callable

import pytest
from doc_pages import ROOT

from nhm_sym import generated
from nhm_sym.emit.fmu import plant_names
from nhm_sym.emit.fmu_controller import controller_names


def manifest_functions() -> list[str]:
    return [f["name"] for f in generated.manifest()["functions"]]


LISTS: list[tuple[str, str, str, Callable[[], list[str]]]] = [
    ("docs/fmu.md", "(every function with a hold state:", ")",
     lambda: plant_names(generated.manifest())),
    ("docs/fmu.md", "`build/fmu/nhm_<design>_controller.fmu` (", ")",
     lambda: list(controller_names(generated.manifest()))),
    ("docs/generated-code.md", "`generated/c/nhm_<design>_controller.{h,c}` (", ")",
     lambda: list(controller_names(generated.manifest()))),
    ("docs/generated-code.md", "Functions: the plants", "\n\n", manifest_functions),
]  # fmt: skip
"""(page, the text the list follows, where it ends, the names it must hold)."""


def listed(page: str, marker: str, end: str) -> list[str]:
    text = (ROOT / page).read_text("utf-8")
    assert text.count(marker) == 1, f"{page}: {marker!r} found {text.count(marker)} times"
    start = text.index(marker) + len(marker)
    segment = text[start : text.index(end, start)]
    names = re.findall(r"`(\w+)(?=[`(])", segment)
    return [n for n in names if n.startswith("nhm_")] if end == "\n\n" else names


@pytest.mark.parametrize(("page", "marker", "end", "expected"), LISTS,
                         ids=[f"{p}:{m[:20]}" for p, m, _, _ in LISTS])  # fmt: skip
def test_list_is_the_manifests(
    page: str, marker: str, end: str, expected: Callable[[], list[str]]
) -> None:
    names = listed(page, marker, end)
    want = expected()
    assert len(names) == len(set(names)), f"{page}: a name listed twice: {names}"
    assert set(names) == set(want), (
        f"{page} after {marker!r}: missing {sorted(set(want) - set(names))}, "
        f"not built {sorted(set(names) - set(want))}"
    )

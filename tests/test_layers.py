"""The build side imports nothing from the run side; the two meet at generated/manifest.json.

Imports are read with ``ast`` from every module of the package (those inside functions
too), relative ones resolved, so a new import in the wrong direction fails here.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "nhm_sym"

BUILD = (
    "backstep",
    "catalog",
    "designs",
    "emit",
    "input_modes",
    "observer",
    "plant",
    "robust",
    "symbols",
)
"""Stages that derive and emit (sympy): modules named so, or packages of that name."""

RUN = (
    "analysis",
    "checked",
    "controller",
    "controller_ref",
    "equilibrium",
    "experiments",
    "generated",
    "plots",
    "sim",
)
"""Modules that read generated/ (CasADi, numpy): the loader and everything over it."""


def _module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imports(path: Path) -> set[str]:
    """Every module ``path`` imports, as absolute dotted names."""
    name = _module_name(path)
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    out: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = package.split(".")
            if node.level:
                base = base[: len(base) - node.level + 1]
                prefix = ".".join(base + ([node.module] if node.module else []))
            else:
                prefix = node.module or ""
            out.add(prefix)
            out |= {f"{prefix}.{a.name}" for a in node.names}
    return out


def _side(module: str, side: tuple[str, ...]) -> bool:
    parts = module.split(".")
    return len(parts) > 1 and parts[0] == "nhm_sym" and parts[1] in side


def _modules() -> list[Path]:
    return sorted(PACKAGE.rglob("*.py"))


@pytest.mark.parametrize("path", [p for p in _modules() if _side(_module_name(p), BUILD)],
                         ids=lambda p: _module_name(p))  # fmt: skip
def test_build_module_imports_nothing_from_the_run_side(path: Path) -> None:
    wrong = sorted(m for m in _imports(path) if _side(m, RUN))
    assert not wrong, f"{_module_name(path)} imports the run side: {wrong}"


def test_the_check_sees_imports() -> None:
    """The parser finds what a module imports (relative, absolute, inside a function)."""
    sim_api = PACKAGE / "sim" / "api.py"
    assert {"nhm_sym.checked", "nhm_sym.sim.scenario"} <= _imports(sim_api)
    assert "nhm_sym.designs.registry" in _imports(PACKAGE / "catalog.py")
    assert _side("nhm_sym.sim.loop", RUN) and not _side("nhm_sym.simple", RUN)
    assert len([p for p in _modules() if _side(_module_name(p), BUILD)]) > 10

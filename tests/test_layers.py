"""The package's layers: every module in one, imports only downward, no cycles, no private
names across modules.

Imports are read with ``ast`` from every module of the package (those inside functions,
under ``if TYPE_CHECKING`` and in ``try`` blocks too), relative ones resolved, so an
import in the wrong direction fails here wherever it is written. The build side (sympy,
the emitters) and the run side (CasADi, numpy over generated/) meet at
generated/manifest.json, read through :mod:`nhm_sym.manifest`: the build layer sits below
it and imports nothing above.

What is not checked: Python runs a package's ``__init__`` before any of its modules, so
``import nhm_sym.errors`` runs ``nhm_sym/__init__.py``; the rule is about the imports a
module writes. The CLI's handlers import their implementations by name
(``importlib.import_module``) from the top layer, which is allowed to reach everything.
"""

from __future__ import annotations

import ast
from collections.abc import Iterable, Mapping
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "nhm_sym"

# fmt: off
LAYERS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("base", ("errors", "units", "params", "symbols", "signals", "rules", "hold", "rig_gains")),
    ("build", ("plant_laws", "plant", "robust", "chain", "input_modes", "backstep", "observer",
               "designs", "emit", "catalog", "derivation_report", "testing")),
    ("manifest", ("generated", "manifest", "checked", "equilibrium")),
    ("sim.base", ("sim.arguments", "sim.scenario", "sim.events", "sim.result", "sim.spool_stop",
                  "sim.stall", "sim.start", "sim.gain_rules", "sim.prepared")),
    ("rig", ("rig",)),
    ("sim.continuous", ("sim.continuous",)),
    ("sim.sampled", ("sim.sampled",)),
    ("sim.compiled", ("sim.compiled",)),
    ("sim", ("sim.backends", "sim")),
    ("controller", ("controller", "controller_library", "controller_ref", "sil")),
    ("analysis", ("analysis",)),
    ("identify", ("identify",)),
    ("experiments", ("experiments",)),
    ("plots", ("plots",)),
    ("reporting", ("reporting", "cli")),
    ("package", ("",)),
)
# fmt: on
"""The layers, lowest first: a module may import from its own layer and those before it.
Each entry names modules or packages relative to ``nhm_sym`` (``""`` is the package's own
``__init__``); a module is in the layer of its longest matching name. Within a layer the
graph must still be acyclic."""

BACKEND_RUNNERS = ("run_continuous", "run_sampled", "run_compiled_continuous",
                   "run_compiled_sampled")  # fmt: skip
"""The backends' entry functions: only the simulator's own modules call them, everyone else
goes through ``nhm_sym.sim.simulate`` (``nhm_sym.sim.backends.run``)."""

BUILD_LAYERS = ("base", "build")
"""Layers that derive and emit (sympy): they must not read generated/."""


def _module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _modules() -> dict[str, Path]:
    return {_module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def imports_of(source: str, module: str, is_package: bool,
               known: Iterable[str]) -> dict[str, set[str]]:  # fmt: skip
    """What ``source`` (the text of ``module``) imports from the package: per imported
    module (absolute, resolved to the deepest module of ``known``), the names it takes.

    ``import a.b`` takes no name; ``from a import b`` takes ``b`` from ``a`` unless ``a.b``
    is itself a module, which is then the import.
    """
    mods = set(known)
    package = module if is_package else module.rpartition(".")[0]
    out: dict[str, set[str]] = {}

    def add(target: str, name: str | None) -> None:
        while target not in mods and "." in target:
            target = target.rpartition(".")[0]
        if target in mods:
            out.setdefault(target, set()).update([name] if name else [])

    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            for a in node.names:
                if a.name.split(".")[0] == "nhm_sym":
                    add(a.name, None)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                prefix = ".".join(base + ([node.module] if node.module else []))
            else:
                prefix = node.module or ""
            if prefix.split(".")[0] != "nhm_sym":
                continue
            for a in node.names:
                if f"{prefix}.{a.name}" in mods:
                    add(f"{prefix}.{a.name}", None)
                else:
                    add(prefix, a.name)
    return out


def layer_of(module: str) -> int:
    """The index in :data:`LAYERS` of ``module`` (``nhm_sym.x.y``); KeyError if none."""
    rel = module.removeprefix("nhm_sym").removeprefix(".")
    best: tuple[int, int] | None = None  # (length of the match, layer)
    for i, (_, names) in enumerate(LAYERS):
        for n in names:
            if rel == n or (n and rel.startswith(n + ".")) or (not n and not rel):
                if best is None or len(n) > best[0]:
                    best = (len(n), i)
    if best is None:
        raise KeyError(f"{module} is in no layer of LAYERS")
    return best[1]


def upward(graph: Mapping[str, Iterable[str]]) -> list[str]:
    """Every import of ``graph`` (module -> modules it imports) into a higher layer."""
    bad = []
    for m, targets in graph.items():
        for t in targets:
            if layer_of(t) > layer_of(m):
                bad.append(f"{m} ({LAYERS[layer_of(m)][0]}) imports {t} "
                           f"({LAYERS[layer_of(t)][0]})")  # fmt: skip
    return sorted(bad)


def cycles(graph: Mapping[str, Iterable[str]]) -> list[list[str]]:
    """The strongly connected components of ``graph`` with more than one module (or a
    module importing itself), each sorted (Tarjan's algorithm)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    found: list[list[str]] = []
    counter = [0]

    def visit(v: str) -> None:
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1 or v in graph.get(v, ()):
                found.append(sorted(comp))

    for v in list(graph):
        if v not in index:
            visit(v)
    return sorted(found)


def private_names(imports: Mapping[str, Mapping[str, Iterable[str]]]) -> list[str]:
    """Every ``_name`` (not a dunder) one module takes from another."""
    bad = []
    for m, taken in imports.items():
        for source, names in taken.items():
            for n in names:
                if n.startswith("_") and not (n.startswith("__") and n.endswith("__")):
                    bad.append(f"{m} imports {n} from {source}")
    return sorted(bad)


def backend_bypasses(imports: Mapping[str, Mapping[str, Iterable[str]]]) -> list[str]:
    """Every module outside ``nhm_sym.sim`` that imports a backend's runner."""
    bad = []
    for m, taken in imports.items():
        if m == "nhm_sym.sim" or m.startswith("nhm_sym.sim."):
            continue
        for source, names in taken.items():
            bad += [f"{m} imports {n} from {source}" for n in names if n in BACKEND_RUNNERS]
    return sorted(bad)


def _package_imports() -> dict[str, dict[str, set[str]]]:
    mods = _modules()
    return {m: imports_of(p.read_text(), m, p.name == "__init__.py", mods) for m, p in mods.items()}


@pytest.fixture(scope="module")
def package_imports() -> dict[str, dict[str, set[str]]]:
    return _package_imports()


def test_every_module_is_in_a_layer() -> None:
    missing = []
    for m in _modules():
        try:
            layer_of(m)
        except KeyError:
            missing.append(m)
    assert not missing, f"add these to a layer of LAYERS: {missing}"


def test_imports_run_downward_only(package_imports: dict[str, dict[str, set[str]]]) -> None:
    graph = {m: set(t) for m, t in package_imports.items()}
    bad = upward(graph)
    assert not bad, "\n".join(bad)


def test_no_import_cycles(package_imports: dict[str, dict[str, set[str]]]) -> None:
    graph = {m: set(t) - {m} for m, t in package_imports.items()}
    found = cycles(graph)
    assert not found, found


def test_no_private_name_crosses_a_module(
    package_imports: dict[str, dict[str, set[str]]],
) -> None:
    bad = private_names(package_imports)
    assert not bad, "\n".join(bad)


def test_loops_run_through_the_entry_point(
    package_imports: dict[str, dict[str, set[str]]],
) -> None:
    bad = backend_bypasses(package_imports)
    assert not bad, "\n".join(bad)


def test_the_build_side_reads_nothing_of_the_run_side(
    package_imports: dict[str, dict[str, set[str]]],
) -> None:
    build = {i for i, (name, _) in enumerate(LAYERS) if name in BUILD_LAYERS}
    wrong = sorted(f"{m} imports {t}" for m, ts in package_imports.items() if layer_of(m) in build
                   for t in ts if layer_of(t) not in build)  # fmt: skip
    assert not wrong, wrong


# --- each check fails on a violation --------------------------------------------------------

KNOWN = ("nhm_sym", "nhm_sym.errors", "nhm_sym.sim", "nhm_sym.sim.backends", "nhm_sym.cli",
         "nhm_sym.sim.scenario", "nhm_sym.plots", "nhm_sym.plots.result")  # fmt: skip


def test_a_lazy_upward_import_is_seen() -> None:
    source = "def f():\n    from .sim.backends import simulate\n    return simulate\n"
    graph = {"nhm_sym.errors": set(imports_of(source, "nhm_sym.errors", False, KNOWN))}
    assert graph == {"nhm_sym.errors": {"nhm_sym.sim.backends"}}
    assert upward(graph) == ["nhm_sym.errors (base) imports nhm_sym.sim.backends (sim)"]


def test_a_type_checking_import_is_seen() -> None:
    source = ("from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n"
              "    from ..plots.result import plot_result\n")  # fmt: skip
    found = imports_of(source, "nhm_sym.sim.scenario", False, KNOWN)
    assert found == {"nhm_sym.plots.result": {"plot_result"}}
    assert upward({"nhm_sym.sim.scenario": found})


def test_a_downward_import_passes() -> None:
    found = imports_of("import nhm_sym.errors\nfrom . import sim\n", "nhm_sym.cli", False, KNOWN)
    assert set(found) == {"nhm_sym.errors", "nhm_sym.sim"}
    assert upward({"nhm_sym.cli": found}) == []


def test_a_cycle_is_found() -> None:
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert cycles({"a": {"a"}}) == [["a"]]
    assert cycles({"a": {"b"}, "b": set()}) == []


def test_a_private_name_is_found() -> None:
    source = "from .sim.backends import _python_only, run\nfrom . import __version__\n"
    taken = imports_of(source, "nhm_sym.cli", False, KNOWN)
    assert private_names({"nhm_sym.cli": taken}) == [
        "nhm_sym.cli imports _python_only from nhm_sym.sim.backends"
    ]


def test_a_backend_bypass_is_found() -> None:
    known = (*KNOWN, "nhm_sym.sim.sampled", "nhm_sym.sim.sampled.loop")
    source = "from ..sim.sampled.loop import run_sampled, sensors_for\n"
    taken = imports_of(source, "nhm_sym.experiments.runs", False, known)
    assert backend_bypasses({"nhm_sym.experiments.runs": taken}) == [
        "nhm_sym.experiments.runs imports run_sampled from nhm_sym.sim.sampled.loop"
    ]
    inside = imports_of("from ..sampled.loop import run_sampled\n", "nhm_sym.sim.compiled.sampled",
                        False, known)  # fmt: skip
    assert backend_bypasses({"nhm_sym.sim.compiled.sampled": inside}) == []


def test_a_module_outside_the_layers_is_refused() -> None:
    assert LAYERS[layer_of("nhm_sym.sim.sampled.loop")][0] == "sim.sampled"
    assert LAYERS[layer_of("nhm_sym.sim")][0] == "sim"
    assert LAYERS[layer_of("nhm_sym")][0] == "package"
    with pytest.raises(KeyError, match="no layer"):
        layer_of("nhm_sym.brand_new_module")

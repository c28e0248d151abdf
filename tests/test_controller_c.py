"""The generated controllers' C: warning-free with the strict flags (gcc, clang; double and
float), no heap or static storage, every argument documented in the header, and the
loop of docs/generated-code.md compiling as written and running."""

from __future__ import annotations

import hashlib
import re
import shutil
import subprocess
from importlib.metadata import version
from pathlib import Path

import pytest
import sympy as sp

from nhm_sym import generated
from nhm_sym.catalog import design as derive_design
from nhm_sym.catalog import function_spec
from nhm_sym.designs.ours.rig import leakage_estimates
from nhm_sym.emit.c.controller import controller_design

ROOT = Path(__file__).resolve().parents[1]
GEN = ROOT / "generated" / "c"
STRICT = ("-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-O2")
COMPILERS = [c for c in ("gcc", "clang") if shutil.which(c)]
CONTROLLERS = {
    name: (d["stateful_controller"], d["controller"])
    for name, d in generated.manifest()["designs"].items()
}
"""Design -> (controller prefix, law it calls), as the manifest records them."""


def _compile(compiler: str, sources: list[Path], out: Path, *flags: str) -> None:
    cmd = [compiler, *STRICT, *flags, f"-I{GEN}", *map(str, sources), "-o", str(out), "-lm"]
    proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
    assert proc.returncode == 0 and not proc.stderr, f"{' '.join(cmd)}:\n{proc.stderr}"


def test_gcc_is_present() -> None:
    assert "gcc" in COMPILERS


@pytest.mark.parametrize("compiler", COMPILERS)
@pytest.mark.parametrize("precision", [(), ("-DNHM_REAL_FLOAT",)], ids=["double", "float"])
@pytest.mark.parametrize("design", list(CONTROLLERS))
def test_compiles_warning_free(design, precision, compiler, tmp_path) -> None:
    prefix, law = CONTROLLERS[design]
    sources = [GEN / f"{prefix}.c", GEN / f"{law}.c"]
    _compile(compiler, sources, tmp_path / "lib.so", "-shared", "-fPIC", *precision)


@pytest.mark.parametrize("design", list(CONTROLLERS))
def test_no_heap_no_static_storage(design) -> None:
    prefix, _ = CONTROLLERS[design]
    text = (GEN / f"{prefix}.c").read_text() + (GEN / f"{prefix}.h").read_text()
    assert not re.search(r"\b(malloc|calloc|realloc|free|alloca)\s*\(", text)
    # static appears only on functions, never on a variable
    for line in re.findall(r"^\s*static\b.*$", text, flags=re.M):
        assert re.match(r"\s*static (void|int) \w+\(", line), line
    assert "GENERATED FILE, DO NOT EDIT" in text


@pytest.mark.parametrize("design", list(CONTROLLERS))
def test_header_documents_every_argument(design) -> None:
    prefix, law = CONTROLLERS[design]
    header = (GEN / f"{prefix}.h").read_text()
    doc = header.split(f"#define {prefix.upper()}_Y_SIZE")[0]
    for arg, unit in (("p[", "SI"), ("dt ", "s,"), ("rate ", "rad/s"), ("y[", "layout"),
                      ("setpoint ", "m,"), ("u[", "m,"), ("y0 ", "y")):  # fmt: skip
        line = next((ln for ln in doc.splitlines() if ln.lstrip(" *").startswith(arg)), None)
        assert line is not None, f"{prefix}.h does not document {arg!r}"
        assert unit in line or unit in doc, f"{arg}: no unit"
    for fn in ("init", "step", "reset", "size"):
        assert f"{prefix}_{fn}(" in header
    assert f'#include "{law}.h"' in header


def page_loop() -> str:
    """The complete loop of ``docs/generated-code.md``'s "C controller" section."""
    text = (ROOT / "docs" / "generated-code.md").read_text()
    section = text.split("\n## C controller\n", 1)[1].split("\n## ", 1)[0]
    return section.split("```c\n", 1)[1].split("```", 1)[0]


@pytest.mark.parametrize("compiler", COMPILERS)
def test_page_loop_compiles_and_runs(compiler, tmp_path) -> None:
    src = tmp_path / "loop.c"
    src.write_text(page_loop())
    exe = tmp_path / "loop"
    _compile(compiler, [src, GEN / "nhm_ours_controller.c", GEN / "nhm_ctrl.c"], exe)
    proc = subprocess.run([str(exe)], capture_output=True, text=True, check=False, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert re.fullmatch(r"u = \S+ \S+ m, faults 0\n", proc.stdout), proc.stdout


def _sha(parts: list[Path]) -> str:
    h = hashlib.sha256()
    for path in parts:
        h.update(path.name.encode() + b"\0" + path.read_bytes() + b"\0")
    return "sha256:" + h.hexdigest()[:16]


@pytest.mark.parametrize("design", list(CONTROLLERS))
def test_banner_records_how_to_reproduce(design) -> None:
    """Tool versions, template, source, the digests of its templates and emitter, command."""
    prefix, law = CONTROLLERS[design]
    templates = _sha(sorted((ROOT / "templates" / "c").glob("*.jinja")))
    emitter = _sha(sorted((ROOT / "nhm_sym" / "emit" / "c").glob("*.py")))
    versions = generated.manifest()["versions"]
    for suffix in ("h", "c"):
        head = (GEN / f"{prefix}.{suffix}").read_text().split("*/")[0]
        rows = dict(re.findall(r"^ \*   (\w+) +(.+)$", head, flags=re.M))
        assert rows["generator"] == versions["generator"] == f"nhm-sym {version('nhm-sym')}"
        for tool in ("sympy", "casadi", "jinja2"):
            assert rows[tool] == versions[tool] == version(tool)
        assert rows["template"] == f"templates/c/controller.{suffix}.jinja"
        assert rows["source"] == f"design {design}, law {law}"
        assert rows["templates"] == templates, "templates changed: `make generate`"
        assert rows["emitter"] == f"nhm_sym/emit/c {emitter}"
        assert rows["command"].startswith("make generate")


@pytest.mark.parametrize("design", list(CONTROLLERS))
def test_adapter_bounds_are_the_derived_projections(design) -> None:
    """The registry's estimate bounds and tracked output (what the adapter reads) against
    the derived design itself: each robust term's projection, the chain's first state."""
    c = controller_design(design)
    d = derive_design(design)
    robust = {s.robust.estimate.name: s.robust for ch in d.chains for s in ch.spec.steps
              if s.robust is not None}  # fmt: skip
    robust |= {r.estimate.name: r for r in leakage_estimates(design)}  # beside a chain's bias
    macro = c.law.name.upper()
    for est, lo, hi in zip(c.estimates, c.lower, c.upper, strict=True):
        proj = robust[est].projection
        if proj is None:
            assert (lo, hi) == ("NHM_R(0.0)", "INFINITY"), est
            continue
        assert proj.upper.is_Symbol and proj.lower == -proj.upper, (est, proj)
        assert hi == f"p[{macro}_P_{proj.upper.name}]" and lo == f"-{hi}", est
    chain = max(d.chains, key=lambda ch: len(ch.spec.reference))
    law = function_spec(CONTROLLERS[design][1])
    assert law.inputs[0].entries[c.output] == chain.spec.steps[0].state
    assert c.spool_limit == ("xv_max" if all(isinstance(u, (sp.Max, sp.Min)) for u in d.law)
                             else None)  # fmt: skip


@pytest.mark.skipif(not shutil.which("g++"), reason="g++ not installed")
@pytest.mark.parametrize("design", list(CONTROLLERS))
def test_compiles_as_cpp(design, tmp_path) -> None:
    prefix, _ = CONTROLLERS[design]
    cmd = ["g++", "-x", "c++", "-std=c++11", "-Wall", "-Wextra", "-Wpedantic", "-Werror",
           f"-I{GEN}", "-c", str(GEN / f"{prefix}.c"), "-o", str(tmp_path / "o.o")]  # fmt: skip
    proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
    assert proc.returncode == 0 and not proc.stderr, proc.stderr


FAULTS_C = r"""
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "nhm_ours_controller.h"

/* Every refused call must leave the struct's bytes as they were. */
static int same(const nhm_ours_controller_t *a, const nhm_ours_controller_t *b)
{
    return memcmp(a, b, sizeof *a) == 0;
}

int main(void)
{
    nhm_ours_controller_t ctl, copy;
    real p[NHM_CTRL_P_SIZE] = NHM_CTRL_P_DEFAULT;
    real z[10] = {0, 0, 0, 0, 0, 0, 53.3e5, 53.3e5, 26.7e5, 26.7e5}, bad[10], u[2];
    int i, k, failures = 0;
    memset(&ctl, 0, sizeof ctl);
    if (nhm_ours_controller_init(&ctl, p, 1e-3, 20.0, z) != NHM_OK) return 1;
    for (k = 0; k < 100; ++k) nhm_ours_controller_step(&ctl, z, 0.01, u);
    memcpy(&copy, &ctl, sizeof ctl);
    for (i = 0; i < 10; ++i) {
        memcpy(bad, z, sizeof z);
        bad[i] = NAN;
        u[0] = u[1] = 1.0;
        failures += nhm_ours_controller_step(&ctl, bad, 0.01, u) != NHM_ERR_NONFINITE_INPUT;
        failures += !same(&ctl, &copy) || u[0] != 0.0 || u[1] != 0.0;
    }
    memcpy(bad, z, sizeof z);
    bad[NHM_CTRL_Z_p1] = -1.0;
    failures += nhm_ours_controller_step(&ctl, bad, 0.01, u) != NHM_ERR_DOMAIN;
    failures += nhm_ours_controller_step(&ctl, z, NAN, u) != NHM_ERR_NONFINITE_INPUT;
    failures += nhm_ours_controller_reset(&ctl, bad) != NHM_ERR_DOMAIN;
    failures += nhm_ours_controller_init(&ctl, p, NAN, 20.0, z) != NHM_ERR_PARAM;
    failures += nhm_ours_controller_init(&ctl, p, 1e-3, 0.0, z) != NHM_ERR_PARAM;
    p[NHM_CTRL_P_m] = -1.0;
    failures += nhm_ours_controller_init(&ctl, p, 1e-3, 20.0, z) != NHM_ERR_PARAM;
    failures += !same(&ctl, &copy);
    failures += nhm_ours_controller_step(&ctl, z, 0.01, u) != NHM_OK;
    failures += nhm_ours_controller_size() != sizeof ctl;
    printf("failures %d\n", failures);
    return failures != 0;
}
"""


def test_refusals_in_c_leave_the_struct_bytes_under_sanitizers(tmp_path) -> None:
    """The fault rule in C itself (memcmp of the struct), under ASan and UBSan."""
    src = tmp_path / "faults.c"
    src.write_text(FAULTS_C)
    exe = tmp_path / "faults"
    _compile("gcc", [src, GEN / "nhm_ours_controller.c", GEN / "nhm_ctrl.c"], exe,
             "-g", "-fsanitize=address,undefined", "-fno-sanitize-recover=all")  # fmt: skip
    proc = subprocess.run([str(exe)], capture_output=True, text=True, check=False, timeout=120)
    assert proc.returncode == 0 and proc.stdout == "failures 0\n", proc.stdout + proc.stderr
    assert not proc.stderr, proc.stderr

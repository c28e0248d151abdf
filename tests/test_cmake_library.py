"""The C bundle as a library (issue 14): generated/c/CMakeLists.txt and generated/c/Makefile.

Each test builds the committed generated/c (copied to a tmp folder), installs it into a tmp
prefix and builds a small consumer against the installed library the way a user would
(``find_package(nhm_sym)``, or plain ``cc -I -L``), then runs it: the consumer evaluates
``nhm_plant`` at its hold state and a NaN state, and takes the address of every function.
Its output is checked against the committed CasADi plant.
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from nhm_sym import generated
from nhm_sym.emit.cmake import CMAKE_FILES, render_cmake
from nhm_sym.emit.generate import versions

GENERATED_C = Path(__file__).resolve().parents[1] / "generated" / "c"

CONSUMER_FLAGS = ("-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror")
"""The consumer is held to the generated C's own warning set."""

RTOL = 1e-12
"""Library against CasADi on the same expressions: a few ulps of rounding apart."""

ATOL = 1e-6
"""At the hold state the derivative is 0 up to the equilibrium solve's residual (Pa/s)."""


def _run(cmd: list[str], cwd: Path) -> str:
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, check=False)
    assert proc.returncode == 0, f"{' '.join(cmd)}:\n{proc.stdout}\n{proc.stderr}"
    return proc.stdout


def _consumer_source() -> str:
    """A C program printing nhm_plant's zdot at the hold state and its status at a NaN."""
    hold = generated.manifest()["initial_states"]["nhm_plant"]
    z = ", ".join(repr(v) for v in hold["hold_state"])
    u = ", ".join(repr(v) for v in hold["hold_input"])
    names = generated.names()
    table = ", ".join(f"(nhm_fn){n}" for n in names)
    includes = "\n".join(f'#include "{n}.h"' for n in names)
    return f"""#include <stdio.h>
{includes}

typedef void (*nhm_fn)(void);

int main(void)
{{
    const real z[NHM_PLANT_Z_SIZE] = {{{z}}};
    const real u[NHM_PLANT_U_SIZE] = {{{u}}};
    const real p[NHM_PLANT_P_SIZE] = NHM_PLANT_P_DEFAULT;
    real bad[NHM_PLANT_Z_SIZE];
    real zdot[NHM_PLANT_ZDOT_SIZE];
    const nhm_fn all[] = {{{table}}};
    int i, status;
    for (i = 0; i < (int)(sizeof all / sizeof all[0]); ++i) {{
        if (all[i] == NULL) {{
            return 2;
        }}
    }}
    status = nhm_plant(z, u, p, zdot);
    printf("%d\\n", status);
    for (i = 0; i < NHM_PLANT_ZDOT_SIZE; ++i) {{
        printf("%.17g\\n", zdot[i]);
    }}
    for (i = 0; i < NHM_PLANT_Z_SIZE; ++i) {{
        bad[i] = z[i];
    }}
    bad[NHM_PLANT_Z_y1] = (real)NAN;
    printf("%d\\n", nhm_plant(bad, u, p, zdot));
    return 0;
}}
"""


def _check_output(out: str) -> None:
    lines = out.split()
    hold = generated.manifest()["initial_states"]["nhm_plant"]
    entry = generated.entry("nhm_plant")
    ref = np.array(generated.load("nhm_plant")(hold["hold_state"], hold["hold_input"],
                                               entry["params"]["defaults"])).ravel()  # fmt: skip
    assert int(lines[0]) == 0
    np.testing.assert_allclose([float(v) for v in lines[1:-1]], ref, rtol=RTOL, atol=ATOL)
    assert int(lines[-1]) == 1  # NHM_ERR_NONFINITE_INPUT


def _copy_bundle(tmp: Path) -> Path:
    src = tmp / "nhm_c"
    shutil.copytree(GENERATED_C, src)
    return src


def test_build_files_list_every_function_and_are_committed() -> None:
    controllers = [d["stateful_controller"] for d in generated.manifest()["designs"].values()]
    names = generated.names() + controllers
    files = render_cmake(names, versions())
    assert set(files) == set(CMAKE_FILES)
    for name, text in files.items():
        assert (GENERATED_C / name).read_text() == text
    for n in names:
        assert f"    {n}.c\n" in files["CMakeLists.txt"]
        assert f" {n}.c" in files["Makefile"]
    committed = {p.stem for p in GENERATED_C.glob("*.c")}
    assert committed == set(names)


@pytest.fixture(scope="module")
def cmake_prefix(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The library configured, built and installed by CMake once: the install holds both
    targets, and each consumer below links one of them."""
    tmp = tmp_path_factory.mktemp("cmake")
    src = _copy_bundle(tmp)
    prefix = tmp / "prefix"
    _run(["cmake", "-S", str(src), "-B", "build", "-DCMAKE_BUILD_TYPE=Release"], tmp)
    _run(["cmake", "--build", "build", "-j", "2"], tmp)
    _run(["cmake", "--install", "build", "--prefix", str(prefix)], tmp)
    return prefix


@pytest.mark.parametrize("kind", ["nhm_sym::nhm_sym", "nhm_sym::shared"])
def test_cmake_build_install_and_find_package(
    tmp_path: Path, kind: str, cmake_prefix: Path
) -> None:
    prefix = cmake_prefix
    lib = prefix / "lib"
    assert (lib / "libnhm_sym.a").is_file() and (lib / "libnhm_sym.so").exists()
    assert (lib / "cmake" / "nhm_sym" / "nhm_symConfig.cmake").is_file()
    app = tmp_path / "app"
    app.mkdir()
    (app / "main.c").write_text(_consumer_source())
    (app / "CMakeLists.txt").write_text(
        "cmake_minimum_required(VERSION 3.16)\nproject(consumer LANGUAGES C)\n"
        "add_executable(consumer main.c)\n"
        f"target_compile_options(consumer PRIVATE {' '.join(CONSUMER_FLAGS[1:])})\n"
        "set_target_properties(consumer PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)\n"
        "find_package(nhm_sym 0.1 REQUIRED)\n"
        f"target_link_libraries(consumer PRIVATE {kind})\n"
    )
    _run(["cmake", "-S", str(app), "-B", "build", f"-DCMAKE_PREFIX_PATH={prefix}"], app)
    _run(["cmake", "--build", "build"], app)
    _check_output(_run([str(app / "build" / "consumer")], app))


@pytest.mark.parametrize("compiler", [c for c in ("gcc", "clang") if shutil.which(c)])
def test_plain_makefile_builds_and_installs(tmp_path: Path, compiler: str) -> None:
    src = _copy_bundle(tmp_path)
    prefix = tmp_path / "prefix"
    _run(["make", "-j2", f"CC={compiler}"], src)
    _run(["make", "install", f"CC={compiler}", f"PREFIX={prefix}"], src)
    (tmp_path / "main.c").write_text(_consumer_source())
    exe = tmp_path / "consumer"
    _run([compiler, *CONSUMER_FLAGS, f"-I{prefix / 'include' / 'nhm_sym'}", "main.c",
          str(prefix / "lib" / "libnhm_sym.a"), "-lm", "-o", str(exe)], tmp_path)  # fmt: skip
    _check_output(_run([str(exe)], tmp_path))

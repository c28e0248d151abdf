"""The CMake library cross-compiled with the generated toolchain files (issue 29): the
committed generated/c builds warning-free (-Werror) for the Cortex-M4F in float and the
Cortex-M7 in double, and its objects are what the toolchain file promises."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

from nhm_sym.emit.cmake import TOOLCHAINS

GENERATED_C = Path(__file__).resolve().parents[1] / "generated" / "c"
NEEDS = [t for t in ("cmake", "arm-none-eabi-gcc", "arm-none-eabi-readelf", "arm-none-eabi-nm")
         if shutil.which(t) is None]  # fmt: skip
pytestmark = pytest.mark.skipif(
    bool(NEEDS), reason=f"needs {', '.join(NEEDS)} (Debian: cmake, gcc-arm-none-eabi)"
)
EXPECTED = {
    "toolchain-cortex-m4f.cmake": {"Tag_FP_arch": "VFPv4-D16", "Tag_ABI_HardFP_use": "SP only"},
    "toolchain-cortex-m7.cmake": {"Tag_FP_arch": "FPv5/FP-D16 for ARMv8"},
}
"""The build attributes readelf reports for each toolchain's objects (besides the
hard-float calling convention both use)."""
BUILD_TIMEOUT = 600
"""s: the whole library for one core takes well under a minute."""


def _run(cmd: list[str], cwd: Path) -> str:
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, check=False,
                          timeout=BUILD_TIMEOUT)  # fmt: skip
    assert proc.returncode == 0, f"{' '.join(cmd)}:\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}"
    return proc.stdout + proc.stderr


@pytest.mark.parametrize("toolchain", list(TOOLCHAINS))
def test_library_cross_compiles(toolchain: str, tmp_path: Path) -> None:
    src = tmp_path / "src"
    shutil.copytree(GENERATED_C, src)
    build = tmp_path / "build"
    log = _run(["cmake", "-S", str(src), "-B", str(build),
                f"-DCMAKE_TOOLCHAIN_FILE={src / toolchain}"], tmp_path)  # fmt: skip
    assert "CMake Warning" not in log, log
    _run(["cmake", "--build", str(build), "-j2"], tmp_path)
    archive = build / "libnhm_sym.a"
    assert archive.is_file() and not list(build.glob("*.so*")), "static library only"
    objs = build / "CMakeFiles" / "nhm_sym_static.dir"
    law = objs / "nhm_rig_ctrl.c.obj"
    attrs = dict(
        line.strip().split(": ", 1)
        for line in _run(["arm-none-eabi-readelf", "-A", str(law)], tmp_path).splitlines()
        if line.strip().startswith("Tag_")
    )
    assert attrs["Tag_CPU_arch_profile"] == "Microcontroller"
    assert attrs["Tag_ABI_VFP_args"] == "VFP registers"
    for tag, value in EXPECTED[toolchain].items():
        assert attrs.get(tag) == value, (tag, attrs.get(tag))
    undefined = _run(["arm-none-eabi-nm", "-u", str(law)], tmp_path).split()
    real = TOOLCHAINS[toolchain]["real"]
    assert ("sqrtf" if real == "float" else "sqrt") in undefined, undefined
    assert ("sqrt" if real == "float" else "sqrtf") not in undefined, undefined

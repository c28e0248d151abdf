"""The build files beside ``generated/c``: ``CMakeLists.txt``, its package config, a Makefile,
and CMake toolchain files for the Cortex-M targets docs/embedded.md sizes.

Rendered from ``templates/cmake/*.jinja`` by :func:`render_cmake`, written by ``make generate``
(:mod:`nhm_sym.emit.generate`), committed like the C they build. They list every emitted
function's ``.c`` and ``.h`` and ``nhm_common.h``, so a new function is in the library as soon
as it is in the catalog.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from .c.render import environment

__all__ = ["CMAKE_FILES", "TOOLCHAINS", "render_cmake"]

TOOLCHAINS: Mapping[str, Mapping[str, str]] = {
    "toolchain-cortex-m4f.cmake": {
        "name": "cortex-m4f",
        "cpu": "Cortex-M4F",
        "fpu": "the single-precision FPv4-SP",
        "real": "float",
        "flags": "-mthumb -mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard -Wdouble-promotion",
    },
    "toolchain-cortex-m7.cmake": {
        "name": "cortex-m7",
        "cpu": "Cortex-M7",
        "fpu": "the double-precision FPv5",
        "real": "double",
        "flags": "-mthumb -mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard",
    },
}
"""Toolchain file -> what its template fills in: the core, its FPU, the real type, flags."""

CMAKE_FILES: Mapping[str, str] = {
    "CMakeLists.txt": "CMakeLists.txt.jinja",
    "nhm_symConfig.cmake.in": "nhm_symConfig.cmake.in.jinja",
    "Makefile": "Makefile.jinja",
    **{name: "toolchain.cmake.jinja" for name in TOOLCHAINS},
}
"""File beside generated/c: its template under templates/cmake."""


def render_cmake(names: Sequence[str], versions: Mapping[str, str]) -> dict[str, str]:
    """``{file name: text}`` of the build files for the functions ``names``."""
    generator = versions["generator"]
    ctx = {
        "generator": generator,
        "version": generator.rsplit(" ", 1)[-1],
        "tools": ", ".join(f"{k} {v}" for k, v in versions.items() if k != "generator"),
        "sources": [f"{n}.c" for n in names],
        "headers": ["nhm_common.h", *(f"{n}.h" for n in names)],
    }
    env = environment("cmake")
    return {out: env.get_template(t).render(**ctx, **TOOLCHAINS.get(out, {}))
            for out, t in CMAKE_FILES.items()}  # fmt: skip

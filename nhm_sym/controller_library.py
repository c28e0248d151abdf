"""The generated stateful C controllers as shared libraries: sources, build, cache, layout.

:class:`nhm_sym.controller.Controller` calls these: the C of a design's controller and the
law it calls (``generated/c``, as the package ships it) compiled on first use with the
system compiler, cached under a hash of the sources, the compiler and the flags; and the
struct's layout as ctypes fields, which the controller checks against the C's own size.
"""

from __future__ import annotations

import ctypes
import hashlib
import os
import shutil
import subprocess
import tempfile
from collections.abc import Mapping
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from . import generated, manifest
from .errors import GenerationError, ParameterError

__all__ = [
    "BUILD_FLAGS",
    "PRECISIONS",
    "build_library",
    "cache_dir",
    "controller_law",
    "controller_prefix",
    "controllers",
    "hoisted_count",
    "struct_fields",
]

BUILD_FLAGS: tuple[str, ...] = ("-std=c99", "-O2", "-fPIC")
"""What the on-demand build passes (warnings are the tests' business, not the user's)."""

PRECISIONS: Mapping[str, tuple[Any, Any, tuple[str, ...]]] = {
    "double": (ctypes.c_double, np.float64, ()),
    "float": (ctypes.c_float, np.float32, ("-DNHM_REAL_FLOAT",)),
}
"""ctypes type, numpy dtype and defines of each ``real``."""


def cache_dir() -> Path:
    """Where built libraries go: ``$NHM_SYM_CACHE``, else ``$XDG_CACHE_HOME/nhm-sym``, else
    ``~/.cache/nhm-sym``."""
    if os.environ.get("NHM_SYM_CACHE"):
        return Path(os.environ["NHM_SYM_CACHE"])
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "nhm-sym"


def controllers() -> dict[str, str]:
    """Design -> prefix of its generated controller (``<prefix>_init/_step/_reset``), from
    the manifest's ``designs`` section, in registry order."""
    designs = generated.manifest().get("designs", {})
    return {n: str(d["stateful_controller"]) for n, d in designs.items()
            if d.get("stateful_controller")}  # fmt: skip


def controller_prefix(design: str) -> str:
    """The prefix of ``design``'s generated controller; a design without one is refused."""
    known = controllers()
    if design not in known:
        raise ParameterError(f"design = {design!r} has no controller; known: {list(known)}")
    return known[design]


def controller_law(design: str) -> str:
    """The emitted law ``design``'s controller calls (its ``.c``/``.h`` name)."""
    controller_prefix(design)
    return manifest.designs()[design].controller


def _sources(design: str) -> dict[str, bytes]:
    root = resources.files("nhm_sym._generated") / "c"
    prefix, law = controller_prefix(design), controller_law(design)
    names = ["nhm_common.h", f"{law}.h", f"{law}.c", f"{prefix}.h", f"{prefix}.c"]
    out = {}
    for n in names:
        path = root / n
        if not path.is_file():
            raise GenerationError(f"generated/c/{n} is missing: run `make generate`")
        out[n] = path.read_bytes()
    return out


def _compiler_id(compiler: str) -> bytes:
    exe = shutil.which(compiler)
    if exe is None:
        raise GenerationError(f"no C compiler {compiler!r} on PATH to build the controller")
    proc = subprocess.run([exe, "--version"], capture_output=True, check=False)
    return exe.encode() + b"\0" + proc.stdout


def build_library(
    design: str, precision: str = "double", *, compiler: str = "cc", directory: Path | None = None
) -> Path:
    """The shared library of ``design``'s controller, built unless cached; its path.

    The file name holds a sha256 of the sources, the compiler (path and ``--version``),
    the flags and the precision, so a changed source or compiler builds anew.
    """
    if precision not in PRECISIONS:
        raise ParameterError(f"precision = {precision!r} must be one of {list(PRECISIONS)}")
    sources = _sources(design)
    flags = (*BUILD_FLAGS, *PRECISIONS[precision][2])
    h = hashlib.sha256(_compiler_id(compiler) + b"\0" + " ".join(flags).encode())
    for name, text in sorted(sources.items()):
        h.update(name.encode() + b"\0" + text + b"\0")
    root = Path(directory) if directory is not None else cache_dir()
    target = root / f"{controller_prefix(design)}-{precision}-{h.hexdigest()[:16]}.so"
    if target.is_file():
        return target
    root.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=root) as tmp:
        for name, text in sources.items():
            (Path(tmp) / name).write_bytes(text)
        cfiles = sorted(n for n in sources if n.endswith(".c"))
        cmd = [compiler, *flags, "-shared", "-o", "lib.so", *cfiles, "-lm"]
        proc = subprocess.run(cmd, cwd=tmp, capture_output=True, text=True, check=False)
        if proc.returncode != 0:
            raise GenerationError(f"{' '.join(cmd)} failed:\n{proc.stdout}{proc.stderr}")
        os.replace(Path(tmp) / "lib.so", target)  # atomic: a parallel build loses nothing
    return target


def struct_fields(design: str, creal: Any, constants: int) -> list[tuple[str, Any]]:
    """The C struct's members in order, as ctypes fields (the header's typedef), the law's
    hoisted struct last as ``p`` and ``c`` (``constants`` reals: at least 1, as in C)."""
    info = manifest.function_info(controller_law(design))
    n_ref = info.input("r").size
    n_d = info.input("dhat").size
    return [
        ("phi", creal * (n_ref * n_ref)), ("lower", creal * n_d), ("upper", creal * n_d),
        ("dt", creal), ("rate", creal), ("u_max", creal), ("ref", creal * n_ref),
        ("dhat", creal * n_d), ("u", creal * info.output("u").size),
        ("p", creal * info.params.size), ("c", creal * max(constants, 1)),
    ]  # fmt: skip


def hoisted_count(design: str, creal: Any, size: int) -> int:
    """How many hoisted constants the C struct of ``size`` bytes holds: every member is a
    ``real``, the hoisted ones last, so the rest of the bytes are theirs."""
    fixed = sum(ctypes.sizeof(t) for _, t in struct_fields(design, creal, 1)[:-1])
    count, rest = divmod(size - fixed, ctypes.sizeof(creal))
    if rest or count < 1:
        raise GenerationError(
            f"{controller_prefix(design)}_t is {size} bytes: not the header's layout"
        )
    return count

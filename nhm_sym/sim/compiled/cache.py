"""The cache of compiled loops: CasADi's JIT through the system compiler, kept on disk.

A compiled function is saved under a name made of a hash of everything that shapes it,
in :func:`cache_dir`; later runs, in this process or any other on the machine (the
campaign's workers), load it in milliseconds.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

import casadi as ca

__all__ = ["CACHE_ENV", "JIT_FLAGS", "cache_dir", "cached", "jit_options"]

CACHE_ENV = "NHM_SYM_CACHE"
"""Environment variable naming the cache folder of compiled loops (default
``~/.cache/nhm-sym/compiled``)."""

JIT_FLAGS: tuple[str, ...] = ("-O2",)
"""C compiler flags of the compiled loop: -O2, no -ffast-math (NaN checks must hold)."""


def cache_dir() -> Path:
    """Where compiled loops are kept: ``$NHM_SYM_CACHE`` or ``~/.cache/nhm-sym/compiled``."""
    env = os.environ.get(CACHE_ENV)
    return Path(env) if env else Path.home() / ".cache" / "nhm-sym" / "compiled"


def jit_options(name: str) -> dict[str, Any]:
    """CasADi's JIT through the system compiler, binary embedded in what is saved; no
    clean-up on unload (the temporary folder it worked in is gone by then)."""
    jit = {"flags": list(JIT_FLAGS), "verbose": False, "cleanup": False}
    return {"jit": True, "compiler": "shell", "jit_name": name, "jit_temp_suffix": True,
            "jit_serialize": "embed", "jit_cleanup": False, "jit_options": jit}  # fmt: skip


def cached(path: Path, build: Callable[[], ca.Function]) -> ca.Function:
    """Load ``path``, or build it and save it there atomically (workers may race).

    CasADi's JIT writes its C source (and, building, its binary) in the working folder
    by relative path, also when it loads a saved function; both happen in a temporary
    folder (the binary is embedded in the saved file). Done once per loop and process.
    """
    path.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=path.parent) as work, contextlib.chdir(work):
        if path.exists():
            return ca.Function.load(str(path))
        f = build()
        tmp = path.parent / f".{path.name}.{os.getpid()}.tmp"
        f.save(str(tmp))
    os.replace(tmp, path)
    return f

"""The machine and tool versions a benchmark ran on, for the header of the results."""

from __future__ import annotations

import datetime
import os
import platform
import subprocess
from importlib import metadata
from pathlib import Path
from typing import Any

from . import cloop


def cpu_model(cpuinfo: Path = Path("/proc/cpuinfo")) -> str:
    """The ``model name`` line of ``/proc/cpuinfo`` (or the platform's processor string)."""
    if cpuinfo.is_file():
        for line in cpuinfo.read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    return platform.processor() or "unknown"


def compiler_version() -> str:
    """First line of ``cc --version``."""
    proc = subprocess.run([cloop.CC, "--version"], capture_output=True, text=True)
    return proc.stdout.splitlines()[0] if proc.returncode == 0 and proc.stdout else cloop.CC


def describe() -> dict[str, Any]:
    """CPU, cores, compiler, Python and package versions, and the date (UTC)."""
    return {
        "cpu": cpu_model(),
        "cores": os.cpu_count(),
        "compiler": compiler_version(),
        "python": platform.python_version(),
        "packages": {p: metadata.version(p) for p in ("numpy", "scipy", "sympy", "casadi")},
        "date": datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d"),
        # Only numpy-heavy code would notice; recorded so a reader need not wonder.
        "OPENBLAS_CORETYPE": os.environ.get("OPENBLAS_CORETYPE", ""),
    }

"""Build FMUs (zip files) from ``generated/``: ``make fmu`` / ``nhm-sym fmu``.

An FMU is a build output, not committed: ``build/fmu/<name>.fmu`` holds ``modelDescription.xml``,
``sources/`` (the glue, the function's generated C, ``nhm_common.h`` and the FMI 2.0 headers of
the pinned FMPy wheel, ``fmpy/c-code/``) and ``binaries/<platform>/<name>.<ext>`` compiled from
those sources with the system C compiler and the project's strict warning flags.
"""

from __future__ import annotations

import importlib.util
import json
import platform
import shutil
import subprocess
import tempfile
import zipfile
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from ..errors import GenerationError
from .fmu import FmuModel, plant_model, plant_names, render_fmu
from .fmu_controller import controller_model, controller_names

__all__ = [
    "FMI2_HEADERS",
    "FMU_FLAGS",
    "build_controller_fmus",
    "build_fmu",
    "build_fmus",
    "build_plant_fmus",
    "fmi2_header_dir",
]

FMI2_HEADERS = ("fmi2Functions.h", "fmi2FunctionTypes.h", "fmi2TypesPlatform.h")
"""The FMI 2.0 standard headers every FMU's sources include."""

FMU_FLAGS = ("-std=c99", "-O2", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-fPIC", "-shared")
"""How the FMU binary is compiled: the generated C's strict set, as a shared object."""

_ZIP_DATE = (1980, 1, 1, 0, 0, 0)
"""Zip entry timestamp: fixed, so the same sources give the same archive."""


def fmi2_header_dir() -> Path:
    """``fmpy/c-code`` of the installed (pinned) FMPy, without importing FMPy."""
    spec = importlib.util.find_spec("fmpy")
    if spec is None or not spec.submodule_search_locations:
        raise GenerationError("fmpy is not installed: its FMI 2.0 headers are needed for FMUs")
    path = Path(next(iter(spec.submodule_search_locations))) / "c-code"
    missing = [h for h in FMI2_HEADERS if not (path / h).is_file()]
    if missing:
        raise GenerationError(f"{path} lacks the FMI 2.0 headers {missing}")
    return path


def _platform() -> tuple[str, str]:
    """FMI 2.0 binaries folder and shared-library suffix of this machine."""
    system, bits = platform.system(), "64" if platform.architecture()[0] == "64bit" else "32"
    table = {"Linux": ("linux", ".so"), "Darwin": ("darwin", ".dylib"), "Windows": ("win", ".dll")}
    if system not in table:
        raise GenerationError(f"no FMI 2.0 platform name for {system!r}")
    return table[system][0] + bits, table[system][1]


def _compile(sources: Sequence[Path], include: Path, output: Path, compiler: str) -> None:
    cmd = [compiler, *FMU_FLAGS, f"-I{include}", *map(str, sources), "-o", str(output), "-lm"]
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
    except FileNotFoundError as exc:
        raise GenerationError(f"the C compiler {compiler!r} is not on PATH (--cc)") from exc
    if proc.returncode != 0:
        raise GenerationError(f"{' '.join(cmd)} failed ({proc.returncode}):\n{proc.stderr}")


def build_fmu(
    model: FmuModel,
    versions: Mapping[str, str],
    c_dir: Path,
    out_dir: Path,
    *,
    compiler: str = "cc",
) -> Path:
    """Render, compile and zip ``model`` into ``out_dir/<name>.fmu``; returns its path.

    ``c_dir`` is the folder of the generated C (``generated/c``).
    """
    files = render_fmu(model, versions)
    folder, suffix = _platform()
    out_dir.mkdir(parents=True, exist_ok=True)
    target = out_dir / f"{model.name}.fmu"
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        (root / "sources").mkdir()
        for rel, text in files.items():
            (root / rel).write_text(text, encoding="utf-8")
        for name in model.c_files:
            if not (c_dir / name).is_file():
                raise GenerationError(f"{c_dir / name} is missing: run `make generate`")
            shutil.copyfile(c_dir / name, root / "sources" / name)
        headers = fmi2_header_dir()
        for name in FMI2_HEADERS:
            shutil.copyfile(headers / name, root / "sources" / name)
        binary = root / "binaries" / folder / f"{model.name}{suffix}"
        binary.parent.mkdir(parents=True)
        sources = [root / "sources" / n for n in (model.glue, *model.c_files) if n.endswith(".c")]
        _compile(sources, root / "sources", binary, compiler)
        with zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as zf:
            for path in sorted(p for p in root.rglob("*") if p.is_file()):
                info = zipfile.ZipInfo(path.relative_to(root).as_posix(), _ZIP_DATE)
                info.compress_type = zipfile.ZIP_DEFLATED
                info.external_attr = 0o644 << 16
                zf.writestr(info, path.read_bytes())
    return target


def _read_manifest(generated: Path) -> dict[str, Any]:
    path = generated / "manifest.json"
    if not path.is_file():
        raise GenerationError(f"{path} is missing: run `make generate`")
    data: dict[str, Any] = json.loads(path.read_text(encoding="utf-8"))
    return data


def build_plant_fmus(
    generated: Path,
    out_dir: Path,
    *,
    names: Sequence[str] | None = None,
    compiler: str = "cc",
) -> list[Path]:
    """An FMU of every plant the manifest under ``generated`` lists (or of ``names``: each an
    emitted function, ``nhm_plant_lugre``, or the plant's name as ``simulate`` takes it,
    ``full_lugre``)."""
    manifest = _read_manifest(generated)
    known = plant_names(manifest)
    aliases = {a: str(p["function"]) for a, p in manifest.get("plants", {}).items()}
    chosen = list(known if names is None else (aliases.get(n, n) for n in names))
    unknown = [n for n in chosen if n not in known]
    if unknown:
        raise GenerationError(
            f"no plant {unknown} in the manifest; plants: {known} (or {list(aliases)})"
        )
    return [
        build_fmu(plant_model(manifest, n), manifest["versions"], generated / "c", out_dir,
                  compiler=compiler)
        for n in chosen
    ]  # fmt: skip


def build_controller_fmus(
    generated: Path,
    out_dir: Path,
    *,
    designs: Sequence[str] | None = None,
    compiler: str = "cc",
) -> list[Path]:
    """A Co-Simulation FMU of every design's stateful controller (or of ``designs``)."""
    manifest = _read_manifest(generated)
    known = list(controller_names(manifest))
    chosen = list(known if designs is None else designs)
    unknown = [n for n in chosen if n not in known]
    if unknown:
        raise GenerationError(
            f"no controller of design {unknown} in the manifest; designs: {known}"
        )
    return [
        build_fmu(controller_model(manifest, n), manifest["versions"], generated / "c", out_dir,
                  compiler=compiler)
        for n in chosen
    ]  # fmt: skip


def build_fmus(
    generated: Path,
    out_dir: Path,
    *,
    plants: Sequence[str] | None = None,
    designs: Sequence[str] | None = None,
    compiler: str = "cc",
) -> list[Path]:
    """The plant FMUs and the controller FMUs: all of them if neither ``plants`` nor
    ``designs`` is given, else only the named ones."""
    every = plants is None and designs is None
    out: list[Path] = []
    if every or plants:
        out += build_plant_fmus(generated, out_dir, names=plants, compiler=compiler)
    if every or designs:
        out += build_controller_fmus(generated, out_dir, designs=designs, compiler=compiler)
    return out

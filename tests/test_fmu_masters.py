"""Every FMU under the masters a newcomer runs first (issue 28): none may hang.

FMPy's ``simulate_fmu`` exactly as the README shows it, on every FMU ``make fmu`` builds and
each interface it has, each in a subprocess with a wall-time limit, so a hang fails the test
instead of wedging the suite; and the closed-loop master of examples/fmu_closed_loop.py.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import fmpy
import pytest

from nhm_sym import generated
from nhm_sym.emit.fmu import plant_names
from nhm_sym.emit.fmu_build import build_fmus
from nhm_sym.emit.fmu_controller import controller_names

ROOT = Path(__file__).resolve().parents[1]
GENERATED = ROOT / "generated"
EXAMPLE = ROOT / "examples" / "fmu_closed_loop.py"
MANIFEST = generated.manifest()
NAMES = plant_names(MANIFEST) + list(controller_names(MANIFEST).values())
RUNS = [(n, k) for n in NAMES for k in ("CoSimulation", "ModelExchange")]

WALL_LIMIT = 120.0
"""s a run may take. A default run takes well under a second of FMU time plus the
interpreter's start (about a second); the issue's failure ran for ever. Generous for a loaded
machine: it only has to tell a run from a hang."""

SIMULATE = """
import json, sys, fmpy
result = fmpy.simulate_fmu(sys.argv[1], fmi_type=sys.argv[2])
print(json.dumps([float(result["time"][0]), float(result["time"][-1]), len(result)]))
"""
"""The README's call, and what the run covered."""

STEP = 0.01
"""m, the setpoint step of the example's loop."""

FINAL_ERROR_MAX = 1e-6
"""m: the example's final error (mean of |setpoint - y1| over the last 0.5 s) must be within
the ideal loop's target of 10 um by a margin; the README's table has the design's ideal-loop
final error in hundredths of a micrometre."""


@pytest.fixture(scope="module")
def fmu_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("fmu")
    assert sorted(p.stem for p in build_fmus(GENERATED, out)) == sorted(NAMES)
    return out


@pytest.mark.parametrize(("name", "kind"), RUNS)
def test_simulate_fmu_as_the_readme_shows_returns(fmu_dir: Path, name: str, kind: str) -> None:
    path = fmu_dir / f"{name}.fmu"
    md = fmpy.read_model_description(str(path))
    has = {"CoSimulation": md.coSimulation, "ModelExchange": md.modelExchange}[kind]
    argv = [sys.executable, "-c", SIMULATE, str(path), kind]
    proc = subprocess.run(argv, capture_output=True, text=True, timeout=WALL_LIMIT, check=False)
    if has is None:  # a controller: Co-Simulation only, refused by name
        assert proc.returncode != 0
        assert f'FMI type "{kind}" is not supported by the FMU' in proc.stderr
        return
    assert proc.returncode == 0, proc.stderr[-2000:]
    start, end, samples = json.loads(proc.stdout.strip().splitlines()[-1])
    stop = float(md.defaultExperiment.stopTime)
    assert (start, end) == (0.0, pytest.approx(stop, rel=1e-12))
    assert samples > 1


def _example(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, str(EXAMPLE), *args], capture_output=True, text=True,
                          timeout=WALL_LIMIT, check=False)  # fmt: skip


@pytest.mark.parametrize("plant", ["nhm_reduced_plant", "nhm_reduced_plant_lugre"])
def test_the_closed_loop_example_tracks_the_step(fmu_dir: Path, plant: str) -> None:
    sys.path.insert(0, str(EXAMPLE.parent))
    try:
        import fmu_closed_loop
    finally:
        sys.path.remove(str(EXAMPLE.parent))
    t, y1 = fmu_closed_loop.closed_loop(fmu_dir, plant, "nhm_ours_reduced_controller", STEP)
    assert t[0] == 0.0 and y1[0] == 0.0
    last = [abs(STEP - y) for tt, y in zip(t, y1, strict=True) if tt >= t[-1] - 0.5]
    assert sum(last) / len(last) < FINAL_ERROR_MAX
    assert max(y1) < STEP * 1.02  # the design's overshoot target


def test_the_closed_loop_example_runs_as_the_docstring_says(fmu_dir: Path) -> None:
    proc = _example(str(fmu_dir))
    assert proc.returncode == 0, proc.stderr[-2000:]
    out = proc.stdout.strip()
    assert out.startswith("nhm_ours_reduced_controller on nhm_reduced_plant: y1 = 10.0000 mm")
    error_um = float(out.split("final error ")[1].split()[0])
    assert error_um < FINAL_ERROR_MAX * 1e6

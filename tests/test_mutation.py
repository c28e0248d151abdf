"""The mutation check's list stays applicable, and its CI subset is killed.

``make mutants`` (tests/mutation/run.py) plants every mutation of
tests/mutation/mutants.toml in a copy of the repository and regenerates; that takes
minutes, so ``make test`` runs the cheap part here: every mutation's old text is still in
its file exactly once (a moved or rewritten file fails now, not at the next full run),
every killer names a test that exists, and the mutants marked ``ci`` are killed.
"""

from __future__ import annotations

import ast
import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
RUNNER = ROOT / "tests" / "mutation" / "run.py"
_spec = importlib.util.spec_from_file_location("nhm_mutation_run", RUNNER)
assert _spec is not None and _spec.loader is not None
mutation = importlib.util.module_from_spec(_spec)
sys.modules[_spec.name] = mutation  # dataclasses look their module up by name
_spec.loader.exec_module(mutation)

MUTANTS = mutation.load_mutants()
CI_TIMEOUT = 600
"""s. The subset takes well under a minute alone; the bound only stops a hung run."""


def test_the_issue_s_mutants_and_one_per_emitted_code_path_are_listed() -> None:
    files = {m.file for m in MUTANTS}
    assert {"nhm_sym/emit/spec.py", "nhm_sym/plant_laws.py", "nhm_sym/backstep.py",
            "templates/c/function.c.jinja", "nhm_sym/emit/casadi.py", "nhm_sym/emit/c/printer.py",
            "nhm_sym/emit/c/lower.py", "nhm_sym/emit/generate.py",
            "nhm_sym/units.py"} <= files  # fmt: skip
    assert len(MUTANTS) >= 13 + 2 * len(ADDED_SINCE_THE_LIST) and any(m.ci for m in MUTANTS)


ADDED_SINCE_THE_LIST: dict[str, tuple[str, ...]] = {
    "rig designs": ("nhm_sym/designs/ours/rig.py",),
    "gain rule": ("nhm_sym/rig_gains.py",),
    "controller template": ("templates/c/controller.c.jinja",),
    "sampled loop": ("nhm_sym/sim/sampled/loop.py",),
    "interval integrators": ("nhm_sym/sim/sampled/rosenbrock.py",),
    "sensors": ("nhm_sym/sim/sampled/sensors.py",),
    "velocity estimation and observer": ("nhm_sym/sim/sampled/velocity.py", "nhm_sym/observer.py"),
    "stick-slip": ("nhm_sym/sim/continuous/stickslip.py",),
    "campaign and distributions": ("nhm_sym/experiments/campaign.py",
                                   "nhm_sym/experiments/campaign_runs.py",
                                   "nhm_sym/experiments/campaign_engine.py",
                                   "nhm_sym/experiments/distributions.py"),
    "FMU glue": ("templates/fmu/plant.c.jinja", "templates/fmu/controller.c.jinja"),
}  # fmt: skip
"""Issue 30: what was added after the list was first made, by area; each area has at least
two mutants (the files move: a mutant's file is its area's current path)."""


@pytest.mark.parametrize("area", list(ADDED_SINCE_THE_LIST))
def test_every_area_added_since_has_two_mutants(area: str) -> None:
    files = ADDED_SINCE_THE_LIST[area]
    assert sum(m.file in files for m in MUTANTS) >= 2, area


@pytest.mark.parametrize("m", MUTANTS, ids=[m.id for m in MUTANTS])
def test_no_bench_test_is_a_killer(m: mutation.Mutant) -> None:
    """A benchmark measures speed, not behaviour: it cannot be what kills a mutant."""
    assert not any(k.startswith(("bench/", "tests/test_bench.py")) for k in m.killers), m.id


@pytest.mark.parametrize("m", MUTANTS, ids=[m.id for m in MUTANTS])
def test_mutation_applies_to_the_current_tree(m: mutation.Mutant) -> None:
    assert mutation.occurrences(ROOT, m) == 1, f"{m.id}: old text not once in {m.file}"
    if m.file.endswith(".py"):
        # the mutated source still parses: a kill is the test's, not a syntax error's
        ast.parse((ROOT / m.file).read_text().replace(m.old, m.new))


@pytest.mark.parametrize("m", MUTANTS, ids=[m.id for m in MUTANTS])
def test_killers_exist_and_are_not_golden(m: mutation.Mutant) -> None:
    for node in m.killers:
        path, _, name = node.partition("::")
        source = (ROOT / path).read_text()
        if name:
            func = name.split("[")[0]
            assert f"def {func}(" in source, f"{m.id}: no test {node}"
            head = source.split(f"def {func}(")[0].rstrip().splitlines()[-1]
            assert "golden" not in head, f"{m.id}: killer {node} is a golden test"


@pytest.mark.mutation
def test_ci_subset_is_killed() -> None:
    proc = subprocess.run([sys.executable, str(RUNNER), "--ci"],
                          cwd=ROOT, capture_output=True, text=True, timeout=CI_TIMEOUT)  # fmt: skip
    assert proc.returncode == 0, proc.stdout + proc.stderr
    killed = [line for line in proc.stdout.splitlines() if line.startswith("KILLED")]
    assert len(killed) == sum(m.ci for m in MUTANTS), proc.stdout

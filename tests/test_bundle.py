"""A rig's bundle (``nhm-sym generate --rig``): the rig's parameters and rule gains as defaults.

The paper's rig file makes the committed ``generated/`` files again, byte for byte (the rule
at the rig preset is what the designs' defaults were derived from); another rig's headers
hold its values and the gain rule at its rate, delay and valve, computed here from the
rule's formulas, and the manifest records the file's SHA-256 and every gain in force.
"""

from __future__ import annotations

import hashlib
import json
import math
import re
from pathlib import Path

import pytest

from nhm_sym.cli import main
from nhm_sym.emit.bundle import RigBundle
from nhm_sym.emit.generate import render_all
from nhm_sym.rig import load_rig
from nhm_sym.rig_gains import HYDRAULIC_SEPARATION, PHASE_BUDGET, RigLimits

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
FUNCTIONS = ("nhm_reduced_plant_lugre_valve", "nhm_rig_reduced_ctrl")


def _bundle(name: str) -> tuple:
    rig = load_rig(EXAMPLES / name)
    p = rig.params
    limits = RigLimits(rig.rate_Hz, rig.delay_samples, p.f_v, p.zeta_v)
    bundle = RigBundle(p, limits, name, rig.digest, rig.name, dict(rig.offsets))
    return rig, render_all(FUNCTIONS, bundle)


@pytest.fixture(scope="module")
def paper() -> tuple:
    return _bundle("paper_rig.toml")


@pytest.fixture(scope="module")
def compact() -> tuple:
    return _bundle("compact_rig.toml")


def test_the_paper_rig_makes_generated_again(paper: tuple) -> None:
    _, files = paper
    committed = ROOT / "generated"
    names = [f"c/{n}.{s}" for n in FUNCTIONS for s in ("h", "c")]
    names += [f"c/nhm_ours_rig_reduced_controller.{s}" for s in ("h", "c")]
    names += [f"casadi/{n}.casadi" for n in FUNCTIONS]
    for rel in names:
        assert files[rel] == (committed / rel).read_bytes(), rel
    ours = {f["name"]: f for f in json.loads(files["manifest.json"])["functions"]}
    theirs = {f["name"]: f for f in json.loads((committed / "manifest.json").read_text())
              ["functions"]}  # fmt: skip
    for n in FUNCTIONS:
        assert ours[n] == theirs[n], n


def _defaults(header: bytes, macro: str) -> dict[str, float]:
    text = header.decode()
    block = text[text.index(f"#define {macro}_P_DEFAULT") :]
    block = block[: block.index("}")]
    return {m[1]: float(m[0]) for m in re.findall(r"([-+0-9.eE]+), /\* \d+ (\w+) \[", block)}


def test_another_rig_has_its_values_and_rule_gains(compact: tuple) -> None:
    rig, files = compact
    p = rig.params
    plant = _defaults(files["c/nhm_reduced_plant_lugre_valve.h"],
                      "NHM_REDUCED_PLANT_LUGRE_VALVE")  # fmt: skip
    assert (plant["A1"], plant["ps"], plant["beta"], plant["f_v"], plant["zeta_v"]) == (
        8e-4,
        1.2e7,
        1.4e9,
        30.0,
        0.8,
    )
    law = _defaults(files["c/nhm_rig_reduced_ctrl.h"], "NHM_RIG_REDUCED_CTRL")
    # the rule, from its formulas: the oil column's frequency (slowest at either end of the
    # stroke is not used: mid-stroke, as the rule), and the dead time of hold, delay, valve
    v_pis, v_rod = p.A1 * p.y01, p.phi1 * p.A1 * p.y01
    omega_h = math.sqrt(p.beta * p.A1**2 * (1 / v_pis + p.phi1**2 / v_rod) / p.m1)
    dead = 1.5 / 1000.0 + 2 * 0.8 / (2 * math.pi * 30.0)
    L = min(omega_h / HYDRAULIC_SEPARATION, PHASE_BUDGET / dead)
    assert law["L1"] == pytest.approx(L, rel=1e-12)
    assert law["gQ1"] == pytest.approx(L**2 / 4, rel=1e-12)
    assert law["ps"] == 1.2e7 and law["xv_max"] == 8e-4
    assert law["c01"] == pytest.approx(5e-12, rel=1e-12)  # the interval's midpoint


def test_the_manifest_records_the_rig(compact: tuple) -> None:
    rig, files = compact
    record = json.loads(files["manifest.json"])["rig"]
    digest = hashlib.sha256((EXAMPLES / "compact_rig.toml").read_bytes()).hexdigest()
    assert record["sha256"] == digest and record["file"] == "compact_rig.toml"
    assert record["parameters"]["beta"] == 1.4e9 and record["parameters"]["f_v"] == 30.0
    law = _defaults(files["c/nhm_rig_reduced_ctrl.h"], "NHM_RIG_REDUCED_CTRL")
    assert record["gains"]["nhm_rig_reduced_ctrl"]["L1"] == law["L1"]
    assert record["limits"] == {"sample_rate": 1000.0, "delay": 1, "valve_bandwidth": 30.0,
                                "valve_damping": 0.8}  # fmt: skip


def test_generate_refuses_to_write_a_bundle_into_generated(capsys: pytest.CaptureFixture) -> None:
    status = main(["generate", "--rig", str(EXAMPLES / "compact_rig.toml"), "--out",
                   str(ROOT / "generated")])  # fmt: skip
    assert status == 1
    assert "generated/ is the paper's rig" in capsys.readouterr().err
    assert main(["generate", "--no-fmu", "--out", "x"]) == 1

"""A rig file reaches every command and the Python API, and its parameters reach the plant
and the law together (issue 25, item 1).

The plant's and the law's parameter vectors of a prepared run are read element by element
and compared with the rig file's values: a run whose plant kept Table II while its law took
the file (or the other way round) fails here. Each command that takes ``--rig`` runs once,
short.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import nhm_sym
from nhm_sym import sim
from nhm_sym.cli import main
from nhm_sym.emit.bundle import RigBundle
from nhm_sym.experiments.campaign import campaign
from nhm_sym.manifest import function_info
from nhm_sym.params import Parameters
from nhm_sym.rig import load_rig
from nhm_sym.rig_gains import RigLimits
from nhm_sym.signals import StepSignal

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
COMPACT = EXAMPLES / "compact_rig.toml"
STEP = StepSignal(0.005)
SHORT_S = 0.05
"""s: runs long enough to have samples, short enough to cost nothing."""


@pytest.fixture(scope="module")
def compact() -> nhm_sym.Rig:
    return load_rig(COMPACT)


def _physical(names: tuple[str, ...], vector: np.ndarray) -> dict[str, float]:
    """The physical parameters among a port's elements (the rest are design constants)."""
    fields = Parameters.units()
    return {n: float(v) for n, v in zip(names, vector, strict=True) if n in fields}


def test_the_rig_reaches_plant_and_law_together(compact: nhm_sym.Rig) -> None:
    params, scenario, gains = sim.on_rig(compact, "ours_rig", "rig", None, None)
    run = sim.prepare("full_lugre", "ours_rig", STEP, scenario, params=params, gains=gains)
    assert run.pinfo is not None and run.cinfo is not None
    plant = _physical(run.pinfo.params.elements, run.pp)
    law = _physical(run.cinfo.params.elements, run.pc)
    assert plant and law
    for name, value in {**plant, **law}.items():
        assert value == compact.params.value(name), name
    # and the file sets values off Table II, so the check has something to catch
    assert plant["ps"] == 1.2e7 != Parameters().ps and law["A1"] == 8e-4 != Parameters().A1
    # the rig's loop: its rate, delay, valve and stroke, laid over the preset
    assert (scenario.control_rate, scenario.valve_bandwidth, scenario.spool_limit) == (
        compact.rate_Hz, 30.0, 8e-4)  # fmt: skip


def test_simulate_with_a_rig_is_that_rig_and_records_it(compact: nhm_sym.Rig) -> None:
    scenario = sim.Scenario(t_end=SHORT_S, progress=False)
    r = nhm_sym.simulate("full_lugre", "ours_rig", STEP, scenario, rig=compact)
    preload = compact.preload_gains("ours_rig")
    same = nhm_sym.simulate("full_lugre", "ours_rig", STEP, compact.over(scenario),
                            params=compact.params, gains=preload)  # fmt: skip
    np.testing.assert_array_equal(r.states, same.states)
    record = r.meta["rig"]
    assert record["sha256"] == compact.digest and record["source"] == str(COMPACT)
    assert record["params"]["ps"] == 1.2e7 and len(record["params"]) > 30
    with pytest.raises(nhm_sym.ParameterError, match="rig or params"):
        nhm_sym.simulate("full_lugre", "ours_rig", STEP, scenario, rig=compact,
                         params=Parameters())  # fmt: skip


def test_param_sets_plant_and_law_and_the_json_records_it(tmp_path: Path,
                                                           monkeypatch: pytest.MonkeyPatch,
                                                           ) -> None:  # fmt: skip
    import nhm_sym.reporting.simulate as report

    seen: dict = {}
    original = report.simulate

    def recording(*args: object, **kwargs: object) -> sim.SimulationResult:
        seen.update(kwargs)
        return original(*args, **kwargs)  # type: ignore[arg-type]

    monkeypatch.setattr(report, "simulate", recording)
    csv = tmp_path / "run.csv"
    assert main(["simulate", "--plant", "reduced_lugre", "--design", "ours_rig_reduced",
                 "--scenario", "rig", "--t-end", str(SHORT_S), "--param", "ps=9e6",
                 "--csv", str(csv)]) == 0  # fmt: skip
    assert seen["params"].ps == 9e6 and seen["rig"] is None
    run = sim.prepare("reduced_lugre", "ours_rig_reduced", STEP, "rig", params=seen["params"])
    assert run.pp[run.pinfo.params.elements.index("ps")] == 9e6
    assert run.pc[run.cinfo.params.elements.index("ps")] == 9e6
    meta = json.loads(csv.with_suffix(".json").read_text())["meta"]
    assert meta["params"]["ps"] == 9e6 and "gains_in_force" in meta


def test_simulate_takes_a_rig_file(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    csv = tmp_path / "run.csv"
    assert main(["simulate", "--rig", str(COMPACT), "--plant", "full_lugre", "--design",
                 "ours_rig", "--t-end", str(SHORT_S), "--param", "beta=1.2e9",
                 "--csv", str(csv)]) == 0  # fmt: skip
    meta = json.loads(csv.with_suffix(".json").read_text())["meta"]
    assert meta["rig"]["sha256"] == load_rig(COMPACT).digest
    assert meta["rig"]["params"]["beta"] == 1.2e9  # --param over the file
    assert meta["rig"]["params"]["ps"] == 1.2e7  # the file's own
    assert meta["gains_in_force"]["Fpre"] == pytest.approx(
        load_rig(COMPACT).preload_gains("ours_rig")["Fpre"])  # fmt: skip
    assert "scenario rig" in capsys.readouterr().out


def test_a_scenario_option_the_rig_file_sets_is_refused(capsys: pytest.CaptureFixture) -> None:
    status = main(["simulate", "--rig", str(COMPACT), "--design", "ours_rig",
                   "--sample-rate", "500"])  # fmt: skip
    assert status == 2
    assert "--sample-rate: the rig file" in capsys.readouterr().err


def test_gain_refusal_points_to_param_and_rig(capsys: pytest.CaptureFixture) -> None:
    assert main(["simulate", "--design", "ours_rig", "--gain", "ps=1e7"]) == 2
    err = capsys.readouterr().err
    assert "--param ps=VALUE" in err and "--rig FILE" in err


def test_campaign_on_a_rig_draws_its_uncertainty(compact: nhm_sym.Rig) -> None:
    c = campaign("ours_rig_reduced", runs=2, seed=1, scenario="rig", t_end=0.2, workers=1,
                 progress=False, rig=compact)  # fmt: skip
    assert c.rig is not None and c.rig["sha256"] == compact.digest
    drawn = [n for n in c.inputs if n != "noise_seed"]
    assert sorted(drawn) == sorted(
        q for k in compact.uncertainty if (q := nhm_sym.rig.quantities()[k].parameter)
    )
    for row in c.rows:
        assert not row["error"], row["error"]
        for name in drawn:
            key = next(k for k, q in nhm_sym.rig.quantities().items() if q.parameter == name)
            lo, hi = compact.uncertainty[key].interval(compact.params.value(name))
            assert max(lo, 0.0) <= row[name] <= hi, name
    with pytest.raises(nhm_sym.ParameterError, match="must be 'rig'"):
        campaign("ours_rig_reduced", runs=1, scenario="ideal", rig=compact)


def test_campaign_command_takes_a_rig_file(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    assert main(["campaign", "--rig", str(COMPACT), "--design", "ours_rig_reduced", "--runs",
                 "2", "--t-end", "0.2", "--workers", "1", "--no-figures", "--out",
                 str(tmp_path)]) == 0  # fmt: skip
    out = capsys.readouterr().out
    assert "rig compact" in out and "meets every target" in out
    record = json.loads((tmp_path / "campaign_ours_rig_reduced_compact_0_rig.json").read_text())
    assert record["sha256"] == load_rig(COMPACT).digest


def test_targets_command_takes_a_rig_file(capsys: pytest.CaptureFixture) -> None:
    assert main(["targets", "--rig", str(COMPACT), "--design", "ours_rig_reduced"]) == 0
    out = capsys.readouterr().out
    assert "rig file compact" in out and "ours_rig_reduced:" in out


def test_controller_on_a_rig_has_the_bundles_law(compact: nhm_sym.Rig) -> None:
    c = nhm_sym.Controller("ours_rig", 1.0 / compact.rate_Hz, rig=compact)
    p = compact.params
    limits = RigLimits(compact.rate_Hz, compact.delay_samples, p.f_v, p.zeta_v)
    bundle = RigBundle(p, limits, str(COMPACT), compact.digest, compact.name,
                       dict(compact.offsets))  # fmt: skip
    names = function_info(c.law).params.elements
    for name, value in bundle.gains()["ours_rig"].items():
        assert c.p[names.index(name)] == pytest.approx(value, rel=1e-12), name
    for name, value in _physical(names, c.p).items():
        assert value == p.value(name), name
    with pytest.raises(nhm_sym.ParameterError, match="sample period"):
        nhm_sym.Controller("ours_rig", 2e-3, rig=compact)


def test_analyze_takes_a_rig_file(capsys: pytest.CaptureFixture) -> None:
    """The paper's rig file is the rig preset: the same analysis line for line (the header
    aside); the compact rig's is its own."""
    args = ["analyze", "--design", "ours_rig_reduced"]
    outputs = []
    for extra in ([], ["--rig", str(EXAMPLES / "paper_rig.toml")], ["--rig", str(COMPACT)]):
        assert main(args + extra) == 0
        outputs.append(capsys.readouterr().out.splitlines())
    preset, paper, compact = outputs
    assert paper[1:] == preset[1:] and "rig file paper" in paper[0]
    assert "30 Hz, damping 0.8" in compact[0] and compact[2:] != preset[2:]
    assert main(args + ["--rig", str(COMPACT), "--rate", "500"]) == 2
    assert "the rig file sets the sampling" in capsys.readouterr().err


def test_fmu_takes_a_rig_file(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    """The FMU of a rig file is built from its bundle: its parameters' start values are the
    file's."""
    import xml.etree.ElementTree as ET
    import zipfile

    assert main(["fmu", "--rig", str(COMPACT), "--plant", "reduced_lugre", "--out",
                 str(tmp_path)]) == 0  # fmt: skip
    assert "FMUs from the bundle" in capsys.readouterr().out
    with zipfile.ZipFile(tmp_path / "nhm_reduced_plant_lugre.fmu") as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    start = {v.get("name"): float(v[0].get("start", "nan"))
             for v in root.iter("ScalarVariable") if v.get("causality") == "parameter"}  # fmt: skip
    assert start["ps"] == 1.2e7 and start["A1"] == 8e-4
    manifest = json.loads((tmp_path / "generated" / "manifest.json").read_text())
    assert manifest["rig"]["sha256"] == load_rig(COMPACT).digest
    assert main(["fmu", "--rig", str(COMPACT), "--generated", "generated", "--out",
                 str(tmp_path)]) == 1  # fmt: skip

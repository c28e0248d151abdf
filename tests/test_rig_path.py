"""The whole path of a user's rig, end to end (issue 25, item 5): a log of the rig ->
``identify`` -> the identified rig file -> ``generate --rig`` -> the rig design's C
controller on that rig -> a campaign over the identified uncertainty, with its verdict.

The rig is the paper's, one cylinder, off nominal as ``tests/test_identify.py``'s truth
(the identification's accuracy is checked there); the log is the product's own sampled
loop's. What this test holds is that each step reads what the one before wrote: the
bundle records the identified file's digest and its values, the C controller built on the
identified rig holds the bundle's defaults, and the campaign draws the identified ranges.
The README's "Your rig" section shows these commands.
"""

from __future__ import annotations

import csv
import json

import pytest
from test_identify import LOG_S, REFERENCE, truth_rigs

import nhm_sym
from nhm_sym.cli import main
from nhm_sym.experiments.campaign_table import read_table
from nhm_sym.identify.synthetic import rig_log
from nhm_sym.rig import dump_rig, load_rig

DESIGN = "ours_rig_reduced"
LAW = "nhm_rig_reduced_ctrl"
PLANT = "nhm_reduced_plant_lugre_valve"
RUNS = 4
"""Campaign runs: enough for a verdict line over several draws, few enough to be quick."""
CAMPAIGN_S = 1.0
"""s per campaign run (the targets are set for 3 s; the verdict says so)."""


@pytest.fixture(scope="module")
def path(tmp_path_factory: pytest.TempPathFactory) -> dict:
    tmp = tmp_path_factory.mktemp("rig_path")
    rig, truth = truth_rigs()
    rig_file, log, ident = tmp / "my_rig.toml", tmp / "log.csv", tmp / "my_rig_identified.toml"
    rig_file.write_text(dump_rig(rig))
    rig_log(truth, REFERENCE, LOG_S, seed=5, path=log, interval="cvodes")
    steps = {
        "identify": ["identify", str(log), "--rig", str(rig_file), "--out", str(ident)],
        "generate": ["generate", "--rig", str(ident), "--out", str(tmp / "my_rig"), "--no-fmu"],
        "campaign": ["campaign", "--rig", str(ident), "--design", DESIGN, "--runs", str(RUNS),
                     "--t-end", str(CAMPAIGN_S), "--workers", "1", "--no-figures", "--out",
                     str(tmp / "campaign")],
    }  # fmt: skip
    status = {name: main(argv) for name, argv in steps.items()}
    return {"tmp": tmp, "status": status, "ident": ident, "truth": truth, "rig": rig}


def test_every_step_succeeds(path: dict) -> None:
    assert path["status"] == {"identify": 0, "generate": 0, "campaign": 0}


def test_the_bundle_is_the_identified_rigs(path: dict) -> None:
    ident = load_rig(path["ident"])
    manifest = json.loads((path["tmp"] / "my_rig" / "manifest.json").read_text())
    assert manifest["rig"]["sha256"] == ident.digest
    plant = next(f for f in manifest["functions"] if f["name"] == PLANT)
    defaults = dict(zip(plant["params"]["elements"], plant["params"]["defaults"], strict=True))
    for name in ("beta", "C1", "c1", "f_v", "zeta_v"):  # what identify estimated
        assert defaults[name] == pytest.approx(ident.params.value(name), rel=1e-12), name
    # identify moved beta off the file's nominal towards the truth: the bundle carries that
    assert abs(ident.params.beta - path["truth"].params.beta) < abs(
        path["rig"].params.beta - path["truth"].params.beta)  # fmt: skip


def test_the_c_controller_on_the_identified_rig_holds_the_bundles_law(path: dict) -> None:
    ident = load_rig(path["ident"])
    manifest = json.loads((path["tmp"] / "my_rig" / "manifest.json").read_text())
    law = next(f for f in manifest["functions"] if f["name"] == LAW)
    names = law["params"]["elements"]
    c = nhm_sym.Controller(DESIGN, 1.0 / ident.rate_Hz, rig=ident)
    for i, (name, default) in enumerate(zip(names, law["params"]["defaults"], strict=True)):
        assert c.p[i] == pytest.approx(default, rel=1e-12), name


def test_the_campaign_draws_the_identified_ranges_and_gives_a_verdict(path: dict) -> None:
    ident = load_rig(path["ident"])
    name = f"campaign_{DESIGN}_{ident.name}_0"
    record = json.loads((path["tmp"] / "campaign" / f"{name}_rig.json").read_text())
    assert record["sha256"] == ident.digest
    table = next((path["tmp"] / "campaign").glob(f"{name}.*"))  # Parquet or CSV
    assert table.stat().st_size > 0
    lo, hi = ident.uncertainty["beta_Pa"].range
    # the command's own rows, as it wrote them (running the campaign again here would only
    # repeat the same seeded runs)
    rows = read_table(table)
    assert sorted(r["run"] for r in rows) == list(range(RUNS))
    assert all(lo <= r["beta"] <= hi for r in rows)
    assert all(not r["error"] for r in rows)
    assert all(isinstance(r["meets_targets"], bool) for r in rows)
    if table.suffix == ".csv":  # read_table takes any text but "True" for False
        with table.open(newline="") as fh:
            assert all(r["meets_targets"] in ("True", "False") for r in csv.DictReader(fh))

"""``nhm-sym range --rig FILE``: the range on a rig file's rig.

What has to hold: the file's physical parameters reach the law and the plant together (told
by the flow-bias estimate at rest, against the leakage bias worked out here by hand), the
pressure target is judged at the file's own supply, the axes default to the file's own
point, the paper's rig file is the range's default run to the last bit, and a rig given
twice or a file that is not there is refused, naming it.
"""

from __future__ import annotations

import contextlib
import csv
import hashlib
import io
import json
import shlex
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from nhm_sym import cli
from nhm_sym.errors import ParameterError
from nhm_sym.experiments import valve_box as vb
from nhm_sym.experiments import valve_range as vr
from nhm_sym.experiments import valve_range_runs as vr_runs
from nhm_sym.params import Parameters
from nhm_sym.reporting import valve_range as rv
from nhm_sym.rig import load_rig

ROOT = Path(__file__).resolve().parents[1]
PAPER_RIG = ROOT / "examples" / "paper_rig.toml"
COMPACT_RIG = ROOT / "examples" / "compact_rig.toml"
"""A 30 Hz proportional valve (damping 0.8) at 1 kHz, one sample, a 120 bar supply."""
LEAKAGE = 0.5
"""The leakage deviation of the range's leakiest plant case (+50 %)."""
BIAS_REL = 0.05
"""How close the estimate at rest comes to the leakage bias worked out by hand: within 5 %
(the bypass's regularised root and the LuGre bristle's rest move it by a per cent or so; the
sensors' noise averages out over the run's end)."""
KNOWN_REL = 0.05
"""With the leakage in the rig file the law's model is the plant's: what the estimate holds
at rest is then the model's small remainders (the regularised root), under 5 % of the
unknown leakage's bias."""
END_WINDOW = 0.5
"""s: the run's end over which the estimate at rest is averaged (the sensors' noise in it)."""
POINT = vr.Corner(30.0, 1000.0, 1, "step 1 mm", "nominal", 0.7)
"""The reduced design's loop at a 30 Hz valve settles its estimate in a fraction of the 3 s."""


def _leaky_rig_file(tmp: Path) -> Path:
    """The paper's rig file with both leakage coefficients +50 % and no uncertainty on them
    (as known: the law's interval moves with the value, docs/your_rig.md)."""
    lines = []
    for line in PAPER_RIG.read_text().splitlines():
        if line.startswith(("c1_m3_per_s_Pa = {", "c2_m3_per_s_Pa = {")):
            continue
        lines.append(line.replace("_m3_per_s_Pa = 1.0e-11", "_m3_per_s_Pa = 1.5e-11"))
    path = tmp / "leaky_rig.toml"
    path.write_text("\n".join(lines) + "\n")
    p = load_rig(path).params
    assert p.c1 == p.c2 == pytest.approx(1.5e-11)  # the edit took
    assert p.c01 == p.c02 == pytest.approx(1.5e-11)  # and the law's nominal is the file's
    return path


def _bias_at_rest(params: Parameters) -> float:
    """m/s, by hand: a leakage deviation of ``LEAKAGE c1`` moves piston 1 at rest by
    ``LEAKAGE c1 (p_rod - p_pis)/A1``, the rest's difference ``ps (1 - phi)/(1 + phi)``
    (the valve's two metering edges pass the same flow: ``p_pis = ps - p_rod``)."""
    dp = params.ps * (1 - params.phi1) / (1 + params.phi1)
    return LEAKAGE * params.c1 * dp / params.A1


def _qhat_at_rest(run: object) -> float:
    t = run.t  # type: ignore[attr-defined]
    end = t >= t[-1] - END_WINDOW
    return float(np.mean(run["Qhat1"][end]))  # type: ignore[index]


def test_a_rig_file_s_leakage_reaches_the_law_and_the_plant(tmp_path: Path) -> None:
    """The leakage bias the estimate takes up at rest is the law's leakage less the plant's.
    Table II's law on the rig file's plant (+50 %, as the range's case): the bias. The rig
    file's law on its own plant: none. The rig file's law on Table II's plant (the case
    moving the file's leakage back by a third): the bias with the other sign. A rig that
    reached the plant alone, or neither, would give 0 or two thirds of it there."""
    nominal = Parameters()
    rig = load_rig(_leaky_rig_file(tmp_path))
    unknown = replace(POINT, case="leaky", plant=vr.PlantCase(leakage=LEAKAGE))
    back = replace(POINT, case="Table II's", plant=vr.PlantCase(leakage=-1.0 / 3.0))
    assert back.plant_case.actual(rig.params).c1 == pytest.approx(nominal.c1)
    assert rig.params.c1 == pytest.approx(unknown.plant_case.actual(nominal).c1)
    bias = _bias_at_rest(nominal)
    q_unknown = _qhat_at_rest(vr.run_corner("ours_rig_reduced", unknown))
    q_known = _qhat_at_rest(vr.run_corner("ours_rig_reduced", POINT, rig=rig))
    q_back = _qhat_at_rest(vr.run_corner("ours_rig_reduced", back, rig=rig))
    assert abs(q_unknown) == pytest.approx(bias, rel=BIAS_REL)
    assert abs(q_known) < KNOWN_REL * bias
    assert q_back == pytest.approx(-q_unknown, rel=BIAS_REL)


def test_the_paper_s_rig_file_is_the_range_s_default_run() -> None:
    """examples/paper_rig.toml is Table II with the rig preset's sensors: on it, a corner's
    run is the run without a rig file, every sample."""
    corner = replace(POINT, case="target", reference="sine 5 mm 2 Hz")
    plain = vr.run_corner("ours_rig_reduced", corner, seed=1)
    on_file = vr.run_corner("ours_rig_reduced", corner, seed=1, rig=load_rig(PAPER_RIG))
    for name in ("y1", "p1", "p3", "xv1", "Qhat1", "uc1"):
        np.testing.assert_array_equal(on_file[name], plain[name], err_msg=name)


NOISE_REL = 0.05
"""How close the measured pressure's error comes to the rig file's noise over a run's 3001
samples: the standard deviation of a sample of n draws scatters by about 1/sqrt(2 n),
1.3 %; 5 % is four times that."""


def test_the_runs_read_the_rig_file_s_sensors(tmp_path: Path) -> None:
    """The paper's rig with ten times its pressure sensors' noise: what the controller read
    of ``p1`` is off the plant's by that noise, where the preset's is a tenth of it."""
    text = PAPER_RIG.read_text().replace("pressure_noise_Pa = 2.0e4", "pressure_noise_Pa = 2.0e5")
    path = tmp_path / "noisy_rig.toml"
    path.write_text(text)
    rig = load_rig(path)
    assert rig.pressure_noise_Pa == 2.0e5 and rig.pressure_resolution_Pa == 0.0

    def reading_error(run: object) -> float:
        samples = run.samples  # type: ignore[attr-defined]
        i = samples.inputs.index("p1")
        n = min(len(run.t), samples.measured.shape[0])  # type: ignore[attr-defined]
        return float(np.std(samples.measured[:n, i] - run["p1"][:n]))  # type: ignore[index]

    noisy = reading_error(vr.run_corner("ours_rig_reduced", POINT, rig=rig))
    assert noisy == pytest.approx(2.0e5, rel=NOISE_REL)
    assert reading_error(vr.run_corner("ours_rig_reduced", POINT)) < 0.2 * noisy


def test_the_pressure_target_is_judged_at_the_run_s_own_supply() -> None:
    """85 bar is above Table II's ceiling (79 bar) and below a 120 bar rig's (119 bar)."""
    m = vr.CornerMetrics("ours_rig", POINT, 1e-5, 0.3, 1e-6, float("nan"), 1e-7, 1e-7,
                         2e5, 85e5, False, True)  # fmt: skip
    assert not vr.checks(m)["pressures"]
    assert vr.checks(replace(m, supply=1.2e7))["pressures"]
    assert not vr.checks(replace(m, supply=1.2e7, min_pressure=0.9e5))["pressures"]


def _range(args: list[str]) -> tuple[int, str]:
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        status = cli.main(["range", *args])
    return status, buf.getvalue()


def test_the_range_on_a_rig_file_runs_the_rig_s_own_point(tmp_path: Path) -> None:
    """No axis given: the file's valve, damping, rate and delay, no interior point; the row
    is the rig's run at that corner, its supply the file's, and range.json records the file
    by its SHA-256 and a command line that spells itself out again."""
    out = tmp_path / "out"
    status, text = _range(["--out", str(out), "--rig", str(COMPACT_RIG), "--design",
                           "ours_rig_reduced", "--reference", "step 1 mm", "--case", "nominal",
                           "--seed", "0", "--workers", "1"])  # fmt: skip
    assert status == 0, text
    with (out / "range.csv").open(newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 1
    row = rows[0]
    assert (row["valve"], row["damping"], row["rate"], row["delay"]) == (
        "30.0",
        "0.8",
        "1000.0",
        "1",
    )
    assert float(row["supply"]) == 1.2e7
    rig = load_rig(COMPACT_RIG)
    corner = vr.Corner(30.0, 1000.0, 1, "step 1 mm", "nominal", 0.8)
    again = vr.measure_one("ours_rig_reduced", corner, 0, rig=rig)
    assert float(row["peak_error"]) == again.peak_error
    assert float(row["peak_pressure"]) == again.peak_pressure
    meta = json.loads((out / "range.json").read_text())
    assert meta["rig"]["sha256"] == hashlib.sha256(COMPACT_RIG.read_bytes()).hexdigest()
    assert meta["rig"]["params"]["ps"] == 1.2e7
    words = shlex.split(meta["command"])
    assert words[words.index("--rig") + 1] == str(COMPACT_RIG)
    assert words[words.index("--interior") + 1] == "0"
    args = cli.build_parser().parse_args(words[1:])
    assert " ".join(["nhm-sym", *rv.command_line(args, load_rig(COMPACT_RIG))]) == meta["command"]


def test_an_axis_given_with_a_rig_file_stands_in_for_the_file_s() -> None:
    parser = cli.build_parser()
    args = parser.parse_args(["range", "--rig", str(COMPACT_RIG), "--valve", "10",
                              "--interior", "2"])  # fmt: skip
    axes = rv.chosen_axes(args, load_rig(COMPACT_RIG))
    assert axes["valve"] == (10.0,)
    assert (axes["damping"], axes["rate"], axes["delay"]) == ((0.8,), (1000.0,), (1,))
    assert rv.interior_count(args) == 2
    plain = parser.parse_args(["range"])
    assert rv.chosen_axes(plain)["valve"] == rv.DEFAULT_VALVES
    assert rv.interior_count(plain) == rv.DEFAULT_INTERIOR


def test_the_margins_on_a_rig_file_are_the_rig_s(tmp_path: Path) -> None:
    """Linearised at rest, the estimate holds the law's leakage less the plant's, as in the
    run above: the bias unknown, none known, the bias's opposite with the rig file's law on
    Table II's plant; run_margins passes the rig through."""
    rig = load_rig(_leaky_rig_file(tmp_path))
    point = vb.BoxPoint(30.0, 0.7, 1000.0, 1, vr.PlantCase())
    known = vb.box_margins("ours_rig_reduced", point, rig=rig)
    unknown = vb.box_margins(
        "ours_rig_reduced", replace(point, plant=vr.PlantCase(leakage=LEAKAGE))
    )
    table_ii = replace(point, plant=vr.PlantCase(leakage=-1.0 / 3.0))
    back = vb.box_margins("ours_rig_reduced", table_ii, rig=rig)
    bias = _bias_at_rest(Parameters())
    assert abs(unknown.estimates[0]) == pytest.approx(bias, rel=BIAS_REL)
    assert abs(known.estimates[0]) < KNOWN_REL * bias
    assert back.estimates[0] == pytest.approx(-unknown.estimates[0], rel=BIAS_REL)
    assert vr_runs.run_margins(["ours_rig_reduced"], [point], 1, rig) == [known]


def test_a_rig_and_parameters_together_are_refused() -> None:
    rig = load_rig(PAPER_RIG)
    with pytest.raises(ParameterError, match="rig or params, not both"):
        vr.run_corner("ours_rig_reduced", POINT, Parameters(), rig=rig)
    with pytest.raises(ParameterError, match="must be a Rig"):
        vr.run_corner("ours_rig_reduced", POINT, rig="examples/paper_rig.toml")  # type: ignore[arg-type]
    with pytest.raises(ParameterError, match="rig or params, not both"):
        vb.box_margins("ours_rig_reduced", vb.BoxPoint(30.0, 0.7, 1000.0, 1, vr.PlantCase()),
                       Parameters(), rig=rig)  # fmt: skip


def test_a_missing_rig_file_is_refused_naming_it(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    missing = tmp_path / "no_such_rig.toml"
    status = cli.main(["range", "--out", str(tmp_path / "out"), "--rig", str(missing),
                       "--workers", "1"])  # fmt: skip
    assert status != 0
    assert str(missing) in capsys.readouterr().err
    assert not (tmp_path / "out").exists()


SHORT_RIG = b"""[rig]
name = "short"
plant = "full_lugre"

[strokes]
y01_m = 0.02
y02_m = 0.02

[sampling]
rate_Hz = 333.0
"""
"""A rig of 20 mm strokes at 333 Hz: the 30 mm step leaves its stroke, and 333 Hz holds no
whole number of samples in a period of the 2 Hz sine."""


def test_what_the_rig_file_makes_impossible_is_refused_naming_its_key(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Before any run: the file's rate by its key (the user gave no --rate), a reference past
    the file's stroke by the reference's name and the stroke's keys."""
    path = tmp_path / "short_rig.toml"
    path.write_bytes(SHORT_RIG)
    out = tmp_path / "out"
    assert cli.main(["range", "--out", str(out), "--rig", str(path)]) != 0
    err = capsys.readouterr().err
    assert f"the rig file {path}'s [sampling] rate_Hz = 333" in err and "166.5" in err
    assert cli.main(["range", "--out", str(out), "--rig", str(path), "--rate", "1000"]) != 0
    err = capsys.readouterr().err
    assert "--reference 'step 30 mm'" in err and "[strokes] y01_m, y02_m" in err
    assert "0.03 m" in err
    assert not out.exists()

"""``nhm-sym range`` end to end on tiny subsets, against an independent reading of its runs;
its bad flags; the box's margins off nominal against the analysis called directly, at a
rest point found by a simulated run rather than by Newton's method.

The issue's targets are typed here again (:data:`ISSUE_TARGETS`), apart from
``nhm_sym.experiments.valve_range``'s constants, and the CSV is read with :mod:`csv` alone.
"""

from __future__ import annotations

import csv
import math
import re
import statistics
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from nhm_sym import cli, sim
from nhm_sym.analysis.linear import linearise, margins, residual, run_point
from nhm_sym.analysis.loopmap import Sampling, build
from nhm_sym.errors import ParameterError, SimulationError
from nhm_sym.experiments import valve_box as vb
from nhm_sym.experiments import valve_range as vr
from nhm_sym.experiments import valve_range_corners
from nhm_sym.experiments import valve_range_runs as vr_runs
from nhm_sym.params import Parameters
from nhm_sym.reporting import commands, range_docs
from nhm_sym.reporting import valve_range as rv
from nhm_sym.signals import StepSignal

ISSUE_TARGETS = {"peak_error": 0.3e-3, "settling": 0.6, "final_error": 10e-6,
                 "rms_error": 50e-6, "jitter_step": 10e-6, "jitter_std": 10e-6}  # fmt: skip
"""Issue 26's bounds, SI (m, s): the step's peak error, settling, final error; the sine's RMS
error; the spool jitter on both."""
PRESSURE_CLEARANCE_BAR = 1.0
"""Issue 26: every chamber inside (1 bar, ps - 1 bar)."""
SCALES = {"mm": 1e3, "s": 1.0, "um": 1e6, "bar": 1e-5}
PRINTED = {"peak error": "peak_error", "settling": "settling", "final error": "final_error",
           "RMS error": "rms_error", "spool jitter, RMS step": "jitter_step",
           "spool jitter, std": "jitter_std", "lowest pressure": "min_pressure",
           "highest pressure": "peak_pressure"}  # fmt: skip
"""The printed targets and the CSV column each is the worst of."""
TINY = ["--design", "ours_rig_reduced", "--valve", "30", "--damping", "0.7", "--rate", "250",
        "--delay", "1", "--delay", "3", "--reference", "step 10 mm", "--reference",
        "sine 5 mm 2 Hz", "--case", "target", "--seed", "0", "--seed", "1", "--interior", "1",
        "--workers", "1"]  # fmt: skip
"""Four corners and one interior point at 250 Hz (runs of a tenth of a second), two seeds."""
REST_TIME = 2.0
"""s: the noise-free run's length; its estimate settles at ``L`` of some 80 1/s in a tenth."""
REST_RESIDUAL = 1e-9
"""The run's last state through the analysis' one-step map, ``(step(s) - s) / scale``: a
fixed point to the run's solver tolerances (Newton's stops at 1e-10)."""
REST_REL = 1e-3
"""Relative, the run's rest against Newton's: at rest the LuGre bristle holds whatever
deflection its history left (a family of rest points, the pressures shifted by a few hundred
Pa between them); the run and Newton's method stop on different members of it. The leakage
bias the estimate takes up is 500 times the nominal rest's, so this still tells them apart."""


def _rows(path: Path) -> list[dict[str, str]]:
    with path.open(newline="") as fh:
        return list(csv.DictReader(fh))


def _worst_lines(out: str, design: str) -> dict[str, tuple[float, str, float, str]]:
    """``{target: (worst, unit, median, where)}`` from the printed block of ``design``."""
    block = out.split(f"{design}: ", 1)[1]
    found = {}
    pattern = r"^  worst (.+?): (\S+) (\w+) \(median over \d+ seeds (\S+) \w+; .*?\) at (.+)$"
    for m in re.finditer(pattern, block, re.M):
        found[m.group(1)] = (float(m.group(2)), m.group(3), float(m.group(4)), m.group(5))
    return found


def _key(r: dict[str, str]) -> tuple[str, ...]:
    return tuple(r[c] for c in ("design", "valve", "damping", "rate", "delay", "reference",
                                "case", "friction", "leakage", "beta", "mass"))  # fmt: skip


def _met(r: dict[str, str]) -> bool:
    """The issue's verdict on one CSV row, from its columns alone."""
    ps_bar = float(r["supply"]) * 1e-5  # the run's own supply (a rig file's, or Table II's)
    step = r["reference"].startswith("step")
    names = ("peak_error", "settling", "final_error") if step else ("rms_error",)
    ok = all(float(r[n]) <= ISSUE_TARGETS[n] for n in (*names, "jitter_step", "jitter_std"))
    ok &= PRESSURE_CLEARANCE_BAR < float(r["min_pressure"]) * 1e-5
    ok &= float(r["peak_pressure"]) * 1e-5 < ps_bar - PRESSURE_CLEARANCE_BAR
    return ok and r["limit_cycle"] == "False" and r["completed"] == "True"


@pytest.fixture(scope="module")
def tiny(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, str, int]:
    out = tmp_path_factory.mktemp("range")
    import contextlib
    import io

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        status = cli.main(["range", "--out", str(out), *TINY])
    return out, buf.getvalue(), status


def test_the_printed_worst_cases_are_the_csv_s(tiny: tuple[Path, str, int]) -> None:
    out, text, status = tiny
    assert status == 0  # no --check-targets: the tables are the result, whatever they say
    rows = _rows(out / "range.csv")
    assert len(rows) == 5 * 2  # 4 corners and 1 interior point, 2 seeds each
    assert {r["seed"] for r in rows} == {"0", "1"}
    printed = _worst_lines(text, "ours_rig_reduced")
    assert set(printed) == set(PRINTED)
    for target, column in PRINTED.items():
        worst, unit, median, where = printed[target]
        have = [r for r in rows if not math.isnan(float(r[column]))]
        pick = min if target == "lowest pressure" else max
        at = pick(have, key=lambda r: float(r[column]))
        assert worst == pytest.approx(float(at[column]) * SCALES[unit], rel=5e-3), target
        seeds = [float(r[column]) for r in have if _key(r) == _key(at)]
        assert len(seeds) == 2
        assert median == pytest.approx(statistics.median(seeds) * SCALES[unit], rel=5e-3)
        assert where.startswith(f"{float(at['valve']):.3g} Hz"), (target, where)
        assert f"{at['reference']}, " in where


def test_the_verdicts_are_the_issue_s_on_every_seed(tiny: tuple[Path, str, int]) -> None:
    out, text, _ = tiny
    rows = _rows(out / "range.csv")
    for r in rows:
        assert (r["met"] == "True") == _met(r), r
    points: dict[tuple[str, ...], bool] = {}
    for r in rows:
        points[_key(r)] = points.get(_key(r), True) and _met(r)
    met = sum(points.values())
    assert f"ours_rig_reduced: {met} of {len(points)} points meet every target" in text
    md = (out / "range.md").read_text()
    assert f"| ours_rig_reduced | {met} of {len(points)} |" in md
    assert md.startswith("Written by `nhm-sym range --out ")


def test_a_row_is_its_run_and_the_seed_is_the_noise_s(tiny: tuple[Path, str, int]) -> None:
    """The CSV holds what one run at its corner with its seed measures, and the seeds draw
    different noise (the jitter, read off the noisy spool, differs)."""
    out, _, _ = tiny
    rows = _rows(out / "range.csv")
    first = rows[0]
    corner = vr.Corner(float(first["valve"]), float(first["rate"]), int(first["delay"]),
                       first["reference"], first["case"], float(first["damping"]))  # fmt: skip
    again = vr.measure_one("ours_rig_reduced", corner, int(first["seed"]))
    for column in ("peak_error", "final_error", "jitter_std", "min_pressure"):
        assert float(first[column]) == getattr(again, column)
    other = next(r for r in rows if _key(r) == _key(first) and r["seed"] != first["seed"])
    assert float(other["jitter_std"]) != float(first["jitter_std"])
    interior = [r for r in rows if r["case"].startswith("interior")]
    assert interior and all(float(r["beta"]) != 0.0 for r in interior)


def test_the_csv_reads_back_as_written(tiny: tuple[Path, str, int], tmp_path: Path) -> None:
    out, _, _ = tiny
    rows = vr_runs.read_runs_csv(out / "range.csv")
    again = vr_runs.write_runs_csv(rows, tmp_path / "again.csv")
    assert again.read_text() == (out / "range.csv").read_text()


@pytest.mark.parametrize(
    ("argv", "status"),
    [(["--valve", "10", "--rate", "250", "--delay", "5"], commands.TARGETS_MISSED),
     (["--valve", "30", "--rate", "1000", "--delay", "1"], 0)],
)  # fmt: skip
def test_check_targets_exit_status(
    argv: list[str], status: int, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """The slowest corner misses the 10 mm step's peak error; 30 Hz at 1 kHz meets the
    1 mm step's targets (docs/valve_range.md)."""
    base = ["range", "--out", str(tmp_path), "--design", "ours_rig_reduced", "--damping", "0.7",
            "--reference", "step 1 mm" if status == 0 else "step 10 mm", "--case", "target",
            "--seed", "0", "--interior", "0", "--workers", "1", "--check-targets"]  # fmt: skip
    assert cli.main([*base, *argv]) == status
    err = capsys.readouterr().err
    assert ("target missed" in err) == (status != 0), err
    if status:
        assert "peak error" in err and "10 Hz (0.7), 250 Hz, 5 samples" in err


@pytest.mark.parametrize(
    ("argv", "said"),
    [(["--valve", "0"], "--valve"), (["--rate", "nan"], "--rate"),
     (["--delay", "-1"], "--delay"), (["--reference", "ramp"], "--reference"),
     (["--case", "hot"], "--case"), (["--design", "paper"], "--design"),
     (["--seed", "x"], "--seed"), (["--interior", "-2"], "--interior"),
     (["--hold", "0"], "--hold"), (["--hold", "nan"], "--hold")],
)  # fmt: skip
def test_bad_values_are_refused_by_flag(
    argv: list[str], said: str, capsys: pytest.CaptureFixture[str]
) -> None:
    with pytest.raises(SystemExit) as exc:
        cli.main(["range", *argv])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert said in err and argv[1] in err, err


@pytest.mark.parametrize(
    ("argv", "said"),
    [(["--rate", "333", "--reference", "sine 5 mm 2 Hz"], "--rate 333"),
     (["--rate", "1"], "--rate 1"), (["--margin-points", "3"], "--margin-points 3"),
     (["--workers", "0"], "--workers 0"),
     (["--hold", "3", "--reference", "sine 5 mm 2 Hz"], "--hold 3"),
     (["--hold", "61"], "--hold 61")],
)  # fmt: skip
def test_what_a_run_would_refuse_is_refused_first(
    argv: list[str], said: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert cli.main(["range", "--out", str(tmp_path), *argv]) == 2
    assert said in capsys.readouterr().err
    assert not list(tmp_path.iterdir())  # nothing run, nothing written


HELD = ["--design", "ours_rig_reduced", "--valve", "10", "--damping", "0.5", "--rate", "1000",
        "--delay", "1", "--reference", "step 1 mm", "--reference", "sine 5 mm 2 Hz",
        "--case", "low friction", "--seed", "0", "--interior", "0", "--workers", "1",
        "--hold", "3"]  # fmt: skip
"""The held step's corner of tests/test_range_held_step.py and a sine beside it."""


def test_hold_holds_the_steps_and_not_the_sines(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """``--hold 3``: the step's row is the run of its corner held 3 s (its figures read from
    where it starts), the sine's is not held, and the command line and the printed worst
    cases say so."""
    assert cli.main(["range", "--out", str(tmp_path), *HELD]) == 0
    text = capsys.readouterr().out
    rows = {r["reference"]: r for r in _rows(tmp_path / "range.csv")}
    assert set(rows) == {"step 1 mm", "sine 5 mm 2 Hz"}
    assert float(rows["step 1 mm"]["hold"]) == 3.0 and float(rows["sine 5 mm 2 Hz"]["hold"]) == 0
    corner = vr.Corner(10.0, 1000.0, 1, "step 1 mm", "low friction", 0.5, hold=3.0)
    again = vr.measure_one("ours_rig_reduced", corner, 0)
    for column in ("peak_error", "settling", "final_error", "jitter_std", "min_pressure"):
        assert float(rows["step 1 mm"][column]) == getattr(again, column), column
    assert again.peak_error <= ISSUE_TARGETS["peak_error"]  # the held figure of the docs
    assert "--hold 3" in (tmp_path / "range.json").read_text()
    assert "step 1 mm after a 3 s hold" in text


def test_the_help_s_names_are_the_experiment_s() -> None:
    assert rv.REFERENCE_NAMES == tuple(vr.REFERENCES)
    assert rv.CASE_NAMES == tuple(vr.CASES)
    assert rv.HOLD_LIMIT == valve_range_corners.MAX_HOLD


def test_interior_points_are_seeded_and_inside_the_box() -> None:
    a, b = vb.interior_points(40, 3), vb.interior_points(40, 3)
    assert a == b and a != vb.interior_points(40, 4)
    for p in a:
        assert vb.VALVES[0] <= p.valve <= vb.VALVES[1]
        assert vb.DAMPINGS[0] <= p.damping <= vb.DAMPINGS[1]
        assert vb.RATES[0] <= p.rate <= vb.RATES[1] and p.rate % 2 == 0
        assert vb.DELAYS[0] <= p.delay <= vb.DELAYS[1]
        for name, span in vb.PLANT_SPANS.items():
            assert -span <= getattr(p.plant, name) <= span
    corners = vb.interior_corners(40, 3)
    assert [(c.valve, c.rate, c.plant) for c in corners] == [(p.valve, p.rate, p.plant) for p in a]
    assert len({c.reference for c in corners}) == len(vr.REFERENCES)


def test_plant_vertices_are_the_box_s_corners() -> None:
    vs = vb.plant_vertices()
    assert len(set(vs)) == 16
    for v in vs:
        for name, span in vb.PLANT_SPANS.items():
            assert abs(getattr(v, name)) == span
    p = vr.PlantCase(0.1, -0.2, 0.3, -0.1).actual()
    nominal = Parameters()
    assert p.C1 == pytest.approx(nominal.C1 * 1.1) and p.c2 == pytest.approx(nominal.c2 * 0.8)
    assert p.beta == pytest.approx(nominal.beta * 1.3) and p.m1 == pytest.approx(nominal.m1 * 0.9)


def test_off_nominal_margins_are_the_analysis_at_the_run_s_rest() -> None:
    """Off nominal the loop rests away from the hold (its estimate takes up the leakage
    bias). A noise-free run of the design on that plant, held at 0, comes to rest there: its
    estimate is Newton's fixed point's, and the analysis linearised at the run's last
    sample (``run_point``) gives the box's margins."""
    plant = vr.PlantCase(-0.2, 0.5, -0.2, 0.1)
    point = vb.BoxPoint(150.0, 0.5, 1000.0, 1, plant)
    got = vb.box_margins("ours_rig_reduced", point)
    nominal = vb.box_margins("ours_rig_reduced", replace(point, plant=vr.PlantCase()))
    # the leakage bias: hundreds of times the nominal rest's estimate
    assert abs(got.estimates[0]) > 100 * abs(nominal.estimates[0])
    assert got.met and nominal.met

    quiet = replace(sim.SCENARIOS["rig"], t_end=REST_TIME, progress=False, control_rate=1000.0,
                    delay_samples=1, valve_bandwidth=150.0, valve_damping=0.5,
                    position_noise=0.0, position_resolution=0.0, pressure_noise=0.0,
                    pressure_resolution=0.0)  # fmt: skip
    actual = plant.actual()
    run = sim.simulate("reduced_lugre", "ours_rig_reduced", StepSignal(amplitude=0.0), quiet,
                       actual=actual, backend="compiled")  # fmt: skip
    assert run.completed
    assert run["Qhat1"][-1] == pytest.approx(got.estimates[0], rel=REST_REL)
    # the gains the run took (the rule's, applied at prepare) are the ones the box used
    assert float(run.meta["gains"]["L1"]) == got.loop_gain
    loop = build("ours_rig_reduced", Sampling(1000.0, 1, 150.0, 0.5, velocity_sensors=False),
                 actual=actual, gains=run.meta["gains"])  # fmt: skip
    rest = run_point(loop, run, float(run.t[-1]))
    assert float(np.max(np.abs(residual(loop, rest)))) < REST_RESIDUAL
    ms = margins(linearise(loop, rest))
    assert min(m.gain for m in ms) == pytest.approx(got.gain_margin, rel=REST_REL)
    assert min(m.phase for m in ms) == pytest.approx(got.phase_margin, rel=REST_REL)


def test_the_margins_csv_reads_back(tmp_path: Path) -> None:
    point = vb.BoxPoint(80.0, 0.7, 1000.0, 1, vr.PlantCase(0.2, -0.5, 0.2, -0.1))
    m = vb.box_margins("ours_rig_reduced", point)
    path = vr_runs.write_margins_csv([m], tmp_path / "m.csv")
    assert vr_runs.read_margins_csv(path) == [m]
    assert m.met and np.isfinite(m.gain_margin)


def test_a_table_of_other_columns_is_refused_naming_the_file(tmp_path: Path) -> None:
    """Each reader names the file, the columns it found and the ones it expects."""
    for reader, columns in ((vr_runs.read_runs_csv, vr_runs.RUN_COLUMNS),
                            (vr_runs.read_margins_csv, vr_runs.MARGIN_COLUMNS)):  # fmt: skip
        path = tmp_path / "wrong.csv"
        path.write_text(",".join(columns[:-1]) + "\n")
        with pytest.raises(ParameterError, match=re.escape(f"{path}: columns")) as err:
            reader(path)
        assert repr(columns) in str(err.value)


def test_the_docs_blocks_paste_from_the_files(tiny: tuple[Path, str, int], tmp_path: Path) -> None:
    """``make range-docs``: a page's marked block becomes the run's table (read back from
    its CSV), the rest of the page untouched; a page without a block is refused unwritten."""
    out, _, _ = tiny
    fresh = range_docs.blocks(out)
    md = (out / "range.md").read_text()
    assert md.startswith(fresh["summary"]) and fresh["readme"] in md
    page = tmp_path / "page.md"
    before, after = "# A page\n\ntext before\n", "\ntext after\n"
    page.write_text(f"{before}{range_docs.block_begin('summary')}\nold table\n"
                    f"{range_docs.block_end('summary')}{after}")  # fmt: skip
    range_docs.paste_docs(out, [page])
    text = page.read_text()
    assert range_docs.pasted(text, "summary", "page") == fresh["summary"]
    assert text.startswith(before) and text.endswith(after)
    range_docs.paste_docs(out, [page])
    assert page.read_text() == text  # pasting again changes nothing
    bare = tmp_path / "bare.md"
    bare.write_text("no block\n")
    with pytest.raises(commands.UsageError, match="no range block"):
        range_docs.paste_docs(out, [page, bare])
    assert bare.read_text() == "no block\n"


def test_a_rest_where_the_sensitivities_fail_takes_the_next_of_its_family() -> None:
    """At this vertex the first rest Newton's method finds cannot be linearised (CVODES'
    sensitivities fail over the 4 ms sample: the friction's ``|v|`` at ``v = 0``); the
    margins come from the rest with the bristle moved by 1 %, a rest as good: its estimate
    is the first's to the family's spread, every rate of both exactly zero."""
    plant = vr.PlantCase(0.2, 0.5, 0.2, -0.1)
    point = vb.BoxPoint(150.0, 0.9, 250.0, 5, plant)
    got = vb.box_margins("ours_rig_reduced", point)
    assert got.met
    from nhm_sym.analysis.linear import hold_point
    from nhm_sym.rig_gains import RigLimits
    from nhm_sym.sim.gain_rules import limited_gains

    gains = limited_gains(sim.designs()["ours_rig_reduced"], RigLimits(250.0, 5, 150.0, 0.9),
                          Parameters(), None)  # fmt: skip
    loop = build("ours_rig_reduced", Sampling(250.0, 5, 150.0, 0.9, velocity_sensors=False),
                 actual=plant.actual(), gains=gains)  # fmt: skip
    first = vb.fixed_point(loop, hold_point(loop, actual=plant.actual(), gains=gains))
    rates = [loop.names.index(n) for n in ("v1", "dxv1")]
    assert all(first.s[i] == 0.0 for i in rates)
    assert float(np.max(np.abs(residual(loop, first)))) < vb.FIXED_POINT_TOL
    assert got.estimates[0] == pytest.approx(first.s[loop.names.index("Qhat1")], rel=REST_REL)


def test_a_failed_linearisation_prints_nothing_and_says_cvodes_reason(
    capsys: pytest.CaptureFixture[str],
) -> None:
    """At this vertex CVODES' sensitivities fail at the hold, where Newton's method starts.
    CasADi prints pages of the failed call's inputs to stderr before it raises; the margins
    print nothing, and the linearisation's error gives CVODES' own reason."""
    from nhm_sym.analysis.linear import hold_point
    from nhm_sym.rig_gains import RigLimits
    from nhm_sym.sim.gain_rules import limited_gains

    plant = vr.PlantCase(0.2, -0.5, 0.2, -0.1)
    got = vb.box_margins("ours_rig_reduced", vb.BoxPoint(150.0, 0.9, 250.0, 5, plant))
    assert got.met
    assert capsys.readouterr().err == ""
    gains = limited_gains(sim.designs()["ours_rig_reduced"], RigLimits(250.0, 5, 150.0, 0.9),
                          Parameters(), None)  # fmt: skip
    loop = build("ours_rig_reduced", Sampling(250.0, 5, 150.0, 0.9, velocity_sensors=False),
                 actual=plant.actual(), nominal=Parameters(), gains=gains)  # fmt: skip
    hold = hold_point(loop, actual=plant.actual(), nominal=Parameters(), gains=gains)
    with pytest.raises(SimulationError, match=r"one sample of 0\.004 s failed \(At t = "):
        linearise(loop, hold)
    assert capsys.readouterr().err == ""


def test_workers_give_the_rows_one_process_gives() -> None:
    """The runs spread over two spawned processes come back in order, each the run one
    process makes (same seed, same figures)."""
    corner = vr.Corner(30.0, 250.0, 1, "sine 5 mm 2 Hz", "nominal", 0.5)
    one = vr_runs.run_corners(["ours_rig_reduced"], [corner], (0, 1), workers=1)
    two = vr_runs.run_corners(["ours_rig_reduced"], [corner], (0, 1), workers=2)
    assert [m.seed for m in two] == [0, 1]
    assert [repr(m) for m in two] == [repr(m) for m in one]  # repr: NaN equals NaN


def test_a_corner_s_plant_has_the_corner_s_valve() -> None:
    """A corner's run gives ``simulate`` its plant whole (``actual``); the corner's valve must
    be in it, as ``simulate`` puts the scenario's into the law's parameters: the run is the
    one ``simulate`` makes from the friction and leakage alone."""
    corner = vr.Corner(30.0, 250.0, 1, "step 10 mm", "low friction")
    got = vr.run_corner("ours_rig_reduced", corner)
    p = Parameters()
    scenario = replace(sim.SCENARIOS["rig"], t_end=vr.T_END, spool_limit=p.xv_max,
                       progress=False, control_rate=250.0, delay_samples=1,
                       valve_bandwidth=30.0, valve_damping=0.7)  # fmt: skip
    want = sim.simulate("reduced_lugre", "ours_rig_reduced", vr.REFERENCES["step 10 mm"],
                        scenario, friction=-0.2, leakage=0.5, backend="compiled")  # fmt: skip
    assert np.array_equal(got.states, want.states)

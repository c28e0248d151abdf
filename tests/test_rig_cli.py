"""The command line on a rig file and at its edges: absurd but finite values refused by
their flag, the stroke checked against the rig's, every parameter in force recorded, what
``--rig`` does with ``--scenario``, ``sweep --rig`` and ``analyze``'s gains and fixed point."""

from __future__ import annotations

import dataclasses
import json
import re
import tomllib
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from nhm_sym import cli, sim
from nhm_sym.analysis.linear import FIXED_POINT_TOL, hold_point, margins
from nhm_sym.analysis.loopmap import Sampling, build, sampling_of
from nhm_sym.equilibrium import hold_equilibrium
from nhm_sym.errors import ParameterError
from nhm_sym.experiments.campaign import CampaignSpec, Point, run_chunk
from nhm_sym.experiments.rig_sweep import rig_file_points
from nhm_sym.experiments.valve_range import corner_margins
from nhm_sym.manifest import designs, function_info, param_vector, plants
from nhm_sym.params import Parameters
from nhm_sym.reporting import commands
from nhm_sym.reporting.analysis import analysis_gains, analyze_hold
from nhm_sym.reporting.simulate import reference_order, reference_overflow, simulate_report
from nhm_sym.rig import load_rig
from nhm_sym.signals import SineSignal, StepSignal
from nhm_sym.sim import backends as sim_backends
from nhm_sym.sim.gain_rules import ruled_gains
from nhm_sym.sim.scenario import MAX_STEPS, MAX_VALVE_BANDWIDTH, SCENARIOS


def _run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = cli.main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


# --- absurd but finite values: refused by their flag, before the run ----------------------


@pytest.mark.parametrize(
    ("argv", "words"),
    [
        (["--sample-rate", "1e300"], "--sample-rate = 1e+300 Hz gives more than 1e+07 samples"),
        (["--t-end", "1e300"], "--t-end = 1e+300 s at output_step = 0.001 s is more than"),
        (["--scenario", "rig", "--design", "ours_rig_reduced", "--interval", "ros2",
          "--fixed-step", "1e-300"], "--fixed-step = 1e-300 s makes more than 1e+07 ROS2"),
        (["--design", "ours_rig_reduced", "--valve-bandwidth", "1e300"],
         "--valve-bandwidth = 1e+300 Hz is above 1e+06 Hz"),
        (["--scenario", "rig", "--design", "ours_rig_reduced", "--delay-samples", "10000"],
         "--delay-samples = 10000 is more than the run's 3000 samples"),
        (["--rate", "1e300"], "--rate 1e+300: the reference's derivative of order 2 overflows"),
        (["--reference", "sine", "--frequency", "1e300"],
         "--frequency 1e+300: the reference's derivative of order 2 overflows"),
        (["--spool-limit", "1e-300"], "--spool-limit = 1e-300 m is below the 1e-09 m"),
        (["--leakage", "1e300"], "--leakage 1e+300: nhm_reduced_plant_lugre: the plant is not"),
    ],
)  # fmt: skip
def test_an_absurd_finite_value_is_refused_naming_its_flag_and_value(
    capsys: pytest.CaptureFixture[str], argv: list[str], words: str
) -> None:
    code, out, err = _run(capsys, "simulate", *argv)
    assert code in (1, 2), (out, err)  # a usage error, or the package's naming the flag
    assert words in err
    assert "Traceback" not in err


@pytest.mark.parametrize(
    ("argv", "words"),
    [
        (["campaign", "--runs", "1000000000000"], "runs = 1000000000000 is more than 1e+06"),
        (["campaign", "--t-end", "1e300"], "--t-end = 1e+300 s at output_step = 0.001 s"),
        (["campaign", "--rig", str(Path(__file__).resolve().parents[1] / "examples"
                                   / "compact_rig.toml"), "--t-end", "1e300"],
         "more than 1e+07 samples in --t-end = 1e+300 s"),
        (["sweep", "--points", "100000"], "points = 100000 makes 1e+10 runs a design"),
        (["sweep", "--scenario", "rig", "--points", "100"], "points = 100 makes 1e+08 runs"),
        (["sweep", "--scenario", "rig", "--t-end", "1e300"], "samples in --t-end = 1e+300 s"),
        (["analyze", "--rate", "1e300"], "rate = 1e+300 Hz (--rate) is above 1e+06 Hz"),
        (["analyze", "--delay", "1000000000"], "delay = 1000000000 samples (--delay) is more"),
        (["analyze", "--valve-bandwidth", "1e300"], "valve bandwidth = 1e+300 Hz (--valve-band"),
    ],
)  # fmt: skip
def test_every_command_refuses_an_absurd_finite_value_before_it_runs(
    capsys: pytest.CaptureFixture[str], argv: list[str], words: str
) -> None:
    code, out, err = _run(capsys, *argv)
    assert code in (1, 2), (out, err)
    assert words in err
    assert "Traceback" not in err


def test_the_step_bound_is_the_count_of_samples_and_points() -> None:
    """Just inside the bound a scenario is made; one sample or point more is refused."""
    t_end = 2.0
    inside = dataclasses.replace(SCENARIOS["rig"], t_end=t_end, control_rate=MAX_STEPS / t_end)
    assert inside.control_rate is not None and inside.control_rate * inside.t_end == MAX_STEPS
    with pytest.raises(ParameterError, match="control_rate = .* more than"):
        dataclasses.replace(inside, control_rate=(MAX_STEPS + 1) / t_end)
    sim.Scenario(t_end=t_end, output_step=t_end / MAX_STEPS)
    with pytest.raises(ParameterError, match="output points"):
        sim.Scenario(t_end=t_end, output_step=t_end / (MAX_STEPS + 1))
    dataclasses.replace(SCENARIOS["rig"], valve_bandwidth=MAX_VALVE_BANDWIDTH)
    with pytest.raises(ParameterError, match="valve_bandwidth"):
        dataclasses.replace(SCENARIOS["rig"], valve_bandwidth=MAX_VALVE_BANDWIDTH * 1.01)


def test_the_reference_bound_is_where_a_derivative_the_law_reads_leaves_the_doubles() -> None:
    """The step's k-th derivative scales as rate^k: 1e102^3 is a double, 1e103^3 is not;
    the open loop reads the value only, the rig design the derivatives up to its port's."""
    order = reference_order("paper_reduced")
    assert order == 3
    assert reference_order(None) == 0
    assert reference_overflow(StepSignal(amplitude=0.01, rate=1e102), 3.0, order) is None
    assert reference_overflow(StepSignal(amplitude=0.01, rate=1e103), 3.0, order) == 3
    assert reference_overflow(StepSignal(amplitude=0.01, rate=1e103), 3.0, 2) is None
    # a sine's k-th derivative scales as (2 pi f)^k
    assert reference_overflow(SineSignal(amplitude=0.005, frequency=1e160), 3.0, 2) == 2
    assert reference_overflow(SineSignal(amplitude=0.005, frequency=1e110), 3.0, 3) == 3
    assert reference_overflow(SineSignal(amplitude=0.005, frequency=1e100), 3.0, 3) is None


# --- the stroke a reference is checked against is the rig's -----------------------------

COMPACT = Path(__file__).resolve().parents[1] / "examples" / "compact_rig.toml"


def test_a_reference_inside_table_ii_but_outside_the_rig_s_stroke_is_refused(
    capsys: pytest.CaptureFixture[str],
) -> None:
    """The compact rig's pistons have 80 mm half strokes, Table II's 100 mm: a 90 mm step
    fits the paper's rig and not this one."""
    rig = load_rig(COMPACT)
    assert rig.params.y01 == rig.params.y02 == 0.08 < Parameters().y01
    code, _, err = _run(capsys, "simulate", "--rig", str(COMPACT), "--design",
                        "ours_rig_reduced", "--amplitude", "0.09")  # fmt: skip
    assert code == 2
    assert "--amplitude 0.09: the reference reaches 0.09 m" in err
    assert f"the rig file {COMPACT}'s stroke ([strokes] y01_m, y02_m) +-0.08 m" in err
    with pytest.raises(ParameterError, match=r"outside the stroke \+-0.08 m .*compact_rig"):
        simulate_report("reduced_lugre", "ours_rig_reduced", StepSignal(amplitude=0.09),
                        SCENARIOS["rig"], rig=rig)  # fmt: skip
    # a --param stroke is the run's stroke too
    code, _, err = _run(capsys, "simulate", "--param", "y01=0.05", "--design",
                        "ours_rig_reduced", "--amplitude", "0.06")  # fmt: skip
    assert code == 2 and "outside the stroke +-0.05 m" in err


def test_a_reference_inside_the_rig_s_stroke_runs(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = _run(capsys, "simulate", "--rig", str(COMPACT), "--design",
                          "ours_rig_reduced", "--amplitude", "0.07", "--t-end", "0.05")  # fmt: skip
    assert code == 0, err
    assert "ours_rig_reduced: plant" in out


# --- every parameter in force in the run's JSON -------------------------------------------


def _meta(csv: Path) -> dict[str, Any]:
    meta: dict[str, Any] = json.loads(csv.with_suffix(".json").read_text())["meta"]
    return meta


def _every_parameter(params: Parameters) -> dict[str, Any]:
    """The record expected, written out from the dataclass independently of the package's."""
    out: dict[str, Any] = {}
    for f in dataclasses.fields(Parameters):
        v = getattr(params, f.name)
        out[f.name] = list(v) if isinstance(v, tuple) else v
    return out


@pytest.mark.parametrize("with_rig", [False, True])
def test_a_run_s_json_records_every_parameter_in_force_with_or_without_a_rig_file(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], with_rig: bool
) -> None:
    """``--param`` alone, and over a rig file: the law's and the plant's parameters, every
    one of them (not only those off Table II), and the gains in force as before."""
    csv = tmp_path / "run.csv"
    rig_args = ["--rig", str(COMPACT)] if with_rig else []
    code, _, err = _run(capsys, "simulate", *rig_args, "--param", "ps=1.1e7", "--design",
                        "ours_rig_reduced", "--scenario", "rig", "--t-end", "0.05",
                        "--leakage", "0.2", "--csv", str(csv))  # fmt: skip
    assert code == 0, err
    meta = _meta(csv)
    base = load_rig(COMPACT).params if with_rig else Parameters()
    # the rig scenario's valve is in force (the rig file's own, or the preset's 80 Hz, 0.7)
    valve = (base.f_v, base.zeta_v) if with_rig else (80.0, 0.7)
    law = dataclasses.replace(base, ps=1.1e7, f_v=valve[0], zeta_v=valve[1])
    assert len(meta["params_in_force"]) == len(dataclasses.fields(Parameters))
    assert meta["params_in_force"] == _every_parameter(law)
    assert meta["plant_params_in_force"] == _every_parameter(law.perturbed(leakage=0.2))
    assert meta["plant_params_in_force"]["c1"] == pytest.approx(1.2 * law.c1, rel=1e-15)
    assert set(meta["gains_in_force"]) >= {"L1", "gQ1", "Tm", "Tv", "Tv2"}


# --- --rig and --scenario: a rig file is a sampled rig ------------------------------------


@pytest.mark.parametrize(
    "argv",
    [
        ["campaign", "--scenario", "ideal"],
        ["simulate", "--scenario", "ideal", "--design", "ours_rig_reduced"],
        ["targets", "--scenario", "ideal"],
        ["sweep", "--scenario", "ideal"],
    ],
)
def test_every_command_refuses_scenario_ideal_with_a_rig_file_naming_both(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch, argv: list[str]
) -> None:
    monkeypatch.setattr(commands, "load", lambda name: pytest.fail(f"{name} ran"))
    code, _, err = _run(capsys, *argv, "--rig", str(COMPACT))
    assert code == 2
    assert f"--scenario ideal and --rig {COMPACT}: a rig file describes a sampled rig" in err


@pytest.mark.parametrize("scenario", [[], ["--scenario", "rig"]])
def test_a_campaign_on_a_rig_file_runs_its_sampled_rig(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch, scenario: list[str]
) -> None:
    """Left out or ``rig``, the scenario is the rig file's loop; ``--integrator`` (the ideal
    loop's) is refused with it, as it would be ignored."""
    seen: list[dict[str, Any]] = []

    def fake(**kwargs: Any) -> str:
        seen.append(kwargs)
        return ""

    monkeypatch.setattr(commands, "load", lambda name: fake)
    assert _run(capsys, "campaign", "--rig", str(COMPACT), *scenario)[0] == 0
    assert seen[0]["scenario"] == "rig" and seen[0]["rig"].name == "compact"
    code, _, err = _run(capsys, "campaign", "--rig", str(COMPACT), "--integrator", "cvodes")
    assert code == 2 and "--integrator cvodes: the ideal loop's integrator" in err
    assert _run(capsys, "campaign")[0] == 0  # without a rig file: ideal, as before
    assert seen[-1]["scenario"] == "ideal" and seen[-1]["rig"] is None


def test_software_in_the_loop_refuses_a_rig_file(capsys: pytest.CaptureFixture[str]) -> None:
    """``--sil`` compiles the packaged C of the paper's rig: a rig file would be ignored."""
    for extra in (["--rig", str(COMPACT)], ["--param", "ps=1e7"]):
        code, _, err = _run(capsys, "simulate", "--design", "ours_rig_reduced", "--sil", *extra)
        assert code == 2 and "--sil and --rig/--param" in err


# --- sweep --rig: the file's [uncertainty] swept on the file's loop -----------------------

FILE_KEYS = {"C1_N": "C1", "C2_N": "C2", "c1_m3_per_s_Pa": "c1", "c2_m3_per_s_Pa": "c2",
             "beta_Pa": "beta", "D1_N_s_per_m": "D1", "D2_N_s_per_m": "D2",
             "bandwidth_Hz": "f_v", "damping": "zeta_v"}  # fmt: skip
"""The compact rig file's uncertain physical keys and the parameter each sets (its sensor
offsets are no plant parameter, so no axis)."""
COVERAGE = 2.0
"""Standard deviations each side of a value that make its interval (the rig file's
documented rule for a ``{ std = ... }``)."""


def _file_intervals() -> dict[str, tuple[float, float]]:
    """Each uncertain parameter's interval, read off the TOML here, not by the package."""
    doc = tomllib.loads(COMPACT.read_text())
    values = {**doc["parameters"], **{"bandwidth_Hz": doc["valve"]["bandwidth_Hz"],
                                      "damping": doc["valve"]["damping"]}}  # fmt: skip
    out = {}
    for key, name in FILE_KEYS.items():
        spec = doc["uncertainty"][key]
        if "range" in spec:
            out[name] = (float(spec["range"][0]), float(spec["range"][1]))
        else:
            v, sd = float(values[key]), float(spec["std"])
            out[name] = (max(v - COVERAGE * sd, 0.0), v + COVERAGE * sd)
    return out


def test_a_rig_file_sweep_runs_the_file_s_plant_off_by_the_point_and_the_file_s_law(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """Every run of ``sweep --rig``: the plant's parameter vector is the file's with the
    point's values, element by element; the law's is the file's; the loop is the file's
    rate, delay and valve. The points: friction x leakage at the intervals' ends, then every
    other uncertain parameter alone at each end."""
    rig = load_rig(COMPACT)
    iv = _file_intervals()
    points = rig_file_points(rig, 2)
    ends = [{n: iv[n][i] for n in names} for names in (("C1", "C2"), ("c1", "c2"))
            for i in (0, 1)]  # fmt: skip
    grid = [{**f, **lk} for f in ends[:2] for lk in ends[2:]]
    alone = [{n: iv[n][i]} for n in ("beta", "D1", "D2", "f_v", "zeta_v") for i in (0, 1)]
    assert [x for _, x in points] == grid + alone
    prepared: list[sim.PreparedRun] = []

    class CapturedError(Exception):
        pass

    def capture(p: sim.PreparedRun, **_: Any) -> None:
        prepared.append(p)
        raise CapturedError  # nothing integrated: the run is what was prepared

    monkeypatch.setattr(sim_backends, "run", capture)
    spec = CampaignSpec("rig_file_grid", 0.5, rig=rig)
    pts = [Point(i, "ours_rig_reduced", tuple(x.items())) for i, (_, x) in enumerate(points)]
    rows = run_chunk(spec, pts)
    assert [r["error"] for r in rows] == ["CapturedError: "] * len(points)
    law = rig.params  # the file's, its valve included
    for p, (_, x) in zip(prepared, points, strict=True):
        changes: dict[str, Any] = dict(x)
        plant = dataclasses.replace(rig.params, **changes)
        assert p.actual == plant
        np.testing.assert_array_equal(p.pp, param_vector(p.pinfo, plant))
        assert p.nominal == law
        physical = Parameters.units()
        assert p.cinfo is not None
        for name, v in zip(p.cinfo.params.elements, p.pc, strict=True):
            if name in physical and name in {f.name for f in dataclasses.fields(Parameters)}:
                assert v == law.value(name), name
        sc = p.scenario
        assert (sc.control_rate, sc.delay_samples) == (rig.rate_Hz, rig.delay_samples)
        assert (sc.valve_bandwidth, sc.valve_damping) == (30.0, 0.8)
        assert sc.spool_limit == 8.0e-4 and sc.t_end == 0.5


def test_sweep_takes_a_rig_file(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    """The CLI hands the rig file to the sweep as the rig scenario; the sweep's report and
    files say what was swept, at the file's loop and supply."""
    seen: list[dict[str, Any]] = []

    def fake(**kwargs: Any) -> str:
        seen.append(kwargs)
        return ""

    monkeypatch.setattr(commands, "load", lambda name: fake)
    assert _run(capsys, "sweep", "--rig", str(COMPACT), "--t-end", "2")[0] == 0
    assert seen[0]["scenario"] == "rig" and seen[0]["rig"].name == "compact"
    assert seen[0]["t_end"] == 2.0
    monkeypatch.undo()
    code, out, err = _run(capsys, "sweep", "--rig", str(COMPACT), "--points", "2", "--design",
                          "ours_rig_reduced", "--t-end", "0.3", "--workers", "1", "--out",
                          str(tmp_path))  # fmt: skip
    assert code == 0, err
    assert "14 runs, friction (C1, C2) x leakage (c1, c2) over its [uncertainty]" in out
    assert "beta, D1, D2, f_v, zeta_v one at a time at each end" in out
    assert "at its 1000 Hz, 1 sample(s) of delay, 30 Hz valve" in out
    assert "step targets at its supply 120 bar" in out
    rows = (tmp_path / "rig_sweep_compact.csv").read_text().splitlines()
    assert len(rows) == 1 + 14
    assert rows[0].startswith("design,point,C1,C2,c1,c2,beta,D1,D2,f_v,zeta_v,final_error")


# --- analyze: the gain rule's gains at its point, at the loop's fixed point ---------------

OFF_PRESET = Sampling(500.0, 2, 30.0, 0.6, velocity_sensors=False)
"""A PLC-like point off the rig preset: the rule's gains differ from the emitted ones."""
SETTLED_TOL = 1e-9
"""Scaled drift per sample a settled point may keep (Newton stops at 1e-11; the map's
integration rounds near 1e-12)."""


def _printed_gains(out: str) -> dict[str, float]:
    line = next(t for t in out.splitlines() if t.startswith("gains: "))
    return {k: float(v) for k, v in re.findall(r"(\w+) = ([-+.\deE]+)", line)}


def test_analyze_linearises_with_the_gain_rule_s_gains_at_its_point(
    capsys: pytest.CaptureFixture[str],
) -> None:
    """The gains analyze prints and uses are ``ruled_gains`` at the scenario of its point
    (what every run's prepare applies), not the emitted defaults; its margins are
    ``corner_margins``' at the same point."""
    design = "ours_rig_reduced"
    info = designs()[design]
    scenario = sim.Scenario(t_end=1.0, control_rate=500.0, delay_samples=2,
                            velocity_sensors=False, valve=True, valve_bandwidth=30.0,
                            valve_damping=0.6)  # fmt: skip
    ruled = ruled_gains(info, scenario, Parameters(), None)
    assert ruled is not None
    emitted = dict(zip(function_info(info.controller).params.elements,
                       function_info(info.controller).defaults, strict=True))  # fmt: skip
    assert all(ruled[k] != emitted[k] for k in ("L1", "Tm", "Tv", "Tv2"))
    assert analysis_gains(design, OFF_PRESET) == ruled
    code, out, err = _run(capsys, "analyze", "--design", design, "--rate", "500", "--delay",
                          "2", "--valve-bandwidth", "30", "--valve-damping", "0.6",
                          "--differenced-velocity")  # fmt: skip
    assert code == 0, err
    printed = _printed_gains(out)
    assert set(printed) == set(ruled)
    for k, v in ruled.items():
        assert printed[k] == pytest.approx(v, rel=1e-5), k  # printed to 6 digits
    corner = corner_margins(design, 30.0, 0.6, 500.0, 2)
    ms = margins(analyze_hold(design, OFF_PRESET))
    assert min(m.gain for m in ms) == pytest.approx(corner.gain_margin, rel=1e-9)
    assert min(m.phase for m in ms) == pytest.approx(corner.phase_margin, rel=1e-9)
    row = next(t for t in out.splitlines() if t.strip().startswith("u1 "))
    assert f"{corner.gain_margin:.3g} (" in row and f"{corner.phase_margin:.2f}" in row


def test_bare_analyze_linearises_at_the_loop_s_fixed_point(
    capsys: pytest.CaptureFixture[str],
) -> None:
    """The hold with zero estimates is not a fixed point of the rig design's loop: its law
    inverts a regularised valve and holds the plant with its flow bias ``Qhat1``. The
    point analyze linearises at is the fixed point: the map leaves it where it is over many
    samples, the plant at its hold, the law commanding the plant's own hold spool."""
    code, out, err = _run(capsys, "analyze")
    assert code == 0, err
    assert "NOT a fixed point" not in out
    assert re.search(r"the law holds the plant there with Qhat1 = [-+.\deE]+ m/s", out)
    residual_shown = float(re.search(r"fixed-point residual (\S+) \(scaled\)", out)[1])  # type: ignore[index]
    assert residual_shown <= FIXED_POINT_TOL
    s = sampling_of(SCENARIOS["rig"])
    loop = build("ours_rig_reduced", s)
    settled = hold_point(loop)
    zero = dataclasses.replace(settled, s=settled.s.copy())
    at = loop.names.index("Qhat1")
    zero.s[at] = 0.0
    assert settled.s[at] != 0.0

    def drift(p: Any, samples: int) -> float:
        x = p.s.copy()
        w = np.zeros(len(loop.commands))
        for _ in range(samples):
            x = np.array(loop.step(x, w, p.r)).ravel()
        return float(np.max(np.abs((x - p.s) / loop.scale)))

    assert drift(settled, 200) <= SETTLED_TOL
    assert drift(zero, 200) > 1e3 * SETTLED_TOL  # a real drift, not a wrong check
    hold = hold_equilibrium(plants()["reduced_lugre"], Parameters(), 0.0)
    y1 = loop.names.index("y1")
    assert abs(settled.s[y1]) < 1e-8  # m: the hold, to the forgetting's offset
    u = float(np.array(loop.law(settled.s, settled.r)).ravel()[0])
    assert u == pytest.approx(float(hold.u[0]), rel=1e-8)

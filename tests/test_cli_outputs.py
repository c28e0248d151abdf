"""What every run says and a CLI with no surprises (issue 28, items 2 and 4): the run
summary's metrics and targets, ``--check-targets``' exit status both ways, the gains in
force in every run's JSON whatever the backend, defaults in every ``--help``,
``--version``, errors in the flags' own names, a reference outside the stroke refused,
and nothing written into a working directory the user did not name."""

from __future__ import annotations

import argparse
import dataclasses
import importlib.metadata
import importlib.resources
import json
import re
from pathlib import Path
from typing import Any

import pytest

from nhm_sym import cli, sim
from nhm_sym.experiments.rig_targets import final_error_mean
from nhm_sym.manifest import designs, function_info
from nhm_sym.params import Parameters
from nhm_sym.reporting import commands

SUBCOMMANDS: dict[str, argparse.ArgumentParser] = next(
    a for a in cli.build_parser()._actions if isinstance(a, argparse._SubParsersAction)
).choices


def _collapsed(text: str) -> str:
    return " ".join(text.split())


@pytest.mark.parametrize("command", sorted(SUBCOMMANDS))
def test_every_subcommand_help_shows_every_default(
    command: str, capsys: pytest.CaptureFixture[str]
) -> None:
    """Each option with a value by default prints ``(default: value)`` or says its default
    in its own words; an option that is None by default says what then happens."""
    with pytest.raises(SystemExit) as exc:
        cli.main([command, "--help"])
    assert exc.value.code == 0
    shown = _collapsed(capsys.readouterr().out)
    for action in SUBCOMMANDS[command]._actions:
        if not action.option_strings or action.default is argparse.SUPPRESS:
            continue
        if action.default is False:  # a flag: off unless given
            continue
        if action.required:  # never absent, so it has no default to show
            continue
        text = _collapsed(action.help or "")
        if "default" in text:
            assert text.replace("%%", "%") in shown, (command, action.option_strings)
        else:
            assert action.default not in (None, []), (command, action.option_strings, text)
            assert f"{text} (default: {action.default})" in shown, (command, action.dest)


def test_the_reference_defaults_shown_are_the_signals() -> None:
    from nhm_sym.reporting.simulate import REFERENCE_OPTIONS, build_reference

    for kind, options in REFERENCE_OPTIONS.items():
        signal = build_reference(kind)
        for option in options:
            shown = commands.REFERENCE_DEFAULTS[option].split("; ")
            text = next((t for t in shown if kind in t), shown[0]) if len(shown) > 1 else shown[0]
            assert text.split()[-1] == f"{getattr(signal, option):g}", (kind, option, text)


def test_version_prints_the_distribution_s(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exc:
        cli.main(["--version"])
    assert exc.value.code == 0
    assert capsys.readouterr().out.split() == ["nhm-sym", importlib.metadata.version("nhm-sym")]


@pytest.mark.parametrize(
    ("argv", "names"),
    [
        (["simulate", "--amplitude", "5"], ["--amplitude 5", "stroke +-0.1 m"]),
        (["simulate", "--initial", "0.05", "--amplitude", "0.06"], ["--amplitude 0.06",
                                                                     "--initial 0.05"]),
        (["simulate", "--reference", "sine", "--offset", "0.095"], ["--offset 0.095"]),
        (["simulate", "--design", "ours_reduced", "--sil", "--amplitude", "0.2"],
         ["--amplitude 0.2"]),
    ],
)  # fmt: skip
def test_a_reference_that_leaves_the_stroke_is_refused_before_the_run(
    argv: list[str], names: list[str], capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
) -> None:  # fmt: skip
    def no_run(*_: Any, **__: Any) -> Any:
        raise AssertionError("the run started")

    monkeypatch.setattr(commands, "load", no_run)
    assert cli.main(argv) == 2
    err = capsys.readouterr().err
    for name in names:
        assert name in err


@pytest.mark.parametrize(
    ("argv", "flag", "internal"),
    [
        (["simulate", "--scenario", "rig", "--sample-rate", "-5"], "--sample-rate", "control_rate"),
        (["simulate", "--delay-samples", "2"], "--delay-samples", "delay_samples"),
        (["simulate", "--velocity", "observer"], "--velocity", "velocity_sensors"),
        (["simulate", "--interval", "ros2"], "--interval ros2", "interval_integrator"),
        (["simulate", "--scenario", "rig", "--sample-rate", "1", "--t-end", "1"],
         "--sample-rate", "control_rate"),
        (["simulate", "--t-end", "0"], "--t-end", "t_end"),
        (["analyze", "--rate", "-3"], "--rate", "sample rate ="),
        (["analyze", "--delay", "-1"], "--delay", "delay ="),
        (["targets", "--scenario", "ideal", "--seed", "3"], "--seed", "seed ="),
    ],
)  # fmt: skip
def test_errors_name_the_flags_not_the_fields(
    argv: list[str], flag: str, internal: str, capsys: pytest.CaptureFixture[str]
) -> None:
    try:
        status = cli.main(argv)
    except SystemExit as exc:  # argparse's own refusal of a value
        status = int(str(exc.code))
    assert status == 2
    err = capsys.readouterr().err
    assert flag in err and internal not in err, err


@pytest.mark.parametrize(
    ("argv", "named"),
    [
        (["--plant", "foo"], "--plant foo: unknown plant 'foo'"),
        (["--design", "foo"], "--design foo: unknown design 'foo'"),
        (["--design", "ours_reduced", "--plant", "reduced_lugre", "--gain", "X=1"],
         "--gain: nhm_"),
        (["--leakage", "-2"], "--leakage: leakage = -2.0 must be > -1.0"),
        (["--method", "foo"], "--method foo: unknown method 'foo'"),
    ],
)  # fmt: skip
def test_run_side_errors_start_with_the_flag_that_caused_them(
    argv: list[str], named: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert cli.main(["simulate", "--t-end", "0.1", *argv]) in (1, 2)
    assert f"{cli.PROG}: error: {named}" in capsys.readouterr().err


def test_fmu_takes_every_plant_name_simulate_takes(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    """Each short name (``full_lugre``) and each emitted name resolves to the plant
    ``simulate`` runs for it (the FMU build itself is tests/test_fmu.py's)."""
    from nhm_sym.emit import fmu_build

    built: list[str] = []
    monkeypatch.setattr(fmu_build, "build_fmu",
                        lambda model, *_, **__: built.append(model.name) or tmp_path)  # fmt: skip
    generated = commands.packaged_generated()
    for short, emitted in sim.plants().items():
        for name in (short, emitted):
            built.clear()
            fmu_build.build_plant_fmus(generated, tmp_path, names=[name])
            assert built == [emitted], name


def test_velocity_estimation_means_the_velocities_are_not_measured() -> None:
    args = cli.build_parser().parse_args(["simulate", "--scenario", "rig", "--velocity",
                                          "filtered"])  # fmt: skip
    options = commands.scenario_args.scenario_options(args, True)
    assert options["velocity"] == "filtered" and options["velocity_sensors"] is False


def test_sweep_rig_grid_takes_no_figures(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    seen: dict[str, Any] = {}

    def fake(**kwargs: Any) -> str:
        seen.update(kwargs)
        return "grid"

    monkeypatch.setattr(commands, "load", lambda name: fake)
    assert cli.main(["sweep", "--scenario", "rig", "--no-figures"]) == 0
    assert seen["scenario"] == "rig" and seen["out_dir"] == Path("build/sweep")


@pytest.mark.parametrize("command", ["campaign", "sweep", "rig-table", "figures"])
def test_out_defaults_overwrite_no_committed_file(command: str) -> None:
    args = cli.build_parser().parse_args([command])
    assert Path(args.out).parts[0] == "build"


def test_fmu_uses_the_packaged_generated_code(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    seen: list[Path] = []

    def fake(generated: Path, out: Path, **_: Any) -> list[Path]:
        seen.append(generated)
        return []

    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(commands, "load", lambda name: fake)
    assert cli.main(["fmu", "--out", str(tmp_path / "fmu")]) == 0
    assert seen == [Path(str(importlib.resources.files("nhm_sym._generated")))]
    assert (seen[0] / "manifest.json").is_file() and (seen[0] / "c").is_dir()


def test_demo_outside_the_repository_writes_nothing_into_the_working_directory(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    cwd = tmp_path / "cwd"
    cwd.mkdir()
    monkeypatch.chdir(cwd)
    assert cli.main(["demo"]) == 0
    out = capsys.readouterr().out
    assert list(cwd.iterdir()) == []
    where = re.search(r"generated the code into (\S+)/generated \((\d+) files, (\d+) byte", out)
    assert where is not None and where.group(2) == where.group(3)
    assert (Path(where.group(1)) / "figures" / "fig4_position.png").is_file()


def test_a_simulate_from_another_directory_writes_nothing_there(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.chdir(tmp_path)
    argv = ["simulate", "--plant", "reduced_lugre", "--design", "ours_reduced", "--t-end", "0.2"]
    assert cli.main(argv) == 0
    assert list(tmp_path.iterdir()) == []


def test_bare_analyze_analyses_a_rig_design_on_the_rig_and_says_so(
    capsys: pytest.CaptureFixture[str],
) -> None:
    assert cli.main(["analyze"]) == 0
    out = capsys.readouterr().out
    head = out.splitlines()[:3]
    assert head[0].startswith("design ours_rig_reduced on reduced_lugre (scenario rig)")
    assert "STABLE" in head[1] and "UNSTABLE" not in head[1]


def test_analyze_sampling_options_without_a_scenario_start_from_none(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    seen: list[Any] = []

    def fake(**kwargs: Any) -> str:
        seen.append(kwargs["scenario"])
        return ""

    monkeypatch.setattr(commands, "load", lambda name: fake)
    for argv in (["analyze"], ["analyze", "--rate", "2000"], ["analyze", "--scenario", "none"],
                 ["analyze", "--scenario", "rig", "--delay", "0"],
                 ["analyze", "--differenced-velocity"]):  # fmt: skip
        assert cli.main(argv) == 0
    assert seen == ["rig", None, None, "rig", None]


# --- item 2: what every run says ---------------------------------------------------------


def _gains_in_force(path: Path) -> dict[str, float]:
    gains: dict[str, float] = json.loads(path.with_suffix(".json").read_text())["meta"][
        "gains_in_force"
    ]
    return gains


def test_every_run_s_json_records_the_gains_in_force_whatever_the_backend(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Both backends and the software-in-the-loop run record the same design constants,
    every one of them: the emitted defaults (the rule's at the rig preset) except the one
    given."""
    design = "ours_rig_reduced"
    info = function_info(designs()[design].controller)
    physical = Parameters.units()
    emitted = {n: v for n, v in zip(info.params.elements, info.defaults, strict=True)
               if n not in physical}  # fmt: skip
    name = sorted(emitted)[0]
    given = emitted[name] * 0.9
    recorded = {}
    for backend in ("python", "compiled"):
        csv = tmp_path / f"{backend}.csv"
        argv = ["simulate", "--scenario", "rig", "--plant", "reduced_lugre", "--design", design,
                "--t-end", "0.2", "--backend", backend, "--gain", f"{name}={given!r}",
                "--csv", str(csv)]  # fmt: skip
        assert cli.main(argv) == 0
        recorded[backend] = _gains_in_force(csv)
    csv = tmp_path / "sil.csv"
    argv = ["simulate", "--design", design, "--sil", "--t-end", "0.05", "--gain",
            f"{name}={given!r}", "--csv", str(csv)]  # fmt: skip
    assert cli.main(argv) == 0
    recorded["sil"] = _gains_in_force(csv)
    assert recorded["python"] == recorded["compiled"] == recorded["sil"]
    assert recorded["python"] == {**emitted, name: given}
    assert f"gains off the emitted defaults (--gain, the gain rule) {name}=" in (
        capsys.readouterr().out
    )
    # at another sample rate the design's gain rule sets other gains: recorded alike
    for backend in ("python", "compiled"):
        csv = tmp_path / f"{backend}_2k.csv"
        argv = ["simulate", "--scenario", "rig", "--sample-rate", "2000", "--plant",
                "reduced_lugre", "--design", design, "--t-end", "0.2", "--backend", backend,
                "--csv", str(csv)]  # fmt: skip
        assert cli.main(argv) == 0
        recorded[backend] = _gains_in_force(csv)
    assert recorded["python"] == recorded["compiled"] != emitted
    assert set(recorded["python"]) == set(emitted)


def test_a_run_s_summary_gives_the_docs_metrics(capsys: pytest.CaptureFixture[str]) -> None:
    """The final error printed is the mean |y - r| over the last 0.5 s of the same run
    (recomputed here from the run itself), with the rig metrics and the targets."""
    argv = ["simulate", "--scenario", "rig", "--plant", "reduced_lugre", "--design",
            "ours_rig_reduced", "--t-end", "1.5", "--friction", "0.2"]  # fmt: skip
    run = sim.simulate("reduced_lugre", "ours_rig_reduced", sim.PAPER_STEP,
                       dataclasses.replace(sim.SCENARIOS["rig"], t_end=1.5), friction=0.2,
                       backend="compiled")  # fmt: skip
    mean = final_error_mean(run, "y1", 0.5)
    assert cli.main(argv) == 0
    out = capsys.readouterr().out
    assert "off nominal: friction +20 %" in out
    shown = re.search(r"final error (\S+) um \(mean \|y1 - r\| over the last 0.5 s\)", out)
    assert shown is not None and float(shown.group(1)) == pytest.approx(mean * 1e6, rel=5e-3)
    assert re.search(r"command jitter \S+ um RMS step, \S+ um std; spool jitter", out)
    assert (
        "limit cycle " in out
        and "targets (rig, on a 1.5 s run: the targets are set for 3 s)" in out
    )
    assert "settling" in out and "overshoot" in out


def test_the_header_lists_every_deviation_from_nominal(
    capsys: pytest.CaptureFixture[str],
) -> None:
    argv = ["simulate", "--scenario", "rig", "--sample-rate", "2000", "--no-noise",
            "--plant", "reduced_lugre", "--design", "ours_rig_reduced", "--t-end", "0.3",
            "--spool-limit", "1e-3", "--leakage", "0.1", "--friction", "-0.2"]  # fmt: skip
    assert cli.main(argv) == 0
    off = next(ln for ln in capsys.readouterr().out.splitlines() if "off nominal" in ln)
    rig = sim.SCENARIOS["rig"]
    for said in ("friction -20 %", "leakage +10 %", "gains off the emitted defaults",
                 "scenario rig with spool limit 0.001 (preset None)",
                 "sample rate 2000.0 (preset 1000.0)",
                 f"position noise 0.0 (preset {rig.position_noise!r})",
                 f"pressure noise 0.0 (preset {rig.pressure_noise!r})"):  # fmt: skip
        assert said in off, (said, off)
    assert "delay samples" not in off and "valve bandwidth" not in off  # not changed


def test_sil_says_its_default_deviations_plainly(capsys: pytest.CaptureFixture[str]) -> None:
    helptext = _collapsed(SUBCOMMANDS["simulate"].format_help())
    assert "friction +20 % and leakage +10 % unless given" in helptext
    argv = ["simulate", "--design", "ours_reduced", "--sil", "--t-end", "0.05"]
    assert cli.main(argv) == 0
    out = capsys.readouterr().out
    assert ("off nominal: friction +20 %, leakage +10 %; friction and leakage not given: the "
            "targets' case") in out  # fmt: skip
    assert cli.main([*argv, "--friction", "0"]) == 0
    out = capsys.readouterr().out
    assert "off nominal: friction +0 %, leakage +10 %; leakage not given: the targets' case" in out
    assert "tracking: final error" in out and "rig, last 1 s: command jitter" in out


@pytest.mark.parametrize(
    ("argv", "status", "said"),
    [
        # the paper's design loses the piston at its end stop: a result, unless checked
        (["simulate", "--t-end", "0.5"], 0, None),
        (["simulate", "--t-end", "0.5", "--check-targets"], commands.TARGETS_MISSED,
         "stopped early: piston y1 at its end stop"),
        # our ideal design meets the ideal loop's targets
        (["simulate", "--plant", "reduced_lugre", "--design", "ours_reduced",
          "--check-targets"], 0, None),
        # our rig design on the rig with a 10 Hz proportional valve: its peak error misses
        # (docs/valve_range.md: the valve's lag at the move's end)
        (["simulate", "--scenario", "rig", "--plant", "reduced_lugre", "--design",
          "ours_rig_reduced", "--valve-bandwidth", "10", "--check-targets"],
         commands.TARGETS_MISSED, "peak tracking error"),
    ],
)  # fmt: skip
def test_check_targets_exit_status_both_ways(
    argv: list[str], status: int, said: str | None, capsys: pytest.CaptureFixture[str]
) -> None:
    assert cli.main(argv) == status
    err = capsys.readouterr().err
    if said is None:
        assert "target missed" not in err
    else:
        assert "target missed" in err and said in err, err


def test_exit_statuses_are_distinct_and_documented() -> None:
    assert len({2, commands.RUN_FAILED, commands.TARGETS_MISSED}) == 3
    assert f"{commands.TARGETS_MISSED} (``TARGETS_MISSED``)" in _collapsed(cli.__doc__ or "")

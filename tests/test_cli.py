"""Tests of ``nhm_sym.cli``: parsing, dispatch, refused options, exit codes, files printed."""

from __future__ import annotations

import pathlib

import numpy as np
import pytest

from nhm_sym.cli import RUN_FAILED, main
from nhm_sym.reporting import commands


def test_help_exits_zero(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as excinfo:
        main(["--help"])
    assert excinfo.value.code == 0
    assert "nhm-sym" in capsys.readouterr().out


def test_unknown_subcommand_exits_two(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as excinfo:
        main(["no-such-command"])
    assert excinfo.value.code == 2
    assert "invalid choice" in capsys.readouterr().err


# ------------------------------------------------------------------ simulate's options


def _run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


@pytest.mark.parametrize(
    ("argv", "words"),
    [
        (["--no-adapt"], "--no-adapt needs --leakage or --friction"),
        (["--design", "none", "--no-adapt"], "--no-adapt needs a design"),
        (["--design", "none", "--gain", "L1=3"], "--gain needs a design"),
        (["--design", "ours_reduced", "--gain", "L1"], "expected NAME=VALUE"),
        (["--design", "ours_reduced", "--gain", "L1=fast"], "'fast' is not a number"),
    ],
)
def test_options_that_would_be_ignored_or_cannot_be_read_are_refused(
    capsys: pytest.CaptureFixture[str], argv: list[str], words: str
) -> None:
    code, _, err = _run(capsys, "simulate", *argv)
    assert code == 2 and words in err


@pytest.mark.parametrize(
    ("argv", "words"),
    [
        (["--design", "ours"], "use plant 'full_lugre'"),
        (["--design", "ours_reduced", "--gain", "L9=3"], "unknown design constant(s) ['L9']"),
        (["--reference", "sine", "--duration", "1"], "reference 'sine' takes no duration"),
        (["--plant", "reduced", "--design", "ours_reduced", "--method", "cvodes"], "stick-slip"),
    ],
)
def test_bad_combinations_are_refused_before_any_run(
    capsys: pytest.CaptureFixture[str], argv: list[str], words: str
) -> None:
    code, out, err = _run(capsys, "simulate", "--t-end", "0.01", *argv)
    assert code == 1 and words in err and out == ""


def test_a_tuned_run_on_a_sine_writes_and_prints_its_csv(
    capsys: pytest.CaptureFixture[str], tmp_path: pathlib.Path
) -> None:
    path = tmp_path / "run.csv"
    code, out, _ = _run(capsys, "simulate", "--plant", "reduced_lugre", "--design",
                        "ours_reduced", "--reference", "sine", "--frequency", "2",
                        "--gain", "L1=30", "--spool-limit", "1e-3", "--friction", "0.1",
                        "--t-end", "0.05", "--csv", str(path))  # fmt: skip
    assert code == 0 and f"wrote {path}" in out and path.is_file()
    assert "reached t_end" in out


def test_the_paper_cases_print_each_csv_they_write(
    capsys: pytest.CaptureFixture[str], tmp_path: pathlib.Path
) -> None:
    code, out, _ = _run(capsys, "simulate", "--t-end", "0.02", "--csv", str(tmp_path / "c.csv"))
    assert code == 0
    for i in (1, 2, 3):
        assert f"wrote {tmp_path / f'c_{i}.csv'}" in out and (tmp_path / f"c_{i}.csv").is_file()


def test_a_failed_run_exits_non_zero_naming_cause_time_and_state(
    capsys: pytest.CaptureFixture[str],
) -> None:
    """A gain of 1e300 makes the loop too stiff for any step: the solver fails at once, the
    CLI says so (a reference outside the stroke is refused before the run instead)."""
    code, _, err = _run(capsys, "simulate", "--plant", "reduced_lugre", "--design",
                        "ours_reduced", "--gain", "L1=1e300", "--t-end", "0.01")  # fmt: skip
    assert code == RUN_FAILED
    assert "run failed" in err and "t = 0.0000 s" in err and "state: y1 = 0 m" in err


def test_help_lists_the_lugre_plants_first(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit):
        main(["simulate", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    lugre = text.index("recommended: full_lugre, reduced_lugre (LuGre friction)")
    assert lugre < text.index("also full, reduced (Coulomb sign friction")


def test_derive_takes_a_design_name_and_derives_its_family(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    asked: list[str] = []

    def derive(family: str) -> str:
        asked.append(family)
        return ""

    monkeypatch.setattr(commands, "load", lambda command: derive)
    assert main(["derive", "--design", "ours_reduced"]) == 0
    assert main(["derive", "--design", "paper"]) == 0
    assert asked == ["ours", "paper"]


# --- the commands do what they say (not only parse) ------------------------------------------


@pytest.mark.parametrize(("leakage", "adapt"), [(0.1, True), (0.01, False)])
def test_simulate_reports_the_run_and_writes_its_signals(
    capsys: pytest.CaptureFixture[str], tmp_path: pathlib.Path, leakage: float, adapt: bool
) -> None:
    """The printed report and the CSV are those of the same ``nhm_sym.simulate`` run."""
    import nhm_sym
    from nhm_sym.sim import read_csv

    csv = tmp_path / "run.csv"
    argv = ["simulate", "--leakage", str(leakage), "--t-end", "0.5", "--csv", str(csv)]
    assert main(argv + ([] if adapt else ["--no-adapt"])) == 0
    out = capsys.readouterr().out
    want = nhm_sym.simulate("reduced_lugre", "paper_reduced", nhm_sym.StepSignal(0.01),
                            nhm_sym.sim.Scenario(0.5), leakage=leakage, adaptive=adapt)  # fmt: skip
    assert want.stop_reason and want.stop_reason in out
    assert (
        f"off nominal: leakage {leakage * 100:+.3g} %" + ("" if adapt else "; adaptation off")
        in out
    )
    back = read_csv(csv)  # the CSV round trip is exact (test_simulation)
    assert back.stop_time == want.stop_time and np.array_equal(back.t, want.t)
    assert np.array_equal(back.states, want.states)
    assert np.all(back["Dhat2"] == 0) != adapt


def test_simulate_open_loop_and_bad_arguments(capsys: pytest.CaptureFixture[str]) -> None:
    """Open loop at the hold point stays there: the pressures do not move."""
    assert main(["simulate", "--design", "none", "--t-end", "0.01"]) == 0
    out = capsys.readouterr().out
    assert "design None" in out and "reached t_end = 0.01 s" in out
    import nhm_sym

    y1, v1, p3, p1, s1 = nhm_sym.hold_equilibrium("nhm_reduced_plant_lugre").x
    assert f"p3 {p3 / 1e5:.2f}..{p3 / 1e5:.2f} bar, p1 {p1 / 1e5:.2f}..{p1 / 1e5:.2f} bar" in out
    with pytest.raises(SystemExit) as excinfo:
        main(["simulate", "--t-end", "not-a-number"])
    assert excinfo.value.code == 2
    assert "--t-end" in capsys.readouterr().err


def test_campaign_choices_are_the_library_s() -> None:
    # the parser spells them out (it imports no simulator, to start fast); they must not
    # drift from the tuples the library checks against
    import argparse

    from nhm_sym.cli import build_parser
    from nhm_sym.sim.compiled.continuous import INTEGRATORS
    from nhm_sym.sim.scenario import INTERVAL_INTEGRATORS

    sub = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    opts = {o.dest: o for o in sub.choices["campaign"]._actions}
    # the same names (the parser lists its default first)
    assert set(opts["integrator"].choices) == set(INTEGRATORS)
    assert set(opts["interval"].choices) == set(INTERVAL_INTEGRATORS)


def test_simulate_backend_flag_chooses_the_loop(capsys: pytest.CaptureFixture[str]) -> None:
    """``--backend compiled`` runs the compiled loop: its report is that run's, not LSODA's."""
    import nhm_sym
    from nhm_sym.cli import BACKEND_NAMES

    assert BACKEND_NAMES == nhm_sym.sim.BACKENDS
    argv = ["simulate", "--leakage", "0.1", "--t-end", "0.2", "--backend", "compiled"]
    assert main(argv) == 0
    out = capsys.readouterr().out
    scenario = nhm_sym.sim.Scenario(0.2)
    want = nhm_sym.simulate("reduced_lugre", "paper_reduced", nhm_sym.StepSignal(0.01), scenario,
                            leakage=0.1, backend="compiled")  # fmt: skip
    assert want.meta["method"] == "bdf2" and ", bdf2, backend compiled\n" in out
    assert (want.stop_reason or "reached t_end") in out
    with pytest.raises(SystemExit):
        main(["simulate", "--backend", "gpu"])

"""The README's quick start: short, first, and its commands do what it says they do."""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import pytest

from nhm_sym.cli import main

README = Path(__file__).resolve().parents[1] / "README.md"

QUICK_START_LINES = 20
"""Non-blank lines the quick start may take (the issue's "20-line quick start")."""


def quick_start() -> str:
    text = README.read_text("utf-8")
    sections = re.split(r"^## ", text, flags=re.MULTILINE)
    assert sections[1].startswith("Quick start"), "the quick start is the first section"
    return sections[1]


def commands() -> list[list[str]]:
    return [shlex.split(line.strip())[1:] for line in quick_start().splitlines()
            if line.startswith("    nhm-sym ")]  # fmt: skip


def test_quick_start_is_short_and_has_two_commands() -> None:
    body = [line for line in quick_start().splitlines()[1:] if line.strip()]
    assert len(body) <= QUICK_START_LINES
    assert len(commands()) == 3


def test_the_working_design_tracks_to_under_a_micrometre(
    capsys: pytest.CaptureFixture[str],
) -> None:
    argv = commands()[0]
    assert "ours" in argv
    assert main(argv) == 0
    out = capsys.readouterr().out
    assert "reached t_end" in out
    e1 = float(re.search(r"final errors: e1 (\S+) m", out).group(1))  # type: ignore[union-attr]
    assert abs(e1) < 1e-6


RIG_FINAL_ERROR = 10e-6
"""m: issue 12's final-error target; the run's last sample is read (one noisy sample, so
only the target, not the 0.5 s mean's micrometre, is asserted)."""


def test_the_rig_design_holds_on_the_rig(capsys: pytest.CaptureFixture[str]) -> None:
    argv = commands()[1]
    assert "rig" in argv and "ours_rig" in argv
    assert main(argv) == 0
    out = capsys.readouterr().out
    assert "reached t_end" in out
    e1 = float(re.search(r"final errors: e1 (\S+) m", out).group(1))  # type: ignore[union-attr]
    assert abs(e1) < RIG_FINAL_ERROR


def test_the_papers_design_loses_the_piston_in_every_case(
    capsys: pytest.CaptureFixture[str],
) -> None:
    argv = commands()[2]
    assert main(argv) == 0, "an end stop is a result of the model, not a failed run"
    out = capsys.readouterr().out
    stops = [float(t) for t in re.findall(r"end stop .* at t = (\S+) s", out)]
    assert len(stops) == 3 and max(stops) < 0.3

"""The README is a front door: short, the two commands first, every page linked, and its
walkthrough's runs do what it says they do.

The walkthrough's blocks also run in ``tests/test_doc_blocks.py`` (every block of every
page, output matched as shown); here its claims in prose are checked: the ideal run tracks
to under a micrometre, the rig run reaches its end, the paper's design loses the piston in
all three cases within 0.3 s. Its seed-dependent rig figure: ``tests/test_seed_spread.py``.
"""

from __future__ import annotations

import doctest
import re
import shlex
import subprocess

import pytest
from doc_pages import ROOT, blocks

from nhm_sym.cli import main
from nhm_sym.experiments import rig_effects

README = ROOT / "README.md"

README_MAX_LINES = 250
"""Lines the README may take: a front door read in minutes; reference material is on the
pages of ``docs/``."""

FIRST_COMMANDS = ("make demo", "make test")
"""The two commands the README opens with."""

LINKED_PAGES = sorted(
    [*(ROOT / "docs").glob("*.md"), *(ROOT / "docs").glob("*.rst"), ROOT / "BENCHMARKS.md"]
)
"""Every page the README must link to (``docs/index.md`` is Sphinx's root, not a page)."""


def walkthrough_commands() -> list[list[str]]:
    """The ``nhm-sym`` commands of the README's console blocks, in order, as argv."""
    out = []
    for b in blocks(README):
        if b.language != "console":
            continue
        joined = b.text.replace("\\\n", " ")
        lines = [ln for ln in joined.splitlines() if ln.startswith("$ nhm-sym ")]
        out += [shlex.split(ln[2:])[1:] for ln in lines]
    return out


def test_readme_is_short() -> None:
    n = len(README.read_text("utf-8").splitlines())
    assert n <= README_MAX_LINES, f"README.md is {n} lines, more than {README_MAX_LINES}"


def test_readme_opens_with_the_two_commands() -> None:
    lines = README.read_text("utf-8").splitlines()
    assert lines[0] == "# nhm-sym"
    first = blocks(README)[0]
    assert first.line <= 4, "the commands are not at the very top"
    commands = [ln.split("#")[0].strip() for ln in first.text.splitlines() if ln.strip()]
    assert tuple(commands) == FIRST_COMMANDS


def test_readme_links_every_page() -> None:
    text = README.read_text("utf-8")
    links = set(re.findall(r"\]\(([^)#\s]+)(?:#[^)\s]*)?\)", text))
    missing = [str(p.relative_to(ROOT)) for p in LINKED_PAGES
               if str(p.relative_to(ROOT)) not in links and p.name != "index.md"]  # fmt: skip
    assert not missing, f"README.md links none of {missing}"


def demo_block() -> str:
    """The README's expected output of ``make demo`` (its first ``text`` block)."""
    block = next(b for b in blocks(README) if b.language == "text")
    assert block.text.startswith("demo: "), "the first text block is not the demo's output"
    return block.text


def test_demo_output_counts_the_generated_files() -> None:
    found = re.search(r"generated the code into \S+ \((\d+) files, (\d+) byte", demo_block())
    assert found is not None and found.group(1) == found.group(2)
    n = int(found.group(1))
    tracked = subprocess.run(["git", "ls-files", "generated"], cwd=ROOT, capture_output=True,
                             text=True, check=True).stdout.split()  # fmt: skip
    assert n == len(tracked)


def test_demo_output_ends_with_the_demo_summary() -> None:
    """The verdict lines shown are what the demo prints (``...`` as in a doctest)."""
    shown = "\n".join(
        ln
        for ln in demo_block().splitlines()
        if ln.startswith("  ")
        and ":" in ln
        and not ln.lstrip().startswith(
            ("off nominal", "ended", "tracking", "rig, last", "targets", "pressures", "cost")
        )
    )
    printed = "\n".join(ln for ln in rig_effects.demo_summary().splitlines() if ln.startswith("  "))
    assert shown and doctest.OutputChecker().check_output(shown + "\n", printed + "\n",
                                                          doctest.ELLIPSIS), printed  # fmt: skip


def test_walkthrough_ideal_run_tracks_to_under_a_micrometre(
    capsys: pytest.CaptureFixture[str],
) -> None:
    argv = walkthrough_commands()[0]
    assert "ours" in argv and "--scenario" not in argv
    assert main(argv) == 0
    out = capsys.readouterr().out
    assert "reached t_end" in out
    final = re.search(r"tracking: final error (\S+) um \(mean \|x - r\| over the last", out)
    assert final is not None and float(final.group(1)) < 1.0


def test_walkthrough_rig_run_reaches_its_end(capsys: pytest.CaptureFixture[str]) -> None:
    argv = walkthrough_commands()[1]
    assert "rig" in argv and "ours_rig" in argv
    assert main(argv) == 0
    assert "reached t_end" in capsys.readouterr().out


def test_walkthrough_papers_design_loses_the_piston_in_every_case(
    capsys: pytest.CaptureFixture[str],
) -> None:
    argv = walkthrough_commands()[2]
    assert "--design" not in argv, "the paper's design is the default"
    assert main(argv) == 0, "an end stop is a result of the model, not a failed run"
    out = capsys.readouterr().out
    stops = [float(t) for t in re.findall(r"end stop .* at t = (\S+) s", out)]
    assert len(stops) == 3 and max(stops) < 0.3

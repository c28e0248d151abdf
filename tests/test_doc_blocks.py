"""The code blocks of the README and the docs run, and print what they say they print.

How blocks are found, run and marked as not run: :mod:`doc_pages`. Each runnable block is
one test, named by its page and line; a page's blocks run in order in one temporary
folder, so a block may use what an earlier block of its page wrote or defined.
"""

from __future__ import annotations

import contextlib
import doctest
import io
import os
import shlex
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
from doc_pages import FENCE, NOT_RUN, ROOT, RUN_LANGUAGES, Block, blocks, markers, pages, relative

from nhm_sym.cli import main

CHECK_FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE
"""Expected output matches as a doctest's: ``...`` for any text, runs of blanks alike."""

COMMAND_TIMEOUT_S = 600
"""s: a bound on one command run through bash (a compile, ``python -c``), far above any
block's time, so a hung command fails instead of stalling the suite."""

COMMAND_STARTS: tuple[str, ...] = ("nhm-sym ", "make ", "python ", "$ ", "cmake ", "cc ")
"""Lines that are commands: shown in an indented (unfenced) block, the runner would miss
them, so they must be fenced."""

RUNNABLE = [b for page in pages() for b in blocks(page) if b.runs]

NAMESPACES: dict[Path, dict[str, Any]] = {}
"""Each page's Python namespace, shared by its blocks in order."""


@pytest.fixture(scope="module")
def workspaces(tmp_path_factory: pytest.TempPathFactory) -> dict[Path, Path]:
    """One folder per page, ``generated`` linked to the repository's, made on first use."""
    return {}


def workspace_of(page: Path, workspaces: dict[Path, Path], factory: Any) -> Path:
    if page not in workspaces:
        where = factory.mktemp(page.stem)
        (where / "generated").symlink_to(ROOT / "generated", target_is_directory=True)
        workspaces[page] = where
    return workspaces[page]


def commands(text: str) -> list[tuple[str, str]]:
    """``(command, expected output)`` of a console block's ``$`` lines."""
    out: list[tuple[str, list[str]]] = []
    pending = ""
    for line in text.splitlines():
        if pending or line.startswith("$ "):
            part = line[2:] if not pending else line
            if part.endswith("\\"):
                pending += part[:-1] + " "
                continue
            out.append((pending + part, []))
            pending = ""
        elif out:
            out[-1][1].append(line)
    return [(cmd, "\n".join(want).strip() + "\n" if any(want) else "") for cmd, want in out]


def shell_lines(text: str) -> list[str]:
    """Every command of an ``sh`` block, continuations joined, comment lines dropped."""
    out, pending = [], ""
    for line in text.splitlines():
        if not pending and (not line.strip() or line.lstrip().startswith("#")):
            continue
        if line.endswith("\\"):
            pending += line[:-1] + " "
            continue
        out.append(pending + line)
        pending = ""
    return out


def run_command(command: str, cwd: Path) -> tuple[int, str]:
    """Run one command: ``nhm-sym`` in-process, anything else through bash."""
    argv = shlex.split(command, comments=True)
    if argv and argv[0] == "nhm-sym":
        buf = io.StringIO()
        with contextlib.redirect_stdout(buf), contextlib.redirect_stderr(io.StringIO()):
            try:
                rc = main(argv[1:])
            except SystemExit as exc:  # argparse's own exits (--help, a bad flag)
                rc = exc.code if isinstance(exc.code, int) else 1
        return rc, buf.getvalue()
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}")
    proc = subprocess.run(["bash", "-c", command], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=COMMAND_TIMEOUT_S, check=False)  # fmt: skip
    return proc.returncode, proc.stdout + proc.stderr


def check_output(where: str, command: str, want: str, got: str) -> None:
    if want and not doctest.OutputChecker().check_output(want, got, CHECK_FLAGS):
        pytest.fail(f"{where}: `{command}` printed\n{got}\nexpected\n{want}", pytrace=False)


def run_block(block: Block, cwd: Path) -> None:
    ns = NAMESPACES.setdefault(block.page, {"__name__": "__doc_block__"})
    if block.language == "python":
        exec(compile(block.text, block.where, "exec"), ns)  # noqa: S102 (the doc's code)
    elif block.language == "pycon":
        parser, runner = doctest.DocTestParser(), doctest.DocTestRunner(optionflags=CHECK_FLAGS)
        test = parser.get_doctest(block.text, ns, block.where, str(block.page), block.line)
        report = io.StringIO()
        result = runner.run(test, out=report.write, clear_globs=False)
        if result.failed:
            pytest.fail(f"{block.where}: doctest failed\n{report.getvalue()}", pytrace=False)
    elif block.language == "console":
        found = commands(block.text)
        assert found, f"{block.where}: a console block with no `$ ` command"
        for command, want in found:
            rc, got = run_command(command, cwd)
            assert rc == 0, f"{block.where}: `{command}` exited {rc}:\n{got}"
            check_output(block.where, command, want, got)
    else:
        for command in shell_lines(block.text):
            rc, got = run_command(command, cwd)
            assert rc == 0, f"{block.where}: `{command}` exited {rc}:\n{got}"


@pytest.mark.parametrize("block", RUNNABLE, ids=[b.where for b in RUNNABLE])
def test_block_runs(
    block: Block,
    workspaces: dict[Path, Path],
    tmp_path_factory: pytest.TempPathFactory,
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    cwd = workspace_of(block.page, workspaces, tmp_path_factory)
    monkeypatch.chdir(cwd)
    monkeypatch.setenv("MPLBACKEND", "Agg")
    try:
        run_block(block, cwd)
    finally:
        import matplotlib.pyplot as plt

        plt.close("all")


def test_pages_have_runnable_blocks() -> None:
    """The finder sees blocks (an empty list would pass every test above vacuously)."""
    readme = [b for b in RUNNABLE if b.page.name == "README.md" and b.page.parent == ROOT]
    assert len(readme) >= 3, "the README's walkthrough blocks are not found"


def test_not_run_markers_give_a_reason_and_mark_a_runnable_block() -> None:
    bad = []
    for page in pages():
        lines = page.read_text("utf-8").splitlines()
        for line, reason in markers(page):
            fence = FENCE.match(lines[line]) if line < len(lines) else None
            if not reason:
                bad.append(f"{relative(page)}:{line}: a not-run marker without a reason")
            elif fence is None or fence.group(2).lower() not in RUN_LANGUAGES:
                bad.append(f"{relative(page)}:{line}: a not-run marker not just above a "
                           f"fence of {', '.join(RUN_LANGUAGES)}")  # fmt: skip
    assert not bad, "\n".join(bad)


def test_commands_are_in_fenced_blocks() -> None:
    """An indented code block holding a command is invisible to the runner."""
    bad = []
    for page in pages():
        fenced = False
        for i, line in enumerate(page.read_text("utf-8").splitlines(), 1):
            if FENCE.match(line):
                fenced = not fenced
            elif not fenced and line.startswith("    ") and line[4:].startswith(COMMAND_STARTS):
                bad.append(f"{relative(page)}:{i}: {line.strip()}")
    assert not bad, "commands outside a fenced block (fence them as console or sh):\n" + (
        "\n".join(bad)
    )


def test_the_runner_reads_commands_and_output() -> None:
    text = "$ nhm-sym a \\\n  --b 1\nline one\n...\n$ ls\n"
    assert commands(text) == [("nhm-sym a    --b 1", "line one\n...\n"), ("ls", "")]
    assert shell_lines("# c\nmake x \\\n  y\n\nls\n") == ["make x    y", "ls"]
    assert NOT_RUN.match("<!-- not-run: takes minutes -->").group(1).strip() == "takes minutes"  # type: ignore[union-attr]
    with pytest.raises(pytest.fail.Exception):
        check_output("here", "cmd", "exactly this\n", "something else\n")
    check_output("here", "cmd", "final error ... um\n", "final error 0.7 um\n")

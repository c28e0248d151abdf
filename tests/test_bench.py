"""The benchmark runs end to end (``bench/run.py --quick``) and writes what it promises.

A smoke run so that ``make bench`` cannot rot: few, short repetitions, and no
assertion on any timing (the machine is shared; a timing says nothing about
correctness). What is asserted: every section is there, every way of every
function was checked against the CasADi Function before it was timed, each
target has a verdict, and the Markdown shows the tables.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))  # bench/ is a folder of the repository, not an installed package

from bench import available, cloop, percall, profile, report, simulation  # noqa: E402
from nhm_sym.catalog import function_spec  # noqa: E402
from nhm_sym.errors import ShapeError  # noqa: E402

SMOKE_TIMEOUT = 300
"""s. The quick run takes under a minute here; the bound only stops a hung compiler or pool."""


@pytest.fixture(scope="module")
def quick(tmp_path_factory: pytest.TempPathFactory) -> tuple[dict[str, Any], str]:
    out = tmp_path_factory.mktemp("bench")
    results, markdown = out / "results.json", out / "BENCHMARKS.md"
    cmd = [sys.executable, str(ROOT / "bench" / "run.py"), "--quick",
           "--results", str(results), "--markdown", str(markdown)]  # fmt: skip
    subprocess.run(cmd, cwd=ROOT, check=True, timeout=SMOKE_TIMEOUT)
    return json.loads(results.read_text()), markdown.read_text()


def test_every_section_is_written(quick: tuple[dict[str, Any], str]) -> None:
    data, _ = quick
    for key in ("machine", "settings", "per_call", "profile", "simulation", "batch",
                "generation", "targets"):  # fmt: skip
        assert key in data, key
    assert data["settings"]["quick"] is True
    assert data["machine"]["cpu"] and data["machine"]["date"]


def test_every_way_was_checked_and_timed(quick: tuple[dict[str, Any], str]) -> None:
    data, _ = quick
    expected = {"casadi_c_loop@O2", "noop_loop@O2", "casadi_py", "lambdify"}
    if data["per_call"]["our_c_missing"] is None:
        expected |= {"our_c_loop@O2", "our_c_ctypes", "our_c_raw"}
    names = [f["name"] for f in data["per_call"]["functions"]]
    assert names == ["nhm_paper_reduced_ctrl", "nhm_reduced_plant"]
    for f in data["per_call"]["functions"]:
        assert set(f["ways"]) == expected, f["name"]
        for way, w in f["ways"].items():
            assert len(w["blocks_ns"]) == data["settings"]["c_repeats" if "@" in way
                                                            else "py_repeats"]  # fmt: skip
            assert all(b > 0 for b in w["blocks_ns"]), (f["name"], way)
            assert 0 <= w["max_rel_error"] <= percall.CHECK_RTOL, (f["name"], way)


def test_targets_have_verdicts(quick: tuple[dict[str, Any], str]) -> None:
    data, md = quick
    assert data["targets"], "no target evaluated"
    for t in data["targets"]:
        # the verdict follows from the value and the limit; "not measured" only without a value
        # or for a run that stopped before its end (said in the note)
        op, limit = t["limit"].split()
        if t["met"] is None:
            assert t["value"] is None or "stops" in t["note"], t
            continue
        assert t["value"] is not None and np.isfinite(t["value"]), t
        value = float(t["value"])
        expected = {"<=": value <= float(limit), ">=": value >= float(limit),
                    "<": value < float(limit)}[op]  # fmt: skip
        assert t["met"] is expected, t
    assert any(t["met"] is not None for t in data["targets"]), "no target has a verdict"
    assert "## Targets" in md and "## Controller law" in md and "## Generation" in md
    assert "`nhm_paper_reduced_ctrl`" in md


def test_simulation_rows_cover_the_same_run(quick: tuple[dict[str, Any], str]) -> None:
    data, _ = quick
    sim = data["simulation"]
    # the simulator is part of the project: its rows must be there, not explained away
    assert available.simulator_missing() is None and sim["missing"] is None, sim["missing"]
    assert sim["rows"]
    for row in sim["rows"]:
        assert row["casadi"]["rhs_evaluations"] > 0
        assert row["lambdify"]["deviation"] <= simulation.AGREEMENT


def test_markdown_rerenders_from_json(quick: tuple[dict[str, Any], str]) -> None:
    data, md = quick
    assert report.markdown(data) == md


def test_case_header_rejects_wrong_sizes() -> None:
    spec = function_spec("nhm_reduced_plant")
    inputs = percall.benchmark_point(spec)
    impl = cloop.noop_implementation(cloop.BUILD_DIR / "noop")
    with pytest.raises(ShapeError, match="nhm_reduced_plant"):
        cloop.case_header(spec, inputs[:-1], [impl])


def test_profile_parser_attributes_instructions() -> None:
    # the shape of callgrind_annotate's per-function lines (valgrind 3.19)
    text = "\n".join([
        "2,000,000 (100.0%)  PROGRAM TOTALS",
        "1,000,000 (50.00%)  ../our_c/f.c:f [/tmp/loop]",
        "  400,000 (20.00%)  ../our_c/nhm_common.h:f [/tmp/loop]",
        "  200,000 (10.00%)  ./math/../sysdeps/ieee754/dbl-64/e_exp.c:__ieee754_exp_fma "
        "[/usr/lib/x86_64-linux-gnu/libm.so.6]",
        "  100,000 ( 5.00%)  ./math/../sysdeps/ieee754/dbl-64/math_config.h:__ieee754_exp_fma",
        "  200,000 (10.00%)  /work/bench/loop.c:bench_block_0 [/tmp/loop]",
        "  100,000 ( 5.00%)  ???:_dl_relocate_object [/usr/lib/ld-linux-x86-64.so.2]",
        "      500 ( 0.00%)  ???:0x00000000000102b0 [/usr/lib/x86_64-linux-gnu/libm.so.6]",
    ])  # fmt: skip
    assert profile.parse(text, ["f"]) == {
        "own code": 1_000_000, "inlined nhm_common.h": 400_000, "libm exp": 300_000,
        "loop": 200_000,
    }  # fmt: skip

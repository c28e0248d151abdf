"""The numbers the docs quote are what the code computes now.

The tables are parsed, not copied, from the pages that hold them (:data:`PAPER_PAGE`,
:data:`TARGETS_PAGE`): the paper's three cases (end-stop time,
reference then, piston speed, peak spool, pressure ranges, final estimates), the
adaptive/frozen stop times of its item 4, and the targets table of our designs (final
error, settling, overshoot, peak error, spool, pressures, adaptation off). Each runs the
simulation and checks every quoted value against it, so a change of the model, the laws
or the simulator that moves a quoted number fails here until the page is updated.
The 30 s hold and the squeeze rows of the targets table are not run (33 s runs).
"""

from __future__ import annotations

import re
from functools import cache
from pathlib import Path

import numpy as np
import pytest

import nhm_sym
from nhm_sym import experiments as sweep

DOCS = Path(__file__).resolve().parents[1] / "docs"
PAPER_PAGE = DOCS / "paper-case.md"
"""The paper's case: its three cases' table and item 4's stop times."""
TARGETS_PAGE = DOCS / "ideal-designs.md"
"""Our ideal-loop designs: the targets table of issue 5."""
QUOTE_SLACK = 0.6
"""A quoted number is the simulation's value rounded to the digits shown, so it is within
half a unit of its last digit; the extra tenth of a digit allows for the integrator's
spread across platforms (LSODA at its default tolerances: the solvers paper-case.md compares
agree on the stop times to a tenth of the millisecond quoted)."""
PAPER_CASES = {
    "leakage known": (0.0, True),
    "+10 %, adaptive": (0.10, True),
    "+1 %, non-adaptive": (0.01, False),
}
"""The paper table's case labels: (plant leakage off nominal, adaptation on)."""
NUMBER = r"([-+]?\d+(?:\.\d+)?(?:e[-+]?\d+)?)"


def quoted(text: str) -> tuple[float, float]:
    """``(value, tolerance)`` of a number as printed: the tolerance from its last digit."""
    mantissa = text.lower().split("e")[0]
    decimals = len(mantissa.split(".")[1]) if "." in mantissa else 0
    exponent = int(text.lower().split("e")[1]) if "e" in text.lower() else 0
    return float(text), QUOTE_SLACK * 10.0 ** (exponent - decimals)


def assert_quoted(what: str, text: str, value: float, scale: float = 1.0) -> None:
    """``value / scale`` is the page's ``text`` to the digits it shows; a text ``< X`` is
    a bound, quoted for a value at the integrator's noise level (our complete system's
    overshoot: some 30 nm on one CPU, none on another)."""
    if text.startswith("< "):
        bound = float(text[2:])
        assert value / scale < bound, f"docs: {what}: {text}, computed {value / scale!r}"
        return
    q, tol = quoted(text)
    assert abs(value / scale - q) <= tol, f"docs: {what}: {text}, computed {value / scale!r}"


def _table(page: Path, header: str) -> list[list[str]]:
    text = page.read_text("utf-8")
    assert header in text, f"{page.name}: no table {header!r}"
    rows = []
    for line in text[text.index(header) :].splitlines()[2:]:
        if not line.startswith("|"):
            break
        rows.append([c.strip() for c in line.strip("|").split("|")])
    assert rows, f"{page.name}: table {header!r} is empty"
    return rows


@cache
def _paper_run(leakage: float, adaptive: bool) -> nhm_sym.SimulationResult:
    return nhm_sym.simulate("reduced_lugre", "paper_reduced", nhm_sym.StepSignal(0.01),
                            nhm_sym.sim.Scenario(3.0), leakage=leakage,
                            adaptive=adaptive)  # fmt: skip


PAPER_ROWS = _table(PAPER_PAGE, "| case | ended | r then |")


def test_paper_table_has_the_three_cases() -> None:
    assert [r[0] for r in PAPER_ROWS] == list(PAPER_CASES)


@pytest.mark.parametrize("row", PAPER_ROWS, ids=[r[0] for r in PAPER_ROWS])
def test_paper_case_row(row: list[str]) -> None:
    label, ended, r_then, speed, spool, p1, p3, dhat = row
    r = _paper_run(*PAPER_CASES[label])
    m = re.fullmatch(rf"end stop at {NUMBER} s", ended)
    assert m and r.stop_reason is not None and "end stop" in r.stop_reason
    assert_quoted(f"{label} stop time", m.group(1), r.stop_time)  # type: ignore[arg-type]
    assert_quoted(f"{label} r then", r_then.removesuffix(" mm"), r["r_d0"][-1], 1e-3)
    assert_quoted(f"{label} piston speed", speed.removesuffix(" m/s"), abs(r["v1"][-1]))
    assert_quoted(f"{label} peak spool", spool.removesuffix(" mm"), np.abs(r["u1"]).max(), 1e-3)
    for name, cell in (("p1", p1), ("p3", p3)):
        lo, hi = cell.removesuffix(" bar").split("-")
        assert_quoted(f"{label} {name} min", lo, r[name].min(), 1e5)
        assert_quoted(f"{label} {name} max", hi, r[name].max(), 1e5)
    if dhat == "(frozen at 0)":
        assert np.all(r["Dhat1"] == 0) and np.all(r["Dhat2"] == 0)
    else:
        d1, d2 = re.fullmatch(rf"{NUMBER} m/s\^2, {NUMBER} Pa/s", dhat).groups()  # type: ignore[union-attr]
        assert_quoted(f"{label} Dhat1", d1, r["Dhat1"][-1])
        assert_quoted(f"{label} Dhat2", d2, r["Dhat2"][-1])


def test_adaptation_barely_moves_the_stop_times() -> None:
    """Item 4's pairs of stop times, adaptive / frozen, for the three leakages."""
    m = re.search(
        rf"\({NUMBER} / {NUMBER} s known, {NUMBER} / {NUMBER} s \+10 %,\s+{NUMBER} / {NUMBER} s "
        r"\+1 %,\s+adaptive / frozen\)", PAPER_PAGE.read_text("utf-8"),
    )  # fmt: skip
    assert m, "paper-case.md item 4's stop times not found"
    texts = m.groups()
    for k, leakage in enumerate((0.0, 0.10, 0.01)):
        for j, adaptive in enumerate((True, False)):
            r = _paper_run(leakage, adaptive)
            what = f"stop time, leakage {leakage:+.0%}, adaptive {adaptive}"
            assert_quoted(what, texts[2 * k + j], r.stop_time)  # type: ignore[arg-type]


TARGET_ROWS = {r[0]: r[2:] for r in _table(TARGETS_PAGE, "| target | required | `ours_reduced` |")}
DESIGNS = ("ours_reduced", "ours")


@cache
def _metrics(design: str, adaptive: bool = True) -> sweep.StepMetrics:
    return sweep.step_metrics(sweep.run_step(design, adaptive=adaptive), sweep.output_of(design))


@pytest.mark.parametrize("k", [0, 1], ids=DESIGNS)
def test_targets_table(k: int) -> None:
    design = DESIGNS[k]
    m = _metrics(design)
    cell = {name: cells[k] for name, cells in TARGET_ROWS.items()}
    assert_quoted("final error", cell["final position error"].removesuffix(" um"),
                  m.final_error, 1e-6)  # fmt: skip
    settling = re.match(rf"\**{NUMBER} s", cell["2 % settling"])
    assert settling, cell["2 % settling"]
    assert_quoted("settling", settling.group(1), m.settling)
    assert_quoted("overshoot", cell["overshoot"].removesuffix(" %"), m.overshoot, 1e-2)
    assert_quoted("peak error", cell["peak tracking error"].removesuffix(" um"),
                  m.peak_error, 1e-6)  # fmt: skip
    assert_quoted("spool", cell["spool"].removesuffix(" mm"), m.max_spool, 1e-3)
    lo, hi = cell["pressures"].removesuffix(" bar").split(" .. ")
    assert_quoted("min pressure", lo, m.min_pressure, 1e5)
    assert_quoted("peak pressure", hi, m.peak_pressure, 1e5)
    off = _metrics(design, adaptive=False)
    m_off = re.match(rf"((?:< )?{NUMBER}) um final.*?, {NUMBER} mm peak",
                     cell["adaptation off, same plant"])  # fmt: skip
    assert m_off, cell["adaptation off, same plant"]
    assert_quoted("adaptation off final", m_off.group(1), off.final_error, 1e-6)
    assert_quoted("adaptation off peak", m_off.group(3), off.peak_error, 1e-3)


def test_quoted_reads_the_last_digit() -> None:
    assert quoted("0.172") == (0.172, pytest.approx(QUOTE_SLACK * 1e-3))
    assert quoted("5.4e4") == (54000.0, pytest.approx(QUOTE_SLACK * 1e3))
    assert quoted("44") == (44.0, pytest.approx(QUOTE_SLACK))
    with pytest.raises(AssertionError):
        assert_quoted("x", "0.172", 0.1727)

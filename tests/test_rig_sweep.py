"""The robust grid on the rig: its points, a small grid through the command line on the
campaign engine, each row against the same run made here, worst cases and pass fractions."""

from __future__ import annotations

import contextlib
import dataclasses
import io
import math
from pathlib import Path

import numpy as np
import pytest

from nhm_sym import sim
from nhm_sym.cli import main
from nhm_sym.errors import ParameterError
from nhm_sym.experiments import campaign
from nhm_sym.experiments import rig_sweep as rs
from nhm_sym.experiments import rig_targets as rt
from nhm_sym.experiments.runs import STEP
from nhm_sym.experiments.sweep import FRICTION_SPAN, LEAKAGE_SPAN
from nhm_sym.params import Parameters

T_CI = 0.2
"""s: each grid run in CI (the full 3 s grid is the command line's): long enough for the
step's first 0.2 s, the sample rate and the valve to show in every metric."""


def test_the_grid_spans_every_interval() -> None:
    g = rs.rig_grid(2)
    assert len(g) == 16 and len(set(g)) == 16
    for axis, ends in zip(
        range(4),
        [
            (-FRICTION_SPAN, FRICTION_SPAN),
            (-LEAKAGE_SPAN, LEAKAGE_SPAN),
            rs.VALVE_BANDWIDTHS,
            rs.CONTROL_RATES,
        ],  # fmt: skip
        strict=True,
    ):
        assert sorted({p[axis] for p in g}) == list(ends)
    assert {p[2] for p in rs.rig_grid(3)} == {60.0, 105.0, 150.0}
    with pytest.raises(ParameterError, match="points"):
        rs.rig_grid(1)


def test_bad_sweeps_are_refused() -> None:
    with pytest.raises(ParameterError, match="unknown design"):
        rs.rig_sweep(("nope",), 2)
    with pytest.raises(ParameterError, match="sampled"):
        rs.rig_sweep(("ours_reduced",), 2, sim.SCENARIOS["ideal"])
    with pytest.raises(ParameterError, match="unknown scenario"):
        campaign.campaign("ours_reduced", 2, scenario="rig_grid")
    assert main(["sweep", "--t-end", "1"]) == 2


@pytest.fixture(scope="module")
def grid_run(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, str]:
    out = tmp_path_factory.mktemp("rig_sweep")
    argv = ["sweep", "--scenario", "rig", "--points", "2", "--t-end", str(T_CI), "--design",
            "ours_reduced", "--workers", "2", "--out", str(out)]  # fmt: skip
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        assert main(argv) == 0
    return out, buf.getvalue()


def _direct(p: rs.RigGridPoint) -> rt.RigPointMetrics:
    """The grid point's run made here, outside the engine, from the rig preset."""
    scenario = dataclasses.replace(
        sim.SCENARIOS["rig"], t_end=T_CI, spool_limit=Parameters().xv_max, progress=False,
        control_rate=p.control_rate, valve_bandwidth=p.valve_bandwidth,
    )  # fmt: skip
    r = sim.simulate("reduced_lugre", "ours_reduced", STEP, scenario, friction=p.friction,
                     leakage=p.leakage)  # fmt: skip
    return rt.point_metrics(r, "y1")


def test_each_row_is_the_run_at_its_point(grid_run: tuple[Path, str]) -> None:
    out, text = grid_run
    rows = rs.read_rig_csv(out / "rig_sweep.csv")
    assert len(rows) == 16 and {r.design for r in rows} == {"ours_reduced"}
    assert (out / "rig_sweep.md").read_text() in text
    # the corners where the rate and the valve differ most
    for p in (rows[0], rows[-1]):
        assert dataclasses.astuple(p.metrics) == pytest.approx(
            dataclasses.astuple(_direct(p)), rel=1e-12, nan_ok=True
        )
    slow = [r for r in rows if r.control_rate == 1000.0 and r.valve_bandwidth == 60.0]
    fast = [r for r in rows if r.control_rate == 5000.0 and r.valve_bandwidth == 150.0]
    assert {r.metrics.jitter_step for r in slow}.isdisjoint({r.metrics.jitter_step for r in fast})


def test_worst_cases_and_pass_fractions_of_the_grid(grid_run: tuple[Path, str]) -> None:
    out, text = grid_run
    rows = rs.read_rig_csv(out / "rig_sweep.csv")
    worst = rs.worst_cases(rows, "ours_reduced")
    for metric, end in rs.WORST:
        values = [getattr(r.metrics, metric) for r in rows]
        expect = max(values) if end == "max" else min(values)
        assert getattr(worst[metric].metrics, metric) == expect
        assert f"| ours_reduced | {metric} |" in text
    ps = Parameters().ps
    fractions = rs.pass_fractions(rows, "ours_reduced")
    for key, frac in fractions.items():
        if key == "all":
            met = [all(rt.step_checks(r.metrics, ps).values()) for r in rows]
            assert [r.meets_targets for r in rows] == met
        else:
            met = [rt.step_checks(r.metrics, ps)[key] for r in rows]
        assert frac == pytest.approx(np.mean(met))
    assert "rig sweep: 16 runs" in text


def test_a_stopped_run_is_the_worst_of_what_it_lacks() -> None:
    ok = rt.RigPointMetrics(1e-6, 1e-5, 1e-6, 1e-6, 2e5, 7e6, 0.0, True)
    stopped = rt.RigPointMetrics(math.inf, math.inf, math.nan, math.nan, 3e5, 6e6, 0.0, False)
    rows = [rs.RigGridPoint("d", 0.0, 0.0, 80.0, 1000.0, m, "", False) for m in (ok, stopped)]
    worst = rs.worst_cases(rows, "d")
    assert worst["jitter_std"].metrics is stopped and worst["final_error"].metrics is stopped
    assert worst["min_pressure"].metrics is ok and worst["peak_pressure"].metrics is ok
    assert rs.pass_fractions(rows, "d")["all"] == 0.0

"""Monte Carlo campaigns on Dask: draws, reproducibility over worker counts, a lost worker,
failed runs as rows, the table, the report and its figures (small and short, for CI)."""

from __future__ import annotations

import functools
import math
import os
from collections.abc import Mapping
from dataclasses import asdict, replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from nhm_sym import sim
from nhm_sym.cli import main
from nhm_sym.errors import ParameterError
from nhm_sym.experiments import campaign as cp
from nhm_sym.experiments import campaign_engine
from nhm_sym.experiments import campaign_table as ct
from nhm_sym.experiments import distributions as dist
from nhm_sym.experiments.metrics import rig_metrics
from nhm_sym.experiments.runs import STEP, output_of
from nhm_sym.params import Parameters
from nhm_sym.testing.faults import kill_worker_once

SHORT = 0.2
"""s per run in these tests: the loop is the same as in a 3 s run, only shorter."""
INTEGRATOR_SPREAD = 1e-3
"""Relative: the spool peak and lowest pressure of one run under the compiled loop's two
integrators at rtol 1e-6 (measured up to 2e-5; tests/test_compiled.py holds each to the
reference simulator)."""


def same_row(a: Mapping[str, Any], b: Mapping[str, Any]) -> bool:
    """Equal rows, a NaN (a frequency that is not there) equal to a NaN: one made on a
    worker and pickled back is not the same object as one made here, and NaN != NaN."""

    def same(x: Any, y: Any) -> bool:
        nan = isinstance(x, float) and isinstance(y, float) and math.isnan(x) and math.isnan(y)
        return nan or bool(x == y)

    return a.keys() == b.keys() and all(same(a[k], b[k]) for k in a)


def test_draws_are_seeded_per_run_and_inside_their_laws() -> None:
    a = dist.draw(7, 20)
    assert a == dist.draw(7, 20)
    assert a[:5] == dist.draw(7, 5)  # run i depends on the seed and i only
    assert a != dist.draw(8, 20)
    names = [u.name for u in dist.applicable("ideal")]
    assert "f_v" not in names and "noise_seed" not in names  # rig-only entries
    assert {"C1", "C2", "c1", "c2", "beta", "ps", "m", "m1", "m2"} <= set(names)
    for u in dist.applicable("ideal"):
        v = np.array([d[u.name] for d in a])
        assert np.all((u.low <= v) & (v <= u.high)), u.name
        assert np.ptp(v) > 0, u.name
    assert {"f_v", "noise_seed"} <= set(dist.draw(7, 1, "rig")[0])
    p = Parameters()
    lo, hi = p.C1_range
    assert next(u for u in dist.DISTRIBUTIONS if u.name == "C1").low == lo
    assert next(u for u in dist.DISTRIBUTIONS if u.name == "C1").high == hi
    for bad in (-1, 1.5, True):
        with pytest.raises(ParameterError, match="seed"):
            dist.draw(bad, 3)  # type: ignore[arg-type]
    with pytest.raises(ParameterError, match="runs"):
        dist.draw(0, 0)


def test_plant_parameters_take_the_draw() -> None:
    d = dist.draw(3, 1)[0]
    p = dist.plant_parameters(d)
    for k, v in d.items():
        assert p.value(k) == v
    assert p.k1 == Parameters().k1  # what is not drawn stays nominal


def test_meets_targets() -> None:
    ok = {
        "completed": True,
        "error": "",
        "final_error": 5e-6,
        "settling": 0.3,
        "overshoot": 0.01,
        "max_spool": 5e-4,
        "min_pressure": 2e5,
        "peak_pressure": 7e6,
    }
    ps = Parameters().ps
    assert cp.meets_targets(ok, ps, "ideal")
    for k, v in (("final_error", 2e-5), ("settling", 0.6), ("overshoot", 0.03),
                 ("min_pressure", 0.5e5), ("peak_pressure", ps - 0.5e5), ("completed", False),
                 ("error", "boom")):  # fmt: skip
        assert not cp.meets_targets({**ok, k: v}, ps, "ideal"), k
    # the scenario, not the columns, says which targets: an ideal row has jitter columns too
    rig = {**ok, "peak_error": 1e-4, "jitter_step": 1e-7, "jitter_std": 1e-7}
    assert set(cp.target_checks(rig, ps, "rig")) == {"final_error", "peak_error", "jitter",
                                                     "pressures"}  # fmt: skip
    assert set(cp.target_checks(rig, ps, "ideal")) == set(cp.target_checks(ok, ps, "ideal"))
    with pytest.raises(ParameterError, match="sweep"):
        cp.target_checks(ok, ps, "sweep")


HUNTING_DRAW = 75
"""Run 75 of seed 0: bulk modulus -20 %, leakage c1 at half, supply +5 %. With its drive
loop at 2.5 L2 (``L3 = W4 = 200``) our complete system hunted there at ~400 Hz in the
ideal loop for the whole run (406 Hz, a chamber pressure's standard deviation ~0.8 bar
over the last second): the friction PI pair, too lightly damped. At 5 L2 it holds."""
HUNTING_BAND = (300.0, 500.0)
"""Hz: where that hunting's dominant line lay (the command is read at 1 kHz)."""
HUNTING_RIPPLE = 0.1e5
"""Pa: the hunting run's pressure ripple was ~8e4 Pa; a held run is far below (~1e2 Pa)."""


def test_ideal_rows_carry_their_runs_oscillation_metrics_and_ours_holds() -> None:
    inputs = tuple(dist.draw(0, HUNTING_DRAW + 1)[HUNTING_DRAW].items())
    nominal = tuple((k, Parameters().value(k)) for k, _ in inputs)
    spec = cp.CampaignSpec("ideal", 3.0)
    rows = cp.run_chunk(spec, [cp.Point(0, "ours", inputs), cp.Point(1, "ours", nominal)])
    for row, x in zip(rows, (inputs, nominal), strict=True):
        # the row is the run's metrics, step and oscillation, computed here independently
        r = sim.simulate("full_lugre", "ours", STEP, cp.scenario_of(spec), backend="compiled",
                         actual=dist.plant_parameters(dict(x)))  # fmt: skip
        m = rig_metrics(r, output_of("ours"), STEP)
        here = {**asdict(m.step), "jitter_step": m.jitter_step, "jitter_std": m.jitter_std,
                "command_jitter_step": m.command_jitter_step,
                "command_jitter_std": m.command_jitter_std,
                "jitter_frequency": m.jitter_frequency, "ripple": m.ripple,
                "limit_cycle": m.limit_cycle, "cycle_frequency": m.cycle_frequency,
                "saturation": m.saturation}  # fmt: skip
        here = {k: math.nan if v is None else v for k, v in here.items()}
        assert set(here) == set(cp.METRICS + cp.RIG_METRICS)
        assert same_row({k: row[k] for k in here}, here)
        checks = cp.target_checks(row, dict(x)["ps"], "ideal")
        # settling aside, which no ideal run of the complete system meets (docs/ideal-designs.md)
        assert row["completed"] and all(v for k, v in checks.items() if k != "settling")
        assert not HUNTING_BAND[0] < row["jitter_frequency"] < HUNTING_BAND[1]
        assert row["ripple"] < HUNTING_RIPPLE
        assert not row["limit_cycle"]


def test_same_seed_same_table_on_one_or_two_workers(tmp_path: Path) -> None:
    one = cp.campaign("ours_reduced", runs=6, seed=11, t_end=SHORT, workers=1, chunk=2)
    two = cp.campaign("ours_reduced", runs=6, seed=11, t_end=SHORT, workers=2, chunk=2)
    a = ct.write_table(one, tmp_path / "one").read_bytes()
    b = ct.write_table(two, tmp_path / "two").read_bytes()
    assert a == b
    assert [r["run"] for r in one.rows] == list(range(6))
    # the engine moves rows unchanged: the same chunk run here, in this process
    pts = [cp.Point(i, "ours_reduced", tuple(d.items()))
           for i, d in enumerate(dist.draw(11, 6))]  # fmt: skip
    here = cp.run_chunk(cp.CampaignSpec("ideal", SHORT), pts)
    for r, h in zip(one.rows, here, strict=True):
        assert same_row({k: r[k] for k in h}, h)
    back = ct.read_table(tmp_path / "one.csv")
    assert [r["final_error"] for r in back] == [r["final_error"] for r in one.rows]
    assert all(r["completed"] for r in one.rows) and not any(r["error"] for r in one.rows)


def test_rig_campaign_same_table_on_one_or_two_workers(tmp_path: Path) -> None:
    one = cp.campaign("ours_reduced", runs=4, seed=3, scenario="rig", t_end=SHORT, workers=1,
                      chunk=2)  # fmt: skip
    two = cp.campaign("ours_reduced", runs=4, seed=3, scenario="rig", t_end=SHORT, workers=2,
                      chunk=2)  # fmt: skip
    assert ct.write_table(one, tmp_path / "one").read_bytes() == (
        ct.write_table(two, tmp_path / "two").read_bytes()
    )
    assert set(cp.RIG_METRICS) <= set(one.columns) and {"f_v", "noise_seed"} <= set(one.inputs)
    pts = [cp.Point(i, "ours_reduced", tuple(d.items()))
           for i, d in enumerate(dist.draw(3, 4, "rig"))]  # fmt: skip
    here = cp.run_chunk(cp.CampaignSpec("rig", SHORT), pts)
    for r, h in zip(one.rows, here, strict=True):
        assert same_row({k: r[k] for k in h}, h)
    # each run's own noise seed and valve: no two runs read the same
    assert (
        len({r["jitter_std"] for r in one.rows}) == 4
        or len({r["peak_error"] for r in one.rows}) == 4
    )
    back = ct.read_table(tmp_path / "one.csv")
    assert [r["saturation"] for r in back] == [r["saturation"] for r in one.rows]
    assert all(r["completed"] for r in one.rows) and not any(r["error"] for r in one.rows)


def _environ(keys: tuple[str, ...]) -> dict[str, str | None]:
    return {k: os.environ.get(k) for k in keys}


def test_local_workers_start_in_the_campaigns_environment(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """The variables glibc reads at a process's start are in each local worker's
    environment (set after its start they would do nothing), next to Dask's own."""
    # Dask's nanny also writes them into this process's environment, where a worker
    # would inherit them whatever the cluster was told: start without them
    for k in cp.WORKER_ENVIRON:
        monkeypatch.delenv(k, raising=False)
    client, cluster = campaign_engine._client(1, None)
    try:
        keys = (*cp.WORKER_ENVIRON, "MALLOC_TRIM_THRESHOLD_")
        seen = list(client.run(_environ, keys).values())
    finally:
        client.close()
        cluster.close()
    assert len(seen) == 1
    assert {k: seen[0][k] for k in cp.WORKER_ENVIRON} == cp.WORKER_ENVIRON
    # Dask's trim setting stays: ours only keeps mid-sized arrays on the heap
    assert seen[0]["MALLOC_TRIM_THRESHOLD_"] is not None


def test_a_lost_worker_costs_only_its_chunk_and_a_failed_run_is_a_row(tmp_path: Path) -> None:
    marker = tmp_path / "killed"
    pts = [cp.Point(i, "ours_reduced", tuple(d.items()))
           for i, d in enumerate(dist.draw(5, 6))]  # fmt: skip
    bad = dict(pts[3].inputs)
    bad["beta"] = -1.0  # not a bulk modulus: this run fails, the campaign goes on
    pts[3] = replace(pts[3], inputs=tuple(bad.items()))
    spec = cp.CampaignSpec("ideal", SHORT)
    fn = functools.partial(kill_worker_once, str(marker), cp.run_chunk)
    rows = cp.run_points(pts, spec, workers=2, chunk=2, chunk_fn=fn, progress=False)
    assert marker.is_file()  # a worker did die mid-campaign
    assert [r["run"] for r in rows] == list(range(6))
    assert "ParameterError" in rows[3]["error"] and "beta" in rows[3]["error"]
    assert math.isnan(rows[3]["final_error"]) and rows[3]["completed"] is False
    here = cp.run_chunk(spec, [p for p in pts if p.index != 3])
    kept = [r for r in rows if r["run"] != 3]
    assert len(kept) == len(here) and all(map(same_row, kept, here))


def test_rank_correlation_and_worst_cases() -> None:
    rows = [{"run": i, "error": "", "a": float(i), "b": float((i * 7) % 5),
             **{m: float(i) ** 3 for m in ct.WORST}} for i in range(10)]  # fmt: skip
    c = ct.rank_correlations(rows, ["a", "b"])
    assert c["final_error"]["a"] == pytest.approx(1.0)
    assert abs(c["final_error"]["b"]) < 1.0
    w = ct.worst_cases(rows)
    assert w["final_error"]["run"] == 9 and w["min_pressure"]["run"] == 0


def test_bad_campaign_arguments() -> None:
    with pytest.raises(ParameterError, match="unknown design"):
        cp.campaign("nope", runs=2)
    with pytest.raises(ParameterError, match="scenario"):
        cp.campaign("ours", runs=2, scenario="sweep")
    with pytest.raises(ParameterError, match="workers"):
        cp.run_points([], cp.CampaignSpec(), workers=0)
    with pytest.raises(ParameterError, match="chunk"):
        cp.run_points([], cp.CampaignSpec(), chunk=0)
    with pytest.raises(ParameterError, match="integrator = 'rk4'"):
        cp.campaign("ours", runs=2, integrator="rk4")


def test_cli_campaign_writes_table_and_figures(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code = main(["campaign", "--design", "ours_reduced", "--runs", "4", "--workers", "2",
                 "--t-end", str(SHORT), "--seed", "2", "--out", str(tmp_path)])  # fmt: skip
    out = capsys.readouterr().out
    assert code == 0
    table = next(tmp_path.glob("campaign_ours_reduced_2.*"))
    assert len(ct.read_table(table)) == 4 if table.suffix == ".csv" else True
    assert (tmp_path / "campaign_ours_reduced_2_metrics.png").is_file()
    assert (tmp_path / "campaign_ours_reduced_2_drivers.png").is_file()
    assert "meets every target" in out and "worst final_error" in out


def test_cli_campaign_runs_either_integrator(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # the same draws under BDF2 and CVODES: the same runs to within two integrators' spread
    tables = {}
    for integrator in ("bdf2", "cvodes"):
        out_dir = tmp_path / integrator
        code = main(["campaign", "--design", "ours_reduced", "--runs", "3", "--workers", "1",
                     "--t-end", str(SHORT), "--seed", "5", "--no-figures", "--integrator",
                     integrator, "--out", str(out_dir)])  # fmt: skip
        assert code == 0
        assert f"ours_reduced, ideal ({integrator}), 3 runs" in capsys.readouterr().out
        tables[integrator] = ct.read_table(next(out_dir.glob("campaign_ours_reduced_5.*")))
    for a, b in zip(tables["bdf2"], tables["cvodes"], strict=True):
        assert a["completed"] and b["completed"]
        assert a["max_spool"] == pytest.approx(b["max_spool"], rel=INTEGRATOR_SPREAD)
        assert a["min_pressure"] == pytest.approx(b["min_pressure"], rel=INTEGRATOR_SPREAD)


def test_cli_rig_campaign_writes_its_table(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code = main(["campaign", "--design", "ours_reduced", "--runs", "2", "--workers", "1",
                 "--scenario", "rig", "--t-end", str(SHORT), "--seed", "4", "--no-figures",
                 "--out", str(tmp_path)])  # fmt: skip
    out = capsys.readouterr().out
    assert code == 0
    table = next(tmp_path.glob("campaign_ours_reduced_rig_4.*"))
    rows = ct.read_table(table)
    assert len(rows) == 2 and set(cp.RIG_METRICS) <= set(rows[0])
    assert "ours_reduced, rig (ros2), 2 runs" in out

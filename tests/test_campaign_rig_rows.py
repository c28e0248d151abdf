"""A rig campaign's rows against runs rebuilt outside it, and every draw reaching its run.

Issue 30: a campaign row was checked against an independent recomputation in the ideal
loop only. Here, for a few draws of a ``rig`` campaign, each row is recomputed from the
inputs the row records (every parameter, the valve's bandwidth, the noise seed) with the
plant's parameters, the scenario and the metrics assembled by hand from their public
definitions, not through the campaign's helpers; then each input is changed alone and the
row must change, unless the run's plant does not read it (the reduced plant has no second
cylinder and no driven mass); and the draws are held to the ranges their table declares
(Assumption 1's intervals, the "+-N %" its reasons state) and to a uniform law.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from dataclasses import asdict, fields, replace
from typing import Any

import numpy as np
import pytest
import scipy.stats

from nhm_sym import sim
from nhm_sym.experiments import campaign as cp
from nhm_sym.experiments import distributions as dist
from nhm_sym.experiments.metrics import rig_metrics
from nhm_sym.experiments.runs import STEP, output_of
from nhm_sym.params import Parameters
from nhm_sym.sim import compiled_sampled

SHORT = 0.2
"""s per run: 200 samples of the rig's 1 kHz loop, the step a third of its way; every
input acts from the first sample (the plant's parameters, the valve, the noise)."""
CAMPAIGN_SEED = 17
RUNS = 3
DRAWS_FOR_LAWS = 4000
"""Draws per quantity for the law checks: the mean's standard error is 0.5 % of the
interval's width, the Kolmogorov-Smirnov statistic's critical value ~2 %."""
MEAN_SIGMAS = 5.0
"""The sample mean within 5 standard errors of the interval's midpoint: a correct law fails
this about once in 2 million seeded runs; a law on the wrong interval or one-sided, always."""
KS_PVALUE = 1e-4
"""Below this, the draws are not uniform on the declared interval (fixed seed: a correct
law sits far above it, a shifted or squeezed one far below)."""


def same_row(a: Mapping[str, Any], b: Mapping[str, Any]) -> bool:
    """Equal rows, NaN equal to NaN (a frequency that is not there)."""

    def same(x: Any, y: Any) -> bool:
        nan = isinstance(x, float) and isinstance(y, float) and math.isnan(x) and math.isnan(y)
        return nan or bool(x == y)

    return a.keys() == b.keys() and all(same(a[k], b[k]) for k in a)


def recomputed(design: str, inputs: Mapping[str, float], t_end: float) -> dict[str, Any]:
    """The row's metrics rebuilt from its recorded inputs, outside the campaign: the plant's
    parameters are Table II with each recorded physical value put in by name, the loop the
    ``rig`` preset with the run's noise seed, the spool limited to the valve's stroke."""
    physical = {f.name for f in fields(Parameters)}
    recorded = {k: float(v) for k, v in inputs.items() if k in physical}
    assert set(inputs) - set(recorded) == {"noise_seed"}, "every other input is a parameter"
    actual = replace(Parameters(), **recorded)
    scenario = replace(sim.SCENARIOS["rig"], t_end=t_end, spool_limit=Parameters().xv_max,
                       progress=False, seed=int(inputs["noise_seed"]),
                       interval=cp.RIG_INTERVAL)  # fmt: skip
    plant = sim.designs()[design].plants[0]
    r = compiled_sampled.simulate(plant, design, STEP, scenario, actual=actual)
    m = rig_metrics(r, output_of(design), STEP)
    row = {**asdict(m.step), **{k: v for k, v in asdict(m).items() if k != "step"}}
    return {k: math.nan if v is None else v for k, v in row.items()}


@pytest.fixture(scope="module")
def rig_campaign() -> cp.Campaign:
    return cp.campaign("ours", runs=RUNS, seed=CAMPAIGN_SEED, scenario="rig", t_end=SHORT,
                       workers=1, chunk=RUNS)  # fmt: skip


def test_rig_rows_equal_runs_rebuilt_from_their_recorded_inputs(rig_campaign) -> None:
    assert len(rig_campaign.rows) == RUNS
    assert set(rig_campaign.inputs) == {u.name for u in dist.applicable("rig")}
    for row in rig_campaign.rows:
        assert row["completed"] and not row["error"], row
        inputs = {k: row[k] for k in rig_campaign.inputs}
        here = recomputed("ours", inputs, SHORT)
        assert set(here) == set(cp.METRICS + cp.RIG_METRICS)
        assert same_row({k: row[k] for k in here}, here), row["run"]
    # the recorded inputs are the draws of the campaign's seed, run by run
    for row, d in zip(rig_campaign.rows, dist.draw(CAMPAIGN_SEED, RUNS, "rig"), strict=True):
        assert {k: row[k] for k in d} == d


def _other_value(u: dist.Uncertain, value: float) -> float:
    """Another value of ``u``'s law, far from ``value``: the interval's far quarter point,
    or for a seed, the next one."""
    if u.kind == "seed":
        return float((int(value) + 1) % 2**32)
    lo, hi = u.low, u.high
    return lo + 0.25 * (hi - lo) if value > 0.5 * (lo + hi) else lo + 0.75 * (hi - lo)


def _reads(design: str) -> set[str]:
    """The inputs a run of ``design`` can respond to: the parameters of its plant (on the
    valve, as the rig runs it) and the noise seed."""
    plant = sim.designs()[design].plants[0]
    name = sim.plants()[plant] + "_valve"
    return {*sim.function_info(name).params.elements, "noise_seed"}


@pytest.mark.parametrize("design", ["ours", "ours_reduced"])
def test_each_drawn_input_reaches_its_rig_run(design: str) -> None:
    """One draw, then each input moved alone: the row moves with every input the run's
    plant reads and stays the same, bit for bit, for those it does not."""
    base = dist.draw(CAMPAIGN_SEED, 1, "rig")[0]
    entries = dist.applicable("rig")
    points = [cp.Point(0, design, tuple(base.items()))]
    for i, u in enumerate(entries, start=1):
        moved = {**base, u.name: _other_value(u, base[u.name])}
        points.append(cp.Point(i, design, tuple(moved.items())))
    rows = cp.run_chunk(cp.CampaignSpec("rig", SHORT), points)
    metrics = cp.METRICS + cp.RIG_METRICS
    first = {k: rows[0][k] for k in metrics}
    reads = _reads(design)
    assert all(r["completed"] and not r["error"] for r in rows), [r["error"] for r in rows]
    for u, row in zip(entries, rows[1:], strict=True):
        unchanged = same_row(first, {k: row[k] for k in metrics})
        if u.name in reads:
            assert not unchanged, f"{design}: moving {u.name} alone left the row as it was"
        else:
            assert unchanged, f"{design}: {u.name} is not in its plant yet changed the row"
    if design == "ours":
        assert {u.name for u in entries} <= reads  # the complete plant reads every input


PERCENT = re.compile(r"\+-(\d+(?:\.\d+)?) %")


def test_draws_follow_their_declared_laws() -> None:
    """Every quantity's draws against the table's own declaration: inside ``[low, high]``,
    that interval the one its reason states (Assumption 1's for friction and leakage,
    nominal +-N % for the rest), uniform on it; seeds integers over ``[0, 2**32)``."""
    p = Parameters()
    draws = dist.draw(CAMPAIGN_SEED, DRAWS_FOR_LAWS, "rig")
    assumption_1 = {"C1": p.C1_range, "C2": p.C2_range, "c1": p.c1_range, "c2": p.c2_range}
    for u in dist.applicable("rig"):
        v = np.array([d[u.name] for d in draws])
        assert np.all((u.low <= v) & (v <= u.high)), u.name
        if u.kind == "seed":
            assert np.all(v == np.floor(v)) and (u.low, u.high) == (0.0, 2.0**32)
            assert len(np.unique(v)) == v.size, "4000 seeds of 2**32 collide with p ~ 2e-3"
        elif u.name in assumption_1:
            assert (u.low, u.high) == assumption_1[u.name], u.name
        else:
            m = PERCENT.search(u.why)
            assert m, f"{u.name}: its reason states no +-N % ({u.why!r})"
            rel = float(m.group(1)) / 100.0
            nominal = p.value(u.name)
            assert math.isclose(u.low, nominal * (1 - rel), rel_tol=1e-12), u.name
            assert math.isclose(u.high, nominal * (1 + rel), rel_tol=1e-12), u.name
        width = u.high - u.low
        se = width / math.sqrt(12.0 * v.size)
        assert abs(v.mean() - 0.5 * (u.low + u.high)) <= MEAN_SIGMAS * se, u.name
        ks = scipy.stats.kstest(v, scipy.stats.uniform(loc=u.low, scale=width).cdf)
        assert ks.pvalue > KS_PVALUE, f"{u.name}: KS p = {ks.pvalue:.2g}"
    # quantities are independent of each other: no two columns correlate
    names = [u.name for u in dist.applicable("rig")]
    table = np.array([[d[n] for n in names] for d in draws])
    corr = np.corrcoef(table, rowvar=False)
    off = corr[~np.eye(len(names), dtype=bool)]
    assert np.max(np.abs(off)) < MEAN_SIGMAS / math.sqrt(DRAWS_FOR_LAWS), names

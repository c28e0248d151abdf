"""Figures a reader trusts (issue 28): what each figure draws, read back from the figure.

SimulationResult.plot (positions only on the position panel, a pressure panel, the scenario
and the deviations in a title that fits), the campaign's metrics figure (a target line
exactly where the campaign judges one, tick labels that do not overlap), Fig. 4 (the
reference drawn over the runs).
"""

from __future__ import annotations

import dataclasses
import itertools
from collections.abc import Mapping
from typing import Any

import numpy as np
import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg

from nhm_sym import sim
from nhm_sym.experiments.campaign import target_checks
from nhm_sym.experiments.campaign_table import WORST
from nhm_sym.params import Parameters
from nhm_sym.plots.campaign import PLOT_DISPLAY, judged_limits, metrics_figure
from nhm_sym.plots.paper import REFERENCE_WIDTH, fig_position
from nhm_sym.plots.result import POSITION_ROLES
from nhm_sym.signals import StepSignal

SHORT = 0.05
"""s of each run: enough samples for every panel to have lines."""


def _labels(ax: Any) -> list[str]:
    return [str(line.get_label()) for line in ax.get_lines()]


def _roles(result: sim.SimulationResult) -> dict[str, str]:
    port = sim.function_info(str(result.meta["plant"])).inputs[0]
    return dict(zip(port.elements, port.roles, strict=True))


def _inside_figure(fig: Any, artist: Any) -> bool:
    renderer = fig.canvas.get_renderer()
    box, page = artist.get_window_extent(renderer), fig.bbox
    return bool(box.x0 >= page.x0 and box.x1 <= page.x1 and box.y0 >= page.y0
                and box.y1 <= page.y1)  # fmt: skip


@pytest.fixture(scope="module")
def rig_run() -> sim.SimulationResult:
    """Our rig design on the rig (the valve plant: spool states), friction and leakage off."""
    sc = dataclasses.replace(sim.SCENARIOS["rig"], t_end=SHORT)
    return sim.simulate("reduced_lugre", "ours_rig_reduced", StepSignal(0.01), sc,
                        friction=0.2, leakage=0.1)  # fmt: skip


@pytest.fixture(scope="module")
def ideal_run() -> sim.SimulationResult:
    return sim.simulate("full_lugre", "ours", StepSignal(0.01), sim.Scenario(SHORT, progress=False))


@pytest.mark.parametrize("which", ["rig_run", "ideal_run"])
def test_result_plot_has_positions_pressures_errors_inputs(
    which: str, request: pytest.FixtureRequest
) -> None:
    r: sim.SimulationResult = request.getfixturevalue(which)
    fig = r.plot()
    roles = _roles(r)
    units = dict(zip(r.names["states"], r.units["states"], strict=True))
    positions = [n for n in r.names["states"] if roles[n] in POSITION_ROLES]
    pressures = [n for n in r.names["states"] if units[n] == "Pa"]
    err_units = list(dict.fromkeys(r.units["errors"]))
    assert [ax.get_ylabel() for ax in fig.axes] == [
        "position [mm]", "pressure [bar]",
        *(f"errors [{ {'m': 'mm', 'Pa': 'bar'}.get(u, u)}]" for u in err_units),
        "inputs [mm]",
    ]  # fmt: skip
    pos_ax, p_ax = fig.axes[0], fig.axes[1]
    # the position panel: the position states and the reference, nothing else of unit m
    assert _labels(pos_ax) == [*positions, "reference r"]
    other_m = [n for n in r.names["states"] if units[n] == "m" and n not in positions]
    assert other_m, "the run has m-valued states that are no position (bristles, spools)"
    assert not set(other_m) & set(_labels(pos_ax))
    for line, n in zip(pos_ax.get_lines(), positions, strict=False):
        np.testing.assert_array_equal(line.get_ydata(), r[n] * 1e3)
    assert _labels(p_ax) == pressures
    for line, n in zip(p_ax.get_lines(), pressures, strict=True):
        np.testing.assert_array_equal(line.get_ydata(), r[n] * 1e-5)
    spools = [n for n in r.names["states"] if roles[n] == "spool"]
    assert _labels(fig.axes[-1]) == [f"{n} [mm]" for n in r.names["inputs"]] + [
        f"{n} [mm] (spool)" for n in spools
    ]
    fig.canvas.draw()
    assert _inside_figure(fig, fig._suptitle)


def test_result_plot_title_names_design_plant_scenario_and_deviations(
    rig_run: sim.SimulationResult, ideal_run: sim.SimulationResult
) -> None:
    rig = " ".join(rig_run.plot()._suptitle.get_text().split())
    assert rig.startswith("ours_rig_reduced on nhm_reduced_plant_lugre_valve, scenario rig")
    assert "seed 0" in rig and "friction +20 %" in rig and "leakage +10 %" in rig
    ideal = " ".join(ideal_run.plot()._suptitle.get_text().split())
    assert ideal == "ours on nhm_plant_lugre, scenario ideal"


def test_a_scenario_that_is_no_preset_is_called_custom() -> None:
    sc = dataclasses.replace(sim.SCENARIOS["rig"], t_end=SHORT, delay=0)
    r = sim.simulate("reduced_lugre", "ours_rig_reduced", StepSignal(0.01), sc)
    assert "scenario custom (1000 Hz)" in r.plot()._suptitle.get_text()


# ---- the campaign's metrics figure ---------------------------------------------------------


PS = Parameters().ps


def _passing_row(scenario: str) -> dict[str, Any]:
    """A run that meets every target of ``scenario`` with room on each side."""
    row: dict[str, Any] = {"completed": True, "error": "", "final_error": 1e-7,
                           "settling": 0.1, "overshoot": 0.001, "peak_error": 1e-5,
                           "peak_pressure": PS / 2, "min_pressure": PS / 4, "max_spool": 1e-4,
                           "jitter_std": 1e-8, "jitter_step": 1e-8, "ripple": 1e3,
                           "meets_targets": True}  # fmt: skip
    assert all(target_checks(row, PS, scenario).values())
    return row


def _beyond(metric: str, limit: float) -> float:
    """A value of ``metric`` just on the failing side of ``limit``."""
    return limit * (0.999 if WORST[metric] == "min" else 1.001)


@pytest.mark.parametrize("scenario", ["ideal", "rig"])
def test_the_drawn_targets_are_exactly_the_judged_ones(scenario: str) -> None:
    limits = judged_limits(scenario, PS)
    for metric in WORST:
        row = _passing_row(scenario)
        if metric in limits:  # just beyond the line: that run misses a target
            row[metric] = _beyond(metric, limits[metric])
            assert not all(target_checks(row, PS, scenario).values()), metric
        else:  # no line: no value of it misses a target
            for value in (0.0, 1e9):
                row[metric] = value
                assert all(target_checks(row, PS, scenario).values()), metric


@pytest.mark.parametrize("scenario", ["ideal", "rig"])
def test_metrics_figure_marks_only_judged_targets_and_ticks_do_not_overlap(
    scenario: str,
) -> None:
    rng = np.random.default_rng(28)
    rows: list[Mapping[str, Any]] = []
    for _ in range(60):
        row = _passing_row(scenario)
        for m in WORST:
            row[m] *= float(rng.uniform(0.5, 1.5))
        rows.append(row)
    fig = metrics_figure(rows, ("friction",), scenario)
    limits = judged_limits(scenario, PS)
    renderer = FigureCanvasAgg(fig).get_renderer()
    fig.draw(renderer)
    for ax, m in zip(fig.axes, WORST, strict=False):
        scale = PLOT_DISPLAY[m][0]
        lines = ax.get_lines()
        if m in limits:
            assert len(lines) == 1 and _labels(ax) == ["target"]
            assert lines[0].get_xdata()[0] == pytest.approx(limits[m] * scale)
        else:
            assert lines == [] and ax.get_xlabel().endswith("not judged")
        boxes = [t.get_window_extent(renderer) for t in ax.get_xticklabels()
                 if t.get_visible() and t.get_text()]  # fmt: skip
        assert len(boxes) >= 2
        for a, b in itertools.pairwise(sorted(boxes, key=lambda bb: bb.x0)):
            assert a.x1 <= b.x0, f"{m}: tick labels overlap"
    title = fig._suptitle.get_text()
    assert title.startswith(f"{scenario} campaign: 60 runs; 60 (100.0%) meet every target")


def test_a_drawn_supply_pressure_leaves_the_peak_pressure_line_out() -> None:
    assert "peak_pressure" not in judged_limits("rig", None)
    assert judged_limits("rig", PS)["peak_pressure"] < PS


# ---- Fig. 4 -----------------------------------------------------------------------------


def test_fig4_draws_the_reference_over_the_runs() -> None:
    results = sim.run_paper_cases(sim.Scenario(0.3, progress=False))
    fig = fig_position(results)
    (ax,) = fig.axes
    ref = next(line for line in ax.get_lines() if line.get_label() == "reference")
    longest = max(results, key=lambda r: r.t[-1])
    np.testing.assert_array_equal(ref.get_ydata(), longest["r_d0"] * 1e3)
    labels = tuple(str(r.meta["label"]) for r in results)
    runs = [line for line in ax.get_lines() if str(line.get_label()).startswith(labels)]
    assert len(runs) == len(results)
    assert all(ref.get_zorder() > line.get_zorder() for line in runs)
    assert ref.get_linewidth() >= REFERENCE_WIDTH and ref.get_color() == "k"
    assert ref.get_linestyle() == "--"

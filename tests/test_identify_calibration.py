"""identify's standard errors against the scatter of its estimates over noise seeds.

tests/test_identify.py checks one log per rig: every identified estimate within
``CHECK_Z`` standard errors of the truth. That catches an error too small, not one too
large: an estimator whose standard errors were inflated tenfold would pass it and write
ranges ten times too wide into the rig file. Here the same truth (the paper rig, one
cylinder, off nominal as there) is logged with several noise seeds and identified each
time; the standardised errors ``(estimate - truth) / std_error`` of a correct estimator
have a root mean square of 1.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from test_identify import LOG_S, REFERENCE, truth_rigs

from nhm_sym.identify.run import identify_log
from nhm_sym.identify.synthetic import rig_log

SEEDS = tuple(range(12))
"""Noise seeds of the logs: 12 logs of ~6 identified unknowns each."""

RMS_Z_BOUNDS = (0.6, 1.6)
"""The root mean square of the standardised errors over every seed and identified unknown.
With about 70 of them a correct estimator's RMS lies within 0.75-1.25 at 99 % if they were
independent; an unknown's errors correlate with the others' of the same log, so fewer
count, and the bounds are wider. They still catch standard errors off by a factor of 1.7
either way (the written 95 % ranges that much too wide or too narrow)."""


@pytest.fixture(scope="module")
def standardised_errors(tmp_path_factory: pytest.TempPathFactory) -> dict[str, list[float]]:
    rig, truth = truth_rigs("paper_rig.toml")
    out: dict[str, list[float]] = {}
    for seed in SEEDS:
        log: Path = tmp_path_factory.mktemp(f"seed{seed}") / "log.csv"
        rig_log(truth, REFERENCE, LOG_S, seed=seed, path=log, interval="cvodes")
        for row in identify_log(log, rig).estimate.table():
            if row["identified"]:
                key = str(row["key"])
                z = (float(row["estimate"]) - truth.value(key)) / float(row["std_error"])
                out.setdefault(key, []).append(z)
    return out


def test_standard_errors_are_the_estimates_scatter(
    standardised_errors: dict[str, list[float]],
) -> None:
    z = np.concatenate([np.asarray(v) for v in standardised_errors.values()])
    assert z.size >= 5 * len(SEEDS)  # what test_identify requires identified, at every seed
    rms = float(np.sqrt(np.mean(z**2)))
    lo, hi = RMS_Z_BOUNDS
    assert lo <= rms <= hi, (
        rms,
        {k: np.round(v, 2).tolist() for k, v in standardised_errors.items()},
    )

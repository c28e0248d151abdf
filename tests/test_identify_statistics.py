"""identify's statistics on an information matrix built by hand: what it reports follows.

tests/test_identify.py reads the statistics off real logs, where the pairs the log cannot
tell apart happen to correlate positively; here the covariance is chosen, so each rule of
:func:`nhm_sym.identify.statistics.summarise` meets the case it is there for.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from nhm_sym.identify.model import RigModel, rig_model
from nhm_sym.identify.statistics import CORRELATION_LIMIT, IDENTIFIED_FRACTION, summarise
from nhm_sym.rig import load_rig

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
UNKNOWN = ("beta_Pa", "C1_N", "D1_N_s_per_m")
"""Three unknowns of the paper rig's one-cylinder model."""
SAMPLES = 200


@pytest.fixture(scope="module")
def model() -> RigModel:
    rig = load_rig(EXAMPLES / "paper_rig.toml")
    return rig_model(replace(rig, plant="reduced_lugre"), UNKNOWN)


def _summary(model: RigModel, cov_q: np.ndarray) -> dict[str, tuple[bool, str, float]]:
    """``summarise`` of an information matrix whose unknowns (scaled) have covariance
    ``cov_q`` and whose initial state is known to 1e-6 and uncoupled."""
    nx = len(model.states)
    info = np.zeros((nx + len(UNKNOWN),) * 2)
    info[:nx, :nx] = np.eye(nx) * 1e12
    info[nx:, nx:] = np.linalg.inv(cov_q)
    rng = np.random.default_rng(0)
    Y = rng.normal(size=(SAMPLES, len(model.measured)))
    est = summarise(model, info, 1.0, np.zeros(len(UNKNOWN)), np.arange(SAMPLES) * 1e-3, Y,
                    Y, 0.01 * Y, 1, 0.0)  # fmt: skip
    return {k: (ok, est.why.get(k, ""), float(s))
            for k, ok, s in zip(UNKNOWN, est.identified, est.std_error, strict=True)}  # fmt: skip


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_a_pair_correlated_past_the_limit_is_reported_either_sign(
    model: RigModel, sign: float
) -> None:
    r = sign * (1 + CORRELATION_LIMIT) / 2  # past the limit, inside (-1, 1)
    s = 0.01  # scaled standard errors far below the prior's (1): only the correlation speaks
    cov = np.diag([s**2] * 3)
    cov[1, 2] = cov[2, 1] = r * s**2
    rows = _summary(model, cov)
    assert rows["beta_Pa"][0], rows["beta_Pa"]
    for key, other in (("C1_N", "D1_N_s_per_m"), ("D1_N_s_per_m", "C1_N")):
        ok, why, _ = rows[key]
        assert not ok
        assert f"correlates above {CORRELATION_LIMIT:g} with {other}" in why


def test_a_standard_error_near_the_prior_is_reported(model: RigModel) -> None:
    cov = np.diag([0.01**2, 0.9**2, 0.01**2])  # C1's error is 0.9 of its prior uncertainty
    rows = _summary(model, cov)
    assert [rows[k][0] for k in UNKNOWN] == [True, False, True]
    assert f"more than {IDENTIFIED_FRACTION:g} of its prior uncertainty" in rows["C1_N"][1]
    # the standard error is the covariance's, in SI: the scaled one times the prior's scale
    np.testing.assert_allclose(rows["C1_N"][2], 0.9 * model.theta_scale[1], rtol=1e-9)

"""The spools' hard stop as the sampled loop projects it (nhm_sym.sim.spool_stop), numpy
and CasADi, on hand-made cases."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest

from nhm_sym.sim.spool_stop import (
    STOP_REACHED_REL,
    project_spools,
    project_spools_sx,
    reached,
    spool_indices,
)

LIMIT = 1e-3
NAMES = ("y1", "xv1", "dxv1", "xv2", "dxv2")
ROLES = ("piston", "spool", "spool_rate", "spool", "spool_rate")

CASES = [
    # (xv1, dxv1) before -> after
    ((0.5e-3, 0.2), (0.5e-3, 0.2)),  # inside: untouched
    ((1.2e-3, 0.3), (LIMIT, 0.0)),  # past the stop, moving out: onto it, stopped
    ((1.2e-3, -0.3), (LIMIT, -0.3)),  # past it, moving back in: onto it, rate kept
    ((-1.5e-3, -0.1), (-LIMIT, 0.0)),  # the other stop
    ((LIMIT * (1 - STOP_REACHED_REL / 2), 0.1), (LIMIT, 0.0)),  # within the reach: on it
    ((LIMIT * (1 - 2 * STOP_REACHED_REL), 0.1), (LIMIT * (1 - 2 * STOP_REACHED_REL), 0.1)),
]


def test_spool_indices() -> None:
    assert spool_indices(NAMES, ROLES) == [(1, 2), (3, 4)]
    assert spool_indices(("y1", "v1"), ("piston", "velocity")) == []


@pytest.mark.parametrize(("before", "after"), CASES)
def test_projection(before: tuple[float, float], after: tuple[float, float]) -> None:
    x = np.array([0.01, *before, 0.0, 0.0])
    out = project_spools(x, spool_indices(NAMES, ROLES), LIMIT)
    assert tuple(out[1:3]) == after
    assert out[0] == x[0] and tuple(out[3:]) == (0.0, 0.0)
    assert reached(out, spool_indices(NAMES, ROLES), LIMIT) == (abs(after[0]) == LIMIT)


def test_casadi_is_numpy() -> None:
    z, lim = ca.SX.sym("z", len(NAMES)), ca.SX.sym("lim")
    F = ca.Function("proj", [z, lim], [project_spools_sx(z, spool_indices(NAMES, ROLES), lim)])
    for before, _ in CASES:
        for second in ((0.0, 0.0), (-2e-3, 0.5), (0.7e-3, -0.5)):
            x = np.array([0.01, *before, *second])
            want = project_spools(x, spool_indices(NAMES, ROLES), LIMIT)
            assert np.array_equal(np.asarray(F(x, LIMIT)).ravel(), want)

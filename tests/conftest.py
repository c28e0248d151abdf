"""Shared fixtures: default parameters, their symbol-to-value map, and cached designs.

Designs take seconds to derive, so each is derived once per test session. Random
points are drawn by each test from its own seeded generator (``numpy.random.default_rng``
with a literal seed), so a failure reproduces.
"""

from __future__ import annotations

import pytest
import sympy as sp

from nhm_sym import catalog
from nhm_sym.backstep import Design
from nhm_sym.designs import paper
from nhm_sym.params import Parameters
from nhm_sym.symbols import NOMINAL, PARAM


def numeric_values(params: Parameters) -> dict[sp.Symbol, float]:
    """Every constant symbol a plant or a paper design reads, bound to its default value.

    Plant parameters and the nominal values of Assumption 1 come from ``params``,
    gains and smoothing widths from :data:`nhm_sym.designs.paper.GAINS`.
    """
    out = {s: params.value(n) for n, s in PARAM.items()}
    out |= {s: params.value(n) for n, s in NOMINAL.items()}
    out |= {paper.G[n]: g.value for n, g in paper.GAINS.items()}
    return out


@pytest.fixture(scope="session")
def params() -> Parameters:
    """Table II and the documented defaults."""
    return Parameters()


@pytest.fixture(scope="session")
def values(params: Parameters) -> dict[sp.Symbol, float]:
    """``{symbol: value}`` of every constant at the defaults (see :func:`numeric_values`)."""
    return numeric_values(params)


@pytest.fixture(scope="session")
def paper_smooth() -> Design:
    """The paper's full design, smooth form and smooth adaptation (what code is generated from)."""
    return catalog.design("paper")


@pytest.fixture(scope="session")
def paper_reduced_smooth() -> Design:
    """The paper's reduced-order design (Fig. 3), smooth form and smooth adaptation."""
    return catalog.design("paper_reduced")


@pytest.fixture(scope="session")
def paper_law() -> Design:
    """The full design with the paper's adaptation law ``Dhat' = |e|/q`` (robust terms smooth)."""
    return paper.paper_design(form="smooth", adaptation="paper")


@pytest.fixture(scope="session")
def paper_reduced_law() -> Design:
    """The reduced design with the paper's adaptation law ``Dhat' = |e|/q``."""
    return paper.paper_reduced_design(form="smooth", adaptation="paper")

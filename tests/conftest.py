"""Shared fixtures: default parameters, their symbol-to-value map, and cached designs.

Designs take seconds to derive, so each is derived once per test session. Random
points are drawn by each test from its own seeded generator (``numpy.random.default_rng``
with a literal seed), so a failure reproduces.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
from typing import IO

import pytest
import sympy as sp

from nhm_sym import catalog
from nhm_sym.backstep import Design
from nhm_sym.designs import paper
from nhm_sym.params import Parameters
from nhm_sym.symbols import NOMINAL, PARAM

HASH_SEED_TEST = "test_generation_ignores_hash_seed"
"""Needs all of ``generated/`` rendered in a process of another hash seed (tests/
test_generated.py): among the slowest things the suite does."""

HASH_SEED_RENDER = (
    "from nhm_sym.emit.generate import render_all; import hashlib\n"
    "h = hashlib.sha256()\n"
    "for rel, c in sorted(render_all().items()):\n"
    "    h.update(rel.encode() + b'\\0' + c + b'\\0')\n"
    "print(h.hexdigest())\n"
)
"""The digest of every generated file, rendered under ``PYTHONHASHSEED=12345``."""

_HASH_SEED_RUN = pytest.StashKey[tuple[subprocess.Popen[bytes], IO[bytes], IO[bytes]]]()


def _start_hash_seed_render(config: pytest.Config) -> None:
    """The render in its own process; its output goes to files, not pipes, so that it
    never waits for a reader."""
    out, err = tempfile.TemporaryFile(), tempfile.TemporaryFile()
    env = {**os.environ, "PYTHONHASHSEED": "12345"}
    proc = subprocess.Popen([sys.executable, "-c", HASH_SEED_RENDER], env=env,
                            stdout=out, stderr=err)  # fmt: skip
    config.stash[_HASH_SEED_RUN] = (proc, out, err)


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Start the hash-seed render as soon as its test is selected: it then runs on the
    second core beside the rest of the suite instead of after it. Not in a pytest-xdist
    worker: every worker collects every test, and the suite's workers hold the cores."""
    if hasattr(config, "workerinput"):
        return
    if any(item.name == HASH_SEED_TEST for item in items):
        _start_hash_seed_render(config)


@pytest.fixture
def hash_seed_digest(pytestconfig: pytest.Config) -> str:
    """What the hash-seed render printed (started here if collection did not; waited for)."""
    if _HASH_SEED_RUN not in pytestconfig.stash:
        _start_hash_seed_render(pytestconfig)
    proc, out, err = pytestconfig.stash[_HASH_SEED_RUN]
    proc.wait()
    out.seek(0)
    err.seek(0)
    assert proc.returncode == 0, err.read().decode(errors="replace")
    return out.read().decode().strip()


def pytest_unconfigure(config: pytest.Config) -> None:
    """A render nobody waited for (the run was interrupted) does not outlive the run."""
    run = config.stash.get(_HASH_SEED_RUN, None)
    if run is not None:
        proc, out, err = run
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        out.close()
        err.close()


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

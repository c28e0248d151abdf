"""The status precedence of freshly rendered C, for every combination of violations.

The documented order (docs/generated-code.md, ``nhm_common.h``) is: non-finite input (1), then a
non-physical parameter (4), then the physical domain (2), then a non-finite output (3);
the first violated check sets the status and no output is written. Here C is rendered from
the catalogue now (not read from ``generated/``), compiled strict, and called with each of
the 16 subsets of four independent violations planted at an in-domain point:

- a NaN in an input element that is neither a bounded state nor a parameter,
- a negative mass,
- piston 1 at twice its half stroke,
- a piston velocity of 1e300 m/s (finite, in the domain, and the outputs overflow).
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from nhm_sym import catalog
from nhm_sym.emit.c import STATUS_CODES

# moving helpers, imported in one place
from nhm_sym.testing.cbuild import CLibrary, build_library  # isort: skip
from nhm_sym.testing import sampling  # isort: skip

FUNCTIONS = (
    "nhm_reduced_plant", "nhm_reduced_plant_lugre", "nhm_plant", "nhm_paper_reduced_ctrl",
    "nhm_reduced_ctrl", "nhm_reduced_virtual",
)  # fmt: skip
"""A plant of each friction model, both paper and our laws, and a virtual-control function:
every template path, at the smallest size that has it."""
ORDER = ("nonfinite_input", "param", "domain", "nonfinite_output")
"""The documented precedence, first checked first."""
EXPECTED = {
    "nonfinite_input": 1, "param": 4, "domain": 2, "nonfinite_output": 3,
}  # fmt: skip
"""The documented status value of each violation (docs/generated-code.md, nhm_common.h)."""
SENTINEL = -777.25
"""Prefilled into outputs to see that nothing was written on error (exact in double)."""
OVERFLOW_SPEED = 1e300
"""m/s: finite, unbounded by the domain, and the damper force d1 v1 overflows double."""
SEED = 150


@pytest.fixture(scope="module")
def lib(tmp_path_factory: pytest.TempPathFactory) -> CLibrary:
    specs = [catalog.function_spec(n) for n in FUNCTIONS]
    return build_library(specs, tmp_path_factory.mktemp("status"))


def _plant(name: str, point: list[np.ndarray], violations: tuple[str, ...]) -> list[np.ndarray]:
    spec = catalog.function_spec(name)
    out = [v.copy() for v in point]
    x = spec.inputs[0].elements
    if "nonfinite_input" in violations:
        out[1][0] = np.nan  # u1 or r_d0: no bound, no parameter rule
    if "param" in violations:
        out[-1][spec.params.elements.index("m1")] = -6.0
    if "domain" in violations:
        out[0][x.index("y1")] = 2.0 * out[-1][spec.params.elements.index("y01")]
    if "nonfinite_output" in violations:
        out[0][x.index("v1")] = OVERFLOW_SPEED
    return out


@pytest.mark.parametrize("name", FUNCTIONS)
def test_documented_codes(name: str) -> None:
    assert {k: STATUS_CODES[f"NHM_ERR_{k.upper()}"] for k in EXPECTED} == EXPECTED
    assert STATUS_CODES["NHM_OK"] == 0


@pytest.mark.parametrize("name", FUNCTIONS)
def test_every_combination_of_violations(lib: CLibrary, name: str) -> None:
    spec = catalog.function_spec(name)
    rng = np.random.default_rng([SEED, catalog.FUNCTION_NAMES.index(name)])
    point = sampling.random_inputs(spec, rng)
    status, outs = lib[name](*point, fill=SENTINEL)
    assert status == 0 and all(np.all(o != SENTINEL) for o in outs), f"{name}: clean point"
    seen = {}
    for n in range(1, len(ORDER) + 1):
        for combo in itertools.combinations(ORDER, n):
            status, outs = lib[name](*_plant(name, point, combo), fill=SENTINEL)
            want = EXPECTED[next(v for v in ORDER if v in combo)]
            seen[combo] = status
            assert all(np.all(o == SENTINEL) for o in outs), f"{name} {combo}: outputs written"
            assert status == want, f"{name} with {combo}: status {status}, expected {want}"
    assert len(seen) == 2 ** len(ORDER) - 1

"""The paper's section IV cases: ``paper_reduced`` on the reduced LuGre plant, three ways."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from ..signals import ReferenceSignal
from ..sim import PAPER_STEP, SCENARIOS, Scenario, SimulationResult, simulate

__all__ = ["PAPER_CASES", "Case", "run_paper_cases"]


@dataclass(frozen=True)
class Case:
    """A named case: the plant's leakage off nominal by ``leakage``, adaptation on/off."""

    label: str
    leakage: float
    adaptive: bool
    friction: float = 0.0


PAPER_CASES: tuple[Case, ...] = (
    Case("leakage known", 0.0, True),
    Case("+10 % leakage, adaptive", 0.10, True),
    Case("+1 % leakage, non-adaptive", 0.01, False),
)
"""The three cases of the paper's Fig. 4 (section IV)."""


def run_paper_cases(
    scenario: Scenario = SCENARIOS["ideal"], reference: ReferenceSignal = PAPER_STEP, **kw: Any
) -> tuple[SimulationResult, ...]:
    """The paper's section IV: ``paper_reduced`` on the reduced LuGre plant, the three cases.

    ``kw``: further keyword options of :func:`nhm_sym.sim.simulate`.
    """
    return tuple(
        simulate("reduced_lugre", "paper_reduced", reference, scenario, leakage=c.leakage,
                 friction=c.friction, adaptive=c.adaptive, label=c.label, **kw)
        for c in PAPER_CASES
    )  # fmt: skip

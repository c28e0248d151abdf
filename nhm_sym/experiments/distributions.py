"""What a campaign samples: every uncertain quantity and its distribution, as data.

:data:`DISTRIBUTIONS` is the table; a campaign draws every entry that applies to its
scenario, in table order, from one generator per run (seeded from
:class:`numpy.random.SeedSequence` children, so a run's inputs depend on the campaign's
seed and the run's index only). Adding a quantity is one entry. Entries whose
``scenarios`` do not include ``"ideal"`` (the valve's bandwidth, the sensors' noise seed)
are drawn only by a scenario that models them (the sampled rig, once it is wired in).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from ..errors import ParameterError
from ..params import Parameters
from ..rig import Rig
from ..rig import quantities as rig_quantities

__all__ = [
    "DISTRIBUTIONS",
    "KINDS",
    "Uncertain",
    "applicable",
    "draw",
    "plant_parameters",
    "rig_distributions",
]

KINDS: tuple[str, ...] = ("uniform", "seed")
"""``uniform``: ``[low, high]`` in the parameter's unit; ``seed``: an integer seed for a
random process of the run (sensor noise), drawn uniformly from ``[0, 2**32)``."""


@dataclass(frozen=True)
class Uncertain:
    """One uncertain quantity: the ``Parameters`` field it sets, its law, why.

    ``low``/``high``: the bounds of a ``uniform`` law, in the field's SI unit;
    ``scenarios``: the scenarios that model it.
    """

    name: str
    kind: str
    low: float
    high: float
    why: str
    scenarios: tuple[str, ...] = ("ideal", "rig")

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ParameterError(f"{self.name}: unknown kind {self.kind!r}; known: {KINDS}")
        if not (math.isfinite(self.low) and math.isfinite(self.high) and self.low <= self.high):
            raise ParameterError(f"{self.name}: bounds ({self.low!r}, {self.high!r}) invalid")

    def sample(self, rng: np.random.Generator) -> float:
        """One draw of this quantity."""
        if self.kind == "seed":
            return float(rng.integers(0, 2**32))
        return float(rng.uniform(self.low, self.high))


_P = Parameters()


def _around(name: str, rel: float) -> tuple[float, float]:
    v = _P.value(name)
    return (v * (1 - rel), v * (1 + rel))


DISTRIBUTIONS: tuple[Uncertain, ...] = (
    Uncertain("C1", "uniform", *_P.C1_range, "Coulomb friction 1 over Assumption 1's interval"),
    Uncertain("C2", "uniform", *_P.C2_range, "Coulomb friction 2 over Assumption 1's interval"),
    Uncertain("c1", "uniform", *_P.c1_range, "leakage 1 over Assumption 1's interval"),
    Uncertain("c2", "uniform", *_P.c2_range, "leakage 2 over Assumption 1's interval"),
    Uncertain("beta", "uniform", *_around("beta", 0.2),
              "bulk modulus +-20 %: entrained air and temperature move the oil's stiffness"),
    Uncertain("ps", "uniform", *_around("ps", 0.05),
              "supply pressure +-5 %: a pressure-compensated pump's regulation band"),
    Uncertain("m", "uniform", *_around("m", 0.1), "driven mass +-10 %: payload"),
    Uncertain("m1", "uniform", *_around("m1", 0.05), "piston and rod 1 +-5 %"),
    Uncertain("m2", "uniform", *_around("m2", 0.05), "piston and rod 2 +-5 %"),
    Uncertain("f_v", "uniform", *_around("f_v", 0.25),
              "valve bandwidth +-25 %: unit-to-unit spread of a servo valve", ("rig",)),
    Uncertain("noise_seed", "seed", 0.0, 2.0**32, "the sensors' noise sequence", ("rig",)),
)  # fmt: skip
"""Every uncertain quantity of a campaign. The controller keeps the nominal values (Table
II, the intervals' midpoints); the plant gets the draw."""


def applicable(scenario: str, table: Sequence[Uncertain] = DISTRIBUTIONS) -> tuple[Uncertain, ...]:
    """The entries of ``table`` a campaign under ``scenario`` draws."""
    return tuple(u for u in table if scenario in u.scenarios)


def draw(
    seed: int, n: int, scenario: str = "ideal", table: Sequence[Uncertain] = DISTRIBUTIONS
) -> list[dict[str, float]]:
    """``n`` runs' inputs: run ``i`` from ``SeedSequence(seed).spawn(n)[i]``."""
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise ParameterError(f"campaign: seed = {seed!r} must be an integer >= 0")
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise ParameterError(f"campaign: runs = {n!r} must be an integer >= 1")
    entries = applicable(scenario, table)
    out = []
    for child in np.random.SeedSequence(seed).spawn(n):
        rng = np.random.default_rng(child)
        out.append({u.name: u.sample(rng) for u in entries})
    return out


def plant_parameters(inputs: Mapping[str, float], nominal: Parameters | None = None) -> Parameters:
    """The plant's parameters of one run: ``nominal`` (default Table II) with the drawn
    physical values."""
    nominal = nominal or _P  # frozen, so shared: a run builds one Parameters, not two
    fields = Parameters.units()
    physical: dict[str, Any] = {k: float(v) for k, v in inputs.items() if k in fields}
    return replace(nominal, **physical)


def rig_distributions(rig: Rig) -> tuple[Uncertain, ...]:
    """What a campaign on ``rig`` draws: every physical parameter its ``[uncertainty]``
    gives, uniform over its interval (a range as given, a standard deviation as the value
    -+ :data:`~nhm_sym.rig.INTERVAL_STDS` of them, cut at 0), and the sensors' noise seed.
    The sensors' offsets are not drawn: the loop's sensors have none."""
    out = []
    for key, unc in rig.uncertainty.items():
        q = rig_quantities()[key]
        if q.parameter is None:
            continue
        lo, hi = unc.interval(rig.params.value(q.parameter))
        out.append(Uncertain(q.parameter, "uniform", max(lo, 0.0), hi,
                             f"{key} over the interval of {rig.source or rig.name}'s "
                             "[uncertainty]", ("rig",)))  # fmt: skip
    out.append(next(u for u in DISTRIBUTIONS if u.name == "noise_seed"))
    return tuple(out)

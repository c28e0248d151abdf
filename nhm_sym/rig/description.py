"""A rig as data: the quantities a rig file can set, what is known of them, and the :class:`Rig`.

A quantity (:class:`Quantity`, all of them by key from :func:`quantities`) is a physical
parameter or a pressure sensor's offset; its uncertainty (:class:`Uncertainty`) a standard
deviation or an interval. A :class:`Rig` holds a rig's parameters, sampling, sensors,
valve, uncertainty and unknowns, and makes the sampled loop it runs (:meth:`Rig.scenario`,
:meth:`Rig.over`). What it does not set is nominal: the parameters of
:class:`nhm_sym.params.Parameters`, and the ``rig`` preset's sampling, sensors and valve
(:data:`nhm_sym.sim.scenario.SCENARIOS`). Reading one from a file is
:mod:`nhm_sym.rig.load`, writing one :mod:`nhm_sym.rig.write`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from typing import Any

from ..errors import ParameterError
from ..params import SCALAR_NAMES, Parameters
from ..sim.scenario import SCENARIOS, Scenario
from .schema import OFFSET_CHANNELS, TABLES, offset_key, param_key

__all__ = ["INTERVAL_STDS", "Quantity", "Rig", "Uncertainty", "quantities", "with_intervals"]

INTERVAL_STDS = 2.0
"""Standard deviations on each side of a value that make its interval where a law needs one
(the friction and leakage intervals of Assumption 1): 2 covers 95 % of a normal draw."""

_RIG = SCENARIOS["rig"]


@dataclass(frozen=True)
class Uncertainty:
    """What is known of a quantity: a standard deviation, or an interval (its unit's SI)."""

    std: float | None = None
    range: tuple[float, float] | None = None

    def interval(self, value: float) -> tuple[float, float]:
        """The interval: the range, or ``value -+`` :data:`INTERVAL_STDS` standard deviations."""
        if self.range is not None:
            return self.range
        assert self.std is not None
        return (value - INTERVAL_STDS * self.std, value + INTERVAL_STDS * self.std)

    def sigma(self) -> float:
        """A standard deviation: the given one, or a uniform range's ``width / sqrt(12)``."""
        if self.std is not None:
            return self.std
        assert self.range is not None
        return (self.range[1] - self.range[0]) / math.sqrt(12.0)


@dataclass(frozen=True)
class Quantity:
    """A number a rig file can set, be uncertain of and mark unknown.

    ``key``: its key in the file; ``table``: where it is set; ``parameter``: the
    :class:`~nhm_sym.params.Parameters` field, or None for a sensor offset (``channel``).
    """

    key: str
    table: str
    unit: str
    parameter: str | None = None
    channel: str | None = None


def quantities() -> dict[str, Quantity]:
    """Every quantity by its key: the physical parameters and the pressure offsets."""
    out: dict[str, Quantity] = {}
    for table in ("parameters", "strokes", "valve"):
        for k in TABLES[table].values():
            out[k.name] = Quantity(k.name, table, k.unit, parameter=k.parameter)
    for c in OFFSET_CHANNELS:
        out[offset_key(c)] = Quantity(offset_key(c), "sensors", "Pa", channel=c)
    return out


@dataclass(frozen=True)
class Rig:
    """A rig: its plant's parameters, sampling, sensors, valve, uncertainty and unknowns.

    ``params`` holds every physical parameter (the file's, the rest nominal; the friction
    and leakage intervals from ``[uncertainty]`` where it gives them); ``offsets`` the
    pressure sensors' offsets (Pa, reading minus true); ``uncertainty`` and ``unknown`` by
    quantity key. ``source``: the file read (None if made in Python), ``digest``: SHA-256
    of its bytes; ``given``: the keys the file set.
    """

    name: str = "rig"
    plant: str = "full_lugre"
    params: Parameters = field(default_factory=Parameters)
    rate_Hz: float = float(_RIG.control_rate or 1000.0)
    delay_samples: int = _RIG.delay_samples
    position_noise_m: float = _RIG.position_noise
    position_resolution_m: float = _RIG.position_resolution
    pressure_noise_Pa: float = _RIG.pressure_noise
    pressure_resolution_Pa: float = _RIG.pressure_resolution
    velocity_sensors: bool = _RIG.velocity_sensors
    offsets: Mapping[str, float] = field(
        default_factory=lambda: dict.fromkeys(OFFSET_CHANNELS, 0.0)
    )
    uncertainty: Mapping[str, Uncertainty] = field(default_factory=dict)
    unknown: tuple[str, ...] = ()
    source: str | None = None
    digest: str = ""
    given: tuple[str, ...] = ()

    def value(self, key: str) -> float:
        """The rig's value of a quantity by key (``beta_Pa``, ``p1_offset_Pa``)."""
        q = _quantity(key)
        if q.channel is not None:
            return float(self.offsets[q.channel])
        assert q.parameter is not None
        return self.params.value(q.parameter)

    def with_values(self, values: Mapping[str, float],
                    uncertainty: Mapping[str, Uncertainty] | None = None) -> Rig:  # fmt: skip
        """A copy with quantities set by key (and their uncertainty replaced), checked again."""
        changes: dict[str, Any] = {}
        offsets = dict(self.offsets)
        for key, v in values.items():
            q = _quantity(key)
            if q.channel is not None:
                offsets[q.channel] = float(v)
            else:
                assert q.parameter is not None
                changes[q.parameter] = float(v)
        unc = {**self.uncertainty, **(uncertainty or {})}
        params = with_intervals(self.params.replace(**changes), unc, self.params)
        given = tuple(dict.fromkeys([*self.given, *values]))
        return replace(self, params=params, offsets=offsets, uncertainty=unc, given=given)

    def scenario(self, t_end: float, seed: int = 0, interval: str = "cvodes") -> Scenario:
        """The sampled loop of this rig: its rate, delay, sensors and valve, for ``t_end`` s."""
        return self.over(replace(_RIG, t_end=t_end, seed=seed, interval_integrator=interval))

    def over(self, scenario: Scenario) -> Scenario:
        """``scenario`` on this rig: the rig's rate, delay, sensors, valve and spool stroke
        laid over it; the duration, output grid, noise seed, velocity estimator and how the
        loop is integrated stay ``scenario``'s. A continuous scenario becomes the rig's
        sampled loop: a rig file always names its controller's rate."""
        return replace(
            scenario, control_rate=self.rate_Hz, delay_samples=self.delay_samples,
            position_noise=self.position_noise_m,
            position_resolution=self.position_resolution_m,
            pressure_noise=self.pressure_noise_Pa,
            pressure_resolution=self.pressure_resolution_Pa,
            velocity_sensors=self.velocity_sensors, valve=True,
            valve_bandwidth=self.params.f_v, valve_damping=self.params.zeta_v,
            spool_limit=self.params.xv_max,
        )  # fmt: skip

    def with_params(self, values: Mapping[str, float]) -> Rig:
        """A copy with physical parameters set by their :class:`Parameters` names
        (``{"ps": 1e7}``; what ``--param NAME=VALUE`` sets), checked again."""
        by_parameter = {q.parameter: k for k, q in quantities().items() if q.parameter}
        unknown = [n for n in values if n not in by_parameter]
        if unknown:
            raise ParameterError(f"unknown physical parameter(s) {unknown}; known: "
                                 f"{sorted(by_parameter)}")  # fmt: skip
        return self.with_values({by_parameter[n]: float(v) for n, v in values.items()})

    def preload_gains(self, design: str) -> dict[str, float]:
        """The internal preload of ``design`` at this rig's parameters (what ``generate
        --rig`` puts in the rig's bundle), by its gain name; empty for a design without
        one. The emitted default is the paper's rig's, whose squeeze would take most of a
        shorter rig's stroke."""
        from ..designs.ours.full import preload_force
        from ..manifest import designs

        info = designs().get(design)  # an unknown design is the run's error to name
        name = None if info is None else info.preload
        return {} if name is None else {name: preload_force(self.params)}

    def record(self) -> dict[str, Any]:
        """What a run's JSON records of the rig: the file and its SHA-256, every physical
        parameter in force (SI), the sensors' offsets, the rate and delay."""
        return {
            "name": self.name, "plant": self.plant, "source": self.source,
            "sha256": self.digest,
            "params": {n: self.params.value(n) for n in SCALAR_NAMES},
            "offsets_Pa": dict(self.offsets), "rate_Hz": self.rate_Hz,
            "delay_samples": self.delay_samples,
        }  # fmt: skip

    def sensor_sigma(self, kind: str) -> float:
        """The standard deviation of a reading's error: noise and quantization (step/sqrt 12)."""
        if kind == "position":
            noise, step = self.position_noise_m, self.position_resolution_m
        else:
            noise, step = self.pressure_noise_Pa, self.pressure_resolution_Pa
        return math.sqrt(noise**2 + step**2 / 12.0)


def _quantity(key: str) -> Quantity:
    known = quantities()
    if key not in known:
        raise ParameterError(f"unknown rig quantity {key!r}; known: {sorted(known)}")
    return known[key]


def with_intervals(params: Parameters, unc: Mapping[str, Uncertainty],
                   before: Parameters | None = None) -> Parameters:  # fmt: skip
    """The friction and leakage intervals the law uses, from the quantities' uncertainty:
    ``params`` with ``C1_range``, ... set to the :meth:`Uncertainty.interval` (clipped at
    zero) of each of ``C1, C2, c1, c2`` that ``unc`` (by quantity key) holds. One that
    ``unc`` does not hold and whose value ``params`` moved off ``before``'s (default
    Table II) takes ``before``'s interval moved with it, scaled by the value's ratio: the
    same relative width, and the law's nominal value (the interval's midpoint) the rig's,
    not Table II's. ``params`` itself if nothing changes. Shared by
    :meth:`Rig.with_values` and the loader."""
    before = before or Parameters()
    changes: dict[str, Any] = {}
    for name in ("C1", "C2", "c1", "c2"):
        u = unc.get(param_key(name))
        value = params.value(name)
        if u is not None:
            lo, hi = u.interval(value)
        else:
            old = before.value(name)
            if value == old:
                continue
            lo, hi = getattr(before, f"{name}_range")
            # a zero value has no ratio to scale by: the interval is the value itself
            lo, hi = (lo * value / old, hi * value / old) if old > 0 else (value, value)
        changes[f"{name}_range"] = (max(lo, 0.0), max(hi, 0.0))
    return params.replace(**changes) if changes else params

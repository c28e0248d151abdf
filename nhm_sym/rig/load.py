"""Read a rig file (TOML, ``tomllib``), check it against the schema, and hold it as a :class:`Rig`.

Every error names the file, the line, the table and key, and the value, and nothing of a
file with an error is used. What a file does not set is nominal: the parameters of
:class:`nhm_sym.params.Parameters`, and the ``rig`` preset's sampling, sensors and valve
(:data:`nhm_sym.sim.scenario.SCENARIOS`).
"""

from __future__ import annotations

import hashlib
import math
import re
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from ..errors import ParameterError
from ..params import SCALAR_NAMES, Parameters
from ..sim.scenario import SCENARIOS, Scenario
from .schema import ELSEWHERE, OFFSET_CHANNELS, TABLES, Key, offset_key, param_key

__all__ = [
    "INTERVAL_STDS",
    "Quantity",
    "Rig",
    "RigFileError",
    "Uncertainty",
    "load_rig",
    "parse_rig",
    "quantities",
]

INTERVAL_STDS = 2.0
"""Standard deviations on each side of a value that make its interval where a law needs one
(the friction and leakage intervals of Assumption 1): 2 covers 95 % of a normal draw."""

_RIG = SCENARIOS["rig"]


class RigFileError(ParameterError):
    """A rig file that cannot be used: its message names the file, line, key and value."""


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
        params = _with_intervals(self.params.replace(**changes), unc)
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


def _with_intervals(params: Parameters, unc: Mapping[str, Uncertainty]) -> Parameters:
    """The friction and leakage intervals the law uses, from the quantities' uncertainty."""
    changes: dict[str, Any] = {}
    for name in ("C1", "C2", "c1", "c2"):
        u = unc.get(param_key(name))
        if u is not None:
            lo, hi = u.interval(params.value(name))
            changes[f"{name}_range"] = (max(lo, 0.0), max(hi, 0.0))
    return params.replace(**changes) if changes else params


def load_rig(path: str | Path) -> Rig:
    """Read and check the rig file at ``path``; a :class:`RigFileError` names what is wrong."""
    p = Path(path)
    try:
        data = p.read_bytes()
    except OSError as err:
        raise RigFileError(f"{p}: cannot read the rig file: {err.strerror}") from None
    return parse_rig(data, str(p))


def parse_rig(data: bytes, source: str = "<rig>") -> Rig:
    """A :class:`Rig` from a rig file's bytes; ``source`` names it in errors."""
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        raise RigFileError(f"{source}: not UTF-8 text") from None
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise RigFileError(f"{source}: not valid TOML: {err}") from None
    lines = _key_lines(text)
    where = _Where(source, lines)
    rig = _build(doc, where)
    digest = hashlib.sha256(data).hexdigest()
    return replace(rig, source=source, digest=digest)


class _Where:
    """Where a key is in the file, for messages: ``file:line: [table] key``."""

    def __init__(self, source: str, lines: Mapping[str, int]) -> None:
        self.source = source
        self.lines = lines

    def error(self, path: str, message: str) -> RigFileError:
        line = self.lines.get(path)
        if line is None:  # the table's header, or the first line of the file
            line = self.lines.get(path.rpartition(".")[0], 1)
        table, _, key = path.rpartition(".")
        what = f"[{table}] {key}" if table else f"[{key}]"
        return RigFileError(f"{self.source}:{line}: {what}: {message}")


_HEADER = re.compile(r"^\s*\[\s*([A-Za-z0-9_.\s\"-]+?)\s*\]\s*(#.*)?$")
_ASSIGN = re.compile(r"^\s*([A-Za-z0-9_.\s\"-]+?)\s*=")


def _key_lines(text: str) -> dict[str, int]:
    """The line (1-based) of every table header and key, as dotted paths (``valve.damping``)."""
    out: dict[str, int] = {}
    table = ""
    for i, line in enumerate(text.splitlines(), start=1):
        h = _HEADER.match(line)
        if h:
            table = ".".join(part.strip().strip('"') for part in h.group(1).split("."))
            out.setdefault(table, i)
            continue
        a = _ASSIGN.match(line)
        if a:
            key = ".".join(part.strip().strip('"') for part in a.group(1).split("."))
            path = f"{table}.{key}" if table else key
            out.setdefault(path, i)
            # an inline table's own keys: "key = { std = 1 }" -> key.std on this line
            for inner in re.findall(r"[{,]\s*([A-Za-z_][A-Za-z0-9_]*)\s*=", line):
                out.setdefault(f"{path}.{inner}", i)
    return out


def _check_value(key: Key, value: Any, path: str, where: _Where) -> Any:
    if key.kind == "str":
        if not isinstance(value, str):
            raise where.error(path, f"= {value!r} must be a string")
        if key.choices and value not in key.choices:
            raise where.error(path, f"= {value!r} is not one of {list(key.choices)}")
        return value
    if key.kind == "bool":
        if not isinstance(value, bool):
            raise where.error(path, f"= {value!r} must be true or false")
        return value
    if key.kind == "list":
        if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
            raise where.error(path, f"= {value!r} must be a list of keys (strings)")
        return value
    if key.kind == "int":
        if isinstance(value, bool) or not isinstance(value, int):
            raise where.error(path, f"= {value!r} must be an integer")
    elif isinstance(value, bool) or not isinstance(value, (int, float)):
        raise where.error(path, f"= {value!r} must be a number ({key.unit or 'dimensionless'})")
    if not math.isfinite(value):
        raise where.error(path, f"= {value!r} must be finite")
    if key.lower is not None and (value <= key.lower if key.strict else value < key.lower):
        rel = ">" if key.strict else ">="
        unit = f" {key.unit}" if key.unit else ""
        raise where.error(path, f"= {value!r}{unit} must be {rel} {key.lower:g}")
    return value


def _table(doc: Mapping[str, Any], name: str, where: _Where) -> Mapping[str, Any]:
    value = doc.get(name, {})
    if not isinstance(value, dict):
        raise where.error(name, f"must be a table, got {value!r}")
    return value


def _build(doc: Mapping[str, Any], where: _Where) -> Rig:
    known_tables = set(TABLES) | {"uncertainty"}
    for name in doc:
        if name not in known_tables:
            raise where.error(name, f"unknown table; known: {sorted(known_tables)}")
    values: dict[str, Any] = {}
    for tname, keys in TABLES.items():
        table = _table(doc, tname, where)
        for k, v in table.items():
            path = f"{tname}.{k}"
            if k not in keys:
                hint = ""
                if tname == "parameters":
                    bare = {param_key(n): n for n in ELSEWHERE}
                    moved = ELSEWHERE.get(k) or ELSEWHERE.get(bare.get(k, ""), "")
                    hint = (
                        f" (set it as {moved})"
                        if moved
                        else (f"; a parameter's key carries its unit, e.g. {param_key('beta')!r}")
                    )
                raise where.error(path, f"unknown key{hint}; known: {sorted(keys)}")
            values[path] = _check_value(keys[k], v, path, where)
    params = _params(values, where)
    rig_kwargs = _rig_kwargs(values)
    offsets = {c: float(values.get(f"sensors.{offset_key(c)}", 0.0)) for c in OFFSET_CHANNELS}
    unc = _uncertainty(_table(doc, "uncertainty", where), params, offsets, where)
    unknown = tuple(values.get("identify.unknown", ()))
    known = quantities()
    for i, key in enumerate(unknown):
        if key not in known:
            raise where.error("identify.unknown", f"entry {i} = {key!r} is not a quantity key; "
                                                  f"known: {sorted(known)}")  # fmt: skip
    if len(set(unknown)) != len(unknown):
        raise where.error("identify.unknown", f"= {list(unknown)} names a key twice")
    given = tuple(k.rpartition(".")[2] for k in values
                  if k.split(".")[0] in ("parameters", "strokes", "valve")
                  or k.rpartition(".")[2].endswith("_offset_Pa"))  # fmt: skip
    try:
        params = _with_intervals(params, unc)
    except ParameterError as err:
        raise where.error("uncertainty", str(err)) from None
    return Rig(params=params, offsets=offsets, uncertainty=unc, unknown=unknown, given=given,
               **rig_kwargs)  # fmt: skip


def _params(values: Mapping[str, Any], where: _Where) -> Parameters:
    changes: dict[str, float] = {}
    paths: dict[str, str] = {}
    for path, v in values.items():
        tname, _, k = path.rpartition(".")
        key = TABLES.get(tname, {}).get(k)
        if key is not None and key.parameter is not None:
            changes[key.parameter] = float(v)
            paths[key.parameter] = path
    try:
        return Parameters().replace(**changes)
    except ParameterError as err:
        # name the file's key of the parameter the message is about
        bad = next((n for n in changes if f"'{n}'" in str(err)), None)
        raise where.error(paths[bad] if bad else "parameters", str(err)) from None


def _rig_kwargs(values: Mapping[str, Any]) -> dict[str, Any]:
    pairs = {"rig.name": "name", "rig.plant": "plant", "sampling.rate_Hz": "rate_Hz",
             "sampling.delay_samples": "delay_samples",
             "sensors.position_noise_m": "position_noise_m",
             "sensors.position_resolution_m": "position_resolution_m",
             "sensors.pressure_noise_Pa": "pressure_noise_Pa",
             "sensors.pressure_resolution_Pa": "pressure_resolution_Pa",
             "sensors.velocity_sensors": "velocity_sensors"}  # fmt: skip
    out: dict[str, Any] = {}
    for path, name in pairs.items():
        if path in values:
            v = values[path]
            out[name] = (
                float(v)
                if isinstance(v, (int, float)) and name.endswith(("_Hz", "_m", "_Pa"))
                else v
            )
    return out


def _uncertainty(table: Mapping[str, Any], params: Parameters, offsets: Mapping[str, float],
                 where: _Where) -> dict[str, Uncertainty]:  # fmt: skip
    known = quantities()
    out: dict[str, Uncertainty] = {}
    for key, spec in table.items():
        path = f"uncertainty.{key}"
        if key not in known:
            raise where.error(path, f"is not a quantity key; known: {sorted(known)}")
        unit = known[key].unit or "dimensionless"
        if not isinstance(spec, dict) or set(spec) not in ({"std"}, {"range"}):
            raise where.error(path, f"= {spec!r} must be {{ std = ... }} or "
                                    f"{{ range = [lower, upper] }} ({unit})")  # fmt: skip
        if "std" in spec:
            s = spec["std"]
            if isinstance(s, bool) or not isinstance(s, (int, float)) or not (
                    math.isfinite(s) and s > 0):  # fmt: skip
                raise where.error(f"{path}.std", f"= {s!r} must be a finite number > 0 ({unit})")
            out[key] = Uncertainty(std=float(s))
            continue
        r = spec["range"]
        ok = (isinstance(r, list) and len(r) == 2
              and all(isinstance(v, (int, float)) and not isinstance(v, bool)
                      and math.isfinite(v) for v in r))  # fmt: skip
        if not ok or not r[0] < r[1]:
            raise where.error(f"{path}.range", f"= {r!r} must be [lower, upper] with "
                                               f"lower < upper ({unit})")  # fmt: skip
        q = known[key]
        value = offsets[q.channel] if q.channel else params.value(str(q.parameter))
        if not r[0] <= value <= r[1]:
            raise where.error(f"{path}.range", f"= {r!r} does not contain the rig's value "
                                               f"{value!r} {q.unit}")  # fmt: skip
        out[key] = Uncertainty(range=(float(r[0]), float(r[1])))
    return out

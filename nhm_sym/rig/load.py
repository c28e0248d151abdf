"""Read a rig file (TOML, ``tomllib``), check it against the schema, and hold it as a ``Rig``.

Every error names the file, the line, the table and key, and the value, and nothing of a
file with an error is used. What a file does not set is nominal: the parameters of
:class:`nhm_sym.params.Parameters`, and the ``rig`` preset's sampling, sensors and valve
(:data:`nhm_sym.sim.scenario.SCENARIOS`). The rig it makes, its quantities and their
uncertainty are :mod:`.description`'s (:class:`~.description.Rig`), re-exported here.
"""

from __future__ import annotations

import hashlib
import math
import re
import tomllib
from collections.abc import Mapping
from dataclasses import replace
from pathlib import Path
from typing import Any

from ..errors import ParameterError
from ..params import Parameters
from .description import INTERVAL_STDS, Quantity, Rig, Uncertainty, quantities, with_intervals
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


class RigFileError(ParameterError):
    """A rig file that cannot be used: its message names the file, line, key and value."""


def load_rig(path: str | Path) -> Rig:
    """Read and check the rig file at ``path``; a :class:`RigFileError` names what is wrong."""
    p = Path(path)
    try:
        data = p.read_bytes()
    except OSError as err:
        raise RigFileError(f"{p}: cannot read the rig file: {err.strerror}") from None
    return parse_rig(data, str(p))


def parse_rig(data: bytes, source: str = "<rig>") -> Rig:
    """A :class:`~.description.Rig` from a rig file's bytes; ``source`` names it in errors."""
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
        params = with_intervals(params, unc)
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

"""The rig file's schema: every table, every key, its unit, its type and its rule.

A key carries its SI unit in its name (``beta_Pa``, ``c1_m3_per_s_Pa``); a dimensionless
key carries none (``phi1``, ``damping``). The physical parameters of ``[parameters]`` are
the plant's (:class:`nhm_sym.params.Parameters`) under the names :func:`param_key` gives;
what is not set stays at its nominal value. The schema is data: :data:`TABLES` lists
every table's keys, and the loader checks a file against it and nothing else.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from ..params import Parameters

__all__ = [
    "OFFSET_CHANNELS",
    "PARAM_KEYS",
    "PLANTS",
    "TABLES",
    "Key",
    "offset_key",
    "param_key",
    "unit_suffix",
]

PLANTS: tuple[str, ...] = ("full_lugre", "reduced_lugre", "full", "reduced")
"""The plants a rig file may name: the complete system or one cylinder, LuGre or Coulomb."""

OFFSET_CHANNELS: tuple[str, ...] = ("p1", "p2", "p3", "p4")
"""The pressure sensors whose offsets a rig file may give (and identify may estimate)."""

_SUFFIX: dict[str, str] = {
    "kg": "kg", "N/m": "N_per_m", "N s/m": "N_s_per_m", "m^2": "m2", "1": "", "m": "m",
    "kg/m^3": "kg_per_m3", "Pa": "Pa", "m^3/(s Pa)": "m3_per_s_Pa", "N": "N",
    "m/s": "m_per_s", "Hz": "Hz",
}  # fmt: skip
"""A unit as the parameters state it -> the suffix a key carries for it."""

ELSEWHERE: dict[str, str] = {
    "y01": "[strokes] y01_m",
    "y02": "[strokes] y02_m",
    "xv_max": "[valve] stroke_m",
    "f_v": "[valve] bandwidth_Hz",
    "zeta_v": "[valve] damping",
}
"""Parameters a rig file gives in a table of their own, not in ``[parameters]``."""


def unit_suffix(unit: str) -> str:
    """The key suffix of ``unit`` (``"m^3/(s Pa)"`` -> ``"m3_per_s_Pa"``; ``"1"`` -> ``""``)."""
    return _SUFFIX[unit]


def param_key(name: str) -> str:
    """The rig file's key of parameter ``name``: the name, then its unit (``beta_Pa``)."""
    suffix = unit_suffix(Parameters.units()[name])
    return f"{name}_{suffix}" if suffix else name


def offset_key(channel: str) -> str:
    """The key of a pressure sensor's offset in ``[sensors]`` (``p1_offset_Pa``)."""
    return f"{channel}_offset_Pa"


@dataclass(frozen=True)
class Key:
    """One key of a table: what it holds, its unit, its type and its rule.

    ``kind``: ``"real"``, ``"int"``, ``"bool"``, ``"str"``. ``lower``: the smallest value
    (``strict``: the value must exceed it); None for no bound. ``parameter``: the
    :class:`~nhm_sym.params.Parameters` field it sets, if any. ``choices``: the values a
    string may take.
    """

    name: str
    doc: str
    unit: str = ""
    kind: str = "real"
    lower: float | None = None
    strict: bool = False
    parameter: str | None = None
    choices: tuple[str, ...] = ()


def _parameter_keys() -> dict[str, Key]:
    out = {}
    units = Parameters.units()
    for f in dataclasses.fields(Parameters):
        if f.name.endswith("_range") or f.name in ELSEWHERE:
            continue
        key = param_key(f.name)
        out[key] = Key(key, str(f.metadata.get("doc", "")), units[f.name], parameter=f.name)
    return out


PARAM_KEYS: dict[str, Key] = _parameter_keys()
"""``[parameters]``: every physical parameter of the plant, by its key."""

TABLES: dict[str, dict[str, Key]] = {
    "rig": {
        "name": Key("name", "the rig's name, for reports", kind="str"),
        "plant": Key("plant", "the plant model of the rig", kind="str", choices=PLANTS),
    },
    "parameters": PARAM_KEYS,
    "strokes": {
        "y01_m": Key("y01_m", "half stroke of piston 1", "m", lower=0.0, strict=True,
                     parameter="y01"),
        "y02_m": Key("y02_m", "half stroke of piston 2", "m", lower=0.0, strict=True,
                     parameter="y02"),
    },
    "valve": {
        "bandwidth_Hz": Key("bandwidth_Hz", "the -90 deg phase frequency of the valve", "Hz",
                            lower=0.0, strict=True, parameter="f_v"),
        "damping": Key("damping", "the valve's damping ratio", lower=0.0, strict=True,
                       parameter="zeta_v"),
        "stroke_m": Key("stroke_m", "the spool's stroke limit (+-)", "m", lower=0.0,
                        strict=True, parameter="xv_max"),
    },
    "sampling": {
        "rate_Hz": Key("rate_Hz", "the controller's sample rate", "Hz", lower=0.0, strict=True),
        "delay_samples": Key("delay_samples", "samples from a reading to the command it makes",
                             kind="int", lower=0.0),
    },
    "sensors": {
        "position_noise_m": Key("position_noise_m", "RMS noise of the position sensors", "m",
                                lower=0.0),
        "position_resolution_m": Key("position_resolution_m",
                                     "quantization step of the position sensors", "m", lower=0.0),
        "pressure_noise_Pa": Key("pressure_noise_Pa", "RMS noise of the pressure sensors", "Pa",
                                 lower=0.0),
        "pressure_resolution_Pa": Key("pressure_resolution_Pa",
                                      "quantization step of the pressure sensors", "Pa",
                                      lower=0.0),
        "velocity_sensors": Key("velocity_sensors", "whether velocities are measured",
                                kind="bool"),
        **{offset_key(c): Key(offset_key(c), f"offset of the {c} sensor: reading - true", "Pa")
           for c in OFFSET_CHANNELS},
    },
    "identify": {
        "unknown": Key("unknown", "keys (of [parameters], [strokes], [valve] or a "
                       "[sensors] offset) that identify estimates", kind="list"),
    },
}  # fmt: skip
"""Every table and its keys. ``[uncertainty]`` is checked on its own: its keys are those of
the tables above that set a parameter or an offset, each an inline table
``{ std = ... }`` or ``{ range = [lower, upper] }`` in the key's unit."""

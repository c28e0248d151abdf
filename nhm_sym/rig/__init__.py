"""A rig file: one TOML file holding a rig's plant parameters, sampling, sensors, valve,
uncertainty and the quantities to identify (docs/your_rig.md).

:func:`load_rig` reads and checks one (:class:`RigFileError` names file, line and key);
:class:`Rig` holds it; :func:`dump_rig` writes one back; :mod:`~nhm_sym.rig.schema` is
the schema.
"""

from .load import (
    INTERVAL_STDS,
    Quantity,
    Rig,
    RigFileError,
    Uncertainty,
    load_rig,
    parse_rig,
    quantities,
)
from .schema import OFFSET_CHANNELS, PARAM_KEYS, PLANTS, TABLES, offset_key, param_key
from .write import dump_rig

__all__ = [
    "INTERVAL_STDS",
    "OFFSET_CHANNELS",
    "PARAM_KEYS",
    "PLANTS",
    "TABLES",
    "Quantity",
    "Rig",
    "RigFileError",
    "Uncertainty",
    "dump_rig",
    "load_rig",
    "offset_key",
    "param_key",
    "parse_rig",
    "quantities",
]

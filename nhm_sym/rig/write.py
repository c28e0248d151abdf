"""Write a :class:`~nhm_sym.rig.description.Rig` as a rig file that :func:`load_rig` reads back.

Every parameter the rig sets (its ``given`` keys) is written with its unit in its key, the
sampling and sensors in full, the uncertainty and the unknowns; what is not written stays
nominal, as on reading. Floats are written with ``repr``, so a value reads back exactly.
"""

from __future__ import annotations

from collections.abc import Sequence

from .load import Rig, quantities
from .schema import OFFSET_CHANNELS, TABLES, offset_key

__all__ = ["dump_rig"]


def _num(v: float) -> str:
    return repr(float(v))


def dump_rig(rig: Rig, comments: Sequence[str] = ()) -> str:
    """The rig file's text; ``comments`` become ``#`` lines at its top."""
    q = quantities()
    lines = [f"# {c}" for c in comments]
    lines += ["[rig]", f"name = {rig.name!r}".replace("'", '"'), f'plant = "{rig.plant}"', ""]
    for table in ("parameters", "strokes", "valve"):
        keys = [k for k in TABLES[table] if k in rig.given]
        if table != "parameters":  # the strokes and the valve in full: a rig always has them
            keys = list(TABLES[table])
        if not keys:
            continue
        lines.append(f"[{table}]")
        lines += [f"{k} = {_num(rig.value(k))}" for k in keys]
        lines.append("")
    lines += ["[sampling]", f"rate_Hz = {_num(rig.rate_Hz)}",
              f"delay_samples = {rig.delay_samples}", "", "[sensors]",
              f"position_noise_m = {_num(rig.position_noise_m)}",
              f"position_resolution_m = {_num(rig.position_resolution_m)}",
              f"pressure_noise_Pa = {_num(rig.pressure_noise_Pa)}",
              f"pressure_resolution_Pa = {_num(rig.pressure_resolution_Pa)}",
              f"velocity_sensors = {'true' if rig.velocity_sensors else 'false'}"]  # fmt: skip
    lines += [f"{offset_key(c)} = {_num(rig.offsets[c])}" for c in OFFSET_CHANNELS]
    lines.append("")
    if rig.uncertainty:
        lines.append("[uncertainty]")
        for key in sorted(rig.uncertainty, key=list(q).index):
            u = rig.uncertainty[key]
            if u.range is not None:
                lines.append(f"{key} = {{ range = [{_num(u.range[0])}, {_num(u.range[1])}] }}")
            else:
                assert u.std is not None
                lines.append(f"{key} = {{ std = {_num(u.std)} }}")
        lines.append("")
    if rig.unknown:
        lines += ["[identify]", "unknown = [" + ", ".join(f'"{k}"' for k in rig.unknown) + "]",
                  ""]  # fmt: skip
    return "\n".join(lines)

"""Every emitted function's default parameter vector, element by element and by name.

The defaults reach users three ways: the spec the emitters read, ``generated/manifest.json``
and each header's ``<NAME>_P_DEFAULT`` initializer (indexed through ``<NAME>_P_<element>``
macros). Each is compared here, by element name, with the two places the values are
defined: :class:`nhm_sym.Parameters` (plant values and the nominal values of Assumption 1)
and the design's gain table. A swap of two defaults inside the emitter (``C1`` given
``D1``'s value) changes no shape and no trajectory by much, so only a by-name comparison
catches it.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from pathlib import Path

import pytest

from nhm_sym import catalog, generated
from nhm_sym.designs import paper
from nhm_sym.designs.gains import Gain
from nhm_sym.designs.ours import full as ours_full
from nhm_sym.designs.ours import reduced as ours_reduced
from nhm_sym.designs.ours import rig as ours_rig
from nhm_sym.observer import DEFAULT_BANDWIDTH, DEFAULT_DAMPING
from nhm_sym.params import Parameters

ROOT = Path(__file__).resolve().parents[1]
HEADERS = ROOT / "generated" / "c"

GAIN_TABLES: Mapping[str, Mapping[str, Gain]] = {
    "paper": paper.GAINS,
    "paper_reduced": paper.GAINS,
    "ours": ours_full.GAINS,
    "ours_reduced": ours_reduced.GAINS,
    "ours_rig": ours_rig.GAINS_FULL,
    "ours_rig_reduced": ours_rig.GAINS_REDUCED,
}
"""The gain table each design's functions take their constants from, by design name."""


def _expected(source: str) -> dict[str, tuple[float, str]]:
    """``{element: (value, unit)}`` a function of ``source`` ("plant x" / "design y" /
    "observer z") may read."""
    params = Parameters()
    units = Parameters.units()
    out = {name: (params.value(name), units[name]) for name in units}
    kind, _, which = source.partition(" ")
    if kind == "observer":  # its bandwidth rule at the rig's rate, and its damping
        out |= {"t_obs": (1 / (2 * math.pi * DEFAULT_BANDWIDTH), "s"),
                "zeta_obs": (DEFAULT_DAMPING, "1")}  # fmt: skip
    if kind == "design":
        gains = GAIN_TABLES[which]
        clash = set(gains) & set(out)
        assert not clash, f"gain names shadow parameters: {sorted(clash)}"
        out |= {name: (g.value, g.unit) for name, g in gains.items()}
    return out


def _check(where: str, names: list[str], values: list[float], units: list[str] | None,
           source: str) -> None:  # fmt: skip
    expected = _expected(source)
    assert len(names) == len(values), f"{where}: {len(names)} names, {len(values)} defaults"
    wrong = []
    for i, (name, value) in enumerate(zip(names, values, strict=True)):
        assert name in expected, f"{where}: element {i} {name!r} is no parameter or gain"
        want, unit = expected[name]
        # exact: a default is copied, never computed, so any difference is a wrong value
        if value != want:
            wrong.append(f"[{i}] {name} = {value!r}, expected {want!r}")
        if units is not None and units[i] != unit:
            wrong.append(f"[{i}] {name} unit {units[i]!r}, expected {unit!r}")
    assert not wrong, f"{where}: " + "; ".join(wrong)


@pytest.mark.parametrize("name", catalog.FUNCTION_NAMES)
def test_spec_defaults_by_name(name: str) -> None:
    spec = catalog.function_spec(name)
    p = spec.params
    _check(f"spec {name}", list(p.elements), list(spec.param_defaults), list(p.units), spec.source)


@pytest.mark.parametrize("name", catalog.FUNCTION_NAMES)
def test_manifest_defaults_by_name(name: str) -> None:
    entry = generated.entry(name)
    p = entry["params"]
    _check(f"manifest {name}", p["elements"], p["defaults"], p["units"], entry["source"])


def _header_defaults(name: str) -> tuple[list[str], list[float]]:
    """Element names (from the index macros) and values (from the initializer) of a header."""
    text = (HEADERS / f"{name}.h").read_text()
    macro = name.upper()
    index = {
        int(m.group(2)): m.group(1)
        for m in re.finditer(rf"^#define {macro}_P_(\w+)\s+(\d+)\b", text, re.M)
        if m.group(1) not in ("SIZE", "DEFAULT")
    }
    size = int(re.search(rf"^#define {macro}_P_SIZE (\d+)", text, re.M).group(1))  # type: ignore[union-attr]
    body = re.search(rf"^#define {macro}_P_DEFAULT \\\n(.*?)\n\n", text, re.M | re.S)
    assert body, f"{name}.h has no {macro}_P_DEFAULT initializer"
    values = [float(v) for v in re.findall(r"^\s+([-+0-9.eE]+),", body.group(1), re.M)]
    assert sorted(index) == list(range(size)), f"{name}.h: index macros {sorted(index)}"
    assert len(values) == size, f"{name}.h: {len(values)} defaults for P_SIZE {size}"
    return [index[i] for i in range(size)], values


@pytest.mark.parametrize("name", catalog.FUNCTION_NAMES)
def test_header_defaults_by_name(name: str) -> None:
    names, values = _header_defaults(name)
    _check(f"{name}.h", names, values, None, generated.entry(name)["source"])


def test_known_values_by_name() -> None:
    """A few defaults that differ from each other, so a swap among them cannot look right."""
    p = generated.entry("nhm_paper_ctrl")["params"]
    got = dict(zip(p["elements"], p["defaults"], strict=True))
    params = Parameters()
    assert got["C01"] == params.C01 == 0.5 * sum(params.C1_range)
    assert got["D1"] == params.D1 and got["D1"] != got["C01"]
    assert got["L1"] == paper.GAINS["L1"].value != got["L2"]
    plant = generated.entry("nhm_plant")["params"]
    got = dict(zip(plant["elements"], plant["defaults"], strict=True))
    assert got["C1"] == params.C1 and got["D1"] == params.D1 and params.C1 != params.D1

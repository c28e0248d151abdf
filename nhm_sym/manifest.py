"""Typed access to the emitted functions the simulator runs: ports, names, units, ``p``.

Everything here is read from ``generated/manifest.json`` through :mod:`nhm_sym.generated`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cache
from typing import Any

import casadi as ca
import numpy as np

from . import generated
from .errors import ParameterError
from .params import Parameters

__all__ = [
    "DesignInfo",
    "FunctionInfo",
    "PortInfo",
    "function_info",
    "load_function",
    "manifest_entry",
    "designs",
    "param_vector",
    "plants",
]


@dataclass(frozen=True)
class PortInfo:
    """One port of an emitted function: its name, element names and units.

    A plant's state port also has each element's ``roles`` (``position``, ``piston``,
    ``velocity``, ``pressure``, ``bristle``) and ``limits``, ``(piston, half-stroke
    parameter)`` pairs, from the manifest.
    """

    name: str
    elements: tuple[str, ...]
    units: tuple[str, ...]
    roles: tuple[str, ...] = ()
    limits: tuple[tuple[str, str], ...] = ()

    @property
    def size(self) -> int:
        return len(self.elements)


@dataclass(frozen=True)
class FunctionInfo:
    """What an emitted function takes and returns (the manifest entry, typed)."""

    name: str
    inputs: tuple[PortInfo, ...]
    params: PortInfo
    defaults: tuple[float, ...]
    outputs: tuple[PortInfo, ...]

    def input(self, name: str) -> PortInfo:
        return next(p for p in self.inputs if p.name == name)

    def output(self, name: str) -> PortInfo:
        return next(p for p in self.outputs if p.name == name)


def manifest_entry(name: str) -> dict[str, Any]:
    """The manifest entry of ``name`` (ports, element names, units, parameter defaults)."""
    return generated.entry(name)


def load_function(name: str) -> ca.Function:
    """The emitted CasADi function ``name``, as committed under ``generated/``.

    This is the one place that decides where functions come from.
    """
    return generated.load(name)


@cache
def function_info(name: str) -> FunctionInfo:
    """Ports, element names, units and parameter defaults of an emitted function."""
    e = manifest_entry(name)

    def port(d: Mapping[str, Any]) -> PortInfo:
        limits = tuple(dict(d.get("limits", {})).items())
        return PortInfo(str(d["name"]), tuple(d["elements"]), tuple(d["units"]),
                        tuple(d.get("roles", ())), limits)  # fmt: skip

    return FunctionInfo(
        name=name,
        inputs=tuple(port(p) for p in e["inputs"]),
        params=port(e["params"]),
        defaults=tuple(float(v) for v in e["params"]["defaults"]),
        outputs=tuple(port(p) for p in e["outputs"]),
    )


def param_vector(
    info: FunctionInfo, params: Parameters, gains: Mapping[str, float] | None = None
) -> np.ndarray:
    """``p`` of ``info``: physical values from ``params``, design constants from ``gains``.

    Design constants not in ``gains`` keep the emitted defaults.
    """
    gains = dict(gains or {})
    physical = Parameters.units()
    out = []
    for name, default in zip(info.params.elements, info.defaults, strict=True):
        if name in gains:
            out.append(float(gains.pop(name)))
        elif name in physical:
            out.append(params.value(name))
        else:
            out.append(default)
    if gains:
        raise ParameterError(
            f"{info.name}: unknown design constant(s) {sorted(gains)}; it takes "
            f"{[n for n in info.params.elements if n not in physical]}"
        )
    return np.array(out, dtype=float)


@dataclass(frozen=True)
class DesignInfo:
    """A design as the manifest's ``designs`` section records it (the registry's entry).

    ``bounds``: the estimates are bounds of ``|Delta|`` (the paper's), so they start >= 0;
    signed estimates (our designs' projected ones) may start anywhere. ``preload``: the
    controller parameter (N) of an internal preload the run starts with, or None.
    ``estimate_bounds``: estimate -> the parameter bounding its projection.
    """

    name: str
    family: str
    controller: str
    virtual: str | None
    plants: tuple[str, ...]
    output: str
    bounds: bool
    preload: str | None
    estimate_bounds: Mapping[str, str]
    gain_rule: Mapping[str, str] = field(default_factory=dict)
    """Gain -> the rig gain rule's output it takes (:mod:`nhm_sym.rig_gains`); empty when the
    design's gains are fixed."""


def designs() -> dict[str, DesignInfo]:
    """Design name -> :class:`DesignInfo`, from the manifest, in registry order."""
    out = {}
    for name, d in generated.manifest().get("designs", {}).items():
        out[name] = DesignInfo(
            name=name, family=str(d["family"]), controller=str(d["controller"]),
            virtual=d["virtual"], plants=tuple(d["plants"]), output=str(d["output"]),
            bounds=not d["signed_estimates"], preload=d["start"]["preload"],
            estimate_bounds=dict(d["estimate_bounds"]), gain_rule=dict(d.get("gain_rule", {})),
        )  # fmt: skip
    return out


def estimate_bound_indices(cinfo: FunctionInfo) -> tuple[int, ...] | None:
    """Where in the law ``cinfo``'s ``p`` each estimate's projection bound is (the estimate
    stays in ``+-p[i]``), from the manifest; None when the design's estimates are not
    projected (the paper's bounds of ``|Delta|``)."""
    for d in designs().values():
        if d.controller == cinfo.name:
            if d.bounds or not d.estimate_bounds:
                return None
            names = cinfo.input("dhat").elements
            return tuple(cinfo.params.elements.index(d.estimate_bounds[n]) for n in names)
    return None


def plants() -> dict[str, str]:
    """Plant name -> emitted plant function, from the manifest, in registry order."""
    return {name: str(p["function"]) for name, p in generated.manifest().get("plants", {}).items()}

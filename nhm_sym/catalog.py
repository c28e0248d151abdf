"""The catalogue of functions nhm-sym emits: every plant and controller, by name.

It reads the registry (:mod:`nhm_sym.designs.registry`) and keeps no table of its own.
Each function's :class:`~nhm_sym.emit.spec.FunctionSpec` is built on demand (deriving
a design takes seconds), so callers that need one function derive only its design.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from functools import cache, partial

from .backstep import Design
from .designs import registry
from .emit.spec import FunctionSpec, plant_spec
from .errors import GenerationError
from .observer import OBSERVERS, observer_function_spec
from .params import Parameters

__all__ = [
    "FUNCTION_NAMES",
    "design",
    "function_names",
    "function_spec",
    "function_specs",
    "function_specs_at",
]


@cache
def design(name: str) -> Design:
    """A named design, derived once per process (smooth form: what code is generated from)."""
    return registry.design_entry(name).builder()


def _specs(params: Parameters) -> dict[str, Callable[[], FunctionSpec]]:
    """Every function's spec builder, in emission order: the plants, then per design
    family the control laws of its designs followed by their virtual controls, then the
    velocity observers (:data:`nhm_sym.observer.OBSERVERS`)."""
    out: dict[str, Callable[[], FunctionSpec]] = {}
    for p in registry.PLANTS.values():
        out[p.function] = partial(_plant_spec, p, params)
    for names in registry.families().values():
        entries = [registry.DESIGNS[n] for n in names]
        for e in entries:
            out[e.controller] = partial(_design_spec, e, e.controller, e.controller_spec, params)
        for e in entries:
            if e.virtual is not None and e.virtual_spec is not None:
                out[e.virtual] = partial(_design_spec, e, e.virtual, e.virtual_spec, params)
    for name in OBSERVERS:
        out[name] = partial(observer_function_spec, name, params)
    return out


def _plant_spec(entry: registry.PlantEntry, params: Parameters) -> FunctionSpec:
    return plant_spec(entry.function, entry.builder(), params)


def _design_spec(
    entry: registry.DesignEntry, name: str, build: registry.SpecBuilder, params: Parameters
) -> FunctionSpec:
    return build(name, design(entry.name), params)


def function_names() -> tuple[str, ...]:
    """Every function of the registry as it is now, in emission order."""
    return tuple(_specs(Parameters()))


FUNCTION_NAMES: tuple[str, ...] = function_names()
"""Every function nhm-sym emits (the registry's built-in entries), in emission order."""


@cache
def function_spec(name: str) -> FunctionSpec:
    """The spec of one emitted function at the default parameters."""
    specs = _specs(Parameters())
    if name not in specs:
        raise GenerationError(f"unknown function {name!r}; known: {list(specs)}")
    return specs[name]()


def function_specs() -> list[FunctionSpec]:
    """Every emitted function's spec."""
    return [function_spec(n) for n in function_names()]


def function_specs_at(params: Parameters, names: Sequence[str] | None = None) -> list[FunctionSpec]:
    """The specs of ``names`` (default every function) with ``params`` as the physical
    parameters' defaults (a rig's bundle); the designs are derived once, as for the defaults."""
    specs = _specs(params)
    wanted = function_names() if names is None else tuple(names)
    unknown = [n for n in wanted if n not in specs]
    if unknown:
        raise GenerationError(f"unknown function(s) {unknown}; known: {list(specs)}")
    return [specs[n]() for n in wanted]

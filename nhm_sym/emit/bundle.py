"""A rig's bundle: ``generated/``'s files with that rig's parameters and gains as defaults.

What changes from ``generated/`` (the paper's rig): every function's default parameter
vector (the headers' ``*_P_DEFAULT`` initializers, the manifest, hence the FMUs' start
values and the stateful controllers' ``init``) holds the rig's physical parameters, and the
rig designs' gains are the gain rule's (:func:`nhm_sym.rig_gains.rule_gains`) at the rig's
sample rate, delay and valve, and a design's internal preload is
:func:`~nhm_sym.designs.ours.full.preload_force` at the rig's parameters (the squeeze it
costs scales with the rig's springs and strokes); the plants' hold states are solved at the
rig's parameters.
The manifest gains a ``rig`` section: the rig file, its SHA-256, every physical parameter
and every gain in force. The code itself (the expressions, the CasADi functions) is the
same: ``p`` is an input of every function.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from ..catalog import function_specs_at
from ..designs import registry
from ..designs.ours.full import preload_force
from ..params import SCALAR_NAMES, Parameters
from ..rig_gains import RigLimits, rule_gains
from .spec import FunctionSpec

__all__ = ["RigBundle"]


@dataclass(frozen=True)
class RigBundle:
    """What a bundle is made for: the rig's parameters and limits, and which file said so.

    ``offsets``: the rig's pressure-sensor offsets (Pa), recorded (the functions have none).
    """

    params: Parameters
    limits: RigLimits
    source: str
    digest: str
    name: str = "rig"
    offsets: Mapping[str, float] = field(default_factory=dict)

    def gains(self) -> dict[str, dict[str, float]]:
        """Per design, the gains this rig sets: the gain rule's (rig designs) at its limits,
        and the internal preload (designs with one) at its parameters: ``{design: {gain: v}}``."""
        out: dict[str, dict[str, float]] = {}
        for d in registry.DESIGNS.values():
            g = rule_gains(d.gain_rule, self.limits, self.params) if d.gain_rule else {}
            if d.preload is not None:
                g[d.preload] = preload_force(self.params)
            if g:
                out[d.name] = g
        return out

    def specs(self, names: Sequence[str] | None = None) -> list[FunctionSpec]:
        """The specs at the rig's parameters, each rig law's and virtual's rule gains set."""
        by_function: dict[str, dict[str, float]] = {}
        for name, g in self.gains().items():
            d = registry.DESIGNS[name]
            for fn in (d.controller, d.virtual):
                if fn is not None:
                    by_function[fn] = g
        out = []
        for spec in function_specs_at(self.params, names):
            set_here = by_function.get(spec.name)
            if set_here:
                defaults = tuple(
                    set_here.get(n, v)
                    for n, v in zip(spec.params.elements, spec.param_defaults, strict=True)
                )
                spec = dataclasses.replace(spec, param_defaults=defaults)
            out.append(spec)
        return out

    def record(self, specs: Sequence[FunctionSpec]) -> dict[str, Any]:
        """The manifest's ``rig`` section: the file, every parameter and gain in force."""
        gains: dict[str, dict[str, float]] = {}
        physical = set(SCALAR_NAMES)
        for s in specs:
            if s.source.startswith("design"):
                gains[s.name] = {
                    n: float(v)
                    for n, v in zip(s.params.elements, s.param_defaults, strict=True)
                    if n not in physical
                }
        return {
            "name": self.name, "file": self.source, "sha256": self.digest,
            "parameters": {n: self.params.value(n) for n in SCALAR_NAMES},
            "intervals": {n: list(getattr(self.params, f"{n}_range"))
                          for n in ("C1", "C2", "c1", "c2")},
            "pressure_offsets_Pa": dict(self.offsets),
            "limits": dataclasses.asdict(self.limits),
            "rig_gains": self.gains(),
            "gains": gains,
        }  # fmt: skip

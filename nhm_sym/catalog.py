"""The catalogue of functions nhm-sym emits: every plant and controller, by name.

Each entry builds its :class:`~nhm_sym.emit.spec.FunctionSpec` on demand (deriving
a design takes seconds), so callers that need one function derive only its design.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import cache

import sympy as sp

from .backstep import Design
from .designs import paper
from .designs.ours import full as ours_full
from .designs.ours import reduced as ours_reduced
from .designs.ours import specs as ours_specs
from .emit.spec import FunctionSpec, Port, controller_spec, plant_spec
from .errors import DesignError, GenerationError
from .params import Parameters
from .plant import Plant, nhm_plant, reduced_plant

_ERROR_UNITS_FULL = {
    "e1": "m", "e2": "m/s", "e3": "m", "e4": "m/s", "e9": "Pa",
    "e5": "m", "e6": "m/s", "e10": "Pa",
}  # fmt: skip
_ERROR_UNITS_REDUCED = {"e1": "m", "e2": "m/s", "e3": "Pa"}


@cache
def design(name: str) -> Design:
    """A named design, derived once per process (smooth form: what code is generated from)."""
    builders: dict[str, Callable[[], Design]] = {
        "paper": paper.paper_design,
        "paper_reduced": paper.paper_reduced_design,
        "ours": ours_full.ours_design,
        "ours_reduced": ours_reduced.ours_reduced_design,
    }
    if name not in builders:
        raise DesignError(f"unknown design {name!r}; known: {sorted(builders)}")
    return builders[name]()


def _paper_gains() -> tuple[dict[str, tuple[float, str]], list[sp.Symbol]]:
    return {k: (g.value, g.unit) for k, g in paper.GAINS.items()}, list(paper.G.values())


def _virtual_spec(name: str, d: Design, plant: Plant) -> FunctionSpec:
    """The virtual controls and their analytic derivatives of a design, for inspection."""
    base = controller_spec(name, d, plant, *_paper_gains())
    named: dict[str, sp.Expr] = {}
    # The last virtual control's derivative reads the inputs (z9d' through z7'): evaluate it
    # along the closed loop, at the law's u.
    closed = dict(zip(d.inputs, d.law, strict=True))
    for c in d.chains:
        for step, xd, dxd in zip(c.spec.steps[1:], c.virtual[1:], c.virtual_dot[1:], strict=True):
            named.setdefault(step.virtual, xd)
            named.setdefault(step.virtual + "_dot", dxd.xreplace(closed))
    units: dict[str, str] = {}
    state_unit = dict(zip(plant.states, plant.state_units, strict=True))
    for c in d.chains:
        for step in c.spec.steps[1:]:
            un = state_unit[step.state]
            units[step.virtual] = un
            units[step.virtual + "_dot"] = f"{un}/s"
    out = Port(
        "xd",
        tuple(named.values()),
        tuple(named),
        tuple(units[k] for k in named),
        "virtual controls x_k^d and their total time derivatives along the closed loop",
    )
    p, defaults = base.params, base.param_defaults
    return FunctionSpec(
        name=name, source=base.source, doc="Virtual controls and their analytic derivatives.",
        inputs=base.inputs, outputs=(out,), params=p, param_defaults=defaults, domain=base.domain,
    )  # fmt: skip


def _specs(params: Parameters) -> dict[str, Callable[[], FunctionSpec]]:
    return {
        "nhm_plant": lambda: plant_spec("nhm_plant", nhm_plant("coulomb"), params),
        "nhm_plant_lugre": lambda: plant_spec("nhm_plant_lugre", nhm_plant("lugre"), params),
        "nhm_reduced_plant": lambda: plant_spec("nhm_reduced_plant", reduced_plant(), params),
        "nhm_reduced_plant_lugre": lambda: plant_spec(
            "nhm_reduced_plant_lugre", reduced_plant("lugre"), params
        ),
        "nhm_paper_ctrl": lambda: controller_spec(
            "nhm_paper_ctrl", design("paper"), nhm_plant(), *_paper_gains(), params,
            _ERROR_UNITS_FULL,
        ),
        "nhm_paper_reduced_ctrl": lambda: controller_spec(
            "nhm_paper_reduced_ctrl", design("paper_reduced"), reduced_plant(), *_paper_gains(),
            params, _ERROR_UNITS_REDUCED,
        ),
        "nhm_paper_virtual": lambda: _virtual_spec(
            "nhm_paper_virtual", design("paper"), nhm_plant()
        ),
        "nhm_paper_reduced_virtual": lambda: _virtual_spec(
            "nhm_paper_reduced_virtual", design("paper_reduced"), reduced_plant()
        ),
        "nhm_reduced_ctrl": lambda: ours_specs.ctrl_spec(
            "nhm_reduced_ctrl", "reduced", design("ours_reduced"), params
        ),
        "nhm_ctrl": lambda: ours_specs.ctrl_spec("nhm_ctrl", "full", design("ours"), params),
        "nhm_reduced_virtual": lambda: ours_specs.virtual_spec(
            "nhm_reduced_virtual", "reduced", design("ours_reduced"), params
        ),
        "nhm_virtual": lambda: ours_specs.virtual_spec(
            "nhm_virtual", "full", design("ours"), params
        ),
    }  # fmt: skip


FUNCTION_NAMES: tuple[str, ...] = tuple(_specs(Parameters()))
"""Every function nhm-sym emits, in emission order."""


@cache
def function_spec(name: str) -> FunctionSpec:
    """The spec of one emitted function at the default parameters."""
    specs = _specs(Parameters())
    if name not in specs:
        raise GenerationError(f"unknown function {name!r}; known: {list(specs)}")
    return specs[name]()


def function_specs() -> list[FunctionSpec]:
    """Every emitted function's spec."""
    return [function_spec(n) for n in FUNCTION_NAMES]

"""The one table of plants and designs: what each is, how it is built, what it emits.

Every other module reads this: the catalogue (:mod:`nhm_sym.catalog`) builds the
function specs from it, the report and the CLI list its design families, and
:mod:`nhm_sym.emit.generate` writes each entry's run-side facts (emitted names,
tracked output, estimate bounds and units, start rule, gains) into the ``plants`` and
``designs`` sections of ``generated/manifest.json``, where the simulator and the sweep
read them. Adding a design is one module that builds it plus one :func:`register` call;
adding a plant is one builder plus one :func:`register_plant` call.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from functools import partial

from ..backstep import Design
from ..emit.spec import FunctionSpec
from ..errors import DesignError
from ..params import Parameters
from ..plant import Plant, nhm_plant, reduced_plant
from . import paper, paper_specs
from .gains import Gain
from .ours import full as ours_full
from .ours import reduced as ours_reduced
from .ours import rig as ours_rig
from .ours import specs as ours_specs

__all__ = [
    "DESIGNS",
    "PLANTS",
    "DesignEntry",
    "PlantEntry",
    "SpecBuilder",
    "design_entry",
    "families",
    "plant_entry",
    "register",
    "register_plant",
]

SpecBuilder = Callable[[str, Design, Parameters], FunctionSpec]
"""``(function name, derived design, parameters) -> FunctionSpec``."""


@dataclass(frozen=True)
class PlantEntry:
    """A plant: its short name, the function it is emitted as, how it is built.

    ``friction``: ``"coulomb"`` or ``"lugre"``. ``outputs``: the states a design may
    track on it (the mass position ``x``, the piston positions).
    """

    name: str
    function: str
    builder: Callable[[], Plant]
    friction: str
    outputs: tuple[str, ...]


@dataclass(frozen=True)
class DesignEntry:
    """A design: how it is derived and emitted, and what a run of it needs to know.

    ``family``: the group ``nhm-sym derive --design`` derives together. ``plants``: the
    plant entries it is run on, the first the one it is measured on. ``output``: the
    state that tracks ``r``. ``controller``/``virtual``: the emitted function names and
    ``controller_spec``/``virtual_spec`` their builders. ``gains``: its constants with
    units and reasons. ``error_units``/``estimate_units``: per element (an estimate
    missing from ``estimate_units`` has the spec's unit). ``estimate_bounds``: per
    estimate, the parameter that bounds its projection (empty for unprojected ones).
    ``signed_estimates``: False when the estimates bound ``|Delta|`` and so start >= 0.
    ``preload``: the parameter (N) of an internal preload the springs carry at the
    start, or None: the start rule.
    """

    name: str
    family: str
    builder: Callable[[], Design]
    plants: tuple[str, ...]
    output: str
    controller: str
    virtual: str | None
    controller_spec: SpecBuilder
    virtual_spec: SpecBuilder | None
    gains: Mapping[str, Gain]
    error_units: Mapping[str, str]
    estimate_units: Mapping[str, str] = field(default_factory=dict)
    estimate_bounds: Mapping[str, str] = field(default_factory=dict)
    signed_estimates: bool = False
    preload: str | None = None
    gain_rule: Mapping[str, str] = field(default_factory=dict)
    """Gain name -> the output of :func:`nhm_sym.rig_gains.rig_gains` it takes (``"L"`` the
    loop gain, ``"g"`` the adaptation gain), for designs whose gains follow the rig's limits;
    ``"mass"`` -> ``"yes"`` when the rule's mass limit applies (the complete system)."""


PLANTS: dict[str, PlantEntry] = {}
"""Plant name -> entry, in registration order (the emission order of the plants)."""

DESIGNS: dict[str, DesignEntry] = {}
"""Design name -> entry, in registration order."""


def register_plant(entry: PlantEntry) -> PlantEntry:
    """Add a plant; its name and emitted function must be new."""
    taken = {e.function for e in PLANTS.values()} | _design_functions()
    if entry.name in PLANTS or entry.function in taken:
        raise DesignError(f"plant {entry.name!r} ({entry.function}) is registered already")
    PLANTS[entry.name] = entry
    return entry


def register(entry: DesignEntry) -> DesignEntry:
    """Add a design; its name and emitted functions must be new, its plants registered."""
    names = [entry.controller] + ([entry.virtual] if entry.virtual else [])
    taken = _design_functions() | {e.function for e in PLANTS.values()}
    if entry.name in DESIGNS or any(n in taken for n in names):
        raise DesignError(f"design {entry.name!r} ({names}) is registered already")
    unknown = [p for p in entry.plants if p not in PLANTS]
    if not entry.plants or unknown:
        raise DesignError(f"design {entry.name!r}: plants {list(entry.plants)}; not known: "
                          f"{unknown}; known: {sorted(PLANTS)}")  # fmt: skip
    if (entry.virtual is None) != (entry.virtual_spec is None):
        raise DesignError(f"design {entry.name!r}: a virtual function needs its spec builder")
    DESIGNS[entry.name] = entry
    return entry


def _design_functions() -> set[str]:
    return {n for e in DESIGNS.values() for n in (e.controller, e.virtual) if n}


def design_entry(name: str) -> DesignEntry:
    """The entry of design ``name``."""
    if name not in DESIGNS:
        raise DesignError(f"unknown design {name!r}; known: {sorted(DESIGNS)}")
    return DESIGNS[name]


def plant_entry(name: str) -> PlantEntry:
    """The entry of plant ``name`` (short name or emitted function name)."""
    for e in PLANTS.values():
        if name in (e.name, e.function):
            return e
    raise DesignError(f"unknown plant {name!r}; known: {sorted(PLANTS)}")


def families() -> dict[str, tuple[str, ...]]:
    """Family -> its designs, in registration order."""
    out: dict[str, tuple[str, ...]] = {}
    for e in DESIGNS.values():
        out[e.family] = out.get(e.family, ()) + (e.name,)
    return out


# --------------------------------------------------------------------------- the entries

for _name, _function, _build, _friction, _outputs in (
    ("full", "nhm_plant", partial(nhm_plant, "coulomb"), "coulomb", ("x", "y1", "y2")),
    ("full_lugre", "nhm_plant_lugre", partial(nhm_plant, "lugre"), "lugre", ("x", "y1", "y2")),
    ("reduced", "nhm_reduced_plant", partial(reduced_plant, "coulomb"), "coulomb", ("y1",)),
    ("reduced_lugre", "nhm_reduced_plant_lugre", partial(reduced_plant, "lugre"), "lugre",
     ("y1",)),
    # the servo-valve plants (issue 11): spools as second-order lags with the hard stop
    ("full_valve", "nhm_plant_valve", partial(nhm_plant, "coulomb", True), "coulomb",
     ("x", "y1", "y2")),
    ("full_lugre_valve", "nhm_plant_lugre_valve", partial(nhm_plant, "lugre", True), "lugre",
     ("x", "y1", "y2")),
    ("reduced_valve", "nhm_reduced_plant_valve", partial(reduced_plant, "coulomb", True),
     "coulomb", ("y1",)),
    ("reduced_lugre_valve", "nhm_reduced_plant_lugre_valve", partial(reduced_plant, "lugre", True),
     "lugre", ("y1",)),
):  # fmt: skip
    register_plant(PlantEntry(_name, _function, _build, _friction, _outputs))


def _paper_ctrl(plant: Callable[[], Plant], units: dict[str, str]) -> SpecBuilder:
    return lambda name, d, params: paper_specs.ctrl_spec(name, d, plant(), params, units)


def _paper_virtual(plant: Callable[[], Plant]) -> SpecBuilder:
    return lambda name, d, params: paper_specs.virtual_spec(name, d, plant())


def _ours(kind: str, build: Callable[[str, str, Design, Parameters], FunctionSpec]) -> SpecBuilder:
    return lambda name, d, params: build(name, kind, d, params)


register(DesignEntry(
    "paper", "paper", paper.paper_design, ("full_lugre", "full"), "x",
    "nhm_paper_ctrl", "nhm_paper_virtual",
    _paper_ctrl(nhm_plant, paper_specs.ERROR_UNITS_FULL), _paper_virtual(nhm_plant),
    paper.GAINS, paper_specs.ERROR_UNITS_FULL,
))  # fmt: skip
register(DesignEntry(
    "paper_reduced", "paper", paper.paper_reduced_design, ("reduced_lugre", "reduced"), "y1",
    "nhm_paper_reduced_ctrl", "nhm_paper_reduced_virtual",
    _paper_ctrl(reduced_plant, paper_specs.ERROR_UNITS_REDUCED), _paper_virtual(reduced_plant),
    paper.GAINS, paper_specs.ERROR_UNITS_REDUCED,
))  # fmt: skip
register(DesignEntry(
    "ours_reduced", "ours", ours_reduced.ours_reduced_design, ("reduced_lugre", "reduced"),
    "y1", "nhm_reduced_ctrl", "nhm_reduced_virtual",
    _ours("reduced", ours_specs.ctrl_spec), _ours("reduced", ours_specs.virtual_spec),
    ours_reduced.GAINS, ours_specs.ERROR_UNITS_REDUCED,
    estimate_units={k: ours_specs.ESTIMATE_UNITS[k] for k in ("Fhat1", "Dhat1")},
    estimate_bounds={"Fhat1": "Fmax1", "Dhat1": "Dmax1"}, signed_estimates=True,
))  # fmt: skip
register(DesignEntry(
    "ours", "ours", ours_full.ours_design, ("full_lugre", "full"), "x",
    "nhm_ctrl", "nhm_virtual",
    _ours("full", ours_specs.ctrl_spec), _ours("full", ours_specs.virtual_spec),
    ours_full.GAINS, ours_specs.ERROR_UNITS_FULL,
    estimate_units={k: ours_specs.ESTIMATE_UNITS[k] for k in ("FhatM", "DhatM", "FhatS", "DhatS")},
    estimate_bounds={"FhatM": "Fmax", "DhatM": "DmaxM", "FhatS": "Fmax", "DhatS": "DmaxS"},
    signed_estimates=True, preload="Fpre",
))  # fmt: skip
register(DesignEntry(
    "ours_rig_reduced", "ours_rig", ours_rig.ours_rig_reduced_design, ("reduced_lugre", "reduced"),
    "y1", "nhm_rig_reduced_ctrl", None, _ours("reduced", ours_specs.rig_ctrl_spec), None,
    ours_rig.GAINS_REDUCED, ours_specs.ERROR_UNITS_RIG_REDUCED,
    estimate_units={"Qhat1": "m/s", "Chat1": "m/s"},
    estimate_bounds={"Qhat1": "Qmax1", "Chat1": "Qmax1"}, signed_estimates=True,
    gain_rule={"L1": "L", "gQ1": "g", "gC1": "gC", "Tm": "Tm", "Tv": "Tv", "Tv2": "Tv2",
               "v_guard": "v_guard"},
))  # fmt: skip
register(DesignEntry(
    "ours_rig", "ours_rig", ours_rig.ours_rig_design, ("full_lugre", "full"), "x",
    "nhm_rig_ctrl", None, _ours("full", ours_specs.rig_ctrl_spec), None,
    ours_rig.GAINS_FULL, ours_specs.ERROR_UNITS_RIG_FULL,
    estimate_units={"QhatM": "m/s", "ChatM": "m/s", "QhatS": "m/s", "ChatS": "m/s"},
    estimate_bounds={"QhatM": "QmaxM", "ChatM": "QmaxM", "QhatS": "QmaxS", "ChatS": "QmaxS"},
    signed_estimates=True, preload="Fpre",
    gain_rule={"LM": "L", "gQM": "g", "gCM": "gC", "LS": "L", "gQS": "g", "gCS": "gC",
               "Tm": "Tm", "Tv": "Tv", "Tv2": "Tv2", "mass": "yes"},
))  # fmt: skip

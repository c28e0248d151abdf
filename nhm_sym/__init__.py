"""nhm-sym: symbolic adaptive backstepping for electrohydraulic machines.

The stages, each a small frozen object the next one reads::

    Parameters -> Plant -> ChainSpec -> Design -> FunctionSpec -> generated/ files

Examples
--------
>>> import nhm_sym
>>> d = nhm_sym.paper_reduced_design()
>>> [str(u) for u in d.inputs]
['u1']
"""

from .backstep import ChainSpec, Design, Step, derive
from .catalog import FUNCTION_NAMES, function_spec, function_specs
from .checked import evaluate
from .controller import Controller
from .designs.paper import paper_design, paper_reduced_design
from .equilibrium import hold_equilibrium
from .errors import (
    DesignError,
    DomainError,
    GenerationError,
    NhmError,
    ParameterError,
    ShapeError,
    SimulationError,
)
from .generated import load
from .params import Parameters
from .plant import Plant, nhm_plant, reduced_plant, state_space
from .rig import Rig, load_rig
from .robust import Robust
from .signals import RampHoldSignal, SineSignal, StepSignal
from .sim import SimulationResult, simulate

__all__ = [
    "FUNCTION_NAMES",
    "ChainSpec",
    "Controller",
    "Design",
    "DesignError",
    "DomainError",
    "GenerationError",
    "NhmError",
    "ParameterError",
    "Parameters",
    "Plant",
    "RampHoldSignal",
    "Rig",
    "Robust",
    "ShapeError",
    "SineSignal",
    "SimulationError",
    "SimulationResult",
    "Step",
    "StepSignal",
    "derive",
    "evaluate",
    "function_spec",
    "function_specs",
    "hold_equilibrium",
    "load",
    "load_rig",
    "nhm_plant",
    "paper_design",
    "paper_reduced_design",
    "reduced_plant",
    "simulate",
    "state_space",
]

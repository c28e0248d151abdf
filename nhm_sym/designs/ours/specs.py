"""Function specs of our designs: the control laws, their virtual controls, the design model.

``nhm_reduced_ctrl`` and ``nhm_ctrl`` have the signature of the paper's laws,
``(u, dhat_dot, e) = f(x, r, dhat, p)``; the ``_virtual`` functions give the virtual
controls and their analytic derivatives along the closed loop, for inspection and for
the check against CasADi AD. :func:`design_model_spec` is the field the design was
derived along, as a plant-like function ``xdot = f(x, u, r, p)`` (its friction model
reads the reference), for the Lyapunov identity.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping

import sympy as sp

from ...backstep import Design
from ...emit.spec import FunctionSpec, Port, controller_spec, order_params, param_port
from ...params import Parameters
from ...plant import Plant, nhm_plant, reduced_plant
from ..gains import Gain
from . import full, reduced, rig
from .common import design_field, gain_table

ERROR_UNITS_REDUCED = {"e1": "m", "e2": "m/s", "e3": "Pa"}
ERROR_UNITS_FULL = {
    "e1": "m", "e2": "m/s", "e3": "m/s^2", "e4": "m/s^3",
    "e5": "m", "e6": "m/s", "e7": "m/s^2",
}  # fmt: skip
ERROR_UNITS_RIG_REDUCED = {"e1": "m"}
ERROR_UNITS_RIG_FULL = {"e1": "m", "e5": "m"}
ESTIMATE_UNITS = {
    "Fhat1": "N", "Dhat1": "Pa/s",
    "FhatM": "N", "DhatM": "m/s^4", "FhatS": "N", "DhatS": "m/s^3",
}  # fmt: skip
"""Each estimate in its channel's unit: a force, or the rate of the step's error."""


def _gains(which: str) -> tuple[Mapping[str, Gain], dict[str, sp.Symbol]]:
    if which == "reduced":
        return reduced.GAINS, reduced.G
    return full.GAINS, full.G


def _plant(which: str) -> Plant:
    return reduced_plant() if which == "reduced" else nhm_plant()


def ctrl_spec(name: str, which: str, d: Design, params: Parameters | None = None) -> FunctionSpec:
    """``(u, dhat_dot, e) = name(x, r, dhat, p)`` for our ``"reduced"`` or ``"full"`` design."""
    gains, G = _gains(which)
    units = ERROR_UNITS_REDUCED if which == "reduced" else ERROR_UNITS_FULL
    spec = controller_spec(name, d, _plant(which), gain_table(gains), list(G.values()), params,
                           units)  # fmt: skip
    dhat = spec.inputs[2]
    dhat = dataclasses.replace(
        dhat,
        units=tuple(ESTIMATE_UNITS[n] for n in dhat.elements),
        doc="adaptive estimates: friction forces (N) and error-rate biases, signed, projected",
    )
    rates = spec.outputs[1]
    rates = dataclasses.replace(rates, units=tuple(f"{ESTIMATE_UNITS[n]}/s" for n in dhat.elements))
    return dataclasses.replace(
        spec,
        doc=f"Control law of our {which} design: spool inputs (saturated), adaptation, errors.",
        inputs=(spec.inputs[0], spec.inputs[1], dhat),
        outputs=(spec.outputs[0], rates, spec.outputs[2]),
    )


def rig_ctrl_spec(
    name: str, which: str, d: Design, params: Parameters | None = None
) -> FunctionSpec:
    """``(u, dhat_dot, e) = name(x, r, dhat, p)`` of our ``"reduced"`` or ``"full"`` rig design.

    The law reads positions and pressures only; the velocities of ``x`` are in the port
    (the signature of every law) and do not enter.
    """
    gains = rig.GAINS_REDUCED if which == "reduced" else rig.GAINS_FULL
    G = rig.GR if which == "reduced" else rig.GF
    units = ERROR_UNITS_RIG_REDUCED if which == "reduced" else ERROR_UNITS_RIG_FULL
    spec = controller_spec(name, d, _plant(which), gain_table(gains), list(G.values()), params,
                           units)  # fmt: skip
    dhat = dataclasses.replace(
        spec.inputs[2], units=("m/s",) * len(spec.inputs[2].elements),
        doc="adaptive flow biases as piston velocities, signed, projected",
    )  # fmt: skip
    rates = dataclasses.replace(spec.outputs[1], units=("m/s^2",) * len(dhat.elements))
    return dataclasses.replace(
        spec,
        doc=f"Control law of our {which} rig design: spool inputs (saturated), adaptation, errors.",
        inputs=(spec.inputs[0], spec.inputs[1], dhat),
        outputs=(spec.outputs[0], rates, spec.outputs[2]),
    )


def virtual_spec(
    name: str, which: str, d: Design, params: Parameters | None = None
) -> FunctionSpec:
    """The virtual controls and their derivatives along the closed loop (inputs = the law)."""
    base = ctrl_spec(name, which, d, params)
    plant = _plant(which)
    unit = dict(zip(plant.states, plant.state_units, strict=True))
    unit |= {full.AUX[n]: u for n, u in full.AUX_UNITS.items()}
    closed = dict(zip(d.inputs, d.law, strict=True))
    entries: dict[str, sp.Expr] = {}
    units: dict[str, str] = {}
    for c in d.chains:
        for step, xd, dxd in zip(c.spec.steps[1:], c.virtual[1:], c.virtual_dot[1:], strict=True):
            entries[step.virtual] = xd
            entries[step.virtual + "_dot"] = dxd.xreplace(closed)
            units[step.virtual] = unit[step.state]
            units[step.virtual + "_dot"] = f"{unit[step.state]}/s"
    out = Port(
        "xd", tuple(entries.values()), tuple(entries), tuple(units[k] for k in entries),
        "virtual controls x_k^d and their total time derivatives along the closed loop",
    )  # fmt: skip
    return dataclasses.replace(
        base, doc="Virtual controls of our design and their analytic derivatives.", outputs=(out,)
    )


def design_model_spec(which: str, params: Parameters | None = None) -> FunctionSpec:
    """``xdot = f(x, u, r, p)``: the model our ``which`` design was derived along.

    The plant at the nominal ``C0i, c0i``, both valve modes, and Coulomb friction on the
    desired velocity (which reads ``r``). On this plant the design's Lyapunov identity
    holds exactly.
    """
    params = params or Parameters()
    gains, G = _gains(which)
    plant = _plant(which)
    if which == "reduced":
        f = reduced.reduced_field()
        ref = tuple(sp.Symbol(f"r{i}", real=True) for i in range(4))
    else:
        f = design_field(nhm_plant(), full.desired_piston_velocities(), G["eps_f"])
        ref = tuple(sp.Symbol(f"r{i}", real=True) for i in range(5))
    rhs = tuple(f[s] for s in plant.states)
    x = Port("x" if which == "reduced" else "z", plant.states, plant.state_names,
             plant.state_units, "state")  # fmt: skip
    u = Port("u", plant.inputs, tuple(str(s) for s in plant.inputs), plant.input_units, "spools")
    r = Port("r", ref, tuple(f"r_d{i}" for i in range(len(ref))),
             tuple(f"m/s^{i}" if i else "m" for i in range(len(ref))), "reference")  # fmt: skip
    xdot = Port(x.name + "dot", rhs, tuple(f"d{n}" for n in plant.state_names),
                tuple(f"{un}/s" for un in plant.state_units), "state derivative")  # fmt: skip
    p, defaults = param_port(order_params(list(rhs), list(G.values())), params, gain_table(gains))
    return FunctionSpec(
        name=f"ours_{which}_design_model", source=f"design model of ours ({which})",
        doc="The field our design is derived along.", inputs=(x, u, r), outputs=(xdot,),
        params=p, param_defaults=defaults, domain=(),
    )  # fmt: skip

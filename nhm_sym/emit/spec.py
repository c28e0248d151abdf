"""Function specs: the hand-off from the symbolic stages to the emitters.

A :class:`FunctionSpec` names a function, its input and output vectors (symbols
or expressions, element names, units) and its parameter vector ``p``. Emitters
(CasADi, C, manifest) read specs only; they never see a plant or a design.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..backstep import Design
from ..params import Parameters
from ..plant import Bound, Plant
from ..symbols import NOMINAL, PARAM


@dataclass(frozen=True)
class Port:
    """One vector argument or result: ``name``, its entries, element names and units."""

    name: str
    entries: tuple[sp.Expr, ...]
    elements: tuple[str, ...]
    units: tuple[str, ...]
    doc: str
    roles: tuple[str, ...] = ()
    """Plant states only: each element's role (:data:`nhm_sym.plant.STATE_ROLES`)."""
    limits: tuple[tuple[str, str], ...] = ()
    """Plant states only: ``(piston element, the parameter of its half stroke)`` pairs."""

    @property
    def size(self) -> int:
        return len(self.entries)


@dataclass(frozen=True)
class FunctionSpec:
    """A function to emit: ``outputs = f(inputs, p)``.

    ``params`` is the last input, ``p``; ``param_defaults`` holds its default values.
    ``domain`` lists, for input entries with a physical bound, the bound (its
    limits are expressions in the parameters), so emitters can check it.
    """

    name: str
    source: str
    doc: str
    inputs: tuple[Port, ...]
    outputs: tuple[Port, ...]
    params: Port
    param_defaults: tuple[float, ...]
    domain: tuple[tuple[str, int, Bound], ...]

    @property
    def all_inputs(self) -> tuple[Port, ...]:
        return self.inputs + (self.params,)


def order_params(exprs: list[sp.Expr], extra: list[sp.Symbol]) -> list[sp.Symbol]:
    """The parameters ``exprs`` read, in a fixed order: plant, nominal, then ``extra`` (gains)."""
    free = set().union(*(e.free_symbols for e in exprs))
    canon = list(PARAM.values()) + list(NOMINAL.values()) + list(extra)
    return [s for s in canon if s in free]


def param_port(
    symbols: list[sp.Symbol], params: Parameters, gains: dict[str, tuple[float, str]]
) -> tuple[Port, tuple[float, ...]]:
    """The ``p`` port and its defaults: plant values from ``params``, constants from ``gains``."""
    units = Parameters.units()
    values, unit_list = [], []
    for s in symbols:
        if s.name in gains:
            values.append(float(gains[s.name][0]))
            unit_list.append(gains[s.name][1])
        else:
            values.append(params.value(s.name))
            unit_list.append(units[s.name])
    port = Port(
        "p", tuple(symbols), tuple(s.name for s in symbols), tuple(unit_list),
        "parameters, SI; defaults in the header's initializer",
    )  # fmt: skip
    return port, tuple(values)


def _domain(ports: tuple[Port, ...], plant: Plant) -> tuple[tuple[str, int, Bound], ...]:
    out = []
    for port in ports:
        for i, s in enumerate(port.entries):
            if s in plant.domain:
                out.append((port.name, i, plant.domain[s]))
    return tuple(out)


def _check_closed(name: str, outputs: tuple[Port, ...], inputs: tuple[Port, ...]) -> None:
    known = set().union(*(set(p.entries) for p in inputs))
    for port in outputs:
        for e in port.entries:
            missing = e.free_symbols - known
            if missing:
                raise ValueError(
                    f"{name}.{port.name} reads undeclared symbols {sorted(map(str, missing))}"
                )


def plant_spec(name: str, plant: Plant, params: Parameters | None = None) -> FunctionSpec:
    """``xdot = f(x, u, p)`` of a plant."""
    params = params or Parameters()
    n = len(plant.states)
    x = Port("x" if n != 10 else "z", plant.states, plant.state_names, plant.state_units, "state",
             plant.roles, tuple(plant.strokes.items()))  # fmt: skip
    u = Port("u", plant.inputs, tuple(str(s) for s in plant.inputs), plant.input_units,
             "spool positions (x_i >= 0 feeds the piston side)")  # fmt: skip
    rate_units = tuple(f"{un}/s" for un in plant.state_units)
    xdot = Port(x.name + "dot", plant.rhs, tuple(f"d{s}" for s in plant.state_names), rate_units,
                "state derivative")  # fmt: skip
    p, defaults = param_port(order_params(list(plant.rhs), []), params, {})
    _check_closed(name, (xdot,), (x, u, p))
    return FunctionSpec(
        name=name, source=f"plant {plant.name}", doc=f"Right-hand side of the {plant.name} plant.",
        inputs=(x, u), outputs=(xdot,), params=p, param_defaults=defaults,
        domain=_domain((x,), plant),
    )  # fmt: skip


def controller_spec(
    name: str,
    design: Design,
    plant: Plant,
    gains: dict[str, tuple[float, str]],
    gain_order: list[sp.Symbol],
    params: Parameters | None = None,
    error_units: dict[str, str] | None = None,
) -> FunctionSpec:
    """``(u, dhat_dot, e) = law(x, r, dhat, p)`` of a design, states in the plant's order."""
    params = params or Parameters()
    x = Port("x" if len(plant.states) != 10 else "z", plant.states, plant.state_names,
             plant.state_units, "measured state")  # fmt: skip
    ref = max((c.spec.reference for c in design.chains), key=len)
    r_units = tuple(f"m/s^{i}" if i else "m" for i in range(len(ref)))
    r = Port("r", ref, tuple(f"r_d{i}" for i in range(len(ref))), r_units,
             "reference and its time derivatives r, r', ..., r^(n)")  # fmt: skip
    est = design.estimates
    dhat = Port("dhat", est, tuple(s.name for s in est), ("",) * len(est),
                "adaptive estimates, units of the error rate they bound")  # fmt: skip
    u = Port("u", tuple(design.law), tuple(str(s) for s in design.inputs), ("m",) * len(design.law),
             "spool positions")  # fmt: skip
    adapt = design.adaptation
    dd = Port("dhat_dot", tuple(adapt[s] for s in est), tuple(f"d{s.name}" for s in est),
              ("1/s",) * len(est), "adaptation laws dDhat/dt")  # fmt: skip
    names = [n for n, _ in design.errors]
    eu = error_units or {}
    e = Port("e", tuple(ex for _, ex in design.errors), tuple(names),
             tuple(eu.get(n, "") for n in names), "tracking and virtual-control errors",
             )  # fmt: skip
    outs = (u, dd, e)
    exprs = [ex for port in outs for ex in port.entries]
    domain = _domain((x,), plant)
    # a law that does not read a bound's parameter (y0i when no volume enters) still checks it
    exprs += [sp.sympify(e) for _, _, b in domain for e in (b.lower, b.upper)]
    p, defaults = param_port(order_params(exprs, gain_order), params, gains)
    _check_closed(name, outs, (x, r, dhat, p))
    return FunctionSpec(
        name=name, source=f"design {design.name}",
        doc=f"Control law of the {design.name} design: spool inputs, adaptation and errors.",
        inputs=(x, r, dhat), outputs=outs, params=p, param_defaults=defaults,
        domain=domain,
    )  # fmt: skip

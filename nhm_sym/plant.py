"""The NHM plant derived from the physical equations (1)-(6), and its state space (8)-(14).

Nothing here is typed in from Table III: the right-hand side is assembled from the
flow, friction and pressure laws (:mod:`nhm_sym.plant_laws`, re-exported here), and
:func:`state_space` extracts the coefficients ``a_ij``, ``f_i``, ``g_ij`` and the
uncertainty terms from it.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import sympy as sp

from .errors import ParameterError, ShapeError
from .plant_laws import Cylinder, P, coulomb_friction, lugre_friction, valve_flows, valve_rows
from .symbols import NOMINAL, PARAM, STATE_NAMES, STATE_UNITS, U, Z, ssqrt, sym

__all__ = ["FDEV", "STATE_ROLES", "STROKES", "Bound", "Cylinder", "P", "Plant", "StateSpace",
           "ValveStop", "coulomb_friction", "lugre_friction", "nhm_plant", "positive_branch",
           "reduced_plant", "state_space", "valve_flows", "valve_rows", "valve_stops",
           "with_valve"]  # fmt: skip


@dataclass(frozen=True)
class Bound:
    """Open (``strict``) or closed interval ``lower < s < upper`` a state must lie in."""

    lower: sp.Expr
    upper: sp.Expr
    strict: bool
    what: str


@dataclass(frozen=True)
class Plant:
    """A plant ``xdot = f(x, u, p)`` with its physical domain.

    Attributes
    ----------
    name : str
        What it is, e.g. ``"nhm"`` or ``"reduced_lugre"``.
    states, inputs : tuple of Symbol
        In the order of the state and input vectors.
    state_names, state_units, input_units : tuple of str
    rhs : tuple of Expr
        ``f``, both valve modes, Coulomb friction as ``sign`` or LuGre bristle states.
    domain : dict
        For states with a physical bound, the :class:`Bound` it must satisfy.
    """

    name: str
    states: tuple[sp.Symbol, ...]
    state_names: tuple[str, ...]
    state_units: tuple[str, ...]
    inputs: tuple[sp.Symbol, ...]
    input_units: tuple[str, ...]
    rhs: tuple[sp.Expr, ...]
    domain: Mapping[sp.Symbol, Bound]

    @property
    def params(self) -> tuple[sp.Symbol, ...]:
        """The parameter symbols the right-hand side reads, in :data:`PARAM` order."""
        free = set().union(*(e.free_symbols for e in self.rhs))
        return tuple(s for s in PARAM.values() if s in free)

    def field(self) -> dict[sp.Symbol, sp.Expr]:
        """``{state: rhs}``, the vector field a backstepping chain differentiates along."""
        return dict(zip(self.states, self.rhs, strict=True))

    @property
    def roles(self) -> tuple[str, ...]:
        """The role of each state (:data:`STATE_ROLES`), what the run side reads instead of
        state names: where the end stops, pressure bounds and tolerances apply."""
        return tuple(STATE_ROLES[n] for n in self.state_names)

    @property
    def strokes(self) -> dict[str, str]:
        """Piston state -> the parameter of its half stroke (its end stop), m."""
        return {n: STROKES[n] for n in self.state_names if n in STROKES}


STATE_ROLES: Mapping[str, str] = {
    "x": "position", "v": "velocity", "y1": "piston", "v1": "velocity", "y2": "piston",
    "v2": "velocity", "p3": "pressure", "p4": "pressure", "p1": "pressure", "p2": "pressure",
    "s1": "bristle", "s2": "bristle",
    "xv1": "spool", "dxv1": "spool_rate", "xv2": "spool", "dxv2": "spool_rate",
}  # fmt: skip
"""Roles of the states: ``position`` (the mass), ``piston`` (a piston position, with an end
stop), ``velocity``, ``pressure`` (a chamber, inside ``[0, ps]``), ``bristle`` (LuGre),
``spool`` (a servo valve's spool position, on its stroke ``|xv| <= xv_max``, with the hard
stop of :class:`ValveStop`) and ``spool_rate`` (its velocity)."""

STROKES: Mapping[str, str] = {"y1": "y01", "y2": "y02"}
"""Piston state -> the parameter of its half stroke."""


def _domain(states: dict[str, sp.Symbol]) -> dict[sp.Symbol, Bound]:
    out: dict[sp.Symbol, Bound] = {}
    for name, s in states.items():
        if name in ("y1", "y2"):
            y0 = P["y0" + name[1]]
            out[s] = Bound(
                -y0, y0, True, f"piston {name[1]} inside its stroke (|{name}| < y0{name[1]})"
            )
        elif name.startswith("p"):
            out[s] = Bound(sp.S.Zero, P["ps"], False, f"pressure {name} in [0, ps]")
    return out


def nhm_plant(friction: str = "coulomb", valve: bool = False) -> Plant:
    """The full 10-state plant of eqs. (1)-(6) (``friction="lugre"`` adds 2 bristle states).

    Parameters
    ----------
    friction : {"coulomb", "lugre"}
        ``Fr_i = C_i sgn(y_i') + D_i y_i'`` or LuGre with bristle states ``s1, s2``.
    valve : bool
        Spools as second-order lags of their commands, with the hard stop (:func:`with_valve`).
    """
    x, v, y1, v1, y2, v2, p3, p4, p1, p2 = Z
    states = list(Z)
    if friction == "coulomb":
        fr1, fr2 = coulomb_friction(1, v1), coulomb_friction(2, v2)
        extra: list[sp.Expr] = []
    elif friction == "lugre":
        s1, s2 = sym("s1"), sym("s2")
        (fr1, ds1), (fr2, ds2) = lugre_friction(1, v1, s1), lugre_friction(2, v2, s2)
        states += [s1, s2]
        extra = [ds1, ds2]
    else:
        raise ParameterError(f"friction must be 'coulomb' or 'lugre', got {friction!r}")
    c1 = Cylinder(1).laws(y1, v1, p3, p1, U[0], fr1)
    c2 = Cylinder(2).laws(y2, v2, p4, p2, U[1], fr2)
    F1 = P["k1"] * (y1 - x) + P["d1"] * (v1 - v)  # eq. (5)
    F2 = P["k2"] * (x - y2) + P["d2"] * (v - v2)
    rhs = [
        v, (F1 - F2) / P["m"],
        v1, (c1["force"] - F1) / P["m1"],
        v2, (c2["force"] + F2) / P["m2"],
        c1["dp_rod"], c2["dp_rod"], c1["dp_pis"], c2["dp_pis"],
    ] + extra  # fmt: skip
    names = STATE_NAMES + (("s1", "s2") if friction == "lugre" else ())
    units = STATE_UNITS + (("m", "m") if friction == "lugre" else ())
    plant = Plant(
        name="nhm" if friction == "coulomb" else "nhm_lugre",
        states=tuple(states),
        state_names=names,
        state_units=units,
        inputs=U,
        input_units=("m", "m"),
        rhs=tuple(rhs),
        domain=_domain(dict(zip(names, states, strict=True))),
    )
    return with_valve(plant) if valve else plant


def reduced_plant(friction: str = "coulomb", valve: bool = False) -> Plant:
    """The reduced-order plant of the paper's Fig. 3: mass fixed at ``x = 0``, cylinder 1 only.

    States ``[y1, y1', p3, p1]`` (and the bristle state ``s1`` with LuGre), input ``u1``;
    ``valve=True`` as in :func:`nhm_plant`.
    """
    x, v, y1, v1, _, _, p3, _, p1, _ = Z
    if friction == "coulomb":
        fr1 = coulomb_friction(1, v1)
        states, extra = [y1, v1, p3, p1], []
    elif friction == "lugre":
        s1 = sym("s1")
        fr1, ds1 = lugre_friction(1, v1, s1)
        states, extra = [y1, v1, p3, p1, s1], [ds1]
    else:
        raise ParameterError(f"friction must be 'coulomb' or 'lugre', got {friction!r}")
    c1 = Cylinder(1).laws(y1, v1, p3, p1, U[0], fr1)
    F1 = P["k1"] * y1 + P["d1"] * v1  # eq. (5) with x = x' = 0
    rhs = [v1, (c1["force"] - F1) / P["m1"], c1["dp_rod"], c1["dp_pis"]] + extra
    names = ("y1", "v1", "p3", "p1") + (("s1",) if friction == "lugre" else ())
    units = ("m", "m/s", "Pa", "Pa") + (("m",) if friction == "lugre" else ())
    plant = Plant(
        name="reduced" if friction == "coulomb" else "reduced_lugre",
        states=tuple(states),
        state_names=names,
        state_units=units,
        inputs=(U[0],),
        input_units=("m",),
        rhs=tuple(rhs),
        domain=_domain(dict(zip(names, states, strict=True))),
    )
    return with_valve(plant) if valve else plant


@dataclass(frozen=True)
class ValveStop:
    """The hard stop of one spool, ``|position| <= limit``, and its symbols in a valve plant.

    The right-hand side of :func:`with_valve` holds the stop by itself: at the stop and
    not moving inward, the spool's rate is zero and an outward acceleration is taken by
    the stop. What an ODE cannot do is zero a velocity carried into the stop (its states
    are continuous), so an integrator applies the **impact rule**: when ``position``
    reaches ``+-limit`` from inside (the zero of ``position - limit`` rising, or of
    ``-limit - position`` rising), stop there, set ``position`` to the stop and
    ``velocity`` to zero (an inelastic stop, no rebound), and restart. A spool at rest
    on its stop leaves it by itself once the command turns inward.
    """

    position: sp.Symbol
    velocity: sp.Symbol
    command: sp.Symbol
    limit: sp.Expr


def with_valve(plant: Plant, stop: bool = True) -> Plant:
    """``plant`` with each spool input ``u_i`` a valve state ``xv_i`` driven by a command ``uc_i``.

    The plant's rows are kept as they are with ``u_i`` replaced by ``xv_i`` (the valve's
    flows read the spool position); two rows per valve (:func:`valve_rows`) follow, in
    the state order ``[plant states, xv1, dxv1, xv2, dxv2]``; the inputs become the
    commands ``uc_i`` (m of spool travel). ``stop=False`` leaves out the hard stop.
    """
    rep: dict[sp.Basic, sp.Basic] = {}
    states, rows = list(plant.states), list(plant.rhs)
    names, units = list(plant.state_names), list(plant.state_units)
    domain = dict(plant.domain)
    commands = []
    for u in plant.inputs:
        i = str(u)[-1]
        x, v, uc = sym(f"xv{i}"), sym(f"dxv{i}"), sym(f"uc{i}")
        rep[u] = x
        commands.append(uc)
        states += [x, v]
        names += [f"xv{i}", f"dxv{i}"]
        units += ["m", "m/s"]
        domain[x] = Bound(
            -P["xv_max"], P["xv_max"], False, f"spool {i} on its stroke (|xv{i}| <= xv_max)"
        )
    rows = [e.xreplace(rep) for e in rows]
    for u, uc in zip(plant.inputs, commands, strict=True):
        rows += valve_rows(rep[u], sym(f"d{rep[u]}"), uc, stop)
    return Plant(
        name=f"{plant.name}_valve" if stop else f"{plant.name}_lag",
        states=tuple(states),
        state_names=tuple(names),
        state_units=tuple(units),
        inputs=tuple(commands),
        input_units=plant.input_units,
        rhs=tuple(rows),
        domain=domain,
    )


def valve_stops(plant: Plant) -> tuple[ValveStop, ...]:
    """The hard stops of a plant made by :func:`with_valve` (none for a plant without valves)."""
    out = []
    for uc in plant.inputs:
        i = str(uc)[-1]
        if str(uc) == f"uc{i}":
            out.append(ValveStop(sym(f"xv{i}"), sym(f"dxv{i}"), uc, P["xv_max"]))
    return tuple(out)


def positive_branch(expr: sp.Expr) -> sp.Expr:
    """``expr`` on the branch of Table III: spools ``x_i > 0``, ``p1 > p3``, ``p2 > p4``."""
    rep: dict[sp.Basic, sp.Basic] = {}
    for u in U:
        rep[sp.Max(u, 0)] = u
        rep[sp.Min(u, 0)] = sp.S.Zero
    _, _, _, _, _, _, p3, p4, p1, p2 = Z
    rep[ssqrt(p1 - p3)] = sp.sqrt(p1 - p3)
    rep[ssqrt(p2 - p4)] = sp.sqrt(p2 - p4)
    return expr.xreplace(rep)


@dataclass(frozen=True)
class StateSpace:
    """The coefficients of (8)-(14) extracted from a plant, on the Table III branch.

    ``coeffs`` maps the paper's names (``"a11"``, ``"f1"``, ``"g72"``, ``"Delta3"``, ...)
    to expressions in the states and in the nominal symbols ``C01, c01, ...``; the
    uncertainty terms are in ``fC1, fc1, ...`` (the deviations of Assumption 1).
    """

    coeffs: Mapping[str, sp.Expr]

    def __getitem__(self, name: str) -> sp.Expr:
        return self.coeffs[name]


def _tidy(expr: sp.Expr) -> sp.Expr:
    # cancel + factor_terms, not simplify: simplify rewrites sign(v) into a Piecewise.
    return sp.factor_terms(sp.cancel(sp.expand(expr)))


FDEV = {n: sym(n) for n in ("fC1", "fC2", "fc1", "fc2")}
"""Deviations ``C_i - C0i``, ``c_i - c0i`` of Assumption 1."""


def state_space(plant: Plant | None = None) -> StateSpace:
    """Extract (8)-(14) from the Coulomb plant: linear coefficients, ``f_i``, ``g_ij``, ``Delta``.

    The uncertain parameters are split as ``C_i = C0i + fC_i``, ``c_i = c0i + fc_i``;
    each ``Delta`` is what depends on a deviation, the rest is nominal. ``g_i1`` is
    the coefficient of the piston velocity, ``g_i3`` the coefficient of the spool,
    ``g_i2`` the remainder.
    """
    plant = plant or nhm_plant()
    if plant.states != Z:
        # the rows below are indexed as (8)-(14): another plant would give wrong coefficients
        raise ShapeError(
            f"state_space needs the 10-state Coulomb plant (states {[str(s) for s in Z]}), "
            f"got plant {plant.name!r} with states {[str(s) for s in plant.states]}"
        )
    split = {
        P["C1"]: NOMINAL["C01"] + FDEV["fC1"],
        P["C2"]: NOMINAL["C02"] + FDEV["fC2"],
        P["c1"]: NOMINAL["c01"] + FDEV["fc1"],
        P["c2"]: NOMINAL["c02"] + FDEV["fc2"],
    }
    zero_dev = {f: sp.S.Zero for f in FDEV.values()}
    f = [sp.expand(positive_branch(e).xreplace(split)) for e in plant.rhs]
    nominal = [e.xreplace(zero_dev) for e in f]
    delta = [_tidy(e - n) for e, n in zip(f, nominal, strict=True)]
    z = Z
    c: dict[str, sp.Expr] = {}

    def linear(row: int, prefix: str, cols: list[int], names: list[str]) -> sp.Expr:
        rest = nominal[row]
        for col, name in zip(cols, names, strict=True):
            coeff = _tidy(sp.diff(nominal[row], z[col]))
            c[f"{prefix}{name}"] = coeff
            rest = rest - coeff * z[col]
        return _tidy(rest)

    # (8): z2' = sum a1i zi
    rest = linear(1, "a1", [0, 1, 2, 3, 4, 5], ["1", "2", "3", "4", "5", "6"])
    assert rest == 0, rest
    # (9): z4' = a21 z1 + a22 z2 + a23 z3 + f1(z4) + a24 z7 + a25 z9 + Delta2(z4)
    c["f1"] = linear(3, "a2", [0, 1, 2, 6, 8], ["1", "2", "3", "4", "5"])
    c["Delta2"] = delta[3]
    # (10): z6' = a31 z1 + a32 z2 + a33 z5 + f2(z6) + a34 z8 + a35 z10 + Delta5(z6)
    c["f2"] = linear(5, "a3", [0, 1, 4, 7, 9], ["1", "2", "3", "4", "5"])
    c["Delta5"] = delta[5]
    # (11)-(14): pressure rows, g_i1 * velocity + g_i2 + g_i3 * spool + Delta
    for row, name, vel, u in ((6, "7", 3, 0), (7, "8", 5, 1), (8, "9", 2 + 1, 0), (9, "10", 5, 1)):
        g1 = _tidy(sp.diff(nominal[row], z[vel]))
        g3 = _tidy(sp.diff(nominal[row], U[u]))
        c[f"g{name}1"], c[f"g{name}3"] = g1, g3
        c[f"g{name}2"] = _tidy(nominal[row] - g1 * z[vel] - g3 * U[u])
    for row, name in ((6, "Delta7"), (7, "Delta8"), (8, "Delta3"), (9, "Delta6")):
        c[name] = delta[row]
    return StateSpace(coeffs=c)

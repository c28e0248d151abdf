"""A velocity observer derived from a plant's own momentum rows (build side).

A rig measures positions and chamber pressures, not velocities. The pressures give each
piston's hydraulic force, so a model of the mechanics driven by the measured pressures
predicts the velocities without differentiating a noisy position; the measured positions
correct it. Per mechanical body (a ``position`` or ``piston`` state of
:data:`nhm_sym.plant.STATE_ROLES`, paired with the velocity its row integrates), the
observer carries the position, the velocity and a **disturbance force** ``F``, a constant
in its model, so that a constant force the model lacks leaves no velocity bias::

    q^' = v^ + L1 (y - q^)
    v^' = Ad v^ + Aq q^ + a(p) + M^-1 F^ + L2 (y - q^)
    F^' = L3 (y - q^)

``Ad = da/dv``, ``Aq = da/dq`` and ``a(p)`` (the pressure forces over the masses) are
read off the plant's acceleration rows; ``M`` holds the bodies' masses. The rows are
linear in positions and velocities once Coulomb friction is taken out, so the model's
friction is the **viscous part** ``D_i v`` alone: Coulomb's ``C_i sgn(v)`` switches at
every reversal and LuGre's bristle state is not measured, and both are slow next to the
observer (piecewise constant forces), which is what the disturbance state absorbs.

**Gains.** With ``e_q = y - q^`` the error obeys, per body and decoupled,
``e''' + a2 e'' + a1 e' + a0 e = 0`` when

    L1 = a2 I + Ad,   L2 = a1 I + Ad L1 + Aq,   L3 = a0 M,

(the springs and dampers that couple the bodies are cancelled by the gains, which works
because every body's position is measured). The polynomial is placed from one bandwidth
``w = 1 / t_obs`` (rad/s; the emitted parameter is its time constant ``t_obs``, s, so
that no check divides by a parameter it has not checked yet) and damping ``zeta_obs``:
``(s + w)(s^2 + 2 zeta w s + w^2)``, so
``a2 = (1 + 2 zeta) w``, ``a1 = (1 + 2 zeta) w^2``, ``a0 = w^3``; every error pole has
modulus ``w``.

**Discretisation.** The update runs at sample ``k`` on the measurements of samples
``k-1`` and ``k`` and returns the estimate for ``t_k``: the inputs (positions and
pressures) are interpolated linearly between the two samples (a first-order hold), so
the estimate is current, not a sample behind the force. The error dynamics are linear
and autonomous, ``e' = A_e e``, whatever the inputs, and their exact update is
``exp(A_e dt)``. The emitted update is the classical Runge-Kutta 4 step (stages at the
interval's start, middle and end, the inputs there): on the error it is exactly the
degree-4 Taylor polynomial of that exponential, relative error ``(w dt)^5 / 120`` per
step, and it contracts every error mode for ``w dt < RK4_LIMIT`` at any damping in
``(0, 1]``. The default (``DEFAULT_BANDWIDTH_RATIO`` of the run side's
:mod:`nhm_sym.sim.sampled.velocity`, 5 % of the rate) is far inside it. A matrix exponential of
the parameters cannot be printed as C; RK4 can.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import partial

import sympy as sp

from .emit.spec import FunctionSpec, Port, order_params, param_port
from .errors import DesignError
from .params import Parameters
from .plant import Bound, Plant, nhm_plant, reduced_plant
from .symbols import PARAM, sym

__all__ = [
    "BODY_MASS",
    "DEFAULT_BANDWIDTH",
    "DEFAULT_DAMPING",
    "DEFAULT_RATE",
    "OBSERVERS",
    "RK4_LIMIT",
    "Observer",
    "derive_observer",
    "error_poles",
    "observer_function_spec",
    "observer_spec",
]

BODY_MASS: Mapping[str, str] = {"x": "m", "y1": "m1", "y2": "m2"}
"""Position state -> the mass parameter its momentum row divides by (checked on the row)."""

DEFAULT_DAMPING = 0.7
"""Damping of the observer's complex error pair: the usual compromise of overshoot
(5 %) and speed."""

RK4_LIMIT = 2.0
"""``w dt = dt / t_obs`` below which the RK4 update contracts every error mode for any damping in
(0, 1]: the RK4 stability region reaches ``|lambda dt| = 2.6`` in the worst direction
of that sector (tests/test_observer.py), 2 keeps a margin. The emitted function refuses
a ``dt`` beyond it."""

DEFAULT_RATE = 1000.0
"""Hz: the sample rate the emitted default ``t_obs`` is set for (the rig's, issue 11)."""
DEFAULT_BANDWIDTH = 0.05 * DEFAULT_RATE
"""Hz: the emitted default bandwidth, the run side's rule (5 % of the rate: ``w dt = 0.31``,
one sample of delay costs 18 deg at the corner) at :data:`DEFAULT_RATE`."""

T_OBS = sym("t_obs")
W_OBS = 1 / T_OBS
ZETA_OBS = sym("zeta_obs")
DT = sym("dt")


@dataclass(frozen=True)
class Observer:
    """A derived observer: its states, inputs, continuous right-hand side and update.

    ``states``: ``q^`` (one per body), ``v^``, ``F^`` in that order, element names in
    ``state_names`` and units in ``state_units``. ``measured``: the plant's position
    symbols the observer reads; ``pressures``: the plant's pressure symbols.
    ``rhs``: ``xhat'``; ``update``: ``xhat`` after ``dt``, the measurements going linearly
    from their previous values (symbols ``<name>_prev``) to their current ones.
    ``domain``: the plant's bounds on the measured inputs, and ``0 < dt < RK4_LIMIT/w``.
    """

    name: str
    plant: str
    states: tuple[sp.Symbol, ...]
    state_names: tuple[str, ...]
    state_units: tuple[str, ...]
    measured: tuple[sp.Symbol, ...]
    pressures: tuple[sp.Symbol, ...]
    rhs: tuple[sp.Expr, ...]
    update: tuple[sp.Expr, ...]
    domain: Mapping[sp.Symbol, Bound]


def error_poles(w: float, zeta: float) -> tuple[complex, ...]:
    """The designed error poles of one body: roots of ``(s + w)(s^2 + 2 zeta w s + w^2)``."""
    root = complex(zeta * zeta - 1) ** 0.5
    return (complex(-w), -zeta * w + w * root, -zeta * w - w * root)


def _bodies(plant: Plant) -> list[tuple[sp.Symbol, sp.Symbol]]:
    """(position, velocity) per body: a position-role state whose row is a velocity state."""
    field, roles = plant.field(), dict(zip(plant.states, plant.roles, strict=True))
    out = []
    for s in plant.states:
        if roles[s] in ("position", "piston"):
            v = field[s]
            if not (isinstance(v, sp.Symbol) and roles.get(v) == "velocity"):
                raise DesignError(f"{plant.name}: row of {s} is {v}, not a velocity state")
            out.append((s, v))
    return out


def _accelerations(plant: Plant, bodies: list[tuple[sp.Symbol, sp.Symbol]]) -> sp.Matrix:
    """The velocity rows with Coulomb friction taken out (``sgn`` -> 0), checked linear."""
    field = plant.field()
    rows = [field[v].replace(sp.sign, lambda _a: sp.S.Zero) for _, v in bodies]
    allowed = {q for q, _ in bodies} | {v for _, v in bodies}
    pressures = {s for s, r in zip(plant.states, plant.roles, strict=True) if r == "pressure"}
    for (q, _), row in zip(bodies, rows, strict=True):
        unknown = {s for s in row.free_symbols - allowed - pressures if s.name not in PARAM}
        if unknown:
            raise DesignError(
                f"{plant.name}: momentum row of {q} reads {sorted(map(str, unknown))}"
            )
        m = sym(BODY_MASS[q.name])
        if m in sp.expand(row * m).free_symbols:
            raise DesignError(f"{plant.name}: momentum row of {q} is not a force over {m}")
    return sp.Matrix(rows)


def derive_observer(plant: Plant, name: str) -> Observer:
    """The observer of the module docstring for ``plant`` (a Coulomb-friction plant)."""
    bodies = _bodies(plant)
    q = sp.Matrix([b[0] for b in bodies])
    v = sp.Matrix([b[1] for b in bodies])
    a = _accelerations(plant, bodies)
    Ad, Aq = a.jacobian(v), a.jacobian(q)
    if (set(Ad.free_symbols) | set(Aq.free_symbols)) & (set(q) | set(v) | set(plant.states)):
        raise DesignError(f"{plant.name}: momentum rows not linear in positions and velocities")
    ap = a.subs({s: 0 for s in list(q) + list(v)})
    n = len(bodies)
    eye = sp.eye(n)
    M = sp.diag(*[sym(BODY_MASS[s.name]) for s in q])
    a2, a1, a0 = (1 + 2 * ZETA_OBS) * W_OBS, (1 + 2 * ZETA_OBS) * W_OBS**2, W_OBS**3
    L1 = a2 * eye + Ad
    L2 = a1 * eye + Ad * L1 + Aq
    L3 = a0 * M
    qh = sp.Matrix([sym(f"{s.name}_hat") for s in q])
    vh = sp.Matrix([sym(f"{s.name}_hat") for s in v])
    Fh = sp.Matrix([sym(f"F_{s.name}_hat") for s in q])
    e = q - qh
    dq = vh + L1 * e
    dv = Ad * vh + Aq * qh + ap + M.inv() * Fh + L2 * e
    dF = L3 * e
    states = tuple(qh) + tuple(vh) + tuple(Fh)
    rhs = tuple(sp.Matrix.vstack(dq, dv, dF))
    pressures = tuple(s for s, r in zip(plant.states, plant.roles, strict=True) if r == "pressure")
    units = ("m",) * n + ("m/s",) * n + ("N",) * n
    domain = {s: plant.domain[s] for s in list(q) + list(pressures) if s in plant.domain}
    for s, b in list(domain.items()):
        domain[_previous(s)] = Bound(b.lower, b.upper, b.strict, f"{b.what}, previous sample")
    why = f"sample time 0 < dt < {RK4_LIMIT:g} t_obs (the RK4 update's stability)"
    domain[DT] = Bound(sp.S.Zero, RK4_LIMIT * T_OBS, True, why)
    return Observer(
        name=name, plant=plant.name, states=states, state_names=tuple(s.name for s in states),
        state_units=units, measured=tuple(q), pressures=pressures, rhs=rhs,
        update=_rk4(states, rhs, tuple(q) + pressures), domain=domain,
    )  # fmt: skip


def _previous(s: sp.Symbol) -> sp.Symbol:
    return sym(f"{s.name}_prev")


def _rk4(states: tuple[sp.Symbol, ...], rhs: tuple[sp.Expr, ...],
         inputs: tuple[sp.Symbol, ...]) -> tuple[sp.Expr, ...]:  # fmt: skip
    """One classical RK4 step of ``dt`` of ``states' = rhs``, the ``inputs`` going linearly
    from their previous values (:func:`_previous`) to their current ones."""
    x = sp.Matrix(states)
    f = sp.Matrix(rhs)
    start = {u: _previous(u) for u in inputs}
    middle = {u: (u + _previous(u)) / 2 for u in inputs}

    def at(point: sp.Matrix, inputs_at: dict[sp.Symbol, sp.Expr]) -> sp.Matrix:
        return f.xreplace({**dict(zip(states, point, strict=True)), **inputs_at})

    k1 = at(x, start)
    k2 = at(x + DT / 2 * k1, middle)
    k3 = at(x + DT / 2 * k2, middle)
    k4 = at(x + DT * k3, {})
    return tuple(x + DT / 6 * (k1 + 2 * k2 + 2 * k3 + k4))


def observer_spec(name: str, obs: Observer, params: Parameters | None = None) -> FunctionSpec:
    """``xhat = f(xhat_prev, y_prev, pr_prev, y, pr, dt, p)``: the estimate at this sample
    from the one at the previous sample ``dt`` earlier and both samples' measurements."""
    params = params or Parameters()
    npr = len(obs.pressures)

    def ports(when: str, symbols: tuple[sp.Symbol, ...]) -> tuple[Port, Port]:
        k = len(symbols) - npr
        y = Port(
            "y" + when,
            symbols[:k],
            tuple(s.name for s in symbols[:k]),
            ("m",) * k,
            f"measured positions at the {'previous' if when else 'current'} sample",
        )
        pr = Port("pr" + when, symbols[k:], tuple(s.name for s in symbols[k:]), ("Pa",) * npr,
                  f"measured chamber pressures at the {'previous' if when else 'current'} "
                  "sample")  # fmt: skip
        return y, pr

    now = obs.measured + obs.pressures
    y0, pr0 = ports("_prev", tuple(_previous(s) for s in now))
    y1, pr1 = ports("", now)
    prev = Port("xhat_prev", tuple(_previous(s) for s in obs.states),
                tuple(f"{s}_prev" for s in obs.state_names), obs.state_units,
                "observer state at the previous sample: positions, velocities, disturbance "
                "forces per body")  # fmt: skip
    dt = Port("dt", (DT,), ("dt",), ("s",), "time from the previous sample to this one")
    update = tuple(e.xreplace({s: _previous(s) for s in obs.states}) for e in obs.update)
    xhat = Port("xhat", update, obs.state_names, obs.state_units,
                "observer state at this sample (its velocities are the estimates)")  # fmt: skip
    gains = {T_OBS.name: (1 / (2 * math.pi * DEFAULT_BANDWIDTH), "s"),
             ZETA_OBS.name: (DEFAULT_DAMPING, "1")}  # fmt: skip
    inputs = (prev, y0, pr0, y1, pr1, dt)
    bounds = [e for b in obs.domain.values() for e in (b.lower, b.upper)]
    p, defaults = param_port(order_params([*update, *bounds], [T_OBS, ZETA_OBS]), params,
                             gains)  # fmt: skip
    domain = tuple(
        (port.name, i, obs.domain[s])
        for port in inputs for i, s in enumerate(port.entries) if s in obs.domain
    )  # fmt: skip
    return FunctionSpec(
        name=name, source=f"observer {obs.plant}",
        doc=f"Velocity observer of the {obs.plant} plant: the estimate at this sample.",
        inputs=inputs, outputs=(xhat,), params=p, param_defaults=defaults, domain=domain,
    )  # fmt: skip


OBSERVERS: Mapping[str, Callable[[], Plant]] = {
    "nhm_reduced_observer": partial(reduced_plant, "coulomb"),
    "nhm_observer": partial(nhm_plant, "coulomb"),
}
"""Emitted observer -> the plant its model is derived from. One observer serves every
variant of its mechanics (Coulomb, LuGre, with valve): their momentum rows differ only
in the friction the disturbance state absorbs, and the valve sits in the pressure rows."""


def observer_function_spec(name: str, params: Parameters | None = None) -> FunctionSpec:
    """The spec of an emitted observer of :data:`OBSERVERS` by name."""
    return observer_spec(name, derive_observer(OBSERVERS[name](), name), params)

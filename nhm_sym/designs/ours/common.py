"""What the reduced and the full design of our own share: the design model, modes, limits.

The design model (the field the engine differentiates along) is the plant of eqs.
(1)-(6) at the nominal values of Assumption 1 (``C0i``, ``c0i``) with two changes,
both visible here:

- Coulomb friction ``C_i sgn(y_i')`` is modelled as ``C0i tanh(psi_i/eps_f)``, where
  ``psi_i`` is the *desired* piston velocity, an explicit function of the states and
  the reference. At standstill with a position error the actual velocity is zero but
  the desired one is not, so the compensation pushes through stiction instead of
  vanishing with ``tanh(0)`` (0.11 mm of steady error otherwise, see
  docs/errata.md#what-deriving-and-simulating-the-papers-design-showed).
- Both valve modes are kept (``Max(u, 0)``/``Min(u, 0)`` of the plant): the engine
  derives the last step in the mode ``u >= 0`` and selects the mode by the sign of the
  solution (:class:`~nhm_sym.input_modes.InputModes`), so the law uses the true input gain
  ``d e_last'/du`` of whichever mode the spool is in, never ``1/g93``.

Everything the model leaves out (the deviations ``fC_i``, ``fc_i``, the LuGre bristle
dynamics and Stribeck peak) is covered by signed, projected, sigma-modified estimates
(:func:`bias`) at the steps it enters.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping

import sympy as sp

from ...backstep import Design
from ...errors import DesignError
from ...input_modes import InputModes
from ...plant import P, Plant
from ...robust import Projection, Robust
from ...symbols import NOMINAL, U, Z, sym
from ..gains import Gain

VALVE_MODES: tuple[InputModes, ...] = tuple(
    InputModes(
        u,
        positive={sp.Max(u, 0): u, sp.Min(u, 0): sp.S.Zero},
        negative={sp.Max(u, 0): sp.S.Zero, sp.Min(u, 0): u},
    )
    for u in U
)
"""The two modes of each 4/3 valve: ``u >= 0`` feeds the piston side, ``u < 0`` the rod side."""


def chambers(i: int) -> tuple[sp.Symbol, sp.Symbol]:
    """Pa: cylinder ``i``'s (1 or 2) rod-side and piston-side pressures, ``(p3, p1)`` and
    ``(p4, p2)`` in the state (:data:`nhm_sym.symbols.STATE_NAMES`)."""
    if i not in (1, 2):
        raise DesignError(f"chambers: cylinder i = {i!r} must be 1 or 2")
    return (Z[6], Z[8]) if i == 1 else (Z[7], Z[9])


def design_field(
    plant: Plant, desired_velocity: Mapping[sp.Symbol, sp.Expr], eps_f: sp.Expr
) -> dict[sp.Symbol, sp.Expr]:
    """The design model: nominal ``C0i, c0i``, Coulomb friction on the desired velocity.

    ``desired_velocity`` maps each piston velocity ``y_i'`` to ``psi_i``; ``sgn(y_i')``
    becomes ``tanh(psi_i/eps_f)``. Both valve modes stay (``Max``/``Min``).
    """
    nominal = {P["C1"]: NOMINAL["C01"], P["C2"]: NOMINAL["C02"]}
    nominal |= {P["c1"]: NOMINAL["c01"], P["c2"]: NOMINAL["c02"]}
    friction = {sp.sign(v): sp.tanh(psi / eps_f) for v, psi in desired_velocity.items()}
    return {s: f.xreplace(nominal).xreplace(friction) for s, f in plant.field().items()}


def bias(
    name: str, gain: sp.Expr, regressor: sp.Expr, bound: sp.Expr, layer: sp.Expr, sigma: sp.Expr
) -> Robust:
    """A signed estimate ``theta`` entering as ``theta*regressor`` (integral action), projected.

    Its law is the gradient ``w e regressor / q`` (``q`` = ``gain``), minus
    ``sigma*theta``, projected onto ``[-bound, bound]``.
    """
    return Robust(
        estimate=sym(name),
        adaptation_gain=gain,
        eps=sp.S.One,
        bound=sym(name.replace("hat", "bar")),
        label=name,
        regressor=regressor,
        sigma=sigma,
        center=sp.S.Zero,
        projection=Projection(-bound, bound, layer),
    )


def saturate(design: Design, limit: sp.Expr) -> Design:
    """The design with every input clipped to ``[-limit, limit]`` (the spool stroke).

    ``evaluate=False``: sympy would otherwise try to order ``limit`` against the whole
    law, which takes a minute on the full design and can only fail.
    """
    law = tuple(
        sp.Max(-limit, sp.Min(limit, u, evaluate=False), evaluate=False) for u in design.law
    )
    return dataclasses.replace(design, law=law)


def gain_table(gains: Mapping[str, Gain]) -> dict[str, tuple[float, str]]:
    """``{name: (default, unit)}``, the form :func:`~nhm_sym.emit.spec.controller_spec` takes."""
    return {k: (g.value, g.unit) for k, g in gains.items()}

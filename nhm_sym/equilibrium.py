"""The hold equilibrium: the plant at rest, holding position against its springs (MATH.md 5).

At rest the piston force balances the spring, ``A1 p1 - phi1 A1 p3 = k1 (y1 - x)``,
and the spool must feed the rod side (``x1 < 0``) so that the flow it lets out of
the piston chamber equals what the bypass brings in. With relaxed springs this
gives ``p3 = ps/(1 + phi1)``, ``p1 = phi1 p3`` (26.7 and 53.3 bar at Table II).
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass

import casadi as ca
import numpy as np
import scipy.optimize

from . import generated
from .catalog import function_spec
from .errors import DomainError, GenerationError, ParameterError
from .params import Parameters

EQUILIBRIUM_TOL = 1e-9
"""Relative residual of the pressure rows accepted at the hold point: well below the
integrator's 10 Pa per-state tolerance once scaled by the pressure rates (~1e9 Pa/s)."""


@dataclass(frozen=True)
class Equilibrium:
    """A rest state ``x`` and the spool inputs ``u`` that hold it."""

    x: tuple[float, ...]
    u: tuple[float, ...]
    residual: float


def hold_equilibrium(
    plant: str = "nhm_reduced_plant",
    params: Parameters | None = None,
    position: float = 0.0,
    function: ca.Function | None = None,
    preload: float = 0.0,
) -> Equilibrium:
    """Solve ``f(x, u) = 0`` with all velocities zero and the pistons at ``position``.

    Parameters
    ----------
    plant : str
        An emitted plant name (``nhm_plant``, ``nhm_plant_lugre``, ``nhm_reduced_plant``,
        ``nhm_reduced_plant_lugre``).
    position : float
        m. In the full plant the mass and both pistons sit there with relaxed springs; in
        the reduced plant piston 1 does, its spring loaded against the fixed mass.
    function : casadi.Function, optional
        The plant function; by default the emitted one (``generated.load``). Generation
        passes the one it is about to emit, before ``generated/`` exists.
    preload : float
        N, full plant only: both springs carry ``preload`` with the mass at ``position``
        (pistons at ``position + preload/k1`` and ``position - preload/k2``), the
        internal force a squeeze-controlling design holds at rest.
    """
    params = Parameters() if params is None else params
    if not isinstance(params, Parameters):
        raise ParameterError(f"params must be a Parameters object, got {params!r}")
    if isinstance(position, bool) or not isinstance(position, numbers.Real):
        raise DomainError(f"hold position {position!r} must be a real number of metres")
    entry = generated.entry(plant) if function is None else None
    if entry is not None and not entry["source"].startswith("plant"):
        raise GenerationError(f"{plant!r} is not a plant (its source: {entry['source']})")
    f = generated.load(plant) if function is None else function
    if entry is None:
        spec = function_spec(plant)
        names, n_u = spec.inputs[0].elements, spec.inputs[1].size
        param_names = spec.params.elements
    else:
        names, n_u = tuple(entry["inputs"][0]["elements"]), entry["inputs"][1]["size"]
        param_names = tuple(entry["params"]["elements"])
    if not (isinstance(preload, (int, float)) and math.isfinite(preload)):
        raise ParameterError(f"preload = {preload!r} N must be a finite number")
    offsets = {"y1": preload / params.k1, "y2": -preload / params.k2}
    if preload and "y2" not in names:
        raise ParameterError(f"preload = {preload!r} N needs both cylinders; {plant} has one")
    for name in ("y1", "y2"):
        y = position + offsets[name]
        if name in names and not abs(y) < params.value("y0" + name[1]):
            raise DomainError(
                f"hold position {name} = {y!r} m (position {position!r} m, preload {preload!r} N)"
                f" is outside the stroke +-{params.value('y0' + name[1])} m"
            )
    p = np.array([params.value(n) for n in param_names])  # these parameters, not the defaults
    phi, ps = params.phi1, params.ps
    pressure_idx = [i for i, n in enumerate(names) if n.startswith("p")]
    x = np.zeros(len(names))
    for i, n in enumerate(names):
        if n == "x":
            x[i] = position
        elif n in ("y1", "y2"):
            x[i] = position + offsets[n]
        elif n in ("p3", "p4"):
            x[i] = ps / (1 + phi)
        elif n in ("p1", "p2"):
            x[i] = phi * ps / (1 + phi)
    rows = pressure_idx + [i for i, n in enumerate(names) if n in ("v1", "v2")]
    scale = np.array([params.beta if i in pressure_idx else 1.0 for i in rows])

    def residual(w: np.ndarray) -> np.ndarray:
        xx = x.copy()
        xx[pressure_idx] = w[: len(pressure_idx)] * ps
        u = w[len(pressure_idx) :] * params.xv_max
        return np.asarray(np.asarray(f(xx, u, p)).ravel()[rows] / scale)

    w0 = np.concatenate([x[pressure_idx] / ps, -0.1 * np.ones(n_u)])
    if not np.all(np.isfinite(residual(w0))):
        raise DomainError(f"{plant}: the plant is not finite at rest with these parameters")
    sol = scipy.optimize.least_squares(residual, w0, xtol=1e-15, ftol=1e-15, gtol=1e-15)
    x[pressure_idx] = sol.x[: len(pressure_idx)] * ps
    u = sol.x[len(pressure_idx) :] * params.xv_max
    res = float(np.max(np.abs(residual(sol.x))))
    if not res < EQUILIBRIUM_TOL:  # also catches a NaN residual
        raise DomainError(f"no hold equilibrium of {plant} at {position} m (residual {res:.3g})")
    return Equilibrium(tuple(float(v) for v in x), tuple(float(v) for v in u), res)

"""The model a log is fitted to: the emitted valve plant between samples, and the sensors.

Between two samples the command the log holds is applied as the rig applied it: held
(zero-order hold) over the interval, and the readings of a row are those of ``delay``
samples earlier (docs/your_rig.md#the-log). The plant is the emitted ``*_valve`` function
of the rig's plant (spool as a second-order lag of its command), integrated by classical
RK4 with :func:`substeps` steps a sample (:data:`MAX_STEP` says why that many), on a
state scaled to order one. A reading is the state's position or pressure plus, for a
pressure, its sensor's offset.

The unknowns are scaled too: ``theta = theta0 + scale * q`` with ``scale`` the rig file's
standard deviation of that quantity (or :data:`RELATIVE_SCALE` of its value), so ``q`` is
of order one and the optimiser sees every unknown alike.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import casadi as ca
import numpy as np

from .. import generated
from ..errors import ParameterError
from ..params import NONNEGATIVE, Parameters
from ..rig import Rig, quantities

__all__ = [
    "MAX_STEP",
    "RELATIVE_SCALE",
    "STATE_SCALE",
    "RigModel",
    "plant_function",
    "rig_model",
    "substeps",
]

MAX_STEP = 1.25e-4
"""s: the longest RK4 step. The stiffest mode of the plants is not the oil column's but the
bypass orifice's (``q5 = Cd1 Ad1 sqrt(2/rho) ssqrt(p1 - p3)``): its eigenvalue grows as
``beta (1/V1 + 1/V3) dq5/d(p1 - p3)``, i.e. as ``1/sqrt|p1 - p3|``, without bound as the two
chambers' pressures meet, which they do wherever a rig design holds a piston with both
chambers near its regulated low pressure. RK4 is stable on the real axis to
``h |lambda| <= 2.785``; past it, the step chatters about ``p1 = p3``, the replayed pistons
drift off the loop's by a sizeable part of a position sensor's noise, and the chatter's
derivatives mislead the estimator (a 0.5 ms step made the compact rig's log not converge and
every standard error too small). At this step the chatter is confined to pressure differences
far below the sensors' resolution; tests/test_identify.py measures the replay's error against
the sampled loop's CVODES on both example rigs (well under a tenth of each sensor's noise)."""

RELATIVE_SCALE = 0.2
"""An unknown without an uncertainty in the rig file is scaled by this fraction of its value."""

OFFSET_SCALE = 1.0e5
"""Pa: the scale of a pressure offset without an uncertainty (1 bar)."""

STATE_SCALE: dict[str, float] = {
    "position": 1e-2, "piston": 1e-2, "velocity": 1e-1, "pressure": 1e6, "bristle": 1e-4,
    "spool": 1e-3, "spool_rate": 1.0,
}  # fmt: skip
"""The size of each kind of state (SI), so the scaled state is of order one."""

MEASURED_ROLES: tuple[str, ...] = ("position", "piston", "pressure")
"""The states a rig logs: positions and chamber pressures."""


def plant_function(rig: Rig) -> str:
    """The emitted valve plant of the rig's plant (``full_lugre`` -> ``nhm_plant_lugre_valve``)."""
    plants = generated.manifest()["plants"]
    name = f"{rig.plant}_valve"
    if "lugre" not in rig.plant:
        raise ParameterError(
            f"identify needs a LuGre plant (smooth friction): the rig's plant is {rig.plant!r}; "
            f"set [rig] plant = '{rig.plant}_lugre'".replace("_lugre_lugre", "_lugre")
        )
    return str(plants[name]["function"])


def substeps(rate_Hz: float) -> int:
    """RK4 steps per sample: the fewest that keep each at most :data:`MAX_STEP`."""
    return max(1, math.ceil(1.0 / (rate_Hz * MAX_STEP) - 1e-9))


@dataclass(frozen=True)
class RigModel:
    """A rig's sampled model with its unknowns scaled (see the module docstring).

    ``step(xs, u, q) -> xs``: one sample; ``output(xs, q) -> y``: the readings (SI) of the
    ``measured`` channels; ``x_scale``: SI per scaled state; ``theta0``, ``theta_scale``,
    ``theta_lower``: the unknowns' starting values, scales and lower bounds (SI), by
    ``unknown`` key; ``sigma``: each channel's reading error (noise and quantization).
    """

    rig: Rig
    function: str
    states: tuple[str, ...]
    roles: tuple[str, ...]
    inputs: tuple[str, ...]
    measured: tuple[str, ...]
    unknown: tuple[str, ...]
    theta0: np.ndarray
    theta_scale: np.ndarray
    theta_lower: np.ndarray
    x_scale: np.ndarray
    sigma: np.ndarray
    step: ca.Function
    output: ca.Function

    def theta(self, q: np.ndarray) -> np.ndarray:
        """SI values of the unknowns from their scaled values."""
        out: np.ndarray = self.theta0 + self.theta_scale * np.asarray(q, dtype=float)
        return out

    def q(self, theta: np.ndarray) -> np.ndarray:
        """Scaled values of the unknowns from SI values."""
        out: np.ndarray = (np.asarray(theta, dtype=float) - self.theta0) / self.theta_scale
        return out


def _scale_of(rig: Rig, key: str) -> float:
    u = rig.uncertainty.get(key)
    if u is not None:
        return u.sigma()
    value = rig.value(key)
    return OFFSET_SCALE if key.endswith("_offset_Pa") else RELATIVE_SCALE * abs(value) or 1.0


def _lower_of(key: str, parameter: str | None) -> float:
    if parameter is None:
        return -math.inf
    return 0.0 if parameter in NONNEGATIVE else 1e-12  # a positive parameter stays > 0


def rig_model(rig: Rig, unknown: Sequence[str] | None = None) -> RigModel:
    """The sampled model of ``rig`` with ``unknown`` (default the file's) as its unknowns."""
    keys = tuple(rig.unknown if unknown is None else unknown)
    known = quantities()
    entry = generated.entry(plant_function(rig))
    xport, uport = entry["inputs"][0], entry["inputs"][1]
    states, roles = tuple(xport["elements"]), tuple(xport["roles"])
    pnames = tuple(entry["params"]["elements"])
    for key in keys:
        q = known.get(key)
        if q is None:
            raise ParameterError(f"unknown {key!r} is not a rig quantity; known: {sorted(known)}")
        if q.parameter is not None and q.parameter not in pnames:
            raise ParameterError(f"unknown {key!r}: the plant {entry['name']} has no parameter "
                                 f"{q.parameter!r} (it has {list(pnames)})")  # fmt: skip
    measured = tuple(s for s, r in zip(states, roles, strict=True) if r in MEASURED_ROLES)
    theta0 = np.array([rig.value(k) for k in keys])
    scale = np.array([_scale_of(rig, k) for k in keys])
    lower = np.array([_lower_of(k, known[k].parameter) for k in keys])
    x_scale = np.array([STATE_SCALE[r] for r in roles])
    kinds = ["pressure" if roles[states.index(m)] == "pressure" else "position" for m in measured]
    sigma = np.array([rig.sensor_sigma(k) for k in kinds])
    if np.any(sigma <= 0):
        raise ParameterError("identify weighs readings by their noise: the rig file's sensor "
                             "noise and resolution are all zero")  # fmt: skip
    step, output = _functions(rig, entry, keys, theta0, scale, x_scale, measured, states)
    return RigModel(rig, entry["name"], states, roles, tuple(uport["elements"]), measured, keys,
                    theta0, scale, lower, x_scale, sigma, step, output)  # fmt: skip


def _functions(rig: Rig, entry: dict, keys: Sequence[str], theta0: np.ndarray,
               scale: np.ndarray, x_scale: np.ndarray, measured: Sequence[str],
               states: Sequence[str]) -> tuple[ca.Function, ca.Function]:  # fmt: skip
    f = generated.load(entry["name"])
    known = quantities()
    pnames = list(entry["params"]["elements"])
    nominal = rig.params
    nx, nu = len(states), entry["inputs"][1]["size"]
    xs, u, q = ca.SX.sym("xs", nx), ca.SX.sym("u", nu), ca.SX.sym("q", len(keys))
    theta = ca.DM(theta0) + ca.DM(scale) * q
    p = [ca.SX(_physical(nominal, n)) for n in pnames]
    offsets = {c: ca.SX(v) for c, v in rig.offsets.items()}
    for i, key in enumerate(keys):
        qty = known[key]
        if qty.channel is not None:
            offsets[qty.channel] = theta[i]
        else:
            p[pnames.index(str(qty.parameter))] = theta[i]
    pv = ca.vertcat(*p)
    S = ca.DM(x_scale)
    n_sub = substeps(rig.rate_Hz)
    h = 1.0 / (rig.rate_Hz * n_sub)

    def rhs(z: ca.SX) -> ca.SX:
        return f(z * S, u, pv) / S

    z = xs
    for _ in range(n_sub):
        k1 = rhs(z)
        k2 = rhs(z + 0.5 * h * k1)
        k3 = rhs(z + 0.5 * h * k2)
        k4 = rhs(z + h * k3)
        z = z + (h / 6.0) * (k1 + 2 * k2 + 2 * k3 + k4)
    step = ca.Function("rig_step", [xs, u, q], [z], ["xs", "u", "q"], ["xs_next"])
    y = []
    for m in measured:
        v = xs[list(states).index(m)] * float(x_scale[list(states).index(m)])
        y.append(v + offsets.get(m, 0.0))
    output = ca.Function("rig_output", [xs, q], [ca.vertcat(*y)], ["xs", "q"], ["y"])
    return step, output


def _physical(params: Parameters, name: str) -> float:
    return params.value(name)

"""Seeded random points inside the model's physical domain, for checks and fuzzing.

Pistons stay inside 90 % of their stroke, pressures inside (2 %, 98 %) of supply,
spools (commands and, in the valve plants,
positions) span both valve modes. Every caller passes its own ``numpy`` generator, so
each check is reproducible.
"""

from __future__ import annotations

import numpy as np

from ..emit.spec import FunctionSpec, Port
from ..params import Parameters

STROKE_FRACTION = 0.9
"""Pistons sampled in |y| < 0.9 y0: away from the end-stop singularity of the chamber volume."""
PRESSURE_MARGIN = 0.02
"""Pressures sampled in (0.02 ps, 0.98 ps): inside (0, ps), away from the sqrt(p) kinks."""


OBSERVER_FORCE = 200.0
"""N: an observer's disturbance force sampled in +-200 N, a few times the Coulomb level."""
OBSERVER_DT = 1e-3
"""s: an observer's sample time, sampled in (0.1, 1) of the rig's 1 ms period (inside the
RK4 bound 2 t_obs of the default bandwidth)."""


def _element(name: str, unit: str, rng: np.random.Generator, params: Parameters) -> float:
    if name.endswith("_prev"):  # an observer's previous sample: as the current one
        return _element(name[: -len("_prev")], unit, rng, params)
    if name.endswith("_hat"):  # an observer's estimate: as the state it estimates
        base = name[: -len("_hat")]
        if base.startswith("F_"):
            return float(rng.uniform(-1, 1) * OBSERVER_FORCE)
        return _element(base, unit, rng, params)
    if name == "dt":
        return float(rng.uniform(0.1, 1) * OBSERVER_DT)
    if name in ("y1", "y2"):
        return float(rng.uniform(-1, 1) * STROKE_FRACTION * params.value("y0" + name[1]))
    if name == "x":
        return float(rng.uniform(-0.05, 0.05))
    if unit == "Pa":
        return float(rng.uniform(PRESSURE_MARGIN, 1 - PRESSURE_MARGIN) * params.ps)
    if name in ("s1", "s2"):  # bristle deflection, at most the stiction level over sigma0
        c = params.value("C" + name[1])
        return float(rng.uniform(-1, 1) * params.Fs_ratio * c / params.sigma0)
    if unit == "m/s":
        return float(rng.uniform(-0.2, 0.2))
    if name.startswith(("u", "xv")):  # spool commands and (valve plants) spool positions
        return float(rng.uniform(-1, 1) * params.xv_max)
    raise ValueError(f"no sampling range for element {name!r} [{unit}]")


def _reference(port: Port, rng: np.random.Generator) -> np.ndarray:
    # r within +-50 mm, its derivatives of the size a filtered 10 mm step reaches (a = 20 rad/s)
    scale = np.array([0.05] + [0.01 * 20.0**i for i in range(1, port.size)])
    return np.asarray(rng.uniform(-1, 1, port.size) * scale)


FLOW_BIAS = 0.02
"""m/s: a flow-bias estimate (unit m/s, signed) sampled in +-FLOW_BIAS, the size +-50 %
leakage reaches at 40 bar (the rig designs' Qhat)."""


def _estimates(port: Port, rng: np.random.Generator) -> np.ndarray:
    if port.units and all(u == "m/s" for u in port.units):
        return rng.uniform(-FLOW_BIAS, FLOW_BIAS, port.size)
    # estimates bound error rates: m/s^2 for velocity steps, Pa/s for pressure steps
    pressure_like = np.array([i % 3 == 2 or port.size == 2 and i == 1 for i in range(port.size)])
    return rng.uniform(0, 1, port.size) * np.where(pressure_like, 1e5, 1.0)


def random_inputs(
    spec: FunctionSpec, rng: np.random.Generator, params: Parameters | None = None
) -> list[np.ndarray]:
    """One in-domain value for every input of ``spec`` (``p`` at its defaults)."""
    params = params or Parameters()
    out = []
    for port in spec.inputs:
        if port.name == "r":
            out.append(_reference(port, rng))
        elif port.name == "dhat":
            out.append(_estimates(port, rng))
        else:
            out.append(
                np.array(
                    [
                        _element(n, un, rng, params)
                        for n, un in zip(port.elements, port.units, strict=True)
                    ]
                )
            )
    out.append(np.array(spec.param_defaults, dtype=float))
    return out

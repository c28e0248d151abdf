"""The one-step map at an operating point: its drift, its Jacobian, its poles and margins.

A point (:class:`Point`) is the map's state and the reference there. :func:`residual` is the
map's scaled one-sample drift there (zero at a fixed point); :func:`linearise` its Jacobian
(:class:`Linear`: ``A`` of the closed loop, ``B`` of the commands, ``K`` of the law, by
CasADi's AD through CVODES' sensitivities). The poles and margins are computed on the
states over their scales (a balanced matrix) and judged by :mod:`.stability`. Where the
points come from (the hold, settled by Newton; a time of a run) is :mod:`.linear`.
"""

from __future__ import annotations

import contextlib
import io
import math
import sys
from dataclasses import dataclass

import casadi as ca
import control
import numpy as np

from .. import checked
from ..errors import SimulationError
from ..manifest import function_info
from ..params import Parameters
from ..sim.arguments import vector
from .loopmap import INTEGRATOR_TOL, SampledLoop
from .stability import (
    Margins,
    broken_loop,
    loop_margins,
    matrix_radius_tolerance,
    within_unit_circle,
)

__all__ = [
    "Linear",
    "Point",
    "Pole",
    "check_point",
    "linearise",
    "loop_transfer",
    "margins",
    "poles",
    "radius_tolerance",
    "residual",
    "spectral_radius",
]


@dataclass(frozen=True)
class Point:
    """An operating point of a sampled loop: its state ``s`` and the reference ``r``."""

    s: np.ndarray
    r: np.ndarray
    label: str


@dataclass(frozen=True)
class Linear:
    """``s+ = A s + B w`` with ``w`` added to the commands; ``K = d law / d s``; physical units."""

    loop: SampledLoop
    point: Point
    A: np.ndarray
    B: np.ndarray
    K: np.ndarray

    @property
    def stable(self) -> bool:
        """No pole outside the unit circle by more than rounding (:func:`radius_tolerance`)."""
        return within_unit_circle(spectral_radius(self), radius_tolerance(self))


@dataclass(frozen=True)
class Pole:
    """A discrete pole ``z`` and its continuous equivalent ``ln(z) / T``: ``frequency`` (Hz),
    ``damping`` (1); for ``z = 0`` (pure delay) the frequency is infinite, damping 1."""

    z: complex
    frequency: float
    damping: float

    @property
    def magnitude(self) -> float:
        return abs(self.z)


def residual(loop: SampledLoop, point: Point) -> np.ndarray:
    """``(step(s) - s) / scale``: zero where the point is a fixed point of the map."""
    s_next = _call(loop, point, loop.step, point.s, np.zeros(len(loop.commands)), point.r)[
        0
    ].ravel()
    out: np.ndarray = (s_next - point.s) / loop.scale
    return out


def linearise(loop: SampledLoop, point: Point) -> Linear:
    """The Jacobian of the one-step map at ``point`` (CasADi AD through CVODES' sensitivities)."""
    s, w, r = (ca.MX.sym(n, loop.step.size1_in(i)) for i, n in enumerate(("s", "w", "r")))
    out = loop.step(s, w, r)
    jac = ca.Function(
        "nhm_sampled_jac",
        [s, w, r],
        [ca.jacobian(out, s), ca.jacobian(out, w), ca.jacobian(loop.law(s, r), s)],
    )
    w0 = np.zeros(len(loop.commands))
    A, B, K = _call(loop, point, jac, point.s, w0, point.r)
    return Linear(loop, point, A, B, K)


def check_point(loop: SampledLoop, point: Point) -> None:
    """A DomainError or ShapeError naming the element if ``point`` is not a finite state
    of the loop with the plant inside its domain (what the emitted plant checks)."""
    vector("s", list(point.s), len(loop.names), loop.names)
    vector("r", list(point.r), loop.n_reference, tuple(f"r_d{i}" for i in range(loop.n_reference)))
    u = np.zeros(len(loop.commands))
    n = function_info(loop.plant_function).inputs[0].size  # the valve twin has the spools too
    checked.check_inputs(loop.plant_function, [point.s[:n], u, loop.plant_params])


def _call(loop: SampledLoop, point: Point, f: ca.Function, *args: np.ndarray) -> list[np.ndarray]:
    """``f(*args)`` as arrays; CVODES failing over the sample (a point outside the plant's
    domain, a run that left it) as a SimulationError naming the point and CVODES' reason.
    What the call prints to stderr is passed on if it succeeds and dropped if it fails."""
    check_point(loop, point)
    # On a failed call CasADi prints the inputs of every function it was inside (pages of
    # matrices) through Python's stderr before it raises, and CVODES its reason first; the
    # reason goes into the error, which the callers catch and report (a Newton rest
    # stops there), and the pages are dropped
    printed = io.StringIO()
    try:
        with contextlib.redirect_stderr(printed):
            out = f(*args)
    except RuntimeError as err:
        said = printed.getvalue().strip().splitlines()
        reason = f"{said[0]}; " if said and not said[0].startswith("Function ") else ""
        raise SimulationError(
            f"{loop.design} at {point.label}: integrating the plant over one sample of "
            f"{loop.sampling.period:g} s failed ({reason}{str(err).splitlines()[-1]})"
        ) from None
    sys.stderr.write(printed.getvalue())
    outs = out if isinstance(out, (list, tuple)) else [out]
    return [np.array(m) for m in outs]


def _scaled(lin: Linear) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``A, B, K`` on states over their scales and commands over the stroke: same poles and
    loop transfers, a balanced matrix for the eigenvalue and margin computations."""
    d = lin.loop.scale
    c = Parameters().xv_max
    return (lin.A * d[None, :] / d[:, None], lin.B * c / d[:, None], lin.K * d[None, :] / c)


def spectral_radius(lin: Linear) -> float:
    """The largest pole modulus, computed on the scaled ``A`` (as computed: a pole on the
    unit circle may come out a few hundred ulps either side of 1, :func:`radius_tolerance`)."""
    return float(np.max(np.abs(np.linalg.eigvals(_scaled(lin)[0]))))


def radius_tolerance(lin: Linear) -> float:
    """:func:`~.stability.matrix_radius_tolerance` of the scaled ``A`` whose poles
    :func:`spectral_radius` reads, its entries CVODES' sensitivities
    (:data:`~.loopmap.INTEGRATOR_TOL`): a loop is stable if its radius is at most ``1`` plus
    this."""
    return matrix_radius_tolerance(_scaled(lin)[0], INTEGRATOR_TOL)


def poles(lin: Linear) -> list[Pole]:
    """The closed loop's discrete poles, slowest (largest ``|z|``) first."""
    T = lin.loop.sampling.period
    out = []
    for z in np.linalg.eigvals(_scaled(lin)[0]):
        if abs(z) == 0.0:
            out.append(Pole(complex(z), math.inf, 1.0))
            continue
        lam = np.log(complex(z)) / T
        f = abs(lam) / (2 * math.pi)
        out.append(Pole(complex(z), f, -lam.real / abs(lam) if abs(lam) > 0 else 1.0))
    return sorted(out, key=lambda p: (-p.magnitude, p.frequency, p.z.imag))


def loop_transfer(lin: Linear, i: int) -> control.StateSpace:
    """``L_i``: broken at command ``i``, the other loops closed (see
    :func:`~.stability.broken_loop`)."""
    A, B, K = _scaled(lin)
    return broken_loop(A, B, K, i, lin.loop.sampling.period)


def margins(lin: Linear) -> list[Margins]:
    """Each loop's margins at the linearisation, in command order."""
    A, B, K = _scaled(lin)
    return loop_margins(A, B, K, lin.loop.sampling.period, lin.loop.commands)

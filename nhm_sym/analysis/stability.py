"""Stability of a discrete linear loop given as matrices: the verdict and each loop's margins.

A computed spectral radius counts as stable up to its rounding
(:func:`matrix_radius_tolerance`, :func:`within_unit_circle`, the one place the criterion
is written); a loop ``s+ = A s + B w`` closed through ``u = K s`` is broken at one input
(:func:`broken_loop`) and its gain, phase and stability margins read off its frequency
response (:func:`loop_margins`). Only matrices come in, so that any loop is judged the
same way: the sampled loop's linearisation (:mod:`.jacobian`) hands in its scaled
``A, B, K``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import control
import numpy as np

from ..errors import DomainError

__all__ = [
    "MARGIN_F_LOW",
    "MARGIN_POINTS",
    "RADIUS_ROUNDING",
    "Margins",
    "broken_loop",
    "loop_margins",
    "margin_grid",
    "matrix_radius_tolerance",
    "within_unit_circle",
]

RADIUS_ROUNDING = 1.0
"""Multiple of ``(n eps + d) ||A||_2`` (``n`` states, the scaled ``A``, ``d`` the relative
accuracy of its entries) by which a computed pole's modulus may exceed 1 and still count as
not unstable (:func:`~.jacobian.radius_tolerance`). The loops have structurally marginal modes (a
LuGre bristle at rest, a position the hold does not pin), exactly on the unit circle, which
the computation places at 1 within its errors, on either side. The computed poles are the
exact ones of ``A + E``: ``E`` holds the Jacobian's own error (CVODES' sensitivities at
:data:`~.loopmap.INTEGRATOR_TOL` on the scaled states, ``d``) and the QR algorithm's
backward error (a modest multiple of ``eps ||A||_2`` growing with ``n``; ``n`` is the usual
bound), and moves a pole of condition number ``c`` by at most ``c ||E||_2``. A mode on the
circle of modest ``c`` lands within the tolerance, while a pole that grows by ``1e-9`` a
sample lies beyond it unless ``||A||_2`` is in the hundreds."""

MARGIN_F_LOW = 0.1
"""Hz, the low end of the margin grid: below the reference filter and every loop's
bandwidth; lower, near-cancelled estimate modes at ``z ~ 1`` add phase crossings at
gains of 1e-7 that say nothing about the loop."""

MARGIN_POINTS = 6000
"""Grid points up to Nyquist: fine enough that interpolated crossovers move by less
than the last printed digit."""


@dataclass(frozen=True)
class Margins:
    """One loop's margins (python-control's ``stability_margins`` of ``L_i``): gain margin
    (1, inf when the phase never crosses -180 deg), phase margin (deg), stability margin
    (least distance of ``L_i`` to -1) and their crossover frequencies (Hz)."""

    command: str
    gain: float
    phase: float
    stability: float
    f_phase_crossover: float
    f_gain_crossover: float


def matrix_radius_tolerance(a: np.ndarray, accuracy: float = 0.0) -> float:
    """:data:`RADIUS_ROUNDING` ``* (n eps + accuracy) ||a||_2`` of a square matrix ``a`` whose
    entries carry a relative error ``accuracy`` (>= 0; 0: exact, only the eigenvalue
    solver's rounding): how far above 1 the computed modulus of a pole on the unit circle
    may come."""
    m = np.asarray(a, dtype=float)
    if m.ndim != 2 or m.shape[0] != m.shape[1] or m.shape[0] == 0:
        raise DomainError(f"radius tolerance: need a square matrix, got shape {m.shape}")
    if not (math.isfinite(accuracy) and accuracy >= 0):
        raise DomainError(f"radius tolerance: accuracy = {accuracy!r} must be >= 0")
    size = m.shape[0] * np.finfo(float).eps + accuracy
    return float(RADIUS_ROUNDING * size * np.linalg.norm(m, 2))


def within_unit_circle(radius: float, tol: float) -> bool:
    """Whether a computed spectral radius counts as stable: at most ``1`` plus its rounding
    ``tol`` (:func:`~.jacobian.radius_tolerance`); the one place the criterion is written."""
    return radius <= 1.0 + tol


def broken_loop(
    A: np.ndarray, B: np.ndarray, K: np.ndarray, i: int, dt: float
) -> control.StateSpace:
    """The loop transfer of ``s+ = A s + B w`` (``A`` closed through ``w = 0``, ``u = K s``)
    broken at input ``i``: negative-feedback sign, so closing ``w_i = -L_i w_i`` gives back
    ``A``; the other inputs stay closed."""
    bi, ki = B[:, [i]], K[[i], :]
    return control.StateSpace(A - bi @ ki, bi, -ki, np.zeros((1, 1)), dt)


def margin_grid(dt: float) -> np.ndarray:
    """rad/s: ``MARGIN_POINTS`` log-spaced from ``MARGIN_F_LOW`` to just below Nyquist."""
    f = np.logspace(math.log10(MARGIN_F_LOW), math.log10(0.4999 / dt), MARGIN_POINTS)
    return 2 * math.pi * f


def loop_margins(
    A: np.ndarray, B: np.ndarray, K: np.ndarray, dt: float, commands: tuple[str, ...]
) -> list[Margins]:
    """Each loop's margins: python-control's ``stability_margins`` of the frequency
    response of ``L_i`` on :func:`margin_grid` (its polynomial method loses the loops of
    a few tens of states to rounding)."""
    out = []
    w = margin_grid(dt)
    for i, name in enumerate(commands):
        frd = control.frd(broken_loop(A, B, K, i, dt), w)
        gm, pm, sm, wpc, wgc, _ = control.stability_margins(frd)
        two_pi = 2 * math.pi
        out.append(
            Margins(name, float(gm), float(pm), float(sm), float(wpc) / two_pi, float(wgc) / two_pi)
        )
    return out

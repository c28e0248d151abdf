"""A second implementation of the controllers' discrete update, in numpy and CasADi.

:class:`ReferenceController` does what ``<prefix>_step`` does, written independently of
the C: the law through its emitted CasADi function, the reference filter's transition
from ``scipy.linalg.expm`` of the companion matrix (not the C's closed form), the bounds
from the manifest's estimate bounds (not the C's expressions), the same rules for the
update order, the projection and the anti-windup. It is the reference the C is checked
against sample by sample.

:class:`HeldPlant` is a plant between samples: CasADi's CVODES over one sample with
the spool held, for closed-loop runs of a sampled controller.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import scipy.linalg

from . import generated, manifest
from .errors import DomainError, ParameterError
from .params import Parameters
from .sim.sampled.interval import held_input_cvodes

__all__ = ["ReferenceController", "HeldPlant", "companion", "estimate_bounds"]

PLANT_RTOL = 1e-8
"""CVODES relative tolerance between samples. Two controllers compared on one run read the
same measurements, so the plant's accuracy does not enter their difference; it enters the
step metrics, where 1e-8 of a 10 mm step is 0.1 nm against a 10 um target."""
PLANT_ATOL = 1e-12
"""CVODES absolute tolerance (one for all states): 1 pm of position, 1e-12 of a pressure's
scale; the relative tolerance governs pressures and velocities."""


def companion(order: int, rate: float) -> np.ndarray:
    """The companion matrix of ``(s + rate)^order``: ``x' = A x`` for ``x = (e, e', ...)``."""
    a = np.zeros((order, order))
    a[:-1, 1:] = np.eye(order - 1)
    a[-1, :] = [-math.comb(order, k) * rate ** (order - k) for k in range(order)]
    return a


def estimate_bounds(design: str, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(lower, upper)`` of the estimates of ``design`` at parameter vector ``p``.

    Signed estimates (ours): ``+-`` the parameter the manifest's ``estimate_bounds`` names
    (tests check those names against the derived projections). The paper's: ``[0, inf)``.
    """
    d = manifest.designs()[design]
    info = manifest.function_info(d.controller)
    names = info.input("dhat").elements
    if d.bounds:
        return np.zeros(len(names)), np.full(len(names), np.inf)
    values = dict(zip(info.params.elements, p, strict=True))
    upper = np.array([values[d.estimate_bounds[n]] for n in names])
    return -upper, upper


class ReferenceController:
    """The update of ``<prefix>_step`` at ``dt``, starting at rest at ``y0``."""

    def __init__(self, design: str, dt: float, p: np.ndarray, rate: float, y0: np.ndarray):
        self.design = design
        self.law = generated.load(manifest.designs()[design].controller)
        info = manifest.function_info(manifest.designs()[design].controller)
        self.p = np.asarray(p, dtype=float)
        n = info.input("r").size
        self.phi = scipy.linalg.expm(companion(n, rate) * dt)
        self.lower, self.upper = estimate_bounds(design, self.p)
        params = dict(zip(info.params.elements, self.p, strict=True))
        # our laws clip the spools to the stroke; the paper's have no limit
        self.u_max = params["xv_max"] if not manifest.designs()[design].bounds else np.inf
        self.dt = dt
        self.ref = np.zeros(n)
        self.ref[0] = y0[0]
        self.dhat = np.zeros(info.input("dhat").size)
        self.u = np.zeros(info.output("u").size)
        self.e = np.zeros(info.output("e").size)
        """The law's errors at the last step (what the C does not return)."""

    def step(self, y: np.ndarray, setpoint: float) -> np.ndarray:
        """The command for ``y``; advances the estimates and the reference."""
        u, rate, e = (np.array(v, dtype=float).reshape(-1) for v in
                      self.law(y, self.ref, self.dhat, self.p))  # fmt: skip
        if not np.all(np.isfinite(u)):
            raise DomainError(f"{self.design}: the law gave u = {u}")
        if np.any(np.abs(u) >= self.u_max):
            new = self.dhat.copy()
        else:
            new = np.clip(self.dhat + self.dt * rate, self.lower, self.upper)
        dev = self.ref.copy()
        dev[0] -= setpoint
        self.ref = self.phi @ dev
        self.ref[0] += setpoint
        self.dhat = new
        self.u, self.e = u, e
        return u


@dataclass
class HeldPlant:
    """``plant`` (an emitted plant name) held at a spool over each ``dt``, from ``x0``.

    ``params`` are the plant's actual parameters (perturbed as the run wants); the spool
    the plant sees is clipped to ``+-spool_limit`` as the valve's stroke does.
    """

    plant: str
    params: Parameters
    dt: float
    x0: Sequence[float]
    spool_limit: float

    def __post_init__(self) -> None:
        info = manifest.function_info(self.plant)
        self.names = info.inputs[0].elements
        self.pp = manifest.param_vector(info, self.params)
        opts = {"reltol": PLANT_RTOL, "abstol": PLANT_ATOL, "show_eval_warnings": False}
        self._F = held_input_cvodes(info, "F", opts, period=self.dt)
        self.x = np.array(self.x0, dtype=float)
        if self.x.size != len(self.names):
            raise ParameterError(f"{self.plant}: x0 needs {len(self.names)} values")

    def measure(self, names: Sequence[str]) -> np.ndarray:
        """The current state's elements ``names`` (a law's state vector)."""
        return np.array([self.x[self.names.index(n)] for n in names])

    def advance(self, u: np.ndarray) -> np.ndarray:
        """Integrate one sample with the spool held at ``u`` (clipped to the stroke)."""
        held = np.clip(np.asarray(u, dtype=float), -self.spool_limit, self.spool_limit)
        out = self._F(x0=self.x, p=np.concatenate([held, self.pp]))
        self.x = np.array(out["xf"], dtype=float).reshape(-1)
        return self.x

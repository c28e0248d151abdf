"""The closed loop as one CasADi function of ``(t, X)``: reference, controller, plant.

The adaptive estimates are integrated states after the plant's. :class:`Evaluator`
calls such a function through CasADi's buffer interface (numpy in, numpy out).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np

from ...manifest import FunctionInfo, load_function
from ...signals import ReferenceSignal

__all__ = ["Evaluator", "Loop", "assemble"]


@dataclass(frozen=True)
class Loop:
    """The assembled closed loop ``X' = mask * F(t, X, pp, pc)`` and its outputs."""

    names: tuple[str, ...]
    units: tuple[str, ...]
    n_plant: int
    rhs: ca.Function
    jac: ca.Function
    outputs: ca.Function
    output_names: Mapping[str, tuple[str, ...]]
    output_units: Mapping[str, tuple[str, ...]]


def assemble(
    plant: FunctionInfo,
    controller: FunctionInfo | None,
    virtual: FunctionInfo | None,
    reference: ReferenceSignal,
    pv: np.ndarray,
    spool_limit: float | None = None,
) -> Loop:
    """Compose plant and controller into one function of ``(t, X, pp, pc, mask)``.

    ``pc`` is the controller's ``p`` vector, or the held spool in open loop. MX
    composition then ``expand()`` gives a flat SX function whatever the loaded type.
    ``spool_limit`` (m) saturates the spool the plant sees, as the valve's stroke does.
    """
    x_port = plant.inputs[0]
    n_plant = x_port.size
    est: tuple[str, ...] = ()
    n_ref = 0
    if controller is not None:
        est = controller.input("dhat").elements
        n_ref = controller.input("r").size - 1
    nX = n_plant + len(est)
    fp = load_function(plant.name)
    t = ca.MX.sym("t")
    X = ca.MX.sym("X", nX)
    pp = ca.MX.sym("pp", plant.params.size)
    mask = ca.MX.sym("mask", nX)
    x = X[:n_plant]
    if controller is None:
        pc = ca.MX.sym("pc", plant.inputs[1].size)
        u = pc
        dd = ca.MX(0, 1)
        r = reference.casadi(t, 0)
        e = ca.MX(0, 1)
        xd = ca.MX(0, 1)
    else:
        fc = load_function(controller.name)
        pc = ca.MX.sym("pc", controller.params.size)
        measured = [
            x_port.elements.index(n) for n in controller.input(controller.inputs[0].name).elements
        ]
        xm = ca.vertcat(*[x[i] for i in measured])
        r = reference.casadi(t, n_ref)
        dhat = X[n_plant:]
        u, dd, e = fc(xm, r, dhat, pc)
        if virtual is not None:
            xd = load_function(virtual.name)(xm, r, dhat, ca.DM(pv))
        else:
            xd = ca.MX(0, 1)
    if spool_limit is not None:
        u = ca.fmin(ca.fmax(u, -spool_limit), spool_limit)
    xdot = fp(x, u, pp)
    F = mask * ca.vertcat(xdot, dd)
    args = [t, X, pp, pc, mask]
    rhs = ca.Function("nhm_closed_loop", args, [F]).expand()
    jac = ca.Function("nhm_closed_loop_jac", args, [ca.densify(ca.jacobian(F, X))]).expand()
    outputs = ca.Function("nhm_closed_loop_out", [t, X, pp, pc], [r, u, e, xd]).expand()
    names = x_port.elements + est
    units = x_port.units + tuple(_estimate_unit(controller, n) for n in est)
    ref_names = tuple(f"r_d{i}" for i in range(n_ref + 1))
    ref_units = tuple("m" if i == 0 else f"m/s^{i}" for i in range(n_ref + 1))
    out_names: dict[str, tuple[str, ...]] = {
        "reference": ref_names,
        "inputs": plant.inputs[1].elements,
        "errors": controller.output("e").elements if controller else (),
        "virtual": virtual.output("xd").elements if virtual else (),
    }
    out_units: dict[str, tuple[str, ...]] = {
        "reference": ref_units,
        "inputs": plant.inputs[1].units,
        "errors": controller.output("e").units if controller else (),
        "virtual": virtual.output("xd").units if virtual else (),
    }
    return Loop(names, units, n_plant, rhs, jac, outputs,
                 out_names, out_units)  # fmt: skip


def _estimate_unit(controller: FunctionInfo | None, name: str) -> str:
    assert controller is not None
    port = controller.input("dhat")
    return port.units[port.elements.index(name)]


class Evaluator:
    """Calls a CasADi function through its buffer: numpy in, numpy out, no per-call allocation."""

    def __init__(self, f: ca.Function, fixed: Sequence[np.ndarray]) -> None:
        buf: Any  # casadi's stub wants a byte size the binding does not take
        buf, self._eval = f.buffer()
        self._buf = buf
        self._t = np.zeros(1)
        self._x = np.zeros(f.size1_in(1))
        self._fixed = [np.ascontiguousarray(a, dtype=float) for a in fixed]
        for i, a in enumerate([self._t, self._x, *self._fixed]):
            self._buf.set_arg(i, a.data)
        self._out = np.zeros(f.nnz_out(0))
        self._buf.set_res(0, self._out.data)
        self.calls = 0

    def __call__(self, t: float, x: np.ndarray) -> np.ndarray:
        self._t[0] = t
        self._x[:] = x
        self._eval()
        self.calls += 1
        return self._out.copy()

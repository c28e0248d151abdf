"""Where a run starts: the plant's initial state, the controller's ``p`` (or the held
spool, open loop) and the initial estimates, and whether a design fits a plant."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from .. import equilibrium
from ..errors import DesignError, DomainError, ParameterError
from ..manifest import FunctionInfo, param_vector
from ..params import Parameters
from .arguments import vector

__all__ = ["check_compatible", "initial", "integration_mask"]


def initial(
    pinfo: FunctionInfo, cinfo: FunctionInfo | None, actual: Parameters, nominal: Parameters,
    position: float, x0: Sequence[float] | None, dhat0: Sequence[float] | None,
    spool: Sequence[float] | None, gains: Mapping[str, float] | None, bounds: bool,
    preload_param: str | None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:  # fmt: skip
    """Initial plant state, the ``pc`` vector (controller parameters or held spool), estimates.

    The default initial state is the *plant's* hold equilibrium (its actual leakage),
    the rest state a machine would be in before the run starts; for a law that holds an
    internal preload (its design's start rule names the parameter, N, in
    ``preload_param``) the springs already carry it, so the run does not start with a
    step in the squeeze set point.
    """
    x_port, u_port = pinfo.inputs[0], pinfo.inputs[1]
    hold, pc = None, None
    if x0 is None or (cinfo is None and spool is None):
        preload = 0.0
        if cinfo is not None and preload_param is not None:
            pc = param_vector(cinfo, nominal, gains)  # built once: returned below too
            preload = float(pc[cinfo.params.elements.index(preload_param)])
        hold = equilibrium.hold_equilibrium(pinfo.name, actual, position, preload=preload)
    if x0 is not None:
        x_init = vector("x0", x0, x_port.size, x_port.elements)
    else:
        assert hold is not None
        x_init = np.array(hold.x, dtype=float)
    if cinfo is None:
        if dhat0 is not None:
            raise ParameterError("dhat0 is given but there is no design (open loop)")
        if gains:
            raise ParameterError("gains are given but there is no design (open loop)")
        if spool is None:
            assert hold is not None
            return x_init, np.array(hold.u, dtype=float), np.zeros(0)
        u = vector("spool", spool, u_port.size, u_port.elements)
        for i, v in enumerate(u):
            if abs(v) > nominal.xv_max:
                raise DomainError(
                    f"spool[{i}] ({u_port.elements[i]}) = {v!r} m exceeds the stroke "
                    f"xv_max = {nominal.xv_max} m"
                )
        return x_init, u, np.zeros(0)
    if spool is not None:
        raise ParameterError("spool is only for open loop (design=None)")
    est = cinfo.input("dhat")
    d_init = np.zeros(est.size) if dhat0 is None else vector("dhat0", dhat0, est.size, est.elements)
    for i, v in enumerate(d_init if bounds else ()):
        if v < 0:
            raise DomainError(
                f"dhat0[{i}] ({est.elements[i]}) = {v!r} must be >= 0: it bounds |Delta|"
            )
    return x_init, param_vector(cinfo, nominal, gains) if pc is None else pc, d_init


def integration_mask(
    pinfo: FunctionInfo, size: int, frozen: Sequence[str], adaptive: bool
) -> np.ndarray:
    """1 for integrated elements, 0 for frozen ones (named states; estimates if not adaptive).

    ``size``: of the integrated vector, the plant's states then the estimates."""
    names = pinfo.inputs[0].elements
    mask = np.ones(size)
    if isinstance(frozen, str):
        raise ParameterError(f"frozen = {frozen!r} must be a sequence of state names")
    for n in frozen:
        if n not in names:
            raise ParameterError(f"frozen state {n!r} is not a state of {pinfo.name}: {names}")
        mask[names.index(n)] = 0.0
    if not adaptive:
        mask[len(names) :] = 0.0
    return mask


def check_compatible(design: str, c: FunctionInfo, p: FunctionInfo) -> None:
    measured = c.inputs[0].elements
    missing = [n for n in measured if n not in p.inputs[0].elements]
    if missing:
        raise DesignError(
            f"design {design!r} measures {list(measured)}; plant {p.name} has no {missing}"
        )
    if c.output("u").size != p.inputs[1].size:
        raise DesignError(
            f"design {design!r} drives {list(c.output('u').elements)}; plant {p.name} takes "
            f"{list(p.inputs[1].elements)}"
        )

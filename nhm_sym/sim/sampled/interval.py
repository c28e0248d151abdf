"""The plant over one sample with its command held: the one CVODES integrator of that kind.

The Python sampled loop (:mod:`.loop`), the compiled one
(:mod:`nhm_sym.sim.compiled.sampled_function`), the linearised sampled loop
(:mod:`nhm_sym.analysis.loopmap`) and the plant of a discrete controller's reference runs
(:class:`nhm_sym.controller_ref.HeldPlant`) all integrate ``x' = f(x, u, pp)`` over one
sample with ``u`` held. :func:`held_input_cvodes` builds that integrator; the callers differ
only in what is a parameter of the call and what is built in, which its arguments say.

The state may be scaled (``x = xs * scale``, the per-state absolute tolerances of
:func:`nhm_sym.sim.events.absolute_tolerances`, so CVODES runs with ``abstol`` 1 on the
scaled state) and masked (frozen states and estimates); then time runs over ``[0, 1]``
and the right-hand side is multiplied by the interval ``h``: one integrator serves every
interval length (the impact rule bisects inside a sample). The expression is built in
the same order for every caller, ``((h * mask) * f) / scale``, so the Python and the
compiled sampled loop run the same operations.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal

import casadi as ca
import numpy as np

from ...errors import ParameterError
from ...manifest import FunctionInfo, load_function

__all__ = ["PARAMETER", "held_input_cvodes"]

PARAMETER: Literal["parameter"] = "parameter"
"""Marks ``scale`` or ``mask`` of :func:`held_input_cvodes` as a parameter of the call."""

Vector = np.ndarray | Literal["parameter"] | None


def held_input_cvodes(
    plant: FunctionInfo,
    name: str,
    options: Mapping[str, Any],
    *,
    period: float | None,
    scale: Vector = None,
    mask: Vector = None,
    params: np.ndarray | None = None,
    command_as_input: bool = False,
) -> ca.Function:
    """CVODES over one sample of the emitted plant ``plant`` with its command held.

    The call's parameter vector ``p`` is, in this order: the command ``u`` (unless
    ``command_as_input``: then it is the integrator's ``u`` input), the plant's ``pp``
    (unless ``params`` builds it in), ``scale`` and ``mask`` where they are
    :data:`PARAMETER`, and the interval ``h`` (s) if ``period`` is None.

    ``scale`` (per state) and ``mask`` (per state, 1 integrated, 0 frozen): an array
    builds it in, :data:`PARAMETER` makes it a parameter, None leaves it out. With a
    ``mask`` the integration runs over ``[0, 1]`` of normalized time, the rate times
    ``period`` (or ``h``); without one over ``[0, period]`` s. ``options``: CVODES's.
    """
    fp = load_function(plant.name)
    n, nu, npp = plant.inputs[0].size, plant.inputs[1].size, plant.params.size
    if mask is None and period is None:
        raise ParameterError("held_input_cvodes: an interval given per call needs a mask")
    xs = ca.MX.sym("xs", n)
    u = ca.MX.sym("u", nu)
    parts: list[ca.MX] = [] if command_as_input else [u]
    pp: ca.MX | ca.DM
    if params is None:
        pp_sym = ca.MX.sym("pp", npp)
        parts.append(pp_sym)
        pp = pp_sym
    else:
        pp = ca.DM(params)

    def vector(value: Vector, label: str) -> ca.MX | ca.DM | None:
        if value is None:
            return None
        if isinstance(value, str):
            sym = ca.MX.sym(label, n)
            parts.append(sym)
            return sym
        return ca.DM(value)

    s = vector(scale, "scale")
    m = vector(mask, "mask")
    h: ca.MX | float
    if period is None:
        h = ca.MX.sym("h")
        parts.append(h)
    else:
        h = period
    rate = fp(xs * s if s is not None else xs, u, pp)
    if m is not None:
        rate = h * m * rate
    ode = rate / s if s is not None else rate
    dae: dict[str, Any] = {"x": xs}
    if m is not None:
        dae["t"] = ca.MX.sym("tau")
    if command_as_input:
        dae["u"] = u
    if parts:
        dae["p"] = ca.vertcat(*parts)
    dae["ode"] = ode
    span: float | list[float] = [1.0] if m is not None else float(period)  # type: ignore[arg-type]
    return ca.integrator(name, "cvodes", dae, 0.0, span, dict(options))

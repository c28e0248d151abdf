"""Checked calls of the emitted functions: shapes, finiteness, physical domain, parameters.

``evaluate("nhm_plant", z, u, p)`` validates every argument against the manifest
before calling the CasADi function, and raises an :mod:`nhm_sym.errors` exception
naming the offending element and its value instead of returning NaN.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from functools import cache
from typing import Any

import numpy as np
import sympy as sp

from . import generated
from .errors import DomainError, ParameterError, ShapeError
from .params import SCALAR_NAMES, Parameters

_POSITIVE_PREFIXES = ("L", "q", "eps", "w_", "k_")
"""Design constants that must be > 0: gains, adaptation gains, smoothing widths, weights."""


def _vector(value: Any, port: dict[str, Any], fn: str) -> np.ndarray:
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as err:
        raise ShapeError(f"{fn}: argument {port['name']!r} is not numeric: {err}") from None
    if arr.ndim == 2 and 1 in arr.shape:
        arr = arr.reshape(-1)
    if arr.shape != (port["size"],):
        raise ShapeError(
            f"{fn}: argument {port['name']!r} must have shape ({port['size']},), got {arr.shape}"
        )
    for i, v in enumerate(arr):
        if not math.isfinite(v):
            element = f"{port['name']}[{i}] ({port['elements'][i]})"
            raise DomainError(f"{fn}: {element} = {v} is not finite")
    return arr


@cache
def _bound(text: str) -> sp.Expr:
    return sp.sympify(text)


def check_params(fn: str, names: Sequence[str], values: np.ndarray) -> None:
    """Physical plausibility of a parameter vector: the plant's fields via :class:`Parameters`."""
    given = dict(zip(names, (float(v) for v in values), strict=True))
    fields = {k: v for k, v in given.items() if k in SCALAR_NAMES}
    try:
        Parameters(**fields)  # type: ignore[arg-type]  # only scalar fields are passed
    except ParameterError as err:
        raise ParameterError(f"{fn}: p: {err}") from None
    for k, v in given.items():
        if k in SCALAR_NAMES:
            continue
        if k.startswith(_POSITIVE_PREFIXES) and not v > 0:
            raise ParameterError(f"{fn}: p: design constant {k!r} = {v!r} must be > 0")
        if k[:3] in ("C01", "C02", "c01", "c02", "dC1", "dC2", "dc1", "dc2") and v < 0:
            raise ParameterError(f"{fn}: p: {k!r} = {v!r} must be >= 0")


def check_inputs(name: str, args: Sequence[Any]) -> list[np.ndarray]:
    """Validate the arguments of emitted function ``name``; returns them as float vectors."""
    entry = generated.entry(name)
    ports = [*entry["inputs"], entry["params"]]
    if len(args) != len(ports):
        raise ShapeError(
            f"{name}: takes {len(ports)} arguments ({', '.join(p['name'] for p in ports)}), "
            f"got {len(args)}"
        )
    arrays = [_vector(a, p, name) for a, p in zip(args, ports, strict=True)]
    p = arrays[-1]
    check_params(name, entry["params"]["elements"], p)
    env = {sp.Symbol(n, real=True): v for n, v in zip(entry["params"]["elements"], p, strict=True)}
    by_name = {port["name"]: arr for port, arr in zip(ports, arrays, strict=True)}
    for d in entry["domain"]:
        value = by_name[d["input"]][d["index"]]
        lo = float(_bound(d["lower"]).subs(env))  # tiny bound expressions, not the derivation
        hi = float(_bound(d["upper"]).subs(env))
        inside = lo < value < hi if d["strict"] else lo <= value <= hi
        if not inside:
            brackets = "()" if d["strict"] else "[]"
            raise DomainError(
                f"{name}: {d['input']}[{d['index']}] ({d['element']}) = {value!r} is outside "
                f"{brackets[0]}{lo:g}, {hi:g}{brackets[1]}: {d['what']}"
            )
    return arrays


def evaluate(name: str, *args: Any) -> dict[str, np.ndarray]:
    """Call emitted function ``name`` after :func:`check_inputs`; outputs by name.

    Examples
    --------
    >>> import numpy as np
    >>> from nhm_sym import generated
    >>> m = generated.entry("nhm_reduced_plant")
    >>> out = evaluate("nhm_reduced_plant", [0, 0, 5.3e6, 2.7e6], [0.0], m["params"]["defaults"])
    >>> sorted(out)
    ['xdot']
    """
    arrays = check_inputs(name, args)
    f = generated.load(name)
    result = f(*arrays)
    outs = result if isinstance(result, (list, tuple)) else [result]
    names = [o["name"] for o in generated.entry(name)["outputs"]]
    return {n: np.asarray(v, dtype=float).reshape(-1) for n, v in zip(names, outs, strict=True)}

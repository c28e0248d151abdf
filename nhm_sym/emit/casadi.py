"""Sympy to CasADi: every function spec as a ``casadi.Function`` with named inputs and outputs.

The conversion walks the expression after ``sympy.cse``, so shared subexpressions
are built once; it maps each sympy node to its CasADi counterpart and refuses any
node it does not know, rather than guessing.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Any

import casadi as ca
import sympy as sp

from ..errors import GenerationError
from ..symbols import SignedSqrt
from .spec import FunctionSpec

_UNARY: dict[type, Callable[[Any], Any]] = {
    sp.tanh: ca.tanh, sp.exp: ca.exp, sp.log: ca.log, sp.sin: ca.sin, sp.cos: ca.cos,
    sp.sign: ca.sign, sp.Abs: ca.fabs,
    SignedSqrt: lambda a: ca.sign(a) * ca.sqrt(ca.fabs(a)),
}  # fmt: skip


_RELATIONS: dict[type, Callable[[Any, Any], Any]] = {
    sp.GreaterThan: lambda a, b: a >= b, sp.StrictGreaterThan: lambda a, b: a > b,
    sp.LessThan: lambda a, b: a <= b, sp.StrictLessThan: lambda a, b: a < b,
}  # fmt: skip


def _piecewise(e: sp.Piecewise, env: Mapping[sp.Basic, Any]) -> Any:
    """``Piecewise`` as nested ``if_else``; the last branch must be unconditional (total)."""
    *branches, (last, cond) = e.args
    if cond is not sp.true:
        raise GenerationError(f"Piecewise without a default branch cannot be emitted: {e}")
    out = _convert(last, env)
    for value, c in reversed(branches):
        out = ca.if_else(_convert(c, env), _convert(value, env), out)
    return out


def _convert(e: sp.Basic, env: Mapping[sp.Basic, Any]) -> Any:
    if e in env:
        return env[e]
    if e.is_Number:
        return float(e)
    if isinstance(e, sp.Add):
        out = _convert(e.args[0], env)
        for a in e.args[1:]:
            out = out + _convert(a, env)
        return out
    if isinstance(e, sp.Mul):
        out = _convert(e.args[0], env)
        for a in e.args[1:]:
            out = out * _convert(a, env)
        return out
    if isinstance(e, sp.Pow):
        base, ex = _convert(e.args[0], env), e.args[1]
        if ex == sp.S.Half:
            return ca.sqrt(base)
        if ex == -sp.S.Half:
            return 1 / ca.sqrt(base)
        if ex.is_Integer:
            n = int(ex)
            return base**n if n > 0 else 1 / base ** (-n)
        return base ** _convert(ex, env)
    if isinstance(e, (sp.Max, sp.Min)):
        op = ca.fmax if isinstance(e, sp.Max) else ca.fmin
        out = _convert(e.args[0], env)
        for a in e.args[1:]:
            out = op(out, _convert(a, env))
        return out
    if isinstance(e, sp.Piecewise):
        return _piecewise(e, env)
    if isinstance(e, sp.core.relational.Relational):
        lhs, rhs = _convert(e.lhs, env), _convert(e.rhs, env)
        return _RELATIONS[type(e)](lhs, rhs)
    if e is sp.true:
        return 1.0
    fn = _UNARY.get(type(e))
    if fn is not None:
        return fn(_convert(e.args[0], env))
    raise GenerationError(f"no CasADi counterpart for sympy node {type(e).__name__}: {e}")


def to_casadi(exprs: Sequence[sp.Expr], env: Mapping[sp.Symbol, Any]) -> list[Any]:
    """Convert ``exprs`` to CasADi expressions over the symbols bound in ``env``."""
    replacements, reduced = sp.cse(list(exprs), order="canonical")
    scope: dict[sp.Basic, Any] = dict(env)
    for s, sub in replacements:
        scope[s] = _convert(sub, scope)
    return [_convert(r, scope) for r in reduced]


def casadi_function(spec: FunctionSpec) -> ca.Function:
    """The spec as a ``casadi.Function`` over SX, inputs and outputs named as in the spec."""
    env: dict[sp.Symbol, Any] = {}
    args = []
    for port in spec.all_inputs:
        v = ca.SX.sym(port.name, port.size)
        args.append(v)
        for i, s in enumerate(port.entries):
            env[s] = v[i]
    outs = []
    for port in spec.outputs:
        entries = to_casadi(port.entries, env)
        outs.append(ca.vertcat(*entries) if entries else ca.SX(0, 1))
    return ca.Function(
        spec.name, args, outs, [p.name for p in spec.all_inputs], [p.name for p in spec.outputs]
    )

"""What a backstepping chain is and what the engine derives for it: the data the engine
(:mod:`nhm_sym.backstep`) and the input modes (:mod:`nhm_sym.input_modes`) both read."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from dataclasses import field as dc_field

import sympy as sp

from .errors import DesignError
from .robust import AdaptationLaw, Form, Robust

__all__ = ["ChainResult", "ChainSpec", "Step"]


@dataclass(frozen=True)
class Step:
    """One backstepping step: a state, its error's gain and Lyapunov weight, a robust term.

    ``error`` and ``virtual`` name the error ``e_k = x_k - x_k^d`` and the virtual
    control ``x_k^d`` (the paper's ``e3``, ``z3d``).
    """

    state: sp.Symbol
    gain: sp.Expr
    error: str
    virtual: str
    weight: sp.Expr = sp.S.One
    robust: Robust | None = None


@dataclass(frozen=True)
class ChainSpec:
    """A strict-feedback chain to design.

    Attributes
    ----------
    name : str
    steps : tuple of Step
        ``steps[0].state`` is the tracked output, ``steps[-1]`` the state the inputs drive.
    field : Mapping
        The known model ``{state: x'}``, inputs included where they enter.
    uncertain : Mapping
        ``{state: term}``, the terms of the true model that the design treats as
        unknown and bounded; the engine differentiates along ``field - uncertain``.
    reference : tuple of Symbol
        ``r, r', ..., r^(n)`` with ``n = len(steps)``.
    form : {"smooth", "exact"}
        Robust terms (and the adaptation law's ``|e|``) as ``tanh`` or as ``sgn``/``abs``.
    adaptation : {"smooth", "paper"}
        ``Dhat' = w e tanh(e/eps)/q`` or the paper's ``w |e| / q``.
    """

    name: str
    steps: tuple[Step, ...]
    field: Mapping[sp.Symbol, sp.Expr]
    reference: tuple[sp.Symbol, ...]
    uncertain: Mapping[sp.Symbol, sp.Expr] = dc_field(default_factory=dict)
    form: Form = "smooth"
    adaptation: AdaptationLaw = "smooth"

    def __post_init__(self) -> None:
        # Literal types are not checked at run time: any other string fell through to the
        # smooth form or the smooth law without a word
        if self.form not in ("smooth", "exact"):
            raise DesignError(f"chain {self.name!r}: form {self.form!r} is not 'smooth' or 'exact'")
        if self.adaptation not in ("smooth", "paper"):
            raise DesignError(
                f"chain {self.name!r}: adaptation {self.adaptation!r} is not 'smooth' or 'paper'"
            )
        if not self.steps:
            raise DesignError(f"chain {self.name!r}: needs at least one step")
        if len(self.reference) < len(self.steps) + 1:
            raise DesignError(
                f"chain {self.name!r}: {len(self.steps)} steps need r .. r^({len(self.steps)}), "
                f"got {len(self.reference)} reference signals"
            )
        for s in self.steps:
            if s.state not in self.field:
                raise DesignError(f"chain {self.name!r}: no field entry for state {s.state}")

    def known_field(self) -> dict[sp.Symbol, sp.Expr]:
        """The field the chain is differentiated along: ``field`` less the uncertain terms."""
        return {s: sp.expand(f - self.uncertain.get(s, 0)) for s, f in self.field.items()}


@dataclass(frozen=True)
class ChainResult:
    """What the engine derived for one chain; every expression is explicit in the states.

    ``errors[k]``, ``virtual[k]`` (``virtual[0]`` is the reference) and
    ``virtual_dot[k]`` are indexed like ``spec.steps``; ``couplings[k] = b_k``.
    """

    spec: ChainSpec
    errors: tuple[sp.Expr, ...]
    virtual: tuple[sp.Expr, ...]
    virtual_dot: tuple[sp.Expr, ...]
    couplings: tuple[sp.Expr, ...]
    adaptation: Mapping[sp.Symbol, sp.Expr]
    lyapunov: sp.Expr
    last_target: sp.Expr
    seconds: tuple[float, ...] = ()
    """Wall time of each step's derivation (its virtual control's derivative), for reports."""

    def named(self) -> dict[str, sp.Expr]:
        """Errors, virtual controls and their derivatives by name (``e3``, ``z3d``, ``z3d_dot``)."""
        out: dict[str, sp.Expr] = {}
        for step, e, xd, dxd in zip(
            self.spec.steps, self.errors, self.virtual, self.virtual_dot, strict=True
        ):
            out[step.error] = e
            out[step.virtual] = xd
            out[step.virtual + "_dot"] = dxd
        return out

    def error_matrix(self) -> sp.Matrix:
        """``M`` of the closed-loop error system ``e' = M e - Dhat s(e)`` ((31) and (46))."""
        n = len(self.spec.steps)
        M = sp.zeros(n, n)
        for k, step in enumerate(self.spec.steps):
            M[k, k] = -step.gain
            if k + 1 < n:
                M[k, k + 1] = self.couplings[k]
                M[k + 1, k] = -self.couplings[k] * step.weight / self.spec.steps[k + 1].weight
        return M

"""The robust terms of a backstepping step and the laws that adapt their estimates.

A step may carry a robust term (:class:`Robust`): ``Dhat * s(e)``, with ``s`` the sign
written exactly or smoothly (:func:`sgn`, :func:`absval`), or ``Dhat * phi`` on a known
regressor; :func:`adaptation_law` is its estimate's rate, sigma-modified and projected
(:class:`Projection`) as the term asks. The engine (:mod:`nhm_sym.backstep`) places them
in the chain; nothing here knows of chains or hydraulics.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Literal

import sympy as sp

__all__ = [
    "ABS_SMOOTHING_BOUND",
    "AdaptationLaw",
    "Form",
    "Projection",
    "Robust",
    "absval",
    "adaptation_law",
    "sgn",
    "smooth_signs",
]

Form = Literal["exact", "smooth"]
AdaptationLaw = Literal["paper", "smooth"]


def sgn(e: sp.Expr, form: Form, eps: sp.Expr) -> sp.Expr:
    """``sgn(e)`` exactly, or ``tanh(e/eps)`` smoothly (infinitely differentiable)."""
    return sp.sign(e) if form == "exact" else sp.tanh(e / eps)


def absval(e: sp.Expr, form: Form, eps: sp.Expr) -> sp.Expr:
    """``|e|`` exactly, or ``e*tanh(e/eps)`` smoothly (``0 <= |e| - e tanh(e/eps) < 0.279 eps``)."""
    # unevaluated: Abs.eval expands its argument, 10 s on the paper's z9d-sized errors
    return sp.Abs(e, evaluate=False) if form == "exact" else e * sp.tanh(e / eps)


ABS_SMOOTHING_BOUND = 0.2785
"""``max_e (|e| - e*tanh(e/eps)) / eps`` (about 0.27846 at ``e = 0.6392 eps``): the bound the
paper's adaptation law leaves on ``V'`` per unit of ``w * Dhat * eps``."""


def smooth_signs(expr: sp.Expr, eps: Mapping[sp.Symbol, sp.Expr]) -> sp.Expr:
    """Replace ``sign(v)`` by ``tanh(v/eps[v])`` for each variable ``v`` named in ``eps``."""
    return expr.xreplace({sp.sign(v): sp.tanh(v / e) for v, e in eps.items()})


@dataclass(frozen=True)
class Robust:
    """A robust term ``Dhat * s(e)`` and the adaptation of its estimate at one step.

    Attributes
    ----------
    estimate : Symbol
        ``Dhat_j``, the adaptive estimate of the bound of the uncertainty.
    adaptation_gain : Expr
        ``q_j``: ``Dhat_j' = w_k a(e_k) / q_j``.
    eps : Expr
        Smoothing width of ``tanh(e/eps)``, in the units of the step's error.
    bound : Symbol
        ``Dbar_j``, the unknown bound, appears only in the Lyapunov function.
    label : str
        The uncertainty the term covers, e.g. ``"Delta1"``.
    """

    estimate: sp.Symbol
    adaptation_gain: sp.Expr
    eps: sp.Expr
    bound: sp.Symbol
    label: str
    regressor: sp.Expr | None = None
    """``phi``: if given, the term is ``Dhat * phi`` and the law the gradient ``w e phi / q``
    (``Dhat`` estimates a parameter of either sign, ``Dbar`` its true value); if None, the
    term is ``Dhat * s(e)`` and the law ``w |e| / q`` as above."""
    sigma: sp.Expr = sp.S.Zero
    """Sigma-modification rate: ``- sigma (Dhat - center)`` is added to the law (1/s), so
    an estimate cannot drift on a persistent small error; zero keeps the pure law."""
    center: sp.Expr = sp.S.Zero
    """Where the sigma-modification pulls the estimate, e.g. its initial value."""
    projection: Projection | None = None
    """Bounds the estimate stays in; None leaves it unbounded."""


@dataclass(frozen=True)
class Projection:
    """Lipschitz projection of an estimate's law onto ``[lower, upper]``.

    Within ``layer`` of a bound, the part of the rate pointing outwards is scaled down
    linearly, to zero at the bound; elsewhere the rate is unchanged. The result is
    continuous in the estimate (an ODE solver can step it), keeps the estimate in
    ``[lower, upper]``, and keeps the Lyapunov argument: for a true value inside
    ``[lower + layer, upper - layer]`` it satisfies ``(Dhat - Dbar)(proj - rate) <= 0``.
    """

    lower: sp.Expr
    upper: sp.Expr
    layer: sp.Expr

    def apply(self, rate: sp.Expr, estimate: sp.Symbol) -> sp.Expr:
        """The projected rate ``Dhat'`` for the raw ``rate``."""
        up = sp.Min(1, sp.Max(0, (self.upper - estimate) / self.layer))
        down = sp.Min(1, sp.Max(0, (estimate - self.lower) / self.layer))
        # evaluate=False: sympy would try to decide the sign of the whole law
        return sp.Max(rate, 0, evaluate=False) * up + sp.Min(rate, 0, evaluate=False) * down


def adaptation_law(robust: Robust, e: sp.Expr, weight: sp.Expr, form: Form) -> sp.Expr:
    """``Dhat'`` of ``robust`` at a step with error ``e`` and Lyapunov weight ``weight``.

    ``form`` is how ``|e|`` is written for a bound estimate (no regressor).
    """
    if robust.regressor is None:
        rate = weight * absval(e, form, robust.eps) / robust.adaptation_gain
    else:
        rate = weight * e * robust.regressor / robust.adaptation_gain
    if robust.sigma != 0:
        rate = rate - robust.sigma * (robust.estimate - robust.center)
    if robust.projection is not None:
        rate = robust.projection.apply(rate, robust.estimate)
    return rate

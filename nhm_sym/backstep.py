"""A general recursive (adaptive, robust) backstepping engine.

A chain ``x_1 -> x_2 -> ... -> x_n -> u`` is declared by a :class:`ChainSpec`: its
states, the vector field to differentiate along (the known model, with the terms
treated as uncertain removed and recorded), gains, Lyapunov weights, and which
steps carry a robust term ``Dhat * sgn(e)`` with an adaptation law. The engine
knows nothing of hydraulics.

With ``V = sum_k w_k e_k^2 / 2 + sum_j q_j (Dhat_j - Dbar_j)^2 / 2``, step ``k``
chooses the virtual control ``x_{k+1}^d`` so that

    e_k' = -L_k e_k - (w_{k-1}/w_k) b_{k-1} e_{k-1} + b_k e_{k+1} - Dhat_k s(e_k)

where ``b_k = d x_k' / d x_{k+1}`` along the field and ``s`` is ``sgn`` (exact) or
``tanh(./eps)`` (smooth). The cross terms cancel in ``V'``. The last step collects
``e_n' = A + B u`` symbolically over every chain declared together and solves the
linear system for the inputs, so an input reaching an earlier virtual control's
derivative (``u1`` in ``z9d'`` through ``z7'``) is accounted for.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import sympy as sp

from .chain import ChainResult, ChainSpec, Step
from .errors import DesignError
from .input_modes import InputModes, in_mode, mode_gains
from .robust import Form, adaptation_law, sgn

__all__ = [
    "ChainResult",
    "ChainSpec",
    "Design",
    "Step",
    "derive",
    "derive_chain",
    "total_derivative",
]


@dataclass(frozen=True)
class Design:
    """A backstepping design: the chains, and the control law solved jointly for the inputs.

    Attributes
    ----------
    name : str
    chains : tuple of ChainResult
    inputs : tuple of Symbol
    law : tuple of Expr
        ``u``, in the order of ``inputs``.
    input_gain : Matrix
        ``B`` of ``e_last' = A + B u`` (rows: chains, columns: inputs).
    """

    name: str
    chains: tuple[ChainResult, ...]
    inputs: tuple[sp.Symbol, ...]
    law: tuple[sp.Expr, ...]
    input_gain: sp.Matrix
    input_free: sp.Matrix
    solve_seconds: float = 0.0
    """Wall time of collecting ``A + B u`` and solving for the inputs."""

    @property
    def estimates(self) -> tuple[sp.Symbol, ...]:
        """Every adaptive estimate, in chain and step order."""
        return tuple(e for c in self.chains for e in c.adaptation)

    @property
    def adaptation(self) -> dict[sp.Symbol, sp.Expr]:
        """``{Dhat_j: Dhat_j'}`` over every chain."""
        return {k: v for c in self.chains for k, v in c.adaptation.items()}

    @property
    def errors(self) -> tuple[tuple[str, sp.Expr], ...]:
        """``(name, e_k)`` over every chain, each error once (chains may share first steps)."""
        seen: dict[str, sp.Expr] = {}
        for c in self.chains:
            for step, e in zip(c.spec.steps, c.errors, strict=True):
                seen.setdefault(step.error, e)
        return tuple(seen.items())

    def substitute(self, rep: Mapping[sp.Basic, sp.Basic]) -> Design:
        """The design with ``rep`` substituted (``xreplace``) in every derived expression.

        For chains declared in auxiliary coordinates (symbols standing for functions of
        the states, each with its rate in the field): substituting their definitions
        gives the law in the states. The chain specs are kept as declared.
        """

        def sub(e: sp.Expr) -> sp.Expr:
            return e.xreplace(rep)

        chains = tuple(
            dataclasses.replace(
                c,
                errors=tuple(map(sub, c.errors)),
                virtual=tuple(map(sub, c.virtual)),
                virtual_dot=tuple(map(sub, c.virtual_dot)),
                couplings=tuple(map(sub, c.couplings)),
                adaptation={k: sub(v) for k, v in c.adaptation.items()},
                lyapunov=sub(c.lyapunov),
                last_target=sub(c.last_target),
            )
            for c in self.chains
        )
        return dataclasses.replace(
            self,
            chains=chains,
            law=tuple(map(sub, self.law)),
            input_gain=self.input_gain.xreplace(rep),
            input_free=self.input_free.xreplace(rep),
        )

    def named(self) -> dict[str, sp.Expr]:
        """Every named result: errors, virtual controls, their derivatives, inputs, ``V``."""
        out: dict[str, sp.Expr] = {}
        for c in self.chains:
            for k, v in c.named().items():
                out.setdefault(k, v)
            out[f"V_{c.spec.name}"] = c.lyapunov
        for u, law in zip(self.inputs, self.law, strict=True):
            out[str(u)] = law
        return out


def total_derivative(
    expr: sp.Expr,
    field: Mapping[sp.Symbol, sp.Expr],
    reference: Sequence[sp.Symbol],
    adaptation: Mapping[sp.Symbol, sp.Expr],
) -> sp.Expr:
    """``d/dt expr`` along ``field``, the reference chain ``r^(i)' = r^(i+1)`` and the estimates.

    ``sgn`` is treated as piecewise constant: its derivative, a Dirac delta at zero,
    is dropped (the exact form has no derivative at ``e = 0``; the smooth form has
    no ``sgn``). Each ``sgn(a)`` is frozen to a constant and ``|a|`` written ``a sgn(a)``
    while differentiating: sympy often cannot tell that an error is real (a division by
    a real symbol might be by zero) and would leave ``Derivative(sign(e), z)`` unevaluated.
    """
    frozen: dict[sp.Basic, sp.Dummy] = {}

    def freeze(a: sp.Expr) -> sp.Expr:
        d = frozen.setdefault(a.args[0], sp.Dummy("sgn", real=True))
        return a.args[0] * d if isinstance(a, sp.Abs) else d

    out = _rates(expr.replace(lambda a: isinstance(a, (sp.Abs, sp.sign)), freeze),
                 field, reference, adaptation)  # fmt: skip
    back = {d: sp.sign(arg) for arg, d in frozen.items()}
    while out.free_symbols & back.keys():  # a frozen argument may hold a frozen sign itself
        out = out.xreplace(back)
    return out.replace(lambda a: isinstance(a, sp.DiracDelta), lambda a: sp.S.Zero)


def _rates(
    expr: sp.Expr,
    field: Mapping[sp.Symbol, sp.Expr],
    reference: Sequence[sp.Symbol],
    adaptation: Mapping[sp.Symbol, sp.Expr],
) -> sp.Expr:
    """The chain rule of :func:`total_derivative`: ``sum_s d expr/ds * s'``."""
    free = expr.free_symbols
    terms = []
    for s in free:
        if s in field:
            rate = field[s]
        elif s in adaptation:
            rate = adaptation[s]
        elif s in reference:
            i = list(reference).index(s)
            if i + 1 >= len(reference):
                raise DesignError(f"d/dt needs r^({i + 1}): declare more reference derivatives")
            rate = reference[i + 1]
        else:
            continue  # a constant: a parameter or a gain
        terms.append(sp.diff(expr, s) * rate)
    return sp.Add(*terms)


def _affine(expr: sp.Expr, var: sp.Symbol, where: str) -> tuple[sp.Expr, sp.Expr]:
    """Split ``expr = a + b*var``; a :class:`DesignError` when ``expr`` is not affine in ``var``."""
    b = sp.diff(expr, var)
    if var in b.free_symbols:
        raise DesignError(f"{where}: the field is not affine in {var}")
    if b == 0:
        raise DesignError(f"{where}: {var} does not enter; the chain is broken here")
    return sp.expand(expr - b * var), b


def derive_chain(spec: ChainSpec) -> tuple[ChainResult, sp.Expr]:
    """Steps ``1 .. n`` of one chain; returns the result and ``e_n'`` (still containing inputs)."""
    f = spec.known_field()
    steps = spec.steps
    errors: list[sp.Expr] = []
    virtual: list[sp.Expr] = [spec.reference[0]]
    virtual_dot: list[sp.Expr] = []
    couplings: list[sp.Expr] = []
    adaptation: dict[sp.Symbol, sp.Expr] = {}
    seconds: list[float] = []
    for k, step in enumerate(steps):
        t0 = time.perf_counter()
        e = step.state - virtual[k]
        errors.append(e)
        virtual_dot.append(total_derivative(virtual[k], f, spec.reference, adaptation))
        seconds.append(time.perf_counter() - t0)
        target = -step.gain * e
        if k > 0:
            target -= steps[k - 1].weight / step.weight * couplings[k - 1] * errors[k - 1]
        if step.robust is not None:
            r = step.robust
            phi = sgn(e, spec.form, r.eps) if r.regressor is None else r.regressor
            target -= r.estimate * phi
            form: Form = "exact" if spec.adaptation == "paper" else "smooth"
            adaptation[r.estimate] = adaptation_law(r, e, step.weight, form)
        if k + 1 == len(steps):
            last_target = target
            break
        nxt = steps[k + 1].state
        alpha, b = _affine(f[step.state], nxt, f"chain {spec.name!r}, step {k + 1}")
        couplings.append(b)
        virtual.append((target - alpha + virtual_dot[k]) / b)
    e_last_dot = f[steps[-1].state] - virtual_dot[-1]
    V = sum(
        (s.weight * e**2 / 2 for s, e in zip(steps, errors, strict=True)), start=sp.S.Zero
    ) + sum(
        (s.robust.adaptation_gain * (s.robust.estimate - s.robust.bound) ** 2 / 2
         for s in steps if s.robust is not None),
        start=sp.S.Zero,
    )  # fmt: skip
    result = ChainResult(
        spec=spec,
        errors=tuple(errors),
        virtual=tuple(virtual),
        virtual_dot=tuple(virtual_dot),
        couplings=tuple(couplings),
        adaptation=adaptation,
        lyapunov=V,
        last_target=last_target,
        seconds=tuple(seconds),
    )
    return result, e_last_dot


def derive(
    name: str,
    chains: Sequence[ChainSpec],
    inputs: Sequence[sp.Symbol],
    modes: Sequence[InputModes] = (),
) -> Design:
    """Design every chain, then solve ``A + B u = targets`` jointly for ``inputs``.

    With ``modes``, each such input's field is affine on each side of zero: the chains
    are derived in the positive modes, ``w = B(+)^-1 (targets - A)`` is solved, and
    ``u_j = w_j`` if ``w_j >= 0``, else ``w_j / rho_j`` (the negative mode's gain),
    continuous at zero, written ``Max(w_j, 0) + Min(w_j, 0)/rho_j``. ``rho_j > 0`` (the
    input acts the same way in both modes) is the designer's to ensure; the engine checks
    that the modes' columns of ``B`` are proportional. The last ``x_n^d'`` of each chain,
    the one derivative that reads the inputs, is recorded for both modes.

    Raises
    ------
    DesignError
        If an ``e_last'`` is not affine in the inputs or ``B`` is singular.
    """
    specs = list(chains)
    if modes:
        positive: dict[sp.Basic, sp.Basic] = {}
        for m in modes:
            if m.input not in inputs:
                raise DesignError(f"design {name!r}: mode of {m.input}, which is not an input")
            positive.update(m.positive)
        specs = [in_mode(s, positive) for s in chains]
    results, rows = [], []
    for spec in specs:
        res, e_dot = derive_chain(spec)
        results.append(res)
        rows.append(e_dot)
    t0 = time.perf_counter()
    u = list(inputs)
    if len(rows) != len(u):
        raise DesignError(f"design {name!r}: {len(rows)} chains for {len(u)} inputs")
    B = sp.Matrix([[sp.diff(r, ui) for ui in u] for r in rows])
    for (i, j), b in zip(((i, j) for i in range(B.rows) for j in range(B.cols)), B, strict=True):
        if any(ui in b.free_symbols for ui in u):
            raise DesignError(f"design {name!r}: e_last' of chain {i} is not affine in {u[j]}")
    zero_u = {ui: sp.S.Zero for ui in u}
    A = sp.Matrix([r.xreplace(zero_u) for r in rows])
    rhs = sp.Matrix([res.last_target for res in results]) - A
    if B.is_diagonal():
        if any(B[i, i] == 0 for i in range(B.rows)):
            raise DesignError(f"design {name!r}: an input does not reach its chain")
        law = [rhs[i] / B[i, i] for i in range(B.rows)]
    else:
        if B.det() == 0:
            raise DesignError(f"design {name!r}: the input gain B is singular")
        law = list(B.LUsolve(rhs))
    if modes:
        rho, results = mode_gains(name, chains, results, modes, inputs)
        # u = w if w >= 0 else w/rho, written Max(w, 0) + Min(w, 0)/rho: the same function,
        # in nodes every emitter has (unevaluated: sympy would try to decide the sign of w)
        law = [
            w if r == 1 else sp.Max(w, 0, evaluate=False) + sp.Min(w, 0, evaluate=False) / r
            for w, r in zip(law, rho, strict=True)
        ]
    return Design(
        name=name, chains=tuple(results), inputs=tuple(u), law=tuple(law), input_gain=B,
        input_free=A, solve_seconds=time.perf_counter() - t0,
    )  # fmt: skip

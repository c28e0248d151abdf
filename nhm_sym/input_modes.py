"""Input modes: an input the field is affine in on each side of zero, with a gain on each.

A 4/3 valve feeds the piston side for ``u >= 0`` and the rod side for ``u < 0``: the plant
holds ``Max(u, 0)`` and ``Min(u, 0)``, so no single affine form covers both. The engine
(:func:`nhm_sym.backstep.derive`) derives every chain in the positive modes and, for each
:class:`InputModes`, uses :func:`mode_gains` to check that the two modes' input columns are
proportional and to get their ratio ``rho``: the mode then follows from the sign of the
solution, and the law divides by ``rho`` where it is negative.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import sympy as sp

from .chain import ChainResult, ChainSpec
from .errors import DesignError

__all__ = ["InputModes", "in_mode", "mode_gains"]


@dataclass(frozen=True)
class InputModes:
    """An input the field is affine in on each side of zero, with a different gain on each.

    ``positive`` and ``negative`` are substitutions (``xreplace``) that turn the field
    into its affine form for ``input >= 0`` and for ``input < 0`` (for instance
    ``Max(u, 0) -> u, Min(u, 0) -> 0`` and the reverse). Both forms must agree at
    ``input = 0``, so the law that selects between them is continuous there.
    """

    input: sp.Symbol
    positive: Mapping[sp.Basic, sp.Basic]
    negative: Mapping[sp.Basic, sp.Basic]


def in_mode(spec: ChainSpec, rep: Mapping[sp.Basic, sp.Basic]) -> ChainSpec:
    """``spec`` with the field and the uncertain terms in one input mode."""
    return dataclasses.replace(
        spec,
        field={s: f.xreplace(rep) for s, f in spec.field.items()},
        uncertain={s: f.xreplace(rep) for s, f in spec.uncertain.items()},
    )


def mode_gains(
    name: str,
    specs: Sequence[ChainSpec],
    results: Sequence[ChainResult],
    modes: Sequence[InputModes],
    inputs: Sequence[sp.Symbol],
) -> tuple[list[sp.Expr], list[ChainResult]]:
    """For each input with modes, ``rho_j``: its column of ``B`` for ``u_j < 0`` over ``u_j >= 0``.

    ``B(u_j < 0)[:, j] = rho_j B(u_j >= 0)[:, j]`` must hold for every row: the input
    then acts in the same direction in both modes and only its gain changes, so the
    mode follows from the sign of the solution for the positive-mode gain.

    Also returns the results with each chain's last ``x_n^d'`` (the one derivative that
    reads the inputs) written for both modes, ``... + Max(u_j, 0) c_j(+) + Min(u_j, 0) c_j(-)``.
    """
    positive: dict[sp.Basic, sp.Basic] = {}
    for m in modes:
        positive.update(m.positive)
    f_pos = [in_mode(spec, positive).known_field() for spec in specs]
    rhos = []
    last_dot: list[sp.Expr] = [res.virtual_dot[-1] for res in results]
    moded_dot: list[list[sp.Expr]] = [[] for _ in results]
    for m in modes:
        j = list(inputs).index(m.input)
        rep = {**positive, **m.negative}
        zero = {m.input: sp.S.Zero}
        pos_col, neg_col = [], []
        for i, (spec, res) in enumerate(zip(specs, results, strict=True)):
            f_neg = in_mode(spec, rep).known_field()
            x_last, xd_last = spec.steps[-1].state, res.virtual[-1]
            neg_dot = []
            for s in f_pos[i]:
                if m.input not in f_pos[i][s].free_symbols | f_neg[s].free_symbols:
                    continue
                if sp.expand(f_pos[i][s].xreplace(zero) - f_neg[s].xreplace(zero)) != 0:
                    raise DesignError(
                        f"design {name!r}: the two modes of {m.input} differ at "
                        f"{m.input} = 0 in the field of {s}"
                    )
                dxd = sp.diff(xd_last, s)
                if dxd != 0:
                    neg_dot.append(dxd * sp.diff(f_neg[s], m.input))
            c_pos = sp.diff(last_dot[i], m.input)
            c_neg = sp.Add(*neg_dot)
            last_dot[i] = last_dot[i].xreplace(zero)
            moded_dot[i].append(sp.Max(m.input, 0) * c_pos + sp.Min(m.input, 0) * c_neg)
            pos_col.append(sp.diff(f_pos[i][x_last], m.input) - c_pos)
            neg_col.append(sp.diff(f_neg[x_last], m.input) - c_neg)
        ref = next((i for i, b in enumerate(pos_col) if b != 0), None)
        if ref is None:
            raise DesignError(f"design {name!r}: {m.input} does not reach any chain")
        for i, (bp, bn) in enumerate(zip(pos_col, neg_col, strict=True)):
            if sp.expand(bn * pos_col[ref] - bp * neg_col[ref]) != 0:
                raise DesignError(
                    f"design {name!r}: the gain of {m.input} on chain {i} is not proportional "
                    f"between its modes; the mode cannot be chosen by the sign of {m.input}"
                )
        rhos.append((j, neg_col[ref] / pos_col[ref]))
    out = [sp.S.One] * len(inputs)
    for j, rho in rhos:
        out[j] = rho
    fixed = [
        dataclasses.replace(res, virtual_dot=(*res.virtual_dot[:-1], dot + sp.Add(*extra)))
        for res, dot, extra in zip(results, last_dot, moded_dot, strict=True)
    ]
    return out, fixed

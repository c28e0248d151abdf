"""The derivation report: per stage, ``count_ops`` before and after ``cse`` and seconds.

``nhm-sym derive --design paper`` prints it. Each named result keeps the paper's
name (``z9d_dot`` is ``z9d'``), so the table is a map of where the algebra grows.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import sympy as sp

from .backstep import Design
from .designs import registry
from .plant import nhm_plant, reduced_plant, state_space


@dataclass(frozen=True)
class StageRow:
    """One row of the report: a stage, its size before and after ``cse``, its seconds."""

    stage: str
    ops: int | None
    ops_cse: int | None
    seconds: float


def cse_ops(exprs: list[sp.Expr]) -> int:
    """``count_ops`` of ``exprs`` after common-subexpression elimination."""
    reps, reduced = sp.cse(exprs, order="canonical")
    return int(sum(sp.count_ops(e) for _, e in reps) + sum(sp.count_ops(e) for e in reduced))


def _row(stage: str, exprs: list[sp.Expr], seconds: float) -> StageRow:
    return StageRow(stage, int(sum(sp.count_ops(e) for e in exprs)), cse_ops(exprs), seconds)


def _timed(build: Callable[[], Design]) -> tuple[Design, float]:
    t0 = time.perf_counter()
    d = build()
    return d, time.perf_counter() - t0


def design_rows(d: Design) -> list[StageRow]:
    """Rows for every step of every chain, then the law, adaptation and Lyapunov function."""
    rows: list[StageRow] = []
    seen: set[str] = set()
    for c in d.chains:
        for step, xd, dxd, sec in zip(
            c.spec.steps, c.virtual, c.virtual_dot, c.seconds, strict=True
        ):
            if step.virtual in seen or xd in c.spec.reference:  # x_1^d is the reference itself
                continue
            seen.add(step.virtual)
            rows.append(_row(f"{c.spec.name}: {step.virtual}", [xd], 0.0))
            rows.append(_row(f"{c.spec.name}: {step.virtual}'", [dxd], sec))
    for u, law in zip(d.inputs, d.law, strict=True):
        rows.append(_row(f"law {u}", [law], d.solve_seconds))
    rows.append(_row("adaptation laws", list(d.adaptation.values()), 0.0))
    rows.append(_row("Lyapunov functions", [c.lyapunov for c in d.chains], 0.0))
    rows.append(_row("whole law (u, dhat', e)", [*d.law, *d.adaptation.values()], 0.0))
    return rows


def derive_rows(design: str) -> dict[str, list[StageRow]]:
    """Derive a design family of the registry (e.g. its full and reduced designs), tabulated."""
    families = registry.families()
    if design not in families:
        raise KeyError(f"unknown design family {design!r}; known: {sorted(families)}")
    out: dict[str, list[StageRow]] = {}
    t0 = time.perf_counter()
    plant = nhm_plant()
    t_plant = time.perf_counter() - t0
    t0 = time.perf_counter()
    ss = state_space(plant)
    t_ss = time.perf_counter() - t0
    out["plant"] = [
        _row("plant eqs. (1)-(6) -> f(z, u)", list(plant.rhs), t_plant),
        _row("state space (8)-(14), Table III", list(ss.coeffs.values()), t_ss),
        _row("reduced plant (Fig. 3)", list(reduced_plant().rhs), 0.0),
    ]
    for name in families[design]:
        d, sec = _timed(registry.design_entry(name).builder)
        rows = design_rows(d)
        rows.append(StageRow("total derivation", None, None, sec))
        out[name] = rows
    return out


def format_rows(sections: dict[str, list[StageRow]]) -> str:
    """A plain-text table, one section per design."""
    lines = []
    for title, rows in sections.items():
        lines.append(f"== {title}")
        lines.append(f"{'stage':<36} {'count_ops':>10} {'after cse':>10} {'seconds':>9}")
        for r in rows:
            ops = "" if r.ops is None else str(r.ops)
            cse = "" if r.ops_cse is None else str(r.ops_cse)
            lines.append(f"{r.stage:<36} {ops:>10} {cse:>10} {r.seconds:>9.3f}")
        lines.append("")
    return "\n".join(lines)


def derive_table(design: str) -> str:
    """What ``nhm-sym derive --design <design>`` prints."""
    return format_rows(derive_rows(design))

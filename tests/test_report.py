"""The derivation report: one row per stage, sizes that cse can only shrink."""

from __future__ import annotations

import pytest
import sympy as sp

from nhm_sym.cli import main
from nhm_sym.derivation_report import cse_ops, derive_rows, derive_table


@pytest.fixture(scope="module")
def paper_rows() -> dict:
    return derive_rows("paper")


def test_every_named_derivative_has_a_row(paper_rows: dict) -> None:
    stages = {r.stage for r in paper_rows["paper"]}
    for name in ("z2d'", "z3d'", "z4d'", "z9d'", "z5d'", "z6d'", "z10d'"):
        chain = "u1" if name in ("z2d'", "z3d'", "z4d'", "z9d'") else "u2"
        assert f"{chain}: {name}" in stages
    assert {"law u1", "law u2", "adaptation laws", "Lyapunov functions"} <= stages
    assert "u1: p1d'" in {r.stage for r in paper_rows["paper_reduced"]}


def test_cse_never_grows_an_expression(paper_rows: dict) -> None:
    for rows in paper_rows.values():
        for r in rows:
            if r.ops is not None:
                assert r.ops_cse <= r.ops, r.stage
    z9d_dot = next(r for r in paper_rows["paper"] if r.stage == "u1: z9d'")
    # A first prototype measured 12,493 -> 600 (docs/generated-code.md's derive table); a blow-up or
    # a lost term moves it far
    assert 10_000 < z9d_dot.ops < 16_000 and 400 < z9d_dot.ops_cse < 900


def test_cse_ops_counts_shared_work_once() -> None:
    x = sp.Symbol("x")
    big = sp.sin(x) * sp.cos(x)
    assert cse_ops([big + 1, big + 2]) < sp.count_ops(big + 1) + sp.count_ops(big + 2)


def test_table_and_cli(capsys: pytest.CaptureFixture[str]) -> None:
    assert "== paper_reduced" in derive_table("paper")
    assert main(["derive", "--design", "paper"]) == 0
    assert "u1: z9d'" in capsys.readouterr().out
    with pytest.raises(KeyError, match="unknown design"):
        derive_rows("nope")

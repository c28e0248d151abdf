"""The committed ``generated/`` equals what ``make generate`` writes now, byte for byte.

Set ``NHM_UPDATE_GENERATED=1`` (or run ``make update-generated``) to rewrite it.
"""

from __future__ import annotations

import difflib
import hashlib
import json
import os
from pathlib import Path

import numpy as np
import pytest

from nhm_sym.emit.generate import generate_all, render_all

ROOT = Path(__file__).resolve().parents[1]
GENERATED = ROOT / "generated"
MAX_DIFF_LINES = 80
"""Lines of unified diff shown per stale file: enough to see what moved, short enough to read."""


@pytest.fixture(scope="module")
def rendered() -> dict[str, bytes]:
    return render_all()


def _diff(rel: str, old: bytes, new: bytes) -> str:
    lines = list(
        difflib.unified_diff(
            old.decode(errors="replace").splitlines(),
            new.decode(errors="replace").splitlines(),
            f"committed/{rel}",
            f"regenerated/{rel}",
            lineterm="",
        )
    )
    return "\n".join(lines[:MAX_DIFF_LINES])


@pytest.mark.golden
def test_committed_generated_is_current(rendered: dict[str, bytes]) -> None:
    if os.environ.get("NHM_UPDATE_GENERATED") == "1":
        generate_all(GENERATED)
    stale = []
    for rel, content in rendered.items():
        path = GENERATED / rel
        old = path.read_bytes() if path.exists() else b""
        if old != content:
            stale.append(_diff(rel, old, content) or f"{rel}: differs")
    extra = sorted(
        str(p.relative_to(GENERATED))
        for sub in ("casadi", "c")
        for p in (GENERATED / sub).glob("*")
        if str(p.relative_to(GENERATED)) not in rendered
    )
    stale += [f"{rel}: no longer generated" for rel in extra]
    assert not stale, "generated/ is stale; run `make update-generated`:\n" + "\n".join(stale)


def _digest(files: dict[str, bytes]) -> str:
    h = hashlib.sha256()
    for rel, content in sorted(files.items()):
        h.update(rel.encode() + b"\0" + content + b"\0")
    return h.hexdigest()


def test_generation_ignores_hash_seed(rendered: dict[str, bytes], hash_seed_digest: str) -> None:
    # rendered again in a process of another hash seed (started at collection, conftest.py)
    assert hash_seed_digest == _digest(rendered)


def test_module_and_loader_expose_every_function() -> None:
    from generated import nhm_casadi  # the repo-root import docs/generated-code.md documents
    from nhm_sym import generated

    manifest = json.loads((GENERATED / "manifest.json").read_text())
    for entry in manifest["functions"]:
        f = getattr(nhm_casadi, entry["name"])
        g = generated.load(entry["name"])
        assert f.name() == g.name() == entry["name"]
        assert f.name_in() == [p["name"] for p in entry["inputs"]] + ["p"]
        assert f.name_out() == [p["name"] for p in entry["outputs"]]
        sizes = [p["size"] for p in entry["inputs"]] + [entry["params"]["size"]]
        assert [f.size1_in(i) for i in range(f.n_in())] == sizes


def test_manifest_hold_states_are_equilibria() -> None:
    from nhm_sym import generated

    man = generated.manifest()
    for name, init in man["initial_states"].items():
        f = generated.load(name)
        p = generated.entry(name)["params"]["defaults"]
        xdot = np.asarray(f(init["hold_state"], init["hold_input"], p)).ravel()
        # pressure rates are ~1e9 Pa/s per unit of imbalance; the manifest's 12 significant
        # digits (generate.HOLD_DIGITS) leave ~1e-3 Pa/s; 1e-2 Pa/s (36 Pa an hour) is rest
        assert np.max(np.abs(xdot)) < 1e-2, (name, xdot)
        assert all(u < 0 for u in init["hold_input"]), (
            "holding needs x_i < 0 (docs/model.md#the-hold-equilibrium)"
        )

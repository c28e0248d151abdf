"""Load the emitted functions: ``load("nhm_plant")`` returns the committed ``casadi.Function``.

The files under the top-level ``generated/`` folder are shipped as the package
``nhm_sym._generated``, so this works from a checkout and from an installed wheel.
"""

from __future__ import annotations

import json
from functools import cache
from importlib import resources
from typing import Any

import casadi as ca

from .errors import GenerationError


def _root() -> Any:
    return resources.files("nhm_sym._generated")


@cache
def manifest() -> dict[str, Any]:
    """The parsed ``generated/manifest.json``."""
    path = _root() / "manifest.json"
    if not path.is_file():
        raise GenerationError("generated/manifest.json is missing: run `make generate`")
    data: dict[str, Any] = json.loads(path.read_text())
    return data


def names() -> list[str]:
    """Every emitted function's name, in manifest order."""
    return [f["name"] for f in manifest()["functions"]]


def entry(name: str) -> dict[str, Any]:
    """The manifest entry of one function."""
    for f in manifest()["functions"]:
        if f["name"] == name:
            return dict(f)
    raise GenerationError(f"no generated function {name!r}; known: {names()}")


@cache
def load(name: str) -> ca.Function:
    """The emitted CasADi function ``name`` (e.g. ``"nhm_paper_ctrl"``)."""
    entry(name)
    path = _root() / "casadi" / f"{name}.casadi"
    with resources.as_file(path) as file:
        return ca.Function.load(str(file))

"""An unknown keyword option raises TypeError on every public callable (after
python-control's ``kwargs_test.py``).

Every callable a module of the package exports (its ``__all__``, defined there) is
found here. One with a fixed signature refuses an unknown keyword by Python's own binding,
which is checked on its signature; one that takes ``**kwargs`` must be in
:data:`FORWARDING` with a call that shows it refuses one, so a new public callable that
swallows options cannot slip in unchecked.
"""

from __future__ import annotations

import importlib
import inspect
import pkgutil
from collections.abc import Callable
from typing import Any

import pytest

import nhm_sym
from nhm_sym import sim
from nhm_sym.experiments.paper_cases import run_paper_cases
from nhm_sym.reporting.commands import replaced_scenario
from nhm_sym.reporting.simulate import build_reference

UNKNOWN = {"nhm_unknown_option": 1.0}
"""An option no callable takes."""

FORWARDING: dict[str, Callable[[], Any]] = {
    "nhm_sym.experiments.paper_cases.run_paper_cases": lambda: run_paper_cases(
        sim.Scenario(t_end=0.01, progress=False), **UNKNOWN
    ),
    "nhm_sym.reporting.simulate.build_reference": lambda: build_reference("step", **UNKNOWN),
    "nhm_sym.reporting.commands.replaced_scenario": lambda: replaced_scenario(
        sim.Scenario(), **UNKNOWN
    ),
}
"""Public callables that take ``**kwargs`` (and pass them on), with a call that gives them
an unknown option."""


def public_callables() -> dict[str, Any]:
    """``module.name`` -> every callable a module of the package exports and defines."""
    out: dict[str, Any] = {}
    modules = [nhm_sym.__name__] + [
        m.name for m in pkgutil.walk_packages(nhm_sym.__path__, "nhm_sym.")
    ]
    for name in modules:
        mod = importlib.import_module(name)
        for attr in getattr(mod, "__all__", ()):
            obj = getattr(mod, attr)
            if callable(obj) and getattr(obj, "__module__", None) == name:
                out[f"{name}.{attr}"] = obj
    return out


CALLABLES = public_callables()


def _signature(obj: Any) -> inspect.Signature | None:
    """``obj``'s signature; None for one Python has none of (an exception class's)."""
    try:
        return inspect.signature(obj)
    except (TypeError, ValueError):
        return None


def _takes_kwargs(obj: Any) -> bool:
    sig = _signature(obj)
    return sig is not None and any(
        p.kind is inspect.Parameter.VAR_KEYWORD for p in sig.parameters.values()
    )


FIXED = sorted(n for n, f in CALLABLES.items() if _signature(f) and not _takes_kwargs(f))
"""The public callables with a signature and no ``**kwargs``."""


def test_the_entry_points_are_found() -> None:
    for name in ("nhm_sym.sim.backends.simulate", "nhm_sym.sim.prepared.prepare",
                 "nhm_sym.sim.backends.run", "nhm_sym.experiments.campaign.campaign",
                 "nhm_sym.experiments.sweep.sweep", "nhm_sym.reporting.analysis.analyze_report",
                 "nhm_sym.controller.Controller", "nhm_sym.sil.run_sil"):  # fmt: skip
        assert name in CALLABLES, name
    assert len(CALLABLES) > 100


@pytest.mark.parametrize("name", FIXED)
def test_a_fixed_signature_refuses_an_unknown_option(name: str) -> None:
    sig = _signature(CALLABLES[name])
    assert sig is not None
    with pytest.raises(TypeError):
        sig.bind_partial(**UNKNOWN)


def test_every_callable_taking_kwargs_is_checked() -> None:
    swallowing = sorted(n for n, f in CALLABLES.items() if _takes_kwargs(f))
    assert swallowing == sorted(FORWARDING), (
        "a public callable takes **kwargs: add a call to FORWARDING that shows it refuses an "
        "unknown option"
    )


@pytest.mark.parametrize("name", sorted(FORWARDING))
def test_a_forwarding_callable_refuses_an_unknown_option(name: str) -> None:
    with pytest.raises(TypeError, match="nhm_unknown_option"):
        FORWARDING[name]()


def test_simulate_refuses_an_unknown_option_before_running() -> None:
    with pytest.raises(TypeError, match="nhm_unknown_option"):
        sim.simulate("reduced_lugre", "paper_reduced", scenario="rig", **UNKNOWN)  # type: ignore[call-arg]
    with pytest.raises(TypeError, match="compiled"):
        sim.simulate(compiled=True)  # type: ignore[call-arg]  # the old switch, now backend=

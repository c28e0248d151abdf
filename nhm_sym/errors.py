"""The exception hierarchy of nhm-sym.

Every error the toolchain raises on purpose derives from :class:`NhmError`, so a
caller can catch the project's errors without catching sympy's or numpy's.
"""

from __future__ import annotations


class NhmError(Exception):
    """Base class of every error nhm-sym raises on purpose."""


class ParameterError(NhmError, ValueError):
    """A parameter is non-physical (a mass <= 0, an interval with lower > upper, ...)."""


class DomainError(NhmError, ValueError):
    """A state lies outside the model's physical domain, or is not finite."""


class ShapeError(NhmError, ValueError):
    """An array has the wrong shape or length."""


class DesignError(NhmError):
    """A backstepping chain is ill-posed (a step whose next state does not enter, ...)."""


class GenerationError(NhmError):
    """Code generation failed or its output does not match what it should be."""


class SimulationError(NhmError):
    """A simulation stopped early: an end stop, cavitation or a non-finite value."""


class IdentifyError(NhmError):
    """Identification could not give an estimate (no convergence, a degenerate log)."""

"""The one entry point that runs a loop, :func:`simulate`, and the backends it chooses from.

:func:`simulate` is :func:`~nhm_sym.sim.prepared.prepare` then :func:`run`. A prepared
run is integrated by one of :data:`BACKENDS`, chosen by one argument, ``backend``:

- ``"continuous-python"``: the continuous loop (no ``control_rate``) stepped from Python
  by ``solve_ivp`` (LSODA, Radau, BDF) or CasADi's CVODES (:mod:`.continuous.python`);
- ``"continuous-compiled"``: the same loop as C, integrated by BDF2 or CVODES
  (:mod:`.compiled.continuous`); it agrees with the Python loop to the integrators'
  tolerance, not to the last bit;
- ``"sampled-python"``: the sampled (rig) loop, a Python loop over the controller's
  samples (:mod:`.sampled.loop`);
- ``"sampled-compiled"``: the same loop as one compiled CasADi call
  (:mod:`.compiled.sampled`): the same operations in the same order, the same result to
  :data:`SAME_ANSWER_REL` (tests/test_compiled_sampled.py); a run it cannot carry (a
  CVODES failure, a spool at its stop) is the Python loop's own, ``meta`` says so.

``"python"`` and ``"compiled"`` name the backend of the scenario's kind (sampled if it has
a ``control_rate``). ``"auto"`` (the default) picks the fastest backend that gives the
same answer as the Python loop to :data:`SAME_ANSWER_REL`: ``sampled-compiled`` for a
sampled scenario (unless ``dhat0``, ``spool`` or ``frozen`` is given, or the scenario's
``velocity`` estimator is not the difference: only the Python loop runs those),
``continuous-python`` for a continuous one (the compiled continuous loop is
faster but another integrator's answer; ``integrator="bdf2"`` asks for it by name).

``integrator`` names how the plant is integrated: in the continuous Python loop one of
:data:`~nhm_sym.sim.scenario.METHODS` (default ``scenario.method``), in the continuous
compiled loop one of :data:`~nhm_sym.sim.compiled.continuous.INTEGRATORS` (default
``"bdf2"``), in a sampled loop one of :data:`~nhm_sym.sim.scenario.INTERVAL_INTEGRATORS` (default
``scenario.interval_integrator``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import replace
from typing import TYPE_CHECKING

from ..errors import ParameterError
from ..params import Parameters
from ..signals import ReferenceSignal
from .compiled.continuous import DEFAULT_INTEGRATOR, INTEGRATORS, run_compiled_continuous
from .compiled.sampled import run_compiled_sampled
from .continuous.python import run_continuous
from .prepared import PAPER_STEP, PreparedRun, prepare, scenario_of, with_integrator
from .result import SimulationResult
from .sampled.loop import run_sampled
from .scenario import INTERVAL_INTEGRATORS, METHODS, Scenario

if TYPE_CHECKING:  # nhm_sym.rig reads sim.scenario, so it is imported when a rig is given
    from ..rig import Rig

__all__ = ["BACKENDS", "SAME_ANSWER_REL", "choose_backend", "on_rig", "run", "simulate"]

BACKENDS: tuple[str, ...] = (
    "auto",
    "python",
    "compiled",
    "continuous-python",
    "continuous-compiled",
    "sampled-python",
    "sampled-compiled",
)
"""What ``backend`` takes (see the module)."""

SAME_ANSWER_REL = 1e-12
"""The agreement ``"auto"`` requires of a faster backend with the Python loop: every signal
within this fraction of its largest magnitude over the run (tests/test_compiled_sampled.py
holds the sampled loops to it)."""

_INTEGRATORS: Mapping[str, tuple[str, ...]] = {
    "continuous-python": METHODS,
    "continuous-compiled": INTEGRATORS,
    "sampled-python": INTERVAL_INTEGRATORS,
    "sampled-compiled": INTERVAL_INTEGRATORS,
}


def simulate(
    plant: str = "reduced_lugre",
    design: str | None = "paper_reduced",
    reference: ReferenceSignal = PAPER_STEP,
    scenario: Scenario | str = "ideal",
    *,
    backend: str = "auto",
    integrator: str | None = None,
    leakage: float = 0.0,
    friction: float = 0.0,
    adaptive: bool = True,
    params: Parameters | None = None,
    actual: Parameters | None = None,
    gains: Mapping[str, float] | None = None,
    x0: Sequence[float] | None = None,
    dhat0: Sequence[float] | None = None,
    spool: Sequence[float] | None = None,
    frozen: Sequence[str] = (),
    label: str = "",
    rig: Rig | None = None,
) -> SimulationResult:
    """Simulate ``plant`` under ``design`` tracking ``reference`` as ``scenario`` says.

    Parameters
    ----------
    plant : str
        ``"reduced"``, ``"reduced_lugre"``, ``"full"``, ``"full_lugre"`` (or the emitted
        name, ``"nhm_reduced_plant_lugre"``...); under a valve scenario its servo-valve twin.
    design : str or None
        A design of the manifest (:func:`nhm_sym.manifest.designs`); None runs the plant
        open loop with ``spool`` held.
    reference : StepSignal, RampHoldSignal or SineSignal
        Evaluated with as many derivatives as the design's ``r`` port takes.
    scenario : Scenario or str
        How the loop is run: duration, output grid, solver, tolerance, valve stroke, the
        rig; a name is a preset of :data:`~nhm_sym.sim.scenario.SCENARIOS` (``"ideal"``,
        ``"rig"``).
    backend : str
        One of :data:`BACKENDS`: ``"auto"`` (the default), ``"python"``, ``"compiled"`` or
        a backend by its full name (see :mod:`nhm_sym.sim.backends`).
    integrator : str, optional
        How the plant is integrated (see :mod:`nhm_sym.sim.backends`); default the
        scenario's.
    leakage, friction : float
        Relative deviation of the plant's ``c_i`` and ``C_i`` from nominal (``0.1`` is
        +10 %); > -1. The controller keeps the nominal values.
    adaptive : bool
        False freezes the estimates at ``dhat0``.
    params : Parameters, optional
        The law's nominal parameters (default Table II; the scenario's valve bandwidth
        and damping where it sets them).
    actual : Parameters, optional
        The plant's own parameters, apart from the law's (default
        ``params.perturbed(friction, leakage)``; if given, ``friction`` and ``leakage``
        must be 0: the deviations are in it). Given whole, its valve too: the scenario's
        valve bandwidth and damping reach the law's ``params``, not these (a campaign draws
        the plant's valve apart from the law's); a caller who moves the valve puts it here.
    gains : mapping, optional
        Design constants by name (``{"L1": 10.0}``); the rest keep the emitted defaults,
        or, for a design with a gain rule, the rule's for ``scenario``.
    x0 : sequence, optional
        Initial plant state (bristle states included); default the hold equilibrium of
        the plant at ``reference.start`` (velocities zero, spool feeding the rod side).
    dhat0 : sequence, optional
        Initial estimates (the paper's ``s_j0``), >= 0; default zeros. Python loops only.
    spool : sequence, optional
        Open loop only: the spool positions held, m; default the hold spool.
    frozen : sequence of str
        Plant states whose derivatives are set to zero (held at ``x0``). Python loops only.
    label : str
        Stored in ``meta``.
    rig : Rig, optional
        The rig the run is on (:func:`nhm_sym.load_rig`): its physical parameters are the
        law's and the plant's (so not with ``params``; ``actual`` may still set a plant off
        them), its rate, delay, sensors and valve are laid over ``scenario``
        (:meth:`Rig.over`), a design's internal preload is the rig's under ``gains``, and
        ``meta["rig"]`` records the file, its SHA-256 and every parameter in force.

    Returns
    -------
    SimulationResult
        ``stop_reason`` is None if ``t_end`` was reached; ``meta["backend"]`` says which
        loop ran; a sampled run's ``samples`` hold what its controller saw.

    Raises
    ------
    ParameterError, ShapeError, DomainError, DesignError
        On invalid arguments, before anything is integrated.
    TypeError
        On an unknown keyword option.
    """
    if rig is not None:
        params, scenario, gains = on_rig(rig, design, scenario, params, gains)
    prepared = prepare(plant, design, reference, scenario, leakage=leakage, friction=friction,
                       adaptive=adaptive, params=params, actual=actual, gains=gains, x0=x0,
                       dhat0=dhat0, spool=spool, frozen=frozen, label=label)  # fmt: skip
    if rig is not None:
        prepared = replace(prepared, meta={**prepared.meta, "rig": rig.record()})
    return run(prepared, backend=backend, integrator=integrator)


def on_rig(rig: Rig, design: str | None, scenario: Scenario | str, params: Parameters | None,
           gains: Mapping[str, float] | None,
           ) -> tuple[Parameters, Scenario, dict[str, float] | None]:  # fmt: skip
    """What a run on ``rig`` takes: the rig's parameters (for the law and the plant), the
    rig laid over ``scenario``, and ``gains`` over the rig's preload of ``design``."""
    from ..rig import Rig

    if not isinstance(rig, Rig):
        raise ParameterError(f"rig must be a Rig (nhm_sym.load_rig), got {rig!r}")
    if params is not None:
        raise ParameterError("give rig or params, not both: the rig's parameters are the "
                             "law's and the plant's (Rig.with_params sets some)")  # fmt: skip
    ruled = None
    if design is not None:
        ruled = {**rig.preload_gains(design), **dict(gains or {})}
    return rig.params, rig.over(scenario_of(scenario)), ruled or None


def choose_backend(prepared: PreparedRun, backend: str = "auto",
                   integrator: str | None = None) -> tuple[str, str]:  # fmt: skip
    """The backend (a full name) and integrator that :func:`run` uses for ``prepared``."""
    if backend not in BACKENDS:
        raise ParameterError(f"backend = {backend!r}; known: {list(BACKENDS)}")
    kind = "sampled" if prepared.scenario.sampled else "continuous"
    if backend == "auto":
        compiled_only = integrator is not None and integrator not in METHODS
        if kind == "continuous":
            backend = "continuous-compiled" if compiled_only else "continuous-python"
        else:
            backend = "sampled-python" if _python_only(prepared) else "sampled-compiled"
    elif backend in ("python", "compiled"):
        backend = f"{kind}-{backend}"
    elif not backend.startswith(kind):
        other = "continuous" if kind == "sampled" else "sampled"
        raise ParameterError(
            f"backend = {backend!r} runs a {other} loop; this scenario's loop is {kind} "
            f"({'a' if kind == 'sampled' else 'no'} control_rate)"
        )
    if backend.endswith("compiled"):
        if prepared.design is None:
            raise ParameterError(f"backend {backend!r} needs a design (open loop: 'python')")
        if _python_only(prepared):
            raise ParameterError(f"backend {backend!r} does not take "
                                 f"{', '.join(_python_only(prepared))}; drop it or use "
                                 "backend='python'")  # fmt: skip
    scenario = prepared.scenario
    default = {"continuous-python": scenario.method, "continuous-compiled": DEFAULT_INTEGRATOR}
    chosen = (
        integrator if integrator is not None else default.get(backend, scenario.interval_integrator)
    )
    if chosen not in _INTEGRATORS[backend]:
        raise ParameterError(
            f"integrator = {chosen!r}: backend {backend!r} takes one of "
            f"{list(_INTEGRATORS[backend])}"
        )
    return backend, chosen


def _python_only(prepared: PreparedRun) -> tuple[str, ...]:
    """What of ``prepared`` only the Python loops run: the options ``dhat0``, ``spool`` and
    ``frozen``; in a sampled loop a velocity estimator other than the difference (the
    compiled sampled loop differences)."""
    velocity = prepared.scenario.velocity
    sampled = prepared.scenario.sampled and velocity != "difference"
    return prepared.given + ((f"scenario.velocity = {velocity!r}",) if sampled else ())


def run(prepared: PreparedRun, *, backend: str = "auto",
        integrator: str | None = None) -> SimulationResult:  # fmt: skip
    """Integrate ``prepared`` by ``backend`` with ``integrator`` (see the module)."""
    if not isinstance(prepared, PreparedRun):
        raise ParameterError(f"run needs a PreparedRun (nhm_sym.sim.prepare), got {prepared!r}")
    chosen, how = choose_backend(prepared, backend, integrator)
    scenario = prepared.scenario
    if chosen == "continuous-compiled":
        return run_compiled_continuous(prepared, how)
    if chosen == "continuous-python":
        if how != scenario.method:
            prepared = with_integrator(prepared, replace(scenario, method=how))
        return run_continuous(prepared)
    if how != scenario.interval_integrator:
        prepared = with_integrator(prepared, replace(scenario, interval_integrator=how))
    if chosen == "sampled-compiled":
        return run_compiled_sampled(prepared)
    return run_sampled(prepared)

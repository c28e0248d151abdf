"""The FMU model of a design's stateful C controller (Co-Simulation only), from the manifest.

Choices (the FMI names and numbers a user sees):

- One communication step is one sample: ``fmi2DoStep`` must be called with a step equal to
  the parameter ``dt`` (to :data:`STEP_RTOL`); the FMU refuses any other (``fmi2Error``).
- Inputs: the measurements, named as the law's state elements (``y1``, ``v1``, ...), starting
  at the hold state of the design's first plant, and ``setpoint`` [m], the target of the
  tracked output, starting at 0 (the hold position). The controller starts at rest at the
  measurements it has when initialization ends (``<prefix>_init``'s ``y0``).
- Outputs (``discrete``): the spool commands (``u1``, ...) and the law's errors
  (``e1``, ...), both computed at a sample from its measurements, the reference and the
  estimates before the update; after initialization the command is 0 and the errors are the
  law's at the start.
- The default ``dt``: the rig preset's sample period (``RigLimits().sample_rate``) for a design
  whose gains the rig's gain rule sets (the manifest's ``gain_rule``): its emitted gains are
  the rule's at that rate; :data:`DEFAULT_DT` for the others.
- Parameters: every element of the law's parameter vector by name, with the manifest's
  unit (left out where the manifest gives none an SI unit, e.g. ``see Dhat``: it is then in
  the description) and default, plus ``dt`` [s] and ``rate`` [rad/s].
- A sample whose measurements the controller refuses (outside the law's domain, or an
  overflow) is ``fmi2Discard``: the C leaves its state untouched and writes the safe command
  u = 0, which becomes the output; the errors keep their last values; time does not advance
  (``fmi2LastSuccessfulTime`` is the step's start) and the next sample may be taken. It is
  not ``fmi2Error`` because the instance stays usable, as the C's state does.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from ..errors import GenerationError
from ..rig_gains import RigLimits
from .fmu import (
    SET_ALWAYS,
    SET_INIT,
    SET_NEVER,
    FmuModel,
    FmuVariable,
    domain_checks,
    function_entry,
    param_rules,
    unit_exponents,
)

__all__ = [
    "CONTROLLER_RATE",
    "DEFAULT_DT",
    "DEFAULT_SAMPLES",
    "STEP_RTOL",
    "controller_model",
    "controller_names",
    "default_dt",
]

CONTROLLER_RATE = 20.0
"""rad/s, default ``rate`` (a of the reference filter): the paper's step, as
``nhm_sym.controller.DEFAULT_RATE`` (a test keeps the two equal; the build side does not
import the run side)."""

DEFAULT_DT = 5.0e-4
"""s, default sample period of a design with fixed gains: 2 kHz, the rate at which our ideal
designs meet their targets."""

DEFAULT_SAMPLES = 1000
"""Samples of the DefaultExperiment (its stop time is this many ``dt``): FMPy's
``simulate_fmu`` doubles its communication step until a run has at most 1000 of them, and a
controller FMU refuses any step but ``dt``, so a longer default run would fail at the first
step."""

STEP_RTOL = 1.0e-9
"""How far a communication step may be from ``dt``, relative: rounding of a master's time
arithmetic, far below any other sample period a user could mean."""


def controller_names(manifest: Mapping[str, Any]) -> dict[str, str]:
    """Design -> the prefix of its stateful controller, for the designs that have one."""
    designs = manifest.get("designs", {})
    return {d: str(v["stateful_controller"]) for d, v in designs.items()
            if v.get("stateful_controller")}  # fmt: skip


def default_dt(manifest: Mapping[str, Any], design: str) -> float:
    """s, the FMU's default sample period for ``design`` (see the module's choices)."""
    if manifest["designs"][design].get("gain_rule"):
        rate = RigLimits().sample_rate
        if rate is None:
            raise GenerationError(f"{design}: the rig preset has no sample rate for its gains")
        return 1.0 / rate
    return DEFAULT_DT


def _start(
    manifest: Mapping[str, Any], design: Mapping[str, Any], elements: Sequence[str]
) -> list[float]:
    """The measurements' start: the hold state of the design's first plant, by name."""
    plant = manifest["plants"][design["plants"][0]]["function"]
    states = function_entry(manifest, plant)["inputs"][0]["elements"]
    hold = manifest["initial_states"][plant]["hold_state"]
    missing = [e for e in elements if e not in states]
    if missing:
        raise GenerationError(f"{plant} has no states {missing} the controller measures")
    return [float(hold[states.index(e)]) for e in elements]


def _unit(unit: str) -> str:
    """The unit as the FMU declares it, or "" where it is no SI unit expression."""
    try:
        unit_exponents(unit)
    except GenerationError:
        return ""
    return unit


def _variables(
    y: Mapping[str, Any], start: Sequence[float], u: Mapping[str, Any],
    e: Mapping[str, Any], params: Mapping[str, Any], output: str, dt: float
) -> list[FmuVariable]:  # fmt: skip
    """Measurements, setpoint, commands, errors, parameters, dt and rate, in r[] order."""
    vs: list[FmuVariable] = []

    def add(name: str, *rest: Any, **kw: Any) -> None:
        vs.append(FmuVariable(name, len(vs), *rest, **kw))

    for el, unit, s in zip(y["elements"], y["units"], start, strict=True):
        add(el, "input", "continuous", None, s, unit, f"measurement {el}", SET_ALWAYS)
    add("setpoint", "input", "continuous", None, 0.0, y["units"][y["elements"].index(output)],
        f"target of {output}, held over the sample", SET_ALWAYS)  # fmt: skip
    for port, what in ((u, "spool command"), (e, "tracking or virtual-control error")):
        for el, unit in zip(port["elements"], port["units"], strict=True):
            add(el, "output", "discrete", "calculated", None, unit, f"{what} {el}", SET_NEVER)
    for el, unit, d in zip(params["elements"], params["units"], params["defaults"], strict=True):
        fmu_unit = _unit(unit)
        text = f"parameter {el}" + ("" if fmu_unit else f" [{unit}]")
        add(el, "parameter", "fixed", "exact", float(d), fmu_unit, text, SET_INIT)
    add("dt", "parameter", "fixed", "exact", dt, "s",
        "sample period: every communication step must be this", SET_INIT)  # fmt: skip
    add("rate", "parameter", "fixed", "exact", CONTROLLER_RATE, "rad/s",
        "a of the reference filter (a/(s+a))^(n+1)", SET_INIT)  # fmt: skip
    return vs


def controller_model(manifest: Mapping[str, Any], design: str) -> FmuModel:
    """The Co-Simulation FMU model of ``design``'s stateful controller."""
    known = controller_names(manifest)
    if design not in known:
        raise GenerationError(f"no stateful controller of design {design!r}; known: {list(known)}")
    prefix, spec = known[design], manifest["designs"][design]
    law = function_entry(manifest, spec["controller"])
    y, params = law["inputs"][0], law["params"]
    ins, outs = [p["name"] for p in law["inputs"]], [p["name"] for p in law["outputs"]]
    if ins[1:] != ["r", "dhat"] or outs != ["u", "dhat_dot", "e"]:
        raise GenerationError(
            f"{law['name']}: not a law (u, dhat_dot, e) = f(state, r, dhat, p) in the manifest"
        )
    u, e = law["outputs"][0], law["outputs"][2]
    dt = default_dt(manifest, design)
    vs = _variables(y, _start(manifest, spec, y["elements"]), u, e, params, spec["output"], dt)
    names = [v.name for v in vs]
    if len(set(names)) != len(names):
        raise GenerationError(f"{prefix}: FMU variable names collide: {sorted(names)}")
    ny, nu, ne, npar = y["size"], u["size"], e["size"], params["size"]
    layout = (("NHM_Y0", 0), ("NHM_NY", ny), ("NHM_SP", ny), ("NHM_U0", ny + 1),
              ("NHM_NU", nu), ("NHM_E0", ny + 1 + nu), ("NHM_NE", ne),
              ("NHM_P0", ny + 1 + nu + ne), ("NHM_NP", npar),
              ("NHM_DT", ny + 1 + nu + ne + npar), ("NHM_RATE", ny + 2 + nu + ne + npar),
              ("NHM_NR", law["inputs"][1]["size"]), ("NHM_ND", law["inputs"][2]["size"]),
              ("NHM_STEP_RTOL", STEP_RTOL))  # fmt: skip
    law_name = law["name"]
    return FmuModel(
        name=prefix,
        function=prefix,
        description=f"Stateful controller of design {design}, one sample per step: {law['doc']}",
        me=False,
        cs=True,
        model_template="controller.c.jinja",
        variables=tuple(vs),
        layout=layout,
        nominals=(),
        param_defaults=tuple(float(v) for v in params["defaults"]),
        domain=domain_checks(law, {y["name"]: "y[{i}]"}, params["elements"]),
        c_files=(f"{prefix}.c", f"{prefix}.h", f"{law_name}.c", f"{law_name}.h", "nhm_common.h"),
        param_rules=param_rules(params),
        instance_state=f"{prefix}_t ctl; /* the C controller's state */",
        law=law_name,
        step_size=dt,
        variable_step=False,
        stop_time=DEFAULT_SAMPLES * dt,
    )

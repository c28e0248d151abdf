"""FMI 2.0 FMUs of emitted functions: modelDescription.xml and the fmi2 C glue, from templates.

The builder is generic: an :class:`FmuModel` (the model's variables with value references,
causality, variability, units, start values, plus what its model template needs) is rendered
through ``templates/fmu/modelDescription.xml.jinja`` and ``templates/fmu/fmi2_glue.c.jinja``,
which includes one model template (``plant.c.jinja`` for plants). The one place that reads the
manifest is :func:`plant_model` (and :func:`plant_names`); retargeting to new manifest keys
touches only those.

Choices (the FMI names and numbers a user sees):

- Variable names are the manifest's element names (flat naming): the states (``y1``, ``p1``,
  ...) are outputs with ``initial="exact"`` and the hold state as start; their derivatives are
  ``der(<state>)``; the inputs (``u1``, ...) start at the hold input; every parameter is a
  ``fixed`` parameter by name with its default as start; ``solver_step`` [s] is the largest
  substep of the Co-Simulation integrator.
- Units are the manifest's unit strings, each defined by its SI base-unit exponents.
- One FMU per plant with both interfaces (Model Exchange and Co-Simulation), one binary.
- A plant whose manifest entry (``plants``) has Coulomb friction integrates its stick-slip as
  Filippov's sliding mode, as the simulator does (``templates/fmu/plant.c.jinja``): every
  state with the role ``velocity`` has a mode and, in Model Exchange, an event indicator
  (its guard: > 0 while the mode holds), in the order of the states.
"""

from __future__ import annotations

import hashlib
import importlib.resources
import json
import re
import uuid
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import sympy as sp

from ..errors import GenerationError
from ..rules import rule_from_manifest
from .c.render import environment

__all__ = [
    "SOLVER_STEP",
    "STEP_NAME",
    "DomainCheck",
    "FmuModel",
    "FmuVariable",
    "domain_checks",
    "function_entry",
    "param_rules",
    "plant_model",
    "plant_names",
    "render_fmu",
    "unit_exponents",
]

STEP_NAME = "solver_step"
"""Name of the Co-Simulation integrator's step-size parameter."""

SOLVER_STEP = 1.0e-5
"""Default largest SDIRK2 substep in s. The error is second order in it (tests/test_fmu.py states
the bound against the CasADi plant); larger steps stay stable (L-stable scheme) but lose
accuracy on the hydraulic modes, smaller ones cost proportionally more."""

STOP_TIME = 1.0
"""DefaultExperiment stop time in s (a tool's default run length, nothing physical)."""

OUTPUT_STEP = 1.0e-3
"""DefaultExperiment step size in s: FMPy's default output interval and communication step."""

SET_NEVER, SET_INIT, SET_ALWAYS = 0, 1, 2
"""What a setter may do to a variable, as the glue's NHM_SET_* codes."""

_BASE_UNITS = ("kg", "m", "s", "A", "K", "mol", "cd", "rad")
_kg, _m, _s, _A, _K, _mol, _cd, _rad = sp.symbols(_BASE_UNITS, positive=True)
_UNITS: Mapping[str, sp.Expr] = {
    "kg": _kg, "m": _m, "s": _s, "A": _A, "K": _K, "mol": _mol, "cd": _cd, "rad": _rad,
    "N": _kg * _m / _s**2, "Pa": _kg / (_m * _s**2), "J": _kg * _m**2 / _s**2,
    "W": _kg * _m**2 / _s**3, "V": _kg * _m**2 / (_s**3 * _A), "Hz": 1 / _s,
}  # fmt: skip
"""Unit symbols the manifest may use, in SI base units."""


@dataclass(frozen=True)
class FmuVariable:
    """One ScalarVariable (all are Real); ``vr`` is its value reference and its index in r[]."""

    name: str
    vr: int
    causality: str
    variability: str
    initial: str | None
    start: float | None
    unit: str
    description: str
    settable: int
    nominal: float | None = None
    derivative: int | None = None  # 1-based index of the state this is the derivative of


@dataclass(frozen=True)
class DomainCheck:
    """One domain rule as C: ``check`` is true inside the domain, ``value`` the element."""

    element: str
    check: str
    value: str
    what: str


@dataclass(frozen=True)
class FmuModel:
    """What the templates need to render one FMU."""

    name: str
    function: str
    description: str
    me: bool
    cs: bool
    model_template: str
    variables: tuple[FmuVariable, ...]
    layout: tuple[tuple[str, float], ...]  # C #defines: value-reference layout, constants
    nominals: tuple[float, ...]
    param_defaults: tuple[float, ...]
    domain: tuple[DomainCheck, ...]
    c_files: tuple[str, ...]  # the generated C the FMU compiles, beside generated/c
    param_rules: tuple[DomainCheck, ...] = ()  # each parameter's rule, to name a broken one
    instance_state: str = ""  # a C member the model template keeps in the instance
    law: str = ""  # the control law a controller's template calls (plants: unused)
    step_size: float = OUTPUT_STEP  # DefaultExperiment step size in s
    variable_step: bool = True  # canHandleVariableCommunicationStepSize
    stop_time: float = STOP_TIME  # DefaultExperiment stop time in s
    # A Coulomb plant's velocity states (0-based): each gets a stick-slip mode and, in Model
    # Exchange, an event indicator. Empty: no stick-slip handling (smooth friction).
    coulomb: tuple[int, ...] = ()

    @property
    def header(self) -> str:
        return f"{self.function}.h"

    @property
    def glue(self) -> str:
        return f"{self.name}_fmi2.c"


def unit_exponents(unit: str) -> tuple[tuple[str, int], ...]:
    """SI base-unit exponents of a manifest unit string, e.g. ``"m^3/(s Pa)"``."""
    text = re.sub(r"\s+", "*", unit.strip()).replace("^", "**")
    try:
        expr = sp.sympify(text, locals=dict(_UNITS))
    except (sp.SympifyError, SyntaxError, TypeError) as exc:
        raise GenerationError(f"unit {unit!r} cannot be parsed") from exc
    powers = sp.Mul.make_args(sp.powsimp(sp.expand_power_base(expr, force=True), force=True))
    out: dict[str, int] = {}
    for factor in powers:
        if factor == 1:
            continue
        base, exp = factor.as_base_exp()
        if base not in _UNITS.values() or str(base) not in _BASE_UNITS or not exp.is_integer:
            raise GenerationError(f"unit {unit!r}: {factor} is not a known SI unit power")
        out[str(base)] = out.get(str(base), 0) + int(exp)
    return tuple((b, out[b]) for b in _BASE_UNITS if out.get(b, 0) != 0)


def plant_names(manifest: Mapping[str, Any]) -> list[str]:
    """The plants to build FMUs of: every function the manifest gives a hold state."""
    return list(manifest["initial_states"])


def function_entry(manifest: Mapping[str, Any], name: str) -> Mapping[str, Any]:
    """The manifest's entry of the function ``name``."""
    for f in manifest["functions"]:
        if f["name"] == name:
            return dict(f)
    raise GenerationError(f"the manifest has no function {name!r}")


def domain_checks(
    entry: Mapping[str, Any], offsets: Mapping[str, str], params: Sequence[str]
) -> tuple[DomainCheck, ...]:
    psyms = {n: sp.Symbol(n) for n in params}
    cnames = {psyms[n]: sp.Symbol(f"p[{i}]") for i, n in enumerate(params)}
    checks = []
    for d in entry["domain"]:
        if d["input"] not in offsets:
            raise GenerationError(f"{entry['name']}: domain input {d['input']!r} is no port")
        value = offsets[d["input"]].format(i=d["index"])
        lo, hi = (sp.ccode(sp.sympify(d[k], locals=psyms).subs(cnames)) for k in ("lower", "upper"))
        op = "<" if d["strict"] else "<="
        check = f"{lo} {op} {value} && {value} {op} {hi}"
        checks.append(DomainCheck(d["element"], check, value, d["what"].replace('"', "'")))
    return tuple(checks)


def param_rules(params: Mapping[str, Any]) -> tuple[DomainCheck, ...]:
    """Each parameter's rule of the manifest (``null``: any finite value) as C on ``p[i]``,
    with the semantics of :class:`nhm_sym.rules.Rule`: ``strict`` is the lower bound's,
    the upper bound is inclusive."""
    checks = []
    rules = params.get("rules") or [None] * params["size"]
    for i, (el, entry) in enumerate(zip(params["elements"], rules, strict=True)):
        rule = rule_from_manifest(entry)
        if rule is None:
            continue
        value = f"p[{i}]"
        check = f"{rule.lower!r} {'<' if rule.strict else '<='} {value}"
        if rule.upper is not None:
            check += f" && {value} <= {rule.upper!r}"
        text = f"{el} {rule.what}" + (f" ({rule.why})" if rule.why else "")
        checks.append(DomainCheck(el, check, value, text.replace('"', "'").replace("%", "%%")))
    return tuple(checks)


def _nominals(entry: Mapping[str, Any], state: Mapping[str, Any]) -> tuple[float, ...]:
    """Each state's domain bound magnitude at the default parameters, else 1 (its SI unit)."""
    params = entry["params"]
    values = {sp.Symbol(n): v for n, v in zip(params["elements"], params["defaults"], strict=True)}
    nominal = [1.0] * state["size"]
    for d in entry["domain"]:
        if d["input"] == state["name"]:
            bounds = [abs(float(sp.sympify(d[k]).subs(values))) for k in ("lower", "upper")]
            if max(bounds) > 0:
                nominal[d["index"]] = max(bounds)
    return tuple(nominal)


def _plant_variables(
    state: Mapping[str, Any],
    deriv: Mapping[str, Any],
    inputs: Mapping[str, Any],
    params: Mapping[str, Any],
    hold: Mapping[str, Any],
    nominals: Sequence[float],
) -> list[FmuVariable]:
    """States, their derivatives, inputs, parameters and the solver step, in r[] order."""
    vs: list[FmuVariable] = []

    def add(name: str, *rest: Any, **kw: Any) -> None:
        vs.append(FmuVariable(name, len(vs), *rest, **kw))

    for i, (el, unit) in enumerate(zip(state["elements"], state["units"], strict=True)):
        start = float(hold["hold_state"][i])
        add(el, "output", "continuous", "exact", start, unit, f"state {el}", SET_INIT,
            nominal=nominals[i])  # fmt: skip
    for i, unit in enumerate(deriv["units"]):
        el = state["elements"][i]
        add(f"der({el})", "local", "continuous", None, None, unit, f"time derivative of {el}",
            SET_NEVER, derivative=i + 1)  # fmt: skip
    for i, (el, unit) in enumerate(zip(inputs["elements"], inputs["units"], strict=True)):
        start = float(hold["hold_input"][i])
        add(el, "input", "continuous", None, start, unit, inputs["doc"], SET_ALWAYS)
    for el, unit, default in zip(
        params["elements"], params["units"], params["defaults"], strict=True
    ):
        add(el, "parameter", "fixed", "exact", float(default), unit, f"parameter {el}", SET_INIT)
    add(STEP_NAME, "parameter", "fixed", "exact", SOLVER_STEP, "s",
        "largest substep of the Co-Simulation SDIRK2 integrator", SET_INIT)  # fmt: skip
    return vs


def plant_model(manifest: Mapping[str, Any], name: str) -> FmuModel:
    """The FMU model of the plant ``name``: states, their derivatives, inputs, parameters.

    Reads the manifest's function entry (first input port: the state, second: the inputs,
    first output: the state derivative) and ``initial_states[name]`` for the start values.
    """
    entry = function_entry(manifest, name)
    hold = manifest["initial_states"][name]
    state, inputs = entry["inputs"][0], entry["inputs"][1]
    deriv, params = entry["outputs"][0], entry["params"]
    nx, nu, npar = state["size"], inputs["size"], params["size"]
    if len(entry["inputs"]) != 2 or deriv["size"] != nx or len(hold["hold_state"]) != nx:
        raise GenerationError(f"{name}: not a plant x' = f(x, u, p) in the manifest")
    nominals = _nominals(entry, state)
    coulomb = _coulomb_velocities(manifest, name, state)
    vs = _plant_variables(state, deriv, inputs, params, hold, nominals)
    names = [v.name for v in vs]
    if len(set(names)) != len(names):
        raise GenerationError(f"{name}: FMU variable names collide: {sorted(names)}")
    layout = (("NHM_X0", 0), ("NHM_NX", nx), ("NHM_DX0", nx), ("NHM_U0", 2 * nx),
              ("NHM_NU", nu), ("NHM_P0", 2 * nx + nu), ("NHM_NP", npar),
              ("NHM_H", 2 * nx + nu + npar))  # fmt: skip
    offsets = {state["name"]: "x[{i}]", inputs["name"]: "c->r[NHM_U0 + {i}]"}
    return FmuModel(
        name=name,
        function=name,
        description=entry["doc"],
        me=True,
        cs=True,
        model_template="plant.c.jinja",
        variables=tuple(vs),
        layout=layout,
        nominals=nominals,
        param_defaults=tuple(float(v) for v in params["defaults"]),
        domain=domain_checks(entry, offsets, params["elements"]),
        param_rules=param_rules(params),
        c_files=(f"{name}.c", f"{name}.h", "nhm_common.h"),
        coulomb=coulomb,
        # decided when initialization ends, used while running
        instance_state=f"int slip[{len(coulomb)}]; /* stick-slip mode of each velocity */"
        if coulomb
        else "",
    )


def _coulomb_velocities(
    manifest: Mapping[str, Any], name: str, state: Mapping[str, Any]
) -> tuple[int, ...]:
    """The velocity states of ``name`` if the manifest gives it Coulomb friction, else ()."""
    frictions = {p["function"]: p.get("friction") for p in manifest.get("plants", {}).values()}
    if frictions.get(name) != "coulomb":
        return ()
    roles = state.get("roles") or []
    velocities = tuple(i for i, r in enumerate(roles) if r == "velocity")
    if not velocities:
        raise GenerationError(f"{name}: Coulomb friction, but no state has the role 'velocity'")
    return velocities


def _guid(model: FmuModel, tools: str) -> str:
    """A GUID that changes whenever the model or the templates do, and only then."""
    root = importlib.resources.files("nhm_sym.templates") / "fmu"
    h = hashlib.sha256(json.dumps([repr(model), tools]).encode())
    for n in sorted(p.name for p in root.iterdir() if p.name.endswith(".jinja")):
        h.update((root / n).read_bytes())
    return "{" + str(uuid.UUID(bytes=h.digest()[:16], version=4)) + "}"


def _context(model: FmuModel, versions: Mapping[str, str]) -> dict[str, Any]:
    tools = ", ".join(f"{k} {v}" for k, v in versions.items() if k != "generator")
    units = sorted({v.unit for v in model.variables if v.unit})
    states = [v for v in model.variables if v.causality == "output"]
    derivs = [v for v in model.variables if v.derivative is not None]
    return {
        **{f: getattr(model, f) for f in model.__dataclass_fields__},
        "header": model.header,
        "generator": versions["generator"],
        "tools": tools,
        "guid": _guid(model, tools),
        "units": [{"name": u, "exponents": unit_exponents(u)} for u in units],
        "compiled_sources": [model.glue, *(f for f in model.c_files if f.endswith(".c"))],
        "event_indicators": len(model.coulomb),
        # A state output is the state itself: it depends on that state only. A calculated
        # output (a controller's) is left without dependencies: it depends on every input.
        "outputs": [
            {
                "index": v.vr + 1,
                "dependencies": None if v.initial == "calculated" else str(v.vr + 1),
            }
            for v in states
        ],
        # Dependencies left out: a derivative depends on every state and input.
        "derivatives": [{"index": v.vr + 1, "dependencies": None} for v in derivs],
        "initial_unknowns": [
            {"index": i, "dependencies": None}
            for i in sorted(
                v.vr + 1
                for v in model.variables
                if v.derivative is not None or v.initial == "calculated"
            )
        ],
    }


def render_fmu(model: FmuModel, versions: Mapping[str, str]) -> dict[str, str]:
    """``{path in the FMU: text}`` of ``modelDescription.xml`` and ``sources/<glue>.c``."""
    env = environment("fmu")
    ctx = _context(model, versions)
    return {
        "modelDescription.xml": env.get_template("modelDescription.xml.jinja").render(m=ctx),
        f"sources/{model.glue}": env.get_template("fmi2_glue.c.jinja").render(m=ctx),
    }

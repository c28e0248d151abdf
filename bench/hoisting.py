"""Issue 13's benchmark: the hoisted per-call path against CasADi's C, and the controller step.

Per function (every control law and plant) and operating point, one C loop (``loop.c``)
times, interleaved round by round: our one-call ``<name>`` (``our_c``), our per-call path
``<name>_eval`` after ``<name>_hoist`` once (``our_eval``), the C before hoisting
(``before``: ``generated/c`` at :data:`BEFORE`, renamed ``<name>_before``), CasADi's
CodeGenerator C (``casadi_c``) and an empty callee (``noop``). Every implementation's
outputs are checked against the CasADi Function first. The ratio reported is the median
over rounds of ``our_eval`` over ``casadi_c`` in the same round.

Operating points (:func:`operating_points`): ``hold`` (the hold equilibrium the
simulator starts at, the reference at rest, zero estimates), ``mid_motion`` (the state,
reference and estimates :data:`MID_TIME` into the 10 mm step on the LuGre plant, our
design closing the loop at 1 kHz and the paper's fed the same measurements), and
``saturated``: the laws at ``mid_motion`` with every smoothing width scaled by
:data:`SATURATE`, so each ``tanh`` sits in its saturated branch; the plants (which
smooth nothing) at ``mid_motion`` with the spools at the stroke. Each servo-valve plant
(``<plant>_valve``) at the point of its plant, each spool at rest at its plant's opening
(:func:`with_valves`).

The controller step (``step.c``): ``<prefix>_step`` of our full design at 1 kHz on
measurements recorded along the step, the struct restored from its recorded bytes every
:data:`STEP_VARIANTS` steps (the restore is timed alone too), double and float.

Instructions per call (callgrind, ``-O2 -g``) at ``mid_motion``: before hoisting, the
one-call function and the per-call path, and CasADi's C.
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from nhm_sym import equilibrium, experiments, generated, sim
from nhm_sym.controller import Controller, default_start
from nhm_sym.controller_ref import HeldPlant
from nhm_sym.emit.casadi import casadi_function
from nhm_sym.emit.spec import FunctionSpec
from nhm_sym.params import Parameters

from . import cloop, percall, profile

BEFORE = "c99e1a6195a9ea227a2945be24ce74b49dfeba6e"
"""The commit whose ``generated/c`` is the C before hoisting (the merge onto the redesign)."""
RATIO_TARGET = 0.8
"""Issue 13: every per-call path at most 0.8 of CasADi's C, at -O2 and -O3 -march=native."""
STEP_TARGET_NS = 300.0
"""Issue 13: a whole controller step of the complete system, ns."""
POINTS = ("hold", "mid_motion", "saturated")
MID_TIME = 0.1
"""s into the 10 mm step (a = 20 rad/s: the reference is moving fastest around 0.15 s)."""
DT = 1e-3
"""s, the controller's sample period (issue 13's 1 kHz)."""
WIDTHS = ("eps_f", "eps_v", "eps_vel", "eps_p")
"""The laws' smoothing widths (tanh(s/eps)); the saturated point scales them."""
SATURATE = 1e-3
"""Factor on the smoothing widths at ``saturated``: arguments of tanh 1000 times larger."""
STEP_VARIANTS = 16
"""Recorded samples the step loop cycles through before restoring the struct."""
FAMILIES = {
    "full": ("ours", "paper", "nhm_plant", "nhm_plant_lugre"),
    "reduced": ("ours_reduced", "paper_reduced", "nhm_reduced_plant", "nhm_reduced_plant_lugre"),
}
"""State family -> (our design, the paper's on the same states, Coulomb plant, LuGre plant)."""
RIG = {"full": "ours_rig", "reduced": "ours_rig_reduced"}
"""State family -> our rig design, fed the same measurements as the paper's (its laws
smooth nothing, so their ``saturated`` point is their ``mid_motion`` one)."""
STEPPED = {"ours": "full", "ours_rig": "full", "ours_rig_reduced": "reduced"}
"""The designs whose controller step is timed, and the family whose recording drives it."""
BENCH_DIR = Path(__file__).resolve().parent
BUILD = cloop.BUILD_DIR / "hoisting"


# --- operating points ---------------------------------------------------------------------


def _law_inputs(design: str, y: np.ndarray, ctl: Controller) -> list[np.ndarray]:
    return [np.array(y, dtype=float), np.array(ctl.state.reference, dtype=float),
            np.array(ctl.state.estimates, dtype=float), np.array(ctl.p, dtype=float)]  # fmt: skip


def _mid_motion(family: str) -> dict[str, Any]:
    """Our design's loop on the LuGre plant to :data:`MID_TIME`; every function's inputs
    there, and the recorded measurements and structs (double, float) of the designs of
    :data:`STEPPED` in ``family``, for the step benchmark."""
    ours, paper, coulomb, lugre = FAMILIES[family]
    rig = RIG[family]
    actual = Parameters().perturbed(**experiments.TARGET_CASE)
    x0 = experiments.initial_state(ours, **experiments.TARGET_CASE)
    if x0 is None:
        x0 = equilibrium.hold_equilibrium(lugre, actual, experiments.STEP.initial).x
    plant = HeldPlant(lugre, actual, DT, x0, Parameters().xv_max)
    names = sim.function_info(sim.designs()[ours].controller).inputs[0].elements
    setpoint = experiments.STEP.initial + experiments.STEP.amplitude
    y0 = plant.measure(names)
    ctls = {d: Controller(d, DT, y0=y0, rate=experiments.STEP.rate) for d in (ours, paper, rig)}
    stepped = [d for d, f in STEPPED.items() if f == family]
    singles = {d: Controller(d, DT, y0=y0, rate=experiments.STEP.rate, precision="float")
               for d in stepped}  # fmt: skip
    u = np.zeros(2)
    record: list[tuple[np.ndarray, dict[str, dict[str, bytes]]]] = []
    steps = int(round(MID_TIME / DT))
    out: dict[str, Any] = {}
    for k in range(steps + STEP_VARIANTS):
        y = plant.measure(names)
        if k == steps:
            out["laws"] = {d: _law_inputs(d, y, c) for d, c in ctls.items()}
            state = np.array(plant.x)
            out["plants"] = {
                lugre: [state, u.copy(), sim.param_vector(sim.function_info(lugre), actual)],
                coulomb: [plant.measure(sim.function_info(coulomb).inputs[0].elements),
                          u.copy(), sim.param_vector(sim.function_info(coulomb), actual)],
            }  # fmt: skip
        if k >= steps:
            record.append((y, {d: {"double": ctls[d].raw(), "float": singles[d].raw()}
                               for d in stepped}))  # fmt: skip
        for single in singles.values():
            single.step(y, setpoint)  # float, alongside: its struct for the float step
        for d, c in ctls.items():
            cmd = c.step(y, setpoint)
            if d == ours:
                u = cmd
        plant.advance(u)
    out["record"] = record
    out["setpoint"] = setpoint
    return out


def _hold(family: str) -> dict[str, Any]:
    ours, paper, coulomb, lugre = FAMILIES[family]
    out: dict[str, Any] = {"laws": {}, "plants": {}}
    for d in (ours, paper, RIG[family]):
        ctl = Controller(d, DT, rate=experiments.STEP.rate)
        out["laws"][d] = _law_inputs(d, default_start(d), ctl)
    for name in (coulomb, lugre):
        hold = generated.manifest()["initial_states"][name]
        p = sim.param_vector(sim.function_info(name), Parameters())
        out["plants"][name] = [np.array(hold["hold_state"]), np.array(hold["hold_input"]), p]
    return out


def _saturated(mid: dict[str, Any]) -> dict[str, Any]:
    out: dict[str, Any] = {"laws": {}, "plants": {}}
    for d, inputs in mid["laws"].items():
        info = sim.function_info(sim.designs()[d].controller)
        p = inputs[3].copy()
        for w in WIDTHS:
            if w in info.params.elements:
                p[info.params.elements.index(w)] *= SATURATE
        out["laws"][d] = [*inputs[:3], p]
    stroke = Parameters().xv_max
    for name, (x, u, p) in mid["plants"].items():
        out["plants"][name] = [x, np.where(u >= 0, stroke, -stroke), p]
    return out


VALVE_SUFFIX = "_valve"
"""A servo-valve plant is its plant's name plus this (``sim.plants()``)."""
SPOOL_STATES = ("xv", "dxv")
"""Per spool, the valve plant's states after its plant's: opening and its rate."""
STROKE_MARGIN = 1e-6
"""Relative: a spool state at the stroke sits this far inside it, because the loop scales
the states by up to ``1 + 1.5e-8`` per variant (``loop.c``), which would leave the domain
``|xv| <= xv_max`` there and time the domain error instead."""


def _valve_inputs(name: str, x: np.ndarray, u: np.ndarray, params: Parameters) -> list[np.ndarray]:
    """The valve plant ``name``'s inputs at its plant's state ``x`` and spool openings
    ``u``: each spool at rest there (rate 0, commanded where it is), just inside the stroke
    where ``u`` is at it (``saturated``: :data:`STROKE_MARGIN`)."""
    info = sim.function_info(name)
    inside = params.xv_max * (1 - STROKE_MARGIN)
    xv = np.clip(u, -inside, inside)
    spools = np.ravel(np.column_stack([xv, np.zeros_like(xv)]))
    want = [f"{s}{i + 1}" for i in range(len(u)) for s in SPOOL_STATES]
    got = list(info.inputs[0].elements[len(x) :])
    if got != want:
        raise RuntimeError(f"{name}: states after its plant's are {got}, not {want}")
    return [np.concatenate([x, spools]), xv, sim.param_vector(info, params)]


def with_valves(
    plants: Mapping[str, list[np.ndarray]], params: Parameters
) -> dict[str, list[np.ndarray]]:
    """``plants`` and, for each with a servo-valve twin, the twin at the same point."""
    out = dict(plants)
    emitted = set(sim.plants().values())
    for name, (x, u, _) in plants.items():
        if name + VALVE_SUFFIX in emitted:
            out[name + VALVE_SUFFIX] = _valve_inputs(name + VALVE_SUFFIX, x, u, params)
    return out


def operating_points() -> tuple[dict[str, dict[str, list[np.ndarray]]], dict[str, Any]]:
    """``{point: {function: inputs}}`` for every law and plant, and the step recordings."""
    points: dict[str, dict[str, list[np.ndarray]]] = {p: {} for p in POINTS}
    recordings = {}
    actual = Parameters().perturbed(**experiments.TARGET_CASE)
    for family in FAMILIES:
        mid = _mid_motion(family)
        recordings[family] = mid
        for point, data, params in (("hold", _hold(family), Parameters()),
                                    ("mid_motion", mid, actual),
                                    ("saturated", _saturated(mid), actual)):  # fmt: skip
            for d, inputs in data["laws"].items():
                points[point][sim.designs()[d].controller] = inputs
            points[point].update(with_valves(data["plants"], params))
    return points, recordings


# --- implementations ----------------------------------------------------------------------


def _prototype(spec: FunctionSpec, name: str) -> str:
    args = ["const double *"] * len(spec.all_inputs) + ["double *"] * len(spec.outputs)
    return f"int {name}({', '.join(args)});"


def eval_implementation(spec: FunctionSpec, c_dir: Path) -> cloop.Implementation:
    """``<name>_eval`` on a struct ``<name>_hoist`` filled once before the loop."""
    n_in = len(spec.inputs)
    args = ["&bench_h", *(f"arg[{k}]" for k in range(n_in)),
            *(f"res[{k}]" for k in range(len(spec.outputs)))]  # fmt: skip
    prelude = "\n".join([
        f'#include "{spec.name}.h"',
        f"static {spec.name}_hoisted bench_h;",
        f"#define BENCH_SETUP() {spec.name}_hoist(&bench_h, bench_in0 + bench_in_offset[{n_in}])",
    ])  # fmt: skip
    # no sources of its own: the one-call implementation links the same file
    return cloop.Implementation("our_eval", (), (c_dir,), prelude,
                                f"{spec.name}_eval({', '.join(args)})")  # fmt: skip


def has_before(name: str) -> bool:
    """Whether ``generated/c`` at :data:`BEFORE` holds ``name`` (the servo-valve plants
    came after it)."""
    proc = subprocess.run(["git", "cat-file", "-e", f"{BEFORE}:generated/c/{name}.c"],
                          cwd=BENCH_DIR.parent, capture_output=True)  # fmt: skip
    return proc.returncode == 0


def before_implementation(spec: FunctionSpec, root: Path) -> cloop.Implementation:
    """The C at :data:`BEFORE`, its function renamed ``<name>_before`` (it links beside ours)."""
    out = root / spec.name
    out.mkdir(parents=True, exist_ok=True)
    new = f"{spec.name}_before"
    for suffix in ("c", "h"):
        text = _git_show(f"generated/c/{spec.name}.{suffix}")
        text = text.replace(f'#include "{spec.name}.h"', f'#include "{new}.h"')
        text = text.replace(f"int {spec.name}(", f"int {new}(")
        text = text.replace(f"{spec.name.upper()}_H", f"{new.upper()}_H")
        (out / f"{new}.{suffix}").write_text(text)
    (out / "nhm_common.h").write_text(_git_show("generated/c/nhm_common.h"))
    args = [f"arg[{k}]" for k in range(len(spec.all_inputs))]
    args += [f"res[{k}]" for k in range(len(spec.outputs))]
    return cloop.Implementation("before", (out / f"{new}.c",), (), _prototype(spec, new),
                                f"{new}({', '.join(args)})")  # fmt: skip


def _git_show(path: str) -> str:
    return subprocess.run(["git", "show", f"{BEFORE}:{path}"], cwd=BENCH_DIR.parent,
                          capture_output=True, text=True, check=True).stdout  # fmt: skip


def implementations(spec: FunctionSpec, c_dir: Path, root: Path) -> list[cloop.Implementation]:
    """Ours (one-call and per-call path), the C before hoisting where it exists, CasADi's C
    and the empty callee (last)."""
    f = casadi_function(spec)
    before = [before_implementation(spec, root / "before")] if has_before(spec.name) else []
    return [
        percall.ours_implementation(spec, c_dir),
        eval_implementation(spec, c_dir),
        *before,
        cloop.casadi_implementation(f, root / "casadi_c" / spec.name),
        cloop.noop_implementation(root / "noop"),
    ]


def _paired(runs: Mapping[str, cloop.LoopResult], label: str) -> float:
    a, b = runs[label].blocks_ns, runs["casadi_c"].blocks_ns
    return float(statistics.median(x / y for x, y in zip(a, b, strict=True)))


def per_call(
    spec: FunctionSpec, points: Mapping[str, list[np.ndarray]], c_dir: Path,
    settings: percall.Settings, root: Path,
) -> dict[str, Any]:  # fmt: skip
    """Every point and flag set of one function: ns per call and paired ratios."""
    f = casadi_function(spec)
    impls = implementations(spec, c_dir, root)
    rows: dict[str, Any] = {}
    # each port's scale in motion: at the hold the outputs are rounding residues of
    # cancelling terms (0 in exact arithmetic), so relative to themselves they mean nothing
    scales = [np.abs(w).max() for w in percall.reference_outputs(f, points["mid_motion"])]
    for point, inputs in points.items():
        want = percall.reference_outputs(f, inputs)
        for flags in settings.flags:
            runs = cloop.run_loop(spec, inputs, impls, flags, settings.c_block,
                                  settings.c_repeats, root / point)  # fmt: skip
            for label, r in runs.items():
                if r.failed:
                    raise RuntimeError(f"{spec.name} via {label} at {point}: {r.failed} failed")
                if label != "noop":
                    _check(f"{spec.name} via {label} at {point}", r.outputs, want, scales)
            rows[f"{point}@{flags}"] = {
                "ns": {k: r.median_ns for k, r in runs.items()},
                "ratio": {
                    k: _paired(runs, k) for k in ("our_eval", "our_c", "before") if k in runs
                },
            }
    return rows


def _check(
    what: str, got: Sequence[Any], want: Sequence[np.ndarray], scales: Sequence[float]
) -> None:
    """Each output port within :data:`percall.CHECK_RTOL` of the CasADi Function, relative
    to the larger of its magnitude here and in motion."""
    for k, (g, w, scale) in enumerate(zip(got, want, scales, strict=True)):
        ref = max(float(np.abs(w).max()), float(scale), np.finfo(float).tiny)
        err = float(np.abs(np.asarray(g, dtype=float) - w).max()) / ref
        if not err <= percall.CHECK_RTOL:
            raise RuntimeError(f"{what}: output {k} off the CasADi Function by {err:.3g}")


def instructions(
    spec: FunctionSpec, inputs: list[np.ndarray], c_dir: Path, root: Path
) -> dict[str, float]:
    """Instructions per call (callgrind) of each implementation but the empty one."""
    impls = implementations(spec, c_dir, root)[:-1]
    got = profile.profile_function(spec, inputs, impls)
    return {label: float(v["total"]) for label, v in got.items()}


# --- the controller step ------------------------------------------------------------------


def _bytes(data: bytes) -> str:
    return ", ".join(str(b) for b in data)


def step_header(design: str, precision: str, recording: Mapping[str, Any]) -> str:
    """``bench_step.h``: the controller, its recorded struct and measurements."""
    prefix = generated.manifest()["designs"][design]["stateful_controller"]
    ys = [y for y, _ in recording["record"][:STEP_VARIANTS]]
    raw = recording["record"][0][1][design][precision]
    rows = ",\n    ".join("{" + ", ".join(repr(float(v)) for v in y) + "}" for y in ys)
    return "\n".join([
        f'#include "{prefix}.h"',
        f"typedef {prefix}_t bench_ctl_t;",
        f"#define BENCH_STEP {prefix}_step",
        f"#define BENCH_NU {prefix.upper()}_U_SIZE",
        f"#define BENCH_NY {prefix.upper()}_Y_SIZE",
        f"#define BENCH_VARIANTS {STEP_VARIANTS}",
        f"static const unsigned char bench_ctl0[] = {{{_bytes(raw)}}};",
        f"static const real bench_y[{STEP_VARIANTS}][BENCH_NY] = {{\n    {rows}}};",
        f"static const real bench_setpoint = {float(recording['setpoint'])!r};",
        "",
    ])  # fmt: skip


def controller_step(
    recording: Mapping[str, Any], settings: percall.Settings, root: Path, design: str = "ours"
) -> dict[str, Any]:
    """ns per step (median over blocks) of ``design``'s controller, double and float."""
    gen = BENCH_DIR.parent / "generated" / "c"
    law = sim.designs()[design].controller
    prefix = generated.manifest()["designs"][design]["stateful_controller"]
    out: dict[str, Any] = {}
    for precision in ("double", "float"):
        for flags in settings.flags:
            d = root / "step" / f"{precision}-{flags}"
            d.mkdir(parents=True, exist_ok=True)
            (d / "bench_step.h").write_text(step_header(design, precision, recording))
            defines = ["-DNHM_REAL_FLOAT"] if precision == "float" else []
            binary = d / "step"
            cmd = [cloop.CC, *cloop.FLAGS[flags], *defines, f"-I{d}", f"-I{gen}",
                   str(BENCH_DIR / "step.c"), str(gen / f"{prefix}.c"), str(gen / f"{law}.c"),
                   "-o", str(binary), "-lm"]  # fmt: skip
            subprocess.run(cmd, check=True, capture_output=True)
            proc = subprocess.run([str(binary), repr(settings.c_block), str(settings.c_repeats)],
                                  capture_output=True, text=True, check=True)  # fmt: skip
            blocks: dict[str, list[float]] = {"step": [], "restore": []}
            failed = -1
            for line in proc.stdout.splitlines():
                key, *rest = line.split()
                if key == "block":
                    blocks[rest[0]].append(float(rest[1]))
                elif key == "failed":
                    failed = int(rest[0])
            if failed != 0:
                raise RuntimeError(f"{prefix} step ({precision}, {flags}): {failed} steps failed")
            out[f"{precision}@{flags}"] = {
                k: float(statistics.median(v)) for k, v in blocks.items()
            }
    return out


def run(settings: percall.Settings, names: Sequence[str], root: Path = BUILD) -> dict[str, Any]:
    """The whole section: per-call rows, instructions, the controller step; builds under
    ``root`` (the smoke run's own, so the two can run at once)."""
    from nhm_sym.catalog import function_spec

    load0 = os.getloadavg()[0]
    points, recordings = operating_points()
    c_dir = BENCH_DIR.parent / "generated" / "c"
    functions = {}
    profiles = {}
    prof_missing = profile.available()
    # a function with no operating point here is left out, named in the section
    skipped = [n for n in names if n not in points["hold"]]
    for name in [n for n in names if n in points["hold"]]:
        spec = function_spec(name)
        print(f"  hoisting {name}", file=sys.stderr)
        functions[name] = per_call(spec, {p: points[p][name] for p in POINTS}, c_dir, settings,
                                   root)  # fmt: skip
        if prof_missing is None:
            profiles[name] = instructions(spec, points["mid_motion"][name], c_dir, root)
    steps = {d: controller_step(recordings[family], settings, root / d, d)
             for d, family in STEPPED.items()}  # fmt: skip
    return {"before": BEFORE, "points": list(POINTS), "flags": list(settings.flags),
            "functions": functions, "instructions": profiles,
            "instructions_missing": prof_missing, "step": steps.pop("ours"),
            "rig_steps": steps, "skipped": skipped,
            "load_average": [load0, os.getloadavg()[0]]}  # fmt: skip


# --- report -------------------------------------------------------------------------------


def targets(section: Mapping[str, Any]) -> list[dict[str, Any]]:
    """Issue 13's targets: per function and flags the worst per-call ratio over the points,
    and the controller step (double)."""
    out = []
    for name, rows in section["functions"].items():
        for flags in section["flags"]:
            ratios = {p: rows[f"{p}@{flags}"]["ratio"]["our_eval"] for p in section["points"]}
            worst = max(ratios, key=ratios.__getitem__)
            out.append({
                "target": f"{name}: {name}_eval / CasADi C (-{flags}), worst point",
                "value": ratios[worst], "limit": f"<= {RATIO_TARGET}",
                "met": ratios[worst] <= RATIO_TARGET, "note": f"at {worst}",
            })  # fmt: skip
    for key, row in section["step"].items():
        if key.startswith("double@"):
            out.append({
                "target": f"ours controller step, ns ({key})", "value": row["step"],
                "limit": f"<= {STEP_TARGET_NS:g}", "met": row["step"] <= STEP_TARGET_NS,
                "note": f"restoring the struct every {STEP_VARIANTS} steps: {row['restore']:.1f}",
            })  # fmt: skip
    return out


NOT_MEASURED = "n/a"
"""A table cell with no implementation to measure (no C before hoisting)."""


def _cell(ns: Mapping[str, float], ratio: Mapping[str, float], label: str) -> str:
    if label not in ns:
        return NOT_MEASURED
    return f"{ns[label]:.0f} ({ratio[label]:.2f})"


def markdown(section: Mapping[str, Any]) -> list[str]:
    """The section's lines for ``BENCHMARKS.md``."""
    points = section["points"]
    lines = [
        "## Hoisted per-call path (issue 13)",
        "",
        f"`bench/hoisting.py` (`bench/run.py --only hoisting` reruns this section alone into the "
        f"same JSON, so its date may differ from the header's). Per operating point, ns per "
        f"call and in parentheses the paired "
        f"ratio to CasADi's C (median over rounds of the per-round ratio): `eval` is "
        f"`<name>_eval` after `<name>_hoist` once (the per-call path, target <= "
        f"{RATIO_TARGET}), `one-call` the unchanged API `<name>(..., p)`, `before` the C "
        f"before hoisting (`generated/c` at {section['before'][:12]}). Points: `hold`, "
        f"`mid_motion` ({MID_TIME:g} s into the 10 mm step on the LuGre plant, 1 kHz), "
        f"`saturated` (the laws with their smoothing widths times {SATURATE:g}, the plants "
        "with the spools at the stroke).",
        "",
    ]
    if section.get("load_average"):
        la = section["load_average"]
        lines += [f"Machine load average {la[0]:.1f} at the start, {la[1]:.1f} at the end "
                  "(2 cores shared: above 2, other jobs take turns with the loops, and a "
                  "round's ratio can pair a slowed block with an unslowed one; the "
                  "instruction counts are unaffected).", ""]  # fmt: skip
    if section.get("skipped"):
        lines += [f"Not measured here (no operating point): "
                  f"{', '.join(section['skipped'])}.", ""]  # fmt: skip
    absent = [n for n, rows in section["functions"].items()
              if not any("before" in r["ns"] for r in rows.values())]  # fmt: skip
    if absent:
        lines += [f"No C before hoisting (the function came after it): {', '.join(absent)}.",
                  ""]  # fmt: skip
    for flags in section["flags"]:
        header = ["function", *(f"{p}: eval" for p in points), *(f"{p}: one-call" for p in points),
                  *(f"{p}: before" for p in points), *(f"{p}: CasADi" for p in points)]  # fmt: skip
        lines += [f"### -{flags}", "", "| " + " | ".join(header) + " |",
                  "| :--- |" + " ---: |" * (len(header) - 1)]  # fmt: skip
        for name, rows in section["functions"].items():
            cells = [name]
            for label in ("our_eval", "our_c", "before"):
                for p in points:
                    r = rows[f"{p}@{flags}"]
                    cells.append(_cell(r["ns"], r["ratio"], label))
            cells += [f"{rows[f'{p}@{flags}']['ns']['casadi_c']:.0f}" for p in points]
            lines.append("| " + " | ".join(cells) + " |")
        lines.append("")
    lines += ["### Instructions per call at mid_motion (callgrind, -O2 -g)", ""]
    if section.get("instructions_missing"):
        lines += [f"Not measured: {section['instructions_missing']}.", ""]
    else:
        lines += ["| function | before hoisting | one-call | eval (hoisted) | CasADi C |",
                  "| :--- | ---: | ---: | ---: | ---: |"]  # fmt: skip
        for name, row in section["instructions"].items():
            before = f"{row['before']:.0f}" if "before" in row else NOT_MEASURED
            lines.append(f"| {name} | {before} | {row['our_c']:.0f} | "
                         f"{row['our_eval']:.0f} | {row['casadi_c']:.0f} |")  # fmt: skip
        lines.append("")
    lines += ["### Controller step (`nhm_ours_controller_step`, complete system), ns per step", "",
              "| build | step | restore alone |", "| :--- | ---: | ---: |"]  # fmt: skip
    for key, row in section["step"].items():
        lines.append(f"| {key} | {row['step']:.1f} | {row['restore']:.1f} |")
    for design, rows in section.get("rig_steps", {}).items():
        prefix = generated.manifest()["designs"][design]["stateful_controller"]
        lines += ["", f"`{prefix}_step` ({design}, on the measurements of the same loop):", "",
                  "| build | step | restore alone |", "| :--- | ---: | ---: |"]  # fmt: skip
        for key, row in rows.items():
            lines.append(f"| {key} | {row['step']:.1f} | {row['restore']:.1f} |")
    lines += ["", f"The step loop cycles through {STEP_VARIANTS} recorded measurements and "
              "restores the recorded struct before each cycle; `restore alone` is that loop "
              "without the step, included in `step`. On this shared machine the ns columns "
              "move by tens of percent from run to run (other jobs); the instruction counts "
              "do not.", ""]  # fmt: skip
    return lines

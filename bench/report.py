"""The benchmark's verdicts on the issue's targets, and ``BENCHMARKS.md`` from the results.

Everything here reads the results dictionary only (the content of ``results.json``),
so ``bench/run.py --render`` rebuilds the Markdown without timing anything.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

from . import hoisting

RATIO_LIMIT = 1.0
"""Our C's ns/call over CasADi's generated C's, same compiler and flags: at most this."""
FULL_LAW_NS = 300.0
"""ns per call of a full (two-input) controller in a C loop, -O2: at most this."""
LAMBDIFY_SPEEDUP = 100.0
"""lambdify's ns/call over our C's (C loop): at least this."""
FULL_SIM_SECONDS = 1.0
"""Wall seconds of the full-system 3 s simulation with a compiled right-hand side: under this."""
GENERATE_SECONDS = 30.0
"""Wall seconds of ``make generate`` from a clean ``generated/``: at most this."""

WAY_LABELS: dict[str, str] = {
    "our_c_loop": "our C, C loop",
    "casadi_c_loop": "CasADi C, C loop",
    "our_c_ctypes": "our C via nhm_sym/testing/cbuild binding",
    "our_c_raw": "our C via lean ctypes",
    "casadi_py": "casadi.Function from Python",
    "lambdify": "sympy lambdify + numpy",
}


def _ways(f: dict[str, Any]) -> dict[str, Any]:
    return dict(f["ways"])


def _ns(f: dict[str, Any], way: str) -> float | None:
    w = _ways(f).get(way)
    return None if w is None else float(w["ns"])


def _target(what: str, value: float | None, limit: str, met: bool | None, note: str = "") -> dict:
    return {"target": what, "value": value, "limit": limit, "met": met, "note": note}


def targets(data: dict[str, Any]) -> list[dict[str, Any]]:
    """Each target of issue 6, per function or run where it applies: value, limit, met."""
    out = []
    funcs = data["per_call"]["functions"]
    missing = data["per_call"]["our_c_missing"]
    for f in funcs:
        ours = _ns(f, "our_c_loop@O2")
        if f["kind"] == "controller":
            ratio = f["paired_ratio"].get("O2")
            met = None if ratio is None else ratio <= RATIO_LIMIT
            out.append(_target(f"{f['name']}: our C / CasADi C (-O2)", ratio,
                               f"<= {RATIO_LIMIT}", met, missing or ""))  # fmt: skip
            if f["output_sizes"][0] == 2:
                met = None if ours is None else ours <= FULL_LAW_NS
                out.append(_target(f"{f['name']}: ns/call, C loop (-O2)", ours,
                                   f"<= {FULL_LAW_NS:g}", met, missing or ""))  # fmt: skip
        lam = _ns(f, "lambdify")
        speedup = None if ours is None or lam is None else lam / ours
        met = None if speedup is None else speedup >= LAMBDIFY_SPEEDUP
        note = missing or ""
        raw, binding = _ns(f, "our_c_raw"), _ns(f, "our_c_ctypes")
        if lam is not None and raw is not None and binding is not None:
            note = f"from Python: {lam / raw:.0f}x via lean ctypes, {lam / binding:.2g}x via cbuild"
        out.append(_target(f"{f['name']}: lambdify / our C (C loop)", speedup,
                           f">= {LAMBDIFY_SPEEDUP:g}", met, note))  # fmt: skip
    sim = data["simulation"]
    for row in sim.get("rows", []):
        if not row["plant"].startswith("nhm_plant"):
            continue
        # what a user waits for: the whole simulate() call, warm, with the simulator's
        # CasADi right-hand side (our C through Python is the other compiled one)
        walls = {"casadi": row["casadi"]["call_seconds"]}
        if "wall_seconds" in row.get("our_c_ctypes", {}):
            walls["our_c_ctypes"] = row["our_c_ctypes"]["wall_seconds"]
        best = min(walls, key=walls.__getitem__)
        reached = row["t_reached"] >= row["t_requested"] * (1 - 1e-9)
        note = (
            f"simulate() call {walls['casadi']:.2f} s (integration "
            f"{row['casadi']['wall_seconds']:.2f} s, {row['casadi']['rhs_evaluations']} RHS)"
        )
        if "our_c_ctypes" in walls:
            note += f"; our C via lean ctypes {walls['our_c_ctypes']:.2f} s"
        if not reached:
            note += f"; the run stops at t = {row['t_reached']:.3f} s: {row['stop_reason']}"
        met = walls[best] < FULL_SIM_SECONDS if reached else None
        out.append(_target(f"{row['design']} on {row['plant']}: 3 s simulation, wall s",
                           walls[best], f"< {FULL_SIM_SECONDS:g}", met, note))  # fmt: skip
    if sim.get("missing"):
        out.append(_target("full 3 s simulation, wall s", None, f"< {FULL_SIM_SECONDS:g}",
                           None, sim["missing"]))  # fmt: skip
    if "hoisting" in data:
        out += hoisting.targets(data["hoisting"])
    gen = data["generation"]
    if gen["functions"] == "all":
        sec = float(gen["seconds"])
        out.append(_target("make generate from clean, s", sec, f"<= {GENERATE_SECONDS:g}",
                           sec <= GENERATE_SECONDS))  # fmt: skip
    return out


# --- Markdown -----------------------------------------------------------------------------


def _fmt(x: float | None, digits: int = 0) -> str:
    if x is None:
        return "n/a"
    if abs(x) >= 100 or digits == 0 and abs(x) >= 10:
        return f"{x:,.0f}"
    return f"{x:.{max(digits, 1)}f}" if abs(x) >= 1 else f"{x:.3g}"


def _table(header: Sequence[str], rows: Sequence[Sequence[str]], align: str = "") -> list[str]:
    align = align or "l" + "r" * (len(header) - 1)
    marks = {"l": ":---", "r": "---:", "c": ":---:"}
    return [
        "| " + " | ".join(header) + " |",
        "| " + " | ".join(marks[a] for a in align) + " |",
        *("| " + " | ".join(r) + " |" for r in rows),
        "",
    ]


def _cell(ns: float | None, ref: float | None, ratio: float | None = None) -> str:
    if ns is None:
        return "n/a"
    if ratio is None and ref is not None:
        ratio = ns / ref
    return f"{_fmt(ns, 1)}" + ("" if ratio is None else f" ({ratio:.2f})")


def _per_call_table(funcs: list[dict[str, Any]], kind: str, flags: Sequence[str]) -> list[str]:
    header = ["function"]
    for fl in flags:
        header += [f"our C loop {fl}", f"CasADi C loop {fl}"]
    header += ["our C via cbuild binding", "our C via lean ctypes", "casadi.Function",
               "lambdify", "lambdify / our C loop"]  # fmt: skip
    rows = []
    for f in funcs:
        if f["kind"] != kind:
            continue
        row = [f"`{f['name']}`"]
        for fl in flags:
            ref = _ns(f, f"casadi_c_loop@{fl}")
            paired = f["paired_ratio"].get(fl)
            row += [_cell(_ns(f, f"our_c_loop@{fl}"), ref, paired), _cell(ref, ref)]
        ref = _ns(f, "casadi_c_loop@O2")
        for way in ("our_c_ctypes", "our_c_raw", "casadi_py", "lambdify"):
            row.append(_cell(_ns(f, way), ref))
        ours, lam = _ns(f, "our_c_loop@O2"), _ns(f, "lambdify")
        row.append("n/a" if ours is None or lam is None else f"{lam / ours:,.0f}x")
        rows.append(row)
    return _table(header, rows)


def _targets_table(rows: list[dict[str, Any]]) -> list[str]:
    verdict = {True: "met", False: "**missed**", None: "not measured"}
    body = [
        [r["target"], _fmt(r["value"], 2), r["limit"], verdict[r["met"]], r["note"]] for r in rows
    ]
    return _table(["target", "measured", "limit", "verdict", "note"], body, "lrrll")


SIM_LABELS = {
    "casadi": "simulator (CasADi, exact Jacobian)",
    "casadi_nojac": "simulator (CasADi, differenced Jacobian)",
    "our_c_ctypes": "our C via lean ctypes",
    "lambdify": "lambdify",
}


def _simulation(sim: dict[str, Any]) -> list[str]:
    if sim.get("missing"):
        return [f"Not measured: {sim['missing']}.", ""]
    header = ["design", "plant", "simulated s", "RHS", "integration wall s", "call wall s",
              "evaluations", "Jacobians", "wall / simulator", "end state vs simulator"]  # fmt: skip
    rows = []
    for r in sim["rows"]:
        ref = r["casadi"]["wall_seconds"]
        for key, label in SIM_LABELS.items():
            run = r.get(key, {})
            if "missing" in run:
                rows.append([r["design"], f"`{r['plant']}`", "", label, "n/a", "", "", "", "",
                             run["missing"]])  # fmt: skip
                continue
            dev = run.get("deviation")
            call = run.get("call_seconds")
            rows.append([
                r["design"], f"`{r['plant']}`", f"{r['t_reached']:.3f}", label,
                f"{run['wall_seconds']:.3f}", "" if call is None else f"{call:.3f}",
                str(run["rhs_evaluations"]), str(run["jacobian_evaluations"]),
                f"{run['wall_seconds'] / ref:.1f}",
                "reference" if key == "casadi" else "" if dev is None else f"{dev:.1e}",
            ])  # fmt: skip
    lines = _table(header, rows, "lllrrrrrrr")
    stops = [
        f"- {r['design']}: {r['stop_reason']}; the other rows integrate to the last sample "
        f"before it, t = {r['t_compared']:.3f} s"
        for r in sim["rows"]
        if r["stop_reason"]
    ]
    if stops:
        lines += ["Runs the simulator stops before 3 s:", *stops, ""]
    lines += [
        "Our C rows call the controller and the plant through a lean ctypes binding "
        "(`bench/binding.py`: arrays made once, raw addresses); they and the lambdify rows "
        "integrate the simulator's problem with the same method and tolerances, without an "
        "analytic Jacobian (the solver differences it). *Call wall* is the whole "
        "`simulate()` call, warm (assembly, hold equilibrium, integration, outputs). The last "
        "column is the largest deviation of their end plant state from the simulator's, "
        "relative to each state's range.",
        "",
    ]
    return lines


def _profile(prof: dict[str, Any]) -> list[str]:
    if not prof or prof.get("missing"):
        return [f"Not measured: {prof.get('missing', 'not run')}.", ""]
    rows = []
    for name, impls in prof["functions"].items():
        for label, cats in impls.items():
            libm = {k[5:]: v for k, v in cats.items() if k.startswith("libm ")}
            rows.append([
                f"`{name}`", WAY_LABELS.get(label + "_loop", label), f"{cats['total']:,.0f}",
                f"{cats.get('own code', 0):,.0f}", f"{cats.get('inlined nhm_common.h', 0):,.0f}",
                f"{sum(libm.values()):,.0f}",
                ", ".join(f"{k} {v:,.0f}" for k, v in sorted(libm.items(), key=lambda kv: -kv[1])),
                f"{cats.get('loop', 0):,.0f}",
            ])  # fmt: skip
    header = ["function", "implementation", "total", "function body", "inlined nhm_common.h "
              "(input checks, signed root)", "libm", "libm by routine", "loop"]  # fmt: skip
    return _table(header, rows, "llrrrrlr") + _profile_notes(prof)


def _libm(cats: dict[str, float]) -> float:
    return sum(v for k, v in cats.items() if k.startswith("libm "))


def _profile_notes(prof: dict[str, Any]) -> list[str]:
    """One line per function where our C executes more instructions than CasADi's."""
    notes = []
    for name, impls in prof["functions"].items():
        ours, theirs = impls.get("our_c"), impls.get("casadi_c")
        if ours is None or theirs is None or ours["total"] <= theirs["total"]:
            continue
        checks = ours.get("inlined nhm_common.h", 0.0) - theirs.get("inlined nhm_common.h", 0.0)
        extra = [
            f"{k[5:]} {v - theirs.get(k, 0.0):+,.0f}"
            for k, v in sorted(ours.items(), key=lambda kv: -kv[1])
            if k.startswith("libm ") and v - theirs.get(k, 0.0) >= 1
        ]
        notes.append(
            f"- `{name}`: our C executes {ours['total']:,.0f} instructions a call, CasADi's "
            f"{theirs['total']:,.0f} ({ours['total'] - theirs['total']:+,.0f}): "
            f"{ours.get('own code', 0) - theirs.get('own code', 0):+,.0f} in the function body "
            f"(expressions, parameter-rule, domain and output checks), {checks:+,.0f} in the "
            f"inlined helpers of nhm_common.h (the checks' slow path, nhm_min2, nhm_sech2, "
            f"nhm_tanh_sech2, signed root), "
            f"{_libm(ours) - _libm(theirs):+,.0f} in libm"
            + (f" ({', '.join(extra)})" if extra else "")
            + "."
        )
    if any("libm kernel_standard" in c for f in prof["functions"].values() for c in f.values()):
        notes.append(
            "- libm `kernel_standard` is glibc's errno path: `cosh` overflowing (|a| > 710) "
            "in the `1/cosh(a)^2` form; CasADi's C writes the same derivative as "
            "`1 - tanh(a)^2` from the `tanh` it already computed."
        )
    return [*notes, ""] if notes else []


def _derivation(deriv: dict[str, Any] | None) -> list[str]:
    if not deriv:
        return ["Not measured in this run.", ""]
    lines = []
    shown: set[str] = set()
    for family, d in deriv.items():
        lines += [f'`derive_rows("{family}")` in a fresh process: {d["wall_seconds"]:.1f} s '
                  "wall, imports included.", ""]  # fmt: skip
        for section, rows in d["sections"].items():
            if section in shown:  # the plant section is the same in every family
                continue
            shown.add(section)
            lines += [f"**{section}**", ""]
            body = [
                [r["stage"], "" if r["ops"] is None else f"{r['ops']:,}",
                 "" if r["ops_cse"] is None else f"{r['ops_cse']:,}", f"{r['seconds']:.3f}"]
                for r in rows
            ]  # fmt: skip
            lines += _table(["stage", "count_ops", "after cse", "seconds"], body)
    return lines


def _c_files(gen: dict[str, Any]) -> list[str]:
    ours = {r["file"]: r for r in gen["c_files"]}
    theirs = {r["file"].replace("_casadi.c", ".c"): r for r in gen["casadi_c_files"]}
    rows = []
    for name, r in ours.items():
        t = theirs.get(name)
        rows.append([
            f"`{name}`", f"{r['bytes']:,}", f"{r['lines']:,}",
            f"{r['compile_seconds']:.2f}" if "compile_seconds" in r else "",
            f"{r['object_bytes']:,}" if "object_bytes" in r else "",
            f"{t['bytes']:,}" if t else "", f"{t['compile_seconds']:.2f}" if t else "",
            f"{t['object_bytes']:,}" if t else "",
        ])  # fmt: skip
    c_rows = [r for r in ours.values() if "compile_seconds" in r]
    t_rows = list(theirs.values())
    rows.append([
        "**all .c**", f"{sum(r['bytes'] for r in c_rows):,}",
        f"{sum(r['lines'] for r in c_rows):,}",
        f"{sum(r['compile_seconds'] for r in c_rows):.2f}",
        f"{sum(r['object_bytes'] for r in c_rows):,}",
        f"{sum(r['bytes'] for r in t_rows):,} ({len(t_rows)} files)",
        f"{sum(r['compile_seconds'] for r in t_rows):.2f}",
        f"{sum(r['object_bytes'] for r in t_rows):,}",
    ])  # fmt: skip
    header = ["file", "bytes", "lines", "compile s (-O2)", "object bytes",
              "CasADi C bytes", "CasADi compile s", "CasADi object bytes"]  # fmt: skip
    return _table(header, rows)


def markdown(data: dict[str, Any]) -> str:
    """``BENCHMARKS.md``."""
    m, s = data["machine"], data["settings"]
    pc = data["per_call"]
    flags = list(s["flags"])
    noop = [w["ns"] for f in pc["functions"] for k, w in f["ways"].items() if k.startswith("noop")]
    over = f"{min(noop):.1f}..{max(noop):.1f} ns" if noop else "n/a"
    lines = [
        "# Benchmarks",
        "",
        "Written by `make bench` (`bench/run.py`); do not edit, rerun. "
        + ("**Quick smoke run: timings mean nothing.** " if s["quick"] else ""),
        "",
        f"Machine: {m['cpu']}, {m['cores']} cores (shared), {m['compiler']}; "
        f"Python {m['python']}, "
        + ", ".join(f"{k} {v}" for k, v in m["packages"].items())
        + f". Date: {m['date']}.",
        "",
        "Absolute times on this shared machine are indicative; the ratios, measured side by "
        "side in the same run, are the result. Each number is the median of "
        f"{s['c_repeats']} blocks of {s['c_block'] * 1e3:g} ms (C loops) or {s['py_repeats']} "
        f"blocks of {s['py_block'] * 1e3:g} ms (Python calls). C loops: `bench/loop.c`, the "
        "function in its own translation unit, inputs perturbed each call, outputs summed into "
        f"a volatile sink; flags `O2` = `-O2 -std=c99`, `O3native` = `-O3 -march=native "
        f"-std=c99`, the same for both generators. Loop and call cost alone: {over}.",
        "",
        "## Targets",
        "",
        *_targets_table(data["targets"]),
        *(
            ["Not measured yet:", *(f"- {m}" for m in data["missing"]), ""]
            if data.get("missing")
            else []
        ),  # fmt: skip
        "## Controller law, ns per call (ratio to CasADi's C at the same flags; Python rows "
        "to CasADi's C at O2)",
        "",
        *_per_call_table(pc["functions"], "controller", flags),
        "## Plant right-hand side, ns per call (ratios as above)",
        "",
        *_per_call_table(pc["functions"], "plant", flags),
    ]
    lines += [
        "Ways: *C loop*: `bench/loop.c`, ratio = median over interleaved rounds of our block "
        "time over CasADi's in the same round. *cbuild binding*: `nhm_sym/testing/cbuild.py`'s "
        "`CFunction` (copies every input into a fresh array, `ndpointer` checks, NaN-filled "
        "fresh outputs). *lean ctypes*: `bench/binding.py`, the same symbol on arrays made "
        "once, raw addresses: the floor of any ctypes binding. *casadi.Function*: called with "
        "numpy arrays. *lambdify*: `nhm_sym.testing.lambdified.lambdify_spec`. Every way's outputs "
        "at the benchmark point are checked against the CasADi Function before timing.",
        "",
    ]
    if pc["our_c_missing"]:
        lines += [f"Our C rows missing: {pc['our_c_missing']}.", ""]
    if "hoisting" in data:
        lines += hoisting.markdown(data["hoisting"])
    lines += [
        "## Profile: instructions per call (callgrind, -O2 -g)",
        "",
        *_profile(data.get("profile", {})),
        "## Closed-loop simulation, 3 s",
        "",
        *_simulation(data["simulation"]),
    ]
    b = data["batch"]
    lines += ["## Batch", ""]
    if b.get("missing"):
        lines += [f"Not measured: {b['missing']}.", ""]
    else:
        lines += [
            f"**{b['per_second']:.1f} reduced-case closed-loop simulations per second** "
            f"(design {b['design']}, {b['runs']} runs of {b['t_requested']:g} s, "
            f"{b['completed']} reached the end; {b['processes']} processes, "
            f"{b['wall_seconds']:.1f} s wall; via {b['via']}).",
            "",
        ]
    if "campaign" in data:
        from bench import campaign

        lines += ["## Compiled ideal loop and Monte Carlo campaigns (issue 17)", "",
                  *campaign.markdown(data["campaign"])]  # fmt: skip
    gen = data["generation"]
    lines += [
        "## Generation",
        "",
        f"`{gen['command']}` from an empty directory: **{gen['seconds']:.1f} s** wall "
        f"({gen['files']} files, {gen['bytes']:,} bytes; functions: {gen['functions']}).",
        "",
        "### Derivation, per stage",
        "",
        *_derivation(gen.get("derivation")),
        "### C files (our generator; CasADi's CodeGenerator of the same function alongside)",
        "",
        *_c_files(gen),
        "",
        *_embedded(),
    ]
    return "\n".join(lines).rstrip() + "\n"


def _embedded() -> list[str]:
    """The microcontroller section, carried over from docs/embedded.md (measured by
    ``make embedded-report``, which tests/test_embedded.py holds to a fresh run)."""
    from embedded.report import benchmarks_section

    doc = Path(__file__).resolve().parent.parent / "docs" / "embedded.md"
    return benchmarks_section(doc.read_text()) if doc.is_file() else []

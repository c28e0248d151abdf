"""The controllers on a microcontroller: cross-compiled for the Cortex-M4F (float) and the
Cortex-M7 (double), run in QEMU over a closed-loop rig trace, compared with the host build
of the same real type, and sized (issue 29; docs/embedded.md).

The cross builds are done once (embedded/Makefile, incremental under build/embedded); each
controller then runs once per target in the emulator and once per real type on the host.
"""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

from embedded import measure, pil, report, trace
from nhm_sym import Controller, sim
from nhm_sym.controller import MeasurementError, controllers

ROOT = Path(__file__).resolve().parents[1]
GEN = ROOT / "generated" / "c"
BUILD = ROOT / "build" / "embedded"

MISSING = pil.missing_tools()
pytestmark = pytest.mark.skipif(
    bool(MISSING),
    reason=f"needs {', '.join(MISSING)} (Debian: gcc-arm-none-eabi, libnewlib-arm-none-eabi, "
    "qemu-system-arm; .ci/run installs them)",
)

COMMAND_ROUNDING_UNITS = 8.0
"""Commands, estimates and reference on the target within this many rounding units (eps of
the real type times the element's largest magnitude over the run) of the host's. Both
sides run the same C in IEEE-754 arithmetic rounded to nearest, each operation in the
real type (FLT_EVAL_METHOD 0 on SSE and on the FPv4/FPv5) and none fused (-std=c99 keeps
gcc's -ffp-contract=off), so every +, -, *, / and sqrt gives the same bits; only the libm
calls differ (newlib's expf, tanhf, exp, tanh against glibc's, each within about an ulp of
the true value). One such ulp in a smoothed sign reaches a command through a gain of
order one relative to the command's scale, and a command sums a few of them: a few units.
Measured: at most 1.2 (the float laws calling tanhf and expf); 0 in double and for the rig
designs, whose laws call only sqrt."""
RIG_GOALS = {"instructions": 5000, "stack": 1024, "flash": 16 * 1024}
"""Issue 29's goals for the complete rig controller on the M4F in float."""
RIG = "ours_rig"


def _law(design: str) -> str:
    return sim.designs()[design].controller


@pytest.fixture(scope="module")
def built() -> Path:
    pil.build(BUILD)
    return BUILD


@pytest.fixture(scope="module")
def traces() -> dict[str, trace.Trace]:
    families = {n: trace.family_rows(n) for n in trace.FAMILY_DESIGN}
    out = {}
    for design in controllers():
        n_y = sim.function_info(_law(design)).inputs[0].size
        out[design] = trace.trace_for(design, families[n_y])
    return out


@pytest.fixture(scope="module")
def runs(
    built: Path, traces: dict[str, trace.Trace], tmp_path_factory: pytest.TempPathFactory
) -> dict[tuple[str, str], tuple[pil.Result, pil.Result]]:
    """(design, target) -> (target's result, the host's of the same real)."""
    work = tmp_path_factory.mktemp("pil")
    out = {}
    for design, prefix in controllers().items():
        for name, target in pil.TARGETS.items():
            here = work / f"{design}-{name}"
            got = pil.run_target(name, prefix, traces[design], built, here / "target")
            want = pil.run_host(target.real, prefix, traces[design], built, here / "host")
            out[(design, name)] = (got, want)
    return out


CASES = [(d, t) for d in controllers() for t in pil.TARGETS]


def test_traces_are_rig_runs_with_faults(traces: dict[str, trace.Trace]) -> None:
    for design, tr in traces.items():
        valid = tr.rows[tr.valid]
        assert len(valid) >= 3000, design
        assert np.all(np.isfinite(valid)) and np.all(valid[:, -1] == trace.SETPOINT)
        info = sim.function_info(_law(design)).inputs[0]
        for i, unit in enumerate(info.units):
            if unit == "m":  # read through the 1 um position sensors
                steps = valid[:, i] / sim.SCENARIOS["rig"].position_resolution
                np.testing.assert_allclose(steps, np.rint(steps), atol=1e-6)
        # the pistons move: the trace is the step, not a hold
        out = info.elements.index("x" if "x" in info.elements else "y1")
        assert valid[-1, out] - valid[0, out] > 0.9 * trace.SETPOINT
        n_bad = sum(e is not None for e in tr.expected)
        # NaN, +Inf, -Inf per element; below 0 and above supply per pressure; each piston
        # at its end stop; a NaN and an infinite set point
        pistons = sum(n in ("y1", "y2") for n in info.elements)
        assert n_bad == 3 * info.size + 2 * info.units.count("Pa") + pistons + 2


def test_family_trace_is_reproducible() -> None:
    a = trace.family_rows(4)[2]
    b = trace.family_rows(4)[2]
    assert a.tobytes() == b.tobytes()


def test_counter_counts_instructions(
    runs: dict[tuple[str, str], tuple[pil.Result, pil.Result]],
) -> None:
    for (design, target), (got, _) in runs.items():
        nops = (got.cal_nops - got.cal_empty) / pil.TICKS_PER_INSTRUCTION
        # the 1000 nops and the one or two instructions the second read adds
        assert 1000 <= round(nops) <= 1003, (design, target, nops)
        assert got.cal_empty / pil.TICKS_PER_INSTRUCTION < 3, (design, target)


@pytest.mark.parametrize("design,target", CASES)
def test_statuses_identical_and_faults_refused(
    design: str, target: str, runs: dict, traces: dict[str, trace.Trace]
) -> None:
    got, want = runs[(design, target)]
    tr = traces[design]
    assert got.init_status == want.init_status == 0
    expected = np.array([0 if e is None else e for e in tr.expected])
    np.testing.assert_array_equal(want.status, expected)
    mismatch = np.flatnonzero(got.status != want.status)
    assert mismatch.size == 0, f"{design} on {target}: statuses differ at samples {mismatch[:10]}"
    bad = ~tr.valid
    for r in (got, want):
        assert np.all(r.u[bad] == 0), "a refused sample's command is the safe 0"
        # and its state is the one before it: the bad sample left the struct untouched
        before = np.flatnonzero(bad) - 1
        np.testing.assert_array_equal(r.dhat[bad], r.dhat[before])
        np.testing.assert_array_equal(r.ref[bad], r.ref[before])


@pytest.mark.parametrize("design,target", CASES)
def test_commands_and_states_within_rounding(design: str, target: str, runs: dict) -> None:
    got, want = runs[(design, target)]
    eps = float(np.finfo(want.u.dtype).eps)
    assert got.u.dtype == want.u.dtype == (np.float32 if pil.TARGETS[target].real == "float"
                                            else np.float64)  # fmt: skip
    for what in ("u", "dhat", "ref"):
        g = getattr(got, what).astype(float)
        w = getattr(want, what).astype(float)
        scale = np.abs(w).max(axis=0)
        scale = np.where(scale > 0, scale, 1.0)
        units = (np.abs(g - w) / (eps * scale)).max()
        assert units <= COMMAND_ROUNDING_UNITS, f"{design} on {target}: {what} {units:.3g} units"


@pytest.mark.parametrize("design", list(controllers()))
@pytest.mark.parametrize("real", ["float", "double"])
def test_host_harness_is_the_controller(
    design: str, real: str, runs: dict, traces: dict[str, trace.Trace]
) -> None:
    """The host harness, the reference of the comparison, steps the controller exactly as
    nhm_sym.Controller (ctypes, its own build) does."""
    target = next(n for n, t in pil.TARGETS.items() if t.real == real)
    _, want = runs[(design, target)]
    tr = traces[design]
    ctl = Controller(design, tr.dt, trace.rig_params(), y0=tr.y0, precision=real)
    np.testing.assert_array_equal(np.asarray(ctl.p), tr.p)
    for k, row in enumerate(tr.rows):
        try:
            u = ctl.step(row[:-1], float(row[-1]))
            status = 0
        except MeasurementError as err:
            u, status = err.command, err.status
        assert status == want.status[k], k
        np.testing.assert_array_equal(np.asarray(u, dtype=want.u.dtype), want.u[k], err_msg=str(k))
    np.testing.assert_array_equal(ctl.estimates, want.dhat[-1])


def _graph(target: str, design: str) -> dict[str, measure.Frame]:
    return measure.call_graph(BUILD / target / f"{controllers()[design]}.elf")


@pytest.mark.parametrize("design,target", CASES)
def test_stack_bound_covers_the_measured_stack(design: str, target: str, runs: dict) -> None:
    got, _ = runs[(design, target)]
    prefix = controllers()[design]
    graph = _graph(target, design)
    su = measure.stack_usage([BUILD / target / "obj" / f"{n}.su" for n in (prefix, _law(design))])
    for fn, size in su.items():
        if fn in graph:  # gcc's frame of a generated function is the one read off the code
            assert graph[fn].frame == size, (fn, graph[fn].frame, size)
    bound, path = measure.stack_bound(graph, f"{prefix}_step")
    assert 0 < got.stack.max() <= bound, (path, got.stack.max(), bound)
    assert got.stack.max() < 2048 and got.init_stack < 8192  # inside the painted span


@pytest.mark.parametrize("design,target", CASES)
def test_step_has_no_data_dependent_loop(design: str, target: str) -> None:
    """The worst case of a step is bounded: the generated step and law loop only over
    compile-time sizes, and the libm they call has no loop at all."""
    prefix, law = controllers()[design], _law(design)
    for name, fn in ((prefix, f"{prefix}_step"), (law, f"{law}_eval")):
        text = (GEN / f"{name}.c").read_text()
        body = text.split(f"\nint {fn}(", 1)[1].split("\n}\n", 1)[0]
        assert not re.search(r"\b(while|goto|do)\b", body), fn
        for loop in re.findall(r"\bfor \(([^)]*)\)", body):
            assert re.fullmatch(r"(\w+) = 0; \1 < \d+; \+\+\1", loop), (fn, loop)
        for call in re.findall(r"nhm_all_finite\([^,]+, ([^)]+)\)", body):
            assert call.strip().isdigit(), (fn, call)
    graph = _graph(target, design)
    generated = {f for f in graph if f.startswith("nhm_")}
    reach, todo = set(), [f"{prefix}_step"]
    while todo:
        f = todo.pop()
        if f not in reach and f in graph:
            reach.add(f)
            todo.extend(graph[f].calls)
    library = reach - generated
    assert library, "the step calls into libm"
    elf = BUILD / target / f"{prefix}.elf"
    assert measure.loops(elf, library) == [], f"{design} on {target}: libm with a loop"


def test_float_build_does_no_double_arithmetic(built: Path) -> None:
    """-Wdouble-promotion -Werror already holds at build time; the objects confirm it: the
    M4F's controllers and laws call the float libm only and no soft-double helper."""
    for design, prefix in controllers().items():
        for name in (prefix, _law(design)):
            obj = built / "m4f" / "obj" / f"{name}.o"
            nm = subprocess.run(["arm-none-eabi-nm", "-u", str(obj)], capture_output=True,
                                text=True, check=True).stdout  # fmt: skip
            undefined = {ln.split()[-1] for ln in nm.splitlines() if ln.strip()}
            assert not {s for s in undefined if s.startswith("__aeabi_d")}, (name, undefined)
            for fn in ("sqrt", "exp", "tanh", "log", "pow", "fabs", "cosh"):
                assert fn not in undefined, (name, fn)


def test_rig_controller_meets_the_goals(runs: dict, traces: dict[str, trace.Trace]) -> None:
    got, _ = runs[(RIG, "m4f")]
    valid = traces[RIG].valid
    prefix = controllers()[RIG]
    instructions = got.instructions()
    assert instructions[valid].max() <= RIG_GOALS["instructions"]
    bound, _ = measure.stack_bound(_graph("m4f", RIG), f"{prefix}_step")
    assert bound <= RIG_GOALS["stack"]
    kept = measure.flash(BUILD / "m4f" / f"{prefix}.map", (prefix, _law(RIG)))
    assert 0 < kept["code"] and kept["code"] + kept["libm"] <= RIG_GOALS["flash"]


@pytest.mark.parametrize("page", ["docs/embedded.md", "BENCHMARKS.md"])
def test_quoted_tables_are_this_run(
    page: str, runs: dict, traces: dict[str, trace.Trace], built: Path
) -> None:
    """The tables the pages quote are what this run measures (make embedded-report prints
    them); with another cross compiler or emulator the numbers may differ, and the test
    says so instead."""
    text = (ROOT / page).read_text()
    sizes = report.block(text, "sizes")
    if sizes.splitlines()[0] != report.toolchain():
        pytest.skip(f"{page} was measured with {sizes.splitlines()[0]!r}, not this toolchain")
    rows = [report.row_of(d, t, runs[(d, t)][0], runs[(d, t)][1], traces[d], built)
            for d, t in CASES]  # fmt: skip
    assert sizes == report.sizes_table(rows), f"{page}: rerun make embedded-report"
    assert report.block(text, "pil") == report.pil_table(rows), (
        f"{page}: rerun make embedded-report"
    )


def test_tolerance_catches_fused_arithmetic(
    runs: dict, traces: dict[str, trace.Trace], tmp_path: Path
) -> None:
    """The bound has teeth: the rig controller built for the M4F with -ffp-contract=fast
    (gcc's default outside strict ISO C: a*b+c fused into one rounding) leaves it, though
    every operation is still float and the statuses still agree."""
    prefix = controllers()[RIG]
    arch = "-mthumb -mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard -ffp-contract=fast"
    elf = tmp_path / "m4f" / f"{prefix}.elf"
    proc = subprocess.run(["make", "-C", str(pil.EMBEDDED), f"BUILD={tmp_path}",
                           f"ARCH_m4f={arch}", str(elf)], capture_output=True, text=True,
                          check=False, timeout=pil.BUILD_TIMEOUT)  # fmt: skip
    assert proc.returncode == 0, proc.stderr[-3000:]
    fused = pil.run_target("m4f", prefix, traces[RIG], tmp_path, tmp_path / "run")
    _, want = runs[(RIG, "m4f")]
    np.testing.assert_array_equal(fused.status, want.status)
    worst = max(report.rounding_units(getattr(fused, k), getattr(want, k)) for k in ("u", "dhat"))
    assert worst > COMMAND_ROUNDING_UNITS, worst

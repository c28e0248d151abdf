"""The stateful controller's update path (issue 30): a sample whose update would overflow.

``<prefix>_step`` evaluates the law at the current reference and estimates, then advances
them; before it commits, it refuses (``NHM_ERR_NONFINITE_OUTPUT``) an update whose reference
or estimate is no longer finite. The law never reads the setpoint, so a huge but finite
setpoint reaches exactly that check; an estimate without an upper bound (the paper's
``[0, inf)``) reaches it when ``dt`` times its finite rate leaves the real range. Huge
finite velocities reach the law's own overflow check or the update's.

Each case is predicted independently of the C: the law through its CasADi function
(:func:`nhm_sym.evaluate`), the update in extended precision (``numpy.longdouble``) from
the filter's transition ``scipy.linalg.expm`` of the companion matrix (not the C's closed
form) and the manifest's estimate bounds. A refused sample must return its status, write
the safe command, leave the struct unchanged to the bit, and the next valid sample must
equal an untouched twin's (command and bytes); an accepted one must commit finite values
equal to the prediction. The same cases run in C under AddressSanitizer and UBSan
(``tests/c/controller_faults.c``), for double and float.
"""

from __future__ import annotations

import math
import os
import shutil
import subprocess
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg

from nhm_sym import Controller, DomainError, evaluate, experiments, sim
from nhm_sym.controller import MeasurementError, controllers, default_start
from nhm_sym.controller_ref import companion, estimate_bounds

ROOT = Path(__file__).resolve().parents[1]
GEN = ROOT / "generated" / "c"
HARNESS = ROOT / "tests" / "c" / "controller_faults.c"
DT = 5e-4
"""s: the rate the fault tests run our designs at."""
WARM_SAMPLES = 50
"""Samples at the setpoint before the faults: reference, estimates and command nonzero."""
SETPOINT = experiments.STEP.initial + experiments.STEP.amplitude
REALS = {"double": np.float64, "float": np.float32}
OVERFLOW_MARGIN = 4.0
"""A predicted update counts as overflowing when a committed value or the C's finiteness
sum exceeds the real's range by this factor, and as fitting when it stays below the range
divided by it: the C sums in another order and rounds in its own type, which moves the
threshold by a few ulps, far less than a factor 4. Cases in between are not asserted."""
MATCH_ULPS = 64.0
"""An accepted update against the extended-precision prediction, in units of the real's
epsilon times the magnitudes summed (``sum_j |phi_ij dev_j|``, plus the setpoint added
back in the first row): a dot product of n terms rounds by up to n epsilons of that, and
the C's closed-form transition differs from expm by a few epsilons per element. The first
row cancels (``phi_00 ~ 1``), so a relative tolerance on the result would be meaningless."""
NONFINITE_INPUT, DOMAIN, NONFINITE_OUTPUT = 1, 2, 3
LONG_SAMPLE = 64.0
"""s: a sample this long makes ``dt * rate`` overflow with a finite rate (the law's output
is checked finite, so below 1 s no single update of an unbounded estimate overflows)."""


def realmax(precision: str) -> float:
    return float(np.finfo(REALS[precision]).max)


def overflow_setpoints(precision: str) -> list[float]:
    """+- the real's maximum down to a millionth of it: across the overflow threshold of
    the reference's last row (``|phi[n-1, 0]| = a^n dt`` and more above 1)."""
    big = realmax(precision)
    return [s * big * 10.0**-k for k in range(7) for s in (1.0, -1.0)]


@dataclass(frozen=True)
class Prediction:
    """What the update commits, in extended precision."""

    ref: np.ndarray
    dhat: np.ndarray
    scale: np.ndarray
    """Per reference element, the magnitudes its dot product sums (rounding's scale)."""


def prediction(ctl: Controller, y: np.ndarray, setpoint: float) -> Prediction | None:
    """What the update commits for sample ``(y, setpoint)``, in extended precision, or None
    if the law (in double) refuses the sample."""
    state = ctl.state
    try:
        out = evaluate(ctl.law, y, state.reference, state.estimates, ctl.p)
    except DomainError:
        return None
    ld = np.longdouble
    n = state.reference.size
    phi = scipy.linalg.expm(companion(n, ctl.rate) * ctl.dt).astype(ld)
    lower, upper = estimate_bounds(ctl.design, ctl.p)
    u_max = dict(zip(ctl.info.params.elements, ctl.p, strict=True)).get("xv_max", math.inf)
    if sim.designs()[ctl.design].bounds:
        u_max = math.inf  # the paper's laws have no stroke limit (the header's u_max)
    dhat = state.estimates.astype(ld)
    if not np.any(np.abs(out["u"]) >= u_max):
        dhat = np.clip(dhat + ld(ctl.dt) * out["dhat_dot"].astype(ld), lower, upper)
    dev = state.reference.astype(ld)
    dev[0] -= ld(setpoint)
    ref = phi @ dev
    ref[0] += ld(setpoint)
    scale = np.abs(phi) @ np.abs(dev)
    scale[0] += abs(ld(setpoint))
    return Prediction(ref, dhat, scale)


def verdict(predicted: Prediction | None, precision: str) -> str | None:
    """ "law" (the law refuses), "overflow", "fits", or None (too near the threshold)."""
    if predicted is None:
        return "law"
    values = np.concatenate([predicted.ref, predicted.dhat])
    size = max(float(np.max(np.abs(values))), abs(float(np.sum(values))))
    if not math.isfinite(size) or size > OVERFLOW_MARGIN * realmax(precision):
        return "overflow"
    if size < realmax(precision) / OVERFLOW_MARGIN:
        return "fits"
    return None


def warmed(design: str, precision: str, build_dir: Path, **kw) -> Controller:
    y = kw.pop("y0", None)
    ctl = Controller(design, kw.pop("dt", DT), y0=y, precision=precision, build_dir=build_dir,
                     **kw)  # fmt: skip
    y = default_start(design) if y is None else y
    for _ in range(WARM_SAMPLES):
        ctl.step(y, SETPOINT)
    return ctl


def assert_refused_invisibly(
    ctl: Controller, twin: Controller, y: np.ndarray, setpoint: float, status: int,
    valid: tuple[np.ndarray, float], says: str | None = None,
) -> None:  # fmt: skip
    """The sample is refused with ``status``, the struct unchanged, the safe command out,
    and the next valid sample equal to the twin's, which never saw the bad one."""
    before = ctl.raw()
    assert before == twin.raw()
    with pytest.raises(MeasurementError) as err:
        ctl.step(y, setpoint)
    assert err.value.status == status, f"setpoint {setpoint!r}, y {y}: {err.value}"
    assert says is None or says in str(err.value), str(err.value)
    assert np.all(err.value.command == 0)
    assert ctl.raw() == before, f"setpoint {setpoint!r}, y {y}: the refusal changed the struct"
    np.testing.assert_array_equal(ctl.step(*valid), twin.step(*valid))
    assert ctl.raw() == twin.raw()


def assert_reference_committed(ctl: Controller, predicted: Prediction) -> None:
    s = ctl.state
    assert np.all(np.isfinite(s.reference)) and np.all(np.isfinite(s.estimates))
    eps = float(np.finfo(REALS[ctl.precision]).eps)
    slack = MATCH_ULPS * eps * predicted.scale.astype(float)
    assert np.all(np.abs(s.reference - predicted.ref.astype(float)) <= slack), (
        s.reference,
        predicted.ref,
    )


@pytest.fixture(scope="module")
def build_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("controllers")


@pytest.mark.parametrize("precision", list(REALS))
@pytest.mark.parametrize("design", list(controllers()))
def test_huge_setpoint_refused_by_the_update(design: str, precision: str, build_dir) -> None:
    """Setpoints from the real's maximum down: those whose update overflows are refused
    (the law is finite there: it is the update's check), the rest commit the prediction."""
    y = default_start(design)
    ctl, twin = (warmed(design, precision, build_dir) for _ in range(2))
    seen = {"overflow": 0, "fits": 0}
    valid_after_warm = 0
    for setpoint in overflow_setpoints(precision):
        predicted = prediction(ctl, y, setpoint)
        assert predicted is not None, "the law reads no setpoint: it cannot refuse one"
        kind = verdict(predicted, precision)
        if kind == "overflow":
            seen["overflow"] += 1
            assert_refused_invisibly(ctl, twin, y, setpoint, NONFINITE_OUTPUT, (y, SETPOINT),
                                     "the update overflowed")  # fmt: skip
            valid_after_warm += 1
        elif kind == "fits":
            seen["fits"] += 1
            ahead, usual = (warmed(design, precision, build_dir) for _ in range(2))
            for _ in range(valid_after_warm):
                ahead.step(y, SETPOINT)
                usual.step(y, SETPOINT)
            assert ahead.raw() == ctl.raw()
            # the setpoint reaches the reference only: command and estimates as usual
            np.testing.assert_array_equal(ahead.step(y, setpoint), usual.step(y, SETPOINT))
            np.testing.assert_array_equal(ahead.estimates, usual.estimates)
            assert_reference_committed(ahead, predicted)
    assert seen["overflow"] >= 2 and seen["fits"] >= 1, seen  # the sweep spans the threshold


def velocity_cases(design: str, precision: str) -> list[tuple[str, np.ndarray]]:
    """Each velocity of the measurement at +- the real's maximum and far below it."""
    port = sim.function_info(sim.designs()[design].controller).inputs[0]
    y = default_start(design)
    cases = []
    for i, (name, unit) in enumerate(zip(port.elements, port.units, strict=True)):
        if unit != "m/s":
            continue
        for k in (0, 3, 30):
            for sign in (1.0, -1.0):
                bad = y.copy()
                bad[i] = sign * realmax(precision) * 10.0**-k
                cases.append((f"{name} = {bad[i]:.3g}", bad))
    return cases


@pytest.mark.parametrize("precision", list(REALS))
@pytest.mark.parametrize("design", list(controllers()))
def test_huge_velocities_never_commit_a_nonfinite_state(design, precision, build_dir) -> None:
    """A finite, in-domain but huge velocity: the law or the update overflows and the sample
    is refused with NHM_ERR_NONFINITE_OUTPUT (invisibly), or it is accepted and commits
    finite values; in double, which of the three as the independent prediction says."""
    y = default_start(design)
    for what, bad in velocity_cases(design, precision):
        ctl, twin = (warmed(design, precision, build_dir) for _ in range(2))
        predicted = prediction(ctl, bad, SETPOINT)
        kind = verdict(predicted, precision) if precision == "double" else None
        try:
            before = ctl.raw()
            ctl.step(bad, SETPOINT)
        except MeasurementError as err:
            assert kind in (None, "law", "overflow"), f"{what}: refused, predicted {kind}"
            assert err.status == NONFINITE_OUTPUT, f"{what}: {err}"
            if kind is not None:  # which check refused, as the message says
                assert ("law overflowed" if kind == "law" else "update overflowed") in str(err)
            assert ctl.raw() == before
            np.testing.assert_array_equal(ctl.step(y, SETPOINT), twin.step(y, SETPOINT))
            assert ctl.raw() == twin.raw()
            continue
        assert kind in (None, "fits"), f"{what}: accepted, predicted {kind}"
        s = ctl.state
        for values in (s.reference, s.estimates, s.command):
            assert np.all(np.isfinite(values)), what
        assert np.all(s.estimates >= s.lower) and np.all(s.estimates <= s.upper), what
        if predicted is not None and kind == "fits":
            assert_reference_committed(ctl, predicted)


PAPER = [d for d in controllers() if sim.designs()[d].bounds]
"""The designs whose estimates have no upper bound (the paper's ``[0, inf)``)."""


def overflowing_estimate(
    design: str, precision: str, build_dir: Path, y0: np.ndarray, off: np.ndarray
) -> Controller:
    """A controller at rest at ``y0`` with ``dt = LONG_SAMPLE`` and the adaptation gain of
    its fastest estimate at ``off`` so small that one update takes it past the range."""
    probe = Controller(design, LONG_SAMPLE, y0=y0, build_dir=build_dir)
    rates = evaluate(probe.law, off, probe.state.reference, probe.estimates, probe.p)["dhat_dot"]
    names = probe.info.params.elements
    j = int(np.argmax(rates))  # the fastest estimate; the others keep their gains
    q = f"q{probe.info.input('dhat').elements[j].removeprefix('Dhat')}"  # Dhat_j' = w|e|/q_j
    # q_j scaled so that Dhat_j' is an eighth of the real's range (nearer it, a term inside
    # the law overflows first), and dt times it eight times the range
    gains = {q: probe.p[names.index(q)] * rates[j] / (realmax(precision) / 8)}
    return Controller(design, LONG_SAMPLE, y0=y0, gains=gains, precision=precision,
                      build_dir=build_dir)  # fmt: skip


@pytest.mark.parametrize("precision", list(REALS))
@pytest.mark.parametrize("design", PAPER)
def test_unbounded_estimate_overflow_refused_by_the_update(design, precision, build_dir) -> None:
    """An estimate without an upper bound, one long sample whose finite rate takes it past
    the real's range: the law is finite there, the update refuses, and the next sample
    (at rest: a small error, a finite step) equals the twin's."""
    y0 = default_start(design)
    off = y0.copy()
    off[0] += 1e-3  # 1 mm off the reference at rest: every error, so every rate, > 0
    ctl, twin = (overflowing_estimate(design, precision, build_dir, y0, off) for _ in range(2))
    out = evaluate(ctl.law, off, ctl.state.reference, ctl.estimates, ctl.p)  # finite: no raise
    assert np.all(out["dhat_dot"] < realmax(precision)), "the rate itself must be finite"
    assert verdict(prediction(ctl, off, y0[0]), precision) == "overflow"
    assert_refused_invisibly(ctl, twin, off, y0[0], NONFINITE_OUTPUT, (y0, y0[0]),
                             "the update overflowed")  # fmt: skip


# --- the same in C, under AddressSanitizer and UBSan (tests/c/controller_faults.c) --------

C_FLAGS = ("-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-O1", "-g",
           "-fsanitize=address,undefined", "-fno-sanitize-recover=all")  # fmt: skip
C_ENV = {"ASAN_OPTIONS": "halt_on_error=1", "UBSAN_OPTIONS": "halt_on_error=1:print_stacktrace=1"}


def _number(v: float) -> str:
    return float(v).hex() if math.isfinite(v) else repr(float(v))  # strtod reads both


def _sample(y: np.ndarray, setpoint: float) -> str:
    return " ".join(_number(v) for v in (*y, setpoint))


def build_fault_harness(design: str, precision: str, directory: Path) -> Path:
    prefix = controllers()[design]
    law = sim.designs()[design].controller
    macro = prefix.upper()
    table = "\n".join([
        f'#include "{prefix}.h"', f"typedef {prefix}_t ctl_t;",
        f"#define CTL_INIT {prefix}_init", f"#define CTL_STEP {prefix}_step",
        f"#define CTL_NP {macro}_P_SIZE", f"#define CTL_NY {macro}_Y_SIZE",
        f"#define CTL_NU {macro}_U_SIZE", f"#define CTL_ND {macro}_DHAT_SIZE", "",
    ])  # fmt: skip
    directory.mkdir(parents=True, exist_ok=True)
    (directory / "controller_table.h").write_text(table)
    exe = directory / "controller_faults"
    real = ("-DNHM_REAL_FLOAT",) if precision == "float" else ()
    cmd = ["gcc", *C_FLAGS, *real, f"-I{directory}", f"-I{GEN}", str(HARNESS),
           str(GEN / f"{prefix}.c"), str(GEN / f"{law}.c"), "-o", str(exe), "-lm"]  # fmt: skip
    proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
    assert proc.returncode == 0 and not proc.stderr, f"{' '.join(cmd)}:\n{proc.stderr}"
    return exe


@pytest.fixture(scope="module")
def fault_harness(tmp_path_factory: pytest.TempPathFactory) -> Callable[[str, str], Path]:
    """``(design, precision) -> harness``, built once each: the overflow tests below run
    the same harness as the fault tests (a sanitized build of the law takes seconds)."""
    built: dict[tuple[str, str], Path] = {}

    def get(design: str, precision: str) -> Path:
        if (design, precision) not in built:
            folder = tmp_path_factory.mktemp(f"harness_{design}_{precision}")
            built[design, precision] = build_fault_harness(design, precision, folder)
        return built[design, precision]

    return get


def run_fault_harness(exe: Path, path: Path, header: Controller, y0, ops: list[str]) -> list[int]:
    """The statuses of every sample the harness's controller got; asserts no violation."""
    head = " ".join(_number(v) for v in (*header.p, header.dt, header.rate, *y0))
    path.write_text(head + "\n" + "\n".join(ops) + "\n")
    proc = subprocess.run([str(exe), str(path)], capture_output=True, text=True, check=False,
                          timeout=120, env={**os.environ, **C_ENV})  # fmt: skip
    assert proc.returncode == 0 and not proc.stderr, f"exit {proc.returncode}:\n{proc.stderr}"
    words = proc.stdout.split()
    assert words[0] == "statuses", proc.stdout
    return [int(w) for w in words[1:]]


@pytest.mark.skipif(not shutil.which("gcc"), reason="gcc not installed")
@pytest.mark.parametrize("precision", list(REALS))
@pytest.mark.parametrize("design", list(controllers()))
def test_update_faults_in_c(
    design: str,
    precision: str,
    tmp_path: Path,
    build_dir: Path,
    fault_harness: Callable[[str, str], Path],
) -> None:
    """The cases above in C: huge setpoints refused by the update (their prediction taken
    from the warmed state, as above), bad samples by the law, the estimates put on their
    bounds (the paper's lower bound 0; ours both) and the huge setpoints refused there too;
    after each refusal the struct's bytes are unchanged (memcmp) and the next valid samples
    equal the twin's, bit for bit."""
    exe = fault_harness(design, precision)
    y0 = default_start(design)
    mirror = warmed(design, precision, build_dir)
    big = [s for s in (realmax(precision), -realmax(precision))
           if verdict(prediction(mirror, y0, s), precision) == "overflow"]  # fmt: skip
    assert len(big) == 2, "+-the real's maximum must overflow the reference's update"
    bad_y = y0.copy()
    bad_y[-1] = math.nan
    out_y = y0.copy()
    out_y[-1] = -1.0  # a pressure below zero: outside the law's domain
    refused = [f"B {NONFINITE_OUTPUT} {_sample(y0, s)}" for s in big]
    refused += [f"B {NONFINITE_INPUT} {_sample(y0, math.nan)}",
                f"B {NONFINITE_INPUT} {_sample(y0, math.inf)}",
                f"B {NONFINITE_INPUT} {_sample(bad_y, SETPOINT)}",
                f"B {DOMAIN} {_sample(out_y, SETPOINT)}"]  # fmt: skip
    valid = f"W 3 {_sample(y0, SETPOINT)}"
    nd = mirror.estimates.size
    sides = [-1] if sim.designs()[design].bounds else [1, -1]  # the paper's upper is +inf
    ops = [f"W {WARM_SAMPLES} {_sample(y0, SETPOINT)}"]
    for op in refused:
        ops += [op, valid]
    for side in sides:
        ops += ["E " + " ".join([str(side)] * nd), valid]
        for op in refused[:2]:
            ops += [op, valid]
    statuses = run_fault_harness(exe, tmp_path / "cases.txt", mirror, y0, ops)
    expected_refusals = len(refused) + 2 * len(sides)
    assert sum(s != 0 for s in statuses) == expected_refusals, statuses


@pytest.mark.skipif(not shutil.which("gcc"), reason="gcc not installed")
@pytest.mark.parametrize("precision", list(REALS))
@pytest.mark.parametrize("design", PAPER)
def test_unbounded_estimate_overflow_in_c(
    design: str,
    precision: str,
    tmp_path: Path,
    build_dir: Path,
    fault_harness: Callable[[str, str], Path],
) -> None:
    """The long sample of test_unbounded_estimate_overflow_refused_by_the_update in C."""
    exe = fault_harness(design, precision)
    y0 = default_start(design)
    off = y0.copy()
    off[0] += 1e-3
    ctl = overflowing_estimate(design, precision, build_dir, y0, off)
    ops = [f"B {NONFINITE_OUTPUT} {_sample(off, y0[0])}", f"W 1 {_sample(y0, y0[0])}"]
    assert run_fault_harness(exe, tmp_path / "cases.txt", ctl, y0, ops) == [NONFINITE_OUTPUT, 0]

"""identify against a known truth: logs of the product's own sampled rig loop, off nominal.

The truth is each example rig, one cylinder (``reduced_lugre``), with its bulk modulus
-25 %, Coulomb friction +30 %, leakage +40 %, its valve's bandwidth -12.5 % (70 Hz on the
paper rig's 80 Hz servo valve, 26.25 Hz on the compact rig's 30 Hz proportional one) and a
0.3 bar offset on the p1 sensor; the log is the sampled loop's (1 kHz, one sample of delay,
the rig's noise and quantization, the valve) playing a step sequence of several sizes (on
the compact rig the start of the experiment excite designs for it), logged as a rig logs.
``Cd`` and ``w`` are unknowns too: the flow only sees their product, so the log cannot
identify them apart and identify must say so.
"""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

from nhm_sym.cli import main
from nhm_sym.errors import IdentifyError
from nhm_sym.identify.estimate import SEGMENT_SAMPLES, segment_functions
from nhm_sym.identify.log import LogError, read_log
from nhm_sym.identify.model import rig_model
from nhm_sym.identify.run import identify_log, log_channels
from nhm_sym.identify.starts import CARRIED_ROLES, carried_starts, finite_starts, initial_states
from nhm_sym.identify.synthetic import rig_log, simulate_log
from nhm_sym.rig import dump_rig, load_rig
from nhm_sym.signals import StepSequence

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"

UNKNOWN = ("beta_Pa", "C1_N", "D1_N_s_per_m", "c1_m3_per_s_Pa", "bandwidth_Hz", "damping",
           "Cd", "w_m", "p1_offset_Pa", "p3_offset_Pa")  # fmt: skip

REFERENCE = StepSequence((0.1, 0.45, 0.75, 1.1, 1.4, 1.7), (0.012, -0.004, 0.02, 0.0, -0.01,
                                                            0.006))  # fmt: skip
"""Moves of several sizes (several speeds) and holds: what excite's designs look like."""

COMPACT_EXPERIMENT = StepSequence((0.1, 0.379, 0.679, 1.298), (0.0163, -0.0093, 0.0124, 0.0),
                                rate=20.0)  # fmt: skip
"""The start of the experiment excite designs for the compact rig: REFERENCE's moves leave its
viscous friction and leakage correlated above the limit there, these separate them; and they
bring a cylinder's two chamber pressures together (the bypass orifice's stiff mode), which
REFERENCE's do not."""

LOG_S = 2.0
"""s: a short log, so the test is fast; the statistics say what it determines."""

CHECK_Z = 3.0
"""The truth must lie within this many standard errors of an identified estimate: the
written range is 1.96 (95 %); 3 keeps a correct estimator's false failures below 0.3 % a
parameter with one fixed noise seed, and still catches an estimate off by a few errors."""

RELATIVE_TOLERANCE = {
    "beta_Pa": 0.05,
    "C1_N": 0.05,
    "c1_m3_per_s_Pa": 0.05,
    "D1_N_s_per_m": 0.15,
    "bandwidth_Hz": 0.05,
    "damping": 0.05,
}
"""An identified physical parameter within this fraction of the truth. 5 % where the law or
its gain rule reads the value: far inside the law's friction and leakage intervals (+-20 %,
+-50 %), and 5 % in the bulk modulus or the valve moves the gain rule's limits by 2.5-5 %.
15 % for the viscous friction: the law does not read it, its force is a tenth of the
Coulomb level's at this experiment's speeds, and a 2 s log pins it to a few percent only."""

OFFSET_TOLERANCE = 5.0e3
"""Pa (0.05 bar): an identified offset within a quarter of the pressure sensors' noise."""


RIGS = {"paper_rig.toml": REFERENCE, "compact_rig.toml": COMPACT_EXPERIMENT}
"""The two example rigs and the experiment each is logged playing: 14.5 cm^2 against 8 cm^2
cylinders, 80 bar against 120 bar, an 80 Hz servo valve against a 30 Hz proportional one."""

VALVE_FACTOR = 0.875
"""The truth's valve bandwidth over the rig file's (-12.5 %: 70 Hz on the paper rig)."""


def truth_rigs(name: str = "paper_rig.toml", plant: str = "reduced_lugre") -> tuple:
    base = load_rig(EXAMPLES / name)
    rig = replace(base, plant=plant, unknown=UNKNOWN if plant == "reduced_lugre" else base.unknown)
    p = rig.params
    truth = rig.with_values({"beta_Pa": 0.75 * p.beta, "C1_N": 1.3 * p.C1,
                             "c1_m3_per_s_Pa": 1.4 * p.c1, "bandwidth_Hz": VALVE_FACTOR * p.f_v,
                             "p1_offset_Pa": 0.3e5})  # fmt: skip
    return rig, truth


@pytest.fixture(scope="module", params=list(RIGS))
def run(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> dict:
    """The whole command line once per rig: rig file and log in, rig file, figure and JSON out."""
    tmp = tmp_path_factory.mktemp("identify")
    rig, truth = truth_rigs(request.param)
    rig_file, log_file, out = tmp / "rig.toml", tmp / "log.csv", tmp / "identified.toml"
    rig_file.write_text(dump_rig(rig))
    rig_log(truth, RIGS[request.param], LOG_S, seed=3, path=log_file, interval="cvodes")
    status = main(["identify", str(log_file), "--rig", str(rig_file), "--out", str(out)])
    summary = json.loads(out.with_suffix(".json").read_text())
    rows = {r["key"]: r for r in summary["unknowns"]}
    return {"status": status, "rows": rows, "summary": summary, "truth": truth, "out": out,
            "rig": load_rig(rig_file), "log": log_file}  # fmt: skip


def test_identify_writes_a_rig_file_figure_and_summary(run: dict) -> None:
    assert run["status"] == 0
    assert run["out"].with_suffix(".png").stat().st_size > 10_000
    back = load_rig(run["out"])
    for key, row in run["rows"].items():
        if row["identified"]:
            assert back.value(key) == pytest.approx(row["estimate"], rel=1e-12)
            lo, hi = back.uncertainty[key].range
            assert lo <= row["estimate"] <= hi
            assert hi - row["estimate"] == pytest.approx(1.96 * row["std_error"], rel=1e-9)
        else:  # not identified: kept as the rig file had it
            assert back.value(key) == run["rig"].value(key)
            assert back.uncertainty.get(key) == run["rig"].uncertainty.get(key)


def test_what_the_experiment_determines_is_identified(run: dict) -> None:
    rows = run["rows"]
    for key in ("beta_Pa", "C1_N", "D1_N_s_per_m", "c1_m3_per_s_Pa", "p1_offset_Pa",
                "p3_offset_Pa"):  # fmt: skip
        assert rows[key]["identified"], (key, rows[key]["why"])


def test_identified_estimates_hold_the_truth(run: dict) -> None:
    truth = run["truth"]
    for key, row in run["rows"].items():
        if not row["identified"]:
            continue
        true, est, se = truth.value(key), row["estimate"], row["std_error"]
        assert abs(est - true) <= CHECK_Z * se, (key, true, est, se)
        if key.endswith("_offset_Pa"):
            assert abs(est - true) <= OFFSET_TOLERANCE, (key, true, est)
        else:
            assert abs(est - true) <= RELATIVE_TOLERANCE[key] * abs(true), (key, true, est)


def test_what_the_log_cannot_tell_apart_is_reported_not_estimated(run: dict) -> None:
    rows = run["rows"]
    for key in ("Cd", "w_m"):  # the flow sees Cd w only
        assert not rows[key]["identified"]
        other = "w_m" if key == "Cd" else "Cd"
        assert f"the log determines only a combination of it with {other}" in rows[key]["why"]
    corr = np.array(run["summary"]["correlation"], dtype=float)
    keys = list(rows)
    for k, row in rows.items():  # an identified one has no partner above the limit
        if row["identified"]:
            others = [abs(c) for n, c in zip(keys, corr[keys.index(k)], strict=True)
                      if n != k and np.isfinite(c)]  # fmt: skip
            assert max(others) <= 0.95, k


def test_fit_and_residuals_are_at_the_noise(run: dict) -> None:
    s = run["summary"]
    assert s["variance_factor"] < 1.5  # residuals at the sensors' noise, not model error
    for c, v in s["nrmse"].items():
        assert v < 0.05, c


REPLAY_FRACTION = 0.1
"""The model's replay over a segment stays within this fraction of each sensor's noise of the
loop: its error then adds a hundredth of the noise's variance, and over a 10 s log biases no
estimate by more than a fraction of its standard error."""


@pytest.mark.parametrize(("name", "plant"), [("paper_rig.toml", "reduced_lugre"),
                                             ("paper_rig.toml", "full_lugre"),
                                             ("compact_rig.toml", "full_lugre")])  # fmt: skip
def test_replay_matches_the_loop_over_a_segment(name: str, plant: str) -> None:
    """The estimator's RK4 over 20 samples from the loop's true state, with the truth's
    parameters, stays within :data:`REPLAY_FRACTION` of each sensor's noise of the loop's
    CVODES, on the complete system too: its holds bring a cylinder's two pressures together,
    where the bypass orifice's mode is stiffest (:data:`nhm_sym.identify.model.MAX_STEP`)."""
    rig, truth = truth_rigs(name, plant)
    log, states = simulate_log(truth, COMPACT_EXPERIMENT, LOG_S, seed=0, interval="cvodes")
    model = rig_model(truth, ())
    worst = np.zeros(len(model.measured))
    for k in range(0, len(log.t) - 21, 20):
        x = states[k] / model.x_scale
        for j in range(20):
            x = np.asarray(model.step(x, log.commands[k + j], [])).ravel()
        y = np.asarray(model.output(x, [])).ravel()
        true = np.array([states[k + 20, model.states.index(m)] for m in model.measured])
        true = true + np.array([truth.offsets.get(m, 0.0) for m in model.measured])
        worst = np.maximum(worst, np.abs(y - true) / model.sigma)
    assert np.all(worst < REPLAY_FRACTION), dict(zip(model.measured, worst, strict=True))


def _faulty(run: dict, tmp_path: Path, change) -> Path:
    rig = run["rig"]
    model = rig_model(rig)
    channels = [(n, u) for n, u, _ in log_channels(model)]
    t, cols = read_log(run["log"], model.inputs, channels)
    header = ["time_s", *cols]
    data = np.column_stack([t, *cols.values()])
    data, header = change(data, header)
    path = tmp_path / "faulty.csv"
    with path.open("w") as fh:
        fh.write(",".join(header) + "\n")
        for row in data:
            fh.write(",".join(repr(float(v)) for v in row) + "\n")
    return path


def _stuck(data: np.ndarray, header: list) -> tuple:
    j = header.index("p1_Pa")
    data[300:420, j] = data[300, j]
    return data, header


def _dropped(data: np.ndarray, header: list) -> tuple:
    return np.delete(data, np.s_[500:560], axis=0), header


def _bar(data: np.ndarray, header: list) -> tuple:
    data[:, header.index("p3_Pa")] /= 1e5
    return data, header


def _mm(data: np.ndarray, header: list) -> tuple:
    data[:, header.index("y1_m")] *= 1e3
    return data, header


FAULTS = [
    (_stuck, "column 'p1_Pa' holds"),
    (_dropped, "60 samples missing"),
    (_bar, "is it in bar, not Pa?"),
    (_mm, "column 'y1_m' = "),
]


@pytest.mark.parametrize(("change", "message"), FAULTS, ids=[f.__name__ for f, _ in FAULTS])
def test_a_gross_fault_gets_an_error_not_an_estimate(run: dict, tmp_path: Path, change,
                                                      message: str) -> None:  # fmt: skip
    path = _faulty(run, tmp_path, change)
    with pytest.raises(LogError) as info:
        identify_log(path, run["rig"])
    assert message in str(info.value)
    assert str(path) in str(info.value)


def test_column_map_reads_a_users_own_names(run: dict, tmp_path: Path) -> None:
    def rename(data: np.ndarray, header: list) -> tuple:
        return data, ["t" if h == "time_s" else h.upper() for h in header]

    path = _faulty(run, tmp_path, rename)
    model = rig_model(run["rig"])
    channels = [(n, u) for n, u, _ in log_channels(model)]
    names = ["time_s", "uc1_m", *(f"{n}_{u}" for n, u in channels)]
    mapping = {n: ("t" if n == "time_s" else n.upper()) for n in names}
    t, cols = read_log(path, model.inputs, channels, mapping)
    t0, cols0 = read_log(run["log"], model.inputs, channels)
    assert np.array_equal(t, t0) and all(np.array_equal(cols[k], cols0[k]) for k in cols0)
    with pytest.raises(LogError, match="no column 'P1_PA' .mapped from 'p1_Pa'"):
        read_log(run["log"], model.inputs, channels, {"p1_Pa": "P1_PA"})


def test_no_convergence_is_an_error_not_an_estimate() -> None:
    """One IPOPT iteration a solve cannot converge: an error naming the log, no estimate (a
    short log of its own: the outcome does not depend on the log, only the cost does)."""
    from nhm_sym.identify.estimate import estimate

    rig, truth = truth_rigs()
    log = rig_log(truth, REFERENCE, 0.5, seed=3, interval="cvodes")
    log = replace(log, source="log.csv")
    with pytest.raises(IdentifyError, match=r"log.csv: IPOPT did not converge .* after 1 "):
        estimate(rig_model(rig), log, max_iterations=1)


END_ERROR_M = 5e-6
"""m: the rig design's final error on the identified rig after a 10 mm step (its rig
target is well under this; a wrong parameter set in the file, a pressure in bar say, would
not hold a micrometre scale)."""


def test_the_identified_rig_file_runs_the_rig_design(run: dict) -> None:
    import nhm_sym

    rig = nhm_sym.load_rig(run["out"])
    result = nhm_sym.simulate("reduced_lugre", "ours_rig_reduced", nhm_sym.StepSignal(0.01),
                              rig.scenario(1.5), params=rig.params)  # fmt: skip
    assert result.stop_reason is None
    assert abs(result.states[-1, 0] - 0.01) < END_ERROR_M
    assert result.meta["params"]["beta"] == rig.params.beta  # the run used the file's values


def test_a_start_the_model_cannot_run_from_is_replaced_by_the_segment_before() -> None:
    """A segment started where the model leaves its domain (a chamber below zero: the
    flow's square root is NaN, and IPOPT would stop before its first iteration) starts
    where the segment before ends; a first segment with nothing before it is an error."""
    rig, truth = truth_rigs()
    log, states = simulate_log(truth, REFERENCE, 1.0, seed=0, interval="cvodes")
    model = rig_model(truth, ())
    n = SEGMENT_SAMPLES
    n_seg = (len(log.t) - 1) // n
    F = segment_functions(model, n).expand().map(n_seg)
    U, Y = ca.DM(log.commands[: n_seg * n].T), ca.DM(log.readings[: n_seg * n].T)
    X0 = (states[: n_seg * n : n] / model.x_scale).T.copy()
    chambers = [i for i, role in enumerate(model.roles) if role == "pressure"]
    broken = sorted({*range(5, n_seg, 7), 6, 7})  # 5, 6, 7: a run of three
    for k in broken:
        X0[chambers, k] = -1e5 / model.x_scale[chambers]
    assert not np.isfinite(np.asarray(F(X0, U, Y, [])[0])).all()  # the starts do break it
    unbounded = np.full(len(model.states), np.inf)
    X = finite_starts(F, X0, U, Y, 0, -unbounded, unbounded, log.t[::n], "log")
    R, end = (np.asarray(v) for v in F(X, U, Y, []))
    assert np.isfinite(R).all()
    np.testing.assert_array_equal(np.delete(X, broken, axis=1), np.delete(X0, broken, axis=1))
    for k in broken:
        np.testing.assert_array_equal(X[:, k], end[:, k - 1])
    X0[chambers, 0] = -1e5 / model.x_scale[chambers]
    with pytest.raises(IdentifyError, match=r"t = 0\.000 s leaves its domain"):
        finite_starts(F, X0, U, Y, 0, -unbounded, unbounded, log.t[::n], "log")


CARRIED_GAIN = 5.0
"""Carried along the log, the unread states' start errors shrink at least this many times
against the guess read off the sensors (bristles at rest, spools at their command), the
model at the truth's parameters: the bristles then carry the friction force, and a slow
valve's spool its lag."""


def test_unread_states_start_where_the_model_carries_them() -> None:
    """On the compact rig's complete system (its 30 Hz valve lags its commands by several
    samples), each segment's bristles and spools start where the run of the segment before
    ends: closer to the loop's true states than the guess from the readings, every kind."""
    rig, truth = truth_rigs("compact_rig.toml", "full_lugre")
    log, states = simulate_log(truth, COMPACT_EXPERIMENT, LOG_S, seed=0, interval="cvodes")
    model = rig_model(truth, ())
    n = SEGMENT_SAMPLES
    n_seg = (len(log.t) - 1) // n
    U, Y = log.commands[: n_seg * n], log.readings[1 : n_seg * n + 1]
    guess = initial_states(model, log.t[: n_seg * n], U, Y, n, n_seg)
    seg = segment_functions(model, n).expand()
    unbounded = np.full(len(model.states), np.inf)
    carried = carried_starts(seg, model, guess, U, Y, -unbounded, unbounded)
    true = (states[: n_seg * n : n] / model.x_scale).T
    for role in CARRIED_ROLES:
        rows = [i for i, r in enumerate(model.roles) if r == role]
        before = np.sqrt(np.mean((guess[rows] - true[rows]) ** 2))
        after = np.sqrt(np.mean((carried[rows] - true[rows]) ** 2))
        assert after * CARRIED_GAIN < before, (role, before, after)
    read = [i for i, r in enumerate(model.roles) if r not in CARRIED_ROLES]
    np.testing.assert_array_equal(carried[read], guess[read])  # the read states stay as read


DERIVATIVE_RTOL = 1e-12
"""The callbacks' derivatives against CasADi's own, relative to the largest entry: the same
sums in another order (double precision's rounding), far from any missing or misplaced term."""


def test_the_nlp_derivatives_are_casadis_own() -> None:
    """IPOPT's gradient, constraints' Jacobian and Gauss-Newton Hessian, assembled from one
    sensitivity evaluation (nhm_sym/identify/oracle.py), equal CasADi's symbolic derivatives
    of the same problem at an iterate off the optimum, channel weights unequal; so do the
    objective and the constraints the callbacks give IPOPT, with and without sensitivities
    cached there."""
    from nhm_sym.identify.estimate import PRIOR_WIDEN
    from nhm_sym.identify.oracle import NlpDerivatives, Sensitivities, segment_sensitivities

    rig, truth = truth_rigs("compact_rig.toml")
    log, states = simulate_log(truth, COMPACT_EXPERIMENT, 0.3, seed=0, interval="cvodes")
    model = rig_model(rig)
    n, nx, nq = SEGMENT_SAMPLES, len(model.states), len(model.unknown)
    n_seg = (len(log.t) - 1) // n
    U, Y = ca.DM(log.commands[: n_seg * n].T), ca.DM(log.readings[1 : n_seg * n + 1].T)
    seg = segment_functions(model, n).expand()
    weight = np.linspace(0.2, 1.0, len(model.measured))
    Xs, q = ca.MX.sym("X", nx, n_seg), ca.MX.sym("q", nq)
    R, Xend = seg.map(n_seg)(Xs, U, Y, q)
    r = ca.vertcat(ca.vec(R * ca.repmat(ca.DM(weight), 1, R.shape[1])), q / PRIOR_WIDEN)
    w, g = ca.vertcat(ca.vec(Xs), q), ca.vec(Xend[:, :-1] - Xs[:, 1:])
    J = ca.jacobian(r, w)
    own = ca.Function("own", [w], [0.5 * ca.sumsqr(r), ca.gradient(0.5 * ca.sumsqr(r), w), g,
                                   ca.jacobian(g, w), ca.triu(J.T @ J)])  # fmt: skip
    X0 = (states[: n_seg * n : n] / model.x_scale).T
    w0 = np.concatenate([X0.T.ravel(), np.random.default_rng(0).normal(0.0, 0.3, nq)])
    sens = Sensitivities(segment_sensitivities(seg), n_seg, U, Y, nx, seg)
    derivs = NlpDerivatives(sens, weight, n, PRIOR_WIDEN)
    cb = derivs.setup(nq)
    nlp = derivs.problem()
    values = ca.Function("values", [nlp["x"]], [nlp["f"], nlp["g"]])
    # the objective and constraints first: from the segment function alone (no sensitivities
    # cached at w0 yet), then as IPOPT's derivatives give them (from the sensitivities)
    f_alone, g_alone = values(w0)
    mine = [*cb["grad_f"](w0, []), *cb["jac_g"](w0, []),
            2.0 * cb["hess_lag"](w0, [], 0.5, np.zeros(nx * (n_seg - 1)))]  # fmt: skip
    ref = own(w0)
    names = ("f", "grad_f", "g", "jac_g", "hess", "f alone", "g alone")
    for name, a, b in zip(names, [*mine, f_alone, g_alone], [*ref, ref[0], ref[2]], strict=True):
        a, b = np.asarray(ca.densify(a)), np.asarray(ca.densify(b))  # mine: whole blocks
        assert np.max(np.abs(a - b)) <= DERIVATIVE_RTOL * np.max(np.abs(b)), name


def test_a_start_without_a_derivative_is_replaced_by_the_segment_before() -> None:
    """Quantized sensors can read a cylinder's two chambers alike: the bypass orifice's
    signed square root then has no derivative at the start (IPOPT would stop at once on a
    NaN). Checked on the sensitivities too, such a segment starts where the one before ends."""
    from nhm_sym.identify.oracle import Sensitivities, segment_sensitivities

    rig, truth = truth_rigs("compact_rig.toml", "full_lugre")
    log, states = simulate_log(truth, COMPACT_EXPERIMENT, 0.3, seed=0, interval="cvodes")
    model = rig_model(truth, ())
    n = SEGMENT_SAMPLES
    n_seg = (len(log.t) - 1) // n
    U, Y = ca.DM(log.commands[: n_seg * n].T), ca.DM(log.readings[1 : n_seg * n + 1].T)
    X0 = (states[: n_seg * n : n] / model.x_scale).T.copy()
    p1, p3 = model.states.index("p1"), model.states.index("p3")
    X0[p3, 4] = X0[p1, 4] * model.x_scale[p1] / model.x_scale[p3]  # read alike
    sens_fn = segment_sensitivities(segment_functions(model, n).expand())
    sens = Sensitivities(sens_fn, n_seg, U, Y, len(model.states))
    outs = [np.asarray(v) for v in sens.mapped(X0, U, Y, [])]
    assert np.isfinite(outs[0]).all() and not np.isfinite(outs[2]).all()  # values, no slope
    unbounded = np.full(len(model.states), np.inf)
    seen: list[tuple[np.ndarray, list[np.ndarray]]] = []
    X = finite_starts(sens.mapped, X0, U, Y, 0, -unbounded, unbounded, log.t[::n], "log",
                      lambda X_, outs_: seen.append((X_, outs_)))  # fmt: skip
    ends = np.asarray(sens.mapped(X, U, Y, [])[1])
    np.testing.assert_array_equal(X[:, 4], ends[:, 3])
    np.testing.assert_array_equal(np.delete(X, 4, axis=1), np.delete(X0, 4, axis=1))
    assert all(np.isfinite(np.asarray(v)).all() for v in sens.mapped(X, U, Y, []))
    # run again on the mended segment only: the same starts and the same outputs
    seen_one: list[tuple[np.ndarray, list[np.ndarray]]] = []
    X_one = finite_starts(sens.mapped, X0, U, Y, 0, -unbounded, unbounded, log.t[::n], "log",
                          lambda X_, outs_: seen_one.append((X_, outs_)),
                          segment=sens_fn)  # fmt: skip
    np.testing.assert_array_equal(X_one, X)
    for one, full in zip(seen_one[0][1], seen[0][1], strict=True):
        np.testing.assert_array_equal(one, full)
    # the start check's evaluation, kept, is what the sensitivities evaluate there afresh,
    # and is read from the cache (the mapped function is not called again)
    assert len(seen) == 1
    np.testing.assert_array_equal(seen[0][0], X)
    w = X.T.ravel()
    fresh = Sensitivities(sens_fn, n_seg, U, Y, len(model.states)).at(w)
    sens.store(w, seen[0][1])
    sens.mapped = None  # type: ignore[assignment]
    for kept, new in zip(sens.at(w.copy()), fresh, strict=True):
        np.testing.assert_array_equal(kept, new)

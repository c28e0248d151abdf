"""The command line's subcommands: each one's handler and the implementation it calls.

A handler turns parsed arguments (:mod:`nhm_sym.cli` builds the parser) into a call of
its implementation, imported lazily by :func:`load` when the subcommand runs, so that
``nhm-sym --help`` stays fast.

The implementation contracts (see ``IMPLEMENTATIONS``) are:

``derive``
    ``nhm_sym.derivation_report.derive_table(design: str) -> str``; the table is printed.
``generate``
    ``nhm_sym.emit.generate.generate_all(out_dir: pathlib.Path) -> list[pathlib.Path]``;
    the written paths are printed, one a line.
``simulate``
    ``nhm_sym.reporting.simulate.simulate_report(plant, design, reference, scenario, *,
    leakage, friction, adaptive, gains, csv, backend) -> Report``; its text is printed (the
    paper's three cases by default), then every file written; a failed run exits with
    ``RUN_FAILED``.
``figures``
    ``nhm_sym.plots.paper.write_figures(out_dir: pathlib.Path) -> list[pathlib.Path]``;
    the written paths are printed, one a line.
``sweep``
    ``nhm_sym.reporting.sweep.sweep_report(out_dir: pathlib.Path, workers: int | None,
    figures: bool[, designs, points, scenario, t_end, rig]) -> str``; the report (worst
    cases, targets or pass fractions, written files) is printed.
``campaign``
    ``nhm_sym.reporting.campaign.campaign_report(out_dir, design, runs, seed, workers,
    scheduler, t_end, figures, scenario, interval) -> str``; the report (worst cases, the
    fraction meeting every target, written files) is printed.
``fmu``
    ``nhm_sym.emit.fmu_build.build_fmus(generated: pathlib.Path, out_dir: pathlib.Path,
    plants: list[str] | None, designs: list[str] | None, compiler: str)
    -> list[pathlib.Path]``; the FMUs' paths are printed, one a line.
``analyze``
    ``nhm_sym.reporting.analysis.analyze_report(design, scenario, rate, delay, valve_bandwidth,
    valve_damping, velocity_sensors, position, limits, bode) -> str`` (None: the scenario's
    setting); the table of poles,
    loop margins (and stability limits) of the linearised sampled loop is printed.
``targets``
    ``nhm_sym.experiments.rig_targets.targets_report(designs, scenario, label) -> str``; the
    table of every rig and ideal target, measured, and a verdict per design is printed.
``demo``
    ``generate`` into ``OUT/generated`` (compared with the package's), the paper's three
    cases with ``nhm_sym.experiments.paper_cases.run_paper_cases``, their figures and CSVs
    with ``figures`` into ``OUT/figures`` (``--out``, default a new temporary folder: nothing
    in the working directory); prints what each case did and where the files are.
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import importlib
import importlib.resources
import pathlib
import sys
from collections.abc import Callable, Iterator, Sequence
from typing import Any

from . import scenario_args
from .rig import cmd_fmu_rig, physical_gain_refusal

__all__ = [
    "IMPLEMENTATIONS",
    "PROG",
    "REFERENCE_DEFAULTS",
    "REFERENCE_FLAGS",
    "RUN_FAILED",
    "TARGETS_MISSED",
    "UsageError",
    "packaged_generated",
    "load",
    "manifest_section",
]

PROG = "nhm-sym"

RUN_FAILED = 3
"""Exit status of a ``simulate`` whose run failed (the solver failed or stalled, or a value
stopped being finite); a run that reaches a physical limit (an end stop) is a result."""

TARGETS_MISSED = 4
"""Exit status of a ``simulate --check-targets`` whose run missed a target it is judged by
(a step run: the rig's step targets if sampled, else the ideal loop's) or ended before
``t_end`` at a physical limit (an end stop, a pressure bound); each miss is printed to
stderr. A failed run exits with :data:`RUN_FAILED` instead."""

#: ``simulate``'s reference options (the signals' fields) -> help.
REFERENCE_FLAGS: dict[str, str] = {
    "amplitude": "step height, ramp height or sine amplitude, m",
    "rate": "step, ramp: the smoothing filter's rate a of (a/(s+a))^N, rad/s",
    "delay": "step, ramp: start time, s",
    "initial": "step, ramp: the level before the start, m",
    "duration": "ramp: time to ramp to the amplitude, s",
    "frequency": "sine: frequency, Hz",
    "phase": "sine: phase, rad",
    "offset": "sine: offset, m",
}

#: ``simulate``'s reference options -> their defaults, the signals' own (written out so
#: that ``--help`` imports no signal; a test keeps them equal to the signals' fields).
REFERENCE_DEFAULTS: dict[str, str] = {
    "amplitude": "step, ramp 0.01; sine 0.005",
    "rate": "20",
    "delay": "0",
    "initial": "0",
    "duration": "0.5",
    "frequency": "1",
    "phase": "0",
    "offset": "0",
}

#: Subcommand name -> (module, function) that implements it.
IMPLEMENTATIONS: dict[str, tuple[str, str]] = {
    "derive": ("nhm_sym.derivation_report", "derive_table"),
    "generate": ("nhm_sym.emit.generate", "generate_all"),
    "simulate": ("nhm_sym.reporting.simulate", "simulate_report"),
    "figures": ("nhm_sym.plots.paper", "write_figures"),
    "sweep": ("nhm_sym.reporting.sweep", "sweep_report"),
    "campaign": ("nhm_sym.reporting.campaign", "campaign_report"),
    "rig-table": ("nhm_sym.experiments.rig_effects", "rig_table_report"),
    "fmu": ("nhm_sym.emit.fmu_build", "build_fmus"),
    "analyze": ("nhm_sym.reporting.analysis", "analyze_report"),
    "targets": ("nhm_sym.experiments.rig_targets", "targets_report"),
}


def load(command: str) -> Callable[..., Any]:
    """Import and return the function that implements ``command``.

    Parameters
    ----------
    command : str
        A key of ``IMPLEMENTATIONS``.

    Returns
    -------
    Callable[..., Any]
        The implementing function (its module is imported only now: sympy and
        CasADi load in seconds, ``--help`` should not wait for them).
    """
    module_name, func_name = IMPLEMENTATIONS[command]
    func: Callable[..., Any] = getattr(importlib.import_module(module_name), func_name)
    return func


def manifest_section(section: str) -> dict[str, Any]:
    """A section of ``generated/manifest.json`` (the registry's plants or designs), for the
    help texts; empty before the first ``make generate``."""
    generated = importlib.import_module("nhm_sym.generated")
    errors = importlib.import_module("nhm_sym.errors")
    try:
        data: dict[str, Any] = generated.manifest().get(section, {})
    except errors.GenerationError:  # no manifest yet: the help still prints
        return {}
    return data


def packaged_generated() -> pathlib.Path:
    """The generated code the package ships (``nhm_sym._generated``): the checkout's
    ``generated/`` in an editable install, the wheel's copy otherwise."""
    root = importlib.resources.files("nhm_sym._generated")
    if not isinstance(root, pathlib.Path):  # a zipped install: no folder to compile from
        raise UsageError("the packaged generated code is not a folder: give --generated DIR")
    return root


def _print_paths(paths: Sequence[pathlib.Path]) -> None:
    """Print one path a line.

    Parameters
    ----------
    paths : Sequence[pathlib.Path]
        Paths written by a subcommand.
    """
    for path in paths:
        print(path)


def cmd_derive(args: argparse.Namespace) -> int:
    """Run ``derive``: print the derivation table of ``args.design``.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments, with ``design``.

    Returns
    -------
    int
        Exit status.
    """
    design = str(args.design)
    family = manifest_section("designs").get(design, {}).get("family", design)
    print(load("derive")(str(family)))
    return 0


def cmd_generate(args: argparse.Namespace) -> int:
    """Run ``generate``: emit all code into ``args.out`` and list the files.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments, with ``out``.

    Returns
    -------
    int
        Exit status.
    """
    _print_paths(load("generate")(pathlib.Path(args.out)))
    return 0


def cmd_fmu(args: argparse.Namespace) -> int:
    """Run ``fmu``: build the plant and controller FMUs from ``args.generated`` into ``args.out``.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments, with ``generated``, ``out``, ``plant`` and ``design`` (lists or
        None: with neither, every FMU) and ``cc``.

    Returns
    -------
    int
        Exit status.
    """
    if args.rig is not None:
        return cmd_fmu_rig(args)
    build = load("fmu")
    generated = packaged_generated() if args.generated is None else pathlib.Path(args.generated)
    paths = build(generated, pathlib.Path(args.out), plants=args.plant,
                  designs=args.design, compiler=str(args.cc))  # fmt: skip
    _print_paths(paths)
    return 0


def _gains(pairs: Sequence[str]) -> dict[str, float]:
    """``NAME=VALUE`` pairs as a mapping; the names are checked by the run (by the design)."""
    out: dict[str, float] = {}
    for pair in pairs:
        name, sep, value = pair.partition("=")
        if not sep or not name:
            raise _usage(f"--gain {pair!r}: expected NAME=VALUE, e.g. --gain L1=60")
        try:
            out[name.strip()] = float(value)
        except ValueError:
            raise _usage(f"--gain {pair!r}: {value!r} is not a number") from None
        refusal = physical_gain_refusal(name.strip())
        if refusal:
            raise _usage(f"--gain {pair!r}: {refusal}")
    return out


class UsageError(Exception):
    """An option that cannot be honoured as given (exit status 2, like argparse's)."""


def _usage(message: str) -> UsageError:
    return UsageError(message)


def _refuse_ignored(args: argparse.Namespace) -> None:
    """Options that would be ignored by what was asked for are refused, naming why."""
    open_loop = args.design == "none"
    if open_loop and args.gain:
        raise _usage("--gain needs a design: the open loop (--design none) has no gains")
    if open_loop and args.no_adapt:
        raise _usage("--no-adapt needs a design: the open loop (--design none) adapts nothing")
    one_run = args.leakage is not None or args.friction is not None
    paper = args.plant == "reduced_lugre" and args.design == "paper_reduced"
    if args.no_adapt and paper and not one_run:
        raise _usage(
            "--no-adapt needs --leakage or --friction: without them the paper's three cases "
            "run, each with its own adaptation (the third is non-adaptive)"
        )


def cmd_simulate(args: argparse.Namespace) -> int:
    """Run ``simulate``: print the report and every file written; non-zero if a run failed.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments: ``plant``, ``design``, ``t_end``, ``reference`` and its options,
        ``leakage``, ``friction``, ``no_adapt``, ``gain``, ``spool_limit``, ``method``, ``csv``,
        ``backend``.

    Returns
    -------
    int
        0, or 3 if a run failed (solver failure, stall, non-finite value: each is
        printed to stderr with its cause, time and state).
    """
    _refuse_ignored(args)
    if args.sil is not None and (args.rig is not None or args.param):
        raise _usage("--sil and --rig/--param: the software-in-the-loop run compiles the "
                     "packaged C (the paper's rig); a rig file's C is its bundle, nhm-sym "
                     "generate --rig FILE")  # fmt: skip
    if args.sil is not None:
        return cmd_sil(args)
    sim = importlib.import_module("nhm_sym.sim")
    simulate = importlib.import_module("nhm_sym.reporting.simulate")
    preset = str(args.scenario)
    options = _scenario_options(args, sim.SCENARIOS[preset].sampled)
    options.pop("preset")
    scenario = _scenario(sim.SCENARIOS[preset], t_end=float(args.t_end), method=args.method,
                         spool_limit=args.spool_limit, **options)  # fmt: skip
    reference = simulate.build_reference(
        args.reference, **{k: getattr(args, k) for k in REFERENCE_FLAGS}
    )
    rig, params = _rig_options(args)
    _refuse_overflowing(reference, float(args.t_end), args)
    _refuse_outside_stroke(reference, float(args.t_end), args, rig, params)
    if args.check_targets and args.reference != "step":
        raise _usage(f"--check-targets judges a step (the targets'), not --reference "
                     f"{args.reference}")  # fmt: skip
    if args.rig is not None:
        preset = "rig"  # the header compares the rig file's loop with the rig preset
    with _named_by_flag(args):
        report = _simulate(args, reference, scenario, preset, rig, params)
    print(report.text)
    for path in report.written:
        print(f"wrote {path}")
    for why in report.failures:
        print(f"{PROG}: run failed: {why}", file=sys.stderr)
    if report.failures:
        return RUN_FAILED
    return _targets_status(args.check_targets, report.missed)


RUN_ERRORS_BY_FLAG: tuple[tuple[str, str, str], ...] = (
    ("unknown plant", "--plant", "plant"),
    ("unknown design constant", "--gain", ""),
    ("unknown design", "--design", "design"),
    ("unknown method", "--method", "method"),
    ("leakage =", "--leakage", ""),
    ("friction =", "--friction", ""),
)
"""How a run-side error is named by the flag it came from: ``(start of the message, flag,
the argument whose value is shown after the flag, or "" for none)``; a message is matched
after the emitted function's name it may start with (``nhm_reduced_virtual: ...``)."""


@contextlib.contextmanager
def _named_by_flag(args: argparse.Namespace) -> Iterator[None]:
    """Re-raise a run-side ParameterError that one flag caused with that flag in front."""
    errors = importlib.import_module("nhm_sym.errors")
    try:
        yield
    except (errors.ParameterError, errors.DesignError, errors.DomainError) as exc:
        named = _by_flag(str(exc), args)
        if named is None:
            raise
        raise type(exc)(named) from None


def _by_flag(message: str, args: argparse.Namespace) -> str | None:
    """``message`` with the flag that caused it in front (:data:`RUN_ERRORS_BY_FLAG`), or
    None if no flag did."""
    bare = message.split(": ", 1)[1] if message.startswith("nhm_") else message
    if bare.startswith("the plant is not finite at rest"):  # the physical values given did it
        given = [f"--{k} {getattr(args, k):g}" for k in ("leakage", "friction")
                 if getattr(args, k, None) is not None]  # fmt: skip
        given += [f"--param {p}" for p in getattr(args, "param", None) or ()]
        return f"{' '.join(given)}: {message}" if given else None
    for start, flag, dest in RUN_ERRORS_BY_FLAG:
        if bare.startswith(start):
            shown = f" {getattr(args, dest)}" if dest else ""
            return f"{flag}{shown}: {message}"
    return None


def _rig_options(args: argparse.Namespace) -> tuple[Any, Any]:
    """``--rig`` and ``--param`` read (:func:`scenario_args.rig_options`)."""
    try:
        return scenario_args.rig_options(args)
    except ValueError as exc:
        raise _usage(str(exc)) from None


def _simulate(args: argparse.Namespace, reference: Any, scenario: Any, preset: str,
              rig: Any, params: Any) -> Any:  # fmt: skip
    return load("simulate")(
        rig=rig,
        params=params,
        plant=args.plant,
        design=None if args.design == "none" else args.design,
        reference=reference,
        scenario=scenario,
        leakage=args.leakage,
        friction=args.friction,
        adaptive=not args.no_adapt,
        gains=_gains(args.gain) or None,
        csv=None if args.csv is None else pathlib.Path(args.csv),
        backend=args.backend,
        preset=preset,
    )


def _targets_status(check: bool, missed: Sequence[str]) -> int:
    """``TARGETS_MISSED`` (each miss printed) if ``check`` and anything was missed, else 0."""
    if not check:
        return 0
    for why in missed:
        print(f"{PROG}: target missed: {why}", file=sys.stderr)
    return TARGETS_MISSED if missed else 0


def _scenario_options(args: argparse.Namespace, sampled: bool) -> dict[str, Any]:
    try:
        return scenario_args.scenario_options(args, sampled)
    except ValueError as exc:
        raise _usage(str(exc)) from None


def _scenario(base: Any, **fields: Any) -> Any:
    """``base`` with ``fields``; a field the Scenario refuses is named by its flag."""
    errors = importlib.import_module("nhm_sym.errors")
    try:
        return dataclasses.replace(base, **fields)
    except errors.ParameterError as exc:
        message = str(exc)
        flags = {**scenario_args.FLAGS, "t_end": "--t-end", "spool_limit": "--spool-limit",
                 "method": "--method"}  # fmt: skip
        for field, flag in flags.items():
            if field in fields:
                message = message.replace(f"{field} =", f"{flag} =")
        if message.startswith("unknown method"):
            message = f"--method {fields.get('method')}: {message}"
        raise _usage(message) from None


def _refuse_overflowing(reference: Any, t_end: float, args: argparse.Namespace) -> None:
    """A reference whose derivatives (as many as the design's law reads) overflow a double
    is refused before the run, naming the reference flags given and their values."""
    simulate = importlib.import_module("nhm_sym.reporting.simulate")
    design = None if args.design == "none" else str(args.design)
    with _named_by_flag(args):  # an unknown design is named by its flag
        order = simulate.reference_order(design)
    k = simulate.reference_overflow(reference, t_end, order)
    if k is not None:
        given = [f"--{f} {getattr(args, f):g}" for f in REFERENCE_FLAGS
                 if getattr(args, f) is not None]  # fmt: skip
        raise _usage(
            f"{' '.join(given) or '--reference ' + args.reference}: the reference's "
            f"{'value' if k == 0 else f'derivative of order {k}'} overflows a double over the "
            f"run (the law reads derivatives up to order {order}): no reference a loop can "
            "follow"
        )


def _refuse_outside_stroke(reference: Any, t_end: float, args: argparse.Namespace,
                           rig: Any = None, params: Any = None) -> None:  # fmt: skip
    """A reference that leaves the stroke (less the end-stop clearance) is refused before
    the run, naming the reference flags given and their values; the stroke is the rig
    file's (``rig``), the ``--param`` values' (``params``) or Table II's."""
    simulate = importlib.import_module("nhm_sym.reporting.simulate")
    if rig is not None:
        params = rig.params
    elif params is None:
        params = importlib.import_module("nhm_sym.params").Parameters()
    refusal = simulate.stroke_refusal(reference, t_end, params)
    if refusal is not None:
        given = [f"--{k} {getattr(args, k):g}" for k in ("amplitude", "initial", "offset")
                 if getattr(args, k) is not None]  # fmt: skip
        if rig is not None:
            where = f"the rig file {args.rig}'s stroke ([strokes] y01_m, y02_m)"
            refusal = refusal.replace("the stroke", where, 1)
        raise _usage(f"{' '.join(given) or '--reference ' + args.reference}: {refusal}")


def cmd_sil(args: argparse.Namespace) -> int:
    """``simulate --sil``: the design's C controller on the rig (a sampled scenario; the
    ``rig`` preset unless one is given), checked against its reference; 3 if it failed."""
    sim = importlib.import_module("nhm_sym.sim")
    sil = importlib.import_module("nhm_sym.reporting.sil")
    if args.design == "none" or args.reference != "step" or args.no_adapt:
        raise _usage("--sil runs a design's controller to a step (--reference step, adaptive)")
    options = _scenario_options(args, True)
    preset = options.pop("preset")
    base = sim.SCENARIOS["rig" if preset == "ideal" and "control_rate" not in options else preset]
    scenario = _scenario(base, t_end=float(args.t_end), **options)
    kwargs = {"rate": args.rate} if args.rate is not None else {}
    # the default plant stands for the design's own (the SIL runs on no other)
    plant = None if args.plant == "reduced_lugre" else args.plant
    setpoint = (args.initial or 0.0) + (0.01 if args.amplitude is None else args.amplitude)
    signals = importlib.import_module("nhm_sym.signals")
    _refuse_outside_stroke(signals.StepSignal(amplitude=setpoint), float(args.t_end), args)
    text, run = sil.sil_report(
        args.design, plant, scenario,
        setpoint=setpoint,
        friction=args.friction, leakage=args.leakage, gains=_gains(args.gain) or None,
        precision=args.sil, csv=None if args.csv is None else pathlib.Path(args.csv), **kwargs,
    )  # fmt: skip
    print(text)
    if run.result.failed:
        print(f"{PROG}: run failed: {run.result.stop_reason}", file=sys.stderr)
        return RUN_FAILED
    simulate = importlib.import_module("nhm_sym.reporting.simulate")
    step = importlib.import_module("nhm_sym.signals").StepSignal(
        amplitude=setpoint, **({"rate": args.rate} if args.rate is not None else {})
    )
    missed = simulate.misses(run.result, simulate.judged_targets(run.result, step))
    return _targets_status(args.check_targets, [f"{args.design}: {m}" for m in missed])


def cmd_rig_table(args: argparse.Namespace) -> int:
    """Run ``rig-table``: every design under every rig effect; CSV and markdown into ``out``."""
    print(load("rig-table")(pathlib.Path(args.out)))
    return 0


def cmd_figures(args: argparse.Namespace) -> int:
    """Run ``figures``: write the figures' data into ``args.out`` and list the files.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments, with ``out``.

    Returns
    -------
    int
        Exit status.
    """
    _print_paths(load("figures")(pathlib.Path(args.out)))
    return 0


def cmd_sweep(args: argparse.Namespace) -> int:
    """Run ``sweep``: the robustness grid of our designs, its CSV and figures, the targets.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments, with ``out``, ``points``, ``workers``, ``no_figures``, ``design``,
        ``scenario``, ``t_end``.

    Returns
    -------
    int
        Exit status.
    """
    chosen: dict[str, Any] = {"designs": tuple(args.design)} if args.design else {}
    if args.points is not None:
        chosen["points"] = int(args.points)
    rig, _ = _rig_options(args)  # a rig file is a sampled rig: --scenario ideal is refused
    if rig is not None:
        chosen["rig"] = rig
        args.scenario = "rig"
    if args.scenario != "ideal":
        # the rig grid draws no figures: --no-figures asks for what it does anyway
        chosen["scenario"] = args.scenario
        if args.t_end is not None:
            chosen["t_end"] = float(args.t_end)
            _check_t_end(float(args.t_end), args.scenario, rig)
    elif args.t_end is not None:
        raise _usage("--t-end needs --scenario rig: the ideal grid's runs are 3 s (the targets')")
    report = load("sweep")(
        out_dir=pathlib.Path(args.out),
        workers=args.workers,
        figures=not args.no_figures,
        **chosen,
    )
    print(report)
    return 0


def _check_t_end(t_end: float, preset: str, rig: Any) -> None:
    """``--t-end`` checked as each run's scenario will check it (a sampled one's samples
    counted at its rate, the rig file's if given), refused by its flag before any run."""
    sim = importlib.import_module("nhm_sym.sim")
    base = sim.SCENARIOS[preset]
    _scenario(base if rig is None else rig.over(base), t_end=t_end)


def cmd_campaign(args: argparse.Namespace) -> int:
    """Run ``campaign``: Monte Carlo runs of a design on Dask, the table and figures.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments: ``out``, ``design``, ``runs``, ``seed``, ``workers``,
        ``scheduler``, ``t_end``, ``scenario``, ``interval``, ``integrator``,
        ``no_figures``.

    Returns
    -------
    int
        Exit status.
    """
    rig, _ = _rig_options(args)  # a rig file is a sampled rig: --scenario ideal is refused
    scenario = "rig" if rig is not None else args.scenario
    if scenario == "rig" and args.integrator is not None:
        raise _usage(f"--integrator {args.integrator}: the ideal loop's integrator; a rig "
                     "campaign integrates the plant between samples by --interval")  # fmt: skip
    integrator = {} if args.integrator is None else {"integrator": args.integrator}
    _check_t_end(float(args.t_end), scenario, rig)
    report = load("campaign")(
        out_dir=pathlib.Path(args.out), design=args.design, runs=int(args.runs),
        seed=int(args.seed), workers=args.workers, scheduler=args.scheduler,
        t_end=float(args.t_end), figures=not args.no_figures, scenario=scenario,
        interval=args.interval, rig=rig, **integrator,
    )  # fmt: skip
    print(report)
    return 0


def cmd_demo(args: argparse.Namespace) -> int:
    """Run ``demo``: generate, simulate the paper's case, write its figures into
    ``args.out`` (default a new temporary folder; ``make demo``: ``build/demo``), say
    where, and print the summary table of the paper's design and ours under ``ideal`` and
    ``rig``.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments, with ``out`` (None: a temporary folder).

    Returns
    -------
    int
        Exit status.
    """
    out = _demo_out(args.out)
    written = load("generate")(out / "generated")
    shipped = packaged_generated()
    same = sum(
        1 for path in written if _same_file(path, shipped / path.relative_to(out / "generated"))
    )
    print(f"demo: generated the code into {out / 'generated'} ({len(written)} files, "
          f"{same} byte for byte the package's)")  # fmt: skip
    results = importlib.import_module("nhm_sym.experiments.paper_cases").run_paper_cases()
    print("demo: the paper's design on the reduced LuGre plant, 10 mm step, three cases:")
    for r in results:
        print(importlib.import_module("nhm_sym.reporting.simulate").describe(r, preset="ideal"))
    # Into OUT, never figures/: the committed figures are regenerated on purpose (make
    # figures); a CSV's last digits differ from one CPU or libm to another, so a demo
    # writing them would leave a fresh clone dirty after its first command.
    paths = load("figures")(out / "figures", results)
    print("demo: figures and CSVs written:")
    _print_paths(paths)
    print(importlib.import_module("nhm_sym.experiments.rig_effects").demo_summary())
    return 0


def _same_file(a: pathlib.Path, b: pathlib.Path) -> bool:
    return b.is_file() and a.read_bytes() == b.read_bytes()


def _demo_out(given: str | None) -> pathlib.Path:
    """Where ``demo`` writes: the folder given, else a new temporary folder (nothing in
    the working directory that the user did not name)."""
    if given is not None:
        return pathlib.Path(given)
    return pathlib.Path(importlib.import_module("tempfile").mkdtemp(prefix="nhm-sym-demo-"))


def cmd_analyze(args: argparse.Namespace) -> int:
    """Run ``analyze``: the sampled loop linearised at its hold, poles, margins, limits."""
    given = (args.rate, args.delay, args.valve_bandwidth, args.valve_damping)
    explicit = any(v is not None for v in given) or args.differenced_velocity
    scenario = args.scenario or ("none" if explicit else "rig")
    sim = importlib.import_module("nhm_sym.sim")
    if scenario != "none" and not sim.SCENARIOS[scenario].sampled and args.rate is None:
        raise _usage(f"--scenario {scenario} is continuous: give --rate HZ to analyse it "
                     "sampled")  # fmt: skip
    rig, _ = _rig_options(args)
    if rig is not None and (args.scenario is not None or explicit):
        raise _usage("--rig: the rig file sets the sampling; drop --scenario, --rate, --delay, "
                     "--valve-bandwidth, --valve-damping and --differenced-velocity")  # fmt: skip
    report = load("analyze")(
        rig=rig,
        design=args.design,
        scenario=None if scenario == "none" or rig is not None else scenario,
        rate=args.rate,
        delay=args.delay,
        valve_bandwidth=args.valve_bandwidth,
        valve_damping=args.valve_damping,
        velocity_sensors=False if args.differenced_velocity else None,
        position=float(args.position),
        limits=bool(args.limits),
        bode=None if args.bode is None else pathlib.Path(args.bode),
    )
    print(report)
    return 0


def cmd_targets(args: argparse.Namespace) -> int:
    """Run ``targets``: each design against the rig targets under the scenario, and ideal's."""
    sim = importlib.import_module("nhm_sym.sim")
    options = _scenario_options(args, sim.SCENARIOS[str(args.scenario)].sampled)
    preset = options.pop("preset")
    scenario = _scenario(sim.SCENARIOS[preset], **options)
    label = preset + (f" ({', '.join(f'{k}={v}' for k, v in options.items())})" if options else "")
    chosen = {"designs": tuple(args.design)} if args.design else {}
    rig, _ = _rig_options(args)
    if rig is not None:
        label = f"rig file {rig.name}" + label.removeprefix(preset)
    print(load("targets")(scenario=scenario, label=label, rig=rig, **chosen))
    return 0

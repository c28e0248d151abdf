"""The command line's subcommands: each one's handler and the implementation it calls.

A handler turns parsed arguments (:mod:`nhm_sym.cli` builds the parser) into a call of
its implementation, imported lazily by :func:`_load` when the subcommand runs, so that
``nhm-sym --help`` stays fast.

The implementation contracts (see ``IMPLEMENTATIONS``) are:

``derive``
    ``nhm_sym.report.derive_table(design: str) -> str``; the table is printed.
``generate``
    ``nhm_sym.emit.generate.generate_all(out_dir: pathlib.Path) -> list[pathlib.Path]``;
    the written paths are printed, one a line.
``simulate``
    ``nhm_sym.sim.simulate_report(plant, design, reference, scenario, *, leakage,
    friction, adaptive, gains, csv) -> Report``; its text is printed (the paper's three
    cases by default), then every file written; a failed run exits with ``RUN_FAILED``.
``figures``
    ``nhm_sym.plots.paper.write_figures(out_dir: pathlib.Path) -> list[pathlib.Path]``;
    the written paths are printed, one a line.
``sweep``
    ``nhm_sym.experiments.sweep_report(out_dir: pathlib.Path, workers: int | None,
    figures: bool[, designs, points, scenario, t_end]) -> str``; the report (worst cases,
    targets or pass fractions, written files) is printed.
``campaign``
    ``nhm_sym.experiments.campaign_table.campaign_report(out_dir, design, runs, seed, workers,
    scheduler, t_end, figures, scenario, interval) -> str``; the report (worst cases, the
    fraction meeting every target, written files) is printed.
``fmu``
    ``nhm_sym.emit.fmu_build.build_fmus(generated: pathlib.Path, out_dir: pathlib.Path,
    plants: list[str] | None, designs: list[str] | None, compiler: str)
    -> list[pathlib.Path]``; the FMUs' paths are printed, one a line.
``analyze``
    ``nhm_sym.analysis.report.analyze_report(design, scenario, rate, delay, valve_bandwidth,
    valve_damping, velocity_sensors, position, limits, bode) -> str`` (None: the scenario's
    setting); the table of poles,
    loop margins (and stability limits) of the linearised sampled loop is printed.
``targets``
    ``nhm_sym.experiments.rig_targets.targets_report(designs, scenario, label) -> str``; the
    table of every rig and ideal target, measured, and a verdict per design is printed.
``demo``
    ``generate`` into ``generated/``, the paper's three cases
    with ``nhm_sym.sim.run_paper_cases``, their figures and CSVs with ``figures``
    into ``figures/``; prints what each case did and where the files are.
"""

from __future__ import annotations

import argparse
import dataclasses
import importlib
import pathlib
import sys
from collections.abc import Callable, Sequence
from typing import Any

from . import scenario_args
from .rig_commands import physical_gain_refusal

__all__ = ["IMPLEMENTATIONS", "PROG", "REFERENCE_FLAGS", "RUN_FAILED"]

PROG = "nhm-sym"

RUN_FAILED = 3
"""Exit status of a ``simulate`` whose run failed (the solver failed or stalled, or a value
stopped being finite); a run that reaches a physical limit (an end stop) is a result."""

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

#: Subcommand name -> (module, function) that implements it.
IMPLEMENTATIONS: dict[str, tuple[str, str]] = {
    "derive": ("nhm_sym.report", "derive_table"),
    "generate": ("nhm_sym.emit.generate", "generate_all"),
    "simulate": ("nhm_sym.sim", "simulate_report"),
    "figures": ("nhm_sym.plots.paper", "write_figures"),
    "sweep": ("nhm_sym.experiments", "sweep_report"),
    "campaign": ("nhm_sym.experiments.campaign_table", "campaign_report"),
    "rig-table": ("nhm_sym.experiments.rigtable", "rig_table_report"),
    "fmu": ("nhm_sym.emit.fmu_build", "build_fmus"),
    "analyze": ("nhm_sym.analysis.report", "analyze_report"),
    "targets": ("nhm_sym.experiments.rig_targets", "targets_report"),
}


def _load(command: str) -> Callable[..., Any]:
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


def _manifest_section(section: str) -> dict[str, Any]:
    """A section of ``generated/manifest.json`` (the registry's plants or designs), for the
    help texts; empty before the first ``make generate``."""
    generated = importlib.import_module("nhm_sym.generated")
    errors = importlib.import_module("nhm_sym.errors")
    try:
        data: dict[str, Any] = generated.manifest().get(section, {})
    except errors.GenerationError:  # no manifest yet: the help still prints
        return {}
    return data


def _print_paths(paths: Sequence[pathlib.Path]) -> None:
    """Print one path a line.

    Parameters
    ----------
    paths : Sequence[pathlib.Path]
        Paths written by a subcommand.
    """
    for path in paths:
        print(path)


def _cmd_derive(args: argparse.Namespace) -> int:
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
    family = _manifest_section("designs").get(design, {}).get("family", design)
    print(_load("derive")(str(family)))
    return 0


def _cmd_generate(args: argparse.Namespace) -> int:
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
    _print_paths(_load("generate")(pathlib.Path(args.out)))
    return 0


def _cmd_fmu(args: argparse.Namespace) -> int:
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
    build = _load("fmu")
    paths = build(pathlib.Path(args.generated), pathlib.Path(args.out), plants=args.plant,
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


class _UsageError(Exception):
    """An option that cannot be honoured as given (exit status 2, like argparse's)."""


def _usage(message: str) -> _UsageError:
    return _UsageError(message)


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


def _cmd_simulate(args: argparse.Namespace) -> int:
    """Run ``simulate``: print the report and every file written; non-zero if a run failed.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments: ``plant``, ``design``, ``t_end``, ``reference`` and its options,
        ``leakage``, ``friction``, ``no_adapt``, ``gain``, ``spool_limit``, ``method``, ``csv``.

    Returns
    -------
    int
        0, or 3 if a run failed (solver failure, stall, non-finite value: each is
        printed to stderr with its cause, time and state).
    """
    _refuse_ignored(args)
    if args.sil is not None:
        return _cmd_sil(args)
    sim = importlib.import_module("nhm_sym.sim")
    reference = sim.build_reference(
        args.reference, **{k: getattr(args, k) for k in REFERENCE_FLAGS}
    )
    options = scenario_args.scenario_options(args)
    scenario = dataclasses.replace(
        sim.SCENARIOS[options.pop("preset")], t_end=float(args.t_end), method=args.method,
        spool_limit=args.spool_limit, **options,
    )  # fmt: skip
    report = _load("simulate")(
        plant=args.plant,
        design=None if args.design == "none" else args.design,
        reference=reference,
        scenario=scenario,
        leakage=args.leakage,
        friction=args.friction,
        adaptive=not args.no_adapt,
        gains=_gains(args.gain) or None,
        csv=None if args.csv is None else pathlib.Path(args.csv),
    )
    print(report.text)
    for path in report.written:
        print(f"wrote {path}")
    for why in report.failures:
        print(f"{PROG}: run failed: {why}", file=sys.stderr)
    return RUN_FAILED if report.failures else 0


def _cmd_sil(args: argparse.Namespace) -> int:
    """``simulate --sil``: the design's C controller on the rig (a sampled scenario; the
    ``rig`` preset unless one is given), checked against its reference; 3 if it failed."""
    sim = importlib.import_module("nhm_sym.sim")
    sil = importlib.import_module("nhm_sym.sim.sil")
    if args.design == "none" or args.reference != "step" or args.no_adapt:
        raise _usage("--sil runs a design's controller to a step (--reference step, adaptive)")
    options = scenario_args.scenario_options(args)
    preset = options.pop("preset")
    base = sim.SCENARIOS["rig" if preset == "ideal" and "control_rate" not in options else preset]
    scenario = dataclasses.replace(base, t_end=float(args.t_end), **options)
    kwargs = {"rate": args.rate} if args.rate is not None else {}
    # the default plant stands for the design's own (the SIL runs on no other)
    plant = None if args.plant == "reduced_lugre" else args.plant
    text, run = sil.sil_report(
        args.design, plant, scenario,
        setpoint=(args.initial or 0.0) + (0.01 if args.amplitude is None else args.amplitude),
        friction=args.friction, leakage=args.leakage, gains=_gains(args.gain) or None,
        precision=args.sil, csv=None if args.csv is None else pathlib.Path(args.csv), **kwargs,
    )  # fmt: skip
    print(text)
    if run.result.failed:
        print(f"{PROG}: run failed: {run.result.stop_reason}", file=sys.stderr)
        return RUN_FAILED
    return 0


def _cmd_rig_table(args: argparse.Namespace) -> int:
    """Run ``rig-table``: every design under every rig effect; CSV and markdown into ``out``."""
    print(_load("rig-table")(pathlib.Path(args.out)))
    return 0


def _cmd_figures(args: argparse.Namespace) -> int:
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
    _print_paths(_load("figures")(pathlib.Path(args.out)))
    return 0


def _cmd_sweep(args: argparse.Namespace) -> int:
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
    if args.scenario != "ideal":
        if args.no_figures:
            raise _usage("--no-figures: the rig grid (--scenario rig) draws no figures")
        chosen["scenario"] = args.scenario
        if args.t_end is not None:
            chosen["t_end"] = float(args.t_end)
    elif args.t_end is not None:
        raise _usage("--t-end needs --scenario rig: the ideal grid's runs are 3 s (the targets')")
    report = _load("sweep")(
        out_dir=pathlib.Path(args.out),
        workers=args.workers,
        figures=not args.no_figures,
        **chosen,
    )
    print(report)
    return 0


def _cmd_campaign(args: argparse.Namespace) -> int:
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
    report = _load("campaign")(
        out_dir=pathlib.Path(args.out), design=args.design, runs=int(args.runs),
        seed=int(args.seed), workers=args.workers, scheduler=args.scheduler,
        t_end=float(args.t_end), figures=not args.no_figures, scenario=args.scenario,
        interval=args.interval, integrator=args.integrator,
    )  # fmt: skip
    print(report)
    return 0


def _cmd_demo(args: argparse.Namespace) -> int:
    """Run ``demo``: generate, simulate the paper's case, write its figures, say where, and
    print the summary table of the paper's design and ours under ``ideal`` and ``rig``.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments (none used).

    Returns
    -------
    int
        Exit status.
    """
    written = _load("generate")(pathlib.Path("generated"))
    print(f"demo: generated/ is up to date ({len(written)} files)")
    simulation = importlib.import_module("nhm_sym.sim")
    results = simulation.run_paper_cases()
    print("demo: the paper's design on the reduced LuGre plant, 10 mm step, three cases:")
    for r in results:
        print(simulation.describe(r))
    paths = _load("figures")(pathlib.Path("figures"), results)
    print("demo: figures and CSVs written:")
    _print_paths(paths)
    print(importlib.import_module("nhm_sym.experiments.rigtable").demo_summary())
    return 0


def _cmd_analyze(args: argparse.Namespace) -> int:
    """Run ``analyze``: the sampled loop linearised at its hold, poles, margins, limits."""
    report = _load("analyze")(
        design=args.design,
        scenario=args.scenario,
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


def _cmd_targets(args: argparse.Namespace) -> int:
    """Run ``targets``: each design against the rig targets under the scenario, and ideal's."""
    options = scenario_args.scenario_options(args)
    preset = options.pop("preset")
    sim = importlib.import_module("nhm_sym.sim")
    scenario = dataclasses.replace(sim.SCENARIOS[preset], **options)
    label = preset + (f" ({', '.join(f'{k}={v}' for k, v in options.items())})" if options else "")
    chosen = {"designs": tuple(args.design)} if args.design else {}
    print(_load("targets")(scenario=scenario, label=label, **chosen))
    return 0

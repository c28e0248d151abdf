"""Command-line interface: ``nhm-sym derive | generate | simulate | figures | sweep |
campaign | rig-table | fmu | analyze | targets | demo``.

This module only parses arguments and dispatches. Each subcommand's implementation
lives in another module of the package and is imported lazily, when that subcommand
runs, so that ``nhm-sym --help`` is fast.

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
    scheduler, t_end, figures) -> str``; the report (worst cases, the fraction meeting every
    target, written files) is printed.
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

Exit status: 0 on success, 1 on an ``nhm_sym.errors.NhmError`` (printed as
``nhm-sym: error: <message>``), 2 on a usage error (including an option that what was
asked for would ignore), 3 (``RUN_FAILED``) when a simulated run failed.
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
        ``scheduler``, ``t_end``, ``scenario``, ``interval``, ``no_figures``.

    Returns
    -------
    int
        Exit status.
    """
    report = _load("campaign")(
        out_dir=pathlib.Path(args.out), design=args.design, runs=int(args.runs),
        seed=int(args.seed), workers=args.workers, scheduler=args.scheduler,
        t_end=float(args.t_end), figures=not args.no_figures, scenario=args.scenario,
        interval=args.interval,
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


def _add_targets(sub: Any) -> None:
    """The ``targets`` subcommand's options: the designs and the scenario."""
    p = sub.add_parser("targets", help="the rig targets (and ideal's) of designs, measured")
    p.add_argument("--design", action="append", default=[],
                   choices=list(_manifest_section("designs")) or None,
                   help="a design (repeatable; default: the rig targets' designs, "
                        "nhm_sym.experiments.rig_targets.TARGET_DESIGNS)")  # fmt: skip
    scenario_args.add_scenario_arguments(p, default="rig")
    p.set_defaults(handler=_cmd_targets)


def _add_analyze(sub: Any) -> None:
    """The ``analyze`` subcommand's options."""
    p = sub.add_parser("analyze", help="linearise the sampled loop: poles, margins, limits")
    p.add_argument(
        "--design",
        default="ours_reduced",
        help=f"{', '.join(_manifest_section('designs'))} (default: ours_reduced)",
    )
    p.add_argument("--scenario", choices=scenario_args.SCENARIO_NAMES, default=None,
                   help="analyse a sampled preset's loop (rig: its rate, delay, valve and "
                        "differenced velocities); the options below override it")  # fmt: skip
    p.add_argument("--rate", type=float, default=None,
                   help="sample rate, Hz (default: the scenario's, else 1000)")  # fmt: skip
    p.add_argument("--delay", type=int, default=None,
                   help="delay in samples (default: the scenario's, else 0)")  # fmt: skip
    p.add_argument(
        "--valve-bandwidth",
        type=float,
        default=None,
        help="servo-valve bandwidth, Hz (default: the scenario's, else no valve)",
    )
    p.add_argument("--valve-damping", type=float, default=None,
                   help="valve damping (default: the scenario's, else 0.7)")  # fmt: skip
    p.add_argument(
        "--differenced-velocity",
        action="store_true",
        help="velocities from a backward difference of the positions",
    )
    p.add_argument("--position", type=float, default=0.0, help="hold position, m (default 0)")
    p.add_argument(
        "--limits",
        action="store_true",
        help="also the stability limits in rate, delay and valve bandwidth",
    )
    p.add_argument("--bode", metavar="PNG", default=None, help="write each loop's Bode plot")
    p.set_defaults(handler=_cmd_analyze)


def _plants_help() -> str:
    """The plants, recommended first: the LuGre plants, then the Coulomb-sign ones."""
    # a scenario with a servo valve picks each plant's *_valve twin itself
    plants = {n: e for n, e in _manifest_section("plants").items() if not n.endswith("_valve")}
    lugre = [n for n, e in plants.items() if e.get("friction") == "lugre"]
    rest = [n for n in plants if n not in lugre]
    return (
        f"recommended: {', '.join(lugre)} (LuGre friction); also {', '.join(rest)} "
        "(Coulomb sign friction, stick-slip as a sliding mode; not with cvodes); a scenario "
        "with a servo valve runs the plant's _valve twin; default: reduced_lugre"
    )


def _designs_help() -> str:
    designs = _manifest_section("designs")
    fits = "; ".join(f"{n} on {', '.join(d['plants'])}" for n, d in designs.items())
    return f"{fits}; or none (open loop, spool held); default: paper_reduced"


def _add_simulate_options(p: argparse.ArgumentParser) -> None:
    """The options of ``simulate``: what is run, the reference, the uncertainty, how."""
    p.add_argument("--plant", default="reduced_lugre", help=_plants_help())
    p.add_argument("--design", default="paper_reduced", help=_designs_help())
    p.add_argument("--t-end", type=float, default=3.0, help="simulated time, s (default: 3)")
    p.add_argument("--reference", choices=("step", "ramp", "sine"), default="step",
                   help="the reference: a filtered step, a ramp then hold, a sine (default: "
                        "step; options below, each for the references that take it)")  # fmt: skip
    ref = p.add_argument_group("reference options (default: the signal's own)")
    for flag, what in REFERENCE_FLAGS.items():
        ref.add_argument(f"--{flag}", type=float, default=None, help=what)
    p.add_argument("--leakage", type=float, default=None,
                   help="one run with the plant's leakage c_i off nominal by this fraction "
                        "(0.1 is +10 %%)")  # fmt: skip
    p.add_argument("--friction", type=float, default=None,
                   help="one run with the plant's Coulomb friction C_i off nominal by this "
                        "fraction")  # fmt: skip
    p.add_argument("--no-adapt", action="store_true",
                   help="freeze the adaptive estimates (needs --leakage or --friction for the "
                        "paper's own case)")  # fmt: skip
    p.add_argument("--gain", action="append", default=[], metavar="NAME=VALUE",
                   help="a design constant (repeatable), e.g. --gain L1=60; names are checked "
                        "against the design's")  # fmt: skip
    p.add_argument("--spool-limit", type=float, default=None, metavar="M",
                   help="saturate the spool the plant sees at +-M m (the valve's stroke; "
                        "default: none, the paper's model)")  # fmt: skip
    p.add_argument("--method", default="LSODA", help="LSODA, Radau, BDF or cvodes")
    p.add_argument("--sil", nargs="?", const="double", choices=("double", "float"), default=None,
                   help="software in the loop: the design's compiled C controller (this real) "
                        "on its own plant under a sampled scenario (default: --scenario rig), "
                        "checked sample by sample against its CasADi reference")  # fmt: skip
    p.add_argument("--csv", metavar="FILE", default=None,
                   help="write every signal to FILE (the paper's three cases: FILE's stem "
                        "with _1, _2, _3); every path written is printed")  # fmt: skip


def build_parser() -> argparse.ArgumentParser:
    """Build the argument parser with all subcommands.

    Returns
    -------
    argparse.ArgumentParser
        The parser; each subcommand sets ``handler`` to its ``_cmd_*`` function.
    """
    parser = argparse.ArgumentParser(
        prog=PROG,
        description=(
            "Symbolic adaptive backstepping for electrohydraulic machines: derive, "
            "generate CasADi and C99 code, simulate."
        ),
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)

    p = sub.add_parser("derive", help="derive a design and print its table")
    designs = _manifest_section("designs")
    families = sorted({d["family"] for d in designs.values()})
    p.add_argument(
        "--design",
        choices=[*designs, *(f for f in families if f not in designs)] or None,
        default="paper",
        help=f"a design ({', '.join(designs) or 'see the registry'}) or a family "
        f"({', '.join(families)}); a design's whole family is derived (default: paper)",
    )
    p.set_defaults(handler=_cmd_derive)

    p = sub.add_parser("generate", help="generate CasADi and C code into DIR")
    p.add_argument("--out", metavar="DIR", default="generated", help="output directory")
    p.set_defaults(handler=_cmd_generate)

    p = sub.add_parser("simulate", help="closed-loop simulation (default: the paper's three cases)")
    _add_simulate_options(p)
    scenario_args.add_scenario_arguments(p)
    p.set_defaults(handler=_cmd_simulate)

    p = sub.add_parser("rig-table", help="every design under each rig effect: CSV and markdown")
    p.add_argument("--out", metavar="DIR", default="figures", help="output directory")
    p.set_defaults(handler=_cmd_rig_table)

    p = sub.add_parser("figures", help="write the figures' data into DIR")
    p.add_argument("--out", metavar="DIR", default="figures", help="output directory")
    p.set_defaults(handler=_cmd_figures)

    p = sub.add_parser(
        "sweep", help="robustness grid of our designs (friction x leakage), CSV and figures"
    )
    p.add_argument("--out", metavar="DIR", default="figures", help="output directory")
    p.add_argument(
        "--points",
        type=int,
        default=None,
        help="grid points per interval (>= 2; default 5, with --scenario rig 3)",
    )
    p.add_argument(
        "--scenario",
        choices=("ideal", "rig"),
        default="ideal",
        help="ideal: friction x leakage in the continuous loop; rig: also valve "
        "bandwidth 60-150 Hz and sample rate 1-5 kHz under the rig preset, "
        "into rig_sweep.csv and rig_sweep.md (default: ideal)",
    )
    p.add_argument(
        "--t-end",
        type=float,
        default=None,
        help="s, each rig run's length (--scenario rig only; default 3)",
    )
    p.add_argument("--workers", type=int, default=None, help="processes (default: the cores)")
    p.add_argument(
        "--no-figures", action="store_true", help="only the grid: no comparison figures, targets"
    )
    p.add_argument("--design", action="append", default=[],
                   choices=list(_manifest_section("designs")) or None,
                   help="a design to sweep (repeatable; the names simulate takes; "
                        "default: ours_reduced and ours, with comparison figures and "
                        "targets)")  # fmt: skip
    p.set_defaults(handler=_cmd_sweep)

    p = sub.add_parser(
        "campaign", help="Monte Carlo runs over every uncertain input on Dask: table, figures"
    )
    p.add_argument("--out", metavar="DIR", default="figures", help="output directory")
    p.add_argument("--design", default="ours", help="design (run on its first plant)")
    p.add_argument("--runs", type=int, default=100, help="closed loops to run")
    p.add_argument("--seed", type=int, default=0, help="campaign seed (same seed, same table)")
    p.add_argument("--workers", type=int, default=None, help="local Dask workers (the cores)")
    p.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        default=None,
        help="a running Dask scheduler (tcp://host:8786) instead of a local cluster",
    )
    p.add_argument("--t-end", type=float, default=3.0, help="s, length of each run")
    p.add_argument("--scenario", choices=("ideal", "rig"), default="ideal",
                   help="ideal: the continuous loop; rig: the sampled rig preset (compiled), "
                        "the valve bandwidth and the noise seed drawn too")  # fmt: skip
    p.add_argument("--interval", choices=("ros2", "cvodes"), default="ros2",
                   help="rig: the plant between samples by fixed-step ROS2 (default, fast) "
                        "or CVODES")  # fmt: skip
    p.add_argument("--no-figures", action="store_true", help="only the table")
    p.set_defaults(handler=_cmd_campaign)

    p = sub.add_parser(
        "fmu", help="build FMI 2.0 FMUs of the plants (ME + CS) and the controllers (CS) into DIR"
    )
    p.add_argument("--out", metavar="DIR", default="build/fmu", help="output directory")
    p.add_argument("--generated", metavar="DIR", default="generated", help="generated code")
    p.add_argument("--plant", action="append", default=None, help="one plant (repeatable)")
    p.add_argument(
        "--design", action="append", default=None, help="one design's controller (repeatable)"
    )
    p.add_argument("--cc", default="cc", help="C compiler (default: cc)")
    p.set_defaults(handler=_cmd_fmu)

    _add_analyze(sub)
    _add_targets(sub)

    p = sub.add_parser(
        "demo", help="generate, simulate the paper's case, write its figures, ideal vs rig summary"
    )
    p.set_defaults(handler=_cmd_demo)

    return parser


def _nhm_error_message(exc: BaseException) -> str | None:
    """Return the message of ``exc`` if it is an ``nhm_sym.errors.NhmError``.

    ``nhm_sym.errors`` is not imported here: if an NhmError was raised, that module
    is already in ``sys.modules``; if the module does not exist, nothing matches.

    Parameters
    ----------
    exc : BaseException
        The exception to classify.

    Returns
    -------
    str or None
        The message, or None if ``exc`` is not an NhmError.
    """
    errors = sys.modules.get("nhm_sym.errors")
    nhm_error = getattr(errors, "NhmError", None)
    if isinstance(nhm_error, type) and isinstance(exc, nhm_error):
        return str(exc)
    return None


def main(argv: list[str] | None = None) -> int:
    """Run the command line.

    Parameters
    ----------
    argv : list of str, optional
        Arguments without the program name; ``sys.argv[1:]`` if None.

    Returns
    -------
    int
        Exit status: 0 success, 1 NhmError.

    Raises
    ------
    SystemExit
        From argparse, on ``--help`` (status 0) or a usage error (status 2).
    """
    args = build_parser().parse_args(argv)
    handler: Callable[[argparse.Namespace], int] = args.handler
    try:
        return handler(args)
    except _UsageError as exc:
        print(f"{PROG}: error: {exc}", file=sys.stderr)
        return 2
    except Exception as exc:
        message = _nhm_error_message(exc)
        if message is None:
            raise
        print(f"{PROG}: error: {message}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    raise SystemExit(main())

"""The command line's studies of a design: ``sweep``, ``campaign``, ``analyze``, ``targets``.

What the handlers call, and the option adapters they share with ``simulate``, are
:mod:`nhm_sym.reporting.commands`'. Each subcommand's options are registered here too, by
its ``add_*_command`` (:mod:`nhm_sym.cli` calls them in the order ``--help`` lists them).
"""

from __future__ import annotations

import argparse
import importlib
import pathlib
from typing import Any

from . import commands, scenario_args
from .commands import UsageError, manifest_section

__all__ = [
    "ANALYZE_SAMPLING",
    "add_analyze_command",
    "add_campaign_command",
    "add_sweep_command",
    "add_targets_command",
    "cmd_analyze",
    "cmd_campaign",
    "cmd_sweep",
    "cmd_targets",
]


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
    rig, _ = commands.rig_from_args(
        args
    )  # a rig file is a sampled rig: --scenario ideal is refused
    if rig is not None:
        chosen["rig"] = rig
        args.scenario = "rig"
    if args.scenario != "ideal":
        # the rig grid draws no figures: --no-figures asks for what it does anyway
        chosen["scenario"] = args.scenario
        if args.t_end is not None:
            chosen["t_end"] = float(args.t_end)
            commands.check_t_end(float(args.t_end), args.scenario, rig)
    elif args.t_end is not None:
        raise UsageError(
            "--t-end needs --scenario rig: the ideal grid's runs are 3 s (the targets')"
        )
    report = commands.load("sweep")(
        out_dir=pathlib.Path(args.out),
        workers=args.workers,
        figures=not args.no_figures,
        **chosen,
    )
    print(report)
    return 0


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
    rig, _ = commands.rig_from_args(
        args
    )  # a rig file is a sampled rig: --scenario ideal is refused
    scenario = "rig" if rig is not None else args.scenario
    if scenario == "rig" and args.integrator is not None:
        raise UsageError(f"--integrator {args.integrator}: the ideal loop's integrator; a rig "
                     "campaign integrates the plant between samples by --interval")  # fmt: skip
    integrator = {} if args.integrator is None else {"integrator": args.integrator}
    commands.check_t_end(float(args.t_end), scenario, rig)
    report = commands.load("campaign")(
        out_dir=pathlib.Path(args.out), design=args.design, runs=int(args.runs),
        seed=int(args.seed), workers=args.workers, scheduler=args.scheduler,
        t_end=float(args.t_end), figures=not args.no_figures, scenario=scenario,
        interval=args.interval, rig=rig, **integrator,
    )  # fmt: skip
    print(report)
    return 0


def cmd_analyze(args: argparse.Namespace) -> int:
    """Run ``analyze``: the sampled loop linearised at its hold, poles, margins, limits."""
    given = (args.rate, args.delay, args.valve_bandwidth, args.valve_damping)
    explicit = any(v is not None for v in given) or args.differenced_velocity
    scenario = args.scenario or ("none" if explicit else "rig")
    sim = importlib.import_module("nhm_sym.sim")
    if scenario != "none" and not sim.SCENARIOS[scenario].sampled and args.rate is None:
        raise UsageError(f"--scenario {scenario} is continuous: give --rate HZ to analyse it "
                     "sampled")  # fmt: skip
    rig, _ = commands.rig_from_args(args)
    if rig is not None and (args.scenario is not None or explicit):
        raise UsageError("--rig: the rig file sets the sampling; drop --scenario, --rate, --delay, "
                     "--valve-bandwidth, --valve-damping and --differenced-velocity")  # fmt: skip
    report = commands.load("analyze")(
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
    options = commands.scenario_options_from_args(args, sim.SCENARIOS[str(args.scenario)].sampled)
    preset = options.pop("preset")
    scenario = commands.replaced_scenario(sim.SCENARIOS[preset], **options)
    label = preset + (f" ({', '.join(f'{k}={v}' for k, v in options.items())})" if options else "")
    chosen = {"designs": tuple(args.design)} if args.design else {}
    rig, _ = commands.rig_from_args(args)
    if rig is not None:
        label = f"rig file {rig.name}" + label.removeprefix(preset)
    print(commands.load("targets")(scenario=scenario, label=label, rig=rig, **chosen))
    return 0


def add_sweep_command(sub: Any) -> None:
    """Register ``sweep`` on ``sub`` (an argparse subparsers object)."""
    p = sub.add_parser(
        "sweep", help="robustness grid of our designs (friction x leakage), CSV and figures"
    )
    p.add_argument("--out", metavar="DIR", default="build/sweep",
                   help="output directory (make sweep refreshes figures/)")  # fmt: skip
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
        action=scenario_args.ScenarioChoice,
        help="ideal: friction x leakage in the continuous loop; rig: also valve "
        "bandwidth 60-150 Hz and sample rate 1-5 kHz under the rig preset, "
        "into rig_sweep.csv and rig_sweep.md; with --rig FILE the file's rate, delay and "
        "valve, and its [uncertainty] swept: friction (C1, C2) x leakage (c1, c2) over "
        "their intervals, every other uncertain parameter one at a time at each end, "
        "targets at its supply, into rig_sweep_<name>.csv, .md (default: ideal; with "
        "--rig, rig)",
    )
    p.add_argument(
        "--t-end",
        type=float,
        default=None,
        help="s, each rig run's length (--scenario rig or --rig only; default 3)",
    )
    p.add_argument("--workers", type=int, default=None, help="processes (default: the cores)")
    p.add_argument(
        "--no-figures", action="store_true", help="only the grid: no comparison figures, targets"
    )
    p.add_argument("--design", action="append", default=[],
                   choices=list(manifest_section("designs")) or None,
                   help="a design to sweep (repeatable; the names simulate takes; "
                        "default: ours_reduced and ours, with comparison figures and "
                        "targets)")  # fmt: skip
    scenario_args.add_rig_arguments(p, params=False)
    p.set_defaults(handler=cmd_sweep)


def add_campaign_command(sub: Any) -> None:
    """Register ``campaign`` on ``sub`` (an argparse subparsers object)."""
    p = sub.add_parser(
        "campaign", help="Monte Carlo runs over every uncertain input on Dask: table, figures"
    )
    p.add_argument("--out", metavar="DIR", default="build/campaign",
                   help="output directory (make campaign refreshes figures/)")  # fmt: skip
    p.add_argument("--design", default="ours", help="design (run on its first plant)")
    p.add_argument("--runs", type=scenario_args.count, default=100, help="closed loops to run")
    p.add_argument("--seed", type=scenario_args.count, default=0,
                   help="campaign seed (same seed, same table)")  # fmt: skip
    p.add_argument("--workers", type=int, default=None,
                   help="local Dask workers (default: the cores)")  # fmt: skip
    p.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        default=None,
        help="a running Dask scheduler (tcp://host:8786) instead of a local cluster "
        "(default: a local cluster)",
    )
    p.add_argument("--t-end", type=scenario_args.positive, default=3.0,
                   help="s, length of each run")  # fmt: skip
    p.add_argument("--scenario", choices=("ideal", "rig"), default="ideal",
                   action=scenario_args.ScenarioChoice,
                   help="ideal: the continuous loop; rig: the sampled rig preset (compiled), "
                        "the valve bandwidth and the noise seed drawn too; with --rig FILE "
                        "the rig file's sampled rig (ideal is refused with it)")  # fmt: skip
    p.add_argument("--interval", choices=("ros2", "cvodes"), default="ros2",
                   help="rig: the plant between samples by fixed-step ROS2 (default, fast) "
                        "or CVODES")  # fmt: skip
    p.add_argument("--integrator", choices=("bdf2", "cvodes"), default=None,
                   help="ideal: the compiled loop's integrator, variable-step BDF2 in C "
                        "(default, fast) or CVODES; refused with a rig campaign")  # fmt: skip
    p.add_argument("--no-figures", action="store_true", help="only the table")
    scenario_args.add_rig_arguments(p, params=False)
    p.set_defaults(handler=cmd_campaign)


ANALYZE_SAMPLING: tuple[str, ...] = ("--rate", "--delay", "--valve-bandwidth",
                                     "--valve-damping", "--differenced-velocity")  # fmt: skip
"""``analyze``'s sampling options: given without ``--scenario``, they set the sampling from
``none`` (the plain default), as they did before the rig became the default."""


def add_analyze_command(sub: Any) -> None:
    """The ``analyze`` subcommand's options."""
    p = sub.add_parser("analyze", help="linearise the sampled loop: poles, margins, limits")
    p.add_argument(
        "--design",
        default="ours_rig_reduced",
        help=f"{', '.join(manifest_section('designs'))} (default: ours_rig_reduced, the rig "
        "design of one cylinder)",
    )
    p.add_argument("--scenario", choices=(*scenario_args.SCENARIO_NAMES, "none"), default=None,
                   help="analyse a sampled preset's loop (rig: its rate, delay, valve and "
                        "differenced velocities; none: 1000 Hz, no delay, no valve, measured "
                        "velocities); the options below override it (default: rig if none of "
                        f"{', '.join(ANALYZE_SAMPLING)} is given, else none)")  # fmt: skip
    p.add_argument("--rate", type=scenario_args.positive, default=None,
                   help="sample rate, Hz (default: the scenario's, else 1000)")  # fmt: skip
    p.add_argument("--delay", type=scenario_args.count, default=None,
                   help="delay in samples (default: the scenario's, else 0)")  # fmt: skip
    p.add_argument(
        "--valve-bandwidth",
        type=scenario_args.positive,
        default=None,
        help="servo-valve bandwidth, Hz (default: the scenario's, else no valve)",
    )
    p.add_argument("--valve-damping", type=scenario_args.positive, default=None,
                   help="valve damping (default: the scenario's, else 0.7)")  # fmt: skip
    p.add_argument(
        "--differenced-velocity",
        action="store_true",
        help="velocities from a backward difference of the positions",
    )
    p.add_argument("--position", type=float, default=0.0, help="hold position, m")
    p.add_argument(
        "--limits",
        action="store_true",
        help="also the stability limits in rate, delay and valve bandwidth",
    )
    p.add_argument("--bode", metavar="PNG", default=None,
                   help="write each loop's Bode plot there (default: no plot)")  # fmt: skip
    scenario_args.add_rig_arguments(p, params=False)
    p.set_defaults(handler=cmd_analyze)


def add_targets_command(sub: Any) -> None:
    """The ``targets`` subcommand's options: the designs and the scenario."""
    p = sub.add_parser("targets", help="the rig targets (and ideal's) of designs, measured")
    p.add_argument("--design", action="append", default=[],
                   choices=list(manifest_section("designs")) or None,
                   help="a design (repeatable; default: the rig targets' designs, "
                        "nhm_sym.experiments.rig_targets.TARGET_DESIGNS)")  # fmt: skip
    scenario_args.add_scenario_arguments(p, default="rig")
    scenario_args.add_rig_arguments(p, params=False)
    p.set_defaults(handler=cmd_targets)

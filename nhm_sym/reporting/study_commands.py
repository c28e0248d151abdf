"""The command line's studies of a design: ``sweep``, ``campaign``, ``analyze``, ``targets``.

What the handlers call, and the option adapters they share with ``simulate``, are
:mod:`nhm_sym.reporting.commands`'.
"""

from __future__ import annotations

import argparse
import importlib
import pathlib
from typing import Any

from . import commands
from .commands import UsageError

__all__ = ["cmd_analyze", "cmd_campaign", "cmd_sweep", "cmd_targets"]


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

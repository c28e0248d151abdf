"""The command line's subcommands: what every handler shares, and the build side's handlers.

A handler turns parsed arguments (:mod:`nhm_sym.cli` builds the parser) into a call of
its implementation, imported lazily by :func:`load` when the subcommand runs, so that
``nhm-sym --help`` stays fast. This module holds the implementations' table, the exit
statuses, the option adapters every run-side handler uses (a rig file, a scenario's
overrides, ``--t-end``) and the handlers of ``derive``, ``generate``, ``fmu``, ``figures``,
``rig-table`` and ``demo``; ``simulate`` is :mod:`nhm_sym.reporting.simulate_command`'s,
``sweep``, ``campaign``, ``analyze`` and ``targets`` are
:mod:`nhm_sym.reporting.study_commands`'.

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
import dataclasses
import importlib
import importlib.resources
import pathlib
import sys
from collections.abc import Callable, Sequence
from typing import Any

from . import scenario_args
from .rig import cmd_fmu_rig

__all__ = [
    "IMPLEMENTATIONS",
    "PROG",
    "REFERENCE_DEFAULTS",
    "REFERENCE_FLAGS",
    "RUN_FAILED",
    "TARGETS_MISSED",
    "UsageError",
    "check_t_end",
    "load",
    "manifest_section",
    "packaged_generated",
    "replaced_scenario",
    "rig_from_args",
    "scenario_options_from_args",
    "targets_status",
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


class UsageError(Exception):
    """An option that cannot be honoured as given (exit status 2, like argparse's)."""


def rig_from_args(args: argparse.Namespace) -> tuple[Any, Any]:
    """``--rig`` and ``--param`` read (:func:`scenario_args.rig_options`)."""
    try:
        return scenario_args.rig_options(args)
    except ValueError as exc:
        raise UsageError(str(exc)) from None


def targets_status(check: bool, missed: Sequence[str]) -> int:
    """``TARGETS_MISSED`` (each miss printed) if ``check`` and anything was missed, else 0."""
    if not check:
        return 0
    for why in missed:
        print(f"{PROG}: target missed: {why}", file=sys.stderr)
    return TARGETS_MISSED if missed else 0


def scenario_options_from_args(args: argparse.Namespace, sampled: bool) -> dict[str, Any]:
    try:
        return scenario_args.scenario_options(args, sampled)
    except ValueError as exc:
        raise UsageError(str(exc)) from None


def replaced_scenario(base: Any, **fields: Any) -> Any:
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
        raise UsageError(message) from None


def check_t_end(t_end: float, preset: str, rig: Any) -> None:
    """``--t-end`` checked as each run's scenario will check it (a sampled one's samples
    counted at its rate, the rig file's if given), refused by its flag before any run."""
    sim = importlib.import_module("nhm_sym.sim")
    base = sim.SCENARIOS[preset]
    replaced_scenario(base if rig is None else rig.over(base), t_end=t_end)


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

"""Command-line interface: ``nhm-sym derive | generate | simulate | figures | sweep |
campaign | rig-table | fmu | analyze | targets | range | demo``.

This module only builds the parser and dispatches to the subcommands' handlers
(:mod:`nhm_sym.reporting.commands`, which says what each one calls, and the modules it names).

Exit status: 0 on success, 1 on an ``nhm_sym.errors.NhmError`` (printed as
``nhm-sym: error: <message>``), 2 on a usage error (including an option that what was
asked for would ignore), 3 (``RUN_FAILED``) when a simulated run failed, 4
(``TARGETS_MISSED``) when ``simulate --check-targets`` ran a run that missed a target or
ended at an end stop, or ``range --check-targets`` a run or a point that missed one.
"""

from __future__ import annotations

import argparse
import importlib.metadata
import sys
from collections.abc import Callable

from .reporting import scenario_args
from .reporting.commands import (
    PROG,
    REFERENCE_DEFAULTS,
    REFERENCE_FLAGS,
    RUN_FAILED,
    TARGETS_MISSED,
    UsageError,
    cmd_demo,
    cmd_derive,
    cmd_figures,
    cmd_fmu,
    cmd_generate,
    cmd_rig_table,
    manifest_section,
)
from .reporting.rig import add_rig_commands
from .reporting.simulate_command import cmd_simulate
from .reporting.study_commands import (
    add_analyze_command,
    add_campaign_command,
    add_sweep_command,
    add_targets_command,
)
from .reporting.valve_range import add_range_command

BACKEND_NAMES: tuple[str, ...] = (
    "auto",
    "python",
    "compiled",
    "continuous-python",
    "continuous-compiled",
    "sampled-python",
    "sampled-compiled",
)
"""The choices of ``simulate --backend``: :data:`nhm_sym.sim.backends.BACKENDS`, written out
so that ``--help`` imports no simulator (a test keeps them equal)."""

__all__ = ["PROG", "RUN_FAILED", "TARGETS_MISSED", "DefaultsFormatter", "build_parser", "main"]


class DefaultsFormatter(argparse.HelpFormatter):
    """Help that shows each option's default, appended as ``(default: ...)``, unless the
    help already says it (``default`` in it) or there is none to show: an option left out
    (None: its help says what then happens), a flag off, an empty list, a suppressed one."""

    def _get_help_string(self, action: argparse.Action) -> str | None:
        text = action.help or ""
        default = action.default
        unshown = (
            default is None or default is False or default == [] or default is argparse.SUPPRESS
        )
        if "default" in text or not action.option_strings or unshown:
            return text
        return f"{text} (default: %(default)s)"


def version() -> str:
    """The installed distribution's version (``nhm-sym --version``)."""
    try:
        return importlib.metadata.version("nhm-sym")
    except importlib.metadata.PackageNotFoundError:
        return "unknown (not installed)"


def _plants_help() -> str:
    """The plants, recommended first: the LuGre plants, then the Coulomb-sign ones."""
    # a scenario with a servo valve picks each plant's *_valve twin itself
    plants = {n: e for n, e in manifest_section("plants").items() if not n.endswith("_valve")}
    lugre = [n for n, e in plants.items() if e.get("friction") == "lugre"]
    rest = [n for n in plants if n not in lugre]
    return (
        f"recommended: {', '.join(lugre)} (LuGre friction); also {', '.join(rest)} "
        "(Coulomb sign friction, stick-slip as a sliding mode; not with cvodes); a scenario "
        "with a servo valve runs the plant's _valve twin; default: reduced_lugre"
    )


def _designs_help() -> str:
    designs = manifest_section("designs")
    fits = "; ".join(f"{n} on {', '.join(d['plants'])}" for n, d in designs.items())
    return f"{fits}; or none (open loop, spool held); default: paper_reduced"


def _add_simulate_options(p: argparse.ArgumentParser) -> None:
    """The options of ``simulate``: what is run, the reference, the uncertainty, how."""
    p.add_argument("--plant", default="reduced_lugre", help=_plants_help())
    p.add_argument("--design", default="paper_reduced", help=_designs_help())
    p.add_argument("--t-end", type=scenario_args.positive, default=3.0, help="simulated time, s")
    p.add_argument("--reference", choices=("step", "ramp", "sine"), default="step",
                   help="the reference: a filtered step, a ramp then hold, a sine (default: "
                        "step; options below, each for the references that take it)")  # fmt: skip
    ref = p.add_argument_group("reference options (default: the signal's own)")
    for flag, what in REFERENCE_FLAGS.items():
        ref.add_argument(f"--{flag}", type=float, default=None,
                         help=f"{what} (default: {REFERENCE_DEFAULTS[flag]})")  # fmt: skip
    p.add_argument("--leakage", type=float, default=None,
                   help="one run with the plant's leakage c_i off nominal by this fraction "
                        "(0.1 is +10 %%; default: nominal, the paper's three cases)")  # fmt: skip
    p.add_argument("--friction", type=float, default=None,
                   help="one run with the plant's Coulomb friction C_i off nominal by this "
                        "fraction (default: nominal)")  # fmt: skip
    p.add_argument("--no-adapt", action="store_true",
                   help="freeze the adaptive estimates (needs --leakage or --friction for the "
                        "paper's own case)")  # fmt: skip
    p.add_argument("--gain", action="append", default=[], metavar="NAME=VALUE",
                   help="a design constant (repeatable), e.g. --gain L1=60; names are checked "
                        "against the design's (default: the emitted, or the scenario's gain "
                        "rule's)")  # fmt: skip
    p.add_argument("--spool-limit", type=scenario_args.positive, default=None, metavar="M",
                   help="saturate the spool the plant sees at +-M m (the valve's stroke; "
                        "default: none, the paper's model)")  # fmt: skip
    p.add_argument(
        "--method",
        default="LSODA",
        help="the continuous loop's integrator: LSODA, Radau, BDF or cvodes",
    )
    p.add_argument("--backend", choices=BACKEND_NAMES, default="auto",
                   help="which loop integrates the run (nhm_sym.sim.backends; default auto: "
                        "the fastest that gives the Python loop's answer)")  # fmt: skip
    p.add_argument("--sil", nargs="?", const="double", choices=("double", "float"), default=None,
                   help="software in the loop: the design's compiled C controller (this real) "
                        "on its own plant under a sampled scenario (default: --scenario rig), "
                        "checked sample by sample against its CasADi reference; friction "
                        "+20 %% and leakage +10 %% unless given (the targets' case); default: "
                        "off, double when given bare")  # fmt: skip
    p.add_argument("--csv", metavar="FILE", default=None,
                   help="write every signal to FILE (the paper's three cases: FILE's stem "
                        "with _1, _2, _3) and how it was run, gains in force included, to "
                        "FILE's .json; every path written is printed (default: none)")  # fmt: skip
    p.add_argument("--check-targets", action="store_true",
                   help="exit with status 4 (TARGETS_MISSED) if a run misses a target it is "
                        "judged by (a step: the rig's step targets if sampled, else the ideal "
                        "loop's) or ends before t_end at an end stop")  # fmt: skip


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
        formatter_class=DefaultsFormatter,
    )
    parser.add_argument("--version", action="version", version=f"%(prog)s {version()}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)

    p = sub.add_parser("derive", help="derive a design and print its table")
    designs = manifest_section("designs")
    families = sorted({d["family"] for d in designs.values()})
    p.add_argument(
        "--design",
        choices=[*designs, *(f for f in families if f not in designs)] or None,
        default="paper",
        help=f"a design ({', '.join(designs) or 'see the registry'}) or a family "
        f"({', '.join(families)}); a design's whole family is derived (default: paper)",
    )
    p.set_defaults(handler=cmd_derive)

    p = sub.add_parser("generate", help="generate CasADi and C code into DIR")
    p.add_argument("--out", metavar="DIR", default="generated", help="output directory")
    p.set_defaults(handler=cmd_generate)

    p = sub.add_parser("simulate", help="closed-loop simulation (default: the paper's three cases)")
    _add_simulate_options(p)
    scenario_args.add_scenario_arguments(p)
    scenario_args.add_rig_arguments(p)
    p.set_defaults(handler=cmd_simulate)

    p = sub.add_parser("rig-table", help="every design under each rig effect: CSV and markdown")
    p.add_argument("--out", metavar="DIR", default="build/rig-table",
                   help="output directory (make rig-table refreshes figures/)")  # fmt: skip
    p.set_defaults(handler=cmd_rig_table)

    p = sub.add_parser("figures", help="write the figures' data into DIR")
    p.add_argument("--out", metavar="DIR", default="build/figures",
                   help="output directory (make figures refreshes figures/)")  # fmt: skip
    p.set_defaults(handler=cmd_figures)

    add_sweep_command(sub)
    add_campaign_command(sub)

    p = sub.add_parser(
        "fmu", help="build FMI 2.0 FMUs of the plants (ME + CS) and the controllers (CS) into DIR"
    )
    p.add_argument("--out", metavar="DIR", default="build/fmu", help="output directory")
    p.add_argument(
        "--generated",
        metavar="DIR",
        default=None,
        help="generated code (default: the package's, nhm_sym._generated)",
    )
    p.add_argument(
        "--plant",
        action="append",
        default=None,
        help="one plant (repeatable; the names simulate takes, or the emitted "
        "function's; default: every plant, unless --design is given)",
    )
    p.add_argument("--design", action="append", default=None,
                   help="one design's controller (repeatable; default: every design's, "
                        "unless --plant is given)")  # fmt: skip
    p.add_argument("--cc", default="cc", help="C compiler (default: cc)")
    scenario_args.add_rig_arguments(p, params=False)
    p.set_defaults(handler=cmd_fmu)

    add_analyze_command(sub)
    add_targets_command(sub)
    add_rig_commands(sub)
    add_range_command(sub)

    p = sub.add_parser(
        "demo", help="generate, simulate the paper's case, write its figures, ideal vs rig summary"
    )
    p.add_argument("--out", metavar="DIR", default=None,
                   help="where the generated code and the figures go (default: a new "
                        "temporary folder, printed; make demo: build/demo)")  # fmt: skip
    p.set_defaults(handler=cmd_demo)

    for subparser in sub.choices.values():
        subparser.formatter_class = DefaultsFormatter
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
    except UsageError as exc:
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

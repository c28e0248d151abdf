"""The command line's ``simulate`` (and ``simulate --sil``): the options checked, refused
by the flag that asks what cannot be honoured, and the run made.

What the handlers call, and the exit statuses, are :mod:`nhm_sym.reporting.commands`'.
"""

from __future__ import annotations

import argparse
import contextlib
import importlib
import pathlib
import sys
from collections.abc import Iterator, Sequence
from typing import Any

from . import commands
from .commands import PROG, REFERENCE_FLAGS, RUN_FAILED, UsageError
from .rig import physical_gain_refusal

__all__ = ["RUN_ERRORS_BY_FLAG", "cmd_sil", "cmd_simulate"]


def _gains(pairs: Sequence[str]) -> dict[str, float]:
    """``NAME=VALUE`` pairs as a mapping; the names are checked by the run (by the design)."""
    out: dict[str, float] = {}
    for pair in pairs:
        name, sep, value = pair.partition("=")
        if not sep or not name:
            raise UsageError(f"--gain {pair!r}: expected NAME=VALUE, e.g. --gain L1=60")
        try:
            out[name.strip()] = float(value)
        except ValueError:
            raise UsageError(f"--gain {pair!r}: {value!r} is not a number") from None
        refusal = physical_gain_refusal(name.strip())
        if refusal:
            raise UsageError(f"--gain {pair!r}: {refusal}")
    return out


def _refuse_ignored(args: argparse.Namespace) -> None:
    """Options that would be ignored by what was asked for are refused, naming why."""
    open_loop = args.design == "none"
    if open_loop and args.gain:
        raise UsageError("--gain needs a design: the open loop (--design none) has no gains")
    if open_loop and args.no_adapt:
        raise UsageError("--no-adapt needs a design: the open loop (--design none) adapts nothing")
    one_run = args.leakage is not None or args.friction is not None
    paper = args.plant == "reduced_lugre" and args.design == "paper_reduced"
    if args.no_adapt and paper and not one_run:
        raise UsageError(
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
        raise UsageError("--sil and --rig/--param: the software-in-the-loop run compiles the "
                     "packaged C (the paper's rig); a rig file's C is its bundle, nhm-sym "
                     "generate --rig FILE")  # fmt: skip
    if args.sil is not None:
        return cmd_sil(args)
    sim = importlib.import_module("nhm_sym.sim")
    simulate = importlib.import_module("nhm_sym.reporting.simulate")
    preset = str(args.scenario)
    options = commands.scenario_options_from_args(args, sim.SCENARIOS[preset].sampled)
    options.pop("preset")
    scenario = commands.replaced_scenario(
        sim.SCENARIOS[preset], t_end=float(args.t_end), method=args.method,
        spool_limit=args.spool_limit, **options,
    )  # fmt: skip
    reference = simulate.build_reference(
        args.reference, **{k: getattr(args, k) for k in REFERENCE_FLAGS}
    )
    rig, params = commands.rig_from_args(args)
    _refuse_overflowing(reference, float(args.t_end), args)
    _refuse_outside_stroke(reference, float(args.t_end), args, rig, params)
    if args.check_targets and args.reference != "step":
        raise UsageError(f"--check-targets judges a step (the targets'), not --reference "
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
    return commands.targets_status(args.check_targets, report.missed)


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


def _simulate(args: argparse.Namespace, reference: Any, scenario: Any, preset: str,
              rig: Any, params: Any) -> Any:  # fmt: skip
    return commands.load("simulate")(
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
        raise UsageError(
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
    refusal = simulate.stroke_refusal(reference, t_end, params,
                                      None if rig is None else args.rig)  # fmt: skip
    if refusal is not None:
        given = [f"--{k} {getattr(args, k):g}" for k in ("amplitude", "initial", "offset")
                 if getattr(args, k) is not None]  # fmt: skip
        raise UsageError(f"{' '.join(given) or '--reference ' + args.reference}: {refusal}")


def cmd_sil(args: argparse.Namespace) -> int:
    """``simulate --sil``: the design's C controller on the rig (a sampled scenario; the
    ``rig`` preset unless one is given), checked against its reference; 3 if it failed."""
    sim = importlib.import_module("nhm_sym.sim")
    sil = importlib.import_module("nhm_sym.reporting.sil")
    if args.design == "none" or args.reference != "step" or args.no_adapt:
        raise UsageError("--sil runs a design's controller to a step (--reference step, adaptive)")
    options = commands.scenario_options_from_args(args, True)
    preset = options.pop("preset")
    base = sim.SCENARIOS["rig" if preset == "ideal" and "control_rate" not in options else preset]
    scenario = commands.replaced_scenario(base, t_end=float(args.t_end), **options)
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
    return commands.targets_status(args.check_targets, [f"{args.design}: {m}" for m in missed])

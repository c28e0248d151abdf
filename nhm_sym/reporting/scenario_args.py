"""The command line's rig-scenario options, in one place: ``--scenario`` and its overrides.

Pure argparse (no CasADi, no sympy), so ``nhm-sym --help`` stays fast: the options become
a plain mapping of :class:`nhm_sym.sim.Scenario` fields that the run side applies
(:func:`nhm_sym.reporting.simulate.simulate_report`).
"""

from __future__ import annotations

import argparse
import math
from typing import Any

__all__ = [
    "INTERVAL_NAMES",
    "RIG_LOOP",
    "RIG_SETS",
    "SAMPLED_ONLY",
    "ScenarioChoice",
    "count",
    "positive",
    "SCENARIO_NAMES",
    "VELOCITY_NAMES",
    "add_rig_arguments",
    "add_scenario_arguments",
    "rig_options",
    "scenario_options",
]

SCENARIO_NAMES: tuple[str, ...] = ("ideal", "rig")
"""The presets of :data:`nhm_sym.sim.SCENARIOS` (a test keeps the two lists equal)."""
VELOCITY_NAMES: tuple[str, ...] = ("difference", "filtered", "observer")
"""The methods of :data:`nhm_sym.sim.scenario.VELOCITY_METHODS` (a test keeps them equal)."""
INTERVAL_NAMES: tuple[str, ...] = ("cvodes", "ros2")
"""The plant intervals of :data:`nhm_sym.sim.scenario.INTERVAL_INTEGRATORS` (a test keeps
them equal)."""


def positive(text: str) -> float:
    """An argparse type: a finite number > 0 (argparse names the flag in its error)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not (value > 0 and value < float("inf")):
        raise argparse.ArgumentTypeError(f"{text} must be a finite number > 0")
    return value


def count(text: str) -> int:
    """An argparse type: a whole number >= 0."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"{text} must be a whole number >= 0")
    return value


SAMPLED_ONLY: tuple[str, ...] = ("delay_samples", "seed", "velocity", "velocity_bandwidth",
                                 "fixed_step")  # fmt: skip
"""The overrides that only a sampled loop reads: refused, naming the flag, under a
continuous preset without ``--sample-rate``."""


class ScenarioChoice(argparse.Action):
    """``--scenario NAME`` that also records it was given (``scenario_given``): with a rig
    file, a scenario left at its default is the rig file's loop, one given other than
    ``rig`` is refused (:func:`rig_options`) instead of silently laid under the file's."""

    def __call__(self, parser: argparse.ArgumentParser, namespace: argparse.Namespace,
                 values: Any, option_string: str | None = None) -> None:  # fmt: skip
        setattr(namespace, self.dest, values)
        namespace.scenario_given = True


def add_scenario_arguments(parser: argparse.ArgumentParser, default: str = "ideal") -> None:
    """``--scenario`` (preset ``default`` unless given) and the rig overrides on ``parser``."""
    g = parser.add_argument_group("rig scenario")
    g.add_argument("--scenario", choices=SCENARIO_NAMES, default=default, action=ScenarioChoice,
                   help="ideal: the paper's continuous loop; rig: 1 kHz, 1 sample delay, "
                        f"80 Hz valve, sensor noise (default: {default})")  # fmt: skip
    g.add_argument("--sample-rate", type=positive, default=None, metavar="HZ",
                   help="controller sample rate with zero-order hold (default: the "
                        "scenario's; ideal: continuous)")  # fmt: skip
    g.add_argument(
        "--delay-samples",
        type=count,
        default=None,
        metavar="N",
        help="measurement delay in controller samples (default: the scenario's)",
    )
    g.add_argument("--valve-bandwidth", type=positive, default=None, metavar="HZ",
                   help="servo valve: a 2nd-order lag of this bandwidth, damping 0.7 "
                        "(default: the scenario's; ideal: no valve)")  # fmt: skip
    g.add_argument("--no-valve", action="store_true", help="spool follows its command instantly")
    g.add_argument("--no-noise", action="store_true",
                   help="exact sensors (no noise, no quantization; velocities still differenced "
                        "if not measured)")  # fmt: skip
    g.add_argument("--seed", type=count, default=None,
                   help="seed of the sensor noise (default: the scenario's)")  # fmt: skip
    g.add_argument("--velocity", choices=VELOCITY_NAMES, default=None,
                   help="an unmeasured velocity: backward difference of the position (default), "
                        "that difference filtered, or the model-based observer on positions "
                        "and pressures")  # fmt: skip
    g.add_argument("--velocity-bandwidth", type=positive, default=None, metavar="HZ",
                   help="corner of the filter / bandwidth of the observer (default: 5 %% of "
                        "the sample rate)")  # fmt: skip
    g.add_argument("--interval", choices=INTERVAL_NAMES, default=None,
                   help="how the plant is integrated between samples: cvodes (variable "
                        "step, the default) or ros2 (fixed-step Rosenbrock, faster)")  # fmt: skip
    g.add_argument("--fixed-step", type=positive, default=None, metavar="S",
                   help="longest ros2 step, s (default: sim.scenario.FIXED_STEP)")  # fmt: skip


FLAGS: dict[str, str] = {
    "control_rate": "--sample-rate", "delay_samples": "--delay-samples", "seed": "--seed",
    "velocity": "--velocity", "velocity_bandwidth": "--velocity-bandwidth",
    "interval_integrator": "--interval", "fixed_step": "--fixed-step",
    "valve_bandwidth": "--valve-bandwidth",
}  # fmt: skip
"""Each scenario field the options set, by the flag that sets it."""


def scenario_options(args: argparse.Namespace, sampled: bool | None = None) -> dict[str, Any]:
    """``{"preset": name, field: value, ...}``: the overrides the arguments set.

    ``sampled``: whether the preset's loop is sampled (``--sample-rate`` makes any loop
    sampled). If it is not, an override only a sampled loop reads is refused with a
    ``ValueError`` naming its flag. ``--velocity`` estimates velocities that are not
    measured, so it also sets ``velocity_sensors=False``.
    """
    out: dict[str, Any] = {"preset": args.scenario}
    if args.sample_rate is not None:
        out["control_rate"] = args.sample_rate
    if args.delay_samples is not None:
        out["delay_samples"] = args.delay_samples
    if args.seed is not None:
        out["seed"] = args.seed
    if args.velocity is not None:
        out.update(velocity=args.velocity, velocity_sensors=False)
    if args.velocity_bandwidth is not None:
        out["velocity_bandwidth"] = args.velocity_bandwidth
    if args.interval is not None:
        out["interval_integrator"] = args.interval
    if args.fixed_step is not None:
        out["fixed_step"] = args.fixed_step
    if args.no_noise:
        out.update(position_noise=0.0, position_resolution=0.0, pressure_noise=0.0,
                   pressure_resolution=0.0)  # fmt: skip
    if args.no_valve:
        out.update(valve=False, valve_bandwidth=None, valve_damping=None)
    elif args.valve_bandwidth is not None:
        out.update(valve=True, valve_bandwidth=args.valve_bandwidth)
    continuous = sampled is False and "control_rate" not in out
    needs = [FLAGS[k] for k in SAMPLED_ONLY if k in out]
    needs += ["--interval ros2"] if out.get("interval_integrator") == "ros2" else []
    if continuous and needs:
        raise ValueError(
            f"{', '.join(needs)}: only a sampled loop reads {'it' if len(needs) == 1 else 'them'}; "
            f"--scenario {args.scenario} is continuous: add --scenario rig or --sample-rate HZ"
        )
    return out


RIG_SETS: dict[str, tuple[str, str]] = {
    "sample_rate": ("--sample-rate", "[sampling] rate_Hz"),
    "delay_samples": ("--delay-samples", "[sampling] delay_samples"),
    "valve_bandwidth": ("--valve-bandwidth", "[valve] bandwidth_Hz"),
    "no_valve": ("--no-valve", "[valve]"),
    "no_noise": ("--no-noise", "[sensors]"),
}
"""The scenario options a rig file sets itself (argparse dest -> the flag, the file's key):
with ``--rig`` they are refused, not silently overridden by the file."""


RIG_LOOP = "its rate, delay, sensors and valve make the loop"
"""What ``--rig``'s help says the file's sampling, sensors and valve do, unless a command
says otherwise (``range``: they are its axes' defaults)."""


def add_rig_arguments(parser: argparse.ArgumentParser, params: bool = True,
                      loop: str = RIG_LOOP) -> None:  # fmt: skip
    """``--rig FILE`` (and with ``params``, ``--param NAME=VALUE``) on ``parser``: the one
    way every command is told which rig it runs on (:func:`rig_options` reads them);
    ``loop``: what the help says the file's sampling, sensors and valve do."""
    g = parser.add_argument_group("rig file")
    g.add_argument("--rig", metavar="FILE", default=None,
                   help="a rig file (docs/your_rig.md): its physical parameters reach the "
                        f"plant and the law together, {loop} (default: the paper's rig, "
                        "Table II)")  # fmt: skip
    if params:
        g.add_argument("--param", metavar="NAME=VALUE", action="append", default=[],
                       help="a physical parameter by its Parameters name, SI (ps=1.2e7), for "
                            "the plant and the law together, over the rig file's "
                            "(repeatable; default: none)")  # fmt: skip


def rig_options(args: argparse.Namespace) -> tuple[Any, Any]:
    """``(rig, params)`` from :func:`add_rig_arguments`' options: the rig file read
    (:func:`nhm_sym.load_rig`) with every ``--param`` over it, or without ``--rig`` the
    ``--param`` values over Table II as a ``Parameters`` (None, None: neither given). A bad
    pair is a ``ValueError`` naming it; a bad file or parameter the package's error."""
    if args.rig is not None:
        given = getattr(args, "scenario_given", False)
        if given and args.scenario not in (None, "rig"):
            raise ValueError(
                f"--scenario {args.scenario} and --rig {args.rig}: a rig file describes a "
                "sampled rig (its rate, delay, sensors and valve make the loop); drop "
                f"--scenario {args.scenario}, or --rig"
            )
        for dest, (flag, key) in RIG_SETS.items():
            if getattr(args, dest, None) not in (None, False):
                raise ValueError(f"{flag}: the rig file {args.rig} sets it ({key}); change it "
                                 "there, or drop --rig")  # fmt: skip
    pairs: dict[str, float] = {}
    for pair in getattr(args, "param", None) or ():
        name, sep, value = pair.partition("=")
        try:
            number = float(value)
        except ValueError:
            number = math.nan
        if not sep or not name.strip() or not math.isfinite(number):
            raise ValueError(f"--param {pair!r}: expected NAME=VALUE with a number, e.g. "
                             "--param ps=1.2e7")  # fmt: skip
        pairs[name.strip()] = number
    from ..errors import ParameterError
    from ..rig import Rig, load_rig

    rig = None if args.rig is None else load_rig(args.rig)
    if not pairs:
        return rig, None
    try:  # names and values checked as a rig file's would be
        with_pairs = (rig or Rig()).with_params(pairs)
    except ParameterError as exc:
        raise ValueError(f"--param {' '.join(args.param)}: {exc}") from None
    if rig is not None:
        return with_pairs, None
    # the pairs and the friction and leakage intervals they move (the law's nominal values)
    return None, with_pairs.params

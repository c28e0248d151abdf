"""The command line's rig-scenario options, in one place: ``--scenario`` and its overrides.

Pure argparse (no CasADi, no sympy), so ``nhm-sym --help`` stays fast: the options become
a plain mapping of :class:`nhm_sym.sim.Scenario` fields that the run side applies
(:func:`nhm_sym.reporting.simulate.simulate_report`).
"""

from __future__ import annotations

import argparse
from typing import Any

__all__ = [
    "INTERVAL_NAMES",
    "SCENARIO_NAMES",
    "VELOCITY_NAMES",
    "add_scenario_arguments",
    "scenario_options",
]

SCENARIO_NAMES: tuple[str, ...] = ("ideal", "rig")
"""The presets of :data:`nhm_sym.sim.SCENARIOS` (a test keeps the two lists equal)."""
VELOCITY_NAMES: tuple[str, ...] = ("difference", "filtered", "observer")
"""The methods of :data:`nhm_sym.sim.scenario.VELOCITY_METHODS` (a test keeps them equal)."""
INTERVAL_NAMES: tuple[str, ...] = ("cvodes", "ros2")
"""The plant intervals of :data:`nhm_sym.sim.scenario.INTERVAL_INTEGRATORS` (a test keeps
them equal)."""


def add_scenario_arguments(parser: argparse.ArgumentParser, default: str = "ideal") -> None:
    """``--scenario`` (preset ``default`` unless given) and the rig overrides on ``parser``."""
    g = parser.add_argument_group("rig scenario")
    g.add_argument("--scenario", choices=SCENARIO_NAMES, default=default,
                   help="ideal: the paper's continuous loop; rig: 1 kHz, 1 sample delay, "
                        f"80 Hz valve, sensor noise (default: {default})")  # fmt: skip
    g.add_argument("--sample-rate", type=float, default=None, metavar="HZ",
                   help="controller sample rate with zero-order hold")  # fmt: skip
    g.add_argument("--delay-samples", type=int, default=None, metavar="N",
                   help="measurement delay in controller samples")  # fmt: skip
    g.add_argument("--valve-bandwidth", type=float, default=None, metavar="HZ",
                   help="servo valve: a 2nd-order lag of this bandwidth, damping 0.7")  # fmt: skip
    g.add_argument("--no-valve", action="store_true", help="spool follows its command instantly")
    g.add_argument("--no-noise", action="store_true",
                   help="exact sensors (no noise, no quantization; velocities still differenced "
                        "if not measured)")  # fmt: skip
    g.add_argument("--seed", type=int, default=None, help="seed of the sensor noise")
    g.add_argument("--velocity", choices=VELOCITY_NAMES, default=None,
                   help="an unmeasured velocity: backward difference of the position (default), "
                        "that difference filtered, or the model-based observer on positions "
                        "and pressures")  # fmt: skip
    g.add_argument("--velocity-bandwidth", type=float, default=None, metavar="HZ",
                   help="corner of the filter / bandwidth of the observer (default: 5 %% of "
                        "the sample rate)")  # fmt: skip
    g.add_argument("--interval", choices=INTERVAL_NAMES, default=None,
                   help="how the plant is integrated between samples: cvodes (variable "
                        "step, the default) or ros2 (fixed-step Rosenbrock, faster)")  # fmt: skip
    g.add_argument("--fixed-step", type=float, default=None, metavar="S",
                   help="longest ros2 step, s (default: sim.scenario.FIXED_STEP)")  # fmt: skip


def scenario_options(args: argparse.Namespace) -> dict[str, Any]:
    """``{"preset": name, field: value, ...}``: the overrides the arguments set."""
    out: dict[str, Any] = {"preset": args.scenario}
    if args.sample_rate is not None:
        out["control_rate"] = args.sample_rate
    if args.delay_samples is not None:
        out["delay_samples"] = args.delay_samples
    if args.seed is not None:
        out["seed"] = args.seed
    if args.velocity is not None:
        out["velocity"] = args.velocity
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
    return out

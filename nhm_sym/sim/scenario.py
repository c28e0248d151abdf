"""How a closed loop is run: duration, output grid, solver and its tolerance, valve stroke,
and the rig around it (sampled control, delay, sensors, servo valves).

What is simulated (plant, design, reference, uncertainty, gains, start) is given to
:func:`nhm_sym.sim.simulate` itself; a :class:`Scenario` says how. :data:`SCENARIOS`
holds the named presets: ``ideal`` (the paper's continuous loop) and ``rig`` (issue 11's
test rig).
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass

import numpy as np
from tqdm import tqdm

from ..errors import ParameterError
from ..units import BAR
from .arguments import real
from .events import ATOL_BY_UNIT, DEFAULT_RTOL

__all__ = [
    "DEFAULT_OUTPUT_STEP",
    "FIXED_STEP",
    "INTERVAL_INTEGRATORS",
    "MAX_STEPS",
    "MAX_VALVE_BANDWIDTH",
    "METHODS",
    "PROGRESS_DELAY",
    "RIG_POSITION_NOISE",
    "RIG_POSITION_RESOLUTION",
    "RIG_PRESSURE_NOISE",
    "RIG_CONTROL_RATE",
    "RIG_VALVE_BANDWIDTH",
    "RIG_VALVE_DAMPING",
    "SCENARIOS",
    "VELOCITY_METHODS",
    "Scenario",
    "output_grid",
    "progress_bar",
]

METHODS: tuple[str, ...] = ("LSODA", "Radau", "BDF", "cvodes")
"""Integrators: the ``solve_ivp`` methods for stiff systems, and CasADi's CVODES."""

DEFAULT_OUTPUT_STEP = 1e-3
"""s. Output grid of the result: 1 kHz, 50 samples per 1/L = 50 ms of the paper's gains."""

PROGRESS_DELAY = 1.0
"""s of wall time before the progress bar appears: short runs stay quiet."""

RIG_CONTROL_RATE = 1000.0
"""Hz: the rig's controller sample rate (issue 11), a common rate of hydraulic rig controllers."""
RIG_VALVE_BANDWIDTH = 80.0
"""Hz: the rig's servo valve (issue 11), an industrial proportional/servo valve class."""
RIG_VALVE_DAMPING = 0.7
"""The rig valve's damping ratio, the usual second-order fit of a servo valve's response."""


RIG_POSITION_NOISE = 1e-6
"""m RMS: an encoder or LVDT of about 1 um (issue 11's rig preset)."""
RIG_POSITION_RESOLUTION = 1e-6
"""m: 1 um resolution of the same position sensors."""
RIG_PRESSURE_NOISE = 0.2 * BAR
"""Pa RMS: a pressure transducer's noise, a few tenths of a percent of its full scale."""


FIXED_STEP = 1.25e-4
"""s: the longest ROS2 step of ``interval_integrator="ros2"`` (8 per sample at 1 kHz). Its error on
the rig designs' target case is far below the sensors' noise and resolution (the tests
state the agreement with the CVODES interval it stands in for)."""

INTERVAL_INTEGRATORS: tuple[str, ...] = ("cvodes", "ros2")
"""How the sampled loop integrates the plant over a sample: CVODES (variable step, the
per-state tolerances) or ROS2 (fixed step, :mod:`nhm_sym.sim.sampled.rosenbrock`)."""

MAX_STEPS = 10**7
"""The most steps a run takes: output points of a continuous run, controller samples of a
sampled one, and ROS2 steps of its plant. A run's result holds some thirty float64 a row,
so 10^7 rows are gigabytes and hours of stepping; far past them CasADi's step count (a C
int) and numpy's arrays overflow. A finite but absurd rate, duration or step is refused
by this bound, naming the field, instead of failing deep in the loop."""

MAX_VALVE_BANDWIDTH = 1e6
"""Hz: the fastest valve a scenario takes, a thousand times the fastest servo valves
(some kilohertz). A spool that follows its command at once is ``valve=False``; far past
this bound the valve's stiffness ``(2 pi f)^2`` overflows a double."""

VELOCITY_METHODS: tuple[str, ...] = ("difference", "filtered", "observer")
"""How a sampled controller gets an unmeasured velocity (:mod:`nhm_sym.sim.sampled.velocity`)."""


@dataclass(frozen=True)
class Scenario:
    """How the loop is run; every field is checked on construction.

    ``t_end``: s, > 0. ``output_step``: s, spacing of the output grid (a continuous run's
    samples, not a control period), <= ``t_end``.
    ``method``: one of :data:`METHODS`. ``rtol``: relative tolerance in (0, 1); the
    absolute ones are per state (:data:`nhm_sym.sim.events.ATOL_BY_UNIT`).
    ``jacobian``: give the implicit solvers the exact CasADi Jacobian (else they
    difference). ``spool_limit``: m, > 0, the valve's stroke: the spool the plant sees
    is saturated at +-spool_limit (``Parameters.xv_max`` is 1 mm); None is the paper's
    model, no limit. ``progress``: a progress bar after :data:`PROGRESS_DELAY` s of wall
    time; None shows it on a TTY.

    The rig (a ``control_rate`` makes the loop sampled, :mod:`nhm_sym.sim.sampled.loop`):
    ``control_rate``: Hz, > 0, the controller's sample rate, its outputs held between
    samples (zero-order hold); None is the continuous loop. ``delay_samples``: controller
    samples >= 0 of measurement/computation latency. ``position_noise``/
    ``position_resolution``: m, the RMS of
    the white noise on every position reading (mass and pistons) and its quantization
    step; ``pressure_noise``/``pressure_resolution``: Pa, the same for the chamber pressures.
    ``velocity_sensors``: False measures no velocity: the controller gets the backward
    difference of the measured position instead, or what ``velocity`` says: one of
    :data:`VELOCITY_METHODS`, ``"difference"`` (the default), ``"filtered"`` (that
    difference low-passed at ``velocity_bandwidth`` Hz) or ``"observer"`` (the emitted
    model-based observer of bandwidth ``velocity_bandwidth`` Hz, on the measured positions
    and pressures; its update refuses ``2 pi bandwidth / rate >= 2``);
    ``velocity_bandwidth`` None is :func:`nhm_sym.sim.sampled.velocity.default_bandwidth` of the
    rate. ``seed``: of the noise, >= 0. ``interval_integrator``: one of
    :data:`INTERVAL_INTEGRATORS`, how the
    plant is integrated over a sample: ``"cvodes"`` at ``rtol`` (the default) or
    ``"ros2"``, the fixed-step Rosenbrock method with steps of at most ``fixed_step`` s
    (> 0; one step a sample if longer), the campaigns' fast loop. A sampled
    run's output grid is its controller's samples (``output_step`` is not used).
    ``valve``: the plant's spools are second-order lags of the commands with the hard stop
    (the ``*_valve`` plants), of ``valve_bandwidth`` Hz and ``valve_damping`` (None: the
    parameters' ``f_v``, ``zeta_v``); also in a continuous loop, where the stop is the
    plant's rate clamp alone (the impact rule is the sampled loop's: a spool carried into
    the stop in a continuous run sheds its rate through the valve's damping instead).
    """

    t_end: float = 3.0
    output_step: float = DEFAULT_OUTPUT_STEP
    method: str = "LSODA"
    rtol: float = DEFAULT_RTOL
    jacobian: bool = True
    spool_limit: float | None = None
    progress: bool | None = None
    control_rate: float | None = None
    delay_samples: int = 0
    position_noise: float = 0.0
    position_resolution: float = 0.0
    pressure_noise: float = 0.0
    pressure_resolution: float = 0.0
    velocity_sensors: bool = True
    seed: int = 0
    valve: bool = False
    valve_bandwidth: float | None = None
    valve_damping: float | None = None
    velocity: str = "difference"
    velocity_bandwidth: float | None = None
    interval_integrator: str = "cvodes"
    fixed_step: float = FIXED_STEP

    @property
    def sampled(self) -> bool:
        """Whether the controller is sampled (a ``control_rate`` is set)."""
        return self.control_rate is not None

    def __post_init__(self) -> None:
        if self.method not in METHODS:
            raise ParameterError(f"unknown method {self.method!r}; known: {list(METHODS)}")
        t_end = real("t_end", self.t_end, 0.0)
        rtol = real("rtol", self.rtol, 0.0)
        if not rtol < 1:
            raise ParameterError(f"rtol = {rtol!r} must be < 1")
        output_step = real("output_step", self.output_step, 0.0)
        if output_step > t_end:
            raise ParameterError(
                f"output_step = {output_step!r} s is longer than t_end = {t_end!r} s"
            )
        if self.spool_limit is not None:
            limit = real("spool_limit", self.spool_limit, 0.0)
            if limit < ATOL_BY_UNIT["m"]:
                raise ParameterError(
                    f"spool_limit = {limit!r} m is below the {ATOL_BY_UNIT['m']:g} m a length "
                    "is resolved to (sim.events.ATOL_BY_UNIT): a closed valve to the "
                    "integrator, which crawls on it"
                )
        if self.control_rate is None and t_end / output_step > MAX_STEPS:
            raise ParameterError(
                f"t_end = {t_end!r} s at output_step = {output_step!r} s is more than "
                f"{MAX_STEPS:.0e} output points (sim.scenario.MAX_STEPS)"
            )
        self._check_rig()

    def _check_rig(self) -> None:
        if self.control_rate is not None:
            rate = real("control_rate", self.control_rate, 0.0)
            if rate * self.t_end < 4:
                raise ParameterError(
                    f"control_rate = {rate!r} Hz gives fewer than 4 samples in t_end = "
                    f"{self.t_end!r} s"
                )
            if rate * self.t_end > MAX_STEPS:
                raise ParameterError(
                    f"control_rate = {rate!r} Hz gives more than {MAX_STEPS:.0e} samples in "
                    f"t_end = {self.t_end!r} s (sim.scenario.MAX_STEPS)"
                )
        for name in ("delay_samples", "seed"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 0:
                raise ParameterError(f"{name} = {v!r} must be an integer >= 0")
        if self.control_rate is not None and self.delay_samples > self.control_rate * self.t_end:
            raise ParameterError(
                f"delay_samples = {self.delay_samples!r} is more than the run's "
                f"{self.control_rate * self.t_end:g} samples (control_rate = "
                f"{self.control_rate!r} Hz, t_end = {self.t_end!r} s): no measurement would "
                "reach the controller"
            )
        for name in ("position_noise", "position_resolution", "pressure_noise",
                     "pressure_resolution"):  # fmt: skip
            real(name, getattr(self, name), 0.0, lo_open=False)
        rig = (
            self.delay_samples,
            self.position_noise,
            self.position_resolution,
            self.pressure_noise,
            self.pressure_resolution,
            not self.velocity_sensors,
        )
        if self.control_rate is None and any(rig):
            raise ParameterError(
                "delay_samples, sensor noise, quantization and velocity_sensors=False need a "
                "sampled "
                "controller: set control_rate (Hz)"
            )
        if self.valve_bandwidth is not None:
            bandwidth = real("valve_bandwidth", self.valve_bandwidth, 0.0)
            if bandwidth > MAX_VALVE_BANDWIDTH:
                raise ParameterError(
                    f"valve_bandwidth = {bandwidth!r} Hz is above {MAX_VALVE_BANDWIDTH:g} Hz "
                    "(sim.scenario.MAX_VALVE_BANDWIDTH): no valve is that fast; an instant "
                    "spool is valve=False"
                )
        if self.valve_damping is not None:
            real("valve_damping", self.valve_damping, 0.0)
        if not self.valve and (self.valve_bandwidth, self.valve_damping) != (None, None):
            raise ParameterError("valve_bandwidth and valve_damping need valve=True")
        self._check_velocity()
        self._check_interval()

    def _check_interval(self) -> None:
        if self.interval_integrator not in INTERVAL_INTEGRATORS:
            raise ParameterError(f"interval_integrator = {self.interval_integrator!r}; known: "
                                 f"{list(INTERVAL_INTEGRATORS)}")  # fmt: skip
        step = real("fixed_step", self.fixed_step, 0.0)
        if self.interval_integrator == "ros2" and self.control_rate is None:
            raise ParameterError(
                "interval_integrator = 'ros2' integrates a sampled loop: set control_rate"
            )
        if self.interval_integrator == "ros2":
            # one step a sample at least (a step longer than the sample is cut to it)
            steps = self.t_end * max(1.0 / step, float(self.control_rate or 0.0))
            if steps > MAX_STEPS:
                raise ParameterError(
                    f"fixed_step = {step!r} s makes more than {MAX_STEPS:.0e} ROS2 steps in "
                    f"t_end = {self.t_end!r} s (sim.scenario.MAX_STEPS)"
                )

    def _check_velocity(self) -> None:
        if self.velocity not in VELOCITY_METHODS:
            raise ParameterError(f"velocity = {self.velocity!r}; known: {list(VELOCITY_METHODS)}")
        if self.velocity != "difference" and self.velocity_sensors:
            raise ParameterError(
                f"velocity = {self.velocity!r} estimates unmeasured velocities: it needs "
                "velocity_sensors=False (and a control_rate)"
            )
        if self.velocity_bandwidth is not None:
            bw = real("velocity_bandwidth", self.velocity_bandwidth, 0.0)
            if self.velocity == "difference":
                raise ParameterError("velocity_bandwidth needs velocity='filtered' or 'observer'")
            assert self.control_rate is not None  # velocity_sensors=False needs a rate
            if not bw < 0.5 * self.control_rate:
                raise ParameterError(
                    f"velocity_bandwidth = {bw!r} Hz must be below half the control rate "
                    f"({0.5 * self.control_rate:g} Hz)"
                )


SCENARIOS: dict[str, Scenario] = {
    "ideal": Scenario(),
    "rig": Scenario(
        control_rate=RIG_CONTROL_RATE, delay_samples=1,
        position_noise=RIG_POSITION_NOISE, position_resolution=RIG_POSITION_RESOLUTION,
        pressure_noise=RIG_PRESSURE_NOISE, velocity_sensors=False,
        valve=True, valve_bandwidth=RIG_VALVE_BANDWIDTH, valve_damping=RIG_VALVE_DAMPING,
    ),
}  # fmt: skip
"""Named presets. ``ideal``: the paper's continuous-time loop, exact measurements, LSODA.
``rig``: issue 11's rig: 1 kHz, one sample of delay, an 80 Hz valve of damping 0.7,
positions at 1 um RMS noise and 1 um resolution, pressures at 0.2 bar RMS, no velocity
sensor."""


def output_grid(t_end: float, output_step: float) -> np.ndarray:
    """Output times ``0, dt, 2 dt, ...`` and ``t_end`` itself."""
    n = int(math.floor(t_end / output_step + 1e-9))
    grid = np.linspace(0.0, n * output_step, n + 1)
    return grid if grid[-1] >= t_end else np.append(grid, t_end)


def progress_bar(t_end: float, progress: bool | None) -> tqdm:
    """A bar of simulated time; ``disable=None`` makes tqdm show it only on a TTY."""
    return tqdm(total=t_end, unit="s", unit_scale=False, delay=PROGRESS_DELAY,
                disable=None if progress is None else not progress, leave=False,
                bar_format="{l_bar}{bar}| {n:.4g} of {total:.4g} s simulated [{elapsed}]",
                file=sys.stderr)  # fmt: skip

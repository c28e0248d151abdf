"""The sampled closed loop as one CasADi map from sample ``k`` to sample ``k + 1``.

One sample of the loop a rig runs: the controller reads what its sensors measured
``delay`` samples ago (velocities from a backward difference of the position where there
is no velocity sensor), computes the spool commands and the estimates' rates, the
commands are held over one sample (zero-order hold) while the plant (and its servo
valves) evolve, and the estimates advance by one forward-Euler step of their rates.

The map's state, in order: the plant's states (then ``xv_i, dxv_i`` per valve), the
estimates, and the sensor history, ``history`` blocks of the sensed elements, newest
first. The plant is integrated over the sample by CVODES in scaled coordinates, so the
map's Jacobian is the exact discretisation of the linearised plant with the held command.
With a valve, what is integrated is the emitted servo-valve twin of the plant (the
``*_valve`` plant the simulator runs, its spools' second-order lag and hard stop), at
the sampling's bandwidth and damping.

A rig :class:`~nhm_sym.sim.Scenario` enters through one adapter, :func:`sampling_of`, so
the analysis sees the scenario's rate, delay, valve and velocity source.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, replace

import casadi as ca
import numpy as np

from ..errors import DomainError, ParameterError
from ..manifest import (
    DesignInfo,
    FunctionInfo,
    designs,
    function_info,
    load_function,
    param_vector,
    plants,
)
from ..params import Parameters
from ..sim.sampled.interval import held_input_cvodes
from ..sim.scenario import Scenario

__all__ = [
    "INTEGRATOR_TOL",
    "ROLE_SCALES",
    "SampledLoop",
    "Sampling",
    "build",
    "sampling_of",
]

INTEGRATOR_TOL = 1e-12
"""CVODES' relative and absolute tolerance on the *scaled* states (each of order one):
tight enough that central differences of the one-step map (steps near 1e-6 of a state's
scale) see the map, not the integrator's error control."""

ROLE_SCALES = {"position": 1e-3, "piston": 1e-3, "velocity": 1e-2, "pressure": 1e6, "bristle": 1e-6}
"""A typical magnitude per state role (SI units): the integrator and the linear models
work on states divided by these, so a pressure (MPa) and a position (mm) weigh alike."""


@dataclass(frozen=True)
class Sampling:
    """How the controller runs: sample rate, latency, valve, velocity sensors.

    ``rate`` (Hz); ``delay``: whole samples between measuring and using a measurement;
    ``valve_bandwidth`` (Hz) and ``valve_damping``: the servo valve, the emitted
    ``*_valve`` plant's second-order lag ``xv'' = wv^2 (uc - xv) - 2 zeta wv xv'``,
    ``wv = 2 pi valve_bandwidth``, with its hard stop, or None for a spool that follows
    its command at once; ``velocity_sensors``: False to feed the law backward differences
    of the measured positions. A rig ``Scenario`` maps onto this by :func:`sampling_of`.
    """

    rate: float
    delay: int = 0
    valve_bandwidth: float | None = None
    valve_damping: float = 0.7
    velocity_sensors: bool = True

    def __post_init__(self) -> None:
        if not (isinstance(self.rate, (int, float)) and math.isfinite(self.rate)) or self.rate <= 0:
            raise DomainError(f"sample rate = {self.rate!r} Hz must be a finite number > 0")
        if isinstance(self.delay, bool) or not isinstance(self.delay, int) or self.delay < 0:
            raise DomainError(f"delay = {self.delay!r} must be a whole number of samples >= 0")
        fv = self.valve_bandwidth
        if fv is not None and (not math.isfinite(fv) or fv <= 0):
            raise DomainError(f"valve bandwidth = {fv!r} Hz must be a finite number > 0 or None")
        if not math.isfinite(self.valve_damping) or self.valve_damping <= 0:
            raise DomainError(f"valve damping = {self.valve_damping!r} must be finite and > 0")

    @property
    def period(self) -> float:
        return 1.0 / self.rate

    @property
    def history(self) -> int:
        """Past samples of the sensed elements the loop keeps (delay, plus one to difference)."""
        return self.delay + (0 if self.velocity_sensors else 1)


@dataclass(frozen=True)
class SampledLoop:
    """The one-step map ``s+ = step(s, w, r)`` of a design on a plant, and its parts.

    ``w`` is added to the held spool commands (zero in the loop; the break point of a loop
    margin); ``law(s, r)`` is the commands the controller sends; ``r`` is the reference
    and its derivatives as the law takes them. ``scale``: a typical magnitude per state.
    """

    design: str
    plant: str
    sampling: Sampling
    names: tuple[str, ...]
    units: tuple[str, ...]
    scale: np.ndarray
    commands: tuple[str, ...]
    n_plant: int
    n_estimates: int
    sensed: tuple[str, ...]
    step: ca.Function
    law: ca.Function
    plant_function: str
    """The emitted function integrated over a sample: the plant, or its ``*_valve`` twin."""
    plant_params: np.ndarray
    """Its parameter vector (the plant's actual parameters, the sampling's valve)."""

    @property
    def n_reference(self) -> int:
        return int(self.law.size1_in(1))


def sampling_of(scenario: Scenario, params: Parameters | None = None) -> Sampling:
    """The analysis' view of a sampled ``scenario``: its rate, delay, valve (bandwidth and
    damping, the parameters' ``f_v``/``zeta_v`` where the scenario leaves them unset) and
    velocity source. What a linearisation cannot hold is left out: the sensors' noise and
    quantization, the stroke's saturation.

    Raises
    ------
    ParameterError
        If ``scenario`` is continuous (no ``control_rate``): the map is of one sample.
    """
    if not isinstance(scenario, Scenario):
        raise ParameterError(f"sampling_of: expected a Scenario, got {scenario!r}")
    if scenario.control_rate is None:
        raise ParameterError(
            "the sampled-loop analysis needs a scenario with a control_rate; this one is "
            "continuous (e.g. 'ideal')"
        )
    p = params or Parameters()
    bandwidth = damping = None
    if scenario.valve:
        bandwidth = scenario.valve_bandwidth if scenario.valve_bandwidth is not None else p.f_v
        damping = scenario.valve_damping if scenario.valve_damping is not None else p.zeta_v
    base = Sampling(float(scenario.control_rate), scenario.delay_samples, bandwidth,
                    velocity_sensors=scenario.velocity_sensors)  # fmt: skip
    return base if damping is None else replace(base, valve_damping=damping)


def _plant_states(
    pinfo: FunctionInfo, s: Sampling, xv_max: float
) -> tuple[list[str], list[str], list[float]]:
    """Names, units and scales of the integrated function's state (``pinfo``: the plant,
    or its valve twin, whose spool and spool-rate states follow the plant's)."""
    port = pinfo.inputs[0]
    names, units = list(port.elements), list(port.units)
    wv = 2.0 * math.pi * (s.valve_bandwidth or 0.0)
    valve_scales = {"spool": xv_max, "spool_rate": wv * xv_max}
    scale = [valve_scales[r] if r in valve_scales else ROLE_SCALES[r] for r in port.roles]
    return names, units, scale


def _integrator(pinfo: FunctionInfo, pp: np.ndarray, s: Sampling, scale: np.ndarray) -> ca.Function:
    """CVODES over one sample of the emitted ``pinfo`` (the plant or its valve twin) with
    the command held, on scaled states."""
    opts = {
        "abstol": INTEGRATOR_TOL,
        "reltol": INTEGRATOR_TOL,
        "max_num_steps": 100000,
        "show_eval_warnings": False,
    }
    return held_input_cvodes(pinfo, "nhm_sample", opts, period=s.period, scale=scale,
                             params=pp, command_as_input=True)  # fmt: skip


def _velocity_source(pinfo: FunctionInfo, name: str) -> str:
    """The position or piston whose backward difference stands for velocity ``name``:
    the element before it in the plant's state (``x, v``; ``y1, v1``; ``y2, v2``)."""
    port = pinfo.inputs[0]
    i = port.elements.index(name)
    if i == 0 or port.roles[i - 1] not in ("position", "piston"):
        raise ParameterError(f"{pinfo.name}: no position precedes velocity {name!r}")
    return port.elements[i - 1]


def build(
    design: str,
    sampling: Sampling,
    plant: str | None = None,
    actual: Parameters | None = None,
    nominal: Parameters | None = None,
    gains: Mapping[str, float] | None = None,
) -> SampledLoop:
    """The sampled loop of ``design`` on ``plant`` (its first plant by default).

    ``actual``: the plant's parameters; ``nominal``: the law's (both default Table II).
    """
    nominal = nominal or Parameters()
    actual = actual or nominal
    d = _design(design)
    plant = plant or d.plants[0]
    pname = _plant_function(plant)
    pinfo, cinfo = function_info(pname), function_info(d.controller)
    # what is integrated: the plant, or with a valve its emitted servo-valve twin
    iinfo = pinfo
    if sampling.valve_bandwidth is not None:
        iinfo = function_info(_plant_function(plant + "_valve"))
        actual = replace(actual, f_v=sampling.valve_bandwidth, zeta_v=sampling.valve_damping)
    names, units, scale_l = _plant_states(iinfo, sampling, nominal.xv_max)
    n_a, n_x, n_u = len(names), pinfo.inputs[0].size, pinfo.inputs[1].size
    x_port, m_port = pinfo.inputs[0], cinfo.inputs[0]
    est = cinfo.input("dhat")
    differenced = _differenced(design, pinfo, m_port.elements, sampling.velocity_sensors)
    sensed = tuple(n for n in m_port.elements if n not in differenced)
    n_s = n_a + est.size + sampling.history * len(sensed)
    pc = param_vector(cinfo, nominal, gains)
    est_scale = _estimate_scales(d, cinfo, pc)
    hist_scale = [scale_l[x_port.elements.index(n)] for n in sensed] * sampling.history
    scale = np.array(scale_l + est_scale + hist_scale)
    s = ca.MX.sym("s", n_s)
    w = ca.MX.sym("w", n_u)
    r = ca.MX.sym("r", cinfo.input("r").size)
    x, dhat = s[:n_a], s[n_a : n_a + est.size]
    now = ca.vertcat(*[x[x_port.elements.index(n)] for n in sensed])
    k = len(sensed)
    blocks = [now] + [
        s[n_a + est.size + j * k : n_a + est.size + (j + 1) * k] for j in range(sampling.history)
    ]
    meas = _measurement(m_port.elements, sensed, differenced, blocks, sampling)
    u, dd, _ = load_function(cinfo.name)(meas, r, dhat, ca.DM(pc))
    pp = param_vector(iinfo, actual)
    phi = _integrator(iinfo, pp, sampling, scale[:n_a])
    x_next = phi(x0=x / ca.DM(scale[:n_a]), u=u + w)["xf"] * ca.DM(scale[:n_a])
    parts = [x_next, dhat + sampling.period * dd, *blocks[: sampling.history]]
    step = ca.Function(
        "nhm_sampled_step", [s, w, r], [ca.vertcat(*parts)], ["s", "w", "r"], ["s_next"]
    )
    law = ca.Function("nhm_sampled_law", [s, r], [u], ["s", "r"], ["u"])
    hist_names = [f"{n}[k-{j + 1}]" for j in range(sampling.history) for n in sensed]
    hist_units = [x_port.units[x_port.elements.index(n)] for n in sensed] * sampling.history
    return SampledLoop(
        design=design,
        plant=plant,
        sampling=sampling,
        names=tuple(names) + est.elements + tuple(hist_names),
        units=tuple(units) + est.units + tuple(hist_units),
        scale=scale,
        commands=cinfo.output("u").elements,
        n_plant=n_x,
        n_estimates=est.size,
        sensed=sensed,
        step=step,
        law=law,
        plant_function=iinfo.name,
        plant_params=pp,
    )


def _differenced(
    design: str, pinfo: FunctionInfo, measured: tuple[str, ...], velocity_sensors: bool
) -> dict[str, str]:
    """Velocity the law measures -> the position differenced for it (none with sensors)."""
    if velocity_sensors:
        return {}
    port = pinfo.inputs[0]
    out = {
        n: _velocity_source(pinfo, n)
        for n in measured
        if port.roles[port.elements.index(n)] == "velocity"
    }
    for n in out.values():
        if n not in measured:
            raise ParameterError(f"{design}: differences {n!r}, which the law does not measure")
    return out


def _measurement(
    measured: tuple[str, ...],
    sensed: tuple[str, ...],
    differenced: Mapping[str, str],
    blocks: list[ca.MX],
    s: Sampling,
) -> ca.MX:
    """What the law reads: the sensed block ``delay`` samples old, velocities without a
    sensor as the backward difference of that block and the one before it."""
    seen, before = blocks[s.delay], blocks[min(s.delay + 1, len(blocks) - 1)]
    out = []
    for n in measured:
        if n in differenced:
            j = sensed.index(differenced[n])
            out.append((seen[j] - before[j]) * s.rate)
        else:
            out.append(seen[sensed.index(n)])
    return ca.vertcat(*out)


def _estimate_scales(d: DesignInfo, cinfo: FunctionInfo, pc: np.ndarray) -> list[float]:
    """Each estimate's scale: the parameter bounding its projection, else 1 (the paper's
    bounds of ``|Delta|``, of no stated size)."""
    out = []
    for n in cinfo.input("dhat").elements:
        bound = d.estimate_bounds.get(n)
        value = float(pc[cinfo.params.elements.index(bound)]) if bound else 0.0
        out.append(abs(value) if value else 1.0)
    return out


def _design(name: str) -> DesignInfo:
    table = designs()
    if name not in table:
        raise ParameterError(f"unknown design {name!r}; the catalog has {sorted(table)}")
    return table[name]


def _plant_function(name: str) -> str:
    table = plants()
    if name not in table:
        raise ParameterError(f"unknown plant {name!r}; the catalog has {sorted(table)}")
    return table[name]

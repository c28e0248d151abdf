"""The one CasADi function of a sampled (rig) run: one sample of the Python sampled loop
(:mod:`nhm_sym.sim.sampled.loop`) written as CasADi expressions and chained over the run by
``Function.mapaccum``; the plant's interval (CVODES, or ROS2 as CasADi expressions) and
the sample's arithmetic compiled by CasADi's JIT and the whole function cached on disk
(:mod:`nhm_sym.sim.compiled.cache`).
:mod:`nhm_sym.sim.compiled.sampled` calls it and reads the trajectory.
"""

from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass
from functools import lru_cache

import casadi as ca
import numpy as np

from ...manifest import FunctionInfo, estimate_bound_indices, load_function
from ...signals import ReferenceSignal
from ..sampled.interval import PARAMETER, held_input_cvodes
from ..sampled.loop import cvodes_options, law_inputs_rule, sample_law, sensors_for
from ..sampled.rosenbrock import ros2_interval, substeps
from ..scenario import Scenario
from ..spool_stop import spool_indices
from .cache import cache_dir, cached, jit_options

__all__ = ["CompiledSampled", "compiled_sampled"]


@dataclass(frozen=True)
class CompiledSampled:
    """The compiled sampled loop of one plant, design, reference, scenario and virtual-law
    parameter vector; ``run``: the whole run in one call (see :func:`compiled_sampled`).

    ``measured``: indices of the measured plant states (in the sensors' order);
    ``steps``: their quantization steps; ``n_samples``: the run's last sample index.
    """

    run: ca.Function
    measured: tuple[int, ...]
    steps: tuple[float, ...]
    n_samples: int
    delay: int
    key: str


def _rint(z: ca.SX) -> ca.SX:
    """``numpy.rint(z)``, exactly: nearest integer, ties to even.

    ``z - floor(z)`` is exact in binary floating point, so the comparison with 1/2 is; a
    tie goes to the even neighbour. (The shorter ``(z + 2^52) - 2^52`` is folded to ``z``
    by CasADi's simplifier.)
    """
    r = ca.floor(z)
    d = z - r
    odd = ca.fabs(ca.fmod(r, 2)) == 1
    return ca.if_else(d > 0.5, r + 1, ca.if_else(d < 0.5, r, ca.if_else(odd, r + 1, r)))


def _sample_fn(cinfo: FunctionInfo, vinfo: FunctionInfo | None, reference: ReferenceSignal,
               pv: np.ndarray, n: int, measured: tuple[int, ...], steps: tuple[float, ...],
               rule: list[tuple[int, int]], delay: int, Ts: float,
               spool_limit: float | None) -> ca.Function:  # fmt: skip
    """One sample up to the law: sensors, difference, delay, law, stroke (see the module).

    ``(x, prev, buf, t, w, first, dhat, pc) -> (reading, xm, fed, u, u_plant, dd, e,
    xd, r, buf')``; ``rule``: per law input ``(0, j)`` reading ``j``, ``(1, j)`` its
    difference; ``buf``: the delay line, oldest first.
    """
    ctrl = sample_law(cinfo, vinfo, reference, pv)
    nm, ni = len(measured), cinfo.inputs[0].size
    x, prev, w = ca.SX.sym("x", n), ca.SX.sym("prev", nm), ca.SX.sym("w", nm)
    buf, t, first = ca.SX.sym("buf", delay * ni), ca.SX.sym("t"), ca.SX.sym("first")
    dhat, pc = ca.SX.sym("dhat", cinfo.input("dhat").size), ca.SX.sym("pc", cinfo.params.size)
    reading = []
    for j, (i, step) in enumerate(zip(measured, steps, strict=True)):
        v = x[i] + w[j]
        reading.append(step * _rint(v / step) if step > 0 else v)
    rd = ca.vertcat(*reading)
    last = ca.if_else(first, rd, prev)  # the first sample differences against itself
    xm = ca.vertcat(*[rd[j] if how == 0 else (rd[j] - last[j]) / Ts for how, j in rule])
    if delay == 0:
        fed, nxt = xm, buf
    else:
        line = ca.if_else(first, ca.repmat(xm, delay, 1), buf)  # the first sample fills it
        fed, nxt = line[:ni], ca.vertcat(line[ni:], xm)
    u, dd, e, xd, r = ctrl(t, fed, dhat, pc)
    up = u if spool_limit is None else ca.fmin(ca.fmax(u, -spool_limit), spool_limit)
    return ca.Function("nhm_rig_sample", [x, prev, buf, t, w, first, dhat, pc],
                       [rd, xm, fed, u, up, dd, e, xd, r, nxt])  # fmt: skip


def _plant_integrator(pinfo: FunctionInfo, rtol: float, Ts: float, name: str) -> ca.Function:
    """CVODES over one interval, as the Python loop's: ``(x / scale, [u, pp, scale, mask])``."""
    return held_input_cvodes(pinfo, name, {**cvodes_options(rtol), **jit_options(name)},
                             period=Ts, scale=PARAMETER, mask=PARAMETER)  # fmt: skip


def _plant_ros2(pinfo: FunctionInfo, Ts: float, fixed_step: float, name: str,
                jit: bool = True) -> ca.Function:  # fmt: skip
    """ROS2 over one interval (:mod:`.rosenbrock`), the CVODES interval's signature;
    compiled unless not ``jit`` (what the cache key serializes)."""
    fp = load_function(pinfo.name)
    port = pinfo.inputs[0]
    n, nu, npp = port.size, pinfo.inputs[1].size, pinfo.params.size
    xs, par = ca.SX.sym("xs", n), ca.SX.sym("par", nu + npp + 2 * n)
    u, pp = par[:nu], par[nu : nu + npp]
    scale, mask = par[nu + npp : nu + npp + n], par[nu + npp + n :]
    spools = spool_indices(port.elements, port.roles)
    limit = pp[pinfo.params.elements.index("xv_max")] if spools else ca.SX(0)
    k = substeps(Ts, fixed_step)

    def f(z: ca.SX) -> ca.SX:
        return mask * fp(z * scale, u, pp) / scale

    xf = ros2_interval(f, xs, Ts / k, k, scale, spools, limit)
    opts = jit_options(name) if jit else {}
    return ca.Function(name, [xs, par], [xf], ["x0", "p"], ["xf"], opts)


def _run_fn(sample: ca.Function, plant: ca.Function, sizes: tuple[int, ...], Ts: float,
            n_samples: int, name: str, limits: tuple[int, ...] | None) -> ca.Function:  # fmt: skip
    """The whole run: ``n_samples`` samples with their intervals chained, then the last one.

    ``(carry0, T, W, FIRST, pp, pc, scale, mask, t_last, w_last) -> (carries, records,
    last)``: a carry is ``[x, dhat, reading, delay line]`` after each interval; a record,
    per sample,
    ``[x, dhat, u, e, xd, r, xm, fed, dd]`` (``u`` before the stroke's limit).
    """
    n, nd, nm, nbuf, npp = sizes
    carry = ca.MX.sym("carry", n + nd + nm + nbuf)
    t, w, first = ca.MX.sym("t"), ca.MX.sym("w", nm), ca.MX.sym("first")
    pp, pc = ca.MX.sym("pp", npp), ca.MX.sym("pc", sample.size1_in(7))
    scale, mask = ca.MX.sym("scale", n), ca.MX.sym("mask", n + nd)
    x, dhat = carry[:n], carry[n : n + nd]
    prev, buf = carry[n + nd : n + nd + nm], carry[n + nd + nm :]
    rd, xm, fed, u, up, dd, e, xd, r, nxt = sample(x, prev, buf, t, w, first, dhat, pc)
    xf = plant(x0=x / scale, p=ca.vertcat(up, pp, scale, mask[:n]))["xf"] * scale
    dnext = dhat + Ts * mask[n:] * dd  # the Python loop's order: (Ts * mask) * dd
    if limits is not None:  # clipped to the projection bounds, as the Python loop
        hi = ca.vertcat(*[pc[i] for i in limits])
        dnext = ca.fmin(ca.fmax(dnext, -hi), hi)
    record = ca.vertcat(x, dhat, u, e, xd, r, xm, fed, dd)
    ins = [carry, t, w, first, pp, pc, scale, mask]
    step = ca.Function(f"{name}_step", ins, [ca.vertcat(xf, dnext, rd, nxt), record])
    chain = step.mapaccum(f"{name}_chain", n_samples, [0], [0])
    T, W = ca.MX.sym("T", 1, n_samples), ca.MX.sym("W", nm, n_samples)
    F = ca.MX.sym("F", 1, n_samples)
    carries, records = chain(carry, T, W, F, pp, pc, scale, mask)
    end = carries[:, -1]
    t_last, w_last = ca.MX.sym("t_last"), ca.MX.sym("w_last", nm)
    x_end, d_end = end[:n], end[n : n + nd]
    prev_end, buf_end = end[n + nd : n + nd + nm], end[n + nd + nm :]
    _, xm, fed, u, _, dd, e, xd, r, _ = sample(x_end, prev_end, buf_end, t_last, w_last, 0,
                                               d_end, pc)  # fmt: skip
    last = ca.vertcat(end[:n], end[n : n + nd], u, e, xd, r, xm, fed, dd)
    return ca.Function(name, [carry, T, W, F, pp, pc, scale, mask, t_last, w_last],
                       [carries, records, last])  # fmt: skip


@lru_cache(maxsize=16)
def compiled_sampled(pinfo: FunctionInfo, cinfo: FunctionInfo, vinfo: FunctionInfo | None,
                     reference: ReferenceSignal, pv: tuple[float, ...],
                     scenario: Scenario) -> CompiledSampled:  # fmt: skip
    """The compiled sampled loop (compiled once per machine, cached; see the module)."""
    assert scenario.control_rate is not None
    Ts = 1.0 / scenario.control_rate
    n_samples = int(math.floor(scenario.t_end * scenario.control_rate + 1e-9))
    xport = pinfo.inputs[0]
    n = xport.size
    sensors = sensors_for(xport.elements, xport.units, xport.roles, scenario)
    chans = [ch for ch in sensors.channels if ch.measured]
    measured = tuple(xport.elements.index(ch.name) for ch in chans)
    steps = tuple(ch.step for ch in chans)
    rule = [(0 if how == "read" else 1, sensors.measured.index(name))
            for how, name in law_inputs_rule(cinfo, sensors)]  # fmt: skip
    args = (
        cinfo,
        vinfo,
        reference,
        np.array(pv),
        n,
        measured,
        steps,
        rule,
        scenario.delay_samples,
        Ts,
        scenario.spool_limit,
    )
    plain = _sample_fn(*args)
    fp = load_function(pinfo.name)
    limits = estimate_bound_indices(cinfo)
    digest = hashlib.sha256()
    parts = (
        ca.CasadiMeta.version(),
        plain.serialize(),
        fp.serialize(),
        repr(Ts),
        repr(scenario.rtol),
        n_samples,
        repr(cvodes_options(scenario.rtol)),
        repr(jit_options("")),
        repr(limits),
        scenario.interval_integrator,
        repr(scenario.fixed_step),
        # ROS2's update is ours, not CVODES's: its expressions are part of the key
        _plant_ros2(pinfo, Ts, scenario.fixed_step, "key", jit=False).serialize()
        if scenario.interval_integrator == "ros2"
        else "",
    )
    for part in parts:
        digest.update(str(part).encode())
    key = digest.hexdigest()[:20]
    name = f"nhm_rig_{key}"
    sizes = (
        n,
        cinfo.input("dhat").size,
        len(measured),
        scenario.delay_samples * cinfo.inputs[0].size,
        pinfo.params.size,
    )

    def build() -> ca.Function:
        sample = ca.Function(f"{name}_sample", plain.sx_in(), plain.call(plain.sx_in()),
                             jit_options(f"{name}_sample"))  # fmt: skip
        plant = (_plant_ros2(pinfo, Ts, scenario.fixed_step, f"{name}_plant")
                 if scenario.interval_integrator == "ros2"
                 else _plant_integrator(pinfo, scenario.rtol, Ts, f"{name}_plant"))  # fmt: skip
        return _run_fn(sample, plant, sizes, Ts, n_samples, name, limits)

    run = cached(cache_dir() / f"{name}.casadi", build)
    return CompiledSampled(run, measured, steps, n_samples, scenario.delay_samples, key)

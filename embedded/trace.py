"""The closed-loop rig traces every controller is run over, in the emulator and on the host.

Per plant family (the full machine's 10 measured states, the reduced machine's 4) one
software-in-the-loop run of the rig design on the rig scenario
(:func:`nhm_sym.sil.run_sil`, issue 11's rig: 1 kHz, one sample of delay, the 80 Hz
servo valve, 3 s from rest to the 10 mm set point) gives the plant's state at each sample.
Those states are read through the scenario's own sensor model, redone here with its stated
figures and a fixed seed: positions with their RMS noise, quantized to their step;
pressures with their RMS noise; velocities, which the rig does not measure, as the backward
difference of the measured positions. Each row is (y, setpoint).

Every controller of the family is fed the same rows: the trajectory of the rig design's
own closed loop read with fresh sensor noise (not the very samples the SIL fed it); the
other designs of the family see a rig trajectory they did not drive (the paper's designs
do not complete 3 s on this rig, so their own loop would be short).

Bad samples, as tests/test_controller_faults.py sends them, are inserted between valid
rows at :data:`FAULT_START` and every :data:`FAULT_EVERY` rows after it: every element
NaN, +Inf and -Inf, every pressure below 0 and above supply, every piston at its end stop,
and a NaN and an infinite set point. The controller leaves its state untouched on each,
so the valid rows' results do not depend on them.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from nhm_sym import Controller, Parameters
from nhm_sym.sil import run_sil
from nhm_sym.sim import SCENARIOS, designs, function_info

__all__ = [
    "FAMILY_DESIGN",
    "FAULT_EVERY",
    "FAULT_START",
    "SENSOR_SEED",
    "SETPOINT",
    "STATUS_DOMAIN",
    "STATUS_NONFINITE_INPUT",
    "Trace",
    "family_rows",
    "rig_params",
    "trace_for",
    "write_trace",
]

SETPOINT = 0.01
"""m: the SIL run's step, from rest at 0."""
SENSOR_SEED = 29
"""Seed of the sensor noise added to the SIL run's states."""
FAMILY_DESIGN = {10: "ours_rig", 4: "ours_rig_reduced"}
"""Measured elements -> the design whose SIL run records that family's trace."""
FAULT_START = 200
"""Valid rows before the first bad sample: mid-motion, estimates and reference moving."""
FAULT_EVERY = 37
"""Valid rows between two bad samples (prime: the faults fall on varied phases)."""
STATUS_NONFINITE_INPUT = 1
STATUS_DOMAIN = 2
TRACE_MAGIC = b"NHMT"
TRACE_VERSION = 1


@dataclass(frozen=True)
class Trace:
    """What one controller is run over.

    ``rows``: (n, n_y + 1) measurements then set point; ``expected``: per row, None for a
    valid row or the status the controller must return for a bad one, with ``what``.
    """

    design: str
    dt: float
    rate: float
    p: np.ndarray
    y0: np.ndarray
    rows: np.ndarray
    expected: tuple[int | None, ...]
    what: tuple[str, ...]

    @property
    def valid(self) -> np.ndarray:
        return np.array([e is None for e in self.expected])


def rig_params() -> Parameters:
    """The nominal parameters the SIL's controller knows under the rig scenario: its valve."""
    sc = SCENARIOS["rig"]
    if sc.valve_bandwidth is None or sc.valve_damping is None:
        raise RuntimeError("the rig scenario names no servo valve")
    return replace(Parameters(), f_v=sc.valve_bandwidth, zeta_v=sc.valve_damping)


def family_rows(n_y: int) -> tuple[tuple[str, ...], tuple[str, ...], np.ndarray]:
    """(elements, units, rows) of the family with ``n_y`` measured states: the SIL run's
    states read through the sensor model, each row (y, setpoint)."""
    design = FAMILY_DESIGN[n_y]
    sc = SCENARIOS["rig"]
    run = run_sil(design, sc, setpoint=SETPOINT)
    if not run.result.completed:
        raise RuntimeError(f"the SIL run of {design} stopped: {run.result.stop_reason}")
    info = function_info(designs()[design].controller)
    port = info.inputs[0]
    names = list(run.result.names["states"])
    states = run.result.states[:, [names.index(e) for e in port.elements]]
    rng = np.random.default_rng(SENSOR_SEED)
    y = np.empty_like(states)
    dt = 1.0 / float(sc.control_rate or 0.0)
    for i, unit in enumerate(port.units):
        if unit == "m":
            noisy = states[:, i] + rng.normal(0.0, sc.position_noise, len(states))
            y[:, i] = np.round(noisy / sc.position_resolution) * sc.position_resolution
        elif unit == "Pa":
            y[:, i] = states[:, i] + rng.normal(0.0, sc.pressure_noise, len(states))
    for i, (name, unit) in enumerate(zip(port.elements, port.units, strict=True)):
        if unit == "m/s":  # v <- x, v1 <- y1: the backward difference of the reading
            pos = port.elements.index("x" if name == "v" else "y" + name[1:])
            y[1:, i] = np.diff(y[:, pos]) / dt
            y[0, i] = 0.0
    rows = np.column_stack([y, np.full(len(y), SETPOINT)])
    return port.elements, port.units, rows


def _bad(
    elements: tuple[str, ...], units: tuple[str, ...], row: np.ndarray, p: Parameters
) -> list[tuple[str, np.ndarray, int]]:
    cases: list[tuple[str, np.ndarray, int]] = []
    for i, (name, unit) in enumerate(zip(elements, units, strict=True)):
        for v in (np.nan, np.inf, -np.inf):
            bad = row.copy()
            bad[i] = v
            cases.append((f"{name} = {v}", bad, STATUS_NONFINITE_INPUT))
        if unit == "Pa":
            for v in (-1.0, p.ps + 1.0):
                bad = row.copy()
                bad[i] = v
                cases.append((f"{name} = {v}", bad, STATUS_DOMAIN))
        if name in ("y1", "y2"):
            bad = row.copy()
            bad[i] = p.value(f"y0{name[1]}")
            cases.append((f"{name} at its end stop", bad, STATUS_DOMAIN))
    for v in (np.nan, np.inf):
        bad = row.copy()
        bad[-1] = v
        cases.append((f"setpoint = {v}", bad, STATUS_NONFINITE_INPUT))
    return cases


def trace_for(design: str, family: tuple[tuple[str, ...], tuple[str, ...], np.ndarray]) -> Trace:
    """``design``'s trace: its family's rows with the bad samples inserted, the parameter
    vector its :class:`nhm_sym.Controller` uses on the rig, the SIL's dt and rate."""
    elements, units, valid = family
    sc = SCENARIOS["rig"]
    dt = 1.0 / float(sc.control_rate or 0.0)
    params = rig_params()
    y0 = valid[0, :-1].copy()
    ctl = Controller(design, dt, params, y0=y0)
    rows: list[np.ndarray] = []
    expected: list[int | None] = []
    what: list[str] = []
    n_bad = len(_bad(elements, units, valid[0], params))
    for k, row in enumerate(valid):
        j = k - FAULT_START
        if j >= 0 and j % FAULT_EVERY == 0 and j // FAULT_EVERY < n_bad:
            # the bad sample is the row about to come with one element spoiled
            name, b, status = _bad(elements, units, row, params)[j // FAULT_EVERY]
            rows.append(b)
            expected.append(status)
            what.append(name)
        rows.append(row)
        expected.append(None)
        what.append("")
    return Trace(design, dt, ctl.rate, np.array(ctl.p, dtype=float), y0,
                 np.array(rows), tuple(expected), tuple(what))  # fmt: skip


def write_trace(trace: Trace, path: Path) -> Path:
    """The trace in the harness's format (embedded/harness.c)."""
    n_y = trace.y0.size
    head = TRACE_MAGIC + struct.pack("<4I", TRACE_VERSION, n_y, trace.p.size, len(trace.rows))
    body = np.concatenate([[trace.dt, trace.rate], trace.p, trace.y0, trace.rows.ravel()])
    path.write_bytes(head + body.astype("<f8").tobytes())
    return path

"""Logs of a known truth: the product's own sampled rig loop, logged as a rig logs.

:func:`rig_log` runs a design on the rig ``truth`` describes (its parameters, valve,
sampling, sensors' noise and quantization, delay) by :func:`nhm_sym.sim.simulate`
and returns what the controller read and wrote each sample, in the layout of
:mod:`nhm_sym.identify.log`: the commands, and the readings the controller computed them
from (the loop's delay line output) plus the truth's pressure offsets. The loop's law runs
with the truth's parameters too (the simulator takes one parameter set; for identification
only the logged commands matter, not how the law chose them), and its preload is the rig's
(:func:`rig_preload`); the offsets are the logger's, so the loop's own controller reads
without them.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import SimulationError
from ..rig import Rig
from ..signals import ReferenceSignal
from ..sim import simulate
from .log import Log, write_log
from .model import rig_model
from .run import log_channels

__all__ = ["RIG_DESIGNS", "rig_log", "rig_preload", "simulate_log"]

RIG_DESIGNS: dict[str, str] = {"full_lugre": "ours_rig", "reduced_lugre": "ours_rig_reduced",
                               "full": "ours_rig", "reduced": "ours_rig_reduced"}  # fmt: skip
"""The rig design of each plant: the law a rig's log is made (and an experiment played) with."""


def rig_preload(rig: Rig) -> dict[str, float] | None:
    """The rig design's internal preload at the rig's parameters (:meth:`Rig.preload_gains`),
    or None for a design without one."""
    return rig.preload_gains(RIG_DESIGNS[rig.plant]) or None


def simulate_log(truth: Rig, reference: ReferenceSignal, t_end: float, seed: int = 0,
                 interval: str = "ros2") -> tuple[Log, np.ndarray]:  # fmt: skip
    """The log of ``truth``'s rig playing ``reference`` for ``t_end`` s (noise seed ``seed``),
    and the plant's true states at its samples. A run that stops early is an error."""
    run = simulate(truth.plant, RIG_DESIGNS[truth.plant], reference,
                   truth.scenario(t_end, seed=seed, interval=interval),
                   params=truth.params, gains=rig_preload(truth))  # fmt: skip
    if run.stop_reason is not None:
        raise SimulationError(f"the rig's run stopped: {run.stop_reason}")
    assert run.samples is not None  # a rig scenario is sampled
    model = rig_model(truth, ())
    names = list(run.samples.inputs)
    readings = run.samples.fed[:, [names.index(m) for m in model.measured]].copy()
    for j, m in enumerate(model.measured):
        readings[:, j] += truth.offsets.get(m, 0.0)
    log = Log(run.t, run.inputs, readings, model.inputs, model.measured,
              "<simulated log>")  # fmt: skip
    return log, run.states


def rig_log(truth: Rig, reference: ReferenceSignal, t_end: float, seed: int = 0,
            path: str | Path | None = None, interval: str = "ros2") -> Log:  # fmt: skip
    """:func:`simulate_log`'s log, also written to ``path`` in the layout if given."""
    log, _ = simulate_log(truth, reference, t_end, seed, interval)
    if path is not None:
        model = rig_model(truth, ())
        write_log(path, log.t, log.commands, log.readings, log.inputs,
                  [(n, u) for n, u, _ in log_channels(model)])  # fmt: skip
        log = Log(log.t, log.commands, log.readings, log.inputs, log.channels, str(path))
    return log

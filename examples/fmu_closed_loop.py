"""A closed loop of two FMUs with FMPy: a design's controller and a plant, sample by sample.

    make fmu
    python examples/fmu_closed_loop.py [FMU_DIR] [PLANT] [CONTROLLER]

defaults: ``build/fmu``, ``nhm_reduced_plant`` (Coulomb friction, so the piston sticks and
slips) and ``nhm_ours_reduced_controller``. The master is Gauss-Seidel at the controller's
sample period: the controller reads the plant's measurements at t and writes its spool
commands, then the plant integrates [t, t + dt] with them held. It prints the final error
(mean of |setpoint - y1| over the last 0.5 s, the README's measure).
"""

from __future__ import annotations

import sys
from pathlib import Path

import fmpy
from fmpy.fmi2 import FMU2Slave


def instance(path: Path) -> tuple[FMU2Slave, dict[str, int], list[str], list[str]]:
    """An initializing Co-Simulation instance, its value references, inputs and outputs."""
    md = fmpy.read_model_description(str(path))
    fmu = FMU2Slave(
        guid=md.guid,
        unzipDirectory=fmpy.extract(str(path)),
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName=path.stem,
    )
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    ins = [v.name for v in md.modelVariables if v.causality == "input"]
    outs = [v.name for v in md.modelVariables if v.causality == "output"]
    return fmu, vr, ins, outs


def closed_loop(
    fmu_dir: Path, plant_name: str, controller_name: str, setpoint: float = 0.01, t_end: float = 2.0
) -> tuple[list[float], list[float]]:
    """Times and the tracked output y1 of the loop stepped from rest to ``setpoint`` [m]."""
    plant, pvr, commands, _ = instance(fmu_dir / f"{plant_name}.fmu")
    ctl, cvr, ctl_inputs, _ = instance(fmu_dir / f"{controller_name}.fmu")
    measured = [n for n in ctl_inputs if n != "setpoint"]
    plant.exitInitializationMode()
    ctl.setReal([cvr[n] for n in measured], plant.getReal([pvr[n] for n in measured]))
    ctl.exitInitializationMode()
    dt = ctl.getReal([cvr["dt"]])[0]
    times, tracked = [], []
    for k in range(round(t_end / dt)):
        y = plant.getReal([pvr[n] for n in measured])
        times.append(k * dt)
        tracked.append(y[measured.index("y1")])
        ctl.setReal([cvr[n] for n in measured] + [cvr["setpoint"]], [*y, setpoint])
        ctl.doStep(currentCommunicationPoint=k * dt, communicationStepSize=dt)
        plant.setReal([pvr[n] for n in commands], ctl.getReal([cvr[n] for n in commands]))
        plant.doStep(currentCommunicationPoint=k * dt, communicationStepSize=dt)
    for fmu in (ctl, plant):
        fmu.terminate()
        fmu.freeInstance()
    return times, tracked


if __name__ == "__main__":
    defaults = ["build/fmu", "nhm_reduced_plant", "nhm_ours_reduced_controller"]
    args = sys.argv[1:] + defaults[len(sys.argv) - 1 :]
    t, y1 = closed_loop(Path(args[0]), args[1], args[2])
    last = [abs(0.01 - y) for tt, y in zip(t, y1, strict=True) if tt >= t[-1] - 0.5]
    print(
        f"{args[2]} on {args[1]}: y1 = {y1[-1] * 1e3:.4f} mm at t = {t[-1]:.4f} s, "
        f"final error {sum(last) / len(last) * 1e6:.3f} um (mean over the last 0.5 s)"
    )

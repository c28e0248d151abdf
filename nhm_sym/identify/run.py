"""``identify``: a log and a rig file in, the estimates, their statistics and a new rig file out.

:func:`identify_log` reads and checks the log against the rig, fits the unknowns
(:func:`nhm_sym.identify.estimate.estimate`) and returns an :class:`Identification`:
the estimate, the report as text, and the identified rig, whose identified unknowns take
their estimates with ``estimate -+`` :data:`CONFIDENCE_Z` standard errors as their
uncertainty range; an unknown the log did not identify keeps the rig file's value and
uncertainty, and the report says why.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..rig import Rig, Uncertainty, dump_rig
from .estimate import estimate
from .log import Log, check_log, read_log
from .model import RigModel, rig_model
from .statistics import CORRELATION_LIMIT, Estimate

__all__ = [
    "CONFIDENCE_Z",
    "Identification",
    "identified_rig",
    "identify_log",
    "log_channels",
    "report",
]

CONFIDENCE_Z = 1.96
"""Standard errors on each side of an estimate that make its confidence range (95 %)."""


@dataclass(frozen=True)
class Identification:
    """An identification: the rig it started from, the estimate, the identified rig."""

    rig: Rig
    model: RigModel
    estimate: Estimate
    identified: Rig


def log_channels(model: RigModel) -> list[tuple[str, str, str]]:
    """``(name, unit, role)`` of every reading the model's log holds."""
    return [(m, "Pa" if model.roles[model.states.index(m)] == "pressure" else "m",
             model.roles[model.states.index(m)]) for m in model.measured]  # fmt: skip


def identify_log(path: str | Path, rig: Rig, column_map: Mapping[str, str] | None = None,
                 unknown: Sequence[str] | None = None) -> Identification:  # fmt: skip
    """Identify ``rig``'s unknowns (default: its file's ``[identify] unknown``) from the log."""
    model = rig_model(rig, unknown)
    channels = log_channels(model)
    t, cols = read_log(path, model.inputs, [(n, u) for n, u, _ in channels], column_map)
    log = check_log(t, cols, rig, model.inputs, channels, str(path))
    return identify(model, log)


def identify(model: RigModel, log: Log) -> Identification:
    """Identify ``model``'s unknowns from a checked ``log``."""
    est = estimate(model, log)
    return Identification(model.rig, model, est, identified_rig(model.rig, est))


def identified_rig(rig: Rig, est: Estimate) -> Rig:
    """``rig`` with each identified unknown at its estimate, its confidence range its
    uncertainty (clipped at zero for a quantity that cannot be negative)."""
    values: dict[str, float] = {}
    unc: dict[str, Uncertainty] = {}
    for k, v, se, ok in zip(est.unknown, est.theta, est.std_error, est.identified, strict=True):
        if not ok:
            continue
        lo, hi = v - CONFIDENCE_Z * se, v + CONFIDENCE_Z * se
        if not k.endswith("_offset_Pa"):
            lo = max(lo, 0.0)
        values[k] = float(v)
        unc[k] = Uncertainty(range=(float(lo), float(hi)))
    return rig.with_values(values, unc)


def report(ident: Identification) -> str:
    """The identification in words and tables: estimates, correlations, fits, whiteness."""
    est = ident.estimate
    lines = [f"identify: {est.samples} samples, {len(est.unknown)} unknowns, "
             f"{est.iterations} IPOPT iterations, {est.seconds:.1f} s", "",
             f"{'unknown':<18} {'estimate':>13} {'std error':>11} {'prior std':>11}  unit",
             ]  # fmt: skip
    for row, prior in zip(est.table(), est.prior_sigma, strict=True):
        value = f"{row['estimate']:13.6g}" if row["identified"] else f"{'(not identified)':>13}"
        se = row["std_error"]
        lines.append(f"{row['key']:<18} {value} {se:11.3g} {prior:11.3g}  {row['unit']}")
    missing = [r for r in est.table() if not r["identified"]]
    lines.append("")
    if missing:
        lines.append("This log cannot identify:")
        lines += [f"- {r['key']}: {r['why']}" for r in missing]
        lines.append("Their values and uncertainty stay as the rig file had them.")
    else:
        lines.append("Every unknown is identified.")
    lines += ["", f"correlation of the estimates (|r| > {CORRELATION_LIMIT:g} marked *):"]
    short = [k.split("_")[0] + ("_off" if k.endswith("offset_Pa") else "") for k in est.unknown]
    lines.append(" " * 10 + "".join(f"{s[:9]:>10}" for s in short))
    for i, s in enumerate(short):
        cells = []
        for j in range(len(short)):
            c = est.correlation[i, j]
            mark = "*" if i != j and np.isfinite(c) and abs(c) > CORRELATION_LIMIT else " "
            cells.append(f"{c:9.3f}{mark}" if np.isfinite(c) else f"{'-':>9} ")
        lines.append(f"{s:<10}" + "".join(cells))
    lines += ["", "fit per channel (normalised RMS error; residual whiteness: largest "
                  "autocorrelation at lags 1-20, white below "
                  f"{est.whiteness_bound:.3f}):"]  # fmt: skip
    for c in est.channels:
        white = "white" if est.whiteness[c] <= est.whiteness_bound else "not white"
        lines.append(f"  {c:<4} nrmse {est.nrmse[c]:.3g}   autocorrelation "
                     f"{est.whiteness[c]:.3f} ({white})")  # fmt: skip
    if est.variance_factor > 1.0:
        lines.append(f"residuals {est.variance_factor:.3g} times the sensors' variance: standard "
                     "errors scaled up by its square root")  # fmt: skip
    return "\n".join(lines)


def summary(ident: Identification) -> dict[str, Any]:
    """The identification as JSON-ready data."""
    est = ident.estimate
    return {
        "rig": ident.rig.source, "rig_digest": ident.rig.digest, "samples": est.samples,
        "iterations": est.iterations, "seconds": est.seconds, "unknowns": est.table(),
        "correlation": [[None if not np.isfinite(c) else float(c) for c in row]
                        for row in est.correlation],
        "nrmse": est.nrmse, "whiteness": est.whiteness,
        "whiteness_bound": est.whiteness_bound, "variance_factor": est.variance_factor,
    }  # fmt: skip


def write_outputs(ident: Identification, out: str | Path) -> str:
    """Write the identified rig file to ``out`` (and return its text)."""
    est = ident.estimate
    comments = [f"identified by nhm-sym identify from {ident.rig.source or 'a rig'} "
                f"(sha256 {ident.rig.digest[:16]}), {est.samples} samples"]  # fmt: skip
    missing = [k for k, ok in zip(est.unknown, est.identified, strict=True) if not ok]
    if missing:
        comments.append("not identified by the log, kept as the rig file had them: "
                        + ", ".join(missing))  # fmt: skip
    text = dump_rig(ident.identified, comments)
    Path(out).write_text(text)
    return text

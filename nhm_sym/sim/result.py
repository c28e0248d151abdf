"""The result of a run: every signal on its output grid, its cost, and its CSV form."""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import ShapeError

__all__ = [
    "CSV_FORMAT",
    "ControllerSamples",
    "GROUPS",
    "Run",
    "SimulationResult",
    "SolverStats",
    "metadata_path",
    "read_csv",
]


@dataclass(frozen=True)
class SolverStats:
    """Cost of a run: right-hand-side and Jacobian evaluations, LU factorizations, wall time.

    ``wall_time`` is the integration, s; ``setup_time`` what came before it (assembling
    the closed loop, the hold equilibrium), s. ``switches``: stick-slip mode switches of
    a Coulomb plant (each restarts the solver; :mod:`nhm_sym.sim.continuous.stickslip`).
    """

    rhs_evaluations: int
    jacobian_evaluations: int
    lu_decompositions: int
    wall_time: float
    setup_time: float = 0.0
    switches: int = 0


@dataclass(frozen=True, eq=False)
class ControllerSamples:
    """What a sampled controller saw, per sample (a row a sample, columns ``inputs``).

    ``inputs``: the law's state inputs by name; ``measured``: its input vector as the
    sensors and the velocity estimator made it (before the delay); ``fed``: what the law
    was given (after the delay).
    """

    inputs: tuple[str, ...]
    measured: np.ndarray
    fed: np.ndarray


GROUPS = ("states", "estimates", "inputs", "errors", "virtual", "reference")

CSV_FORMAT = "nhm-sym simulation 2"
"""The ``format`` of a run's JSON record: 2 is one header line with units in the CSV and
the metadata beside it (1 had two ``#`` lines before the header)."""


@dataclass(frozen=True, eq=False)
class SimulationResult:
    """Every signal of a run on its output grid, with element names from the manifest.

    Use: ``r["y1"]`` one signal by name; ``r.columns()``, ``r.column_units()`` and
    ``r.table()`` all of them side by side; ``r.summary()`` final errors, peak pressures
    and how it ended; ``r.to_csv(path)`` the table as CSV (one header line, units in the
    column names) and how the run was made as JSON beside it, read back by
    :func:`read_csv`. A figure of position, errors and inputs:
    :func:`nhm_sym.plots.plot_result`. ``meta``
    records how the run was made (plant, design, reference, start, what differs from
    the defaults, solver, versions).

    Arrays are read-only, shape ``(len(t), n)`` per group. ``stop_reason`` is None when
    the run reached ``t_end``, otherwise a sentence naming the cause and the time.
    ``failed``: the run ended by a failure (the solver failed or stalled, a value stopped
    being finite), not at a physical limit of the model (an end stop, a pressure bound);
    the reason then also names the state. ``samples``: a sampled run's
    :class:`ControllerSamples` (None for a continuous run).
    """

    t: np.ndarray
    states: np.ndarray
    estimates: np.ndarray
    inputs: np.ndarray
    errors: np.ndarray
    virtual: np.ndarray
    reference: np.ndarray
    names: Mapping[str, tuple[str, ...]]
    units: Mapping[str, tuple[str, ...]]
    stop_reason: str | None
    stop_time: float | None
    stats: SolverStats
    meta: Mapping[str, Any] = field(default_factory=dict)
    failed: bool = False
    samples: ControllerSamples | None = None

    def __post_init__(self) -> None:
        for g in ("t", *GROUPS):
            arr = getattr(self, g)
            arr.setflags(write=False)
        for g in GROUPS:
            arr = getattr(self, g)
            if arr.shape != (len(self.t), len(self.names[g])):
                raise ShapeError(
                    f"SimulationResult.{g}: shape {arr.shape}, expected "
                    f"({len(self.t)}, {len(self.names[g])})"
                )

    def __repr__(self) -> str:
        m = self.meta
        end = "completed" if self.completed else ("failed" if self.failed else "stopped")
        t_last = float(self.t[-1]) if len(self.t) else 0.0
        return (
            f"SimulationResult(plant={m.get('plant')!r}, design={m.get('design')!r}, "
            f"{len(self.t)} samples over {t_last:g} s, {end})"
        )

    @property
    def completed(self) -> bool:
        """Whether the run reached ``t_end``."""
        return self.stop_reason is None

    def columns(self) -> tuple[str, ...]:
        """Column names of :meth:`table`: ``t`` then every group's elements."""
        return ("t",) + tuple(n for g in GROUPS for n in self.names[g])

    def column_units(self) -> tuple[str, ...]:
        """The unit of each column of :meth:`table` (``s`` for ``t``)."""
        return ("s",) + tuple(u for g in GROUPS for u in self.units[g])

    def table(self) -> np.ndarray:
        """Every signal side by side, columns as :meth:`columns`."""
        return np.column_stack([self.t] + [getattr(self, g) for g in GROUPS])

    def __getitem__(self, name: str) -> np.ndarray:
        """One signal by element name (``result["y1"]``, ``result["e3"]``, ``result["t"]``)."""
        if name == "t":
            return self.t
        for g in GROUPS:
            if name in self.names[g]:
                block: np.ndarray = getattr(self, g)
                return block[:, self.names[g].index(name)]
        raise KeyError(f"no signal {name!r}; known: {list(self.columns())}")

    def to_csv(self, path: str | Path, timings: bool = True) -> tuple[Path, Path]:
        """Write every signal as CSV and how the run was made as JSON beside it.

        The CSV has one header line, each column named with its unit (``y1 [m]``), so
        ``np.genfromtxt(path, delimiter=",", names=True)`` and ``pandas.read_csv(path)``
        read it in one call. The JSON (:func:`metadata_path`: the same name, ``.json``)
        holds the groups, the stop reason, the cost and ``meta``. ``timings=False`` writes
        the wall and setup times as 0, so that committed files change only when the
        simulation does. Returns both paths.
        """
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        stats = vars(self.stats) if timings else {**vars(self.stats), "wall_time": 0.0,
                                                   "setup_time": 0.0}  # fmt: skip
        meta = {
            "format": CSV_FORMAT,
            "names": {g: list(self.names[g]) for g in GROUPS},
            "units": {g: list(self.units[g]) for g in GROUPS},
            "stop_reason": self.stop_reason,
            "stop_time": self.stop_time,
            "failed": self.failed,
            "stats": stats,
            "meta": dict(self.meta),
        }
        header = ",".join(_column_names(self.columns(), self.column_units()))
        with path.open("w") as fh:
            fh.write(header + "\n")
            # %.17g round-trips every double exactly
            np.savetxt(fh, self.table(), fmt="%.17g", delimiter=",")
        side = metadata_path(path)
        side.write_text(json.dumps(meta, sort_keys=True, indent=1) + "\n")
        return path, side

    def summary(self) -> dict[str, float | str | None]:
        """Final errors, peak pressures, final estimates and how the run ended."""
        out: dict[str, float | str | None] = {"stop_reason": self.stop_reason}
        out["t_last"] = float(self.t[-1])
        for n in self.names["errors"]:
            out[f"{n}_final"] = float(self[n][-1])
            out[f"{n}_peak"] = float(np.max(np.abs(self[n])))
        for n, unit in zip(self.names["states"], self.units["states"], strict=True):
            if unit == "Pa":
                out[f"{n}_max"] = float(np.max(self[n]))
                out[f"{n}_min"] = float(np.min(self[n]))
        for n in self.names["estimates"]:
            out[f"{n}_final"] = float(self[n][-1])
        return out


def _column_names(names: Sequence[str], units: Sequence[str]) -> list[str]:
    """``name [unit]`` per column; a column with no recorded unit (the paper's estimates,
    whose unit the paper leaves open) is its bare name."""
    return [f"{n} [{u}]" if u else n for n, u in zip(names, units, strict=True)]


def metadata_path(path: str | Path) -> Path:
    """Where :meth:`SimulationResult.to_csv` puts a CSV's metadata: same name, ``.json``."""
    return Path(path).with_suffix(".json")


def read_csv(path: str | Path) -> SimulationResult:
    """Read a file written by :meth:`SimulationResult.to_csv` (and the JSON beside it)."""
    path = Path(path)
    side = metadata_path(path)
    if not side.is_file():
        raise ShapeError(f"{path}: no metadata {side.name} beside it (written by to_csv)")
    meta = json.loads(side.read_text())
    if meta.get("format") != CSV_FORMAT:
        raise ShapeError(f"{side}: not an nhm-sym simulation record ({CSV_FORMAT!r})")
    with path.open() as fh:
        header = fh.readline().strip().split(",")
        data = np.loadtxt(fh, delimiter=",", ndmin=2)
    names = {g: tuple(meta["names"][g]) for g in GROUPS}
    units = {g: tuple(meta["units"][g]) for g in GROUPS}
    expected = _column_names(["t"] + [n for g in GROUPS for n in names[g]],
                             ["s"] + [u for g in GROUPS for u in units[g]])  # fmt: skip
    if header != expected:
        raise ShapeError(f"{path}: header {header} does not match its metadata {expected}")
    if data.shape[1] != len(header):
        raise ShapeError(f"{path}: {data.shape[1]} columns for {len(header)} names")
    cols, k = {}, 1
    for g in GROUPS:
        cols[g] = data[:, k : k + len(names[g])].copy()
        k += len(names[g])
    return SimulationResult(
        t=data[:, 0].copy(),
        states=cols["states"],
        estimates=cols["estimates"],
        inputs=cols["inputs"],
        errors=cols["errors"],
        virtual=cols["virtual"],
        reference=cols["reference"],
        names=names,
        units=units,
        stop_reason=meta["stop_reason"],
        stop_time=meta["stop_time"],
        stats=SolverStats(**meta["stats"]),
        meta=meta["meta"],
        failed=bool(meta["failed"]),
    )


@dataclass(frozen=True)
class Run:
    """Raw integration output of a stepper: samples, how it ended, cost."""

    t: np.ndarray
    X: np.ndarray  # (len(t), nX)
    stop_reason: str | None
    stop_time: float | None
    stats: SolverStats
    failed: bool = False  # the solver failed or stalled, or a value stopped being finite

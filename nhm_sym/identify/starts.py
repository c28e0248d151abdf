"""Where each shooting segment starts: its read states from the readings, its unread ones
carried along the log by the model, and only where the model runs.

Each segment's read states (positions, pressures; velocities by a smoothed difference) come
from the readings (:func:`initial_states`), its unread ones (bristles, spools) from the
model run along the log from the segment before (:func:`carried_starts`); a segment the
model cannot run from (a chamber below zero, no derivative) starts where the one before
ends (:func:`finite_starts`). The starts are kept strictly inside the states' bounds
(:func:`state_bounds`, :data:`START_INSIDE`), so IPOPT takes them as they are.
"""

from __future__ import annotations

from collections.abc import Callable

import casadi as ca
import numpy as np

from ..errors import IdentifyError
from .model import RigModel

__all__ = [
    "CARRIED_ROLES",
    "START_INSIDE",
    "START_PASSES",
    "START_PUSH",
    "carried_starts",
    "finite_starts",
    "initial_states",
    "state_bounds",
]

START_INSIDE = 1e-3
"""A segment's first guess is kept this fraction of its bound's span inside it (a reading at
0 Pa or at the supply, from noise, would start the flow's square root at its kink)."""


def initial_states(model: RigModel, t: np.ndarray, U: np.ndarray, Y: np.ndarray,
                    samples: int, n_seg: int) -> np.ndarray:  # fmt: skip
    """A start for every segment's state from the readings: positions and pressures as read
    (offsets the rig file knows removed), velocities by a smoothed difference, the spools at
    their command, bristles and spool rates zero. Scaled."""
    nx = len(model.states)
    X = np.zeros((nx, n_seg))
    idx = np.arange(n_seg) * samples
    dt = t[1] - t[0]
    offsets = model.rig.offsets
    width = 5  # samples each side of the smoothed difference: 1 um noise over 10 ms
    for i, (name, role) in enumerate(zip(model.states, model.roles, strict=True)):
        if name in model.measured:
            y = Y[:, model.measured.index(name)] - offsets.get(name, 0.0)
            X[i] = y[idx]
        elif role == "velocity":
            pos = {"v": "x", "v1": "y1", "v2": "y2"}.get(name)
            if pos in model.measured:
                y = Y[:, model.measured.index(pos)]
                hi = np.minimum(idx + width, len(y) - 1)
                lo = np.maximum(idx - width, 0)
                X[i] = (y[hi] - y[lo]) / ((hi - lo) * dt)
        elif role == "spool":
            k = int(name.removeprefix("xv")) - 1
            X[i] = U[idx, k]
    scaled: np.ndarray = X / model.x_scale[:, None]
    return scaled


CARRIED_ROLES: tuple[str, ...] = ("bristle", "spool", "spool_rate")
"""The states no sensor reads and no difference of readings estimates: a segment starts them
where the model run from the segment before ends (:func:`carried_starts`)."""


def carried_starts(seg: ca.Function, model: RigModel, X0: np.ndarray, U: np.ndarray,
                   Y: np.ndarray, lo: np.ndarray, hi: np.ndarray, q: np.ndarray | None = None,
                   since: int = 1) -> np.ndarray:  # fmt: skip
    """Starts whose unread states (:data:`CARRIED_ROLES`) are the model's own, carried along.

    Read off the sensors, a start knows positions, pressures and (by differences) velocities,
    but not the bristles (their deflection carries the whole friction force: zero is off by
    the Coulomb level) nor the spools (a slow valve lags its command by several samples).
    Both forget their start within a segment or two (the spool its lag's time constant, the
    bristle the piston's friction transient), so one pass along the log, each segment's unread
    states taken from the run of the one before (the read ones kept from the readings), puts
    them near the truth, and the first iterate near the data. A run that leaves the domain
    (a NaN) carries nothing: the start keeps its guess. The model runs at the unknowns ``q``
    (scaled; the rig file's values if None), and segments before ``since`` keep their starts.
    """
    carried = [i for i, r in enumerate(model.roles) if r in CARRIED_ROLES]
    X = X0.copy()
    samples = U.shape[0] // X.shape[1]
    q = np.zeros(len(model.unknown)) if q is None else np.asarray(q, dtype=float)
    for k in range(max(since, 1), X.shape[1]):
        a, b = (k - 1) * samples, k * samples
        end = np.asarray(seg(X[:, k - 1], U[a:b].T, Y[a:b].T, q)[1]).ravel()
        if np.all(np.isfinite(end)):
            X[carried, k] = np.clip(end[carried], lo[carried], hi[carried])
    return X


START_PUSH = 0.5 * START_INSIDE
"""IPOPT's ``bound_push`` and ``bound_frac``: the start is moved off a bound by at most this
fraction of the bound's span (or of its size beyond one), less than :data:`START_INSIDE`,
so IPOPT leaves the estimator's starts where they are."""


START_PASSES = 50
"""Passes of :func:`finite_starts` (each mends the first segment of every run of bad ones)
before the starts are an error: one model evaluation a pass, bounded."""


def finite_starts(F: ca.Function, X0: np.ndarray, U: ca.DM, Y: ca.DM, nq: int,
                   lo: np.ndarray, hi: np.ndarray, t0: np.ndarray, source: str,
                   seen: Callable[[np.ndarray, list[np.ndarray]], None] | None = None,
                   q: np.ndarray | None = None, segment: ca.Function | None = None,
                   ) -> np.ndarray:  # fmt: skip
    """Segment starts the model runs from without leaving its domain, and differentiably.

    A start read off the sensors has no spool rates and noisy low pressures; run from it,
    a segment can take a chamber below zero within its samples (the flow's square root is
    then NaN, and IPOPT stops before its first iteration). Quantized pressure sensors can
    also read a cylinder's two chambers alike, and the bypass orifice's signed square root
    has no derivative at a difference of exactly zero. Such a segment starts instead where
    the previous one ends (the model run from its own start): the state the continuity
    constraints ask for anyway. ``F`` maps ``(X, U, Y, q)`` to outputs whose columns are
    segment by segment (residuals and end states, and with
    :class:`~nhm_sym.identify.oracle.Sensitivities`' function their Jacobians too); a
    segment is bad if any of its entries is not finite. Bounded passes, then an error
    naming the time. The model runs at the unknowns ``q`` (scaled; the rig file's values if
    None). ``seen``, if given, is handed the starts returned and ``F``'s outputs there, so a
    caller can keep that evaluation instead of repeating it. ``segment``, if given, is ``F``
    unmapped (one segment): a pass after the first then runs only the segments it mended
    (the others' starts, hence their outputs, are unchanged).
    """
    X = X0.copy()
    q = np.zeros(nq) if q is None else np.asarray(q, dtype=float)
    n_seg = X.shape[1]
    outs: list[np.ndarray] = []
    mended: list[int] = []
    for _ in range(START_PASSES):
        if segment is None or not outs:
            outs = [np.asarray(v) for v in F(X, U, Y, q)]
        else:
            _rerun(segment, outs, X, np.asarray(U), np.asarray(Y), q, mended)
        Xend = outs[1]
        ok = np.ones(n_seg, dtype=bool)
        for o in outs:
            ok &= np.isfinite(o).reshape(o.shape[0], n_seg, -1).all(axis=(0, 2))
        bad = np.flatnonzero(~ok)
        if bad.size == 0:
            if seen is not None:
                seen(X, outs)
            return X
        # a run of bad segments is mended from its first one on, one a pass
        fixable = [k for k in bad if k > 0 and k - 1 not in bad]
        moved = False
        mended = []
        for k in fixable:
            start = np.clip(Xend[:, k - 1], lo, hi)
            if not np.array_equal(start, X[:, k]):
                moved = True
                mended.append(int(k))
            X[:, k] = start
        if not moved:
            raise IdentifyError(f"{source}: the model run from the readings at t = "
                                f"{t0[bad[0]]:.3f} s leaves its domain (a chamber below "
                                "zero) or has no derivative there, and from the segment "
                                "before too: no start for the estimator; no estimate")  # fmt: skip
    raise IdentifyError(f"{source}: no segment starts the model runs from after "
                        f"{START_PASSES} passes; no estimate")  # fmt: skip


def _rerun(segment: ca.Function, outs: list[np.ndarray], X: np.ndarray, U: np.ndarray,
           Y: np.ndarray, q: np.ndarray, which: list[int]) -> None:  # fmt: skip
    """Overwrite, in the mapped outputs ``outs``, the columns of the segments ``which``
    with ``segment`` run from their starts in ``X``."""
    n_seg, samples = X.shape[1], U.shape[1] // X.shape[1]
    cols = np.concatenate([np.arange(k * samples, (k + 1) * samples) for k in which])
    new = segment.map(len(which))(X[:, which], U[:, cols], Y[:, cols], q)
    for o, v in zip(outs, new, strict=True):
        width = o.shape[1] // n_seg
        at = np.concatenate([np.arange(k * width, (k + 1) * width) for k in which])
        o[:, at] = np.asarray(v)


def state_bounds(model: RigModel) -> tuple[np.ndarray, np.ndarray]:
    """Scaled bounds of every segment's starting state: pressures in ``[0, ps]``, pistons
    inside their stroke, spools inside theirs (IPOPT keeps its iterates strictly inside, so no
    trial state takes the square root of a negative pressure difference)."""
    p = model.rig.params
    lo = np.full(len(model.states), -np.inf)
    hi = np.full(len(model.states), np.inf)
    for i, (name, role) in enumerate(zip(model.states, model.roles, strict=True)):
        if role == "pressure":
            lo[i], hi[i] = 0.0, p.ps
        elif role == "piston":
            stroke = p.y01 if name == "y1" else p.y02
            lo[i], hi[i] = -stroke, stroke
        elif role == "spool":
            lo[i], hi[i] = -p.xv_max, p.xv_max
    return lo / model.x_scale, hi / model.x_scale

"""What a log says of the unknowns at the optimum: standard errors, correlations, what it
cannot identify, and the fit per channel.

The statistics are those of the linearised problem at the optimum: the Fisher information
of the unknowns (with the initial state as nuisance) from the segments' sensitivities
chained along the log (:func:`chained_information`), scaled by the residuals' a posteriori
variance factor when the fit is worse than the noise; standard errors and correlations
from its inverse (:func:`parameter_covariance`); an unknown is identified if its standard
error is well below what the rig file knew of it and it does not correlate with another
above :data:`CORRELATION_LIMIT` (:func:`summarise`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from ..rig import quantities
from .model import RigModel

__all__ = [
    "BLIND_COMPONENT",
    "BLIND_RATIO",
    "CORRELATION_LIMIT",
    "IDENTIFIED_FRACTION",
    "WHITENESS_LAGS",
    "WHITENESS_Z",
    "Estimate",
    "chained_information",
    "information",
    "parameter_covariance",
    "summarise",
]

IDENTIFIED_FRACTION = 0.5
"""An unknown is identified if its standard error is at most this fraction of what the rig
file knew of it (its uncertainty's standard deviation, or the model's scale without one):
a log that does not halve the uncertainty has not identified it."""

CORRELATION_LIMIT = 0.95
"""Two unknowns whose estimates correlate above this are not identified apart."""

BLIND_RATIO = 1e-10
"""A direction of the unknowns whose information is below this fraction of the largest is
one the log holds no information along (double precision leaves about 1e-16 of noise)."""

BLIND_COMPONENT = 1e-6
"""An unknown with a component above this along such a direction is not determined."""

WHITENESS_LAGS = 20
"""Lags of the residuals' autocorrelation the whiteness test looks at."""

WHITENESS_Z = 1.96
"""A lag's autocorrelation is significant beyond ``WHITENESS_Z / sqrt(N)`` (95 %)."""


@dataclass(frozen=True)
class Estimate:
    """What a log says of the unknowns.

    ``theta``, ``std_error``: SI, by ``unknown`` (a standard error of ``inf``: the log holds
    no information on it); ``correlation``: of the estimates; ``identified``: per unknown;
    ``why``: for each unidentified one, the reason in words. ``nrmse``: per channel, the RMS
    of the residual over the RMS of the reading's variation; ``whiteness``: per channel,
    the largest autocorrelation of the residual over lags 1..:data:`WHITENESS_LAGS`, and
    ``whiteness_bound`` the 95 % bound of a white sequence. ``t``, ``readings``,
    ``predicted``: the aligned data and the model's readings (for the figure).
    """

    unknown: tuple[str, ...]
    units: tuple[str, ...]
    theta: np.ndarray
    std_error: np.ndarray
    prior_sigma: np.ndarray
    correlation: np.ndarray
    identified: tuple[bool, ...]
    why: dict[str, str]
    channels: tuple[str, ...]
    nrmse: dict[str, float]
    whiteness: dict[str, float]
    whiteness_bound: float
    variance_factor: float
    t: np.ndarray = field(repr=False)
    readings: np.ndarray = field(repr=False)
    predicted: np.ndarray = field(repr=False)
    iterations: int = 0
    seconds: float = 0.0
    samples: int = 0
    timings: dict[str, float] = field(default_factory=dict)
    """CPU seconds by stage: ``setup`` (the sensitivities' function built, the relaxed
    solve's starts), ``relaxed_solve`` (the whole relaxed first solve), ``fit_start`` (the
    fit's starts carried on and checked: the fit's first iterate), the fit's IPOPT ``nlp_*``
    evaluations (``nlp_jac_g``, ``nlp_hess_l``, ...; ``nlp_f`` and ``nlp_g`` share one
    evaluation of the segments, counted in whichever IPOPT asks for first) and its own
    ``ipopt`` (the rest of its ``t_proc_total``: the linear algebra), and ``statistics``
    (information matrix, summary)."""

    def table(self) -> list[dict[str, object]]:
        """One row per unknown: key, unit, estimate, standard error, identified, why."""
        return [
            {"key": k, "unit": u, "estimate": float(v), "std_error": float(s),
             "identified": ok, "why": self.why.get(k, "")}
            for k, u, v, s, ok in zip(self.unknown, self.units, self.theta, self.std_error,
                                      self.identified, strict=True)
        ]  # fmt: skip


def information(model: RigModel, seg: ca.Function, X: np.ndarray, U: np.ndarray,
                Y: np.ndarray, q: np.ndarray, samples: int) -> np.ndarray:  # fmt: skip
    """Fisher information of ``(x0, q)`` (scaled) from the log: the segments' sensitivities
    chained from the first state (``X`` continuous), ``sum S^T S`` over the scaled residuals."""
    nx, nq = len(model.states), len(model.unknown)
    n_seg = X.shape[1]
    xin = seg.mx_in()
    R, x_end = seg(*xin)
    z = ca.vertcat(xin[0], xin[3])
    jac = ca.Function("rig_segment_jac", xin, [ca.jacobian(ca.vec(R), z), ca.jacobian(x_end, z)])
    JR, JX = jac.map(n_seg)(X, ca.DM(U.T), ca.DM(Y.T), q)
    JR, JX = np.asarray(JR), np.asarray(JX)
    nz = nx + nq
    JR = JR.reshape(JR.shape[0], n_seg, nz).transpose(1, 0, 2)
    JX = JX.reshape(nx, n_seg, nz).transpose(1, 0, 2)
    return chained_information(JR, JX, nx, nq)


def chained_information(JR: np.ndarray, JX: np.ndarray, nx: int, nq: int) -> np.ndarray:
    """Fisher information of ``(x0, q)`` from each segment's Jacobians ``JR[j]``, ``JX[j]``
    (of its scaled residuals and end state, against its start and ``q``) chained from the
    first state along continuous segments."""
    info = np.zeros((nx + nq, nx + nq))
    phi = np.zeros((nx, nx + nq))
    phi[:, :nx] = np.eye(nx)
    lift = np.zeros((nq, nx + nq))
    lift[:, nx:] = np.eye(nq)
    for a, b in zip(JR, JX, strict=True):
        S = a[:, :nx] @ phi + a[:, nx:] @ lift
        info += S.T @ S
        phi = b[:, :nx] @ phi + b[:, nx:] @ lift
    return info


def parameter_covariance(info: np.ndarray, nx: int) -> tuple[np.ndarray, np.ndarray]:
    """Covariance of the unknowns (scaled) with the initial state as nuisance, and the
    directions the log holds no information along (columns; empty if none).

    The inverse of the Schur complement ``I_qq - I_qx I_xx^+ I_xq`` on the directions with
    information; an unknown with a part along a direction without any is ``inf``.
    """
    Ixx, Ixq, Iqq = info[:nx, :nx], info[:nx, nx:], info[nx:, nx:]
    schur = Iqq - Ixq.T @ np.linalg.pinv(Ixx, rcond=1e-12, hermitian=True) @ Ixq
    schur = 0.5 * (schur + schur.T)
    vals, vecs = np.linalg.eigh(schur)
    floor = BLIND_RATIO * max(float(vals.max()), 1e-300)
    seen = vals > floor
    cov = (vecs[:, seen] / vals[seen]) @ vecs[:, seen].T
    blind = vecs[:, ~seen]
    along = np.abs(blind).max(axis=1) > BLIND_COMPONENT if blind.size else np.zeros(len(vals), bool)
    cov[along, :] = np.inf
    cov[:, along] = np.inf
    return cov, blind


def summarise(model: RigModel, info: np.ndarray, factor: float, q: np.ndarray, t: np.ndarray,
              Y: np.ndarray, predicted: np.ndarray, residual: np.ndarray, iterations: int,
               seconds: float) -> Estimate:  # fmt: skip
    """The :class:`Estimate` at the scaled optimum ``q`` from the information ``info`` (of
    the initial state and the unknowns), scaled by the variance ``factor``; ``predicted``
    and ``residual`` (SI, one row per sample) give the fit per channel."""
    nx = len(model.states)
    cov, blind = parameter_covariance(info, nx)
    cov = cov * factor
    se_q = np.sqrt(np.where(np.isfinite(np.diag(cov)), np.diag(cov), np.inf))
    se = se_q * model.theta_scale
    with np.errstate(invalid="ignore", divide="ignore"):
        corr = cov / np.outer(se_q, se_q)
    corr = np.where(np.isfinite(corr), corr, np.nan)
    np.fill_diagonal(corr, 1.0)
    why: dict[str, str] = {}
    keys = model.unknown
    for i, k in enumerate(keys):
        if not math.isfinite(se[i]):
            along = [
                keys[j]
                for j in range(len(keys))
                if j != i
                and blind.size
                and np.any(
                    (np.abs(blind[i]) > BLIND_COMPONENT) & (np.abs(blind[j]) > BLIND_COMPONENT)
                )
            ]
            why[k] = (f"the log determines only a combination of it with {', '.join(along)}"
                      if along else "the log holds no information on it")  # fmt: skip
        elif se_q[i] > IDENTIFIED_FRACTION:
            why[k] = (f"its standard error {se[i]:.3g} is more than {IDENTIFIED_FRACTION:g} of "
                      f"its prior uncertainty {model.theta_scale[i]:.3g}")  # fmt: skip
        partners = [
            keys[j]
            for j in range(len(keys))
            if j != i and np.isfinite(corr[i, j]) and abs(corr[i, j]) > CORRELATION_LIMIT
        ]
        if partners:
            text = (f"its estimate correlates above {CORRELATION_LIMIT:g} with "
                    f"{', '.join(partners)}: only a combination is determined")  # fmt: skip
            why[k] = f"{why[k]}; {text}" if k in why else text
    nrmse, white = {}, {}
    n = residual.shape[0]
    for c, name in enumerate(model.measured):
        spread = float(np.std(Y[:, c]))
        nrmse[name] = (
            float(np.sqrt(np.mean(residual[:, c] ** 2)) / spread) if spread > 0 else (math.inf)
        )
        white[name] = _max_autocorrelation(residual[:, c])
    units = tuple(_unit(model, k) for k in keys)
    return Estimate(
        unknown=keys, units=units, theta=model.theta(q), std_error=se,
        prior_sigma=model.theta_scale.copy(), correlation=corr,
        identified=tuple(k not in why for k in keys), why=why, channels=model.measured,
        nrmse=nrmse, whiteness=white, whiteness_bound=WHITENESS_Z / math.sqrt(n),
        variance_factor=factor, t=t, readings=Y, predicted=predicted, iterations=iterations,
        seconds=seconds, samples=n,
    )  # fmt: skip


def _max_autocorrelation(e: np.ndarray) -> float:
    e = e - e.mean()
    d = float(e @ e)
    if d == 0:
        return 0.0
    return max(abs(float(e[:-k] @ e[k:]) / d) for k in range(1, WHITENESS_LAGS + 1))


def _unit(model: RigModel, key: str) -> str:
    return quantities()[key].unit

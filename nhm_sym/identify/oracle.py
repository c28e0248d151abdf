"""The multiple-shooting problem's derivatives from one sensitivity evaluation per iterate.

IPOPT asks, at each iterate, for the objective's gradient, the constraints' Jacobian and
the Gauss-Newton Hessian. All three come from the same quantities: each segment's scaled
residuals ``R_j`` and end state, and their Jacobians ``JR_j``, ``JX_j`` with respect to the
segment's start and the unknowns. CasADi's own derivative functions would compute those
Jacobians once for the constraints and again for the Hessian; here one mapped CasADi
function computes them once per iterate (:class:`Sensitivities`, cached by the iterate),
and the three derivatives are assembled from them in NumPy (:class:`NlpDerivatives`). The
objective and the constraints at a trial point (which IPOPT asks for separately, and may
reject) share one evaluation of the segments alone. The residual weights are an argument,
so the relaxed first solve and the fit share the one function, and the statistics
afterwards read the same sensitivities at the optimum.
"""

from __future__ import annotations

from typing import Any

import casadi as ca
import numpy as np

__all__ = ["NlpDerivatives", "Sensitivities", "segment_sensitivities"]


def segment_sensitivities(seg: ca.Function) -> ca.Function:
    """``(x0, U, Y, q) -> (R, x_end, JR, JX)``: a segment function's outputs and their
    Jacobians with respect to ``(x0, q)`` (``JR`` of ``vec(R)``), from one SX expression.

    One Jacobian of the residuals and the end state stacked, split afterwards: the end
    state is the last sample's state, which the residuals' forward sweep carries already;
    two Jacobians would each sweep the whole segment in every direction."""
    xin = seg.sx_in()
    R, x_end = seg(*xin)
    z = ca.vertcat(xin[0], xin[3])
    rows = R.numel()
    J = ca.jacobian(ca.vertcat(ca.vec(R), x_end), z)
    return ca.Function("rig_segment_sens", xin, [R, x_end, J[:rows, :], J[rows:, :]],
                       ["x0", "U", "Y", "q"], ["R", "x_end", "JR", "JX"])  # fmt: skip


class Sensitivities:
    """Every segment's residuals, end state and Jacobians at an iterate, cached by it.

    ``R``: (segments, channels x samples) scaled residuals, column-major per segment as
    ``vec`` orders them; ``Xend``: (segments, states); ``JR``: (segments, rows, states +
    unknowns); ``JX``: (segments, states, states + unknowns).

    ``segment``, if given, is the segment function itself (``(x0, U, Y, q) -> (R, x_end)``):
    :meth:`values_at` then evaluates only it at a point the cache does not hold (IPOPT's
    objective and constraints at a trial point, which it may reject), cached by that point
    too, so the objective and the constraints share one evaluation.
    """

    def __init__(self, sens: ca.Function, n_seg: int, U: ca.DM, Y: ca.DM, nx: int,
                 segment: ca.Function | None = None) -> None:  # fmt: skip
        self.mapped = sens.map(n_seg)
        self.values = None if segment is None else segment.map(n_seg)
        self.n_seg, self.nx, self.U, self.Y = n_seg, nx, U, Y
        self.key: bytes = b""
        self.value: tuple[np.ndarray, ...] = ()
        self.values_key: bytes = b""
        self.values_value: tuple[np.ndarray, ...] = ()

    def values_at(self, w: np.ndarray) -> tuple[np.ndarray, ...]:
        """``(X, q, R, Xend)`` at the iterate ``w``, laid out as :meth:`at`'s: from the
        sensitivities if they are cached there, else from the segment function alone."""
        w = np.asarray(w, dtype=float).ravel()
        key = w.tobytes()
        if key == self.key or self.values is None:
            return self.at(w)[:4]
        if key != self.values_key:
            X, q = self._split(w)
            R, Xend = (np.asarray(v) for v in self.values(X, self.U, self.Y, q))
            self.values_key = key
            self.values_value = (X, q, self._rows(R), Xend.T)
        return self.values_value

    def at(self, w: np.ndarray) -> tuple[np.ndarray, ...]:
        """``(X, q, R, Xend, JR, JX)`` at the iterate ``w = [vec(X), q]``."""
        w = np.asarray(w, dtype=float).ravel()
        if w.tobytes() != self.key:
            X, q = self._split(w)
            self.store(w, [np.asarray(v) for v in self.mapped(X, self.U, self.Y, q)])
        return self.value

    def store(self, w: np.ndarray, outs: list[np.ndarray]) -> None:
        """Cache ``outs``, the mapped function's ``(R, x_end, JR, JX)`` evaluated at the
        iterate ``w`` elsewhere (the start check's), as :meth:`at` would have."""
        w = np.asarray(w, dtype=float).ravel()
        X, q = self._split(w)
        R, Xend, JR, JX = (np.asarray(v) for v in outs)
        nx, n, nz = self.nx, self.n_seg, self.nx + q.size
        R = self._rows(R)
        JR = JR.reshape(R.shape[1], n, nz).transpose(1, 0, 2)
        JX = JX.reshape(nx, n, nz).transpose(1, 0, 2)
        self.key, self.value = w.tobytes(), (X, q, R, Xend.T, JR, JX)

    def _rows(self, R: np.ndarray) -> np.ndarray:
        """The mapped residuals (channels, segments x samples) as (segments, rows), each
        segment's in ``vec`` order."""
        n = self.n_seg
        rows = R.shape[0] * R.shape[1] // n
        out: np.ndarray = R.reshape(R.shape[0], n, -1).transpose(1, 2, 0).reshape(n, rows)
        return out

    def _split(self, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        nx, n = self.nx, self.n_seg
        return w[: nx * n].reshape(n, nx).T, w[nx * n :]


class NlpDerivatives:
    """Objective, gradient, constraints' Jacobian and Gauss-Newton Hessian of the problem
    ``min 1/2 sum (weight R)^2 + 1/2 |q / prior_widen|^2, X_end,j = X_j+1``, as CasADi
    callbacks IPOPT calls (``grad_f``, ``jac_g``, ``hess_lag``), all from one
    :class:`Sensitivities` evaluation per iterate. ``weight``: per channel. The objective and
    the constraints themselves (:meth:`problem`) are callbacks on
    :meth:`Sensitivities.values_at` too: one evaluation of the segments for both."""

    def __init__(self, sens: Sensitivities, weight: np.ndarray, samples: int,
                 prior_widen: float) -> None:  # fmt: skip
        self.sens = sens
        self.row_weight = np.tile(np.asarray(weight, dtype=float), samples)  # vec order
        self.prior = 1.0 / prior_widen**2
        nx, n = sens.nx, sens.n_seg
        self.nx, self.n = nx, n
        self.residuals = n * self.row_weight.size
        """The problem's residuals (channels x samples x segments), the prior's not counted."""
        self._callbacks: list[Any] = []
        self.nw = 0

    def setup(self, nq: int) -> dict[str, ca.Function]:
        """The three callbacks for ``nlpsol``'s options, for ``nq`` unknowns."""
        nx, n = self.nx, self.n
        self.nq = nq
        self.nw = nw = nx * n + nq
        ng = nx * (n - 1)
        # constraints' Jacobian: per segment j < n-1, rows of g_j against X_j, q and X_j+1
        r_, c_ = [], []
        for j in range(n - 1):
            rows = np.arange(nx) + nx * j
            r_.append(np.repeat(rows, nx))
            c_.append(np.tile(np.arange(nx) + nx * j, nx))
            r_.append(np.repeat(rows, nq))
            c_.append(np.tile(np.arange(nq) + nx * n, nx))
            r_.append(rows)
            c_.append(rows + nx)
        self.jac_sp, self.jac_map = _pattern(ng, nw, r_, c_)
        # Hessian, upper triangle: X_j X_j, X_j q per segment, and q q once
        r_, c_ = [], []
        iu = np.triu_indices(nx)
        for j in range(n):
            r_.append(iu[0] + nx * j)
            c_.append(iu[1] + nx * j)
            r_.append(np.repeat(np.arange(nx) + nx * j, nq))
            c_.append(np.tile(np.arange(nq) + nx * n, nx))
        iq = np.triu_indices(nq)
        r_.append(iq[0] + nx * n)
        c_.append(iq[1] + nx * n)
        self.iu, self.iq = iu, iq
        self.hess_sp, self.hess_map = _pattern(nw, nw, r_, c_)
        grad = _Callback("rig_grad_f", self, ["x", "p"], ["f", "grad_f_x"],
                         [ca.Sparsity.dense(nw, 1), ca.Sparsity.dense(0, 1)],
                         [ca.Sparsity.dense(1, 1), ca.Sparsity.dense(nw, 1)],
                         self._grad)  # fmt: skip
        jac = _Callback("rig_jac_g", self, ["x", "p"], ["g", "jac_g_x"],
                        [ca.Sparsity.dense(nw, 1), ca.Sparsity.dense(0, 1)],
                        [ca.Sparsity.dense(ng, 1), self.jac_sp], self._jac)  # fmt: skip
        hess = _Callback("rig_hess", self, ["x", "p", "lam_f", "lam_g"], ["triu_hess_gamma_x_x"],
                         [ca.Sparsity.dense(nw, 1), ca.Sparsity.dense(0, 1),
                          ca.Sparsity.dense(1, 1), ca.Sparsity.dense(ng, 1)],
                         [self.hess_sp], self._hess)  # fmt: skip
        f = _Callback("rig_f", self, ["x"], ["f"], [ca.Sparsity.dense(nw, 1)],
                      [ca.Sparsity.dense(1, 1)], self._f)  # fmt: skip
        g = _Callback("rig_g", self, ["x"], ["g"], [ca.Sparsity.dense(nw, 1)],
                      [ca.Sparsity.dense(ng, 1)], self._g)  # fmt: skip
        self._callbacks = [grad, jac, hess, f, g]
        return {"grad_f": grad, "jac_g": jac, "hess_lag": hess}

    def problem(self) -> dict[str, ca.MX]:
        """``nlpsol``'s problem (``x``, ``f``, ``g``) on the objective and constraints'
        callbacks; after :meth:`setup`."""
        w = ca.MX.sym("w", self.nw)
        f, g = self._callbacks[3:]
        return {"x": w, "f": f(w), "g": g(w)}

    def _f(self, args: list[np.ndarray]) -> list[Any]:
        _, q, R, _ = self.sens.values_at(args[0])
        R = R * self.row_weight
        return [ca.DM(0.5 * float(np.sum(R**2)) + 0.5 * self.prior * float(q @ q))]

    def _g(self, args: list[np.ndarray]) -> list[Any]:
        X, _, _, Xend = self.sens.values_at(args[0])
        return [ca.DM((Xend[:-1] - X[:, 1:].T).ravel())]

    def _weighted(self, w: np.ndarray) -> tuple[np.ndarray, ...]:
        X, q, R, Xend, JR, JX = self.sens.at(w)
        return X, q, R * self.row_weight, Xend, JR * self.row_weight[None, :, None], JX

    def _grad(self, args: list[np.ndarray]) -> list[Any]:
        X, q, R, _, JR, _ = self._weighted(args[0])
        f = 0.5 * float(np.sum(R**2)) + 0.5 * self.prior * float(q @ q)
        gz = np.einsum("jr,jrk->jk", R, JR)  # per segment, against (x0, q)
        grad = np.concatenate([gz[:, : self.nx].ravel(), gz[:, self.nx :].sum(axis=0)
                               + self.prior * q])  # fmt: skip
        return [ca.DM(f), ca.DM(grad)]

    def _jac(self, args: list[np.ndarray]) -> list[Any]:
        X, q, _, Xend, _, JX = self._weighted(args[0])
        g = (Xend[:-1] - X[:, 1:].T).ravel()
        nx, n = self.nx, self.n
        parts = []
        for j in range(n - 1):
            parts.append(JX[j, :, :nx].ravel())
            parts.append(JX[j, :, nx:].ravel())
            parts.append(-np.ones(nx))
        vals = np.concatenate(parts)
        return [ca.DM(g), ca.DM(self.jac_sp, vals[self.jac_map])]

    def _hess(self, args: list[np.ndarray]) -> list[Any]:
        lam_f = float(np.asarray(args[2]).ravel()[0])
        _, _, _, _, JR, _ = self._weighted(args[0])
        H = np.einsum("jri,jrk->jik", JR, JR)
        nx = self.nx
        parts = []
        for j in range(self.n):
            parts.append(H[j, :nx, :nx][self.iu])
            parts.append(H[j, :nx, nx:].ravel())
        Hqq = H[:, nx:, nx:].sum(axis=0) + self.prior * np.eye(self.nq)
        parts.append(Hqq[self.iq])
        vals = lam_f * np.concatenate(parts)
        return [ca.DM(self.hess_sp, vals[self.hess_map])]


class _Callback(ca.Callback):
    """A CasADi callback with fixed sparsities, evaluated by a Python function."""

    def __init__(self, name: str, owner: NlpDerivatives, names_in: list[str],
                 names_out: list[str], sp_in: list[ca.Sparsity], sp_out: list[ca.Sparsity],
                 fn: Any) -> None:  # fmt: skip
        ca.Callback.__init__(self)
        self.owner, self.names_in, self.names_out = owner, names_in, names_out
        self.sp_in, self.sp_out, self.fn = sp_in, sp_out, fn
        self.construct(name, {})

    def get_n_in(self) -> int:
        return len(self.sp_in)

    def get_n_out(self) -> int:
        return len(self.sp_out)

    def get_name_in(self, i: int) -> str:
        return self.names_in[i]

    def get_name_out(self, i: int) -> str:
        return self.names_out[i]

    def get_sparsity_in(self, i: int) -> ca.Sparsity:
        return self.sp_in[i]

    def get_sparsity_out(self, i: int) -> ca.Sparsity:
        return self.sp_out[i]

    def eval(self, args: Any) -> Any:
        return self.fn([np.asarray(a) for a in args])


def _pattern(nrow: int, ncol: int, rows: list[np.ndarray],
             cols: list[np.ndarray]) -> tuple[ca.Sparsity, np.ndarray]:  # fmt: skip
    """The sparsity of the triplets ``(rows, cols)`` and, per nonzero, its triplet's index."""
    sp, mapping = ca.Sparsity.triplet(nrow, ncol, np.concatenate(rows).tolist(),
                                      np.concatenate(cols).tolist(), False)  # fmt: skip
    return sp, np.asarray(mapping, dtype=int)

"""The physical laws the plants of :mod:`nhm_sym.plant` are assembled from.

Each is one piece of the paper's equations, written once in terms of the parameter
symbols: the critically-centred valve's flows (2), one cylinder's flows, volumes, force
and pressure derivatives (1)-(4), (6), Coulomb and LuGre friction (4), and a servo
valve's spool as a second-order lag of its command with its hard stop. They are kept
apart from the assemblies so that every plant (full, reduced, with or without valves)
reads the same law.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import sympy as sp

from .symbols import PARAM, ssqrt

P = PARAM


def valve_flows(u: sp.Expr, p_a: sp.Expr, p_b: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """Flows (into port A, out of port B) of a critically-centred 4/3 valve, eq. (2).

    For ``u >= 0`` the pump feeds A and B drains to tank; for ``u < 0`` the ports
    swap. ``max``/``min`` select the mode, and both are zero at ``u = 0``, so the
    modes meet continuously.
    """
    k = P["Cd"] * P["w"] * sp.sqrt(2 / P["rho"])
    q_a = k * (sp.Max(u, 0) * sp.sqrt(P["ps"] - p_a) + sp.Min(u, 0) * sp.sqrt(p_a))
    q_b = k * (sp.Max(u, 0) * sp.sqrt(p_b) + sp.Min(u, 0) * sp.sqrt(P["ps"] - p_b))
    return q_a, q_b


@dataclass(frozen=True)
class Cylinder:
    """One cylinder's equations (1)-(4), (6): sign ``+1`` for cylinder 1, ``-1`` for 2.

    Cylinder 2 is mounted the other way (eq. 4 and 6): its piston side pushes
    towards negative ``y2``.
    """

    i: int

    def sym(self, base: str) -> sp.Symbol:
        return P[f"{base}{self.i}"]

    def laws(
        self, y: sp.Expr, v: sp.Expr, p_rod: sp.Expr, p_pis: sp.Expr, u: sp.Expr, fr: sp.Expr
    ) -> dict[str, sp.Expr]:
        """Flows, volumes, piston force and pressure derivatives of this cylinder."""
        s = 1 if self.i == 1 else -1
        A, phi, y0, c = self.sym("A"), self.sym("phi"), self.sym("y0"), self.sym("c")
        Q_pis, Q_rod = valve_flows(u, p_pis, p_rod)  # eq. (2)
        q_bypass = self.sym("Cd") * self.sym("Ad") * sp.sqrt(2 / P["rho"]) * ssqrt(p_pis - p_rod)
        q_in = Q_pis - q_bypass  # eq. (1): q1 = Q1 - q5
        q_out = Q_rod - q_bypass  # q3 = Q3 - q5
        V_pis = A * (y0 + s * y)  # eq. (6)
        V_rod = phi * A * (y0 - s * y)
        dp_pis = P["beta"] / V_pis * (q_in - c * (p_pis - p_rod) - s * A * v)
        dp_rod = P["beta"] / V_rod * (-q_out - c * (p_rod - p_pis) + s * phi * A * v)
        force = s * (A * p_pis - phi * A * p_rod) - fr  # eq. (4), without the spring force
        return {
            "Q_pis": Q_pis, "Q_rod": Q_rod, "q_bypass": q_bypass, "q_in": q_in, "q_out": q_out,
            "V_pis": V_pis, "V_rod": V_rod, "dp_pis": dp_pis, "dp_rod": dp_rod, "force": force,
        }  # fmt: skip


def coulomb_friction(i: int, v: sp.Expr) -> sp.Expr:
    """``Fr_i = C_i sgn(v) + D_i v`` of eq. (4)."""
    return P[f"C{i}"] * sp.sign(v) + P[f"D{i}"] * v


def lugre_friction(i: int, v: sp.Expr, s: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """LuGre friction (Astrom and Canudas de Wit 2008): ``(Fr_i, s_i')``.

    ``s' = v - sigma0 |v| s / g(v)``, ``g(v) = Fc + (Fs - Fc) exp(-(v/vs)^2)``,
    ``Fr = sigma0 s + sigma1 s' + sigma2 v``, with ``Fc = C_i``, ``Fs = Fs_ratio C_i``
    and ``sigma2 = D_i``. At steady sliding ``Fr = g(v) sgn(v) + D_i v``.
    """
    Fc = P[f"C{i}"]
    g = Fc + (P["Fs_ratio"] - 1) * Fc * sp.exp(-((v / P["vs"]) ** 2))
    ds = v - P["sigma0"] * sp.Abs(v) * s / g
    return P["sigma0"] * s + P["sigma1"] * ds + P[f"D{i}"] * v, ds


def _pressing(x: sp.Expr, v: sp.Expr, limit: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """1 where the spool is on its upper (lower) stop and not moving inward, else 0.

    ``Min(1 + sign(d), 1)`` is the indicator of ``d >= 0`` (1 at ``d = 0``, where a held
    spool sits), written with nodes every emitter has (``sign``, ``Min``).
    """

    def nonneg(d: sp.Expr) -> sp.Expr:
        return sp.Min(1 + sp.sign(d), 1)

    return nonneg(x - limit) * nonneg(v), nonneg(-limit - x) * nonneg(-v)


def valve_rows(
    x: sp.Symbol, v: sp.Symbol, u: sp.Expr, stop: bool = True
) -> tuple[sp.Expr, sp.Expr]:
    """``(x', v')`` of one spool: ``v' = wv^2 (u - x) - 2 zeta_v wv v``, ``wv = 2 pi f_v``.

    With ``stop``, the rates are clamped at ``|x| = xv_max`` as
    :class:`~nhm_sym.plant.ValveStop` says: on the upper stop and not moving inward,
    ``x' = 0`` and ``v' = min(v', 0)`` (mirrored on the lower one). ``stop=False`` is the
    unbounded linear lag.
    """
    # 2 pi as a double constant, not sympy's pi: every emitter prints numbers, not all know pi
    wv = sp.Float(2 * math.pi) * P["f_v"]
    acc = wv**2 * (u - x) - 2 * P["zeta_v"] * wv * v
    if not stop:
        return v, acc
    up, lo = _pressing(x, v, P["xv_max"])
    return v * (1 - up - lo), acc - up * sp.Max(acc, 0) - lo * sp.Min(acc, 0)

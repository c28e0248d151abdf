"""Every design's emitted errors and adaptation laws against the laws as the docs write them.

test_casadi_vs_lambdify holds each emitted function to the sympy expressions of its spec;
the rig designs' tests held only ``u`` to the sympy design. Here the emitted ``e`` and
``dhat_dot`` of every design are held to laws typed from docs/design.md, docs/ours.md and
the gain tables' stated laws (``Fhat1' = gF1 e2`` ...), in numpy, at seeded in-domain points:

- ``e``: each error the step's state minus its desired value, the desired values read from
  the emitted virtual controls (the first, ``y - r``, and the rig designs' errors by hand);
  the rig designs take theirs against the reference as old as the measurement,
  ``r(t - Tm)`` by its Taylor series through the last derivative the law reads
  (docs/valve_range.md, "What the designs do about the valve"), and against ``r`` itself
  with the lead's gains zeroed;
- ``dhat_dot``: the smooth paper law ``Dhat' = e tanh(e/eps)/q`` (unit weights), or our
  gradient law with sigma-modification, ``theta' = g e - s theta``, projected onto
  ``[-max, max]``: within ``layer`` of a bound the outward part of the rate is scaled
  down linearly to zero at the bound. Points are drawn inside, in the layer and on the
  bound of every projection.

:data:`DOCUMENTED` is the table of the laws: a term added to a design's law is one entry
(or one field) here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
import pytest

from nhm_sym import generated

SEED = 3001
N_POINTS = 60
"""Per region (inside, in the layer, on the bound): both signs of every estimate."""
RTOL = 1e-12
"""The documented law against the emitted one: the same few operations, rounded apart by
the emitter's common subexpressions; the projection's factor is exact at the bound."""
ATOL_ULPS = 16.0
"""Absolute floor in ulps of the terms' magnitudes (a sigma term cancelling a gradient one)."""

Point = dict[str, float]


@dataclass(frozen=True)
class Law:
    """One estimate's documented law.

    ``kind``: ``"smooth"``, ``Dhat' = e tanh(e/eps)/q`` with ``q = gain``; ``"gradient"``,
    ``theta' = gain e phi - sigma theta``, projected onto ``[-bound, bound]`` with layer
    ``layer`` (a parameter name, or ``(name, factor)`` for ``factor * name``); ``phi`` is 1,
    or the :data:`REGRESSORS` entry ``regressor`` names.
    """

    estimate: str
    error: str
    kind: str
    gain: str
    eps: str | None = None
    sigma: str | None = None
    bound: str | None = None
    layer: str | tuple[str, float] | None = None
    regressor: str | None = None


def _leakage_shape(i: int, z: Mapping[str, float], p: Mapping[str, float], force: float) -> float:
    # docs/valve_range.md: s_i (p_rod - p_pis - dp_hold)/(ps/3), dp_hold the piston's at rest
    p_pis, p_rod = (z["p1"], z["p3"]) if i == 1 else (z["p2"], z["p4"])
    a, phi = p[f"A{i}"], p[f"phi{i}"]
    hold = (p["ps"] * (1 - phi) - 2 * force / a) / (1 + phi)
    return (1.0 if i == 1 else -1.0) * (p_rod - p_pis - hold) / (p["ps"] / 3)


def _mass_shape(z: Mapping[str, float], p: Mapping[str, float]) -> float:
    phi1, phi2 = (_leakage_shape(i, z, p, p["Fpre"]) for i in (1, 2))
    return (p["d1"] * phi1 + p["d2"] * phi2) / (p["d1"] + p["d2"])


def _squeeze_shape(z: Mapping[str, float], p: Mapping[str, float]) -> float:
    return _leakage_shape(1, z, p, p["Fpre"]) - _leakage_shape(2, z, p, p["Fpre"])


REGRESSORS = {
    "leakage 1": lambda z, p: _leakage_shape(1, z, p, 0.0),
    "leakage, mass": _mass_shape,
    "leakage, squeeze": _squeeze_shape,
}
"""The rig designs' leakage estimates' regressors, as docs/valve_range.md writes them."""


def _layer(law: Law, p: Mapping[str, float]) -> float:
    assert law.layer is not None
    if isinstance(law.layer, tuple):
        return law.layer[1] * p[law.layer[0]]
    return p[law.layer]


DOCUMENTED: dict[str, tuple[Law, ...]] = {
    # docs/design.md, "The paper's error systems": Dhat_j s(e) at the steps of (31), (46)
    "nhm_paper_reduced_ctrl": (
        Law("Dhat1", "e2", "smooth", "q1", eps="eps_vel"),
        Law("Dhat2", "e3", "smooth", "q2", eps="eps_p"),
    ),
    "nhm_paper_ctrl": (
        Law("Dhat1", "e2", "smooth", "q1", eps="eps_vel"),
        Law("Dhat2", "e4", "smooth", "q2", eps="eps_vel"),
        Law("Dhat3", "e9", "smooth", "q3", eps="eps_p"),
        Law("Dhat4", "e2", "smooth", "q4", eps="eps_vel"),
        Law("Dhat5", "e6", "smooth", "q5", eps="eps_vel"),
        Law("Dhat6", "e10", "smooth", "q6", eps="eps_p"),
    ),
    # docs/ours.md, "Estimates"; the laws as the gain tables state them (reduced.py, full.py)
    "nhm_reduced_ctrl": (
        Law("Fhat1", "e2", "gradient", "gF1", sigma="sF1", bound="Fmax1", layer="Flay1"),
        Law("Dhat1", "e3", "gradient", "gD1", sigma="sD1", bound="Dmax1", layer="Dlay1"),
    ),
    "nhm_ctrl": (
        Law("FhatM", "e3", "gradient", "gFM", sigma="sF", bound="Fmax", layer="Flay"),
        Law("DhatM", "e4", "gradient", "gDM", sigma="sD", bound="DmaxM", layer=("DmaxM", 0.1)),
        Law("FhatS", "e6", "gradient", "gFS", sigma="sF", bound="Fmax", layer="Flay"),
        Law("DhatS", "e7", "gradient", "gDS", sigma="sD", bound="DmaxS", layer=("DmaxS", 0.1)),
    ),
    # docs/ours.md, "The rig designs"; rig.py: Qhat' = gQ e, Chat' = gC e phi, projected,
    # sigma-modified
    "nhm_rig_reduced_ctrl": (
        Law("Qhat1", "e1", "gradient", "gQ1", sigma="sQ1", bound="Qmax1", layer="Qlay1"),
        Law(
            "Chat1",
            "e1",
            "gradient",
            "gC1",
            sigma="sQ1",
            bound="Qmax1",
            layer="Qlay1",
            regressor="leakage 1",
        ),
    ),
    "nhm_rig_ctrl": (
        Law("QhatM", "e1", "gradient", "gQM", sigma="sQM", bound="QmaxM", layer="QlayM"),
        Law(
            "ChatM",
            "e1",
            "gradient",
            "gCM",
            sigma="sQM",
            bound="QmaxM",
            layer="QlayM",
            regressor="leakage, mass",
        ),
        Law("QhatS", "e5", "gradient", "gQS", sigma="sQS", bound="QmaxS", layer="QlayS"),
        Law(
            "ChatS",
            "e5",
            "gradient",
            "gCS",
            sigma="sQS",
            bound="QmaxS",
            layer="QlayS",
            regressor="leakage, squeeze",
        ),
    ),
}


def regressor(law: Law, z: Mapping[str, float], p: Mapping[str, float]) -> float:
    """``phi`` of a gradient law at the states ``z``: 1, or its :data:`REGRESSORS` entry."""
    return 1.0 if law.regressor is None else float(REGRESSORS[law.regressor](z, p))


def documented_rate(law: Law, e: float, theta: float, p: Mapping[str, float],
                    z: Mapping[str, float] | None = None) -> float:  # fmt: skip
    """The law of ``law`` at error ``e``, estimate ``theta`` and states ``z``, typed from the
    docs."""
    if law.kind == "smooth":
        assert law.eps is not None
        return e * np.tanh(e / p[law.eps]) / p[law.gain]
    assert law.kind == "gradient" and law.bound is not None
    phi = regressor(law, z or {}, p)
    rate = p[law.gain] * e * phi - (p[law.sigma] * theta if law.sigma else 0.0)
    bound, layer = p[law.bound], _layer(law, p)
    if rate > 0:  # outwards through the upper bound: scaled to zero at it
        return rate * min(1.0, max(0.0, (bound - theta) / layer))
    return rate * min(1.0, max(0.0, (theta + bound) / layer))


# ------------------------------------------------------------------------ the errors


def _piston_forces(z: Point, p: Mapping[str, float]) -> tuple[float, float]:
    """``f_i = A_i (p_i - phi_i p_rod,i)`` (docs/ours.md, "Complete design: outputs")."""
    f1 = p["A1"] * (z["p1"] - p["phi1"] * z["p3"])
    f2 = p["A2"] * (z["p2"] - p["phi2"] * z["p4"])
    return f1, f2


def measured_reference(r: list[float], p: Mapping[str, float]) -> float:
    """``r(t - Tm) = sum_k (-Tm)^k r^(k)/k!`` over the derivatives the law reads: the rig
    designs' reference as old as the measurement (docs/valve_range.md)."""
    return sum((-p["Tm"]) ** k / math.factorial(k) * r_k for k, r_k in enumerate(r))


def documented_errors(name: str, z: Point, r: list[float], xd: Point, p: Mapping[str, float]):
    """Each error as the docs define it: the step's state minus its desired value."""
    if name in ("nhm_paper_reduced_ctrl", "nhm_reduced_ctrl"):
        return {"e1": z["y1"] - r[0], "e2": z["v1"] - xd["v1d"], "e3": z["p1"] - xd["p1d"]}
    if name == "nhm_paper_ctrl":
        return {"e1": z["x"] - r[0], "e2": z["v"] - xd["z2d"], "e3": z["y1"] - xd["z3d"],
                "e4": z["v1"] - xd["z4d"], "e9": z["p1"] - xd["z9d"], "e5": z["y2"] - xd["z5d"],
                "e6": z["v2"] - xd["z6d"], "e10": z["p2"] - xd["z10d"]}  # fmt: skip
    sigma_r = p["Fpre"] * (1 / p["k1"] + 1 / p["k2"]) if "Fpre" in p else 0.0
    if name == "nhm_ctrl":
        f1, f2 = _piston_forces(z, p)
        zeta = p["k1"] * z["y1"] + p["k2"] * z["y2"] + p["d1"] * z["v1"] + p["d2"] * z["v2"]
        zeta /= p["m"]
        f_d = (p["d1"] * f1 / p["m1"] - p["d2"] * f2 / p["m2"]) / p["m"]
        f_s = f1 / p["m1"] + f2 / p["m2"]
        return {"e1": z["x"] - r[0], "e2": z["v"] - xd["vd"], "e3": zeta - xd["zetad"],
                "e4": f_d - xd["F_Dd"], "e5": z["y1"] - z["y2"] - sigma_r,
                "e6": z["v1"] - z["v2"] - xd["sigma_dotd"], "e7": f_s - xd["F_Sd"]}  # fmt: skip
    if name == "nhm_rig_reduced_ctrl":
        return {"e1": z["y1"] - measured_reference(r, p)}
    if name == "nhm_rig_ctrl":  # the squeeze's set point is constant: nothing to age
        return {"e1": z["x"] - measured_reference(r, p), "e5": z["y1"] - z["y2"] - sigma_r}
    raise AssertionError(f"no documented errors for {name}")


# ------------------------------------------------------------------------ the points

VIRTUAL = {
    "nhm_paper_reduced_ctrl": "nhm_paper_reduced_virtual",
    "nhm_paper_ctrl": "nhm_paper_virtual",
    "nhm_reduced_ctrl": "nhm_reduced_virtual",
    "nhm_ctrl": "nhm_virtual",
}
"""The emitted virtual controls of a law (the rig designs have one step: none)."""

STATE_RANGES = {"m": 0.05, "m/s": 0.1, "Pa": (5e5, 7.5e6)}
"""Positions within +-50 mm (half the stroke), velocities +-0.1 m/s, pressures (5, 75) bar."""
REFERENCE_SPANS = (0.02, 0.1, 1.0, 20.0, 400.0, 8000.0)
"""``r`` within +-20 mm, then its derivatives (m/s, m/s^2, ...) of the size the 20 rad/s
reference filter gives a 10 mm step: the rig designs' ``r(t - Tm)`` reads every one, its
last term (``Tm^4/24 r''''``, 2e-11 m at 1 ms) a thousand times the errors' tolerance."""
NO_LEAD = {"Tm": 0.0, "Tv": 0.0, "Tv2": 0.0}
"""The rig designs' lead gains zeroed, as the gain rule gives them in the ideal loop."""


class Emitted:
    """An emitted law (and its virtual controls) with its default parameters, by name."""

    def __init__(self, name: str, overrides: Mapping[str, float] | None = None) -> None:
        self.name = name
        self.entry = generated.entry(name)
        self.f = generated.load(name)
        self.params = dict(zip(self.entry["params"]["elements"],
                               self.entry["params"]["defaults"], strict=True))  # fmt: skip
        unknown = sorted(set(overrides or {}) - set(self.params))
        assert not unknown, f"{name} has no parameters {unknown}"
        self.params |= dict(overrides or {})
        self.pv = np.array([self.params[k] for k in self.entry["params"]["elements"]])
        ports = self.entry["inputs"]
        self.states, self.refs, self.estimates = (tuple(pt["elements"]) for pt in ports)
        self.units = tuple(ports[0]["units"])
        errors = self.entry["outputs"][2]
        self.error_units = dict(zip(errors["elements"], errors["units"], strict=True))
        self.virtual = generated.load(VIRTUAL[name]) if name in VIRTUAL else None
        self.virtual_names = (tuple(generated.entry(VIRTUAL[name])["outputs"][0]["elements"])
                              if name in VIRTUAL else ())  # fmt: skip

    def point(self, rng: np.random.Generator, estimates: np.ndarray) -> tuple:
        z = []
        for unit in self.units:
            span = STATE_RANGES[unit]
            z.append(rng.uniform(*span) if isinstance(span, tuple) else rng.uniform(-span, span))
        assert len(self.refs) <= len(REFERENCE_SPANS), f"{self.name}: {self.refs}"
        r = [rng.uniform(-span, span) for span in REFERENCE_SPANS[: len(self.refs)]]
        return np.array(z), np.array(r), estimates

    def __call__(self, z, r, dhat) -> dict[str, dict[str, float]]:
        u, rate, e = (np.array(v, dtype=float).ravel() for v in self.f(z, r, dhat, self.pv))
        out = self.entry["outputs"]
        res = {o["name"]: dict(zip(o["elements"], v, strict=True))
               for o, v in zip(out, (u, rate, e), strict=True)}  # fmt: skip
        if self.virtual is not None:
            xd = np.array(self.virtual(z, r, dhat, self.pv), dtype=float).ravel()
            res["xd"] = dict(zip(self.virtual_names, xd, strict=True))
        else:
            res["xd"] = {}
        return res


def estimate_regions(em: Emitted, rng: np.random.Generator) -> list[tuple[str, np.ndarray]]:
    """Estimates inside their projections, in the layers and on the bounds (both signs);
    the paper's (no projection) over a range as wide as ours reach."""
    laws = {law.estimate: law for law in DOCUMENTED[em.name]}
    out = []
    for region in ("inside", "layer", "bound"):
        for _ in range(N_POINTS):
            values = []
            for name in em.estimates:
                law = laws[name]
                sign = rng.choice([-1.0, 1.0])
                if law.bound is None:
                    values.append(abs(rng.normal()) * 10.0)
                    continue
                bound, layer = em.params[law.bound], _layer(law, em.params)
                magnitude = {"inside": rng.uniform(0.0, bound - layer),
                             "layer": rng.uniform(bound - layer, bound),
                             "bound": bound}[region]  # fmt: skip
                values.append(sign * magnitude)
            out.append((region, np.array(values)))
    return out


def _close(got: float, want: float, scale: float) -> bool:
    return abs(got - want) <= RTOL * abs(want) + ATOL_ULPS * np.finfo(float).eps * scale


LEAKAGE_GAINS_TRIED = {"nhm_rig_reduced_ctrl": ("1",), "nhm_rig_ctrl": ("M", "S")}
"""The rig laws' leakage gains ``gC`` are zero at the rig preset (the gain rule: the loop
rejects the leakage there), which would hide their gradient term; the laws are checked with
``gC`` at half the chain's ``gQ``, so that a law reading ``gQ`` for ``Chat`` is caught."""


def _leakage_gains_tried(name: str) -> dict[str, float]:
    defaults = Emitted(name).params
    return {f"gC{s}": 0.5 * defaults[f"gQ{s}"] for s in LEAKAGE_GAINS_TRIED.get(name, ())}


@pytest.fixture(scope="module", params=list(DOCUMENTED))
def emitted(request: pytest.FixtureRequest) -> Emitted:
    return Emitted(request.param, _leakage_gains_tried(request.param))


def test_every_estimate_and_error_is_documented(emitted: Emitted) -> None:
    """The table covers each emitted estimate once, and names errors the law emits."""
    laws = DOCUMENTED[emitted.name]
    assert tuple(law.estimate for law in laws) == emitted.estimates
    errors = tuple(emitted.entry["outputs"][2]["elements"])
    assert {law.error for law in laws} <= set(errors)


def assert_errors_as_documented(emitted: Emitted, rng: np.random.Generator) -> None:
    for _, dhat in estimate_regions(emitted, rng)[:N_POINTS]:
        z, r, _ = emitted.point(rng, dhat)
        out = emitted(z, r, dhat)
        zp = dict(zip(emitted.states, z, strict=True))
        want = documented_errors(emitted.name, zp, list(r), out["xd"], emitted.params)
        assert set(want) == set(out["e"])
        for k, w in want.items():
            # the states of the error's own unit (a position error is not rounded at the
            # size of a pressure); all of them where no state has it (nhm_ctrl's e3, e4)
            same = [abs(zp[s]) for s, unit in zip(emitted.states, emitted.units, strict=True)
                    if unit == emitted.error_units[k]]  # fmt: skip
            scale = abs(w) + max(same or [abs(v) for v in zp.values()])
            assert _close(out["e"][k], w, scale), (emitted.name, k, out["e"][k], w)


def test_errors_as_documented(emitted: Emitted) -> None:
    rng = np.random.default_rng([SEED, list(DOCUMENTED).index(emitted.name)])
    assert_errors_as_documented(emitted, rng)


@pytest.mark.parametrize("name", ["nhm_rig_reduced_ctrl", "nhm_rig_ctrl"])
def test_rig_errors_without_the_lead_are_against_the_reference_itself(name: str) -> None:
    """With ``Tm = Tv = Tv2 = 0`` the documented ``r(t - Tm)`` is ``r``: the emitted error
    follows the gain, not a value folded in at generation."""
    emitted = Emitted(name, NO_LEAD)
    assert measured_reference([0.01, 0.1, 1.0], emitted.params) == 0.01
    assert_errors_as_documented(emitted, np.random.default_rng([SEED + 2, len(name)]))


def test_adaptation_laws_as_documented_inside_in_the_layer_and_on_the_bound(
    emitted: Emitted,
) -> None:
    rng = np.random.default_rng([SEED + 1, list(DOCUMENTED).index(emitted.name)])
    seen: dict[str, set[str]] = {}
    for region, dhat in estimate_regions(emitted, rng):
        z, r, _ = emitted.point(rng, dhat)
        out = emitted(z, r, dhat)
        zp = dict(zip(emitted.states, z, strict=True))
        for law, theta in zip(DOCUMENTED[emitted.name], dhat, strict=True):
            e = out["e"][law.error]
            want = documented_rate(law, e, float(theta), emitted.params, zp)
            got = out["dhat_dot"][f"d{law.estimate}"]
            phi = regressor(law, zp, emitted.params) if law.kind == "gradient" else 1.0
            terms = abs(emitted.params[law.gain] * e * phi) + abs(theta) * (
                emitted.params[law.sigma] if law.sigma else 0.0
            ) if law.kind == "gradient" else abs(want)  # fmt: skip
            assert _close(got, want, terms), (emitted.name, law.estimate, region, got, want)
            if want != 0.0:
                seen.setdefault(law.estimate, set()).add("out" if want * theta > 0 else "in")
    for name, directions in seen.items():  # the points reached both directions of each law
        assert directions == {"in", "out"} or DOCUMENTED[emitted.name][0].kind == "smooth", name

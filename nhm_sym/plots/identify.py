"""An identification's fit at a glance: measured against model per channel, and the residuals.

What ``nhm-sym identify`` draws beside the rig file it writes (:mod:`nhm_sym.identify.run`).
Positions in mm, pressures in bar.
"""

from __future__ import annotations

from pathlib import Path

from ..identify.run import Identification

__all__ = ["plot_fit"]


def plot_fit(ident: Identification, path: str | Path) -> None:
    """Measured vs model per channel, and each residual, into a PNG at ``path``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    est = ident.estimate
    n = len(est.channels)
    fig, axes = plt.subplots(n, 2, figsize=(11, 1.9 * n), sharex=True, squeeze=False,
                             constrained_layout=True)  # fmt: skip
    for c, name in enumerate(est.channels):
        pressure = ident.model.roles[ident.model.states.index(name)] == "pressure"
        scale, unit = (1e-5, "bar") if pressure else (1e3, "mm")
        ax, res = axes[c]
        ax.plot(est.t, est.readings[:, c] * scale, lw=0.6, label="measured")
        ax.plot(est.t, est.predicted[:, c] * scale, lw=0.8, ls="--", label="model")
        ax.set_ylabel(f"{name} [{unit}]")
        res.plot(est.t, (est.readings[:, c] - est.predicted[:, c]) * scale, lw=0.5)
        res.set_ylabel(f"residual [{unit}]")
        ax.set_title(f"{name}: nrmse {est.nrmse[name]:.3g}", fontsize=8)
    axes[0][0].legend(fontsize=7)
    axes[-1][0].set_xlabel("t [s]")
    axes[-1][1].set_xlabel("t [s]")
    fig.savefig(str(path), dpi=110)
    plt.close(fig)

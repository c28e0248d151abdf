"""Figures, drawn from runs the experiments and the simulator make.

:mod:`.paper` (the paper's Figs. 4-7 and one CSV per case), :mod:`.comparison` (our
designs beside the paper's, adaptation on and off), :mod:`.sweep` (the sweep's maps),
:mod:`.result` (one run at a glance, :func:`plot_result`). Matplotlib is imported only
when a figure is drawn, so importing the package is cheap.
"""

from .result import plot_result

__all__ = ["plot_result"]

"""Identify a rig's unknowns from its log, and design the experiment that makes the log.

:mod:`~nhm_sym.identify.log` (the CSV layout, the gross-fault checks),
:mod:`~nhm_sym.identify.model` (the sampled model: emitted valve plant, sensors),
:mod:`~nhm_sym.identify.estimate` (multiple shooting, IPOPT, Gauss-Newton),
:mod:`~nhm_sym.identify.starts` (where each segment starts),
:mod:`~nhm_sym.identify.statistics` (standard errors, correlations, what is not identified).
"""

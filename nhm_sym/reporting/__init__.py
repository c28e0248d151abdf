"""Reports: what the CLI prints and writes, composed from the experiments and the plots.

Experiments compute (:mod:`nhm_sym.experiments`), plots draw (:mod:`nhm_sym.plots`), and
the modules here run the first, hand the results to the second and write the files:
:mod:`.simulate`, :mod:`.sil`, :mod:`.campaign`, :mod:`.sweep`, :mod:`.analysis`; the
CLI's handlers (:mod:`.commands`) and its scenario options (:mod:`.scenario_args`).
"""

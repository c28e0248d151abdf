"""The continuous-time loop: the closed loop assembled as one CasADi function of ``(t, X)``
(:mod:`.assembly`), integrated by ``solve_ivp`` (:mod:`.scipy_stepper`, with the
stick-slip restarts of :mod:`.stickslip`) or CasADi's CVODES (:mod:`.cvodes`); the
``continuous-python`` backend of :func:`nhm_sym.sim.simulate` (:mod:`.python`)."""

"""The sampled (rig) loop: sensors (:mod:`.sensors`), velocity estimation
(:mod:`.velocity`), the plant over one sample with the command held (:mod:`.interval`:
CVODES; :mod:`.rosenbrock`: ROS2), and the loop that strings them together per sample,
the ``sampled-python`` backend of :func:`nhm_sym.sim.simulate` (:mod:`.loop`)."""

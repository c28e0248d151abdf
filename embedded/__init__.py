"""Cross builds and processor-in-the-loop runs of the generated C controllers on Cortex-M.

A folder of the repository, not part of the installed package: ``trace`` records the
closed-loop rig traces on the host, ``pil`` builds and runs the harness in QEMU and on the
host, ``measure`` sizes the images (flash, RAM, stack, instructions per step), ``misra``
runs cppcheck's MISRA C:2012 addon over ``generated/c``. See docs/embedded.md.
"""

"""Jinja templates for the emitted C code; installed as the package ``nhm_sym.templates``.

Read them with ``importlib.resources.files("nhm_sym.templates")``.
"""

"""Package list for setuptools; all other metadata lives in pyproject.toml.

``nhm_sym`` and every subpackage are discovered automatically, and the top-level
``templates/`` folder is added as the package ``nhm_sym.templates`` (its directory
mapping and package data are declared in pyproject.toml).
"""

from setuptools import find_packages, setup

setup(packages=[*find_packages(include=["nhm_sym", "nhm_sym.*"]), "nhm_sym.templates", "nhm_sym._generated"])

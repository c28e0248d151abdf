# nhm-sym developer entry points (GNU make).
VENV ?= .venv
PY = $(VENV)/bin/python

.PHONY: setup demo test docs generate update-generated derive lint figures sweep campaign rig-table range range-docs \
	bench fmu mutants clean embedded embedded-report

# Create the venv if missing and install the package (editable) with dev tools;
# redone whenever the packaging files change.
$(VENV)/.installed: pyproject.toml setup.py
	test -x $(PY) || python3 -m venv $(VENV)
	$(PY) -m pip install -e '.[dev]'
	touch $@

setup: $(VENV)/.installed

# Into build/demo (ignored by git): a fresh clone stays clean.
demo: setup
	$(PY) -m nhm_sym.cli demo --out build/demo

# The suite over TEST_WORKERS processes (pytest-xdist), a test file per worker at a time:
# a file's module fixtures are then built once.
TEST_WORKERS ?= 2
test: setup
	$(PY) -m pytest -q -rs -n $(TEST_WORKERS) --dist loadfile

# The documentation (Sphinx + MyST; the API reference from the docstrings) into build/docs;
# a warning fails it. tests/test_docs_build.py runs the same build into a temporary folder.
docs: setup
	$(PY) -m sphinx -W --keep-going -b html -c docs . build/docs

generate: setup
	$(PY) -m nhm_sym.cli generate --out generated

update-generated: generate

derive: setup
	$(PY) -m nhm_sym.cli derive --design paper

lint: setup
	$(PY) -m ruff check nhm_sym tests && $(PY) -m ruff format --check nhm_sym tests && $(PY) -m mypy nhm_sym

# The committed figures and tables, refreshed on purpose (the commands' own --out defaults
# are under build/, so that no run overwrites a committed file by accident).
figures: setup
	$(PY) -m nhm_sym.cli figures --out figures

sweep: setup
	$(PY) -m nhm_sym.cli sweep --out figures

campaign: setup
	$(PY) -m nhm_sym.cli campaign --out figures

rig-table: setup
	$(PY) -m nhm_sym.cli rig-table --out figures

# Issue 26's range, every default point with the margins (docs/valve_range.md says how long);
# range-docs pastes its tables into docs/valve_range.md and the README (tests/test_range_docs.py).
range: setup
	$(PY) -m nhm_sym.cli range --out figures --margins

range-docs: setup
	$(PY) -c "from pathlib import Path; from nhm_sym.reporting.range_docs import paste_docs; \
	paste_docs(Path('figures'), [Path('docs/valve_range.md'), Path('README.md')])"

bench: setup
	$(PY) bench/run.py

# FMI 2.0 FMUs of every plant (Model Exchange + Co-Simulation) and every design's controller
# (Co-Simulation) in the manifest: build/fmu/<name>.fmu.
fmu: setup
	$(PY) -m nhm_sym.cli fmu --generated generated --out build/fmu

# Every generated stateful controller cross-compiled for the Cortex-M4F (float) and the
# Cortex-M7 (double), as processor-in-the-loop images for QEMU, and the host harnesses they
# are compared with: build/embedded/ (embedded/Makefile; docs/embedded.md).
embedded:
	$(MAKE) -C embedded BUILD=$(CURDIR)/build/embedded

# Runs every image in QEMU over its rig trace, prints the size and instruction table and
# puts it into docs/embedded.md and BENCHMARKS.md.
embedded-report: setup embedded
	$(PY) -m embedded.report --build build/embedded --pages

# Plant each mutation of tests/mutation/mutants.toml in a temporary copy, regenerate, run its
# killer tests; fails if one survives. Rewrites tests/mutation/REPORT.md.
mutants: setup
	$(PY) tests/mutation/run.py

# Build artefacts and caches only: generated/, figures/ and the venv are kept.
clean:
	rm -rf build dist *.egg-info bench/_build .pytest_cache .mypy_cache .ruff_cache
	find . -path ./$(VENV) -prune -o -name __pycache__ -type d -prune -exec rm -rf {} +
	find . -path ./$(VENV) -prune -o \( -name '*.pyc' -o -name '*.o' -o -name '*.so' \) -type f -exec rm -f {} +

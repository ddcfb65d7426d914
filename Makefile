# One entry point. `make figures` and `make test` set up .venv/ first when it is missing or
# older than pyproject.toml or constraints.txt (the pinned dependency lists) or the C kernels
# (built by the install).
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
NOTEBOOKS := $(sort $(wildcard notebooks/*.ipynb))
# uv installs the same pinned wheels as pip, several times faster (setup only; not a dependency).
# --compile-bytecode and compileall write the .pyc files pip would: without them every process
# compiles numpy, scipy and paper_lib from source where PYTHONDONTWRITEBYTECODE is set (1.7 s
# of the claims command, 0.35 s of --help, measured 2026-12-25).
UV_VERSION := 0.13.15
JOBS ?= $(shell $(PYTHON) -c "import os; print(len(os.sched_getaffinity(0)))" 2>/dev/null || echo 2)

.PHONY: setup figures test site bench clean-venv

setup: $(STAMP)

$(STAMP): pyproject.toml constraints.txt $(wildcard paper_lib/method/*.c paper_lib/method/*.h)
	@echo "setting up $(VENV) from the pins in pyproject.toml and constraints.txt (uv: about 20 s with a warm cache)"
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check uv==$(UV_VERSION)
	$(VENV)/bin/uv pip install --quiet --compile-bytecode --python $(PY) -c constraints.txt -e '.[dev]'
	$(PY) -m compileall -q paper_lib
	$(PY) -m ipykernel install --prefix $(VENV) --name python3 >/dev/null
	touch $(STAMP)

# Executes every notebook in place (outputs are committed) and writes figures/.
figures: $(STAMP)
	$(PY) -m paper_lib figures

# Test files run side by side, one per core (pytest-xdist); each notebook is one test file. The
# slowest tests are listed at the end (README, "Performance", says why any takes over 30 s).
test: $(STAMP)
	$(PY) -m pytest -n $(JOBS) --dist loadfile --durations=15

# The static website, from the committed notebooks without executing them: build/site/.
site: $(STAMP)
	$(PY) -m paper_lib site

# The model's timings, then the command line's, old against new in one run.
bench: $(STAMP)
	$(PY) -m paper_lib.bench model
	$(PY) -m paper_lib.bench commands

clean-venv:
	rm -rf $(VENV)

# One entry point. `make figures` and `make test` set up .venv/ first when it is missing or
# older than pyproject.toml or constraints.txt (the pinned dependency lists).
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
NOTEBOOKS := $(sort $(wildcard notebooks/*.ipynb))
JOBS ?= $(shell $(PYTHON) -c "import os; print(len(os.sched_getaffinity(0)))" 2>/dev/null || echo 2)

.PHONY: setup figures test site bench clean-venv clean-cache

setup: $(STAMP)

$(STAMP): pyproject.toml constraints.txt
	@echo "setting up $(VENV) from the pins in pyproject.toml and constraints.txt (about a minute with a warm pip cache)"
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -c constraints.txt -e '.[dev]'
	$(PY) -m ipykernel install --prefix $(VENV) --name python3 >/dev/null
	touch $(STAMP)

# Executes every notebook in place (outputs are committed) and writes figures/.
figures: $(STAMP)
	$(PY) -m paper_lib figures

# Test files run side by side, one per core (pytest-xdist); each notebook is one test file.
test: $(STAMP)
	$(PY) -m pytest -n $(JOBS) --dist loadfile

# The static website, from the committed notebooks without executing them: build/site/.
site: $(STAMP)
	$(PY) -m paper_lib site

# The model's timings, then the command line's, old against new in one run.
bench: $(STAMP)
	$(PY) -m paper_lib.bench
	$(PY) -m paper_lib.bench commands

clean-venv:
	rm -rf $(VENV)

# The fits make test and make figures keep between runs (paper_lib/method/_memo.py).
clean-cache:
	rm -rf data/cache/fits

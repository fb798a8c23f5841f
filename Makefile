# Two commands on a fresh machine: `make run` and `make test`.
PYTHON ?= python3.11
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
# lasmp's bytecode, compiled ahead (pip compiles the other packages it installs; the editable lasmp
# is not): where PYTHONDONTWRITEBYTECODE is set, as on this project's machines, every Snakemake
# process and job would otherwise compile the lasmp modules it imports again (0.5-0.8 s of a no-op
# rerun's 3 s, measured). Up to date it takes 0.1 s; edited modules are compiled again.
BYTECODE = $(BIN)/python -m compileall -q src

.PHONY: run test venv bench report clean

$(STAMP): requirements.lock pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -r requirements.lock
	$(BIN)/python -m pip install --quiet --no-deps -e .
	$(BYTECODE)
	touch $(STAMP)

venv: $(STAMP)

run: $(STAMP)
	$(BYTECODE)
	$(BIN)/snakemake --profile profiles/default

# The Snakemake report (results/report.html): every figure with its caption, and the run's summary.
report: run
	$(BIN)/snakemake --report results/report.html

# pytest-xdist workers, a test module to a worker (--dist loadscope): a module's
# fixtures and cached references (the end-to-end pipeline runs, the mpmath and time-stepping
# references) are computed once, as in one process; in collection order (--no-loadscope-reorder),
# which puts the longest, end-to-end workflow modules first (tests/conftest.py). On a slow 2-core
# host: 7.3 min, against 17.7 in one process. `$(BIN)/python -m pytest tests/...` runs a part in one.
# Two workers, the project's machines' cores, unless told (`make test TEST_WORKERS=4`): xdist's `auto`
# counts physical cores (psutil), one on a VM whose two vCPUs share a core.
TEST_WORKERS ?= 2
test: $(STAMP)
	$(BYTECODE)
	$(BIN)/python -m pytest -q -n $(TEST_WORKERS) --dist loadscope --no-loadscope-reorder

bench: $(STAMP)
	for b in benchmarks/bench_*.py; do $(BIN)/python $$b || exit 1; done

clean:
	rm -rf results .snakemake

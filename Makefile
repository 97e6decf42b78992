# Two commands do all the set-up on a fresh machine: `make reproduce` and `make test`.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
CORES  ?= 2
.DEFAULT_GOAL := help

.PHONY: help setup reproduce test bench dry clean report

$(BIN)/.installed: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q -e '.[dev]'
	touch $@

help:                               ## list these targets
	@grep -E '^[a-z]+:.*## ' $(MAKEFILE_LIST) | sed -E 's/:.*## /\t/' | expand -t 12

setup: $(BIN)/.installed            ## install only: the venv with the package, its CLI and the test tools

reproduce: $(BIN)/.installed        ## run the whole DAG on the default config, writes results/
	$(BIN)/snakemake --cores $(CORES) --printshellcmds

test: $(BIN)/.installed             ## lint, the whole DAG on the default config, then every test
	$(BIN)/ruff check src tests workflow/scripts
	$(BIN)/ruff format --check src tests workflow/scripts
	$(BIN)/snakemake --cores $(CORES) --quiet rules
	$(BIN)/pytest

report: $(BIN)/.installed          ## Snakemake's own report (figures, the paper, provenance)
	$(BIN)/snakemake --report results/report.html

dry: $(BIN)/.installed              ## list the jobs the DAG would run, run none
	$(BIN)/snakemake -n

clean:                              ## remove results/ and Snakemake's records
	rm -rf results/* .snakemake

bench: $(BIN)/.installed            ## time job start-up, modal extraction and a run per model against the numpy + numba floor
	$(BIN)/python -m maglev_bridge.pipeline.benchmark

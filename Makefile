# Two commands a fresh machine needs (see README):
#   make lab    set up, then JupyterLab on notebooks/ (127.0.0.1) with a headless demo beside it
#   make test   set up, then the whole test suite
VENV ?= .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

.PHONY: setup lab test demo lint bench clean

$(STAMP): pyproject.toml requirements.lock scripts/setup.sh
	bash scripts/setup.sh $(VENV)
	touch $(STAMP)

setup: $(STAMP)

lint: $(STAMP)
	$(VENV)/bin/ruff check workbench tests benchmarks notebooks

test: $(STAMP)
	$(VENV)/bin/ruff check workbench tests benchmarks notebooks
	$(VENV)/bin/python -m pytest

demo: $(STAMP)
	$(VENV)/bin/workbench check skills

bench: $(STAMP)
	for b in benchmarks/bench_*.py; do $(PY) $$b || exit 1; done

lab: $(STAMP)
	$(MAKE) demo
	$(VENV)/bin/jupyter lab --ip=127.0.0.1 --no-browser --notebook-dir=notebooks

clean:
	rm -rf $(VENV)

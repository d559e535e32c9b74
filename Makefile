# Two commands a fresh machine needs (see README):
#   make lab    set up, then JupyterLab on notebooks/ (127.0.0.1) with a headless demo beside it
#   make test   set up, then the whole test suite
# Not part of CI: make mutate [NAMES="mutant globs"] (mutation testing, ~75 min; scripts/mutate.sh)
VENV ?= .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

.PHONY: setup lab test demo lint bench mutate clean

$(STAMP): pyproject.toml requirements.lock scripts/setup.sh
	bash scripts/setup.sh $(VENV)
	touch $(STAMP)

setup: $(STAMP)

lint: $(STAMP)
	$(VENV)/bin/ruff check workbench tests benchmarks notebooks

test: $(STAMP)
	$(VENV)/bin/ruff check workbench tests benchmarks notebooks
	$(VENV)/bin/python -m pytest

# headless: the applications run on the simulated robots and print their outcome
demo: $(STAMP)
	$(VENV)/bin/workbench check skills
	$(VENV)/bin/workbench run skills/applications/pick_and_place.xml --scene tabletop
	$(VENV)/bin/workbench run skills/applications/peg_in_hole.xml --scene peg_in_hole
	$(VENV)/bin/workbench run skills/applications/top_hat_rail.xml --scene top_hat_rail
	$(VENV)/bin/workbench run skills/applications/screwdriving.xml --scene screwdriving --robot ur5e

bench: $(STAMP)
	for b in benchmarks/bench_*.py; do $(PY) $$b || exit 1; done

# mutation testing of model, coordination, control; installs mutmut into the venv if missing
mutate: $(STAMP)
	VENV=$(VENV) bash scripts/mutate.sh $(NAMES)

ROOT_FLAG := $(if $(filter 0,$(shell id -u)),--allow-root,)

lab: $(STAMP)
	$(MAKE) demo
	$(VENV)/bin/jupyter lab --ip=127.0.0.1 --no-browser --notebook-dir=notebooks $(ROOT_FLAG)

clean:
	rm -rf $(VENV)

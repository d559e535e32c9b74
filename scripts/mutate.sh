#!/usr/bin/env bash
# `make mutate` (never part of `make test`): mutation testing of workbench/model,
# workbench/coordination and workbench/control with mutmut 3.8.1 (scripts/mutate.py
# says how the tests are chosen). Arguments: mutant names or globs to rerun, e.g.
# the survivors after new tests. The state stays in mutants/; delete it to start over.
# MUTATE_BUDGET (s of test time per function, "inf": all), MUTATE_CHILDREN (default 1).
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${VENV:-.venv}/bin/python
if [ "$("$PY" -c 'import importlib.metadata as m; print(m.version("mutmut"))' 2>/dev/null)" != 3.8.1 ]; then
  "$PY" -m pip install -q -r requirements-mutate.lock
fi
start=$(date +%s)
"$PY" scripts/mutate.py run "$@"
"$PY" scripts/mutate.py summary --survivors mutants/survivors.txt
echo "wall time: $(( ($(date +%s) - start) / 60 )) min"

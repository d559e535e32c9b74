#!/usr/bin/env bash
# Creates the virtual environment with the pinned dependency tree, installs the
# project in it, and registers a Jupyter kernel inside the venv (the notebook
# tests run on it). Idempotent.
set -euo pipefail
VENV=${1:-.venv}
PYTHON=${PYTHON:-python3.11}
command -v "$PYTHON" >/dev/null || PYTHON=python3
if [ ! -x "$VENV/bin/python" ]; then
  "$PYTHON" -m venv "$VENV"
fi
"$VENV/bin/python" -m pip install -q --upgrade pip
"$VENV/bin/python" -m pip install -q -r requirements.lock
"$VENV/bin/python" -m pip install -q --no-deps -e .
"$VENV/bin/python" -m ipykernel install --prefix "$VENV" --name python3 >/dev/null
# JupyterLab opens the tutorials (jupytext percent .py files) as notebooks on a double
# click, and does not ask on first start whether to fetch news
mkdir -p "$VENV/share/jupyter/lab/settings"
cat > "$VENV/share/jupyter/lab/settings/overrides.json" <<'JSON'
{
  "@jupyterlab/docmanager-extension:plugin": {
    "defaultViewers": {"python": "Jupytext Notebook"}
  },
  "@jupyterlab/apputils-extension:notification": {
    "checkForUpdates": false,
    "fetchNews": "false"
  }
}
JSON
# Debian packages: headless Chromium for the viewer's and the panel's browser
# tests (DESIGN §13), graphviz's `dot` for the statechart diagrams. A machine
# without apt-get (or without root/sudo) still gets the venv; what needs the
# missing package then fails, naming this step, rather than skip.
missing=()
command -v chromium >/dev/null 2>&1 || missing+=(chromium)
command -v dot >/dev/null 2>&1 || missing+=(graphviz)
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" = 0 ] || SUDO=$(command -v sudo || true)
  if ! { command -v apt-get >/dev/null 2>&1 && { [ "$(id -u)" = 0 ] || [ -n "$SUDO" ]; } \
         && $SUDO apt-get update -qq \
         && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null; }; then
    echo "setup.sh: warning: ${missing[*]} missing and could not be installed (apt-get as root):" \
         "the browser tests and the statechart diagrams will fail" >&2
  fi
fi

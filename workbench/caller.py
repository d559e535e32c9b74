"""The Python caller's line: where a mistake made from Python is reported.

An edit, a clone, an unknown name or a session's arguments given in Python
are errors at the user's own line (``my_script.py:12``, ``In[5]:2`` in a
notebook), not deep inside the package. The frames of the API a user calls
are skipped, and so are those of installed libraries and the standard library
(a call that reaches the API through a library — a widget's callback, a
test tool's wrapper — is still the user's); when the package itself made the call (the command line,
validation, a running skill's components) there is no Python caller to name,
and its errors carry the DSL's places instead.
"""

from __future__ import annotations

import contextlib
import os
import sys
import sysconfig
from pathlib import Path

# As code objects name their files (not resolved: a symlinked checkout still matches).
_PACKAGE = Path(os.path.abspath(__file__)).parent
# The API a user calls: a call passing through these frames is still the user's
# (``Session.run(overrides=…)`` edits through ``Library.temporary``; ``wb.load``).
# A module that takes edits or names from the user on their way belongs here.
_API = tuple(str(_PACKAGE / f) for f in (
    "__init__.py", "caller.py", "session.py", "model/library.py", "model/parameter.py",
    "model/view.py", "model/explain.py", "model/edits.py", "model/history.py",
    "execution/result.py",  # result.replay(viewer), result.save_html(path) forward to viz
    "execution/trace.py", "execution/plots.py", "execution/plots_stack.py",  # names asked for
)) + (contextlib.__file__,)
# The viewer's, the widgets' and the sweeps' modules are API as a whole (Viewer, its server,
# publisher, recording; the panel, the diagram; wb.sweep and its result).
_API_FOLDERS = tuple(str(_PACKAGE / f) + os.sep for f in ("viz", "widgets", "sweeps"))
# Installed libraries and the standard library: never the user's own line.
_LIBRARIES = tuple(sorted({os.path.join(sysconfig.get_paths()[k], "") for k in
                           ("stdlib", "platstdlib", "purelib", "platlib")}))
_SKIPPED = _API_FOLDERS + _LIBRARIES


def caller_place() -> str | None:
    """file:line (``In[5]:2`` in a notebook) of the user code that called the API.

    None when the package itself made the call (the command line, validation,
    a running skill's components): its errors carry the DSL's places instead.
    """
    frame = sys._getframe(1)
    while frame is not None and (frame.f_code.co_filename in _API
                                 or frame.f_code.co_filename.startswith(_SKIPPED)):
        frame = frame.f_back  # type: ignore[assignment]
    if frame is None:
        return None
    name = frame.f_code.co_filename
    if name.startswith(str(_PACKAGE) + os.sep):
        return None
    cell = _notebook_cell(name)
    if cell is not None:
        return f"{cell}:{frame.f_lineno}"
    try:
        name = os.path.relpath(name)
    except ValueError:  # another drive (Windows)
        pass
    return f"{name}:{frame.f_lineno}"


def _notebook_cell(filename: str) -> str | None:
    """``In[5]`` for code of an IPython cell (its compiled file name is a temp file)."""
    ipython = sys.modules.get("IPython")
    if ipython is None:
        return None
    shell = ipython.get_ipython()
    number = getattr(getattr(shell, "compile", None), "_filename_map", {}).get(filename)
    return f"In[{number}]" if number is not None else None

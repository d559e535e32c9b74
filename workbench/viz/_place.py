"""The user's line for errors raised by the viewer's API.

The same rule as the package's caller place (``file:line``, ``In[5]:2`` in a
notebook; none when the package itself made the call), starting from the
first frame outside `workbench.viz` and the `RunResult` methods that forward
to it (``result.replay(viewer)``, ``result.save_html(path)``).
Self-contained on purpose: it depends on no other module's private frame
lists.
"""

from __future__ import annotations

import os
import sys

_VIZ = os.path.dirname(os.path.abspath(__file__)) + os.sep
_PACKAGE = os.path.dirname(os.path.dirname(os.path.abspath(__file__))) + os.sep
_FORWARDING = (os.path.join(_PACKAGE, "execution", "result.py"),)


def user_place() -> str | None:
    """file:line (or ``In[5]:2``) of the code that called the viewer's API."""
    frame = sys._getframe(1)
    while frame is not None and (frame.f_code.co_filename.startswith(_VIZ)
                                 or frame.f_code.co_filename in _FORWARDING):
        frame = frame.f_back  # type: ignore[assignment]
    if frame is None or frame.f_code.co_filename.startswith(_PACKAGE):
        return None
    name = frame.f_code.co_filename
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

"""The one exception type users see, with the place it concerns.

Every layer that knows a place (file:line of an element) raises
`WorkbenchError` with it; the CLI prints `str(err)` and never a traceback. A
mistake made in a call from Python (an edit, a clone, an unknown name, a
session's arguments) names the caller's own line (`caller_place`).
"""

from __future__ import annotations

import contextlib
import os
import sys
from pathlib import Path


class WorkbenchError(Exception):
    """A problem in the user's input, named with its place.

    `str(err)` reads ``file:line: error: message``. Several problems can be
    carried at once (``err.problems``), one per line, as `workbench check`
    prints them.

    >>> str(WorkbenchError("unknown prototype 'x'", where="a.xml:3"))
    "a.xml:3: error: unknown prototype 'x'"
    """

    def __init__(self, message: str, where: str | None = None,
                 problems: list[WorkbenchError] | None = None) -> None:
        self.message = message
        self.where = where
        self.problems = problems or [self]
        super().__init__(self._format())

    def _format(self) -> str:
        if self.problems and self.problems[0] is not self:
            return "\n".join(str(p) for p in self.problems)
        prefix = f"{self.where}: " if self.where else ""
        return f"{prefix}error: {self.message}"

    @classmethod
    def several(cls, problems: list[WorkbenchError]) -> WorkbenchError:
        """One error carrying several, printed one a line."""
        if len(problems) == 1:
            return problems[0]
        err = cls(problems[0].message, problems[0].where, problems)
        return err


class Problems:
    """Collects problems for one report: each place-and-message once, in order.

    >>> found = Problems(); found.add(WorkbenchError("x", "a.xml:1")); len(found)
    1
    """

    def __init__(self) -> None:
        self.items: list[WorkbenchError] = []
        self._seen: set[tuple[str | None, str]] = set()

    def add(self, err: WorkbenchError) -> None:
        for p in err.problems:
            key = (p.where, p.message)
            if key not in self._seen:
                self._seen.add(key)
                self.items.append(p)

    __call__ = add  # usable where a `report(err)` callback is expected

    def __len__(self) -> int:
        return len(self.items)


# As code objects name their files (not resolved: a symlinked checkout still matches).
_PACKAGE = Path(os.path.abspath(__file__)).parent
# The API a user calls: a call passing through these frames is still the user's
# (``Session.run(overrides=…)`` edits through ``Library.temporary``; ``wb.load``).
_API = tuple(str(_PACKAGE / f) for f in (
    "__init__.py", "errors.py", "session.py", "model/library.py", "model/parameter.py",
    "model/explain.py")) + (contextlib.__file__,)


def caller_place() -> str | None:
    """file:line (``In[5]:2`` in a notebook) of the user code that called the API.

    None when the package itself made the call (the command line, validation,
    a running skill's components): its errors carry the DSL's places instead.
    """
    frame = sys._getframe(1)
    while frame is not None and frame.f_code.co_filename in _API:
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

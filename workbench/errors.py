"""The one exception type users see, with the place it concerns.

Every layer that knows a place (file:line of an element) raises
`WorkbenchError` with it; the CLI prints `str(err)` and never a traceback. A
mistake made in a call from Python (an edit, a clone, an unknown name, a
session's arguments) names the caller's own line (`workbench.caller`).
"""

from __future__ import annotations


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

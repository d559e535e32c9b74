"""Undo and redo of the edits made in Python.

Every change an edit makes to a definition is recorded as an `Operation`
(how to do it, how to undo it). The operations of one edit — or of a group,
``with lib.edit(): …`` — are one undoable step; a step that fails part-way
is undone at once, so an edit that fails changes nothing. A temporary block
(``with lib.temporary(...)``) records into a private step that is reverted as
the block ends and never reaches the undo stack.

After each step that changed something (an edit or group, an undo, a redo, a
temporary block's edits and their revert) the store's observers are told once
(`Definitions.notify`); a failed step tells nobody.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass

from .store import EDIT, REDO, REVERT, TEMPORARY, UNDO, Changed, Definitions


@dataclass(frozen=True, slots=True)
class Operation:
    """One recorded change of a definition."""

    do: Callable[[], None]
    undo: Callable[[], None]
    top: str   # the top-level id whose definition it changes
    path: str  # the parameter edited, e.g. ``my_lin_motion.offsets``


Step = list[Operation]


class History:
    """The undo and redo stacks of one library's store."""

    def __init__(self, definitions: Definitions) -> None:
        self._defs = definitions
        self._undo: list[Step] = []
        self._redo: list[Step] = []
        self._open: Step | None = None  # the step being recorded

    @contextmanager
    def group(self) -> Iterator[None]:
        """Record the block's operations as one step; on an error inside, undo them.

        Nested, an error inside undoes the inner block's operations only.
        """
        if self._open is not None:
            savepoint = len(self._open)
            try:
                yield
            except BaseException:
                ops = self._open[savepoint:]
                del self._open[savepoint:]
                self._revert(ops)
                raise
            return
        self._open = []
        try:
            yield
        except BaseException:
            ops, self._open = self._open, None
            self._revert(ops)
            raise
        ops, self._open = self._open, None
        if ops:
            self._undo.append(ops)
            self._redo.clear()
            self._tell(EDIT, ops)

    def record(self, do: Callable[[], None], undo: Callable[[], None], top: str,
               path: str) -> None:
        """Do a change of a definition, recorded in the open step (one of its own if
        none is open)."""
        with self.group():
            assert self._open is not None
            do()
            self._open.append(Operation(do, undo, top, path))
            self._defs.touch()

    @contextmanager
    def temporary(self, apply: Callable[[], None]) -> Iterator[None]:
        """Run `apply` (which edits) into a private step, keep its edits for the block,
        then revert them; the undo history is as before."""
        outer, self._open = self._open, []
        try:
            apply()
        except BaseException:
            ops, self._open = self._open, outer
            self._revert(ops)
            raise
        ops, self._open = self._open, outer
        if ops:
            self._tell(TEMPORARY, ops)
        try:
            yield
        finally:
            self._revert(ops)
            if ops:
                self._tell(REVERT, ops)

    def undo(self) -> bool:
        """Undo the last step; False when there is none."""
        if not self._undo:
            return False
        ops = self._undo.pop()
        self._revert(ops)
        self._redo.append(ops)
        self._tell(UNDO, ops)
        return True

    def redo(self) -> bool:
        """Redo the last undone step; False when there is none."""
        if not self._redo:
            return False
        ops = self._redo.pop()
        for op in ops:
            op.do()
        self._undo.append(ops)
        self._defs.touch()
        self._tell(REDO, ops)
        return True

    def _revert(self, ops: Step) -> None:
        """Undo recorded operations, last first."""
        for op in reversed(ops):
            op.undo()
        self._defs.touch()

    def _tell(self, action: str, ops: Step) -> None:
        ids = tuple(dict.fromkeys(op.top for op in ops))
        paths = tuple(dict.fromkeys(op.path for op in ops))
        self._defs.notify(Changed(action, ids, paths))

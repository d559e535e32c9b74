"""The panel's form: a skill's parameters as rows and collapsible groups, kept in
step with the library.

Which parameters show: one row per basic parameter (and per reference) below
the panel's parameter, walked as `workbench.model.walk` walks them;
``hidden`` ones never (nor anything below a hidden container), ``expert``
ones only while the expert toggle is on, ``required`` ones marked ``*`` and
checked before a run. Dictionaries, lists and nested parameters below the
top are collapsible groups (an ipywidgets Accordion, closed at first, built
when first opened or when `field` asks for a row inside: a large
application has hundreds of rows); groups without a row to show are left
out.

Editing (`Form.edit`) is the model's edit, copy-on-write and undoable
(``lib.undo()`` takes it back). Before the edit is made, the entry is
checked:

1. by the model (its kind, ``enum``, ``min``/``max``): the model's message;
2. a frame name against the session's frames;
3. against the run's own rules, when the panel has a session: the skill's
   spec (what a run builds: loops, tasks, monitors; a csv's length against
   the coordinates it is per, say) is made with the entry applied for a
   moment (`Library.temporary`). An entry after which a skill that built no
   longer does is refused with the spec's message -- unless that message
   names another parameter (``axes`` made longer than the ``offsets``
   given): then the entry is taken, and the row the message names is marked
   as a problem (`Form.problem`), since that is the row to fix next; refusing
   would leave no order in which two related entries could be made.

A refused entry sets `Form.error`, marks the row (class ``wb-error``, a red
border) and leaves the parameter as it was; typed text stays in its box to
be corrected, a checkbox or dropdown springs back. Any change of the
library (an edit from code, an undo, a load) refreshes the rows whose value
changed, and rebuilds a group whose members changed.
"""

from __future__ import annotations

import difflib
import re
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

from ..errors import WorkbenchError
from ..model import Parameter
from ..model.store import REVERT, TEMPORARY, Changed
from .panel_groups import Group, census, children, contains, is_container
from .rows import ERROR, PROBLEM, Row, meta_of

_PATH = re.compile(r"[A-Za-z_][\w]*(?:\.[A-Za-z_]\w*|\[\d+\])+")


class Form:
    """The rows of one parameter, their edits and marks (module doc)."""

    def __init__(self, param: Parameter, session: Any = None) -> None:
        self.param = param
        self.library = param.library
        self.session = session
        self.error = ""
        """The message of the last entry refused ("" once an entry is taken)."""
        self.problem = ""
        """What a run of the skill would refuse now ("" when its spec builds)."""
        self.show_expert = False
        self.locked = False  # while a run goes: rows disabled, no spec made (it uses the tree)
        self._probing = False
        self._rows: dict[str, Row] = {}
        self._marks: dict[str, tuple[str, str]] = {}  # by path: kept for rows not built yet
        self._spec_cache: tuple[int, Any] | None = None
        self._made: list[str] = []
        self.on_message: Callable[[], None] = lambda: None
        """Called when `error` or `problem` may have changed (the panel shows them)."""
        self.is_skill = param.is_a("skill")
        self.root = Group(param, self, root=True)
        self._update_problem()

    # ----------------------------------------------------------------- rows
    def adopt(self, row: Row) -> None:
        self._rows[row.path] = row
        row.set_disabled(self.locked)
        if row.path in self._marks:
            row.mark(*self._marks[row.path])

    def unmark(self, path: str) -> None:
        self._marks.pop(path, None)

    def forget(self, row: Row) -> None:
        if self._rows.get(row.path) is row:
            del self._rows[row.path]

    def rows(self) -> list[Row]:
        return list(self._rows.values())

    def find(self, path: str) -> Row | None:
        return self.root.find(path)

    def shown_children(self, view: Parameter) -> list[tuple[Parameter, str | None]]:
        """The children of `view` the panel shows, rows first: each with None (a row)
        or, for a container, ``basic`` or ``expert`` (whether it holds a non-expert row)."""
        if view is self.param and not is_container(view):
            return [(view, None)]  # a panel of one basic parameter
        rows: list[tuple[Parameter, str | None]] = []
        groups: list[tuple[Parameter, str | None]] = []
        for kid in children(view):
            info = meta_of(kid)
            if info["visibility"] == "hidden":
                continue
            if kid.is_reference or not is_container(kid):
                rows.append((kid, None))
                continue
            below = census(kid)
            if below is not None:
                groups.append((kid, "expert" if info["visibility"] == "expert" else below))
        return rows + groups

    def apply_visibility(self, group: Group) -> None:
        for row in group.rows.values():
            shown = self.show_expert or row.visibility != "expert"
            row.box.layout.display = "" if shown else "none"
        for sub in group.groups.values():
            shown = self.show_expert or not sub.expert_only
            sub.box.layout.display = "" if shown else "none"
            if sub.built:
                self.apply_visibility(sub)

    def set_expert(self, shown: bool) -> None:
        self.show_expert = shown
        self.apply_visibility(self.root)

    def set_locked(self, locked: bool) -> None:
        self.locked = locked
        for row in self._rows.values():
            row.set_disabled(locked)
        if not locked:
            self._update_problem()

    # --------------------------------------------------------------- frames
    def frames(self) -> list[str] | None:
        """The frames a frame row offers: the session's (scene, robot, temporary) and
        those the skill's scripts make; None without a session."""
        if self.session is None:
            return None
        self.spec()  # refreshes the frames the scripts make
        names = list(self.session.tree.names())
        return names + [f for f in self._made if f not in names]

    # ---------------------------------------------------------------- edits
    def edit(self, row: Row, entry: Any) -> None:
        """An entry in `row`: checked (module doc), then made as the model's edit."""
        if self.locked:  # disabled while a run goes: an entry made anyway is not taken
            row.revert(typed=True)
            return
        try:
            if row.frame:
                self._check_frame(row, entry)
            blamed = self._check_run(row, entry)
            self.library.assign(row.view, entry)
        except WorkbenchError as err:
            self.refuse(row, err.message)
            self.on_message()
            return
        self.error = ""
        self.unmark(row.path)
        row.accepted()
        row.show(force=True)
        if blamed is not None:
            self._mark(blamed, PROBLEM, self.problem)
        self.on_message()

    def refuse(self, row: Row, message: str) -> None:
        self.error = message
        self._marks[row.path] = (ERROR, message)
        row.mark(ERROR, message)
        row.revert()

    def _mark(self, path: str, kind: str, message: str) -> None:
        self._marks[path] = (kind, message)
        row = self._rows.get(path)
        if row is not None:
            row.mark(kind, message)

    def _check_frame(self, row: Row, entry: Any) -> None:
        known = self.frames() or []
        name = str(entry).strip()
        if name not in known:
            near = difflib.get_close_matches(name, known, n=1)
            hint = f" (did you mean '{near[0]}'?)" if near else ""
            raise WorkbenchError(f"{row.path}: unknown frame '{name}'{hint}; the session's "
                                 f"frames: {', '.join(known)}")

    def _check_run(self, row: Row, entry: Any) -> str | None:
        """Refuse an entry that makes the skill's spec fail (module doc, 3); returns the
        path of another row a problem is blamed on, if any."""
        before = self.spec()
        with self._probe():
            with self.library.temporary({row.path: entry}):  # the model's checks, too
                if self.session is None or not self.is_skill or isinstance(
                        before, WorkbenchError):
                    return None
                after = self._make_spec()
        if not isinstance(after, WorkbenchError):
            return None
        named = self._named(after)
        if named is None or contains(named, row.path) or contains(row.path, named):
            raise WorkbenchError(after.message)
        return named

    def _named(self, err: WorkbenchError) -> str | None:
        """The row the first problem names (its path, through references), or None."""
        match = _PATH.match(err.problems[0].message)
        if match is None:
            return None
        try:
            view = self.library[match.group(0)]
            return view.resolved().path if view.is_reference else view.path
        except WorkbenchError:
            return None

    @contextmanager
    def _probe(self) -> Iterator[None]:
        self._probing = True
        try:
            yield
        finally:
            self._probing = False

    # ----------------------------------------------------------------- spec
    def spec(self) -> Any:
        """The skill's spec as a run would make it now, or the `WorkbenchError` making
        it raises (None without a session or for a parameter that is no skill);
        made again after a change, never while a run goes."""
        if self.session is None or not self.is_skill:
            return None
        generation = self.library.generation
        if self._spec_cache is not None and (self._spec_cache[0] == generation or self.locked):
            return self._spec_cache[1]
        made = self._make_spec()
        self._spec_cache = (generation, made)
        if not isinstance(made, WorkbenchError):
            self._made = list(made.made_frames())
        return made

    def _make_spec(self) -> Any:
        from ..spec import skill_spec

        tree = self.session.tree
        try:
            with tree.without_temporary_frames():  # as a run starts: its own stand in
                return skill_spec(self.param, self.session.robot.description, tree)
        except WorkbenchError as err:
            return err

    def _update_problem(self) -> None:
        made = self.spec()
        for path, (kind, _m) in list(self._marks.items()):
            if kind == PROBLEM:
                del self._marks[path]
                row = self._rows.get(path)
                if row is not None:
                    row.mark(None)
        if not isinstance(made, WorkbenchError):
            self.problem = ""
            return
        self.problem = made.message
        named = self._named(made)
        if named is not None:
            self._mark(named, PROBLEM, made.message)

    def missing_required(self) -> list[WorkbenchError]:
        """Required values still undefined (checked before a run); their rows marked."""
        from ..model.validate import missing_required

        problems = missing_required(self.param)
        for err in problems:
            found = re.match(r"'([^']+)'", err.message)
            if found:
                self.find(found.group(1))  # built, so that the mark shows
                self._mark(found.group(1), ERROR, err.message)
        if problems:
            self.error = "\n".join(e.message for e in problems)
        return problems

    # ------------------------------------------------------------- changes
    def changed(self, change: Changed) -> bool:
        """The library's observer: what changed shows (module doc). False for the
        change of an entry being checked (applied for a moment), which shows nothing."""
        if self._probing and change.action in (TEMPORARY, REVERT):
            return False
        self.root.refresh()
        if not self.locked:
            frames = self.frames()
            if frames is not None:
                for row in self._rows.values():
                    row.set_frames(frames)
            self._update_problem()
        return True

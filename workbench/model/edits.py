"""Edits made in Python: assigning values, replacing a nested's child, cloning.

Copy on write (DESIGN §3.2): an edit lands in the definition of the top-level
parameter its path starts at, in ``member`` shadows created where missing; the
prototype is never changed. A value given in Python is coerced to the
parameter's kind (a string is read as DSL text, DESIGN §3.9) and checked
against its restrictions before anything changes. Refused, at the caller's
line: edits of meta (it has no Python form to export), of built-ins, through a
reference (they would change what the reference stands for, for everyone),
and values the DSL cannot write (empty, undefined). Every change is recorded
in the history, so each edit is one undoable step.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from ..caller import caller_place
from ..dsl.node import CLONE, MEMBER, NESTED_SLOT, PRIMITIVE, Node
from ..dsl.values import ValueError_, coerce, is_basic
from ..dsl.writer import unwritable
from ..errors import WorkbenchError
from . import inheritance as inh
from .builtin import BUILTIN_WHERE
from .history import History
from .parameter import Parameter
from .store import Definitions
from .validate import restriction_problem
from .view import META_SLOT


class Editor:
    """Applies Python edits to a store's definitions, recording them in its history."""

    def __init__(self, definitions: Definitions, history: History,
                 view: Callable[[str], Parameter | None]) -> None:
        self._defs = definitions
        self._history = history
        self._view = view  # the library's view of a global name

    def assign(self, view: Parameter, new: Any) -> None:
        """``view.value = new``: a basic value, or (nested) a new child."""
        where = caller_place()
        _refuse_meta(view, where)
        kind = inh.kind_of(view.layers()) or view.kind
        if kind == "nested":
            self._set_nested(view, new)
            return
        if kind is None or not is_basic(kind):
            raise WorkbenchError(
                f"'{view.path}' is a {kind} parameter: assign to its members instead", where)
        _refuse_through_reference(view, where)
        if new is None or (isinstance(new, list | tuple) and not new) or (
                isinstance(new, str) and not new.strip() and kind == "string"):
            raise WorkbenchError(f"{view.path}: an empty or undefined value cannot be set "
                                 "(the DSL has no way to write it); give a value", where)
        try:
            native = _coerce(view, kind, new)
            _check_restrictions(view, native)
        except WorkbenchError as err:
            raise WorkbenchError(err.message, where) from None
        with self._history.group():
            node = self._own_node(view)
            old = node.save_value()
            self._history.record(lambda: node.set_native(kind, native, where),
                                 lambda: node.restore_value(old), _top(view), view.path)

    def clone(self, new_id: str, prototype: str, edits: dict[str, Any]) -> Parameter:
        """Register ``new_id`` as a clone of the global `prototype`, with `edits` by path."""
        if not (isinstance(new_id, str) and new_id.isidentifier()):
            raise WorkbenchError(f"{new_id!r} is not a valid id (a name: letters, digits and "
                                 "'_', not starting with a digit)", caller_place())
        existing = self._defs.get(new_id)
        if existing is not None:  # never a silent replacement (DESIGN §3.4)
            first = ("a built-in primitive" if existing.where == BUILTIN_WHERE
                     else f"first defined at {existing.where}")
            raise WorkbenchError(f"duplicate top-level id '{new_id}' ({first}): choose "
                                 "another id", caller_place())
        if prototype not in self._defs:
            raise WorkbenchError(
                f"unknown prototype '{prototype}'{self._defs.did_you_mean(prototype)}",
                caller_place())
        node = Node(tag=CLONE, id=new_id, proto=prototype, where=caller_place(), top=new_id)
        with self._history.group():
            self._history.record(lambda: self._defs.define(new_id, node),
                                 lambda: self._defs.remove(new_id), new_id, new_id)
            view = self._view(new_id)
            assert view is not None
            for path, val in edits.items():
                view[path.replace("__", ".")] = val
        clone = self._view(new_id)
        assert clone is not None
        return clone

    def _set_nested(self, view: Parameter, new: Any) -> None:
        """A nested parameter takes a new child: a clone of the prototype given (by
        name, or as a top-level parameter), e.g. ``ca.controller = "force_controller"``."""
        where = caller_place()
        _refuse_through_reference(view, where)
        if isinstance(new, Parameter) and new.enclosing is None:
            proto = str(new.slot)
        elif isinstance(new, str) and new in self._defs:
            proto = new
        else:
            raise WorkbenchError(f"{view.path} is a nested parameter: give it a prototype "
                                 f"(its name or lib[name]), not {new!r}", where)
        declared = view.meta["type"].value
        if declared:
            want = self._defs.get(declared)
            if want is None or not any(layer is want for layer in self._defs.chain(proto)):
                raise WorkbenchError(f"{view.path} holds a {declared}; '{proto}' is not one",
                                     where)
        with self._history.group():
            node = self._own_node(view)
            old = list(node.entries)
            child = Node(tag=CLONE, proto=proto, where=where, parent=node, top=node.top)

            def do() -> None:
                node.entries[:] = [child]  # edits of the old child go with it

            def undo() -> None:
                node.entries[:] = old

            self._history.record(do, undo, _top(view), view.path)

    def _own_node(self, view: Parameter) -> Node:
        """The definition in the path's top-level parameter that holds edits of
        `view`, created (as `member` shadows, undoably) where missing."""
        steps: list[Parameter] = []
        v = view
        while v.enclosing is not None:
            steps.append(v)
            v = v.enclosing
        root = str(v.slot)
        node = self._defs.get(root)
        where = caller_place()
        if node is None or node.tag == PRIMITIVE or node.where == BUILTIN_WHERE:
            raise WorkbenchError(f"'{root}' is built in and cannot be edited: clone it "
                                 f"(lib.clone('my_{root}', '{root}')) and edit the clone", where)
        for step in reversed(steps):
            parent = step.enclosing
            assert parent is not None
            key = step.slot
            if key == NESTED_SLOT:
                clone = next((e for e in node.entries if e.tag != MEMBER), None)
                node = clone if clone is not None else node
                continue
            if isinstance(key, str):
                found = node.find_entry(key)
                if found is None:
                    found = Node(tag=MEMBER, id=key, where=where, parent=node, top=root)
                    self._append(node, found, view)
                node = found
                continue
            # an anonymous list item, by position
            assert parent.kind == "list"
            head = parent.list_items()[key].chain[0]
            if head in node.entries:
                node = head
                continue
            found = next((e for e in node.entries if e.tag == MEMBER and e.index == key), None)
            if found is None:
                found = Node(tag=MEMBER, index=key, where=where, parent=node, top=root)
                self._append(node, found, view)
            node = found
        return node

    def _append(self, parent: Node, child: Node, view: Parameter) -> None:
        self._history.record(lambda: parent.entries.append(child),
                             lambda: parent.entries.remove(child), _top(view), view.path)


def _top(view: Parameter) -> str:
    """The top-level id a view's path starts at."""
    while view.enclosing is not None:
        view = view.enclosing
    return str(view.slot)


def _coerce(view: Parameter, kind: str, new: Any) -> Any:
    try:
        native = coerce(kind, new)
    except ValueError_ as err:
        raise WorkbenchError(f"{view.path}: {err} (expected {kind})") from None
    problem = unwritable(kind, native)  # every edit must export (DESIGN §3.2)
    if problem is not None:
        raise WorkbenchError(f"{view.path}: {problem}")
    return native


def _check_restrictions(view: Parameter, native: Any) -> None:
    if view.is_reference:
        # the value replaces the reference: the restrictions are the parameter's own (as
        # the load of its export checks them), not those of what the reference stood for
        stand_in = Node(tag=MEMBER, id=view.id, has_value=True, text=native, from_python=True)
        view = view.what_if((stand_in, *view.layers()))
    problem = restriction_problem(view, native)
    if problem:
        raise WorkbenchError(f"{view.path}: {problem}")
    if view.meta["visibility"].value == "hidden":
        raise WorkbenchError(f"{view.path} is hidden and cannot be edited")


def _refuse_meta(view: Parameter, where: str | None) -> None:
    """Meta is read-only from Python (an edit would have no DSL form to export)."""
    v: Parameter | None = view
    while v is not None:
        if v.slot == META_SLOT:
            raise WorkbenchError(f"{view.path} is meta, which is read-only from Python: edit "
                                 "<meta> in the DSL", where)
        v = v.enclosing


def _refuse_through_reference(view: Parameter, where: str | None) -> None:
    """An edit reached through a reference would land in another top-level
    parameter (what the reference stands for): refuse it, saying where to edit."""
    v: Parameter | None = view
    while v is not None:
        via = v.via
        if via is not None:
            raise WorkbenchError(
                f"{view.path} is reached through the reference '{via.reference_id}' of "
                f"{via.path}, so this edit would change {view.path} for everyone that uses "
                f"it: edit lib['{view.path}'] if that is meant", where)
        v = v.enclosing

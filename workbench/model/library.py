"""The library: global prototype names, loading, edits with undo/redo.

Prototype names are global (DESIGN §3.4): the top-level ids of all loaded
files and the ids given to `clone()`. Loading is all-or-nothing: files are
read and checked into a staging area, and only a clean result is merged, so
nothing half-loaded stays after an error. Every edit made in Python is one
undoable step; an edit that fails changes nothing.
"""

from __future__ import annotations

import difflib
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from ..caller import caller_place as _caller
from ..dsl.node import CLONE, MEMBER, NESTED_SLOT, PRIMITIVE, Node
from ..dsl.values import is_basic
from ..errors import WorkbenchError
from . import inheritance as inh
from .builtin import BUILTIN_WHERE, meta_base, primitives
from .parameter import Parameter, _split_path, coerce_for


class Library:
    """All loaded parameters by global name.

    >>> import workbench as wb
    >>> lib = wb.load("skills")                      # doctest: +SKIP
    >>> lib["lin_motion"].clone("down", axes="z", offsets=0.05)   # doctest: +SKIP
    >>> lib.undo()                                   # doctest: +SKIP
    """

    def __init__(self) -> None:
        self._globals: dict[str, Node] = primitives()
        self._meta_base = meta_base()
        self._gen = 0
        self._gchains: dict[str, inh.Chain] = {}
        self._gchains_gen = 0
        self._views: dict[str, Parameter] = {}
        self._resolving: set[tuple[int, str]] = set()
        self._files: list[Path] = []
        self._undo: list[list[tuple[Callable[[], None], Callable[[], None]]]] = []
        self._redo: list[list[tuple[Callable[[], None], Callable[[], None]]]] = []
        self._txn: list[tuple[Callable[[], None], Callable[[], None]]] | None = None

    # ----------------------------------------------------------------- names
    def __getitem__(self, name: str) -> Parameter:
        if "." in name or "[" in name:
            head, *rest = _split_path(name)
            view = self[str(head)]
            for part in rest:
                view = view[part]
            return view
        view = self._global_view(name)
        if view is None:
            raise WorkbenchError(f"unknown parameter '{name}'{self._did_you_mean(name)}",
                                 _caller())
        return view

    def __setitem__(self, name: str, new: Any) -> None:
        self[name].value = new

    def __contains__(self, name: object) -> bool:
        return isinstance(name, str) and name in self._globals

    def __iter__(self) -> Iterator[str]:
        return iter(self.ids())

    def __len__(self) -> int:
        return len(self.ids())

    def ids(self, file: str | Path | None = None) -> list[str]:
        """Top-level ids (not the built-in primitives), optionally of one file."""
        out = [k for k, n in self._globals.items() if n.tag != PRIMITIVE]
        if file is not None:
            target = str(Path(file).resolve())
            out = [k for k in out if _file_of(self._globals[k]) == target]
        return out

    @property
    def files(self) -> list[Path]:
        return list(self._files)

    def _did_you_mean(self, name: str) -> str:
        near = difflib.get_close_matches(name, list(self._globals), n=1)
        return f" (did you mean '{near[0]}'?)" if near else ""

    def _global_view(self, name: str) -> Parameter | None:
        view = self._views.get(name)
        if view is not None:
            return view
        if name not in self._globals:
            return None
        view = Parameter(self, None, name, self._global_chain(name, None))
        self._views[name] = view
        return view

    def _global_chain(self, name: str, user: Node | None) -> inh.Chain:
        if self._gchains_gen != self._gen:
            self._gchains.clear()
            self._gchains_gen = self._gen
        chain = self._gchains.get(name)
        if chain is not None:
            return chain
        seen: list[str] = []
        nodes: list[Node] = []
        current = name
        while True:
            node = self._globals.get(current)
            if node is None:
                where_node = self._globals[seen[-1]] if seen else user
                raise WorkbenchError(
                    f"unknown prototype '{current}'{self._did_you_mean(current)}",
                    where_node.where if where_node is not None else None)
            if current in seen:
                cycle = " → ".join(seen[seen.index(current):] + [current])
                raise WorkbenchError(f"cycle of prototypes: {cycle}", node.where)
            seen.append(current)
            nodes.append(node)
            if node.tag == PRIMITIVE:
                break
            current = node.proto or ""
        chain = tuple(nodes)
        self._gchains[name] = chain
        return chain

    # --------------------------------------------------------------- loading
    def load(self, *paths: str | Path) -> Library:
        """Load DSL files or folders (recursively, ``*.xml``) into this library.

        All-or-nothing: on any error a `WorkbenchError` lists every problem and
        the library is as it was.
        """
        from ..dsl.reader import read_file
        from .validate import validate

        files = _expand(paths)
        known = {str(f) for f in self._files}
        files = [f for f in files if str(f) not in known]
        staged: dict[str, Node] = {}
        problems: list[WorkbenchError] = []
        for f in files:
            try:
                nodes = read_file(f)
            except WorkbenchError as err:
                problems.extend(err.problems)
                continue
            for node in nodes:
                other = staged.get(node.id or "") or self._globals.get(node.id or "")
                if other is not None:
                    problems.append(WorkbenchError(
                        f"duplicate top-level id '{node.id}' (first defined at "
                        f"{other.where})", node.where))
                    continue
                staged[node.id or ""] = node
        if problems:
            raise WorkbenchError.several(problems)
        # Merge tentatively, validate, and roll back on any problem.
        for k, node in staged.items():
            self._globals[k] = node
        self._bump()
        problems = validate(self, list(staged))
        if problems:
            for k in staged:
                del self._globals[k]
            self._bump()
            raise WorkbenchError.several(problems)
        self._files.extend(files)
        return self

    # ------------------------------------------------------------- checking
    def check(self, strict: bool = True) -> list[WorkbenchError]:
        """Problems in the loaded library; strict resolves every reachable reference."""
        from .validate import check_references
        return check_references(self, self.ids()) if strict else []

    # --------------------------------------------------------------- editing
    def _bump(self) -> None:
        self._gen += 1
        self._views.clear()

    @contextmanager
    def edit(self) -> Iterator[None]:
        """Group edits into one undo step; on an error inside, all are undone."""
        if self._txn is not None:
            # nested: an error inside undoes this block's edits only
            savepoint = len(self._txn)
            try:
                yield
            except BaseException:
                ops = self._txn[savepoint:]
                del self._txn[savepoint:]
                self._revert(ops)
                raise
            return
        self._txn = []
        try:
            yield
        except BaseException:
            ops, self._txn = self._txn, None
            self._revert(ops)
            raise
        ops, self._txn = self._txn, None
        if ops:
            self._undo.append(ops)
            self._redo.clear()

    def _revert(self, ops: list[tuple[Callable[[], None], Callable[[], None]]]) -> None:
        """Undo recorded operations, last first."""
        for _do, undo in reversed(ops):
            undo()
        self._bump()

    def _apply(self, do: Callable[[], None], undo: Callable[[], None]) -> None:
        with self.edit():
            assert self._txn is not None
            do()
            self._txn.append((do, undo))
            self._bump()

    @contextmanager
    def temporary(self, edits: dict[str, Any]) -> Iterator[None]:
        """Apply ``{"skill.path": value}`` edits for the duration of a block only.

        Afterwards the library is as before, and the undo history too.

        >>> with lib.temporary({"my_lin_motion.offsets": 0.05}):   # doctest: +SKIP
        ...     session.run("my_lin_motion")
        """
        outer, self._txn = self._txn, []  # a private transaction: never on the undo stack
        try:
            for path, value in edits.items():
                self[path] = value
        except BaseException:
            ops, self._txn = self._txn, outer
            self._revert(ops)
            raise
        ops, self._txn = self._txn, outer
        try:
            yield
        finally:
            self._revert(ops)

    def undo(self) -> bool:
        """Undo the last edit made in Python; False when there is none."""
        if not self._undo:
            return False
        ops = self._undo.pop()
        self._revert(ops)
        self._redo.append(ops)
        return True

    def redo(self) -> bool:
        """Redo the last undone edit; False when there is none."""
        if not self._redo:
            return False
        ops = self._redo.pop()
        for do, _undo in ops:
            do()
        self._undo.append(ops)
        self._bump()
        return True

    def clone(self, new_id: str, prototype: str | Parameter, **edits: Any) -> Parameter:
        """Register ``new_id`` as a clone of ``prototype`` with the given edits.

        >>> lib.clone("my_lin", "lin_motion", tool="grip_point", axes="z")  # doctest: +SKIP
        """
        if isinstance(prototype, Parameter) and prototype._parent is None:
            prototype = str(prototype._key)  # lib.clone("x", lib["lin_motion"])
        if not (isinstance(new_id, str) and new_id.isidentifier()):
            raise WorkbenchError(f"{new_id!r} is not a valid id (a name: letters, digits and "
                                 "'_', not starting with a digit)", _caller())
        existing = self._globals.get(new_id)
        if existing is not None:  # never a silent replacement (DESIGN §3.4)
            first = ("a built-in primitive" if existing.where == BUILTIN_WHERE
                     else f"first defined at {existing.where}")
            raise WorkbenchError(f"duplicate top-level id '{new_id}' ({first}): choose "
                                 "another id", _caller())
        if prototype not in self._globals:
            raise WorkbenchError(f"unknown prototype '{prototype}'{self._did_you_mean(prototype)}",
                                 _caller())
        node = Node(tag=CLONE, id=new_id, proto=prototype, where=_caller(), top=new_id)
        with self.edit():
            self._apply(lambda: self._globals.__setitem__(new_id, node),
                        lambda: self._globals.pop(new_id, None))
            view = self[new_id]
            for path, val in edits.items():
                view[path.replace("__", ".")] = val
        return self[new_id]

    def _set_value(self, view: Parameter, new: Any) -> None:
        where = _caller()
        _refuse_meta(view, where)
        kind = inh.kind_of(view._layers()) or view._kind()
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
            native = coerce_for(view, kind, new)
            self._check_restrictions(view, native)
        except WorkbenchError as err:
            raise WorkbenchError(err.message, where) from None
        with self.edit():
            node = self._own_node(view)
            old = node.save_value()
            self._apply(lambda: node.set_native(kind, native, where),
                        lambda: node.restore_value(old))

    def _set_nested(self, view: Parameter, new: Any) -> None:
        """A nested parameter takes a new child: a clone of the prototype given (by
        name, or as a top-level parameter), e.g. ``ca.controller = "force_controller"``."""
        where = _caller()
        _refuse_through_reference(view, where)
        if isinstance(new, Parameter) and new._parent is None:
            proto = str(new._key)
        elif isinstance(new, str) and new in self._globals:
            proto = new
        else:
            raise WorkbenchError(f"{view.path} is a nested parameter: give it a prototype "
                                 f"(its name or lib[name]), not {new!r}", where)
        declared = view.meta["type"].value
        if declared and not self[proto].is_a(declared):
            raise WorkbenchError(f"{view.path} holds a {declared}; '{proto}' is not one", where)
        with self.edit():
            node = self._own_node(view)
            old = list(node.entries)
            child = Node(tag=CLONE, proto=proto, where=where, parent=node, top=node.top)

            def do() -> None:
                node.entries[:] = [child]  # edits of the old child go with it

            def undo() -> None:
                node.entries[:] = old

            self._apply(do, undo)

    def _check_restrictions(self, view: Parameter, native: Any) -> None:
        from .validate import restriction_problem

        problem = restriction_problem(view, native)
        if problem:
            raise WorkbenchError(f"{view.path}: {problem}")
        if view.meta["visibility"].value == "hidden":
            raise WorkbenchError(f"{view.path} is hidden and cannot be edited")

    def _own_node(self, view: Parameter) -> Node:
        """The definition in the path's top-level parameter that holds edits of
        `view`, created (as `member` shadows, undoably) where missing."""
        steps: list[Parameter] = []
        v = view
        while v._parent is not None:
            steps.append(v)
            v = v._parent
        root = str(v._key)
        node = self._globals[root]
        where = _caller()
        if node.tag == PRIMITIVE or node.where == BUILTIN_WHERE:
            raise WorkbenchError(f"'{root}' is built in and cannot be edited: clone it "
                                 f"(lib.clone('my_{root}', '{root}')) and edit the clone", where)
        for step in reversed(steps):
            parent = step._parent
            assert parent is not None
            key = step._key
            pkind = parent._kind()
            if key == NESTED_SLOT:
                clone = next((e for e in node.entries if e.tag != MEMBER), None)
                node = clone if clone is not None else node
                continue
            if isinstance(key, str):
                found = node.find_entry(key)
                if found is None:
                    found = Node(tag=MEMBER, id=key, where=where, parent=node, top=root)
                    self._append(node, found)
                node = found
                continue
            # an anonymous list item, by position
            assert pkind == "list"
            item = parent._list_items()[key]
            head = item.chain[0]
            if head in node.entries:
                node = head
                continue
            found = next((e for e in node.entries if e.tag == MEMBER and e.index == key), None)
            if found is None:
                found = Node(tag=MEMBER, index=key, where=where, parent=node, top=root)
                self._append(node, found)
            node = found
        return node

    def _append(self, parent: Node, child: Node) -> None:
        self._apply(lambda: parent.entries.append(child),
                    lambda: parent.entries.remove(child))

    def export(self, ids: list[str] | None = None) -> str:
        """DSL text of a ``<library>`` holding the given top-level parameters."""
        from ..dsl.writer import library_to_xml
        chosen = ids if ids is not None else self.ids()
        for i in chosen:
            if i not in self._globals:
                raise WorkbenchError(f"unknown parameter '{i}'{self._did_you_mean(i)}",
                                     _caller())
            if self._globals[i].tag == PRIMITIVE:
                raise WorkbenchError(f"'{i}' is built in: there is nothing to export",
                                     _caller())
        return library_to_xml([self._globals[i] for i in chosen])

    def __repr__(self) -> str:
        return f"<Library: {len(self)} parameters from {len(self._files)} files>"


def _refuse_meta(view: Parameter, where: str | None) -> None:
    """Meta is read-only from Python (an edit would have no DSL form to export)."""
    v: Parameter | None = view
    while v is not None:
        if v._key == "@meta":
            raise WorkbenchError(f"{view.path} is meta, which is read-only from Python: edit "
                                 "<meta> in the DSL", where)
        v = v._parent


def _refuse_through_reference(view: Parameter, where: str | None) -> None:
    """An edit reached through a reference would land in another top-level
    parameter (what the reference stands for): refuse it, saying where to edit."""
    v: Parameter | None = view
    while v is not None:
        via = v._via
        if via is not None:
            raise WorkbenchError(
                f"{view.path} is reached through the reference '{via.reference_id}' of "
                f"{via.path}, so this edit would change {view.path} for everyone that uses "
                f"it: edit lib['{view.path}'] if that is meant", where)
        v = v._parent


def _file_of(node: Node) -> str | None:
    if not node.where or ":" not in node.where:
        return None
    return str(Path(node.where.rsplit(":", 1)[0]).resolve())


def _expand(paths: tuple[str | Path, ...]) -> list[Path]:
    out: list[Path] = []
    for p in paths:
        path = Path(p)
        if path.is_dir():
            out.extend(sorted(q.resolve() for q in path.rglob("*.xml")))
        elif path.exists():
            out.append(path.resolve())
        else:
            raise WorkbenchError(f"no such file or folder: {path}", _caller())
    seen: set[Path] = set()
    return [p for p in out if not (p in seen or seen.add(p))]


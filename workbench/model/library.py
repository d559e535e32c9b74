"""The library: parameters by global name, loading, and the editing API.

Prototype names are global (DESIGN §3.4): the top-level ids of all loaded
files and the ids given to `clone()`; they live in the library's store
(`store.py`, ``lib.definitions``). Loading is all-or-nothing: files are read
and checked into a staging area, and only a clean result is merged, so
nothing half-loaded stays after an error. Edits (`edits.py`) are undoable
steps (`history.py`); observers subscribed with `subscribe` are told about
every load, edit, undo and redo.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import AbstractContextManager, contextmanager
from pathlib import Path
from typing import Any

from ..caller import caller_place as _caller
from ..dsl.node import PRIMITIVE, Node
from ..dsl.reader import read_file
from ..dsl.values import show
from ..dsl.writer import library_to_xml
from ..errors import WorkbenchError
from .edits import Editor
from .explain import diff as diff_of
from .explain import explain as explanation_of
from .history import History
from .parameter import Parameter, split_path
from .provenance import Change, Explanation
from .store import LOAD, Changed, Definitions, Observer
from .validate import check_references, validate
from .view import View


class Library:
    """All loaded parameters by global name.

    >>> import workbench as wb
    >>> lib = wb.load("skills")                      # doctest: +SKIP
    >>> lib["lin_motion"].clone("down", axes="z", offsets=0.05)   # doctest: +SKIP
    >>> lib.undo()                                   # doctest: +SKIP
    >>> unsubscribe = lib.subscribe(print)           # doctest: +SKIP
    """

    def __init__(self) -> None:
        self.definitions = Definitions()
        self._history = History(self.definitions)
        self._editor = Editor(self.definitions, self._history, self.get)
        self._views: dict[str, Parameter] = self.definitions.new_cache()
        self._files: list[Path] = []

    # ----------------------------------------------------------------- names
    def __getitem__(self, name: str) -> Parameter:
        if not isinstance(name, str):  # lib[0], lib[None]
            raise WorkbenchError(f"a parameter is named by a string, not {show(name)}",
                                 _caller())
        if "." in name or "[" in name:
            head, *rest = split_path(name)
            view = self[str(head)]
            for part in rest:
                view = view[part]
            return view
        view = self.get(name)
        if view is None:
            raise WorkbenchError(
                f"unknown parameter '{name}'{self.definitions.did_you_mean(name)}", _caller())
        return view

    def __setitem__(self, name: str, new: Any) -> None:
        self[name].value = new

    def __contains__(self, name: object) -> bool:
        return isinstance(name, str) and name in self.definitions

    def __iter__(self) -> Iterator[str]:
        return iter(self.ids())

    def __len__(self) -> int:
        return len(self.ids())

    def get(self, name: str) -> Parameter | None:
        """The top-level parameter `name` (a primitive too), or None."""
        view = self._views.get(name)
        if view is not None:
            return view
        defs = self.definitions
        if name not in defs:
            return None
        view = Parameter(self, None, name, defs.chain(name))
        self._views[name] = view
        return view

    def ids(self, file: str | Path | None = None) -> list[str]:
        """Top-level ids (not the built-in primitives), optionally of one file."""
        out = self.definitions.names()
        if file is not None:
            target = str(Path(file).resolve())
            out = [k for k in out if _file_of(self.definitions.get(k)) == target]
        return out

    @property
    def files(self) -> list[Path]:
        return list(self._files)

    @property
    def generation(self) -> int:
        """Moves with every change of the definitions (see `Definitions.generation`)."""
        return self.definitions.generation

    def subscribe(self, observer: Observer) -> Callable[[], None]:
        """Call ``observer(changed)`` after every load, edit, undo and redo (a `Changed`
        record: what happened, to which top-level ids and paths); returns the
        function that unsubscribes it. See `workbench.model.store`."""
        return self.definitions.subscribe(observer)

    # --------------------------------------------------------------- loading
    def load(self, *paths: str | Path) -> Library:
        """Load DSL files or folders (recursively, ``*.xml``) into this library.

        All-or-nothing: on any error a `WorkbenchError` lists every problem and
        the library is as it was.
        """
        files = _expand(paths)
        known = {str(f) for f in self._files}
        files = [f for f in files if str(f) not in known]
        defs = self.definitions
        staged: dict[str, Node] = {}
        problems: list[WorkbenchError] = []
        for f in files:
            try:
                nodes = read_file(f)
            except WorkbenchError as err:
                problems.extend(err.problems)
                continue
            for node in nodes:
                other = staged.get(node.id or "") or defs.get(node.id or "")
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
            defs.define(k, node)
        problems = validate(self, list(staged))
        if problems:
            for k in staged:
                defs.remove(k)
            raise WorkbenchError.several(problems)
        self._files.extend(files)
        if staged:
            defs.notify(Changed(LOAD, tuple(staged), tuple(staged)))
        return self

    def check(self, strict: bool = True) -> list[WorkbenchError]:
        """Problems in the loaded library; strict resolves every reachable reference."""
        return check_references(self, self.ids()) if strict else []

    # --------------------------------------------------------------- editing
    def assign(self, target: str | View, new: Any) -> None:
        """Edit a parameter's value (what ``lib[path] = new`` and ``p.value = new`` do)."""
        view = self[target] if isinstance(target, str) else target
        assert isinstance(view, Parameter)
        self._editor.assign(view, new)

    def clone(self, new_id: str, prototype: str | View, **edits: Any) -> Parameter:
        """Register ``new_id`` as a clone of ``prototype`` with the given edits.

        >>> lib.clone("my_lin", "lin_motion", tool="grip_point", axes="z")  # doctest: +SKIP
        """
        if isinstance(prototype, View) and prototype.enclosing is None:
            prototype = str(prototype.slot)  # lib.clone("x", lib["lin_motion"])
        return self._editor.clone(new_id, prototype, edits)  # type: ignore[arg-type]

    def edit(self) -> AbstractContextManager[None]:
        """Group edits into one undo step; on an error inside, all are undone."""
        return self._history.group()

    @contextmanager
    def temporary(self, edits: dict[str, Any]) -> Iterator[None]:
        """Apply ``{"skill.path": value}`` edits for the duration of a block only.

        Afterwards the library is as before, and the undo history too.

        >>> with lib.temporary({"my_lin_motion.offsets": 0.05}):   # doctest: +SKIP
        ...     session.run("my_lin_motion")
        """
        def apply() -> None:
            for path, value in edits.items():
                self[path] = value

        with self._history.temporary(apply):
            yield

    def undo(self) -> bool:
        """Undo the last edit made in Python; False when there is none."""
        return self._history.undo()

    def redo(self) -> bool:
        """Redo the last undone edit; False when there is none."""
        return self._history.redo()

    # --------------------------------------------------------------- reading
    def explain(self, target: str | View) -> Explanation:
        """Where a value comes from (``lib.explain("my_lin_motion.offsets")``)."""
        view = self[target] if isinstance(target, str) else target
        assert isinstance(view, Parameter)
        return explanation_of(view)

    def diff(self, target: str | View) -> list[Change]:
        """What a top-level parameter changes against its prototype."""
        view = self[target] if isinstance(target, str) else target
        assert isinstance(view, Parameter)
        return diff_of(view)

    def export(self, ids: list[str] | None = None) -> str:
        """DSL text of a ``<library>`` holding the given top-level parameters."""
        defs = self.definitions
        chosen = ids if ids is not None else self.ids()
        for i in chosen:
            if i not in defs:
                raise WorkbenchError(f"unknown parameter '{i}'{defs.did_you_mean(i)}",
                                     _caller())
            if defs.get(i).tag == PRIMITIVE:  # type: ignore[union-attr]
                raise WorkbenchError(f"'{i}' is built in: there is nothing to export",
                                     _caller())
        return library_to_xml([defs.get(i) for i in chosen])  # type: ignore[misc]

    def __repr__(self) -> str:
        return f"<Library: {len(self)} parameters from {len(self._files)} files>"


def _file_of(node: Node | None) -> str | None:
    if node is None or not node.where or ":" not in node.where:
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

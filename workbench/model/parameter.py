"""Live parameter objects: what a notebook user holds and edits.

A `Parameter` is a view (``view.py``: one parameter reached along a path,
read live through its prototype chain) with the Python face a notebook user
expects: children by item and by attribute, assignment that edits
copy-on-write, iteration, and the editing API (`clone`, `explain`, `diff`,
`to_xml`), which it asks of its library.

>>> import workbench as wb
>>> lib = wb.load("tests/data/listings.xml")            # doctest: +SKIP
>>> m = lib["my_lin_motion"].monitors.monitor           # doctest: +SKIP
>>> m.coordinates.value                                  # doctest: +SKIP
['z']
>>> lib["lin_motion"].monitors.monitor.samples = 20     # doctest: +SKIP
>>> m.samples.value                                      # seen by the clone  # doctest: +SKIP
20

Attribute access is a convenience that never hides the API: every public
name of the class (``value``, ``id``, ``clone``, ``slot``, …) wins over a child
of the same id, which is then reached by item (``p["value"]``).
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from typing import Any

from ..caller import caller_place as _caller
from ..dsl.values import is_basic, show
from ..dsl.writer import node_to_xml
from ..errors import WorkbenchError
from .provenance import Change, Explanation
from .view import Key, View


class Parameter(View):
    """One parameter as reached along a path; reads are live, assignment edits.

    Children by item (``p["tool"]``, ``p["skills"][0]``, ``p["monitors.monitor"]``)
    or by attribute where the id is a valid name (``p.monitors.monitor.errors``);
    ``.value`` gives Python natives (``None`` when undefined); assigning to an
    item, an attribute or ``.value`` edits copy-on-write in the top-level
    parameter the path starts at.
    """

    __slots__ = ()

    @View.value.setter
    def value(self, new: Any) -> None:
        self.library.assign(self, new)

    @property
    def is_defined(self) -> bool:
        return self.value is not None

    def children(self) -> list[Parameter]:
        """The children in order (inherited ones included)."""
        return list(self)

    def __iter__(self) -> Iterator[Parameter]:
        res = self.resolved()
        if res.kind == "list":
            for i in range(len(res.list_items())):
                yield res.child(i)
        else:
            for k in res.keys():
                yield res.child(k)

    def __contains__(self, key: object) -> bool:
        return isinstance(key, str | int) and self.get(key) is not None

    def __getitem__(self, key: Key) -> Parameter:
        if not isinstance(key, str | int):  # p[None], p[[0]], p[1.5]
            raise WorkbenchError(f"'{self.path}': a child is named by its id or list "
                                 f"position, not {show(key)}", _caller())
        if isinstance(key, str) and "." in key:
            node: Parameter = self
            for part in split_path(key):
                node = node.child(part)
            return node
        return self.child(key)

    def __setitem__(self, key: Key, new: Any) -> None:
        self[key].value = new

    def __getattr__(self, name: str) -> Parameter:
        if name.startswith("_"):
            raise AttributeError(name)
        kid = self.get(name)
        if kid is None:
            try:
                self.child(name)  # raises the error that names the caller's line
            except WorkbenchError as err:
                raise AttributeError(str(err)) from None
        return kid

    def __setattr__(self, name: str, new: Any) -> None:
        if name in _API or name.startswith("_"):
            if name == "value":
                self.library.assign(self, new)
                return
            if name.startswith("_"):
                raise AttributeError(name)
            # an edit that cannot be made, as any other: at the caller's line
            raise WorkbenchError(f"'{name}' is read-only; a child named '{name}' is "
                                 f"p['{name}']", _caller())
        self.child(name).value = new

    def __dir__(self) -> list[str]:
        return sorted(set(super().__dir__()) | {k for k in self.keys() if k.isidentifier()})

    def __repr__(self) -> str:
        try:
            kind = self.kind
            if kind is not None and is_basic(kind):
                return f"<{self.path}: {kind} = {self.value!r}>"
            if kind == "nested":
                content = self.content
                held = content.prototype if content is not None else "empty"
                return f"<{self.path}: nested holding {held}>"
            return f"<{self.path}: {self.prototype} ({kind}, {len(self)} children)>"
        except WorkbenchError as err:
            return f"<{self.path}: {err.message}>"

    def _ipython_key_completions_(self) -> list[str]:
        return self.keys()

    # ------------------------------------------------------------ editing API
    def clone(self, new_id: str, **edits: Any) -> Parameter:
        """A new top-level parameter with this one as prototype, registered in the library.

        Edits are given by child id, dotted paths as ``**{"monitors.monitor.samples": 5}``.

        >>> my = lib["lin_motion"].clone("my_lin", tool="grip_point", axes="z")  # doctest: +SKIP
        """
        if self.enclosing is not None:
            raise WorkbenchError(f"only top-level parameters can be cloned; '{self.path}' is not",
                                 _caller())
        return self.library.clone(new_id, str(self.slot), **edits)  # type: ignore[return-value]

    def explain(self, path: str | None = None) -> Explanation:
        """Where this value comes from: the definitions read, with file:line and prototype."""
        return self.library.explain(self if path is None else self[path])

    def diff(self) -> list[Change]:
        """What this parameter changes against its prototype (a clone's own edits)."""
        return self.library.diff(self)

    def to_xml(self) -> str:
        """The DSL of this top-level parameter: only what it states itself."""
        node = self.library.definitions.get(str(self.slot))
        if self.enclosing is not None or node is None:
            raise WorkbenchError(f"to_xml() is for top-level parameters; '{self.path}' is not",
                                 _caller())
        return node_to_xml(node)


# Every public name of the class is API (assigning to one is refused, see __setattr__).
_API = frozenset(name for name in dir(Parameter) if not name.startswith("_"))


# One dotted part of a path: an id, then list positions (``skills[0]``, ``[0]`` after a dot).
_PART = re.compile(r"([^\[\]]*)((?:\[[+-]?\d+\])*)")


def split_path(path: str) -> list[Key]:
    """``skills[0].offsets`` → ``["skills", 0, "offsets"]``; a malformed path (an empty
    part, ``[x]``, an unclosed bracket) is an error at the caller's line."""
    out: list[Key] = []
    for part in path.split("."):
        m = _PART.fullmatch(part)
        if m is None or not (m.group(1) or (m.group(2) and out)):
            raise WorkbenchError(f"{show(path)} is not a path (ids joined by dots, list "
                                 "positions in brackets: 'skills[0].offsets')", _caller())
        if m.group(1):
            out.append(m.group(1))
        for index in m.group(2)[1:-1].split("]["):
            if index:
                try:
                    out.append(int(index))
                except ValueError:  # more digits than Python reads (4,300)
                    raise WorkbenchError(f"{show(path)}: no list has that many items",
                                         _caller()) from None
    return out

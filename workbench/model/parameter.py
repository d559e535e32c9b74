"""Live parameter objects: what a notebook user holds and edits.

A `Parameter` is a *view*: one parameter reached along a path from a
top-level definition (``my_lin_motion.monitors.monitor.coordinates``). It owns
no data; every read walks the live prototype chain (`inheritance.py`) and
resolves references in the scope of this path (`references.py`), cached until
the library's next edit.

>>> import workbench as wb
>>> lib = wb.load("tests/data/listings.xml")            # doctest: +SKIP
>>> m = lib["my_lin_motion"].monitors.monitor           # doctest: +SKIP
>>> m.coordinates.value                                  # doctest: +SKIP
['z']
>>> lib["lin_motion"].monitors.monitor.samples = 20     # doctest: +SKIP
>>> m.samples.value                                      # seen by the clone  # doctest: +SKIP
20
"""

from __future__ import annotations

import difflib
from collections.abc import Iterator
from typing import TYPE_CHECKING, Any

from ..caller import caller_place as _caller
from ..dsl.node import NESTED_SLOT, Node
from ..dsl.values import ValueError_, coerce, is_basic
from ..errors import WorkbenchError
from . import inheritance as inh
from .references import resolve

if TYPE_CHECKING:
    from .library import Library

Key = str | int

# Names of the API; a child with one of these ids is reached by item (p["value"]).
_API = frozenset({
    "value", "id", "path", "kind", "where", "prototype", "meta", "clone", "explain", "diff",
    "to_xml", "keys", "is_reference", "reference_id", "library", "content",
    "is_defined", "children", "get", "is_a",
})


class Parameter:
    """One parameter as reached along a path; reads are live, assignment edits.

    Children by item (``p["tool"]``, ``p["skills"][0]``) or by attribute where
    the id is a valid name (``p.monitors.monitor.errors``); ``.value`` gives
    Python natives (``None`` when undefined); assigning to an item, an
    attribute or ``.value`` edits copy-on-write in the top-level parameter the
    path starts at.
    """

    __slots__ = ("_lib", "_parent", "_key", "_chain", "_gen", "_kids", "_target", "_items",
                 "_cached_value", "_path", "_names", "_via")

    def __init__(self, lib: Library, parent: Parameter | None, key: Key,
                 chain: inh.Chain) -> None:
        object.__setattr__(self, "_lib", lib)
        object.__setattr__(self, "_parent", parent)
        object.__setattr__(self, "_key", key)
        object.__setattr__(self, "_chain", chain)
        object.__setattr__(self, "_gen", lib._gen)
        object.__setattr__(self, "_kids", None)  # made when the first child is
        object.__setattr__(self, "_target", None)
        object.__setattr__(self, "_items", None)
        object.__setattr__(self, "_cached_value", _UNSET)
        object.__setattr__(self, "_path", None)
        object.__setattr__(self, "_names", None)
        object.__setattr__(self, "_via", None)  # the reference this view was reached through

    # ------------------------------------------------------------------ chain
    def _layers(self) -> inh.Chain:
        lib = self._lib
        if self._gen != lib._gen:
            if self._parent is None:
                if self._key not in lib._globals:  # e.g. its clone() was undone
                    raise WorkbenchError(f"'{self.path}' no longer exists", _caller())
                chain = lib._global_chain(str(self._key), None)
            else:
                chain = self._parent._child_chain(self._key)
                if chain is None:
                    raise WorkbenchError(f"'{self.path}' no longer exists", _caller())
            object.__setattr__(self, "_chain", chain)
            object.__setattr__(self, "_gen", lib._gen)
            object.__setattr__(self, "_kids", None)
            object.__setattr__(self, "_target", None)
            object.__setattr__(self, "_items", None)
            object.__setattr__(self, "_cached_value", _UNSET)
            object.__setattr__(self, "_names", None)
        return self._chain

    def _ref_node(self) -> Node | None:
        node = inh.decisive(self._layers())
        return node if node is not None and node.ref is not None else None

    def _resolved(self) -> Parameter:
        """This parameter, or what it stands for when it is a reference."""
        chain = self._layers()
        target = self._target
        if target is not None:
            return target
        node = inh.decisive(chain)
        if node is None or node.ref is None:
            object.__setattr__(self, "_target", self)  # not a reference: cached till an edit
            return self
        lib = self._lib
        mark = (id(node), self.path)
        if mark in lib._resolving:
            raise WorkbenchError(f"reference cycle through '{node.ref}' at {self.path}",
                                 node.where)
        lib._resolving.add(mark)
        try:
            target = resolve(self, node)._resolved()
        finally:
            lib._resolving.discard(mark)
        declared = inh.kind_of(chain)
        found = inh.kind_of(target._layers())
        if declared is not None and found is not None and declared != found:
            raise WorkbenchError(
                f"reference '{node.ref}' stands for {target.path}, a {found} parameter, but "
                f"{self.path} is a {declared}", node.where)
        object.__setattr__(self, "_target", target)
        return target

    def _kind(self) -> str | None:
        return inh.kind_of(self._resolved()._layers())

    def _list_items(self) -> list[inh.Item]:
        self._layers()
        if self._items is None:
            object.__setattr__(self, "_items", inh.list_items(self._chain, self._lib._global_chain))
        return self._items  # type: ignore[return-value]

    def _child_chain(self, key: Key) -> inh.Chain | None:
        """Chain of child `key` of this (non-reference) parameter."""
        chain = self._layers()
        kind = inh.kind_of(chain)
        gc = self._lib._global_chain
        if kind == "dictionary" and isinstance(key, str):
            return inh.dict_child(chain, key, gc)
        if kind == "list":
            items = self._list_items()
            if isinstance(key, int):
                return items[key].chain if -len(items) <= key < len(items) else None
            for it in items:
                if it.id == key:
                    return it.chain
            return None
        if kind == "nested" and key == NESTED_SLOT:
            return inh.nested_content(chain, gc)
        return None

    def _child_or_none(self, key: Key) -> Parameter | None:
        kids = self._kids  # only a non-reference view holds kids
        if kids is not None:
            kid = kids.get(key)
            if kid is not None and kid._gen == self._lib._gen and self._gen == kid._gen:
                return kid
        res = self._resolved()
        if res is not self:
            # a child of what a reference stands for: the same parameter as reached
            # from its own top-level, marked so an edit knows where it would land
            target_kid = res._child_or_none(key)
            if target_kid is None:
                return None
            kid = Parameter(self._lib, target_kid._parent, target_kid._key, target_kid._chain)
            object.__setattr__(kid, "_via", self)
            return self._remember(key, kid)
        kind = inh.kind_of(self._chain)
        if kind == "nested" and key != NESTED_SLOT:
            content = self._child_or_none(NESTED_SLOT)
            return content._child_or_none(key) if content is not None else None
        if kind == "list" and isinstance(key, int):
            items = self._list_items()
            if not -len(items) <= key < len(items):
                return None
            key = key % len(items)
            if items[key].id is not None:
                return self._child_or_none(items[key].id)
        chain = self._child_chain(key)
        if chain is None:
            return None
        return self._remember(key, Parameter(self._lib, self, key, chain))

    def _adopt(self, key: Key, chain: inh.Chain) -> Parameter:
        """The child view for a chain the caller already computed (the strict check)."""
        kids = self._kids
        if kids is not None:
            kid = kids.get(key)
            if kid is not None and kid._gen == self._lib._gen:
                return kid
        return self._remember(key, Parameter(self._lib, self, key, chain))

    def _remember(self, key: Key, kid: Parameter) -> Parameter:
        """Cache a child view until the next edit (`_layers` drops the cache)."""
        if self._kids is None:
            object.__setattr__(self, "_kids", {})
        self._kids[key] = kid
        return kid

    def _scope_lookup(self, name: str, skip: Key | None) -> Parameter | None:
        """A child found by name when resolving a reference (lists: items with an id)."""
        if name == skip:
            return None
        res = self._resolved()
        names = res._names
        if names is None:  # the ids a reference can find here, cached till an edit
            kind = inh.kind_of(res._layers())
            names = frozenset(res.keys()) if kind in ("dictionary", "list") else frozenset()
            object.__setattr__(res, "_names", names)
        if name not in names:
            return None
        return res._child_or_none(name)

    def _child(self, key: Key) -> Parameter:
        kid = self._child_or_none(key)
        if kid is None:
            raise self._no_child(key)
        return kid

    def _no_child(self, key: Key) -> WorkbenchError:
        res = self._resolved()
        kind = res._kind()
        where = _caller()
        if isinstance(key, int):
            return WorkbenchError(f"'{self.path}' has no item {key} (it has {len(self)})", where)
        if kind not in ("dictionary", "list", "nested"):
            return WorkbenchError(f"'{self.path}' is a {kind} parameter and has no member '{key}'",
                                  where)
        names = list(res.keys())
        near = difflib.get_close_matches(str(key), names, n=1)
        hint = f" (did you mean '{near[0]}'?)" if near else ""
        return WorkbenchError(f"'{self.path}' has no member '{key}'{hint}", where)

    # ---------------------------------------------------------------- public
    @property
    def library(self) -> Library:
        return self._lib

    @property
    def id(self) -> str | None:
        """The parameter's id (None for an anonymous list item)."""
        return self._key if isinstance(self._key, str) and self._key != NESTED_SLOT else None

    @property
    def path(self) -> str:
        """Dotted path from the top-level parameter, e.g. ``my_approach.skills[0].tool``."""
        path = self._path
        if path is not None:
            return path
        if self._parent is None:
            path = str(self._key)
        else:
            base = self._parent.path
            if isinstance(self._key, int):
                path = f"{base}[{self._key}]"
            elif self._key == NESTED_SLOT:
                path = base
            else:
                path = f"{base}.{self._key}"
        object.__setattr__(self, "_path", path)
        return path

    @property
    def kind(self) -> str | None:
        """The primitive it derives from: ``float``, ``string_csv``, ``dictionary``, …"""
        return self._kind()

    @property
    def is_reference(self) -> bool:
        return self._ref_node() is not None

    @property
    def reference_id(self) -> str | None:
        node = self._ref_node()
        return node.ref if node is not None else None

    @property
    def where(self) -> str | None:
        """file:line of the definition read for this parameter (the most derived one)."""
        return self._layers()[0].where

    @property
    def prototype(self) -> str | None:
        """Name of the global prototype this parameter derives from, nearest first."""
        for layer in self._resolved()._layers():
            if layer.proto is not None:
                return layer.proto
            if layer.tag == "primitive":
                return layer.id
        return None

    @property
    def meta(self) -> Parameter:
        """The meta dictionary (description, implementation, restrictions, …)."""
        res = self._resolved()
        base = (res._lib._meta_base, res._lib._globals["dictionary"])
        chain = inh.meta_chain(res._layers(), base)
        return _MetaParameter(res._lib, res, "@meta", chain)

    @property
    def content(self) -> Parameter | None:
        """The child of a nested parameter (None when it holds none)."""
        return self._resolved()._child_or_none(NESTED_SLOT)

    @property
    def value(self) -> Any:
        """Python natives: str/float/int/bool or a list of them; dict for a
        dictionary, list for a list; None when undefined."""
        res = self._resolved()
        res._layers()
        if res._cached_value is not _UNSET:
            return _copy(res._cached_value)
        lib = res._lib
        mark = (1 if res._key == NESTED_SLOT else 0, res.path)  # a nested's child shares its path
        if mark in lib._resolving:  # a container whose value contains itself
            raise WorkbenchError(f"the value of {res.path} contains itself (through a "
                                 "reference)", res.where)
        lib._resolving.add(mark)
        try:
            value = res._compute_value()
        finally:
            lib._resolving.discard(mark)
        object.__setattr__(res, "_cached_value", value)
        return _copy(value)

    @value.setter
    def value(self, new: Any) -> None:
        self._lib._set_value(self, new)

    @property
    def is_defined(self) -> bool:
        return self.value is not None

    def _compute_value(self) -> Any:
        chain = self._chain
        kind = inh.kind_of(chain)
        if kind is None:
            return None
        if is_basic(kind):
            for layer in chain:
                if layer.has_value:
                    return layer.native(kind)
            return None
        if kind == "dictionary":
            return {k: self._child(k).value for k in self.keys()}
        if kind == "list":
            return [self._child(i).value for i in range(len(self._list_items()))]
        content = self._child_or_none(NESTED_SLOT)
        return content.value if content is not None else None

    def is_a(self, prototype: str) -> bool:
        """Whether this parameter derives from the global `prototype` (``p.is_a("skill")``)."""
        want = self._lib._globals.get(prototype)
        return want is not None and any(layer is want for layer in self._resolved()._layers())

    def keys(self) -> list[str]:
        """Ids of the children (dictionary) or of the items that have one (list)."""
        res = self._resolved()
        chain = res._layers()
        kind = inh.kind_of(chain)
        if kind == "dictionary":
            return inh.dict_keys(chain)
        if kind == "list":
            return [it.id for it in res._list_items() if it.id is not None]
        if kind == "nested":
            c = res.content
            return c.keys() if c is not None else []
        return []

    def children(self) -> list[Parameter]:
        """The children in order (inherited ones included)."""
        return list(self)

    def get(self, key: Key, default: Any = None) -> Parameter | Any:
        kid = self._child_or_none(key)
        return default if kid is None else kid

    def __len__(self) -> int:
        res = self._resolved()
        kind = res._kind()
        if kind == "list":
            return len(res._list_items())
        if kind in ("dictionary", "nested"):
            return len(res.keys())
        value = res.value
        return len(value) if isinstance(value, list) else 0

    def __iter__(self) -> Iterator[Parameter]:
        res = self._resolved()
        if res._kind() == "list":
            for i in range(len(res._list_items())):
                yield res._child(i)
        else:
            for k in res.keys():
                yield res._child(k)

    def __contains__(self, key: object) -> bool:
        return isinstance(key, str | int) and self._child_or_none(key) is not None

    def __getitem__(self, key: Key) -> Parameter:
        if isinstance(key, str) and "." in key:
            node: Parameter = self
            for part in _split_path(key):
                node = node._child(part)
            return node
        return self._child(key)

    def __setitem__(self, key: Key, new: Any) -> None:
        self[key].value = new

    def __getattr__(self, name: str) -> Parameter:
        if name.startswith("_"):
            raise AttributeError(name)
        kid = self._child_or_none(name)
        if kid is None:
            raise AttributeError(str(self._no_child(name)))
        return kid

    def __setattr__(self, name: str, new: Any) -> None:
        if name in _API or name.startswith("_"):
            if name == "value":
                self._lib._set_value(self, new)
                return
            raise AttributeError(f"'{name}' is read-only; a child named '{name}' is p['{name}']")
        self._child(name).value = new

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
        if self._parent is not None:
            raise WorkbenchError(f"only top-level parameters can be cloned; '{self.path}' is not",
                                 _caller())
        return self._lib.clone(new_id, str(self._key), **edits)

    def explain(self, path: str | None = None) -> Explanation:
        """Where this value comes from: the definitions read, with file:line and prototype."""
        from .explain import explain
        return explain(self if path is None else self[path])

    def diff(self) -> list[Change]:
        """What this parameter changes against its prototype (a clone's own edits)."""
        from .explain import diff
        return diff(self)

    def to_xml(self) -> str:
        """The DSL of this top-level parameter: only what it states itself."""
        from ..dsl.writer import node_to_xml
        if self._parent is not None:
            raise WorkbenchError(f"to_xml() is for top-level parameters; '{self.path}' is not",
                                 _caller())
        return node_to_xml(self._lib._globals[str(self._key)])


class _MetaParameter(Parameter):
    """A parameter's meta dictionary (read-only from Python for now: edit meta in XML)."""

    __slots__ = ()

    def _layers(self) -> inh.Chain:
        lib = self._lib
        if self._gen != lib._gen and self._parent is not None:
            owner = self._parent._resolved()
            base = (lib._meta_base, lib._globals["dictionary"])
            object.__setattr__(self, "_chain", inh.meta_chain(owner._layers(), base))
            object.__setattr__(self, "_gen", lib._gen)
            object.__setattr__(self, "_kids", None)
            object.__setattr__(self, "_target", None)
            object.__setattr__(self, "_cached_value", _UNSET)
            object.__setattr__(self, "_names", None)
        return self._chain

    @property
    def path(self) -> str:
        return f"{self._parent.path}.meta" if self._parent is not None else "meta"


class _Unset:
    def __repr__(self) -> str:
        return "<unset>"


_UNSET: Any = _Unset()


def _copy(value: Any) -> Any:
    if isinstance(value, list):
        return list(value)
    if isinstance(value, dict):
        return dict(value)
    return value


def _split_path(path: str) -> list[Key]:
    """``skills[0].offsets`` → ``["skills", 0, "offsets"]``."""
    out: list[Key] = []
    for part in path.split("."):
        while "[" in part:
            head, _, rest = part.partition("[")
            if head:
                out.append(head)
            idx, _, part = rest.partition("]")
            out.append(int(idx))
        if part:
            out.append(part)
    return out


def coerce_for(view: Parameter, kind: str, new: Any) -> Any:
    try:
        return coerce(kind, new)
    except ValueError_ as err:
        raise WorkbenchError(f"{view.path}: {err} (expected {kind})") from None


from .explain import Change, Explanation  # noqa: E402

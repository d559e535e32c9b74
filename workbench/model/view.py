"""Reading one parameter along a path: the public inside of `Parameter`.

A *view* is one parameter reached along a path from a top-level definition
(``my_lin_motion.monitors.monitor.coordinates``). It owns no data: it reads
the live prototype chain (`inheritance.py`) and resolves references in the
scope of its path (`references.py`), and caches what it read until the
store's generation moves (`store.py`). Reading never writes a definition.

`Parameter` (``parameter.py``) is the view a user holds; it adds item and
attribute access, assignment and the editing API. What is here is what the
model's own modules (references, validation, provenance, edits) and tools such
as a widget panel read: `enclosing` and `slot` (where the view was reached
from), `via` (the reference it was reached through), `layers()` (the
definitions that make it), `resolved()`, `lookup()`, `list_items()`,
`child_from()` and `what_if()`, besides the reading API (`value`, `kind`,
`keys()`, `get()`, `child()`, `meta`, …).
"""

from __future__ import annotations

import difflib
from typing import Any, Protocol, Self

from ..caller import caller_place as _caller
from ..dsl.node import NESTED_SLOT
from ..dsl.values import is_basic
from ..errors import WorkbenchError
from . import inheritance as inh
from .provenance import Change, Explanation
from .references import resolve
from .store import Definitions

Key = str | int
META_SLOT = "@meta"  # the slot of a parameter's meta dictionary

# Marks of the reads in progress (a reference being resolved, a value being
# computed), so that a cycle through references is refused, not recursed into.
_READING: set[tuple[Any, ...]] = set()
# Bounds on how deep a file makes reading recurse (Python's stack is ~1,000 calls, a level
# here a few): parameters within parameters (also through prototypes), reads within reads.
MAX_DEPTH, MAX_READS = 64, 100


class Owner(Protocol):
    """What a view asks of the library it belongs to. `Library` is the one
    implementation; naming it here keeps this module below ``library.py``."""

    definitions: Definitions

    def get(self, name: str) -> View | None: ...
    def assign(self, target: str | View, new: Any) -> None: ...
    def clone(self, new_id: str, prototype: str | View, **edits: Any) -> View: ...
    def explain(self, target: str | View) -> Explanation: ...
    def diff(self, target: str | View) -> list[Change]: ...


class View:
    """One parameter as reached along a path; every read is live.

    Where it was reached, read-only attributes (assigning to one is refused):

    - `enclosing`: the parameter this one was reached from (None at top level);
    - `slot`: its place there — an id, a list position, ``*`` (a nested's child)
      or ``@meta``; for a top-level parameter, its global name;
    - `via`: the reference it was reached through (an edit here would land in
      what the reference stands for), or None.
    """

    __slots__ = ("enclosing", "slot", "via", "_lib", "_defs", "_chain", "_gen", "_kids",
                 "_target", "_items", "_cached_value", "_path", "_names", "_depth")
    enclosing: Self | None
    slot: Key
    via: Self | None

    def __init__(self, lib: Owner, parent: View | None, key: Key, chain: inh.Chain) -> None:
        # `Parameter.__setattr__` edits; the view's own state is set past it (a view is
        # made for every child read: one lookup of the setter, not thirteen)
        put = object.__setattr__
        defs = lib.definitions
        put(self, "_lib", lib)
        put(self, "_defs", defs)
        put(self, "enclosing", parent)
        put(self, "slot", key)
        put(self, "_chain", chain)
        put(self, "_gen", defs.generation)
        put(self, "_kids", None)  # made when the first child is
        put(self, "_target", None)
        put(self, "_items", None)
        put(self, "_cached_value", _UNSET)
        put(self, "_path", None)
        put(self, "_names", None)
        put(self, "via", None)
        depth = 0 if parent is None else parent._depth + 1
        put(self, "_depth", depth)
        if depth > MAX_DEPTH:
            raise WorkbenchError(f"'{self.path}' is nested more than {MAX_DEPTH} parameters "
                                 "deep (through its members or its prototypes' members)",
                                 chain[0].where if chain else None)

    # ------------------------------------------------------------ where it is
    @property
    def library(self) -> Owner:
        """The library this parameter belongs to."""
        return self._lib

    @property
    def id(self) -> str | None:
        """The parameter's id (None for an anonymous list item)."""
        key = self.slot
        return key if isinstance(key, str) and key not in (NESTED_SLOT, META_SLOT) else None

    @property
    def path(self) -> str:
        """Dotted path from the top-level parameter, e.g. ``my_approach.skills[0].tool``."""
        path = self._path
        if path is not None:
            return path
        key = self.slot
        if self.enclosing is None:
            path = str(key)
        else:
            base = self.enclosing.path
            if isinstance(key, int):
                path = f"{base}[{key}]"
            elif key == NESTED_SLOT:
                path = base
            elif key == META_SLOT:
                path = f"{base}.meta"
            else:
                path = f"{base}.{key}"
        object.__setattr__(self, "_path", path)
        return path

    # ------------------------------------------------------------ definitions
    def layers(self) -> inh.Chain:
        """The definitions that make this parameter, most derived first (its own edit,
        then its prototype's, …, the primitive); re-read after every change."""
        if self._gen != self._defs.generation:
            chain = self._fresh_chain()
            put = object.__setattr__
            put(self, "_chain", chain)
            put(self, "_gen", self._defs.generation)
            put(self, "_kids", None)
            put(self, "_target", None)
            put(self, "_items", None)
            put(self, "_cached_value", _UNSET)
            put(self, "_names", None)
        return self._chain

    def _fresh_chain(self) -> inh.Chain:
        parent = self.enclosing
        if parent is None:
            if self.slot not in self._defs:  # e.g. its clone() was undone
                raise WorkbenchError(f"'{self.path}' no longer exists", _caller())
            return self._defs.chain(str(self.slot))
        if self.slot == META_SLOT:
            return inh.meta_chain(parent.resolved().layers(), self._defs.meta_base)
        chain = parent._child_chain(self.slot)
        if chain is None:
            raise WorkbenchError(f"'{self.path}' no longer exists", _caller())
        return chain

    def resolved(self) -> Self:
        """This parameter, or what it stands for when it is a reference (every hop)."""
        chain = self.layers()
        target = self._target
        if target is not None:
            return target
        node = inh.decisive(chain)
        if node is None or node.ref is None:
            object.__setattr__(self, "_target", self)  # not a reference: cached till an edit
            return self
        mark = (id(node), self.path)
        if mark in _READING:
            raise WorkbenchError(f"reference cycle through '{node.ref}' at {self.path}",
                                 node.where)
        _too_deep(self.path, node.where)
        _READING.add(mark)
        try:
            target = resolve(self, node).resolved()
        finally:
            _READING.discard(mark)
        declared = inh.kind_of(chain)
        found = inh.kind_of(target.layers())
        if declared is not None and found is not None and declared != found:
            raise WorkbenchError(
                f"reference '{node.ref}' stands for {target.path}, a {found} parameter, but "
                f"{self.path} is a {declared}", node.where)
        object.__setattr__(self, "_target", target)
        return target


    def list_items(self) -> list[inh.Item]:
        """The items of a list, inherited ones first (DESIGN §3.5), each its id and layers."""
        self.layers()
        if self._items is None:
            object.__setattr__(self, "_items", inh.list_items(self._chain, self._defs.chain))
        return self._items  # type: ignore[return-value]

    # --------------------------------------------------------------- children
    def get(self, key: Key, default: Any = None) -> Self | Any:
        """Child `key` (an id, or a list position), or `default` when there is none."""
        kid = self._child_or_none(key)
        return default if kid is None else kid

    def lookup(self, name: str) -> Self | None:
        """The child a reference finds here by `name` (in a list: only items with an id)."""
        res = self.resolved()
        names = res._names
        if names is None:  # the ids a reference can find here, cached till an edit
            kind = inh.kind_of(res.layers())
            names = frozenset(res.keys()) if kind in ("dictionary", "list") else frozenset()
            object.__setattr__(res, "_names", names)
        if name not in names:
            return None
        return res._child_or_none(name)

    def child_from(self, key: Key, layers: inh.Chain) -> Self:
        """The child view `key` for layers the caller already computed (they must be
        this parameter's own: the strict check walks the chains itself)."""
        kids = self._kids
        if kids is not None:
            kid = kids.get(key)
            if kid is not None and kid._gen == self._defs.generation:
                return kid
        return self._remember(key, type(self)(self._lib, self, key, layers))

    def what_if(self, layers: inh.Chain) -> Self:
        """This parameter as it would read from other `layers`, in the same scope:
        nothing is changed and nothing cached (``explain``'s "before this edit")."""
        return type(self)(self._lib, self.enclosing, self.slot, layers)

    def _child_chain(self, key: Key) -> inh.Chain | None:
        """Chain of child `key` of this (non-reference) parameter."""
        chain = self.layers()
        kind = inh.kind_of(chain)
        if kind == "dictionary" and isinstance(key, str):
            return inh.dict_child(chain, key, self._defs.chain)
        if kind == "list":
            items = self.list_items()
            if isinstance(key, int):
                return items[key].chain if -len(items) <= key < len(items) else None
            for it in items:
                if it.id == key:
                    return it.chain
            return None
        if kind == "nested" and key == NESTED_SLOT:
            return inh.nested_content(chain, self._defs.chain)
        return None

    def _child_or_none(self, key: Key) -> Self | None:
        kids = self._kids  # only a non-reference view holds kids
        if kids is not None:
            kid = kids.get(key)
            if kid is not None and kid._gen == self._defs.generation and self._gen == kid._gen:
                return kid
        res = self.resolved()
        if res is not self:
            # a child of what a reference stands for: the same parameter as reached
            # from its own top-level, marked so an edit knows where it would land
            target_kid = res._child_or_none(key)
            if target_kid is None:
                return None
            kid = type(self)(self._lib, target_kid.enclosing, target_kid.slot, target_kid._chain)
            object.__setattr__(kid, "via", self)
            return self._remember(key, kid)
        kind = inh.kind_of(self._chain)
        if kind == "nested" and key != NESTED_SLOT:
            content = self._child_or_none(NESTED_SLOT)
            return content._child_or_none(key) if content is not None else None
        if kind == "list" and isinstance(key, int):
            items = self.list_items()
            if not -len(items) <= key < len(items):
                return None
            key = key % len(items)
            if items[key].id is not None:
                return self._child_or_none(items[key].id)
        chain = self._child_chain(key)
        if chain is None:
            return None
        return self._remember(key, type(self)(self._lib, self, key, chain))

    def _remember(self, key: Key, kid: Self) -> Self:
        """Cache a child view until the next change (`layers` drops the cache)."""
        if self._kids is None:
            object.__setattr__(self, "_kids", {})
        self._kids[key] = kid
        return kid

    def child(self, key: Key) -> Self:
        """Child `key`; when there is none, a `WorkbenchError` at the caller's line that
        suggests a near id."""
        kid = self._child_or_none(key)
        if kid is None:
            raise self._no_child(key)
        return kid

    def _no_child(self, key: Key) -> WorkbenchError:
        res = self.resolved()
        kind = res.kind
        # from the package's own reading (a check, a run's spec) there is no Python caller:
        # the place is the parameter's definition, which lacks the member
        where = _caller() or res.where
        if isinstance(key, int):
            return WorkbenchError(f"'{self.path}' has no item {key} (it has {len(self)})", where)
        if kind not in ("dictionary", "list", "nested"):
            return WorkbenchError(f"'{self.path}' is a {kind} parameter and has no member '{key}'",
                                  where)
        names = list(res.keys())
        near = difflib.get_close_matches(str(key), names, n=1)
        hint = f" (did you mean '{near[0]}'?)" if near else ""
        return WorkbenchError(f"'{self.path}' has no member '{key}'{hint}", where)

    # ---------------------------------------------------------------- reading
    @property
    def kind(self) -> str | None:
        """The primitive it derives from: ``float``, ``string_csv``, ``dictionary``, …"""
        return inh.kind_of(self.resolved().layers())

    @property
    def is_reference(self) -> bool:
        node = inh.decisive(self.layers())
        return node is not None and node.ref is not None

    @property
    def reference_id(self) -> str | None:
        node = inh.decisive(self.layers())
        return node.ref if node is not None else None

    @property
    def where(self) -> str | None:
        """file:line of the definition read for this parameter (the most derived one)."""
        return self.layers()[0].where

    @property
    def prototype(self) -> str | None:
        """Name of the global prototype this parameter derives from, nearest first."""
        for layer in self.resolved().layers():
            if layer.proto is not None:
                return layer.proto
            if layer.tag == "primitive":
                return layer.id
        return None

    @property
    def meta(self) -> Self:
        """The meta dictionary (description, implementation, restrictions, …)."""
        res = self.resolved()
        chain = inh.meta_chain(res.layers(), self._defs.meta_base)
        return type(self)(self._lib, res, META_SLOT, chain)

    @property
    def content(self) -> Self | None:
        """The child of a nested parameter (None when it holds none)."""
        return self.resolved()._child_or_none(NESTED_SLOT)

    @property
    def value(self) -> Any:
        """Python natives: str/float/int/bool or a list of them; dict for a
        dictionary, list for a list; None when undefined."""
        res = self.resolved()
        res.layers()
        if res._cached_value is not _UNSET:
            return _copy(res._cached_value)
        # a nested's child shares its path (a nested in a nested too): count the hops
        depth, v = 0, res
        while v.slot == NESTED_SLOT and v.enclosing is not None:
            depth, v = depth + 1, v.enclosing
        mark = (id(self._defs), depth, res.path)
        if mark in _READING:  # a container whose value contains itself
            raise WorkbenchError(f"the value of {res.path} contains itself (through a "
                                 "reference)", res.where)
        _READING.add(mark)
        try:
            value = res._compute_value()
        finally:
            _READING.discard(mark)
        object.__setattr__(res, "_cached_value", value)
        return _copy(value)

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
            return {k: self.child(k).value for k in self.keys()}
        if kind == "list":
            return [self.child(i).value for i in range(len(self.list_items()))]
        content = self._child_or_none(NESTED_SLOT)
        return content.value if content is not None else None

    def is_a(self, prototype: str) -> bool:
        """Whether this parameter derives from the global `prototype` (``p.is_a("skill")``)."""
        want = self._defs.get(prototype)
        return want is not None and any(layer is want for layer in self.resolved().layers())

    def keys(self) -> list[str]:
        """Ids of the children (dictionary) or of the items that have one (list)."""
        res = self.resolved()
        chain = res.layers()
        kind = inh.kind_of(chain)
        if kind == "dictionary":
            return inh.dict_keys(chain)
        if kind == "list":
            return [it.id for it in res.list_items() if it.id is not None]
        if kind == "nested":
            c = res.content
            return c.keys() if c is not None else []
        return []

    def __len__(self) -> int:
        """Children of a list, dictionary or nested (inherited ones included); elements
        of a csv value."""
        res = self.resolved()
        kind = res.kind
        if kind == "list":
            return len(res.list_items())
        if kind in ("dictionary", "nested"):
            return len(res.keys())
        value = res.value
        return len(value) if isinstance(value, list) else 0


def _too_deep(path: str, where: str | None) -> None:  # a chain of references, values in it
    if len(_READING) >= MAX_READS:
        raise WorkbenchError(f"reading {path} needs more than {MAX_READS} references and "
                             "values read within one another (a chain of references this "
                             "long is refused)", where)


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

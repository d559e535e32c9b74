"""The store of definitions: one per library, the model's public inside.

It holds the top-level definitions by global name (DESIGN §3.4: the top-level
ids of all loaded files, the ids given to `clone()`, and the built-in
primitives), and three things everything else reads:

- `chain(name)`: the prototype chain of a name, its definition first and the
  primitive last, cached until the next change;
- `generation`: a counter moved by every change (a load, an edit, an undo, a
  definition added or removed), so a reader can tell that what it computed is
  stale — the views of `view.py` cache by it; a dict from `new_cache()` is
  emptied at every change instead (the library's views of global names);
- change notifications: ``unsubscribe = store.subscribe(callback)``; after each
  successful load, edit (or group of edits), undo, redo, and a temporary
  block's edits and their revert, every callback gets one `Changed` record.
  A failed edit or load changes nothing and tells nobody.

An observer that raises does not break the change it is told about: the change
stands, the other observers are still told, and the exception is reported as a
`RuntimeWarning` (an observer is a panel or a viewer; its bug must not make an
edit that succeeded look failed, nor leave the library half-notified).
"""

from __future__ import annotations

import difflib
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from ..dsl.node import PRIMITIVE, Node
from ..errors import WorkbenchError
from . import inheritance as inh
from .builtin import meta_base, primitives

# The most definitions a prototype chain holds (a skill's is about ten): a file of
# thousands of clones, each the prototype of the next, would make every read walk them.
MAX_CHAIN = 100

# What a `Changed` record says happened.
EDIT, UNDO, REDO, LOAD = "edit", "undo", "redo", "load"
TEMPORARY, REVERT = "temporary", "revert"  # a temporary() block's edits, and their revert


@dataclass(frozen=True)
class Changed:
    """One change observers are told about.

    `action` is ``edit``, ``undo``, ``redo``, ``load``, ``temporary`` (the edits
    of a `Library.temporary` block, applied) or ``revert`` (the same edits,
    reverted as the block ends); `ids` are the top-level ids it touched, in
    order; `paths` the parameters edited (``my_lin_motion.offsets``; for a load,
    the ids loaded).
    """

    action: str
    ids: tuple[str, ...]
    paths: tuple[str, ...]


Observer = Callable[[Changed], None]


class Definitions:
    """Top-level definitions by global name, their prototype chains, the generation
    counter, and the observers of changes.

    >>> defs = Definitions()
    >>> [n.id for n in defs.chain("float")]
    ['float']
    """

    def __init__(self) -> None:
        self._nodes: dict[str, Node] = primitives()
        self.generation = 0
        """Moved by every change (`touch`); read it, never set it."""
        self.meta_base: inh.Chain = (meta_base(), self._nodes["dictionary"])
        """The chain every parameter's meta ends with (DESIGN §3.10)."""
        self._caches: list[dict[Any, Any]] = []
        self._chains: dict[str, inh.Chain] = self.new_cache()
        self._observers: list[Observer] = []

    # ------------------------------------------------------------------ names
    def get(self, name: str) -> Node | None:
        """The top-level definition of `name` (a primitive's too), or None."""
        return self._nodes.get(name)

    def __contains__(self, name: str) -> bool:
        return name in self._nodes

    def names(self) -> list[str]:
        """Global names defined by files and clones (not the built-in primitives), in order."""
        return [k for k, n in self._nodes.items() if n.tag != PRIMITIVE]

    def define(self, name: str, node: Node) -> None:
        """Make `node` the definition of the global `name`."""
        self._nodes[name] = node
        self.touch()

    def remove(self, name: str) -> None:
        """Forget the global `name` (an undone clone, a load rolled back)."""
        self._nodes.pop(name, None)
        self.touch()

    def touch(self) -> None:
        """Say that definitions changed: every cached reading is stale."""
        self.generation += 1
        for cache in self._caches:
            cache.clear()

    def new_cache(self) -> dict[Any, Any]:
        """A dict for what a reader computes from the definitions, emptied at every change."""
        cache: dict[Any, Any] = {}
        self._caches.append(cache)
        return cache

    def did_you_mean(self, name: str) -> str:
        """`` (did you mean 'x'?)`` for the nearest global name, or ``""``."""
        near = difflib.get_close_matches(name, list(self._nodes), n=1)
        return f" (did you mean '{near[0]}'?)" if near else ""

    def chain(self, name: str, user: Node | None = None) -> inh.Chain:
        """The prototype chain of the global `name`: its definition, its prototype's, …,
        the primitive. An unknown prototype or a cycle is an error at the definition
        that names it (`user` when `name` itself is unknown)."""
        chain = self._chains.get(name)
        if chain is not None:
            return chain
        seen: dict[str, None] = {}  # the names walked, in order (a set that keeps it)
        nodes: list[Node] = []
        current = name
        while True:
            node = self._nodes.get(current)
            if node is None:
                where_node = self._nodes[next(reversed(seen))] if seen else user
                raise WorkbenchError(
                    f"unknown prototype '{current}'{self.did_you_mean(current)}",
                    where_node.where if where_node is not None else None)
            if current in seen:
                walked = list(seen)
                cycle = " → ".join(walked[walked.index(current):] + [current])
                raise WorkbenchError(f"cycle of prototypes: {cycle}", node.where)
            seen[current] = None
            nodes.append(node)
            if node.tag == PRIMITIVE:
                break
            if len(nodes) > MAX_CHAIN:  # reading walks the chain at every level: bound it
                raise WorkbenchError(
                    f"the prototype chain of '{name}' is longer than {MAX_CHAIN} "
                    f"({' → '.join(list(seen)[:3])} → …)", nodes[0].where)
            current = node.proto or ""
        chain = tuple(nodes)
        self._chains[name] = chain
        return chain

    # -------------------------------------------------------------- observers
    def subscribe(self, observer: Observer) -> Callable[[], None]:
        """Call `observer` with a `Changed` after each change; returns the unsubscribe."""
        self._observers.append(observer)

        def unsubscribe() -> None:
            if observer in self._observers:
                self._observers.remove(observer)

        return unsubscribe

    def notify(self, changed: Changed) -> None:
        """Tell every observer (in the order they subscribed) about a change that is done."""
        for observer in list(self._observers):
            try:
                observer(changed)
            except Exception as err:  # the change stands; see the module docstring
                warnings.warn(f"an observer of the library ({observer!r}) raised "
                              f"{type(err).__name__}: {err}; the {changed.action} of "
                              f"{', '.join(changed.ids)} stands", RuntimeWarning, stacklevel=2)

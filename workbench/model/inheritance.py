"""The live prototype chain (DESIGN §3.1, §3.2, §3.5, §3.6).

A *chain* is the tuple of definitions that together make one parameter, most
derived first: ``(own edit, prototype's, prototype's prototype's, …, primitive)``.
Reading walks it like JavaScript's prototype lookup. Chains are computed when
read, so an edit of a prototype is seen by its clones at once:

- a ``clone``/``type`` definition continues with the chain of its global
  prototype;
- a ``member`` edit continues with the chain of *the same slot in the rest of
  the enclosing chain* — the parent prototype's child, found when read, never a
  pointer fixed at edit time;
- a ``reference`` is a chain of one (it stands for another parameter; see
  `references.py`).

Lists (§3.5): items are inherited from the prototype's list; an own ``member``
edits the inherited item with its id (or, as a workbench extension, the one
at ``index``); a ``clone`` with an inherited id replaces that item; anything
else is appended. Nested (§3.6): the first definition along the chain that
holds a ``clone`` gives the child; definitions before it that hold ``member``
edits are layers of that child (they edit its members).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from ..dsl.node import CLONE, MEMBER, PRIMITIVE, REFERENCE, TYPE, Node
from ..errors import WorkbenchError

Chain = tuple[Node, ...]
GlobalChain = Callable[[str, Node], Chain]


def kind_of(chain: Chain) -> str | None:
    """The primitive kind at the end of a chain (None for a bare reference)."""
    last = chain[-1]
    return last.kind if last.tag == PRIMITIVE else None


def entry_chain(entry: Node, rest: Chain | None, global_chain: GlobalChain) -> Chain:
    """The chain of an entry found in a layer; `rest` is the inherited slot's chain."""
    if entry.tag in (CLONE, TYPE):
        return (entry,) + global_chain(entry.proto or "", entry)
    if entry.tag == REFERENCE:
        return (entry,)
    # member: an edit of the inherited slot
    if not rest:
        raise WorkbenchError(
            f"{entry.describe()} edits nothing: the prototype has no member "
            f"'{entry.slot()}'", entry.where)
    return (entry,) + rest


def dict_child(chain: Chain, key: str, global_chain: GlobalChain) -> Chain | None:
    """The chain of dictionary child `key`, or None when no layer defines it."""
    # `member` edits of the slot, most derived first, down to the definition they edit;
    # a loop, not recursion: a chain may be as long as `store.MAX_CHAIN`
    edits: list[Node] = []
    for layer in chain:
        e = layer.find_entry(key)
        if e is None:
            continue
        if e.tag != MEMBER:
            return (*edits, *entry_chain(e, None, global_chain))
        edits.append(e)
    if edits:  # the deepest edit has nothing to edit: its error
        entry_chain(edits[-1], None, global_chain)
    return None


def dict_keys(chain: Chain) -> list[str]:
    """Child ids of a dictionary chain: inherited ones first, in order, then new ones."""
    keys: list[str] = []
    seen: set[str] = set()
    for layer in reversed(chain):
        for e in layer.entries:
            if e.id is not None and e.id not in seen:
                seen.add(e.id)
                keys.append(e.id)
    return keys


@dataclass(slots=True)
class Item:
    """One list item: its id (None for anonymous) and its chain."""

    id: str | None
    chain: Chain


def list_items(chain: Chain, global_chain: GlobalChain) -> list[Item]:
    """The items of a list chain, inherited items first (§3.5)."""
    items: list[Item] = []
    for layer in reversed(chain):  # the primitive's first, the most derived last
        if not layer.entries:
            continue
        by_id = {it.id: pos for pos, it in enumerate(items) if it.id is not None}
        inherited = len(items)
        for e in layer.entries:
            if e.tag == MEMBER:
                if e.index is not None:
                    pos = e.index
                    if not 0 <= pos < inherited:
                        raise WorkbenchError(
                            f"{e.describe()}: the prototype's list has {inherited} items",
                            e.where)
                elif e.id in by_id:
                    pos = by_id[e.id]
                else:
                    raise WorkbenchError(
                        f"{e.describe()} edits nothing: the prototype's list has no item "
                        f"'{e.id}'", e.where)
                items[pos] = Item(items[pos].id, entry_chain(e, items[pos].chain,
                                                             global_chain))
            elif e.id is not None and e.id in by_id and e.tag in (CLONE, TYPE):
                pos = by_id[e.id]
                items[pos] = Item(e.id, entry_chain(e, None, global_chain))
            else:
                if e.id is not None:
                    by_id[e.id] = len(items)
                items.append(Item(e.id, entry_chain(e, None, global_chain)))
    return items


def nested_content(chain: Chain, global_chain: GlobalChain) -> Chain | None:
    """The chain of a nested parameter's child (None when it holds none yet)."""
    edits: list[Node] = []
    for layer in chain:
        for e in layer.entries:
            if e.tag in (CLONE, TYPE, REFERENCE):
                return tuple(edits) + entry_chain(e, None, global_chain)
        if layer.entries:
            edits.append(layer)
    return None


def decisive(chain: Chain) -> Node | None:
    """The first layer that states a value or a reference (the one that is read)."""
    for layer in chain:
        if layer.ref is not None or layer.has_value:
            return layer
    return None


def meta_chain(chain: Chain, base: Chain) -> Chain:
    """The chain of a parameter's meta: the meta edits along its chain, then the base's."""
    return tuple(layer.meta for layer in chain if layer.meta is not None) + base

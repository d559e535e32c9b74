"""Definitions: what one DSL element (or one Python edit) says about a parameter.

A `Node` holds only what its element states — its own value, its own child
entries in order, its own meta edits — never what it inherits. Inheritance is
computed when read (`inheritance.py`), so changing a prototype is seen at once
by every clone that did not shadow the changed value.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

# Node tags, as the DSL elements that create them.
CLONE, TYPE, MEMBER, REFERENCE, PRIMITIVE = "clone", "type", "member", "reference", "primitive"
NESTED_SLOT = "*"  # the slot of a nested parameter's one child


@dataclass(eq=False, slots=True)
class Node:
    """One definition. `tag` says how it relates to what it shadows:

    - ``clone``/``type``: a new parameter whose prototype is the global `proto`;
    - ``member``: an edit of the slot `id` (or list position `index`) that the
      enclosing parameter inherits; its prototype is that inherited slot;
    - ``reference``: stands for the parameter `ref` names (late bound);
      a ``member`` with `ref` set turns its slot into a reference;
    - ``primitive``: a built-in (`kind` set).
    """

    tag: str
    id: str | None = None
    proto: str | None = None
    ref: str | None = None
    index: int | None = None
    kind: str | None = None  # primitives only
    has_value: bool = False
    text: Any = None  # DSL text (str) or, from Python, a checked native
    from_python: bool = False
    entries: list[Node] = field(default_factory=list)
    meta: Node | None = None
    where: str | None = None
    parent: Node | None = None
    top: str | None = None  # id of the top-level definition this node belongs to
    # Parsed value cache: (kind, native); valid as long as text is unchanged.
    _parsed: tuple[str, Any] | None = None

    def slot(self) -> str | int | None:
        return self.id if self.id is not None else self.index

    def find_entry(self, key: str) -> Node | None:
        for e in self.entries:
            if e.id == key:
                return e
        return None

    def describe(self) -> str:
        name = self.id if self.id is not None else (
            f"[{self.index}]" if self.index is not None else "(anonymous)")
        if self.tag in (CLONE, TYPE):
            return f"<{self.tag} id=\"{name}\" prototype=\"{self.proto}\">" if self.id else \
                f"<{self.tag} prototype=\"{self.proto}\">"
        if self.tag == REFERENCE:
            return f"<reference reference_id=\"{self.ref}\">"
        if self.index is not None:
            return f"<member index=\"{self.index}\">"
        return f"<member id=\"{name}\">"

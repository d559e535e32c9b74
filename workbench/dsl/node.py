"""Definitions: what one DSL element (or one Python edit) says about a parameter.

A `Node` holds only what its element states — its own value, its own child
entries in order, its own meta edits — never what it inherits. Inheritance is
computed when read (`workbench.model.inheritance`), so changing a prototype is
seen at once by every clone that did not shadow the changed value. An edit
made in Python is a `Node` too (a ``member`` shadow), which is why every edit
can be written back as DSL.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

from ..errors import WorkbenchError
from .values import ValueError_, parse_text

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
    # (kind, native) of the value: parsed once from DSL text, or given by a Python edit
    _parsed: tuple[str, Any] | None = None

    def slot(self) -> str | int | None:
        return self.id if self.id is not None else self.index

    def find_entry(self, key: str) -> Node | None:
        for e in self.entries:
            if e.id == key:
                return e
        return None

    # ----------------------------------------------------------------- value
    def native(self, kind: str) -> Any:
        """The value this definition states, as a native of `kind` (parsed once).

        Raises a `WorkbenchError` at the element's line when its text does not
        parse as `kind` (``abc`` for a float).
        """
        cached = self._parsed
        if cached is not None and cached[0] == kind:
            return cached[1]
        if self.from_python:
            value = self.text
        else:
            try:
                value = parse_text(kind, str(self.text))
            except ValueError_ as err:
                raise WorkbenchError(f"{self.describe()}: {err} (expected {kind})",
                                     self.where) from None
        self._parsed = (kind, value)
        return value

    @property
    def python_kind(self) -> str | None:
        """The kind a Python edit gave its value as (None for DSL text)."""
        return self._parsed[0] if self.from_python and self._parsed else None

    def set_native(self, kind: str, value: Any, where: str | None) -> None:
        """State `value` (already checked as a native of `kind`), set from Python at `where`;
        a reference this definition made is replaced by the value."""
        self.has_value, self.text, self.from_python, self.ref = True, value, True, None
        self._parsed, self.where = (kind, value), where

    def save_value(self) -> tuple[Any, ...]:
        """What `restore_value` needs to put the value (or reference) back as it is now."""
        return (self.has_value, self.text, self.from_python, self.ref, self._parsed, self.where)

    def restore_value(self, saved: tuple[Any, ...]) -> None:
        (self.has_value, self.text, self.from_python, self.ref, self._parsed,
         self.where) = saved

    def without_value(self) -> Node:
        """A copy that states neither a value nor a reference (its entries and meta are
        shared): what a parameter would read without this one edit."""
        return replace(self, has_value=False, text=None, from_python=False, ref=None,
                       _parsed=None)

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

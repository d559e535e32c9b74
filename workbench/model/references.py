"""Late binding of references (DESIGN §3.3).

A reference is resolved in the scope of the *instance it is reached through*,
not where it was written. Resolution starts at the parameter that contains the
reference and walks outward through the enclosing parameters of that instance
(sub-skill, list, skill, its parents, the application), skipping the reference
itself, then the library's globals (e.g. ``robot``); from what it finds it
descends the rest of the dotted path. In a list only items with an id are
found by name.

So ``lin_motion``'s monitor says ``coordinates → axes``; reached through
``my_lin_motion`` (which sets ``axes = z``) it reads ``["z"]``; and Listing
6's ``<member id="tool" reference_id="tool"/>`` inside a sub-skill finds the
enclosing ``approach``'s ``tool``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Protocol, Self, TypeVar

from ..errors import WorkbenchError

if TYPE_CHECKING:
    from ..dsl.node import Node


class Scope(Protocol):
    """What late binding reads of the parameters it walks (`Parameter` is one)."""

    @property
    def path(self) -> str: ...
    @property
    def enclosing(self) -> Self | None: ...
    @property
    def slot(self) -> str | int: ...
    @property
    def library(self) -> Any: ...  # its ``get(name)`` gives a global's scope, or None
    def lookup(self, name: str) -> Self | None: ...
    def resolved(self) -> Self: ...
    def get(self, key: str | int) -> Self | None: ...


S = TypeVar("S", bound=Scope)


def resolve(view: S, node: Node) -> S:
    """The parameter that the reference `node`, reached as `view`, stands for (one hop:
    what it finds may be a reference itself)."""
    ref = node.ref or ""
    first, *rest = ref.split(".")
    searched: list[str] = []
    found: S | None = None
    scope = view.enclosing
    skip: str | int | None = view.slot
    while scope is not None:
        searched.append(scope.path)
        if first != skip:  # only the reference itself is skipped
            found = scope.lookup(first)
            if found is not None:
                break
        scope = scope.enclosing
        skip = None
    if found is None:
        searched.append("globals")
        found = view.library.get(first)
    if found is None:
        raise WorkbenchError(
            f"reference '{ref}' not found; searched: {', '.join(searched)}", node.where)
    for part in rest:
        nxt = found.resolved().get(part)
        if nxt is None:
            raise WorkbenchError(
                f"reference '{ref}': '{found.path}' has no member '{part}'", node.where)
        found = nxt
    return found

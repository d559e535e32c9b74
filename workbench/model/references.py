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

from typing import TYPE_CHECKING

from ..errors import WorkbenchError

if TYPE_CHECKING:
    from ..dsl.node import Node
    from .parameter import Parameter


def resolve(view: Parameter, node: Node) -> Parameter:
    """The parameter that the reference `node`, reached as `view`, stands for."""
    ref = node.ref or ""
    first, *rest = ref.split(".")
    searched: list[str] = []
    found: Parameter | None = None
    scope = view._parent
    skip = view._key
    while scope is not None:
        searched.append(scope.path)
        found = scope._scope_lookup(first, skip)
        if found is not None:
            break
        scope = scope._parent
        skip = None  # only the reference itself is skipped
    if found is None:
        searched.append("globals")
        found = view._lib._global_view(first)
    if found is None:
        raise WorkbenchError(
            f"reference '{ref}' not found; searched: {', '.join(searched)}", node.where)
    for part in rest:
        nxt = found._resolved()._child_or_none(part)
        if nxt is None:
            raise WorkbenchError(
                f"reference '{ref}': '{found.path}' has no member '{part}'", node.where)
        found = nxt
    return found

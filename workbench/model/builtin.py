"""The built-in primitives and the base shape of `meta` (DESIGN §3.10).

Only these are built in; every other prototype (`monitor`, `skill`, `task`,
`frame`, …) is defined in XML under `skills/core/`.
"""

from __future__ import annotations

from ..dsl.node import CLONE, MEMBER, PRIMITIVE, Node
from ..dsl.values import ALL_KINDS

BUILTIN_WHERE = "<built-in>"
VISIBILITIES = ("required", "basic", "expert", "hidden")


def primitives() -> dict[str, Node]:
    """One primitive node per kind, keyed by its global name."""
    return {k: Node(tag=PRIMITIVE, id=k, kind=k, where=BUILTIN_WHERE, top=k) for k in ALL_KINDS}


def _clone(id_: str, proto: str, text: str | None = None,
           entries: list[Node] | None = None) -> Node:
    node = Node(tag=CLONE, id=id_, proto=proto, where=BUILTIN_WHERE, top="meta")
    if text is not None:
        node.has_value, node.text = True, text
    for e in entries or []:
        e.parent = node
        node.entries.append(e)
    return node


def meta_base() -> Node:
    """The meta dictionary every parameter has, before any `<meta>` edit.

    - ``description``: what the parameter is for (shown by widgets, `explain`);
    - ``implementation``: list of ``python``/``orocos`` descriptions (Listing 1);
    - ``type``: for a nested parameter, the prototype its child must derive from;
    - ``restrictions``: ``enum`` (allowed values), ``min``/``max`` (numbers and
      each csv element), ``required`` (must be defined before a run);
    - ``visibility``: ``required``, ``basic`` (default), ``expert`` or ``hidden``.
    """
    restrictions = _clone("restrictions", "dictionary", entries=[
        _clone("enum", "string_csv"),
        _clone("min", "float"),
        _clone("max", "float"),
        _clone("required", "bool", "false"),
    ])
    return _clone("meta", "dictionary", entries=[
        _clone("description", "string"),
        _clone("implementation", "list"),
        _clone("type", "string"),
        restrictions,
        _restricted(_clone("visibility", "string", "basic"), VISIBILITIES),
    ])


def _restricted(node: Node, allowed: tuple[str, ...]) -> Node:
    """`node` with a meta edit restricting its values to `allowed`."""
    enum = Node(tag=MEMBER, id="enum", has_value=True, text=", ".join(allowed),
                where=BUILTIN_WHERE, top="meta")
    restrictions = Node(tag=MEMBER, id="restrictions", entries=[enum], where=BUILTIN_WHERE,
                        top="meta")
    node.meta = Node(tag=MEMBER, id="meta", entries=[restrictions], where=BUILTIN_WHERE,
                     top="meta", parent=node)
    return node

"""Provenance (DESIGN §3.8): where a value comes from, and what a clone changes.

Reading only: `diff` asks what a parameter would read without one of its own
edits by reading it from other layers (`View.what_if`), never by changing a
definition.
"""

from __future__ import annotations

from typing import Any

from ..caller import caller_place
from ..dsl.node import MEMBER, Node
from ..dsl.values import is_basic
from ..errors import WorkbenchError
from . import inheritance as inh
from .parameter import Parameter
from .provenance import Change, Explanation, Step
from .references import resolve


def explain(view: Parameter) -> Explanation:
    """The definitions read for `view`'s value: each reference hop, then the
    definition that set the value (or declared it, when undefined)."""
    steps: list[Step] = []
    current = view
    for _ in range(64):  # reference cycles are refused when resolved
        node = inh.decisive(current.layers())
        if node is None or node.ref is None:
            break
        steps.append(Step(current.path, f"reference '{node.ref}'", node.where, node.top))
        current = resolve(current, node)  # one hop: every reference on the way is shown
    chain = current.layers()
    node = inh.decisive(chain)
    if node is not None and node.has_value:
        steps.append(Step(current.path, "set", node.where, node.top))
    elif _is_basic(chain):
        declared = _declared(chain)
        steps.append(Step(current.path, "undefined; declared", declared.where, declared.top))
    else:
        steps.append(Step(current.path, "defined", chain[0].where, chain[0].top))
    return Explanation(view.path, view.value, steps)


def _is_basic(chain: inh.Chain) -> bool:
    kind = inh.kind_of(chain)
    return kind is not None and is_basic(kind)


def _declared(chain: inh.Chain) -> Node:
    for layer in chain:
        if layer.tag != MEMBER:
            return layer
    return chain[0]


def diff(view: Parameter) -> list[Change]:
    """The own edits of a top-level parameter, against the values its prototype gives."""
    if view.enclosing is not None:
        raise WorkbenchError(f"diff() is for top-level parameters; '{view.path}' is not",
                             caller_place())
    lib = view.library
    node = lib.definitions.get(str(view.slot))
    assert node is not None
    proto = lib.get(node.proto) if node.proto else None
    out: list[Change] = []
    _walk(view, proto, node, out)
    return out


def _walk(view: Parameter, proto: Parameter | None, node: Node, out: list[Change]) -> None:
    for entry in node.entries:
        key: Any = entry.id if entry.id is not None else entry.index
        if key is None:
            # an anonymous item appended to a list, or a nested's new child
            kid = None
        else:
            kid = view.resolved().get(key)
        before_view = proto.resolved().get(key) if (proto is not None and
                                                    key is not None) else None
        if kid is None:
            out.append(Change(f"{view.path}[+]", None, f"<{entry.tag} {entry.proto or ''}>",
                              entry.where))
            continue
        if entry.tag != MEMBER:
            out.append(Change(kid.path, _safe(before_view), _safe(kid), entry.where))
            continue
        if entry.has_value or entry.ref is not None:
            out.append(Change(kid.path, _without(entry, kid), _safe(kid), entry.where))
        if entry.entries:
            _walk(kid, before_view, entry, out)


def _without(entry: Node, view: Parameter) -> Any:
    """The value `view` would read without this one edit (late bound, through the
    clone: ``my_lin_motion``'s monitor coordinates read ``['z']`` before an edit)."""
    try:
        bare = entry.without_value()
        layers = tuple(bare if layer is entry else layer for layer in view.layers())
        return _safe(view.what_if(layers))
    except WorkbenchError as err:
        return f"<{err.message}>"


def _safe(view: Parameter | None) -> Any:
    if view is None:
        return None
    try:
        return view.value
    except WorkbenchError as err:
        return f"<{err.message}>"

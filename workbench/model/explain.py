"""Provenance (DESIGN §3.8): where a value comes from, and what a clone changes."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from ..caller import caller_place
from ..dsl.node import MEMBER, Node
from ..errors import WorkbenchError
from . import inheritance as inh

if TYPE_CHECKING:
    from .parameter import Parameter


@dataclass
class Step:
    """One definition read on the way to a value."""

    path: str
    what: str          # "reference 'axes'", "value", "defined", …
    where: str | None  # file:line
    prototype: str | None  # the top-level definition that holds it

    def __str__(self) -> str:
        by = f" in {self.prototype}" if self.prototype else ""
        at = f" at {self.where}" if self.where else ""
        return f"{self.path}: {self.what}{at}{by}"


@dataclass
class Explanation:
    """The answer of `Parameter.explain()`: the value, and the steps that gave it."""

    path: str
    value: Any
    steps: list[Step]

    @property
    def source(self) -> Step | None:
        """The step that set the value (None when undefined)."""
        for step in reversed(self.steps):
            if step.what.startswith("set"):
                return step
        return None

    def __str__(self) -> str:
        lines = [f"{self.path} = {self.value!r}"]
        lines += [f"  {'→ ' if i else ''}{s}" for i, s in enumerate(self.steps)]
        return "\n".join(lines)

    __repr__ = __str__

    def _repr_pretty_(self, p: Any, cycle: bool) -> None:
        p.text(str(self))


def explain(view: Parameter) -> Explanation:
    """The definitions read for `view`'s value: each reference hop, then the
    definition that set the value (or declared it, when undefined)."""
    from .references import resolve

    steps: list[Step] = []
    current = view
    for _ in range(64):  # reference cycles are refused when resolved
        chain = current._layers()
        node = inh.decisive(chain)
        if node is None or node.ref is None:
            break
        steps.append(Step(current.path, f"reference '{node.ref}'", node.where, node.top))
        current = resolve(current, node)  # one hop: every reference on the way is shown
    chain = current._layers()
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
    from ..dsl.values import is_basic
    kind = inh.kind_of(chain)
    return kind is not None and is_basic(kind)


def _declared(chain: inh.Chain) -> Node:
    for layer in chain:
        if layer.tag != MEMBER:
            return layer
    return chain[0]


@dataclass
class Change:
    """One edit a clone makes against its prototype."""

    path: str
    before: Any
    after: Any
    where: str | None

    def __str__(self) -> str:
        return f"{self.path}: {self.before!r} → {self.after!r}  ({self.where})"


def diff(view: Parameter) -> list[Change]:
    """The own edits of a top-level parameter, against the values its prototype gives."""
    lib = view._lib
    if view._parent is not None:
        raise WorkbenchError(f"diff() is for top-level parameters; '{view.path}' is not",
                             caller_place())
    node = lib._globals[str(view._key)]
    proto = lib._global_view(node.proto) if node.proto else None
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
            kid = view._resolved()._child_or_none(key)
        before_view = proto._resolved()._child_or_none(key) if (proto is not None and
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
    lib = view._lib
    saved = (entry.has_value, entry.text, entry.ref, entry._parsed, entry.from_python)
    entry.has_value, entry.ref, entry._parsed = False, None, None
    lib._bump()
    try:
        return _safe(lib[view.path])
    except WorkbenchError as err:
        return f"<{err.message}>"
    finally:
        entry.has_value, entry.text, entry.ref, entry._parsed, entry.from_python = saved
        lib._bump()


def _safe(view: Parameter | None) -> Any:
    if view is None:
        return None
    try:
        return view.value
    except WorkbenchError as err:
        return f"<{err.message}>"

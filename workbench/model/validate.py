"""Checks of loaded definitions.

`validate` runs on every load (before anything is merged for good): every
prototype exists and no prototype chain is a cycle; every `member` edits
something its prototype has; every value parses as its kind and obeys its
restrictions; ids are unique within a parameter; a nested holds a parameter of
its declared type. References are lazy at load (DESIGN §3, last paragraph);
`check_references` is the strict check of `workbench check`, which resolves
every reference reachable from every top-level parameter.
"""

from __future__ import annotations

from collections.abc import Callable

from ..dsl.node import CLONE, MEMBER, NESTED_SLOT, REFERENCE, TYPE, Node
from ..dsl.values import is_basic
from ..errors import Problems, WorkbenchError
from . import inheritance as inh
from .parameter import Parameter
from .restrictions import violation
from .view import Owner
from .walk import walk


def validate(lib: Owner, ids: list[str]) -> list[WorkbenchError]:
    """Problems of the top-level definitions `ids`, just merged into `lib`."""
    report = Problems()
    defs = lib.definitions
    for name in ids:
        node = defs.get(name)
        assert node is not None
        try:
            defs.chain(name, node)
        except WorkbenchError as err:
            report(err)
            continue
        view = lib.get(name)
        assert isinstance(view, Parameter)
        _walk(lib, view, node, report)
    return report.items


def _walk(lib: Owner, view: Parameter, node: Node, report) -> None:  # noqa: ANN001
    try:
        chain = view.layers()
        kind = inh.kind_of(chain)
    except WorkbenchError as err:
        report(err)
        return
    _check_value(view, node, kind, report)
    if node.meta is not None:
        _walk_meta(lib, view, node.meta, report)
    if not node.entries or node.ref is not None:
        return
    if kind is None:
        return
    if is_basic(kind):
        report(WorkbenchError(
            f"{node.describe()}: a {kind} parameter has no members "
            f"({node.entries[0].describe()} at line {_line(node.entries[0])})",
            node.entries[0].where))
        return
    ids: dict[str, Node] = {}
    for e in node.entries:
        if e.id is not None and e.tag != MEMBER:
            if e.id in ids:
                report(WorkbenchError(
                    f"duplicate id '{e.id}' in {view.path} (first at {ids[e.id].where})",
                    e.where))
                continue
            ids[e.id] = e
    if kind == "nested":
        _check_nested(lib, view, node, report)
        try:
            content = view.get(NESTED_SLOT)
        except WorkbenchError as err:
            report(err)
            return
        if content is None:
            return
        for e in node.entries:
            if e.tag == MEMBER:
                _walk_entry(lib, content, e, e.id, report)
            else:
                _walk(lib, content, e, report)
        return
    for e in node.entries:
        if kind == "dictionary":
            if e.id is None:
                report(WorkbenchError(
                    f"{e.describe()} in dictionary {view.path} needs an id", e.where))
                continue
            _walk_entry(lib, view, e, e.id, report)
        else:  # list
            key: str | int | None = e.id if e.id is not None else e.index
            if key is None:
                key = _position(view, e)
                if key is None:
                    continue
            _walk_entry(lib, view, e, key, report)


def _walk_entry(lib: Owner, parent: Parameter, e: Node, key: str | int | None,
                report) -> None:  # noqa: ANN001
    if key is None:
        return
    try:
        kid = parent.get(key)
    except WorkbenchError as err:
        report(err)
        return
    if kid is None:
        report(WorkbenchError(f"{e.describe()} edits nothing in {parent.path}", e.where))
        return
    if e.tag == REFERENCE:
        return
    _walk(lib, kid, e, report)


def _position(view: Parameter, e: Node) -> int | None:
    try:
        for i, it in enumerate(view.list_items()):
            if it.chain and it.chain[0] is e:
                return i
    except WorkbenchError:
        return None
    return None


def _check_value(view: Parameter, node: Node, kind: str | None, report) -> None:  # noqa: ANN001
    if node.has_value and node.ref is not None:
        report(WorkbenchError(f"{node.describe()} has both a value and a reference_id",
                              node.where))
        return
    if not node.has_value:
        return
    if kind is None:
        return
    if not is_basic(kind):
        report(WorkbenchError(
            f"{node.describe()}: a {kind} parameter cannot hold the value "
            f"'{str(node.text).strip()[:40]}'", node.where))
        return
    try:
        value = node.native(kind)
        problem = restriction_problem(view, value)
    except WorkbenchError as err:
        report(err)
        return
    if problem:
        report(WorkbenchError(f"{node.describe()}: {problem}", node.where))


def restriction_problem(view: Parameter, value: object) -> str | None:
    """What is wrong with `value` under the view's meta restrictions, or None.

    Most parameters restrict nothing: only chains whose meta edits
    ``restrictions`` are looked up (the check runs for every value loaded).
    """
    if not any(layer.meta is not None and layer.meta.find_entry("restrictions") is not None
               for layer in view.resolved().layers()):
        return None
    r = view.meta["restrictions"]
    try:
        return violation(value, r["enum"].value, r["min"].value, r["max"].value)
    except WorkbenchError as err:  # a file's restrictions that are not the core's shape
        raise WorkbenchError(err.message, r.where or view.where) from None


def _check_nested(lib: Owner, view: Parameter, node: Node, report) -> None:  # noqa: ANN001
    clones = [e for e in node.entries if e.tag in (CLONE, TYPE, REFERENCE)]
    if len(clones) > 1:
        report(WorkbenchError(
            f"nested {view.path} holds exactly one parameter, got {len(clones)}",
            clones[1].where))
        return
    if not clones or clones[0].tag == REFERENCE:
        return
    try:
        declared = view.meta["type"].value
    except WorkbenchError as err:
        report(err)
        return
    if not declared:
        return
    e = clones[0]
    try:
        chain = lib.definitions.chain(e.proto or "", e)
    except WorkbenchError as err:
        report(err)
        return
    want = lib.definitions.get(declared)
    if want is None or not any(layer is want for layer in chain):
        report(WorkbenchError(
            f"{e.describe()} in nested {view.path} must derive from '{declared}', "
            f"but its prototypes are {' → '.join(str(n.id) for n in chain)}", e.where))


def _walk_meta(lib: Owner, view: Parameter, meta: Node, report) -> None:  # noqa: ANN001
    try:
        mview = view.meta
    except WorkbenchError as err:
        report(err)
        return
    for e in meta.entries:
        if e.id is None:
            report(WorkbenchError(f"{e.describe()} in meta needs an id", e.where))
            continue
        _walk_entry(lib, mview, e, e.id, report)


def _line(node: Node) -> str:
    return (node.where or "?").rsplit(":", 1)[-1]


# How deep `_node_refs` follows definitions within definitions (members, and the members
# of the prototypes they clone) before it answers "may hold one": Python's stack is
# about 1,000 calls, a file's nesting through prototypes has no bound of its own.
_REFS_DEPTH = 200


def _holds_references(lib: Owner, chain: inh.Chain, memo: dict[int, bool],
                      depth: int = 0) -> bool:
    """Whether any definition of a chain, or of what it inherits, holds a reference.

    Values were parsed when loaded; a subtree without references has nothing
    left to resolve, so the strict check need not walk it. Past `_REFS_DEPTH` the
    answer is yes (the walk then goes in, and reading that deep is refused there).
    """
    for layer in chain:  # the memo is read inline (asked for every view entered)
        found = memo.get(id(layer))
        if found is None:
            found = _node_refs(lib, layer, memo, depth)
        if found:
            return True
    return False


def _node_refs(lib: Owner, node: Node, memo: dict[int, bool], depth: int = 0) -> bool:
    key = id(node)
    found = memo.get(key)
    if found is not None:
        return found
    if depth > _REFS_DEPTH:
        return True  # not remembered: nearer the top the same node may be answered
    memo[key] = False  # prototype cycles were refused at load
    found = node.ref is not None
    for e in node.entries:
        if found:
            break
        found = memo.get(id(e))
        if found is None:
            found = _node_refs(lib, e, memo, depth + 1)
        if not found and e.proto is not None and e.proto in lib.definitions:
            found = _holds_references(lib, lib.definitions.chain(e.proto, e), memo,
                                      depth + 1)
    memo[key] = found
    return found


def check_references(lib: Owner, ids: list[str]) -> list[WorkbenchError]:
    """Resolve every reference reachable from the given top-level parameters."""
    found = Problems()
    below = _unresolved_below(lib, found)
    for name in ids:
        view = lib.get(name)
        if not isinstance(view, Parameter):
            continue
        for v in walk(view, below, found):
            try:
                v.resolved()  # a reference, every hop (the walk does not enter it); else itself
            except WorkbenchError as err:
                found.add(err)
    return found.items


def _unresolved_below(lib: Owner, found: Problems) -> Callable[[Parameter], list[Parameter]]:
    """The strict check's `children`: only what may hold a reference is entered (values
    were parsed when loaded); a nested's declared type is checked here, so an error
    stops the descent."""
    memo: dict[int, bool] = {}
    gc = lib.definitions.chain

    def below(v: Parameter) -> list[Parameter]:
        chain = v.layers()
        if not _holds_references(lib, chain, memo):
            return []
        kind = inh.kind_of(chain)
        if kind == "dictionary":
            kids: list[Parameter] = []
            broken: WorkbenchError | None = None
            for k in inh.dict_keys(chain):
                try:
                    sub = inh.dict_child(chain, k, gc)
                except WorkbenchError as err:
                    # as the check always went (it read the keys last first): the last
                    # key whose chain cannot be read is reported, the keys before it skipped
                    broken, kids = err, []
                    continue
                if sub is None:
                    continue
                node = inh.decisive(sub)
                if node is None or node.ref is None:
                    sub_kind = inh.kind_of(sub)
                    if sub_kind is not None and is_basic(sub_kind):
                        continue  # a plain value: parsed when it was loaded or set
                kids.append(v.child_from(k, sub))
            if broken is not None:
                found.add(broken)
            return kids
        if kind == "nested":
            content = v.content
            declared = v.meta["type"].value
            if content is not None and declared and not content.is_a(declared):
                raise WorkbenchError(
                    f"nested {v.path} must hold a {declared}, but it holds "
                    f"{content.resolved().path} (a {content.prototype})",
                    content.where if content.is_reference else v.where)
            return list(v)
        if kind == "list":
            return [v.child_from(it.id if it.id is not None else i, it.chain)
                    for i, it in enumerate(v.list_items())]
        if kind is not None:
            v.value  # noqa: B018 - parse errors surface here
        return []

    return below


def missing_required(view: Parameter) -> list[WorkbenchError]:
    """Basic parameters below `view` that must be defined before a run but are not
    (``meta.restrictions.required`` true, or ``meta.visibility`` ``required``).

    References are not followed: what they stand for is checked where it is
    defined. Each problem is placed at the definition in `view`'s own file
    that holds the parameter (the user's clone), naming where it was declared.
    """
    problems: list[WorkbenchError] = []
    for v in walk(view):
        if v.is_reference:
            continue
        kind = inh.kind_of(v.layers())
        if kind is None or kind in ("dictionary", "list", "nested"):
            continue  # only basic values are required
        meta = v.meta
        if not (meta["restrictions"]["required"].value
                or meta["visibility"].value == "required"):
            continue
        if v.value is None:
            problems.append(WorkbenchError(
                f"'{v.path}' is required but undefined (declared at {v.where})",
                _owner_where(v)))
    return problems


def _owner_where(view: Parameter) -> str | None:
    """file:line of the nearest enclosing definition made by the path's top-level parameter."""
    root = view
    while root.enclosing is not None:
        root = root.enclosing
    top = str(root.slot)
    v: Parameter | None = view
    while v is not None:
        first = v.layers()[0]
        if first.top == top and first.where:
            return first.where
        v = v.enclosing
    return root.where

"""Walking the parameter tree: one order, one rule for references, one way to prune.

`walk` is the traversal under ``workbench check`` (`validate.check_references`,
`validate.missing_required`, `checks.static_problems`) and under tools that
show a skill's parameters, such as a widget panel. It walks *views* (what a
parameter reads, inherited children included), not definitions: the load-time
`validate` and `explain.diff` walk what a file states, against the views.

>>> import workbench as wb
>>> lib = wb.load("tests/data/listings.xml")
>>> for p in walk(lib["my_lin_motion"].monitors):
...     print(p.path, "->", f"reference '{p.reference_id}'" if p.is_reference else p.kind)
my_lin_motion.monitors -> list
my_lin_motion.monitors.monitor -> dictionary
my_lin_motion.monitors.monitor.event -> string
my_lin_motion.monitors.monitor.coordinates -> reference 'axes'
my_lin_motion.monitors.monitor.errors -> float_csv
my_lin_motion.monitors.monitor.samples -> int

A `children` function prunes or orders the descent, and is the place for a
check that should stop it: ``walk(view, lambda p: [] if p.is_a("monitor") else
children_of(p))`` shows a monitor but not its members.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator

from ..errors import Problems, WorkbenchError
from . import inheritance as inh
from .parameter import Parameter

Children = Callable[[Parameter], Iterable[Parameter]]

_CONTAINERS = ("dictionary", "list", "nested")


def children_of(view: Parameter) -> list[Parameter]:
    """The parameters right below a (non-reference) view, in order: a dictionary's
    children (inherited ones first), a list's items by position, the members of
    what a nested holds; none below a basic value."""
    if inh.kind_of(view.layers()) in _CONTAINERS:
        return list(view)
    return []


def walk(view: Parameter, children: Children | None = None,
         problems: Problems | None = None) -> Iterator[Parameter]:
    """Pre-order, depth-first: `view`, then each child's subtree in order.

    A reference is yielded but not entered: what it stands for is walked where
    it is defined. `children` gives the parameters below a non-reference view
    (default `children_of`); it is called after the view was yielded, and a
    `WorkbenchError` raised there (or while asking whether the view is a
    reference) goes to `problems` and skips that view's subtree, or propagates
    when `problems` is None.
    """
    below = children_of if children is None else children
    decisive = inh.decisive
    stack: list[Parameter] = [view]
    pop, push = stack.pop, stack.extend
    while stack:
        v = pop()
        yield v
        try:
            node = decisive(v.layers())  # `v.is_reference`, inlined: the strict check's hot loop
            if node is not None and node.ref is not None:
                continue
            kids = below(v)
        except WorkbenchError as err:
            if problems is None:
                raise
            problems.add(err)
            continue
        if kids:
            push(reversed(kids if isinstance(kids, list) else list(kids)))  # first kid on top

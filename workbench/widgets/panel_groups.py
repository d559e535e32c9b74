"""The panel's groups: a dictionary, list or nested parameter as a collapsible
group of rows (an ipywidgets Accordion), built when first opened.

What a group holds, in order: a row per basic parameter or reference below it
(`workbench.widgets.rows`), then a sub-group per container that has a row to
show; hidden parameters are left out (`Form.shown_children`). A group that
only holds expert rows is itself an expert one (hidden with them). When the
library changes, a built group compares its members with those it was built
from (`_signature`): the same, its rows show their new values; others (a
nested parameter given another prototype, a list item added), it is built
again and its open sub-groups open again.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any, Protocol

import ipywidgets as w

from ..dsl.values import is_basic
from ..errors import WorkbenchError
from ..model import Parameter
from .rows import Row, meta_of


class Form(Protocol):
    """What a group asks of the form it belongs to (`workbench.widgets.panel_form.Form`)."""

    def shown_children(self, view: Parameter) -> list[tuple[Parameter, str | None]]: ...
    def edit(self, row: Row, entry: Any) -> None: ...
    def frames(self) -> list[str] | None: ...
    def adopt(self, row: Row) -> None: ...
    def forget(self, row: Row) -> None: ...
    def unmark(self, path: str) -> None: ...
    def apply_visibility(self, group: Group) -> None: ...

_CONTAINERS = ("dictionary", "list", "nested")


def label_of(view: Parameter) -> str:
    """``offsets``, ``[0]`` for an anonymous list item."""
    return view.id if view.id is not None else f"[{view.slot}]"


def contains(outer: str, inner: str) -> bool:
    """Whether path `inner` is `outer` or below it."""
    return inner == outer or inner.startswith((outer + ".", outer + "["))


class Group:
    """A container's rows (first) and sub-groups, built when first opened."""

    def __init__(self, view: Parameter, form: Form, root: bool = False) -> None:
        self.view = view
        self.path = view.path
        self.form = form
        self.rows: dict[str, Row] = {}
        self.groups: dict[str, Group] = {}
        self.built = False
        self.signature: tuple[Any, ...] | None = None
        self.content = w.VBox()
        info = meta_of(view)
        self.visibility: str = info["visibility"]
        self.expert_only = self.visibility == "expert"
        if root:
            self.box: w.Box = self.content
            self.build()
        else:
            self.box = w.Accordion([self.content], titles=(self.title(),), selected_index=None)
            self.box.observe(self._opened, "selected_index")

    def title(self) -> str:
        view = self.view
        try:
            content = view.content if view.kind == "nested" else None
            proto = (content.prototype if content is not None else None) or view.prototype
        except WorkbenchError:
            proto = None
        shown = f"{label_of(view)}: {proto}" if proto and proto not in _CONTAINERS else label_of(
            view)
        return shown + (" (expert)" if self.expert_only else "")

    def _opened(self, change: dict[str, Any]) -> None:
        if change["new"] is not None and not self.built:
            self.build()

    # ------------------------------------------------------------- building
    def build(self) -> None:
        kids = self.form.shown_children(self.view)
        self.signature = _signature(kids)
        rows: list[Row] = []
        groups: list[Group] = []
        frames = self.form.frames()  # the same for every row of the group
        for kid, shown_as in kids:
            if shown_as is None:  # a basic value or a reference
                row = Row(kid, label_of(kid), self.form.edit, frames)
                self.form.adopt(row)
                rows.append(row)
            else:
                group = Group(kid, self.form)
                group.expert_only = group.expert_only or shown_as == "expert"
                group.box.set_title(0, group.title())
                groups.append(group)
        self.rows = {r.path: r for r in rows}
        self.groups = {g.path: g for g in groups}
        self.content.children = [r.box for r in rows] + [g.box for g in groups]
        self.built = True
        self.form.apply_visibility(self)

    def close(self) -> None:
        for row in self.rows.values():
            self.form.forget(row)
            for widget in row.widgets():
                widget.close()
        for group in self.groups.values():
            group.close()
            group.box.close()
        self.content.close()

    def refresh(self) -> None:
        """Rows whose value changed show it; a group whose members changed is built again
        (its open sub-groups open again)."""
        if not self.built:
            return
        kids = self.form.shown_children(self.view)
        if _signature(kids) != self.signature:
            opened = {p for p, g in self.all_groups() if g.built and g.box.selected_index == 0}
            for row in self.rows.values():
                self.form.forget(row)
                for widget in row.widgets():
                    widget.close()
            for group in self.groups.values():
                group.close()
                group.box.close()
            self.build()
            self._reopen(opened)
            return
        for row in self.rows.values():
            if row.show():  # a new value: its old mark is gone with it
                self.form.unmark(row.path)
        for group in self.groups.values():
            group.box.set_title(0, group.title())
            group.refresh()

    def _reopen(self, opened: set[str]) -> None:
        for path, group in self.groups.items():
            if path in opened:
                group.box.selected_index = 0  # builds it
                group._reopen(opened)

    def all_groups(self) -> Iterator[tuple[str, Group]]:
        for path, group in self.groups.items():
            yield path, group
            yield from group.all_groups()

    def all_rows(self) -> Iterator[Row]:
        yield from self.rows.values()
        for group in self.groups.values():
            yield from group.all_rows()

    def find(self, path: str) -> Row | None:
        """The row of `path`, building the groups on the way."""
        if not self.built:
            self.build()
        if path in self.rows:
            return self.rows[path]
        for gpath, group in self.groups.items():
            if contains(gpath, path):
                found = group.find(path)
                if found is not None:
                    return found
        return None

    def build_all(self) -> None:
        if not self.built:
            self.build()
        for group in self.groups.values():
            group.build_all()


def _signature(kids: list[tuple[Parameter, str | None]]) -> tuple[Any, ...]:
    out = []
    for kid, shown_as in kids:
        try:
            content = kid.content if kid.kind == "nested" else None
            held = content.prototype if content is not None else None
            out.append((kid.path, kid.kind, kid.reference_id, shown_as, held))
        except WorkbenchError as err:
            out.append((kid.path, err.message))
    return tuple(out)


def children(view: Parameter) -> list[Parameter]:
    try:
        if view.is_reference or not is_container(view):
            return []
        return list(view)
    except WorkbenchError:
        return []


def is_container(view: Parameter) -> bool:
    """A dictionary, list or nested (one whose kind cannot be read shows as a row,
    with its error)."""
    try:
        kind = view.kind
    except WorkbenchError:
        return False
    return kind in _CONTAINERS or (kind is not None and not is_basic(kind))


def census(view: Parameter) -> str | None:
    """``basic`` when a non-expert row shows below `view`, ``expert`` when only expert
    rows do, None when no row would show."""
    found: str | None = None
    for kid in children(view):
        visibility = meta_of(kid)["visibility"]
        if visibility == "hidden":
            continue
        below = "basic" if kid.is_reference or not is_container(kid) else census(kid)
        if below is None:
            continue
        if visibility != "expert" and below == "basic":
            return "basic"
        found = "expert"
    return found

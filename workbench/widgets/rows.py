"""One row of the panel: a basic parameter, the widget that edits it, and where its
value comes from.

The widget follows the parameter's kind and restrictions (its meta):

- ``bool`` → a checkbox;
- a basic value with an ``enum`` restriction → a dropdown of the allowed values;
- a ``frame`` (a string deriving from the ``frame`` prototype), when the panel
  has a session → a combobox offering the session's frames (the scene's and the
  temporary frames the skill's scripts make); a name typed that is none of them
  is refused by the panel;
- any other number, string or csv list → a text box. Numbers are typed, not
  spun: a float box that took only floats could not show why ``"abc"`` or
  ``"0.1, 0.2"`` is wrong, and a box or slider that clamped to ``min``/``max``
  would turn a typo silently into the bound. The model parses the text and
  checks the restrictions (its message is the panel's error); the bounds are
  shown beside the box (``≥ 0``, ``0 … 1``) and in its placeholder.

A reference (``tool`` of a sub-skill standing for its parent's ``tool``) is
shown read-only with what it stands for: an edit through it would change
the parameter it stands for, for everyone (the model refuses it).

The description is the tooltip; the ``?`` toggle shows `Library.explain`
(which definition, at which file:line, gave the value), read when opened.
"""

from __future__ import annotations

import html
from collections.abc import Callable
from typing import Any

import ipywidgets as w

from ..dsl.values import is_basic
from ..errors import WorkbenchError
from ..model import Parameter

Edit = Callable[["Row", Any], None]

ERROR, PROBLEM = "error", "problem"  # a row's marks: an entry refused; what a run would refuse
_BORDER = {ERROR: "2px solid #d62728", PROBLEM: "2px solid #ff7f0e"}
_LABEL_WIDTH = "12em"


class _Unset:
    pass


_UNSET: Any = _Unset()


def meta_of(view: Parameter) -> dict[str, Any]:
    """What a row shows from a parameter's meta: visibility, required, enum, min,
    max, description (defaults where meta cannot be read)."""
    try:
        meta = view.meta
        r = meta["restrictions"]
        visibility = meta["visibility"].value or "basic"
        return {"visibility": visibility,
                "required": bool(r["required"].value) or visibility == "required",
                "enum": r["enum"].value, "min": r["min"].value, "max": r["max"].value,
                "description": meta["description"].value or ""}
    except WorkbenchError:
        return {"visibility": "basic", "required": False, "enum": None, "min": None,
                "max": None, "description": ""}


def text_of(value: Any) -> str:
    """A value as the DSL writes it (``0, 0, 0.1``; ``true``); "" when undefined."""
    if value is None:
        return ""
    if isinstance(value, list):
        return ", ".join(_one(v) for v in value)
    return _one(value)


def _one(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)  # the shortest text that reads back as the same float
    return str(v)


def bounds_of(lo: float | None, hi: float | None) -> str:
    """``≥ 0``, ``≤ 1``, ``0 … 1`` or ""."""
    if lo is not None and hi is not None:
        return f"{lo:g} … {hi:g}"
    if lo is not None:
        return f"≥ {lo:g}"
    if hi is not None:
        return f"≤ {hi:g}"
    return ""


class Row:
    """The row of one basic parameter (or of a reference, read-only).

    `widget` edits it; `box` is the row as shown (hidden with
    ``box.layout.display = "none"`` while it is an expert row and the expert
    toggle is off). `show` puts the model's value into the widget; an entry
    goes to `on_edit(row, entry)`, which edits the parameter or calls `mark`.
    """

    def __init__(self, view: Parameter, label: str, on_edit: Edit,
                 frames: list[str] | None = None) -> None:
        self.view = view
        self.path = view.path
        self.on_edit = on_edit
        info = meta_of(view)
        self.visibility: str = info["visibility"]
        self.required: bool = info["required"]
        self.description: str = info["description"]
        self.reference: str | None = view.reference_id if view.is_reference else None
        try:
            kind = view.kind
            is_frame = kind == "string" and view.is_a("frame")
        except WorkbenchError:  # e.g. a reference that finds nothing: shown, read-only
            kind, is_frame = None, False
        self.kind = kind
        self.frame = self.reference is None and is_frame and frames is not None
        self.enum: list[str] | None = info["enum"] if kind is not None and not kind.endswith(
            "_csv") else None
        bounds = bounds_of(info["min"], info["max"])
        self.mark_kind: str | None = None
        self.message = ""
        self._quiet = False
        self._shown: Any = _UNSET
        self.widget = self._make_widget(kind, bounds, frames)
        self.widget.tooltip = self.description or None
        self.widget.layout = w.Layout(width="22em")
        name = w.Label(label + (" *" if self.required else ""),
                       tooltip=self.description + (" (required)" if self.required else ""),
                       layout=w.Layout(width=_LABEL_WIDTH))
        if self.required:
            name.style.font_weight = "bold"
        side = f"→ {self.reference}" if self.reference is not None else bounds
        self.explain_button = w.ToggleButton(description="?", tooltip="where the value comes "
                                             "from (explain)", layout=w.Layout(width="2.5em"))
        self.explain_button.observe(self._toggle_explain, "value")
        self.explanation = w.HTML()
        line = w.HBox([name, self.widget, w.Label(side), self.explain_button])
        self.box = w.VBox([line])
        self.box.add_class("wb-row")
        self.show()
        self.widget.observe(self._changed, "value")

    # ---------------------------------------------------------------- widgets
    def _make_widget(self, kind: str | None, bounds: str, frames: list[str] | None) -> w.Widget:
        if self.reference is not None or kind is None or not is_basic(kind):
            return w.Text(disabled=True, placeholder=f"reference to {self.reference}"
                          if self.reference is not None else "")
        if kind == "bool":
            return w.Checkbox(indent=False)
        if self.enum:
            return w.Dropdown(options=list(self.enum), value=None)
        hint = f"{kind} {bounds}".strip() if bounds else kind
        if self.frame:
            return w.Combobox(options=list(frames or []), ensure_option=False,
                              continuous_update=False, placeholder="frame")
        return w.Text(continuous_update=False, placeholder=hint)

    def read(self) -> Any:
        """The model's value now (an error's text when it cannot be read)."""
        try:
            if self.kind is None or not is_basic(self.kind):
                return self.view.value if self.kind is None else None  # None: its error
            return self.view.value
        except WorkbenchError as err:
            return f"<{err.message}>"

    def show(self, force: bool = False) -> bool:
        """Put the model's value into the widget if it changed since last shown (or
        `force`); that also clears the row's mark. True when it was put."""
        value = self.read()
        if not force and value == self._shown:
            return False
        self._shown = value
        self._put(value)
        self.mark(None)
        if self.explain_button.value:
            self._fill_explanation()
        return True

    def _put(self, value: Any) -> None:
        widget = self.widget
        self._quiet = True
        try:
            if isinstance(widget, w.Checkbox):
                widget.value = bool(value)
            elif isinstance(widget, w.Dropdown):
                widget.value = value if value in widget.options else None
            elif isinstance(value, str) and value.startswith("<"):  # could not be read
                widget.value = value
            else:
                widget.value = text_of(value)
        finally:
            self._quiet = False

    def _changed(self, change: dict[str, Any]) -> None:
        if self._quiet:
            return
        self.on_edit(self, change["new"])

    def revert(self, typed: bool = False) -> None:
        """Show the model's value again: a choice refused springs back; typed text
        stays in its box, marked, to be corrected, unless `typed`."""
        if typed or isinstance(self.widget, w.Checkbox | w.Dropdown):
            self._put(self._shown)

    def accepted(self) -> None:
        """The entry was taken: the next `show` renders it in the model's form."""
        self._shown = _UNSET

    # ------------------------------------------------------------------ marks
    def mark(self, kind: str | None, message: str = "") -> None:
        """Mark the row (``error``: an entry refused; ``problem``: a run would
        refuse this value) or clear its mark."""
        for k in (ERROR, PROBLEM):
            self.box.remove_class(f"wb-{k}")
        self.mark_kind, self.message = kind, message
        if kind is not None:
            self.box.add_class(f"wb-{kind}")
        self.widget.layout.border = _BORDER.get(kind or "", "")

    def set_disabled(self, disabled: bool) -> None:
        self.widget.disabled = disabled or self.reference is not None or (
            self.kind is not None and not is_basic(self.kind))

    def set_frames(self, frames: list[str]) -> None:
        if isinstance(self.widget, w.Combobox):
            self.widget.options = list(frames)

    # ------------------------------------------------------------- provenance
    def _toggle_explain(self, change: dict[str, Any]) -> None:
        if change["new"]:
            self._fill_explanation()
            self.box.children = (*self.box.children[:1], self.explanation)
        else:
            self.box.children = self.box.children[:1]

    def _fill_explanation(self) -> None:
        try:
            text = str(self.view.library.explain(self.view))
        except WorkbenchError as err:
            text = err.message
        self.explanation.value = (f"<pre style='margin:0 0 0 {_LABEL_WIDTH};font-size:85%'>"
                                  f"{html.escape(text)}</pre>")

    def widgets(self) -> list[w.Widget]:
        """Every widget of the row (to close them with the panel)."""
        line = self.box.children[0]
        return [self.box, line, *line.children, self.explanation]

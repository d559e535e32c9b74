"""``wb.panel(skill, session)``: a skill's parameters as widgets, its run controls,
its statechart, the plots of its runs, and the export of what was refined
(DESIGN §10).

>>> p = wb.panel(lib["my_lin_motion"], session=s)     # doctest: +SKIP
>>> p.field("offsets").value = "0.05"                  # edits the live parameter
>>> p.error                                            # "" (or why an entry was refused)
>>> p.button("run").click(); p.wait()                  # runs in the background; wait: to block
>>> p.result.event                                     # 'succeeded'

What is where:

- the rows and their checks: `workbench.widgets.panel_form` (and `rows` for
  the widget of each kind);
- run, step, pause, stop, breakpoints, the status, and why a run goes in a
  background thread: `workbench.widgets.panel_run`;
- the statechart, the plots and the export: `workbench.widgets.panel_views`.

The panel observes the library (`Library.subscribe`): an edit from code, an
undo or a load shows in it at once; `close()` unsubscribes it (and stops a
run still going). Like the viewer, it never changes how a run behaves: it
runs the skill through the session's own `start`, `resume`, `step`, `stop`.
"""

from __future__ import annotations

import html
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import ipywidgets as w

from ..caller import caller_place
from ..errors import WorkbenchError
from ..model import Parameter
from ..model.parameter import split_path
from ..model.store import Changed
from .panel_form import Form
from .panel_run import RunControls
from .panel_views import Views
from .rows import meta_of

_STYLE = """<style>
.wb-error input, .wb-error select { background: #fdecea; }
.wb-problem input { background: #fff4e5; }
.wb-panel .wb-row { margin: 0; }
</style>"""


def panel(param: Parameter, session: Any = None, timeout: float = 30.0) -> Panel:
    """The panel of `param` (a skill, or any parameter), run with `session` (a
    `wb.Session` of the same library; without one, only the rows). `timeout`:
    simulated seconds a run from the panel may take."""
    return Panel(param, session=session, timeout=timeout)


class Panel(w.VBox):
    """A skill's parameters, run controls, statechart, plots and export (module doc)."""

    def __init__(self, param: Parameter, session: Any = None, timeout: float = 30.0) -> None:
        from ..session import Session

        where = caller_place()
        if not isinstance(param, Parameter):
            raise WorkbenchError(f"panel() takes a parameter (lib['my_skill']), not {param!r}",
                                 where)
        if session is not None and not isinstance(session, Session):
            raise WorkbenchError(f"session= takes a wb.Session, not {session!r}", where)
        if session is not None and session.library is not param.library:
            raise WorkbenchError(f"the session runs another library than {param.path}'s: "
                                 "make the session with the panel's library", where)
        super().__init__()
        self.param = param
        self.session = session
        self.library = param.library
        self.messages = w.HTML()
        self.form = Form(param, session)
        self.form.on_message = self.show_error
        self.expert = w.ToggleButton(description="expert", icon="sliders",
                                     tooltip="show the expert parameters too")
        self.expert.observe(lambda change: self.form.set_expert(change["new"]), "value")
        self.views = Views(self)
        self.controls = (RunControls(self, timeout) if session is not None and self.form.is_skill
                         else None)
        info = meta_of(param)
        title = (f"<b>{html.escape(param.path)}</b> <i>{html.escape(param.prototype or '')}</i>"
                 + (f" — {html.escape(info['description'])}" if info["description"] else ""))
        header = w.HBox([w.HTML(title), self.expert])
        parts: list[w.Widget] = [w.HTML(_STYLE), header, self.messages, self.form.root.box]
        if self.controls is not None:
            parts.append(self.controls.box)
        parts.append(self.views.box)
        self.children = parts
        self.add_class("wb-panel")
        self._closed = False
        self._unsubscribe = self.library.subscribe(self._changed)
        self.show_error()

    # ------------------------------------------------------------- the rows
    def field(self, path: str) -> w.Widget:
        """The widget that edits the parameter at `path` (as in ``lib[...]``, from the
        panel's parameter: ``"offsets"``, ``"skills[0].offsets"``; or its full path)."""
        return self._row(path, caller_place()).widget

    def row(self, path: str) -> w.Box:
        """The row of `path` as shown (``.layout.display`` is ``"none"`` while hidden)."""
        return self._row(path, caller_place()).box

    def paths(self) -> list[str]:
        """Every row's path, from the panel's parameter (every group built)."""
        self.form.root.build_all()
        return [self._relative(r.path) for r in self.form.root.all_rows()]

    def _row(self, path: str, where: str | None) -> Any:
        view = self._view(path, where)
        row = self.form.find(view.path)
        if row is not None:
            return row
        if meta_of(view)["visibility"] == "hidden" or self._below_hidden(view):
            raise WorkbenchError(f"'{view.path}' is hidden: the panel has no field for it",
                                 where)
        raise WorkbenchError(f"'{view.path}' is a {view.kind} parameter: the panel shows it "
                             "as a group of rows, not as a field", where)

    def _view(self, path: str, where: str | None) -> Parameter:
        rel = self._relative(path)
        view = self.param
        try:
            for part in split_path(rel):
                view = view.child(part)
        except WorkbenchError as err:
            raise WorkbenchError(err.message, where) from None
        return view

    def _below_hidden(self, view: Parameter) -> bool:
        v = view.enclosing
        while v is not None and v is not self.param:
            if meta_of(v)["visibility"] == "hidden":
                return True
            v = v.enclosing
        return False

    def _relative(self, path: str) -> str:
        base = self.param.path
        return path[len(base):].lstrip(".") if path.startswith((base + ".", base + "[")) else path

    @property
    def error(self) -> str:
        """The message shown after an invalid entry (or a run that could not start);
        "" once an entry is taken."""
        return self.form.error

    @property
    def problem(self) -> str:
        """What a run of the skill would refuse now ("" when it would start)."""
        return self.form.problem

    # -------------------------------------------------------------- running
    def button(self, name: str) -> w.Widget:
        """``run``, ``step``, ``pause``, ``stop`` (with a session), ``export`` and the
        ``expert`` toggle."""
        found: dict[str, w.Widget] = {"export": self.views.export_button, "expert": self.expert}
        if self.controls is not None:
            found.update(self.controls.buttons)
        if name not in found:
            why = "" if self.controls is not None else " (run controls need a session: " \
                "wb.panel(skill, session=wb.Session(lib)))"
            raise WorkbenchError(f"no button '{name}'; buttons: {', '.join(found)}{why}",
                                 caller_place())
        return found[name]

    @property
    def status(self) -> str:
        """The status line: the state, the active skill path, the simulated time, the
        last event."""
        return self.controls.status_text() if self.controls is not None else "no session"

    @property
    def result(self) -> Any:
        """The `RunResult` of the panel's last run once it ended, else None."""
        return self.controls.result if self.controls is not None else None

    def wait(self, timeout: float | None = None) -> Any:
        """Wait for a run started from the panel (at most `timeout` wall seconds);
        its result once it ended, else None."""
        return self.controls.wait(timeout) if self.controls is not None else None

    def export(self, path: str | Path | None = None) -> Path:
        """What the export button does: the refinement as XML, to `path` (default: the
        file the panel names)."""
        try:
            return self.views.export(path if path is not None else self.views.export_path.value)
        except WorkbenchError as err:
            raise WorkbenchError(err.message, caller_place()) from None

    # -------------------------------------------------------------- changes
    def _changed(self, change: Changed) -> None:
        if not self.form.changed(change):
            return
        if self.controls is not None and not self.controls.running:
            self.controls.set_events()
        self.show_error()

    def show_error(self) -> None:
        parts = []
        if self.form.error:
            parts.append(f"<pre class='wb-message' style='color:#d62728;margin:0;white-space:"
                         f"pre-wrap'>{html.escape(self.form.error)}</pre>")
        if self.form.problem:
            parts.append(f"<pre style='color:#b35900;margin:0;white-space:pre-wrap'>a run "
                         f"would refuse: {html.escape(self.form.problem)}</pre>")
        self.messages.value = "".join(parts)

    def close(self) -> None:
        """Unsubscribe from the library, stop a run still going, close the widgets."""
        if getattr(self, "_closed", True):
            return super().close()
        self._closed = True
        self._unsubscribe()
        if self.controls is not None:
            self.controls.close()
        for widget in list(_descendants(self)):
            widget.close()
        for row in self.form.rows():
            row.explanation.close()
        super().close()

    def __repr__(self) -> str:
        return f"<panel of {self.param.path}: {self.status}>"


def _descendants(widget: w.Widget) -> Iterator[w.Widget]:
    for child in getattr(widget, "children", ()):
        yield from _descendants(child)
        yield child

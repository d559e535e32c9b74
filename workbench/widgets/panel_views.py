"""What the panel shows beside its rows: the statechart with the active state,
the plots of the last run, and the export of the refinement.

- The statechart (`workbench.widgets.diagram.diagram`, as SVG in an HTML
  widget) of a sequence, concurrency or statechart skill; drawn again with
  the active state highlighted as a run goes, at most every
  ``diagram_interval`` wall seconds (graphviz runs a process per drawing),
  and at each start, pause and end. A skill the diagram cannot draw (a plain
  skill) shows none.
- After a run: the run's scrubber with its plots (`workbench.widgets.scrub`)
  when that module is there, else the plots of `RunResult.plot` as a picture.
- Export: `Library.export` of the top-level parameter the panel edits (only
  what that definition states: the user's clone and its edits) written to
  the file named, and shown.
"""

from __future__ import annotations

import html
import io
import time
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol

import ipywidgets as w

from ..errors import WorkbenchError
from ..model import Parameter
from .panel_form import Form

if TYPE_CHECKING:
    from ..execution.result import RunResult


class Host(Protocol):
    """What the views and the run controls ask of their panel (`workbench.widgets.panel.Panel`)."""

    param: Parameter
    session: Any
    form: Form
    views: Views

    def show_error(self) -> None: ...


def top_of(view: Parameter) -> str:
    """The top-level id a view's path starts at."""
    while view.enclosing is not None:
        view = view.enclosing
    return str(view.slot)


class Views:
    """The panel's statechart, plots and export."""

    diagram_interval = 0.5
    """Wall seconds between two drawings of the statechart while a run goes."""

    def __init__(self, panel: Host) -> None:
        self.panel = panel
        self.param = panel.param
        self.diagram = w.HTML(layout=w.Layout(display="none", overflow="auto"))
        self.plots = w.VBox()
        self._drawn_for: Any = _NOTHING
        self._drawn_at = 0.0
        self.top = top_of(self.param)
        self.export_path = w.Text(value=f"{self.top}.xml", description="export to",
                                  tooltip="the file the refinement is written to",
                                  layout=w.Layout(width="28em"))
        self.export_button = w.Button(description="export", icon="download",
                                      tooltip=f"write {self.top} (what it states) as XML")
        self.export_button.on_click(self._export)
        self.exported = w.HTML()
        self.written: Path | None = None
        """The file the last export wrote."""
        self.box = w.VBox([self.diagram, self.plots,
                           w.HBox([self.export_path, self.export_button]), self.exported])
        self.active(None, force=True)

    # ------------------------------------------------------------- diagram
    def active(self, path: str | None, force: bool = False) -> None:
        """Draw the statechart with `path` (``Session.active``) highlighted."""
        now = time.monotonic()
        if not force and (path == self._drawn_for or now - self._drawn_at < self.diagram_interval):
            return
        try:
            from .diagram import diagram
        except ImportError:  # the diagram module is not installed here
            return
        self._drawn_for, self._drawn_at = path, now
        try:
            svg = diagram(self.param, active=path).svg
        except WorkbenchError:  # not a composite skill: no statechart to show
            self.diagram.layout.display = "none"
            return
        self.diagram.value = svg
        self.diagram.layout.display = ""

    # --------------------------------------------------------------- plots
    def clear_plots(self) -> None:
        for child in self.plots.children:
            child.close()
        self.plots.children = ()

    def show_plots(self, result: RunResult, viewer: Any = None) -> None:
        """The scrubber and plots of a run that ended. They are an extra: should drawing
        them fail, the failure shows in their place and the run's result stands."""
        self.clear_plots()
        if result.cycles == 0:
            return
        try:
            self._plots(result, viewer)
        except Exception as err:  # noqa: BLE001 - see the docstring
            self.plots.children = (w.HTML(f"<pre style='color:#d62728'>the plots failed: "
                                          f"{html.escape(f'{type(err).__name__}: {err}')}"
                                          "</pre>"),)

    def _plots(self, result: RunResult, viewer: Any) -> None:
        try:
            from .scrub import scrubber
        except ImportError:
            scrubber = None
        if scrubber is not None:
            shown = scrubber(result, viewer=viewer)
            if isinstance(shown, w.Widget):
                self.plots.children = (shown,)
                return
        self.plots.children = (w.Image(value=_png(result.plot()), format="png",
                                       layout=w.Layout(max_width="100%")),)

    # -------------------------------------------------------------- export
    def _export(self, _button: Any = None) -> None:
        try:
            self.export(self.export_path.value)
        except WorkbenchError as err:
            self.panel.form.error = err.message
            self.panel.show_error()

    def export(self, path: str | Path) -> Path:
        """Write the refinement (`Library.export` of the top-level parameter) to
        `path` and show it."""
        target = Path(path).expanduser()
        xml = self.param.library.export([self.top])
        try:
            target.write_text(xml, encoding="utf-8")
        except OSError as err:
            raise WorkbenchError(f"cannot write {target}: {err.strerror or err}") from None
        self.written = target
        self.exported.value = (f"<div>wrote <code>{html.escape(str(target))}</code></div>"
                               f"<pre style='font-size:85%'>{html.escape(xml)}</pre>")
        return target


class _Nothing:
    pass


_NOTHING = _Nothing()


def _png(figure: Any) -> bytes:
    """The figure as PNG, closed at once: made off the main thread, it must not be left
    for the notebook's inline backend to show under another cell."""
    import matplotlib.pyplot as plt

    plt.close(figure)  # out of pyplot's figures first; a closed figure still saves
    out = io.BytesIO()
    figure.savefig(out, format="png", dpi=80)
    return out.getvalue()

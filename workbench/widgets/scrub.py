"""The scrubber: a time slider over a finished run that moves a cursor on its plots,
shows the recorded frame of that time in a viewer, and the priority stack of
that cycle.

``scrubber(result, viewer=None)`` returns a `Scrubber`, an ipywidgets box:

- ``slider``: the run's time (s), a step per control cycle;
- ``picture``: the run's plots (`workbench.execution.plots.overview`: forces
  against their monitors' thresholds, task errors, q̇ against its limits, the
  timeline) with a red cursor at the slider's time, as a PNG image widget
  (it shows in JupyterLab and in an HTML export of the notebook's widgets);
- ``status``: the time, the cycle and the active skill path;
- ``stack``: the priority stack of that cycle
  (`workbench.execution.plots_stack.stack_report`) as an HTML table;
- with a `wb.Viewer`, the recorded frame nearest to that time drawn in it
  (`workbench.viz.scrub_frame.FrameView`).

The slider starts at the end of the run, where the viewer already shows it:
the viewer is drawn in only once the slider moves. Setting ``slider.value``
(by hand or from code) updates all of them.
"""

from __future__ import annotations

import html
from collections.abc import Sequence
from typing import Any

import ipywidgets as widgets

from ..caller import caller_place
from ..errors import WorkbenchError
from ..execution.plots import CursorPicture, overview
from ..execution.plots_stack import StackReport, cycle_at, stack_report


class Scrubber(widgets.VBox):
    """A finished run scrubbed by time (module doc)."""

    def __init__(self, result: Any, viewer: Any = None, *,
                 frames: str | Sequence[str] | None = None, dpi: float = 60) -> None:
        trace = getattr(result, "trace", None)
        if trace is None or not len(trace):
            raise WorkbenchError("scrubber(result): the run has no cycle to scrub (give the "
                                 "RunResult of a run that started)", caller_place())
        from matplotlib.figure import Figure

        self.result = result
        self.trace = trace
        self.view = None
        if viewer is not None:
            from ..viz.scrub_frame import FrameView

            self.view = FrameView(getattr(result, "recording", None), viewer, frames)
        times = trace.time
        step = times[1] - times[0] if len(times) > 1 else 0.001
        self.slider = widgets.FloatSlider(
            value=times[-1], min=times[0], max=max(times[-1], times[0] + step), step=step,
            description="time (s)", readout_format=".3f", continuous_update=False,
            layout=widgets.Layout(width="100%"))
        self.plot = CursorPicture(overview(result, fig=Figure()), times[-1], dpi)
        self.picture = widgets.Image(format="png", layout=widgets.Layout(width="100%"))
        self.status = widgets.HTML()
        self.stack = widgets.HTML()
        self.report: StackReport | None = None
        self.cycle = -1
        super().__init__([self.slider, self.status, self.picture, self.stack])
        self.slider.observe(self._moved, names="value")
        self.show(times[-1], draw=False)

    @property
    def cursor(self) -> list[Any]:
        """The cursor's lines (matplotlib ``Line2D``), one per panel of the plots."""
        return self.plot.cursor

    @property
    def figure(self) -> Any:
        return self.plot.figure

    def _moved(self, change: dict[str, Any]) -> None:
        self.show(float(change["new"]))

    def show(self, time: float, draw: bool = True) -> None:
        """Everything at `time`: the cursor, the status, the stack, and (`draw`) the
        viewer's frame."""
        i = cycle_at(self.trace, time)
        self.cycle = i
        self.picture.value = self.plot.png(time)
        self.report = stack_report(self.trace, i)
        self.stack.value = self.report.html
        frame = ""
        if self.view is not None and draw:
            k = self.view.show_time(time)
            frame = f", frame {k + 1}/{len(self.view.recording)} in the viewer"
        path = self.trace.path[i] or "(idle)"
        self.status.value = html.escape(
            # the run's cycle number: a windowed trace's row i is cycle dropped + i
            f"t = {self.trace.time[i]:.3f} s, cycle {self.trace.dropped + i}: {path}{frame}")


def scrubber(result: Any, viewer: Any = None, *,
             frames: str | Sequence[str] | None = None) -> Scrubber:
    """A time slider over `result` (a finished `RunResult`) moving a cursor on its plots,
    the recorded frame in `viewer` (a `wb.Viewer`, optional) and the stack report of the
    cycle (module doc). `frames` overrides the viewer's ``frames`` setting."""
    return Scrubber(result, viewer, frames=frames)

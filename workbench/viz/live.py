"""A session drawn live: the plant's scene set up in a viewer, then followed.

`LiveView` is what `workbench.Session` attaches to a viewer. `show` draws
the scene (one batch round trip; again only when another drawing took the
viewer's scene meanwhile: two sessions may share a viewer, the last one shown
is drawn). As a control loop observer it costs one cheap check per cycle
(`Publisher.due`): only when a frame is due does it read the plant's body
poses and the loop's overlay (`workbench.viz.overlay.capture`) and hand them
to the publisher, whose thread sends them. `publish` draws the current state
at once (the end of a run, a step).

A viewer closed meanwhile stops the drawing, with one warning; the run goes on
as it would without a viewer.
"""

from __future__ import annotations

import time
import warnings
from collections.abc import Callable, Sequence
from typing import Any

import mujoco

from ..errors import WorkbenchError
from ..kinematics import FrameTree
from .drawing import Drawing, select_frames
from .overlay import capture
from .publisher import BUDGET, send_batch
from .viewer import Viewer


class LiveView:
    """The plant (`model`, `data`) and the loops running on `tree`, in `viewer`."""

    def __init__(self, viewer: Viewer, model: mujoco.MjModel, data: mujoco.MjData,
                 tree: FrameTree, taught: Sequence[str], sensor: str | None,
                 paced: Callable[[], bool] = lambda: False) -> None:
        self.viewer = viewer
        self.data = data
        self.tree = tree
        self.taught = tuple(taught)
        self.sensor = sensor
        self.drawing = Drawing(model, taught)
        self.stopped = False
        self._publisher = viewer.publisher
        # flat out, frames keep to the publisher's budget; paced to real time, 30 a second
        self._paced = paced
        self._due = self._publisher.due

    def show(self) -> None:
        """Draw the scene unless this drawing is what the viewer shows already."""
        if self.stopped:
            return
        server = self.viewer.server
        if server.owner is self.drawing:
            return
        try:
            self._publisher.flush()  # nothing of an earlier drawing may arrive after
            send_batch(self.viewer.visualizer.window.zmq_socket, self.drawing.setup(self.data))
        except WorkbenchError:
            self._stop()
            return
        server.owner = self.drawing

    def __call__(self, loop: Any) -> None:
        """After a cycle: publish if a frame is due (the one check made every cycle)."""
        if self._due():
            self.publish(loop)

    def publish(self, loop: Any = None) -> None:
        """Hand the current state (of `loop`, or idle) to the publisher (and what
        making it cost on this thread, `Publisher.spend`)."""
        if self.stopped:
            return
        cpu = time.thread_time()
        if self.viewer.server.owner is not self.drawing:  # another session drew since
            return
        root = wrench = None
        at = 0.0
        if loop is not None and loop.cycle is not None:
            root, at, wrench = loop.root, loop.time, loop.cycle.wrench
        setting = self.viewer.frames
        extra = () if isinstance(setting, str) else setting
        overlay = capture(self.tree, root, time=at, taught=self.taught, wrench=wrench,
                          sensor=self.sensor, extra=extra)
        shown = select_frames(setting, overlay, self.taught)
        update = self.drawing.update(self.drawing.body_transforms(self.data), overlay, shown)
        try:
            # (set each frame: the viewer may be another session's too)
            self._publisher.budget = None if self._paced() else BUDGET
            self._publisher.spend(time.thread_time() - cpu)
            self._publisher.submit(*update)
        except WorkbenchError:
            self._stop()

    def flush(self) -> bool:
        """Wait until what was handed over is drawn."""
        return not self.stopped and self._publisher.flush()

    def _stop(self) -> None:
        self.stopped = True
        self._due = _never
        warnings.warn("the viewer was closed: the session no longer draws in it (the run "
                      "goes on)", RuntimeWarning, stacklevel=2)


def _never() -> bool:
    return False

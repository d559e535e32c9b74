"""One frame of a recorded run drawn in a viewer: the picture a time slider shows.

`FrameView` poses the recording's plant model at frame `i` (its ``qpos``,
forward kinematics only) and draws that frame's overlay with a
`workbench.viz.drawing.Drawing` of its own, as a live session draws a cycle:
the scene is set up once (again after another drawing took the viewer), then
each `show` hands only what changed to the viewer's publisher. The viewer's
``frames`` setting chooses the frames drawn, unless `frames` is given.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import mujoco
import numpy as np

from ..caller import caller_place
from ..errors import WorkbenchError
from .drawing import Drawing, select_frames
from .publisher import send_batch


class FrameView:
    """Draws frames of `recording` (a `workbench.viz.recording.Recording`) in `viewer`."""

    def __init__(self, recording: Any, viewer: Any,
                 frames: str | Sequence[str] | None = None) -> None:
        if recording is None or not len(recording):
            raise WorkbenchError("this run was not recorded (run it in a wb.Session to "
                                 "scrub it in a viewer)", caller_place())
        if getattr(viewer, "closed", True):
            raise WorkbenchError("the viewer was closed; open a new one with wb.Viewer()",
                                 caller_place())
        self.recording = recording
        self.viewer = viewer
        self.frames = frames
        self.drawing = Drawing(recording.model, recording.taught)
        self.data = mujoco.MjData(recording.model)
        self.shown: int | None = None
        """The frame drawn last."""

    def frame_at(self, time: float) -> int:
        """The frame nearest to `time` (s of the run)."""
        times = np.asarray(self.recording.times)
        return int(np.argmin(np.abs(times - time)))

    def show(self, i: int) -> None:
        """Draw frame `i`: the bodies where the plant had them, the overlay of then."""
        rec = self.recording
        self.data.qpos[:] = rec.qpos[i]
        mujoco.mj_kinematics(rec.model, self.data)
        server = self.viewer.server
        publisher = self.viewer.publisher
        if server.owner is not self.drawing:  # set up (again): another drawing was shown
            publisher.flush()
            send_batch(self.viewer.visualizer.window.zmq_socket, self.drawing.setup(self.data))
            server.owner = self.drawing
        overlay = rec.overlays[i]
        setting = self.viewer.frames if self.frames is None else self.frames
        shown = select_frames(setting, overlay, rec.taught)
        publisher.submit(*self.drawing.update(self.drawing.body_transforms(self.data),
                                              overlay, shown))
        self.shown = i

    def show_time(self, time: float) -> int:
        """Draw the frame nearest to `time`; returns its index."""
        i = self.frame_at(time)
        self.show(i)
        return i

    def flush(self) -> bool:
        """Wait until what was handed to the viewer is drawn."""
        return self.viewer.publisher.flush()

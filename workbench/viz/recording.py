"""A run recorded for replay: the plant's poses and the overlays, about 30 per
simulated second.

`Recorder` is a control loop observer a session attaches to every run, viewer
or not: after a cycle it checks the loop's clock (the one test made every
cycle) and, once per frame period, keeps the plant's ``qpos`` (ground truth,
for drawing only) and the overlay (`workbench.viz.overlay`: frames, loops,
targets, tared wrench, active path). When the run's trace keeps a window
(`workbench.execution.trace`), the recording keeps the frames of that window
only. A `Recording` holds those frames and
the plant's MjModel that draws them again; `Recording.replay` and
`Recording.save_html` play it back (`workbench.viz.replay`). This module
does not import meshcat.
"""

from __future__ import annotations

import bisect
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from ..caller import caller_place
from ..errors import WorkbenchError
from .overlay import Overlay, capture

FPS = 30.0


@dataclass
class Recording:
    """The frames of a run: times, plant qpos and overlays, and the plant's model."""

    model: mujoco.MjModel
    taught: tuple[str, ...]
    fps: float = FPS
    times: list[float] = field(default_factory=list)
    qpos: list[np.ndarray] = field(default_factory=list)
    overlays: list[Overlay] = field(default_factory=list)

    def __len__(self) -> int:
        return len(self.times)

    @property
    def duration(self) -> float:
        return self.times[-1] - self.times[0] if self.times else 0.0

    def copy(self) -> Recording:
        """The frames so far (a later resume adds to the session's, not to this)."""
        return Recording(self.model, self.taught, self.fps, list(self.times),
                         list(self.qpos), list(self.overlays))

    def __repr__(self) -> str:
        return f"<Recording of {len(self)} frames, {self.duration:.2f} s>"

    # -- playing it back (workbench.viz.replay, which needs meshcat) ---------
    def replay(self, viewer: Any, frames: str | Sequence[str] | None = None) -> None:
        """Draw the run in `viewer` and play it as a meshcat animation with its
        scrubber (the viewer's Animations controls). `frames` defaults to the
        viewer's setting."""
        where = caller_place()
        self._require_frames(where)
        from .replay import replay

        setting = getattr(viewer, "frames", "active") if frames is None else frames
        replay(self, viewer, setting, where)

    def save_html(self, path: str | Path, frames: str | Sequence[str] = "active") -> Path:
        """The replay as one self-contained HTML file (opens offline, fetches
        nothing); returns its path."""
        self._require_frames(caller_place())
        from .replay import save_html

        return save_html(self, path, frames)

    def _require_frames(self, where: str | None) -> None:
        if not self.times:
            raise WorkbenchError("the run recorded no frame (it never started)", where)


class Recorder:
    """Keeps a frame of the plant and the loop every 1/`fps` simulated seconds."""

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData, tree: Any,
                 taught: Sequence[str], sensor: str | None, fps: float = FPS) -> None:
        self.recording = Recording(model, tuple(taught), fps)
        self.data = data
        self.tree = tree
        self.sensor = sensor
        self.period = 1.0 / fps
        self._next = 0.0

    def __call__(self, loop: Any) -> None:
        if loop.time >= self._next:
            self.record(loop)

    def record(self, loop: Any) -> None:
        """Keep a frame now (the start and the end of a run, and each period)."""
        cycle = loop.cycle
        wrench = cycle.wrench if cycle is not None else None
        overlay = capture(self.tree, loop.root if cycle is not None else None, time=loop.time,
                          taught=self.recording.taught, wrench=wrench, sensor=self.sensor)
        rec = self.recording
        if rec.times and loop.time <= rec.times[-1]:  # the same instant again: keep the last
            rec.times.pop()
            rec.qpos.pop()
            rec.overlays.pop()
        rec.times.append(loop.time)
        rec.qpos.append(self.data.qpos.copy())
        rec.overlays.append(overlay)
        trace = getattr(loop, "trace", None)
        if trace is not None and trace.dropped and rec.times[0] < trace.time[0]:
            # a long run keeps the frames of its trace's window only (memory stays flat);
            # the trace drops a tenth of its window at once, so this runs as seldom
            start = bisect.bisect_left(rec.times, trace.time[0])
            del rec.times[:start], rec.qpos[:start], rec.overlays[:start]
        # on a fixed grid of frame times: 30 a simulated second on average, whatever dt
        self._next = (np.floor(loop.time / self.period + 1e-9) + 1.0) * self.period - 1e-9

"""A recorded run played back in meshcat: an animation with its scrubber, or one
self-contained HTML page.

`animated` draws a `workbench.viz.recording.Recording` (read, not imported:
the recording imports this module) frame by frame with a
`workbench.viz.drawing.Drawing`, as a live viewer would, and turns what each
frame changes into keyframes: the set-up commands show the first frame (with
every node the run makes, hidden until it is made), the animation the rest.

An animation track sets position, quaternion, scale and visibility of a
scene node (three.js ``AnimationClip`` tracks, written here: meshcat's
``Animation.at_frame`` keeps position and quaternion only). The page of
`save_html` comes from meshcat's ``static_html``, which asks a server for its
scene: a temporary server of ours (127.0.0.1, closed at once) holds it.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import mujoco
import numpy as np
from meshcat.animation import Animation, AnimationClip, AnimationTrack
from meshcat.path import Path as MeshcatPath

from ..errors import WorkbenchError
from .drawing import Drawing, select_frames
from .publisher import object_command, property_command, send_batch, transform_command
from .server import MeshcatServer
from .static import write_static_html


def replay(recording: Any, viewer: Any, setting: str | Sequence[str],
           where: str | None) -> None:
    """Draw `recording` in `viewer` and play it (see `Recording.replay`)."""
    if getattr(viewer, "closed", True):
        raise WorkbenchError("replay(viewer): the viewer was closed; open a new one "
                             "with wb.Viewer()", where)
    drawing, commands, animation = animated(recording, setting)
    viewer.publisher.flush()  # nothing live may arrive after the set-up
    send_batch(viewer.visualizer.window.zmq_socket, commands)
    viewer.server.owner = drawing
    viewer.visualizer.set_animation(animation, play=True, repetitions=1)


def save_html(recording: Any, path: str | Path, setting: str | Sequence[str]) -> Path:
    """Write the replay of `recording` as one self-contained page."""
    _drawing, commands, animation = animated(recording, setting)
    server = MeshcatServer()  # ours alone, for its scene tree; closed at once
    try:
        send_batch(server.visualizer.window.zmq_socket, commands)
        return write_static_html(server, path, animation)
    finally:
        server.close()


def animated(recording: Any, setting: str | Sequence[str]
             ) -> tuple[Drawing, list[list[bytes]], Animation]:
    """The drawing, the commands that set the scene up as at the first frame
    (with every node the run makes, hidden until it is made), and the animation."""
    data = mujoco.MjData(recording.model)
    drawing = Drawing(recording.model, recording.taught)
    commands: list[list[bytes]] = []
    tracks = _Tracks(recording.fps)
    for i, (q, overlay) in enumerate(zip(recording.qpos, recording.overlays, strict=True)):
        data.qpos[:] = q
        mujoco.mj_kinematics(recording.model, data)
        if i == 0:
            commands += drawing.setup(data)
        t = recording.times[i] - recording.times[0]
        shown = select_frames(setting, overlay, recording.taught)
        transforms, props, objects = drawing.update(drawing.body_transforms(data),
                                                    overlay, shown)
        commands += [object_command(_abs(p), o) for p, o in objects.items()]
        if i == 0:  # the page as set up shows the first frame
            commands += [transform_command(_abs(p), m) for p, m in transforms.items()]
            commands += [property_command(_abs(p), k, v) for (p, k), v in props.items()]
        else:
            for path in drawing.new_nodes:  # hidden until made
                commands.append(property_command(_abs(path), "visible", False))
                tracks.visible(path, 0.0, False)
                if (path, "visible") not in props:
                    tracks.visible(path, t, True)
        for path, matrix in transforms.items():
            tracks.pose(path, t, matrix)
        for (path, key), value in props.items():
            if key == "visible":
                tracks.visible(path, t, bool(value))
    return drawing, commands, tracks.animation(recording.times[-1] - recording.times[0])


class _Tracks:
    """Keyframes per scene node and property, as meshcat animation clips. A value
    held over several frames gets a key where it ends, so that the (linear)
    interpolation does not start moving it earlier."""

    def __init__(self, fps: float) -> None:
        self.fps = fps
        self.clips: dict[str, dict[str, AnimationTrack]] = {}
        self._last: dict[str, tuple[float, np.ndarray]] = {}

    def _track(self, path: str, prop: str, jstype: str) -> AnimationTrack:
        tracks = self.clips.setdefault(path, {})
        if prop not in tracks:
            tracks[prop] = AnimationTrack(prop, jstype)
        return tracks[prop]

    def pose(self, path: str, t: float, matrix: np.ndarray) -> None:
        last = self._last.get(path)
        if last is not None and t - last[0] > 1.5 / self.fps:
            self._key(path, t - 1.0 / self.fps, last[1])
        self._key(path, t, matrix)
        self._last[path] = (t, matrix)

    def _key(self, path: str, t: float, matrix: np.ndarray) -> None:
        frame = t * self.fps
        scale = np.linalg.norm(matrix[:3, :3], axis=0)
        quat = np.empty(4)
        mujoco.mju_mat2Quat(quat, (matrix[:3, :3] / scale).ravel())
        self._track(path, "position", "vector3").set_property(frame, matrix[:3, 3].tolist())
        self._track(path, "quaternion", "quaternion").set_property(
            frame, [quat[1], quat[2], quat[3], quat[0]])  # three.js: x, y, z, w
        if "scale" in self.clips[path] or not np.allclose(scale, 1.0):
            self._track(path, "scale", "vector3").set_property(frame, scale.tolist())

    def visible(self, path: str, t: float, shown: bool) -> None:
        """`path` shown (or hidden) from `t` on; before its first change it was the
        other way (a track holds its first key's value before it)."""
        tracks = self.clips.get(path, {})
        if "visible" not in tracks and t > 0:
            self._track(path, "visible", "bool").set_property(0.0, not shown)
        self._track(path, "visible", "bool").set_property(t * self.fps, shown)

    def animation(self, duration: float) -> Animation:
        """The clips, each held to `duration` (s) so that the scrubber spans the run."""
        anim = Animation(default_framerate=self.fps)
        for path, last in self._last.items():
            if last[0] < duration - 0.5 / self.fps:
                self._key(path, duration, last[1])
        for path, tracks in self.clips.items():
            key = MeshcatPath(("meshcat", *path.split("/")))
            anim.clips[key] = AnimationClip(tracks=dict(tracks), fps=self.fps)
        return anim


def _abs(path: str) -> str:
    return "/meshcat/" + path

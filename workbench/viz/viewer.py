"""`wb.Viewer`: the kernel's meshcat viewer, shown inline as a cell output.

``Viewer()`` attaches to the kernel's server (`shared_server`), starting it
on a free port of 127.0.0.1 the first time: re-running a cell, or a second
``Viewer()``, shows the same scene at the same URL rather than piling up
servers. ``Viewer(port=P)`` asks for a port (one of ours already there is
reused; anything else there is a `WorkbenchError`). ``close()`` stops that
server: every Viewer on it is closed with it, and using one afterwards
raises `WorkbenchError`; the next ``Viewer()`` starts a fresh server.

Drawing goes through `visualizer` (set-up: geometry, once) and `publisher`
(the throttled snapshots of a running session).

``frames`` says which frames a session draws: ``"active"`` (the default:
those the active skills' loops use; every taught frame while nothing runs),
``"all"`` (every taught frame, the temporary ones, those the loops use) or a
list of names. Names are checked against the frames of the session the
viewer is attached to (when set, or when attached): an unknown one is a
`WorkbenchError` with close matches.
"""

from __future__ import annotations

import difflib
import html
from collections.abc import Callable, Collection, Sequence
from pathlib import Path

from meshcat import Visualizer
from meshcat.animation import Animation

from ..caller import caller_place
from ..errors import WorkbenchError
from .publisher import Publisher
from .server import MeshcatServer, shared_server
from .static import write_static_html

FRAME_SETTINGS = ("active", "all")


class Viewer:
    """A meshcat viewer on 127.0.0.1; `url`, shown inline in a notebook.

    >>> v = Viewer(); v.url.startswith("http://127.0.0.1:")
    True
    >>> v.close(); v.closed
    True
    """

    def __init__(self, port: int | None = None, *, frames: str | Sequence[str] = "active",
                 height: int = 400) -> None:
        self._known: Callable[[], Collection[str]] | None = None
        self._frames = _setting(frames)
        self._server = shared_server(port)
        self.height = height

    @property
    def frames(self) -> str | tuple[str, ...]:
        """Which frames show: ``"active"``, ``"all"`` or a tuple of names (module doc)."""
        return self._frames

    @frames.setter
    def frames(self, value: str | Sequence[str]) -> None:
        setting = _setting(value)
        if self._known is not None:
            check_frames(setting, self._known())
        self._frames = setting

    def attach(self, known: Callable[[], Collection[str]]) -> None:
        """A session draws here: `known` gives its frame names (checked now, and at
        every change of `frames`). Raises `WorkbenchError` if closed or a listed
        frame is unknown."""
        self._server.url  # noqa: B018 - raises once closed
        check_frames(self._frames, known())
        self._known = known

    @property
    def server(self) -> MeshcatServer:
        return self._server

    @property
    def closed(self) -> bool:
        return self._server.closed

    @property
    def url(self) -> str:
        """The page to open in a browser (raises once closed)."""
        return self._server.url

    @property
    def visualizer(self) -> Visualizer:
        """The ``meshcat.Visualizer`` of the scene (blocking calls: set-up only)."""
        return self._server.visualizer

    @property
    def publisher(self) -> Publisher:
        """Throttled, non-blocking snapshots (what a running session sends)."""
        return self._server.publisher

    def static_html(self) -> str:
        return self._server.static_html()

    def save_html(self, path: str | Path, animation: Animation | None = None) -> Path:
        """The scene (with `animation` playing, if given) as one self-contained file."""
        return write_static_html(self, path, animation)

    def close(self) -> None:
        """Stop the server: port freed, nothing left running. Idempotent."""
        self._server.close()

    def _repr_html_(self) -> str:
        if self.closed:
            return "<p><i>meshcat viewer (closed)</i></p>"
        url = html.escape(self.url, quote=True)
        # meshcat's jupyter_cell(), plus a link to open it in a tab of its own
        return (f'<div style="height: {int(self.height)}px; width: 100%; overflow-x: auto; '
                'overflow-y: hidden; resize: both">'
                f'<iframe src="{url}" style="width: 100%; height: 100%; border: none">'
                '</iframe></div>'
                f'<p style="font-size: small"><a href="{url}" target="_blank">{url}</a></p>')

    def _ipython_display_(self) -> None:
        from IPython.display import display
        display({"text/html": self._repr_html_(), "text/plain": repr(self)}, raw=True)

    def __repr__(self) -> str:
        return "<Viewer (closed)>" if self.closed else f"<Viewer {self._server.url}>"


def _setting(value: str | Sequence[str]) -> str | tuple[str, ...]:
    if isinstance(value, str):
        if value not in FRAME_SETTINGS:
            near = difflib.get_close_matches(value, FRAME_SETTINGS, n=1)
            hint = f" (did you mean '{near[0]}'?)" if near else ""
            raise WorkbenchError(f"frames = {value!r}{hint}: give 'active', 'all' or a list "
                                 "of frame names", where=caller_place())
        return value
    names = tuple(value)
    bad = [n for n in names if not isinstance(n, str)]
    if bad:
        raise WorkbenchError(f"frames: {bad[0]!r} is not a frame name", where=caller_place())
    return names


def check_frames(setting: str | tuple[str, ...], known: Collection[str]) -> None:
    """Raise `WorkbenchError` naming the first listed frame that is not in `known`."""
    if isinstance(setting, str):
        return
    for name in setting:
        if name not in known:
            near = difflib.get_close_matches(name, list(known), n=3)
            hint = (f" (did you mean {', '.join(map(repr, near))}?)" if near
                    else f"; frames: {', '.join(sorted(known)[:12])}")
            raise WorkbenchError(f"unknown frame '{name}' to show{hint}", where=caller_place())

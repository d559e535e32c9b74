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
"""

from __future__ import annotations

import html
from pathlib import Path

from meshcat import Visualizer
from meshcat.animation import Animation

from workbench.viz.publisher import Publisher
from workbench.viz.server import MeshcatServer, shared_server
from workbench.viz.static import write_static_html


class Viewer:
    """A meshcat viewer on 127.0.0.1; `url`, shown inline in a notebook.

    >>> v = Viewer(); v.url.startswith("http://127.0.0.1:")
    True
    >>> v.close(); v.closed
    True
    """

    def __init__(self, port: int | None = None, *, height: int = 400) -> None:
        self._server = shared_server(port)
        self.height = height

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

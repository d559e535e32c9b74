"""The scene (and a recorded animation) as one self-contained HTML file.

meshcat's ``static_html()`` inlines its viewer JS (about 0.9 MB) and the
scene's commands as ``data:`` URLs, so the page fetches nothing. An
animation given here is appended to that page only (the live scene keeps
playing what it had): one more inlined ``set_animation`` command.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Protocol

import umsgpack
from meshcat.animation import Animation
from meshcat.commands import SetAnimation
from meshcat.servers.zmqserver import create_command

from ..caller import caller_place
from ..errors import WorkbenchError

# A reference the browser would load: src/href attributes, import(), fetch(), CSS url().
_EXTERNAL = re.compile(
    r"""(?:\b(?:src|href)\s*=\s*|\b(?:import|fetch|url)\s*\(\s*)["']?\s*((?:https?:)?//[^"'\s)>]*)""",
    re.IGNORECASE)


class _HasStaticHtml(Protocol):
    def static_html(self) -> str: ...


def external_urls(html: str) -> list[str]:
    """The URLs `html` would fetch from elsewhere (a self-contained page has none)."""
    return _EXTERNAL.findall(html)


def static_html(source: _HasStaticHtml, animation: Animation | None = None, *,
                play: bool = True, repetitions: int = 1) -> str:
    """The page of `source` (a Viewer, a MeshcatServer or a meshcat Visualizer),
    with `animation` playing in it if given."""
    html = source.static_html()
    if animation is not None:
        command = SetAnimation(animation, play=play, repetitions=repetitions).lower()
        script = "<script>" + create_command(umsgpack.packb(command)) + "</script>\n"
        end = html.rfind("</body>")
        html = html[:end] + script + html[end:] if end >= 0 else html + script
    return html


def write_static_html(source: _HasStaticHtml, path: str | Path,
                      animation: Animation | None = None, *, play: bool = True,
                      repetitions: int = 1) -> Path:
    """Write the self-contained page of `source` to `path`; returns the path."""
    html = static_html(source, animation, play=play, repetitions=repetitions)
    found = external_urls(html)
    if found:  # would not open offline: meshcat's page changed under us
        raise WorkbenchError(f"the viewer page refers to {found[0]}; not written",
                             where=caller_place())
    out = Path(path)
    try:
        out.write_text(html, encoding="utf-8")
    except OSError as err:
        raise WorkbenchError(f"cannot write {out}: {err.strerror}", where=caller_place()) from None
    return out

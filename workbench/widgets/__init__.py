"""Notebook widgets over the parameter model (DESIGN §10).

- `workbench.widgets.diagram`: ``wb.diagram(skill)``, a sequence, concurrency
  or statechart skill as an SVG statechart (graphviz), with the active states
  highlighted;
- `workbench.widgets.panel`: ``wb.panel(skill, session)``, the ipywidgets panel;
- `workbench.widgets.scrub`: ``wb.widgets.scrubber(result, viewer=None)``, a time
  slider over a finished run: plots, the viewer's frame, the priority stack.

Nothing is imported here: graphviz and ipywidgets load only when asked for.
"""

from __future__ import annotations

from typing import Any


def __getattr__(name: str) -> Any:
    if name == "scrubber":  # ipywidgets and matplotlib load only when it is asked for
        from .scrub import scrubber
        return scrubber
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

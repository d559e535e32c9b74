"""W007: a controller without gains.

A controller with gains (members ``gain`` or ``*_gain``: the position and
force controllers) whose gains are all undefined or zero commands nothing:
its coordinates stand still whatever their error, and a monitor waiting for
them never fires. A controller with no gain member at all (velocity
feed-forward) is not concerned.
"""

from __future__ import annotations

from collections.abc import Iterator

from ..model import Parameter, walk
from ..spec.loops import value_where
from .context import Context, Warning_


def _gains(controller: Parameter) -> list[Parameter]:
    return [c for c in controller if c.id is not None
            and (c.id == "gain" or c.id.endswith("_gain"))]


def check(ctx: Context) -> Iterator[Warning_]:
    for top in ctx.skills():
        for assignment in walk(top):
            if assignment.is_reference or not assignment.is_a("controller_assignment"):
                continue
            view = assignment["controller"].content if "controller" in assignment else None
            if view is None:
                continue
            gains = _gains(view)
            if not gains or any(g.value for g in gains):
                continue
            first = gains[0]
            where = value_where(first) or view.where
            values = ", ".join(f"{g.id} = {g.value}" for g in gains)
            yield Warning_("W007", f"{view.path} ({view.prototype}) has no gain ({values}): "
                           "its coordinates never move towards their desired values", where)

"""W003 and W004: a statechart's events and transitions, read with `events.chart`.

- W003, an event a state ends with that no transition handles, in a
  statechart that writes its ends as outcomes (some transition has an
  ``outcome``): the statechart then ends with that event at that state. Only
  ``succeeded`` and events a transition handles for another state are
  warned about: a failure event nothing in the statechart names (the
  library's ``grasp_failed``) passes on as the statechart's own event by
  design (DESIGN §7).
- W004, a transition that can never fire: its source state never ends with
  its event, its source state is never reached, or an earlier transition of
  the same state and event is taken instead.
"""

from __future__ import annotations

from collections.abc import Iterator

from ..coordination.events import SUCCEEDED
from ..model import Parameter
from ..spec.loops import value_where
from .context import Context, Warning_
from .events import Chart, chart, kind


def _charts(ctx: Context) -> Iterator[Chart]:
    for skill in ctx.sub_skills():
        if kind(skill) == "statechart_skill":
            yield chart(skill, ctx.events)


def unhandled(ctx: Context) -> Iterator[Warning_]:
    for found in _charts(ctx):
        if not any(t.outcome is not None for t in found.transitions):
            continue
        for name, events in found.reached.items():
            handled = {t.event for t in found.transitions if t.source == name}
            elsewhere = {t.event for t in found.transitions if t.source != name}
            lost = [e for e in sorted((events or frozenset()) - handled)
                    if e == SUCCEEDED or e in elsewhere]
            if lost:
                state = found.states[name]
                said = " or ".join(f"'{e}'" for e in lost)
                yield Warning_(
                    "W003", f"{state.path} can end with {said}, which no transition of the "
                    f"statechart {found.skill.path} handles: the statechart then ends with "
                    "that event there, not with an outcome", state.where)


def never_fire(ctx: Context) -> Iterator[Warning_]:
    for found in _charts(ctx):
        for t in found.transitions:
            if t.source not in found.reached:
                why = f"its state '{t.source}' is never reached"
            elif t.shadowed:
                why = (f"an earlier transition of '{t.source}' on '{t.event}' is taken "
                       "instead")
            else:
                events = found.reached[t.source]
                if events is None or t.event in events:
                    continue
                raised = ", ".join(sorted(events)) or "nothing: it never ends"
                why = f"'{t.source}' never ends with '{t.event}' (it ends with {raised})"
            yield Warning_("W004", f"{t.param.path} (on '{t.event}') can never fire: {why}",
                           _event_where(t.param))


def _event_where(t: Parameter) -> str | None:
    """The line of the transition's event, where written; else the transition's."""
    return (value_where(t["event"]) if "event" in t else None) or t.where

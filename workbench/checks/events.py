"""Which events a skill can end with, read from its parameters (DESIGN §7).

`ending_events(skill)` follows the coordination rules without running anything:

- a monitor raises what its class's `Monitor.events` says: its ``event``
  (undefined: the class's default, ``succeeded`` for most, ``threshold_reached``
  for a threshold monitor, ``next`` for a frame-list monitor) and any other
  event it names in a member ``*_event`` (a frame list's ``done_event``, default
  ``done``; a gripper's ``missed_event`` only with its ``min_opening``);
- a plain skill ends with its monitors' events;
- a sequence reaches a sub-skill only when every one before it can end with
  ``succeeded``; it ends with any other event of a sub-skill it reaches, and
  with ``succeeded`` once the last one can (at once when it holds none);
- a concurrency ends with any event of any of its sub-skills;
- a statechart starts at ``initial`` (default: its first state); a state's
  event with a transition leads to its target (or ends the statechart with
  the transition's ``outcome``), one without ends the statechart with that
  event; a statechart without states ends with ``succeeded`` at once;
- a composite's own monitors end it too.

A solver's ``error`` is left out: it is no designed end. A skill of a class
this module does not know (a user's own `Skill`) gives None: anything.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..components.base import Monitor
from ..coordination.events import SUCCEEDED
from ..errors import WorkbenchError
from ..model import Parameter

Events = frozenset[str] | None
"""The events a skill can end with; None: not known (a class of its own)."""

_KINDS = ("statechart_skill", "sequence_skill", "concurrency_skill")


def kind(skill: Parameter) -> str | None:
    """``statechart_skill``, ``sequence_skill``, ``concurrency_skill``, ``skill``
    (plain) or None (an implementation of its own)."""
    for k in _KINDS:
        if skill.is_a(k):
            return k if _implemented_by(skill, k) else None
    return "skill" if _implemented_by(skill, "skill") else None


def _implemented_by(skill: Parameter, prototype: str) -> bool:
    """Whether the skill keeps `prototype`'s implementation (not a class of its own)."""
    own = _python_class(skill)
    base = _python_class(skill.library[prototype])  # type: ignore[index]
    return own == base


def _python_class(param: Parameter) -> tuple[str, str] | None:
    from ..instantiate import python_implementation

    found = python_implementation(param)
    return None if found is None else (found[0], found[1])


def monitor_events(monitor: Parameter) -> list[str]:
    """The events a monitor can raise, in order (its ``event`` first), as its class's
    `Monitor.events` reads them from the monitor's plain values (a class that is not
    a `Monitor`, or cannot be imported: `Monitor`'s reading)."""
    values = {child.id: child.value for child in monitor
              if child.id is not None and child.kind not in _COMPOSITE}
    return _monitor_class(monitor).events(values)


_COMPOSITE = ("dictionary", "list", "nested")


def _monitor_class(monitor: Parameter) -> type[Monitor]:
    from ..instantiate import implementation_class

    try:
        found = implementation_class(monitor)
    except WorkbenchError:  # not allowed or not importable: an error of its own
        return Monitor
    return found if isinstance(found, type) and issubclass(found, Monitor) else Monitor


@dataclass
class Transition:
    """A statechart's transition, where it was written and whether it is the one taken."""

    param: Parameter
    source: str
    event: str
    target: str | None
    outcome: str | None
    shadowed: bool = False
    """An earlier transition of the same state and event is taken instead."""


@dataclass
class Chart:
    """A statechart read from its parameters: states, transitions, where it can go."""

    skill: Parameter
    states: dict[str, Parameter]
    initial: str | None
    transitions: list[Transition] = field(default_factory=list)
    reached: dict[str, Events] = field(default_factory=dict)
    """The states it can reach, with the events each can end with."""


def _value(param: Parameter, key: str) -> str | None:
    return param[key].value if key in param else None


def chart(skill: Parameter, cache: dict[str, Events]) -> Chart:
    """The statechart's states and transitions, and the states it reaches."""
    states = {k.id: k for k in skill["skills"] if k.id is not None}
    first = next(iter(skill["skills"]), None)
    initial = _value(skill, "initial") or (first.id if first is not None else None)
    found = Chart(skill, states, initial)
    taken: set[tuple[str, str]] = set()

    def add(source: str, t: Parameter) -> None:
        event = _value(t, "event") or SUCCEEDED
        found.transitions.append(Transition(t, source, event, _value(t, "target"),
                                            _value(t, "outcome"), (source, event) in taken))
        taken.add((source, event))

    for name, state in states.items():  # a state's own transitions come first
        for t in state["transitions"]:
            add(name, t)
    for t in skill["transitions"]:
        source = _value(t, "source")
        if source in states:
            add(source, t)
    todo = [initial] if initial in states else []
    while todo:
        name = todo.pop()
        if name in found.reached:
            continue
        events = ending_events(states[name], cache)
        found.reached[name] = events
        for t in found.transitions:
            if (t.source == name and not t.shadowed and t.target in states
                    and (events is None or t.event in events)):
                todo.append(t.target)
    return found


def ending_events(skill: Parameter, cache: dict[str, Events] | None = None) -> Events:
    """The events `skill` can end with (see the module doc); `cache` by path."""
    cache = {} if cache is None else cache
    if skill.path in cache:
        return cache[skill.path]
    cache[skill.path] = frozenset()  # a skill inside itself ends only by other ways
    result = _ending_events(skill, cache)
    cache[skill.path] = result
    return result


def _ending_events(skill: Parameter, cache: dict[str, Events]) -> Events:
    what = kind(skill)
    if what is None:
        return None
    out: set[str] = set()
    for monitor in skill["monitors"]:
        out.update(monitor_events(monitor))
    subs = list(skill["skills"])
    if what == "sequence_skill":
        for sub in subs:
            events = ending_events(sub, cache)
            if events is None:
                return None
            out |= events - {SUCCEEDED}
            if SUCCEEDED not in events:
                return frozenset(out)
        out.add(SUCCEEDED)
    elif what == "concurrency_skill":
        for sub in subs:
            events = ending_events(sub, cache)
            if events is None:
                return None
            out |= events
    elif what == "statechart_skill":
        found = chart(skill, cache)
        if not found.states:
            out.add(SUCCEEDED)
        for name, events in found.reached.items():
            if events is None:
                return None
            handled = {t.event: t for t in found.transitions
                       if t.source == name and not t.shadowed}
            for event in events:
                t = handled.get(event)
                if t is None:
                    out.add(event)
                elif t.outcome is not None and t.target is None:
                    out.add(t.outcome)
    return frozenset(out)

"""The statechart semantics of a skill tree, and the code that applies them (DESIGN §7).

Skills are the states of a hierarchical statechart; monitors raise its
events. This module decides which events a control cycle raises and how they
are processed; the control loop (`workbench.execution.control_loop`) calls
`raised_events` after the skills are evaluated and `process_events` after
the command is sent. The rules, sismic-style:

1. **Which events.** Monitors are checked in pre-order over the active
   skills: a skill's own monitors before those of its active sub-skills,
   sub-skills in their order. A skill raises at most one event a cycle: its
   first monitor whose condition holds (`Skill.raised`). An empty sequence,
   and a statechart without a current state, raise ``succeeded``
   (`events.SUCCEEDED`). A solver failure raises ``error`` (`events.ERROR`)
   in the highest-priority active skill, instead of the cycle's other events.
2. **Run-to-completion, one after another.** The cycle's events are processed
   in the order they were raised, each to completion -- every skill it stops
   stopped, every skill it starts started -- before the next one is looked at
   (`process_events`).
3. **Stale events are dropped.** An event whose skill was stopped, or stopped
   and started again, by an earlier event of the same cycle is not processed
   (`Raised.stale`); it is not recorded either.
4. **How an event leaves a state.** An event goes up from the skill that
   raised it (`dispatch`): its parent's `on_child_event` either handles it --
   a sequence starts its next sub-skill on ``succeeded``, a statechart takes
   a transition to a target state -- or ends the parent with an event (the
   same one, or a statechart's ``outcome``), which goes on to the
   grandparent. An event that ends the root skill is the run's final event:
   the root stops (its active sub-skills first, then monitors, then scripts)
   and no later event of the cycle is processed.
5. **Transitions.** A statechart looks for a state's transition in the
   state's own ``transitions`` first, then in its own ``transitions`` whose
   ``source`` names the state (`workbench.coordination.statechart`); an
   undefined ``event`` means ``succeeded``; an unhandled event ends the
   statechart with that event. A concurrency ends with the first event raised
   inside it (`workbench.coordination.concurrency`); a sequence with any
   event but ``succeeded`` (`workbench.coordination.sequence`).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, NamedTuple

from .cycle import Cycle
from .skill import Skill


class Raised(NamedTuple):
    """An event raised by a skill in a cycle, and which start of the skill raised it."""

    skill: Skill
    event: str
    starts: int
    origin: Any = None
    """What raised it: the skill's monitor, the failed solve, or None (the skill itself)."""

    @classmethod
    def by(cls, skill: Skill, event: str, origin: Any = None) -> Raised:
        """`event`, raised now by `skill` (as it runs now)."""
        return cls(skill, event, skill.starts, origin)

    def stale(self) -> bool:
        """Whether the skill no longer runs as it did when it raised the event (rule 3)."""
        if self.skill.starts != self.starts:
            return True
        s: Skill | None = self.skill
        while s is not None:
            if not s.active:
                return True
            s = s.parent
        return False


def raised_events(root: Skill, cycle: Cycle) -> list[Raised]:
    """The events the active skills raise in this cycle, in pre-order (rule 1)."""
    found: list[Raised] = []
    _collect(root, cycle, found)
    return found


def _collect(skill: Skill, cycle: Cycle, found: list[Raised]) -> None:
    skill.raised_by = None
    event = skill.raised(cycle)
    if event is not None:
        found.append(Raised(skill, event, skill.starts, skill.raised_by))
    for child in skill.active_children():
        _collect(child, cycle, found)


def dispatch(source: Skill, event: str, cycle: Cycle) -> str | None:
    """Process one event run-to-completion: up from the skill that raised it (rule 4).

    Returns the event the root skill ends with, or None when some skill
    handled it (a sequence went on, a statechart took a transition).
    """
    child, parent = source, source.parent
    while parent is not None:
        result = parent.on_child_event(child, event, cycle)
        if result is None:
            return None
        event = result
        child, parent = parent, parent.parent
    return event


def process_events(root: Skill, raised: list[Raised], cycle: Cycle,
                   on_event: Callable[[Raised], None] | None = None) -> str | None:
    """Process a cycle's events one after another (rules 2-4).

    `on_event` is told of each event before it is processed (stale ones are
    not). Returns the event the root ended with -- the root is stopped then --
    or None while it runs. An exception of a skill's start or stop propagates
    (the control loop ends the run with ``error``).
    """
    for r in raised:
        if r.stale():
            continue
        if on_event is not None:
            on_event(r)
        final = dispatch(r.skill, r.event, cycle)
        if final is not None:
            root.stop(cycle)
            return final
    return None

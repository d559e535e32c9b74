"""``sequence_skill``: sub-skills one after another (DESIGN §7).

Each ``succeeded`` starts the next; the last ``succeeded`` is the sequence's
``succeeded``; any other event ends the sequence with that event. An empty
sequence succeeds in its first cycle.
"""

from __future__ import annotations

from .composite import CompositeSkill
from .cycle import Cycle
from .events import SUCCEEDED
from .skill import Skill


class SequenceSkill(CompositeSkill):
    current: int = 0

    def start(self, cycle: Cycle) -> None:
        super().start(cycle)
        self.current = 0
        if self.children:
            self.children[0].start(cycle)

    def active_children(self) -> list[Skill]:
        if self.active and 0 <= self.current < len(self.children):
            return [self.children[self.current]]
        return []

    def raised(self, cycle: Cycle) -> str | None:
        if not self.children:
            return SUCCEEDED
        return super().raised(cycle)

    def on_child_event(self, child: Skill, event: str, cycle: Cycle) -> str | None:
        if event != SUCCEEDED:
            return event
        child.stop(cycle)
        self.current += 1
        if self.current >= len(self.children):
            return SUCCEEDED
        self.children[self.current].start(cycle)
        return None

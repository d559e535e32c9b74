"""``statechart_skill``: sub-skills are states (DESIGN §7).

The state named by ``initial`` (default: the first sub-skill) starts. A
``transition`` maps a state's event to the next state (``target``, a
sibling's id) or to the statechart's own event (``outcome``). Transitions are
found in the state's own ``transitions`` list, and in the statechart's
``transitions`` list where ``source`` names the state (checked in that
order: the first one for a (state, event) is taken). An unhandled event ends
the statechart with that event. Re-entering a state starts it afresh. How
an event reaches the statechart is `workbench.coordination.interpreter`'s.

The transitions are checked, and the table of those taken is made, when the
spec is built (`check_spec`): an unknown state, a transition with both or
neither of target and outcome, a statechart transition without a source is
an error at the transition's file:line.
"""

from __future__ import annotations

from dataclasses import replace

from ..errors import WorkbenchError
from .composite import CompositeSkill
from .cycle import Cycle
from .events import SUCCEEDED
from .skill import BuildContext, Skill, SkillSpec, TransitionSpec


class StatechartSkill(CompositeSkill):
    current: Skill | None = None

    @classmethod
    def check_spec(cls, spec: SkillSpec) -> SkillSpec:
        states = [k.id for k in spec.children if k.id is not None]
        table: dict[tuple[str, str], TransitionSpec] = {}

        def add(state: str, t: TransitionSpec) -> None:
            if (t.target is None) == (t.outcome is None):
                raise WorkbenchError(f"{t.path}: give exactly one of target and outcome",
                                     t.where)
            if t.target is not None and t.target not in states:
                raise WorkbenchError(f"{t.path}: unknown target state '{t.target}' (states: "
                                     f"{', '.join(states)})", t.where)
            table.setdefault((state, t.event), replace(t, source=state))

        for kid in spec.children:
            for t in kid.transitions:
                add(kid.id or kid.label, t)
        for t in spec.transitions:
            if not t.source:
                raise WorkbenchError(f"{t.path}: a statechart's transition needs a source",
                                     t.where)
            if t.source not in states:
                raise WorkbenchError(f"{t.path}: unknown source state '{t.source}' (states: "
                                     f"{', '.join(states)})", t.where)
            if (t.source, t.event) not in table:  # the state's own transition comes first
                add(t.source, t)
        if spec.initial is not None and spec.initial not in states:
            raise WorkbenchError(f"{spec.path}: unknown initial state '{spec.initial}'",
                                 spec.initial_where)
        return replace(spec, table=tuple(table.values()))

    def __init__(self, spec: SkillSpec, build: BuildContext, parent: Skill | None = None) -> None:
        super().__init__(spec, build, parent)
        self.states = {k.id: k for k in self.children if k.id is not None}
        self.table = {(t.source, t.event): (t.target, t.outcome, t) for t in spec.table}
        """(state, event) → (target, outcome, transition)."""
        self.initial = (self.states[spec.initial] if spec.initial
                        else (self.children[0] if self.children else None))

    def start(self, cycle: Cycle) -> None:
        super().start(cycle)
        self.current = self.initial
        if self.current is not None:
            self.current.start(cycle)

    def active_children(self) -> list[Skill]:
        return [self.current] if self.active and self.current is not None else []

    def raised(self, cycle: Cycle) -> str | None:
        if self.current is None:
            return SUCCEEDED
        return super().raised(cycle)

    def on_child_event(self, child: Skill, event: str, cycle: Cycle) -> str | None:
        key = (child.id or child.label, event)
        if key not in self.table:
            return event
        target, outcome, _t = self.table[key]
        child.stop(cycle)
        if outcome is not None:
            self.current = None
            return outcome
        self.current = self.states[str(target)]
        self.current.start(cycle)
        return None

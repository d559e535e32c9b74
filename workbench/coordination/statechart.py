"""``statechart_skill``: sub-skills are states (DESIGN §7).

The state named by ``initial`` (default: the first sub-skill) starts. A
``transition`` maps a state's event to the next state (``target``, a
sibling's id) or to the statechart's own event (``outcome``). Transitions are
found in the state's own ``transitions`` list, and in the statechart's
``transitions`` list where ``source`` names the state (checked in that
order). An unhandled event ends the statechart with that event. Re-entering a
state starts it afresh.
"""

from __future__ import annotations

from ..errors import WorkbenchError
from ..model import Parameter
from .composite import CompositeSkill
from .cycle import Cycle
from .skill import Skill


class StatechartSkill(CompositeSkill):
    current: Skill | None = None

    def _build_children(self) -> list[Skill]:
        kids = super()._build_children()
        self.states = {k.param.id: k for k in kids if k.param.id is not None}
        self.table: dict[tuple[str, str], tuple[str | None, str | None, Parameter]] = {}
        for kid in kids:
            for t in kid.param["transitions"]:
                self._add(kid, t)
        for t in self.param["transitions"]:
            source = t["source"].value
            if not source:
                raise WorkbenchError(f"{t.path}: a statechart's transition needs a source",
                                     t.where)
            if source not in self.states:
                raise WorkbenchError(f"{t.path}: unknown source state '{source}' (states: "
                                     f"{', '.join(self.states)})", t.where)
            key = (source, t["event"].value or "succeeded")
            if key not in self.table:
                self._add(self.states[source], t)
        initial = self.param["initial"].value
        if initial is not None and initial not in self.states:
            raise WorkbenchError(f"{self.path}: unknown initial state '{initial}'",
                                 self.param["initial"].where)
        self.initial = self.states[initial] if initial else (kids[0] if kids else None)
        return kids

    def _add(self, state: Skill, t: Parameter) -> None:
        event = t["event"].value or "succeeded"
        target, outcome = t["target"].value, t["outcome"].value
        if (target is None) == (outcome is None):
            raise WorkbenchError(f"{t.path}: give exactly one of target and outcome", t.where)
        if target is not None and target not in self.states:
            raise WorkbenchError(f"{t.path}: unknown target state '{target}' (states: "
                                 f"{', '.join(self.states)})", t.where)
        key = (state.param.id or state.label, event)
        self.table.setdefault(key, (target, outcome, t))

    def start(self, cycle: Cycle) -> None:
        super().start(cycle)
        self.current = self.initial
        if self.current is not None:
            self.current.start(cycle)

    def active_children(self) -> list[Skill]:
        return [self.current] if self.active and self.current is not None else []

    def check(self, cycle: Cycle) -> list[tuple[Skill, str]]:
        if self.current is None:
            return [(self, "succeeded")]
        return super().check(cycle)

    def on_child_event(self, child: Skill, event: str, cycle: Cycle) -> str | None:
        key = (child.param.id or child.label, event)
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

"""A composite skill as a statechart to draw: states, their transitions, their outcomes.

Read from the parameters alone (no robot, no scene), with the semantics of
`workbench.coordination`:

- a **sequence** starts its first sub-skill; each ``succeeded`` starts the
  next one (its implicit transitions), the last one's is the sequence's
  ``succeeded``; any other event ends the sequence with that event (an empty
  sequence succeeds at once);
- a **concurrency** starts all its sub-skills at once (parallel regions); the
  first event raised inside ends it with that event;
- a **statechart** starts its ``initial`` state (default: the first); its
  transitions are the table `StatechartSkill.check_spec` makes (a state's own
  transitions first, then the statechart's by ``source``; checked there, so
  an unknown target is the same error at the same line as for a run); an
  event a state raises that no transition handles ends the statechart with
  it (drawn as an implicit transition).

What a plain skill ends with is what its monitors raise: each monitor's
``event`` (undefined: ``succeeded``) and its other ``*_event`` members (a
gripper monitor's ``missed_event`` only when its ``min_opening`` is given,
the only case it is raised). A composite's own monitors add their events to
its outcomes. ``error`` (a solver failure, anywhere) is left out: every state
could end with it.

State paths are those `Skill.active_path` reports (``Session.active``,
``trace.path``): labels joined by ``/``, a label being the skill's id (or
``prototype[i]`` for a sub-skill without one; the prototype at the root).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, cast

from ..checks.events import monitor_events
from ..coordination.concurrency import ConcurrencySkill
from ..coordination.events import SUCCEEDED
from ..coordination.sequence import SequenceSkill
from ..coordination.skill import Skill, SkillSpec, TransitionSpec
from ..coordination.statechart import StatechartSkill
from ..errors import WorkbenchError
from ..instantiate import implementation_class
from ..model import Parameter

SEQUENCE, CONCURRENCY, STATECHART, SKILL = "sequence", "concurrency", "statechart", "skill"
_KINDS = ((StatechartSkill, STATECHART), (ConcurrencySkill, CONCURRENCY),
          (SequenceSkill, SEQUENCE))


@dataclass(frozen=True)
class Edge:
    """A transition between two sub-states of one composite, or to its outcome."""

    source: str
    """The path of the state it leaves."""
    event: str
    target: str | None
    """The path of the sibling state it enters; None when it ends the composite."""
    outcome: str | None
    """The event the composite then ends with (one of its outcomes)."""
    implicit: bool
    """Not written as a transition: a sequence's chain, an event a statechart leaves
    unhandled, a concurrency's first event."""


@dataclass(frozen=True)
class State:
    """A skill as a state: a plain skill, or a composite holding its sub-states."""

    path: str
    label: str
    prototype: str
    kind: str
    """``skill``, ``sequence``, ``concurrency``, ``statechart`` (or another composite
    class's name)."""
    where: str | None
    children: tuple[State, ...] = ()
    initial: tuple[str, ...] = ()
    """The sub-states started on entry (all of a concurrency's)."""
    edges: tuple[Edge, ...] = ()
    outcomes: tuple[str, ...] = ()
    """The events this state can end with: a composite's final states."""
    own_events: tuple[str, ...] = field(default=())
    """What its own monitors raise."""

    @property
    def composite(self) -> bool:
        return self.kind != SKILL

    def walk(self) -> list[State]:
        """This state and every state inside it, in pre-order."""
        out = [self]
        for child in self.children:
            out.extend(child.walk())
        return out


def kind_of(param: Parameter) -> str | None:
    """``sequence``, ``concurrency``, ``statechart`` (or a composite class's name),
    ``skill`` for a plain skill, None for a parameter that is no skill."""
    klass = implementation_class(param)
    if not (isinstance(klass, type) and issubclass(klass, Skill)):
        return None
    if not klass.holds_sub_skills:
        return SKILL
    for base, name in _KINDS:
        if issubclass(klass, base):
            return name
    return klass.__name__


def chart(param: Parameter) -> State:
    """The statechart of a skill parameter (any skill; `kind_of` says which)."""
    return _state(param, param.id or str(param.prototype), "")


def _state(param: Parameter, label: str, parent: str) -> State:
    kind = kind_of(param)
    if kind is None:
        raise WorkbenchError(f"{param.path} ({param.prototype}) is not a skill", param.where)
    path = f"{parent}/{label}" if parent else label
    own = _monitor_events(param)
    subs = list(param["skills"]) if kind != SKILL else []
    kids = tuple(_state(p, p.id or f"{p.prototype}[{i}]", path) for i, p in enumerate(subs))
    if kind == SEQUENCE:
        edges, initial = _sequence(kids), kids[:1]
    elif kind == CONCURRENCY:
        edges, initial = _concurrency(kids), kids
    elif kind == STATECHART:
        edges, initial = _statechart(param, kids)
    else:  # a plain skill, or a composite of a kind not drawn: its sub-states alone
        edges, initial = (), kids[:1]
    empty = (SUCCEEDED,) if not kids and kind in (SEQUENCE, STATECHART) else ()
    outcomes = _unique([*own, *empty, *(e.outcome for e in edges if e.outcome is not None)])
    return State(path, label, str(param.prototype), kind, param.where, kids,
                 tuple(k.path for k in initial), edges, outcomes, own)


def _sequence(kids: tuple[State, ...]) -> tuple[Edge, ...]:
    out: list[Edge] = []
    for i, kid in enumerate(kids):
        for event in kid.outcomes:
            if event == SUCCEEDED and i + 1 < len(kids):
                out.append(Edge(kid.path, event, kids[i + 1].path, None, True))
            else:
                out.append(Edge(kid.path, event, None, event, True))
    return tuple(out)


def _concurrency(kids: tuple[State, ...]) -> tuple[Edge, ...]:
    return tuple(Edge(k.path, e, None, e, True) for k in kids for e in k.outcomes)


def _statechart(param: Parameter, kids: tuple[State, ...]
                ) -> tuple[tuple[Edge, ...], tuple[State, ...]]:
    subs = list(param["skills"])
    spec = StatechartSkill.check_spec(_table_spec(param, kids, subs))
    by_name = {k.label: k for k in kids}
    table = {(t.source, t.event): t for t in spec.table}
    out: list[Edge] = []
    for kid in kids:
        for t in spec.table:  # the transitions the user wrote, in the table's order
            if t.source == kid.label:
                target = by_name[t.target].path if t.target is not None else None
                out.append(Edge(kid.path, t.event, target, t.outcome, False))
        for event in kid.outcomes:  # unhandled: ends the statechart with the event
            if (kid.label, event) not in table:
                out.append(Edge(kid.path, event, None, event, True))
    initial = by_name.get(spec.initial) if spec.initial is not None else None
    return tuple(out), ((initial,) if initial is not None else kids[:1])


def _table_spec(param: Parameter, kids: tuple[State, ...], subs: list[Parameter]) -> SkillSpec:
    """Just what `StatechartSkill.check_spec` reads: ids, labels, transitions, initial.
    The spec is never built into a skill, so it needs no implementation or robot."""
    nothing = cast(Any, None)

    def spec(p: Parameter, label: str, path: str, children: tuple[SkillSpec, ...] = ()
             ) -> SkillSpec:
        return SkillSpec(nothing, p.id, label, path, p.where, nothing, children=children,
                         transitions=tuple(_transition(t) for t in p["transitions"]))

    children = tuple(spec(p, k.label, p.path) for p, k in zip(subs, kids, strict=True))
    root = spec(param, param.id or str(param.prototype), param.path, children)
    initial = param["initial"] if "initial" in param else None
    return SkillSpec(nothing, root.id, root.label, root.path, root.where, nothing,
                     children=children, transitions=root.transitions,
                     initial=initial.value if initial is not None else None,
                     initial_where=initial.where if initial is not None else None)


def _transition(t: Parameter) -> TransitionSpec:
    def value(key: str) -> Any:
        return t[key].value if key in t else None

    return TransitionSpec(value("source"), value("event") or SUCCEEDED, value("target"),
                          value("outcome"), t.path, t.where)


def _monitor_events(param: Parameter) -> tuple[str, ...]:
    out: list[str] = []
    for monitor in param["monitors"]:
        out.extend(monitor_events(monitor))
    return _unique(out)


def _unique(items: list[Any]) -> tuple[Any, ...]:
    return tuple(dict.fromkeys(items))

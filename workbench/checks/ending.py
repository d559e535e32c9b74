"""W002: a skill that can never end, read with `events.ending_events`.

Checked for a top-level skill that could run as it is (no required value
left undefined: a template waits for its clones) and that is no template (no
definition uses it as its prototype, and it is not one of the library's core
and skill library): a skill made to run beside others, as ``hold_pose`` in a
concurrency, is a prototype; its clones are checked where they are given.
The warning is placed at what stops it: the plain skill without a monitor
that a sequence waits for, or the concurrency or statechart none of whose
ways out can happen.
"""

from __future__ import annotations

from collections.abc import Iterator

from ..model import Parameter
from .context import Context, Warning_
from .events import chart, ending_events, kind


def check(ctx: Context) -> Iterator[Warning_]:
    for skill in ctx.skills():
        if ctx.template(str(skill.id)) or ctx.missing(skill):
            continue
        if ending_events(skill, ctx.events) != frozenset():
            continue
        culprit, why = _culprit(skill, ctx)
        yield Warning_("W002", f"{skill.id} can never end: {culprit.path} {why}",
                       culprit.where)


def _culprit(skill: Parameter, ctx: Context) -> tuple[Parameter, str]:
    """The sub-skill that keeps a never-ending `skill` from ending, and why."""
    what = kind(skill)
    if what == "sequence_skill":
        # the first sub-skill that never ends: those before it can only succeed, or the
        # sequence would end with their other events
        for sub in skill["skills"]:
            if ending_events(sub, ctx.events) == frozenset():
                inner, why = _culprit(sub, ctx)
                return inner, why + f" (the sequence {skill.path} waits for it)"
    if what == "concurrency_skill":
        names = ", ".join(str(s.id or s.prototype) for s in skill["skills"]) or "none"
        return skill, f"has no monitor, and none of its sub-skills ({names}) ever ends"
    if what == "statechart_skill":
        found = chart(skill, ctx.events)
        if not found.reached:
            return skill, f"never reaches a state (initial '{found.initial}')"
        return skill, ("has no monitor, and no state it reaches ends with an event that "
                       "leads out (an outcome, or an event no transition handles)")
    return skill, "has no monitor, so nothing raises an event that ends it"

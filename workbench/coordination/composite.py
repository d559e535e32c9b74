"""What the three composite skills share: sub-skills (the spec's ``children``)."""

from __future__ import annotations

from .skill import Skill


class CompositeSkill(Skill):
    """A skill with sub-skills; subclasses decide which are active and what events do."""

    holds_sub_skills = True

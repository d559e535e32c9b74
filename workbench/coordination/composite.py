"""What the three composite skills share: sub-skills built from the ``skills`` list."""

from __future__ import annotations

from .skill import Skill, build_skill


class CompositeSkill(Skill):
    """A skill with sub-skills; subclasses decide which are active and what events do."""

    def _build_children(self) -> list[Skill]:
        kids: list[Skill] = []
        for i, p in enumerate(self.param["skills"]):
            kid = build_skill(p, self.build, self)
            if p.id is None:
                kid.label = f"{p.prototype}[{i}]"
            kids.append(kid)
        return kids

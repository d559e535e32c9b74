"""``concurrency_skill``: all sub-skills at once, prioritized by order (DESIGN §7).

Their tasks are solved together, strictly prioritized in the depth-first order
of the sub-skills; the first event raised inside ends the concurrency with
that event. Sub-skills that run at once may not make the same temporary
frame (checked when the spec is built).
"""

from __future__ import annotations

from ..errors import WorkbenchError
from .composite import CompositeSkill
from .cycle import Cycle
from .skill import Skill, SkillSpec


class ConcurrencySkill(CompositeSkill):
    @classmethod
    def check_spec(cls, spec: SkillSpec) -> SkillSpec:
        made: dict[str, str] = {}
        for kid in spec.children:  # they all start at once: one frame name, one maker
            for frame, maker in kid.made_frames().items():
                if frame in made:
                    raise WorkbenchError(
                        f"{spec.path}: {made[frame]} and {maker} run at once and both make "
                        f"the temporary frame '{frame}'; give one of them another name",
                        kid.where)
                made[frame] = maker
        return spec

    def start(self, cycle: Cycle) -> None:
        super().start(cycle)
        for child in self.children:
            child.start(cycle)

    def active_children(self) -> list[Skill]:
        return list(self.children) if self.active else []

    def on_child_event(self, child: Skill, event: str, cycle: Cycle) -> str | None:
        return event

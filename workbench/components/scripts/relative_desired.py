"""``relative_desired_script``: a skill's desired values counted from where it started."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from ..base import Script, problem

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle
    from ...coordination.skill import SkillScope
    from ...model import Parameter


class RelativeDesiredScript(Script):
    """At start, adds the value each task coordinate of its skill has then to the
    task's desired value (as the parameters state it): ``relative_ptp``'s joint
    offsets, a helix's radius and orientation held as they were. Force-controlled
    coordinates keep their desired force."""

    @classmethod
    def specify(cls, param: Parameter, skill: SkillScope) -> dict[str, Any]:
        if not skill.tasks or not skill.loops:
            raise problem(param, f"{skill.path} has no task to make relative")
        return {}

    def start(self, cycle: Cycle) -> None:
        skill = self.skill
        loop = skill.loops[0]
        # the loop is attached after the scripts start (a script may make its frames)
        values = loop.attach().evaluate().values
        names = list(loop.coordinates)
        for task, spec in zip(skill.tasks, skill.spec.tasks, strict=True):
            desired = np.asarray(spec.desired, dtype=float) + values[
                [names.index(c) for c in task.coordinates]]
            forces = task._force_rows  # desired forces are not positions
            desired[forces] = np.asarray(spec.desired, dtype=float)[forces]
            task.set_desired(desired)

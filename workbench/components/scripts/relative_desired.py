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
        # per task, the coordinates whose desired value is a force, not a position
        forces = [sorted({c for controller in task.controllers
                          if controller.implementation.load().quantity == "force"
                          for c in controller.coordinates}) for task in skill.tasks]
        return {"forces": forces}

    def __init__(self, forces: list[list[str]]) -> None:
        self.forces = forces
        self._start = np.zeros(0)
        self._made: list[int] = []

    def start(self, cycle: Cycle) -> None:
        loop = self.skill.loops[0]
        # the loop is attached after the scripts start (a script may make its frames)
        self._start = np.array(loop.attach().evaluate().values)
        self._relative()

    def step(self, cycle: Cycle) -> None:
        # an edit while the skill runs builds new tasks with the stated (absolute) values:
        # counted from the start again (they were used once, this cycle, as stated)
        if [id(t) for t in self.skill.tasks] != self._made:
            self._relative()

    def _relative(self) -> None:
        skill = self.skill
        names = list(skill.loops[0].coordinates)
        values = self._start
        self._made = [id(t) for t in skill.tasks]
        for task, spec, forces in zip(skill.tasks, skill.spec.tasks, self.forces, strict=True):
            stated = np.asarray(spec.desired, dtype=float)
            desired = stated + values[[names.index(c) for c in task.coordinates]]
            kept = [i for i, c in enumerate(task.coordinates) if c in forces]
            desired[kept] = stated[kept]
            task.set_desired(desired)

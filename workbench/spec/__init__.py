"""The build layer: parameters -> a plain, checked spec -> runtime objects, once.

The paper instantiates the elements of the model for execution (section
III.C); the workbench does it in two steps, so that every check happens once,
at the parameter's file:line, before any run, and so that what a run needs
can go to a worker process or a viewer:

1. **spec** (this package): `skill_spec(lib["peg_in_hole"], robot, tree)`
   reads a skill parameter and its sub-skills into a `SkillSpec` -- chains,
   loops (`LoopSpec`), tasks (`TaskSpec`) with their controllers
   (`ControllerSpec`), monitors and scripts (`ComponentSpec`), transitions
   (`TransitionSpec`) -- as plain values with each element's path and
   file:line, plus the robot's description (`RobotDescription`). Everything
   is checked here (skills.py, loops.py, tasks.py). The spec pickles.
2. **runtime**: `workbench.coordination.build_skill(spec, BuildContext(tree,
   spec.robot))` builds the skills, their loops, tasks, controllers,
   monitors and scripts from the spec alone, without checking again; the
   control loop (`workbench.execution.control_loop.ControlLoop`, or
   `ControlLoop.from_spec` in a worker) runs them. After an edit, the spec is
   made again from the parameters and the running skills take its loops
   and tasks (`Skill.refresh`).

Which class implements a parameter follows one rule
(`workbench.instantiate.python_implementation`: the last ``python`` entry).
"""

from ..control.controllers import ControllerSpec
from ..control.task import TaskSpec
from ..coordination.skill import ComponentSpec, SkillSpec, TransitionSpec
from ..kinematics.loop import LoopSpec
from .loops import chain_from_parameters, loop_from_parameters, loop_spec
from .skills import skill_spec
from .tasks import task_from_parameters, task_spec

__all__ = ["ComponentSpec", "ControllerSpec", "LoopSpec", "SkillSpec", "TaskSpec",
           "TransitionSpec", "chain_from_parameters", "loop_from_parameters", "loop_spec",
           "skill_spec", "task_from_parameters", "task_spec"]

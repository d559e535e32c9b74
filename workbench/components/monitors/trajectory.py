"""``trajectory_error_monitor``: a control-error monitor that waits for its skill's
trajectory to end.

While a ``trajectory_script`` moves the task's desired values along the
trajectory, the task errors are the distance to the trajectory (small all
the way); they say the target is reached only once the trajectory has
ended. So this monitor counts its ``samples`` only while no script of its
skill is `busy` (`workbench.components.base.Script.busy`); otherwise it is a
``control_error_monitor`` (its thresholds, its rule for list lengths).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from .control_error import ControlErrorMonitor

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle


class TrajectoryErrorMonitor(ControlErrorMonitor):
    """`ControlErrorMonitor` that judges only once its skill's scripts are done."""

    def check(self, cycle: Cycle) -> str | None:
        for script in self.skill.scripts:
            if script.busy:
                self._count = 0
                return None
        return super().check(cycle)

"""``tare_sensor_script``: zero the force/torque reading at the current load."""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..base import Script

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle


class TareSensorScript(Script):
    """At start, takes the current sensor reading as the zero of every later one
    (in the run: the wrench skills and monitors see is reading − tare)."""

    def start(self, cycle: Cycle) -> None:
        cycle.tare = cycle.state.wrench.copy()

"""A bound after a tracking task on the same coordinate: the skill's monitors read the
tracking task's error, not the bound's (zero inside its interval)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

import workbench as wb

SKILL = """<library>
  <clone id="rise_with_floor" prototype="lin_motion">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="axes">z</member>
    <member id="offsets">0.1</member>
    <member id="tasks">
      <clone id="floor" prototype="bound_task">
        <member id="coordinates">z</member>
        <member id="lower">0.02</member>
      </clone>
    </member>
  </clone>
</library>
"""


def test_a_motion_with_a_bound_after_its_task_ends_at_its_target_not_at_once(
        tmp_path: Path) -> None:
    path = tmp_path / "floor.xml"
    path.write_text(SKILL)
    lib = wb.load(path, library=True, robot="panda")
    result = wb.Session(lib).run("rise_with_floor", timeout=10)
    assert result.event == "succeeded", result.message
    grip = np.array(result.frames["grip_point"]["pos"])
    part = np.array(result.frames["component_1"]["pos"])
    assert abs((grip[2] - part[2]) - 0.1) < 0.0015  # the monitor's 1 mm, and more
    assert result.sim_time > 0.2  # it moved there (the bound's zero error ended it at once)

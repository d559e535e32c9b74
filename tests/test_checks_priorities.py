"""What W005 warns about, run: of two tasks of one skill on the same coordinate, the
first one wins (strict priorities) and the monitor reads the second one's error, so a
motion that arrives never ends."""

from __future__ import annotations

from pathlib import Path

import pytest

import workbench as wb
from workbench.cli import main

Z_TWICE = """<library>
  <clone id="z_twice" prototype="lin_motion">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="axes">z</member>
    <member id="offsets">0.1</member>
    <member id="tasks">
      <clone id="lower_z" prototype="task">
        <member id="coordinates">z</member>
        <member id="desired">0.05</member>
        <member id="controller_assignments">
          <clone id="position" prototype="controller_assignment">
            <member id="controller"><clone prototype="position_controller"/></member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>
</library>
"""


def test_two_tasks_on_z_in_one_skill_the_first_wins_and_the_monitor_waits_for_the_second(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    f = tmp_path / "z_twice.xml"
    f.write_text(Z_TWICE)
    assert main(["check", str(f)]) == 0
    assert f"{f}:8: warning: W005: tasks 'tracking_task' and 'lower_z' of z_twice " \
        "share its priority" in capsys.readouterr().err
    lib = wb.load(f, library=True, robot="panda")
    result = wb.Session(lib, scene="tabletop").run("z_twice", timeout=2.0)
    assert result.event is None and result.status == "timed out"
    tool, part = result.frames["grip_point"]["pos"], result.frames["component_1"]["pos"]
    assert tool[2] - part[2] == pytest.approx(0.1, abs=0.002)  # tracking_task's 0.1

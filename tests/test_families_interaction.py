"""push, user_confirm and log (skills/library/interaction.xml) on the simulated robot,
and one short clone per new family in a user's file."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import workbench as wb
from workbench.errors import WorkbenchError
from workbench.session import Session

SKILLS = """<library>
  <clone id="t_push_blocked" prototype="sequence_skill">
    <member id="skills">
      <clone id="above" prototype="lin_motion">
        <member id="tool">grip_point</member>
        <member id="target">component_2</member>
        <member id="offsets">0, 0, 0.01, 0, 0, 0</member>
      </clone>
      <clone id="push" prototype="push">
        <member id="tool">grip_point</member>
        <member id="target">component_2</member>
        <member id="force">-8</member>
      </clone>
    </member>
  </clone>
  <clone id="t_push_free" prototype="sequence_skill">
    <member id="skills">
      <clone id="above" prototype="lin_motion">
        <member id="tool">grip_point</member>
        <member id="target">component_2</member>
        <member id="offsets">0, 0, 0.05, 0, 0, 0</member>
      </clone>
      <clone id="push" prototype="push">
        <member id="tool">grip_point</member>
        <member id="target">component_2</member>
        <member id="distance">0.01</member>
      </clone>
    </member>
  </clone>
  <clone id="t_confirm" prototype="user_confirm"/>
  <clone id="t_confirm_late" prototype="user_confirm">
    <member id="timeout">0.5</member>
  </clone>
  <clone id="t_log" prototype="concurrency_skill">
    <clone id="file" prototype="string"/>
    <member id="skills">
      <clone id="down" prototype="relative_lin">
        <member id="tool">grip_point</member>
        <member id="offsets">0, 0, -0.03, 0, 0, 0</member>
      </clone>
      <clone id="log" prototype="log">
        <member id="tool">grip_point</member>
        <member id="file" reference_id="file"/>
      </clone>
    </member>
  </clone>
</library>
"""

# One clone per family, as short as a user writes it: each runs as it is.
USER = """<library>
  <clone id="lower" prototype="partial_lin">
    <member id="tool">grip_point</member> <member id="target">component_2</member>
  </clone>
  <clone id="wrist" prototype="relative_ptp">
    <member id="offsets">0, 0, 0, 0, 0, 0, 0.2</member>
  </clone>
  <clone id="screw_path" prototype="helix">
    <member id="tool">grip_point</member> <member id="target">component_2</member>
  </clone>
  <clone id="go" prototype="user_confirm">
    <member id="timeout">0.2</member>
  </clone>
  <clone id="fence" prototype="bounded_lin">
    <member id="tool">grip_point</member> <member id="target">component_2</member>
  </clone>
  <clone id="posture" prototype="ptp_trajectory">
    <member id="positions">0, -0.6, 0, -2.2, 0, 1.6, 0.8</member>
  </clone>
</library>
"""


@pytest.fixture(scope="module")
def lib(tmp_path_factory: pytest.TempPathFactory) -> wb.Library:
    path = Path(tmp_path_factory.mktemp("families")) / "interaction_tests.xml"
    path.write_text(SKILLS)
    return wb.load(path, library=True, robot="panda")


def pose(p: dict[str, list[float]]) -> pin.SE3:
    w, x, y, z = p["quat"]
    return pin.SE3(pin.Quaternion(w, x, y, z).toRotationMatrix(), np.asarray(p["pos"]))


def height_above_table(result: wb.RunResult) -> float:
    """grip_point above component_2 (at the table's surface 15 mm below the fingertips)."""
    rel = pose(result.frames["component_2"]).inverse() * pose(result.frames["grip_point"])
    return float(rel.translation[2])


# ------------------------------------------------------------------ push

def test_push_against_the_table_ends_blocked_pressing_with_its_force(
        lib: wb.Library) -> None:
    s = Session(lib, scene="tabletop")
    result = s.run("t_push_blocked", timeout=15)
    assert result.event == "blocked", result.message
    assert result.trace.events[-1][1].endswith("push.skills.press")
    assert height_above_table(result) == pytest.approx(0.0, abs=0.001)   # fingertips down
    t = np.asarray(result.trace.time)
    fz = np.asarray(result.trace.wrench)[t > t[-1] - 0.3, 2]
    assert np.abs(fz).mean() == pytest.approx(8.0, abs=1.0)


def test_push_in_free_space_succeeds_after_its_distance(lib: wb.Library) -> None:
    s = Session(lib, scene="tabletop")
    result = s.run("t_push_free", timeout=15)
    assert result.event == "succeeded", result.message
    assert result.trace.events[-1][1].endswith("push.skills.travelled")
    pushing = np.array([p.startswith("t_push_free/push") for p in result.trace.path])
    q = np.asarray(result.trace.q)
    start, end = q[pushing][0], q[-1]
    s.tree.update(start)
    z0 = s.tree.pose("grip_point").translation[2]
    s.tree.update(end)
    z1 = s.tree.pose("grip_point").translation[2]
    assert z0 - z1 == pytest.approx(0.01, abs=0.001)          # down by its distance
    assert height_above_table(result) > 0.03                  # and nowhere near the table


# ------------------------------------------------------------------ user_confirm

def test_user_confirm_holds_the_robot_until_the_input_is_set(lib: wb.Library) -> None:
    s = Session(lib, scene="tabletop")
    s.start("t_confirm")
    s.step(250)                                               # a second: nobody pressed
    assert s.active == "t_confirm"
    q = np.asarray(s.runner.trace.q)  # type: ignore[union-attr]
    assert np.abs(q - q[0]).max() < 1e-3                      # standing still
    s.robot.world.set_input("user_confirm", True)             # the button
    result = s.resume(timeout=5)
    assert result.event == "succeeded", result.message
    assert result.sim_time == pytest.approx(1.0, abs=2 * s.robot.period + 1e-9)


def test_user_confirm_gives_up_after_its_timeout(lib: wb.Library) -> None:
    s = Session(lib, scene="tabletop")
    result = s.run("t_confirm_late", timeout=5)
    assert result.event == "not_confirmed", result.message
    assert result.sim_time == pytest.approx(0.5, abs=s.robot.period + 1e-9)


# ------------------------------------------------------------------ log

def test_log_records_the_tool_going_down_every_tenth_of_a_second(
        lib: wb.Library, tmp_path: Path) -> None:
    out = tmp_path / "down.csv"
    lib["t_log"]["file"].value = str(out)
    s = Session(lib, scene="tabletop")
    result = s.run("t_log", timeout=10)
    assert result.event == "succeeded", result.message
    rows = list(csv.reader(out.open()))
    assert rows[0] == ["time", "x", "y", "z", "fx", "fy", "fz"]
    table = np.array(rows[1:], dtype=float)
    assert np.diff(table[:, 0]) == pytest.approx(0.1, abs=1e-6)
    assert table[-1, 0] > result.sim_time - 0.1 - 1e-6         # till the skill stopped
    assert table[-1, 3] - table[0, 3] == pytest.approx(-0.03, abs=0.003)
    assert np.all(np.diff(table[:, 3]) < 0)                   # going down all the while
    lines = [line for line in s.runner.cycle.log if "t_log.skills.log:" in line]  # type: ignore[union-attr]
    assert len(lines) == len(table)
    assert lines[0].startswith("0.000: t_log.skills.log: x=")


def test_a_log_that_timed_out_has_its_rows_in_the_file_so_far(
        lib: wb.Library, tmp_path: Path) -> None:
    out = tmp_path / "forever.csv"
    lib["log"].clone("log_forever", tool="grip_point", file=str(out))
    result = Session(lib, scene="tabletop").run("log_forever", timeout=0.5)
    assert result.status == "timed out"
    rows = list(csv.reader(out.open()))
    assert rows[0] == ["time", "x", "y", "z", "fx", "fy", "fz"]
    assert len(rows) - 1 == pytest.approx(0.5 / 0.1, abs=1)  # a row every tenth of a second


def test_log_of_an_unknown_value_is_refused_at_its_line(tmp_path: Path) -> None:
    path = tmp_path / "bad_log.xml"
    path.write_text("""<library>
  <clone id="bad" prototype="log">
    <member id="tool">grip_point</member>
    <member id="values">z, speed</member>
  </clone>
</library>
""")
    lib = wb.load(path, library=True, robot="panda")
    with pytest.raises(WorkbenchError) as err:
        Session(lib, scene="tabletop").run("bad", timeout=1)
    assert "unknown value 'speed'" in str(err.value)
    assert err.value.where == f"{path}:4"                     # the user's values line


# ------------------------------------------------------------------ a user's clones

@pytest.mark.parametrize("skill, event", [("lower", "succeeded"), ("wrist", "succeeded"),
                                          ("screw_path", "succeeded"), ("go", "not_confirmed"),
                                          ("fence", "succeeded"), ("posture", "succeeded")])
def test_a_three_line_clone_of_each_family_runs(tmp_path: Path, skill: str,
                                                event: str) -> None:
    path = tmp_path / "mine.xml"
    path.write_text(USER)
    block = USER.split(f'id="{skill}"')[1].split("</clone>")[0]
    assert block.count("\n") == 2                              # three lines, as written
    result = Session(wb.load(path, library=True, robot="panda"),
                     scene="tabletop").run(skill, timeout=10)
    assert result.event == event, result.message


def test_a_long_log_keeps_its_last_lines_in_memory_and_every_row_in_its_file(
        lib: wb.Library, tmp_path: Path) -> None:
    from workbench.coordination.cycle import LOG_WINDOW

    out = tmp_path / "long.csv"
    lib["log"].clone("log_every_cycle", tool="grip_point", file=str(out), period=0.0)
    s = Session(lib, scene="tabletop", rate=1000)
    s.run("log_every_cycle", timeout=LOG_WINDOW / 1000 + 1.5)
    cycles = s.runner.cycles  # type: ignore[union-attr]
    assert cycles > LOG_WINDOW + 1000
    assert len(out.read_text().splitlines()) == cycles + 1  # the header, a row a cycle
    log = s.runner.cycle.log  # type: ignore[union-attr]
    assert len(log) == LOG_WINDOW
    assert log[-1].startswith(f"{(cycles - 1) / 1000:.3f}: log_every_cycle")
    script = s.runner.root.scripts[0]  # type: ignore[union-attr]
    assert len(script.rows) == LOG_WINDOW and script.rows[-1][0] == pytest.approx(
        (cycles - 1) / 1000)

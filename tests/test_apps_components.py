"""The pieces the applications are built of (skills/library/assembly.xml): the spiral
controller, the spiral and the pick skills run in a scene, frame lists and their
mistakes, the tared peak wrench, and the devices a run reports."""

from __future__ import annotations

import inspect
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import workbench as wb
from workbench.control.controllers.spiral import SpiralController
from workbench.session import Session

ROOT = Path(__file__).resolve().parents[1]


def here() -> str:
    """The caller's file:line, as the workbench names a caller's line."""
    frame = inspect.currentframe()
    assert frame is not None and frame.f_back is not None
    return f"{os.path.relpath(__file__)}:{frame.f_back.f_lineno}"


def follow(controller: SpiralController, seconds: float, dt: float = 0.004,
           start: tuple[float, float] = (0.0, 0.0)) -> np.ndarray:
    """The path of coordinates that move exactly as the controller asks (centre 0)."""
    p, out, path = np.array(start, dtype=float), np.zeros(2), []
    for _ in range(round(seconds / dt)):
        controller.velocity(-p, dt, out)
        p = p + out * dt
        path.append(p.copy())
    return np.array(path)


# ------------------------------------------------------------------ spiral controller

def test_the_spiral_goes_out_one_pitch_a_turn_at_its_path_speed() -> None:
    spiral = SpiralController(pitch=0.0004, speed=0.005)
    path = follow(spiral, 3.0)
    r = np.hypot(path[:, 0], path[:, 1])
    turns = np.unwrap(np.arctan2(path[:, 1], path[:, 0])) / (2 * math.pi)
    later = turns > 1.0                                  # past the start's first turn
    slope = np.polyfit(turns[later], r[later], 1)[0]
    assert slope == pytest.approx(0.0004, rel=0.02)      # radius grows a pitch a turn
    speeds = np.linalg.norm(np.diff(path, axis=0), axis=1) / 0.004
    assert np.median(speeds) == pytest.approx(0.005, rel=0.02)
    assert np.all(np.diff(turns) > 0)                    # counter-clockwise, never back
    # every point inside the last full turn is within half a pitch of the path
    grid = np.array([(x, y) for x in np.linspace(-1e-3, 1e-3, 21)
                     for y in np.linspace(-1e-3, 1e-3, 21) if math.hypot(x, y) < r[-1] - 4e-4])
    gaps = [np.min(np.linalg.norm(path - g, axis=1)) for g in grid]
    assert max(gaps) <= 0.0002 + 2e-5


def test_a_spiral_started_again_at_its_centre_starts_from_the_beginning() -> None:
    spiral = SpiralController(pitch=0.0004, speed=0.005)
    first = follow(spiral, 1.0)
    again = follow(spiral, 1.0)                          # the coordinates back at the centre
    assert np.allclose(again, first, atol=1e-12)


def test_a_spiral_held_back_pulls_no_harder_than_its_path_speed() -> None:
    spiral = SpiralController(pitch=0.0004, speed=0.005, gain=10.0)
    follow(spiral, 2.0)                                  # well out on the spiral
    theta, out = spiral.theta, np.zeros(2)
    for _ in range(500):                                 # held at 0.5 mm, x > 0
        spiral.velocity(np.array([-0.0005, 0.0]), 0.004, out)
        assert np.linalg.norm(out) <= 2 * 0.005 + 1e-12
    assert spiral.theta > theta + 2 * math.pi            # the path went on meanwhile


def test_a_spiral_on_three_coordinates_is_refused_at_its_assignment(tmp_path: Path) -> None:
    user = tmp_path / "bad_spiral.xml"
    user.write_text("""<library>
  <clone id="bad_spiral" prototype="spiral_motion">
    <member id="tool">grip_point</member>
    <member id="tasks">
      <member id="spiral_task"><member id="coordinates">x, y, z</member></member>
    </member>
  </clone>
</library>
""")
    lib = wb.load(user, library=True, robot="panda")
    s = Session(lib, scene="tabletop")
    with pytest.raises(wb.WorkbenchError, match="spiral_controller: drives two coordinates"
                                                 r".*not 3 \(x, y, z\)") as err:
        s.start("bad_spiral")
    assert err.value.where is not None and "assembly.xml" in err.value.where


def test_a_spiral_motion_traces_the_spiral_with_the_real_robot(tmp_path: Path) -> None:
    user = tmp_path / "spiral_in_place.xml"
    user.write_text("""<library>
  <clone id="spiral_in_place" prototype="concurrency_skill">
    <member id="skills">
      <clone id="spiral" prototype="spiral_motion"><member id="tool">grip_point</member></clone>
      <clone id="hold" prototype="hold_pose"><member id="tool">grip_point</member></clone>
    </member>
  </clone>
</library>
""")
    lib = wb.load(user, library=True, robot="panda")
    s = Session(lib, scene="tabletop")
    loop = s.start("spiral_in_place")
    start = s.robot.truth_pose("grip_point")[0]
    radii = []
    while loop.time < 2.0 - 1e-9:
        loop.step()
        d = s.robot.truth_pose("grip_point")[0] - start
        radii.append(math.hypot(d[0], d[1]))
        assert abs(d[2]) < 2e-4                          # in the plane of the start pose
    s.stop()
    # after 2 s the path is 10 mm long: an ideal spiral of pitch 0.4 mm has radius
    # sqrt(pitch * length / pi); the robot's lag only delays it
    ideal = math.sqrt(0.0004 * 0.010 / math.pi)
    assert radii[-1] == pytest.approx(ideal, rel=0.1)


# ------------------------------------------------------------------ pick skills

def test_a_centering_pick_centres_a_part_that_lay_3mm_off_in_the_fingers(
        tmp_path: Path) -> None:
    user = tmp_path / "my_pick.xml"
    user.write_text("""<library>
  <clone id="my_pick" prototype="centering_pick">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
  </clone>
</library>
""")
    lib = wb.load(user, library=True, robot="panda")
    s = Session(lib, scene="tabletop", perturb={"component_1": (0.003, -0.002, 0.0)})
    result = s.run("my_pick", timeout=30)
    assert result.event == "succeeded", result.message
    assert s.robot.held == "component_1"
    grip = np.asarray(result.frames["grip_point"]["pos"])
    part = np.asarray(result.bodies["component_1"]["pos"])
    assert np.linalg.norm((part - grip)[:2]) < 0.001     # centred between the fingers
    assert part[2] == pytest.approx(0.115, abs=0.003)    # and lifted 0.1 m off the table


# ------------------------------------------------------------------ frame lists

def test_an_unknown_screw_is_named_where_the_list_was_set(tmp_path: Path) -> None:
    user = tmp_path / "my_screws.xml"
    user.write_text("""<library>
  <clone id="my_screws" prototype="screwdriving">
    <member id="screws">screw_2, screw_9</member>
  </clone>
</library>
""")
    lib = wb.load(user, library=True, robot="panda")
    s = Session(lib, scene="screwdriving")
    with pytest.raises(wb.WorkbenchError, match="unknown frame 'screw_9'") as err:
        s.start("my_screws")
    assert err.value.where == f"{user}:3"
    where = here(); lib["my_screws"]["screws"] = "screw_1, screw_8"  # noqa: E702
    with pytest.raises(wb.WorkbenchError, match="unknown frame 'screw_8'") as err:
        s.start("my_screws")
    assert err.value.where == where                      # the edit's line, in Python


def test_a_next_frame_without_a_list_around_it_is_refused_at_its_place(tmp_path: Path) -> None:
    user = tmp_path / "lonely.xml"
    user.write_text("""<library>
  <clone id="lonely" prototype="next_frame">
    <member id="frame">current_screw</member>
  </clone>
</library>
""")
    lib = wb.load(user, library=True, robot="panda")
    with pytest.raises(wb.WorkbenchError, match="no frame_list_script makes frame "
                                                 "'current_screw' in lonely"):
        Session(lib, scene="screwdriving").start("lonely")


# ------------------------------------------------------------------ what a run reports

def test_the_peak_wrench_is_what_the_tool_feels_not_its_weight() -> None:
    lib = wb.load(library=True, robot="panda")
    s = Session(lib, scene="peg_in_hole")            # the hand holds the peg
    weight = float(np.linalg.norm(s.robot.true_wrench()[:3]))
    assert weight > 5.0                              # hand and peg hang on the sensor
    result = s.run("idle_duration", timeout=2)
    assert result.event == "succeeded"
    assert result.max_wrench["force"] < 0.5          # nothing touched it (tared)
    hand = s.robot.info.tool_body
    s.robot.apply_wrench(hand, [0.0, 15.0, 0.0], duration=0.3)
    for _ in range(round(0.4 * s.robot.rate)):
        s.robot.command(np.zeros(s.robot.n))
        s.robot.wait_cycle()
    assert s.robot.max_wrench["force"] == pytest.approx(15.0, rel=0.1)


def test_run_json_lists_the_screws_a_clone_drove(tmp_path: Path) -> None:
    user = tmp_path / "one_screw.xml"
    user.write_text("""<library>
  <clone id="one_screw" prototype="screwdriving">
    <member id="screws">screw_2</member>
  </clone>
</library>
""")
    proc = subprocess.run([sys.executable, "-m", "workbench", "run", str(user), "--scene",
                           "screwdriving", "--json"], capture_output=True, text=True,
                          timeout=300, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    assert out["devices"] == {"screwdriver": {"driven": ["screw_2"]}}
    assert out["max_wrench"]["force"] < 30

"""The force/velocity family (skills/library/force.xml) on the simulated robot."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import workbench as wb
from workbench.session import Session

SKILLS = """<library>
  <!-- fingertips 5 mm above the table at component_2, touch gently, press with 10 N -->
  <clone id="press_10N" prototype="sequence_skill">
    <member id="skills">
      <clone id="above" prototype="lin_motion">
        <member id="tool">grip_point</member>
        <member id="target">component_2</member>
        <member id="offsets">0, 0, 0.005, 0, 0, 0</member>
      </clone>
      <clone id="touch" prototype="guarded_approach">
        <member id="tool">grip_point</member>
        <member id="target">component_2</member>
        <member id="velocity">-0.005</member>
        <member id="threshold">1.0</member>
      </clone>
      <clone id="press" prototype="concurrency_skill">
        <member id="skills">
          <clone id="force" prototype="apply_force">
            <member id="tool">grip_point</member>
            <member id="target">component_2</member>
            <member id="axes">z</member>
            <member id="force">-10</member>
          </clone>
          <clone id="hold" prototype="hold_pose">
            <member id="tool">grip_point</member>
          </clone>
          <clone id="timer" prototype="idle_duration">
            <member id="duration">4</member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>

  <!-- from 3 cm above the table, down at the default 10 mm/s until |f| > 5 N -->
  <clone id="touch_table" prototype="sequence_skill">
    <member id="skills">
      <clone id="above" prototype="lin_motion">
        <member id="tool">grip_point</member>
        <member id="target">component_2</member>
        <member id="offsets">0, 0, 0.03, 0, 0, 0</member>
      </clone>
      <clone id="touch" prototype="guarded_approach">
        <member id="tool">grip_point</member>
        <member id="target">component_2</member>
      </clone>
    </member>
  </clone>

  <!-- a lin_motion 1 cm into the table: blocked -->
  <clone id="into_table" prototype="sequence_skill">
    <member id="skills">
      <clone id="above" prototype="lin_motion">
        <member id="tool">grip_point</member>
        <member id="target">component_2</member>
        <member id="offsets">0, 0, 0.02, 0, 0, 0</member>
      </clone>
      <clone id="down" prototype="guarded_lin">
        <member id="tool">grip_point</member>
        <member id="target">component_2</member>
        <member id="offsets">0, 0, -0.01, 0, 0, 0</member>
        <member id="threshold">15</member>
      </clone>
    </member>
  </clone>

  <!-- slide 3 cm along x keeping 5 N on the table -->
  <clone id="slide_on_table" prototype="sequence_skill">
    <member id="skills">
      <clone id="above" prototype="lin_motion">
        <member id="tool">grip_point</member>
        <member id="target">component_2</member>
        <member id="offsets">0, 0, 0.005, 0, 0, 0</member>
      </clone>
      <clone id="touch" prototype="guarded_approach">
        <member id="tool">grip_point</member>
        <member id="target">component_2</member>
        <member id="velocity">-0.005</member>
        <member id="threshold">1.0</member>
      </clone>
      <clone id="along" prototype="concurrency_skill">
        <member id="skills">
          <clone id="slide" prototype="slide">
            <member id="tool">grip_point</member>
            <member id="target">component_2</member>
            <member id="axes">x</member>
            <member id="velocity">0.01</member>
            <member id="force">-5</member>
          </clone>
          <clone id="timer" prototype="idle_duration">
            <member id="duration">3</member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>
</library>
"""


@pytest.fixture(scope="module")
def lib(tmp_path_factory: pytest.TempPathFactory) -> wb.Library:
    path = Path(tmp_path_factory.mktemp("force")) / "force_tests.xml"
    path.write_text(SKILLS)
    return wb.load(path, library=True, robot="panda")


def pose(p: dict[str, list[float]]) -> pin.SE3:
    w, x, y, z = p["quat"]
    return pin.SE3(pin.Quaternion(w, x, y, z).toRotationMatrix(), np.asarray(p["pos"]))


def test_apply_force_reaches_10N_within_5_percent_without_sustained_oscillation(
        lib: wb.Library) -> None:
    s = Session(lib, scene="tabletop")
    result = s.run("press_10N", timeout=20)
    assert result.event == "succeeded", result.message
    t = np.asarray(result.trace.time)
    w = np.asarray(result.trace.wrench)
    # the tool points straight down: the sensor's z is the contact normal
    last = t > t[-1] - 0.5
    fz = np.abs(w[last, 2])
    assert fz.mean() == pytest.approx(10.0, rel=0.05)
    assert fz.std() < 0.25
    # the fingertips really touch the table (truth): grip_point 15 mm above it
    assert pose(result.frames["grip_point"]).translation[2] == pytest.approx(0.015, abs=0.001)
    assert result.max_wrench["force"] < 20


def test_guarded_approach_stops_at_contact_under_the_limit(lib: wb.Library) -> None:
    s = Session(lib, scene="tabletop")
    result = s.run("touch_table", timeout=15)
    assert result.event == "succeeded", result.message
    assert result.trace.events[-1][1].endswith("touch.skills.guard")
    assert result.max_wrench["force"] < 30
    grip = pose(result.frames["grip_point"]).translation
    assert grip[2] == pytest.approx(0.015, abs=0.001)        # at the table, not into it
    # the rest was held: x, y and orientation as when the approach started
    place = pose(result.frames["component_2"])
    rel = place.inverse() * pose(result.frames["grip_point"])
    assert np.linalg.norm(rel.translation[:2]) < 0.002
    assert np.linalg.norm(pin.log3(rel.rotation)) < 0.01


def test_guarded_lin_raises_force_limit_when_blocked(lib: wb.Library) -> None:
    s = Session(lib, scene="tabletop")
    result = s.run("into_table", timeout=15)
    assert result.event == "force_limit", result.message
    assert result.trace.events[-1][1].endswith("down.skills.guard")
    grip = pose(result.frames["grip_point"]).translation
    assert grip[2] > 0.010                                   # stopped, did not reach 5 mm


def test_slide_moves_along_x_keeping_the_contact_force(lib: wb.Library) -> None:
    s = Session(lib, scene="tabletop")
    result = s.run("slide_on_table", timeout=20)
    assert result.event == "succeeded", result.message
    t = np.asarray(result.trace.time)
    w = np.asarray(result.trace.wrench)
    sliding = np.array(["along" in p for p in result.trace.path])
    late = sliding & (t > t[sliding][0] + 1.0)
    fz = np.abs(w[late, 2])
    # the contact chatters (see the xfail below): per cycle |fz| swings 0..20 N,
    # so "keeping" is judged over a quarter second and by how long it is lost
    assert fz.mean() == pytest.approx(5.0, rel=0.15)
    window = round(0.25 / (t[1] - t[0]))
    quarter_means = np.convolve(fz, np.ones(window) / window, mode="valid")
    assert 2.5 < quarter_means.min() and quarter_means.max() < 8.0, (
        f"|fz| over 0.25 s ranges {quarter_means.min():.2f}-{quarter_means.max():.2f} N")
    lost = np.diff(np.flatnonzero(np.r_[True, fz > 1.0, True])).max() - 1   # cycles
    assert lost * (t[1] - t[0]) < 0.2, f"contact lost for {lost} cycles at a stretch"
    rel = pose(result.frames["component_2"]).inverse() * pose(result.frames["grip_point"])
    assert rel.translation[0] == pytest.approx(0.03, abs=0.005)   # 3 s at 10 mm/s
    assert abs(rel.translation[1]) < 0.002


@pytest.mark.xfail(strict=True, reason="known: sliding the open fingertips on the table "
                   "(friction 0.8) chatters: contact is lost and regained every ~0.1-0.3 s "
                   "(|fz| 0..20 N around the 5 N asked), with gains 0.002 and 0.0005 alike")
def test_slide_keeps_the_contact_continuously(lib: wb.Library) -> None:
    s = Session(lib, scene="tabletop")
    result = s.run("slide_on_table", timeout=20)
    t = np.asarray(result.trace.time)
    w = np.asarray(result.trace.wrench)
    sliding = np.array(["along" in p for p in result.trace.path])
    late = sliding & (t > t[sliding][0] + 1.0)
    assert (np.abs(w[late, 2]) > 1.0).mean() > 0.9

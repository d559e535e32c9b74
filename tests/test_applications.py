"""The applications of DESIGN §9 end `succeeded` in their scenes, checked on the
plant's truth (bodies, frames), not on what the controller believes."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import workbench as wb
from workbench.session import Session


def pose(p: dict[str, list[float]]) -> pin.SE3:
    w, x, y, z = p["quat"]
    return pin.SE3(pin.Quaternion(w, x, y, z).toRotationMatrix(), np.asarray(p["pos"]))


@pytest.fixture(scope="module")
def lib() -> wb.Library:
    return wb.load(library=True, robot="panda")


def test_pick_and_place_puts_the_part_at_component_2(lib: wb.Library) -> None:
    s = Session(lib, scene="tabletop")
    result = s.run("pick_and_place", timeout=20)
    assert result.event == "succeeded", result.message
    part = pose(result.bodies["component_1"])
    place = pose(result.frames["component_2"])
    rel = place.inverse() * part
    assert np.linalg.norm(rel.translation) < 0.003         # within 3 mm of the place frame
    assert np.linalg.norm(pin.log3(rel.rotation)) < 0.05
    assert s.robot.held is None                          # released
    hand = pose(result.frames["grip_point"]).translation
    assert hand[2] - part.translation[2] > 0.08            # and the hand retreated


@pytest.mark.parametrize("perturb", [None, {"hole_block": (0.001, 0.0, 0.0)}],
                         ids=["nominal", "hole_1mm_off"])
def test_peg_in_hole_inserts_at_least_20mm(lib: wb.Library, perturb) -> None:
    s = Session(lib, scene="peg_in_hole", perturb=perturb)
    result = s.run("peg_in_hole", timeout=90)
    assert result.event == "succeeded", result.message
    rel = pose(result.bodies["hole_block"]).inverse() * pose(result.bodies["peg"])
    assert rel.translation[2] <= -0.020                    # the tip is 20 mm deep (truth)
    assert rel.translation[2] > -0.028                     # by the insertion, not the bottom
    assert np.linalg.norm(rel.translation[:2]) < 0.0005    # and inside the hole
    assert result.max_wrench["force"] < 60
    # the force-controlled insertion did the last part: its depth monitor ended the run
    assert result.trace.events[-1][1].endswith("insert.skills.deep")


def test_top_hat_rail_latches_the_block(lib: wb.Library) -> None:
    s = Session(lib, scene="top_hat_rail")
    result = s.run("top_hat_rail", timeout=20)
    assert result.event == "succeeded", result.message
    rel = pose(result.bodies["rail"]).inverse() * pose(result.bodies["block"])
    # latched pose: rail frame moved (s, 0, 7.5 mm); clipped at s = 0.1
    assert rel.translation[0] == pytest.approx(0.1, abs=0.002)
    assert abs(rel.translation[1]) < 0.0015
    assert rel.translation[2] == pytest.approx(0.0075, abs=0.001)
    assert s.robot.held is None
    hand = pose(result.frames["grip_point"]).translation
    assert hand[2] > 0.09                                  # retreated, the block stayed


def test_screwdriving_drives_the_three_screws_and_stores_the_screwdriver(
        lib: wb.Library) -> None:
    s = Session(lib, scene="screwdriving")
    result = s.run("screwdriving", timeout=30)
    assert result.event == "succeeded", result.message
    driver = next(p for p in s.robot.peripherals if hasattr(p, "tightened"))
    assert driver.tightened == ["screw_1", "screw_2", "screw_3"]
    assert driver.tightened == lib["screwdriving"]["screws"].value   # what it documents
    rel = pose(result.frames["screwdriver_fixture"]).inverse() * pose(result.bodies["screwdriver"])
    assert np.linalg.norm(rel.translation) < 0.003
    assert s.robot.held is None
    assert not s.robot.outputs().get("screwdriver_on", False)


def test_a_missed_grasp_ends_with_grasp_failed() -> None:
    lib = wb.load(library=True, robot="panda")
    s = Session(lib, scene="tabletop", perturb={"component_1": (0.03, 0.0, 0.0)})
    result = s.run("pick_and_place", timeout=20)
    assert result.event == "grasp_failed"
    assert result.bodies["component_1"]["pos"][0] == pytest.approx(0.53, abs=2e-3)

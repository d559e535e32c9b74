"""The applications of DESIGN §9 (paper, section IV, Figs. 6 and 7) end `succeeded` in
their scenes on both robots, judged on the plant's truth (bodies, frames, the scene's
devices), not on what the controller believes."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import workbench as wb
from workbench.session import Session

ROBOTS = ["panda", "ur5e"]


def pose(p: dict[str, list[float]]) -> pin.SE3:
    w, x, y, z = p["quat"]
    return pin.SE3(pin.Quaternion(w, x, y, z).toRotationMatrix(), np.asarray(p["pos"]))


def relative(result: wb.RunResult, base: str, body: str) -> pin.SE3:
    """`body`'s pose in `base` (a body or a taught frame), at the end of the run."""
    where = result.bodies if base in result.bodies else result.frames
    return pose(where[base]).inverse() * pose(result.bodies[body])


@pytest.fixture(scope="module", params=ROBOTS)
def lib(request: pytest.FixtureRequest) -> wb.Library:
    return wb.load(library=True, robot=request.param)


# ------------------------------------------------------------------ pick and place

@pytest.mark.parametrize("perturb", [None, {"component_1": (0.003, 0.0, 0.0)}],
                         ids=["nominal", "part_3mm_off"])
def test_pick_and_place_puts_the_part_within_2mm_of_component_2(lib: wb.Library,
                                                                perturb) -> None:
    # 3 mm off along the fingers' faces: only the centering grasp brings it back
    s = Session(lib, scene="tabletop", perturb=perturb)
    result = s.run("pick_and_place", timeout=30)
    assert result.event == "succeeded", result.message
    rel = relative(result, "component_2", "component_1")
    assert np.linalg.norm(rel.translation) < 0.002
    assert np.linalg.norm(pin.log3(rel.rotation)) < 0.05      # upright, not turned
    assert s.robot.held is None                                # released
    hand = pose(result.frames["grip_point"]).translation
    assert hand[2] - pose(result.bodies["component_1"]).translation[2] > 0.08   # retreated


def test_a_3cm_miss_ends_grasp_failed_and_leaves_the_part(lib: wb.Library) -> None:
    s = Session(lib, scene="tabletop", perturb={"component_1": (0.03, 0.0, 0.0)})
    result = s.run("pick_and_place", timeout=20)
    assert result.event == "grasp_failed"
    assert result.bodies["component_1"]["pos"][0] == pytest.approx(0.53, abs=2e-3)


# ------------------------------------------------------------------ peg in hole

def test_peg_in_hole_puts_the_peg_20mm_deep_into_the_real_hole_under_30N(
        lib: wb.Library) -> None:
    s = Session(lib, scene="peg_in_hole")
    result = s.run("peg_in_hole", timeout=30)
    assert result.event == "succeeded", result.message
    rel = relative(result, "hole_block", "peg")
    assert rel.translation[2] <= -0.020                   # the tip 20 mm deep (truth)
    assert rel.translation[2] > -0.029                    # by the insertion, not the bottom
    assert np.linalg.norm(rel.translation[:2]) < 0.0005   # and inside the hole
    assert result.max_wrench["force"] < 30                # tared: what the peg felt
    # where it was taught the peg entered without touching: no search, straight in,
    # and the depth monitor of the insertion ended it
    events = [(p, e) for _t, p, e in result.trace.events]
    assert ("peg_in_hole.skills.touch.skills.guard", "entered") in events
    assert not any(".search." in p for p, _e in events)
    assert events[-1] == ("peg_in_hole.skills.insert.skills.deep", "succeeded")


# ------------------------------------------------------------------ top-hat rail

@pytest.mark.parametrize("perturb", [None, {"rail": (0.001, 0.0, 0.0)}],
                         ids=["nominal", "rail_1mm_off_sideways"])
def test_top_hat_rail_latches_the_block_and_it_stays_when_released(lib: wb.Library,
                                                                  perturb) -> None:
    # the rail runs along the world's y: 1 mm in world x is 1 mm across it
    s = Session(lib, scene="top_hat_rail", perturb=perturb)
    result = s.run("top_hat_rail", timeout=30)
    assert result.event == "succeeded", result.message
    paths = [path for _t, path, _e in result.trace.events]
    assert "top_hat_rail.skills.press.skills.guard" in paths   # the guarded slide ended it
    rel = relative(result, "rail", "block")
    # latched pose: the rail frame moved (s, 0, 7.5 mm), near the clip point s = 0.1
    assert abs(rel.translation[1]) < 0.001                 # on the rail, across it
    assert rel.translation[2] == pytest.approx(0.0075, abs=0.001)
    assert rel.translation[0] == pytest.approx(0.1, abs=0.005)   # slid a little along it
    assert s.robot.held is None
    hand = pose(result.frames["grip_point"]).translation
    assert hand[2] > 0.09                                  # retreated
    # it is latched, not resting: pulled up with ten times its weight, it stays on
    s.robot.apply_wrench("block", [0.0, 0.0, 5.0], duration=0.5)
    for _ in range(round(0.6 * s.robot.rate)):
        s.robot.command(np.zeros(s.robot.n))
        s.robot.wait_cycle()
    rail_pos, rail_quat = s.robot.truth_pose("rail")
    rail = pin.SE3(pin.Quaternion(*rail_quat).toRotationMatrix(), rail_pos)
    held = rail.inverse() * pin.SE3(np.eye(3), s.robot.truth_pose("block")[0])
    assert held.translation[2] == pytest.approx(0.0075, abs=0.001)
    assert abs(held.translation[1]) < 0.0015               # within the latch's play


def test_a_press_too_weak_to_open_the_jaws_ends_press_failed(lib: wb.Library) -> None:
    s = Session(lib, scene="top_hat_rail")
    result = s.run("top_hat_rail", timeout=30,
                   overrides={"top_hat_rail.press_force": "0, -8"})   # it takes 10-15 N
    assert result.event == "press_failed", result.message
    assert result.cause is not None and result.cause.component == "stuck"
    rel = relative(result, "rail", "block")
    assert rel.translation[2] > 0.0095                     # resting on the lips, not latched
    assert s.robot.held == "block"                         # and not let go


# ------------------------------------------------------------------ screwdriving

def test_screwdriving_picks_the_screwdriver_drives_the_screws_and_stores_it(
        lib: wb.Library) -> None:
    s = Session(lib, scene="screwdriving")
    assert s.robot.held is None                            # it stands in its fixture
    result = s.run("screwdriving", timeout=40)
    assert result.event == "succeeded", result.message
    assert result.devices == {"screwdriver": {"driven": ["screw_1", "screw_2", "screw_3"]}}
    assert result.devices["screwdriver"]["driven"] == lib["screwdriving"]["screws"].value
    rel = relative(result, "screwdriver_fixture", "screwdriver")
    assert np.linalg.norm(rel.translation) < 0.003         # back in its fixture
    assert s.robot.held is None
    assert not s.robot.outputs().get("screwdriver_on", False)


def test_screwdriving_drives_only_the_screws_given_in_their_order(lib: wb.Library) -> None:
    s = Session(lib, scene="screwdriving")
    result = s.run("screwdriving", timeout=40,
                   overrides={"screwdriving.screws": "screw_3, screw_1"})
    assert result.event == "succeeded", result.message
    assert result.devices["screwdriver"]["driven"] == ["screw_3", "screw_1"]
    rel = relative(result, "screwdriver_fixture", "screwdriver")
    assert np.linalg.norm(rel.translation) < 0.003


def test_the_screwdriver_is_picked_once_however_many_screws(lib: wb.Library) -> None:
    chart = lib["screwdriving"]
    assert chart["initial"].value == "pick"
    targets = [t["target"].value for state in chart["skills"] for t in state["transitions"]]
    assert "pick" not in targets                           # no way back to the pick
    s = Session(lib, scene="screwdriving")
    result = s.run("screwdriving", timeout=40, overrides={"screwdriving.screws": "screw_2"})
    assert result.event == "succeeded", result.message
    grasps = [p for _t, p, e in result.trace.events
              if p == "screwdriving.skills.pick.skills.grasp" and e == "succeeded"]
    chose = [e for _t, p, e in result.trace.events if p == "screwdriving.skills.next_screw"]
    assert len(grasps) == 1 and chose == ["next", "done"]
    assert result.devices["screwdriver"]["driven"] == ["screw_2"]

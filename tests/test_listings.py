"""The paper's Listings 1–6, loaded verbatim, read as a reader of the paper expects."""

from __future__ import annotations

import pytest

import workbench as wb
from tests.conftest import DATA


def test_core_loads_alone() -> None:
    lib = wb.load()
    assert "skill" in lib and "cartesian_chain" in lib and "lin_motion" not in lib


def test_my_lin_motion_monitor_reads_axes_through_the_clone(listings: wb.Library) -> None:
    monitor = listings["my_lin_motion"]["monitors"]["monitor"]
    assert monitor["coordinates"].value == ["z"]
    assert monitor.errors.value == [0.001, 0.001, 0.001, 0.005, 0.005, 0.005]
    assert monitor.samples.value == 10


def test_my_lin_motion_task_desired_and_tool(listings: wb.Library) -> None:
    s = listings["my_lin_motion"]
    assert s.tasks.tracking_task.desired.value == [0.1]
    assert s.tasks.tracking_task.coordinates.value == ["z"]
    assert s.tool.value == "grip_point"
    assert s.target.value == "component_1"


def test_cartesian_loop_chains_reach_tool_and_target_late(listings: wb.Library) -> None:
    loop = listings["my_lin_motion"].kinematic_elements[0]
    assert loop.robot_chains.ch_tool.tip.value == "grip_point"
    assert loop.feature_chains.ch_feature.base.value == "component_1"
    assert loop.feature_chains.ch_feature.coordinate_type.value == "feature"
    # robot.chain is a global: unresolved until a robot is loaded, naming the scopes searched
    with pytest.raises(wb.WorkbenchError, match="reference 'robot.chain' not found; searched: "
                       r"my_lin_motion.kinematic_elements\[0\].robot_chains, .*globals"):
        loop.robot_chains[0].value  # noqa: B018


def test_my_approach_offsets_only_in_first_lin_motion(listings: wb.Library) -> None:
    skills = listings["my_approach"]["skills"]
    assert len(skills) == 2
    assert skills[0]["offsets"].value == [0, 0, 0.1, 0, 0, 0]
    assert skills[1]["offsets"].value is None
    assert skills[0]["tool"].value == "grip_point"
    assert skills[1]["target"].value == "component_1"
    # through two levels of late binding: the sub-skill's monitor reads the sub-skill's axes
    assert skills[0].monitors.monitor.coordinates.value is None


def test_hold_pose_script_frame_resolves_to_hold_temp_frame(listings: wb.Library) -> None:
    script = listings["hold_pose"]["scripts"][0]
    assert script["frame"].value == "hold_temp_frame"
    assert script.source.reference_id == "tool"


def test_prototype_edit_is_seen_through_the_clone(listings: wb.Library) -> None:
    mine = listings["my_lin_motion"].monitors.monitor
    assert mine.samples.value == 10
    listings["lin_motion"]["monitors"]["monitor"]["samples"] = 25
    assert mine.samples.value == 25
    assert listings["my_lin_motion"].monitors.monitor.samples.value == 25


def test_listing1_meta_keeps_both_implementations(listings: wb.Library) -> None:
    meta = listings["control_error_monitor"].meta
    assert meta.description.value == "Checks control errors"
    impl = meta.implementation.value
    assert impl[0] == {"module": "component_library.monitors.basic",
                       "class": "ControlErrorMonitor"}
    assert impl[1] == {"package": "monitors", "component": "ControlErrorMonitor"}
    assert listings["control_error_monitor"].event.meta.description.value == "Name of the event"


def test_listing3_controller_is_a_nested_position_controller(listings: wb.Library) -> None:
    ca = listings["cartesian_tracking"].tasks.tracking_task.controller_assignments[0]
    assert ca.coordinates.value == ["x", "y", "z"]
    assert ca.controller.kind == "nested"
    assert ca.controller.content.prototype == "position_controller"
    assert ca.controller.gain.value == 5.0


def test_listing3_as_printed_names_its_file_and_line() -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        wb.load(DATA / "listings_as_printed.xml")
    text = str(err.value)
    assert "listings_as_printed.xml:" in text and "malformed XML" in text
    line = int(text.split("listings_as_printed.xml:")[1].split(":")[0])
    printed = (DATA / "listings_as_printed.xml").read_text().splitlines()
    # libxml2 notices the mismatch at the </clone> that should have been </member>
    assert printed[line - 1].strip() == "</clone>"
    assert 80 <= line <= 84


@pytest.mark.parametrize("robot", ["panda", "ur5e"])
def test_listing2_resolves_against_either_robot_unchanged(robot: str) -> None:
    lib = wb.load(DATA / "listings.xml", robot=robot)
    assert lib.check() == []
    loop = lib["my_lin_motion"].kinematic_elements[0]
    base = {"panda": "panda_link0", "ur5e": "ur5e_base"}[robot]
    assert loop.robot_chains[0].base.value == base
    assert loop.robot_chains[0].tip.value == f"{robot}_flange"
    assert loop.robot_chains.ch_tool.base.value == lib["robot"].ee_link.value
    assert len(loop.robot_chains[0].joints.value) == {"panda": 7, "ur5e": 6}[robot]

"""workbench.robot.description: a robot's descriptor read once, through the DSL
reader and the parameter model, into plain values."""

from __future__ import annotations

import os
import pickle
import shutil
from pathlib import Path

import numpy as np
import pytest

import workbench as wb
from workbench.errors import WorkbenchError
from workbench.robot import RobotDescription, robot_description

PANDA_MJCF = Path(wb.ROBOTS) / "panda" / "panda.xml"


def _descriptor(folder: Path, model: str, members: str) -> Path:
    path = folder / "robot.xml"
    path.write_text(f"""<library>
  <clone id="robot" prototype="robot_description">
    <member id="name">panda</member>
    <member id="model">{model}</member>
{members}
  </clone>
</library>
""")
    return path


COMPLETE = """    <member id="base_link">panda_link0</member>
    <member id="ee_link">panda_flange</member>
    <member id="joints">panda_joint1, panda_joint2</member>
    <member id="home">0, 0.5</member>
    <member id="position_lower">-1, -1</member>
    <member id="position_upper">1, 1</member>
    <member id="velocity_limit">2, 2</member>
    <member id="effort_limit">80, 80</member>
    <member id="gripper">
      <member id="actuator">gripper</member>
      <member id="open">0.04</member>
      <member id="closed">0.0</member>
    </member>"""


@pytest.mark.parametrize("name", ["panda", "ur5e"])
def test_description_holds_the_values_of_lib_robot_and_pickles(name):
    robot = wb.load(robot=name)["robot"]
    description = robot_description(name)
    assert description.joints == tuple(robot["joints"].value)
    assert description.home == tuple(robot["home"].value)
    assert description.velocity_limit == tuple(robot["velocity_limit"].value)
    assert description.acceleration_limit == tuple(robot["acceleration_limit"].value)
    assert description.sensor_site == robot["sensor"]["site"].value
    assert description.gripper_open == robot["gripper"]["open"].value
    assert description.tool_body == f"{name}_hand"
    assert Path(description.model_path).is_absolute()
    assert Path(description.model_path).parent == Path(wb.ROBOTS) / name
    assert description.where.startswith(os.path.join("robots", name, "robot.xml") + ":")
    assert pickle.loads(pickle.dumps(description)) == description


def test_an_unknown_robot_names_the_known_ones():
    with pytest.raises(WorkbenchError, match=r"unknown robot 'kuka'; available: panda, ur5e"):
        robot_description("kuka")


def test_an_edit_of_lib_robot_reaches_the_description():
    lib = wb.load(robot="panda")
    lib["robot"]["home"].value = [0.1, -0.7, 0, -2.3, 0, 1.6, 0.8]
    description = RobotDescription.from_parameter(lib["robot"])
    assert description.home == (0.1, -0.7, 0.0, -2.3, 0.0, 1.6, 0.8)
    assert robot_description("panda").home[0] == 0.0      # the files' own stays as read


def test_session_starts_the_robot_at_the_home_of_its_library():
    lib = wb.load(robot="panda")
    home = [0.2, -0.6, 0, -2.2, 0, 1.6, 0.7]
    lib["robot"]["home"].value = home
    session = wb.Session(lib, scene="tabletop")
    assert np.allclose(session.robot.read().q, home, atol=1e-9)


def test_a_relative_model_is_found_beside_the_file_that_names_it(tmp_path, monkeypatch):
    folder = tmp_path / "my_robot"
    folder.mkdir()
    shutil.copy(PANDA_MJCF, folder / "arm.xml")
    path = _descriptor(folder, "arm.xml", COMPLETE)
    lib = wb.Library().load(wb.CORE, path)
    monkeypatch.chdir(tmp_path)                         # not where the descriptor is
    description = RobotDescription.from_parameter(lib["robot"])
    assert Path(description.model_path) == (folder / "arm.xml").resolve()
    assert description.tool_body == "panda_hand"         # read from that MJCF
    assert description.acceleration_limit is None        # undefined: no bound


def test_an_undefined_member_is_an_error_at_the_robot_line(tmp_path):
    members = COMPLETE.replace('      <member id="actuator">gripper</member>\n', "")
    path = _descriptor(tmp_path, str(PANDA_MJCF), members)
    lib = wb.Library().load(wb.CORE, path)
    with pytest.raises(WorkbenchError, match=r"robot\.xml:\d+: error: robot descriptor: "
                                             r"'gripper\.actuator' is undefined"):
        RobotDescription.from_parameter(lib["robot"])


def test_a_joint_vector_of_the_wrong_length_is_an_error_at_its_line(tmp_path):
    members = COMPLETE.replace('<member id="home">0, 0.5</member>',
                               '<member id="home">0, 0.5, 1</member>')
    path = _descriptor(tmp_path, str(PANDA_MJCF), members)
    lib = wb.Library().load(wb.CORE, path)
    line = next(i for i, text in enumerate(path.read_text().splitlines(), 1) if '"home"' in text)
    with pytest.raises(WorkbenchError, match=rf"robot\.xml:{line}: error: robot descriptor: "
                                             r"'home' has 3 values for 2 joints"):
        RobotDescription.from_parameter(lib["robot"])


def test_a_missing_model_file_is_an_error_at_its_line(tmp_path):
    path = _descriptor(tmp_path, "nowhere.xml", COMPLETE)
    lib = wb.Library().load(wb.CORE, path)
    with pytest.raises(WorkbenchError, match=r"robot\.xml:4: error: robot model .*nowhere\.xml"
                                             r"' does not exist"):
        RobotDescription.from_parameter(lib["robot"])

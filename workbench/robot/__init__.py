"""The robot as the controller sees it (DESIGN §8): `RobotInterface` and what a
robot is (`RobotDescription`).

Drivers live in their own modules and are imported from there, so that this
package stays light (the simulation imports `workbench.robot.description`):
the MuJoCo one is `workbench.robot.mujoco_driver.MujocoRobot` (also
``wb.MujocoRobot``).
"""

from .description import RobotDescription, robot_description
from .interface import RobotInterface, RobotState

__all__ = ["RobotDescription", "RobotInterface", "RobotState", "robot_description"]

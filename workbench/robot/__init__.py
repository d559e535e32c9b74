"""The robot interface (DESIGN §8) and its MuJoCo implementation."""

from workbench.robot.interface import RobotInterface, RobotState
from workbench.robot.mujoco_robot import MujocoRobot, Peripheral
from workbench.robot.peripherals import DelayedInput, Screwdriver, default_peripherals

__all__ = ["DelayedInput", "MujocoRobot", "Peripheral", "RobotInterface", "RobotState",
           "Screwdriver", "default_peripherals"]

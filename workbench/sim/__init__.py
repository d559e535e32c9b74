"""The simulated world (MuJoCo): robot + scene composition (scene.py), the plant
and its ground truth (world.py), the gripper's grasps (gripper.py) and the
scripted devices on the robot's IO (peripherals.py)."""

from .peripherals import DelayedInput, Peripheral, Screwdriver, default_peripherals
from .scene import (
    bodies,
    build_kinematic_model,
    build_plant,
    finger_joints,
    list_robots,
    list_scenes,
    reset_to_home,
    robot_dir,
    scene_path,
    taught_frames,
    tool_frames,
)
from .world import World

__all__ = [
    "DelayedInput", "Peripheral", "Screwdriver", "World", "bodies", "build_kinematic_model",
    "build_plant", "default_peripherals", "finger_joints", "list_robots", "list_scenes",
    "reset_to_home", "robot_dir", "scene_path", "taught_frames",
    "tool_frames",
]

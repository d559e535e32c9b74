"""The simulated plant (MuJoCo): robot + scene composition."""

from workbench.sim.scene import (
    bodies,
    build_kinematic_model,
    build_plant,
    list_robots,
    list_scenes,
    reset_to_home,
    robot_dir,
    robot_info,
    scene_path,
    taught_frames,
    tool_frames,
)

__all__ = [
    "bodies", "build_kinematic_model", "build_plant", "list_robots", "list_scenes",
    "reset_to_home", "robot_dir", "robot_info", "scene_path", "taught_frames", "tool_frames",
]

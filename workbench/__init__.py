"""The skill workbench: prototype-based, force-controlled assembly skills.

>>> import workbench as wb
>>> lib = wb.load("my_skills.xml")          # core prototypes come along  # doctest: +SKIP
>>> lib["my_lin_motion"].monitors.monitor.coordinates.value                # doctest: +SKIP
['z']
"""

from __future__ import annotations

from pathlib import Path

from . import dsl  # noqa: F401  (wb.dsl.reader.display_path in messages)
from .caller import caller_place
from .errors import WorkbenchError
from .model import Library, Parameter

ROOT = Path(__file__).resolve().parents[1]
SKILLS = ROOT / "skills"
CORE = SKILLS / "core"
ROBOTS = ROOT / "robots"


def load(*paths: str | Path, core: bool = True, library: bool = False,
         robot: str | None = None) -> Library:
    """Load DSL files or folders into a new library.

    `core` loads ``skills/core/`` first (the base prototypes everything uses);
    `library` the whole ``skills/`` folder; `robot` a robot's descriptor
    (``"panda"``, ``"ur5e"``), which defines the global ``robot``.
    """
    lib = Library()
    first: list[Path] = []
    if library:
        first.append(SKILLS)
    elif core:
        first.append(CORE)
    if robot is not None:
        first.append(robot_descriptor(robot))
    lib.load(*first, *paths)
    return lib


def robot_descriptor(name: str) -> Path:
    """The DSL descriptor of a robot in ``robots/``."""
    known = sorted(p.parent.name for p in ROBOTS.glob("*/robot.xml"))
    path = ROBOTS / str(name) / "robot.xml"
    if name not in known:  # a name, never a path ('../x', '/tmp/x'): untrusted input
        raise WorkbenchError(f"unknown robot '{name}' (known: {', '.join(known) or 'none'})",
                             caller_place())
    return path


__all__ = ["load", "Library", "MujocoRobot", "Parameter", "RunResult", "Session", "Viewer",
           "WorkbenchError", "diagram", "panel", "robot_descriptor", "sweep"]


def __getattr__(name: str):  # noqa: ANN202 - lazy: the model loads without MuJoCo
    if name == "Session":
        from .session import Session
        return Session
    if name == "RunResult":  # wb.RunResult.load(path): a saved run
        from .execution.result import RunResult
        return RunResult
    if name == "Viewer":  # meshcat is imported only when a viewer is asked for
        from .viz.viewer import Viewer
        return Viewer
    if name == "panel":  # ipywidgets only when a panel is asked for
        from .widgets.panel import panel
        return panel
    if name == "diagram":  # graphviz only when a diagram is asked for
        from .widgets.diagram import diagram
        return diagram
    if name == "sweep":  # the package is workbench.sweeps: wb.sweep stays the function
        from .sweeps import sweep
        return sweep
    if name == "MujocoRobot":
        from .robot.mujoco_driver import MujocoRobot
        return MujocoRobot
    if name in ("instantiate", "checks", "session", "kinematics", "control", "coordination",
                "robot", "sim", "execution", "components", "viz", "widgets"):
        import importlib
        return importlib.import_module(f".{name}", __name__)
    raise AttributeError(f"module 'workbench' has no attribute '{name}'")

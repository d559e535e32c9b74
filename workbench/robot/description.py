"""What a robot is, read once from its descriptor (DESIGN §9): `RobotDescription`.

A robot lives in ``robots/<name>/``: the DSL descriptor ``robot.xml`` defines
the global ``robot`` parameter (prototype ``robot_description`` in
``skills/core/robot.xml``), and names the MJCF model beside it. The
descriptor is read through the DSL reader and the parameter model like any
other file (`robot_description` loads ``skills/core`` and ``robot.xml`` into a
`Library` and takes ``lib["robot"]``), so inheritance, references and the
reader's hardening apply, and errors carry the member's file:line.

The MJCF's custom text ``tool_body`` names the tool body (the gripper's palm,
where scenes mount their tool frames); without it the tool body is
``<name>_hand``.

A `RobotDescription` is plain data (strings, floats, tuples): picklable, the
same in every process, what the scene composer, the simulated world and the
control stack take instead of the parameters.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..errors import WorkbenchError

if TYPE_CHECKING:
    from ..model import Parameter

ROBOTS_DIR = Path(__file__).resolve().parents[2] / "robots"
CORE_DIR = ROBOTS_DIR.parent / "skills" / "core"


@dataclass(frozen=True)
class RobotDescription:
    """A robot's descriptor as plain values (units: m, rad, rad/s, Nm, rad/s²).

    Joint vectors (``home`` and the limits) have one value per entry of
    ``joints``, in that order. ``acceleration_limit`` is None when the
    descriptor leaves it undefined (no bound), the ``sensor_*`` names None when
    it has no force/torque sensor. ``max_contact_force`` (N) is the global safety
    limit on the tared force at the sensor (None: none), ``max_contact_force_where``
    the file:line that set it. ``safe_outputs``: each digital output of the safe
    state and its value, set when a run ends on a fault or is stopped.
    """

    name: str
    model_path: str             # the MJCF, absolute
    base_link: str
    ee_link: str
    joints: tuple[str, ...]
    home: tuple[float, ...]
    position_lower: tuple[float, ...]
    position_upper: tuple[float, ...]
    velocity_limit: tuple[float, ...]
    effort_limit: tuple[float, ...]
    acceleration_limit: tuple[float, ...] | None
    sensor_site: str | None      # the F/T sensor's site (its frame)
    sensor_force: str | None     # MuJoCo sensor names of its force and torque
    sensor_torque: str | None
    gripper_actuator: str
    gripper_open: float         # opening of each finger (m)
    gripper_closed: float
    tool_body: str              # from the MJCF's <text name="tool_body">
    where: str | None           # file:line of the robot parameter
    max_contact_force: float | None = None
    max_contact_force_where: str | None = None
    safe_outputs: tuple[tuple[str, bool], ...] = ()

    @classmethod
    def from_parameter(cls, robot: Parameter) -> RobotDescription:
        """The description a ``robot`` parameter (``lib["robot"]``) gives.

        A relative ``model`` is found beside the file that set it.

        Raises:
            WorkbenchError: a member is undefined, a joint vector has the wrong
                length, or the MJCF cannot be read; at the member's file:line.
        """
        name = str(_required(robot, "name"))
        joints = tuple(str(j) for j in _required(robot, "joints"))
        if not joints:
            raise WorkbenchError("robot descriptor: 'joints' is empty", _where(robot, "joints"))

        def vector(key: str, optional: bool = False) -> tuple[float, ...] | None:
            value = _value(robot, key) if optional else _required(robot, key)
            if value is None:
                return None
            out = tuple(float(v) for v in value)
            if len(out) != len(joints):
                raise WorkbenchError(f"robot descriptor: '{key}' has {len(out)} values for "
                                     f"{len(joints)} joints", _where(robot, key))
            return out

        model_path = _model_path(robot, name)
        sensor = [_value(robot, f"sensor.{k}") for k in ("site", "force", "torque")]
        return cls(
            name=name, model_path=model_path,
            base_link=str(_required(robot, "base_link")),
            ee_link=str(_required(robot, "ee_link")),
            joints=joints,
            home=vector("home"),  # type: ignore[arg-type]
            position_lower=vector("position_lower"),  # type: ignore[arg-type]
            position_upper=vector("position_upper"),  # type: ignore[arg-type]
            velocity_limit=vector("velocity_limit"),  # type: ignore[arg-type]
            effort_limit=vector("effort_limit"),  # type: ignore[arg-type]
            acceleration_limit=vector("acceleration_limit", optional=True),
            sensor_site=None if sensor[0] is None else str(sensor[0]),
            sensor_force=None if sensor[1] is None else str(sensor[1]),
            sensor_torque=None if sensor[2] is None else str(sensor[2]),
            gripper_actuator=str(_required(robot, "gripper.actuator")),
            gripper_open=float(_required(robot, "gripper.open")),
            gripper_closed=float(_required(robot, "gripper.closed")),
            tool_body=_tool_body(model_path, name, _where(robot, "model")),
            where=robot.where,
            max_contact_force=_positive(robot, "max_contact_force"),
            max_contact_force_where=_where(robot, "max_contact_force"),
            safe_outputs=_safe_outputs(robot),
        )


def _safe_outputs(robot: Parameter) -> tuple[tuple[str, bool], ...]:
    """``safe_outputs`` as (output, value) pairs, in the descriptor's order."""
    if "safe_outputs" not in robot:
        return ()
    out = []
    for member in robot["safe_outputs"]:
        value = member.value
        if not isinstance(value, bool):
            raise WorkbenchError(f"robot descriptor: safe output '{member.id}' is "
                                 f"{value!r}, not true or false", member.where)
        out.append((str(member.id), value))
    return tuple(out)


# ---------------------------------------------------------------- catalogue

def list_robots() -> list[str]:
    """Names of the robots in ``robots/`` (folders with a ``robot.xml``)."""
    return sorted(p.parent.name for p in ROBOTS_DIR.glob("*/robot.xml"))


def robot_dir(name: str) -> Path:
    """The folder of robot `name` (holds ``robot.xml`` and its MJCF)."""
    if name not in list_robots():
        raise WorkbenchError(f"unknown robot '{name}'; available: {', '.join(list_robots())}")
    return ROBOTS_DIR / name


@cache
def robot_description(name: str) -> RobotDescription:
    """The description of robot `name` in ``robots/`` (read once per process)."""
    from ..model import Library

    lib = Library().load(CORE_DIR, robot_dir(name) / "robot.xml")
    if "robot" not in lib:
        raise WorkbenchError("robot descriptor defines no 'robot'",
                             str(robot_dir(name) / "robot.xml"))
    return RobotDescription.from_parameter(lib["robot"])


# ---------------------------------------------------------------- reading members

def _member(robot: Parameter, dotted: str) -> Parameter | None:
    node: Any = robot
    for key in dotted.split("."):
        if key not in node:
            return None
        node = node[key]
    return node


def _value(robot: Parameter, dotted: str) -> Any:
    member = _member(robot, dotted)
    return None if member is None else member.value


def _where(robot: Parameter, dotted: str) -> str | None:
    member = _member(robot, dotted)
    return (member.where if member is not None else None) or robot.where


def _required(robot: Parameter, dotted: str) -> Any:
    value = _value(robot, dotted)
    if value is None:
        raise WorkbenchError(f"robot descriptor: '{dotted}' is undefined", _where(robot, dotted))
    return value


def _positive(robot: Parameter, dotted: str) -> float | None:
    """An optional limit: None, or a number above zero."""
    value = _value(robot, dotted)
    if value is None:
        return None
    if not float(value) > 0.0:  # NaN too
        raise WorkbenchError(f"robot descriptor: '{dotted}' must be above 0, not {value}",
                             _where(robot, dotted))
    return float(value)


def _model_path(robot: Parameter, name: str) -> str:
    """The MJCF named by ``model``: absolute, or beside the file that set it (the
    robot's folder when it was set from Python)."""
    model = Path(str(_required(robot, "model")))
    if not model.is_absolute():
        where = _where(robot, "model")
        source = Path(where.rsplit(":", 1)[0]) if where else None
        folder = (source.parent if source is not None and source.is_file()
                  else ROBOTS_DIR / name)
        model = folder / model
    model = model.resolve()
    if not model.is_file():
        raise WorkbenchError(f"robot model '{model}' does not exist", _where(robot, "model"))
    return str(model)


def _tool_body(model_path: str, name: str, where: str | None) -> str:
    import mujoco

    try:
        spec = mujoco.MjSpec.from_file(model_path)
    except ValueError as err:   # MuJoCo's message names the MJCF's own line
        raise WorkbenchError(f"robot model '{model_path}': {err}", where) from None
    texts = {t.name: t.data for t in spec.texts}
    return texts.get("tool_body", f"{name}_hand")

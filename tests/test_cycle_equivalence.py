"""The control cycle computes what it computed before it was made faster.

tests/data/cycles.npz was recorded by scripts/record_cycles.py with the code of
the commit before the speed-ups of issue 15 (its docstring says how): runs of
applications on the simulated panda (every reading the controller took, every
command it gave, the task targets after each cycle) and bench_control's
3-level stack (its inputs and q̇ per cycle, by each method, and its priority
report). Here the current code is given the same inputs: the readings are
replayed into a new control loop (`ReplayRobot`: the recorded robot, not a
stand-in for one; the plant's answers are the recorded ones), the stack is
solved on the recorded states, and every q̇ must agree to 1e-9.

The library is loaded from the skills/ files recorded with the fixture (the
applications and library skills change); if the robot's descriptor or a scene
changes (limits, geometry), record the fixture again with the code before it.
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from workbench.execution.control_loop import ControlLoop
from workbench.robot import RobotInterface, RobotState

ROOT = Path(__file__).resolve().parent.parent
FIXTURE = ROOT / "tests" / "data" / "cycles.npz"
TOLERANCE = 1e-9


def _recorder() -> Any:
    """scripts/record_cycles.py: the scenarios, built as they were recorded."""
    spec = importlib.util.spec_from_file_location("record_cycles",
                                                  ROOT / "scripts" / "record_cycles.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules.setdefault("record_cycles", module)
    spec.loader.exec_module(module)
    return module


record = _recorder()


@pytest.fixture(scope="module")
def recorded() -> dict[str, np.ndarray]:
    with np.load(FIXTURE) as data:
        return {key: data[key] for key in data.files}


def skills_of(recorded: dict[str, np.ndarray]) -> dict[str, str]:
    """The skills/ folder's DSL files as they were recorded, but the robot prototype as
    it is now: the robot's descriptor is loaded as it is now, and it edits that
    prototype's members (a member added to both must load)."""
    skills = dict(zip(recorded["skills/paths"].tolist(), recorded["skills/texts"].tolist(),
                      strict=True))
    skills["core/robot.xml"] = (ROOT / "skills" / "core" / "robot.xml").read_text()
    return skills


class ReplayRobot(RobotInterface):
    """The recorded robot: its readings, cycle by cycle, and its gripper's answers;
    the commands it is given are kept. q̇ was not recorded (the controller uses it
    for no command; the loop's safety check only asks that it be finite): it reads
    zero, so a cycle whose command came to depend on it commands other velocities."""

    def __init__(self, data: dict[str, np.ndarray], name: str, rate: float) -> None:
        self.joints = [f"joint{i + 1}" for i in range(7)]
        self.rate, self.period = rate, 1.0 / rate
        self.data = {key.split("/", 1)[1]: value for key, value in data.items()
                     if key.startswith(f"run:{name}/")}
        self.index = 0
        self.names = [str(n) for n in self.data["input_names"]]
        self.moving = [(int(c), bool(m)) for c, m in self.data["moving"]]
        self.commands: list[tuple[int, np.ndarray]] = []
        self.outputs_set: dict[str, bool] = {}

    def read(self) -> RobotState:
        i, d = self.index, self.data
        inputs = dict(zip(self.names, d["inputs"][i].tolist(), strict=True))
        return RobotState(float(d["time"][i]), d["q"][i].copy(), np.zeros(7),
                          d["wrench"][i].copy(), inputs, float(d["gripper"][i]))

    def command(self, qdot: np.ndarray) -> None:
        self.commands.append((self.index, np.array(qdot, dtype=float)))

    def set_output(self, name: str, value: bool) -> None:
        self.outputs_set[name] = value

    def outputs(self) -> dict[str, bool]:
        return dict(self.outputs_set)

    def gripper(self, opening: float) -> None:
        pass  # the recorded readings carry the gripper's opening

    def gripper_moving(self) -> bool:
        assert self.moving, f"cycle {self.index}: gripper_moving asked more often than recorded"
        cycle, moving = self.moving.pop(0)
        assert cycle == self.index, (f"gripper_moving asked in cycle {self.index}, "
                                     f"recorded in cycle {cycle}")
        return moving

    def wait_cycle(self) -> None:
        self.index += 1


@pytest.mark.parametrize("name", list(record.RUNS))
def test_a_replayed_run_commands_the_recorded_velocities(
        recorded: dict[str, np.ndarray], name: str) -> None:
    skill, scene, rate, timeout, xml, status, event = (
        str(v) for v in recorded[f"run:{name}/meta"])
    robot = ReplayRobot(recorded, name, float(rate))
    lib = record.load(xml, skills_of(recorded))
    loop = record.run_loop(lib, skill, scene, robot, robot.data["q"][0])
    task_sets = [str(s) for s in robot.data["task_sets"]]
    desired_end = robot.data["desired_end"]
    seen: list[tuple[str, np.ndarray]] = []

    def observe(lp: ControlLoop) -> None:
        names, values = record.task_targets(lp)
        seen.append(("|".join(names), values))

    loop.observers.append(observe)
    result = loop.run(timeout=float(timeout))

    assert (result.status, str(result.event)) == (status, event)
    assert result.cycles == len(robot.data["task_set"])
    for i, (names, values) in enumerate(seen):  # the task targets after each cycle
        assert names == task_sets[robot.data["task_set"][i]], f"cycle {i}: other tasks"
        start = desired_end[i - 1] if i else 0
        np.testing.assert_allclose(values, robot.data["desired"][start:desired_end[i]],
                                   rtol=0, atol=TOLERANCE, err_msg=f"cycle {i}: targets")
    assert [c for c, _ in robot.commands] == robot.data["command_cycle"].tolist()
    got = np.array([q for _, q in robot.commands])
    worst = np.abs(got - robot.data["commands"]).max(axis=1)
    assert worst.max() <= TOLERANCE, (f"cycle {int(np.argmax(worst))}: q̇ differs by "
                                      f"{worst.max():.2e}")
    assert np.abs(robot.data["commands"]).max() > 0.05  # the recording moves the arm


@pytest.fixture(scope="module")
def three_levels(recorded: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    prefix = "stack:three_levels/"
    return {k[len(prefix):]: v for k, v in recorded.items() if k.startswith(prefix)}


def _restore(stack: Any, data: dict[str, np.ndarray], i: int) -> None:
    stack.previous[:] = data["previous"][i]
    commanded = data["commanded"][i]
    stack.commanded = None if np.isnan(commanded).any() else commanded.copy()


@pytest.mark.parametrize("method", ["hierarchical", "sequential"])
def test_the_three_level_stack_solves_the_recorded_states_as_before(
        recorded: dict[str, np.ndarray], three_levels: dict[str, np.ndarray],
        method: str) -> None:
    stack, levels, _home = record.stack_setup(skills_of(recorded))
    stack.solver.method = method
    expected = three_levels["qdot" if method == "hierarchical" else "sequential"]
    for i in range(len(expected)):
        _restore(stack, three_levels, i)
        result = stack.solve(levels, record.STACK_DT, q=three_levels["q"][i],
                             wrench=three_levels["wrench"][i])
        assert result.ok, f"cycle {i}: {result.status}"
        np.testing.assert_allclose(result.qdot, expected[i], rtol=0, atol=TOLERANCE,
                                   err_msg=f"cycle {i}")
        if method == "hierarchical":  # the report, computed when read, as before
            report = np.array([[lv.rank, lv.residual, lv.sacrificed] for lv in result.levels])
            np.testing.assert_allclose(report.ravel(), three_levels["report"][i], rtol=0,
                                       atol=TOLERANCE, err_msg=f"cycle {i}: report")
    assert three_levels["report"].reshape(len(expected), -1, 3)[:, :, 2].any()  # a conflict


def test_the_weighted_solve_of_the_recorded_states_is_as_before(
        recorded: dict[str, np.ndarray], three_levels: dict[str, np.ndarray]) -> None:
    from workbench.control import WeightedSolver

    stack, levels, _home = record.stack_setup(skills_of(recorded))
    weighted = WeightedSolver(stack)
    tasks = weighted.weigh(levels)
    for i in range(len(three_levels["weighted"])):
        _restore(stack, three_levels, i)
        stack.tree.update(three_levels["q"][i])
        stack.update(levels, record.STACK_DT, three_levels["wrench"][i])
        np.testing.assert_allclose(weighted.solve(tasks, record.STACK_DT),
                                   three_levels["weighted"][i], rtol=0, atol=TOLERANCE,
                                   err_msg=f"cycle {i}")


def test_the_velocity_bounds_of_recorded_states_are_as_before(
        recorded: dict[str, np.ndarray]) -> None:
    from workbench.control import Stack

    data = {k.split("/", 1)[1]: v for k, v in recorded.items() if k.startswith("bounds/")}
    stack, _levels, _home = record.stack_setup(skills_of(recorded))
    plain = Stack(stack.tree, stack.lower, stack.upper, stack.velocity_limit)
    past = 0
    for i, q in enumerate(data["q"]):
        dt = float(data["dt"][i])
        stack.tree.update(q)
        past += bool(np.any((q > stack.upper) | (q < stack.lower)))
        _restore(stack, data, i)
        lower, upper = stack.velocity_bounds(dt)
        np.testing.assert_allclose(np.concatenate((lower, upper)),
                                   np.concatenate((data["lower"][i], data["upper"][i])),
                                   rtol=0, atol=TOLERANCE, err_msg=f"state {i}")
        np.testing.assert_allclose(stack.commanded, data["commanded_after"][i], rtol=0,
                                   atol=TOLERANCE, err_msg=f"state {i}: commanded")
        np.testing.assert_allclose(np.concatenate(plain.velocity_bounds(dt)), data["plain"][i],
                                   rtol=0, atol=TOLERANCE, err_msg=f"state {i}: no acceleration")
    assert 0 < past < len(data["q"])  # within the limits and past them

"""Record control cycles for tests/test_cycle_equivalence.py (tests/data/cycles.npz).

    PYTHONPATH=/path/to/old/checkout python scripts/record_cycles.py [OUT.npz]

Run it against the code whose cycle is the reference (a `git worktree` of the
commit before a speed-up): what it records is what that code computed, and the
test checks that the current code computes the same on the same inputs.

Two kinds of scenario:

- ``run:<name>``: an application run by a `ControlLoop` on the simulated panda.
  Every robot reading (q, wrench, inputs, gripper opening; not q̇, which the
  controller does not read), every ``gripper_moving`` answer and every command
  is recorded, and after each cycle the desired values of the active tasks (the
  task targets, by task). The test replays the readings into a new loop: same
  events, same tasks and targets, and it checks each command.
- ``stack:<name>``: the 3-level stack of benchmarks/bench_control.py (a force
  task on z, a velocity feed-forward task on x, a 6-coordinate hold), 300 cycles
  on the trajectory it commands, read with noise. Per cycle the inputs (q, the
  wrench, the last q̇, the commanded position) and what the cycle gives: q̇ of the
  hierarchical and the sequential method and of mink's weighted solve, and the
  priority report (rank, residual, sacrificed per level).
- ``bounds``: the stack's q̇ bounds at random states (within the joint limits and
  past them, with and without acceleration limits, at 250 Hz and 1 kHz).

The DSL files of the skills/ folder are recorded too, and both sides load the
library from them (the applications and library skills change: a run is
replayed with the skills it was recorded with); the robot's descriptor and
scenes are the current ones. The scenario builders below are imported by the
test, so both sides build the loops and stacks the same way.
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

import workbench as wb
from workbench.control import Stack, Task, WeightedSolver
from workbench.execution.control_loop import ControlLoop
from workbench.kinematics import FrameTree
from workbench.robot import RobotDescription, RobotInterface, RobotState
from workbench.sim.scene import build_kinematic_model
from workbench.spec import loop_from_parameters, task_from_parameters

OUT = Path(__file__).resolve().parent.parent / "tests" / "data" / "cycles.npz"

SHUTTLE = ('<library><clone id="shuttle" prototype="sequence_skill"><member id="skills">'
           '<clone id="m0" prototype="lin_motion"><member id="tool">grip_point</member>'
           '<member id="target">component_1</member>'
           '<member id="offsets">0, 0, 0.1, 0, 0, 0</member></clone>'
           '<clone id="m1" prototype="lin_motion"><member id="tool">grip_point</member>'
           '<member id="target">component_2</member>'
           '<member id="offsets">0, 0, 0.1, 0, 0, 0</member></clone>'
           '</member></clone></library>')

# name: (skill, scene, rate (Hz), timeout (s), library XML of the application or "")
RUNS: dict[str, tuple[str, str, float, float, str]] = {
    "peg_in_hole": ("peg_in_hole", "peg_in_hole", 250.0, 6.0, ""),  # force guard, insertion
    "pick_and_place": ("pick_and_place", "tabletop", 250.0, 3.1, ""),  # gripper, grasp
    "shuttle_1khz": ("shuttle", "tabletop", 1000.0, 0.3, SHUTTLE),  # bench_run's, at 1 kHz
}

STACK_SKILLS = """<library>
  <clone id="bench_force" prototype="cartesian">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="tasks">
      <clone id="task" prototype="task">
        <member id="coordinates">z</member>
        <member id="desired">-5</member>
        <member id="controller_assignments">
          <clone prototype="controller_assignment">
            <member id="controller"><clone prototype="force_controller"/></member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>
  <clone id="bench_velocity" prototype="cartesian">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="tasks">
      <clone id="task" prototype="task">
        <member id="coordinates">x</member>
        <member id="controller_assignments">
          <clone prototype="controller_assignment">
            <member id="controller">
              <clone prototype="velocity_feedforward_controller">
                <member id="velocity">0.02</member>
              </clone>
            </member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>
  <clone id="bench_hold" prototype="cartesian_tracking">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="offsets">0.1, 0.0, 0.2, 3.14159, 0, 0</member>
  </clone>
</library>
"""
STACK_CYCLES = 300
STACK_DT = 0.004
BOUNDS_STATES = 120


# -- builders (shared with the test) ----------------------------------------------------

def skills_of(folder: Path) -> dict[str, str]:
    """The text of every DSL file under `folder` (the skills/ folder), by relative path."""
    return {str(p.relative_to(folder)): p.read_text() for p in sorted(folder.rglob("*.xml"))}


def load(xml: str, skills: dict[str, str]) -> wb.Library:
    """The library as ``wb.load(library=True, robot="panda")`` loads it, from the
    recorded `skills` (the skills/ folder's files as they were: the applications and
    library skills change), with the application `xml` (if any) on top."""
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "skills"
        for name, text in skills.items():
            (folder / name).parent.mkdir(parents=True, exist_ok=True)
            (folder / name).write_text(text)
        paths = [folder, wb.robot_descriptor("panda")]
        if xml:
            paths.append(Path(tmp) / "app.xml")
            paths[-1].write_text(xml)
        lib = wb.Library()
        lib.load(*paths)
        return lib


def run_loop(lib: wb.Library, skill: str, scene: str, robot: RobotInterface,
             q0: np.ndarray) -> ControlLoop:
    """A control loop of `skill` on `robot`, over a fresh tree of `scene` posed at `q0`."""
    description = RobotDescription.from_parameter(lib["robot"])
    tree = FrameTree(build_kinematic_model(description, scene), description.joints)
    tree.update(q0)
    return ControlLoop(lib[skill], lib["robot"], robot, tree)


def task_targets(loop: ControlLoop) -> tuple[list[str], np.ndarray]:
    """The active tasks (by skill path and task name, in priority order) and their
    desired values, concatenated."""
    order = loop.root.task_order()
    names = [f"{skill.path}:{task.name}" for skill, task in order]
    values = [np.asarray(task.desired, dtype=float) for _skill, task in order]
    return names, (np.concatenate(values) if values else np.zeros(0))


def stack_setup(skills: dict[str, str]) -> tuple[Stack, list[list[Task]], np.ndarray]:
    """bench_control's stack: its three levels, as the execution loop builds the stack."""
    lib = load(STACK_SKILLS, skills)
    tree = FrameTree(build_kinematic_model("panda", "tabletop"), lib["robot"]["joints"].value)
    home = np.array(lib["robot"]["home"].value)
    tree.update(home)
    levels = []
    for skill_id, task_path in (("bench_force", ("tasks", "task")),
                                ("bench_velocity", ("tasks", "task")),
                                ("bench_hold", ("tasks", "tracking_task"))):
        skill = lib[skill_id]
        loop = loop_from_parameters(tree, skill["kinematic_elements"][0])
        param = skill[task_path[0]][task_path[1]]
        levels.append([task_from_parameters(param, skill=skill, loop=loop)])
    stack = Stack.from_robot(lib["robot"], tree, report="lazy", acceleration=True)
    return stack, levels, home


# -- recording ------------------------------------------------------------------------

class RecordingRobot(RobotInterface):
    """The simulated robot, every reading, answer and command written down."""

    def __init__(self, robot: Any) -> None:
        self.inner = robot
        self.joints, self.rate, self.period = robot.joints, robot.rate, robot.period
        self.world = robot.world
        self.states: list[RobotState] = [robot.read()]  # one per cycle
        self.moving: list[tuple[int, bool]] = []
        self.commands: list[tuple[int, np.ndarray]] = []

    def read(self) -> RobotState:
        return self.inner.read()

    def command(self, qdot: np.ndarray) -> None:
        self.commands.append((len(self.states) - 1, np.array(qdot, dtype=float)))
        self.inner.command(qdot)

    def set_output(self, name: str, value: bool) -> None:
        self.inner.set_output(name, value)

    def outputs(self) -> dict[str, bool]:
        return self.inner.outputs()

    def gripper(self, opening: float) -> None:
        self.inner.gripper(opening)

    def gripper_moving(self) -> bool:
        moving = bool(self.inner.gripper_moving())
        self.moving.append((len(self.states) - 1, moving))
        return moving

    def wait_cycle(self) -> None:
        self.inner.wait_cycle()
        self.states.append(self.inner.read())


def record_run(name: str, skills: dict[str, str]) -> dict[str, np.ndarray]:
    skill, scene, rate, timeout, xml = RUNS[name]
    lib = load(xml, skills)
    robot = RecordingRobot(wb.MujocoRobot("panda", scene, rate=rate))
    loop = run_loop(lib, skill, scene, robot, robot.states[0].q)
    sets: dict[str, int] = {}  # each set of active tasks ("|"-joined), numbered
    which: list[int] = []  # per cycle: its set of tasks
    desired: list[np.ndarray] = []

    def observe(lp: ControlLoop) -> None:
        names, values = task_targets(lp)
        which.append(sets.setdefault("|".join(names), len(sets)))
        desired.append(values)

    loop.observers.append(observe)
    result = loop.run(timeout=timeout)
    cycles = result.cycles
    states = robot.states[:cycles + 1]
    inputs = sorted({k for s in states for k in s.inputs})
    print(f"{name}: {result.status} {result.event} after {cycles} cycles, "
          f"{len(result.trace.events)} events, {len(robot.commands)} commands")
    return {
        f"{name}/meta": np.array([skill, scene, str(rate), str(timeout), xml, result.status,
                                  str(result.event)]),
        f"{name}/time": np.array([s.time for s in states]),
        f"{name}/q": np.array([s.q for s in states]),
        f"{name}/wrench": np.array([s.wrench for s in states]),
        f"{name}/gripper": np.array([s.gripper for s in states]),
        f"{name}/input_names": np.array(inputs, dtype=str),
        f"{name}/inputs": np.array([[s.inputs.get(k, False) for k in inputs] for s in states],
                                   dtype=bool).reshape(len(states), len(inputs)),
        f"{name}/moving": np.array(robot.moving, dtype=int).reshape(-1, 2),
        f"{name}/command_cycle": np.array([c for c, _ in robot.commands], dtype=int),
        f"{name}/commands": np.array([q for _, q in robot.commands]),
        f"{name}/task_sets": np.array(list(sets), dtype=str),
        f"{name}/task_set": np.array(which, dtype=int),
        f"{name}/desired": np.concatenate(desired),
        f"{name}/desired_end": np.cumsum([len(d) for d in desired]),
    }


def record_stack(skills: dict[str, str], name: str = "three_levels") -> dict[str, np.ndarray]:
    stack, levels, home = stack_setup(skills)
    weighted = WeightedSolver(stack)
    tasks = weighted.weigh(levels)
    rng = np.random.default_rng(0)
    q = home.copy()
    rows: dict[str, list[np.ndarray]] = {k: [] for k in (
        "q", "wrench", "previous", "commanded", "qdot", "sequential", "weighted", "report")}
    for _ in range(STACK_CYCLES):
        wrench = rng.normal(0.0, 1.0, 6)
        wrench[2] -= 4.0
        q_now = q + rng.normal(0.0, 1e-3, 7)
        previous = stack.previous.copy()
        commanded = np.full(7, np.nan) if stack.commanded is None else stack.commanded.copy()
        stack.solver.method = "sequential"
        sequential = stack.solve(levels, STACK_DT, q=q_now, wrench=wrench).qdot.copy()
        stack.previous[:] = previous
        stack.commanded = None if np.isnan(commanded).any() else commanded.copy()
        mink_qdot = weighted.solve(tasks, STACK_DT)  # the tasks updated at q_now
        stack.solver.method = "hierarchical"
        result = stack.solve(levels, STACK_DT, q=q_now, wrench=wrench)
        for key, value in (("q", q_now), ("wrench", wrench), ("previous", previous),
                           ("commanded", commanded), ("qdot", result.qdot),
                           ("sequential", sequential), ("weighted", mink_qdot)):
            rows[key].append(np.array(value, dtype=float))
        rows["report"].append(np.array([[lv.rank, lv.residual, lv.sacrificed]
                                        for lv in result.levels], dtype=float).ravel())
        q = q + result.qdot * STACK_DT
    print(f"stack {name}: {STACK_CYCLES} cycles")
    return {f"stack:{name}/{k}": np.array(v) for k, v in rows.items()}


def record_bounds(skills: dict[str, str]) -> dict[str, np.ndarray]:
    """`Stack.velocity_bounds` at random states, within the limits and past them, with
    and without acceleration limits, at 250 Hz and 1 kHz."""
    stack, _levels, _home = stack_setup(skills)
    plain = Stack(stack.tree, stack.lower, stack.upper, stack.velocity_limit)
    rng = np.random.default_rng(1)
    rows: dict[str, list[Any]] = {k: [] for k in (
        "q", "dt", "previous", "commanded", "lower", "upper", "commanded_after", "plain")}
    for i in range(BOUNDS_STATES):
        dt = (0.004, 0.001)[i % 2]
        margin = 0.0 if i % 3 else 0.2  # every third state may be past a limit
        q = rng.uniform(stack.lower - margin, stack.upper + margin)
        previous = rng.uniform(-1.0, 1.0, 7) * stack.velocity_limit
        commanded = q + rng.normal(0.0, 0.03, 7) if i % 4 else np.full(7, np.nan)
        stack.tree.update(q)
        stack.previous[:] = previous
        stack.commanded = None if i % 4 == 0 else commanded.copy()
        lower, upper = stack.velocity_bounds(dt)
        plain_bounds = plain.velocity_bounds(dt)
        for key, value in (("q", q), ("dt", dt), ("previous", previous),
                           ("commanded", commanded), ("lower", lower), ("upper", upper),
                           ("commanded_after", stack.commanded),
                           ("plain", np.concatenate(plain_bounds))):
            rows[key].append(np.array(value, dtype=float))
    print(f"bounds: {BOUNDS_STATES} states")
    return {f"bounds/{k}": np.array(v) for k, v in rows.items()}


def main() -> None:
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else OUT
    print(f"recording with workbench from {Path(wb.__file__).parent}")
    skills = skills_of(Path(wb.__file__).resolve().parent.parent / "skills")
    arrays: dict[str, np.ndarray] = {"skills/paths": np.array(list(skills), dtype=str),
                                     "skills/texts": np.array(list(skills.values()), dtype=str)}
    for name in RUNS:
        arrays.update({f"run:{k}": v for k, v in record_run(name, skills).items()})
    arrays.update(record_stack(skills))
    arrays.update(record_bounds(skills))
    out.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(out, **arrays)
    print(f"wrote {out} ({out.stat().st_size / 1024:.0f} KiB)")


if __name__ == "__main__":
    main()

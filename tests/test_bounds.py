"""Bounds (issue 12): a `bound_task` keeps coordinates inside [lower, upper] as inequality
rows at its priority level (workbench.control.bound_task). Against a small stack
integrated cycle by cycle, then in the tabletop scene with the library's keep_above and
bounded_lin (skills/library/bounds.xml)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import workbench as wb
from workbench.control import JointTask, Stack
from workbench.control.bound_task import BoundTask
from workbench.dsl.reader import display_path
from workbench.kinematics import FrameTree
from workbench.session import Session
from workbench.sim.scene import build_kinematic_model
from workbench.spec import loop_from_parameters, task_from_parameters

DT = 0.004

SKILLS = """<library>
  <clone id="t_keep_above" prototype="concurrency_skill">
    <member id="skills">
      <clone id="above" prototype="keep_above">
        <member id="tool">grip_point</member>
        <member id="height">0.3</member>
      </clone>
      <clone id="down" prototype="relative_lin">
        <member id="tool">grip_point</member>
        <member id="offsets">0.1, 0.05, -0.3, 0, 0, 0</member>
      </clone>
      <clone id="timer" prototype="idle_duration"><member id="duration">2.5</member></clone>
    </member>
  </clone>
  <clone id="t_down_over_keep_above" prototype="concurrency_skill">
    <member id="skills">
      <clone id="down" prototype="relative_lin">
        <member id="tool">grip_point</member>
        <member id="offsets">0, 0, -0.25, 0, 0, 0</member>
      </clone>
      <clone id="above" prototype="keep_above">
        <member id="tool">grip_point</member>
        <member id="height">0.3</member>
      </clone>
    </member>
  </clone>
  <clone id="t_bounded_lin_out" prototype="concurrency_skill">
    <member id="skills">
      <clone id="move" prototype="bounded_lin">
        <member id="tool">grip_point</member>
        <member id="target">component_2</member>
        <member id="offsets">0, 0, 0.05, 0, 0, 0</member>
        <member id="lower">0.2</member>
      </clone>
      <clone id="timer" prototype="idle_duration"><member id="duration">3</member></clone>
    </member>
  </clone>
  <clone id="t_bounded_lin_in" prototype="bounded_lin">
    <member id="tool">grip_point</member>
    <member id="target">component_2</member>
    <member id="offsets">0, 0, 0.25, 0, 0, 0</member>
    <member id="lower">0.2</member>
  </clone>
  <clone id="t_lower_above_upper" prototype="cartesian_bound">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="lower">0.3</member>
    <member id="upper">0.2</member>
  </clone>
  <clone id="t_two_lower_values" prototype="cartesian_bound">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="lower">0.1, 0.2</member>
  </clone>
</library>
"""


@pytest.fixture(scope="module")
def skills_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = Path(tmp_path_factory.mktemp("bounds")) / "bounds_tests.xml"
    path.write_text(SKILLS)
    return path


@pytest.fixture(scope="module")
def lib(skills_file: Path) -> wb.Library:
    return wb.load(skills_file, library=True, robot="panda")


@pytest.fixture(scope="module")
def home(lib: wb.Library) -> np.ndarray:
    return np.array(lib["robot"]["home"].value)


@pytest.fixture
def tree(lib: wb.Library, home: np.ndarray) -> FrameTree:
    tree = FrameTree(build_kinematic_model("panda", "tabletop"), lib["robot"]["joints"].value)
    tree.update(home)
    return tree


@pytest.fixture
def stack(lib: wb.Library, tree: FrameTree) -> Stack:
    return Stack.from_robot(lib["robot"], tree)


def tracking(lib: wb.Library, tree: FrameTree, name: str, **edits: str):
    """A position task of grip_point relative to component_1 (and its loop)."""
    skill = lib["cartesian_tracking"].clone(name, tool="grip_point", target="component_1",
                                           **edits)
    loop = loop_from_parameters(tree, skill["kinematic_elements"][0])
    return task_from_parameters(skill["tasks"]["tracking_task"], skill=skill, loop=loop), loop


def z_of(loop) -> float:
    state = loop.evaluate()
    return float(state.values[loop.coordinates.index("z")])


def integrate(stack: Stack, levels, q: np.ndarray, cycles: int, loop) -> tuple[np.ndarray, list]:
    """q after `cycles` solves, each q̇ integrated over DT; z of `loop` at every cycle."""
    zs, results = [], []
    for _ in range(cycles):
        result = stack.solve(levels, DT, q=q)
        assert result.ok, result.status
        results.append(result)
        q = q + result.qdot * DT
        stack.tree.update(q)
        zs.append(z_of(loop))
    return np.array(zs), results


# ------------------------------------------------------------------ the solver

def test_a_bound_keeps_its_coordinate_inside_while_a_lower_task_pulls_it_out(
        lib, tree, stack, home) -> None:
    pull, loop = tracking(lib, tree, "pull_down", axes="x, z", offsets="0.0, 0.05")
    z0 = z_of(loop)
    floor = z0 - 0.05
    bound = BoundTask(loop, ["z"], [floor], [np.inf], name="floor")
    zs, results = integrate(stack, [[bound], [pull]], home, 400, loop)
    assert zs.min() >= floor - 1e-6                 # kept, every cycle
    assert zs[-1] == pytest.approx(floor, abs=1e-4)  # and the pull did reach it
    first, second = results[-1].levels
    assert first.residual < 1e-12 and not first.sacrificed
    assert second.sacrificed and second.reason == "priority"


def test_without_the_bound_the_same_pull_takes_the_coordinate_out(
        lib, tree, stack, home) -> None:
    pull, loop = tracking(lib, tree, "pull_free", axes="x, z", offsets="0.0, 0.05")
    floor = z_of(loop) - 0.05
    zs, _ = integrate(stack, [[pull]], home, 400, loop)
    assert zs.min() < floor - 0.02


def test_a_bound_yields_to_a_higher_priority_task(lib, tree, stack, home) -> None:
    pull, loop = tracking(lib, tree, "pull_over", axes="x, z", offsets="0.0, 0.05")
    floor = z_of(loop) - 0.05
    bound = BoundTask(loop, ["z"], [floor], [np.inf], name="floor")
    alone = stack.solve([[pull]], DT, q=home)
    zs, results = integrate(stack, [[pull], [bound]], home, 400, loop)
    assert zs.min() < floor - 0.02                  # the higher task took it out
    first, second = results[-1].levels
    assert not first.sacrificed
    assert second.sacrificed and second.reason == "priority" and second.residual > 0.01
    over = stack.solve([[pull], [bound]], DT, q=home)  # the higher task's rows untouched
    assert np.abs(pull.jacobian @ (over.qdot - alone.qdot)).max() < 1e-9


def test_a_bound_inside_its_interval_changes_nothing(lib, tree, stack, home) -> None:
    move, loop = tracking(lib, tree, "move_inside", offsets="0.3, 0.1, 0.4, 3.1, 0, 0.5")
    z0 = z_of(loop)
    roomy = BoundTask(loop, ["x", "z"], [-1.0, z0 - 0.2], [1.0, z0 + 0.2], name="roomy")
    posture = JointTask.posture(tree, home + 0.1)
    without = stack.solve([[move], [posture]], DT, q=home)
    stack.reset()
    above = stack.solve([[roomy], [move], [posture]], DT, q=home)
    stack.reset()
    between = stack.solve([[move], [roomy], [posture]], DT, q=home)
    assert np.abs(above.qdot - without.qdot).max() < 1e-9
    assert np.abs(between.qdot - without.qdot).max() < 1e-9
    assert above.levels[0].residual < 1e-12 and not above.levels[0].sacrificed


def test_a_lazy_report_of_a_bound_reads_as_the_eager_one(lib, tree, home) -> None:
    pull, loop = tracking(lib, tree, "pull_lazy", axes="z", offsets="-0.2")
    bound = BoundTask(loop, ["z"], [z_of(loop) + 0.01], [np.inf], name="lifted")
    eager = Stack.from_robot(lib["robot"], tree).solve([[pull], [bound]], DT, q=home)
    lazy = Stack.from_robot(lib["robot"], tree, report="lazy").solve([[pull], [bound]], DT,
                                                                     q=home)
    assert lazy.levels == eager.levels
    assert eager.levels[1].sacrificed                 # 1 cm below the floor, pulled down


def test_a_coordinate_outside_its_bound_heads_back_at_most_at_max_velocity(
        lib, tree, stack, home) -> None:
    _, loop = tracking(lib, tree, "outside", axes="z", offsets="0")
    z0 = z_of(loop)
    bound = BoundTask(loop, ["z"], [z0 + 0.5], [np.inf], gain=5.0, max_velocity=0.1,
                      name="far")
    result = stack.solve([[bound]], DT, q=home)
    assert bound.velocity_lower[0] == pytest.approx(0.1)
    assert bound.errors["z"] == pytest.approx(0.5)   # how far outside
    assert bound.jacobian @ result.qdot == pytest.approx([0.1], abs=1e-8)


def test_a_bound_reports_as_error_how_far_outside_its_interval_each_coordinate_is(
        lib, tree, home) -> None:
    _, loop = tracking(lib, tree, "errors", axes="z", offsets="0")
    state = loop.evaluate()
    x, z = (float(state.values[loop.coordinates.index(c)]) for c in ("x", "z"))
    bound = BoundTask(loop, ["x", "z"], [x - 0.1, z - 0.3], [x + 0.1, z - 0.2])
    bound.update(state, DT)
    assert bound.errors == pytest.approx({"x": 0.0, "z": -0.2})  # inside; 0.2 above


def test_the_sequential_and_weighted_methods_refuse_a_bound(lib, tree, stack, home) -> None:
    _, loop = tracking(lib, tree, "refused", axes="z", offsets="0")
    bound = BoundTask(loop, ["z"], [0.0], [np.inf], name="floor", where="mine.py:7")
    stack.method = "sequential"
    result = stack.solve([[bound]], DT, q=home)
    assert not result.ok and not result.qdot.any()
    assert result.status == ("mine.py:7: bound task 'floor': the sequential method has no "
                             "inequality rows; run bounds with method='hierarchical'")
    with pytest.raises(wb.WorkbenchError, match="weighted method") as err:
        bound.compute_error(tree.configuration)
    assert err.value.where == "mine.py:7"


def test_bad_bounds_from_python_are_refused(lib, tree) -> None:
    _, loop = tracking(lib, tree, "bad", axes="z", offsets="0")
    with pytest.raises(wb.WorkbenchError, match="lower 0.3 is above upper 0.2 for 'z'"):
        BoundTask(loop, ["z"], [0.3], [0.2], where="mine.py:9")
    with pytest.raises(wb.WorkbenchError, match="2 lower values for 1 coordinates"):
        BoundTask(loop, ["z"], [0.1, 0.2], [1.0])
    with pytest.raises(wb.WorkbenchError, match="unknown coordinate 'q'"):
        BoundTask(loop, ["q"], [0.1], [1.0])


# ------------------------------------------------------------------ the DSL, in the scene

def grip_z(s: Session, result: wb.RunResult) -> np.ndarray:
    """grip_point's z in the robot's base (the control model) at every cycle."""
    zs = []
    for q in result.trace.q:
        s.tree.update(q)
        zs.append(s.tree.relative("panda_link0", "grip_point").translation[2])
    return np.array(zs)


def test_keep_above_keeps_the_tool_above_its_height_while_a_motion_pulls_it_down(
        lib: wb.Library) -> None:
    s = Session(lib, scene="tabletop")
    result = s.run("t_keep_above", timeout=10)
    assert result.event == "succeeded", result.message
    zs = grip_z(s, result)
    assert zs[0] > 0.45                              # it started 18 cm above
    assert zs.min() >= 0.3 - 1e-6                    # never below, every cycle
    assert zs[-1] == pytest.approx(0.3, abs=1e-4)    # the motion pressed it onto the bound
    first = result.trace.levels(len(result.trace) - 1)[0]
    assert first.residual < 1e-12 and not first.sacrificed


def test_a_motion_above_keep_above_in_priority_takes_the_tool_below(
        lib: wb.Library) -> None:
    s = Session(lib, scene="tabletop")
    result = s.run("t_down_over_keep_above", timeout=10)
    assert result.event == "succeeded", result.message
    zs = grip_z(s, result)
    assert zs[-1] == pytest.approx(zs[0] - 0.25, abs=0.0015)   # well below 0.3
    bound = result.trace.levels(len(result.trace) - 1)[1]
    assert bound.sacrificed and bound.reason == "priority"


def test_bounded_lin_stops_at_the_edge_of_its_bound(lib: wb.Library) -> None:
    s = Session(lib, scene="tabletop")
    result = s.run("t_bounded_lin_out", timeout=10)
    assert result.event == "succeeded", result.message       # the timer's
    assert "timer" in result.message
    zs = []
    for q in result.trace.q:
        s.tree.update(q)
        zs.append(s.tree.relative("component_2", "grip_point").translation)
    p = np.array(zs)
    assert p[:, 2].min() >= 0.2 - 1e-6
    assert p[-1] == pytest.approx([0, 0, 0.2], abs=0.0015)  # above the target, at the edge


def test_bounded_lin_to_a_target_inside_its_bound_arrives(lib: wb.Library) -> None:
    s = Session(lib, scene="tabletop")
    result = s.run("t_bounded_lin_in", timeout=10)
    assert result.event == "succeeded", result.message
    s.tree.update(result.trace.q[-1])
    p = s.tree.relative("component_2", "grip_point").translation
    assert p == pytest.approx([0, 0, 0.25], abs=0.0015)


def at(f: Path, needle: str) -> str:
    lines = [i for i, text in enumerate(SKILLS.splitlines(), 1) if needle in text]
    assert len(lines) == 1, (needle, lines)
    return f"{display_path(f)}:{lines[0]}"


def test_a_lower_end_above_the_upper_end_is_refused_where_it_was_given(
        lib: wb.Library, skills_file: Path) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        Session(lib).start("t_lower_above_upper")
    assert err.value.message == "bound task 'bound': lower 0.3 is above upper 0.2 for 'z'"
    assert err.value.where == at(skills_file, '<member id="upper">0.2')


def test_bounds_of_the_wrong_length_are_refused_where_they_were_given(
        lib: wb.Library, skills_file: Path) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        Session(lib).start("t_two_lower_values")
    assert "lower has 2 values; expected 1" in err.value.message
    assert err.value.where == at(skills_file, "0.1, 0.2")


@pytest.mark.parametrize("method", ["sequential", "weighted"])
def test_a_run_with_a_bound_by_another_method_ends_with_error_naming_the_bound(
        lib: wb.Library, method: str) -> None:
    result = Session(lib, scene="tabletop", method=method).run("t_keep_above", timeout=2)
    assert result.event == "error"
    assert result.sim_time < 0.01
    assert "bound task 'bound'" in result.message
    assert "run bounds with method='hierarchical'" in result.message

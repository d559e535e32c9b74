"""The priority solver on problems with known answers, its level reports, and the
stack's limits, bounds and report modes (issue 8's surviving mutants of
workbench/control/solver.py, stack.py, weighted.py; docs/mutation/control_coordination.md)."""

from __future__ import annotations

import numpy as np
import pytest

import workbench as wb
from workbench.control import (
    PositionController,
    PrioritySolver,
    Stack,
    Task,
    VelocityFeedforwardController,
    WeightedSolver,
)
from workbench.kinematics import CartesianChain, FrameTree, JointChain, KinematicLoop
from workbench.sim.scene import build_kinematic_model

METHODS = ["hierarchical", "sequential"]
LOW, HIGH = -np.ones(3), np.ones(3)


def rows(*values: list[float]) -> np.ndarray:
    return np.array(values, dtype=float)


# -- PrioritySolver: exact answers --------------------------------------------------

@pytest.mark.parametrize("method", METHODS)
def test_a_lower_level_gets_what_the_higher_leaves_and_free_joints_stay_still(
        method: str) -> None:
    solver = PrioritySolver(3, method)
    x, ok, status, reports = solver.solve([rows([1, 0, 0]), rows([1, 1, 0])],
                                          [np.array([0.5]), np.array([1.5])], LOW, HIGH)
    # the sequential method's 1e-6 regularization biases a level by up to ~1e-5
    assert ok and x == pytest.approx([0.5, 1.0, 0.0], abs=1e-6 if method == "hierarchical"
                                     else 1e-4)
    assert solver.last_status == status
    if method == "sequential":
        assert status == 1
    assert [(r.level, r.rows, r.rank, r.sacrificed) for r in reports] == [
        (1, 1, 1, False), (2, 1, 1, False)]


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("side", [1.0, -1.0])
def test_a_level_stopped_at_a_bound_leaves_the_levels_below_solvable(
        method: str, side: float) -> None:
    # level 1 asks joint 1 beyond its bound: it stops there; level 2 and the
    # minimal-norm last level still solve with that bound active
    solver = PrioritySolver(3, method)
    x, ok, _, reports = solver.solve([rows([1, 0, 0]), rows([0, 1, 0])],
                                     [np.array([2.0 * side]), np.array([0.5])], LOW, HIGH)
    assert ok and x == pytest.approx([side, 0.5, 0.0], abs=1e-6)
    assert (reports[0].sacrificed, reports[0].reason, reports[1].sacrificed) == (
        True, "limits", False)
    assert reports[0].residual == pytest.approx(1.0, abs=1e-6)


@pytest.mark.parametrize("method", METHODS)
def test_the_last_level_takes_the_smallest_velocity_the_bounds_allow(method: str) -> None:
    lower = np.array([-1.0, -1.0, 0.2])   # joint 3 must move at least 0.2
    x, ok, _, _ = PrioritySolver(3, method).solve([rows([1, 0, 0])], [np.array([0.5])],
                                                  lower, HIGH)
    assert ok and x == pytest.approx([0.5, 0.0, 0.2], abs=1e-6)


@pytest.mark.parametrize("method", METHODS)
def test_a_level_with_one_joint_left_still_uses_it(method: str) -> None:
    x, ok, _, _ = PrioritySolver(2, method).solve(
        [rows([1, 0]), rows([1, 1])], [np.array([0.5]), np.array([1.0])], -np.ones(2),
        np.ones(2))
    assert ok and x == pytest.approx([0.5, 0.5], abs=1e-6)


@pytest.mark.parametrize("method", METHODS)
def test_an_empty_level_is_skipped_and_the_next_one_solved(method: str) -> None:
    x, ok, _, reports = PrioritySolver(3, method).solve(
        [np.zeros((0, 3)), rows([0, 1, 0])], [np.zeros(0), np.array([0.5])], LOW, HIGH)
    assert ok and x == pytest.approx([0.0, 0.5, 0.0], abs=1e-6)
    assert (reports[0].rows, reports[0].residual, reports[0].sacrificed) == (0, 0.0, False)


@pytest.mark.parametrize("method", METHODS)
def test_a_conflicting_lower_level_is_sacrificed_for_priority(method: str) -> None:
    x, ok, _, reports = PrioritySolver(3, method).solve(
        [rows([1, 0, 0]), rows([1, 0, 0])], [np.array([0.5]), np.array([0.8])], LOW, HIGH)
    assert ok and x[0] == pytest.approx(0.5, abs=1e-6)
    assert (reports[1].rank, reports[1].sacrificed, reports[1].reason) == (0, True, "priority")
    assert reports[1].residual == pytest.approx(0.3, abs=1e-6)


def test_no_rows_at_all_give_the_smallest_velocity_within_the_bounds() -> None:
    lower, upper = np.array([0.1, -1.0, -1.0]), np.array([1.0, 1.0, -0.2])
    solver = PrioritySolver(3)
    x, ok, status, reports = solver.solve([np.zeros((0, 3))], [np.zeros(0)], lower, upper,
                                          [("idle",)])
    assert (x.tolist(), ok, status) == ([0.1, 0.0, -0.2], True, 1)
    assert [(r.tasks, r.rows, r.residual, r.sacrificed) for r in reports] == [
        (("idle",), 0, 0.0, False)]
    assert solver.solve([np.zeros((0, 3))], [np.zeros(0)], lower, upper, report=False)[3] == []


@pytest.mark.parametrize("method", METHODS)
def test_without_report_the_solver_reports_nothing(method: str) -> None:
    out = PrioritySolver(3, method).solve([rows([1, 0, 0])], [np.array([0.5])], LOW, HIGH,
                                          report=False)
    assert out[1] and out[3] == []


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("where", ["rows", "velocities"])
def test_a_non_finite_level_fails_with_status_minus_100(method: str, where: str) -> None:
    J, v = rows([1, 0, 0]), np.array([0.5])
    if where == "rows":
        J[0, 1] = np.nan
    else:
        v[0] = np.inf
    x, ok, status, reports = PrioritySolver(3, method).solve([J], [v], LOW, HIGH)
    assert (x.tolist(), ok, status, reports) == ([0.0, 0.0, 0.0], False, -100, [])


@pytest.mark.parametrize("method", METHODS)
def test_infeasible_bounds_fail_with_daqps_exit_flag(method: str) -> None:
    lower = np.array([0.5, -1.0, -1.0])
    upper = np.array([-0.5, 1.0, 1.0])
    solver = PrioritySolver(3, method)
    x, ok, status, reports = solver.solve([rows([0, 1, 0])], [np.array([0.5])], lower, upper)
    assert (x.tolist(), ok, reports) == ([0.0, 0.0, 0.0], False, [])
    assert status < 0 and status != -100 and solver.last_status == status


def test_an_unknown_method_is_refused_naming_the_methods() -> None:
    assert PrioritySolver(3).method == "hierarchical"
    with pytest.raises(ValueError, match=r"^method must be one of hierarchical, sequential, "
                                         r"not 'fast'$"):
        PrioritySolver(3, "fast")


# -- level reports: rank and the sacrifice threshold ----------------------------------

def test_the_reported_rank_ignores_singular_values_below_1e_9_of_the_largest() -> None:
    solver = PrioritySolver(3)
    tiny = solver.level_reports([rows([1.5e-9, 0, 0])], [np.zeros(1)], np.zeros(3))
    assert tiny[0].rank == 1                       # relative to at least 1: counts
    scaled = solver.level_reports([rows([10, 0, 0], [0, 5e-9, 0])], [np.zeros(2)], np.zeros(3))
    assert scaled[0].rank == 1                     # 5e-9 < 1e-9 * 10: does not


def test_a_level_is_sacrificed_above_tolerance_times_one_plus_its_speed() -> None:
    solver = PrioritySolver(1)
    J = rows([1.0])

    def sacrificed(v: float, residual: float) -> bool:
        return solver.level_reports([J], [np.array([v])], np.array([v + residual]))[0].sacrificed

    # threshold 1e-6 * (1 + |v|): 1e-6 at rest, 1e-5 at |v| = 9
    assert sacrificed(0.0, 1.5e-6) and not sacrificed(0.0, 0.5e-6)
    assert not sacrificed(9.0, 5e-6) and sacrificed(9.0, 2e-5)
    assert PrioritySolver(1).tolerance == 1e-6


# -- Stack ------------------------------------------------------------------------

@pytest.fixture(scope="module")
def library() -> wb.Library:
    return wb.load(library=True, robot="panda")


@pytest.fixture
def tree(library: wb.Library) -> FrameTree:
    tree = FrameTree(build_kinematic_model("panda", "tabletop"), library["robot"]["joints"].value)
    tree.update(np.asarray(library["robot"]["home"].value))
    return tree


def limits(tree: FrameTree) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    n = tree.n_joints
    return -2.0 * np.ones(n), 2.0 * np.ones(n), np.ones(n)


@pytest.mark.parametrize("change, message", [
    ({"lower": [0.0] * 6}, "joint limits: 'position_lower' has 6 values for 7 joints"),
    ({"upper": [0.0] * 8}, "joint limits: 'position_upper' has 8 values for 7 joints"),
    ({"velocity_limit": [1.0]}, "joint limits: 'velocity_limit' has 1 values for 7 joints"),
    ({"acceleration_limit": [1.0] * 3},
     "joint limits: 'acceleration_limit' has 3 values for 7 joints"),
    ({"lower": [3.0] * 7}, "joint limits: lower above upper, or a negative velocity limit"),
    ({"velocity_limit": [1.0] * 6 + [-0.1]},
     "joint limits: lower above upper, or a negative velocity limit"),
    ({"limit_gain": 0.0}, "limit_gain must be in (0, 1], not 0.0"),
    ({"limit_gain": 1.5}, "limit_gain must be in (0, 1], not 1.5"),
])
def test_bad_stack_limits_are_refused_naming_what_is_wrong(
        tree: FrameTree, change: dict, message: str) -> None:
    lower, upper, velocity = limits(tree)
    args = {"lower": lower, "upper": upper, "velocity_limit": velocity, **change}
    with pytest.raises(wb.WorkbenchError) as err:
        Stack(tree, args.pop("lower"), args.pop("upper"), args.pop("velocity_limit"), **args)
    assert err.value.message == message


def test_locked_joints_slow_limits_and_a_full_limit_gain_are_accepted(tree: FrameTree) -> None:
    n = tree.n_joints
    stack = Stack(tree, np.zeros(n), np.zeros(n), np.full(n, 0.5), limit_gain=1.0,
                  tolerance=1e-3)
    assert stack.solver.tolerance == 1e-3
    lo, hi = stack.velocity_bounds(0.004)
    assert np.array_equal(lo, hi)


@pytest.fixture
def loop(tree: FrameTree) -> KinematicLoop:
    return KinematicLoop(tree, [JointChain("panda_link0", "panda_flange"),
                                CartesianChain("panda_flange", "grip_point")],
                         [CartesianChain("panda_link0", "component_1"),
                          CartesianChain("component_1", "grip_point", "feature")])


def move(loop: KinematicLoop, velocity: list[float], name: str = "move") -> Task:
    return Task(loop, ["x", "y", "z"], None,
                [(["x", "y", "z"], VelocityFeedforwardController(velocity))], name=name)


def failing(stack: Stack, loop: KinematicLoop) -> object:
    """A cycle whose task asks a non-finite velocity (a controller gone wrong)."""
    task = move(loop, [0.1, 0.0, 0.0])
    stack.update([[task]], 0.004)
    task.velocity[0] = np.nan
    return stack.solve([[task]], 0.004, update=False)


@pytest.mark.parametrize("report", [True, "lazy"])
def test_eager_and_lazy_reports_are_the_same_and_no_report_is_none(
        library: wb.Library, tree: FrameTree, loop: KinematicLoop, report: bool | str) -> None:
    levels = [[move(loop, [0.05, 0.0, 0.0])],
              [Task(loop, ["x"], None, [(["x"], PositionController(1.0, 1.0))], name="hold")]]
    result = Stack.from_robot(library["robot"], tree, report=report).solve(levels, 0.004)
    assert (result.ok, result.status) == (True, "optimal")
    assert [(r.level, r.tasks, r.rows, r.rank, r.sacrificed, r.reason)
            for r in result.levels] == [(1, ("move",), 3, 3, False, None),
                                        (2, ("hold",), 1, 0, True, "priority")]
    assert levels[0][0].compute_error(tree.configuration) == pytest.approx(
        -0.004 * np.array([0.05, 0.0, 0.0]))   # the tasks were updated with this dt
    silent = Stack.from_robot(library["robot"], tree, report=False).solve(levels, 0.004)
    assert silent.ok and silent.levels == []


@pytest.mark.parametrize("report", [True, "lazy", False])
def test_a_failed_solve_reports_no_levels(library: wb.Library, tree: FrameTree,
                                          loop: KinematicLoop, report: bool | str) -> None:
    result = failing(Stack.from_robot(library["robot"], tree, report=report), loop)
    assert (result.ok, result.levels) == (False, [])
    assert result.status == "solver failed (DAQP exit flag -100)"


def accelerating(library: wb.Library, tree: FrameTree) -> Stack:
    return Stack.from_robot(library["robot"], tree, acceleration=True)


def test_after_a_failed_solve_the_next_command_ramps_up_from_rest(
        library: wb.Library, tree: FrameTree, loop: KinematicLoop) -> None:
    stack = accelerating(library, tree)
    step = stack.acceleration_limit * 0.004
    assert not failing(stack, loop).ok
    result = stack.solve([[move(loop, [0.3, 0.0, 0.0])]], 0.004)
    assert result.ok and np.all(np.abs(result.qdot) <= step + 1e-9)


def test_the_commanded_position_integrates_each_command(
        library: wb.Library, tree: FrameTree, loop: KinematicLoop) -> None:
    stack = accelerating(library, tree)
    q0 = np.asarray(library["robot"]["home"].value, dtype=float)
    first = stack.solve([[move(loop, [0.3, 0.0, 0.0])]], 0.004).qdot.copy()
    second = stack.solve([[move(loop, [0.3, 0.0, 0.0])]], 0.004).qdot.copy()
    assert stack.commanded == pytest.approx(q0 + 0.004 * (first + second), abs=1e-12)


def braking(a_dt: np.ndarray, d: np.ndarray, dt: float) -> np.ndarray:
    """The documented braking speed: a dt (sqrt(1 + 2 d / (a dt²)) - 1)."""
    return a_dt * (np.sqrt(1.0 + 2.0 * d / (a_dt * dt)) - 1.0)


def test_acceleration_bounds_brake_for_each_limit_from_the_commanded_position(
        library: wb.Library, tree: FrameTree) -> None:
    stack = accelerating(library, tree)
    dt, a = 0.004, stack.acceleration_limit
    step, vmax = a * dt, stack.velocity_limit
    lower, upper = stack.lower, stack.upper
    measured = np.asarray(library["robot"]["home"].value, dtype=float)
    tree.update(measured)
    # joints 0, 1 close below their upper limit (0 at it), 2, 3 above their lower
    # one (2 at it), 4 beyond its upper limit, 5 below its lower limit, 6 free.
    # The commanded position leads the measured one by 0.01 rad (within the 0.05
    # resync distance): the bounds are of the commanded position.
    commanded = measured.copy()
    commanded[:6] = [upper[0], upper[1] - 0.002, lower[2], lower[3] + 0.002,
                     upper[4] + 0.01, lower[5] - 0.01]
    tree.update(commanded - 0.01 * np.sign(commanded - measured + 1e-12))
    stack.commanded = commanded.copy()
    stack.previous[:] = [-0.5, 0.2, 0.5, -0.2, 0.3, -0.3, 0.0]
    stack.previous[:] = np.clip(stack.previous, -vmax, vmax)
    lo, hi = (b.copy() for b in stack.velocity_bounds(dt))
    # expected, by the rule: braking speeds towards each limit
    d_up, d_lo = np.maximum(upper - commanded, 0.0), np.maximum(commanded - lower, 0.0)
    e_hi = np.minimum(vmax, braking(step, d_up, dt))
    e_lo = np.maximum(-vmax, -braking(step, d_lo, dt))
    prev = stack.previous
    e_hi[4] = min(0.0, prev[4] + step[4])    # beyond: never further out
    e_lo[5] = max(0.0, prev[5] - step[5])
    e_lo = np.minimum(e_lo, e_hi)
    acc_lo, acc_hi = np.clip(prev - step, e_lo, e_hi), np.clip(prev + step, e_lo, e_hi)
    assert lo == pytest.approx(acc_lo, abs=1e-12) and hi == pytest.approx(acc_hi, abs=1e-12)
    assert hi[0] <= 0.0 and lo[2] >= 0.0       # at a limit: no further towards it
    # far from the limits, a command far off the measured position is dropped
    stack.commanded = measured + 0.2
    tree.update(measured)
    stack.previous[:] = 0.0
    lo, hi = stack.velocity_bounds(dt)
    assert stack.commanded == pytest.approx(measured)
    assert hi == pytest.approx(np.minimum(step, vmax)) and lo == pytest.approx(-hi)


def test_reset_forgets_the_last_command(library: wb.Library, tree: FrameTree) -> None:
    stack = accelerating(library, tree)
    step = stack.acceleration_limit * 0.004
    stack.commanded = np.asarray(library["robot"]["home"].value) + 0.01
    stack.reset(np.full(7, 0.1))
    assert stack.commanded is None and stack.previous.tolist() == [0.1] * 7
    lo, hi = stack.velocity_bounds(0.004)
    assert lo == pytest.approx(0.1 - step) and hi == pytest.approx(0.1 + step)
    stack.reset()
    assert stack.commanded is None
    assert stack.previous.tolist() == [0.0] * 7


def test_a_larger_damping_shrinks_the_weighted_answer(
        library: wb.Library, tree: FrameTree, loop: KinematicLoop) -> None:
    stack = Stack.from_robot(library["robot"], tree)
    task = move(loop, [0.05, 0.0, 0.0])
    stack.update([[task]], 0.004)
    light = WeightedSolver(stack).solve([task], 0.004)
    heavy = WeightedSolver(stack, damping=1.0).solve([task], 0.004)
    assert task.jacobian @ light == pytest.approx([0.05, 0.0, 0.0], abs=1e-4)
    assert np.linalg.norm(heavy) < 0.9 * np.linalg.norm(light)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("side", [1.0, -1.0])
def test_the_minimal_norm_last_level_keeps_a_bound_the_levels_above_met(
        method: str, side: float) -> None:
    # q1 + q3 = 0.5 side with |q3| >= 0.4: the smallest q̇ would share it equally
    # (0.25 each), the bound keeps q3 at 0.4 and so q1 at 0.1
    lower, upper = LOW.copy(), HIGH.copy()
    if side > 0:
        lower[2] = 0.4
    else:
        upper[2] = -0.4
    x, ok, _, _ = PrioritySolver(3, method).solve([rows([1, 0, 1])], [np.array([0.5 * side])],
                                                  lower, upper)
    assert ok and x == pytest.approx(side * np.array([0.1, 0.0, 0.4]), abs=1e-4)

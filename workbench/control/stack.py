"""The priority stack: one control cycle from q (and the wrench) to q̇.

This is the entry the coordination layer calls once per cycle::

    stack = Stack.from_robot(lib["robot"], tree)           # once
    result = stack.solve(levels, dt, q=q, wrench=reading)  # every cycle
    robot.command(result.qdot)                              # zeros if not result.ok
    if not result.ok: raise the event "error"

- `levels` -- ``list[list[Task]]``, highest priority first (DESIGN §6:
  depth-first order of the sub-skills of a concurrency, then order within a
  skill). Tasks of one level are solved together (weighted equally).
- `q` -- the measured arm joint positions; `tree.update(q)` is done here
  (pass None if the caller already updated the tree this cycle).
- `wrench` -- the F/T sensor's reading ``[force; torque]`` in the sensor
  frame (``robot.sensor.site``), tared; each force-controlled task gets it
  expressed at its own loop's feature frame (`KinematicLoop.wrench`).

`solve` evaluates every loop once (tasks sharing a loop share the
evaluation), updates the tasks (rows, desired velocities, ``errors``), and
solves the strict hierarchy (`workbench.control.solver`):
joint position limits (``q + q̇ dt`` stays within ``limit_gain`` of the
distance to each limit, as mink's `ConfigurationLimit`) and velocity limits
are hard bounds above all levels; below the last level the remaining freedom
takes the minimal-norm q̇ (add a `JointTask.posture` as the last level for a
posture instead). The result carries the per-level report (`LevelReport`)
for the trace and the viewer.

It never raises in the loop for numerical reasons and never returns NaN:
a failed solve gives ``qdot = 0``, ``ok = False`` and a ``status`` text. A
bound task (`workbench.control.bound_task`) is solved by the hierarchical
method only: the sequential one fails so, its status naming the task's place.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from ..errors import WorkbenchError
from ..kinematics.frames import FrameTree
from ..robot.description import RobotDescription
from .bound_task import BoundTask
from .clip import clip as _clip
from .result import SolveResult
from .solver import PrioritySolver
from .task import Task, update_tasks

_RESYNC = 0.05  # rad: a commanded position this far from the measured one is dropped
_smallest = np.minimum.reduce  # a.min()'s wrapper costs 2x


class Stack:
    """Joint limits, prioritized task levels, and a minimal-norm lowest level.

    Args:
        tree: the controller's frame tree (its joints are the q̇ components).
        lower, upper: joint position limits (rad), one per arm joint.
        velocity_limit: joint velocity bounds (rad/s), one per arm joint.
        acceleration_limit: joint acceleration bounds (rad/s²): each solve's
            q̇ stays within a·dt of the previous one (None: no bound).
        sensor_frame: the F/T sensor's frame, for force-controlled tasks.
        method: ``"hierarchical"`` (DAQP's hierarchical mode) or
            ``"sequential"`` (a cascade of QPs); see `workbench.control.solver`.
        limit_gain: the fraction in (0, 1] of the distance to a position
            limit one cycle may cover (mink's `ConfigurationLimit` gain).
        report: ``True`` computes the per-level report every cycle (rank needs
            an SVD per level), ``"lazy"`` when a result's ``levels`` is first
            read, ``False`` never.
    """

    def __init__(self, tree: FrameTree, lower: Sequence[float], upper: Sequence[float],
                 velocity_limit: Sequence[float], *, sensor_frame: str | None = None,
                 acceleration_limit: Sequence[float] | None = None,
                 method: str = "hierarchical", limit_gain: float = 0.95,
                 tolerance: float = 1e-6, report: bool | str = True) -> None:
        n = tree.n_joints
        self.tree = tree
        self.lower = _vector("position_lower", lower, n)
        self.upper = _vector("position_upper", upper, n)
        self.velocity_limit = _vector("velocity_limit", velocity_limit, n)
        if np.any(self.lower > self.upper) or np.any(self.velocity_limit < 0):
            raise WorkbenchError("joint limits: lower above upper, or a negative velocity limit")
        if not 0.0 < limit_gain <= 1.0:
            raise WorkbenchError(f"limit_gain must be in (0, 1], not {limit_gain}")
        self.limit_gain = limit_gain
        self.acceleration_limit = (None if acceleration_limit is None else
                                   _vector("acceleration_limit", acceleration_limit, n))
        self.previous = np.zeros(n)
        """The q̇ of the last solve (acceleration bounds are relative to it)."""
        self.commanded: np.ndarray | None = None
        """With acceleration limits: the joint positions the commands integrate to (the
        servo's target). The joint limits bound it, not the measured q, which lags it
        (a stiff servo trails by tens of milliseconds): else braking for a limit
        would start late and end in a velocity step."""
        self.sensor_frame = sensor_frame
        self.solver = PrioritySolver(n, method, tolerance)
        self.report = report
        self._qpos = tree.data.qpos
        self._qpos_index = tree.qpos_index
        self._bounds = np.zeros((2, n))  # rows: lower, upper (views below, filled in place)
        # rows: how far the commanded position is inside the braking margins (upper, lower:
        # `_constants`), _RESYNC - |commanded - q|, the distances to the upper limit (twice)
        # and lower one (twice) over a dt²/2, later speeds: one reduction tells a far cycle
        # (rows 0-2), one a usual one (2-6); operands of one shape (a broadcast costs 2x)
        rows = np.zeros((7, n))
        self._far = rows[:3].reshape(-1)  # (a 1-d view: its reduction costs less)
        self._inside = (rows[0], rows[1])  # (views made once: an index costs 0.1 us)
        self._checks, self._gap, self._distance = rows[2:], rows[2], rows[3:]
        self._rows = (self._distance[:2], self._distance[2:])
        self._ones = np.ones((4, n))
        self._cached: tuple[Any, ...] = (None,) * 5  # what the constants are for
        self._constants_now: tuple[np.ndarray, ...] = ()
        self._far_constants: tuple[np.ndarray, ...] = ()
        self._near = 0  # cycles left before the far test is tried again (both paths agree)
        self._moved = np.zeros(n)  # q̇ dt, the commanded position's step
        self._period: tuple[float, np.ndarray] = (0.0, np.zeros(n))
        self._names: list[tuple[str, ...]] = []
        # the last levels (a copy) and their tasks if each holds one plain task, else None
        self._plan: tuple[Sequence[Any], list[Task] | None] = ([], None)
        self.bounds = (self._bounds[0], self._bounds[1])
        """The q̇ bounds of the last solve (lower, upper)."""

    @classmethod
    def from_robot(cls, robot: RobotDescription | Any, tree: FrameTree,
                   **options: Any) -> Stack:
        """A stack with the limits and F/T sensor of a robot's description (or of its
        descriptor parameter, ``lib["robot"]``).

        ``acceleration=True`` also bounds each cycle's change of q̇ by the
        descriptor's ``acceleration_limit`` (as the execution loop does: no
        velocity steps, so no inertial force spikes at the wrist sensor).
        """
        if not isinstance(robot, RobotDescription):
            robot = RobotDescription.from_parameter(robot)
        options.setdefault("sensor_frame", robot.sensor_site)
        if options.pop("acceleration", False) and robot.acceleration_limit is not None:
            options.setdefault("acceleration_limit", robot.acceleration_limit)
        return cls(tree, robot.position_lower, robot.position_upper, robot.velocity_limit,
                   **options)

    @property
    def method(self) -> str:
        return self.solver.method

    @method.setter
    def method(self, name: str) -> None:
        self.solver = PrioritySolver(self.tree.n_joints, name, self.solver.tolerance)

    def velocity_bounds(self, dt: float) -> tuple[np.ndarray, np.ndarray]:
        """q̇ bounds at the tree's configuration: velocity and position limits."""
        q = self._qpos[self._qpos_index]
        lo, hi = self.bounds
        if self.acceleration_limit is None:
            gain = self.limit_gain / dt
            np.multiply(self.lower - q, gain, out=lo)
            np.multiply(self.upper - q, gain, out=hi)
            np.maximum(lo, -self.velocity_limit, out=lo)
            np.minimum(hi, self.velocity_limit, out=hi)
            # outside a limit: head back, at most at full speed
            np.maximum(hi, -self.velocity_limit, out=hi)
            np.minimum(lo, hi, out=lo)
        else:
            self._braking_bounds(q, dt)
        return lo, hi

    def _braking_bounds(self, q: np.ndarray, dt: float) -> None:
        """`velocity_bounds` with acceleration limits, into ``self.bounds``.

        Within the limits (every cycle but those past one) both rows of (distance
        to the upper limit, distance to the lower one) go through each operation at
        once, against constants made once per period, and the clips that cannot
        bind there are left out: the same values as `_braking_bounds_outside`, in a
        third of its operations."""
        a, v = self.acceleration_limit, self.velocity_limit
        cached = self._cached  # the constants' period and limits (the same arrays)
        if (cached[0] != dt or cached[1] is not a or cached[2] is not v
                or cached[3] is not self.upper or cached[4] is not self.lower):
            self._constants(dt)
        step, step_pm, minus, half_pm, limit, limits, resync = self._constants_now
        c = self.commanded
        gap = self._gap
        x = self._distance  # rows: distances to the upper, upper, lower, lower limit / (a dt²/2)
        x_up, x_lo = self._rows
        bounds = self._bounds
        if c is not None:
            np.subtract(c, q, out=gap)
            np.abs(gap, out=gap)
            np.subtract(resync, gap, out=gap)  # < 0 exactly where |c - q| > _RESYNC
            if self._near:  # near a limit lately: the far test every 8th cycle only
                self._near -= 1
            else:
                near_upper, near_lower, far_lo, far_hi = self._far_constants
                inside_upper, inside_lower = self._inside
                np.subtract(near_upper, c, out=inside_upper)
                np.subtract(c, near_lower, out=inside_lower)
                if _smallest(self._far) >= 0.0:  # all beyond the margins: rows -v, v (NaN: no)
                    np.add(self.previous, step_pm, out=bounds)
                    _clip(bounds, far_lo, far_hi, out=bounds)
                    return
                self._near = 7
            # (upper - c, lower - c) / (a dt²/2, -a dt²/2): (upper - c, c - lower) / (a dt²/2)
            # exactly (a negated difference and quotient are exact), >= 0 within the limits
            np.subtract(limits, c, out=x)
            np.divide(x, half_pm, out=x)
            usual = _smallest(self._checks, None) >= 0.0  # NaN: not usual
        if c is None or not usual:
            if c is None or _smallest(gap) < 0.0:
                c = self.commanded = q.copy()  # start, or the servo lost its target
                np.subtract(limits, c, out=x)
                np.divide(x, half_pm, out=x)
            if _smallest(x, None) < 0.0:  # past a limit
                self._braking_bounds_outside(c, step, dt)
                return
        # braking distance (see _braking_bounds_outside): v <= a dt (sqrt(1 + 2 d / (a dt²))
        # - 1), with 2 d / (a dt²) as d / (a dt² / 2): exactly the same value
        ones = self._ones
        np.add(x, ones, out=x)
        np.sqrt(x, out=x)
        np.subtract(x, ones, out=x)
        np.multiply(x, minus, out=x)
        np.maximum(x, limit, out=x)  # rows: -hi, -hi (max(-v, -x) is -min(v, x)), lo, lo
        np.negative(x_up, out=x_up)
        # no velocity step larger than a·dt, within the position bounds
        np.add(self.previous, step_pm, out=bounds)
        _clip(bounds, x_lo, x_up, out=bounds)  # max then min

    def _constants(self, dt: float) -> None:
        """For `_braking_bounds` at period `dt`: a dt, the rows (-a dt, a dt), -a dt,
        (a dt² / 2, -a dt² / 2), -v of the velocity limit, (upper, lower) of the position
        limits (each row twice but the first) and _RESYNC's; made again when `dt` or a
        limit array changes (the limits are read-only: a new array is a change)."""
        a, v = self.acceleration_limit, self.velocity_limit
        assert a is not None
        step = a * dt
        step_pm = np.stack((-step, step))
        minus = np.stack((-step,) * 4)
        half = step * (dt * 0.5)
        half_pm = np.stack((half, half, -half, -half))
        limit = np.stack((-v,) * 4)
        limits = np.stack((self.upper, self.upper, self.lower, self.lower))
        self._cached = (dt, a, v, self.upper, self.lower)
        self._constants_now = (step, step_pm, minus, half_pm, limit, limits,
                               np.full(len(v), _RESYNC))
        # Braking margins: at a distance d to a limit, `_braking_bounds` computes the row
        # g(d) = -a dt (sqrt(d / (a dt²/2) + 1) - 1), each operation rounded monotonically:
        # where g(d0) <= -v (checked here by those operations) max(g(d), -v) is -v bit for
        # bit at every d >= d0 (d0: g = -v solved exactly, plus 1e-7). The far test
        # c <= upper - D, c >= lower + D adds to d0 a margin far above its rounding.
        with np.errstate(all="ignore"):
            d0 = half * ((v / step + 1.0) ** 2 - 1.0) * (1.0 + 1e-7)
            good = (np.multiply(np.sqrt(d0 / half + 1.0) - 1.0, -step) <= -v) & (v > 0.0)
            margin = d0 * (1.0 + 1e-9) + 1e-9 * (1.0 + np.abs(self.upper) + np.abs(self.lower))
            margin = np.where(good & (step > 0.0) & np.isfinite(margin), margin, np.inf)
            self._far_constants = (self.upper - margin, self.lower + margin,  # inf: never
                                   limit[2:].copy(), np.negative(limit[:2]))

    def _braking_bounds_outside(self, q: np.ndarray, step: np.ndarray, dt: float) -> None:
        """`_braking_bounds` at the commanded position `q`, past a limit."""
        lo, hi = self.bounds
        # braking distance: never faster towards a limit than can still stop before
        # it decelerating at `a`. The cycles of braking cover at most
        # dt (v + (v - a dt) + ...) <= dt (v²/(2 a dt) + v), so v <= a dt
        # (sqrt(1 + 2 d / (a dt²)) - 1): the limit is met without passing it and
        # without a step larger than a dt. Outside a limit: do not go further out.
        d_up = np.maximum(self.upper - q, 0.0)
        d_lo = np.maximum(q - self.lower, 0.0)
        np.minimum(self.velocity_limit, step * (np.sqrt(1.0 + 2.0 * d_up / (step * dt)) - 1.0),
                   out=hi)
        np.maximum(-self.velocity_limit,
                   -step * (np.sqrt(1.0 + 2.0 * d_lo / (step * dt)) - 1.0), out=lo)
        outside_up, outside_lo = q > self.upper, q < self.lower
        hi[outside_up] = np.minimum(0.0, self.previous[outside_up] + step[outside_up])
        lo[outside_lo] = np.maximum(0.0, self.previous[outside_lo] - step[outside_lo])
        np.clip(hi, -self.velocity_limit, self.velocity_limit, out=hi)
        np.clip(lo, -self.velocity_limit, self.velocity_limit, out=lo)
        np.minimum(lo, hi, out=lo)
        # no velocity step larger than a·dt; the position bounds above win where
        # the two disagree (only when a limit is already passed)
        acc_lo = self.previous - step
        acc_hi = self.previous + step
        np.clip(acc_lo, lo, hi, out=acc_lo)
        np.clip(acc_hi, lo, hi, out=acc_hi)
        lo[:], hi[:] = acc_lo, acc_hi

    def reset(self, qdot: np.ndarray | None = None) -> None:
        """Forget the last command (the robot is at rest, or moves at `qdot`)."""
        self.previous[:] = 0.0 if qdot is None else qdot
        self.commanded = None

    def update(self, levels: Sequence[Sequence[Task]], dt: float,
               wrench: np.ndarray | None = None) -> None:
        """Evaluate each loop once and update every task (the tree is already posed):
        `workbench.control.task.update_tasks` with the sensor's `wrench` expressed at
        each force-controlled task's feature frame."""
        wrenches: dict[int, np.ndarray] = {}

        def at_feature_frame(task: Task) -> np.ndarray:
            found = wrenches.get(id(task.loop))
            if found is None:
                if wrench is None or self.sensor_frame is None:
                    raise WorkbenchError(f"task '{task.name}' is force controlled: pass the "
                                         "sensor's wrench (and give the stack the sensor "
                                         "frame)", task.where)
                found = wrenches[id(task.loop)] = task.loop.wrench(self.sensor_frame, wrench)
            return found

        update_tasks((task for level in levels for task in level), dt, at_feature_frame)

    def solve(self, levels: Sequence[Sequence[Task]], dt: float, q: np.ndarray | None = None,
              wrench: np.ndarray | None = None, *, update: bool = True) -> SolveResult:
        """One control cycle (see module doc). `update=False` uses the tasks' last rows."""
        if q is not None:
            self.tree.update(q)
        if update:
            self.update(levels, dt, wrench)
        if levels != self._plan[0]:  # (a list compares its items by identity first: cheap)
            self._plan = self._make_plan(levels)
        tasks = self._plan[1]
        solver = self.solver  # (a stand-in, e.g. a test's wrapper: the general path)
        if (tasks is not None and type(solver) is PrioritySolver
                and solver.method == "hierarchical" and self.report is not True
                and (result := self._solve_single(tasks, dt)) is not None):
            return result
        jacobians, velocities, names = [], [], []
        bounded = False
        for level in levels:
            if len(level) == 1:
                task = level[0]
                jacobians.append(task.jacobian)
                velocities.append(task.velocity)
                names.append(task.level_name)
                bounded = bounded or isinstance(task, BoundTask)
            else:
                jacobians.append(np.concatenate([t.jacobian for t in level]))
                velocities.append(np.concatenate([t.velocity for t in level]))
                names.append(tuple(t.name for t in level))
                bounded = bounded or any(isinstance(t, BoundTask) for t in level)
        # bound tasks' rows are intervals: their lower ends (an equality's: its velocity)
        lowers = None
        if bounded:
            if self.method != "hierarchical":  # a failed solve: zero q̇, the loop's error
                self.previous[:] = 0.0
                return SolveResult(np.zeros(self.tree.n_joints), False,
                                   _refused(levels, self.method))
            lowers = _lowers(levels)
        if names != self._names:  # the same list while the levels stay (results share it)
            self._names = names
        names = self._names
        if self.acceleration_limit is None:
            lower, upper = self.velocity_bounds(dt)
        else:  # velocity_bounds' own branch, without its call
            self._braking_bounds(self._qpos[self._qpos_index], dt)
            lower, upper = self.bounds
        eager = self.report is True
        qdot, ok, status, reports = self.solver.solve(jacobians, velocities, lower, upper,
                                                      names, eager, lowers)
        text = "optimal" if ok else f"solver failed (DAQP exit flag {status})"
        self.previous[:] = qdot if ok else 0.0
        self._advance(dt)
        if eager or not ok or not self.report:
            return SolveResult(qdot, ok, text, reports)
        # "lazy": keep this cycle's rows (the tasks' change) for a report computed when read
        stacked = self.solver.stacked
        if stacked is None:  # the sequential method stacks nothing: a copy
            if not jacobians:
                return SolveResult(qdot, ok, text, [])
            stacked = np.concatenate(jacobians), np.concatenate(velocities)
        return SolveResult(qdot, ok, text, None, self.solver, stacked[0], stacked[1],
                           None if lowers is None else self.solver.stacked_lower,
                           self.solver.rows, names)


    def _advance(self, dt: float) -> None:
        """The commanded position integrates this solve's q̇ (``previous``)."""
        commanded = self.commanded
        if commanded is not None:
            period = self._period  # dt as an array (a scalar operand costs a ufunc more)
            if period[0] != dt:
                period = self._period = (dt, np.full(len(commanded), dt))
            np.multiply(self.previous, period[1], out=self._moved)
            np.add(commanded, self._moved, out=commanded)

    def _make_plan(self, levels: Sequence[Sequence[Task]]) -> tuple[Sequence[Any], Any]:
        """A copy of the levels (to compare) and their tasks if each holds one plain task."""
        copy: Sequence[Any] = [level if type(level) is tuple else list(level)
                               for level in levels]
        copy = tuple(copy) if type(levels) is tuple else copy
        if not levels or any(len(level) != 1 or isinstance(level[0], BoundTask)
                             for level in levels):
            return copy, None
        names = [level[0].level_name for level in levels]
        if names != self._names:
            self._names = names
        return copy, [level[0] for level in levels]

    def _solve_single(self, tasks: list[Task], dt: float) -> SolveResult | None:
        """`solve` for levels of one plain task each, hierarchical, the report lazy or none:
        the same operations, fewer calls. None when there are no rows (the general path)."""
        if len(tasks) == 1:  # (the lists of one task as literals: half the cost)
            J = tasks[0].jacobian
            jacobians, velocities, rows = [J], [tasks[0].velocity], (J.shape[0],)
        else:
            jacobians, velocities = [t.jacobian for t in tasks], [t.velocity for t in tasks]
            rows = tuple([j.shape[0] for j in jacobians])
        if sum(rows) == 0:
            return None
        if self.acceleration_limit is None:
            self.velocity_bounds(dt)
        else:
            self._braking_bounds(self._qpos[self._qpos_index], dt)
        solver = self.solver
        status = solver.solve_bounded(jacobians, velocities, rows, self._bounds, self.bounds,
                                      self.previous)
        if status < 0:
            self.previous[:] = 0.0
        qdot = self.previous.copy()  # (the clipped q̇ went there: a copy costs half `[:] =`)
        self._advance(dt)
        if status < 0:
            return SolveResult(qdot, False, f"solver failed (DAQP exit flag {status})", [])
        if not self.report or (stacked := solver.stacked) is None:
            return SolveResult(qdot, True, "optimal", [])
        return SolveResult(qdot, True, "optimal", None, solver, stacked[0], stacked[1], None,
                           solver.rows, self._names)


def _refused(levels: Sequence[Sequence[Task]], method: str) -> str:
    """Why a method other than the hierarchical one cannot solve the levels' bounds."""
    task = next(t for level in levels for t in level if isinstance(t, BoundTask))
    place = f"{task.where}: " if task.where else ""
    return (f"{place}bound task '{task.name}': the {method} method has no inequality rows; "
            "run bounds with method='hierarchical'")


def _lowers(levels: Sequence[Sequence[Task]]) -> list[np.ndarray]:
    """The lower ends of each level's row intervals: a bound task's `velocity_lower`,
    another task's `velocity` (an equality)."""
    return [np.concatenate([t.velocity_lower if isinstance(t, BoundTask) else t.velocity
                            for t in level]) if level else np.zeros(0) for level in levels]


def _vector(name: str, values: Sequence[float], n: int) -> np.ndarray:
    """A limit: a read-only copy (the bounds' constants are made from it once)."""
    array = np.array(values, dtype=float)
    if array.shape != (n,):
        raise WorkbenchError(f"joint limits: '{name}' has {array.size} values for {n} joints")
    array.flags.writeable = False
    return array

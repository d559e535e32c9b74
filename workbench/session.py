"""A session: run skills on a (simulated) robot from a notebook, cycle by cycle.

>>> import workbench as wb
>>> lib = wb.load("tests/data/listings.xml", robot="panda")          # doctest: +SKIP
>>> s = wb.Session(lib, scene="tabletop")                            # doctest: +SKIP
>>> result = s.run("my_lin_motion", timeout=10)                      # doctest: +SKIP
>>> result.event                                                     # doctest: +SKIP
'succeeded'

Step by step, with a breakpoint on an event, editing while paused::

    s.start("my_approach", breakpoints=["succeeded"])
    s.resume()                     # runs until the first sub-skill succeeds
    lib["my_approach"].offsets = "0, 0, 0.05, 0, 0, 0"   # edited while paused
    s.resume()                     # the running skills re-read their parameters
    s.stop()

`overrides` apply edits for one run only (the library is as before afterwards):
``s.run("my_lin_motion", overrides={"my_lin_motion.offsets": 0.05})``.

A viewer (``viewer=wb.Viewer()``, or ``s.viewer = v`` later) draws the scene
at once and follows every run, step and resume (`workbench.viz.live`); every
run is recorded, viewer or not (`workbench.viz.recording`), so that
``result.replay(v)`` and ``result.save_html(path)`` play it back. Both are
observers of the control loop: a run ends as it would without them.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Callable, Iterable
from typing import Any

from .caller import caller_place
from .coordination.events import ERROR, SUCCEEDED
from .errors import WorkbenchError
from .execution.control_loop import ControlLoop
from .execution.result import RunResult
from .execution.trace import WINDOW, checked_window
from .kinematics import FrameTree
from .model import Library, Parameter


class Session:
    """One robot in one scene, with the library whose skills it runs.

    Args:
        library: the loaded skills; must define the global ``robot`` (load it
            with ``wb.load(..., robot="panda")``).
        scene: ``tabletop``, ``peg_in_hole``, ``top_hat_rail`` or ``screwdriving``.
        rate: control rate in Hz (100–1000).
        perturb: ``{body: (dx, dy, dz)}`` displacements of workpieces.
        realtime: pace the simulation to the wall clock (for watching).
        method: the solver: ``hierarchical`` (strict priorities, DAQP, the default),
            ``sequential`` (a cascade of QPs) or ``weighted`` (the same tasks
            through one ``mink.solve_ik``, for comparison).
        viewer: a `wb.Viewer` to draw the session in (also settable later).
        trace_window: the cycles each run's trace keeps, the last ones (None: all;
            `workbench.execution.trace`).
        robot_options: passed to `MujocoRobot` (noise, bias, seed, peripherals).
    """

    def __init__(self, library: Library, scene: str = "tabletop", rate: float = 250.0,
                 perturb: dict[str, tuple[float, float, float]] | None = None,
                 realtime: bool = False, robot: str | None = None,
                 method: str = "hierarchical", viewer: Any = None,
                 trace_window: int | None = WINDOW, **robot_options: Any) -> None:
        from .robot.description import RobotDescription
        from .robot.mujoco_driver import MujocoRobot
        from .sim.scene import build_kinematic_model, list_scenes

        where = caller_place()
        if not isinstance(library, Library):
            raise WorkbenchError(f"Session needs a Library (wb.load(...)), not {library!r}",
                                 where)
        if "robot" not in library:
            raise WorkbenchError("the library defines no 'robot': load one with "
                                 f"wb.load(..., robot='{robot or 'panda'}')", where)
        self.library = library
        self.robot_param = library["robot"]
        name = str(self.robot_param["name"].value)
        if robot is not None and robot != name:
            raise WorkbenchError(f"the library's robot is '{name}': the robot comes with the "
                                 f"library, load it with wb.load(..., robot='{robot}')", where)
        if scene not in list_scenes():
            raise WorkbenchError(f"unknown scene '{scene}'{_did_you_mean(scene, list_scenes())}"
                                 f"; scenes: {', '.join(list_scenes())}", where)
        if method not in METHODS:
            raise WorkbenchError(f"solver method '{method}'{_did_you_mean(method, METHODS)}: "
                                 f"use {', '.join(METHODS)}", where)
        self.trace_window = checked_window(trace_window)
        """The cycles each run's trace keeps (read when a run starts)."""
        self.scene = scene
        self.perturb = dict(perturb or {})  # what a result's setup says it ran with
        description = RobotDescription.from_parameter(self.robot_param)
        try:
            self.robot = MujocoRobot(description, scene, rate=rate, perturb=perturb,
                                     realtime=realtime, **robot_options)
        except WorkbenchError as err:  # a bad rate or perturbation: the argument's line
            if err.where is not None:
                raise
            raise WorkbenchError(err.message, where) from None
        self.tree = FrameTree(build_kinematic_model(description, scene), description.joints)
        world = self.robot.world
        self.tree.update(world.data.qpos[world.arm_qpos])  # posed as the robot stands
        self.method = method
        self.runner: ControlLoop | None = None
        """The control loop of the current (or last) run."""
        self.breakpoints: set[str] = set()
        self.paused_on: str | None = None
        self.observers: list[Callable[[ControlLoop], None]] = []
        self._recorder: Any = None
        self._viewer: Any = None
        self._live: Any = None
        self._drawings: dict[int, Any] = {}  # the LiveView made for each viewer (by id)
        if viewer is not None:
            self._attach(viewer, where)

    # ------------------------------------------------------------- the viewer
    @property
    def viewer(self) -> Any:
        """The `wb.Viewer` the session draws in (None: none)."""
        return self._viewer

    @viewer.setter
    def viewer(self, viewer: Any) -> None:
        self._attach(viewer, caller_place())

    def _attach(self, viewer: Any, where: str | None) -> None:
        if viewer is None:
            self._follow(None)
            self._viewer = None
            return
        from .viz.live import LiveView
        from .viz.viewer import Viewer

        if not isinstance(viewer, Viewer):
            raise WorkbenchError(f"viewer= takes a wb.Viewer(), not {viewer!r}", where)
        world = self.robot.world
        try:
            viewer.attach(self._frame_names)
            last = self._drawings.get(id(viewer))
            if last is not None and last.viewer is viewer and not last.stopped:
                live = last  # the same viewer again: its drawing, and what it has made
            else:
                live = LiveView(viewer, world.model, world.data, self.tree, world.frames,
                                self.robot.description.sensor_site,
                                paced=lambda: world.realtime)
                self._drawings[id(viewer)] = live
            live.show()
            live.publish(self.runner)
            live.flush()
        except WorkbenchError as err:
            raise WorkbenchError(err.message, err.where or where) from None
        self._follow(live)
        self._viewer = viewer

    def _follow(self, live: Any) -> None:
        """`live` (or nothing) draws the current run from now on, in place of the
        viewer drawing it so far (a viewer set while a run is paused follows it)."""
        runner = self.runner
        if runner is not None:
            runner.observers = [o for o in runner.observers if o is not self._live]
            if live is not None and not runner.done:
                runner.observers.append(live)
        self._live = live

    def _frame_names(self) -> set[str]:
        """The frames a viewer may be asked to show: the tree's and those the current
        skill's scripts make."""
        names = set(self.tree.names())
        if self.runner is not None:
            names.update(self.runner.spec.made_frames())
        return names

    def _drawn(self, result: RunResult | None = None) -> RunResult | None:
        """After run, resume, step or stop: the last frame recorded and drawn, and the
        recording so far and what the scene's devices did in the result."""
        runner = self.runner
        if runner is not None and self._recorder is not None:
            self._recorder.record(runner)
            if result is not None:
                result.recording = self._recorder.recording.copy()
        if result is not None:
            result.devices = self.robot.world.devices()
            if runner is not None and runner.source is not None:  # the parameters as they ran
                from .execution.run_setup import setup_of
                result.setup = setup_of(self.library, runner.source,
                                        robot=str(self.robot_param["name"].value),
                                        scene=self.scene, rate=self.robot.rate,
                                        method=self.method, perturb=self.perturb)
        if self._live is not None:
            self._live.publish(runner)
        return result

    # ------------------------------------------------------------- one run
    def run(self, skill: str | Parameter, timeout: float = 30.0,
            overrides: dict[str, Any] | None = None, reset: bool = True) -> RunResult:
        """Run a skill to its end (or the timeout) and return the result."""
        _check_timeout(timeout, caller_place())
        with self.library.temporary(overrides or {}):
            self.start(skill, reset=reset)
            assert self.runner is not None
            result = self.runner.run(timeout)
            self._drawn(result)  # before the overrides are undone
        return result

    def start(self, skill: str | Parameter, breakpoints: Iterable[str] = (),
              reset: bool = True) -> ControlLoop:
        """Build the skill and start it (paused before its first cycle)."""
        from .model.validate import missing_required

        param = self.library[skill] if isinstance(skill, str) else skill
        if not isinstance(param, Parameter):
            raise WorkbenchError(f"start() takes a skill's name or lib[name], not {skill!r}",
                                 caller_place())
        if not param.is_a("skill"):
            raise WorkbenchError(f"'{param.path}' is a {param.prototype}, not a skill",
                                 param.where)
        missing = missing_required(param)
        if missing:
            raise WorkbenchError.several(missing)
        # Built and checked before anything changes (against the frames a reset leaves):
        # a mistake leaves a paused run as it was.
        with self.tree.without_temporary_frames(reset):
            runner = ControlLoop(param, self.robot_param, self.robot, self.tree,
                                 method=self.method)
            runner.trace.window = self.trace_window
            wanted = {breakpoints} if isinstance(breakpoints, str) else set(breakpoints)
            known = events_of(runner.root)
            unknown = sorted(wanted - known)
            if unknown:
                event = unknown[0]
                raise WorkbenchError(f"breakpoint '{event}': no skill of {param.path} raises "
                                     f"it{_did_you_mean(event, known)}; events: "
                                     f"{', '.join(sorted(known))}", caller_place())
        if self.runner is not None and not self.runner.done:
            self.runner.stop()  # its scripts clean up their frames
        if reset:
            self.robot.reset()
            for name in reversed(self.tree.temporary_frames()):
                self.tree.remove_frame(name)
        self.runner = runner
        self._watch(runner)
        self.breakpoints = wanted
        self.runner.start()
        self.paused_on = None
        self._paused_gen = self.library.generation
        self._drawn()
        return self.runner

    def _watch(self, runner: ControlLoop) -> None:
        """The observers of a new run: the user's, the recorder, the viewer's."""
        from .viz.recording import Recorder

        world = self.robot.world
        runner.observers.extend(self.observers)
        self._recorder = Recorder(world.model, world.data, self.tree, world.frames,
                                  self.robot.description.sensor_site)
        runner.observers.append(self._recorder)
        if self._live is not None:
            self._live.show()  # drawn again if another session drew in the viewer since
            runner.observers.append(self._live)

    def step(self, cycles: int = 1) -> str | None:
        """Run a number of cycles; returns the final event if the run ended."""
        runner = self._runner()
        if isinstance(cycles, bool) or not isinstance(cycles, int) or cycles < 1:
            raise WorkbenchError(f"step({cycles!r}): give a whole number of cycles, 1 or more",
                                 caller_place())
        if self._edited_since_pause():
            runner.refresh()
        for _ in range(cycles):
            event = runner.step()
            if runner.done:
                self._drawn()
                return event
        self._paused_gen = self.library.generation
        self._drawn()
        return None

    def resume(self, timeout: float = 30.0) -> RunResult:
        """Run until the end, a breakpoint event, or `timeout` s of robot time."""
        runner = self._runner()
        _check_timeout(timeout, caller_place())
        seen = len(runner.trace.events)

        def hit(r: ControlLoop) -> bool:
            nonlocal seen
            for _t, _path, event in r.trace.events[seen:]:
                if event in self.breakpoints:
                    self.paused_on = event
                    seen = len(r.trace.events)
                    return True
            seen = len(r.trace.events)
            return False

        if self._edited_since_pause():
            runner.refresh()
        self.paused_on = None
        result = runner.run(timeout, until=hit)
        self._paused_gen = self.library.generation
        self._drawn(result)
        return result

    def _edited_since_pause(self) -> bool:
        return getattr(self, "_paused_gen", self.library.generation) != self.library.generation

    def stop(self) -> RunResult:
        """Stop the running skill (scripts clean up) and return what ran."""
        runner = self._runner()
        runner.stop()
        result = self._drawn(runner.result())
        assert result is not None
        return result

    @property
    def active(self) -> str | None:
        """The active skill path, e.g. ``my_approach/above``."""
        if self.runner is None or self.runner.done:
            return None
        return self.runner.root.active_path()

    def _runner(self) -> ControlLoop:
        if self.runner is None:
            raise WorkbenchError("no skill started: call start(skill) or run(skill) first",
                                 caller_place())
        return self.runner

    def __repr__(self) -> str:
        state = self.active or "idle"
        return f"<Session {self.robot_param['name'].value} in {self.scene}: {state}>"


METHODS = ("hierarchical", "sequential", "weighted")


def _check_timeout(timeout: float, where: str | None) -> None:
    if not (isinstance(timeout, int | float) and not isinstance(timeout, bool)
            and math.isfinite(timeout) and timeout > 0):
        raise WorkbenchError(f"timeout {timeout!r}: must be a positive number of seconds", where)


def _did_you_mean(word: str, choices: Iterable[str]) -> str:
    near = difflib.get_close_matches(str(word), list(choices), n=1)
    return f" (did you mean '{near[0]}'?)" if near else ""


def events_of(root: Any) -> set[str]:
    """Every event the skill tree can raise: its monitors' events, the statecharts'
    outcomes, ``succeeded`` and ``error``."""
    out = {SUCCEEDED, ERROR}
    for skill in root.walk():
        out.update(m.event for m in skill.monitors if getattr(m, "event", None))
        out.update(m.missed_event for m in skill.monitors if getattr(m, "missed_event", None))
        table = getattr(skill, "table", {})
        out.update(outcome for _t, outcome, _p in table.values() if outcome)
    return out

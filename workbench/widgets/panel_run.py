"""The panel's run controls: run, step, pause, stop, breakpoints and the status.

A click handler that ran a whole skill would hold the kernel for as long:
the pause and stop clicks (comm messages, handled by the kernel's main
thread) could not arrive until the run was over. So ``run`` starts the
skill (`Session.start`) and a background thread drives it in slices of
simulated time (`Session.resume` with a short timeout, ``slice`` s): between
two slices it reads the pause and stop requests the buttons set, applies the
breakpoints chosen, and updates the status line (at most every
``status_interval`` wall seconds) and the statechart's highlighted state.
While it runs, the rows are disabled (the session re-reads the parameters
only between slices, and checking an entry makes a spec, which uses the
frame tree the run moves); an edit made from code meanwhile is taken at the
next slice, as an edit while paused is at resume -- make it after a pause to
be sure. `RunControls.wait` (``panel.wait()``) joins the thread, for tests,
scripts and notebooks run top to bottom.

- ``run``: starts the skill (its required values checked first), or resumes
  a run the panel paused; it runs until it ends, a breakpoint's event is
  raised (paused there), the pause or stop button, or ``timeout`` s of
  simulated time from its start (timed out, as `Session.run`);
- ``step``: ``cycles`` control cycles, at once (starting the skill if none of
  the panel's is paused);
- ``pause``: pauses a running run after its slice (the rows can be edited;
  ``run`` resumes with them);
- ``stop``: stops the run (its scripts clean up); it has ended.

``result`` is the `RunResult` of the last run once it ended (with its event,
timed out, or stopped), None before and while one runs.
"""

from __future__ import annotations

import html
import threading
import time
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import ipywidgets as w

from ..errors import WorkbenchError
from .panel_views import Host

if TYPE_CHECKING:
    from ..execution.control_loop import ControlLoop
    from ..execution.result import RunResult


class RunControls:
    """The buttons, breakpoints and status of a panel with a session."""

    slice = 0.1
    """Simulated seconds a background slice runs between two looks at the buttons."""
    status_interval = 0.1
    """Wall seconds between two status updates while running (0: every slice)."""

    def __init__(self, panel: Host, timeout: float = 30.0) -> None:
        self.panel = panel
        self.session = panel.session
        self.timeout = timeout
        self.result: RunResult | None = None
        self.running = False
        self._runner: ControlLoop | None = None
        self._thread: threading.Thread | None = None
        self._requests: set[str] = set()  # "pause", "stop": read by the thread between slices
        self._last_status = 0.0
        self._state = "idle"
        self.buttons: dict[str, w.Button] = {}
        for name, icon, tip in (("run", "play", "run the skill (or resume it)"),
                                ("step", "step-forward", "run some control cycles"),
                                ("pause", "pause", "pause the run"),
                                ("stop", "stop", "stop the run")):
            button = w.Button(description=name, icon=icon, tooltip=tip,
                              layout=w.Layout(width="7em"))
            button.on_click(getattr(self, f"_{name}"))
            self.buttons[name] = button
        self.cycles = w.BoundedIntText(value=25, min=1, max=100000, description="cycles",
                                       tooltip="control cycles per step",
                                       layout=w.Layout(width="11em"))
        self.breakpoints = w.SelectMultiple(options=[], description="break on",
                                            tooltip="pause when one of these events is raised",
                                            rows=3, layout=w.Layout(width="22em"))
        self.status = w.HTML()
        self.box = w.VBox([w.HBox([*self.buttons.values(), self.cycles]), self.breakpoints,
                           self.status])
        self.set_events()
        self._show_status()
        self._enable()

    # ----------------------------------------------------------- breakpoints
    def set_events(self) -> None:
        """The breakpoints offered: every event the skill can raise (its monitors',
        its statecharts' outcomes, succeeded, error); the chosen ones kept."""
        events = self.events()
        if events is None:
            return
        chosen = [e for e in self.breakpoints.value if e in events]
        self.breakpoints.options = events
        self.breakpoints.value = chosen

    def events(self) -> list[str] | None:
        from ..coordination import BuildContext, build_skill
        from ..session import events_of

        spec = self.panel.form.spec()
        if spec is None or isinstance(spec, WorkbenchError):
            return None
        tree = self.session.tree
        with tree.without_temporary_frames():
            root = build_skill(spec, BuildContext(tree, spec.robot))
        return sorted(events_of(root))

    # --------------------------------------------------------------- buttons
    def _run(self, _button: Any = None) -> None:
        if self.running:
            return
        if self._paused() is None and not self._start():
            return
        self._requests.clear()
        self._set_running(True)
        self._thread = threading.Thread(target=self._work, name="workbench panel run",
                                        daemon=True)
        self._thread.start()

    def _step(self, _button: Any = None) -> None:
        if self.running:
            return
        if self._paused() is None and not self._start():
            return
        self.session.breakpoints = set(self.breakpoints.value)
        self._guard(lambda: self.session.step(self.cycles.value))
        runner = self._runner
        if runner is not None and runner.done:
            self._end(self.session.stop())  # a run that ended: its result, recorded
        else:
            self._state = "paused"
            self._show_status(force=True)
            self.panel.views.active(self.session.active, force=True)
        self._enable()

    def _pause(self, _button: Any = None) -> None:
        if self.running:
            self._requests.add("pause")

    def _stop(self, _button: Any = None) -> None:
        if self.running:
            self._requests.add("stop")
        elif self._paused() is not None:
            self._guard(lambda: self._end(self.session.stop()))
            self._enable()

    def wait(self, timeout: float | None = None) -> RunResult | None:
        """Wait for the background run (at most `timeout` wall seconds); the result
        once it ended, else None (paused, or still running)."""
        thread = self._thread
        if thread is not None:
            thread.join(timeout)
        return None if self.running else self.result

    def close(self) -> None:
        """Stop a run still going (the panel is closed)."""
        if self.running:
            self._requests.add("stop")
            self.wait(30.0)

    # ------------------------------------------------------------------ run
    def _start(self) -> bool:
        form = self.panel.form
        if form.missing_required():
            self.panel.show_error()
            return False
        try:
            self.session.start(form.param, breakpoints=self.breakpoints.value)
        except WorkbenchError as err:
            form.error = err.message
            self.panel.show_error()
            return False
        self._runner = self.session.runner
        self.result = None
        form.error = ""
        self.panel.show_error()
        self.panel.views.clear_plots()
        self.panel.views.active(self.session.active, force=True)
        return True

    def _paused(self) -> ControlLoop | None:
        """The panel's run, paused (not ended, still the session's)."""
        runner = self._runner
        if runner is None or runner.done or self.session.runner is not runner:
            return None
        return runner

    def _work(self) -> None:
        session, runner = self.session, self._runner
        assert runner is not None
        last: RunResult | None = None
        self._state = "running"
        try:
            while True:
                if "stop" in self._requests:
                    self._end(session.stop())
                    return
                if "pause" in self._requests:
                    self._state = "paused"
                    return
                left = self.timeout - runner.time
                if left <= 1e-9 and last is not None:
                    self._end(last)  # timed out, as Session.run would
                    return
                session.breakpoints = set(self.breakpoints.value)
                last = session.resume(timeout=max(min(self.slice, left), 1e-6))
                self._show_status()
                self.panel.views.active(session.active)
                if last.status == "ended":
                    self._end(last)
                    return
                if last.status == "paused":
                    self._state = "paused"
                    return
        except WorkbenchError as err:
            self.panel.form.error = err.message
            self._state = "failed"
        except Exception as err:  # a bug must not leave the panel running forever
            self.panel.form.error = f"{type(err).__name__}: {err}"
            self._state = "failed"
            raise
        finally:
            self._set_running(False)
            self.panel.show_error()
            self._show_status(force=True)
            self.panel.views.active(session.active, force=True)

    def _end(self, result: RunResult) -> None:
        self.result = result
        self._runner = None
        self._state = "ended"
        self._show_status(force=True)
        self.panel.views.show_plots(result, self.session.viewer)

    def _guard(self, act: Callable[[], Any]) -> None:
        try:
            act()
        except WorkbenchError as err:
            self.panel.form.error = err.message
            self.panel.show_error()

    def _set_running(self, running: bool) -> None:
        self.running = running
        self.panel.form.set_locked(running)
        self._enable()
        if not running:
            self.set_events()

    def _enable(self) -> None:
        running, paused = self.running, self._paused() is not None
        b = self.buttons
        b["run"].disabled = running
        b["step"].disabled = running
        b["pause"].disabled = not running
        b["stop"].disabled = not (running or paused)
        b["run"].description = "resume" if paused and not running else "run"

    # --------------------------------------------------------------- status
    def status_text(self) -> str:
        """``running my_approach/onto · t = 1.200 s · last event: succeeded (…above)``."""
        runner = self._runner
        result = self.result
        if runner is None and result is None:
            return "idle" if self._state != "failed" else "failed"
        if runner is None:
            assert result is not None
            ended = f"ended with '{result.event}'" if result.event else result.status
            text = f"{ended} · t = {result.sim_time:.3f} s"
            if result.message and result.event != "succeeded":
                text += f" · {result.message}"
            return text
        state = self._state
        if state == "paused" and self.session.paused_on:
            state = f"paused on '{self.session.paused_on}'"
        active = runner.root.active_path() if not runner.done else ""
        text = f"{state} {active} · t = {runner.time:.3f} s"
        events = runner.trace.events
        if events:
            _t, path, event = events[-1]
            text += f" · last event: {event} ({path})"
        return text

    def _show_status(self, force: bool = False) -> None:
        now = time.monotonic()
        if not force and now - self._last_status < self.status_interval:
            return
        self._last_status = now
        self.status.value = f"<span class='wb-status'>{html.escape(self.status_text())}</span>"

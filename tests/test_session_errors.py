"""Mistakes made with a Session: the message, the caller's line it names, and that
nothing is left half-done (issue 8)."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

import workbench as wb
from tests.conftest import DATA
from workbench.session import Session


def load(**kw: object) -> wb.Library:
    return wb.load(DATA / "usage.xml", DATA / "execution.xml", library=True, robot="panda",
                   **kw)  # type: ignore[arg-type]


def raised_at(info: pytest.ExceptionInfo[BaseException]) -> str:
    """file:line of this test's own line that made the failing call (the traceback's top)."""
    tb = info.tb
    return f"{os.path.relpath(tb.tb_frame.f_code.co_filename)}:{tb.tb_lineno}"


@pytest.fixture(scope="module")
def idle() -> Session:
    """A session no test starts a skill in (only calls that must fail before one runs)."""
    return Session(load())


@pytest.fixture
def session() -> Session:
    return Session(load())


def test_a_library_without_a_robot_is_refused_saying_how_to_load_one() -> None:
    bare = wb.load(DATA / "listings.xml")
    with pytest.raises(wb.WorkbenchError) as err:
        Session(bare)
    assert str(err.value) == (f"{raised_at(err)}: error: the library defines no 'robot': "
                              "load one with wb.load(..., robot='panda')")
    with pytest.raises(wb.WorkbenchError) as named:
        Session(bare, robot="ur5e")
    assert named.value.message == ("the library defines no 'robot': load one with "
                                   "wb.load(..., robot='ur5e')")
    # and doing what it says works
    s = Session(wb.load(DATA / "listings.xml", robot="panda"))
    assert s.robot_param["name"].value == "panda"


def test_a_session_needs_a_library() -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        Session("tests/data/listings.xml")  # type: ignore[arg-type]
    assert err.value.message == ("Session needs a Library (wb.load(...)), not "
                                 "'tests/data/listings.xml'")
    assert err.value.where == raised_at(err)


@pytest.mark.parametrize(("scene", "hint"), [("moon", ""),
                                             ("tabletp", " (did you mean 'tabletop'?)")])
def test_an_unknown_scene_is_refused_naming_the_scenes_there_are(scene: str, hint: str) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        Session(load(), scene=scene)
    assert err.value.message == (f"unknown scene '{scene}'{hint}; scenes: peg_in_hole, "
                                 "screwdriving, tabletop, top_hat_rail")
    assert err.value.where == raised_at(err)


def test_an_unknown_solver_method_is_refused_when_the_session_is_made() -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        Session(load(), method="wieghted")  # was accepted, failing only at the first run
    assert err.value.message == ("solver method 'wieghted' (did you mean 'weighted'?): use "
                                 "hierarchical, sequential, weighted")
    assert err.value.where == raised_at(err)


@pytest.mark.parametrize(("options", "message"), [
    ({"rate": 50}, "control rate 50 Hz is outside 100-1000 Hz"),
    ({"perturb": {"nobody": (0.0, 0.0, 0.01)}},
     "unknown body 'nobody' in scene 'tabletop'; available: component_1"),
])
def test_a_bad_robot_option_names_the_callers_line(options: dict, message: str) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        Session(load(), **options)
    assert err.value.message == message
    assert err.value.where == raised_at(err)


@pytest.mark.parametrize("call", ["step", "resume", "stop"])
def test_step_resume_and_stop_before_start_say_to_start_first(idle: Session, call: str) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        getattr(idle, call)()
    assert str(err.value) == (f"{raised_at(err)}: error: no skill started: call start(skill) "
                              "or run(skill) first")
    assert idle.runner is None and idle.active is None


def test_running_an_unknown_skill_names_the_callers_line(idle: Session) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        idle.run("my_lin_motin")
    assert err.value.message == ("unknown parameter 'my_lin_motin' (did you mean "
                                 "'my_lin_motion'?)")
    assert err.value.where == raised_at(err)
    assert idle.runner is None


def test_running_a_parameter_that_is_not_a_skill_names_its_definition(idle: Session) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        idle.run("robot")
    assert err.value.message == "'robot' is a robot_description, not a skill"
    assert err.value.where == idle.library["robot"].where
    assert idle.runner is None


@pytest.mark.parametrize("timeout", [0, -1.0, float("nan"), float("inf"), True])
def test_a_timeout_that_is_not_a_positive_time_is_refused_before_the_run(
        idle: Session, timeout: float) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        idle.run("my_lin_motion", timeout=timeout)
    assert err.value.message == f"timeout {timeout!r}: must be a positive number of seconds"
    assert err.value.where == raised_at(err)
    assert idle.runner is None


def test_an_override_with_an_unknown_path_names_the_callers_line_and_changes_nothing(
        idle: Session) -> None:
    lib = idle.library
    with pytest.raises(wb.WorkbenchError) as err:
        idle.run("my_lin_motion", overrides={"my_lin_motion.offsets": 0.05,
                                             "my_lin_motion.offset": 1})
    assert err.value.message == "'my_lin_motion' has no member 'offset' (did you mean 'offsets'?)"
    assert err.value.where == raised_at(err)
    assert lib["my_lin_motion"].offsets.value == [0.1]  # the first override was undone too
    assert lib.undo() is False and idle.runner is None


def test_a_misspelled_breakpoint_leaves_a_paused_run_as_it_was(session: Session) -> None:
    session.start("my_approach")
    session.step(5)
    runner, time = session.runner, session.runner.time  # type: ignore[union-attr]
    q = session.robot.read().q.copy()
    with pytest.raises(wb.WorkbenchError) as err:
        session.start("my_lin_motion", breakpoints=["succeded"])
    assert err.value.message == ("breakpoint 'succeded': no skill of my_lin_motion raises it "
                                 "(did you mean 'succeeded'?); events: error, succeeded")
    assert err.value.where == raised_at(err)
    # not stopped, not reset, not replaced: the paused run carries on
    assert session.runner is runner and runner.time == time and not runner.done
    assert session.active == "my_approach/above"
    assert np.array_equal(session.robot.read().q, q)
    assert session.resume(timeout=20).event == "succeeded"


def test_a_breakpoint_given_as_one_string_is_that_event(session: Session) -> None:
    session.start("my_approach", breakpoints="succeeded")  # not the letters s, u, c, …
    assert session.breakpoints == {"succeeded"}
    session.resume(timeout=20)
    assert session.paused_on == "succeeded" and session.active == "my_approach/onto"


def test_step_takes_a_whole_number_of_cycles(session: Session) -> None:
    session.start("half_second")
    for cycles in (0, -3, 2.5, True):
        with pytest.raises(wb.WorkbenchError) as err:
            session.step(cycles)  # type: ignore[arg-type]
        assert err.value.message == f"step({cycles!r}): give a whole number of cycles, 1 or more"
        assert err.value.where == raised_at(err)
    assert session.runner is not None and session.runner.cycles == 0
    assert session.step(2) is None and session.runner.cycles == 2


def test_a_failed_start_keeps_the_paused_runs_temporary_frames(session: Session) -> None:
    session.start("up_5cm")
    session.step(3)
    assert session.tree.temporary_frames() == ["relative_lin_start"]
    with pytest.raises(wb.WorkbenchError, match="breakpoint 'succeded'"):
        session.start("my_lin_motion", breakpoints=["succeded"])
    assert session.tree.temporary_frames() == ["relative_lin_start"]
    assert session.resume(timeout=10).event == "succeeded"
    assert session.tree.temporary_frames() == []  # its script cleaned up after itself


def test_a_reset_start_cannot_lean_on_a_frame_only_the_paused_run_made(
        tmp_path: Path) -> None:
    f = tmp_path / "borrow.xml"
    f.write_text("""<library>
  <clone id="borrowing" prototype="lin_motion">
    <member id="tool">grip_point</member>
    <member id="target">relative_lin_start</member>
    <member id="axes">z</member>
  </clone>
</library>""")
    s = Session(wb.load(DATA / "usage.xml", DATA / "execution.xml", f, library=True,
                        robot="panda"))
    s.start("up_5cm")
    s.step(3)
    # checked against the frames the reset leaves: refused at once, at the member's line
    with pytest.raises(wb.WorkbenchError) as err:
        s.start("borrowing")
    assert "unknown frame 'relative_lin_start'" in err.value.message
    assert err.value.where is not None and err.value.where.endswith("borrow.xml:4")
    assert s.active == "up_5cm" and s.tree.temporary_frames() == ["relative_lin_start"]
    assert s.resume(timeout=10).event == "succeeded"

"""What a statechart, a concurrency and a skill's own composition accept, checked when a
run is started: each mistake a `WorkbenchError` with its message at its file:line
(workbench.coordination.statechart, concurrency and workbench.spec.skills); and the
statechart's defaults (a transition without an event, the initial state) and a skill
with two kinematic loops, as they run (issue 8)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import workbench as wb
from workbench.session import Session


def idle(name: str, event: str = "succeeded", extra: str = "") -> str:
    """A sub-skill that ends after 0.1 s with `event`."""
    return (f'<clone id="{name}" prototype="idle_duration"><member id="duration">0.1</member>'
            f'<member id="monitors"><member id="timer"><member id="event">{event}</member>'
            f'</member></member>{extra}</clone>')


def cartesian_loop(tool: str, target: str) -> str:
    """A kinematic loop whose feature coordinates are x, y, z, roll, pitch, yaw of
    `tool` relative to `target` (as skills/library/cartesian.xml's)."""
    return f"""<clone prototype="kinematic_loop">
        <member id="robot_chains">
          <reference reference_id="robot.chain"/>
          <clone prototype="cartesian_chain"><member id="coordinate_type">object</member>
            <member id="base" reference_id="robot.ee_link"/>
            <member id="tip">{tool}</member></clone>
        </member>
        <member id="feature_chains">
          <clone prototype="cartesian_chain"><member id="coordinate_type">object</member>
            <member id="base" reference_id="robot.base_link"/>
            <member id="tip">{target}</member></clone>
          <clone prototype="cartesian_chain"><member id="coordinate_type">feature</member>
            <member id="base">{target}</member><member id="tip">{tool}</member></clone>
        </member>
      </clone>"""


JOINT_LOOP = """<clone prototype="kinematic_loop">
        <member id="robot_chains"><reference reference_id="robot.chain"/></member>
        <member id="feature_chains"><reference reference_id="robot.chain"/></member>
      </clone>"""

SKILLS = f"""<library>
  <clone id="no_event_means_succeeded" prototype="statechart_skill">
    <member id="skills">
      {idle("a", extra='<member id="transitions"><clone prototype="transition">'
                       '<member id="target">b</member></clone></member>')}
      {idle("b", "b_end")}
    </member>
  </clone>
  <clone id="starts_at_initial" prototype="statechart_skill">
    <member id="initial">b</member>
    <member id="skills">{idle("a", "a_end")}{idle("b", "b_end")}</member>
  </clone>
  <clone id="starts_at_first" prototype="statechart_skill">
    <member id="skills">{idle("a", "a_end")}{idle("b", "b_end")}</member>
  </clone>
  <clone id="no_source" prototype="statechart_skill">
    <member id="skills">{idle("a")}{idle("b")}</member>
    <member id="transitions">
      <clone id="sourceless" prototype="transition"><member id="target">b</member></clone>
    </member>
  </clone>
  <clone id="unknown_source" prototype="statechart_skill">
    <member id="skills">{idle("a")}{idle("b")}</member>
    <member id="transitions">
      <clone id="from_nowhere" prototype="transition"><member id="source">zz</member>
        <member id="target">b</member></clone>
    </member>
  </clone>
  <clone id="unknown_target" prototype="statechart_skill">
    <member id="skills">
      {idle("a", extra='<member id="transitions"><clone id="to_nowhere" prototype="transition">'
                       '<member id="target">zz</member></clone></member>')}
      {idle("b")}
    </member>
  </clone>
  <clone id="unknown_initial" prototype="statechart_skill">
    <member id="initial">zz</member>
    <member id="skills">{idle("a")}{idle("b")}</member>
  </clone>
  <clone id="target_and_outcome" prototype="statechart_skill">
    <member id="skills">{idle("a")}{idle("b")}</member>
    <member id="transitions">
      <clone id="both_ways" prototype="transition"><member id="source">a</member>
        <member id="target">b</member><member id="outcome">done</member></clone>
    </member>
  </clone>
  <clone id="neither_target_nor_outcome" prototype="statechart_skill">
    <member id="skills">{idle("a")}{idle("b")}</member>
    <member id="transitions">
      <clone id="no_way" prototype="transition"><member id="source">a</member></clone>
    </member>
  </clone>
  <clone id="plain_with_subs" prototype="idle">
    <member id="skills">{idle("inner")}</member>
  </clone>
  <clone id="not_a_skill_inside" prototype="sequence_skill">
    <member id="skills">
      <clone id="stray_monitor" prototype="duration_monitor"/>
    </member>
  </clone>
  <clone id="tasks_without_loop" prototype="idle">
    <member id="tasks"><clone prototype="task"><member id="coordinates">x</member></clone>
    </member>
  </clone>
  <clone id="two_loops_one_coordinate" prototype="skill">
    <member id="kinematic_elements">
      {cartesian_loop("grip_point", "component_1")}
      {cartesian_loop("grip_point", "component_2")}
    </member>
  </clone>
  <clone id="same_frame_twice" prototype="concurrency_skill">
    <member id="skills">
      <clone id="h1" prototype="hold_pose"><member id="tool">grip_point</member></clone>
      <clone id="h2" prototype="hold_pose"><member id="tool">grip_point</member></clone>
    </member>
  </clone>
  <clone id="two_loops" prototype="skill">
    <member id="kinematic_elements">
      {cartesian_loop("grip_point", "component_1")}
      {JOINT_LOOP}
    </member>
  </clone>
  <clone id="one_loop" prototype="skill">
    <member id="kinematic_elements">{cartesian_loop("grip_point", "component_1")}</member>
  </clone>
  <clone id="joints_only" prototype="skill">
    <member id="kinematic_elements">{JOINT_LOOP}</member>
  </clone>
</library>
"""


@pytest.fixture(scope="module")
def skills_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    f = tmp_path_factory.mktemp("rules") / "rules.xml"
    f.write_text(SKILLS)
    return f


@pytest.fixture(scope="module")
def session(skills_file: Path) -> Session:
    return Session(wb.load(skills_file, library=True, robot="panda"))


def line_of(f: Path, needle: str) -> str:
    """file:line of the only line of `f` holding `needle`."""
    lines = [i for i, text in enumerate(f.read_text().splitlines(), 1) if needle in text]
    assert len(lines) == 1, (needle, lines)
    return f"{f}:{lines[0]}"


def refused(session: Session, skill: str) -> wb.WorkbenchError:
    with pytest.raises(wb.WorkbenchError) as err:
        session.start(skill)
    return err.value


def path_events(result) -> list[tuple[float, str, str]]:
    return [(round(t, 3), p.rsplit(".", 1)[-1], e) for t, p, e in result.trace.events]


# -- defaults, as they run ----------------------------------------------------------

def test_a_transition_without_an_event_is_taken_on_succeeded(session: Session) -> None:
    result = session.run("no_event_means_succeeded", timeout=2)
    assert result.event == "b_end"
    assert path_events(result) == [(0.1, "a", "succeeded"), (0.2, "b", "b_end")]


def test_a_statechart_starts_at_its_initial_state(session: Session) -> None:
    session.start("starts_at_initial")
    assert session.active == "starts_at_initial/b"
    assert session.step(100) == "b_end"


def test_a_statechart_without_initial_starts_at_its_first_state(session: Session) -> None:
    session.start("starts_at_first")
    assert session.active == "starts_at_first/a"
    assert session.step(100) == "a_end"


# -- mistakes, refused before the run with their place ----------------------------------

def test_a_statecharts_transition_without_a_source_is_refused_at_its_line(
        session: Session, skills_file: Path) -> None:
    err = refused(session, "no_source")
    assert err.message == ("no_source.transitions.sourceless: a statechart's transition "
                           "needs a source")
    assert err.where == line_of(skills_file, '"sourceless"')


def test_a_transition_from_an_unknown_state_is_refused_naming_the_states(
        session: Session, skills_file: Path) -> None:
    err = refused(session, "unknown_source")
    assert err.message == ("unknown_source.transitions.from_nowhere: unknown source state "
                           "'zz' (states: a, b)")
    assert err.where == line_of(skills_file, '"from_nowhere"')


def test_a_transition_to_an_unknown_state_is_refused_naming_the_states(
        session: Session, skills_file: Path) -> None:
    err = refused(session, "unknown_target")
    assert err.message == ("unknown_target.skills.a.transitions.to_nowhere: unknown target "
                           "state 'zz' (states: a, b)")
    assert err.where == line_of(skills_file, '"to_nowhere"')


def test_an_unknown_initial_state_is_refused_at_the_initial_member(
        session: Session, skills_file: Path) -> None:
    err = refused(session, "unknown_initial")
    assert err.message == "unknown_initial: unknown initial state 'zz'"
    assert err.where == line_of(skills_file, '<member id="initial">zz')


@pytest.mark.parametrize("skill, transition", [("target_and_outcome", "both_ways"),
                                               ("neither_target_nor_outcome", "no_way")])
def test_a_transition_needs_exactly_one_of_target_and_outcome(
        session: Session, skills_file: Path, skill: str, transition: str) -> None:
    err = refused(session, skill)
    assert err.message == (f"{skill}.transitions.{transition}: give exactly one of target "
                           "and outcome")
    assert err.where == line_of(skills_file, f'"{transition}"')


def test_a_plain_skill_holding_sub_skills_is_refused_naming_the_composites(
        session: Session, skills_file: Path) -> None:
    err = refused(session, "plain_with_subs")
    assert err.message == ("plain_with_subs is a plain skill with sub-skills: use "
                           "sequence_skill, concurrency_skill or statechart_skill")
    assert err.where == line_of(skills_file, '"plain_with_subs"')


def test_a_sub_skill_that_is_not_a_skill_is_refused_at_its_line(
        session: Session, skills_file: Path) -> None:
    err = refused(session, "not_a_skill_inside")
    assert err.message == ("not_a_skill_inside.skills.stray_monitor (duration_monitor) "
                           "is not a skill")
    assert err.where == line_of(skills_file, '"stray_monitor"')


def test_tasks_without_a_kinematic_loop_are_refused(session: Session,
                                                   skills_file: Path) -> None:
    err = refused(session, "tasks_without_loop")
    assert err.message == "tasks_without_loop has tasks but no kinematic loop"
    assert err.where == line_of(skills_file, '"tasks_without_loop"')


def test_two_kinematic_loops_giving_the_same_coordinate_are_refused(
        session: Session, skills_file: Path) -> None:
    err = refused(session, "two_loops_one_coordinate")
    assert err.message == ("two_loops_one_coordinate: coordinate 'x' is provided by two "
                           "kinematic loops")
    assert err.where == line_of(skills_file, '"two_loops_one_coordinate"')


def test_concurrent_skills_making_one_frame_are_refused_naming_both_at_the_second(
        session: Session, skills_file: Path) -> None:
    err = refused(session, "same_frame_twice")
    assert err.message == (
        "same_frame_twice: same_frame_twice.skills.h1 and same_frame_twice.skills.h2 run at "
        "once and both make the temporary frame 'hold_temp_frame'; give one of them another "
        "name")
    assert err.where == line_of(skills_file, '"h2"')


# -- two loops, evaluated together ------------------------------------------------------

def test_a_skill_with_two_loops_measures_both_in_order(session: Session) -> None:
    def measured(skill: str) -> tuple[np.ndarray, np.ndarray, tuple[str, ...]]:
        runner = session.start(skill)
        root = runner.root
        return root.values.copy(), root.jacobian.copy(), root.coordinate_names

    cart_values, cart_jacobian, cart_names = measured("one_loop")
    joint_values, joint_jacobian, joint_names = measured("joints_only")
    values, jacobian, names = measured("two_loops")
    assert len(cart_names) == 6 and len(joint_names) == 7
    assert names == cart_names + joint_names
    # the cartesian loop's rows first, then the joint loop's
    np.testing.assert_allclose(values, np.concatenate([cart_values, joint_values]))
    np.testing.assert_allclose(jacobian, np.vstack([cart_jacobian, joint_jacobian]))
    np.testing.assert_allclose(joint_jacobian, np.eye(7), atol=1e-12)  # q measured as q
    assert np.abs(cart_jacobian).max() > 0.1

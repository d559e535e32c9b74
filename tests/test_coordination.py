"""The statechart rules of workbench.coordination.interpreter, on the simulated robot."""

from __future__ import annotations

from pathlib import Path

import workbench as wb
from tests.conftest import DATA
from workbench.execution.result import RunResult
from workbench.session import Session


def run(tmp_path: Path, text: str, skill: str) -> RunResult:
    f = tmp_path / f"{skill}.xml"
    f.write_text(f"<library>\n{text}\n</library>\n")
    lib = wb.load(DATA / "usage.xml", DATA / "execution.xml", f, library=True, robot="panda")
    return Session(lib).run(skill, timeout=5)


def idle(name: str, event: str, duration: float = 0.1) -> str:
    return (f'<clone id="{name}" prototype="idle_duration"><member id="duration">{duration}'
            f'</member><member id="monitors"><member id="timer"><member id="event">{event}'
            '</member></member></member></clone>')


def test_an_event_of_a_skill_an_earlier_event_of_the_cycle_stopped_is_dropped(
        tmp_path: Path) -> None:
    # p's `go` leaves state a (stopping q) in the cycle where q raises `other` too
    result = run(tmp_path, f"""<clone id="drop" prototype="statechart_skill">
  <member id="skills">
    <clone id="a" prototype="concurrency_skill">
      <member id="skills">{idle("p", "go")}{idle("q", "other")}</member>
      <member id="transitions">
        <clone prototype="transition"><member id="event">go</member>
          <member id="target">b</member></clone>
      </member>
    </clone>
    {idle("b", "succeeded")}
  </member>
  <member id="transitions">
    <clone prototype="transition"><member id="source">b</member>
      <member id="outcome">done</member></clone>
  </member>
</clone>""", "drop")
    assert result.event == "done"
    assert [(p.rsplit(".", 1)[-1], e) for _t, p, e in result.trace.events] == [
        ("p", "go"), ("b", "succeeded")]


def test_a_states_own_transition_comes_before_the_statecharts(tmp_path: Path) -> None:
    result = run(tmp_path, f"""<clone id="both" prototype="statechart_skill">
  <member id="skills">
    <clone id="a" prototype="idle_duration"><member id="duration">0.1</member>
      <member id="transitions">
        <clone prototype="transition"><member id="outcome">own</member></clone>
      </member>
    </clone>
    {idle("unused", "succeeded")}
  </member>
  <member id="transitions">
    <clone prototype="transition"><member id="source">a</member>
      <member id="outcome">chart</member></clone>
  </member>
</clone>""", "both")
    assert result.event == "own"

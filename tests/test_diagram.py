"""The statechart view (issue 11, part 3; DESIGN §10): ``wb.diagram(skill)`` and
``workbench diagram FILE --skill ID -o OUT.svg`` draw a sequence, concurrency or
statechart skill as SVG — nested states inside their parents, transitions
labelled with their events, outcomes as final states — and highlight the
active states of a run."""

from __future__ import annotations

import inspect
import os
import subprocess
import sys
import xml.etree.ElementTree as ET
from collections import Counter
from pathlib import Path

import graphviz
import pytest

import workbench as wb
from workbench.cli import main
from workbench.widgets.diagram import ACTIVE_FILL, ACTIVE_STROKE, Diagram

ROOT = Path(__file__).resolve().parents[1]
APPS = ROOT / "skills" / "applications"
SVG = "{http://www.w3.org/2000/svg}"
XLINK = "{http://www.w3.org/1999/xlink}"
# The robot each application runs on (Makefile `demo`).
ROBOTS = {"pick_and_place": "panda", "peg_in_hole": "panda", "top_hat_rail": "panda",
          "screwdriving": "ur5e"}


def here() -> str:
    """This test's file:line as the workbench names a caller's line."""
    frame = inspect.currentframe()
    assert frame is not None and frame.f_back is not None
    return f"{os.path.relpath(__file__)}:{frame.f_back.f_lineno}"


def chart_names(skill: wb.Parameter) -> tuple[Counter[str], set[str]]:
    """The states (by label, each as often as it occurs) and the events of a skill's
    chart, read from the parameter model: sub-skills, their monitors' events (undefined:
    succeeded), transitions' events (undefined: succeeded) and outcomes."""
    states: Counter[str] = Counter([str(skill.id)])
    events: set[str] = set()

    def walk(p: wb.Parameter) -> None:
        for m in p["monitors"]:
            events.add(m["event"].value if "event" in m and m["event"].value else "succeeded")
        for t in p["transitions"]:
            events.add(t["event"].value if "event" in t and t["event"].value else "succeeded")
            if "outcome" in t and t["outcome"].value:
                events.add(t["outcome"].value)
        for i, kid in enumerate(p["skills"]):
            states[kid.id or f"{kid.prototype}[{i}]"] += 1
            walk(kid)

    walk(skill)
    return states, events


def texts(svg: str) -> list[str]:
    return [t.text or "" for t in ET.fromstring(svg).iter(f"{SVG}text")]


def shapes(svg: str, kind: str) -> dict[str, dict[str, str]]:
    """For each state drawn as a node (`kind` "node") or a cluster ("cluster"): its path
    (its tooltip starts with it) → the attributes of its outline (fill, stroke)."""
    out: dict[str, dict[str, str]] = {}
    for g in ET.fromstring(svg).iter(f"{SVG}g"):
        link = g.find(f"{SVG}g/{SVG}a")
        if g.get("class") != kind or link is None:
            continue
        shape = next((e for e in link if e.tag in (f"{SVG}path", f"{SVG}polygon",
                                                   f"{SVG}ellipse")), None)
        if shape is not None:  # (an unseen cluster that keeps a plain state in its column)
            out[link.get(f"{XLINK}title", "").split(" ")[0]] = dict(shape.attrib)
    return out


@pytest.fixture(scope="module")
def peg() -> wb.Library:
    return wb.load(APPS / "peg_in_hole.xml", library=True, robot="panda")


# ------------------------------------------------------------------ the command line

@pytest.mark.parametrize("app", sorted(ROBOTS))
def test_workbench_diagram_writes_an_svg_naming_every_state_and_event_of_the_application(
        app: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / f"{app}.svg"
    assert main(["diagram", str(APPS / f"{app}.xml"), "-o", str(out)]) == 0
    assert f"to {out}" in capsys.readouterr().err
    lib = wb.load(APPS / f"{app}.xml", library=True, robot=ROBOTS[app])
    states, events = chart_names(lib[app])  # the file's last skill, --skill's default
    drawn = Counter(texts(out.read_text()))
    assert not states - drawn, f"states not drawn: {states - drawn}"
    assert events <= set(drawn), f"events not drawn: {events - set(drawn)}"
    assert len(states) > 3 and "succeeded" in events


def test_workbench_diagram_without_an_output_file_prints_the_svg() -> None:
    proc = subprocess.run([sys.executable, "-m", "workbench", "diagram",
                           "skills/applications/screwdriving.xml", "--skill", "drive_screw"],
                          capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.lstrip().startswith("<?xml") and proc.stdout.rstrip().endswith("</svg>")
    assert {"drive_screw", "wait_tight", "screw_timeout"} <= set(texts(proc.stdout))
    assert "screw_1" not in texts(proc.stdout)  # drive_screw, not the file's last skill


@pytest.mark.parametrize(("skill", "says"), [
    ("no_such_skill", "error: --skill: unknown skill 'no_such_skill'"),
    ("lin_motion", "is a plain skill"),
    ("float", "is a built-in primitive, not a skill"),
])
def test_a_bad_skill_exits_2_with_one_line_and_no_svg(skill: str, says: str,
                                                     tmp_path: Path) -> None:
    out = tmp_path / "out.svg"
    proc = subprocess.run([sys.executable, "-m", "workbench", "diagram",
                           "skills/applications/peg_in_hole.xml", "--skill", skill,
                           "-o", str(out)],
                          capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert proc.returncode == 2, (proc.stdout, proc.stderr)
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and says in lines[0] and "Traceback" not in proc.stderr
    assert proc.stdout == "" and not out.exists()
    if skill == "lin_motion":  # at the skill's own element
        where = wb.load(library=True)["lin_motion"].where
        assert lines[0].startswith(f"{where}: error: 'lin_motion'"), lines[0]


# ------------------------------------------------------------------ from Python

def test_a_plain_skill_is_refused_at_the_callers_line(peg: wb.Library) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        where = here(); wb.diagram(peg["peg_in_hole"]["skills"]["above_hole"])  # noqa: E702
    assert err.value.where == where
    assert "plain skill" in err.value.message and "sequence_skill" in err.value.message
    with pytest.raises(wb.WorkbenchError) as err:
        where = here(); wb.diagram(peg["peg_in_hole"]["end_z"])  # noqa: E702
    assert err.value.where == where and "not a skill" in err.value.message
    with pytest.raises(wb.WorkbenchError) as err:
        where = here(); wb.diagram("peg_in_hole")  # type: ignore[arg-type]  # noqa: E702
    assert err.value.where == where and "lib['screwdriving']" in err.value.message


def test_a_diagram_shows_as_svg_in_a_notebook_and_keeps_its_dot_source(
        peg: wb.Library) -> None:
    d = wb.diagram(peg["peg_in_hole"])
    assert d._repr_svg_() == d.svg and d.svg.rstrip().endswith("</svg>")
    assert d.dot.startswith("digraph") and "doublecircle" in d.dot
    assert d.states[0] == "peg_in_hole" and "peg_in_hole/touch/guard" in d.states


def test_the_active_state_is_filled_and_its_composites_outlined(peg: wb.Library) -> None:
    still = wb.diagram(peg["peg_in_hole"])
    running = wb.diagram(peg["peg_in_hole"], active={"peg_in_hole/touch/(move | hold | guard)"})
    assert running.svg != still.svg
    nodes, before = shapes(running.svg, "node"), shapes(still.svg, "node")
    assert {n: a["fill"] for n, a in before.items()} == dict.fromkeys(nodes, "white")
    # the concurrency's parallel states, all active; insert's hold is another state
    assert sorted(n for n, a in nodes.items() if a["fill"] == ACTIVE_FILL) == [
        "peg_in_hole/touch/guard", "peg_in_hole/touch/hold", "peg_in_hole/touch/move"]
    clusters = shapes(running.svg, "cluster")
    assert sorted(n for n, a in clusters.items() if a["stroke"] == ACTIVE_STROKE) == [
        "peg_in_hole", "peg_in_hole/touch"]
    assert clusters["peg_in_hole/touch"]["fill"] == \
        shapes(still.svg, "cluster")["peg_in_hole/touch"]["fill"]  # outlined, not filled
    assert running.active == {"peg_in_hole", "peg_in_hole/touch", "peg_in_hole/touch/move",
                              "peg_in_hole/touch/hold", "peg_in_hole/touch/guard"}
    assert running.highlight(None).svg == still.svg  # the same layout, recoloured


def test_the_active_path_of_a_running_session_is_highlighted(peg: wb.Library) -> None:
    s = wb.Session(peg, scene="peg_in_hole")
    s.start("peg_in_hole")
    s.step()
    assert s.active == "peg_in_hole/above_hole"
    d = wb.diagram(peg["peg_in_hole"], active=s.active)
    assert shapes(d.svg, "node")["peg_in_hole/above_hole"]["fill"] == ACTIVE_FILL
    assert d.highlight(["peg_in_hole/not_a_state"]).active == {"peg_in_hole"}
    s.stop()


# ------------------------------------------------------------------ what is drawn

def edges_of(d: Diagram, source: str) -> dict[str, tuple[str | None, str | None, bool]]:
    """event → (target, outcome, implicit) of the transitions leaving state `source`."""
    out = {}
    for state in d.chart.walk():
        for e in state.edges:
            if e.source == source:
                out[e.event] = (e.target, e.outcome, e.implicit)
    return out


def test_a_sequence_chains_its_states_on_succeeded_and_ends_with_its_last() -> None:
    lib = wb.load(APPS / "pick_and_place.xml", library=True)
    d = wb.diagram(lib["pick_and_place"])
    top = d.chart
    assert top.initial == ("pick_and_place/open",)
    assert edges_of(d, "pick_and_place/open") == {
        "succeeded": ("pick_and_place/approach_part", None, True)}
    assert edges_of(d, "pick_and_place/retreat") == {"succeeded": (None, "succeeded", True)}
    # a grasp that closes on nothing ends the sequence; opening the gripper cannot miss
    assert edges_of(d, "pick_and_place/grasp")["grasp_failed"] == (None, "grasp_failed", True)
    assert "grasp_failed" not in edges_of(d, "pick_and_place/release")
    assert top.outcomes == ("grasp_failed", "succeeded")


def test_a_statechart_draws_its_transitions_and_the_events_it_leaves_unhandled() -> None:
    lib = wb.load(APPS / "screwdriving.xml", library=True)
    d = wb.diagram(lib["screwdriving"])
    assert d.chart.initial == ("screwdriving/pick",)
    assert edges_of(d, "screwdriving/drive") == {
        "succeeded": ("screwdriving/next_screw", None, False),    # written in the DSL
        "screw_timeout": (None, "screw_timeout", True)}           # unhandled: ends the chart
    assert edges_of(d, "screwdriving/next_screw") == {       # the choice of Fig. 7
        "next": ("screwdriving/drive", None, False),
        "done": ("screwdriving/place_back", None, False)}
    assert edges_of(d, "screwdriving/place_back") == {"succeeded": (None, "succeeded", False)}
    assert edges_of(d, "screwdriving/drive/wait_tight")["screw_timeout"] == (
        None, "screw_timeout", True)
    assert set(d.chart.outcomes) == {"succeeded", "screw_timeout", "grasp_failed"}


def test_a_concurrency_enters_all_its_states_and_ends_with_the_first_event(
        peg: wb.Library) -> None:
    d = wb.diagram(peg["compliant_insert"])
    assert d.chart.initial == ("compliant_insert/press", "compliant_insert/hold",
                               "compliant_insert/deep")
    assert edges_of(d, "compliant_insert/deep") == {"succeeded": (None, "succeeded", True)}
    assert edges_of(d, "compliant_insert/hold") == {}  # no monitor: it never ends alone


BAD_CHART = """<library>
  <clone id="bad_chart" prototype="statechart_skill">
    <member id="skills">
      <clone id="wait" prototype="idle_duration">
        <member id="transitions">
          <clone prototype="transition">
            <member id="target">nowhere</member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>
</library>
"""


def test_a_transition_to_an_unknown_state_is_refused_at_its_line(tmp_path: Path) -> None:
    f = tmp_path / "bad_chart.xml"
    f.write_text(BAD_CHART)
    lib = wb.load(f, library=True)
    with pytest.raises(wb.WorkbenchError) as err:
        wb.diagram(lib["bad_chart"])
    assert err.value.where is not None and err.value.where.endswith("bad_chart.xml:6")
    assert "unknown target state 'nowhere'" in err.value.message


def test_following_a_run_lays_the_chart_out_once_until_the_chart_changes(
        monkeypatch: pytest.MonkeyPatch) -> None:
    calls: list[str] = []
    real = graphviz.pipe_string

    def counted(*args: object, **kwargs: object) -> str:
        calls.append("dot")
        return real(*args, **kwargs)  # type: ignore[arg-type]

    monkeypatch.setattr(graphviz, "pipe_string", counted)
    lib = wb.load(APPS / "peg_in_hole.xml", library=True)
    mine = lib["peg_in_hole"].clone("my_peg")  # a chart not drawn before
    first = wb.diagram(mine)
    for path in ("my_peg/above_hole", "my_peg/touch/(move | hold | guard)"):
        wb.diagram(mine, active=path)
    mine["above"] = "0, 0, 0.03, 0, 0, 0"  # an edit that leaves the chart as it was
    assert wb.diagram(mine).svg == first.svg
    assert calls == ["dot"]
    mine["skills"]["touch"]["event"] = "contact"  # the chart changes
    changed = wb.diagram(mine)
    assert calls == ["dot", "dot"] and "contact" in texts(changed.svg)
    lib.undo()
    assert "contact" not in texts(wb.diagram(mine).svg)

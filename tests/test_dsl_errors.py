"""Bad input: a clear WorkbenchError naming file:line and the element; the library unchanged."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

import workbench as wb
from tests.conftest import DATA as DATA_DIR

GOOD = """<library>
  <clone id="base_skill" prototype="skill">
    <clone id="speed" prototype="float">0.1</clone>
  </clone>
</library>
"""

CASES = {
    "malformed": ("""<library>
  <clone id="a" prototype="skill">
    <clone id="x" prototype="float">1</clone>
</library>
""", 4, "malformed XML"),
    "unknown_prototype": ("""<library>
  <clone id="a" prototype="skill">
    <clone id="x" prototype="flaot">1</clone>
  </clone>
</library>
""", 3, "unknown prototype 'flaot' (did you mean 'float'?)"),
    "duplicate_top_level": ("""<library>
  <clone id="base_skill" prototype="skill"/>
</library>
""", 2, "duplicate top-level id 'base_skill'"),
    "duplicate_in_dictionary": ("""<library>
  <clone id="a" prototype="skill">
    <clone id="x" prototype="float">1</clone>
    <clone id="x" prototype="float">2</clone>
  </clone>
</library>
""", 4, "duplicate id 'x' in a"),
    "abc_for_float": ("""<library>
  <clone id="a" prototype="base_skill">
    <member id="speed">abc</member>
  </clone>
</library>
""", 3, "'abc' is not a float"),
    "cycle": ("""<library>
  <clone id="a" prototype="b"/>
  <clone id="b" prototype="c"/>
  <clone id="c" prototype="a"/>
</library>
""", None, "cycle of prototypes"),
    "nested_wrong_type": ("""<library>
  <clone id="a" prototype="controller_assignment">
    <member id="controller">
      <clone prototype="monitor"/>
    </member>
  </clone>
</library>
""", 4, "must derive from 'controller'"),
    "entity_expansion": ("""<?xml version="1.0"?>
<!DOCTYPE lolz [
 <!ENTITY lol "lol">
 <!ENTITY lol2 "&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;">
]>
<library><clone id="a" prototype="string">&lol2;</clone></library>
""", 2, "<!DOCTYPE> is not allowed"),
    "external_entity": ("""<!DOCTYPE library [<!ENTITY xxe SYSTEM "file:///etc/passwd">]>
<library><clone id="a" prototype="string">&xxe;</clone></library>
""", 1, "not allowed"),
    "member_edits_nothing": ("""<library>
  <clone id="a" prototype="base_skill">
    <member id="sped">0.2</member>
  </clone>
</library>
""", 3, "edits nothing"),
}


@pytest.fixture
def lib(tmp_path: Path) -> wb.Library:
    good = tmp_path / "good.xml"
    good.write_text(GOOD)
    return wb.load(good)


def _snapshot(lib: wb.Library) -> tuple[list[str], object]:
    return lib.ids(), lib["base_skill"].value


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_input_names_file_line_and_leaves_library_unchanged(
        case: str, lib: wb.Library, tmp_path: Path) -> None:
    text, line, message = CASES[case]
    bad = tmp_path / f"{case}.xml"
    bad.write_text(text)
    before = _snapshot(lib)
    with pytest.raises(wb.WorkbenchError) as err:
        lib.load(bad)
    out = str(err.value)
    assert message in out
    if line is not None:
        assert f"{case}.xml:{line}: error:" in out
    else:
        assert f"{case}.xml:" in out
    assert _snapshot(lib) == before


@pytest.mark.parametrize("case", sorted(CASES))
def test_workbench_check_reports_bad_input_at_its_line_without_a_traceback(
        case: str, tmp_path: Path) -> None:
    text, line, message = CASES[case]
    good, bad = tmp_path / "good.xml", tmp_path / f"{case}.xml"
    good.write_text(GOOD)   # as the library the Python test above loads onto
    bad.write_text(text)
    proc = subprocess.run([sys.executable, "-m", "workbench", "check", str(good), str(bad)],
                          capture_output=True, text=True, timeout=120)
    assert "Traceback" not in proc.stderr + proc.stdout, proc.stderr
    assert proc.returncode == 2 and message in proc.stderr
    assert f"{case}.xml:{line if line is not None else ''}" in proc.stderr


def test_entities_are_never_expanded(tmp_path: Path) -> None:
    bad = tmp_path / "bomb.xml"
    bad.write_text(CASES["entity_expansion"][0])
    with pytest.raises(wb.WorkbenchError, match="refused, not expanded"):
        wb.load(bad)


def test_unresolved_reference_names_its_line_and_the_scopes_searched(tmp_path: Path) -> None:
    f = tmp_path / "ref.xml"
    f.write_text("""<library>
  <clone id="a" prototype="skill">
    <clone id="speed" prototype="float"/>
    <member id="tasks">
      <clone id="t" prototype="task">
        <member id="coordinates" reference_id="axes"/>
      </clone>
    </member>
  </clone>
</library>
""")
    lib = wb.load(f)  # lazy: loading is fine
    with pytest.raises(wb.WorkbenchError) as err:
        lib["a"].tasks.t.coordinates.value  # noqa: B018
    assert str(err.value) == (f"{wb.dsl.reader.display_path(f)}:6: error: reference 'axes' not "
                              "found; searched: a.tasks.t, a.tasks, a, globals")
    problems = lib.check()
    assert [p.where for p in problems] == [f"{wb.dsl.reader.display_path(f)}:6"]


def test_duplicate_top_level_names_both_places(lib: wb.Library, tmp_path: Path) -> None:
    bad = tmp_path / "dup.xml"
    bad.write_text(CASES["duplicate_top_level"][0])
    with pytest.raises(wb.WorkbenchError) as err:
        lib.load(bad)
    assert "good.xml:2" in str(err.value) and "dup.xml:2" in str(err.value)


def test_several_problems_are_reported_together(tmp_path: Path) -> None:
    f = tmp_path / "two.xml"
    f.write_text("""<library>
  <clone id="a" prototype="nope"/>
  <clone id="b" prototype="float">abc</clone>
</library>
""")
    with pytest.raises(wb.WorkbenchError) as err:
        wb.load(f)
    lines = str(err.value).splitlines()
    assert len(lines) == 2
    assert lines[0].endswith("unknown prototype 'nope'") and "two.xml:2" in lines[0]
    assert "two.xml:3" in lines[1] and "'abc' is not a float" in lines[1]


def test_workbench_check_prints_messages_without_traceback_and_exits_2(tmp_path: Path) -> None:
    bad = tmp_path / "bad.xml"
    bad.write_text(CASES["abc_for_float"][0].replace("base_skill", "lin_motion")
                   .replace('"speed"', '"offsets"'))
    proc = subprocess.run([sys.executable, "-m", "workbench", "check", str(bad)],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2, proc.stdout + proc.stderr
    assert "Traceback" not in proc.stderr + proc.stdout
    assert "bad.xml:3: error: <member id=\"offsets\">: 'abc' is not a float" in proc.stderr


def test_python_edit_with_a_bad_value_changes_nothing(listings: wb.Library) -> None:
    m = listings["my_lin_motion"]
    before = m.offsets.value
    with pytest.raises(wb.WorkbenchError, match="not a float"):
        m.offsets = "abc"
    assert m.offsets.value == before
    with pytest.raises(wb.WorkbenchError):
        listings.clone("x", "lin_motion", axes="z", offsets="abc")
    assert "x" not in listings


def test_a_reference_of_the_wrong_type_is_an_error_not_a_recursion(tmp_path: Path) -> None:
    f = tmp_path / "loop.xml"
    f.write_text('<library>\n<clone id="a" prototype="skill">\n'
                 '  <clone id="axes" prototype="string_csv"/>\n'
                 '  <member id="monitors"><clone id="m" prototype="monitor">\n'
                 '    <member id="event" reference_id="axes"/></clone></member>\n'
                 '</clone>\n'
                 '<clone id="b" prototype="a"><member id="axes" reference_id="monitors"/>'
                 '</clone>\n</library>')
    lib = wb.load(f)
    with pytest.raises(wb.WorkbenchError, match=r"loop.xml:7: error: reference 'monitors' "
                       r"stands for b.monitors, a list parameter, but b.axes is a string_csv"):
        lib["b"].axes.value  # noqa: B018
    assert [p.where for p in lib.check()][0].endswith("loop.xml:5")


def test_ids_are_names(tmp_path: Path) -> None:
    f = tmp_path / "ids.xml"
    f.write_text('<library>\n<clone id="a.b" prototype="skill"/>\n</library>')
    with pytest.raises(wb.WorkbenchError, match=r"ids.xml:2: error: <clone id=\"a.b\">: an id "
                       "is a name"):
        wb.load(f)


def test_a_nested_holding_a_reference_is_type_checked(tmp_path: Path) -> None:
    f = tmp_path / "nref.xml"
    f.write_text('<library>\n<clone id="nac" prototype="dictionary"/>\n'
                 '<clone id="ca" prototype="controller_assignment">\n'
                 '  <member id="controller"><reference reference_id="nac"/></member>\n'
                 '</clone>\n</library>')
    problems = wb.load(f).check()
    assert len(problems) == 1
    assert problems[0].where.endswith("nref.xml:4")
    assert "nested ca.controller must hold a controller, but it holds nac" in str(problems[0])


def test_edits_through_a_reference_are_refused_naming_where_they_would_land() -> None:
    lib = wb.load(DATA_DIR / "listings.xml", robot="panda")
    chain = lib["my_lin_motion"].kinematic_elements[0].robot_chains[0]
    with pytest.raises(wb.WorkbenchError, match=r"robot.chain.tip is reached through the "
                       r"reference 'robot.chain'"):
        chain.tip = "panda_link7"
    assert lib["robot"].chain.tip.value == "panda_flange"


def test_a_visibility_must_be_one_of_the_four(tmp_path: Path) -> None:
    f = tmp_path / "vis.xml"
    f.write_text('<library>\n<type id="t" prototype="float">\n  <meta>\n'
                 '    <member id="visibility">hiden</member>\n  </meta>\n</type>\n</library>')
    with pytest.raises(wb.WorkbenchError, match=r"vis.xml:4: error: .*'hiden' is not one of "
                       "required, basic, expert, hidden"):
        wb.load(f)

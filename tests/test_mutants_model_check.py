"""What `workbench check` and a run find missing or unresolved: required values (with the
place to fix them) and the strict reference check (mutation pass, model)."""

from __future__ import annotations

from pathlib import Path

import pytest

import workbench as wb
from tests.conftest import DATA
from workbench.dsl.reader import display_path
from workbench.model.validate import missing_required
from workbench.model.walk import walk

REQUIRED = """<library>
<type id="part" prototype="dictionary">
  <type id="mass" prototype="float">
    <meta><member id="restrictions"><member id="required">true</member></member></meta>
  </type>
  <type id="name" prototype="string">
    <meta><member id="visibility">required</member></meta>
  </type>
  <clone id="colour" prototype="string"/>
</type>
<type id="holder" prototype="dictionary">
  <reference id="alias" reference_id="nothing_here"/>
  <type id="group" prototype="dictionary">
    <meta><member id="visibility">required</member></meta>
  </type>
  <type id="items" prototype="list">
    <meta><member id="visibility">required</member></meta>
  </type>
  <type id="slot" prototype="nested">
    <meta><member id="visibility">required</member></meta>
  </type>
  <clone id="part" prototype="part"/>
  <clone id="spare" prototype="part"/>
</type>
<clone id="mine" prototype="holder">
  <member id="spare">
    <member id="mass">2</member>
  </member>
</clone>
</library>
"""


@pytest.fixture
def required(tmp_path: Path) -> tuple[wb.Library, str]:
    f = tmp_path / "required.xml"
    f.write_text(REQUIRED)
    return wb.load(f), display_path(f)


def test_every_undefined_required_value_is_named_at_the_line_of_the_users_definition(
        required: tuple[wb.Library, str]) -> None:
    lib, f = required
    problems = missing_required(lib["mine"])
    # a reference, a required dictionary, list or nested and a defined value are not problems;
    # `mine` does not edit `part` (its own line, 25) but does edit `spare` (line 26)
    assert [(p.where, p.message) for p in problems] == [
        (f"{f}:25", f"'mine.part.mass' is required but undefined (declared at {f}:3)"),
        (f"{f}:25", f"'mine.part.name' is required but undefined (declared at {f}:6)"),
        (f"{f}:26", f"'mine.spare.name' is required but undefined (declared at {f}:6)"),
    ]


def test_a_required_value_given_in_python_is_no_longer_missing(
        required: tuple[wb.Library, str]) -> None:
    lib, f = required
    lib["mine"].part.mass = 1.5
    lib["mine"].part.name = "bolt"
    assert [p.message for p in missing_required(lib["mine"])] == [
        f"'mine.spare.name' is required but undefined (declared at {f}:6)"]


STRICT = """<library>
<clone id="outer" prototype="skill">
  <member id="skills">
    <clone prototype="base"/>
  </member>
</clone>
<clone id="base" prototype="skill">
  <clone id="axes" prototype="string_csv">x</clone>
  <member id="tasks">
    <clone prototype="task">
      <member id="coordinates" reference_id="axis"/>
    </clone>
    <clone id="named" prototype="task">
      <member id="coordinates" reference_id="axs"/>
      <member id="controller_assignments">
        <clone prototype="controller_assignment">
          <member id="controller">
            <clone prototype="position_controller">
              <member id="gain" reference_id="gian"/>
            </clone>
          </member>
        </clone>
      </member>
    </clone>
  </member>
</clone>
<clone id="derived" prototype="base"/>
</library>
"""


def test_the_strict_check_resolves_every_reference_in_lists_nesteds_and_clones(
        tmp_path: Path) -> None:
    f = tmp_path / "strict.xml"
    f.write_text(STRICT)
    lib = wb.load(f)  # references are lazy: the load is fine
    where = display_path(f)
    expected = []
    # `outer` (first, lines 2-6) states no reference itself: its sub-skill's prototype does
    for top in ("outer.skills[0]", "base", "derived"):
        outside = "outer.skills, outer, " if top.startswith("outer") else ""
        named, ca = f"{top}.tasks.named", f"{top}.tasks.named.controller_assignments[0]"
        expected += [
            (6 + 5, f"reference 'axis' not found; searched: {top}.tasks[0], {top}.tasks, {top}, "
                f"{outside}globals"),
            (9 + 5, f"reference 'axs' not found; searched: {named}, {top}.tasks, {top}, "
                f"{outside}globals"),
            # the nested and the controller it holds share a path: it is searched twice
            (14 + 5, f"reference 'gian' not found; searched: {ca}.controller, {ca}.controller, "
                     f"{ca}, "
                 f"{named}.controller_assignments, {named}, {top}.tasks, {top}, {outside}"
                 "globals"),
        ]
    assert [(p.where, p.message) for p in lib.check()] == [
        (f"{where}:{line}", message) for line, message in expected]
    assert lib.check(strict=False) == []


def test_a_library_without_broken_references_passes_the_strict_check() -> None:
    assert wb.load(DATA / "listings.xml", robot="panda").check() == []


@pytest.mark.parametrize("shape", [tuple, iter])
def test_walk_takes_children_as_any_iterable(shape: type) -> None:
    lib = wb.load(DATA / "listings.xml")
    m = lib["my_lin_motion"]
    kids = [m.axes, m.offsets]
    assert [v.path for v in walk(m, lambda v: shape(kids) if v is m else [])] == [
        "my_lin_motion", "my_lin_motion.axes", "my_lin_motion.offsets"]


def test_a_nested_holding_a_reference_of_the_wrong_type_is_named_at_the_reference(
        tmp_path: Path) -> None:
    f = tmp_path / "nref.xml"
    f.write_text('<library>\n<clone id="nac" prototype="dictionary"/>\n'
                 '<clone id="ca" prototype="controller_assignment">\n'
                 '  <member id="controller">\n    <reference reference_id="nac"/>\n'
                 '  </member>\n</clone>\n</library>')
    assert [(p.where, p.message) for p in wb.load(f).check()] == [
        (f"{display_path(f)}:5", "nested ca.controller must hold a controller, but it holds "
                                 "nac (a dictionary)")]

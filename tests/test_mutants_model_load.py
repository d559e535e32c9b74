"""Bad DSL a user may write, each refused with its exact message at its exact line (the
checks of `workbench.model.validate`, `inheritance` and `store`; mutation pass, model)."""

from __future__ import annotations

from pathlib import Path

import pytest

import workbench as wb
from tests.conftest import DATA
from workbench.dsl.reader import display_path

# name: (file text, [(line, message), ...] — every problem reported, in order)
CASES: dict[str, tuple[str, list[tuple[int, str]]]] = {
    "two_children_in_a_nested": ("""<library>
<clone id="a" prototype="controller_assignment">
  <member id="controller">
    <clone prototype="position_controller"/>
    <clone prototype="force_controller"/>
  </member>
</clone>
</library>""", [(5, "nested a.controller holds exactly one parameter, got 2")]),
    "a_nested_child_of_the_wrong_type": ("""<library>
<clone id="a" prototype="controller_assignment">
  <member id="controller">
    <clone prototype="monitor"/>
  </member>
</clone>
</library>""", [(4, "<clone prototype=\"monitor\"> in nested a.controller must derive from "
                 "'controller', but its prototypes are monitor → dictionary")]),
    "a_nested_child_of_an_unknown_prototype": ("""<library>
<clone id="a" prototype="controller_assignment">
  <member id="controller">
    <clone prototype="nope_controller"/>
  </member>
</clone>
</library>""", [(4, "unknown prototype 'nope_controller' (did you mean 'force_controller'?)")]),
    "members_in_a_basic_parameter": ("""<library>
<clone id="a" prototype="float">
  <clone id="x" prototype="int"/>
  <clone id="y" prototype="int"/>
</clone>
</library>""", [(3, "<clone id=\"a\" prototype=\"float\">: a float parameter has no members "
                 "(<clone id=\"x\" prototype=\"int\"> at line 3)")]),
    "a_value_in_a_dictionary": ("""<library>
<clone id="a" prototype="dictionary">a value far too long to be shown in full in a message</clone>
</library>""", [(2, "<clone id=\"a\" prototype=\"dictionary\">: a dictionary parameter cannot "
                 "hold the value 'a value far too long to be shown in full'")]),
    "a_value_and_a_reference": ("""<library>
<clone id="a" prototype="lin_motion">
  <member id="axes" reference_id="offsets">x</member>
</clone>
</library>""", [(3, "<member id=\"axes\"> has both a value and a reference_id")]),
    "dictionary_entries_without_ids": ("""<library>
<clone id="a" prototype="dictionary">
  <clone prototype="float"/>
  <clone prototype="int"/>
</clone>
</library>""", [(3, "<clone prototype=\"float\"> in dictionary a needs an id"),
                (4, "<clone prototype=\"int\"> in dictionary a needs an id")]),
    "meta_entries_without_ids": ("""<library>
<type id="t" prototype="float">
  <meta>
    <clone prototype="float"/>
    <clone prototype="int"/>
  </meta>
</type>
</library>""", [(4, "<clone prototype=\"float\"> in meta needs an id"),
                (5, "<clone prototype=\"int\"> in meta needs an id")]),
    "a_list_position_past_the_end": ("""<library>
<clone id="c" prototype="cartesian">
  <member id="kinematic_elements">
    <member index="0">
      <member id="robot_chains">
        <member index="0"><member id="coordinate_type">feature</member></member>
        <member index="2"/>
      </member>
    </member>
  </member>
</clone>
</library>""", [(7, "<member index=\"2\">: the prototype's list has 2 items")]),
    "a_list_item_id_the_prototype_lacks": ("""<library>
<clone id="c" prototype="cartesian">
  <member id="kinematic_elements">
    <member index="0">
      <member id="robot_chains">
        <member id="ch_tol"/>
      </member>
    </member>
  </member>
</clone>
</library>""", [(6, "<member id=\"ch_tol\"> edits nothing: the prototype's list has no item "
                 "'ch_tol'")]),
    "a_dictionary_member_the_prototype_lacks": ("""<library>
<clone id="a" prototype="lin_motion">
  <member id="axis">x</member>
</clone>
</library>""", [(3, "<member id=\"axis\"> edits nothing: the prototype has no member 'axis'")]),
    "a_value_above_its_maximum": ("""<library>
<type id="t" prototype="float">
  <meta><member id="restrictions"><member id="max">1</member></member></meta>
</type>
<clone id="at_max" prototype="t">1</clone>
<clone id="above" prototype="t">2</clone>
</library>""", [(6, "<clone id=\"above\" prototype=\"t\">: 2.0 is above the maximum 1.0")]),
    "a_csv_element_outside_its_enum": ("""<library>
<type id="t" prototype="string_csv">
  <meta><member id="restrictions"><member id="enum">x, y, z</member></member></meta>
</type>
<clone id="inside" prototype="t">x, z</clone>
<clone id="outside" prototype="t">x, w</clone>
</library>""", [(6, "<clone id=\"outside\" prototype=\"t\">: 'w' is not one of x, y, z")]),
    "a_cycle_of_prototypes": ("""<library>
<clone id="a" prototype="b"/>
<clone id="b" prototype="c"/>
<clone id="c" prototype="a"/>
</library>""", [(2, "cycle of prototypes: a → b → c → a"),
                (3, "cycle of prototypes: b → c → a → b"),
                (4, "cycle of prototypes: c → a → b → c")]),
    "bad_values_in_a_nesteds_child_and_in_an_edit_of_it": ("""<library>
<clone id="a" prototype="controller_assignment">
  <member id="controller">
    <clone prototype="position_controller">
      <member id="gain">abc</member>
    </clone>
  </member>
</clone>
<clone id="b" prototype="a">
  <member id="controller">
    <member id="gain">xyz</member>
  </member>
</clone>
</library>""", [(5, "<member id=\"gain\">: 'abc' is not a float (expected float)"),
                (11, "<member id=\"gain\">: 'xyz' is not a float (expected float)")]),
    "a_bad_value_in_an_anonymous_list_item": ("""<library>
<clone id="a" prototype="skill">
  <member id="tasks">
    <clone prototype="task">
      <member id="coordinates">x</member>
      <member id="desired">abc</member>
    </clone>
  </member>
</clone>
</library>""", [(6, "<member id=\"desired\">: 'abc' is not a float (expected float_csv)")]),
    "a_nested_of_the_wrong_type_inside_meta": ("""<library>
<type id="t" prototype="float">
  <meta>
    <clone id="how" prototype="controller_assignment">
      <member id="controller"><clone prototype="monitor"/></member>
    </clone>
  </meta>
</type>
</library>""", [(5, "<clone prototype=\"monitor\"> in nested t.meta.how.controller must derive "
                 "from 'controller', but its prototypes are monitor → dictionary")]),
    "two_duplicate_ids": ("""<library>
<clone id="a" prototype="skill">
  <clone id="x" prototype="float">1</clone>
  <clone id="x" prototype="float">2</clone>
  <clone id="y" prototype="float">1</clone>
  <clone id="y" prototype="float">2</clone>
</clone>
</library>""", [(4, "duplicate id 'x' in a (first at {file}:3)"),
                (6, "duplicate id 'y' in a (first at {file}:5)")]),
    "two_duplicate_top_level_ids": ("""<library>
<clone id="a" prototype="float"/>
<clone id="a" prototype="float"/>
<clone id="b" prototype="float"/>
<clone id="b" prototype="float"/>
</library>""", [(3, "duplicate top-level id 'a' (first defined at {file}:2)"),
                (5, "duplicate top-level id 'b' (first defined at {file}:4)")]),
    # a definition with meta is read when loaded, so its reference is resolved then
    "a_broken_reference_with_meta": ("""<library>
<clone id="a" prototype="lin_motion">
  <member id="axes" reference_id="nope">
    <meta><member id="description">the axes</member></meta>
  </member>
</clone>
</library>""", [(3, "reference 'nope' not found; searched: a, globals")]),
    "a_nested_of_the_wrong_type_in_a_nesteds_child": ("""<library>
<type id="slot" prototype="nested">
  <meta><member id="type">controller_assignment</member></meta>
</type>
<clone id="s" prototype="slot">
  <clone prototype="controller_assignment">
    <member id="controller"><clone prototype="monitor"/></member>
  </clone>
</clone>
<clone id="ok" prototype="slot">
  <clone prototype="controller_assignment"/>
</clone>
<clone id="s2" prototype="ok">
  <member id="controller"><clone prototype="monitor"/></member>
</clone>
</library>""", [(7, "<clone prototype=\"monitor\"> in nested s.controller must derive from "
                 "'controller', but its prototypes are monitor → dictionary"),
                (14, "<clone prototype=\"monitor\"> in nested s2.controller must derive from "
                 "'controller', but its prototypes are monitor → dictionary")]),
    # only the definition naming the unknown prototype is at fault, not its clones
    "an_unknown_prototype_two_levels_down": ("""<library>
<clone id="a" prototype="b"/>
<clone id="b" prototype="nope"/>
</library>""", [(3, "unknown prototype 'nope'")]),
}


@pytest.fixture
def listings() -> wb.Library:
    return wb.load(DATA / "listings.xml")


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_dsl_is_refused_with_each_problem_at_its_line(
        case: str, listings: wb.Library, tmp_path: Path) -> None:
    text, expected = CASES[case]
    f = tmp_path / f"{case}.xml"
    f.write_text(text)
    before = listings.ids()
    with pytest.raises(wb.WorkbenchError) as err:
        listings.load(f)
    assert str(err.value).splitlines() == [
        f"{display_path(f)}:{line}: error: {message.format(file=display_path(f))}"
        for line, message in expected]
    assert listings.ids() == before


def test_list_positions_0_and_the_last_are_edited_in_place(listings: wb.Library,
                                                           tmp_path: Path) -> None:
    f = tmp_path / "ends.xml"
    f.write_text("""<library>
<clone id="c" prototype="cartesian">
  <member id="kinematic_elements">
    <member index="0">
      <member id="robot_chains">
        <member index="0"><member id="tip">t0</member></member>
        <member index="1"><member id="coordinate_type">feature</member></member>
      </member>
    </member>
  </member>
</clone>
</library>""")
    listings.load(f)
    chains = listings["c"].kinematic_elements[0].robot_chains
    assert len(chains) == 2 and chains.keys() == ["ch_tool"]
    assert chains[1].coordinate_type.value == "feature"
    assert listings["cartesian"].kinematic_elements[0].robot_chains[1].coordinate_type.value == \
        "object"


def test_min_and_max_leave_a_bool_alone(listings: wb.Library, tmp_path: Path) -> None:
    f = tmp_path / "flag.xml"
    f.write_text("""<library>
<type id="flag" prototype="bool">
  <meta><member id="restrictions"><member id="max">0</member></member></meta>
</type>
<clone id="on" prototype="flag">true</clone>
</library>""")
    listings.load(f)
    assert listings["on"].value is True


def test_the_chain_of_an_unknown_name_is_an_error_without_a_place(
        listings: wb.Library) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        listings.definitions.chain("lin_motoin")
    assert err.value.message == "unknown prototype 'lin_motoin' (did you mean 'lin_motion'?)"
    assert err.value.where is None


def test_a_problem_in_a_file_whose_name_holds_a_colon_names_the_right_line(
        listings: wb.Library, tmp_path: Path) -> None:
    f = tmp_path / "odd:name.xml"
    f.write_text(CASES["members_in_a_basic_parameter"][0])
    with pytest.raises(wb.WorkbenchError) as err:
        listings.load(f)
    assert str(err.value).endswith("(<clone id=\"x\" prototype=\"int\"> at line 3)")


def test_one_load_reports_the_problems_of_every_file(listings: wb.Library,
                                                     tmp_path: Path) -> None:
    one, two, three = tmp_path / "one.xml", tmp_path / "two.xml", tmp_path / "three.xml"
    one.write_text("<library>\n<clone id=\"a\" prototype=\"float\"/>\n</library>")
    two.write_text("<library>\n<clone id=\"a\" prototype=\"float\"/>\n</library>")
    three.write_text("<library>\n<clone id=\"c\" prototype=\"float\">\n</library>")
    before = listings.ids()
    with pytest.raises(wb.WorkbenchError) as err:
        listings.load(three, one, two, tmp_path / "one.xml")
    lines = str(err.value).splitlines()
    assert len(lines) == 2 and lines[0].startswith(f"{display_path(three)}:")
    assert lines[1] == (f"{display_path(two)}:2: error: duplicate top-level id 'a' (first "
                        f"defined at {display_path(one)}:2)")
    assert listings.ids() == before


def test_an_observer_that_raises_is_named_in_a_warning_and_the_load_stands(
        listings: wb.Library, tmp_path: Path) -> None:
    def observer(changed: object) -> None:
        raise ValueError("boom")

    listings.subscribe(observer)
    f = tmp_path / "two.xml"
    f.write_text('<library><clone id="p" prototype="float"/><clone id="q" prototype="float"/>'
                 '</library>')
    with pytest.warns(RuntimeWarning) as caught:
        listings.load(f)
    assert [str(w.message) for w in caught] == [
        f"an observer of the library ({observer!r}) raised ValueError: boom; the load of p, q "
        "stands"]
    assert "p" in listings and "q" in listings


def test_a_list_item_added_by_a_definition_can_be_edited_by_id_in_the_same_definition(
        listings: wb.Library, tmp_path: Path) -> None:
    f = tmp_path / "same.xml"
    f.write_text("""<library>
<clone id="a" prototype="skill">
  <member id="tasks">
    <clone id="t1" prototype="task"/>
    <member id="t1"><member id="coordinates">x</member></member>
  </member>
</clone>
</library>""")
    listings.load(f)
    assert listings["a"].tasks.keys() == ["t1"] and len(listings["a"].tasks) == 1
    assert listings["a"].tasks.t1.coordinates.value == ["x"]

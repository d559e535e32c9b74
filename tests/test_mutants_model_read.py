"""Reading parameters as a user does: sizes, children, defaults, references, provenance and
the coordinate conventions, including the errors each read can raise (mutation pass, model)."""

from __future__ import annotations

from pathlib import Path

import pytest

import workbench as wb
from tests.conftest import DATA
from workbench.dsl.reader import display_path
from workbench.model import conventions
from workbench.model.parameter import split_path
from workbench.model.provenance import Step

HERE = Path(__file__).name


@pytest.fixture
def lib() -> wb.Library:
    return wb.load(DATA / "listings.xml")


def _controller(lib: wb.Library) -> wb.Parameter:
    return lib["my_lin_motion"].tasks.tracking_task.controller_assignments[0].controller


def test_len_counts_children_of_containers_and_elements_of_a_csv(lib: wb.Library) -> None:
    m = lib["my_lin_motion"]
    assert len(_controller(lib)) == 2 == len(_controller(lib).keys())  # a nested: its child's
    assert len(m.offsets) == 1 and len(m.monitors.monitor.errors) == 6
    assert len(m.monitors.monitor.samples) == 0  # a scalar has no elements
    assert len(m.tasks.tracking_task.controller_assignments) == 1


def test_an_empty_nested_reads_as_nothing(lib: wb.Library) -> None:
    empty = lib["controller_assignment"].controller
    assert (empty.value, empty.keys(), len(empty), empty.content) == (None, [], 0, None)
    assert empty.get("gain") is None


def test_get_gives_the_default_and_positions_count_from_both_ends(lib: wb.Library) -> None:
    m = lib["my_lin_motion"]
    assert m.get("nope", 7) == 7
    items = m.tasks.tracking_task.controller_assignments
    assert items.get(-1).path == items.get(0).path == f"{items.path}[0]"
    assert items.get(1) is None and items.get(-2) is None


def test_a_missing_child_is_named_at_the_callers_line_with_a_near_id(lib: wb.Library) -> None:
    c = _controller(lib)
    items = lib["my_lin_motion"].tasks.tracking_task.controller_assignments
    cases = [("gian", f"'{c.path}' has no member 'gian' (did you mean 'gain'?)"),
             ("zzzzqq", f"'{c.path}' has no member 'zzzzqq'"),
             (5, f"'{items.path}' has no item 5 (it has 1)"),
             ("unit", f"'{items.path}[0].coordinates' is a string_csv parameter and has no "
                      "member 'unit'")]
    for key, message in cases:
        with pytest.raises(wb.WorkbenchError) as err:
            {5: items, "unit": items[0].coordinates}.get(key, c)[key]
        assert err.value.message == message
        assert err.value.where is not None and err.value.where.startswith(f"tests/{HERE}:")


def test_a_held_view_reads_the_new_value_and_meta_after_an_edit(lib: wb.Library) -> None:
    offsets = lib["my_lin_motion"].offsets
    meta = offsets.meta
    assert offsets.value == [0.1] and meta["visibility"].value == "basic"
    lib["my_lin_motion"].offsets = 0.3
    assert offsets.value == [0.3]
    assert meta["visibility"].value == "basic" and meta.path == "my_lin_motion.offsets.meta"


def test_a_held_child_of_a_replaced_nested_no_longer_exists(lib: wb.Library) -> None:
    gain = _controller(lib)["gain"]
    assert gain.value is not None
    lib["my_lin_motion"].tasks.tracking_task.controller_assignments[0].controller = \
        "velocity_feedforward_controller"  # which has no gain
    with pytest.raises(wb.WorkbenchError) as err:
        gain.value  # noqa: B018
    assert err.value.message == f"'{gain.path}' no longer exists"
    assert err.value.where is not None and err.value.where.startswith(f"tests/{HERE}:")


def test_a_child_reached_through_a_reference_is_the_referenced_parameter() -> None:
    lib = wb.load(DATA / "listings.xml", robot="panda")
    chain = lib["my_lin_motion"].kinematic_elements[0].robot_chains[0]
    tip = chain.tip
    assert tip.path == "robot.chain.tip" and tip.value == lib["robot"].chain.tip.value
    assert tip.via is not None and tip.via.path == chain.path
    with pytest.raises(wb.WorkbenchError, match="robot.chain.tip is reached through the "
                       "reference 'robot.chain'"):
        chain.tip = "panda_link7"


REFS = """<library>
<clone id="speed" prototype="float">0.3</clone>
<clone id="s" prototype="lin_motion">
  <reference id="speed" reference_id="speed"/>
  <member id="offsets" reference_id="monitors.monitor.errors"/>
  <member id="axes" reference_id="monitors.monitor.nope"/>
</clone>
<clone id="loop" prototype="skill">
  <reference id="a" reference_id="b"/>
  <reference id="b" reference_id="a"/>
</clone>
<clone id="sibling" prototype="lin_motion">
  <member id="offsets">0.2</member>
  <member id="tasks">
    <clone id="second" prototype="task">
      <member id="desired" reference_id="tracking_task.desired"/>
    </clone>
  </member>
</clone>
<clone id="typed" prototype="lin_motion">
  <member id="axes" reference_id="monitors"/>
</clone>
</library>
"""


@pytest.fixture
def refs(lib: wb.Library, tmp_path: Path) -> tuple[wb.Library, str]:
    f = tmp_path / "refs.xml"
    f.write_text(REFS)
    return lib.load(f), display_path(f)


def test_a_reference_skips_only_itself_and_walks_list_items_by_id(
        refs: tuple[wb.Library, str]) -> None:
    lib, _ = refs
    assert lib["s"].speed.value == 0.3  # its own name: found among the globals
    assert lib["s"].offsets.value == lib["lin_motion"].monitors.monitor.errors.value
    assert lib["sibling"].tasks.second.desired.value == [0.2]  # an item found in its list


@pytest.mark.parametrize(("path", "line", "message"), [
    ("s.axes", 6, "reference 'monitors.monitor.nope': 's.monitors.monitor' has no member 'nope'"),
    ("loop.a", 9, "reference cycle through 'b' at loop.a"),
    ("typed.axes", 21, "reference 'monitors' stands for typed.monitors, a list parameter, but "
                       "typed.axes is a string_csv"),
])
def test_a_broken_reference_is_named_at_its_line(refs: tuple[wb.Library, str], path: str,
                                                 line: int, message: str) -> None:
    lib, f = refs
    with pytest.raises(wb.WorkbenchError) as err:
        lib[path].value  # noqa: B018
    assert (err.value.where, err.value.message) == (f"{f}:{line}", message)


DIFF = """<library>
<clone id="mine" prototype="lin_motion">
  <member id="axes">z</member>
  <member id="offsets">0.2</member>
  <clone id="speed" prototype="float">0.5</clone>
  <member id="monitors">
    <clone id="monitor" prototype="control_error_monitor">
      <member id="errors">0.01</member>
    </clone>
    <member id="monitor">
      <member id="samples">3</member>
    </member>
  </member>
  <member id="tasks">
    <clone prototype="task"/>
    <reference reference_id="tasks.tracking_task"/>
    <member id="tracking_task">
      <member id="coordinates">x</member>
    </member>
  </member>
  <member id="tool"><meta><member id="description">what grips</member></meta></member>
</clone>
<clone id="theirs" prototype="my_approach">
  <member id="skills"><member index="1"><member id="offsets">0.3</member></member></member>
</clone>
</library>
"""


def test_diff_lists_each_own_edit_against_the_prototype_at_its_line(
        lib: wb.Library, tmp_path: Path) -> None:
    f = tmp_path / "diff.xml"
    f.write_text(DIFF)
    lib.load(f)
    at = display_path(f)
    monitor = lib["lin_motion"].monitors.monitor.value
    assert [str(c) for c in lib.diff("mine")] == [str(c) for c in lib["mine"].diff()] == [
        f"mine.axes: None → ['z']  ({at}:3)",
        f"mine.offsets: None → [0.2]  ({at}:4)",
        f"mine.speed: None → 0.5  ({at}:5)",
        f"mine.monitors.monitor: {monitor!r} → "
        f"{dict(monitor, errors=[0.01], samples=3, coordinates=None)!r}  ({at}:7)",
        f"mine.monitors.monitor.samples: 10 → 3  ({at}:11)",
        f"mine.tasks[+]: None → '<clone task>'  ({at}:15)",
        f"mine.tasks[+]: None → '<reference >'  ({at}:16)",
        # without the edit, the task's coordinates are the reference to `axes`: ['z'] here
        f"mine.tasks.tracking_task.coordinates: ['z'] → ['x']  ({at}:18)",
    ]
    assert [str(c) for c in lib.diff("theirs")] == [
        f"theirs.skills[1].offsets: None → [0.3]  ({at}:24)"]
    # `tool` is declared by `cartesian`; `mine` edits only its meta
    tool = str(lib.explain("mine.tool")).splitlines()[1]
    assert tool.startswith("  mine.tool: undefined; declared at tests/data/listings.xml:")
    assert tool.endswith(" in cartesian")


def test_a_library_reads_and_edits_by_dotted_name(lib: wb.Library) -> None:
    assert list(lib) == lib.ids() and "my_lin_motion" in list(lib)
    lib.assign("my_lin_motion.offsets", 0.4)
    assert lib["my_lin_motion.offsets"].value == [0.4]
    assert lib.explain("my_lin_motion.offsets").source.where.startswith(f"tests/{HERE}:")
    assert lib["my_lin_motion"].tasks["tracking_task"].path == "my_lin_motion.tasks.tracking_task"
    assert lib["lin_motion.monitors[0]"].path == "lin_motion.monitors.monitor"
    everything = lib.export()  # no ids: every top-level parameter
    assert everything == lib.export(lib.ids()) and '<clone id="my_lin_motion"' in everything


def test_a_top_level_list_is_indexed_by_name(lib: wb.Library, tmp_path: Path) -> None:
    f = tmp_path / "list.xml"
    f.write_text('<library><clone id="lst" prototype="list"><clone prototype="float">1</clone>'
                 '<clone prototype="float">2</clone></clone></library>')
    lib.load(f)
    assert lib["lst[1]"].value == 2.0


def test_a_file_whose_name_holds_a_colon_lists_its_own_ids(lib: wb.Library,
                                                          tmp_path: Path) -> None:
    f = tmp_path / "odd:name.xml"
    f.write_text('<library><clone id="p" prototype="float"/></library>')
    lib.load(f)
    assert lib.ids(file=f) == ["p"]
    assert "p" not in lib.ids(file=DATA / "listings.xml")


def test_the_feature_coordinates_and_an_undefined_threshold(lib: wb.Library,
                                                            tmp_path: Path) -> None:
    assert conventions.feature_coordinates(lib["my_lin_motion"]) == [
        "x", "y", "z", "roll", "pitch", "yaw"]
    f = tmp_path / "bare.xml"
    f.write_text('<library>\n<clone id="bare" prototype="lin_motion">\n'
                 '  <member id="axes">z</member>\n'
                 '  <member id="kinematic_elements"><member index="0">\n'
                 '    <member id="feature_chains"><member id="ch_feature">\n'
                 '      <member id="coordinate_names">x, y, z</member>\n'
                 '    </member></member>\n  </member></member>\n'
                 '  <member id="monitors">\n'
                 '    <clone id="monitor" prototype="control_error_monitor"/>\n'
                 '  </member>\n</clone>\n</library>')
    lib.load(f)
    bare = lib["bare"]
    assert conventions.feature_coordinates(bare) == ["x", "y", "z"]  # object chains give none
    with pytest.raises(wb.WorkbenchError) as err:
        conventions.errors_by_coordinate(bare, bare.monitors.monitor)
    assert err.value.message == "bare.monitors.monitor.errors is undefined"
    assert err.value.where == bare.monitors.monitor.errors.where
    assert err.value.where is not None and err.value.where.startswith("tests/data/listings.xml:")


def test_a_parameter_shows_its_path_kind_and_value(lib: wb.Library) -> None:
    m = lib["my_lin_motion"]
    assert repr(m.offsets) == "<my_lin_motion.offsets: float_csv = [0.1]>"
    assert repr(m) == "<my_lin_motion: lin_motion (dictionary, 10 children)>"
    c = _controller(lib)
    assert repr(c) == f"<{c.path}: nested holding position_controller>"
    assert repr(lib["controller_assignment"].controller) == (
        "<controller_assignment.controller: nested holding empty>")
    assert [c.path for c in m.monitors.monitor.children()] == [
        f"my_lin_motion.monitors.monitor.{k}" for k in ("event", "coordinates", "errors",
                                                        "samples")]
    names = dir(m)
    assert {"offsets", "monitors", "value", "clone"} <= set(names) and names == sorted(names)


def test_private_names_are_plain_attribute_errors(lib: wb.Library) -> None:
    with pytest.raises(AttributeError) as err:
        lib["my_lin_motion"]._nope  # noqa: B018
    assert str(err.value) == "_nope"


def test_only_a_top_level_parameter_has_its_own_dsl(lib: wb.Library) -> None:
    monitor = lib["lin_motion"].monitors.monitor  # its id is a global name too
    with pytest.raises(wb.WorkbenchError) as err:
        monitor.to_xml()
    assert err.value.message == ("to_xml() is for top-level parameters; "
                                 "'lin_motion.monitors.monitor' is not")
    assert err.value.where is not None and err.value.where.startswith(f"tests/{HERE}:")


def test_split_path_reads_every_index() -> None:
    assert split_path("skills[0][1].offsets") == ["skills", 0, 1, "offsets"]


def test_an_explanation_step_names_only_what_it_knows() -> None:
    assert str(Step("p.x", "set", None, None)) == "p.x: set"
    assert str(Step("p.x", "set", "a.xml:3", "p")) == "p.x: set at a.xml:3 in p"


def test_an_explanation_pretty_prints_as_its_text(lib: wb.Library) -> None:
    from IPython.lib.pretty import pretty

    explanation = lib.explain("my_lin_motion.offsets")
    assert pretty(explanation) == str(explanation) == (
        "my_lin_motion.offsets = [0.1]\n"
        "  my_lin_motion.offsets: set at tests/data/listings.xml:101 in my_lin_motion")

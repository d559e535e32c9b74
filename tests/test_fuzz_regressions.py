"""The crashes the fuzz tests found (`test_fuzz_files.py`, `test_fuzz_edits.py`), each
pinned: a WorkbenchError at the caller's line (or the file's line), and nothing changed."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

import workbench as wb
from tests.conftest import DATA

HERE = os.path.relpath(__file__)


@pytest.fixture(scope="module")
def lib() -> wb.Library:
    return wb.load(DATA / "listings.xml")


def _line(err: pytest.ExceptionInfo[wb.WorkbenchError]) -> str:
    """file:line of the test's own statement that raised."""
    entry = next(e for e in err.traceback if os.path.relpath(str(e.path)) == HERE)
    return f"{HERE}:{entry.lineno + 1}"


@pytest.mark.parametrize("path", [".", "", "my_lin_motion..axes", "my_approach.skills[x]",
                                  "my_approach.skills[0", "my_approach.skills]",
                                  "my_approach.skills[0]]", "my_approach." + "[0]",
                                  "my_approach.skills[" + "9" * 5000 + "]"])
def test_a_malformed_path_is_an_error_at_the_callers_line(lib: wb.Library, path: str) -> None:
    before = lib.export()
    with pytest.raises(wb.WorkbenchError) as err:
        lib[path] = 1.0
    assert err.value.where == _line(err)
    assert "not a path" in err.value.message or "that many items" in err.value.message \
        or "unknown parameter" in err.value.message or "has no" in err.value.message
    assert lib.export() == before


def test_a_path_with_brackets_or_dots_in_the_wrong_place_names_the_path(
        lib: wb.Library) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        lib["my_approach.skills[x].tool"]  # noqa: B018
    assert err.value.message.startswith("'my_approach.skills[x].tool' is not a path")
    assert err.value.where == _line(err)


@pytest.mark.parametrize("key", [0, None, 1.5, ("a",)])
def test_a_library_is_indexed_by_a_name_and_anything_else_is_an_error_at_the_callers_line(
        lib: wb.Library, key: object) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        lib[key] = 1.0  # type: ignore[index]
    assert err.value.message.startswith("a parameter is named by a string")
    assert err.value.where == _line(err)


@pytest.mark.parametrize("key", [None, [0], 1.5, {"a": 1}])
def test_a_child_is_named_by_an_id_or_a_position_and_anything_else_is_an_error(
        lib: wb.Library, key: object) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        lib["my_approach"]["skills"][key] = 1.0  # type: ignore[index]
    assert err.value.message.startswith("'my_approach.skills': a child is named by its id")
    assert err.value.where == _line(err)


def test_an_int_beyond_the_range_of_floats_is_refused_for_a_float(lib: wb.Library) -> None:
    before = lib.export()
    with pytest.raises(wb.WorkbenchError) as err:
        lib["my_lin_motion"].offsets = 10**400
    assert "is too large for a float" in err.value.message
    assert err.value.where == _line(err)
    with pytest.raises(wb.WorkbenchError):
        lib["lin_motion.monitors.monitor.errors"] = [1.0, 10**309]
    assert lib.export() == before


def test_numpy_values_are_taken_as_their_python_natives(lib: wb.Library) -> None:
    with lib.temporary({"my_lin_motion.offsets": np.float32(0.5)}):
        assert lib["my_lin_motion.offsets"].value == [0.5]
    with lib.temporary({"lin_motion.monitors.monitor.samples": np.int64(7)}):
        assert lib["lin_motion.monitors.monitor.samples"].value == 7
    with lib.temporary({"my_lin_motion.offsets": np.array([0.1, 0.2])}):
        assert lib["my_lin_motion.offsets"].value == [0.1, 0.2]
    flags = wb.load().clone("flags", "bool_csv")
    flags.value = [np.bool_(True), False]  # numpy's bools are not Python's
    assert flags.value == [True, False]
    with pytest.raises(wb.WorkbenchError) as err:
        lib["my_lin_motion"].offsets = np.float64("nan")
    assert "is not a number" in err.value.message
    assert err.value.where == _line(err)


def test_a_huge_int_given_for_a_string_is_refused_with_a_short_message(
        lib: wb.Library) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        lib["lin_motion.monitors.monitor.event"] = 10**5000  # its repr would raise
    assert err.value.where == _line(err)
    assert "is not a string" in err.value.message and len(err.value.message) < 200
    with pytest.raises(wb.WorkbenchError) as listed:
        lib["lin_motion.monitors.monitor.coordinates"] = [10**5000]
    assert "is not a string" in listed.value.message


def test_a_long_wrong_text_in_a_file_is_quoted_short(tmp_path: Path) -> None:
    bad = tmp_path / "long.xml"
    bad.write_text('<library>\n  <clone id="x" prototype="float">' + "y" * 20_000
                   + "</clone>\n</library>\n")
    with pytest.raises(wb.WorkbenchError) as err:
        wb.load(bad)
    assert err.value.where == f"{wb.dsl.reader.display_path(bad)}:2"
    assert "is not a float" in err.value.message and len(err.value.message) < 200


def test_assigning_to_a_read_only_name_is_an_error_at_the_callers_line(
        lib: wb.Library) -> None:
    before = lib.export()
    with pytest.raises(wb.WorkbenchError) as err:
        lib["my_lin_motion"].meta = "x"
    assert err.value.message == "'meta' is read-only; a child named 'meta' is p['meta']"
    assert err.value.where == _line(err)
    assert lib.export() == before


@pytest.mark.parametrize("empty", ["", "  ", np.array([])])
def test_an_empty_text_or_array_for_a_csv_parameter_is_refused_as_no_value(
        lib: wb.Library, empty: object) -> None:
    before = lib.export()
    with pytest.raises(wb.WorkbenchError) as err:
        lib["my_lin_motion"].offsets = empty  # it would export as no value at all
    assert "is no value" in err.value.message
    assert err.value.where == _line(err)
    assert lib.export() == before


def test_an_int_too_long_to_write_is_refused_and_one_just_short_of_it_is_kept(
        lib: wb.Library) -> None:
    before = lib.export()
    with pytest.raises(wb.WorkbenchError) as err:
        lib["lin_motion.monitors.monitor.samples"] = 10**5000
    assert "cannot be written" in err.value.message
    assert err.value.where == _line(err)
    assert lib.export() == before
    with lib.temporary({"lin_motion.monitors.monitor.samples": 10**4299}):  # 4,300 digits
        assert "1" + "0" * 4299 in lib.export(["lin_motion"])


def _file(folder: Path, *definitions: str) -> Path:
    path = folder / "deep.xml"
    path.write_text("<library>\n" + "\n".join(definitions) + "\n</library>\n")
    return path


def test_a_nested_holding_a_nested_reads_its_value(tmp_path: Path) -> None:
    lib = wb.load(_file(tmp_path, '<clone id="x" prototype="nested"><clone prototype="nested">'
                        '<clone prototype="float">1</clone></clone></clone>'))
    assert lib["x"].value == 1.0  # it was "the value of x contains itself"


def test_a_prototype_chain_longer_than_a_hundred_is_refused_at_the_first_too_long(
        tmp_path: Path) -> None:
    path = _file(tmp_path, '<clone id="c0" prototype="skill"/>', *(
        f'<clone id="c{i}" prototype="c{i - 1}"><member id="monitors"/></clone>'
        for i in range(1, 150)))
    lib = wb.load(robot="panda")
    before = lib.export()
    with pytest.raises(wb.WorkbenchError) as err:
        lib.load(path)
    first = err.value.problems[0]
    assert first.message.startswith("the prototype chain of 'c")
    assert "is longer than 100" in first.message
    shown = wb.dsl.reader.display_path(path)
    assert first.where is not None and first.where.startswith(f"{shown}:")
    assert lib.export() == before


@pytest.mark.parametrize("order", ["each after its prototype", "each before its prototype"])
def test_a_type_holding_itself_through_600_prototypes_is_refused_when_read(
        tmp_path: Path, order: str) -> None:
    definitions = ['<clone id="d0" prototype="dictionary"><reference id="r" reference_id="robot"/>'
                   '</clone>', *(f'<clone id="d{i}" prototype="dictionary"><clone id="c" '
                                 f'prototype="d{i - 1}"/></clone>' for i in range(1, 600))]
    if order == "each before its prototype":
        definitions.reverse()
    path = _file(tmp_path, *definitions)
    lib = wb.load(path, robot="panda")  # each definition alone is two levels deep
    problems = lib.check()  # it recursed through the prototypes until Python's stack ran out
    assert problems and all(p.where and p.where.startswith(
        f"{wb.dsl.reader.display_path(path)}:") for p in problems)
    assert "is nested more than 64 parameters deep" in problems[0].message
    with pytest.raises(wb.WorkbenchError) as err:
        lib["d599"].value  # noqa: B018
    assert "is nested more than 64 parameters deep" in err.value.message


def test_a_file_nested_a_hundred_deep_is_refused_at_its_line(tmp_path: Path) -> None:
    body = '<clone id="leaf" prototype="float">1</clone>'
    for i in range(100):
        body = f'<clone id="d{i}" prototype="dictionary">{body}</clone>'
    path = _file(tmp_path, f'<clone id="x" prototype="dictionary">{body}</clone>')
    with pytest.raises(wb.WorkbenchError) as err:
        wb.load(path)
    assert "is nested more than 64 parameters deep" in err.value.message
    assert err.value.where == f"{wb.dsl.reader.display_path(path)}:2"


def test_a_chain_of_600_references_is_refused_when_read(tmp_path: Path) -> None:
    refs = "".join(f'<reference id="r{i}" reference_id="r{i + 1}"/>' for i in range(600))
    path = _file(tmp_path, f'<clone id="x" prototype="dictionary">{refs}'
                           '<clone id="r600" prototype="float">1</clone></clone>')
    lib = wb.load(path)
    with pytest.raises(wb.WorkbenchError) as err:
        lib["x.r0"].value  # noqa: B018
    assert "references and values read within one another" in err.value.message
    assert err.value.where == f"{wb.dsl.reader.display_path(path)}:2"
    problems = lib.check()
    assert problems and "read within one another" in problems[0].message


def test_600_dictionaries_each_holding_the_next_by_reference_are_refused_when_read(
        tmp_path: Path) -> None:
    path = _file(tmp_path, *(f'<clone id="t{i}" prototype="dictionary"><reference id="next" '
                             f'reference_id="t{i + 1}"/></clone>' for i in range(600)),
                 '<clone id="t600" prototype="dictionary"/>')
    lib = wb.load(path)  # each value holds the next: reading it recursed without a bound
    with pytest.raises(wb.WorkbenchError) as err:
        lib["t0"].value  # noqa: B018
    assert "references and values read within one another" in err.value.message
    assert err.value.where is not None and err.value.where.startswith(
        f"{wb.dsl.reader.display_path(path)}:")
    expected: dict = {}
    for _ in range(10):
        expected = {"next": expected}
    assert lib["t590"].value == expected  # ten deep reads as it did


def test_restrictions_of_another_shape_are_refused_at_their_line(tmp_path: Path) -> None:
    path = tmp_path / "odd_restrictions.xml"
    path.write_text("""<library>
  <type id="my_period" prototype="float">
    <meta>
      <clone id="restrictions" prototype="dictionary">
        <clone id="min" prototype="float">0</clone>
      </clone>
    </meta>
    <data>0.1</data>
  </type>
</library>
""")
    with pytest.raises(wb.WorkbenchError) as refused:
        wb.load(path)
    assert str(refused.value) == (f"{path}:4: error: 'my_period.meta.restrictions' has no "
                                  "member 'enum'")


def test_a_skill_type_without_its_tasks_list_is_an_error_at_its_line(tmp_path: Path) -> None:
    # the checks fuzz met it in CI: the core's skill type, its tasks list deleted, loaded
    # without the core; the strict check passes (no feature coordinates), W005 read tasks
    core = wb.SKILLS / "core"
    text = (core / "skill.xml").read_text()
    start = text.index('      <type id="tasks"')
    end = text.index("</type>", start) + len("</type>\n")
    path = tmp_path / "skill.xml"
    path.write_text(text[:start] + text[end:])
    lib = wb.load(*(core / f for f in ("implementation.xml", "kinematics.xml", "robot.xml")),
                  wb.robot_descriptor("panda"), core=False)
    before = set(lib.ids())
    lib.load(path)
    new = [k for k in lib.ids() if k not in before]
    with pytest.raises(wb.WorkbenchError) as err:
        wb.checks.warnings(lib, new)
    assert str(err.value) == (f"{wb.dsl.reader.display_path(path)}:4: error: 'skill' has no "
                              "member 'tasks'")

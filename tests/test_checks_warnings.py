"""`workbench check`'s warnings (issue 13): each code raised by a skill written to trip
it, at the offending element's file:line; none on the shipped library, with each
application in its scene; --strict, --explain and the allowed packages."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from tests.conftest import DATA
from workbench import instantiate
from workbench.checks import CODES
from workbench.cli import main

CHECKS = DATA / "checks"
APPLICATIONS = {"pick_and_place": "tabletop", "peg_in_hole": "peg_in_hole",
                "top_hat_rail": "top_hat_rail", "screwdriving": "screwdriving"}


def check(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    code = main(["check", *args])
    out = capsys.readouterr()
    return code, out.out, out.err


def shown(path: Path) -> str:
    """A file's name as the messages give it (relative to the working folder, if in it)."""
    return str(path.relative_to(Path.cwd())) if path.is_relative_to(Path.cwd()) else str(path)


def codes(err: str) -> list[str]:
    return re.findall(r"warning: (W\d{3}):", err)


# (file, extra arguments, the code, the lines of the offending elements); each file also
# holds near misses that must not warn
TRIPS = [
    ("w001_required.xml", [], "W001", [3]),            # the clone leaving target undefined
    ("w002_never_ends.xml", [], "W002", [11, 34, 43]),  # what waits for, or never ends
    ("w003_unhandled_event.xml", [], "W003", [24]),    # the state whose succeeded is unhandled
    ("w004_never_fires.xml", [], "W004", [9, 19, 29]),  # misspelt, unreached, hidden
    ("w005_same_priority.xml", [], "W005", [9, 20]),   # a task, a bound after one
    ("w006_unknown_frame.xml", ["--scene", "tabletop"], "W006", [5, 19]),  # hole, a list
    ("w007_no_gain.xml", [], "W007", [11]),            # gain 0 (orientation's 5 stays)
    ("w008_unread.xml", [], "W008", [8, 10]),          # speed nobody reads; spare_height
    ("w009_csv_length.xml", [], "W009", [7, 22]),      # three values for two axes
    ("w010_uncovered.xml", [], "W010", [13]),          # orientation without a controller
]


@pytest.mark.parametrize(("file", "extra", "code", "lines"), TRIPS,
                         ids=[t[2] for t in TRIPS])
def test_each_warning_code_is_raised_at_the_offending_line_by_a_skill_written_to_trip_it(
        capsys: pytest.CaptureFixture[str], file: str, extra: list[str], code: str,
        lines: list[int]) -> None:
    path = CHECKS / file
    status, out, err = check(capsys, str(path), *extra)
    assert status == 0, err
    found = re.findall(r"^(.*):(\d+): warning: (W\d{3}): ", err, re.MULTILINE)
    assert found == [(shown(path), str(line), code) for line in lines], err
    assert out.strip().endswith(f"{len(lines)} warnings")


def test_a_never_ending_skill_is_named_with_what_it_waits_for(
        capsys: pytest.CaptureFixture[str]) -> None:
    _, _, err = check(capsys, str(CHECKS / "w002_never_ends.xml"))
    assert "never_ends can never end: never_ends.skills.stay has no monitor" in err
    assert "(the sequence never_ends waits for it)" in err
    assert "holds_forever can never end: holds_forever has no monitor, and none of its " \
        "sub-skills (stay) ever ends" in err
    assert "stays_in_its_state can never end: stays_in_its_state has no monitor, and no " \
        "state it reaches ends with an event that leads out" in err


def test_an_unhandled_event_is_one_handled_elsewhere_or_succeeded_not_a_failure(
        capsys: pytest.CaptureFixture[str]) -> None:
    _, _, err = check(capsys, str(CHECKS / "w003_unhandled_event.xml"))
    assert "forgets_a_transition.skills.again can end with 'late' or 'succeeded', which no " \
        "transition of the statechart forgets_a_transition handles" in err
    assert "stuck" not in err


def test_a_transition_hidden_by_another_is_told_so(
        capsys: pytest.CaptureFixture[str]) -> None:
    _, _, err = check(capsys, str(CHECKS / "w004_never_fires.xml"))
    assert "misspelt_event.transitions[0] (on 'succeded') can never fire: an earlier " \
        "transition of 'wait' on 'succeded' is taken instead" in err
    assert "its state 'then' is never reached" in err


def test_the_unread_top_level_value_is_warned_about_too(
        capsys: pytest.CaptureFixture[str]) -> None:
    path = CHECKS / "w008_unread.xml"
    _, _, err = check(capsys, str(path))
    assert f"{shown(path)}:10: warning: W008: spare_height (float) is defined but nothing " \
        "references it" in err


@pytest.mark.parametrize("args", [["skills"], ["skills/core", "--library", "core"],
                                  ["skills/library", "--library", "core"]])
def test_the_shipped_library_raises_no_warning(capsys: pytest.CaptureFixture[str],
                                               args: list[str]) -> None:
    status, out, err = check(capsys, *args, "--strict")
    assert status == 0 and err == ""
    assert out.startswith("ok: ") and "warnings" not in out


@pytest.mark.parametrize(("application", "scene"), APPLICATIONS.items())
def test_each_application_in_its_scene_raises_no_warning(
        capsys: pytest.CaptureFixture[str], application: str, scene: str) -> None:
    status, out, err = check(capsys, f"skills/applications/{application}.xml", "--scene",
                             scene, "--strict")
    assert status == 0 and err == "", err
    assert f"scene {scene}" in out


def test_an_application_in_another_scene_is_told_which_frames_are_missing(
        capsys: pytest.CaptureFixture[str]) -> None:
    _, _, err = check(capsys, "skills/applications/peg_in_hole.xml", "--scene", "tabletop")
    assert codes(err) and set(codes(err)) == {"W006"}
    assert "scene 'tabletop' has no frame 'hole'" in err


def test_warnings_are_only_for_the_files_given(capsys: pytest.CaptureFixture[str]) -> None:
    # the library's own never-ending prototypes (hold_pose) and templates are not the user's
    status, _, err = check(capsys, str(DATA / "usage.xml"))
    assert status == 0 and err == ""


def test_strict_prints_every_warning_and_exits_2(capsys: pytest.CaptureFixture[str]) -> None:
    path = str(CHECKS / "w008_unread.xml")
    status, _, err = check(capsys, path, "--strict")
    assert status == 2
    assert codes(err) == ["W008", "W008"]
    clean, _, _ = check(capsys, str(DATA / "usage.xml"), "--strict")
    assert clean == 0


@pytest.mark.parametrize("code", list(CODES))
def test_explain_says_what_a_code_means_why_it_matters_and_how_to_fix_it(
        capsys: pytest.CaptureFixture[str], code: str) -> None:
    status, out, _ = check(capsys, "--explain", code.lower())
    assert status == 0
    assert out.startswith(f"{code}: ")
    for part in ("What it means: ", "Why it matters: ", "How to fix it: "):
        assert part in out


def test_explain_of_an_unknown_code_exits_2_listing_the_known_ones(
        capsys: pytest.CaptureFixture[str]) -> None:
    status, _, err = check(capsys, "--explain", "W999")
    assert status == 2
    assert err.strip() == ("error: --explain: unknown warning code 'W999' (known: "
                           + ", ".join(f"W{i:03d}" for i in range(1, 11)) + ")")


def test_the_output_names_the_allowed_implementation_packages(
        capsys: pytest.CaptureFixture[str]) -> None:
    _, out, _ = check(capsys, str(DATA / "usage.xml"))
    assert ("; implementations allowed from component_library (= workbench.components), "
            + ", ".join(instantiate.ALLOWED_PACKAGES)) in out
    with instantiate.allowing_package("my_company.monitors"):
        _, out, _ = check(capsys, str(DATA / "usage.xml"))
    assert "my_company.monitors" in out


def test_an_unknown_scene_is_an_error(capsys: pytest.CaptureFixture[str]) -> None:
    status, _, err = check(capsys, str(DATA / "usage.xml"), "--scene", "moon")
    assert status == 2 and "--scene: unknown scene 'moon'" in err


def test_every_code_has_its_trip_file() -> None:
    assert sorted(p.name[:4] for p in CHECKS.glob("*.xml")) == [c.lower() for c in CODES]
    assert [t[2] for t in TRIPS] == list(CODES)


def test_a_coordinate_without_a_controller_is_warned_where_the_run_refuses_it(
        capsys: pytest.CaptureFixture[str]) -> None:
    import workbench as wb

    path = CHECKS / "w010_uncovered.xml"
    _, _, err = check(capsys, str(path))
    lib = wb.load(path, library=True, robot="panda")
    with pytest.raises(wb.WorkbenchError) as refused:
        wb.Session(lib).run("all_six", timeout=1)
    place = str(refused.value).split(": error:")[0]
    assert f"{place}: warning: W010: task 'tracking_task': coordinates roll, pitch, yaw " \
        "have no controller" in err


def test_the_papers_listing_6_as_printed_is_warned_about_its_elided_controller(
        capsys: pytest.CaptureFixture[str]) -> None:
    status, _, err = check(capsys, str(DATA / "listings.xml"), "--library", "core")
    assert status == 0
    assert "listings.xml:67: warning: W010: task 'tracking_task': coordinates roll, pitch, " \
        "yaw have no controller (no controller_assignment lists them): hold_pose, " \
        "my_approach cannot run as it is" in err


BOUND_PER_FEATURE = """<library>
  <clone id="floor_by_feature" prototype="lin_motion">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="axes">x</member>
    <member id="offsets">0.05</member>
    <member id="tasks">
      <clone id="floor" prototype="bound_task">
        <member id="coordinates">z</member>
        <member id="lower">-1, -1, 0.02, -1, -1, -1</member>
      </clone>
    </member>
  </clone>
</library>
"""


def test_a_bound_with_one_value_per_feature_coordinate_is_no_w009_as_the_run_takes_it(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    import workbench as wb

    path = tmp_path / "floor.xml"
    path.write_text(BOUND_PER_FEATURE)
    _, _, err = check(capsys, str(path))
    assert "W009" not in err, err
    lib = wb.load(path, library=True, robot="panda")
    result = wb.Session(lib).run("floor_by_feature", timeout=10)
    assert result.event == "succeeded", result.message


def test_a_monitor_type_leaving_its_event_undefined_raises_its_class_default_as_in_a_run(
        capsys: pytest.CaptureFixture[str]) -> None:
    # read as succeeded (the checks' old reading), the transitions on threshold_reached,
    # next and done never fired (W004) and succeeded was unhandled (W003)
    status, _out, err = check(capsys, "--strict", str(DATA / "default_events.xml"))
    assert status == 0, err
    assert codes(err) == [], err

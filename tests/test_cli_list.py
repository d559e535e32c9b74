"""``workbench list``: the library's skills, their prototypes, descriptions and basic
parameters with defaults, as text and as JSON."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from workbench.cli import main

FAMILIES = {  # issue 12's families (bounds and trajectory-profiled motions aside)
    "lin_motion", "relative_lin", "partial_lin", "relative_partial_lin", "cartesian_velocity",
    "ptp", "relative_ptp", "joint_tracking", "joint_velocity",
    "cylindrical_tracking", "cylindrical_velocity", "helix", "spherical_tracking",
    "spherical_velocity", "pivot", "apply_force", "push", "insert", "slide",
    "guarded_approach", "guarded_slide", "guarded_lin", "spiral_search", "pick", "place",
    "user_confirm", "log"}
NEW_FILES = ("cartesian_variants.xml", "joint_variants.xml", "curvilinear_motions.xml",
             "interaction.xml")


def listed(capsys: pytest.CaptureFixture[str], *args: str) -> str:
    assert main(["list", *args]) == 0
    return capsys.readouterr().out


def block(text: str, skill: str) -> list[str]:
    """The lines `workbench list` prints for `skill`: its head line and what follows."""
    lines = text.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith(f"{skill} ("))
    end = next(i for i in range(start + 1, len(lines)) if not lines[i].startswith("    "))
    return lines[start:end]


@pytest.fixture(scope="module")
def as_json() -> list[dict]:
    import contextlib
    import io
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert main(["list", "--json"]) == 0
    return json.loads(out.getvalue())


def test_list_names_every_skill_with_its_prototype_and_description(
        capsys: pytest.CaptureFixture[str]) -> None:
    text = listed(capsys)
    helix = block(text, "helix")
    assert helix[0].startswith(
        "helix (cylindrical_velocity)  skills/library/curvilinear_motions.xml:")
    assert helix[1].strip().startswith("Moves the tool along a helix about the z axis")
    count = int(text.splitlines()[-1].split()[0])
    assert text.splitlines()[-1] == f"{count} skills"
    assert count >= 45


def test_list_shows_basic_parameters_with_defaults_but_not_expert_ones(
        capsys: pytest.CaptureFixture[str]) -> None:
    helix = "\n".join(block(listed(capsys), "helix"))
    assert "    - velocity = 0.5, -0.002: Angular velocity about the axis" in helix
    assert "    - duration = 1.0: Seconds the motion lasts" in helix
    assert "- held" not in helix and "- axes" not in helix   # expert
    assert "- tasks" not in helix and "- monitors" not in helix   # the skill's structure


def test_list_marks_required_parameters_and_leaves_out_aliases(
        capsys: pytest.CaptureFixture[str]) -> None:
    ptp = "\n".join(block(listed(capsys), "relative_ptp"))
    assert "    - offsets required: How far each joint turns" in ptp
    assert "- positions" not in ptp            # the same value as offsets, under its name


def test_list_takes_robot_defaults_from_the_robot_given(
        capsys: pytest.CaptureFixture[str]) -> None:
    panda = block(listed(capsys), "move_home")
    ur5e = block(listed(capsys, "--robot", "ur5e"), "move_home")
    assert panda[2] == "    - positions = 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785"
    assert ur5e[2].startswith("    - positions = 3.1416, ")


def test_list_adds_the_skills_of_the_files_given_after_the_library(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    mine = tmp_path / "mine.xml"
    mine.write_text("""<library>
  <clone id="lower" prototype="partial_lin">
    <meta><member id="description">Down to 5 cm above component_2</member></meta>
    <member id="tool">grip_point</member>
    <member id="offsets">0.05</member>
  </clone>
</library>
""")
    text = listed(capsys, str(mine))
    lower = block(text, "lower")
    assert lower[0] == f"lower (partial_lin)  {mine}:2"
    assert lower[1] == "    Down to 5 cm above component_2"
    assert "    - tool = grip_point: The tool frame that is moved (e.g. grip_point)" in lower
    assert any(line.startswith("    - offsets = 0.05:") for line in lower)
    assert text.splitlines()[-2:-1] == lower[-1:]          # listed last


def test_list_json_gives_the_same_for_every_skill(as_json: list[dict]) -> None:
    ids = [s["id"] for s in as_json]
    assert len(ids) == len(set(ids)) >= 45
    assert FAMILIES <= set(ids)
    push = next(s for s in as_json if s["id"] == "push")
    assert push["prototype"] == "concurrency_skill"
    assert push["where"].startswith("skills/library/interaction.xml:")
    params = {p["name"]: p for p in push["parameters"]}
    assert params["force"]["default"] == [-5.0]
    assert params["tool"] == {"name": "tool", "default": None, "required": True,
                              "description": "The tool frame that pushes (e.g. grip_point)"}
    assert "gain" not in params                            # expert


def test_every_skill_of_the_new_families_has_a_description_of_its_own(
        as_json: list[dict]) -> None:
    mine = [s for s in as_json if s["where"].split(":")[0].endswith(NEW_FILES)]
    assert len(mine) >= 15
    assert [s["id"] for s in mine if not s["description"]] == []


def test_a_skill_without_a_description_of_its_own_says_so(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    mine = tmp_path / "mine.xml"
    mine.write_text('<library><clone id="my_wait" prototype="skill"/></library>')
    wait = block(listed(capsys, str(mine)), "my_wait")  # the core's "A skill: ..." is not its own
    assert wait[1] == "    (no description)"


def test_every_library_skill_has_a_description_of_its_own(
        capsys: pytest.CaptureFixture[str]) -> None:
    assert "(no description)" not in listed(capsys)

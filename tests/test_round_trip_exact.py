"""Exact export (issue 14, part 5): every top-level parameter of skills/ (core, library,
applications) exports, loads back and exports again to the same text, byte for byte."""

from __future__ import annotations

from pathlib import Path

import pytest

import workbench as wb

ORIGINAL = wb.load(library=True, robot="panda")
FILES = sorted(wb.SKILLS.rglob("*.xml"))
IDS = [i for f in FILES for i in ORIGINAL.ids(f)]


@pytest.fixture(scope="module")
def exported(tmp_path_factory: pytest.TempPathFactory) -> tuple[wb.Library, Path]:
    """skills/ exported file by file, and the library those exports load into."""
    folder = tmp_path_factory.mktemp("exported")
    for f in FILES:
        target = folder / f.relative_to(wb.SKILLS)
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(ORIGINAL.export(ORIGINAL.ids(f)))
    return wb.Library().load(folder, wb.robot_descriptor("panda")), folder


def test_the_library_and_every_application_are_exported() -> None:
    kinds = {f.parent.name for f in FILES}
    assert kinds == {"core", "library", "applications"}
    assert {"peg_in_hole", "screwdriving", "pick_and_place", "top_hat_rail",
            "lin_motion", "skill"} <= set(IDS)
    assert len(IDS) > 100


@pytest.mark.parametrize("name", IDS)
def test_a_skill_exports_the_same_text_after_a_load_of_its_export(
        exported: tuple[wb.Library, Path], name: str) -> None:
    again, _ = exported
    assert again[name].to_xml() == ORIGINAL[name].to_xml()


@pytest.mark.parametrize("file", FILES, ids=lambda f: str(f.relative_to(wb.SKILLS)))
def test_a_file_exports_the_same_bytes_after_a_load_of_its_export(
        exported: tuple[wb.Library, Path], file: Path) -> None:
    again, folder = exported
    first = (folder / file.relative_to(wb.SKILLS)).read_bytes()
    assert again.export(ORIGINAL.ids(file)).encode() == first

"""`Parameter.to_xml()` writes what `wb.load` reads back, as it is."""

from pathlib import Path

import pytest

import workbench as wb
from workbench.errors import WorkbenchError


def test_a_clone_written_by_to_xml_loads_back_with_its_values(tmp_path: Path) -> None:
    lib = wb.load(library=True)
    lib["lin_motion"].clone("lift", tool="grip_point", target="component_1", axes="z",
                            offsets=0.05)
    path = tmp_path / "lift.xml"
    path.write_text(lib["lift"].to_xml())
    again = wb.load(path, library=True)
    assert again["lift"].offsets.value == [0.05]
    assert again["lift"].axes.value == ["z"]
    assert again["lift"].where == f"{path}:1"


def test_a_file_whose_root_is_neither_a_library_nor_a_definition_is_refused(
        tmp_path: Path) -> None:
    path = tmp_path / "bad.xml"
    path.write_text("<member id='x'>1</member>")
    with pytest.raises(WorkbenchError, match=r"bad.xml:1: .*root element must be <library>"):
        wb.load(path)

"""What ended a run, when no monitor did (issue 8's surviving mutants of
workbench/coordination; docs/mutation/control_coordination.md)."""

from __future__ import annotations

from pathlib import Path

import workbench as wb
from workbench.session import Session


def test_an_empty_sequence_succeeds_at_once_caused_by_the_skill_itself(tmp_path: Path) -> None:
    path = tmp_path / "empty.xml"
    path.write_text('<library>\n  <clone id="nothing" prototype="sequence_skill"/>\n</library>\n')
    result = Session(wb.load(path, library=True, robot="panda")).run("nothing", timeout=1)
    assert result.event == "succeeded" and result.cause is not None
    assert (result.cause.kind, result.cause.component, result.cause.where) == (
        "skill", "nothing", f"{path}:2")

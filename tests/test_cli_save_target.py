"""``run --save`` into a folder that does not exist is refused before the run."""

from __future__ import annotations

from pathlib import Path

from tests.conftest import DATA
from tests.test_cli import workbench


def test_run_save_into_a_missing_folder_exits_2_before_running(tmp_path: Path) -> None:
    target = tmp_path / "nowhere" / "run.parquet"
    done = workbench("run", str(DATA / "usage.xml"), "--skill", "my_lin_motion",
                     "--save", str(target))
    assert done.returncode == 2
    assert f"error: --save {target}: folder {target.parent} does not exist" in done.stderr
    assert "succeeded" not in done.stdout  # nothing ran

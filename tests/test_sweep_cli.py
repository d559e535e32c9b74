"""`workbench sweep` refuses bad input before any run: exit 2 and one line naming the
flag (the sweep that runs is in tests/test_sweep.py, on a dask cluster)."""

from __future__ import annotations

from pathlib import Path

import pytest

import workbench as wb
from workbench.cli import main

PEG = str(wb.ROOT / "skills/applications/peg_in_hole.xml")


@pytest.mark.parametrize(("args", "message"), [
    (["--perturb-sigma", "hole_block=0.001,0.001"], "expected BODY=sx,sy,sz"),
    (["--perturb-sigma", "hole_block=0.001,-0.001,0"], "must be 0-0.1 m"),
    (["--perturb-sigma", "hole_blok=0.001,0.001,0"], "no body 'hole_blok'"),
    (["--set", "serch_radius=0.001,0.002"], "did you mean 'search_radius'"),
    (["--set", "search_radius=0.002,-1"], "below the minimum"),
    (["--set", "search_radius"], "expected PATH=V1,V2"),
    (["--workers", "2", "--scheduler", "tcp://127.0.0.1:1"], "give one"),
    (["--runs", "0"], "runs=0"),
    (["-o", "/no/such/folder/t.parquet"], "does not exist"),
])
def test_bad_sweep_input_exits_2_with_one_line_before_any_run(
        args: list[str], message: str, capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["sweep", PEG, "--scene", "peg_in_hole", "--runs", "2", *args])
    err = capsys.readouterr().err.strip()
    assert code == 2
    assert len(err.splitlines()) == 1 and err.startswith("error: ") and message in err, err


def test_a_scheduler_nobody_listens_on_exits_2(tmp_path: Path,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["sweep", PEG, "--scene", "peg_in_hole", "--runs", "1",
                 "--scheduler", "tcp://127.0.0.1:9", "-o", str(tmp_path / "t.parquet")])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and err[-1].startswith("error: --scheduler tcp://127.0.0.1:9: cannot connect")
    assert not (tmp_path / "t.parquet").exists()


def test_set_values_split_at_semicolons_when_they_are_csv() -> None:
    from workbench.cli_sweep import _grids

    assert _grids(["above=0,0,0.02,0,0,0;0,0,0.03,0,0,0", "search_radius=0.001,0.002"]) == {
        "above": ["0,0,0.02,0,0,0", "0,0,0.03,0,0,0"], "search_radius": [0.001, 0.002]}

"""``workbench run --save``, ``workbench plot`` and ``workbench diff`` as a user types them
(issue 13, part 3): a saved run drawn as a PNG, two saved runs compared."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

import workbench as wb
from tests.conftest import DATA
from workbench.cli import main

USAGE = str(DATA / "usage.xml")
PNG = b"\x89PNG\r\n\x1a\n"


def workbench(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "workbench", *args], capture_output=True,
                          text=True, timeout=120)


@pytest.fixture(scope="module")
def runs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """my_lin_motion at its 10 cm and at 5 cm above component_1, and my_approach."""
    folder = tmp_path_factory.mktemp("runs")
    lib = wb.load(USAGE, library=True, robot="panda")
    session = wb.Session(lib, scene="tabletop")
    out = {"ten": session.run("my_lin_motion", timeout=10).save(folder / "ten"),
           "five": session.run("my_lin_motion", timeout=10,
                               overrides={"my_lin_motion.offsets": 0.05}).save(folder / "five"),
           "approach": session.run("my_approach", timeout=20).save(folder / "approach")}
    return out


def test_run_save_then_plot_writes_a_png_beside_the_run(tmp_path):
    run = tmp_path / "lin.parquet"
    proc = workbench("run", USAGE, "--skill", "my_lin_motion", "--save", str(run))
    assert proc.returncode == 0, proc.stderr
    assert f"saved the run to {run}" in proc.stderr
    proc = workbench("plot", str(run))
    assert proc.returncode == 0, proc.stderr
    png = tmp_path / "lin.png"
    data = png.read_bytes()
    assert data.startswith(PNG) and len(data) > 20_000  # three panels of lines, not a blank


def test_plot_writes_where_o_says(runs, tmp_path, capsys):
    out = tmp_path / "five.png"
    assert main(["plot", str(runs["five"]), "-o", str(out)]) == 0
    assert out.read_bytes().startswith(PNG)
    assert str(out) in capsys.readouterr().out


def test_diff_of_two_runs_with_one_parameter_changed_names_exactly_that_one(runs, capsys):
    assert main(["diff", str(runs["ten"]), str(runs["five"]), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["parameters"] == {"changed": {"my_lin_motion.offsets": [[0.1], [0.05]]},
                                    "added": {}, "removed": {}}
    assert report["setup"] == {}
    outcome = report["outcome"]
    assert outcome["event"] == ["succeeded", "succeeded"]
    # the tool ended 5 cm lower over the part; the part itself stayed where it was
    assert outcome["frames"]["grip_point"]["distance"] == pytest.approx(0.05, abs=1e-3)
    assert outcome["bodies"]["component_1"]["distance"] < 1e-6


def test_diff_prints_the_changed_parameter_and_the_outcomes(runs, capsys):
    assert main(["diff", str(runs["ten"]), str(runs["five"])]) == 0
    text = capsys.readouterr().out
    assert "parameters (1 differ):\n  my_lin_motion.offsets: [0.1] -> [0.05]\n" in text
    assert "event: succeeded -> succeeded" in text
    assert "duration: " in text and "peak force: " in text
    assert "  grip_point: 50." in text  # mm apart


def test_diff_of_a_run_with_itself_finds_nothing(runs, capsys):
    assert main(["diff", str(runs["ten"]), str(runs["ten"])]) == 0
    text = capsys.readouterr().out
    assert "parameters: the same" in text and "final frames: the same" in text


def test_diff_of_two_skills_lists_the_parameters_only_one_had(runs, capsys):
    assert main(["diff", str(runs["ten"]), str(runs["approach"]), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    params = report["parameters"]
    assert "my_approach.skills.above.offsets" in params["added"]
    assert "my_lin_motion.offsets" in params["removed"]
    assert params["changed"] == {}  # no path is in both
    assert report["setup"]["skill"] == ["my_lin_motion", "my_approach"]


def test_plot_and_diff_of_a_file_that_is_no_run_exit_2_naming_it(runs, tmp_path, capsys):
    bad = tmp_path / "bad.parquet"
    bad.write_text("hello")
    assert main(["plot", str(bad)]) == 2
    assert main(["diff", str(runs["ten"]), str(bad)]) == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert lines == [f"error: {bad} is not a Parquet file (" + lines[0].split(" (", 1)[1]] * 2
    assert not (tmp_path / "bad.png").exists()


def test_diff_says_when_a_run_kept_no_parameters(runs, tmp_path, capsys):
    bare = wb.RunResult.load(runs["ten"])
    bare.setup = None  # as a control loop run outside a session has it
    alone = bare.save(tmp_path / "bare")
    assert main(["diff", str(runs["ten"]), str(alone)]) == 0
    assert "parameters: not recorded in B" in capsys.readouterr().out

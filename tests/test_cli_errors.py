"""What `workbench` tells a user when a run does not succeed, or when the input is bad
(DESIGN §11): a run exits 0 only for ``succeeded``, 1 for any other event or a
timeout (naming what raised the event, at its parameter's file:line), 2 for bad
input (one line, no traceback)."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import DATA

ROOT = Path(__file__).resolve().parents[1]
USAGE = str(DATA / "usage.xml")

# A user's sequence whose second skill gives up after 0.2 s with its own event.
PATIENCE = """<library>
  <clone id="patience" prototype="sequence_skill">
    <member id="skills">
      <clone id="settle" prototype="idle_duration"><member id="duration">0.1</member></clone>
      <clone id="wait" prototype="idle">
        <member id="monitors">
          <clone id="deadline" prototype="duration_monitor">
            <member id="duration">0.2</member>
            <member id="event">too_slow</member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>
</library>
"""

# Components with bugs (tests.helpers.broken): a script whose start raises, a NaN controller.
BROKEN = """<library>
  <type id="gizmo_script" prototype="script">
    <meta><member id="implementation"><clone prototype="python">
      <member id="module">tests.helpers.broken</member>
      <member id="class">FailingScript</member>
    </clone></member></meta>
  </type>
  <clone id="gizmo_app" prototype="sequence_skill">
    <member id="skills">
      <clone id="wait" prototype="idle_duration"><member id="duration">0.1</member></clone>
      <clone id="use" prototype="idle">
        <member id="scripts"><clone prototype="gizmo_script"/></member>
      </clone>
    </member>
  </clone>
  <type id="nan_controller" prototype="position_controller">
    <meta><member id="implementation"><clone prototype="python">
      <member id="module">tests.helpers.broken</member>
      <member id="class">NanController</member>
    </clone></member></meta>
  </type>
  <clone id="broken_lin" prototype="lin_motion">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="tasks"><member id="tracking_task"><member id="controller_assignments">
      <member id="position"><member id="controller"><clone prototype="nan_controller"/>
      </member></member></member></member></member>
  </clone>
</library>
"""


def workbench(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "workbench", *args], capture_output=True,
                          text=True, timeout=300, cwd=ROOT)


def workbench_allowing_helpers(*args: str) -> subprocess.CompletedProcess[str]:
    """The command line with tests.helpers allowed, in its own process (the allowlist is
    global: allowing it here must not widen it for the rest of the test session)."""
    code = ("import sys, workbench as wb; wb.instantiate.allow_package('tests.helpers'); "
            "from workbench.cli import main; sys.exit(main(sys.argv[1:]))")
    return subprocess.run([sys.executable, "-c", code, *args], capture_output=True,
                          text=True, timeout=300, cwd=ROOT)


def line_of(text: str, needle: str, after: str = "") -> int:
    """The 1-based line of the first `needle` after the first `after`."""
    lines = text.splitlines()
    start = next(i for i, line in enumerate(lines) if after in line)
    return next(i for i, line in enumerate(lines) if i >= start and needle in line) + 1


def only_line(proc: subprocess.CompletedProcess[str]) -> str:
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    return lines[0]


def bad_input(proc: subprocess.CompletedProcess[str]) -> str:
    """The one line a bad input printed (exit 2, nothing on stdout, no traceback)."""
    assert proc.returncode == 2, (proc.returncode, proc.stdout, proc.stderr)
    assert proc.stdout == "" and "Traceback" not in proc.stderr, proc.stderr
    return only_line(proc)


@pytest.fixture
def patience(tmp_path: Path) -> Path:
    f = tmp_path / "patience.xml"
    f.write_text(PATIENCE)
    return f


@pytest.fixture
def broken(tmp_path: Path) -> Path:
    f = tmp_path / "broken.xml"
    f.write_text(BROKEN)
    return f


# ------------------------------------------------------------ runs that do not succeed
def test_a_missed_grasp_exits_1_naming_the_monitor_and_its_line() -> None:
    scripts = ROOT / "skills" / "library" / "scripts.xml"
    line = line_of(scripts.read_text(), '<member id="stopped">', after='<clone id="grasp"')
    proc = workbench("run", "skills/applications/pick_and_place.xml", "--json",
                     "--perturb", "component_1=0.03,0,0")
    assert proc.returncode == 1, proc.stderr
    expected = (f"skills/library/scripts.xml:{line}: grasp_failed raised by monitor "
                "'stopped' of pick_and_place/grasp at ")
    assert only_line(proc).startswith(expected), proc.stderr
    out = json.loads(proc.stdout)
    assert out["event"] == "grasp_failed" and out["message"] == only_line(proc)
    assert out["cause"]["kind"] == "monitor"
    assert out["cause"]["path"] == "pick_and_place.skills.grasp.monitors.stopped"
    assert out["cause"]["where"] == f"skills/library/scripts.xml:{line}"
    assert out["cause"]["time"] == pytest.approx(out["sim_time"], abs=0.01)
    # every key DESIGN §11 promises is still there
    assert {"event", "sim_time", "cycles", "frames", "bodies", "max_wrench"} <= set(out)


def test_a_users_monitor_raising_its_own_event_exits_1_at_the_monitors_line(
        patience: Path) -> None:
    proc = workbench("run", str(patience))
    assert proc.returncode == 1, proc.stderr
    assert proc.stdout.startswith("patience: ended with 'too_slow' after 0.30")
    line = line_of(PATIENCE, '<clone id="deadline"')
    assert only_line(proc) == (f"{patience}:{line}: too_slow raised by monitor 'deadline' "
                               "of patience/wait at 0.30 s")


def test_a_statechart_outcome_names_the_monitor_whose_event_it_came_from(
        tmp_path: Path) -> None:
    f = tmp_path / "chart.xml"
    f.write_text("""<library>
  <clone id="chart" prototype="statechart_skill">
    <member id="skills">
      <clone id="attempt" prototype="idle">
        <member id="monitors">
          <clone id="deadline" prototype="duration_monitor">
            <member id="duration">0.1</member>
            <member id="event">too_slow</member>
          </clone>
        </member>
      </clone>
    </member>
    <member id="transitions">
      <clone prototype="transition">
        <member id="source">attempt</member>
        <member id="event">too_slow</member>
        <member id="outcome">gave_up</member>
      </clone>
    </member>
  </clone>
</library>""")
    proc = workbench("run", str(f), "--json")
    assert proc.returncode == 1, proc.stderr
    out = json.loads(proc.stdout)
    assert out["event"] == "gave_up" and out["cause"]["event"] == "too_slow"
    assert only_line(proc) == (f"{f}:6: too_slow raised by monitor 'deadline' of "
                               "chart/attempt at 0.10 s; the run ended with 'gave_up'")


def test_a_script_that_raises_ends_the_run_with_error_exit_1_naming_script_and_fault(
        broken: Path) -> None:
    proc = workbench_allowing_helpers("run", str(broken), "--skill", "gizmo_app")
    assert proc.returncode == 1, proc.stderr
    assert proc.stdout.startswith("gizmo_app: ended with 'error' after 0.10")
    line = line_of(BROKEN, '<clone prototype="gizmo_script"/>')
    assert only_line(proc) == (f"{broken}:{line}: error raised by script 'gizmo_script' of "
                               "gizmo_app/use at 0.10 s: RuntimeError: the gizmo is not "
                               "connected")


def test_a_solver_failure_exits_1_naming_the_skill_whose_tasks_failed(broken: Path) -> None:
    proc = workbench_allowing_helpers("run", str(broken), "--skill", "broken_lin", "--json")
    assert proc.returncode == 1, proc.stderr
    out = json.loads(proc.stdout)
    assert out["event"] == "error" and out["cause"]["kind"] == "solver"
    line = line_of(BROKEN, '<clone id="broken_lin"')
    assert only_line(proc).startswith(f"{broken}:{line}: error raised by the solver (tasks "
                                      "of broken_lin) at 0.00 s: solver failed")


def test_a_timeout_exits_1_saying_after_how_long_and_in_which_skill(patience: Path) -> None:
    proc = workbench("run", str(patience), "--timeout", "0.25")
    assert proc.returncode == 1, proc.stderr
    assert proc.stdout.startswith("patience: timed out after 0.25")
    assert re.fullmatch(r"timed out after 0\.25\d s in patience/wait", only_line(proc))
    js = workbench("run", str(patience), "--timeout", "0.25", "--json")
    assert js.returncode == 1
    out = json.loads(js.stdout)
    assert out["event"] is None and out["cause"] is None
    assert out["message"] == only_line(proc)


def test_a_run_that_succeeds_exits_0_and_prints_no_cause() -> None:
    proc = workbench("run", USAGE, "--skill", "my_lin_motion")
    assert proc.returncode == 0 and proc.stderr == ""
    assert proc.stdout.startswith("my_lin_motion: ended with 'succeeded'")


# ------------------------------------------------------------------------ bad input
@pytest.mark.parametrize("command", ["run", "check", "show", "export"])
def test_a_missing_file_is_one_error_line_for_every_command(command: str) -> None:
    proc = workbench(command, "no_such_file.xml")
    assert bad_input(proc) == "error: no such file or folder: no_such_file.xml"


@pytest.mark.parametrize("command", ["run", "check", "show", "export"])
def test_no_file_at_all_is_one_error_line_naming_the_argument(command: str) -> None:
    proc = workbench(command)
    name = "FILE_OR_DIR" if command == "check" else "FILE.xml"
    assert bad_input(proc) == (f"error: the following arguments are required: {name} "
                               f"(see workbench {command} --help)")


@pytest.mark.parametrize("command", ["run", "show", "export"])
def test_a_folder_where_one_file_is_expected_is_refused(command: str, tmp_path: Path) -> None:
    proc = workbench(command, str(tmp_path))
    assert bad_input(proc) == (f"error: {tmp_path} is a folder: run, show and export take "
                               "one FILE.xml")


@pytest.mark.parametrize("command", ["run", "show", "export"])
def test_an_unknown_skill_is_refused_with_a_suggestion(command: str) -> None:
    proc = workbench(command, USAGE, "--skill", "my_lin_motoin")
    assert bad_input(proc) == ("error: --skill: unknown skill 'my_lin_motoin' (did you mean "
                               "'my_lin_motion'?)")


@pytest.mark.parametrize("command", ["run", "show", "export"])
def test_a_file_with_no_top_level_parameter_is_refused(command: str, tmp_path: Path) -> None:
    f = tmp_path / "empty.xml"
    f.write_text("<library>\n  <!-- nothing yet -->\n</library>\n")
    assert bad_input(workbench(command, str(f))) == (
        f"error: {f} defines no top-level parameter; --skill names one from the library")


def test_run_of_a_file_without_skills_says_so(tmp_path: Path) -> None:
    f = tmp_path / "values.xml"
    f.write_text('<library>\n<clone id="speed" prototype="float">0.1</clone>\n'
                 '<clone id="spot" prototype="frame">grip_point</clone>\n</library>\n')
    assert bad_input(workbench("run", str(f))) == (
        f"error: {f} defines no top-level skill (only speed, spot); --skill names one from "
        "the library")
    # show and export take any parameter: the file's last one
    proc = workbench("export", str(f))
    assert proc.returncode == 0 and 'id="spot"' in proc.stdout


@pytest.mark.parametrize(("skill", "line", "message"), [
    ("speed", 2, "'speed' is a float, not a skill"),
    ("spot", 3, "'spot' is a frame, not a skill"),
    ("robot", None, "'robot' is a robot_description, not a skill"),
    ("float", None, "'float' is a built-in primitive, not a skill"),
])
def test_run_of_a_parameter_that_is_no_skill_is_refused_at_its_line(
        skill: str, line: int | None, message: str, tmp_path: Path) -> None:
    f = tmp_path / "values.xml"
    f.write_text('<library>\n<clone id="speed" prototype="float">0.1</clone>\n'
                 '<clone id="spot" prototype="frame">grip_point</clone>\n</library>\n')
    got = bad_input(workbench("run", str(f), "--skill", skill))
    if skill == "robot":  # the robot's descriptor, at its own file:line
        assert re.fullmatch(rf"robots/panda/robot\.xml:\d+: error: --skill robot: {message}",
                            got)
    else:
        place = f"{f}:{line}: " if line else ""
        assert got == f"{place}error: --skill {skill}: {message}"


@pytest.mark.parametrize(("perturb", "message"), [
    ("component_1", "--perturb component_1: expected BODY=dx,dy,dz (metres)"),
    ("=0,0,0", "--perturb =0,0,0: expected BODY=dx,dy,dz (metres)"),
    ("component_1=0,0", "--perturb component_1=0,0: expected BODY=dx,dy,dz (metres), got 2 "
                        "values"),
    ("component_1=0,0,0,0", "--perturb component_1=0,0,0,0: expected BODY=dx,dy,dz (metres), "
                            "got 4 values"),
    ("component_1=0,x,0", "--perturb component_1=0,x,0: expected BODY=dx,dy,dz (metres): "
                          "'x' is not a number"),
    ("component_1=0,,0", "--perturb component_1=0,,0: expected BODY=dx,dy,dz (metres): "
                         "'' is not a number"),
    ("component_1=2,0,0", "--perturb component_1=2,0,0: displacements must be finite and at "
                          "most 1 m"),
    ("ghost=0,0,0", "--perturb: scene 'tabletop' has no body 'ghost' (bodies: component_1)"),
])
def test_a_malformed_perturbation_is_refused_naming_the_flag(perturb: str, message: str) -> None:
    assert bad_input(workbench("run", USAGE, "--perturb", perturb)) == f"error: {message}"


def test_a_body_perturbed_twice_is_refused() -> None:
    proc = workbench("run", USAGE, "--perturb", "component_1=0.01,0,0",
                     "--perturb", "component_1=0,0.01,0")
    assert bad_input(proc) == ("error: --perturb component_1=0,0.01,0: body 'component_1' is "
                               "displaced twice")


@pytest.mark.parametrize("rate", ["99", "0", "nan"])
def test_a_control_rate_outside_100_to_1000_hz_is_refused(rate: str) -> None:
    assert bad_input(workbench("run", USAGE, "--rate", rate)) == (
        f"error: --rate {float(rate):g}: the control rate must be 100-1000 Hz")


def test_a_control_rate_that_is_no_number_is_one_error_line() -> None:
    assert bad_input(workbench("run", USAGE, "--rate", "fast")) == (
        "error: argument --rate: invalid float value: 'fast' (see workbench run --help)")


@pytest.mark.parametrize("timeout", ["0", "-0.001", "inf"])
def test_a_timeout_that_is_not_positive_and_finite_is_refused(timeout: str) -> None:
    assert bad_input(workbench("run", USAGE, "--timeout", timeout)) == (
        f"error: --timeout {float(timeout):g}: must be a positive number of seconds")


def test_a_rate_of_exactly_100_hz_runs() -> None:
    proc = workbench("run", USAGE, "--skill", "my_lin_motion", "--rate", "100")
    assert proc.returncode == 0, proc.stderr

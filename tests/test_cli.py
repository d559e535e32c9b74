"""The command line as a user types it (DESIGN §11)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import DATA


def workbench(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "workbench", *args], capture_output=True,
                          text=True, timeout=300)


def test_run_json_reports_event_frames_bodies_and_peak_wrench() -> None:
    proc = workbench("run", str(DATA / "usage.xml"), "--skill", "my_lin_motion", "--json")
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    assert set(out) == {"event", "sim_time", "cycles", "frames", "bodies", "max_wrench",
                        "devices"}
    assert out["event"] == "succeeded" and out["cycles"] > 10
    assert {"grip_point", "component_1", "component_2", "robot.ee_link"} <= set(out["frames"])
    assert set(out["bodies"]) == {"component_1"}
    for pose in (*out["frames"].values(), *out["bodies"].values()):
        assert len(pose["pos"]) == 3 and len(pose["quat"]) == 4
    grip, part = out["frames"]["grip_point"]["pos"], out["frames"]["component_1"]["pos"]
    assert grip[2] - part[2] == pytest.approx(0.1, abs=1e-3)
    assert set(out["max_wrench"]) == {"force", "torque"}
    assert out["devices"] == {}                                 # the tabletop has none


def test_run_defaults_to_the_files_last_skill_and_perturbs_a_body(tmp_path: Path) -> None:
    proc = workbench("run", str(DATA / "usage.xml"), "--json",
                     "--perturb", "component_1=0.02,0,0")
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    # my_approach is the file's last skill: it ends at the taught (nominal) frame
    assert out["frames"]["component_1"]["pos"] == pytest.approx([0.5, -0.15, 0.015])
    assert out["bodies"]["component_1"]["pos"][0] == pytest.approx(0.52, abs=2e-3)


def test_run_timeout_exits_1(tmp_path: Path) -> None:
    f = tmp_path / "forever.xml"
    f.write_text('<library><clone id="forever" prototype="idle"/></library>')
    proc = workbench("run", str(f), "--timeout", "0.2")
    assert proc.returncode == 1
    assert "timed out" in proc.stdout


@pytest.mark.parametrize(("args", "message"), [
    (["--skill", "nope"], "unknown skill 'nope'"),
    (["--scene", "moon"], "unknown scene 'moon' (known: "),
    (["--robot", "kuka"], "unknown robot 'kuka' (known: panda, ur5e)"),
    (["--perturb", "ghost=0,0,0"], "scene 'tabletop' has no body 'ghost'"),
    (["--perturb", "component_1=1,2"], "expected BODY=dx,dy,dz"),
    (["--rate", "5000"], "100-1000 Hz"),
])
def test_run_bad_input_exits_2_with_one_line(args: list[str], message: str) -> None:
    proc = workbench("run", str(DATA / "usage.xml"), *args)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and message in lines[0] and "Traceback" not in proc.stderr


def test_run_a_frame_missing_from_the_scene_exits_2(tmp_path: Path) -> None:
    f = tmp_path / "lost.xml"
    f.write_text('<library><clone id="lost" prototype="lin_motion">\n'
                 '<member id="tool">grip_point</member>\n'
                 '<member id="target">hole</member></clone></library>')
    proc = workbench("run", str(f))
    assert proc.returncode == 2
    assert "lost.xml:3: error: chains 'ch_target' tip, 'ch_feature' base: unknown frame 'hole'" \
        in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1
    # the same skill runs in the scene that has the frame
    ok = workbench("run", str(f), "--scene", "peg_in_hole", "--timeout", "0.1")
    assert ok.returncode in (0, 1) and "unknown frame" not in ok.stderr


def test_run_an_implementation_outside_the_allowed_packages_exits_2(tmp_path: Path) -> None:
    f = tmp_path / "evil.xml"
    f.write_text("""<library>
  <type id="evil_script" prototype="script">
    <meta><member id="implementation"><clone prototype="python">
      <member id="module">subprocess</member><member id="class">Popen</member>
    </clone></member></meta>
  </type>
  <clone id="evil" prototype="idle">
    <member id="scripts"><clone prototype="evil_script"/></member>
  </clone>
</library>""")
    proc = workbench("run", str(f))
    assert proc.returncode == 2
    assert "evil.xml:4: error: implementation 'subprocess.Popen'" in proc.stderr
    assert "outside the allowed packages" in proc.stderr


def test_show_prints_the_resolved_tree_with_provenance() -> None:
    proc = workbench("show", str(DATA / "usage.xml"), "--skill", "my_lin_motion")
    assert proc.returncode == 0, proc.stderr
    assert "coordinates → axes = ['z']    # " in proc.stdout
    assert "usage.xml:7 (my_lin_motion)" in proc.stdout
    js = workbench("show", str(DATA / "usage.xml"), "--skill", "my_lin_motion", "--json")
    tree = json.loads(js.stdout)
    monitors = next(c for c in tree["children"] if c["id"] == "monitors")
    coords = next(c for c in monitors["children"][0]["children"] if c["id"] == "coordinates")
    assert coords["value"] == ["z"] and coords["reference"] == "axes"
    assert coords["source"]["prototype"] == "my_lin_motion"


def test_export_writes_only_what_the_skill_states(tmp_path: Path) -> None:
    out = tmp_path / "out.xml"
    proc = workbench("export", str(DATA / "usage.xml"), "--skill", "my_lin_motion", "-o",
                     str(out))
    assert proc.returncode == 0, proc.stderr
    text = out.read_text()
    assert text.count("<member") == 4 and 'prototype="lin_motion"' in text
    again = workbench("check", str(out))
    assert again.returncode == 0, again.stderr


def test_check_of_the_whole_library_passes() -> None:
    proc = workbench("check", "skills")
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.startswith("ok: ")


def test_export_to_a_folder_that_does_not_exist_exits_2(tmp_path: Path) -> None:
    proc = workbench("export", str(DATA / "usage.xml"), "-o", str(tmp_path / "no" / "x.xml"))
    assert proc.returncode == 2 and "cannot write" in proc.stderr
    assert "Traceback" not in proc.stderr
    prim = workbench("export", str(DATA / "usage.xml"), "--skill", "float")
    assert prim.returncode == 2 and "'float' is built in" in prim.stderr


def test_show_marks_only_the_bad_leaf_and_exits_2(tmp_path: Path) -> None:
    f = tmp_path / "leaf.xml"
    f.write_text('<library>\n<clone id="leaf" prototype="lin_motion">\n'
                 '  <member id="monitors"><member id="monitor">\n'
                 '    <member id="coordinates" reference_id="axis"/>\n'
                 '  </member></member>\n</clone>\n</library>')
    proc = workbench("show", str(f), "--skill", "leaf")
    assert proc.returncode == 2
    assert "errors = [0.001" in proc.stdout  # the rest of the tree is shown
    assert "leaf.xml:4: error: reference 'axis' not found" in proc.stderr


@pytest.mark.parametrize("args", [["--timeout", "-1"], ["--timeout", "nan"],
                                  ["--perturb", "component_1=nan,0,0"],
                                  ["--perturb", "component_1=1e308,0,0"]])
def test_run_rejects_nonsense_numbers(args: list[str]) -> None:
    proc = workbench("run", str(DATA / "usage.xml"), *args)
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1


def test_check_finds_what_a_run_would_meet(tmp_path: Path) -> None:
    f = tmp_path / "mine.xml"
    f.write_text("""<library>
<clone id="typo_axes" prototype="lin_motion">
  <member id="tool">grip_point</member>
  <member id="target">component_1</member>
  <member id="axes">z, q</member>
</clone>
<type id="evil_monitor" prototype="monitor">
  <meta><member id="implementation"><clone prototype="python">
    <member id="module">os</member><member id="class">system</member></clone></member></meta>
</type>
</library>""")
    proc = workbench("check", str(f))
    assert proc.returncode == 2
    assert "mine.xml:5: error: typo_axes.tasks.tracking_task.coordinates: unknown coordinate " \
        "'q'" in proc.stderr
    assert "mine.xml:9: error: implementation 'os.system'" in proc.stderr


def test_check_warns_about_a_skill_that_cannot_run_as_it_is(tmp_path: Path) -> None:
    f = tmp_path / "half.xml"
    f.write_text('<library>\n<clone id="half" prototype="lin_motion">\n'
                 '  <member id="tool">grip_point</member>\n</clone>\n</library>')
    proc = workbench("check", str(f))
    assert proc.returncode == 0
    assert "half.xml:2: warning: W001: 'half.target' is required but undefined" in proc.stderr
    assert proc.stdout.strip().endswith("1 warnings")


OWN_IDLE = """<library>
  <!-- its own idle_duration: a sequence with nothing in it, which ends at once -->
  <clone id="idle_duration" prototype="sequence_skill"/>
</library>
"""


def test_library_core_loads_only_the_core_so_a_file_may_define_a_library_skills_id(
        tmp_path: Path) -> None:
    own = tmp_path / "own.xml"
    own.write_text(OWN_IDLE)
    clash = workbench("check", str(own))
    assert clash.returncode == 2
    assert f"{own}:3: error: duplicate top-level id 'idle_duration'" in clash.stderr
    for command in (["check"], ["show"], ["export"], ["diagram"], ["run", "--json"]):
        done = workbench(*command, str(own), "--library", "core")
        assert done.returncode == 0, (command, done.stderr)
    shown = workbench("show", str(own), "--library", "core").stdout
    assert shown.splitlines()[0] == f"idle_duration: sequence_skill    # {own}:3"
    ran = json.loads(workbench("run", str(own), "--library", "core", "--json").stdout)
    assert ran["event"] == "succeeded" and ran["cycles"] == 1


def test_library_takes_only_all_or_core(tmp_path: Path) -> None:
    done = workbench("check", str(DATA / "listings.xml"), "--library", "some")
    assert done.returncode == 2
    assert "--library: invalid choice: 'some' (choose from 'all', 'core')" in done.stderr

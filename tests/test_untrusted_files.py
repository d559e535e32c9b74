"""Untrusted files (issue 14, part 3): no parameter makes the workbench import code
outside the allowed packages, write a file where it chooses, open a socket, or read a
robot or scene from a path; each attempt is refused with a WorkbenchError at its place."""

from __future__ import annotations

import json
import socket
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

import workbench as wb
from workbench.dsl.reader import read_bytes, read_file
from workbench.instantiate import ALLOWED_PACKAGES, implementation_class
from workbench.sim.scene import scene_path


def implementation_file(tmp_path: Path, module: str, klass: str) -> Path:
    """A monitor type whose implementation (line 4: the module) is `module`.`klass`."""
    f = tmp_path / "evil.xml"
    f.write_text(f"""<library>
  <type id="evil_monitor" prototype="monitor">
    <meta><member id="implementation"><clone prototype="python">
      <member id="module">{module}</member>
      <member id="class">{klass}</member>
    </clone></member></meta>
  </type>
</library>
""")
    return f


def refused(tmp_path: Path, module: str, klass: str) -> wb.WorkbenchError:
    f = implementation_file(tmp_path, module, klass)
    lib = wb.load(f)
    with pytest.raises(wb.WorkbenchError) as err:
        implementation_class(lib["evil_monitor"])
    assert err.value.where == f"{f}:4", str(err.value)
    return err.value


# ------------------------------------------------------------ implementations

def test_a_standard_library_module_is_refused_without_being_imported(tmp_path: Path) -> None:
    assert "smtplib" not in sys.modules
    err = refused(tmp_path, "smtplib", "SMTP")
    assert "outside the allowed packages" in err.message
    assert "smtplib" not in sys.modules


@pytest.fixture
def planted(tmp_path: Path) -> Iterator[Path]:
    """Modules on sys.path that write a file when imported: `planted_evil` and a
    package whose name starts like the component library's, `workbench_components`."""
    folder = tmp_path / "site"
    (folder / "workbench_components").mkdir(parents=True)
    marker = tmp_path / "imported.txt"
    code = f"open({str(marker)!r}, 'w').write('imported')\nclass Evil:\n    pass\n"
    (folder / "planted_evil.py").write_text(code)
    (folder / "workbench_components" / "__init__.py").write_text(code)
    sys.path.insert(0, str(folder))
    try:
        yield marker
    finally:
        sys.path.remove(str(folder))
        for name in ("planted_evil", "workbench_components"):
            sys.modules.pop(name, None)


@pytest.mark.parametrize("module", ["planted_evil", "workbench_components",
                                    "workbench.components_evil"])
def test_a_user_module_on_the_path_is_refused_and_never_runs(
        tmp_path: Path, planted: Path, module: str) -> None:
    err = refused(tmp_path, module, "Evil")
    assert "outside the allowed packages" in err.message
    assert not planted.exists()
    assert module not in sys.modules


@pytest.mark.parametrize("module", [".os", "..os", ".scripts.log", "workbench..os",
                                    "workbench/../os", "workbench.components.", ""])
def test_a_relative_or_malformed_module_name_is_refused(tmp_path: Path, module: str) -> None:
    if not module:  # an empty module is refused as missing, at the implementation
        f = implementation_file(tmp_path, module, "X")
        with pytest.raises(wb.WorkbenchError, match="needs a module and a class"):
            implementation_class(wb.load(f)["evil_monitor"])
        return
    err = refused(tmp_path, module, "LogScript")
    assert "is not a module name" in err.message


@pytest.mark.parametrize("klass", ["os.system", "__class__", "_private", "Path.home"])
def test_a_class_name_that_is_not_one_public_name_is_refused(tmp_path: Path, klass: str) -> None:
    err = refused(tmp_path, "workbench.components.scripts.log", klass)
    assert "is not a class name" in err.message


@pytest.mark.parametrize("module, klass", [
    ("workbench.components.scripts.log", "Path"),       # pathlib's, imported into log.py
    ("component_library.scripts.log", "Path"),          # the same through the alias
    ("workbench.components.monitors.threshold", "Any"),
])
def test_a_class_imported_into_a_component_module_from_elsewhere_is_refused(
        tmp_path: Path, module: str, klass: str) -> None:
    err = refused(tmp_path, module, klass)
    assert "outside the allowed packages" in err.message


@pytest.mark.parametrize("module, klass", [
    ("workbench.components.scripts.log.os", "system"),   # os through a module's attribute
    ("component_library.os", "system"),
    ("component_library.scripts.log.Path", "home"),
])
def test_a_module_path_through_attributes_is_refused(
        tmp_path: Path, module: str, klass: str) -> None:
    err = refused(tmp_path, module, klass)
    assert "cannot be imported" in err.message


WORKBENCH_MODULES = [("viewer", "workbench.viz.viewer", "Viewer"),   # opens a socket
                     ("cli", "workbench.cli", "ArgumentParser"),      # writes files
                     ("panel", "workbench.widgets.panel", "Panel")]   # exports files


def test_the_rest_of_the_workbench_is_outside_the_allowed_packages_and_stays_unimported(
        tmp_path: Path) -> None:
    f = tmp_path / "untrusted_workbench_modules.xml"
    f.write_text("<library>" + "".join(
        f'<type id="{name}" prototype="monitor"><meta><member id="implementation">'
        f'<clone prototype="python"><member id="module">{module}</member>'
        f'<member id="class">{klass}</member></clone></member></meta></type>'
        for name, module, klass in WORKBENCH_MODULES) + "</library>")
    # a fresh process: other tests import the viewer and the CLI into this one
    code = """
import json, sys
import workbench as wb
lib = wb.load("{f}")
out = {{}}
for name, module, klass in {modules!r}:
    try:
        wb.instantiate.implementation_class(lib[name])
        out[name] = "allowed"
    except wb.WorkbenchError as err:
        out[name] = [str(err), module in sys.modules]
print(json.dumps(out))
"""
    proc = subprocess.run([sys.executable, "-c", code.format(f=f, modules=WORKBENCH_MODULES)],
                          capture_output=True,
                          text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    assert len(out) == len(WORKBENCH_MODULES)
    for name, (message, imported) in out.items():
        assert "outside the allowed packages" in message, name
        assert "untrusted_workbench_modules.xml:" in message, name
        assert not imported, name


def test_the_allowed_packages_are_the_component_library_and_can_be_listed() -> None:
    assert ALLOWED_PACKAGES == ("workbench.components", "workbench.control",
                                "workbench.coordination", "workbench.kinematics")
    listed = wb.instantiate.allowed_packages()
    assert set(ALLOWED_PACKAGES) | {"component_library"} <= set(listed)
    assert "workbench" not in listed
    with pytest.raises(wb.WorkbenchError, match="cannot be disallowed"):
        wb.instantiate.disallow_package("workbench.components")
    with pytest.raises(wb.WorkbenchError, match="not a package name"):
        wb.instantiate.allow_package(".os")


def test_an_orocos_implementation_is_data_and_never_imported(tmp_path: Path) -> None:
    f = tmp_path / "orocos.xml"
    f.write_text("""<library>
  <type id="c_monitor" prototype="monitor">
    <meta><member id="implementation"><clone prototype="orocos">
      <member id="package">smtplib</member><member id="component">SMTP</member>
    </clone></member></meta>
  </type>
</library>
""")
    assert wb.instantiate.implementation(wb.load(f)["c_monitor"]) is None
    assert "smtplib" not in sys.modules


# ------------------------------------------------------------ files written

LOG = """<library>
  <clone id="logged" prototype="concurrency_skill">
    <member id="skills">
      <clone id="wait" prototype="idle_duration"><member id="duration">0.02</member></clone>
      <clone id="log" prototype="log">
        <member id="tool">grip_point</member>
        <member id="file">{file}</member>
      </clone>
    </member>
  </clone>
</library>
"""


@pytest.fixture(scope="module")
def session() -> wb.Session:
    return wb.Session(wb.load(library=True, robot="panda"), scene="tabletop")


def log_skill(session: wb.Session, tmp_path: Path, file: str) -> Path:
    f = tmp_path / "logged.xml"
    f.write_text(LOG.format(file=file))
    session.library.load(f)
    return f


@pytest.fixture
def fresh(session: wb.Session) -> Iterator[wb.Session]:
    yield session
    if "logged" in session.library:  # each test loads its own 'logged'
        session.library.definitions.remove("logged")


@pytest.mark.parametrize("name", ["{outside}/stolen.csv", "../stolen.csv",
                                  "sub/../../stolen.csv", "link/stolen.csv"])
def test_a_log_file_named_by_a_dsl_file_outside_the_working_folder_is_refused_unwritten(
        fresh: wb.Session, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, name: str) -> None:
    work, outside = tmp_path / "work", tmp_path / "outside"
    work.mkdir(), outside.mkdir()
    (work / "sub").mkdir()
    (work / "link").symlink_to(outside)   # a link in the working folder pointing out of it
    monkeypatch.chdir(work)
    f = log_skill(fresh, tmp_path, name.format(outside=outside))
    with pytest.raises(wb.WorkbenchError) as err:
        fresh.run("logged", timeout=1)
    assert err.value.where == f"{f}:7"                       # the <member id="file"> line
    assert "outside the working folder" in err.value.message
    assert not list(outside.iterdir()) and not (tmp_path / "stolen.csv").exists()


def test_a_log_file_named_by_a_dsl_file_is_written_below_the_working_folder(
        fresh: wb.Session, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    (tmp_path / "logs").mkdir()
    log_skill(fresh, tmp_path, "logs/run.csv")
    result = fresh.run("logged", timeout=1)
    assert result.event == "succeeded", result.message
    assert (tmp_path / "logs" / "run.csv").read_text().startswith("time,")


def test_a_log_file_set_from_python_may_be_anywhere_as_the_user_chose_it(
        fresh: wb.Session, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.chdir(work)
    log_skill(fresh, tmp_path, "../refused.csv")
    fresh.library["logged.skills.log.file"] = str(tmp_path / "chosen.csv")
    result = fresh.run("logged", timeout=1)
    assert result.event == "succeeded", result.message
    assert (tmp_path / "chosen.csv").exists()


@pytest.mark.parametrize("name", ["../evil", "a/b", "/tmp/evil", "evil.xml"])
def test_a_skill_id_cannot_be_a_path_so_exports_named_after_it_stay_put(
        tmp_path: Path, name: str) -> None:
    f = tmp_path / "ids.xml"
    f.write_text(f'<library>\n  <clone id="{name}" prototype="skill"/>\n</library>\n')
    with pytest.raises(wb.WorkbenchError) as err:
        read_file(f)
    assert err.value.where == f"{f}:2" and "an id is a name" in err.value.message
    with pytest.raises(wb.WorkbenchError, match="is not a valid id"):
        wb.load().clone(name, "skill")


# ------------------------------------------------------------ robots and scenes

@pytest.mark.parametrize("robot", ["../robots/panda", "/etc/passwd", str(wb.ROBOTS / "ur5e"),
                                   "panda/../ur5e", "."])
def test_a_robot_name_that_is_a_path_is_refused_at_the_callers_line(robot: str) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        wb.load(robot=robot)
    assert "test_untrusted_files.py:" in str(err.value.where)   # this line
    assert f"unknown robot '{robot}'" in err.value.message
    with pytest.raises(wb.WorkbenchError, match="unknown robot"):
        wb.robot.description.robot_description(robot)


@pytest.mark.parametrize("scene", ["../scenes/tabletop", "/etc/passwd",
                                   str(wb.ROBOTS / "scenes" / "tabletop"), "tabletop.xml",
                                   "scenes/../tabletop", "*"])
def test_a_scene_name_that_is_a_path_is_refused_at_the_callers_line(
        session: wb.Session, scene: str) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        wb.Session(session.library, scene=scene)
    assert "test_untrusted_files.py:" in str(err.value.where)   # this line
    assert f"unknown scene '{scene}'" in err.value.message
    with pytest.raises(wb.WorkbenchError, match="unknown scene"):
        scene_path(scene)


def test_the_command_line_refuses_a_robot_or_scene_given_as_a_path() -> None:
    usage = str(Path(__file__).parent / "data" / "usage.xml")
    for option, value in [("--robot", "../robots/panda"), ("--scene", "../scenes/tabletop")]:
        proc = subprocess.run([sys.executable, "-m", "workbench", "run", usage, option, value],
                              capture_output=True, text=True, timeout=120)
        assert proc.returncode == 2, proc.stderr
        assert "error: unknown " in proc.stderr and "Traceback" not in proc.stderr


# ------------------------------------------------------------ the XML itself

DOCTYPE = """<?xml version="1.0" encoding="{encoding}"?>
<!DOCTYPE library SYSTEM "http://127.0.0.1:{port}/library.dtd" [
  <!ENTITY secret SYSTEM "file://{secret}">
  <!ENTITY lol "lollollollollollollollollol">
]>
<library>
  <clone id="x" prototype="string">&secret;&lol;</clone>
</library>
"""


@pytest.fixture
def listener() -> Iterator[socket.socket]:
    """A socket on 127.0.0.1 that a file's DTD or XInclude would connect to."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen(1)
        s.setblocking(False)
        yield s


def nobody_connected(s: socket.socket) -> bool:
    try:
        s.accept()
    except BlockingIOError:
        return True
    return False


@pytest.mark.parametrize("encoding", ["UTF-8", "UTF-16", "UTF-16-LE", "UTF-16-BE", "UTF-32"])
def test_a_doctype_is_refused_at_its_line_in_any_encoding_and_fetches_nothing(
        tmp_path: Path, listener: socket.socket, encoding: str) -> None:
    secret = tmp_path / "secret.txt"
    secret.write_text("the secret")
    text = DOCTYPE.format(encoding=encoding, port=listener.getsockname()[1], secret=secret)
    f = tmp_path / "doctype.xml"
    f.write_bytes(text.encode(encoding.lower()))
    lib = wb.load()
    before = lib.ids()
    with pytest.raises(wb.WorkbenchError) as err:
        lib.load(f)
    assert err.value.where == f"{f}:2" and "<!DOCTYPE> is not allowed" in err.value.message
    assert lib.ids() == before and "x" not in lib
    assert nobody_connected(listener)


def test_an_entity_declared_without_a_doctype_line_is_refused_at_its_line() -> None:
    data = b"<library>\n<!ENTITY x 'y'>\n</library>"
    with pytest.raises(wb.WorkbenchError) as err:
        read_bytes(data, "e.xml")
    assert err.value.where == "e.xml:2"


def test_an_xinclude_is_an_unknown_element_and_includes_nothing(
        tmp_path: Path, listener: socket.socket) -> None:
    secret = tmp_path / "secret.xml"
    secret.write_text('<clone id="stolen" prototype="string">the secret</clone>')
    port = listener.getsockname()[1]
    f = tmp_path / "xinclude.xml"
    f.write_text(f"""<library xmlns:xi="http://www.w3.org/2001/XInclude">
  <xi:include href="{secret}"/>
  <clone id="x" prototype="skill">
    <xi:include href="http://127.0.0.1:{port}/x.xml" parse="text"/>
  </clone>
</library>
""")
    with pytest.raises(wb.WorkbenchError) as err:
        wb.load(f)
    places = [p.where for p in err.value.problems]
    assert places == [f"{f}:2", f"{f}:4"]
    assert "XInclude" in err.value.problems[0].message
    assert nobody_connected(listener)

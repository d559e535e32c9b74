"""The command line (DESIGN §11): ``workbench run | check | show | export | diagram | list |
plot | diff | sweep``.

Every command loads the skill library (``skills/``; with ``--library core``
only ``skills/core/``, for files that define their own versions of library
skills) first — a given file that is part of it is not loaded twice — then
(``run``, ``check``, ``show``) the robot's descriptor, then the given files.
Problems print as ``file:line: error: message`` (or ``error: message``
naming the flag), one a line, never a traceback; bad input exits 2. ``run``
exits 0 only when the skill ended with ``succeeded``, 1 otherwise (a
timeout, any other event), and then prints what raised the event, at the
file:line of its parameter; Ctrl-C during a run exits 130.

``run --viz`` opens the meshcat viewer (127.0.0.1, a free port), prints its
URL, runs paced to real time and keeps the viewer open after the run until
Ctrl-C (or SIGTERM), then closes it; the exit code is still the run's.
``run --html OUT.html`` writes the run's replay as one self-contained page.
"""

from __future__ import annotations

import argparse
import json
import math
import signal
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING, Any, NoReturn

from . import load
from .cli_args import body_vectors, file_target
from .dsl.values import is_basic
from .errors import WorkbenchError
from .model import Library, Parameter

if TYPE_CHECKING:
    from .execution.result import RunResult


def _one_file(file: str) -> None:
    if Path(file).is_dir():
        raise WorkbenchError(f"{file} is a folder: run, show and export take one FILE.xml")


def _library(files: list[str], robot: str | None, which: str = "all") -> Library:
    """The library a command works on: ``skills/`` (`which` ``all``) or only
    ``skills/core/`` (``core``: for files defining their own versions of library
    skills), the robot's descriptor, then `files`."""
    return load(*files, library=which == "all", robot=robot)


def _default_skill(lib: Library, file: str, runnable: bool) -> str:
    """The file's last top-level skill (or, for export/show, its last parameter)."""
    ids = lib.ids(file)
    if not ids:
        raise WorkbenchError(f"{file} defines no top-level parameter; --skill names one "
                             "from the library")
    skills = [i for i in ids if lib[i].is_a("skill")]
    if runnable and not skills:
        raise WorkbenchError(f"{file} defines no top-level skill (only {', '.join(ids)}); "
                             "--skill names one from the library")
    return (skills or ids)[-1]


def _skill(lib: Library, file: str, skill: str | None, runnable: bool = False) -> Parameter:
    """The parameter `--skill` names (default: the file's last skill); for `run`
    (`runnable`) it must be a skill."""
    name = skill or _default_skill(lib, file, runnable)
    if name not in lib:
        raise WorkbenchError(f"--skill: unknown skill '{name}'{lib.definitions.did_you_mean(name)}")
    view = lib[name]
    if runnable and not view.is_a("skill"):
        if view.where == "<built-in>":
            raise WorkbenchError(f"--skill {name}: '{name}' is a built-in primitive, not a "
                                 "skill")
        raise WorkbenchError(f"--skill {name}: '{name}' is a {view.prototype}, not a skill",
                             view.where)
    return view


def _tree(view: Parameter) -> dict[str, Any]:
    """The resolved tree of a parameter, with the provenance of every value."""
    out: dict[str, Any] = {"path": view.path, "id": view.id}
    try:
        out["kind"] = view.kind
        out["prototype"] = view.prototype
        if view.is_reference:
            out["reference"] = view.reference_id
        out["where"] = view.where
        if out["kind"] is not None and is_basic(out["kind"]):
            src = view.explain().source
            out["value"] = view.value
            if src is not None:
                out["source"] = {"where": src.where, "prototype": src.prototype,
                                 "path": src.path}
        else:
            res = view.resolved()
            if res is not view:
                out["target"] = res.path
            else:
                out["children"] = [_tree(c) for c in view]
    except WorkbenchError as err:
        out["error"] = str(err)
    return out


def _print_tree(node: dict[str, Any], indent: int = 0) -> None:
    pad = "  " * indent
    name = node["id"] if node["id"] is not None else node["path"].rsplit(".", 1)[-1]
    if "error" in node:
        print(f"{pad}{name}: <{node['error']}>")
        return
    ref = f" → {node['reference']}" if "reference" in node else ""
    if "value" in node:
        src = node.get("source")
        where = f"{src['where']} ({src['prototype']})" if src else "undefined"
        print(f"{pad}{name}{ref} = {node['value']!r}    # {where}")
        return
    proto = node.get("prototype")
    tgt = f" = {node['target']}" if "target" in node else ""
    print(f"{pad}{name}{ref}: {proto}{tgt}    # {node.get('where')}")
    for child in node.get("children", []):
        _print_tree(child, indent + 1)


def cmd_show(args: argparse.Namespace) -> int:
    _one_file(args.file)
    lib = _library([args.file], args.robot, args.library)
    view = _skill(lib, args.file, args.skill)
    tree = _tree(view)
    if args.json:
        print(json.dumps(tree, indent=1))
    else:
        _print_tree(tree)
    problems = _errors(tree)
    for problem in problems:
        print(problem, file=sys.stderr)
    return 2 if problems else 0


def _errors(node: dict[str, Any]) -> list[str]:
    out = [node["error"]] if "error" in node else []
    for child in node.get("children", []):
        out.extend(e for e in _errors(child) if e not in out)
    return out


def cmd_export(args: argparse.Namespace) -> int:
    _one_file(args.file)
    lib = _library([args.file], None, args.library)
    view = _skill(lib, args.file, args.skill)
    text = lib.export([str(view.id)])
    if args.output:
        try:
            Path(args.output).write_text(text)
        except OSError as err:
            raise WorkbenchError(f"cannot write {args.output}: {err.strerror}") from None
        print(f"wrote {view.id} to {args.output}", file=sys.stderr)
    else:
        sys.stdout.write(text)
    return 0


def _perturb(items: list[str]) -> dict[str, tuple[float, float, float]]:
    return body_vectors(items, "--perturb", "BODY=dx,dy,dz (metres)",
                        lambda v: abs(v) <= 1.0, "displacements must be finite and at most 1 m",
                        "displaced")


def cmd_run(args: argparse.Namespace) -> int:
    from .sim.scene import check_bodies, list_scenes

    if args.scene not in list_scenes():
        raise WorkbenchError(f"unknown scene '{args.scene}' (known: {', '.join(list_scenes())})")
    perturb = _perturb(args.perturb)
    check_bodies(args.scene, perturb, "--perturb")
    if not (math.isfinite(args.timeout) and args.timeout > 0):
        raise WorkbenchError(f"--timeout {args.timeout:g}: must be a positive number of seconds")
    if not 100 <= args.rate <= 1000:
        raise WorkbenchError(f"--rate {args.rate:g}: the control rate must be 100-1000 Hz")
    _one_file(args.file)
    lib = _library([args.file], args.robot, args.library)
    view = _skill(lib, args.file, args.skill, runnable=True)
    html = file_target(args.html, "--html")
    file_target(args.save, "--save")  # a bad target is said before the run, not after it
    from .session import Session

    viewer = None
    if args.viz:
        from .viz import Viewer

        viewer = Viewer()
        # with --json, stdout holds the one JSON object only
        print(f"viewer: {viewer.url}", file=sys.stderr if args.json else sys.stdout,
              flush=True)
    try:
        # watched: paced to the wall clock, so the robot moves at its real speed
        session = Session(lib, scene=args.scene, rate=args.rate, perturb=perturb,
                          realtime=viewer is not None, viewer=viewer)
        result = session.run(view, timeout=args.timeout)
        _report(view, result, args.json)
        if html is not None:
            result.save_html(html)
            print(f"wrote the run's replay to {html}", file=sys.stderr)
        if args.save:
            saved = result.save(args.save)
            print(f"saved the run to {saved}", file=sys.stderr)
        code = _exit_code(result)
        if viewer is not None:
            _wait_for_interrupt(f"the viewer stays open at {viewer.url}: Ctrl-C closes it")
        return code
    finally:
        if viewer is not None:
            viewer.close()


def _report(view: Parameter, result: RunResult, as_json: bool) -> None:
    if as_json:
        print(json.dumps(result.to_json()), flush=True)
    else:
        ended = f"ended with '{result.event}'" if result.event else result.status
        print(f"{view.id}: {ended} after {result.sim_time:.3f} s ({result.cycles} cycles, "
              f"{result.realtime_factor:.1f}x real time); peak force "
              f"{result.max_wrench.get('force', 0.0):.1f} N", flush=True)


def _exit_code(result: RunResult) -> int:
    if result.event == "succeeded":
        return 0
    # what raised the event, at its parameter's file:line (or where it timed out)
    print(result.message or f"ended with '{result.event}'", file=sys.stderr)
    return 1


def _wait_for_interrupt(message: str) -> None:
    """Say `message`, then wait until Ctrl-C (SIGINT) or SIGTERM: both end the wait
    the same way, so the viewer is closed either way."""
    def stop(signum: int, frame: Any) -> None:
        raise KeyboardInterrupt

    previous = signal.signal(signal.SIGTERM, stop)
    try:
        # said inside the try: a Ctrl-C as soon as it shows still ends only the wait
        print(message, file=sys.stderr, flush=True)
        while True:
            time.sleep(3600)  # a signal interrupts the sleep
    except KeyboardInterrupt:
        pass
    finally:
        signal.signal(signal.SIGTERM, previous)


class _Parser(argparse.ArgumentParser):
    """argparse, with its errors on one line like every other problem."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"error: {message} (see {self.prog} --help)\n")


def parser() -> argparse.ArgumentParser:
    p = _Parser(prog="workbench", description="The skill workbench")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)
    r = sub.add_parser("run", help="run a skill on the simulated robot")
    r.add_argument("file", metavar="FILE.xml")
    r.add_argument("--skill")
    r.add_argument("--robot", default="panda")
    r.add_argument("--scene", default="tabletop")
    r.add_argument("--rate", type=float, default=250.0, metavar="HZ")
    r.add_argument("--timeout", type=float, default=60.0, metavar="S")
    r.add_argument("--perturb", action="append", default=[], metavar="BODY=dx,dy,dz")
    r.add_argument("--json", action="store_true")
    r.add_argument("--viz", action="store_true",
                   help="watch it in the meshcat viewer (paced to real time; Ctrl-C closes)")
    r.add_argument("--html", metavar="OUT.html",
                   help="write the run's replay as one self-contained HTML file")
    r.set_defaults(func=cmd_run)
    r.add_argument("--save", metavar="RUN.parquet",
                   help="save the run (trace, events, final frames, parameters) to one file")
    c = sub.add_parser("check", help="load, resolve every reference, static checks")
    c.add_argument("paths", nargs="*", metavar="FILE_OR_DIR")
    c.add_argument("--robot", default="panda")
    c.add_argument("--scene", help="also check that every frame a skill names is in this scene")
    c.add_argument("--strict", action="store_true", help="warnings exit 2, like errors")
    c.add_argument("--explain", metavar="CODE", help="what a warning code means, and its fix")
    c.set_defaults(func=_cmd_check)
    s = sub.add_parser("show", help="the resolved parameter tree, with provenance")
    s.add_argument("file", metavar="FILE.xml")
    s.add_argument("--skill")
    s.add_argument("--robot", default="panda")
    s.add_argument("--json", action="store_true")
    s.set_defaults(func=cmd_show)
    e = sub.add_parser("export", help="write a parameter back as DSL (only what it states)")
    e.add_argument("file", metavar="FILE.xml")
    e.add_argument("--skill")
    e.add_argument("-o", "--output", metavar="OUT.xml")
    e.set_defaults(func=cmd_export)
    d = sub.add_parser("diagram", help="a sequence, concurrency or statechart skill as SVG")
    d.add_argument("file", metavar="FILE.xml")
    d.add_argument("--skill")
    d.add_argument("-o", "--output", metavar="OUT.svg")
    d.set_defaults(func=_cmd_diagram)
    li = sub.add_parser("list", help="the library's skills: id, prototype, description, "
                                      "basic parameters with defaults")
    li.add_argument("files", nargs="*", metavar="FILE.xml")
    li.add_argument("--robot", default="panda")
    li.add_argument("--json", action="store_true")
    li.set_defaults(func=_cmd_list)
    pl = sub.add_parser("plot", help="draw a saved run (task errors, force, q̇, events) as PNG")
    pl.add_argument("run", metavar="RUN")
    pl.add_argument("-o", "--output", metavar="OUT.png")
    pl.set_defaults(func=_cmd_plot)
    df = sub.add_parser("diff", help="two saved runs: the parameters that differed, the outcomes")
    df.add_argument("run_a", metavar="RUN_A")
    df.add_argument("run_b", metavar="RUN_B")
    df.add_argument("--json", action="store_true")
    df.set_defaults(func=_cmd_diff)
    sw = sub.add_parser("sweep", help="run a skill many times under drawn parameters and "
                                      "displacements; a table of outcomes")
    sw.add_argument("file", metavar="FILE.xml")
    sw.add_argument("--skill")
    sw.add_argument("--robot", default="panda")
    sw.add_argument("--scene", default="tabletop")
    sw.add_argument("--runs", type=int, default=20, metavar="N")
    sw.add_argument("--seed", type=int, default=0)
    sw.add_argument("--perturb-sigma", action="append", default=[], metavar="BODY=sx,sy,sz",
                    help="normal displacement of a body, standard deviations in metres")
    sw.add_argument("--set", action="append", default=[], metavar="PATH=V1,V2,...",
                    help="a parameter's values to try (a grid; repeatable)")
    sw.add_argument("--rate", type=float, default=250.0, metavar="HZ")
    sw.add_argument("--timeout", type=float, default=60.0, metavar="S")
    sw.add_argument("--workers", type=int, metavar="N", help="local processes (default: cores)")
    sw.add_argument("--scheduler", metavar="ADDRESS", help="a dask.distributed scheduler")
    sw.add_argument("-o", "--output", metavar="TABLE.parquet")
    sw.add_argument("--json", action="store_true", help="print the summary as JSON")
    sw.set_defaults(func=_cmd_sweep)
    for command in (r, c, s, e, d, li, sw):
        command.add_argument(
            "--library", choices=("all", "core"), default="all",
            help="all: load skills/ first (the default); core: only skills/core/, for files "
                 "that define their own versions of library skills")
    return p


def _cmd_diagram(args: argparse.Namespace) -> int:
    from .cli_diagram import cmd_diagram  # graphviz only for this command
    # the skill is found here, as show and export find it (cli_diagram importing
    # these helpers from here would close an import circle)
    _one_file(args.file)
    view = _skill(_library([args.file], None, args.library), args.file, args.skill,
                  runnable=True)
    return cmd_diagram(args, view)


def _cmd_check(args: argparse.Namespace) -> int:
    from .cli_check import cmd_check
    return cmd_check(args)


def _cmd_plot(args: argparse.Namespace) -> int:
    from .cli_runs import cmd_plot
    return cmd_plot(args)


def _cmd_diff(args: argparse.Namespace) -> int:
    from .cli_runs import cmd_diff
    return cmd_diff(args)


def _cmd_sweep(args: argparse.Namespace) -> int:
    from .cli_sweep import cmd_sweep
    _one_file(args.file)
    file_target(args.output, "-o")
    view = _skill(_library([args.file], args.robot, args.library), args.file, args.skill,
                  runnable=True)
    return cmd_sweep(args, view)


def _cmd_list(args: argparse.Namespace) -> int:
    from .cli_list import cmd_list
    return cmd_list(args, _library(args.files, args.robot, args.library))


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    try:
        return int(args.func(args))
    except WorkbenchError as err:
        for problem in err.problems:
            print(str(problem), file=sys.stderr)
        return 2
    except BrokenPipeError:
        return 0
    except KeyboardInterrupt:  # Ctrl-C before the run ended
        print("interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())

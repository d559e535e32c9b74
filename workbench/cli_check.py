"""``workbench check FILE_OR_DIR... [--robot NAME] [--scene NAME] [--strict]
[--explain CODE]``: load, resolve every reference, then the static checks
(`workbench.checks`).

Errors (exit 2) for the whole library loaded; warnings
(``file:line: warning: Wnnn: message``) only for the top-level parameters of
the files and folders named -- the shipped library's too when it is named
(``workbench check skills``). ``--scene`` adds the frame names check (W006);
``--strict`` makes any warning exit 2 (all are printed); ``--explain CODE``
prints what a code means, why it matters and how to fix it. The output names
the packages implementations may come from (`workbench.instantiate`).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from . import load
from .errors import Problems, WorkbenchError
from .model import Library


def cmd_check(args: argparse.Namespace) -> int:
    from .checks import explain, static_problems, warnings
    from .instantiate import allowed_packages

    if args.explain is not None:
        print(explain(args.explain), end="")
        return 0
    if not args.paths:
        # as argparse says it (the paths are optional only for --explain)
        raise WorkbenchError("the following arguments are required: FILE_OR_DIR "
                             "(see workbench check --help)")
    if args.scene is not None:
        from .sim.scene import list_scenes

        if args.scene not in list_scenes():
            raise WorkbenchError(f"--scene: unknown scene '{args.scene}' (known: "
                                 f"{', '.join(list_scenes())})")
    # as every command loads (cli._library); cli is not imported here (it imports this)
    lib = load(*args.paths, library=args.library == "all", robot=args.robot)
    problems = Problems()
    for err in lib.check(strict=True) + static_problems(lib, lib.ids()):
        problems.add(err)
    if problems:
        raise WorkbenchError.several(problems.items)
    found = warnings(lib, given_ids(lib, args.paths), args.scene)
    for w in found:
        print(str(w), file=sys.stderr)
    # one line, the first and the last: what was checked, where implementations may come
    # from, the warnings
    print(f"ok: {len(lib)} parameters from {len(lib.files)} files, all references resolved "
          f"(robot {args.robot}" + (f", scene {args.scene}" if args.scene else "") + "); "
          f"implementations allowed from {_packages(allowed_packages())}"
          + (f"; {len(found)} warnings" if found else ""))
    return 2 if found and args.strict else 0


def _packages(names: list[str]) -> str:
    """The allowed packages, an alias with what it stands for."""
    from .instantiate import ALIASES

    return ", ".join(f"{n} (= {ALIASES[n]})" if n in ALIASES else n for n in names)


def given_ids(lib: Library, paths: list[str]) -> list[str]:
    """Top-level ids defined in the files named, or in files under the folders named."""
    targets = [Path(p).resolve() for p in paths]
    chosen = [f for f in lib.files
              if any(f.resolve() == t or t in f.resolve().parents for t in targets)]
    return [i for f in chosen for i in lib.ids(f)]

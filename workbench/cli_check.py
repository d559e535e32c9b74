"""``workbench check FILE_OR_DIR... [--robot NAME] [--scene NAME] [--strict]
[--explain CODE]``: load, resolve every reference, then the static checks
(`workbench.checks`)."""

from __future__ import annotations

import argparse
import sys

from .cli import _given_ids, _library
from .errors import Problems, WorkbenchError


def cmd_check(args: argparse.Namespace) -> int:
    from .checks import static_problems, warnings

    if not args.paths:
        raise WorkbenchError("check: name the files or folders to check")
    lib = _library(args.paths, args.robot, args.library)
    problems = Problems()
    for err in lib.check(strict=True) + static_problems(lib, lib.ids()):
        problems.add(err)
    if problems:
        raise WorkbenchError.several(problems.items)
    given = _given_ids(lib, args.paths)
    found = warnings(lib, given)
    for w in found:
        print(str(w), file=sys.stderr)
    print(f"ok: {len(lib)} parameters from {len(lib.files)} files, all references resolved "
          f"(robot {args.robot})" + (f"; {len(found)} warnings" if found else ""))
    return 0

"""``workbench diagram FILE.xml [--skill ID] [-o OUT.svg]``: a skill's statechart as SVG.

The skill is found as ``show`` and ``export`` find it (`workbench.cli`: the
skill library loaded first, ``--skill`` by default the file's last skill);
a sequence, concurrency or statechart skill is drawn by `wb.diagram`
(`workbench.widgets.diagram`), anything else is refused at its file:line
(exit 2). Without ``-o`` the SVG goes to stdout.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .errors import WorkbenchError
from .model import Parameter
from .widgets.diagram import diagram


def cmd_diagram(args: argparse.Namespace, skill: Parameter) -> int:
    """Draw `skill` (the parameter ``--skill`` named in ``args.file``) to ``args.output``
    or stdout."""
    svg = diagram(skill).svg
    if not args.output:
        sys.stdout.write(svg)
        return 0
    try:
        Path(args.output).write_text(svg)
    except OSError as err:
        raise WorkbenchError(f"-o {args.output}: cannot write it: {err.strerror}") from None
    print(f"wrote the diagram of {skill.id or skill.path} to {args.output}", file=sys.stderr)
    return 0

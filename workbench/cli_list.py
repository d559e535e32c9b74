"""``workbench list [FILE.xml ...] [--json]``: the skill library at a glance.

Every top-level skill of ``skills/library/`` (then of the given files), in the
order of its file: its id, prototype, file:line, description (its own or the
nearest prototype's) and its basic parameters -- those a user sets (visibility
``required`` or ``basic``, not the skill's structure: tasks, monitors, …), each
with its default (undefined: none) and description. A parameter that only
refers to another parameter of the same skill (``relative_ptp``'s positions,
its offsets) is that one under another name and is left out. ``--json`` prints
the same as a list of objects. A description inherited from the core types
(``skills/core/``: "A skill: …", "Runs its sub-skills one after another …")
says nothing of the skill and is not shown.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from . import CORE, SKILLS
from .errors import WorkbenchError
from .model import Library, Parameter

LISTED = ("required", "basic")


def _meta(view: Parameter, key: str) -> Any:
    try:
        return view.meta[key].value
    except WorkbenchError:  # a meta that cannot be read: as if not stated
        return None


def _text(value: Any) -> str:
    """A value as the DSL writes it (``0, 0, 0.1``, ``true``)."""
    if isinstance(value, list):
        return ", ".join(_text(v) for v in value)
    if isinstance(value, bool):
        return "true" if value else "false"
    return "" if value is None else str(value)


def parameters(lib: Library, skill: Parameter) -> list[dict[str, Any]]:
    """The basic parameters of `skill`: name, default (None: undefined), required,
    description."""
    structure = set(lib["skill"].keys())
    keys = skill.keys()
    out: list[dict[str, Any]] = []
    for key in keys:
        if key in structure:
            continue
        view = skill.child(key)
        visibility = _meta(view, "visibility") or "basic"
        if visibility not in LISTED:
            continue
        if view.is_reference and view.reference_id in keys:
            continue  # an alias of a sibling, listed under its own name
        try:
            value = view.value
        except WorkbenchError as err:  # a default that does not resolve: say so
            value = f"<{err.message}>"
        restrictions = view.meta["restrictions"]
        required = visibility == "required" or bool(restrictions["required"].value)
        out.append({"name": key, "default": value, "required": required,
                    "description": _meta(view, "description") or ""})
    return out


def description(skill: Parameter) -> str:
    """The skill's description, its own or a prototype's in the library; not the
    core types' (``A skill: kinematic elements, …`` says nothing of this one)."""
    try:
        stated = skill.meta["description"].resolved()
    except WorkbenchError:
        return ""
    where = stated.where or ""
    file = Path(where.rsplit(":", 1)[0]).resolve() if ":" in where else None
    if file is not None and CORE.resolve() in file.parents:
        return ""
    return str(stated.value or "")


def skills(lib: Library, files: list[str]) -> list[dict[str, Any]]:
    """The skills listed: those of skills/library/, then those of `files`."""
    library = sorted(str(f) for f in lib.files
                     if (SKILLS / "library").resolve() in f.resolve().parents)
    given = [str(f) for f in lib.files if str(f) not in library and any(
        f.resolve() == Path(p).resolve() for p in files)]
    out = []
    for file in library + given:
        for name in lib.ids(file):
            view = lib[name]
            if not view.is_a("skill"):
                continue
            out.append({"id": name, "prototype": view.prototype, "where": view.where,
                        "description": description(view),
                        "parameters": parameters(lib, view)})
    return out


def cmd_list(args: argparse.Namespace, lib: Library) -> int:
    """Print the skills of `lib` (skills/library/ and ``args.files``)."""
    found = skills(lib, list(args.files))
    if args.json:
        json.dump(found, sys.stdout, indent=1)
        sys.stdout.write("\n")
        return 0
    lines: list[str] = []
    for s in found:
        lines.append(f"{s['id']} ({s['prototype']})  {s['where']}")
        lines.append(f"    {s['description'] or '(no description)'}")
        for p in s["parameters"]:
            stated = "required" if p["required"] and p["default"] is None else (
                f"= {_text(p['default'])}" if p["default"] is not None else "(undefined)")
            lines.append(f"    - {p['name']} {stated}" + (f": {p['description']}"
                                                          if p["description"] else ""))
    lines.append(f"{len(found)} skills")
    sys.stdout.write("\n".join(lines) + "\n")
    return 0

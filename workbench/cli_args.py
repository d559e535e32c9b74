"""Checks of command-line arguments that several commands share: output files,
``BODY=x,y,z`` options."""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path

from .errors import WorkbenchError


def file_target(path: str | None, flag: str) -> Path | None:
    """The file `flag` (--html, --save, sweep's and plot's -o) names, checked before
    the work (a write error afterwards still exits 2)."""
    if path is None:
        return None
    out = Path(path)
    if out.is_dir():
        raise WorkbenchError(f"{flag} {path}: is a folder; name the file to write")
    if not out.parent.is_dir():
        raise WorkbenchError(f"{flag} {path}: folder {out.parent} does not exist")
    return out


def body_vectors(items: list[str], option: str, shape: str, valid: Callable[[float], bool],
                 invalid: str, twice: str = "given") -> dict[str, tuple[float, float, float]]:
    """``BODY=x,y,z`` options by body: three finite numbers each that `valid` accepts
    (else `invalid` is said), a body once (else it "is `twice` twice")."""
    out: dict[str, tuple[float, float, float]] = {}
    for item in items:
        body, eq, rest = item.partition("=")
        body = body.strip()
        expected = f"{option} {item}: expected {shape}"
        if not eq or not body:
            raise WorkbenchError(expected)
        texts = rest.split(",")
        if len(texts) != 3:
            raise WorkbenchError(f"{expected}, got {len(texts)} values")
        values: list[float] = []
        for text in texts:
            try:
                values.append(float(text))
            except ValueError:
                raise WorkbenchError(f"{expected}: '{text.strip()}' is not a number") from None
        if not all(math.isfinite(v) and valid(v) for v in values):
            raise WorkbenchError(f"{option} {item}: {invalid}")
        if body in out:
            raise WorkbenchError(f"{option} {item}: body '{body}' is {twice} twice")
        out[body] = (values[0], values[1], values[2])
    return out

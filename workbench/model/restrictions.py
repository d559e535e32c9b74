"""Restrictions from `meta` (enum, min/max, required) and their check on values."""

from __future__ import annotations

from typing import Any


def violation(value: Any, enum: list[str] | None, lo: float | None, hi: float | None) -> str | None:
    """What is wrong with `value` under the restrictions, or None when it complies."""
    values = value if isinstance(value, list) else [value]
    for v in values:
        if enum and str(v) not in enum:
            return f"'{v}' is not one of {', '.join(enum)}"
        if isinstance(v, int | float) and not isinstance(v, bool):
            if lo is not None and v < lo:
                return f"{v} is below the minimum {lo}"
            if hi is not None and v > hi:
                return f"{v} is above the maximum {hi}"
    return None

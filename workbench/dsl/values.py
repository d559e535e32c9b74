"""Basic values: the kinds of basic parameters, parsing DSL text, writing it back.

DESIGN §3.9: text is stripped of surrounding whitespace; bools read
``true``/``false`` (any case) or ``1``/``0``; a csv list is comma-separated.
A Python string given to a non-string basic is parsed as DSL text; any other
native is checked and taken as is.
"""

from __future__ import annotations

import math
import reprlib
import sys
from typing import Any

SCALARS = ("string", "float", "int", "bool")
BASIC_KINDS = SCALARS + tuple(f"{k}_csv" for k in SCALARS)
CONTAINER_KINDS = ("dictionary", "list", "nested")
ALL_KINDS = BASIC_KINDS + CONTAINER_KINDS

Native = str | float | int | bool | list


class ValueError_(Exception):
    """A value that does not fit its kind (wrapped into WorkbenchError by callers)."""


_SHOW = reprlib.Repr()
_SHOW.maxstring = _SHOW.maxother = _SHOW.maxlong = 40
_SHOW.maxlist = _SHOW.maxtuple = 4


def show(value: Any) -> str:
    """A value as a message quotes it: short (a 20,000-character text, a list of 10,000),
    and never raising (``repr`` of an int beyond 4,300 digits does)."""
    if isinstance(value, str):
        return repr(value if len(value) <= 40 else value[:37] + "...")
    try:
        return _SHOW.repr(value)
    except ValueError:  # an int too long for Python to write out, inside a container
        return f"<{type(value).__name__}>"


def is_basic(kind: str) -> bool:
    return kind in BASIC_KINDS


def scalar_of(kind: str) -> str:
    return kind[:-4] if kind.endswith("_csv") else kind


def _parse_scalar(scalar: str, text: str) -> str | float | int | bool:
    if scalar == "string":
        return text
    if scalar == "float":
        try:
            value = float(text)
        except ValueError:
            raise ValueError_(f"{show(text)} is not a float") from None
        if math.isnan(value):
            raise ValueError_(f"{show(text)} is not a number")
        return value
    if scalar == "int":
        try:
            return int(text)
        except ValueError:
            raise ValueError_(f"{show(text)} is not an int") from None
    if scalar == "bool":
        low = text.lower()
        if low in ("true", "1"):
            return True
        if low in ("false", "0"):
            return False
        raise ValueError_(f"{show(text)} is not a bool (true/false or 1/0)")
    raise ValueError_(f"unknown kind {scalar}")


def parse_text(kind: str, text: str) -> Native:
    """DSL text of a basic parameter to its Python native."""
    text = text.strip()
    if kind.endswith("_csv"):
        if text == "":
            return []
        scalar = scalar_of(kind)
        return [_parse_scalar(scalar, part.strip()) for part in text.split(",")]
    return _parse_scalar(kind, text)


def _coerce_scalar(scalar: str, value: Any) -> str | float | int | bool:
    if hasattr(value, "tolist"):  # a numpy scalar (or array): its Python native
        value = value.tolist()
    if isinstance(value, str):
        return _parse_scalar(scalar, value.strip())
    if scalar == "string":
        raise ValueError_(f"{show(value)} is not a string")
    if scalar == "bool":
        if isinstance(value, bool):
            return value
        raise ValueError_(f"{show(value)} is not a bool")
    if isinstance(value, bool):
        raise ValueError_(f"{show(value)} is not a {scalar}")
    if scalar == "int":
        if isinstance(value, int) or (hasattr(value, "__index__")):
            out = int(value)
        elif isinstance(value, float) and value.is_integer():
            out = int(value)
        else:
            raise ValueError_(f"{show(value)} is not an int")
        if out.bit_length() > 14_000:  # near sys.get_int_max_str_digits() (4,300 digits)
            try:
                str(out)
            except ValueError:  # Python neither writes nor reads it as text
                raise ValueError_(f"an int of over {sys.get_int_max_str_digits()} digits "
                                  "cannot be written") from None
        return out
    if scalar == "float":
        try:
            out = float(value)
        except OverflowError:  # an int beyond 1.8e308
            raise ValueError_(f"{show(value)} is too large for a float") from None
        except (TypeError, ValueError):
            raise ValueError_(f"{show(value)} is not a float") from None
        if math.isnan(out):
            raise ValueError_(f"{show(value)} is not a number")
        return out
    raise ValueError_(f"unknown kind {scalar}")


def coerce(kind: str, value: Any) -> Native:
    """A value given in Python (native or DSL text) to the native of `kind`."""
    if hasattr(value, "tolist"):  # numpy: an array is a list, a numpy scalar a scalar
        value = value.tolist()
    if isinstance(value, str):
        if not value.strip():  # "" for a csv would read as []: the DSL writes no value
            raise ValueError_("an empty text is no value; give a value")
        return parse_text(kind, value)
    if kind.endswith("_csv"):
        scalar = scalar_of(kind)
        if not isinstance(value, list | tuple):
            return [_coerce_scalar(scalar, value)]
        if not value:  # np.array([]): no items is no value
            raise ValueError_("an empty list is no value; give a value")
        return [_coerce_scalar(scalar, v) for v in value]
    return _coerce_scalar(kind, value)


def _format_scalar(value: str | float | int | bool) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def format_value(kind: str, value: Native) -> str:
    """A native back to DSL text (what `parse_text` reads back to the same value)."""
    if kind.endswith("_csv"):
        return ", ".join(_format_scalar(v) for v in value)  # type: ignore[union-attr]
    return _format_scalar(value)  # type: ignore[arg-type]

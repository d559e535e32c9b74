"""Writing definitions back as DSL: a clone writes only what it states itself.

Python edits are definitions too (`member` shadows), so the export of a
refined skill is a small file that loads back to the same resolved model.
"""

from __future__ import annotations

import re
from typing import Any

from lxml import etree

from .node import MEMBER, Node
from .values import format_value, parse_text

_INDENT = "  "
# Characters XML 1.0 cannot hold at all (not even as &#...;): control characters, surrogates.
_NOT_XML = re.compile("[^\t\n\r\x20-\ud7ff\ue000-\ufffd\U00010000-\U0010ffff]")


def unwritable(kind: str, value: Any) -> str | None:
    """Why a native of `kind` would not read back as itself from the DSL, or None.

    A Python edit is exported as DSL text, so what the text cannot say is refused
    when it is set: characters XML cannot hold, a csv item with a comma (it
    reads back as two), an empty text (it reads back as no value), a csv whose
    last item is empty (the reader strips it), an int too long for Python to
    write.
    """
    try:
        text = format_value(kind, value)
    except ValueError:  # an int beyond sys.get_int_max_str_digits()
        return "an int this long cannot be written as text"
    bad = _NOT_XML.search(text)
    if bad is not None:
        return f"the character {bad.group()!r} cannot be written in XML"
    again = parse_text(kind, text)  # a native's own text always parses (NaN is refused)
    if again != value:
        return (f"{value!r} cannot be written: it would read back from the DSL as {again!r} "
                "(a csv item holds no comma, and an empty text is no value)")
    if text != text.strip():  # the reader strips it: the next export would differ
        return f"{value!r} ends in an empty item, which the DSL cannot write"
    return None


def _text_of(node: Node) -> str:
    if not node.from_python:
        return str(node.text)
    kind = node.python_kind or _kind_from_native(node.text)
    return format_value(kind, node.text)


def _kind_from_native(value: object) -> str:
    if isinstance(value, list):
        inner = value[0] if value else ""
        return _kind_from_native(inner) + "_csv"
    if isinstance(value, bool):
        return "bool"
    if isinstance(value, int):
        return "int"
    if isinstance(value, float):
        return "float"
    return "string"


def _element(node: Node) -> etree._Element:
    el = etree.Element(node.tag)
    if node.id is not None:
        el.set("id", node.id)
    if node.index is not None and node.tag == MEMBER:
        el.set("index", str(node.index))
    if node.proto is not None:
        el.set("prototype", node.proto)
    if node.ref is not None:
        el.set("reference_id", node.ref)
    if node.meta is not None and node.meta.entries:
        meta = etree.SubElement(el, "meta")
        for e in node.meta.entries:
            meta.append(_element(e))
    for e in node.entries:
        el.append(_element(e))
    if node.has_value:
        el.text = _text_of(node)  # beside members, a value goes in front of them
    return el


def node_to_xml(node: Node) -> str:
    """One definition as DSL text."""
    el = _element(node)
    etree.indent(el, space=_INDENT)
    return etree.tostring(el, encoding="unicode")


def library_to_xml(nodes: list[Node]) -> str:
    """A ``<library>`` file holding the given top-level definitions."""
    root = etree.Element("library")
    for n in nodes:
        root.append(_element(n))
    etree.indent(root, space=_INDENT)
    return etree.tostring(root, encoding="unicode", xml_declaration=False) + "\n"

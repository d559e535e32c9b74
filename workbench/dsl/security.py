"""The hardened parser (DESIGN §4, Security).

lxml with a hardened parser keeps an external entity as an inert node without
complaint, and libxml2 reports entity bombs at line 1; so any DOCTYPE, DTD or
entity declaration is refused explicitly, at its own line, before parsing --
in whatever encoding the file is written: a UTF-16 or UTF-32 file hides
``<!DOCTYPE`` from a search of its bytes, so the text is searched, decoded as
its first bytes say (XML 1.0 appendix F, which libxml2 follows too; any other
encoding libxml2 reads keeps ASCII as it is, or it refuses the file).
XInclude is never processed: an ``xi:include`` is an unknown element to the
reader.
"""

from __future__ import annotations

import codecs
import re

from lxml import etree

from ..errors import WorkbenchError

_DECL = re.compile(r"<!(DOCTYPE|ENTITY|ELEMENT|ATTLIST)\b", re.IGNORECASE)

# How an XML file's first bytes tell its encoding (XML 1.0, appendix F); UTF-32's first.
_SNIFF = (
    (codecs.BOM_UTF32_LE, "utf-32-le"), (codecs.BOM_UTF32_BE, "utf-32-be"),
    (codecs.BOM_UTF8, "utf-8"), (codecs.BOM_UTF16_LE, "utf-16-le"),
    (codecs.BOM_UTF16_BE, "utf-16-be"),
    (b"\x00\x00\x00<", "utf-32-be"), (b"<\x00\x00\x00", "utf-32-le"),
    (b"\x00<\x00?", "utf-16-be"), (b"<\x00?\x00", "utf-16-le"),
)


def _text(data: bytes) -> str:
    """The file as text, as far as its first bytes tell the encoding (else ASCII-like)."""
    for start, encoding in _SNIFF:
        if data.startswith(start):
            return data.decode(encoding, errors="replace")
    return data.decode("latin-1")  # every byte a character: lines and '<!' stay where they are


def check_no_doctype(data: bytes, name: str) -> None:
    """Refuse a DOCTYPE, DTD or entity declaration at its line (raises `WorkbenchError`)."""
    text = _text(data)
    m = _DECL.search(text)
    if m is not None:
        line = text.count("\n", 0, m.start()) + 1
        raise WorkbenchError(
            f"<!{m.group(1).upper()}> is not allowed: the DSL takes no DTD and no entities "
            "(refused, not expanded)", f"{name}:{line}")


def hardened_parser() -> etree.XMLParser:
    return etree.XMLParser(
        resolve_entities=False, no_network=True, load_dtd=False, dtd_validation=False,
        huge_tree=False, remove_comments=True, remove_pis=True)

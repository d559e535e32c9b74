"""The hardened parser (DESIGN §4, Security).

lxml with a hardened parser keeps an external entity as an inert node without
complaint, and libxml2 reports entity bombs at line 1; so any DOCTYPE, DTD or
entity declaration is refused explicitly, at its own line, before parsing.
"""

from __future__ import annotations

import re

from lxml import etree

from ..errors import WorkbenchError

_DECL = re.compile(rb"<!(DOCTYPE|ENTITY|ELEMENT|ATTLIST)\b", re.IGNORECASE)


def check_no_doctype(data: bytes, name: str) -> None:
    m = _DECL.search(data)
    if m is not None:
        line = data.count(b"\n", 0, m.start()) + 1
        what = m.group(1).decode().upper()
        raise WorkbenchError(
            f"<!{what}> is not allowed: the DSL takes no DTD and no entities "
            "(refused, not expanded)", f"{name}:{line}")


def hardened_parser() -> etree.XMLParser:
    return etree.XMLParser(
        resolve_entities=False, no_network=True, load_dtd=False, dtd_validation=False,
        huge_tree=False, remove_comments=True, remove_pis=True)

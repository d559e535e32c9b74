"""Reading the DSL (DESIGN §4) into definitions, keeping file:line of each element.

Elements: ``clone``, ``type``, ``member``, ``reference``, ``meta``, ``data``;
attributes ``id``, ``prototype``, ``reference_id``, and — a workbench
extension — ``index`` on ``member`` to edit an anonymous inherited list item
by position (``<member index="0">``), so that every Python edit is exportable.
A file's root is ``<library>``.

The parser is hardened: no DTD, no entities, no network (see `security.py`).
"""

from __future__ import annotations

import os
import re
from pathlib import Path

from lxml import etree

from ..errors import WorkbenchError
from .node import CLONE, MEMBER, REFERENCE, TYPE, Node
from .security import check_no_doctype, hardened_parser

_ID = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_ATTRS = {
    "clone": {"id", "prototype"},
    "type": {"id", "prototype"},
    "member": {"id", "reference_id", "index"},
    "reference": {"id", "reference_id"},
    "meta": set(),
    "data": set(),
}


def display_path(path: Path) -> str:
    """A path as shown in messages: relative to the working folder when below it."""
    try:
        rel = os.path.relpath(path)
    except ValueError:
        return str(path)
    return rel if not rel.startswith("..") else str(path)


def read_file(path: str | Path) -> list[Node]:
    """The top-level definitions of one DSL file."""
    path = Path(path)
    name = display_path(path)
    try:
        data = path.read_bytes()
    except OSError as err:
        raise WorkbenchError(f"cannot read: {err.strerror}", name) from None
    return read_bytes(data, name)


def read_bytes(data: bytes, name: str) -> list[Node]:
    check_no_doctype(data, name)
    try:
        root = etree.fromstring(data, hardened_parser())
    except etree.XMLSyntaxError as err:
        line = err.lineno or 1
        msg = err.msg or str(err)
        # libxml2 appends ", line N, column M" to the message; the place is in front.
        msg = msg.split(", line ")[0] if ", line " in msg and msg.endswith(")") is False else msg
        raise WorkbenchError(f"malformed XML: {msg}", f"{name}:{line}") from None
    if root.tag in ("clone", "type"):
        # one definition on its own, as `Parameter.to_xml()` writes it: a library of one
        top = [root]
    elif root.tag == "library":
        top = list(root)
    else:
        raise WorkbenchError(f"the root element must be <library> (or one <clone> or <type>), "
                             f"not <{root.tag}>", f"{name}:{root.sourceline}")
    problems: list[WorkbenchError] = []
    out: list[Node] = []
    for el in top:
        if not isinstance(el.tag, str):
            continue  # processing instructions
        where = f"{name}:{el.sourceline}"
        if el.tag not in ("clone", "type"):
            problems.append(WorkbenchError(
                f"<{el.tag}> cannot stand at the top of a library (use <clone> or <type>)",
                where))
            continue
        try:
            node = _element(el, name, None, None)
        except WorkbenchError as err:
            problems.extend(err.problems)
            continue
        if node.id is None:
            problems.append(WorkbenchError(f"top-level <{el.tag}> needs an id", where))
            continue
        out.append(node)
    if problems:
        raise WorkbenchError.several(problems)
    return out


def _element(el: etree._Element, name: str, parent: Node | None, top: str | None) -> Node:
    where = f"{name}:{el.sourceline}"
    tag = el.tag
    if tag not in _ATTRS or tag in ("meta", "data"):
        raise WorkbenchError(f"unknown element <{tag}> (expected clone, type, member, "
                             "reference, meta or data)", where)
    extra = set(el.attrib) - _ATTRS[tag]
    if extra:
        raise WorkbenchError(f"<{tag}> has no attribute '{sorted(extra)[0]}'", where)
    node_id = el.get("id")
    if node_id is not None and not _ID.fullmatch(node_id):
        raise WorkbenchError(f"<{tag} id=\"{node_id}\">: an id is a name (letters, digits, "
                             "_; not starting with a digit): references use dots between ids",
                             where)
    node = Node(tag={"clone": CLONE, "type": TYPE, "member": MEMBER,
                     "reference": REFERENCE}[tag],
                id=node_id, where=where, parent=parent)
    node.top = top if top is not None else node_id
    if tag in ("clone", "type"):
        proto = el.get("prototype")
        if not proto:
            raise WorkbenchError(f"<{tag}> needs a prototype attribute", where)
        node.proto = proto
    elif tag == "reference":
        ref = el.get("reference_id")
        if not ref:
            raise WorkbenchError("<reference> needs a reference_id attribute", where)
        node.ref = ref
    else:
        node.ref = el.get("reference_id") or None
        index = el.get("index")
        if index is not None:
            if node_id is not None:
                raise WorkbenchError("<member> takes either id or index, not both", where)
            try:
                node.index = int(index)
            except ValueError:
                raise WorkbenchError(f"<member index=\"{index}\">: not an int", where) from None
        elif node_id is None:
            raise WorkbenchError("<member> needs an id (or, for a list item, an index)", where)
    text = (el.text or "").strip()
    if text:
        node.has_value, node.text = True, text
    for child in el:
        if not isinstance(child.tag, str):
            continue
        if child.tag == "meta":
            if child.text and child.text.strip():
                raise WorkbenchError("<meta> holds members, not text",
                                     f"{name}:{child.sourceline}")
            meta = Node(tag=MEMBER, id="meta", where=f"{name}:{child.sourceline}",
                        parent=node, top=node.top)
            for m in child:
                if isinstance(m.tag, str):
                    meta.entries.append(_element(m, name, meta, node.top))
            node.meta = meta
        elif child.tag == "data":
            dtext = (child.text or "").strip()
            if dtext:
                node.has_value, node.text = True, dtext
            for d in child:
                if isinstance(d.tag, str):
                    node.entries.append(_element(d, name, node, node.top))
        else:
            node.entries.append(_element(child, name, node, node.top))
        tail = (child.tail or "").strip()
        if tail:
            raise WorkbenchError(f"stray text '{tail[:30]}' after <{child.tag}>",
                                 f"{name}:{child.sourceline}")
    if tag == "reference" and (node.entries or node.has_value):
        raise WorkbenchError("<reference> cannot hold members or a value", where)
    return node

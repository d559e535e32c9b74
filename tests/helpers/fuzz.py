"""What the fuzz tests share: mutations of valid skill files, the per-case time guard,
the libraries the mutants load into, and the check that an error names a place.

A mutant is a valid file (a shipped one from ``skills/``, or the paper's listings)
with one to three mutations: elements deleted, duplicated, moved, renamed or
nested deeply; attributes changed, removed or added; values of the wrong type or
huge; the bytes truncated or overwritten.
"""

from __future__ import annotations

import copy
import re
import signal
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

from hypothesis import strategies as st
from lxml import etree

import workbench as wb
from tests.conftest import DATA

PLACE = re.compile(r"^.+:\d+$")  # file:line

# Values a mutation writes: wrong types, specials, huge, empty.
TEXTS = [
    "", " ", "abc", "0", "1", "-1", "true", "TRUE", "no", "1.5", "1e308", "-1e308", "1e309",
    "inf", "-inf", "nan", "NaN", "0x10", "1_000", "١٢", "99999999999999999999999999",
    "1,2,3", "1,,2", ",", " , ", "a, b", "x, y, z", "true, false", "1e308, -1e308",
    "<&>\"'", "&amp;", "]]>", "\u00e9\u4e2d\U0001f600", "robot", "robot.chain", "tool",
    "a.b.c", "..", "skills[0]", "x" * 20_000, ", ".join(["1.5"] * 5_000),
]
NAMES = ["id", "prototype", "reference_id", "index", "foo"]
TAGS = ["clone", "type", "member", "reference", "meta", "data", "library", "foo"]
ATTR_VALUES = [
    "", "x", "1x", "a.b", "skill", "float", "int", "bool", "string_csv", "dictionary",
    "list", "nested", "monitor", "frame", "robot", "robot.chain", "tool", "axes",
    "0", "-1", "1", "3", "99", "-99999999999999999999", "99999999999999999999", "1e3",
    "cartesian", "lin_motion", "my_lin_motion", "skills", "<&>", "id with space",
    "a" * 5_000,
]


@dataclass(frozen=True)
class Source:
    """A valid file and the files it needs (prototypes it uses), which the library
    holds before the mutant is loaded."""

    path: Path
    needs: tuple[Path, ...]
    text: bytes

    def __repr__(self) -> str:  # hypothesis prints it with a failing case
        return f"<{self.path.parent.name}/{self.path.name}>"


def _defined_and_used(path: Path) -> tuple[set[str], set[str]]:
    root = etree.parse(str(path)).getroot()
    tops = list(root) if root.tag == "library" else [root]
    defined = {el.get("id") for el in tops if isinstance(el.tag, str) and el.get("id")}
    used = {el.get("prototype") for el in root.iter() if isinstance(el.tag, str)
            and el.get("prototype")}
    return defined, used  # type: ignore[return-value]


def sources() -> list[Source]:
    """Every shipped skill file and the paper's listings, each with the files it needs."""
    files = sorted(wb.SKILLS.rglob("*.xml"))
    robot = wb.robot_descriptor("panda")
    defined: dict[str, Path] = {}
    used: dict[Path, set[str]] = {}
    for f in [*files, robot]:
        d, u = _defined_and_used(f)
        for i in d:
            defined[i] = f
        used[f] = u
    own: dict[Path, set[str]] = {}
    for f in [*files, robot, DATA / "listings.xml"]:
        own[f], used[f] = _defined_and_used(f)

    def closure(f: Path) -> set[Path]:
        """The files defining the prototypes `f` uses, transitively (not `f` itself)."""
        needs: set[Path] = set()
        todo = [f]
        while todo:
            g = todo.pop()
            for name in used[g] - own[f]:
                h = defined.get(name)
                if h is not None and h != f and h not in needs:
                    needs.add(h)
                    todo.append(h)
        return needs

    with_robot = closure(robot) | {robot}
    out = []
    for f in [*files, DATA / "listings.xml"]:
        needs = closure(f)
        if f not in with_robot:  # the default robot comes along, as `workbench check` has it
            needs |= with_robot
        order = [p for p in [*files, robot] if p in needs]
        out.append(Source(f, tuple(order), f.read_bytes()))
    return out


# ---------------------------------------------------------------- mutations
def _elements(root: etree._Element) -> list[etree._Element]:
    return [el for el in root.iter() if isinstance(el.tag, str)]


# What a mutation does; a long chain (the slowest case: up to 15,000 reads) a quarter as often.
OPS = ["delete", "duplicate", "move", "attr", "drop_attr", "text", "tag", "nest", "tail",
       "children_shuffle", "huge_list", "index"] * 4 + ["long_chain"]


@st.composite
def tree_mutation(draw: st.DrawFn, root: etree._Element) -> str:
    """Mutate the parsed file `root` in place; a short description of what was done."""
    els = _elements(root)
    el = draw(st.sampled_from(els))
    op = draw(st.sampled_from(OPS))
    parent = el.getparent()
    if op in ("delete", "duplicate", "move", "tail") and parent is None:
        op = "attr"
    if op == "delete":
        parent.remove(el)
    elif op == "duplicate":
        parent.insert(draw(st.integers(0, len(parent))), copy.deepcopy(el))
    elif op == "move":
        target = draw(st.sampled_from([e for e in els if el not in e.iterancestors()
                                       and e is not el]))
        parent.remove(el)
        target.insert(draw(st.integers(0, len(target))), el)
    elif op == "attr":
        name = draw(st.sampled_from(NAMES))
        # the file's own names make cycles, self-references and collisions
        own = sorted({v for e in els for k, v in e.attrib.items() if k != "index"}) or ["x"]
        value = draw(st.sampled_from(own) | st.sampled_from(ATTR_VALUES) | st.text(max_size=8)
                     | st.lists(st.sampled_from(own), min_size=2, max_size=3).map(".".join))
        el.set(name, _xml_safe(value))
    elif op == "drop_attr":
        if el.attrib:
            del el.attrib[draw(st.sampled_from(sorted(el.attrib)))]
    elif op == "text":
        el.text = _xml_safe(draw(st.sampled_from(TEXTS) | st.text(max_size=12)))
    elif op == "tag":
        el.tag = draw(st.sampled_from(TAGS))
    elif op == "nest":  # deep nesting, below and beyond the parser's limit of 256
        depth = draw(st.sampled_from([2, 10, 100, 240, 300]))
        tag = draw(st.sampled_from(["member", "clone", "data", "meta"]))
        inner = el
        for i in range(depth):
            wrapper = etree.Element(tag, {"id": f"n{i}"} if tag == "member" else (
                {"prototype": "dictionary"} if tag == "clone" else {}))
            wrapper.append(copy.deepcopy(inner) if i == 0 else inner)
            inner = wrapper
        el.append(inner)
    elif op == "tail":
        el.tail = _xml_safe(draw(st.sampled_from(["x", " \n ", "&amp;", "1"])))
    elif op == "children_shuffle":
        kids = list(el)
        order = draw(st.permutations(range(len(kids))))
        for k in kids:
            el.remove(k)
        for i in order:
            el.append(kids[i])
    elif op == "huge_list":
        n = draw(st.sampled_from([1_000, 50_000]))
        el.text = ", ".join([draw(st.sampled_from(["1e308", "1", "x", "true"]))] * n)
    elif op == "index":  # a list item edited by position (the workbench's extension)
        el = draw(st.sampled_from([e for e in els if e.tag == "member"] or els))
        el.attrib.pop("id", None)
        el.set("index", draw(st.sampled_from(ATTR_VALUES) | st.integers(-3, 5).map(str)))
    elif op == "long_chain":  # many definitions, each standing on the one before
        n = draw(st.sampled_from([3, 40, 150]))  # beyond each bound (100 prototypes, …)
        how = draw(st.sampled_from(["clones", "references", "holders"]))
        _long_chain(root, el, how, n)
    return f"{op} <{el.tag}> at line {el.sourceline}"


def _long_chain(root: etree._Element, el: etree._Element, how: str, n: int) -> None:
    """Append `n` definitions that stand on each other: clones of clones of a top-level
    definition (each editing a member), references to references, dictionaries each
    holding a clone of the one before."""
    tops = [e for e in root if isinstance(e.tag, str) and e.get("id")]
    base = tops[0].get("id") if tops else "dictionary"
    member = next((e.get("id") for e in el if isinstance(e.tag, str) and e.get("id")), "x")
    for i in range(n):
        if how == "clones":
            new = etree.SubElement(root, "clone", id=f"fz{i}",
                                   prototype=f"fz{i - 1}" if i else base)
            etree.SubElement(new, "member", id=member)
        elif how == "references":
            etree.SubElement(el, "reference", id=f"fz{i}", reference_id=f"fz{i + 1}")
        else:
            new = etree.SubElement(root, "clone", id=f"fz{i}", prototype="dictionary")
            etree.SubElement(new, "clone", id="held", prototype=f"fz{i - 1}" if i else base)


def _xml_safe(text: str) -> str:
    """Text lxml can write (no control characters, no lone surrogates)."""
    return "".join(c for c in text if c in "\t\n\r" or (" " <= c and not "\ud800" <= c <= "\udfff"
                                                          and c not in "\ufffe\uffff"))


@st.composite
def byte_mutation(draw: st.DrawFn, data: bytes) -> bytes:
    """Truncate, overwrite or insert raw bytes (what a broken copy or disk gives)."""
    op = draw(st.sampled_from(["truncate", "overwrite", "insert"]))
    pos = draw(st.integers(0, len(data)))
    if op == "truncate":
        return data[:pos]
    chunk = draw(st.binary(min_size=1, max_size=16)
                 | st.sampled_from([b"\x00", b"\xff\xfe", b"<", b"&", b"]]>", b"<!--",
                                    b"<?xml version='1.0'?>", b"\xc3", b"</library>",
                                    b"<!DOCTYPE x>", b"&lt;", b"&#0;", b"&#x110000;"]))
    if op == "overwrite":
        return data[:pos] + chunk + data[pos + len(chunk):]
    return data[:pos] + chunk + data[pos:]


@st.composite
def mutant(draw: st.DrawFn, source: Source) -> tuple[bytes, list[str]]:
    """The bytes of a mutated `source`, and what was done to it."""
    root = etree.fromstring(source.text)
    done: list[str] = []
    for _ in range(draw(st.integers(1, 3))):
        done.append(draw(tree_mutation(root)))
    data = etree.tostring(root)
    if draw(st.integers(0, 4)) == 0:
        data = draw(byte_mutation(data))
        done.append("bytes")
    return data, done


# ------------------------------------------------------------------ guard
class Hang(Exception):
    """A case ran past its time bound."""


@contextmanager
def time_bound(seconds: float) -> Iterator[None]:
    """Fail a case that runs longer than `seconds` (a hang), by SIGALRM."""
    fired: list[bool] = []

    def alarm(signum: int, frame: object) -> None:
        fired.append(True)
        raise Hang(f"no answer within {seconds} s")

    old = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
    if fired:  # raised where it was swallowed (a gc callback): the case still fails
        raise Hang(f"no answer within {seconds} s")


def unplaced(err: wb.WorkbenchError) -> list[str]:
    """The problems of an error that do not name a file:line."""
    return [str(p) for p in err.problems if not (p.where and PLACE.match(p.where))]


def unload(lib: wb.Library, path: Path, ids: list[str]) -> None:
    """Take a loaded file out again, so the next case finds the library as it was.

    The library has no public unload (a user never needs one); this is the
    rollback of `Library.load`, done after the mutant's checks."""
    for k in ids:
        lib.definitions.remove(k)
    lib._files = [f for f in lib._files if f != path.resolve()]

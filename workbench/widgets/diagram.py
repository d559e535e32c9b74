"""``wb.diagram(skill)``: a sequence, concurrency or statechart skill as an SVG statechart.

>>> d = wb.diagram(lib["screwdriving"])                          # doctest: +SKIP
>>> d                                      # shown as SVG in a notebook (_repr_svg_)
>>> d.highlight(session.active).svg        # the active states filled  # doctest: +SKIP
>>> wb.diagram(lib["screwdriving"], active={"screwdriving/screw_1/retract"})  # doctest: +SKIP

Drawn with graphviz's ``dot`` (left to right): a composite state is a box
(a cluster) holding its sub-states, with an initial dot and its outcomes as
final states (double circles named by their event); a plain skill is a
rounded node; transitions are labelled with their events — the ones written
in the DSL in black, the implicit ones (a sequence's chain, an event that
ends its composite) in grey; a concurrency's sub-skills sit in dashed
parallel regions, all entered at once. What is drawn, and why, is
`workbench.widgets.diagram_chart`'s.

`active` is a set of active skill paths as `Session.active` and
``trace.path`` report them (``screwdriving/screw_1/approach_screw/above``,
``a/(b | c)`` for parallel states), or one such string: the states on the
path are highlighted (the plain ones filled, the composites around them
outlined). Paths of states not in the diagram are ignored (`Diagram.active`
says which matched).

Fast enough to follow a run: the layout (``dot``) is made once per skill and
library generation, and again only when the chart itself changed (an edit of
an offset moves the generation but draws the same chart); highlighting
recolours the laid-out SVG without laying it out again.
"""

from __future__ import annotations

import re
import weakref
from collections import OrderedDict
from collections.abc import Iterable
from dataclasses import dataclass

import graphviz

from ..caller import caller_place
from ..coordination.events import SUCCEEDED
from ..errors import WorkbenchError
from ..model import Parameter
from .diagram_chart import CONCURRENCY, SKILL, State, chart, kind_of

ACTIVE_FILL = "#ffc107"
"""The fill of an active plain state (a composite around it keeps its fill)."""
ACTIVE_STROKE = "#d84315"
"""The outline of every active state, plain or composite."""
_CLUSTER_FILL = {"sequence": "#f1f5fb", "concurrency": "#f2f8ef", "statechart": "#f8f2fa"}
_FONT = "Helvetica"
ACROSS = 1
_SHAPE = re.compile(r"<(?:path|polygon|ellipse)\b[^>]*>")


@dataclass(frozen=True)
class _Layout:
    chart: State
    dot: str
    svg: str
    ids: dict[str, str]
    """State path → the SVG id of its node or cluster."""


class Diagram:
    """A skill's statechart: `svg` (shown inline in a notebook), `dot` (its source),
    `states` (the state paths drawn), `active` (those highlighted)."""

    def __init__(self, layout: _Layout, active: frozenset[str]) -> None:
        self._layout = layout
        self.active = active
        """The state paths highlighted (those of the given active paths that are drawn)."""
        self.svg = _highlighted(layout, active)
        """The SVG document, as text."""

    @property
    def dot(self) -> str:
        """The graphviz source it was laid out from."""
        return self._layout.dot

    @property
    def chart(self) -> State:
        """What is drawn: the root state, its sub-states, transitions and outcomes."""
        return self._layout.chart

    @property
    def states(self) -> list[str]:
        """Every state drawn, by path (as `Session.active` names them), in pre-order."""
        return [s.path for s in self._layout.chart.walk()]

    def highlight(self, active: str | Iterable[str] | None) -> Diagram:
        """The same diagram with other active states (no new layout)."""
        return Diagram(self._layout, _matched(self._layout, active))

    def _repr_svg_(self) -> str:
        return self.svg

    def __repr__(self) -> str:
        shown = ", ".join(sorted(self.active)) or "none"
        return (f"<Diagram {self._layout.chart.path}: {len(self._layout.ids)} states; "
                f"active: {shown}>")


def diagram(skill: Parameter, active: str | Iterable[str] | None = None) -> Diagram:
    """The statechart of a sequence, concurrency or statechart skill (``lib["name"]``),
    with the `active` states highlighted (paths as `Session.active` reports them)."""
    if not isinstance(skill, Parameter):
        raise WorkbenchError(f"diagram() takes a skill parameter, e.g. lib['screwdriving'], "
                             f"not {type(skill).__name__} {skill!r}", caller_place())
    layout = _layout(skill)
    return Diagram(layout, _matched(layout, active))


# ------------------------------------------------------------------ layout, cached

# Per library (its definitions), per parameter path: (generation, layout).
_LAYOUTS: weakref.WeakKeyDictionary[object, dict[str, tuple[int, _Layout]]] = \
    weakref.WeakKeyDictionary()
# dot source → SVG, the most recent ones: an edit that leaves the chart as it was
# lays nothing out again.
_RENDERED: OrderedDict[str, str] = OrderedDict()
_RENDERED_KEPT = 32


def _layout(skill: Parameter) -> _Layout:
    defs = skill.library.definitions
    generation = defs.generation
    per_path = _LAYOUTS.setdefault(defs, {})
    cached = per_path.get(skill.path)
    if cached is not None and cached[0] == generation:
        return cached[1]
    kind = kind_of(skill)
    if kind is None or kind == SKILL:
        what = "a plain skill" if kind == SKILL else "not a skill"
        raise WorkbenchError(
            f"'{skill.path}' ({skill.prototype}) is {what}: a diagram draws a "
            "sequence_skill, concurrency_skill or statechart_skill",
            caller_place() or skill.where)
    root = chart(skill)
    source, ids = _dot(root)
    layout = _Layout(root, source, _render(source), ids)
    per_path[skill.path] = (generation, layout)
    return layout


def _render(source: str) -> str:
    svg = _RENDERED.get(source)
    if svg is not None:
        _RENDERED.move_to_end(source)
        return svg
    try:
        svg = graphviz.pipe_string("dot", "svg", source, encoding="utf-8")
    except graphviz.ExecutableNotFound:
        raise WorkbenchError("graphviz's 'dot' is not installed (Debian: apt-get install "
                             "graphviz; scripts/setup.sh installs it)", caller_place()) from None
    _RENDERED[source] = svg
    while len(_RENDERED) > _RENDERED_KEPT:
        _RENDERED.popitem(last=False)
    return svg


# ------------------------------------------------------------------ the dot source

class _Builder:
    """Names every state, initial dot and final state; writes clusters and edges."""

    def __init__(self, across: int) -> None:
        self.across = across
        self.ranks: list[tuple[str, list[str]]] = []
        self.ids: dict[str, str] = {}
        self.states: dict[str, State] = {}
        self.edges: list[tuple[str, str, dict[str, str]]] = []

    def name(self, state: State) -> str:
        return self.ids[state.path]

    def entry(self, path: str) -> tuple[str, dict[str, str]]:
        """The node an edge into the state ends at, and lhead when it is a cluster."""
        state, key = self.states[path], self.ids[path]
        return (key, {}) if not state.composite else (f"i{key}", {"lhead": f"cluster_{key}"})

    def exit(self, path: str, event: str) -> tuple[str, dict[str, str]]:
        """The node an edge out of the state on `event` starts at (its final state for
        that event when it is a composite), and ltail when it is a cluster."""
        state, key = self.states[path], self.ids[path]
        if not state.composite:
            return key, {}
        node = (f"f{key}_{state.outcomes.index(event)}" if event in state.outcomes
                else f"i{key}")
        return node, {"ltail": f"cluster_{key}"}

    def number(self, root: State) -> None:
        for i, state in enumerate(root.walk()):
            self.ids[state.path] = f"s{i}"
            self.states[state.path] = state

    def state(self, g: graphviz.Digraph, state: State, depth: int = 0) -> None:
        key = self.name(state)
        tip = f"{state.path} ({state.prototype})" + (f" {state.where}" if state.where else "")
        if not state.composite:
            g.node(key, _label(state.label, state.prototype), id=key, tooltip=tip)
            return
        with g.subgraph(name=f"cluster_{key}") as c:
            c.attr(id=key, label=_label(state.label, f"{state.kind} · {state.prototype}"),
                   tooltip=tip, style="rounded,filled", color="#8a8a8a",
                   fillcolor=_CLUSTER_FILL.get(state.kind, "#f4f4f4"), labeljust="l")
            c.node(f"i{key}", "", shape="point", width="0.12", id=f"i{key}",
                   tooltip=f"{state.path}: start")
            for j, event in enumerate(state.outcomes):
                c.node(f"f{key}_{j}", graphviz.escape(event), shape="doublecircle",
                       fontsize="9", margin="0.02", width="0.3", id=f"f{key}_{j}",
                       tooltip=f"{state.path} ends with {event}")
            across = depth < self.across and state.kind != CONCURRENCY
            for j, kid in enumerate(state.children):
                if state.kind == CONCURRENCY:  # each sub-skill its parallel region
                    with c.subgraph(name=f"cluster_r{key}_{j}") as region:
                        region.attr(label="", style="dashed", color="#9a9a9a",
                                    id=f"r{key}_{j}", tooltip=f"parallel region of {tip}")
                        self.state(region, kid, depth + 1)
                elif across and not kid.composite:
                    # side by side with clusters: dot orders clusters among themselves,
                    # and a bare node among them drifts; an unseen cluster keeps its place
                    with c.subgraph(name=f"cluster_r{key}_{j}") as column:
                        column.attr(label="", style="invis", id=f"r{key}_{j}", tooltip=tip)
                        self.state(column, kid, depth + 1)
                else:
                    self.state(c, kid, depth + 1)
        if across:
            self.ranks.append((f"i{key}", [self.entry(k.path)[0] for k in state.children]))
        for path in state.initial:
            node, head = self.entry(path)
            self.edges.append((f"i{key}", node, head))
        if not state.children and SUCCEEDED in state.outcomes:  # empty: succeeds at once
            self.edges.append((f"i{key}", f"f{key}_0", {}))
        for e in state.edges:
            tail, tail_attrs = self.exit(e.source, e.event)
            if e.target is not None:
                head, head_attrs = self.entry(e.target)
            else:
                head, head_attrs = f"f{key}_{state.outcomes.index(str(e.outcome))}", {}
            style = ({"color": "#707070", "fontcolor": "#505050"} if e.implicit
                     else {"penwidth": "1.4"})
            label = {"label": graphviz.escape(e.event)}
            if across and e.target is not None:
                # between side-by-side states: no say in the ranks, and the label at
                # its tail (a middle label is placed as if the edge were not clipped)
                style["constraint"] = "false"
                label = {"taillabel": label["label"], "labeldistance": "2.5",
                         "labelangle": "-25"}
            self.edges.append((tail, head, {**label, **tail_attrs, **head_attrs, **style}))


def _label(*lines: str) -> str:
    return "\\n".join(graphviz.escape(line) for line in lines)


def _dot(root: State) -> tuple[str, dict[str, str]]:
    b = _Builder(ACROSS)
    b.number(root)
    g = graphviz.Digraph(name=root.label)
    g.attr(compound="true", rankdir="TB", newrank="true", nodesep="0.25", ranksep="0.35",
           fontname=_FONT, fontsize="11")
    g.attr("node", shape="box", style="rounded,filled", fillcolor="white", color="#444444",
           fontname=_FONT, fontsize="10", height="0.3", margin="0.1,0.04")
    g.attr("edge", fontname=_FONT, fontsize="9", arrowsize="0.6")
    b.state(g, root)
    for tail, head, attrs in b.edges:
        g.edge(tail, head, **attrs)
    for start, rank in b.ranks:  # side by side, in their order
        g.body.append("\t{rank=same; " + "; ".join(rank) + "}\n")
        g.node(start, ordering="out")
        for node in rank:
            g.edge(start, node, style="invis")
    return g.source, dict(b.ids)


# ------------------------------------------------------------------ highlighting

def _matched(layout: _Layout, active: str | Iterable[str] | None) -> frozenset[str]:
    if active is None:
        return frozenset()
    paths = [active] if isinstance(active, str) else list(active)
    found: set[str] = set()
    for text in paths:
        if not isinstance(text, str):
            raise WorkbenchError(f"active: {text!r} is not a skill path such as "
                                 "'screwdriving/screw_1/retract'", caller_place())
        found.update(expand(text))
    return frozenset(p for p in found if p in layout.ids)


def expand(active_path: str) -> set[str]:
    """Every state an active path names, the composites on the way included:
    ``a/(b/c | d)`` → ``{a, a/b, a/b/c, a/d}`` (`Skill.active_path`'s format)."""
    out: set[str] = set()

    def walk(text: str, prefix: str) -> None:
        text = text.strip()
        if not text:
            return
        head, sep, rest = text.partition("/")
        path = f"{prefix}/{head.strip()}" if prefix else head.strip()
        out.add(path)
        rest = rest.strip()
        if sep and rest.startswith("(") and rest.endswith(")"):
            for part in _split_parallel(rest[1:-1]):
                walk(part, path)
        elif sep:
            walk(rest, path)

    walk(active_path, "")
    return out


def _split_parallel(text: str) -> list[str]:
    """``b/c | d/(e | f)`` → ``["b/c", "d/(e | f)"]``: split at the outer ``|``."""
    parts, depth, start = [], 0, 0
    for i, ch in enumerate(text):
        depth += {"(": 1, ")": -1}.get(ch, 0)
        if ch == "|" and depth == 0:
            parts.append(text[start:i])
            start = i + 1
    parts.append(text[start:])
    return parts


def _highlighted(layout: _Layout, active: frozenset[str]) -> str:
    svg = layout.svg
    composite = {s.path for s in layout.chart.walk() if s.composite}
    for path in active:
        svg = _recolour(svg, layout.ids[path], None if path in composite else ACTIVE_FILL)
    return svg


def _recolour(svg: str, key: str, fill: str | None) -> str:
    """The SVG with the shape of node or cluster `key` outlined in `ACTIVE_STROKE`,
    and filled with `fill` (unless None)."""
    start = svg.find(f'<g id="{key}" class=')
    if start < 0:
        return svg
    shape = _SHAPE.search(svg, start)
    if shape is None:
        return svg
    tag = re.sub(r'\sstroke-width="[^"]*"', "", shape.group(0))
    if fill is not None:
        tag = re.sub(r'\bfill="[^"]*"', f'fill="{fill}"', tag, count=1)
    tag = re.sub(r'\bstroke="[^"]*"', f'stroke="{ACTIVE_STROKE}" stroke-width="2"', tag,
                 count=1)
    return svg[:shape.start()] + tag + svg[shape.end():]

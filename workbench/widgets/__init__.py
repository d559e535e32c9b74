"""Notebook widgets over the parameter model (DESIGN §10).

- `workbench.widgets.diagram`: ``wb.diagram(skill)``, a sequence, concurrency
  or statechart skill as an SVG statechart (graphviz), with the active states
  highlighted;
- `workbench.widgets.panel`: ``wb.panel(skill, session)``, the ipywidgets panel.

Nothing is imported here: graphviz and ipywidgets load only when asked for.
"""

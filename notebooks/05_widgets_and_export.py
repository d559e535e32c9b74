# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3 (ipykernel)
#     language: python
#     name: python3
# ---

# %% [markdown]
# # 05 — Widgets and export
#
# The notebooks so far edited skills in code. `wb.panel` shows a skill's
# parameters as widgets instead, beside its run controls and its statechart:
# the quick way to tune a skill by hand. What was tuned is then exported as
# XML, to keep or to ship. You will:
#
# 1. open the panel of Listing 6's `my_approach`;
# 2. tune it: a lower start above the part (and an entry the panel refuses),
#    and a slower last move;
# 3. run it from the panel;
# 4. export the refinement, load it in a fresh library, and get the same run.
#
# Run it top to bottom; each cell builds only on the cells above it. Every
# edit below is made through the panel's widgets from code, which is what
# typing into a box and pressing Enter does: try the boxes themselves too.

# %%
import tempfile
from pathlib import Path

import numpy as np
from IPython.display import display

import workbench as wb

# The notebook runs from notebooks/ (JupyterLab, the tests) or from the repository root.
DATA = Path("data") if Path("data/usage.xml").exists() else Path("notebooks/data")
print(DATA / "usage.xml")

# %% [markdown]
# ## 1. The panel
#
# As in notebook 02: the paper's usages on the skill library, a Panda, the
# `tabletop` scene. `wb.panel(skill, session=s)` is a widget: `display`
# shows it (so does a cell's last line).

# %%
lib = wb.load(DATA / "usage.xml", library=True, robot="panda")
s = wb.Session(lib, scene="tabletop")
p = wb.panel(lib["my_approach"], session=s)
display(p)

# %% [markdown]
# What it holds, from the top:
#
# - a row per parameter of `my_approach`: `tool`, `target`, `offsets`. Hover
#   over a box for the parameter's description; `?` beside it says which
#   definition (file:line) gave the value;
# - `skills`, a collapsible group: the sub-skills `above` and `onto`, with
#   rows for their own parameters. Rows shown grey stand for another
#   parameter (`above.offsets` *is* `my_approach.offsets`);
# - the **expert** toggle (top right): the parameters most users leave alone,
#   hidden until it is on;
# - run, step, pause, stop, the events to pause on, and the status line;
# - the statechart of the sequence: `above`, then `onto`.
#
# The panel is always in step with the library. Every row's path:

# %%
paths = p.paths()
print(len(paths), "rows:", paths[:3], "…")

# %% [markdown]
# ## 2. Tuning, and an entry refused
#
# Start the approach 5 cm above the part instead of 10: type it into the
# `offsets` box. A first try with three numbers is refused: the message shows
# at the top of the panel (and in `p.error`), the row is marked red, and the
# parameter keeps its value. The approach's offsets are one per coordinate of
# the pose, six:

# %%
p.field("offsets").value = "0, 0, 0.05"
print(p.error)
print(lib["my_approach"].offsets.value)

# %% [markdown]
# The six numbers are taken. The entry is an ordinary edit of `my_approach`
# (copy-on-write, as in notebook 01), and the message goes:

# %%
p.field("offsets").value = "0, 0, 0.05, 0, 0, 0"
print(lib["my_approach"].offsets.value, repr(p.error))

# %% [markdown]
# The last move, `onto`, goes at up to 0.25 m/s. To come onto the part more
# gently, lower its speed limit: the `max_velocity` of its position
# controller. It is an expert parameter, so its row shows once the toggle is
# on. Its minimum is 0, so a negative speed would be refused like the
# offsets above.

# %%
SPEED = "skills.onto.tasks.tracking_task.controller_assignments.position.controller.max_velocity"
print("row shown:", p.row(SPEED).layout.display != "none")
p.button("expert").value = True
print("row shown:", p.row(SPEED).layout.display != "none")
p.field(SPEED).value = "0.05"
print(lib["my_approach"].skills["onto"].tasks.tracking_task.controller_assignments
      .position.controller.max_velocity.value, repr(p.error))
p.button("expert").value = False

# ## 3. Running from the panel
#
# The **run** button runs the skill in the panel's session. The run goes on
# in the background (the notebook stays free: pause and stop work while it
# runs), so a script waits for it with `p.wait()`. The status line follows
# the run; once it ended, the panel shows its plots, with a time slider.

# %%
p.button("run").click()
tuned = p.wait(60)
print(p.status)
print(tuned.event, f"after {tuned.sim_time:.3f} s, {tuned.cycles} cycles")

# %% [markdown]
# Where the tool ended: on the part (within the monitor's 1 mm), as before
# the tuning: only the way there changed.

# %%
def position(result, frame: str) -> np.ndarray:  # noqa: ANN001 - a RunResult
    """Where `frame` was at the end of the run (world, m)."""
    return np.asarray(result.frames[frame]["pos"])


print("grip_point - component_1:",
      np.round(position(tuned, "grip_point") - position(tuned, "component_1"), 4))

# %% [markdown]
# ## 4. Export, and load it back
#
# `diff()` lists what the clone `my_approach` now states itself: Listing 6's
# values, and the two tunings made in the panel.

# %%
for change in lib["my_approach"].diff():
    print(change)

# %% [markdown]
# The panel's **export** button (at its bottom) writes exactly that as an
# XML file: the file named in the box beside it, or one given here. Only
# what `my_approach` states is written; `approach`, `lin_motion` and the
# rest stay in the library they come from.

# %%
folder = Path(tempfile.mkdtemp())
path = p.export(folder / "my_approach.xml")
print(path.read_text())

# %% [markdown]
# A **fresh** library, with the skill library and that file only (not
# `usage.xml`), and a new session: the same skill, and the same run — the
# same event, after the same number of cycles, every frame where the tuned
# run left it. (The simulation is deterministic: the same inputs give the
# same numbers, exactly.)

# %%
fresh = wb.load(path, library=True, robot="panda")
again = wb.Session(fresh, scene="tabletop").run("my_approach", timeout=30)
print(again.event, f"after {again.sim_time:.3f} s, {again.cycles} cycles")
largest = max(float(np.abs(position(again, f) - position(tuned, f)).max()) for f in tuned.frames)
print("largest difference of a frame's position:", largest, "m")
assert (again.event, again.cycles) == (tuned.event, tuned.cycles)
assert largest <= 1e-9

# %% [markdown]
# ## 5. The panel follows the library
#
# An edit from code, or an undo, shows in the open panel at once:

# %%
lib["my_approach"].offsets = "0, 0, 0.08, 0, 0, 0"
print("edited:", p.field("offsets").value)
lib.undo()
print("undone:", p.field("offsets").value)

# %% [markdown]
# The exported file is in a temporary folder; remove it when done:

# %%
path.unlink()
folder.rmdir()
print(path.exists())

# %% [markdown]
# ## Where next
#
# Any skill has a panel: `wb.panel(lib["peg_in_hole"], session=...)` in the
# `peg_in_hole` scene shows the application's parameters, its statechart with
# the active state lit as it runs, and its force plots (notebook 03) after
# the run.

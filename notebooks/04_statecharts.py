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
# # 04 — Statecharts
#
# A whole application is a skill too: a **statechart** whose states are
# skills (themselves sequences, concurrencies or statecharts), and whose
# transitions are taken on the events those skills raise. This notebook looks
# at the screwdriving application of the paper (Fig. 7) on the UR5e. You will:
#
# 1. draw its statechart with `wb.diagram`;
# 2. run it step by step and watch the active state move through the diagram;
# 3. read the run's timeline: which states were active when, and what ended
#    each;
# 4. change which screws it drives, and run it again.
#
# Run it top to bottom; each cell builds only on the cells above it.

# %%
from IPython.display import display

import workbench as wb
from workbench.execution.plots import plot_timeline, segments

# %% [markdown]
# ## 1. The application
#
# The applications in `skills/applications/` come with the skill library.
# `screwdriving` runs in the `screwdriving` scene: a screwdriver in its
# fixture, and a plate with three screws (`screw_1` … `screw_3`). Its one
# parameter a user sets is `screws`, the screws to drive, in order:

# %%
lib = wb.load(library=True, robot="ur5e")
app = lib["screwdriving"]
print(app.prototype)
print(app.meta["description"].value)
print("screws:", app.screws.value)

# %% [markdown]
# ## 2. The diagram
#
# `wb.diagram(skill)` draws any sequence, concurrency or statechart skill
# (with graphviz). Read it from the initial dot: each state is a box, a
# composite state holds its sub-states (and an initial dot of its own), each
# arrow is labelled with the event that takes it, and the double circles are
# the outcomes, the events the whole skill can end with. Grey arrows are the
# implicit ones: a sequence's chain, and an event that ends its composite.

# %%
chart = wb.diagram(app)
display(chart)

# %% [markdown]
# The states drawn, by their paths (as a run names its active states), and
# how deep they nest:

# %%
print(len(chart.states), "states")
for state in chart.states:
    if state.count("/") <= 1:  # the statechart's own states; their sub-states below them
        print(" ", state)

# %% [markdown]
# ## 3. Watching the active state
#
# `start` builds the application and pauses before its first cycle;
# `resume(timeout=…)` runs it for that much simulated time and pauses again.
# `s.active` names what is active, and `chart.highlight(s.active)` is the
# diagram with those states filled. The cell below runs the whole application
# half a second at a time and redraws the diagram in place after each slice:
# watch the highlighted state move from the pick, through each screw, to
# putting the screwdriver back.

# %%
s = wb.Session(lib, scene="screwdriving")
s.start("screwdriving")
shown = display(chart.highlight(s.active), display_id=True)
visited = []
while True:
    result = s.resume(timeout=0.5)
    if result.status == "ended":
        break
    visited.append(s.active)
    shown.update(chart.highlight(s.active))
print(result.event, f"after {result.sim_time:.2f} s,", len(visited), "pauses")

# %% [markdown]
# (The diagram above shows the last paused moment. Once the run ended,
# nothing is active.) Where some of the pauses fell:

# %%
for path in visited[::6]:
    print(path)

# %% [markdown]
# ## 4. The timeline
#
# The trace of a run records the active path of every control cycle. The
# timeline draws it: a row per active path, a bar for each stretch of time it
# was active, and the event that ended the stretch at its end. The states
# that only decide or switch something (`next_screw`, the screwdriver on and
# off) last one cycle: a tick on their row.

# %%
fig = plot_timeline(result)
fig.set_size_inches(9, 5)
fig.tight_layout()

# %% [markdown]
# The same as text: each stretch, and what ended it (`→` names where the run
# went next). The first few:

# %%
parts = segments(result)
for part in parts[:8]:
    print(f"{part.start:6.3f} – {part.end:6.3f} s  {part.ended_by()}")
print("…", len(parts), "stretches in all")

# %% [markdown]
# The scene's screwdriver says what it did: the screws it drove tight, in
# order.

# %%
print(result.devices["screwdriver"])

# %% [markdown]
# ## 5. Other screws
#
# The statechart does not list the screws in its states: it asks `screws`
# for the next one each time it comes back to its choice. Drive only
# `screw_3` and then `screw_1`, by an ordinary edit:

# %%
app.screws = "screw_3, screw_1"
result = s.run("screwdriving", timeout=60)
print(result.event, f"after {result.sim_time:.2f} s")
print(result.devices["screwdriver"])

# %% [markdown]
# The chart is the same (the edit changed a value, not a state or a
# transition), and the run is shorter: two screws, not three.

# %%
print(wb.diagram(app).svg == chart.svg)
fig = plot_timeline(result)
fig.set_size_inches(9, 4)
fig.tight_layout()

# %% [markdown]
# ## Where next
#
# `05_widgets_and_export` does this kind of tuning with widgets: a panel of
# a skill's parameters, its run controls and its statechart, and the export
# of what was tuned as XML.

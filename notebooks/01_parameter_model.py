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
# # 01 — The parameter model
#
# In the workbench, **everything is a parameter**: a skill, its tool frame, the
# list of its monitors, a monitor's error bounds. A parameter either *is* a
# prototype (defined in XML, like `lin_motion`) or is a **clone** of one (like
# `my_lin_motion`), and a clone holds only what it changes. Everything else it
# reads, live, from its prototype.
#
# This notebook walks through that model with the paper's Listings 1–6, using
# only Python. You will:
#
# 1. load the listings and read values;
# 2. see a reference resolved *through the clone* (late binding);
# 3. edit a clone and a prototype, and see who is affected;
# 4. make a refined skill with `clone()`, and ask `explain()` and `diff()`
#    what it is made of;
# 5. export it to XML, load it back, and undo / redo edits;
# 6. see what the workbench says when something is wrong.
#
# Run it top to bottom; each cell builds only on the cells above it.

# %%
from pathlib import Path
from tempfile import TemporaryDirectory

import workbench as wb

# The notebook runs from notebooks/ (JupyterLab, the tests) or from the repository root.
DATA = Path("data") if Path("data/listings.xml").exists() else Path("notebooks/data")
print(DATA / "listings.xml")

# %% [markdown]
# ## 1. Loading the paper's listings
#
# `data/listings.xml` holds Listings 1–6 of the paper, verbatim, wrapped in one
# `<library>` element. The listings *use* base prototypes they do not define
# (`skill`, `monitor`, `frame`, `cartesian_chain`, …); those live in the
# workbench's `skills/core/` folder, and `wb.load` loads them first, on its own.

# %%
lib = wb.load(DATA / "listings.xml")
print(lib)

# %% [markdown]
# The top-level ids defined by the listings file — the skills of the paper:

# %%
print(lib.ids(DATA / "listings.xml"))

# %% [markdown]
# and a prototype that came along from `skills/core/`, with the place it is
# defined:

# %%
print(lib["skill"].where)

# %% [markdown]
# ## 2. Reading values
#
# `lib["id"]` gives a live parameter. Its children are reached **by attribute**
# (where the id is a valid Python name) or **by item**; `.value` gives plain
# Python values: `str`, `float`, `int`, `bool`, or a list of them (`None` when
# undefined).
#
# Listing 4's `my_lin_motion` sets four values of `lin_motion`:

# %%
my = lib["my_lin_motion"]
print(my.tool.value, my.target.value, my.axes.value, my.offsets.value)

# %% [markdown]
# `axes` is a `string_csv` — written `z` in the XML, read as the list `['z']`.
# A parameter's `repr` tells its type and value:

# %%
print(repr(my.axes))

# %% [markdown]
# Deeper children work the same way. By attribute…

# %%
print(my.monitors.monitor.errors.value)

# %% [markdown]
# …and by item, which always works, even for an id that is not a Python name
# or that clashes with the API (a child named `value` is `p["value"]`):

# %%
print(my["monitors"]["monitor"]["errors"].value)

# %% [markdown]
# Lists are indexed by item id (as above, `monitors["monitor"]`) or by
# position. Listing 6's `approach` is a sequence of two anonymous `lin_motion`
# sub-skills:

# %%
approach = lib["my_approach"]
print(len(approach.skills), approach.skills[0].prototype, approach.skills[1].prototype)

# %% [markdown]
# ## 3. Late binding of references
#
# Listing 3 gives `lin_motion` a monitor whose `coordinates` *refer* to `axes`:
#
# ```xml
# <clone id="monitor" prototype="control_error_monitor">
#   <member id="coordinates" reference_id="axes"/>
# ```
#
# `lin_motion` itself leaves `axes` undefined, so its monitor's coordinates
# read `None` there:

# %%
print(lib["lin_motion"].monitors.monitor.coordinates.value)

# %% [markdown]
# Reached through `my_lin_motion`, the same reference is resolved in *that*
# skill's scope, where `axes` is `z`. The monitor was never copied; the clone
# does not even mention it:

# %%
print(my.monitors.monitor.coordinates.value)

# %% [markdown]
# `explain(path)` shows how a value was found: which definitions were read,
# with their file:line and the prototype that holds them.

# %%
print(my.explain("monitors.monitor.coordinates"))

# %% [markdown]
# ## 4. Editing: copy on write
#
# Assigning to a child edits it. The edit goes into the parameter you reached
# it through — here `my_lin_motion` — as a small *shadow* holding only the new
# value; the prototype `lin_motion` is never touched.

# %%
lib["my_lin_motion"].monitors.monitor.samples = 3
print("my_lin_motion:", my.monitors.monitor.samples.value)
print("lin_motion:   ", lib["lin_motion"].monitors.monitor.samples.value)

# %% [markdown]
# The other way round, a **prototype edit is seen by its clones at once**,
# wherever they did not shadow the value. Tighten `lin_motion`'s error bounds:

# %%
lib["lin_motion"].monitors.monitor.errors = "0.0005, 0.0005, 0.0005, 0.002, 0.002, 0.002"
print(my.monitors.monitor.errors.value)

# %% [markdown]
# `my_lin_motion` shadows `samples`, so it keeps its 3 when the prototype's
# changes; `my_approach`'s sub-skills, clones of `lin_motion` that shadow
# nothing, follow the prototype:

# %%
lib["lin_motion"].monitors.monitor.samples = 20
print("my_lin_motion:       ", my.monitors.monitor.samples.value)
print("my_approach.skills[0]:", approach.skills[0].monitors.monitor.samples.value)

# %% [markdown]
# ## 5. A refined skill in three lines
#
# `clone(id, **edits)` makes a new top-level parameter with this one as its
# prototype, and registers its id in the library like one loaded from XML.
# A lift of 5 cm along `z` from `component_2`:

# %%
lift = lib["lin_motion"].clone("lift", tool="grip_point", target="component_2", axes="z")
lift.offsets = 0.05
print(lift.monitors.monitor.coordinates.value, lift.offsets.value)

# %% [markdown]
# `axes="z"` was given as DSL text and parsed as the XML would be; a Python
# value (`0.05`) is taken as is. The new id is a prototype name like any
# other:

# %%
print("lift" in lib, lib["lift"].prototype)

# %% [markdown]
# ## 6. What does a clone change? `diff()`
#
# `diff()` lists a clone's own edits against what its prototype gives, with
# where each edit was made: an XML file:line, or the Python code that made it
# (in a notebook, the file IPython compiled the cell from, and the line in the
# cell):

# %%
for change in lift.diff():
    print(change)

# %% [markdown]
# The same for `my_lin_motion`: its four values from Listing 4, and the
# `samples` edit made above.

# %%
for change in my.diff():
    print(change)

# %% [markdown]
# ## 7. Back to XML: `to_xml()`, export, load again
#
# `to_xml()` writes a parameter as DSL, and only what it states itself — a
# refined skill is a small file:

# %%
print(lift.to_xml())

# %% [markdown]
# `lib.export(ids)` writes a whole `<library>` file. Saved to a temporary
# folder and loaded into a *fresh* library next to the listings (whose
# `lin_motion` it clones), it reads back the same values:

# %%
with TemporaryDirectory() as tmp:
    path = Path(tmp) / "lift.xml"
    path.write_text(lib.export(["lift"]))
    fresh = wb.load(DATA / "listings.xml", path)
    again = fresh["lift"]
    print(again.tool.value, again.target.value, again.offsets.value,
          again.monitors.monitor.coordinates.value)

# %% [markdown]
# (The fresh library has the listings' own `lin_motion`, without the edits
# made to it in section 4: those live in `lib`, and `lift` did not shadow
# them. Export `lin_motion` too to keep them.)
#
# ## 8. Undo and redo
#
# Every edit made in Python is one step that `lib.undo()` takes back and
# `lib.redo()` replays (both return `False` when there is nothing to do).

# %%
lift.offsets = 0.08
print("edited:", lift.offsets.value)
lib.undo()
print("undone:", lift.offsets.value)
lib.redo()
print("redone:", lift.offsets.value)

# %% [markdown]
# ## 9. When something is wrong
#
# Problems are raised as `wb.WorkbenchError`, with a message saying what is
# wrong and, where there is one, the place. An edit that fails changes
# nothing. `errors` is a list of floats, so `abc` is refused:

# %%
try:
    my.monitors.monitor.errors = "0.001, abc"
except wb.WorkbenchError as err:
    print(err)
print(my.monitors.monitor.errors.value)

# %% [markdown]
# Listing 3 *as printed in the paper* lacks one `</member>`. Loading it names
# the file and line where the XML goes wrong. Loading is all-or-nothing, so
# the library we load into is left as it was:

# %%
before = len(lib)
try:
    lib.load(DATA / "listings_as_printed.xml")
except wb.WorkbenchError as err:
    print(err)
print(len(lib) == before)

# %% [markdown]
# ## Where next
#
# The skills read here still leave the robot open: `robot.chain` in Listing 2
# is resolved only when read, against a robot descriptor
# (`wb.load(..., robot="panda")`). The next notebooks attach a robot and a
# scene, and run these skills.

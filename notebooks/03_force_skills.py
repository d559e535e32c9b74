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
# # 03 — Force skills
#
# Notebook 02 moved the tool to poses. Assembly needs more: to move *until*
# something is touched, to press with a given force, and to let a part find
# its way into a hole. The skill library's force skills do that with the wrist
# force sensor. You will:
#
# 1. run a **guarded approach**: down until contact, and see in a plot the
#    force it measured cross its monitor's threshold;
# 2. **press** on the table with 10 N (`apply_force`) and see the force held;
# 3. run the **peg-in-hole** application with a hole that is not quite where
#    it was taught, watch it in the viewer, and scrub through its forces.
#
# Run it top to bottom; each cell builds only on the cells above it.

# %%
from pathlib import Path

import numpy as np
import pinocchio as pin
from IPython.display import display

import workbench as wb
from workbench.execution.plots import plot_wrench, segments

# The notebook runs from notebooks/ (JupyterLab, the tests) or from the repository root.
DATA = Path("data") if Path("data/force_skills.xml").exists() else Path("notebooks/data")
print(DATA / "force_skills.xml")

# %% [markdown]
# ## 1. Two usages of the force skills
#
# `data/force_skills.xml` holds two small sequences for the `tabletop` scene,
# whose frame `component_2` lies on the table top (z up):
#
# - `touch_table`: 3 cm above `component_2` (a `lin_motion`), then a
#   `guarded_approach` down at 10 mm/s that ends with `succeeded` once the
#   force at the fingers exceeds 5 N;
# - `press_table`: the same, gentler (1 N), then `apply_force` presses with
#   10 N for 2 s while `hold_pose` keeps the rest of the pose.
#
# `guarded_approach` is itself made of three skills running together: `move`
# (a velocity along `axes`), `hold` (every other coordinate kept), and `guard`,
# whose `contact` monitor compares the force with `threshold`:

# %%
lib = wb.load(DATA / "force_skills.xml", library=True, robot="panda")
touch = lib["touch_table"].skills["touch"]
print(touch.prototype, [s.id for s in touch.skills])
print("velocity:", touch.velocity.value, " threshold:", touch.threshold.value, "N")

# %% [markdown]
# ## 2. A guarded approach
#
# Run it in the `tabletop` scene. The trace lists the events: `above` ends
# when the tool is 3 cm over the table, then the guard's monitor ends the
# approach at contact.

# %%
s = wb.Session(lib, scene="tabletop")
result = s.run("touch_table", timeout=15)
print(result.event, f"after {result.sim_time:.2f} s")
for when, skill, event in result.trace.events:
    print(f"{when:6.3f} s  {skill:40s} {event}")

# %% [markdown]
# Each cycle, the trace records what every threshold monitor measured while its
# skill ran (`trace.measured`), and `trace.watches` says what each of them
# compares with what. The `contact` monitor measures `force` (the magnitude
# |f| at the tool) and raises its event once it is greater than 5 N twice in a
# row (`samples` = 2):

# %%
contact = next(w for w in result.trace.watches if w.name == "contact")
print(contact.coordinate, contact.comparison, contact.threshold, "->", contact.event)

measured = np.array([row.get(contact.monitor, np.nan) for row in result.trace.measured])
t = np.asarray(result.trace.time)
above = np.flatnonzero(measured > contact.threshold)
print(f"first above the threshold at t = {t[above[0]]:.3f} s: |f| = {measured[above[0]]:.1f} N")
print(f"largest force of the run: {result.max_wrench['force']:.1f} N")

# %% [markdown]
# The table is stiff and the tool came down at 10 mm/s: the force jumps from
# nothing to its peak within one control cycle (4 ms), there is no gentle
# rise to catch. The monitor wants two samples above the threshold in a row,
# so the approach ends one cycle after the contact. A slower approach touches
# more gently (section 3 comes down at 5 mm/s and stops at 1 N).
#
# `plot_wrench` draws it: the sensor's forces (thin lines), and each threshold
# monitor's measurement (bold) with its threshold dashed in the same colour,
# over the time its skill ran. The bold |f| line stays at 0 while the tool
# moves down, then rises through the dashed 5 N line at contact.

# %%
fig = plot_wrench(result)
fig.set_size_inches(8, 4)
fig.tight_layout()

# %% [markdown]
# ## 3. Pressing with a force
#
# `apply_force` controls the force along `axes` by admittance: the tool moves
# in proportion to the force error, so it pushes until the table pushes back
# with the force asked for. Forces are in the sensor's sign as the tool feels
# them in the target's axes: pressing *down* on a z-up frame is a negative
# `fz`, so 10 N down is `force = -10`.

# %%
result = s.run("press_table", timeout=15)
print(result.event, f"after {result.sim_time:.2f} s")
print(list(dict.fromkeys(result.trace.path)))

# %% [markdown]
# The force task's error is the desired force minus the one measured at the
# tool, along its coordinate `z` (the `axes` it was given). While pressing it
# settles to zero: over the last second the tool presses with 10 N, to a
# fraction of a newton.

# %%
press = result.trace.task_named("press.skills.force.tasks.force_task")
error = result.trace.error("z", press)  # its coordinate: axes = z
t = np.asarray(result.trace.time)
last = t > t[-1] - 1.0
pressed = -10.0 - error[last]  # the force measured: desired - error
print(f"fz over the last second: {pressed.mean():.2f} N (± {pressed.std():.2f} N)")

# %% [markdown]
# In the plot, the sensor's `fz` steps up when the fingers land and then stays
# flat while `apply_force` presses (the sensor's own frame faces the other way
# than the table's, so it reads +10 N). The dashed line is the gentle touch's
# 1 N threshold.

# %%
fig = plot_wrench(result)
fig.set_size_inches(8, 4)
fig.tight_layout()

# %% [markdown]
# ## 4. Peg in hole
#
# The `peg_in_hole` scene has a peg held in the gripper (the tool
# `grip_point` is at its tip) and a block with a hole whose frame `hole` was
# taught. The application `peg_in_hole` (in `skills/applications/`, loaded
# with the library) is a statechart: above the hole, a guarded approach down,
# a search for the hole if the peg met the surface, and a compliant insertion
# that lets the peg find the hole's axis.
#
# Here the block is moved 1 mm sideways (`perturb`): the hole is not where it
# was taught, and the peg lands on its edge. A viewer shows the run.

# %%
v = wb.Viewer()
display(v)

# %%
lib = wb.load(library=True, robot="panda")
s = wb.Session(lib, scene="peg_in_hole", perturb={"hole_block": (0.001, 0.0, 0.0)}, viewer=v)
result = s.run("peg_in_hole", timeout=30)
print(result.event, f"after {result.sim_time:.2f} s")

# %% [markdown]
# What the statechart went through: each stretch of the run with one set of
# active skills, and the event that ended it.

# %%
for part in segments(result):
    print(f"{part.start:6.3f} – {part.end:6.3f} s  {part.path}")
    print(f"{'':19s}ended by {part.ended_by()}")

# %% [markdown]
# How deep the peg went: the tip's height in the hole's frame, taken from the
# simulator's ground truth at the end. The hole frame is where it was taught;
# the block was moved sideways only, so its depth is the depth in the hole.

# %%
def pose(p: dict) -> pin.SE3:
    """A pose from the result's form: {"pos": [x, y, z], "quat": [w, x, y, z]}."""
    w, x, y, z = p["quat"]
    return pin.SE3(pin.Quaternion(w, x, y, z).toRotationMatrix(), np.asarray(p["pos"]))


tip = (pose(result.frames["hole"]).inverse() * pose(result.frames["grip_point"])).translation
print(f"tip below the hole's entry: {-tip[2] * 1000:.1f} mm")

# %% [markdown]
# The forces of the whole run against every threshold the monitors held:
# the contact at the surface, and (in the third panel) the heights at which
# the search and the insertion end.

# %%
fig = plot_wrench(result)
fig.set_size_inches(9, 6)
fig.tight_layout()

# %% [markdown]
# ## 5. Scrubbing the run
#
# `wb.widgets.scrubber` puts a time slider over a finished run: moving it
# moves a cursor over the plots (forces, task errors, joint velocities, the
# timeline of active skills), shows the priority stack of that control cycle,
# and puts the robot in the viewer where it was at that time. Drag the slider
# back to the contact and look at the viewer.

# %%
scrub = wb.widgets.scrubber(result, viewer=v)
display(scrub)

# %% [markdown]
# The slider can be moved from code too: to the moment the monitor that
# watches the force (|f| against its threshold) raised its event, the peg's
# first contact with the surface.

# %%
guard = next(w for w in result.trace.watches if w.coordinate == "force")
contact_time = next(when for when, skill, event in result.trace.events
                    if skill == guard.skill and event == guard.event)
scrub.slider.value = contact_time
print(guard.monitor, guard.comparison, guard.threshold)
print(scrub.status.value)

# %% [markdown]
# Close the viewer when done (ending the kernel closes it too).

# %%
v.close()
print(v)

# %% [markdown]
# ## Where next
#
# `04_statecharts` looks at a larger statechart, the screwdriving
# application: its diagram, and which state is active as it runs.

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
# # 02 — Running skills
#
# Notebook 01 read and edited skills without ever moving a robot. Here the
# same skills run on a simulated robot (MuJoCo) in a scene with parts on a
# table. You will:
#
# 1. load the paper's usages of `lin_motion` and `approach` on the skill
#    library, with a robot;
# 2. open a **session** — one robot in one scene — with a 3D **viewer**
#    beside it, and run a skill;
# 3. read the result: the event it ended with, the time it took, where the
#    tool ended up, and a plot of the run;
# 4. run a sequence and see its sub-skills' events in the trace;
# 5. go step by step: pause on an event, edit a skill while paused, resume;
# 6. change a value for one run only (`overrides`);
# 7. push the robot while it holds a pose;
# 8. run the same XML on another robot;
# 9. look inside one control cycle: the priority stack's report;
# 10. replay a recorded run in the viewer, and save it as one HTML file.
#
# Run it top to bottom; each cell builds only on the cells above it.

# %%
import tempfile
from pathlib import Path

import numpy as np
import pinocchio as pin
from IPython.display import display

import workbench as wb

# The notebook runs from notebooks/ (JupyterLab, the tests) or from the repository root.
DATA = Path("data") if Path("data/usage.xml").exists() else Path("notebooks/data")
print(DATA / "usage.xml")

# %% [markdown]
# The run lengths, in seconds of *simulated* time (a run that has not ended
# by then stops and says so), and the push test's size. A test may shrink
# them.

# %%
TIMEOUT = 10.0        # s of robot time for one lin_motion
APPROACH_TIMEOUT = 20.0
PUSH_FORCE = 20.0     # N, sideways on the hand
PUSH_DURATION = 1.0   # s
HOLD_CYCLES = 500     # control cycles watched while pushed (250 Hz: 2 s)

# %% [markdown]
# ## 1. The skills and the robot
#
# `data/usage.xml` holds the paper's Listing 4 (`my_lin_motion`) and Listing 6
# (`my_approach`), verbatim. They are *usages*: they set a tool, a target and
# offsets, and leave everything else to the prototypes `lin_motion` and
# `approach`. `library=True` loads the workbench's skill library
# (`skills/library/`) that defines those; `robot="panda"` binds the global
# `robot` — its kinematic chain, base and flange — that the skills refer to.

# %%
lib = wb.load(DATA / "usage.xml", library=True, robot="panda")
print(lib)
print(lib["robot"]["name"].value, lib["my_lin_motion"].prototype, lib["my_approach"].prototype)

# %% [markdown]
# ## 2. A session, and a viewer
#
# A `Session` is one robot in one scene. The `tabletop` scene has two parts,
# `component_1` and `component_2`, whose frames the skills name as targets;
# `grip_point` is the frame between the gripper's fingers.
#
# First a **viewer**: a 3D view (meshcat) that runs in your browser. It shows
# up as this cell's output; the link under it opens it in a tab of its own.
# Its server listens on this machine only (127.0.0.1).

# %%
v = wb.Viewer()
display(v)

# %% [markdown]
# Give the viewer to the session, and it draws the robot, the parts on the
# table and the taught frames (`component_1`, `grip_point`, …) at once.
# From now on, every run of this session moves the robot in the viewer as it
# runs. Open it in a browser tab beside the notebook (the link under it) to
# watch while you go on, or scroll back up to it after a run.

# %%
s = wb.Session(lib, scene="tabletop", viewer=v)
print(s)

# %% [markdown]
# ## 3. Run a skill, read the result
#
# `run` starts the skill and steps the control loop (250 Hz) until the skill
# ends with an event, or the timeout. It runs faster than real time: the
# viewer shows a few snapshots of it, at most 30 a second. (To watch the
# robot at its real speed, make the session with `realtime=True`; section 10
# replays a run at its own pace instead.)

# %%
result = s.run("my_lin_motion", timeout=TIMEOUT)
print(result)

# %% [markdown]
# The parts of the result that matter first: the event the skill ended with
# (`None` had it timed out), and how long it took, in simulated time and in
# control cycles.

# %%
print("event:   ", result.event)
print("sim time:", round(result.sim_time, 3), "s")
print("cycles:  ", result.cycles)

# %% [markdown]
# `result.frames` is the simulator's ground truth at the end: the world pose
# (`pos`, `quat` as w, x, y, z) of every frame of the scene. Listing 4 asked
# for the tool 0.1 m above `component_1` along its `z`, and said nothing about
# `x`, `y` or the orientation. The tool's pose *relative to the part* shows
# both: `z` is 0.1 (within the monitor's 1 mm), `x` and `y` are wherever the
# robot happened to be.

# %%
def pose(p: dict) -> pin.SE3:
    """A pose from the result's form: {"pos": [x, y, z], "quat": [w, x, y, z]}."""
    w, x, y, z = p["quat"]
    return pin.SE3(pin.Quaternion(w, x, y, z).toRotationMatrix(), np.asarray(p["pos"]))


def tool_in_part(frames: dict) -> np.ndarray:
    """grip_point's position in component_1's frame (m)."""
    return (pose(frames["component_1"]).inverse() * pose(frames["grip_point"])).translation


print("tool in component_1:", np.round(tool_in_part(result.frames), 4))
print(f"height above the part: {tool_in_part(result.frames)[2]:.4f} m")

# %% [markdown]
# `plot` draws the run: the task error of the chosen coordinates, the force at
# the wrist sensor, and the commanded joint velocities, with the events
# marked. The `z` error falls from its start to zero as the controller
# (gain 5, at most 0.25 m/s) brings the tool in.

# %%
fig = result.plot(["z"])
fig.set_size_inches(6, 4)
fig.tight_layout()

# %% [markdown]
# Where the wall-clock time went, per part of the control cycle (robot and
# physics, evaluating the skills, coordination, the solver), and how much
# faster than real time the run was:

# %%
print({part: round(t, 3) for part, t in s.runner.timing.items()})
print(f"{result.realtime_factor:.1f}x real time")

# %% [markdown]
# ## 4. A sequence and its events
#
# Listing 6's `approach` is a `sequence_skill` of two `lin_motion`s: `above`
# goes to the offsets (here 0.1 m above the part), then `onto` goes onto the
# part. Each sub-skill's monitor raises `succeeded`; the first starts the
# second, the second ends the sequence.

# %%
result = s.run("my_approach", timeout=APPROACH_TIMEOUT)
print(result.event, round(result.sim_time, 3))

# %% [markdown]
# `result.trace.events` lists every event raised, as (time, skill, event);
# the skill is named by its parameter path, `my_approach.skills.above`:

# %%
for when, skill, event in result.trace.events:
    print(f"{when:6.3f} s  {skill:28s} {event}")

# %% [markdown]
# and the tool ended on the part:

# %%
print("tool in component_1:", np.round(tool_in_part(result.frames), 4))

# %% [markdown]
# The trace also records, per cycle, which skill was active (`trace.path`),
# the joints, the task errors… Active skills are named by their place in the
# running tree, `my_approach/above`. The paths the run went through:

# %%
print(list(dict.fromkeys(result.trace.path)))

# %% [markdown]
# ## 5. Step by step: a breakpoint, an edit while paused
#
# `start` builds the skill and pauses before its first cycle. With
# `breakpoints=["succeeded"]`, `resume` runs until any skill raises
# `succeeded` — here, the first sub-skill. `s.active` tells which skill is
# running.

# %%
s.start("my_approach", breakpoints=["succeeded"])
print("before:", s.active)

# %%
paused = s.resume(timeout=APPROACH_TIMEOUT)
print("paused on:", s.paused_on, "at", round(paused.sim_time, 3), "s")
print("active:   ", s.active)

# %% [markdown]
# The run has not ended (`paused.event` is `None`, `paused.status` is
# `"paused"`): `above` is done and `onto` is running, stopped between two
# cycles. `onto` leaves its `offsets` undefined, so it aims at the part itself.
# Give it an offset of 2 cm above the part instead — an ordinary edit, as in
# notebook 01:

# %%
onto = lib["my_approach"].skills["onto"]
print("before:", onto.offsets.value)
onto.offsets = "0, 0, 0.02, 0, 0, 0"
print("after: ", onto.offsets.value)

# %% [markdown]
# On `resume`, the running skills re-read their parameters, so the edit takes
# effect mid-run. The approach now ends 2 cm above the part:

# %%
result = s.resume(timeout=APPROACH_TIMEOUT)
print(result.event, round(result.sim_time, 3))
print(f"ending height: {tool_in_part(result.frames)[2]:.4f} m")

# %% [markdown]
# The edit stays in the library (undo it with `lib.undo()`, as in notebook
# 01). `step(n)` runs exactly `n` cycles, for finer control than `resume`.
#
# ## 6. Overrides: a change for one run only
#
# To try a value without editing the library, pass `overrides` — a dict of
# `"skill.path": value` — to `run`. This run of `my_lin_motion` stops 5 cm
# above the part:

# %%
result = s.run("my_lin_motion", timeout=TIMEOUT, overrides={"my_lin_motion.offsets": 0.05})
print(result.event, f"height: {tool_in_part(result.frames)[2]:.4f} m")

# %% [markdown]
# and afterwards the library is as it was:

# %%
print(lib["my_lin_motion"].offsets.value)

# %% [markdown]
# ## 7. Holding a pose while pushed
#
# `hold_pose` keeps the tool where it was when the skill started (a script
# saves that pose as a temporary frame, and a stiff six-axis task tracks it).
# It never ends on its own. Make a usage of it with the tool `grip_point`:

# %%
lib["hold_pose"].clone("hold_grip", tool="grip_point")
s.start("hold_grip")
start = np.asarray(s.robot.truth_frames()["grip_point"][0])
s.step(25)
print(s.active)

# %% [markdown]
# The simulator can push a body: `apply_wrench` applies a force (N, world
# frame) at the body's centre of mass for a while. Push the hand sideways
# with 20 N for one second, and watch the tool's deviation from where it
# started, every cycle:

# %%
s.robot.apply_wrench("panda_hand", force=(0.0, PUSH_FORCE, 0.0), duration=PUSH_DURATION)
worst = 0.0
for _ in range(HOLD_CYCLES):
    s.step()
    now = np.asarray(s.robot.truth_frames()["grip_point"][0])
    worst = max(worst, float(np.linalg.norm(now - start)))
held = s.stop()
print(f"largest deviation: {worst * 1000:.2f} mm")

# %% [markdown]
# The push was really felt at the wrist sensor (the trace holds the tared
# force of every cycle), and `stop` let the script remove its temporary frame:

# %%
force = np.linalg.norm(np.asarray(held.trace.wrench)[:, :3], axis=1)
print(f"peak force at the sensor: {force.max():.1f} N")
print("hold_temp_frame" in s.tree)

# %% [markdown]
# ## 8. The same XML on another robot
#
# Nothing in `usage.xml` names the Panda: the skills reach the robot through
# the global `robot`. Load the same file with `robot="ur5e"` and run it in
# the same scene:

# %%
lib_ur = wb.load(DATA / "usage.xml", library=True, robot="ur5e")
s_ur = wb.Session(lib_ur, scene="tabletop")
result_ur = s_ur.run("my_lin_motion", timeout=TIMEOUT)
print(s_ur, result_ur.event)
print(f"height above the part: {tool_in_part(result_ur.frames)[2]:.4f} m")

# %% [markdown]
# ## 9. Inside one cycle: the priority stack
#
# Each cycle, the active skills' tasks are stacked by priority and solved
# for the joint velocities. `trace.levels(i)` is the report of cycle `i`: per
# level, its tasks, the number of rows (coordinates) it controls, the rank it
# got in what the levels above left free, the residual, and whether it was
# sacrificed. Halfway through the UR5e's `my_lin_motion`:

# %%
i = len(result_ur.trace) // 2
print(f"cycle {i}, t = {result_ur.trace.time[i]:.3f} s, {result_ur.trace.path[i]}")
for level in result_ur.trace.levels(i):
    print(level)

# %% [markdown]
# One level, one row: `my_lin_motion` controls only `z`, so the solver meets
# it exactly (rank 1, residual ~0) and leaves the other five directions of
# the tool free. `hold_grip` controls all six, in one level:

# %%
for level in held.trace.levels(len(held.trace) // 2):
    print(level)

# %% [markdown]
# ## 10. Replay and share a run
#
# Every result records its run for the viewer (about 30 snapshots a second of
# simulated time): the robot, the active skill, the wrench, the kinematic
# loops. Which taught frames the viewer draws is up to you: `"active"` (the
# default: those the running skills use), `"all"`, or a list of names. Keep
# just the part and the tool:

# %%
v.frames = ["component_1", "grip_point"]
print(v.frames)

# %% [markdown]
# Run the approach once more and replay it: the viewer plays the run at its
# real speed. Its controls (*Open Controls*, top right of the viewer) hold an
# *Animations* folder: play, pause, and a time scrubber to go back and forth
# through the run.

# %%
result = s.run("my_approach", timeout=APPROACH_TIMEOUT)
result.replay(v)
print(result.event, round(result.sim_time, 3))

# %% [markdown]
# `save_html` writes the replay as one self-contained HTML file: the viewer
# and the recorded run inside, nothing fetched from the network. Open it in
# any browser, or send it to someone. (Here it goes to a temporary folder,
# removed right after.)

# %%
with tempfile.TemporaryDirectory() as tmp:
    out = result.save_html(Path(tmp) / "my_approach.html")
    print(out.name, f"{out.stat().st_size / 1e6:.1f} MB")

# %% [markdown]
# Close the viewer when you are done: its server stops and its port is
# freed. (Ending the kernel closes it too.)

# %%
v.close()
print(v)

# %% [markdown]
# ## Where next
#
# The skill library (`skills/library/`) has more to run the same way: force
# and guarded motions, gripper and I/O skills, and the coordination skills
# (`sequence_skill`, `concurrency_skill`, `statechart_skill`, DESIGN §7) that
# compose them into applications for the other scenes (`peg_in_hole`,
# `top_hat_rail`, `screwdriving`).

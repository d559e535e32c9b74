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
# # 06 — Sweeps: how often does it work?
#
# One run that succeeds says little about an assembly skill: the next
# workpiece is never exactly where the last one was. A **sweep** runs the
# skill many times, each time with the world a little different, and counts.
# You will:
#
# 1. run `peg_in_hole` 100 times with the hole displaced by normal noise of
#    σ = 0.5 mm (in x, y and z), on all the cores of this machine;
# 2. read the table (one row a run), its summary (the success rate with a
#    95 % interval) and its plots;
# 3. find where the skill breaks: more noise, and two search radii compared
#    on the same draws;
# 4. save the table, and see how the same sweep runs on a cluster.
#
# Run it top to bottom. The one parameter a test may shrink is below.

# %%
import os
import tempfile
from pathlib import Path

import pandas as pd

import workbench as wb
from workbench.sim.scene import bodies
from workbench.sweeps import SweepResult

# How many runs each study makes: 100 here; the notebook tests set
# WORKBENCH_SWEEP_RUNS to a few, to keep the test suite short.
RUNS = int(os.environ.get("WORKBENCH_SWEEP_RUNS", "100"))
pd.set_option("display.width", 120)
print(RUNS, "runs")

# %% [markdown]
# ## 1. The skill and the body to move
#
# `peg_in_hole` (notebook 03) puts the held peg above the *taught* hole, comes
# down until it touches, searches along a spiral if it met the block's
# surface, and pushes the peg in. The taught frame `hole` stays where it was
# taught; what a perturbation moves is a **body** of the scene, the real
# workpiece. The scene's bodies:

# %%
print(bodies("peg_in_hole"))
lib = wb.load(library=True, robot="panda")
peg = lib["peg_in_hole"]
print("search radius:", peg.search_radius.value, "m")

# %% [markdown]
# The hole is cut into `hole_block` (its origin is the hole's entry centre).
# `perturb={"hole_block": (sx, sy, sz)}` displaces it in every run by a
# normal draw with those standard deviations (m).
#
# ## 2. The study
#
# `wb.sweep` checks everything first (the skill, the bodies, every value a
# run will get), draws each run's displacement from the seed, and runs the
# runs on a pool of processes, one per core, with a progress bar. The same
# seed gives the same table, whatever runs it and in which order.

# %%
study = wb.sweep(peg, scene="peg_in_hole", perturb={"hole_block": (0.0005, 0.0005, 0.0005)},
                 runs=RUNS, seed=0, timeout=20)

# %% [markdown]
# One row a run: what was drawn (`hole_block.dx` … in m), how it ended
# (`status`, `event`, `succeeded`), how long it took (`sim_time`, seconds of
# robot time), the peak contact force, and where the peg really ended: `peg in
# hole_block.x/.y/.z` is the peg's tip in the (displaced) block's frame, read
# from the simulation's ground truth, not from what the controller believed.

# %%
columns = ["run", "hole_block.dx", "hole_block.dy", "hole_block.dz", "event", "sim_time",
           "peak_force", "peg in hole_block.x", "peg in hole_block.y", "peg in hole_block.z"]
study.table[columns].head()

# %% [markdown]
# The summary: how many succeeded, with a 95 % **Wilson** interval — with a
# finite number of runs the rate itself is only an estimate, and the
# interval says how far off it may be (100 successes out of 100 still only
# say "at least 96 %"). Then the events counted, and percentiles of the
# duration (of the runs that succeeded) and of the peak force (of all runs).

# %%
summary = study.summary()
print(summary)

# %% [markdown]
# The plots: how each run ended over the drawn sideways displacement; how far
# the peg ended off the hole's axis (the fit leaves 0.25 mm a side, so a peg
# in the hole is within about 0.35 mm of it) and how long each run took,
# against how far the hole was moved — the search takes longer the farther it
# has to go —; and the peak forces.

# %%
fig = study.plot()

# %% [markdown]
# The succeeded runs put the peg at least 20 mm into the real hole, wherever
# it was:

# %%
ok = study.table[study.table["succeeded"]]
depth = -ok["peg in hole_block.z"].max() * 1e3
off = ok[["peg in hole_block.x", "peg in hole_block.y"]].abs().max().max() * 1e3
print(f"depth in the hole: {depth:.1f} mm at least; off its axis: {off:.2f} mm at most")

# %% [markdown]
# ## 3. Where does it break?
#
# The search looks `search_radius` (2 mm) around where the peg met the
# surface. With three times the noise sideways, some holes are farther than
# that. `parameters` takes a **grid** (a list of values to try) or a
# distribution (`workbench.sweeps.Normal`, `Uniform`, `Choice`), by the
# skill's parameter path. Every grid point is tried on the *same* draws (run
# r of each point has the same displacement), so the difference between the
# two radii below is the radius's, not luck's.

# %%
wider = wb.sweep(peg, scene="peg_in_hole", perturb={"hole_block": (0.0015, 0.0015, 0.0)},
                 parameters={"search_radius": [0.002, 0.004]}, runs=max(RUNS // 4, 2),
                 seed=1, timeout=30)
print(wider.summary())

# %% [markdown]
# The failures are `hole_not_found`: the spiral ended without the peg
# dropping in. `cause` names the skill that raised the final event, and
# `message` the monitor and its parameter's file:line:

# %%
failed = wider.table[~wider.table["succeeded"]]
print(failed[["run", "search_radius", "event", "cause"]].to_string(index=False))
print(failed["message"].iloc[0] if len(failed) else "no run failed")

# %%
fig = wider.plot()

# %% [markdown]
# ## 4. Keep it, and run it elsewhere
#
# `save` writes the table as Parquet (with how it was made: the skill, scene,
# seed, grids), which pandas, polars or DuckDB read as they are;
# `SweepResult.load` reads it back.

# %%
path = study.save(Path(tempfile.gettempdir()) / "sweep_peg_in_hole.parquet")
back = SweepResult.load(path)
print(path, len(back.table), "runs, seed", back.table.attrs["seed"])

# %% [markdown]
# A sweep's runs are independent, so they scale past one machine. Give
# `executor=` any `concurrent.futures.Executor`, or a `dask.distributed`
# client connected to a cluster — the same code runs, and the same seed
# gives the same table:
#
# ```python
# from distributed import Client
# client = Client("tcp://scheduler:8786")       # workers with this repository installed
# result = wb.sweep(peg, scene="peg_in_hole", perturb={"hole_block": (0.0005,) * 3},
#                   runs=10_000, seed=0, executor=client)
# ```
#
# From the command line, the same study (`--scheduler ADDRESS` for a cluster):
#
# ```sh
# workbench sweep skills/applications/peg_in_hole.xml --scene peg_in_hole --runs 100 \
#     --perturb-sigma hole_block=0.0005,0.0005,0.0005 -o sweep.parquet
# ```

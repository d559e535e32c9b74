"""`wb.sweep`: run a skill many times under drawn parameters and displacements.

>>> import workbench as wb
>>> from workbench.sweeps import Uniform
>>> result = wb.sweep("skills/applications/peg_in_hole.xml", scene="peg_in_hole",
...                   parameters={"search_radius": [0.002, 0.003]},
...                   perturb={"hole_block": (0.0005, 0.0005, 0.0)}, runs=50, seed=1)
...                                                                   # doctest: +SKIP
>>> result.summary(); result.plot(); result.save("sweep.parquet")   # doctest: +SKIP

Everything is checked in the calling process before any run starts (the
skill, each parameter path and every value a run will get, the scene's
bodies, the rate and timeout): a mistake is a `WorkbenchError` at the
caller's line. The draws are made there too (`workbench.sweeps.draws`), so a
table depends on the seed only. The runs go to a
`concurrent.futures.Executor`, one task a run (`workbench.sweeps.runner`):
by default a local process pool (spawned workers, not forked: MuJoCo and
threads), or the executor given -- any Executor, or a
``dask.distributed.Client`` whose ``get_executor()`` is used: the same code
path, nothing in between. A progress bar (tqdm; a widget in a notebook)
counts the runs as they finish.
"""

from __future__ import annotations

import math
import multiprocessing
import os
from concurrent.futures import Executor, Future, ProcessPoolExecutor, as_completed
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..caller import caller_place
from ..errors import WorkbenchError
from ..model import Library, Parameter
from .draws import check_sigma, grid_points, is_distribution, is_grid, plan
from .runner import ERROR, LibrarySource, RunTask, run_one

if TYPE_CHECKING:
    from .table import SweepResult


def sweep(skill: str | Path | Parameter, scene: str = "tabletop",
          parameters: dict[str, Any] | None = None, perturb: dict[str, Any] | None = None,
          runs: int = 20, seed: int = 0, executor: Any = None, robot: str | None = None,
          rate: float = 250.0, timeout: float = 30.0, workers: int | None = None,
          progress: bool = True) -> SweepResult:
    """Run `skill` `runs` times at every grid point and return the table of outcomes.

    Args:
        skill: a skill (``lib["peg_in_hole"]``: its library comes along, edits
            made in Python too), an application file (its last skill, loaded on
            the skill library), or a skill's id in the skill library.
        scene: the scene the runs are in.
        parameters: ``{path: grid or distribution}``; a path is the skill's
            (``"search_radius"``) or the library's (``"peg_in_hole.search_radius"``);
            a list is a grid (every combination of the grids is tried `runs`
            times), a `workbench.sweeps.draws` distribution is drawn for every
            run, anything else is a fixed value.
        perturb: ``{body: (sx, sy, sz)}`` normal displacements (standard
            deviations, m) of the scene's bodies, or a distribution of 3-vectors.
        runs: runs at each grid point.
        seed: the draws' seed: the same seed, the same table, whatever the executor.
        executor: a `concurrent.futures.Executor` or a ``dask.distributed.Client``;
            None: a local process pool of `workers` processes (default: the cores).
        robot: for a file or an id, the robot to load (default ``panda``); for a
            skill, its library's robot (a different one is an error).
        rate, timeout: each run's control rate (Hz) and timeout (s simulated).
        progress: show a progress bar.
    """
    where = caller_place()
    lib, view = _skill(skill, robot, where)
    parameters = dict(parameters or {})
    perturb = dict(perturb or {})
    _check_numbers(runs, seed, rate, timeout, workers, where)
    overrides = {key: _path(lib, view, key, where) for key in parameters}
    for key, path in overrides.items():
        first = next(k for k, p in overrides.items() if p == path)
        if first != key:
            raise WorkbenchError(f"parameters: '{first}' and '{key}' are the same parameter "
                                 f"({path})", where)
        if is_grid(parameters[key]) and not len(parameters[key]):
            raise WorkbenchError(f"parameters: '{key}' has an empty grid: give the values to "
                                 "try", where)
    _check_perturb(scene, perturb, where)
    try:
        draws = plan(parameters, perturb, runs, seed)
    except WorkbenchError as err:
        raise WorkbenchError(err.message, where) from None
    tasks = []
    source = LibrarySource.of(lib)
    checked: set[str] = set()
    for d in draws:
        edits = {overrides[k]: v for k, v in d.values.items()}
        key = repr(sorted(edits.items()))
        if key not in checked:  # every value a run gets, accepted before any run starts
            checked.add(key)
            try:
                with lib.temporary(edits):
                    pass
            except WorkbenchError as err:
                raise WorkbenchError(f"run {d.run}: {err.message}", where) from None
        tasks.append(RunTask(d.run, source, view.path, scene, float(rate), float(timeout),
                             edits, d.perturb))
    meta = {"skill": view.path, "scene": scene, "robot": str(lib["robot"]["name"].value),
            "seed": seed, "runs": runs, "rate": float(rate), "timeout": float(timeout),
            "parameters": list(parameters),
            "grid": [k for k, v in parameters.items()
                     if is_grid(v) and len(grid_points({k: v})) > 1],
            "drawn": [k for k, v in parameters.items() if is_distribution(v)],
            "perturb": list(perturb),
            "distributions": {k: repr(v) for k, v in {**parameters, **perturb}.items()
                              if is_distribution(v) or k in perturb}}
    rows = _execute(tasks, executor, workers, progress, str(view.id))
    from .table import SweepResult, build_table  # pandas: not in the workers

    return SweepResult(build_table(draws, rows, meta))


def _skill(skill: str | Path | Parameter, robot: str | None, where: str | None
           ) -> tuple[Library, Parameter]:
    from .. import load

    if isinstance(skill, Parameter):
        lib = skill.library
        if "robot" not in lib:
            raise WorkbenchError("the skill's library defines no 'robot': load one with "
                                 f"wb.load(..., robot='{robot or 'panda'}')", where)
        name = str(lib["robot"]["name"].value)
        if robot is not None and robot != name:
            raise WorkbenchError(f"the library's robot is '{name}': the robot comes with "
                                 f"the library, load it with wb.load(..., robot='{robot}')",
                                 where)
        view = skill
    elif isinstance(skill, str | Path) and (str(skill).endswith(".xml") or Path(skill).exists()):
        lib = load(skill, library=True, robot=robot or "panda")
        skills = [i for i in lib.ids(skill) if lib[i].is_a("skill")]
        if not skills:
            raise WorkbenchError(f"{skill} defines no top-level skill", where)
        view = lib[skills[-1]]
    elif isinstance(skill, str):
        lib = load(library=True, robot=robot or "panda")
        if skill not in lib:
            raise WorkbenchError(f"unknown skill '{skill}'{lib.definitions.did_you_mean(skill)}",
                                 where)
        view = lib[skill]
    else:
        raise WorkbenchError(f"sweep() takes a skill (lib[name]), a file or a skill's id, "
                             f"not {skill!r}", where)
    if not view.is_a("skill"):
        raise WorkbenchError(f"'{view.path}' is a {view.prototype}, not a skill", where)
    return lib, view


def _check_numbers(runs: int, seed: int, rate: float, timeout: float, workers: int | None,
                   where: str | None) -> None:
    from ..sim.world import check_rate

    def whole(value: object) -> bool:
        return isinstance(value, int) and not isinstance(value, bool)

    if not whole(runs) or runs < 1:
        raise WorkbenchError(f"runs={runs!r}: give a whole number of runs, 1 or more", where)
    if not whole(seed) or seed < 0:
        raise WorkbenchError(f"seed={seed!r}: a seed is a whole number, 0 or more", where)
    if workers is not None and (not whole(workers) or workers < 1):
        raise WorkbenchError(f"workers={workers!r}: give a whole number, 1 or more", where)
    if not (isinstance(timeout, int | float) and not isinstance(timeout, bool)
            and math.isfinite(timeout) and timeout > 0):
        raise WorkbenchError(f"timeout={timeout!r}: must be a positive number of seconds",
                             where)
    try:
        check_rate(rate)
    except WorkbenchError as err:
        raise WorkbenchError(err.message, where) from None


def _path(lib: Library, view: Parameter, key: str, where: str | None) -> str:
    """The library path of a parameter given as the skill's (first) or the library's."""
    if not isinstance(key, str):
        raise WorkbenchError(f"parameters: a key is a parameter's path, not {key!r}", where)
    try:
        return str(lib[f"{view.path}.{key}"].path)
    except WorkbenchError as relative:
        try:
            return str(lib[key].path)
        except WorkbenchError:
            raise WorkbenchError(f"parameters: '{key}': {relative.message}", where) from None


def _check_perturb(scene: str, perturb: dict[str, Any], where: str | None) -> None:
    from ..sim.scene import check_bodies, list_scenes

    if scene not in list_scenes():
        raise WorkbenchError(f"unknown scene '{scene}' (scenes: {', '.join(list_scenes())})",
                             where)
    check_bodies(scene, perturb, "perturb", where)
    for body, spec in perturb.items():
        try:
            check_sigma(body, spec)
        except WorkbenchError as err:
            raise WorkbenchError(err.message, where) from None


def _execute(tasks: list[RunTask], executor: Any, workers: int | None, progress: bool,
             label: str) -> list[dict[str, Any]]:
    if executor is None:
        context = multiprocessing.get_context("spawn")  # not fork: MuJoCo, threads
        count = min(workers or os.cpu_count() or 1, len(tasks))
        with ProcessPoolExecutor(max_workers=count, mp_context=context) as pool:
            return _collect(pool, tasks, progress, label)
    if not isinstance(executor, Executor) and hasattr(executor, "get_executor"):
        executor = executor.get_executor()  # a dask.distributed Client
    if not isinstance(executor, Executor):
        raise WorkbenchError(f"executor={executor!r}: give a concurrent.futures.Executor or a "
                             "dask.distributed.Client", caller_place())
    return _collect(executor, tasks, progress, label)


def _collect(executor: Executor, tasks: list[RunTask], progress: bool, label: str
             ) -> list[dict[str, Any]]:
    from tqdm.auto import tqdm

    futures: dict[Future[dict[str, Any]], int] = {executor.submit(run_one, t): t.index
                                                   for t in tasks}
    rows: list[dict[str, Any]] = []
    try:
        with tqdm(total=len(tasks), desc=label, unit="run", disable=not progress) as bar:
            for future in as_completed(futures):
                try:
                    rows.append(future.result())
                except Exception as err:  # noqa: BLE001 - the worker itself failed (it died)
                    rows.append({"run": futures[future], "status": ERROR,
                                 "message": f"the worker failed: {type(err).__name__}: {err}"})
                bar.update()
    except BaseException:  # Ctrl-C: what has not started does not start
        for future in futures:
            future.cancel()
        raise
    return rows

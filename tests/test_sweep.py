"""wb.sweep runs peg_in_hole many times under drawn hole displacements and search radii:
on the local process pool and on a real dask.distributed LocalCluster (127.0.0.1, two
workers) it gives the same table for the same seed; each row says how the run ended
and where the peg really is; mistakes are errors before any run, a run that raises is
a row. `workbench sweep` writes the table."""

from __future__ import annotations

import json
from collections.abc import Iterator
from concurrent.futures import Future, ThreadPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import psutil
import pytest
from distributed import Client, LocalCluster

import workbench as wb
from workbench.cli import main
from workbench.sweeps import SweepResult, wilson
from workbench.sweeps.draws import plan
from workbench.sweeps.runner import LibrarySource

# 2 runs at each of two search radii, the hole displaced by about a millimetre: the
# 0.5 mm search misses holes the 2 mm search finds (seed 4: two of each)
KW: dict[str, Any] = dict(scene="peg_in_hole", parameters={"search_radius": [0.0005, 0.002]},
                          perturb={"hole_block": (0.001, 0.001, 0.0)}, runs=2, seed=4,
                          progress=False)
PEG = "skills/applications/peg_in_hole.xml"
# the scheduler's HTTP server (no dashboard) moves to a free port when 8787 is taken
pytestmark = pytest.mark.filterwarnings("ignore:Port 8787 is already in use")


@pytest.fixture(scope="module")
def lib() -> wb.Library:
    return wb.load(library=True, robot="panda")


@pytest.fixture(scope="module")
def pooled(lib: wb.Library) -> SweepResult:
    """The sweep on the default executor: a local process pool (two workers)."""
    return wb.sweep(lib["peg_in_hole"], workers=2, **KW)


@pytest.fixture(scope="module")
def cluster() -> Iterator[LocalCluster]:
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as c:
        yield c


class CountingExecutor(ThreadPoolExecutor):
    """A thread pool that counts what it was given to run."""

    submitted = 0

    def submit(self, fn: Any, /, *args: Any, **kwargs: Any) -> Future[Any]:
        self.submitted += 1
        return super().submit(fn, *args, **kwargs)


def without_wall_time(table: pd.DataFrame) -> pd.DataFrame:
    return table.drop(columns="wall_time")


def test_a_sweep_on_a_dask_cluster_gives_the_same_table_as_the_process_pool(
        lib: wb.Library, pooled: SweepResult, cluster: LocalCluster) -> None:
    with Client(cluster) as client:
        distributed = wb.sweep(lib["peg_in_hole"], executor=client, **KW)
    pd.testing.assert_frame_equal(without_wall_time(distributed.table),
                                  without_wall_time(pooled.table))
    assert set(pooled.table["event"]) == {"succeeded", "hole_not_found"}   # not a trivial table


def test_the_cluster_listens_on_127_0_0_1_only(cluster: LocalCluster) -> None:
    assert cluster.scheduler_address.startswith("tcp://127.0.0.1:")
    me = psutil.Process()
    listening = [c.laddr for p in [me, *me.children(recursive=True)]
                 for c in p.net_connections(kind="inet") if c.status == psutil.CONN_LISTEN]
    assert len(listening) >= 3                      # the scheduler and both workers
    assert {a.ip for a in listening} == {"127.0.0.1"}


def test_each_row_holds_the_runs_drawn_values_and_where_the_peg_really_went(
        pooled: SweepResult) -> None:
    table = pooled.table
    assert list(table["run"]) == [0, 1, 2, 3] and list(table["draw"]) == [0, 1, 0, 1]
    assert list(table["search_radius"]) == [0.0005, 0.0005, 0.002, 0.002]
    drawn = plan(KW["parameters"], KW["perturb"], KW["runs"], KW["seed"])
    assert list(table["hole_block.dx"]) == [d.perturb["hole_block"][0] for d in drawn]
    # the block really was where the draw put it
    assert np.allclose(table["hole_block.x"], 0.5 + table["hole_block.dx"], atol=1e-9)
    for _, row in table.iterrows():
        lateral = np.hypot(row["peg in hole_block.x"], row["peg in hole_block.y"])
        if row["succeeded"]:
            assert row["peg in hole_block.z"] <= -0.020 and lateral < 0.0005   # in the hole
        else:
            assert row["event"] == "hole_not_found" and row["cause"] == "peg_in_hole/search/spiral"
            assert row["peg in hole_block.z"] > -0.001                  # on the block's surface
        assert row["status"] == "ended" and row["peak_force"] > 5.0 and row["cycles"] > 100
    # the workers loaded the library's own files: messages keep their file:line
    assert all(m.startswith("skills/library/") for m in table["message"])


def test_the_summary_gives_the_success_rate_with_its_wilson_interval(pooled: SweepResult) -> None:
    s = pooled.summary()
    table = pooled.table
    k = int(table["succeeded"].sum())
    assert (s.runs, s.succeeded) == (4, k) and s.interval == wilson(k, 4)
    assert s.events == {"succeeded": k, "hole_not_found": 4 - k}
    assert s.duration["p50"] == pytest.approx(np.median(table.loc[table["succeeded"], "sim_time"]))
    assert s.peak_force["p95"] <= table["peak_force"].max()
    assert [(p["values"], p["runs"]) for p in s.points] == [({"search_radius": 0.0005}, 2),
                                                            ({"search_radius": 0.002}, 2)]
    assert [p["succeeded"] for p in s.points] == [0, 2]
    assert "succeeded 2 of 4 runs: 50.0%" in str(s)
    assert json.loads(json.dumps(s.to_json()))["interval"] == list(wilson(k, 4))


def test_save_writes_parquet_that_loads_back_as_the_same_table(pooled: SweepResult,
                                                               tmp_path: Path) -> None:
    path = pooled.save(tmp_path / "sweep.parquet")
    back = SweepResult.load(path)
    pd.testing.assert_frame_equal(back.table, pooled.table)
    assert back.table.attrs["seed"] == 4 and back.table.attrs["grid"] == ["search_radius"]
    assert pd.read_parquet(path).shape == pooled.table.shape       # a plain Parquet file


def test_plot_shows_success_over_the_draws_the_outcome_and_the_forces(pooled: SweepResult) -> None:
    import matplotlib.pyplot as plt

    fig = pooled.plot()
    try:
        scatter, outcome, duration, force = fig.axes
        assert scatter.get_xlabel() == "hole_block.dx (mm)"
        assert scatter.get_ylabel() == "hole_block.dy (mm)"
        assert sum(len(c.get_offsets()) for c in scatter.collections) == 4
        assert [t.get_text() for t in scatter.get_legend().get_texts()] == ["succeeded",
                                                                            "hole_not_found"]
        # off the hole's axis: under 0.5 mm for the runs in the hole, the miss for the others
        off = np.concatenate([c.get_offsets()[:, 1] for c in outcome.collections])
        assert sorted(off < 0.5) == [False, False, True, True]
        assert force.get_xlabel() == "peak contact force (N)"
        with pytest.raises(wb.WorkbenchError, match="did you mean 'peak_force'"):
            pooled.plot(outcome="peak_forse")
    finally:
        plt.close("all")


def test_a_run_that_raises_is_a_row_with_status_error_and_the_sweep_goes_on(
        lib: wb.Library) -> None:
    result = wb.sweep(lib["peg_in_hole"], scene="peg_in_hole", runs=1, progress=False,
                      parameters={"target": ["hole", "no_such_frame"]},
                      executor=ThreadPoolExecutor(1))
    good, bad = result.table.to_dict("records")
    assert good["status"] == "ended" and good["event"] == "succeeded"
    assert bad["status"] == "error" and "no_such_frame" in bad["message"]
    assert pd.isna(bad["event"]) and not bad["succeeded"]
    assert result.summary().events == {"succeeded": 1, "error": 1}


def test_a_bad_parameter_path_is_an_error_at_the_callers_line_before_any_run(
        lib: wb.Library) -> None:
    pool = CountingExecutor(1)
    with pytest.raises(wb.WorkbenchError, match="did you mean 'search_radius'") as err:
        wb.sweep(lib["peg_in_hole"], scene="peg_in_hole", parameters={"serch_radius": [0.001]},
                 executor=pool)
    assert err.value.where is not None and err.value.where.startswith("tests/test_sweep.py:")
    assert pool.submitted == 0


def test_a_value_the_model_refuses_is_an_error_before_any_run(lib: wb.Library) -> None:
    pool = CountingExecutor(1)
    with pytest.raises(wb.WorkbenchError, match="below the minimum") as err:
        wb.sweep(lib["peg_in_hole"], scene="peg_in_hole",
                 parameters={"peg_in_hole.search_radius": [0.002, -0.001]}, executor=pool)
    assert err.value.where is not None and err.value.where.startswith("tests/test_sweep.py:")
    assert pool.submitted == 0


@pytest.mark.parametrize(("kwargs", "message"), [
    ({"perturb": {"hole_blok": (0.001, 0, 0)}}, "no body 'hole_blok' .*did you mean 'hole_block'"),
    ({"perturb": {"hole_block": (0.001, 0)}}, r"give \(sx, sy, sz\)"),
    ({"runs": 0}, "runs=0"),
    ({"rate": 5000}, "5000"),
    ({"scene": "peg_in_hol"}, "unknown scene"),
    ({"parameters": {"search_radius": [0.002], "peg_in_hole.search_radius": [0.003]}},
     "are the same parameter"),
    ({"parameters": {"search_radius": []}}, "empty grid"),
])
def test_bad_arguments_are_errors_before_any_run(lib: wb.Library, kwargs: dict[str, Any],
                                                 message: str) -> None:
    pool = CountingExecutor(1)
    args = {"scene": "peg_in_hole", **kwargs}
    with pytest.raises(wb.WorkbenchError, match=message):
        wb.sweep(lib["peg_in_hole"], executor=pool, **args)
    assert pool.submitted == 0


def test_a_skill_edited_in_python_runs_with_its_edits_in_the_workers() -> None:
    lib = wb.load(library=True, robot="panda")
    lib["peg_in_hole"].clone("shallow_peg", end_z=-0.008)       # only in this library
    assert LibrarySource.of(lib).text is not None               # so its text goes along
    result = wb.sweep(lib["shallow_peg"], scene="peg_in_hole", runs=1, progress=False,
                      executor=ThreadPoolExecutor(1))
    row = result.table.iloc[0]
    assert row["event"] == "succeeded"
    assert -0.016 < row["peg in hole_block.z"] < -0.008         # not the 21 mm of peg_in_hole


def test_workbench_sweep_prints_the_summary_and_writes_the_table(
        cluster: LocalCluster, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "table.parquet"
    code = main(["sweep", str(wb.ROOT / PEG), "--scene", "peg_in_hole", "--runs", "1",
                 "--perturb-sigma", "hole_block=0.0005,0.0005,0",
                 "--set", "search_radius=0.002,0.003", "--seed", "1",
                 "--scheduler", cluster.scheduler_address, "-o", str(out), "--json"])
    captured = capsys.readouterr()
    assert code == 0, captured.err
    summary = json.loads(captured.out)
    table = pd.read_parquet(out)
    assert summary["runs"] == len(table) == 2
    assert summary["succeeded"] == int(table["succeeded"].sum())
    assert list(table["search_radius"]) == [0.002, 0.003]
    assert table["hole_block.dz"].eq(0).all() and table["hole_block.dx"].abs().min() > 0
    assert table["hole_block.dx"].nunique() == 1          # both radii on the same draw
    assert f"wrote 2 runs to {out}" in captured.err

"""What each run of a sweep is given comes from the seed alone (workbench.sweeps.draws);
the table measures where bodies ended in the displaced body's own frame, and the
summary's interval is Wilson's (workbench.sweeps.table)."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.stats

from workbench.errors import WorkbenchError
from workbench.sweeps import Choice, Normal, Uniform, wilson
from workbench.sweeps.draws import check_sigma, plan
from workbench.sweeps.table import build_table


def test_a_runs_draws_depend_on_the_seed_and_its_index_not_on_how_many_runs_there_are() -> None:
    three = plan({"search_radius": Uniform(0.001, 0.003)}, {"hole_block": (1e-3, 1e-3, 0)}, 3, 7)
    five = plan({"search_radius": Uniform(0.001, 0.003)}, {"hole_block": (1e-3, 1e-3, 0)}, 5, 7)
    assert [(d.values, d.perturb) for d in three] == [(d.values, d.perturb) for d in five[:3]]
    other = plan({"search_radius": Uniform(0.001, 0.003)}, {"hole_block": (1e-3, 1e-3, 0)}, 3, 8)
    assert all(a.perturb != b.perturb for a, b in zip(three, other, strict=True))
    assert len({d.perturb["hole_block"] for d in five}) == 5       # each run its own draw


def test_every_grid_point_is_tried_on_the_same_displacements() -> None:
    draws = plan({"search_radius": [0.001, 0.002, 0.003], "end_z": -0.021},
                 {"hole_block": (1e-3, 1e-3, 1e-3)}, 4, 0)
    assert len(draws) == 12 and [d.run for d in draws] == list(range(12))
    by_point = [draws[p * 4:(p + 1) * 4] for p in range(3)]
    for p, group in enumerate(by_point):
        assert {d.values["search_radius"] for d in group} == {[0.001, 0.002, 0.003][p]}
        assert all(d.values["end_z"] == -0.021 for d in group)     # a fixed value: everywhere
        assert [d.perturb for d in group] == [d.perturb for d in by_point[0]]
        assert [d.draw for d in group] == [0, 1, 2, 3]


def test_grids_combine_with_the_last_varying_fastest() -> None:
    draws = plan({"a": [1, 2], "b": ["x", "y", "z"]}, {}, 1, 0)
    assert [(d.values["a"], d.values["b"]) for d in draws] == [
        (1, "x"), (1, "y"), (1, "z"), (2, "x"), (2, "y"), (2, "z")]


def test_normal_sigmas_give_displacements_with_that_spread_and_a_zero_sigma_none() -> None:
    draws = plan({}, {"hole_block": (0.0005, 0.002, 0.0)}, 4000, 3)
    d = np.array([x.perturb["hole_block"] for x in draws])
    assert d[:, 0].std() == pytest.approx(0.0005, rel=0.05)
    assert d[:, 1].std() == pytest.approx(0.002, rel=0.05)
    assert abs(d[:, 0].mean()) < 0.0005 * 0.1
    assert np.all(d[:, 2] == 0.0)


def test_every_kind_of_distribution_draws_plain_values() -> None:
    draws = plan({"u": Uniform(1.0, 2.0), "n": Normal(5.0, 0.1), "c": Choice(["a", "b"]),
                  "s": scipy.stats.uniform(10, 1), "f": lambda rng: rng.integers(3, 4)},
                 {"peg": Uniform((0, 0, 0), (1e-3, 1e-3, 1e-3))}, 50, 1)
    for d in draws:
        v = d.values
        assert 1.0 <= v["u"] < 2.0 and 4.0 < v["n"] < 6.0 and v["c"] in ("a", "b")
        assert 10 <= v["s"] < 11 and v["f"] == 3
        assert type(v["u"]) is float and type(v["s"]) is float and type(v["f"]) is int
        assert all(0 <= x < 1e-3 for x in d.perturb["peg"])
    assert {d.values["c"] for d in draws} == {"a", "b"}


def test_a_distribution_of_the_wrong_shape_for_a_body_is_refused() -> None:
    with pytest.raises(WorkbenchError, match="3 finite numbers"):
        plan({}, {"hole_block": lambda rng: rng.normal(0, 1e-3, size=2)}, 1, 0)


@pytest.mark.parametrize("sigma", [(0.001, 0.001), (-0.001, 0, 0), (float("nan"), 0, 0),
                                   (0.5, 0, 0), "0.001"])
def test_a_bad_sigma_is_refused(sigma: object) -> None:
    with pytest.raises(WorkbenchError):
        check_sigma("hole_block", sigma)


def test_the_wilson_interval_has_its_textbook_values() -> None:
    assert wilson(8, 10) == pytest.approx((0.4902, 0.9433), abs=1e-4)
    lo, hi = wilson(0, 5)
    assert lo == 0.0 and hi == pytest.approx(0.4345, abs=1e-4)
    lo, hi = wilson(100, 100)
    assert hi == 1.0 and lo == pytest.approx(0.9630, abs=1e-4)
    assert wilson(0, 0) == (0.0, 1.0)


def test_where_a_body_ended_is_measured_in_the_displaced_bodys_own_frame() -> None:
    draws = plan({}, {"hole_block": (0.001, 0.0, 0.0)}, 1, 0)
    quarter = [np.cos(np.pi / 4), 0.0, 0.0, np.sin(np.pi / 4)]   # turned 90 degrees about z
    row = {"run": 0, "status": "ended", "event": "succeeded", "fixed": ["hole_block"],
           "bodies": {"hole_block": {"pos": [0.5, 0.0, 0.04], "quat": quarter},
                      "peg": {"pos": [0.5, 0.01, 0.03], "quat": [1.0, 0.0, 0.0, 0.0]}}}
    table = build_table(draws, [row], {"perturb": ["hole_block"], "runs": 1})
    rel = table.loc[0, ["peg in hole_block.x", "peg in hole_block.y", "peg in hole_block.z"]]
    assert np.allclose(rel.to_numpy(dtype=float), [0.01, 0.0, -0.01])  # along its own x
    assert table.loc[0, "peg.y"] == 0.01 and bool(table.loc[0, "succeeded"])


def test_wb_sweep_is_the_function_whatever_was_imported_before() -> None:
    import workbench as wb
    import workbench.sweeps.runner
    import workbench.sweeps.sweep  # noqa: F401 - a submodule binds its name in its package

    assert callable(wb.sweep) and wb.sweep.__name__ == "sweep"
    assert callable(workbench.sweeps.sweep)

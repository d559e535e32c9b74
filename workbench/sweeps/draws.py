"""What each run of a sweep is given: grid points, drawn values, displaced bodies.

A sweep's ``parameters`` map a parameter path to a grid (a list of values to
try: every combination of the grids is a grid point) or a distribution (a
value drawn for every run); ``perturb`` maps a scene body to its displacement
(a ``(sx, sy, sz)`` of normal standard deviations in metres, or a
distribution of 3-vectors). A fixed value (neither a list nor a distribution)
is a one-point grid.

Every draw comes from a numpy Generator seeded by ``SeedSequence(seed,
spawn_key=(r,))`` -- the r-th child `SeedSequence.spawn` would give -- where
``r`` is the run's repetition at its grid point: so the draws depend on the
seed and ``r`` only, never on the executor, the order runs finish in or how
many runs there are, and every grid point is tried on the same displacements
(common random numbers: differences between grid points are the parameters',
not the draws'). Within a run, parameters are drawn in their order, then the
bodies in theirs.

Distributions: `Normal`, `Uniform`, `Choice`; also a scipy.stats frozen
distribution (anything with ``rvs(size=, random_state=)``) or a function of
the Generator (``lambda rng: rng.uniform(0.001, 0.003)``).
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..errors import WorkbenchError


@dataclass(frozen=True)
class Normal:
    """Normal values: `mean` and standard deviation `sigma` (scalars or per axis)."""

    mean: float | Sequence[float] = 0.0
    sigma: float | Sequence[float] = 1.0

    def draw(self, rng: np.random.Generator, shape: tuple[int, ...] = ()) -> Any:
        return rng.normal(self.mean, self.sigma, size=shape or None)


@dataclass(frozen=True)
class Uniform:
    """Uniform values in [`low`, `high`) (scalars or per axis)."""

    low: float | Sequence[float]
    high: float | Sequence[float]

    def draw(self, rng: np.random.Generator, shape: tuple[int, ...] = ()) -> Any:
        return rng.uniform(self.low, self.high, size=shape or None)


@dataclass(frozen=True)
class Choice:
    """One of `values` at random for every run (`p`: their probabilities), where a
    grid would try each of them."""

    values: Sequence[Any]
    p: Sequence[float] | None = None

    def draw(self, rng: np.random.Generator, shape: tuple[int, ...] = ()) -> Any:
        if shape:
            raise WorkbenchError("Choice draws one value, not a displacement")
        return self.values[int(rng.choice(len(self.values), p=self.p))]


@dataclass(frozen=True)
class Draw:
    """One run's inputs: its index, its repetition ``draw`` at grid point ``point``,
    the parameter values (by the caller's keys) and the body displacements (m)."""

    run: int
    draw: int
    point: int
    values: dict[str, Any]
    perturb: dict[str, tuple[float, float, float]]


def is_distribution(spec: object) -> bool:
    return (hasattr(spec, "draw") or hasattr(spec, "rvs")
            or (callable(spec) and not isinstance(spec, type)))


def is_grid(spec: object) -> bool:
    return isinstance(spec, list | tuple | np.ndarray)


def grid_points(parameters: dict[str, Any]) -> list[dict[str, Any]]:
    """Every combination of the grids (in the parameters' order, the last varying
    fastest); fixed values are in every point. One empty point without grids."""
    keys = [k for k, v in parameters.items() if not is_distribution(v)]
    axes = [list(parameters[k]) if is_grid(parameters[k]) else [parameters[k]] for k in keys]
    return [dict(zip(keys, combo, strict=True)) for combo in itertools.product(*axes)]


def plan(parameters: dict[str, Any], perturb: dict[str, Any], runs: int,
         seed: int) -> list[Draw]:
    """The inputs of every run: `runs` repetitions at each grid point, run
    ``point * runs + r`` being repetition ``r`` of grid point ``point``."""
    points = grid_points(parameters)
    drawn = [k for k, v in parameters.items() if is_distribution(v)]
    out: list[Draw] = []
    repetitions = [_repetition(parameters, drawn, perturb, seed, r) for r in range(runs)]
    for p, point in enumerate(points):
        for r, (values, displaced) in enumerate(repetitions):
            merged = {k: point[k] if k in point else values[k] for k in parameters}
            out.append(Draw(p * runs + r, r, p, merged, displaced))
    return out


def _repetition(parameters: dict[str, Any], drawn: list[str], perturb: dict[str, Any],
                seed: int, r: int) -> tuple[dict[str, Any], dict[str, tuple[float, float, float]]]:
    rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(r,)))
    values = {k: _plain(_draw(parameters[k], rng, ())) for k in drawn}
    displaced: dict[str, tuple[float, float, float]] = {}
    for body, spec in perturb.items():
        if is_distribution(spec):
            d = np.asarray(_draw(spec, rng, (3,)), dtype=float)
        else:
            d = rng.normal(0.0, np.asarray(spec, dtype=float), size=3)
        if d.shape != (3,) or not np.all(np.isfinite(d)):
            raise WorkbenchError(f"perturb['{body}'] drew {d!r}: a displacement is 3 finite "
                                 "numbers (m)")
        displaced[body] = (float(d[0]), float(d[1]), float(d[2]))
    return values, displaced


def _draw(spec: Any, rng: np.random.Generator, shape: tuple[int, ...]) -> Any:
    if hasattr(spec, "draw"):
        return spec.draw(rng, shape)
    if hasattr(spec, "rvs"):  # scipy.stats, frozen
        return spec.rvs(size=shape or None, random_state=rng)
    fn: Callable[[np.random.Generator], Any] = spec
    return fn(rng)


def _plain(value: Any) -> Any:
    """numpy scalars and arrays as Python floats and lists (what the model takes)."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    return value


def check_sigma(body: str, spec: Any) -> None:
    """A ``(sx, sy, sz)`` perturbation: three finite standard deviations >= 0 (m)."""
    if is_distribution(spec):
        return
    try:
        sigma = np.asarray(spec, dtype=float)
    except (TypeError, ValueError):
        sigma = np.array([np.nan])
    if sigma.shape != (3,) or not np.all(np.isfinite(sigma)) or np.any(sigma < 0):
        raise WorkbenchError(f"perturb['{body}'] = {spec!r}: give (sx, sy, sz), standard "
                             "deviations in metres (finite, >= 0), or a distribution")
    if np.any(sigma > 0.1):
        raise WorkbenchError(f"perturb['{body}'] = {spec!r}: standard deviations are in "
                             "metres; more than 0.1 m is not a perturbation")

"""Strict-priority (lexicographic) least squares under hard joint bounds.

The problem, for levels k = 1..p of rows ``J_k q̇ = v_k`` and bounds
``lower <= q̇ <= upper``::

    level 0:   lower <= q̇ <= upper                       (hard, above everything)
    level k:   min ||J_k q̇ - v_k||²  over the minimizers of levels 0..k-1
    last:      min ||q̇||²            over the minimizers of all levels

where each row's residual is normalized by the norm of its Jacobian row
(DAQP's hierarchical mode normalizes its constraints; both methods do, so
they agree -- it matters only for a level that cannot be achieved, where it
decides how the shortfall is shared among the level's rows),
so a lower level never changes what a higher one achieves (``J_high q̇`` is
the same with or without it), and freedom no level uses stays still.

Two ways (DAQP both), the same answer where the problem is well conditioned:

- ``"hierarchical"`` (default): one call of DAQP's hierarchical mode: the
  bounds as simple bounds, the rows of each level as two-sided constraints
  ``v_k <= J_k q̇ <= v_k`` with a break point after each level (DAQP relaxes
  them level by level, lexicographically), ``H = I`` and ``f = 0`` for the
  last level (in daqp 0.11 ``H=None`` fails with exit flag -8).
- ``"sequential"``: a cascade of QPs in the null space of the levels above:
  ``q̇ = x + N z``, one DAQP solve per level with the bounds as general
  constraints ``lower - x <= N z <= upper - x`` (``H = MᵀM + 1e-6 I``,
  ``M = J_k N``), then ``N <- N null(M)``; the last level minimizes
  ``||x + N z||²``. The parametrization keeps every higher level's
  ``J q̇`` fixed exactly, whatever bounds are active, but the 1e-6
  regularization (needed: with 1e-10 DAQP's factorization of the singular
  ``MᵀM`` returns bound-violating or "infeasible" answers when bounds are
  active) biases a level's own residual by up to ~1e-5 on random problems.

The hierarchical mode is exact (level residuals ~1e-12 with ``primal_tol``
1e-10), one solve instead of p + 1 with no Python between levels, and
faster (`benchmarks/bench_control.py` times both): it is the default. It
keeps one DAQP workspace (``daqp.Model``) per structure of levels (their row
counts), set up by its first solve, and updates its data every cycle, each
solve starting cold as ``daqp.solve`` does.

Every cycle the solver also reports each level (`LevelReport`): its rows, the
rank it adds in the null space of the levels above (one batched SVD),
its residual ``||J_k q̇ - v_k||``, and whether it was sacrificed (residual
above ``tolerance * (1 + ||v_k||)``): ``reason="priority"`` when it lost rank
to the levels above (or is singular), ``"limits"`` when it kept its rank but
active joint bounds stopped it.

Bounds (`workbench.control.bound_task`): a level's rows may be intervals
``lo_k <= J_k q̇ <= v_k`` (`solve`'s ``lowers``; an equality row has
``lo = v``), two-sided inequalities of the hierarchical mode at their level
(the sequential method takes none). Such a row's residual is how far
``J q̇`` lies outside its interval: 0 for a bound that holds.

On failure (a DAQP exit flag < 0, a non-finite row or result: status -100) `solve` returns
zero velocity -- inside the bounds whenever q is inside its limits -- and
``ok=False``; it never returns NaN. The result is clipped to the bounds
(DAQP's primal tolerance is 1e-6 in absolute terms).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import daqp
import numpy as np

from .clip import clip as _clip

METHODS = ("hierarchical", "sequential")
_EPS = 1e-6  # regularization of a sequential level's Hessian (conditioning)
_RANK_TOL = 1e-9  # singular values below this (times the largest, at least 1) are zero
_MARGIN = 1e-9  # sequential levels: a bound active above stays feasible below
_SETTINGS = {"primal_tol": 1e-10}  # DAQP's default 1e-6 leaves level residuals of ~1e-7


def _finite_vector(a: np.ndarray) -> bool:
    """Whether every entry of a short vector (q̇) is finite: the sum of its Python floats
    is, unless one is not (or it overflows, which the exact check then settles), at a
    third the cost of numpy's sum."""
    return math.isfinite(sum(a.tolist())) or bool(np.isfinite(a).all())


@dataclass(slots=True)
class LevelReport:
    """One priority level after a solve (for the trace and the viewer)."""

    level: int
    """1 = highest task priority (0 is the joint limits, not reported)."""
    tasks: tuple[str, ...]
    rows: int
    rank: int
    """Rank this level adds in the null space of the levels above."""
    residual: float
    """``||J q̇ - v||`` of the level's rows (m/s, rad/s, mixed)."""
    sacrificed: bool
    reason: str | None = None
    """``"priority"``, ``"limits"`` or None (see module doc)."""


class PrioritySolver:
    """Solves the strict hierarchy for `n` joint velocities."""

    def __init__(self, n: int, method: str = "hierarchical", tolerance: float = 1e-6) -> None:
        if method not in METHODS:
            raise ValueError(f"method must be one of {', '.join(METHODS)}, not {method!r}")
        self.n = n
        self.method = method
        self.tolerance = tolerance
        self._eye = np.eye(n)
        self._zeros = np.zeros(n)
        self._structure: tuple[int, ...] | None = None
        self._break_points = np.zeros(0, dtype=np.int32)
        self._sense = np.zeros(0, dtype=np.int32)
        self.last_status = 0
        self.rows: tuple[int, ...] = ()
        """The row count of each level of the last solve (the same tuple while they stay)."""
        self.stacked: tuple[np.ndarray, np.ndarray] | None = None
        """The hierarchical method's last rows, all levels stacked (J; v): arrays of that
        solve alone, which the stack keeps for a report computed later."""
        self.stacked_lower: np.ndarray | None = None
        """With bounds: the rows' lower ends, stacked as `stacked` (else None)."""
        self._batch = np.zeros((0, 0, n))
        self._model: daqp.Model | None = None
        self._work: tuple[np.ndarray, ...] = ()

    def _prepare(self, rows: tuple[int, ...]) -> None:
        if rows == self._structure:
            return
        self._structure = rows
        points = np.cumsum((self.n, *[r for r in rows if r]))
        self._break_points = points.astype(np.int32)
        self._sense = np.zeros(int(points[-1]), dtype=np.int32)
        self._model = None  # set up by the first solve of this structure
        # DAQP's data in one buffer, filled in place each cycle (DAQP copies what it is
        # given): the stacked rows A, then blower and bupper (the bounds, then the rows'
        # ends), so that one sum tells whether all of it is finite
        n, m = self.n, int(points[-1]) - self.n
        flat = np.zeros(m * n + 2 * (n + m))
        ends = flat[m * n:].reshape(2, n + m)
        self._work = (flat, flat[:m * n].reshape(m, n), ends[0], ends[1], ends[:, :n],
                      ends[:, n:], ends[0, n:], ends[1, n:])

    def solve(self, jacobians: Sequence[np.ndarray], velocities: Sequence[np.ndarray],
              lower: np.ndarray, upper: np.ndarray, names: Sequence[tuple[str, ...]] = (),
              report: bool = True, lowers: Sequence[np.ndarray] | None = None
              ) -> tuple[np.ndarray, bool, int, list[LevelReport]]:
        """q̇ for the levels (highest first) under ``lower <= q̇ <= upper``.

        `lowers` (hierarchical method only): per level, the lower ends of its rows'
        intervals ``lowers[k] <= J_k q̇ <= velocities[k]`` (None: all equalities).

        Returns:
            ``(qdot, ok, status, reports)``: status is DAQP's exit flag (of the
            first failing solve, for the sequential method).
        """
        rows = tuple([j.shape[0] for j in jacobians])
        if rows != self.rows:
            self.rows = rows
        self.stacked = self.stacked_lower = None
        if sum(rows) == 0:
            x = np.clip(self._zeros, lower, upper)
            reports = self.level_reports(jacobians, velocities, x, names) if report else []
            return x, True, 1, reports
        if self.method == "hierarchical":
            x, status = self._hierarchical(jacobians, velocities, lower, upper, rows, lowers)
        elif lowers is not None:
            raise ValueError("the sequential method takes no inequality rows (lowers)")
        else:
            x, status = self._sequential(jacobians, velocities, lower, upper)
        self.last_status = status
        if status < 0 or not _finite_vector(x):
            return np.zeros(self.n), False, status if status < 0 else -100, []
        np.maximum(x, lower, out=x)  # not the clip loop in place: on one joint its signed
        np.minimum(x, upper, out=x)  # zeros differ
        reports = self.level_reports(jacobians, velocities, x, names, lowers) if report else []
        return x, True, status, reports

    # -- the two methods -------------------------------------------------------

    def solve_bounded(self, jacobians: Sequence[np.ndarray], velocities: Sequence[np.ndarray],
                      rows: tuple[int, ...], bounds: np.ndarray,
                      rows_of_bounds: tuple[np.ndarray, np.ndarray], out: np.ndarray) -> int:
        """`solve` by the hierarchical method for the stack's cycle: equality rows, at
        least one (`rows`: each jacobian's count), `bounds` with rows (lower, upper) (and
        those rows), no report; the clipped q̇ into `out` (untouched on failure). Returns
        the status (< 0: failed, as `solve`'s)."""
        if rows != self._structure:
            self._prepare(rows)
        if rows != self.rows:
            self.rows = rows
        self.stacked_lower = None
        # `_hierarchical`'s steps for equality rows, (lower, upper) copied in at once
        _flat, A, bl, bu, simple, _ends, _vl, v = self._work
        np.copyto(simple, bounds)
        if not self._fill_rows(jacobians, velocities, None):
            self.stacked = None
            self.last_status = -100
            return -100
        self.stacked = (A.copy(), v.copy())  # (the buffer is filled again next cycle)
        x, status = self._daqp(A, bu, bl)
        self.last_status = status
        if status < 0 or not _finite_vector(x):
            return status if status < 0 else -100
        _clip(x, rows_of_bounds[0], rows_of_bounds[1], out=out)
        return status

    def _hierarchical(self, jacobians: Sequence[np.ndarray], velocities: Sequence[np.ndarray],
                      lower: np.ndarray, upper: np.ndarray, rows: tuple[int, ...],
                      lowers: Sequence[np.ndarray] | None = None
                      ) -> tuple[np.ndarray, int]:
        self._prepare(rows)
        _flat, A, bl, bu, _simple, _ends, vl, v = self._work
        np.copyto(bl[:self.n], lower)
        np.copyto(bu[:self.n], upper)
        if not self._fill_rows(jacobians, velocities, lowers):
            return np.zeros(self.n), -100
        # arrays of this solve alone (the buffer is filled again next cycle)
        self.stacked = (A.copy(), v.copy())
        if lowers is not None:
            if np.isnan(bl).any():  # an infinite end is DAQP's infinity, not an error
                return np.zeros(self.n), -100
            self.stacked_lower = vl.copy()
        return self._daqp(A, bu, bl)

    def _fill_rows(self, jacobians: Sequence[np.ndarray], velocities: Sequence[np.ndarray],
                   lowers: Sequence[np.ndarray] | None) -> bool:
        """The levels' rows into the work buffer (A, and both ends of each row; the
        bounds are the caller's, copied in first); whether all of DAQP's data is finite."""
        flat, A, _bl, _bu, _simple, ends, vl, v = self._work
        J = jacobians[0]
        if len(jacobians) == 1 and J.shape == A.shape:
            np.copyto(A, J)
        else:  # (a row count or width that does not fit raises, as before)
            np.concatenate(jacobians, out=A)
        velocity = velocities[0]
        if lowers is None and len(velocities) == 1 and velocity.shape == v.shape:
            np.copyto(ends, velocity)  # both ends of the equality rows at once
        else:
            np.concatenate(velocities, out=v)
            if lowers is None:
                np.copyto(vl, v)
            else:  # interval rows: two-sided inequalities at their level
                np.concatenate(lowers, out=vl)
        # the sum of all of DAQP's data is finite unless an entry is not (or it overflows,
        # or an interval's end is infinite: the exact checks of A and v then settle it)
        return math.isfinite(np.add.reduce(flat)) or bool(np.isfinite(A).all()
                                                          and np.isfinite(v).all())

    def _daqp(self, A: np.ndarray, bu: np.ndarray, bl: np.ndarray) -> tuple[np.ndarray, int]:
        """DAQP's hierarchical solve of the workspace's data: (x, exit flag)."""
        # one DAQP workspace per structure, its data updated each cycle: daqp.solve's
        # setup and teardown cost ~3 us a call. The zero `sense` starts every solve
        # cold, as daqp.solve does: the same iterations, the same answer.
        model = self._model
        if model is None:
            model = daqp.Model()
            model.settings = _SETTINGS
            flag = model.setup(self._eye, self._zeros, A, bu, bl, self._sense,
                               self._break_points)[0]
        else:
            flag = model.update(A=A, bupper=bu, blower=bl, sense=self._sense)
        if flag < 0:  # e.g. infeasible bounds: daqp.solve's exit flag, a new workspace next
            self._model = None
            return np.zeros(self.n), int(flag)
        self._model = model
        x, _, status, _ = model.solve()
        return x, int(status)

    def _sequential(self, jacobians: Sequence[np.ndarray], velocities: Sequence[np.ndarray],
                    lower: np.ndarray, upper: np.ndarray) -> tuple[np.ndarray, int]:
        x = np.zeros(self.n)
        basis = self._eye
        status = 1
        for J, v in zip(jacobians, velocities, strict=True):
            if not (np.isfinite(J).all() and np.isfinite(v).all()):
                return x, -100
            r = basis.shape[1]
            if J.shape[0] == 0 or r == 0:
                continue
            scale = 1.0 / np.maximum(np.sqrt(np.einsum("ij,ij->i", J, J)), 1e-12)
            J = J * scale[:, None]  # rows normalized, as DAQP's hierarchical mode does
            v = v * scale
            M = J @ basis
            H = M.T @ M
            H.flat[:: r + 1] += _EPS
            f = -(M.T @ (v - J @ x))
            z, _, flag, _ = daqp.solve(H, f, basis, upper - x + _MARGIN, lower - x - _MARGIN,
                                       **_SETTINGS)
            if flag < 0:
                return x, int(flag)
            x = x + basis @ z
            _, s, vt = np.linalg.svd(M)
            rank = int(np.sum(s > _RANK_TOL * max(1.0, s[0] if s.size else 0.0)))
            basis = basis @ vt[rank:].T
        r = basis.shape[1]
        if r:
            z, _, flag, _ = daqp.solve(np.eye(r), basis.T @ x, basis, upper - x + _MARGIN,
                                      lower - x - _MARGIN,
                                      **_SETTINGS)
            if flag < 0:
                return x, int(flag)
            x = x + basis @ z
        return x, status

    # -- introspection ---------------------------------------------------------

    def level_reports(self, jacobians: Sequence[np.ndarray], velocities: Sequence[np.ndarray],
                      x: np.ndarray, names: Sequence[tuple[str, ...]] = (),
                      lowers: Sequence[np.ndarray] | None = None) -> list[LevelReport]:
        """The report of each level for the solution `x` (see module doc); `lowers` as
        for `solve` (an interval row's residual: how far outside it ``J x`` is)."""
        # rank added by level k = rank(J_1..J_k) - rank(J_1..J_k-1), from the singular
        # values of all the stacks J_1..J_k at once: one batched SVD (zero rows pad)
        p = len(jacobians)
        rows = sum(j.shape[0] for j in jacobians)
        batch = self._batch
        if batch.shape != (p, rows, self.n):
            batch = self._batch = np.zeros((p, rows, self.n))
        end = 0
        for i, J in enumerate(jacobians):
            end += J.shape[0]
            batch[i:, end - J.shape[0]:end] = J
        singular = np.linalg.svd(batch, compute_uv=False)
        largest = np.maximum(singular[:, :1], 1.0)
        totals = np.count_nonzero(singular > _RANK_TOL * largest, axis=1).tolist()
        reports = []
        previous = 0
        tolerance = self.tolerance
        for i, (J, v) in enumerate(zip(jacobians, velocities, strict=True)):
            k = J.shape[0]
            rank, previous = totals[i] - previous, totals[i]
            residual = 0.0
            scale = v
            if k and lowers is not None:
                achieved = J @ x
                scale = np.clip(achieved, lowers[i], v)  # the nearest row values allowed
                d = achieved - scale
                residual = float(np.sqrt(d @ d))
            elif k:
                d = J @ x - v
                residual = float(np.sqrt(d @ d))
            sacrificed = residual > tolerance * (1.0 + float(np.sqrt(scale @ scale)))
            reason = ("priority" if rank < k else "limits") if sacrificed else None
            reports.append(LevelReport(i + 1, names[i] if i < len(names) else (), k, rank,
                                       residual, sacrificed, reason))
        return reports

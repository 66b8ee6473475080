"""Step 4 of the study: the numbers. Work-precision curves, the cheapest method at an error
level, its ratio to the next, the speed-up over velocity_verlet and the exponential-Rosenbrock
goals, i.e. everything docs/integrators.md quotes from summary.md.

Pure functions of the rows (no I/O, no timing): tests/python/test_bench_analysis.py checks them
on small hand-made inputs.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterable, Sequence

import numpy as np

from .runs import SCIPY_PREFIX, Row

#: The LAMMPS-like baseline of the speed-up column and the summary.
BASELINE = "velocity_verlet"
#: The method whose goals the summary checks (the FMU's default).
CANDIDATE = "exponential_rosenbrock"
CANDIDATE_PEER = SCIPY_PREFIX + "DOP853"

#: Summary error levels.
SUMMARY_ERRORS = [1e-3, 1e-6, 1e-9]
GOAL_SPEEDUP_ERROR = 1e-8
GOAL_RATIO_ERRORS = [10.0**-e for e in range(3, 11)]
GOAL_RATIO = 1.5
#: Costs are single timings on a shared machine: a cheapest method less than this factor
#: cheaper than the next is a tie within the timing noise (docs/integrators.md's "within ~10%").
NOISE_RATIO = 1.1


# ---------------------------------------------------------------------------------------------
# Work-precision curves


@dataclasses.dataclass(frozen=True)
class Curve:
    """The lower envelope of a method's (error, cost) points: Pareto-optimal, error ascending.

    cost(e) is the least cost at which the method reaches an error <= e: None below the
    smallest error; log-log linear between Pareto points; the cheapest point's cost beyond
    the largest error (the method is at least that cheap there).
    """

    errors: np.ndarray
    costs: np.ndarray

    @classmethod
    def from_points(cls, points: Iterable[tuple[float, float]]) -> Curve | None:
        envelope = []
        for error, cost in sorted(points):
            if not envelope or cost < envelope[-1][1]:
                envelope.append((error, cost))
        if not envelope:
            return None
        errors, costs = zip(*envelope, strict=True)
        return cls(np.array(errors), np.array(costs))

    def reaches(self, error: float) -> bool:
        return error >= self.errors[0]

    def cost(self, error: float) -> float | None:
        if not self.reaches(error):
            return None
        if error >= self.errors[-1]:
            return float(self.costs[-1])
        log_cost = np.interp(math.log(error), np.log(self.errors), np.log(self.costs))
        return float(math.exp(log_cost))


@dataclasses.dataclass(frozen=True)
class Metric:
    """How a usable row becomes a work-precision point (error, cost).

    cost = seconds_per_step / comm_step (wall seconds per simulated second). The error is
    floored at the scene's reference accuracy (the difference to its check method): below it
    errors are noise of the reference (a run can even coincide with it bit for bit, error 0),
    so they are all counted at that floor. The CSV keeps the raw errors.
    """

    comm_steps: dict
    error_floors: dict

    def cost(self, row: Row) -> float:
        return row.seconds_per_step / self.comm_steps[row.scene]

    def error(self, row: Row) -> float:
        return max(row.error, self.error_floors[row.scene])


def build_curves(rows: Sequence[Row], metric: Metric) -> dict[tuple[str, str], Curve]:
    """(scene, method) -> Curve, cost in seconds per simulated second."""
    points: dict[tuple[str, str], list] = {}
    for row in rows:
        if row.usable:
            points.setdefault((row.scene, row.method), []).append((metric.error(row), metric.cost(row)))
    curves = {key: Curve.from_points(pts) for key, pts in points.items()}
    return {key: curve for key, curve in curves.items() if curve is not None}


def add_speedups(rows: Sequence[Row], curves: dict, metric: Metric) -> None:
    """speedup_vs_lammps = cost of velocity_verlet at the row's error / the row's cost."""
    for row in rows:
        baseline = curves.get((row.scene, BASELINE))
        if row.usable and baseline is not None:
            baseline_cost = baseline.cost(metric.error(row))
            if baseline_cost is not None:
                row.speedup_vs_lammps = baseline_cost / metric.cost(row)


# ---------------------------------------------------------------------------------------------
# The cheapest method at an error level


def costs_at(curves: dict, scene: str, error: float) -> dict[str, float]:
    """method -> interpolated cost at `error`, for the methods whose curve reaches it."""
    out = {}
    for (s, method), curve in curves.items():
        if s == scene:
            cost = curve.cost(error)
            if cost is not None:
                out[method] = cost
    return out


def ranking(curves: dict, scene: str, error: float) -> list[tuple[str, float]]:
    """(method, cost) of every method that reaches `error` on `scene`, cheapest first.

    Methods of exactly equal cost keep the order of `curves` (that of the rows).
    """
    return sorted(costs_at(curves, scene, error).items(), key=lambda kv: kv[1])


@dataclasses.dataclass(frozen=True)
class Cheapest:
    """The cheapest method at an error level, the next cheapest and the baseline there."""

    method: str
    cost: float
    runner_up: str | None
    runner_up_cost: float | None
    #: Cost of BASELINE at that error (its own cost when it is the cheapest), None if it does
    #: not reach the error.
    baseline_cost: float | None

    @property
    def ratio_to_next(self) -> float | None:
        """How many times cheaper than the runner-up (None without a runner-up)."""
        return None if self.runner_up_cost is None else self.runner_up_cost / self.cost

    @property
    def within_noise(self) -> bool:
        """The runner-up is less than NOISE_RATIO times dearer: a tie within timing noise."""
        ratio = self.ratio_to_next
        return ratio is not None and ratio < NOISE_RATIO

    @property
    def ratio_to_baseline(self) -> float | None:
        """How many times cheaper than BASELINE at the same error (None if it does not reach it)."""
        return None if self.baseline_cost is None else self.baseline_cost / self.cost


def cheapest(curves: dict, scene: str, error: float, baseline: str = BASELINE) -> Cheapest | None:
    """The cheapest method at `error` on `scene`, or None when no method reaches that error."""
    ranked = ranking(curves, scene, error)
    if not ranked:
        return None
    best, best_cost = ranked[0]
    runner, runner_cost = ranked[1] if len(ranked) > 1 else (None, None)
    return Cheapest(best, best_cost, runner, runner_cost, dict(ranked).get(baseline))


# ---------------------------------------------------------------------------------------------
# The goals


def timeout_cost_floor(rows: Sequence[Row], metric: Metric, scene: str, method: str) -> float | None:
    """Lower bound on `method`'s cost (s per simulated s) when all its runs on `scene` timed out."""
    mine = [r for r in rows if r.scene == scene and r.method == method]
    if not mine or any(r.status != "timeout" or r.seconds_per_step_above is None for r in mine):
        return None
    return min(r.seconds_per_step_above for r in mine) / metric.comm_steps[scene]


@dataclasses.dataclass(frozen=True)
class Speedup:
    """Goal (a): cost of the peer / cost of the candidate at one error level."""

    #: The ratio, or None when the candidate does not reach the error, or the peer neither
    #: reaches it nor timed out in every run.
    value: float | None
    #: True when every run of the peer timed out: value is then a lower bound, from the budget.
    lower_bound: bool = False
    #: With lower_bound: the peer costs more than this (s per simulated s).
    peer_floor: float | None = None


def speedup(
    rows: Sequence[Row],
    curves: dict,
    metric: Metric,
    scene: str,
    error: float = GOAL_SPEEDUP_ERROR,
    candidate: str = CANDIDATE,
    peer: str = CANDIDATE_PEER,
) -> Speedup:
    """How many times faster `candidate` is than `peer` at `error` on `scene`."""
    costs = costs_at(curves, scene, error)
    mine, theirs = costs.get(candidate), costs.get(peer)
    if mine is None:
        return Speedup(None)
    if theirs is not None:
        return Speedup(theirs / mine)
    floor = timeout_cost_floor(rows, metric, scene, peer)
    if floor is None:
        return Speedup(None)
    return Speedup(floor / mine, lower_bound=True, peer_floor=floor)


def ratio_to_cheapest(curves: dict, scene: str, error: float, method: str = CANDIDATE) -> tuple[float, str] | None:
    """Goal (b) in one cell: (cost of `method` / cost of the cheapest, the cheapest method).

    None when `method` does not reach `error` on `scene`.
    """
    ranked = ranking(curves, scene, error)
    costs = dict(ranked)
    if method not in costs:
        return None
    best, best_cost = ranked[0]
    return costs[method] / best_cost, best


def goal_ratio_met(
    curves: dict,
    scenes: Sequence[str],
    errors: Sequence[float] = GOAL_RATIO_ERRORS,
    method: str = CANDIDATE,
    goal: float = GOAL_RATIO,
) -> tuple[int, int]:
    """(cells where `method` is within `goal` of the cheapest, cells where it reaches the error)."""
    cells = [ratio_to_cheapest(curves, s, e, method) for s in scenes for e in errors]
    ratios = [cell[0] for cell in cells if cell is not None]
    return sum(ratio <= goal for ratio in ratios), len(ratios)

"""Unit tests of the work-precision study's analysis (python/particle_drag_bench/analysis.py):
the numbers docs/integrators.md quotes from target/bench/summary.md.

Every input is a small hand-made set of rows or curves, and every expected value is worked out
by hand in the test (no FMU, no timing, no scipy run). Costs are in seconds per simulated
second; errors are chosen at powers of ten so that the log-log interpolation is easy to follow:
between (1e-6, 1000) and (1e-3, 1) the cost falls one decade per decade of error, so at 1e-4
(two thirds of the way in log error) it is 1000^(1/3) = 10.
"""

from __future__ import annotations

import math
import types

import pytest

from particle_drag_bench import analysis, report
from particle_drag_bench.analysis import BASELINE, CANDIDATE, CANDIDATE_PEER, Curve, Metric
from particle_drag_bench.runs import Row

SCENE = "s"
COMM_STEP = 0.01


def run(method, error, seconds_per_step, status="ok", scene=SCENE, above=None):
    """A row as the Rust bench or the scipy peers write it (parameter: irrelevant here)."""
    return Row(scene, method, "tolerance", 1e-6, error, seconds_per_step, 1.0, status, seconds_per_step_above=above)


def curves_of(**points):
    """(SCENE, method) -> Curve from method=[(error, cost), ...]."""
    return {(SCENE, method): Curve.from_points(pts) for method, pts in points.items()}


# ---------------------------------------------------------------------------------------------
# A work-precision curve


def test_curve_interpolates_log_log_between_its_points():
    curve = Curve.from_points([(1e-3, 1.0), (1e-6, 1000.0)])  # any order
    assert curve.cost(1e-6) == pytest.approx(1000.0)
    assert curve.cost(1e-5) == pytest.approx(100.0)  # one third of the way: 1000^(2/3)
    assert curve.cost(1e-4) == pytest.approx(10.0)  # two thirds: 1000^(1/3)
    assert curve.cost(1e-3) == pytest.approx(1.0)
    # Not the linear interpolation, which would give 1000 - (1e-4 - 1e-6)/(1e-3 - 1e-6) * 999 = 902.
    assert curve.cost(1e-4) != pytest.approx(902.0, rel=0.01)


def test_curve_beyond_its_largest_error_costs_its_cheapest_point():
    curve = Curve.from_points([(1e-6, 1000.0), (1e-3, 1.0)])
    assert curve.cost(1e-2) == 1.0
    assert curve.cost(0.5) == 1.0


def test_curve_does_not_reach_errors_below_its_smallest():
    curve = Curve.from_points([(1e-6, 1000.0), (1e-3, 1.0)])
    assert curve.reaches(1e-6)
    assert not curve.reaches(1e-7)
    assert curve.cost(1e-7) is None


def test_curve_is_the_lower_envelope():
    """A point that is both less accurate and dearer than another is never the cost."""
    curve = Curve.from_points([(1e-6, 1000.0), (1e-4, 2000.0), (1e-3, 1.0)])
    assert list(curve.errors) == [1e-6, 1e-3]
    assert list(curve.costs) == [1000.0, 1.0]
    assert curve.cost(1e-4) == pytest.approx(10.0)
    # A point below the line between its neighbours is kept: at 1e-5, half-way in log error
    # between (1e-6, 1000) and (1e-4, 50), the cost is the geometric mean sqrt(1000 * 50).
    curve = Curve.from_points([(1e-6, 1000.0), (1e-4, 50.0), (1e-3, 1.0)])
    assert curve.cost(1e-5) == pytest.approx(math.sqrt(50_000.0))
    assert curve.cost(1e-4) == pytest.approx(50.0)


def test_curve_of_no_points_is_none():
    assert Curve.from_points([]) is None


# ---------------------------------------------------------------------------------------------
# From rows to curves


def test_metric_cost_per_simulated_second_and_error_floor():
    metric = Metric({SCENE: COMM_STEP}, {SCENE: 1e-14})
    assert metric.cost(run("rk4", 1e-6, 2e-6)) == pytest.approx(2e-4)  # 2 us per 10 ms step
    assert metric.error(run("rk4", 1e-6, 2e-6)) == 1e-6
    # Below the reference's own accuracy an error is noise: it counts at the floor.
    assert metric.error(run("rk4", 0.0, 2e-6)) == 1e-14
    assert metric.error(run("rk4", 3e-15, 2e-6)) == 1e-14


def test_build_curves_uses_only_usable_runs():
    metric = Metric({SCENE: COMM_STEP, "t": 1.0}, {SCENE: 1e-14, "t": 1e-14})
    rows = [
        run("rk4", 1e-3, 1e-5),
        run("rk4", 1e-6, 1e-2),
        run("rk4", 1e-9, None, status="timeout", above=0.1),
        run("rk4", math.nan, 1e-6),  # a NaN error never makes a method look cheap
        run("rk4", 1e-12, 0.0),  # nor does a zero time
        run("dopri5", 1e-9, 1e-6, status="error"),
        run("rk4", 1e-3, 1.0, scene="t"),
    ]
    curves = analysis.build_curves(rows, metric)
    assert set(curves) == {(SCENE, "rk4"), ("t", "rk4")}
    assert list(curves[(SCENE, "rk4")].errors) == [1e-6, 1e-3]
    assert list(curves[(SCENE, "rk4")].costs) == pytest.approx([1.0, 1e-3])  # seconds_per_step / 0.01


def test_speedup_vs_lammps_column():
    """speedup_vs_lammps = velocity_verlet's cost at the row's error / the row's cost."""
    metric = Metric({SCENE: 1.0}, {SCENE: 1e-14})
    rows = [
        run(BASELINE, 1e-6, 1000.0),
        run(BASELINE, 1e-3, 1.0),
        run("rk4", 1e-4, 0.5),  # velocity_verlet costs 10 at 1e-4: 20x
        run("rk4", 1e-9, 2.0),  # velocity_verlet does not reach 1e-9
        run("rk4", 1e-5, None, status="timeout"),
    ]
    curves = analysis.build_curves(rows, metric)
    analysis.add_speedups(rows, curves, metric)
    assert rows[0].speedup_vs_lammps == pytest.approx(1.0)
    assert rows[2].speedup_vs_lammps == pytest.approx(20.0)
    assert rows[3].speedup_vs_lammps is None
    assert rows[4].speedup_vs_lammps is None


# ---------------------------------------------------------------------------------------------
# The cheapest method

# rk4 is cheapest from 1e-3 to 1e-9: 0.5 at 1e-3, sqrt(8 * 0.5) = 2 at 1e-6, 8 at 1e-9.
# The default costs 1 at 1e-3 and 4 at 1e-6 and does not reach 1e-9; velocity_verlet only 1e-3.
CURVES = curves_of(
    **{
        CANDIDATE: [(1e-6, 4.0), (1e-3, 1.0)],
        "rk4": [(1e-9, 8.0), (1e-3, 0.5)],
        BASELINE: [(1e-3, 30.0)],
    }
)


def test_cheapest_method_ratio_to_the_next_and_to_velocity_verlet():
    best = analysis.cheapest(CURVES, SCENE, 1e-3)
    assert (best.method, best.runner_up) == ("rk4", CANDIDATE)
    assert best.cost == pytest.approx(0.5)
    assert best.ratio_to_next == pytest.approx(2.0)
    assert best.ratio_to_baseline == pytest.approx(60.0)
    assert not best.within_noise

    best = analysis.cheapest(CURVES, SCENE, 1e-6)
    assert (best.method, best.runner_up) == ("rk4", CANDIDATE)
    assert best.cost == pytest.approx(2.0)
    assert best.ratio_to_next == pytest.approx(2.0)
    assert best.ratio_to_baseline is None  # velocity_verlet does not reach 1e-6


def test_costs_at_an_error_leave_out_methods_that_do_not_reach_it():
    assert set(analysis.costs_at(CURVES, SCENE, 1e-3)) == {CANDIDATE, "rk4", BASELINE}
    assert set(analysis.costs_at(CURVES, SCENE, 1e-6)) == {CANDIDATE, "rk4"}
    assert set(analysis.costs_at(CURVES, SCENE, 1e-9)) == {"rk4"}
    assert analysis.costs_at(CURVES, "other scene", 1e-3) == {}


def test_cheapest_alone_has_no_runner_up():
    best = analysis.cheapest(CURVES, SCENE, 1e-9)
    assert best.method == "rk4"
    assert best.runner_up is None and best.ratio_to_next is None
    assert not best.within_noise


def test_no_method_reaches_the_error():
    assert analysis.cheapest(CURVES, SCENE, 1e-12) is None
    assert analysis.cheapest(CURVES, "other scene", 1e-3) is None


def test_the_velocity_verlet_baseline_can_be_the_cheapest():
    best = analysis.cheapest(curves_of(**{BASELINE: [(1e-3, 1.0)], "rk4": [(1e-3, 3.0)]}), SCENE, 1e-3)
    assert best.method == BASELINE
    assert best.ratio_to_baseline == 1.0
    assert best.ratio_to_next == pytest.approx(3.0)


@pytest.mark.parametrize(
    ("runner_up_cost", "within_noise"),
    [(0.5, True), (0.52, True), (0.545, True), (0.56, False), (0.75, False)],
)
def test_a_runner_up_less_than_10_percent_dearer_is_a_tie_within_noise(runner_up_cost, within_noise):
    """rk4 costs 0.5; the runner-up 0.5 (1.00x), 0.52 (1.04x), 0.545 (1.09x), 0.56 (1.12x), 0.75 (1.5x)."""
    curves = curves_of(rk4=[(1e-3, 0.5)], dopri5=[(1e-3, runner_up_cost)])
    best = analysis.cheapest(curves, SCENE, 1e-3)
    assert best.method == "rk4"
    assert best.ratio_to_next == pytest.approx(runner_up_cost / 0.5)
    assert best.within_noise is within_noise


def test_exactly_equal_costs_keep_the_order_of_the_rows():
    curves = curves_of(dopri5=[(1e-3, 0.5)], rk4=[(1e-3, 0.5)])
    best = analysis.cheapest(curves, SCENE, 1e-3)
    assert (best.method, best.runner_up, best.ratio_to_next) == ("dopri5", "rk4", 1.0)
    assert best.within_noise


# ---------------------------------------------------------------------------------------------
# Goal (b): the default's cost over the cheapest's


def test_ratio_to_cheapest():
    assert analysis.ratio_to_cheapest(CURVES, SCENE, 1e-3, CANDIDATE) == (pytest.approx(2.0), "rk4")
    assert analysis.ratio_to_cheapest(CURVES, SCENE, 1e-6, CANDIDATE) == (pytest.approx(2.0), "rk4")
    assert analysis.ratio_to_cheapest(CURVES, SCENE, 1e-9, CANDIDATE) is None  # it does not reach 1e-9
    assert analysis.ratio_to_cheapest(CURVES, SCENE, 1e-9, "rk4") == (1.0, "rk4")


def test_goal_ratio_counts_only_cells_the_method_reaches():
    curves = dict(CURVES)
    # On a second scene the default is the only method: ratio 1 wherever it reaches.
    curves[("t", CANDIDATE)] = Curve.from_points([(1e-9, 5.0), (1e-3, 1.0)])
    errors = [1e-3, 1e-6, 1e-9]
    # s: 2.0 (missed), 2.0 (missed), unreached; t: 1.0 three times.
    assert analysis.goal_ratio_met(curves, [SCENE, "t"], errors, CANDIDATE, 1.5) == (3, 5)
    assert analysis.goal_ratio_met(curves, [SCENE, "t"], errors, CANDIDATE, 2.5) == (5, 5)
    assert analysis.goal_ratio_met(curves, [SCENE], [1e-9, 1e-12], CANDIDATE, 1.5) == (0, 0)


# ---------------------------------------------------------------------------------------------
# Goal (a): the default's speed-up over scipy DOP853


def test_speedup_over_the_peer():
    metric = Metric({SCENE: COMM_STEP}, {SCENE: 1e-14})
    rows = [run(CANDIDATE, 1e-9, 1e-8), run(CANDIDATE_PEER, 1e-9, 2e-5)]  # 1e-6 and 2e-3 s/sim s
    curves = analysis.build_curves(rows, metric)
    result = analysis.speedup(rows, curves, metric, SCENE, 1e-8)
    assert result.value == pytest.approx(2000.0)
    assert not result.lower_bound


def test_speedup_is_a_lower_bound_when_every_peer_run_timed_out():
    metric = Metric({SCENE: COMM_STEP}, {SCENE: 1e-14})
    rows = [
        run(CANDIDATE, 1e-9, 1e-8),  # 1e-6 s per simulated second
        run(CANDIDATE_PEER, None, None, status="timeout", above=0.02),
        run(CANDIDATE_PEER, None, None, status="timeout", above=0.01),
    ]
    curves = analysis.build_curves(rows, metric)
    # The peer needed more than min(0.02, 0.01) s per 0.01 s step = 1 s per simulated second.
    assert analysis.timeout_cost_floor(rows, metric, SCENE, CANDIDATE_PEER) == pytest.approx(1.0)
    result = analysis.speedup(rows, curves, metric, SCENE, 1e-8)
    assert result.lower_bound
    assert result.peer_floor == pytest.approx(1.0)
    assert result.value == pytest.approx(1e6)


def test_no_speedup_when_the_peer_neither_reaches_nor_always_times_out():
    metric = Metric({SCENE: COMM_STEP}, {SCENE: 1e-14})
    rows = [
        run(CANDIDATE, 1e-9, 1e-8),
        run(CANDIDATE_PEER, 1e-6, 1e-5),  # only reaches 1e-6
        run(CANDIDATE_PEER, None, None, status="timeout", above=0.02),
    ]
    curves = analysis.build_curves(rows, metric)
    assert analysis.timeout_cost_floor(rows, metric, SCENE, CANDIDATE_PEER) is None
    assert analysis.speedup(rows, curves, metric, SCENE, 1e-8).value is None


def test_no_speedup_when_the_default_does_not_reach_the_error():
    metric = Metric({SCENE: COMM_STEP}, {SCENE: 1e-14})
    rows = [run(CANDIDATE, 1e-6, 1e-8), run(CANDIDATE_PEER, None, None, status="timeout", above=0.02)]
    curves = analysis.build_curves(rows, metric)
    result = analysis.speedup(rows, curves, metric, SCENE, 1e-8)
    assert result.value is None and not result.lower_bound


# ---------------------------------------------------------------------------------------------
# How summary.md shows it


def test_cheapest_table_cells():
    curves = dict(CURVES)
    curves[(SCENE, "dopri5")] = Curve.from_points([(1e-3, 0.52)])  # 1.04x rk4 at 1e-3: a tie
    lines = report.cheapest_table(curves, [types.SimpleNamespace(name=SCENE)])
    assert lines[2] == f"| {SCENE} | 1e-03 | rk4 | 0.5 | dopri5 | 1.04x (within noise) | 60x |"
    assert lines[3] == f"| {SCENE} | 1e-06 | rk4 | 2 | {CANDIDATE} | 2x | n/a |"
    assert lines[4] == f"| {SCENE} | 1e-09 | rk4 | 8 | n/a | n/a | n/a |"
    lines = report.cheapest_table({}, [types.SimpleNamespace(name=SCENE)])
    assert lines[2] == f"| {SCENE} | 1e-03 | (no method reaches it) | | | | |"

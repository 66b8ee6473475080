"""Step 3 of the study: scipy's ``solve_ivp`` (RK45, DOP853, LSODA, Radau) as peers, timed.

Every method runs over the sweep of rtol (atol = rtol * scale of the reference) on the same
co-simulation as the FMU (restarted at every communication point with the new inputs) and is
measured with the same error as the Rust rows.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence

import numpy as np

from .runs import SCIPY_METHODS, SCIPY_PREFIX, Row
from .scenes import BenchScene, BudgetExceeded, Reference, cosimulate, trajectory_error

#: Wall-clock budget of one scipy run; beyond it the run is recorded as `timeout`.
FULL_BUDGET_S, QUICK_BUDGET_S = 10.0, 2.0
#: Short runs are repeated until at least this much time has been measured.
MIN_MEASUREMENT_S = 0.05




def timed_run(scene: BenchScene, method: str, rtol: float, atol: np.ndarray, budget: float):
    """(states, steps, seconds per run): one guarded run, then repeats up to MIN_MEASUREMENT_S.

    The first run carries the budget guard and its time is used as is when it already lasts
    MIN_MEASUREMENT_S; shorter runs are repeated (unguarded) and the mean time is taken.
    Raises BudgetExceeded or RuntimeError.
    """
    start = time.perf_counter()
    states, steps = cosimulate(scene, method, rtol, atol, deadline=start + budget)
    seconds = time.perf_counter() - start
    if seconds < MIN_MEASUREMENT_S:
        repeats = math.ceil(MIN_MEASUREMENT_S / max(seconds, 1e-9))
        start = time.perf_counter()
        for _ in range(repeats):
            cosimulate(scene, method, rtol, atol)
        seconds = (time.perf_counter() - start) / repeats
    return states, steps, seconds


def scipy_sweep(
    scene: BenchScene, reference: Reference, rtols: Sequence[float], budget: float
) -> list[Row]:
    """Rows of every scipy method and rtol on one scene.

    The cost of a method does not fall as rtol tightens, so once a run exceeds the budget the
    tighter tolerances of that method are recorded as `timeout` without being run.
    """
    rows = []
    scale = reference.scale
    for method in SCIPY_METHODS:
        timed_out = False
        for rtol in rtols:
            row = Row(scene.name, SCIPY_PREFIX + method, "tolerance", rtol, None, None, None, "timeout",
                      seconds_per_step_above=budget / scene.n_steps)
            if not timed_out:
                try:
                    states, steps, seconds = timed_run(scene, method, rtol, rtol * scale, budget)
                    row.error = trajectory_error(states, reference.states)
                    row.seconds_per_step = seconds / scene.n_steps
                    row.internal_steps_per_step = steps / scene.n_steps
                    row.status = "ok"
                except BudgetExceeded:
                    timed_out = True
                except RuntimeError as e:
                    print(f"  {scene.name} {method} rtol={rtol:g}: {e}")
                    row.status = "error"
            rows.append(row)
    return rows


def run_scipy(scenes: Sequence[BenchScene], references: dict, rtols: Sequence[float], budget: float) -> list[Row]:
    """scipy rows of all scenes, with a one-line progress report per scene."""
    print(f"\n== scipy peers: {', '.join(SCIPY_METHODS)}; rtol {max(rtols):g} .. {min(rtols):g}; "
          f"budget {budget:g} s per run ==")
    rows = []
    for scene in scenes:
        start = time.perf_counter()
        scene_rows = scipy_sweep(scene, references[scene.name], rtols, budget)
        counts = {s: sum(r.status == s for r in scene_rows) for s in ("ok", "timeout", "error")}
        print(f"{scene.name:<14}{time.perf_counter() - start:7.1f} s  "
              + ", ".join(f"{n} {s}" for s, n in counts.items() if n))
        rows += scene_rows
    return rows

#!/usr/bin/env python3
"""Work-precision benchmark of the ParticleDrag integrators against scipy's ``solve_ivp``.

A benchmark, not a test: it prints and writes numbers; nothing passes or fails.

    python benches/work_precision.py            # full run (all scenes, rtol 1e-3 .. 1e-12)
    python benches/work_precision.py --quick    # smoke run (two scenes, four tolerances)
    python benches/work_precision.py --skip-cargo   # reuse target/bench/rust_runs.csv

Steps (all outputs under ``target/bench/``):

1. References. For every scene of ``benches/scenes.json`` the trajectory at the communication
   points t_k = k*comm_step, k = 0..N, restarting the integration at every t_k with the fluid
   velocity u_f(t_k) held over [t_k, t_{k+1}] (what an FMI co-simulation master such as fmpy
   does). Written to ``reference/<scene>.csv`` (``t,x,y,z,vx,vy,vz``, repr floats) and checked
   against a second scipy method (and, on stiff scenes, a closed form).
2. Rust runs: ``cargo bench --bench work_precision -- target/bench/reference
   target/bench/rust_runs.csv`` (plus ``--quick`` in quick mode). If it fails or writes no
   CSV, that is reported and the run goes on with the scipy rows only.
3. scipy peers: RK45, DOP853, LSODA and Radau over rtol = 1e-3 .. 1e-12, atol = rtol * scale,
   with the same restarts and the same error measure as the Rust rows.
4. ``work_precision.csv``: all rows plus ``speedup_vs_lammps`` (cost of velocity_verlet at the
   same error divided by the row's cost).
5. ``work_precision.png`` (and, on a full run, ``docs/work_precision.png``): one log-log panel per scene.
6. ``summary.md``: cheapest method per scene and error level, and the exponential-Rosenbrock
   goals.

Error of a run (identical to the Rust bench): with P = max_k |x_ref,k|_inf and
V = max_k |v_ref,k|_inf,

    error = max_{k >= 1} max(|x_k - x_ref,k|_inf / P, |v_k - v_ref,k|_inf / V).

Cost of a run: wall-clock seconds per simulated second, seconds_per_step / comm_step.
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import json
import math
import pathlib
import shutil
import subprocess
import sys
import textwrap
import time
from typing import Callable, Iterable, Sequence

import numpy as np
from scipy.integrate import solve_ivp

REPO = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tests" / "python"))
import reference as ref  # noqa: E402  (the independent numpy/scipy model of the FMU)

SCENES_PATH = REPO / "benches" / "scenes.json"
OUT_DIR = REPO / "target" / "bench"
REFERENCE_DIR = OUT_DIR / "reference"
RUST_CSV = OUT_DIR / "rust_runs.csv"
COMBINED_CSV = OUT_DIR / "work_precision.csv"
PLOT_PATH = OUT_DIR / "work_precision.png"
DOCS_PLOT_PATH = REPO / "docs" / "work_precision.png"
SUMMARY_PATH = OUT_DIR / "summary.md"

ROW_FIELDS = [
    "scene",
    "method",
    "parameter_kind",
    "parameter",
    "error",
    "seconds_per_step",
    "internal_steps_per_step",
    "status",
]
COMBINED_FIELDS = ROW_FIELDS + ["speedup_vs_lammps"]

#: Rust methods in plotting order (the bench may add others; they are plotted after these).
RUST_METHODS = [
    "exponential_rosenbrock",
    "exponential_rosenbrock_43",
    "exponential_euler",
    "velocity_verlet",
    "explicit_euler",
    "rk4",
    "dopri5",
]
SCIPY_METHODS = ["RK45", "DOP853", "LSODA", "Radau"]
SCIPY_PREFIX = "scipy_"
#: The LAMMPS-like baseline of the speed-up column and the summary.
BASELINE = "velocity_verlet"
#: The method whose goals the summary checks.
CANDIDATE = "exponential_rosenbrock"
CANDIDATE_PEER = SCIPY_PREFIX + "DOP853"

#: Reference: tight tolerances (atol = REFERENCE_RTOL * scale, per component).
REFERENCE_RTOL = 1e-13
#: The reference is trusted when its check method agrees to this (same error measure).
REFERENCE_AGREEMENT = 1e-12
#: A scene is stiff when its duration spans more Stokes relaxation times than this: an explicit
#: method is then held to steps of order tau by stability, i.e. > 1e4 steps for the run.
STIFF_RELAXATION_TIMES = 1e4
#: After this many Stokes times the velocity deviation from terminal is < e^-50 ~ 2e-22 of its
#: start (the Schiller-Naumann term only speeds the relaxation up): see settled_trajectory.
SETTLING_TIMES = 50.0
#: Pilot run that only sizes the absolute tolerances of the reference.
PILOT_METHOD, PILOT_RTOL = "LSODA", 1e-8

FULL_RTOLS = [10.0**-e for e in range(3, 13)]
QUICK_RTOLS = [1e-3, 1e-6, 1e-9, 1e-12]
QUICK_SCENES = ["intermediate", "stiff"]
#: Wall-clock budget of one scipy run; beyond it the run is recorded as `timeout`.
FULL_BUDGET_S, QUICK_BUDGET_S = 10.0, 2.0
#: Short runs are repeated until at least this much time has been measured.
MIN_MEASUREMENT_S = 0.05

#: Summary error levels.
SUMMARY_ERRORS = [1e-3, 1e-6, 1e-9]
GOAL_SPEEDUP_ERROR = 1e-8
GOAL_RATIO_ERRORS = [10.0**-e for e in range(3, 11)]
GOAL_RATIO = 1.5

#: Safety net for the Rust bench (it compiles first).
CARGO_TIMEOUT_S = 30 * 60


# ---------------------------------------------------------------------------------------------
# Scenes


@dataclasses.dataclass(frozen=True)
class BenchScene:
    """One scene of scenes.json: the physical model plus the co-simulation set-up."""

    name: str
    title: str
    model: ref.Scene
    comm_step: float
    n_steps: int
    fluid_velocity: dict

    def times(self) -> np.ndarray:
        """Communication points t_k = k * comm_step, k = 0..N."""
        return np.arange(self.n_steps + 1) * self.comm_step

    def fluid_velocity_at(self, t: float) -> np.ndarray:
        """u_f(t): constant, or offset + amplitude * sin(omega t)."""
        spec = self.fluid_velocity
        if spec["kind"] == "constant":
            return ref.vec3(spec["value"])
        if spec["kind"] == "sine":
            return ref.vec3(spec["offset"]) + ref.vec3(spec["amplitude"]) * math.sin(spec["omega"] * t)
        raise ValueError(f"scene {self.name}: unknown fluid_velocity kind {spec['kind']!r}")

    def fluid_at(self, t: float) -> ref.Fluid:
        """The fluid inputs held over the communication step that starts at t."""
        return ref.Fluid(
            tuple(self.fluid_velocity_at(t)), self.model.fluid_density, self.model.fluid_viscosity
        )

    def initial_state(self) -> np.ndarray:
        """y0 = (x0, v0)."""
        return np.concatenate((ref.vec3(self.model.initial_position), ref.vec3(self.model.initial_velocity)))

    @property
    def tau(self) -> float:
        """Stokes relaxation time, the longest relaxation time of the particle."""
        return self.model.tau()

    @property
    def duration(self) -> float:
        return self.n_steps * self.comm_step

    @property
    def stiff(self) -> bool:
        """True when explicit methods are stability-limited to far more steps than accuracy needs."""
        return self.duration / self.tau > STIFF_RELAXATION_TIMES


def load_scenes(path: pathlib.Path = SCENES_PATH) -> list[BenchScene]:
    """Parse scenes.json into BenchScenes."""
    scenes = []
    for s in json.loads(path.read_text()):
        gravity = s["gravity"]
        model = ref.Scene(
            radius=s["particle"]["radius"],
            particle_density=s["particle"]["density"],
            initial_position=tuple(s["initial_position"]),
            initial_velocity=tuple(s["initial_velocity"]),
            gravity_enabled=gravity is not None,
            gravity=tuple(gravity) if gravity is not None else (0.0, 0.0, 0.0),
            buoyancy_enabled=bool(s["buoyancy"]),
            fluid_density=s["fluid"]["density"],
            fluid_viscosity=s["fluid"]["viscosity"],
        )
        scenes.append(
            BenchScene(
                name=s["name"],
                title=s.get("title", s["name"]),
                model=model,
                comm_step=float(s["comm_step"]),
                n_steps=int(round(s["duration"] / s["comm_step"])),
                fluid_velocity=s["fluid_velocity"],
            )
        )
    return scenes


# ---------------------------------------------------------------------------------------------
# Co-simulation with solve_ivp


class BudgetExceeded(Exception):
    """Raised from inside the right-hand side when a run overruns its wall-clock budget."""


def with_deadline(rhs: Callable, deadline: float) -> Callable:
    """`rhs` that raises BudgetExceeded once time.perf_counter() passes `deadline`."""

    def guarded(t, y):
        if time.perf_counter() > deadline:
            raise BudgetExceeded
        return rhs(t, y)

    return guarded


def cosimulate(
    scene: BenchScene,
    method: str,
    rtol: float,
    atol: np.ndarray,
    deadline: float | None = None,
) -> tuple[np.ndarray, int]:
    """States at all communication points (shape (N+1, 6)) and the total accepted steps.

    Each communication step [t_k, t_k + comm_step] is a fresh solve_ivp call in local time
    [0, comm_step] from the previous end state, with the fluid frozen at u_f(t_k): the
    semantics of fmi2DoStep under a fixed-step master.
    """
    states = np.empty((scene.n_steps + 1, 6))
    states[0] = y = scene.initial_state()
    steps = 0
    for k, t_k in enumerate(scene.times()[:-1]):
        rhs = ref._rhs_factory(scene.model, scene.fluid_at(t_k))
        if deadline is not None:
            rhs = with_deadline(rhs, deadline)
        sol = solve_ivp(rhs, (0.0, scene.comm_step), y, method=method, rtol=rtol, atol=atol)
        if not sol.success:
            raise RuntimeError(f"{method} failed in step {k}: {sol.message}")
        y = sol.y[:, -1]
        states[k + 1] = y
        steps += len(sol.t) - 1
    return states, steps


def normalisation(states: np.ndarray) -> tuple[float, float]:
    """(P, V) = (max_k |x_k|_inf, max_k |v_k|_inf) of a trajectory."""
    return float(np.abs(states[:, :3]).max()), float(np.abs(states[:, 3:]).max())


def component_scale(p: float, v: float) -> np.ndarray:
    """Per-component scale (P, P, P, V, V, V): atol = tolerance * scale."""
    return np.array([p] * 3 + [v] * 3)


def trajectory_error(states: np.ndarray, reference: np.ndarray) -> float:
    """max over k >= 1 of max(|x_k - x_ref,k|_inf / P, |v_k - v_ref,k|_inf / V)."""
    p, v = normalisation(reference)
    dx = np.abs(states[1:, :3] - reference[1:, :3]).max() / p
    dv = np.abs(states[1:, 3:] - reference[1:, 3:]).max() / v
    return float(max(dx, dv))


# ---------------------------------------------------------------------------------------------
# References


@dataclasses.dataclass
class Reference:
    """The reference trajectory of a scene and how it was obtained and checked."""

    states: np.ndarray
    method: str
    seconds: float
    checks: dict  # check name -> error measure of (check - reference)

    @property
    def scale(self) -> np.ndarray:
        return component_scale(*normalisation(self.states))


def pilot_scale(scene: BenchScene) -> np.ndarray:
    """Component scale (P, V) from a cheap LSODA run, to size the reference's atol.

    The pilot's own atol comes from the largest physical speed v (initial, fluid, terminal
    slip) and the distance x = v * min(tau, duration); it only has to get P and V right to a
    few per cent, which rtol = 1e-8 does.
    """
    model = scene.model
    terminal_slip = ref.terminal_slip_speed(
        model.radius,
        model.particle_density,
        model.fluid_density,
        model.fluid_viscosity,
        float(ref.norm3(ref.vec3(model.gravity))) if model.gravity_enabled else 0.0,
        model.buoyancy_enabled,
    )
    fluid_speeds = [float(np.abs(scene.fluid_velocity_at(t)).max()) for t in scene.times()]
    v = max([float(np.abs(scene.initial_state()[3:]).max()), terminal_slip] + fluid_speeds)
    x = v * min(scene.tau, scene.duration)
    states, _ = cosimulate(scene, PILOT_METHOD, PILOT_RTOL, PILOT_RTOL * component_scale(x, v))
    return component_scale(*normalisation(states))


def settled_trajectory(scene: BenchScene, atol: np.ndarray) -> np.ndarray:
    """Closed-form check for steps much longer than the relaxation time (the stiff scene).

    Over each step the initial transient is integrated with DOP853 (rtol 1e-13) for
    SETTLING_TIMES Stokes times only; by then v equals the terminal velocity
    u_f + s a/|a| (s from brentq in reference.terminal_slip_speed) to ~e^-50, so the rest of
    the step is exact: v = v_term, x += v_term (h - t_settle).
    """
    t_settle = SETTLING_TIMES * scene.tau
    assert t_settle < scene.comm_step, "settled_trajectory needs comm_step >> tau"
    states = np.empty((scene.n_steps + 1, 6))
    states[0] = y = scene.initial_state()
    for k, t_k in enumerate(scene.times()[:-1]):
        fluid = scene.fluid_at(t_k)
        rhs = ref._rhs_factory(scene.model, fluid)
        sol = solve_ivp(rhs, (0.0, t_settle), y, method="DOP853", rtol=REFERENCE_RTOL, atol=atol)
        if not sol.success:
            raise RuntimeError(f"settling transient failed in step {k}: {sol.message}")
        v_term = ref.terminal_velocity(dataclasses.replace(scene.model, fluid_velocity=fluid.velocity))
        x = sol.y[:3, -1] + v_term * (scene.comm_step - t_settle)
        states[k + 1] = y = np.concatenate((x, v_term))
    return states


def compute_reference(scene: BenchScene) -> Reference:
    """Reference trajectory at REFERENCE_RTOL, cross-checked by an independent method.

    Non-stiff scenes: DOP853 (the most accurate explicit scipy method), checked with Radau.
    Stiff scenes (duration >> tau): DOP853 is limited by stability to steps of a few tau
    whatever rtol (for the 0.1 um particle ~5e5 steps, ~1e7 Python-level right-hand sides,
    minutes), so the reference is Radau (implicit, L-stable: ~200 steps per communication
    step, well under a second), checked with LSODA (BDF in its stiff phase) and with the
    settled closed form, which does not depend on any stiff integrator.
    """
    atol = REFERENCE_RTOL * pilot_scale(scene)
    primary, check = ("Radau", "LSODA") if scene.stiff else ("DOP853", "Radau")
    start = time.perf_counter()
    states, _ = cosimulate(scene, primary, REFERENCE_RTOL, atol)
    seconds = time.perf_counter() - start
    checks = {check: trajectory_error(cosimulate(scene, check, REFERENCE_RTOL, atol)[0], states)}
    if scene.comm_step > SETTLING_TIMES * scene.tau:
        checks["settled closed form"] = trajectory_error(settled_trajectory(scene, atol), states)
    return Reference(states, f"{primary} rtol={REFERENCE_RTOL:g}", seconds, checks)


def write_reference_csv(scene: BenchScene, reference: Reference, directory: pathlib.Path) -> pathlib.Path:
    """target/bench/reference/<scene>.csv: t,x,y,z,vx,vy,vz in full (repr) precision."""
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / f"{scene.name}.csv"
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["t", "x", "y", "z", "vx", "vy", "vz"])
        for t, state in zip(scene.times(), reference.states):
            w.writerow([repr(float(t))] + [repr(float(c)) for c in state])
    return path


def build_references(scenes: Sequence[BenchScene]) -> dict[str, Reference]:
    """Compute, check, write and report the reference of every scene."""
    print("== References ==")
    print(f"{'scene':<14}{'method':<20}{'seconds':>9}  check (difference, error measure)")
    references = {}
    for scene in scenes:
        reference = compute_reference(scene)
        write_reference_csv(scene, reference, REFERENCE_DIR)
        checks = ", ".join(f"{name}: {diff:.2e}" for name, diff in reference.checks.items())
        worst = max(reference.checks.values())
        verdict = "ok" if worst <= REFERENCE_AGREEMENT else f"WARNING > {REFERENCE_AGREEMENT:g}"
        print(f"{scene.name:<14}{reference.method:<20}{reference.seconds:9.2f}  {checks}  [{verdict}]")
        references[scene.name] = reference
    print(f"written to {REFERENCE_DIR.relative_to(REPO)}/")
    return references


# ---------------------------------------------------------------------------------------------
# Rows


@dataclasses.dataclass
class Row:
    """One run: a CSV row of rust_runs.csv / work_precision.csv."""

    scene: str
    method: str
    parameter_kind: str
    parameter: float
    error: float | None
    seconds_per_step: float | None
    internal_steps_per_step: float | None
    status: str
    speedup_vs_lammps: float | None = None
    #: For `timeout` rows: the run needed more than this (budget / N); not written to CSV.
    seconds_per_step_above: float | None = None

    @property
    def usable(self) -> bool:
        """ok, with a finite error and a finite positive time: a point of a work-precision curve."""
        return (
            self.status == "ok"
            and self.error is not None
            and self.seconds_per_step is not None
            and math.isfinite(self.error)
            and math.isfinite(self.seconds_per_step)
            and self.error >= 0.0
            and self.seconds_per_step > 0.0
        )

    def as_csv(self, fields: Sequence[str]) -> list[str]:
        def fmt(value):
            if value is None:
                return ""
            return repr(float(value)) if isinstance(value, (float, int)) else str(value)

        return [fmt(getattr(self, name)) for name in fields]


def _optional_float(text: str) -> float | None:
    """float(text), or None for an empty cell."""
    text = (text or "").strip()
    return float(text) if text else None


def read_rows(path: pathlib.Path) -> list[Row]:
    """Rows of a CSV in the ROW_FIELDS format (the Rust bench's output)."""
    with path.open(newline="") as f:
        reader = csv.DictReader(f)
        missing = set(ROW_FIELDS) - set(reader.fieldnames or [])
        if missing:
            raise ValueError(f"{path}: missing columns {sorted(missing)}")
        return [
            Row(
                scene=r["scene"],
                method=r["method"],
                parameter_kind=r["parameter_kind"],
                parameter=float(r["parameter"]),
                error=_optional_float(r["error"]),
                seconds_per_step=_optional_float(r["seconds_per_step"]),
                internal_steps_per_step=_optional_float(r["internal_steps_per_step"]),
                status=r["status"].strip(),
            )
            for r in reader
        ]


def write_rows(path: pathlib.Path, rows: Iterable[Row], fields: Sequence[str]) -> None:
    """Write rows with the given columns."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(fields)
        for row in rows:
            w.writerow(row.as_csv(fields))


# ---------------------------------------------------------------------------------------------
# Rust runs


def run_rust_bench(quick: bool) -> str | None:
    """cargo bench --bench work_precision -- <reference dir> <rust_runs.csv>.

    Returns None on success, else why it did not succeed.

    Any old rust_runs.csv is removed first so that a failed run cannot pass off stale rows.
    In quick mode `--quick` is passed on, for the Rust bench's own shorter sweep.
    """
    print("\n== Rust runs: cargo bench --bench work_precision ==", flush=True)
    if not (REPO / "benches" / "work_precision.rs").exists():
        reason = "benches/work_precision.rs does not exist (yet)"
        print(reason)
        return reason
    RUST_CSV.unlink(missing_ok=True)
    command = [
        "cargo", "bench", "--bench", "work_precision", "--",
        str(REFERENCE_DIR.relative_to(REPO)), str(RUST_CSV.relative_to(REPO)),
    ] + (["--quick"] if quick else [])
    print(" ".join(command), flush=True)
    start = time.perf_counter()
    try:
        result = subprocess.run(command, cwd=REPO, timeout=CARGO_TIMEOUT_S)
    except (OSError, subprocess.TimeoutExpired) as e:
        reason = f"cargo bench could not run: {e}"
        print(reason)
        return reason
    print(f"cargo bench: exit code {result.returncode}, {time.perf_counter() - start:.1f} s")
    if result.returncode != 0:
        reason = f"cargo bench FAILED (exit code {result.returncode})"
        print(f"{reason}: continuing with the scipy rows only.")
        return reason
    return None


def load_rust_rows(scene_names: Sequence[str]) -> list[Row]:
    """The Rust rows of the selected scenes, or [] (with a message) if there are none."""
    if not RUST_CSV.exists():
        print(f"{RUST_CSV.relative_to(REPO)} is absent: continuing with the scipy rows only.")
        return []
    try:
        rows = read_rows(RUST_CSV)
    except (ValueError, KeyError) as e:
        print(f"cannot read {RUST_CSV.relative_to(REPO)} ({e}): continuing with the scipy rows only.")
        return []
    selected = [r for r in rows if r.scene in scene_names]
    unknown = sorted({r.method for r in rows} - set(RUST_METHODS))
    print(f"{len(selected)} Rust rows ({len(rows)} in the file)"
          + (f"; methods not in the brief's list: {unknown}" if unknown else ""))
    return selected


# ---------------------------------------------------------------------------------------------
# scipy peers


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
    def from_points(cls, points: Iterable[tuple[float, float]]) -> "Curve | None":
        envelope = []
        for error, cost in sorted(points):
            if not envelope or cost < envelope[-1][1]:
                envelope.append((error, cost))
        if not envelope:
            return None
        errors, costs = zip(*envelope)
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
# Plot


def method_order(methods: Iterable[str]) -> list[str]:
    """Known Rust methods, other Rust methods, known scipy methods, other scipy methods."""
    methods = set(methods)
    scipy_known = [SCIPY_PREFIX + m for m in SCIPY_METHODS]
    others = sorted(methods - set(RUST_METHODS) - set(scipy_known))
    return (
        [m for m in RUST_METHODS if m in methods]
        + [m for m in others if not m.startswith(SCIPY_PREFIX)]
        + [m for m in scipy_known if m in methods]
        + [m for m in others if m.startswith(SCIPY_PREFIX)]
    )


def plot(rows: Sequence[Row], scenes: Sequence[BenchScene], metric: Metric, path: pathlib.Path) -> None:
    """One log-log panel per scene: error vs seconds per simulated second, a curve per method.

    Points are joined in order of work (internal steps per communication step, then coarse
    to fine parameter). Rust methods solid, scipy dashed; each method keeps its colour in
    every panel.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    methods = method_order(r.method for r in rows)
    palette = list(plt.get_cmap("tab10").colors) + list(plt.get_cmap("Dark2").colors)
    colours = {m: palette[i % len(palette)] for i, m in enumerate(methods)}
    markers = "osD^v<>ph*"
    columns = min(3, len(scenes))
    nrows = math.ceil(len(scenes) / columns)
    fig, axes = plt.subplots(
        nrows, columns, figsize=(5.2 * columns, 4.0 * nrows + 1.2), squeeze=False, layout="constrained"
    )
    handles = {}
    for ax, scene in zip(axes.flat, scenes):
        for i, method in enumerate(methods):
            pts = sorted(
                (r for r in rows if r.scene == scene.name and r.method == method and r.usable),
                key=lambda r: (r.internal_steps_per_step or 0.0, -r.parameter),
            )
            if not pts:
                continue
            (line,) = ax.loglog(
                [metric.error(r) for r in pts],
                [metric.cost(r) for r in pts],
                linestyle="--" if method.startswith(SCIPY_PREFIX) else "-",
                marker=markers[i % len(markers)],
                markersize=4,
                color=colours[method],
                label=method,
            )
            handles.setdefault(method, line)
        ax.set_title(textwrap.fill(f"{scene.name}: {scene.title}", 55), fontsize=9)
        ax.axvline(metric.error_floors[scene.name], color="grey", linewidth=0.8, linestyle=":")
        ax.set_xlabel("error (max relative, position and velocity)")
        ax.set_ylabel("wall seconds per simulated second")
        ax.grid(True, which="major", alpha=0.4)
        ax.grid(True, which="minor", alpha=0.1)
    for ax in list(axes.flat)[len(scenes):]:
        ax.set_visible(False)
    ncol = min(5, max(1, len(handles)))
    fig.legend(
        [handles[m] for m in methods if m in handles],
        [m for m in methods if m in handles],
        loc="outside lower center",
        ncol=ncol,
        fontsize=9,
        frameon=False,
    )
    fig.suptitle(
        "Work-precision: ParticleDrag integrators (solid) vs scipy solve_ivp (dashed)\n"
        "dotted line: accuracy of the reference (smaller errors are drawn on it)",
        fontsize=11,
    )
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)
    plt.close(fig)


# ---------------------------------------------------------------------------------------------
# Summary


def costs_at(curves: dict, scene: str, error: float) -> dict[str, float]:
    """method -> interpolated cost at `error`, for the methods whose curve reaches it."""
    out = {}
    for (s, method), curve in curves.items():
        if s == scene:
            cost = curve.cost(error)
            if cost is not None:
                out[method] = cost
    return out


def fmt_ratio(numerator: float | None, denominator: float | None) -> str:
    """numerator/denominator as '3.1x', or 'n/a' when either is missing."""
    if numerator is None or denominator is None:
        return "n/a"
    return f"{numerator / denominator:.3g}x"


def cheapest_table(curves: dict, scenes: Sequence[BenchScene]) -> list[str]:
    """Markdown: cheapest method per scene and error level, vs runner-up and velocity_verlet."""
    lines = [
        "| scene | error | cheapest | cost [s/sim s] | runner-up | cheaper than runner-up | "
        f"cheaper than {BASELINE} |",
        "|---|---|---|---|---|---|---|",
    ]
    for scene in scenes:
        for error in SUMMARY_ERRORS:
            ranked = sorted(costs_at(curves, scene.name, error).items(), key=lambda kv: kv[1])
            if not ranked:
                lines.append(f"| {scene.name} | {error:.0e} | (no method reaches it) | | | | |")
                continue
            best, best_cost = ranked[0]
            runner, runner_cost = ranked[1] if len(ranked) > 1 else ("n/a", None)
            baseline_cost = dict(ranked).get(BASELINE)
            lines.append(
                f"| {scene.name} | {error:.0e} | {best} | {best_cost:.3g} | {runner} | "
                f"{fmt_ratio(runner_cost, best_cost)} | {fmt_ratio(baseline_cost, best_cost)} |"
            )
    return lines


def unreached_reason(rows: Sequence[Row], curves: dict, scene: str, method: str, error: float) -> str | None:
    """Why `method` has no cost at `error` on `scene` (None if it has one)."""
    curve = curves.get((scene, method))
    if curve is not None:
        return None if curve.reaches(error) else f"{method} reaches only {curve.errors[0]:.1e}"
    statuses = sorted({r.status for r in rows if r.scene == scene and r.method == method})
    return f"{method}: " + (f"no usable run ({'/'.join(statuses)})" if statuses else "no runs")


def timeout_cost_floor(rows: Sequence[Row], scene: BenchScene, method: str) -> float | None:
    """Lower bound on `method`'s cost (s per simulated s) when all its runs on `scene` timed out."""
    mine = [r for r in rows if r.scene == scene.name and r.method == method]
    if not mine or any(r.status != "timeout" or r.seconds_per_step_above is None for r in mine):
        return None
    return min(r.seconds_per_step_above for r in mine) / scene.comm_step


def goal_lines(rows: Sequence[Row], curves: dict, scenes: Sequence[BenchScene]) -> list[str]:
    """The two exponential-Rosenbrock goals: speed-up over DOP853, and cost ratio to the best."""
    lines = [
        f"Goal (a): speed-up of {CANDIDATE} over {CANDIDATE_PEER} at error {GOAL_SPEEDUP_ERROR:.0e} "
        "(per simulated second):",
        "",
    ]
    for scene in scenes:
        costs = costs_at(curves, scene.name, GOAL_SPEEDUP_ERROR)
        candidate, peer = costs.get(CANDIDATE), costs.get(CANDIDATE_PEER)
        reasons = [unreached_reason(rows, curves, scene.name, m, GOAL_SPEEDUP_ERROR) for m in (CANDIDATE, CANDIDATE_PEER)]
        text = fmt_ratio(peer, candidate)
        peer_floor = timeout_cost_floor(rows, scene, CANDIDATE_PEER)
        if candidate is not None and peer is None and peer_floor is not None:
            text = f">= {peer_floor / candidate:.3g}x"
            reasons = [f"every {CANDIDATE_PEER} run timed out: > {peer_floor:.3g} s per simulated second"]
        why = "; ".join(r for r in reasons if r)
        lines.append(f"- {scene.name}: {text}" + (f" ({why})" if why else ""))
    lines += [
        "",
        f"Goal (b): cost of {CANDIDATE} / cost of the cheapest method (goal <= {GOAL_RATIO}; "
        "'-' = it does not reach that error):",
        "",
        "| scene | " + " | ".join(f"{e:.0e}" for e in GOAL_RATIO_ERRORS) + " |",
        "|---|" + "---|" * len(GOAL_RATIO_ERRORS),
    ]
    met = total = 0
    for scene in scenes:
        cells = []
        for error in GOAL_RATIO_ERRORS:
            costs = costs_at(curves, scene.name, error)
            if CANDIDATE not in costs:
                cells.append("-")
                continue
            best = min(costs, key=costs.get)
            ratio = costs[CANDIDATE] / costs[best]
            ok = ratio <= GOAL_RATIO
            met, total = met + ok, total + 1
            cells.append(f"{ratio:.2f}" if ok else f"{ratio:.2f} ✗ ({best})")
        lines.append(f"| {scene.name} | " + " | ".join(cells) + " |")
    lines += ["", f"Goal (b) met in {met} of {total} cells where {CANDIDATE} reaches the error "
              f"(✗ = ratio > {GOAL_RATIO})."]
    return lines


def summary(rows: Sequence[Row], curves: dict, scenes: Sequence[BenchScene], notes: Sequence[str]) -> str:
    """The whole summary.md text."""
    lines = [
        "# Work-precision summary",
        "",
        "Cost = wall seconds per simulated second of one particle, interpolated (log-log) on the "
        "lower envelope of each method's (error, cost) points; a method qualifies at an error "
        "only if its curve reaches it.",
        "",
        *[f"- {n}" for n in notes],
        "",
        "## Cheapest method",
        "",
        *cheapest_table(curves, scenes),
        "",
        "## Goals",
        "",
        *goal_lines(rows, curves, scenes),
        "",
    ]
    return "\n".join(lines)


# ---------------------------------------------------------------------------------------------
# Main


def parse_args(argv: Sequence[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true",
                        help=f"smoke run: scenes {QUICK_SCENES}, rtol {QUICK_RTOLS}, budget {QUICK_BUDGET_S} s")
    parser.add_argument("--skip-cargo", action="store_true",
                        help=f"do not run cargo bench; use an existing {RUST_CSV.relative_to(REPO)}")
    return parser.parse_args(argv)


def main(argv: Sequence[str] | None = None) -> int:
    args = parse_args(argv)
    wall = time.perf_counter()
    all_scenes = load_scenes()
    scenes = [s for s in all_scenes if s.name in QUICK_SCENES] if args.quick else all_scenes
    rtols, budget = (QUICK_RTOLS, QUICK_BUDGET_S) if args.quick else (FULL_RTOLS, FULL_BUDGET_S)
    comm_steps = {s.name: s.comm_step for s in scenes}
    notes = [f"mode: {'quick' if args.quick else 'full'}; scenes: {', '.join(comm_steps)}"]

    # The Rust bench reads every scene's reference, so all of them are written even in --quick.
    references = build_references(all_scenes)

    if args.skip_cargo:
        print(f"\n== Rust runs: skipped (--skip-cargo), using {RUST_CSV.relative_to(REPO)} ==")
    elif (failure := run_rust_bench(args.quick)) is not None:
        notes.append(failure)
    rust_rows = load_rust_rows(list(comm_steps))
    if not rust_rows:
        notes.append("no Rust rows: scipy methods only")

    scipy_rows = run_scipy(scenes, references, rtols, budget)
    rows = rust_rows + scipy_rows
    floors = {name: max(max(r.checks.values()), np.finfo(float).eps) for name, r in references.items()}
    metric = Metric(comm_steps, floors)
    notes.append("reference accuracy (error floor): "
                 + ", ".join(f"{s} {floors[s]:.1e}" for s in comm_steps))
    curves = build_curves(rows, metric)
    add_speedups(rows, curves, metric)
    write_rows(COMBINED_CSV, rows, COMBINED_FIELDS)

    plot(rows, scenes, metric, PLOT_PATH)
    written = [COMBINED_CSV, PLOT_PATH, SUMMARY_PATH]
    if not args.quick:
        # Only a full run replaces the plot the README shows.
        DOCS_PLOT_PATH.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(PLOT_PATH, DOCS_PLOT_PATH)
        written.append(DOCS_PLOT_PATH)

    text = summary(rows, curves, scenes, notes)
    SUMMARY_PATH.write_text(text)
    print("\n" + text)
    for path in written:
        print(f"wrote {path.relative_to(REPO)}")
    print(f"total {time.perf_counter() - wall:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())

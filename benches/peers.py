#!/usr/bin/env python3
"""Peers side by side, in one run: the same scenes through four implementations, one table.

A benchmark, not a test: it prints and writes numbers; nothing passes or fails on a timing.

    scripts/peers                   # full run: SandInUpdraft and Aerosol, 100 steps of 0.01 s
    scripts/peers --quick           # a smoke run: 3 rounds, a 5 s budget per scipy run
    PYTHONPATH=python .venv/bin/python benches/peers.py --help

Every scene (an example scene file, at its start values) is simulated over N communication
steps of h (default 100 of 0.01 s, i.e. 1 s) by

  (a) ours: the scene's FMU (``cargo xtask scene``) through fmpy's FMU2Slave, a plain loop of
      doStep and getReal(position, velocity); the default method and tolerance;
  (b) the same model as a pythonfmu FMU (benches/peers_pythonfmu.py, built with ``pythonfmu
      build`` into a temporary directory) through the same fmpy loop: one scipy solve_ivp call
      (LSODA, rtol 1e-9) per doStep;
  (c) a hand-written scipy script: solve_ivp restarted at every communication point, RK45,
      DOP853, LSODA and Radau at rtol 1e-9 (the same functions as (b), without the FMI layer);
  (d) ours without FMI: ``cargo bench --bench peers`` (benches/peers.rs), the Rust solver called
      directly, timed in Rust and read back as CSV.

Timed: the communication-step loop only (instantiation and initialization are not). Each row's
time per doStep is the median over rounds (a sample = as many whole runs as last at least
--sample-seconds; the rows are interleaved round by round so that the drift of a shared machine
hits them alike), with the quartiles as its spread. A scipy run longer than LONG_RUN_S (RK45 and
DOP853 on the stiff aerosol, held by stability to steps of a few relaxation times) is run once,
its doSteps timed one by one and taken as the samples; one over --budget seconds is stopped there,
and its time and error are those of the doSteps it completed. In the CSV such rows have
runs_per_sample = 0 and samples = the doSteps timed.

Error: against a reference at rtol 1e-13 (DOP853, checked with Radau; on a stiff scene Radau,
checked with LSODA), the largest relative deviation of position or velocity over the
communication points, as in the work-precision study (particle_drag_bench.scenes.trajectory_error).

Writes <out>.md (the table, the machine, the date, the load) and <out>.csv; default
target/bench/peers (target/bench/peers-quick with --quick).
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import datetime
import importlib.metadata
import math
import os
import pathlib
import platform
import subprocess
import sys
import tempfile
import time
import tomllib

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

try:
    import particle_drag_reference as ref
    from particle_drag_bench.scenes import trajectory_error
except ModuleNotFoundError as e:
    if e.name not in ("particle_drag_bench", "particle_drag_reference"):
        raise
    sys.exit(f"{e}: run scripts/peers, or put python/ on PYTHONPATH (see {__file__})")

import peers_pythonfmu as model

REPO = pathlib.Path(__file__).resolve().parents[1]
MODEL_FILE = pathlib.Path(model.__file__).resolve()
#: The scenes: key -> scene file (its FMU is target/fmu/<model name>.fmu).
SCENES = {
    "sand": REPO / "examples" / "scenes" / "sand-in-updraft.toml",
    "aerosol": REPO / "examples" / "scenes" / "aerosol.toml",
}
SCIPY_METHODS = ["RK45", "DOP853", "LSODA", "Radau"]
#: rtol of (b) and (c): the default tolerance of the Rust FMU.
PEER_RTOL = 1e-9
PYTHONFMU_METHOD = "LSODA"
REFERENCE_RTOL = 1e-13
#: A scipy run longer than this [s] is timed once, doStep by doStep, rather than repeated.
LONG_RUN_S = 5.0
#: A scene is stiff when the run spans more relaxation times than this (as in the study).
STIFF_RELAXATION_TIMES = 1e4
CSV_FIELDS = [
    "scene", "peer", "implementation", "method", "tolerance", "comm_step", "steps_planned", "steps_run",
    "samples", "runs_per_sample", "median_s_per_step", "q1_s_per_step", "q3_s_per_step", "min_s_per_step",
    "max_s_per_step", "s_per_simulated_s", "internal_steps_per_step", "error", "deviation_from_ours",
    "ratio_to_ours", "status",
]
PEERS = {
    "a": "ours: FMU via fmpy",
    "b": "pythonfmu FMU via fmpy",
    "c": "scipy solve_ivp script",
    "d": "ours: Rust core, no FMI",
}


# ---------------------------------------------------------------------------------------------
# Scenes


@dataclasses.dataclass(frozen=True)
class PeerScene:
    """An example scene at its start values."""

    key: str
    path: pathlib.Path
    name: str
    physics: model.Physics
    x0: tuple
    v0: tuple
    method: str
    tolerance: float

    @property
    def tau(self) -> float:
        """Stokes relaxation time m Cc / (6 pi mu r) [s]: the longest of the particle's."""
        return self.physics.mass / self.physics.stokes_coefficient

    def effect_scene(self) -> ref.effects.EffectScene:
        p = self.physics
        return ref.effects.EffectScene(
            radius=p.radius, particle_density=p.particle_density, fluid_density=p.fluid_density,
            fluid_viscosity=p.fluid_viscosity, gravity=p.gravity, buoyancy=p.buoyancy,
            mean_free_path=p.mean_free_path,
        )

    def pythonfmu_start_values(self) -> dict:
        """Variable name -> start value of the pythonfmu FMU for this scene."""
        p = self.physics
        values = {
            "particle.radius": p.radius, "particle.density": p.particle_density,
            "fluid.density": p.fluid_density, "fluid.viscosity": p.fluid_viscosity,
            "gravity.enabled": p.gravity is not None, "buoyancy.enabled": p.buoyancy,
            "slip_correction.mean_free_path": p.mean_free_path or 0.0,
            "solver.method": PYTHONFMU_METHOD, "solver.tolerance": PEER_RTOL,
        }
        for i, c in enumerate("xyz"):
            values[f"particle.initial_position.{c}"] = self.x0[i]
            values[f"particle.initial_velocity.{c}"] = self.v0[i]
            values[f"fluid.velocity.{c}"] = p.fluid_velocity[i]
            if p.gravity is not None:
                values[f"gravity.{c}"] = p.gravity[i]
        return values

    def initial_state(self) -> list[float]:
        return list(self.x0) + list(self.v0)


def read_scene(key: str, path: pathlib.Path) -> PeerScene:
    """The scene file at its start values (the effects this bench's peers model, nothing else)."""
    data = tomllib.loads(path.read_text())
    effects = data.get("effects", {})
    unsupported = set(effects) - {"drag", "gravity", "buoyancy", "slip_correction"}
    law = effects.get("drag", {}).get("law", "schiller_naumann")
    if unsupported or law != "schiller_naumann":
        raise SystemExit(f"{path}: the peers model only drag (schiller_naumann), gravity, buoyancy and the "
                         f"slip correction, not {sorted(unsupported) or law}")
    gravity = None
    if "gravity" in effects and effects["gravity"].get("enabled", True):
        gravity = tuple(float(g) for g in effects["gravity"].get("acceleration", (0.0, 0.0, -ref.STANDARD_GRAVITY)))
    buoyancy = gravity is not None and "buoyancy" in effects and effects["buoyancy"].get("enabled", True)
    slip = effects.get("slip_correction")
    fluid, particle, solver = data.get("fluid", {}), data.get("particle", {}), data.get("solver", {})
    physics = model.Physics(
        radius=float(particle.get("radius", 50e-6)),
        particle_density=float(particle.get("density", 2650.0)),
        fluid_density=float(fluid.get("density", 1.2)),
        fluid_viscosity=float(fluid.get("viscosity", 1.8e-5)),
        fluid_velocity=tuple(float(u) for u in fluid.get("velocity", (0.0, 0.0, 0.0))),
        gravity=gravity,
        buoyancy=bool(buoyancy),
        mean_free_path=float(slip.get("mean_free_path", 6.65e-8)) if slip is not None else None,
    )
    return PeerScene(
        key=key, path=path, name=data["model"]["name"], physics=physics,
        x0=tuple(float(c) for c in particle.get("initial_position", (0.0, 0.0, 0.0))),
        v0=tuple(float(c) for c in particle.get("initial_velocity", (0.0, 0.0, 0.0))),
        method=solver.get("method", "exponential_rosenbrock"), tolerance=float(solver.get("tolerance", 1e-9)),
    )


@dataclasses.dataclass
class Reference:
    states: np.ndarray
    method: str
    check: str
    check_difference: float
    seconds: float


def reference(scene: PeerScene, times: np.ndarray) -> Reference:
    """The scene at the communication points from particle_drag_reference at rtol 1e-13, cross-checked."""
    stiff = times[-1] / scene.tau > STIFF_RELAXATION_TIMES
    primary, check = ("Radau", "LSODA") if stiff else ("DOP853", "Radau")
    args = (scene.effect_scene(), times, scene.x0, scene.v0, scene.physics.fluid_velocity)
    start = time.perf_counter()
    states = np.hstack(ref.effects.solve(*args, rtol=REFERENCE_RTOL, method=primary))
    seconds = time.perf_counter() - start
    checked = np.hstack(ref.effects.solve(*args, rtol=REFERENCE_RTOL, method=check))
    return Reference(states, f"{primary} rtol={REFERENCE_RTOL:g}", check, trajectory_error(checked, states), seconds)


# ---------------------------------------------------------------------------------------------
# The peers that run in this process: (a), (b), (c)


class BudgetExceeded(Exception):
    """Raised from a right-hand side once a run passes its deadline."""


@dataclasses.dataclass
class Run:
    states: np.ndarray
    #: Seconds of the timed loop (the doSteps completed).
    seconds: float
    steps_run: int
    internal_steps: int | None
    #: Seconds of each doStep completed, where the peer times them one by one (scipy).
    step_seconds: list[float] | None = None


#: FMU path -> the folder it was extracted to.
EXTRACTED: dict[pathlib.Path, str] = {}


class FmuPeer:
    """An FMU through fmpy's FMU2Slave: one instance, reset before each run, a plain doStep loop."""

    def __init__(self, fmu: pathlib.Path, workdir: pathlib.Path, start_values: dict, n: int, h: float):
        md = read_model_description(str(fmu))
        self.variables = {v.name: v for v in md.modelVariables}
        self.outputs = [self.variables[f"particle.{q}.{c}"].valueReference for q in ("position", "velocity")
                        for c in "xyz"]
        steps = self.variables.get("solver.steps")
        self.steps_vr = None if steps is None else [steps.valueReference]
        self.start_values = start_values
        self.n, self.h = n, h
        # One extraction per FMU: its instances share the loaded library (extracting it again
        # would overwrite a library in use).
        unzipped = EXTRACTED.get(fmu)
        if unzipped is None:
            unzipped = EXTRACTED[fmu] = extract(str(fmu), unzipdir=str(workdir / fmu.stem))
        self.slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                               modelIdentifier=md.coSimulation.modelIdentifier, instanceName=fmu.stem)
        self.slave.instantiate()
        self.used = False

    def _initialize(self) -> None:
        s = self.slave
        if self.used:
            s.reset()
        self.used = True
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        by_type: dict[str, tuple[list, list]] = {}
        for name, value in self.start_values.items():
            var = self.variables[name]
            vrs, values = by_type.setdefault(var.type, ([], []))
            vrs.append(var.valueReference)
            values.append(value)
        setters = {"Real": s.setReal, "Boolean": s.setBoolean, "String": s.setString}
        for kind, (vrs, values) in by_type.items():
            setters[kind](vrs, values)
        s.exitInitializationMode()

    def run(self, record_internal: bool = False, deadline: float | None = None) -> Run:
        s, outputs, n, h = self.slave, self.outputs, self.n, self.h
        self._initialize()
        rows = [s.getReal(outputs)]
        internal = 0 if (record_internal and self.steps_vr is not None) else None
        if internal is not None:  # the warm-up run: also reads solver.steps (not timed afterwards)
            start = time.perf_counter()
            for k in range(n):
                s.doStep(k * h, h)
                rows.append(s.getReal(outputs))
                internal += s.getInteger(self.steps_vr)[0]
            seconds = time.perf_counter() - start
        else:
            start = time.perf_counter()
            for k in range(n):
                s.doStep(k * h, h)
                rows.append(s.getReal(outputs))
            seconds = time.perf_counter() - start
        return Run(np.array(rows), seconds, n, internal)

    def close(self) -> None:
        self.slave.terminate()
        self.slave.freeInstance()


class ScipyPeer:
    """The hand-written script: solve_ivp(method) over [0, h] from the state, restarted every doStep."""

    def __init__(self, scene: PeerScene, method: str, n: int, h: float):
        self.scene, self.method, self.n, self.h = scene, method, n, h

    def run(self, record_internal: bool = False, deadline: float | None = None) -> Run:
        physics, method, h = self.scene.physics, self.method, self.h
        # The explicit methods (RK45, DOP853) on the stiff Aerosol try steps far beyond their
        # stability limit: a trial stage overflows to inf or NaN, the error estimate rejects it and the
        # step shrinks. numpy's overflow warnings say nothing about the accepted steps, so they are
        # silenced here (and said in docs/workflows.md); a run that gets nowhere ends at its budget.
        with np.errstate(over="ignore", invalid="ignore"):
            return self._run(physics, method, h, deadline)

    def _run(self, physics, method: str, h: float, deadline: float | None) -> Run:
        y = self.scene.initial_state()
        rows, internal, step_seconds = [y], 0, []
        start = last = time.perf_counter()
        try:
            for _ in range(self.n):
                # The inputs of this communication point (constant here, as a master would still pass them).
                rhs = model.right_hand_side(physics)
                if deadline is not None:
                    rhs = with_deadline(rhs, deadline)
                y, steps = model.advance(physics, y, h, method, PEER_RTOL, rhs=rhs)
                rows.append(y)
                internal += steps
                now = time.perf_counter()
                step_seconds.append(now - last)
                last = now
        except BudgetExceeded:
            pass
        return Run(np.array(rows), last - start, len(step_seconds), internal, step_seconds)

    def close(self) -> None:
        pass


def with_deadline(rhs, deadline: float):
    def guarded(t, y):
        if time.perf_counter() > deadline:
            raise BudgetExceeded
        return rhs(t, y)

    return guarded


@dataclasses.dataclass
class Row:
    scene: PeerScene
    peer: str
    method: str
    tolerance: float
    h: float
    steps_planned: int
    states: np.ndarray | None = None
    steps_run: int = 0
    samples: list = dataclasses.field(default_factory=list)
    runs_per_sample: int = 1
    internal_steps_per_step: float | None = None
    error: float | None = None
    deviation_from_ours: float | None = None
    ratio_to_ours: float | None = None
    status: str = "ok"
    #: Summary statistics of the samples (filled by summarise, or read from the Rust CSV).
    stats: dict = dataclasses.field(default_factory=dict)

    def summarise(self) -> None:
        if self.samples:
            values = np.array(self.samples)
            self.stats = {
                "median": float(np.median(values)), "q1": float(np.quantile(values, 0.25)),
                "q3": float(np.quantile(values, 0.75)), "min": float(values.min()), "max": float(values.max()),
            }

    @property
    def median(self) -> float | None:
        return self.stats.get("median")


def measure(peers: list[tuple[Row, object]], rounds: int, sample_seconds: float, budget: float) -> None:
    """Warm-up run of each peer (its trajectory and internal steps), then `rounds` interleaved samples.

    A scipy run that is over the budget, or longer than LONG_RUN_S, is not repeated: its doSteps,
    timed one by one, are the samples (on these stiff runs every doStep costs about the same).
    """
    timed = []
    for row, peer in peers:
        start = time.perf_counter()
        deadline = start + budget if isinstance(peer, ScipyPeer) else None
        first = peer.run(record_internal=True, deadline=deadline)
        row.states, row.steps_run = first.states, first.steps_run
        if first.internal_steps is not None and first.steps_run:
            row.internal_steps_per_step = first.internal_steps / first.steps_run
        if first.step_seconds is not None and (first.steps_run < row.steps_planned or first.seconds > LONG_RUN_S):
            row.samples, row.runs_per_sample = first.step_seconds, 0
            if first.steps_run < row.steps_planned:
                row.status = "budget"
                print(f"  {row.scene.name} {row.method}: over the {budget:g} s budget after "
                      f"{first.steps_run} of {row.steps_planned} doSteps", flush=True)
            else:
                print(f"  {row.scene.name} {row.method}: one run of {first.seconds:.1f} s", flush=True)
            continue
        row.runs_per_sample = max(1, math.ceil(sample_seconds / max(first.seconds, 1e-9)))
        timed.append((row, peer))
    start = time.perf_counter()
    for r in range(rounds):
        for row, peer in timed:
            seconds = sum(peer.run().seconds for _ in range(row.runs_per_sample))
            row.samples.append(seconds / (row.runs_per_sample * row.steps_planned))
        print(f"  round {r + 1}/{rounds} ({time.perf_counter() - start:.0f} s)", flush=True)


# ---------------------------------------------------------------------------------------------
# (d): the Rust bench


def run_rust(scenes: list[PeerScene], n: int, h: float, samples: int, sample_seconds: float, profile: str,
             workdir: pathlib.Path) -> tuple[list[Row], str | None]:
    """Rows of `cargo bench --bench peers` (its CSV on stdout), or ([], why not)."""
    trajectories = workdir / "rust"
    command = ["cargo", "bench"] + ([] if profile == "bench" else ["--profile", profile]) + [
        "--bench", "peers", "--", f"--steps={n}", f"--step={h!r}", f"--samples={samples}",
        f"--sample-seconds={sample_seconds!r}", f"--trajectories={trajectories}",
    ] + [str(s.path) for s in scenes]
    print(" ".join(command), flush=True)
    try:
        result = subprocess.run(command, cwd=REPO, stdout=subprocess.PIPE, text=True, timeout=30 * 60)
    except (OSError, subprocess.TimeoutExpired) as e:
        return [], f"cargo bench could not run: {e}"
    if result.returncode != 0:
        return [], f"cargo bench --bench peers failed (exit code {result.returncode})"
    by_name = {s.name: s for s in scenes}
    rows = []
    lines = [line for line in result.stdout.splitlines() if line.strip()]
    for r in csv.DictReader(lines):
        scene = by_name[r["scene"]]
        row = Row(scene, "d", r["method"], float(r["tolerance"]), float(r["comm_step"]), int(r["steps"]),
                  steps_run=int(r["steps"]), runs_per_sample=int(r["runs_per_sample"]),
                  internal_steps_per_step=float(r["internal_steps_per_step"]))
        row.samples = [None] * int(r["samples"])
        row.stats = {k: float(r[f"{k}_s_per_step"]) for k in ("median", "q1", "q3", "min", "max")}
        row.states = read_trajectory(trajectories / f"{scene.name}.csv")
        rows.append(row)
    return rows, None


def read_trajectory(path: pathlib.Path) -> np.ndarray:
    with path.open(newline="") as f:
        reader = csv.reader(f)
        next(reader)
        return np.array([[float(c) for c in line[1:]] for line in reader])


# ---------------------------------------------------------------------------------------------
# The table


def fmt_time(seconds: float | None) -> str:
    if seconds is None or not math.isfinite(seconds):
        return "n/a"
    for unit, factor in (("s", 1.0), ("ms", 1e-3), ("µs", 1e-6)):
        if seconds >= factor:
            return f"{seconds / factor:.3g} {unit}"
    return f"{seconds / 1e-9:.3g} ns"


def fmt_spread(row: Row) -> str:
    if not row.stats or len(row.samples) < 2:
        return "n/a"
    spread = f"{fmt_time(row.stats['q1'])} – {fmt_time(row.stats['q3'])}"
    return spread + " ‡" if row.runs_per_sample == 0 else spread


def fmt_tolerance(x: float) -> str:
    """1e-9, not 1e-09."""
    return f"{x:g}".replace("e-0", "e-")


def method_label(row: Row) -> str:
    if row.peer in ("a", "d"):
        return f"{row.method}, tol {fmt_tolerance(row.tolerance)}"
    prefix = "solve_ivp " if row.peer == "b" else ""
    return f"{prefix}{row.method}, rtol {fmt_tolerance(row.tolerance)}"


def machine() -> dict:
    model_name = "unknown"
    try:
        for line in pathlib.Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model_name = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    try:
        rustc = subprocess.run(["rustc", "--version"], capture_output=True, text=True).stdout.strip()
    except OSError:
        rustc = "rustc not found"
    versions = ", ".join(f"{p} {importlib.metadata.version(p)}" for p in ("numpy", "scipy", "FMPy", "pythonfmu"))
    return {
        "nproc": len(os.sched_getaffinity(0)),
        "cpu": model_name,
        "date": datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d %H:%M UTC"),
        "software": f"Python {platform.python_version()}, {versions}, {rustc}",
    }


def fmt_load(load: tuple) -> str:
    return " / ".join(f"{x:.2f}" for x in load)


def table(rows: list[Row]) -> list[str]:
    lines = [
        "| scene | peer | method | time per doStep (median) | spread (quartiles) | per simulated second "
        "| internal steps per doStep | error vs reference | time ÷ ours (a) |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for row in rows:
        peer = f"({row.peer}) {PEERS[row.peer]}"
        per_second = None if row.median is None else row.median / row.h
        steps = "n/a" if row.internal_steps_per_step is None else f"{row.internal_steps_per_step:.3g}"
        error = "n/a" if row.error is None else f"{row.error:.1e}"
        ratio = "n/a" if row.ratio_to_ours is None else f"{row.ratio_to_ours:.3g}"
        if row.status == "budget":
            error += f" (first {row.steps_run} of {row.steps_planned} doSteps)"
            ratio += " †"
        lines.append(f"| {row.scene.name} | {peer} | {method_label(row)} | {fmt_time(row.median)} | "
                     f"{fmt_spread(row)} | {fmt_time(per_second)} | {steps} | {error} | {ratio} |")
    return lines


def write_csv(path: pathlib.Path, rows: list[Row]) -> None:
    def cell(value):
        if value is None:
            return ""
        return repr(float(value)) if isinstance(value, float) else str(value)

    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(CSV_FIELDS)
        for row in rows:
            s = row.stats
            w.writerow([cell(v) for v in (
                row.scene.name, row.peer, PEERS[row.peer], row.method, row.tolerance, row.h, row.steps_planned,
                row.steps_run, len(row.samples), row.runs_per_sample, s.get("median"), s.get("q1"), s.get("q3"),
                s.get("min"), s.get("max"), None if row.median is None else row.median / row.h,
                row.internal_steps_per_step, row.error, row.deviation_from_ours, row.ratio_to_ours, row.status,
            )])


# ---------------------------------------------------------------------------------------------
# Main


def parse_args(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     epilog=__doc__.split("\n\n", 1)[1],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="a smoke run: 3 rounds, short samples, 5 s budget")
    parser.add_argument("--scenes", default=",".join(SCENES), help=f"comma-separated, of {', '.join(SCENES)}")
    parser.add_argument("--steps", type=int, default=100, help="communication steps N (default 100)")
    parser.add_argument("--step", type=float, default=0.01, help="communication step h [s] (default 0.01)")
    parser.add_argument("--rounds", type=int, help="timing rounds (default 21; --quick 3)")
    parser.add_argument("--sample-seconds", type=float, help="least time of a sample (default 0.05; --quick 0.005)")
    parser.add_argument("--budget", type=float, help="seconds for one run of a scipy method (default 120; --quick 5)")
    parser.add_argument("--fmu-dir", type=pathlib.Path, default=REPO / "target" / "fmu",
                        help="where the scene FMUs are (cargo xtask scene FILE)")
    parser.add_argument("--cargo-profile", default="bench",
                        help="profile of the Rust bench (d) (default bench; a test may use dev: no timing)")
    parser.add_argument("--skip-rust", action="store_true", help="no row (d)")
    parser.add_argument("--out", type=pathlib.Path, help="output prefix (default target/bench/peers[-quick])")
    args = parser.parse_args(argv)
    defaults = (3, 0.005, 5.0) if args.quick else (21, 0.05, 120.0)
    args.rounds = args.rounds or defaults[0]
    args.sample_seconds = args.sample_seconds or defaults[1]
    args.budget = args.budget or defaults[2]
    if args.out is None:
        args.out = REPO / "target" / "bench" / ("peers-quick" if args.quick else "peers")
    return args


def main(argv=None) -> int:
    args = parse_args(argv)
    wall = time.perf_counter()
    load_before = os.getloadavg()
    keys = [k.strip() for k in args.scenes.split(",") if k.strip()]
    unknown = set(keys) - set(SCENES)
    if unknown:
        sys.exit(f"unknown scenes {sorted(unknown)}: choose from {', '.join(SCENES)}")
    scenes = [read_scene(k, SCENES[k]) for k in keys]
    n, h = args.steps, args.step
    times = np.arange(n + 1) * h
    missing = [s for s in scenes if not (args.fmu_dir / f"{s.name}.fmu").is_file()]
    if missing:
        sys.exit("missing " + ", ".join(str(args.fmu_dir / f"{s.name}.fmu") for s in missing)
                 + ": build them with `cargo xtask scene " + " ".join(str(s.path.relative_to(REPO)) for s in missing)
                 + "` (scripts/peers does)")

    print("== References ==")
    references = {}
    for s in scenes:
        r = references[s.name] = reference(s, times)
        print(f"{s.name}: {r.method} ({r.seconds:.2f} s), {r.check} differs by {r.check_difference:.1e}")

    with tempfile.TemporaryDirectory(prefix="peers-") as tmp:
        workdir = pathlib.Path(tmp)
        print("== pythonfmu build ==")
        build = subprocess.run([sys.executable, "-m", "pythonfmu", "build", "-f", str(MODEL_FILE), "-d", str(workdir)],
                               cwd=workdir, capture_output=True, text=True)
        if build.returncode != 0:
            sys.exit(f"pythonfmu build failed:\n{build.stdout}{build.stderr}")
        python_fmu = workdir / "ParticleDragPy.fmu"
        print(f"built {python_fmu.name} ({python_fmu.stat().st_size} bytes) with pythonfmu "
              f"{importlib.metadata.version('pythonfmu')}")

        rows, peers = [], []
        for s in scenes:
            ours = Row(s, "a", s.method, s.tolerance, h, n)
            peers.append((ours, FmuPeer(args.fmu_dir / f"{s.name}.fmu", workdir, {}, n, h)))
            python_row = Row(s, "b", PYTHONFMU_METHOD, PEER_RTOL, h, n)
            peers.append((python_row, FmuPeer(python_fmu, workdir, s.pythonfmu_start_values(), n, h)))
            for method in SCIPY_METHODS:
                peers.append((Row(s, "c", method, PEER_RTOL, h, n), ScipyPeer(s, method, n, h)))
        print(f"== (a), (b), (c): {args.rounds} rounds, samples of at least {args.sample_seconds:g} s, "
              f"budget {args.budget:g} s per scipy run ==", flush=True)
        measure(peers, args.rounds, args.sample_seconds, args.budget)
        for _, peer in peers:
            peer.close()
        rows = [row for row, _ in peers]

        notes = []
        if args.skip_rust:
            notes.append("row (d) skipped (--skip-rust)")
        else:
            print("== (d): the Rust bench ==", flush=True)
            rust_rows, failure = run_rust(scenes, n, h, max(args.rounds, 3) + 10, args.sample_seconds / 2,
                                          args.cargo_profile, workdir)
            if failure:
                print(failure)
                notes.append(failure)
            rows += rust_rows
            if args.cargo_profile != "bench":
                notes.append(f"row (d) built with cargo profile {args.cargo_profile}: its timings mean nothing")

    # Errors, deviations from ours, ratios; ordered by scene, then peer.
    order = {s.name: i for i, s in enumerate(scenes)}
    rows.sort(key=lambda r: (order[r.scene.name], r.peer))
    for row in rows:
        if row.peer != "d":  # (d) comes with its statistics from Rust
            row.summarise()
        ref_states = references[row.scene.name].states
        if row.states is not None and row.steps_run:
            k = row.steps_run + 1
            row.error = trajectory_error(row.states[:k], ref_states[:k])
    for s in scenes:
        ours = next(r for r in rows if r.scene is s and r.peer == "a")
        for row in (r for r in rows if r.scene is s):
            if row.states is not None and row.steps_run:
                k = row.steps_run + 1
                row.deviation_from_ours = trajectory_error(row.states[:k], ours.states[:k])
            if row.median is not None and ours.median:
                row.ratio_to_ours = row.median / ours.median
        rust = next((r for r in rows if r.scene is s and r.peer == "d"), None)
        if rust is not None:
            verdict = "identical to the bit" if np.array_equal(rust.states, ours.states) else (
                f"NOT identical (deviation {rust.deviation_from_ours:.1e})")
            notes.append(f"{s.name}: the Rust core's trajectory (d) and the FMU's (a) are {verdict}")
        python_row = next(r for r in rows if r.scene is s and r.peer == "b")
        script_row = next(r for r in rows if r.scene is s and r.peer == "c" and r.method == PYTHONFMU_METHOD)
        if python_row.states is not None and script_row.states is not None and script_row.status == "ok":
            same = np.array_equal(python_row.states, script_row.states)
            notes.append(f"{s.name}: the pythonfmu FMU (b) and the script's {PYTHONFMU_METHOD} (c) are "
                         + ("identical to the bit" if same else "NOT identical"))

    load_after = os.getloadavg()
    info = machine()
    refs = "; ".join(f"{s.name}: {references[s.name].method}, {references[s.name].check} differs by "
                     f"{references[s.name].check_difference:.1e}" for s in scenes)
    text = "\n".join([
        "# Peers side by side",
        "",
        f"- machine: {info['nproc']} CPUs available ({info['cpu']}); {info['date']}",
        f"- load average (1 / 5 / 15 min): {fmt_load(load_before)} before, {fmt_load(load_after)} after",
        f"- {info['software']}",
        f"- {n} communication steps of {h:g} s per run ({n * h:g} s simulated); (a)-(c) in {args.rounds} "
        f"interleaved rounds, samples of at least {args.sample_seconds:g} s; (d) timed in Rust likewise",
        f"- reference: {refs}",
        "- error: max over the communication points of the relative deviation of position or velocity "
        "(each normalised by its largest reference value)",
        "- spread: the quartiles over the samples (‡: one run, over its doSteps); † over the budget: timed over "
        "the doSteps it completed",
        *[f"- {note}" for note in notes],
        "",
        *table(rows),
        "",
    ])
    args.out.parent.mkdir(parents=True, exist_ok=True)
    md_path, csv_path = args.out.with_suffix(".md"), args.out.with_suffix(".csv")
    md_path.write_text(text)
    write_csv(csv_path, rows)
    print("\n" + text)
    print(f"wrote {md_path}\nwrote {csv_path}\ntotal {time.perf_counter() - wall:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
